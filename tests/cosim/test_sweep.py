"""Sweeps on Dask: the same metrics as serial runs, failed runs kept as rows."""

import csv

import numpy as np
import pytest

import cosim
from cosim.studies.sweep import Point, grid_points, parse_distribution, sample_points, sweep

pytest.importorskip("dask.distributed")


def test_a_four_point_sweep_on_two_workers_equals_the_same_runs_made_serially(fmu_dir, tmp_path):
    points = grid_points("dsc", {"dsc.Lambda1": [6.0, 12.0], "muscles.Lambda2": [40.0, 60.0]}, "high", stop_time=1.0)
    rows = sweep(points, tmp_path, workers=2, fmu_dir=fmu_dir, log=None)
    assert [r["status"] for r in rows] == ["ok"] * 4
    for point, row in zip(points, rows):
        serial = cosim.run("dsc", "high", point.overrides, stop_time=1.0, fmu_dir=fmu_dir, layout="bank").metrics
        for name, value in serial.items():
            assert row[name] == value, (point.overrides, name)  # a worker's reset instances equal fresh ones
    with open(tmp_path / "sweep.csv") as f:
        table = list(csv.DictReader(f))
    assert len(table) == 4 and float(table[3]["mean_error"]) == rows[3]["mean_error"]
    assert (tmp_path / "sweep.png").stat().st_size > 5000


def test_a_failing_run_is_a_row_with_its_error_and_the_others_finish(fmu_dir, tmp_path):
    points = [
        Point(0, "cfc", "low", {"cfc.P": 80.0}, 0.5),
        Point(1, "cfc", "low", {"plant.K": -1.0}, 0.5),  # fails initialisation
        Point(2, "cfc", "low", {"cfc.P": 120.0}, 0.5),
        Point(3, "cfc", "high", {"plant.omega_eps": 0.002, "plant.substeps": 2}, 0.5),  # fails its first step
        Point(4, "dsc", "none", {"dsc.K_d": 400.0}, 4.0),  # loses its trajectory after about 3 s (cosim check says when)
    ]
    rows = sweep(points, tmp_path, workers=2, fmu_dir=fmu_dir, log=None)
    assert [r["status"] for r in rows] == ["ok", "error", "ok", "error", "diverged"]
    assert rows[4]["error"].startswith("lost its trajectory at t = ") and rows[4]["diverged"] and not rows[0]["diverged"]
    assert 2.0 < rows[4]["diverged_at"] < 4.0
    assert "K must be > 0 N/m, got -1.0" in rows[1]["error"]
    assert "use substeps >= 8" in rows[3]["error"]
    assert np.isfinite(rows[0]["mean_error"]) and np.isfinite(rows[2]["mean_error"]) and rows[0]["mean_error"] != rows[2]["mean_error"]


def test_samples_are_seeded_and_distributions_parsed():
    a = sample_points("dsc", 5, {"dsc.Lambda1": "uniform(5, 15)", "dsc.K_d": "loguniform(5, 50)"}, seed=3)
    b = sample_points("dsc", 5, {"dsc.Lambda1": "uniform(5, 15)", "dsc.K_d": "loguniform(5, 50)"}, seed=3)
    assert [p.overrides for p in a] == [p.overrides for p in b]
    assert all(5 <= p.overrides["dsc.Lambda1"] <= 15 and 5 <= p.overrides["dsc.K_d"] <= 50 for p in a)
    with pytest.raises(ValueError, match="must read uniform"):
        parse_distribution("gaussian(1, 2)")


def test_friction_study_quick_writes_its_report_table_and_figure(fmu_dir, tmp_path):
    from cosim.cli import main as cli

    assert cli(["study", "friction", "--quick", "--stop-time", "0.5", "--out", str(tmp_path)]) == 0
    report = (tmp_path / "REPORT.md").read_text()
    assert "![friction study](friction.png)" in report and "## adaptive DSC" in report
    with open(tmp_path / "friction.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 27 and all(r["status"] == "ok" for r in rows)
    assert (tmp_path / "friction.png").stat().st_size > 20_000

"""The tuner on a synthetic problem, noise and the adaptive law's robustness, the fairness study's quick run."""

import json
import math

import numpy as np
import pytest

import cosim
from cosim.faults import Faults
from cosim.tune import Search, on_bound
from plant.faults import SensorNoise


def synthetic(gain_sets):
    """Error |log(x / 3)| + 0.01, voltage noise x / 10, peak 1 V: the best admissible x is min(3, 10 budget)."""
    out = []
    for g in gain_sets:
        x = g["x"]
        m = {"status": "ok", "mean_error": abs(math.log(x / 3.0)) + 0.01, "voltage_noise": x / 10.0, "max_effort": 1.0}
        out.append([m, dict(m)])
    return out


def test_the_search_finds_the_known_front_and_never_an_inadmissible_set():
    search = Search("synthetic", {"x": (0.1, 100.0)}, seed=3, defaults={"x": 1.0}, startup=10)
    for _ in range(15):
        search.step(synthetic, 4)
    assert search.done == 60
    assert search.candidates(0.2)[0]["x"] == pytest.approx(2.0, rel=0.1)  # on the budget's boundary
    assert search.candidates(0.5)[0]["x"] == pytest.approx(3.0, rel=0.1)  # the unconstrained optimum fits the budget
    for budget in (0.2, 0.5):
        assert all(g["x"] / 10.0 <= budget for g in search.candidates(budget, 5))
    curve = search.best_so_far(0.2)
    assert len(curve) == 60 and all(a[1] >= b[1] for a, b in zip(curve, curve[1:]))  # best so far never rises
    nothing = Search("none", {"x": (5.0, 100.0)}, seed=0, startup=2)
    nothing.step(synthetic, 5)
    assert nothing.candidates(0.2) == []  # nothing admissible: none returned, not the least bad
    assert on_bound({"x": 99.0}, {"x": (0.1, 100.0)}) == ["x"] and on_bound({"x": 3.0}, {"x": (0.1, 100.0)}) == []


def test_noise_off_reproduces_the_noise_free_run_exactly(fmu_dir):
    plain = cosim.run("dsc", stop_time=1.0, fmu_dir=fmu_dir, layout="bank")
    silent = cosim.run("dsc", stop_time=1.0, fmu_dir=fmu_dir, layout="bank", faults=Faults(noise=SensorNoise()))
    assert np.array_equal(plain.alpha, silent.alpha)


def test_adaptive_dsc_at_its_defaults_stays_out_of_saturation_under_noise_at_low_friction(fmu_dir):
    result = cosim.run("adsc", "low", stop_time=15.0, fmu_dir=fmu_dir, layout="bank", faults=Faults(noise=SensorNoise.realistic(seed=1)))
    assert result.metrics["max_effort"] < 12.0 and result.metrics["mean_effort"] < 2.0  # without the dead zone: 24 V, 7.2 V mean
    assert result.metrics["mean_error"] < 0.005


def test_fairness_study_quick_writes_its_table_json_and_figure(tmp_path):
    from cosim.cli import main as cli

    assert cli(["study", "fairness", "--quick", "--out", str(tmp_path)]) == 0
    study = json.loads((tmp_path / "fairness.json").read_text())
    assert set(study["best"]) == {"low-cfc", "low-dsc", "high-dsc", "high-adsc"} and len(study["searches"]) == 8
    assert all(len(rows) == len(study["budgets"]) == 3 for rows in study["best"].values())
    for entry in study["searches"].values():
        assert entry["trials"] == study["trials_per_search"]
        for point in entry["points"]:  # a reported point is a held-out evaluation
            assert point["mean_error"] is None or point["min_error"] <= point["mean_error"] <= point["max_error"]
    report = (tmp_path / "REPORT.md").read_text()
    assert "| budget (V) |" in report and "Do the two searches agree?" in report
    assert (tmp_path / "fairness.png").stat().st_size > 10_000 and (tmp_path / "convergence.png").stat().st_size > 10_000
    journal = tmp_path / "fairness.journal"
    size = journal.stat().st_size
    assert cli(["study", "fairness", "--quick", "--out", str(tmp_path)]) == 0  # resumes: every trial is already there
    assert journal.stat().st_size < 1.2 * size


def test_cosim_tune_writes_every_run_and_gains_that_cosim_run_loads(tmp_path, capsys):
    from cosim.cli import main as cli

    out = tmp_path / "tune"
    code = cli(["tune", "cfc", "--budget", "1.0", "--stop-time", "0.5", "--samples", "2", "--rounds", "1", "--out", str(out)])
    best = json.loads(capsys.readouterr().out)
    assert code == 0 and best["voltage_noise"] <= 1.0
    runs = json.loads((out / "tune_runs.json").read_text())
    assert len(runs) >= 3 and all(len(r["runs"]) == 2 for r in runs)  # two noise seeds per candidate
    gains = json.loads((out / "best_gains.json").read_text())
    assert gains == best["gains"]
    assert cli(["run", "cfc", "--gains", str(out / "best_gains.json"), "--stop-time", "0.2", "--out", str(tmp_path / "run")]) == 0
    settings = json.loads((tmp_path / "run" / "metrics.json").read_text())["settings"]
    assert settings["overrides"]["cfc.P"] == gains["cfc.P"] and settings["overrides"]["muscle3.kp"] == gains["muscles.kp"]

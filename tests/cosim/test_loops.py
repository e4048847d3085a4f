"""The three closed loops through the FMUs and the master: orderings, files, agreement with the library, CLI errors."""

import json

import numpy as np
import pytest
from fmpy.util import read_csv

import cosim
from cosim.cli import main as cli
from cosim.direct import run_direct
from cosim.system import loop_system, read_ssd, write_ssd


@pytest.fixture(scope="module")
def three_seconds(fmu_dir):
    runs = {}
    for friction, loop in (("low", "cfc"), ("low", "dsc"), ("high", "dsc"), ("high", "adsc")):
        runs[friction, loop] = cosim.run(loop, friction, stop_time=3.0, fmu_dir=fmu_dir)
    return runs


def test_low_friction_dsc_beats_cfc_and_high_friction_adaptive_beats_dsc(three_seconds):
    mean = {key: r.metrics["mean_error"] for key, r in three_seconds.items()}
    assert mean["low", "dsc"] < mean["low", "cfc"]
    assert mean["high", "adsc"] < mean["high", "dsc"]
    for r in three_seconds.values():
        assert all(np.isfinite(v) for k, v in r.metrics.items() if k not in ("diverged", "diverged_at"))
        assert not r.metrics["diverged"] and r.metrics["diverged_at"] is None and r.metrics["saturated_fraction"] == 0.0
        assert r.metrics["qp_fallbacks"] == 0


def test_results_round_trip_through_fmpys_csv_reader(three_seconds, tmp_path):
    result = three_seconds["low", "dsc"]
    out = result.save(tmp_path)
    table = read_csv(out / "results.csv")
    assert table["time"][-1] == pytest.approx(3.0) and len(table) == 601
    np.testing.assert_array_equal(table["plant.alpha[1]"], result["plant.alpha[1]"])
    np.testing.assert_array_equal(table["muscle3.v"], result["muscle3.v"])
    metrics = json.loads((out / "metrics.json").read_text())
    assert metrics["mean_error"] == result.metrics["mean_error"] and metrics["settings"]["friction"] == "low"
    assert (out / "errors.png").stat().st_size > 20_000


@pytest.mark.parametrize("loop, friction", [("cfc", "low"), ("dsc", "high"), ("adsc", "high")])
def test_fmu_loop_equals_the_library_loop_without_fmi(fmu_dir, loop, friction):
    fmi = cosim.run(loop, friction, stop_time=1.0, fmu_dir=fmu_dir)
    direct = run_direct(loop, friction, stop_time=1.0)
    np.testing.assert_allclose(fmi.time, direct.time, atol=1e-12)
    np.testing.assert_array_equal(fmi.alpha, direct.alpha)  # one computation: bit for bit


def test_stored_ssds_are_the_generated_loops():
    from cosim.system import loop_path

    for loop, layout in [(loop, layout) for loop in ("cfc", "dsc", "adsc") for layout in ("distributed", "bank")]:
        stored, generated = read_ssd(loop_path(loop, layout)), loop_system(loop, layout)
        assert [(c.name, c.source, c.step, c.parameters) for c in stored.components] == [(c.name, c.source, c.step, c.parameters) for c in generated.components]
        assert stored.connections == generated.connections


def test_an_edited_ssd_changes_the_run(fmu_dir, tmp_path):
    system = loop_system("dsc")
    system.component("dsc").step = 10e-3  # the central controller at 100 Hz
    path = write_ssd(system, tmp_path / "slow.ssd")
    slow = cosim.run(path, stop_time=1.0, fmu_dir=fmu_dir)
    fast = cosim.run("dsc", stop_time=1.0, fmu_dir=fmu_dir)
    assert slow.metrics["mean_error"] != fast.metrics["mean_error"]


def test_cli_run_writes_its_files(fmu_dir, tmp_path, capsys):
    assert cli(["run", "cfc", "--friction", "high", "--stop-time", "0.5", "--set", "cfc.P=64", "--fmu-dir", str(fmu_dir), "--out", str(tmp_path)]) == 0
    assert {p.name for p in tmp_path.iterdir()} >= {"results.csv", "metrics.json", "errors.png"}
    assert json.loads((tmp_path / "metrics.json").read_text())["settings"]["overrides"] == {"cfc.P": 64}


def test_cli_unknown_set_name_fails_naming_it(fmu_dir, tmp_path, capsys):
    assert cli(["run", "dsc", "--set", "dsc.Lambda9=3", "--stop-time", "0.1", "--fmu-dir", str(fmu_dir), "--out", str(tmp_path)]) != 0
    assert "has no variable 'Lambda9'; did you mean Lambda1" in capsys.readouterr().err


def test_cli_missing_fmu_fails_naming_it(fmu_dir, tmp_path, capsys):
    system = loop_system("cfc")
    system.component("muscle2").source = "Missing.fmu"
    path = write_ssd(system, tmp_path / "broken.ssd")
    assert cli(["run", str(path), "--stop-time", "0.1", "--fmu-dir", str(fmu_dir), "--out", str(tmp_path / "out")]) != 0
    assert "component 'muscle2': FMU file 'Missing.fmu' not found" in capsys.readouterr().err


def test_cli_failing_step_writes_what_was_recorded_and_exits_non_zero(fmu_dir, tmp_path, capsys):
    out = tmp_path / "out"
    # an unstable joint-friction regularisation makes the plant refuse its first step
    code = cli(["run", "dsc", "--friction", "high", "--set", "plant.omega_eps=0.002", "--set", "plant.substeps=2", "--stop-time", "0.5", "--fmu-dir", str(fmu_dir), "--out", str(out)])
    err = capsys.readouterr().err
    assert code != 0
    assert "component 'plant': fmi2DoStep failed at t = 0 s" in err and "use substeps >= 8" in err
    assert read_csv(out / "results.csv")["time"][0] == 0.0


def test_malformed_ssd_names_file_and_element(tmp_path):
    path = write_ssd(loop_system("dsc"), tmp_path / "bad.ssd")
    text = path.read_text().replace('stepSize="0.005"', 'stepSize="fast"', 1)
    path.write_text(text)
    with pytest.raises(cosim.system.SystemError, match=r"bad.ssd, line \d+: element <ssd:FixedStepMaster>: stepSize of component 'reference'"):
        read_ssd(path)


@pytest.mark.parametrize("loop", ["cfc", "dsc"])
def test_bank_layout_gives_the_distributed_results_exactly(fmu_dir, loop):
    bank = cosim.run(loop, "high", stop_time=1.0, fmu_dir=fmu_dir, layout="bank")
    distributed = cosim.run(loop, "high", stop_time=1.0, fmu_dir=fmu_dir)
    assert np.array_equal(bank.alpha, distributed.alpha)
    v_bank = np.column_stack([bank[f"muscles.v[{i}]"] for i in range(1, 6)])
    v_distributed = np.column_stack([distributed[f"muscle{i}.v"] for i in range(1, 6)])
    assert np.array_equal(v_bank, v_distributed)
    assert bank.metrics == distributed.metrics

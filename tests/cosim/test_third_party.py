"""Other people's FMUs in loops: the Modelica Reference FMUs (tests/data/reference_fmus), alone, wired
together and inside this project's loop, against fmpy.simulate_fmu."""

from __future__ import annotations

import csv
import json
import shutil
from pathlib import Path

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.util import read_csv

import cosim
from cosim.api import load_system
from cosim.cli import main
from cosim.fmi import CosimError
from cosim.system import ComponentSpec, Connection, SystemDescription, write_ssd
from tests.reference_fmus import reference_fmus

#: model: its own communication step and stop time (the model descriptions' default experiments)
MODELS = {"VanDerPol": (0.01, 20.0), "Dahlquist": (0.1, 10.0), "BouncingBall": (0.01, 3.0), "Resource": (0.01, 1.0), "Feedthrough": (0.01, 2.0), "Stair": (0.2, 10.0)}


@pytest.fixture(scope="module")
def reference_dir() -> Path:
    return reference_fmus()


def alone(model: str) -> SystemDescription:
    return SystemDescription(model.lower(), [ComponentSpec("m", f"{model}.fmu", MODELS[model][0], {}, {})], [], None)


@pytest.mark.parametrize("algorithm", ["gauss-seidel", "jacobi"])
@pytest.mark.parametrize("model", sorted(MODELS))
def test_a_reference_fmu_alone_at_its_own_step_equals_fmpy(reference_dir, model, algorithm):
    step, stop = MODELS[model]
    ours = cosim.run(alone(model), stop_time=stop, fmu_dir=reference_dir, algorithm=algorithm)
    theirs = simulate_fmu(str(reference_dir / f"{model}.fmu"), stop_time=stop, step_size=step, output_interval=step)
    np.testing.assert_allclose(ours.time, theirs["time"], rtol=0, atol=1e-12)  # recorded at the component's step
    names = [n for n in theirs.dtype.names[1:] if theirs[n].dtype.kind in "fiub"]
    assert names and all(f"m.{n}" in ours.series for n in names)
    for name in names:  # Real, Integer, Enumeration and Boolean outputs, exactly
        np.testing.assert_array_equal(ours.series[f"m.{name}"], theirs[name].astype(float))
    assert set(ours.metrics) == {"summary"} and ours.metrics["summary"][f"m.{names[0]}"]["final"] == float(theirs[names[0]][-1])


@pytest.mark.parametrize("model", ["VanDerPol", "Dahlquist", "BouncingBall", "Stair"])
def test_a_reference_fmu_alone_reproduces_the_output_its_authors_publish(reference_dir, model):
    """``<Model>_out.csv`` of the Reference FMUs, on its own grid (the default experiment's step), to its printed digits."""
    stop = MODELS[model][1]
    ours = cosim.run(alone(model), stop_time=stop, fmu_dir=reference_dir)
    published = read_csv(str(Path(__file__).resolve().parents[1] / "data" / "reference_fmus" / model / f"{model}_out.csv"))
    np.testing.assert_allclose(ours.time, published["time"], rtol=0, atol=1e-9)
    for name in published.dtype.names[1:]:
        np.testing.assert_allclose(ours[f"m.{name}"], published[name].astype(float), rtol=1e-7, atol=1e-9)


def test_stair_ends_the_simulation_itself_and_steps_on_the_same_sample_as_fmpy(reference_dir, tmp_path):
    """Stair ends the run at t = 9 s (a completed step, fmi2Discard, fmi2Terminated): the run ends there,
    recorded, exit 0. At a 5 ms step its counter steps at t = 1, 2, ... as under fmpy, in both algorithms:
    a component without inputs cannot feed through, so its outputs are recorded as they were at t."""
    system = SystemDescription("stair", [ComponentSpec("m", "Stair.fmu", 0.005, {}, {})], [], None)
    theirs = simulate_fmu(str(reference_dir / "Stair.fmu"), stop_time=10.0, step_size=0.005, output_interval=0.005)
    for algorithm in ("gauss-seidel", "jacobi"):
        ours = cosim.run(system, stop_time=10.0, fmu_dir=reference_dir, algorithm=algorithm)
        assert ours.settings["ended"]["component"] == "m" and ours.time[-1] == pytest.approx(9.0)
        np.testing.assert_array_equal(ours["m.counter"], theirs["counter"].astype(float))
        assert ours["m.counter"][np.searchsorted(ours.time, 0.995)] == 1.0 and ours["m.counter"][np.searchsorted(ours.time, 1.0)] == 2.0
    ssd = write_ssd(SystemDescription("stair", [ComponentSpec("m", "Stair.fmu", 0.2, {}, {})], [], None), tmp_path / "stair.ssd")
    shutil.copy2(reference_dir / "Stair.fmu", tmp_path / "Stair.fmu")
    assert main(["run", str(ssd), "--stop-time", "10", "--out", str(tmp_path / "out")]) == 0


def test_strings_are_set_connected_and_recorded_beside_the_numbers(reference_dir, tmp_path):
    components = [ComponentSpec("a", "Feedthrough.fmu", 0.01, {"String_input": "hello, world"}, {}), ComponentSpec("b", "Feedthrough.fmu", 0.01, {}, {})]
    system = SystemDescription("strings", components, [Connection("a", "String_output", "b", "String_input")], None)
    result = cosim.run(system, stop_time=0.1, fmu_dir=reference_dir)
    assert set(result.strings["a.String_output"]) == {"hello, world"}
    assert result.strings["b.String_output"][1:] == ["hello, world"] * 10  # from b's first step on
    assert "a.Boolean_output" in result.series and "a.Enumeration_output" in result.series
    result.save(tmp_path)
    with open(tmp_path / "strings.csv", newline="") as f:  # a side file: fmpy's read_csv reads numbers only
        rows = list(csv.DictReader(f))
    assert list(rows[0]) == ["time", "a.String_output", "b.String_output"] and rows[3]["a.String_output"] == "hello, world"
    assert [float(r["time"]) for r in rows] == pytest.approx(list(result.time))


@pytest.mark.parametrize("model", sorted(MODELS))
def test_cosim_run_runs_each_reference_fmu_from_an_ssd_at_its_own_step(reference_dir, tmp_path, model):
    step, stop = MODELS[model]
    ssd = write_ssd(alone(model), tmp_path / f"{model}.ssd")
    shutil.copy2(reference_dir / f"{model}.fmu", tmp_path / f"{model}.fmu")
    assert main(["run", str(ssd), "--stop-time", repr(stop), "--out", str(tmp_path / "out")]) == 0
    theirs = simulate_fmu(str(reference_dir / f"{model}.fmu"), stop_time=stop, step_size=step, output_interval=step)
    ours = read_csv(str(tmp_path / "out" / "results.csv"))
    name = next(n for n in theirs.dtype.names[1:] if theirs[n].dtype.kind in "fiub")
    np.testing.assert_array_equal(ours[f"m.{name}"], theirs[name].astype(float))


def test_cosim_run_of_a_handwritten_ssd_writes_csv_summary_and_figure(reference_dir, tmp_path):
    ssd = tmp_path / "vdp.ssd"
    write_ssd(alone("VanDerPol"), ssd)
    shutil.copy2(reference_dir / "VanDerPol.fmu", tmp_path / "VanDerPol.fmu")
    assert main(["run", str(ssd), "--stop-time", "20", "--out", str(tmp_path / "out")]) == 0
    csv = read_csv(str(tmp_path / "out" / "results.csv"))
    assert csv["time"][1] == pytest.approx(0.01)  # the component's own 10 ms step
    summary = json.loads((tmp_path / "out" / "metrics.json").read_text())["summary"]
    assert summary["m.x0"]["max"] == pytest.approx(2.0278, abs=1e-4)
    assert (tmp_path / "out" / "outputs.png").stat().st_size > 5000
    assert main(["run", str(ssd), "--stop-time", "1", "--record-interval", "0.05", "--out", str(tmp_path / "coarse")]) == 0
    assert read_csv(str(tmp_path / "coarse" / "results.csv"))["time"][1] == pytest.approx(0.05)
    assert main(["run", str(ssd), "--stop-time", "1", "--record-interval", "0.015", "--out", str(tmp_path / "bad")]) == 1


def test_reals_integers_and_booleans_connect_through_two_feedthroughs(reference_dir):
    step = 0.01
    components = [
        ComponentSpec("vdp", "VanDerPol.fmu", step, {}, {}),
        ComponentSpec("ft1", "Feedthrough.fmu", step, {"Int32_input": 7, "Boolean_input": True, "Enumeration_input": 2, "String_input": "hello"}, {}),
        ComponentSpec("ft2", "Feedthrough.fmu", step, {}, {}),
    ]
    connections = [
        Connection("vdp", "x0", "ft1", "Float64_continuous_input"),
        Connection("ft1", "Float64_continuous_output", "ft2", "Float64_continuous_input"),
        Connection("ft1", "Int32_output", "ft2", "Int32_input"),
        Connection("ft1", "Boolean_output", "ft2", "Boolean_input"),
        Connection("ft1", "Enumeration_output", "ft2", "Enumeration_input"),
    ]
    result = cosim.run(SystemDescription("chain", components, connections, None), stop_time=1.0, fmu_dir=reference_dir)
    # direct feedthrough, in order, at every recorded time, the stop time too (the inputs set and the outputs read after the last step)
    np.testing.assert_array_equal(result["ft2.Float64_continuous_output"], result["vdp.x0"])
    assert set(result["ft2.Int32_output"]) == {7.0} and set(result["ft2.Boolean_output"]) == {1.0} and set(result["ft2.Enumeration_output"]) == {2.0}


def test_a_connection_of_two_types_is_refused_naming_it(reference_dir):
    def chain(*connection) -> SystemDescription:
        components = [ComponentSpec("vdp", "VanDerPol.fmu", 0.01, {}, {}), ComponentSpec("ft", "Feedthrough.fmu", 0.01, {}, {})]
        return SystemDescription("bad", components, [Connection(*connection)], None)

    with pytest.raises(CosimError, match=r"vdp.x0 is Real and ft.Int32_input is Integer; a connection joins variables of one kind"):
        cosim.run(chain("vdp", "x0", "ft", "Int32_input"), stop_time=0.1, fmu_dir=reference_dir)


def test_a_feedthrough_inside_this_projects_loop_reproduces_its_run(reference_dir, fmu_dir, tmp_path):
    """reference.alpha_d[2] -> Feedthrough -> dsc.alpha_d[2], at the controller's step: the same run."""
    for fmu in list(Path(fmu_dir).glob("*.fmu")) + [reference_dir / "Feedthrough.fmu"]:
        shutil.copy2(fmu, tmp_path / fmu.name)
    system = load_system("dsc", layout="bank")
    plain = cosim.run(system, stop_time=1.0, fmu_dir=tmp_path)
    rewired = [c for c in system.connections if not (c.start_element == "reference" and c.start_connector == "alpha_d[2]" and c.end_element == "dsc")]
    rewired += [Connection("reference", "alpha_d[2]", "ft", "Float64_continuous_input"), Connection("ft", "Float64_continuous_output", "dsc", "alpha_d[2]")]
    mixed = SystemDescription("dsc_ft", [*system.components, ComponentSpec("ft", "Feedthrough.fmu", 0.005, {}, {})], rewired, None)
    result = cosim.run(mixed, stop_time=1.0, fmu_dir=tmp_path)
    np.testing.assert_array_equal(result.alpha, plain.alpha)
    assert result.metrics["mean_error"] == plain.metrics["mean_error"]

"""FMI 3.0 Co-Simulation FMUs in this master: the Modelica Reference FMUs built for FMI 3.0
(tests/data/reference_fmus, ``-DFMI_VERSION=3``), alone against fmpy.simulate_fmu, wired together,
mixed with FMI 2.0 ones, in SSP archives and in FMU Container; and what the master refuses."""

from __future__ import annotations

import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

import cosim
from cosim.fmi import CosimError
from cosim.system import ComponentSpec, Connection, SystemDescription, write_ssd
from tests.reference_fmus import reference_fmus

#: model: its communication step and stop time (the default experiments'; Roberts' stiff DAE on a short stretch)
MODELS = {"VanDerPol": (0.01, 20.0), "Dahlquist": (0.1, 10.0), "BouncingBall": (0.01, 3.0), "Resource": (0.01, 1.0), "Feedthrough": (0.01, 2.0), "Stair": (0.2, 10.0), "Roberts": (0.005, 0.5)}


@pytest.fixture(scope="module")
def fmi3_dir() -> Path:
    return reference_fmus(3)


@pytest.fixture(scope="module")
def fmi2_dir() -> Path:
    return reference_fmus(2)


def alone(model: str, step: float | None = None) -> SystemDescription:
    return SystemDescription(model.lower(), [ComponentSpec("m", f"{model}.fmu", step or MODELS[model][0], {}, {})], [], None)


def test_the_reference_fmus_are_fmi_3_co_simulation(fmi3_dir):
    for model in MODELS:
        md = read_model_description(str(fmi3_dir / f"{model}.fmu"))
        assert md.fmiVersion == "3.0" and md.coSimulation is not None


@pytest.mark.parametrize("algorithm", ["gauss-seidel", "jacobi"])
@pytest.mark.parametrize("model", sorted(MODELS))
def test_an_fmi3_reference_fmu_alone_equals_fmpy(fmi3_dir, model, algorithm):
    step, stop = MODELS[model]
    ours = cosim.run(alone(model), stop_time=stop, fmu_dir=fmi3_dir, algorithm=algorithm)
    theirs = simulate_fmu(str(fmi3_dir / f"{model}.fmu"), start_time=0.0, stop_time=stop, step_size=step, output_interval=step)
    ended = ours.settings.get("ended")
    n = len(ours.time)
    np.testing.assert_allclose(ours.time, theirs["time"][:n], rtol=0, atol=1e-12)
    assert ended is not None or n == len(theirs)
    names = [n for n in theirs.dtype.names[1:] if theirs[n].dtype.kind in "fiub" and not theirs[n].shape[1:]]
    assert names and all(f"m.{n}" in ours.series for n in names)
    for name in names:  # Float64, Float32, the integer types, Enumeration and Boolean outputs, exactly
        if model == "Roberts":
            # its 1 us internal Euler steps are counted from the communication step size, which FMPy takes as the
            # difference of two rounded times (this master: the step itself): one substep more or fewer at 6 of 100 steps
            np.testing.assert_allclose(ours.series[f"m.{name}"], theirs[name][:n], rtol=0, atol=1e-7)  # one 1 us step at rates below 0.1 /s
        else:
            np.testing.assert_array_equal(ours.series[f"m.{name}"], theirs[name][:n].astype(float))


def test_stair_in_fmi3_ends_the_simulation_like_fmi2(fmi2_dir, fmi3_dir):
    """Stair's step at t = 9 s returns terminateSimulation (FMI 3.0), fmi2Terminated (FMI 2.0): both runs end there alike."""
    system = SystemDescription("stair", [ComponentSpec("m", "Stair.fmu", 0.005, {}, {})], [], None)
    two = cosim.run(system, stop_time=10.0, fmu_dir=fmi2_dir)
    three = cosim.run(system, stop_time=10.0, fmu_dir=fmi3_dir)
    assert three.settings["ended"]["component"] == "m" and three.time[-1] == pytest.approx(9.0)
    np.testing.assert_array_equal(three["m.counter"], two["m.counter"])


def feedthrough_chain(vdp: str, ft: str, fmu_dir: Path, algorithm: str = "gauss-seidel"):
    components = [ComponentSpec("vdp", vdp, 0.01, {}, {}), ComponentSpec("ft", ft, 0.01, {}, {})]
    system = SystemDescription("chain", components, [Connection("vdp", "x0", "ft", "Float64_continuous_input")], None)
    return cosim.run(system, stop_time=2.0, fmu_dir=fmu_dir, algorithm=algorithm)


@pytest.mark.parametrize("version", [2, 3])
def test_the_last_row_of_a_feedthrough_is_consistent_with_the_others(version):
    """VanDerPol feeding Feedthrough (Gauss-Seidel): the feedthrough's output equals its input at every recorded
    time, the stop time too (the inputs set and the outputs read after the last step; 0.3341 then, not 0.3521)."""
    result = feedthrough_chain("VanDerPol.fmu", "Feedthrough.fmu", reference_fmus(version))
    assert result.time[-1] == pytest.approx(2.0)
    np.testing.assert_array_equal(result["ft.Float64_continuous_output"], result["vdp.x0"])
    assert result["vdp.x0"][-1] != result["vdp.x0"][-2]
    jacobi = feedthrough_chain("VanDerPol.fmu", "Feedthrough.fmu", reference_fmus(version), "jacobi")
    np.testing.assert_array_equal(jacobi["ft.Float64_continuous_output"][1:], jacobi["vdp.x0"][:-1])  # Jacobi: one step behind, every row alike


def test_fmi2_and_fmi3_fmus_mix_in_one_loop_and_equal_the_fmi2_loop(fmi2_dir, fmi3_dir, tmp_path):
    """FMI 2.0 VanDerPol -> FMI 3.0 Feedthrough -> FMI 2.0 Feedthrough, floats, integers, Booleans and an
    enumeration across the versions: the same numbers as the all-FMI 2.0 chain."""
    shutil.copy2(fmi2_dir / "VanDerPol.fmu", tmp_path / "VanDerPol2.fmu")
    shutil.copy2(fmi2_dir / "Feedthrough.fmu", tmp_path / "Feedthrough2.fmu")
    shutil.copy2(fmi3_dir / "Feedthrough.fmu", tmp_path / "Feedthrough3.fmu")

    def chain(middle: str):
        three = middle == "Feedthrough3.fmu"
        parameters = {"Int32_input": 7, "Boolean_input": True, "Enumeration_input": 2}
        components = [ComponentSpec("vdp", "VanDerPol2.fmu", 0.01, {}, {}), ComponentSpec("ft1", middle, 0.01, parameters, {}), ComponentSpec("ft2", "Feedthrough2.fmu", 0.01, {}, {})]
        floats = "Float64_continuous"
        connections = [
            Connection("vdp", "x0", "ft1", f"{floats}_input"),
            Connection("ft1", f"{floats}_output", "ft2", f"{floats}_input"),
            Connection("ft1", "Int32_output", "ft2", "Int32_input"),
            Connection("ft1", "Boolean_output", "ft2", "Boolean_input"),
            Connection("ft1", "Enumeration_output", "ft2", "Enumeration_input"),
        ]
        assert three == read_model_description(str(tmp_path / middle)).fmiVersion.startswith("3")
        return cosim.run(SystemDescription("mixed", components, connections, None), stop_time=1.0, fmu_dir=tmp_path)

    mixed, plain = chain("Feedthrough3.fmu"), chain("Feedthrough2.fmu")
    for name in ("vdp.x0", "ft1.Float64_continuous_output", "ft2.Float64_continuous_output", "ft2.Int32_output", "ft2.Boolean_output", "ft2.Enumeration_output"):
        np.testing.assert_array_equal(mixed[name], plain[name])
    np.testing.assert_array_equal(mixed["ft2.Float64_continuous_output"], mixed["vdp.x0"])
    assert set(mixed["ft2.Int32_output"]) == {7.0} and set(mixed["ft2.Boolean_output"]) == {1.0} and set(mixed["ft2.Enumeration_output"]) == {2.0}


def test_every_fmi3_type_is_set_and_recorded(fmi3_dir):
    """Feedthrough's inputs of every FMI 3.0 base type the master carries, set as parameters, come back as its outputs."""
    given = {"Float32_continuous_input": 0.25, "Float64_continuous_input": 1.5, "Int8_input": -128, "UInt8_input": 255, "Int16_input": -300, "UInt16_input": 65535, "Int32_input": -7, "UInt32_input": 4000000000,
             "Int64_input": -(2**40), "UInt64_input": 2**50, "Boolean_input": "true", "Enumeration_input": 2, "String_input": "drei"}  # fmt: skip
    result = cosim.run(SystemDescription("types", [ComponentSpec("ft", "Feedthrough.fmu", 0.01, given, {})], [], None), stop_time=0.05, fmu_dir=fmi3_dir)
    for name, value in given.items():
        output = name.replace("_input", "_output")
        if name == "String_input":
            assert set(result.strings[f"ft.{output}"]) == {"drei"}
        else:
            assert set(result[f"ft.{output}"]) == {1.0 if value == "true" else float(value)}, name
    assert "ft.Binary_output" not in result.series  # Binary is not carried


@pytest.mark.parametrize(
    ("parameters", "message"),
    [
        ({"UInt8_input": 256}, r"ft.UInt8_input is a UInt8 \(0 to 255\), got 256"),
        ({"Int8_input": 1.5}, r"ft.Int8_input is an Int8, got 1.5"),
        ({"Boolean_input": "maybe"}, r"ft.Boolean_input is a Boolean"),
        ({"Binary_input": "00"}, r"parameter ft.Binary_input is a Binary; this master carries Float64, Float32, Int8, .* String variables of FMI 3.0"),
    ],
)
def test_a_value_an_fmi3_type_cannot_hold_is_refused_naming_it(fmi3_dir, parameters, message):
    with pytest.raises(CosimError, match=message):
        cosim.run(SystemDescription("bad", [ComponentSpec("ft", "Feedthrough.fmu", 0.01, parameters, {})], [], None), stop_time=0.05, fmu_dir=fmi3_dir)


def test_what_the_master_does_not_run_is_refused_at_load_in_one_line(fmi3_dir):
    with pytest.raises(CosimError, match=r"Clocks.fmu: an FMI 3.0 FMU for Scheduled Execution only; this master runs Co-Simulation FMUs") as error:
        cosim.run(SystemDescription("clocks", [ComponentSpec("m", "Clocks.fmu", 0.1, {}, {})], [], None), stop_time=1.0, fmu_dir=fmi3_dir)
    assert "\n" not in str(error.value)
    from cosim.master import Master

    space = SystemDescription("space", [ComponentSpec("m", "StateSpace.fmu", 0.1, {}, {})], [], None)
    with Master(space, fmi3_dir) as master, pytest.raises(CosimError, match=r"output m.y is an array variable; this master carries scalar variables"):
        master.run(1.0, record=["m.y"])
    assert cosim.run(space, stop_time=1.0, fmu_dir=fmi3_dir).series == {}  # every output an array: nothing to record by default


def test_an_ssp_archive_of_fmi3_fmus_runs_like_its_fmus(fmi3_dir, tmp_path):
    from cosim.ssp import export_ssp

    components = [ComponentSpec("vdp", "VanDerPol.fmu", 0.01, {"mu": 1.5}, {}), ComponentSpec("ft", "Feedthrough.fmu", 0.01, {}, {})]
    system = SystemDescription("vdp_ft", components, [Connection("vdp", "x0", "ft", "Float64_continuous_input")], None)
    archive = export_ssp(system, tmp_path / "vdp_ft.ssp", fmi3_dir)
    with zipfile.ZipFile(archive) as z:
        assert {"SystemStructure.ssd", "resources/VanDerPol.fmu", "resources/Feedthrough.fmu"} <= set(z.namelist())
    ours = cosim.run(archive, stop_time=2.0)
    direct = cosim.run(system, stop_time=2.0, fmu_dir=fmi3_dir)
    np.testing.assert_array_equal(ours["ft.Float64_continuous_output"], direct["ft.Float64_continuous_output"])
    assert ours["vdp.x0"][-1] != cosim.run(alone("VanDerPol"), stop_time=2.0, fmu_dir=fmi3_dir)["m.x0"][-1]  # mu = 1.5 was applied


def test_fmu_container_of_fmi3_fmus(fmi3_dir, tmp_path):
    """FMU Container (fmu-manipulation-toolbox) builds an FMI 3.0 container of FMI 3.0 FMUs from the master's SSD; it runs like this master's Jacobi."""
    beside = Path(sys.executable).parent / "fmucontainer"
    tool = str(beside) if beside.exists() else shutil.which("fmucontainer")
    assert tool is not None, "FMU Container (fmu-manipulation-toolbox) is in the test extra"
    for model in ("VanDerPol", "Feedthrough"):
        shutil.copy2(fmi3_dir / f"{model}.fmu", tmp_path / f"{model}.fmu")
    components = [ComponentSpec("vdp", "VanDerPol.fmu", 0.01, {}, {}), ComponentSpec("ft", "Feedthrough.fmu", 0.01, {}, {})]
    system = SystemDescription("chain3", components, [Connection("vdp", "x0", "ft", "Float64_continuous_input")], None)
    from cosim.ssp import export_ssp

    export_ssp(system, tmp_path / "chain3.ssp", tmp_path)
    done = subprocess.run([tool, "-container", "chain3.ssp:0.01", "-fmi", "3", "-auto-local"], cwd=tmp_path, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stdout[-2000:] + done.stderr[-2000:]
    container = tmp_path / "chain3.fmu"
    assert read_model_description(str(container)).fmiVersion == "3.0"
    theirs = simulate_fmu(str(container), stop_time=1.0, step_size=0.01, output_interval=0.01)
    ours = cosim.run(system, stop_time=1.0, fmu_dir=tmp_path, algorithm="jacobi")
    assert theirs.dtype.names == ("time", "vanderpol.x0")  # what the container exposes: the outputs not linked inside it, named by FMU
    np.testing.assert_array_equal(ours["vdp.x0"], theirs["vanderpol.x0"])


def test_an_ssd_written_for_fmi3_fmus_runs_from_cosim_run(fmi3_dir, tmp_path):
    from fmpy.util import read_csv

    from cosim.cli import main

    ssd = write_ssd(alone("VanDerPol"), tmp_path / "vdp.ssd")
    shutil.copy2(fmi3_dir / "VanDerPol.fmu", tmp_path / "VanDerPol.fmu")
    assert main(["run", str(ssd), "--stop-time", "1", "--out", str(tmp_path / "out")]) == 0
    theirs = simulate_fmu(str(fmi3_dir / "VanDerPol.fmu"), stop_time=1.0, step_size=0.01, output_interval=0.01)
    np.testing.assert_array_equal(read_csv(str(tmp_path / "out" / "results.csv"))["m.x0"], theirs["x0"])


def test_a_checkpoint_of_fmi3_fmus_resumes_to_the_same_end(fmi3_dir, tmp_path):
    """The FMU state of FMI 3.0 FMUs (fmi3SerializeFMUState) in the master's checkpoint: resumed from 1 s, the run ends where the whole one does."""
    components = [ComponentSpec("vdp", "VanDerPol.fmu", 0.01, {}, {}), ComponentSpec("ft", "Feedthrough.fmu", 0.01, {}, {})]
    system = SystemDescription("chain", components, [Connection("vdp", "x0", "ft", "Float64_continuous_input")], None)
    checkpoint = tmp_path / "run.ckpt"
    whole = cosim.run(system, stop_time=2.0, fmu_dir=fmi3_dir)
    cosim.run(system, stop_time=2.0, fmu_dir=fmi3_dir, checkpoint=checkpoint, checkpoint_every=1.0)  # written at 1 s (the FMUs keep their stop time in their state)
    resumed = cosim.run(system, stop_time=2.0, fmu_dir=fmi3_dir, resume=checkpoint)
    np.testing.assert_array_equal(resumed["ft.Float64_continuous_output"], whole["ft.Float64_continuous_output"])
    np.testing.assert_array_equal(resumed.time, whole.time)

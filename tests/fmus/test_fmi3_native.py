"""The native FMUs as FMI 3.0 Co-Simulation FMUs (cosim build --native --fmi 3): valid, run by FMPy alone,
stepping bit for bit like their FMI 2.0 builds, their state saved and serialised, their refusals and their
messages, and the C host's FMI 3.0 variant running the native Plant with no Python."""

from __future__ import annotations

import math
import subprocess
import zipfile
from ctypes import byref
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi3 import FMU3Slave, fmi3Boolean, fmi3Float64, fmi3ValueReference
from fmpy.validation import validate_fmu

from cosim.cli import main
from cosim.fmucache import project_fmu_dir
from fmus.native import NATIVE_FMUS, TIME
from tests.fmus.cross import drive

HOST_SOURCE = Path(__file__).parent / "host" / "fmi_host.c"
TYPES = {"Real": "Float64", "Integer": "Int32"}


@pytest.fixture(scope="module")
def fmi3_dirs() -> dict[str, Path]:
    """The project's native FMUs as FMI 3.0 FMUs, for the paper rig and the arm."""
    return {rig: project_fmu_dir(rig=rig, native=True, fmi_version=3) for rig in ("paper", "arm")}


@pytest.fixture(scope="module")
def fmi2_dir() -> Path:
    return project_fmu_dir(native=True)


class Slave3:
    """An instantiated FMPy ``FMU3Slave`` whose log messages are kept in :attr:`messages`."""

    def __init__(self, fmu: Path, unzip_dir: str, instance_name: str = "instance") -> None:
        self.md = read_model_description(fmu)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.messages: list[str] = []
        self.slave = FMU3Slave(guid=self.md.guid, unzipDirectory=unzip_dir, modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=instance_name)
        self.slave.instantiate(loggingOn=True, logMessage=lambda environment, status, category, message: self.messages.append(message.decode()))

    def log_text(self) -> str:
        return "\n".join(self.messages)

    def do_step(self, t: float, h: float) -> tuple[int, bool, float]:
        """fmi3DoStep called directly (FMPy's raises on a discard before its flags can be read): the status,
        terminateSimulation and lastSuccessfulTime; asserts that no event is signalled and no step returns early."""
        event, terminate, early, last = fmi3Boolean(), fmi3Boolean(), fmi3Boolean(), fmi3Float64()
        status = self.slave.dll.fmi3DoStep(self.slave.component, fmi3Float64(t), fmi3Float64(h), fmi3Boolean(True), byref(event), byref(terminate), byref(early), byref(last))
        assert not event.value and not early.value
        return status, terminate.value, last.value


@pytest.fixture
def open_slave3(tmp_path):
    """Factory: ``open_slave3(fmu)`` gives an instantiated :class:`Slave3`, freed at teardown."""
    opened: list[Slave3] = []

    def factory(fmu: Path, instance_name: str = "instance") -> Slave3:
        s = Slave3(fmu, extract(fmu, unzipdir=tmp_path / f"{fmu.stem}-{len(opened)}"), instance_name)
        opened.append(s)
        return s

    yield factory
    for s in opened:
        try:
            s.slave.terminate()
        except FMICallException:
            pass
        s.slave.freeInstance()


def _dependencies(unknown) -> tuple[int, list[int] | None]:
    """An output's or initial unknown's value reference and those it depends on (None: on all)."""
    return unknown.variable.valueReference, None if unknown.dependencies is None else [v.valueReference for v in unknown.dependencies]


@pytest.mark.parametrize("rig", ["paper", "arm"])
@pytest.mark.parametrize("name", NATIVE_FMUS)
def test_every_fmi3_native_fmu_validates_with_the_fmi2_builds_variables(fmi3_dirs, rig, name):
    fmu = fmi3_dirs[rig] / f"{name}.fmu"
    assert validate_fmu(str(fmu)) == []
    md = read_model_description(fmu)
    fmi2 = read_model_description(project_fmu_dir(rig=rig, native=True) / f"{name}.fmu")
    assert md.fmiVersion == "3.0" and md.guid != fmi2.guid
    *variables, time = md.modelVariables
    assert [(v.name, v.valueReference, v.causality, v.variability, v.type, v.unit, v.start) for v in variables] == [
        (v.name, v.valueReference, v.causality, v.variability, TYPES[v.type], v.unit, v.start) for v in fmi2.modelVariables
    ]
    assert (time.name, time.valueReference, time.causality, time.type, time.unit) == (TIME, len(variables), "independent", "Float64", "s")
    for fmi3_unknowns, fmi2_unknowns in ((md.outputs, fmi2.outputs), (md.initialUnknowns, fmi2.initialUnknowns)):
        assert [_dependencies(u) for u in fmi3_unknowns] == [_dependencies(u) for u in fmi2_unknowns]
    cs = md.coSimulation
    assert cs.canGetAndSetFMUstate and cs.canSerializeFMUstate and not cs.providesIntermediateUpdate and not cs.hasEventMode and not cs.mightReturnEarlyFromDoStep
    with zipfile.ZipFile(fmu) as archive:
        names = set(archive.namelist())
    assert {f"binaries/x86_64-linux/{name}.so", "sources/msk_fmi3.c", "sources/msk_fmu.c", "sources/buildDescription.xml"} <= names
    assert not any(n.startswith("binaries/linux64") or n == "sources/msk_fmi2.c" for n in names)
    assert [set(c.sourceFileSets[0].sourceFiles) for c in md.buildConfigurations] == [{n.split("/")[1] for n in names if n.startswith("sources/") and n.endswith(".c")}]


@pytest.mark.parametrize("name", NATIVE_FMUS)
def test_fmpy_simulates_each_fmi3_native_fmu_alone_like_its_fmi2_build(fmi3_dirs, fmi2_dir, name):
    """``fmpy.simulate_fmu`` runs each from its start values; every output equals the FMI 2.0 build's run."""
    fmi3 = simulate_fmu(str(fmi3_dirs["paper"] / f"{name}.fmu"), stop_time=0.2, output_interval=1e-3)
    fmi2 = simulate_fmu(str(fmi2_dir / f"{name}.fmu"), stop_time=0.2, output_interval=1e-3)
    assert fmi3.dtype.names == fmi2.dtype.names and len(fmi3) == 201
    for column in fmi3.dtype.names:
        np.testing.assert_array_equal(fmi3[column], fmi2[column], err_msg=column)


PARAMETERS = {"Plant": {"noise_force": 0.1, "noise_omega": 0.01}, "DSC": {"Lambda1": 20.0}, "DSCMuscles": {"mu1": 0.02}}


@pytest.mark.parametrize("name", sorted(PARAMETERS))
def test_an_fmi3_native_fmu_steps_bit_for_bit_like_its_fmi2_build(fmi3_dirs, fmi2_dir, open_slave, open_slave3, name):
    """The Plant, the central DSC and the muscles' DSC under the same moving inputs and parameters,
    driven by FMPy's FMU2Slave and FMU3Slave: every output, at every one of 400 steps, equal to the bit."""
    two, three = open_slave(name, folder=fmi2_dir), open_slave3(fmi3_dirs["paper"] / f"{name}.fmu")
    reals = [v for v in two.md.modelVariables if v.causality == "output" and v.type == "Real"]
    integers = [v.valueReference for v in two.md.modelVariables if v.causality == "output" and v.type == "Integer"]
    vr = [v.valueReference for v in reals]
    two.initialize(PARAMETERS[name])
    three.slave.enterInitializationMode(startTime=0.0)
    three.slave.setFloat64([three.vr[k] for k in PARAMETERS[name]], list(PARAMETERS[name].values()))
    three.slave.exitInitializationMode()
    rows2, rows3 = [], []
    for k in range(400):
        inputs = drive(name, two.md, k)
        two.set(inputs)
        three.slave.setFloat64([three.vr[n] for n in inputs], list(inputs.values()))
        two.slave.doStep(k * 1e-3, 1e-3)
        assert three.slave.doStep(k * 1e-3, 1e-3) == (False, False, False, k * 1e-3 + 1e-3)
        rows2.append(two.slave.getReal(vr) + two.slave.getInteger(integers))
        rows3.append(three.slave.getFloat64(vr) + three.slave.getInt32(integers))
    assert rows3 == rows2
    moved = np.ptp(np.array(rows3, dtype=float), axis=0)
    assert (moved > 1e-6).sum() >= len(reals) // 2, f"the inputs moved too few outputs of {name}: {dict(zip([v.name for v in reals], moved))}"
    assert three.slave.getFloat64([three.vr[TIME]]) == [0.4]


def _stepped(s: Slave3, steps: int, start: int) -> list[float]:
    for k in range(start, start + steps):
        s.slave.setFloat64([s.vr["v[1]"], s.vr["v[3]"]], [1.0 + 0.5 * math.sin(k * 1e-2), 0.2])
        s.slave.doStep(k * 1e-3, 1e-3)
    return s.slave.getFloat64([s.vr[n] for n in [f"alpha[{k}]" for k in range(1, 5)] + [f"f[{i}]" for i in range(1, 6)] + ["voltage_noise", "f_m[2]", TIME]])


def test_an_fmi3_plants_state_saved_serialised_and_restored_continues_identically(fmi3_dirs, fmi2_dir, open_slave, open_slave3):
    fmu = fmi3_dirs["paper"] / "Plant.fmu"
    s = open_slave3(fmu)
    s.slave.enterInitializationMode(startTime=0.0)
    s.slave.setFloat64([s.vr["noise_force"]], [0.1])
    s.slave.setInt32([s.vr["noise_seed"]], [3])
    s.slave.exitInitializationMode()
    _stepped(s, 200, 0)
    state = s.slave.getFMUState()
    first = _stepped(s, 150, 200)
    assert first[-1] == pytest.approx(0.35, abs=1e-12) and first[-2] != 0.0  # the time, and the noisy force measured
    s.slave.setFMUState(state)
    assert _stepped(s, 150, 200) == first
    data = s.slave.serializeFMUState(state)
    s.slave.freeFMUState(state)
    other = open_slave3(fmu, "other")  # instantiated, never initialised
    restored = other.slave.deserializeFMUState(data)
    other.slave.setFMUState(restored)
    other.slave.freeFMUState(restored)
    assert _stepped(other, 150, 200) == first
    with pytest.raises(FMICallException):
        other.slave.deserializeFMUState(bytes(len(data)))
    assert "not a state of this FMU (another FMU's or another rig's)" in other.log_text()
    two = open_slave("Plant", folder=fmi2_dir)  # the FMI 2.0 build's state: the same record, another token
    two.initialize()
    fmi2_state = two.slave.serializeFMUstate(two.slave.getFMUstate())
    assert len(fmi2_state) == len(data)
    with pytest.raises(FMICallException):
        other.slave.deserializeFMUState(fmi2_state)


def test_a_refused_fmi3_step_is_a_discard_that_terminates_naming_the_input(fmi3_dirs, open_slave3):
    s = open_slave3(fmi3_dirs["paper"] / "Plant.fmu")
    s.slave.enterInitializationMode(startTime=0.0)
    s.slave.exitInitializationMode()
    assert s.do_step(0.0, 1e-3) == (0, False, 1e-3)
    s.slave.setFloat64([s.vr["v[2]"]], [float("nan")])
    assert s.do_step(1e-3, 1e-3) == (2, True, 1e-3)  # fmi3Discard, terminateSimulation, nothing of the step done
    assert "instance: step at t = 0.001 s refused: non-finite voltage input v[2] = nan" in s.messages
    s.slave.setFloat64([s.vr["v[2]"]], [1.0])
    assert s.do_step(1e-3, 1e-3) == (3, True, 1e-3)  # fmi3Error: the instance has failed
    assert s.messages[-1] == "fmi3DoStep called after a failure"


def test_a_bad_parameter_is_fmi3error_naming_it(fmi3_dirs, open_slave3):
    s = open_slave3(fmi3_dirs["paper"] / "Plant.fmu")
    s.slave.enterInitializationMode(startTime=0.0)
    s.slave.setFloat64([s.vr["K"]], [-1.0])
    with pytest.raises(FMICallException) as raised:
        s.slave.exitInitializationMode()
    assert raised.value.status == 3  # fmi3Error
    assert "K must be > 0 N/m, got -1" in s.log_text()
    with pytest.raises(FMICallException):
        s.slave.setFloat64([s.vr["alpha[1]"]], [1.0])
    assert s.messages[-1] == "alpha[1] is an output: only inputs and parameters can be set"
    with pytest.raises(FMICallException):
        s.slave.getInt32([s.vr["K"]])
    assert s.messages[-1] == "K is Float64, not Int32"


def test_what_an_fmi3_native_fmu_does_not_do_is_fmi3error_naming_the_function(fmi3_dirs, open_slave3, tmp_path):
    fmu = fmi3_dirs["paper"] / "DSCMuscle.fmu"
    s = open_slave3(fmu)
    for call, message in [
        (s.slave.enterEventMode, "fmi3EnterEventMode: this FMU has no event mode (hasEventMode is false)"),
        (s.slave.enterStepMode, "fmi3EnterStepMode: this FMU has no event mode (hasEventMode is false): it is in step mode from the end of initialisation on"),
        (lambda: s.slave.fmi3SetTime(s.slave.component, 0.0), "fmi3SetTime: this FMU implements Co-Simulation only"),
        (lambda: s.slave.getOutputDerivatives([s.vr["v"]], [1]), "fmi3GetOutputDerivatives: output derivatives are not provided (maxOutputDerivativeOrder is 0)"),
        (lambda: s.slave.fmi3GetShiftDecimal(s.slave.component, (fmi3ValueReference * 1)(0), 1, (fmi3Float64 * 1)()), "fmi3GetShiftDecimal: this FMU has no clocks"),
        (s.slave.enterConfigurationMode, "fmi3EnterConfigurationMode: this FMU has no structural parameters"),
        (lambda: s.slave.getFloat32([s.vr["v"]]), "this FMU has no Float32 variables"),
        (lambda: s.slave.getFloat64([s.vr["v"]], nValues=2), "2 values for 1 value references: every variable of this FMU is a scalar"),
        (lambda: s.slave.setFloat64([s.vr[TIME]], [1.0]), "time is the independent variable: it cannot be set"),
    ]:
        with pytest.raises(FMICallException) as raised:
            call()
        assert raised.value.status == 3 and s.messages[-1] == message
    assert s.slave.getBoolean([]) == [] and s.slave.getString([]) == []  # no variables of none of the types: fmi3OK
    unzipped = extract(fmu, unzipdir=tmp_path / "refused")
    token = read_model_description(fmu).guid
    assert _refused(unzipped, token, eventModeUsed=True) == ["this FMU has no event mode (hasEventMode is false): instantiate it with eventModeUsed = false"]
    assert _refused(unzipped, "{wrong}") == [f"instantiationToken {{wrong}} does not match this FMU's {token}"]


def _refused(unzipped: str, token: str, **options) -> list[str]:
    """The messages of an instantiation of the DSCMuscle FMU that must fail (with ``token`` and FMPy's ``options``)."""
    messages: list[str] = []
    f = FMU3Slave(guid=token, unzipDirectory=unzipped, modelIdentifier="DSCMuscle", instanceName="refused")
    try:
        with pytest.raises(Exception, match="Failed to instantiate FMU"):
            f.instantiate(logMessage=lambda environment, status, category, text: messages.append(text.decode()), **options)
    finally:
        f.freeLibrary()
    return messages


@pytest.fixture(scope="module")
def fmi_host(tmp_path_factory) -> Path:
    exe = tmp_path_factory.mktemp("fmi-host") / "fmi_host"
    subprocess.run(["cc", "-O2", "-Wall", "-Werror", str(HOST_SOURCE), "-o", str(exe), "-ldl"], check=True)
    return exe


@pytest.mark.parametrize("name", NATIVE_FMUS)
def test_the_c_hosts_fmi3_variant_runs_each_native_fmu_like_fmpy_with_no_python(fmi3_dirs, fmi_host, open_slave3, tmp_path, name):
    """The C host (tests/fmus/host/fmi_host.c) in an environment that names no Python, stepping each FMI 3.0 native
    FMU at its own step under 300 rows of moving inputs (the Plant: voltages of 0.5 to 2.5 V): every Float64 output
    equal to FMPy's FMU3Slave run, no libpython mapped, MuJoCo (where the FMU carries it) from its own binaries."""
    fmu = fmi3_dirs["paper"] / f"{name}.fmu"
    md = read_model_description(fmu)
    step, steps = float(md.defaultExperiment.stepSize), 300
    inputs = [v for v in md.modelVariables if v.causality == "input"]
    outputs = [v for v in md.modelVariables if v.causality == "output" and v.type == "Float64"] + [v for v in md.modelVariables if v.name == TIME]
    rows = np.array([list(drive(name, md, k).values()) for k in range(steps)]).reshape(steps, len(inputs))
    (tmp_path / "in.csv").write_text("\n".join(",".join(repr(float(x)) for x in row) for row in rows) + "\n")
    folder = tmp_path / name
    with zipfile.ZipFile(fmu) as archive:
        archive.extractall(folder)
    references = ",".join(str(v.valueReference) for v in inputs) or "-"
    starts = ",".join(repr(float(v.start)) for v in inputs) or "-"
    # without inputs (the Reference) the host prints the outputs once, after the last step
    argv = [str(fmi_host), str(folder), name, md.guid, repr(step), str(steps), references, starts, ",".join(str(v.valueReference) for v in outputs), *([str(tmp_path / "in.csv")] if inputs else [])]
    done = subprocess.run(argv, env={"PATH": "/usr/bin:/bin"}, check=False, capture_output=True, text=True, timeout=300, cwd=tmp_path)
    assert done.returncode == 0, done.stderr[-2000:]
    from_host = np.array([[float(x) for x in line.split(",")] for line in done.stdout.strip().splitlines()])
    mapped = [Path(line.split(" ", 1)[1].strip()) for line in done.stderr.splitlines() if line.startswith("mapped ")]
    assert mapped and not [m for m in mapped if "python" in m.name.lower()]
    if any((folder / "binaries" / "x86_64-linux").glob("libmujoco*")):
        assert any(m.name.startswith("libmujoco") and m.parent == folder / "binaries" / "x86_64-linux" for m in mapped)
    s = open_slave3(fmu)
    s.slave.enterInitializationMode(startTime=0.0)
    if inputs:
        s.slave.setFloat64([v.valueReference for v in inputs], [float(v.start) for v in inputs])
    s.slave.exitInitializationMode()
    expected = []
    for k, row in enumerate(rows):
        if inputs:
            s.slave.setFloat64([v.valueReference for v in inputs], list(row))
        s.slave.doStep(k * step, step)
        expected.append(s.slave.getFloat64([v.valueReference for v in outputs]))
    np.testing.assert_array_equal(from_host, np.array(expected if inputs else expected[-1:]))
    assert np.ptp(np.array(expected)[:, :-1], axis=0).max() > 1e-6  # the outputs moved


def test_cosim_build_native_fmi3_writes_the_nine_fmi3_fmus_and_fmi3_needs_native(capsys, tmp_path):
    assert main(["build", "--native", "--fmi", "3", "--out", str(tmp_path / "fmi3")]) == 0
    built = sorted(tmp_path.joinpath("fmi3").glob("*.fmu"))
    assert [f.stem for f in built] == sorted(NATIVE_FMUS)
    assert all(read_model_description(f).fmiVersion == "3.0" and validate_fmu(str(f)) == [] for f in built)
    assert main(["build", "--fmi", "3", "--out", str(tmp_path / "python")]) == 2
    assert "--fmi 3 builds the native FMUs (add --native)" in capsys.readouterr().err
    with pytest.raises(ValueError, match=r"FMI 2\.0 only"):
        project_fmu_dir(fmi_version=3)


LOOPS = [("paper", "dsc", "bank", "low"), ("paper", "adsc", "bank", "high"), ("paper", "cfc", "distributed", "low"), ("paper", "dsc", "distributed", "high"), ("arm", "adsc", "bank", None)]


@pytest.mark.parametrize("rig, loop, layout, friction", LOOPS)
def test_the_projects_loops_from_fmi3_native_fmus_equal_the_fmi2_loops_bit_for_bit(fmi3_dirs, rig, loop, layout, friction):
    """The master steps the FMI 3.0 builds (fmi3GetFloat64, fmi3DoStep) as it steps the FMI 2.0 ones: every recorded
    series of the loop is the same to the bit, and so is its metric."""
    import cosim

    three = cosim.run(loop, friction=friction, stop_time=3.0, fmu_dir=fmi3_dirs[rig], layout=layout, rig=rig)
    two = cosim.run(loop, friction=friction, stop_time=3.0, fmu_dir=project_fmu_dir(rig=rig, native=True), layout=layout, rig=rig)
    assert {read_model_description(f).fmiVersion for f in fmi3_dirs[rig].glob("*.fmu")} == {"3.0"}
    assert set(three.series) == set(two.series) and len(three.series) > 10
    for name, series in two.series.items():
        np.testing.assert_array_equal(three.series[name], series, err_msg=name)
    assert three.metrics["mean_error"] == two.metrics["mean_error"] and np.ptp(three.alpha[:, 1]) > 1e-3


def test_cosim_run_native_fmi3_writes_the_fmi2_runs_numbers(fmi3_dirs, tmp_path, capsys):
    from fmpy.util import read_csv

    for version in (2, 3):
        assert main(["run", "dsc", "--native", "--fmi", str(version), "--stop-time", "1", "--layout", "bank", "--out", str(tmp_path / f"fmi{version}")]) == 0
    two, three = (read_csv(str(tmp_path / f"fmi{v}" / "results.csv")) for v in (2, 3))
    assert two.dtype.names == three.dtype.names
    for name in two.dtype.names:
        np.testing.assert_array_equal(three[name], two[name], err_msg=name)
    capsys.readouterr()
    assert main(["run", "dsc", "--fmi", "3", "--stop-time", "1", "--out", str(tmp_path / "python")]) == 2
    assert "FMI 2.0 only" in capsys.readouterr().err


@pytest.mark.parametrize("container_version", [3, 2])
def test_fmu_container_runs_the_loop_of_fmi3_native_fmus_like_this_master(fmi3_dirs, tmp_path, container_version):
    """The DSC loop of FMI 3.0 native FMUs packed by FMU Container (fmu-manipulation-toolbox) into an FMI 3.0
    container, and into an FMI 2.0 one (it warns, and runs): FMPy runs either equal to this master's Jacobi."""
    import shutil
    import sys

    import cosim

    beside = Path(sys.executable).parent / "fmucontainer"
    tool = str(beside) if beside.exists() else shutil.which("fmucontainer")
    assert tool is not None, "FMU Container (fmu-manipulation-toolbox) is in the test extra"
    ssp = tmp_path / "dsc3.ssp"
    assert main(["export-ssp", "dsc", str(ssp), "--layout", "bank", "--step", "0.001", "--native", "--fmi", "3"]) == 0
    done = subprocess.run([tool, "-container", f"{ssp.name}:0.001", "-fmi", str(container_version), "-auto-local"], cwd=tmp_path, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stdout[-2000:] + done.stderr[-2000:]
    container = tmp_path / "dsc3.fmu"
    assert read_model_description(str(container)).fmiVersion == f"{container_version}.0"
    names = [f"plant.alpha_m[{k}]" for k in range(1, 5)]
    theirs = simulate_fmu(str(container), stop_time=1.0, output_interval=0.005, output=names)
    ours = cosim.run(ssp, stop_time=1.0, algorithm="jacobi")
    for name in names:
        np.testing.assert_array_equal(ours[name], theirs[name], err_msg=name)
    assert np.ptp(theirs["plant.alpha_m[2]"]) > 1e-3


def test_an_imported_published_rigs_loop_from_fmi3_native_fmus_equals_its_fmi2_loop(tmp_path):
    """MyoSuite's finger as imported (four joints, seven muscles, a rig nobody designed these builds for): the DSC loop
    of its FMI 3.0 native FMUs equals the loop of its FMI 2.0 ones in every recorded series."""
    import cosim
    from cosim.rig_import import import_rig

    finger = tmp_path / "finger.xml"
    import_rig(Path(__file__).resolve().parents[1] / "data" / "myosuite" / "finger" / "myofinger_v0.xml", finger)
    two, three = (cosim.run("dsc", stop_time=1.0, rig=str(finger), native=True, fmi_version=v, layout="bank") for v in (2, 3))
    assert len(two.series) > 50
    for name, series in two.series.items():
        np.testing.assert_array_equal(three.series[name], series, err_msg=name)
    assert not three.metrics["diverged"] and three.metrics["mean_error"] < 0.01

"""The native FMUs (cosim build --native: all nine): equal to the Python FMUs, valid, at home in a C host
with no Python, in FMU Container and through the master; their state, their refusals and their messages."""

from __future__ import annotations

import shutil
import subprocess
import sys
import warnings
import zipfile
from pathlib import Path
from xml.etree import ElementTree

import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.util import read_csv
from fmpy.validation import validate_fmu

import cosim
from cosim.cli import main
from cosim.faults import Faults
from cosim.fmucache import project_fmu_dir
from plant import load_rig
from plant.faults import MuscleFailure, SensorNoise

HOST_SOURCE = Path(__file__).parent / "host" / "fmi_host.c"


@pytest.fixture(scope="module")
def native_dirs() -> dict[str, Path]:
    """The project's FMUs with the native Plant and muscle-level FMUs, for the paper rig and the arm."""
    return {rig: project_fmu_dir(rig=rig, native=True) for rig in ("paper", "arm")}


@pytest.fixture(scope="module")
def c_host(tmp_path_factory) -> Path:
    exe = tmp_path_factory.mktemp("native-host") / "fmi_host"
    subprocess.run(["cc", "-O2", str(HOST_SOURCE), "-o", str(exe), "-ldl"], check=True)
    return exe


NATIVE = ("Plant", "Reference", "CFC", "DSC", "AdaptiveDSC", "ForceControl", "CFCMuscles", "DSCMuscle", "DSCMuscles")
CENTRAL = ("CFC", "DSC", "AdaptiveDSC")


def _worst(a, b) -> float:
    """Largest difference of any recorded series between two runs (pose, velocity, forces, voltages...)."""
    return max(float(np.abs(a.series[k] - b.series[k]).max()) for k in a.series)


def _first_difference(a, b) -> str:
    """Where two runs first differ at all: the time and the series, for a failure's message."""
    at = {k: int(np.argmax(np.abs(a.series[k] - b.series[k]).reshape(len(a.time), -1).max(axis=1) > 0)) for k in a.series if np.any(a.series[k] != b.series[k])}
    if not at:
        return "the runs are equal"
    first = min(at.values())
    names = sorted(k for k, i in at.items() if i == first)
    return f"they first differ at t = {a.time[first]:g} s in {', '.join(names[:6])}" + (f" and {len(names) - 6} more" if len(names) > 6 else "")


#: How far beyond the Python loop's own spread under one rounding the native loop may lie.
ROUNDING_MARGIN = 10.0
NUDGE = 1e-16  # rad: one rounding of the initial pose


def _assert_alike(python, native, run_nudged) -> float:
    """The native loop runs the Python loop's numbers: equal within 1e-9, or, where a loop amplifies
    rounding beyond that, within ``ROUNDING_MARGIN`` times the difference one rounding of the initial
    pose makes to the Python loop itself (``run_nudged()``, the Python loop from a pose moved by
    ``NUDGE``, is run only then). Both sets of FMUs run the same compiled code; a closed loop that
    grows a change of 1e-16 rad at the start to 1e-5 over 15 s (the arm's adaptive DSC under Coulomb
    tendon friction, measured) tells the two apart only by how they round, which an instruction set,
    a library build or a compiler may change. A change of 1e-9 rad in the initial pose already moves
    the arm's DSC loop seven times beyond what this allows (measured). Returns the allowance applied."""
    worst = _worst(python, native)
    if worst > 0.0:  # not bit for bit: said in the run's warnings, where it starts, for whoever looks into the machine
        warnings.warn(f"native and Python loops differ by {worst:.3g} on this machine; {_first_difference(python, native)}", stacklevel=2)
    if worst <= 1e-9:
        return 1e-9
    spread = _worst(python, run_nudged())
    assert worst <= ROUNDING_MARGIN * spread, (
        f"native and Python loops differ by {worst:.3g} (the Python loop moves by {spread:.3g} when its initial pose moves by {NUDGE:g} rad); {_first_difference(python, native)}"
    )
    return ROUNDING_MARGIN * spread


def _nudged(rig: str) -> dict[str, float]:
    """The Plant's initial pose with its last coordinate moved by :data:`NUDGE` (a ball's z or a hinge's angle)."""
    home = load_rig(rig).home
    return {f"plant.alpha0[{len(home)}]": float(home[-1]) + NUDGE}


@pytest.mark.parametrize("rig", ["paper", "arm"])
@pytest.mark.parametrize("tendon", ["loss", "coulomb"])
@pytest.mark.parametrize("loop", ["cfc", "dsc", "adsc"])
def test_native_fmus_run_every_15_s_loop_like_the_python_fmus(native_dirs, fmu_dir, arm_fmu_dir, rig, tendon, loop):
    friction = "high" if loop == "adsc" else "low"
    python_fmus = fmu_dir if rig == "paper" else arm_fmu_dir
    python = cosim.run(loop, friction, stop_time=15.0, fmu_dir=python_fmus, layout="bank", rig=rig, tendon_friction=tendon)
    native = cosim.run(loop, friction, stop_time=15.0, fmu_dir=native_dirs[rig], layout="bank", rig=rig, tendon_friction=tendon)
    allowed = _assert_alike(python, native, lambda: cosim.run(loop, friction, _nudged(rig), stop_time=15.0, fmu_dir=python_fmus, layout="bank", rig=rig, tendon_friction=tendon))
    assert native.metrics["mean_error"] == pytest.approx(python.metrics["mean_error"], abs=allowed)
    assert not native.metrics["diverged"]


@pytest.mark.parametrize("loop", ["cfc", "dsc"])
def test_native_per_muscle_fmus_run_the_distributed_loop_like_the_python_ones(native_dirs, fmu_dir, loop):
    """One native ForceControl or DSCMuscle instance per muscle, each told its muscle."""
    python = cosim.run(loop, "low", stop_time=3.0, fmu_dir=fmu_dir, layout="distributed")
    native = cosim.run(loop, "low", stop_time=3.0, fmu_dir=native_dirs["paper"], layout="distributed")
    _assert_alike(python, native, lambda: cosim.run(loop, "low", _nudged("paper"), stop_time=3.0, fmu_dir=fmu_dir, layout="distributed"))


def test_noise_a_stuck_sensor_and_a_snapped_tendon_are_measured_alike(native_dirs, fmu_dir):
    """numpy's own generator and normal in C: the same noise draws, the same faults."""
    for failure in (MuscleFailure(2, 0.5, "stuck"), MuscleFailure(3, 0.5, "snap")):
        faults = Faults(noise=SensorNoise.realistic(seed=7), failure=failure)
        python = cosim.run("dsc", "low", stop_time=1.5, fmu_dir=fmu_dir, layout="bank", faults=faults)
        native = cosim.run("dsc", "low", stop_time=1.5, fmu_dir=native_dirs["paper"], layout="bank", faults=faults)
        assert _worst(python, native) <= 1e-9
        for k in range(1, 6):
            np.testing.assert_allclose(native.series[f"plant.f_m[{k}]"], python.series[f"plant.f_m[{k}]"], rtol=0, atol=1e-9)
        assert np.ptp(native.series["plant.omega_m[1]"] - native.series["plant.omega[1]"]) > 0.01  # the noise is there


@pytest.mark.parametrize("name", NATIVE)
def test_every_native_fmu_validates_with_the_python_fmus_variables(native_dirs, name):
    fmu = native_dirs["arm"] / f"{name}.fmu"
    assert validate_fmu(str(fmu)) == []
    md = read_model_description(fmu)
    python = read_model_description(project_fmu_dir(rig="arm") / f"{name}.fmu")
    assert [(v.name, v.valueReference, v.causality, v.variability, v.type, v.unit, v.start) for v in md.modelVariables] == [
        (v.name, v.valueReference, v.causality, v.variability, v.type, v.unit, v.start) for v in python.modelVariables
    ]
    assert md.guid != python.guid and not md.coSimulation.needsExecutionTool
    with zipfile.ZipFile(fmu) as archive:
        assert {f"binaries/linux64/{name}.so", "sources/BUILD.txt", "sources/msk_fmu.c"} <= set(archive.namelist())


@pytest.mark.parametrize("rig", ["paper", "arm"])
def test_the_native_plant_fmu_carries_its_sources_mujoco_and_its_rig(native_dirs, rig):
    fmu = native_dirs[rig] / "Plant.fmu"
    md = read_model_description(fmu)
    python = read_model_description(project_fmu_dir(rig=rig) / "Plant.fmu")
    assert [(v.name, v.valueReference, v.causality, v.type, v.unit, v.start) for v in md.modelVariables] == [
        (v.name, v.valueReference, v.causality, v.type, v.unit, v.start) for v in python.modelVariables
    ]
    assert md.guid != python.guid and not md.coSimulation.needsExecutionTool
    with zipfile.ZipFile(fmu) as archive:
        names = set(archive.namelist())
    assert {"binaries/linux64/Plant.so", "sources/msk_plant.c", "sources/plant_model.c", "sources/plant_layout.h", "sources/BUILD.txt", "resources/rig/model.mjb"} <= names
    assert any(n.startswith("binaries/linux64/libmujoco.so") for n in names)
    with zipfile.ZipFile(fmu) as archive:
        root = ElementTree.fromstring(archive.read("modelDescription.xml"))
    assert {f.get("name") for f in root.findall("CoSimulation/SourceFiles/File")} == {"msk_plant.c", "msk_sensors.c", "npy_normal.c", "plant_model.c", "rig_fmu.c", "msk_fmu.c", "msk_fmi2.c"}


@pytest.mark.parametrize("name", CENTRAL)
def test_a_native_central_controller_carries_the_kernel_its_laws_mujoco_and_its_rig(native_dirs, name):
    with zipfile.ZipFile(native_dirs["arm"] / f"{name}.fmu") as archive:
        names = set(archive.namelist())
        root = ElementTree.fromstring(archive.read("modelDescription.xml"))
    assert {f"binaries/linux64/{name}.so", "sources/msk_central.c", "sources/msk_plant.c", "sources/central_model.c", "sources/central_layout.h", "resources/rig/model.mjb"} <= names
    assert any(n.startswith("binaries/linux64/libmujoco.so") for n in names)
    assert {f.get("name") for f in root.findall("CoSimulation/SourceFiles/File")} == {"msk_plant.c", "msk_central.c", "central_model.c", "rig_fmu.c", "msk_fmu.c", "msk_fmi2.c"}


def test_a_c_host_with_no_python_runs_the_paper_loop_plant_like_the_python_fmu(native_dirs, c_host, tmp_path):
    """The voltages the CFC loop applied at each 1 ms step, replayed into the native Plant FMU by a C
    host whose environment names no Python: the loop's plant trajectory, and no libpython mapped."""
    loop = cosim.run("cfc", "low", stop_time=15.0, fmu_dir=native_dirs["paper"], layout="bank", record_interval=1e-3)
    n = len(loop.time) - 1
    voltages = np.column_stack([loop.series[f"muscles.v[{i}]"] for i in range(1, 6)])[:n]
    rows = tmp_path / "v.csv"
    rows.write_text("\n".join(",".join(repr(float(x)) for x in row) for row in voltages) + "\n")
    outputs = [f"alpha[{k}]" for k in range(1, 5)] + [f"omega[{k}]" for k in range(1, 4)]
    out, mapped = _run_in_c_host(c_host, native_dirs["paper"] / "Plant.fmu", tmp_path / "Plant", n, {f"v[{i}]": 0.0 for i in range(1, 6)}, outputs, rows)
    from_host = np.array([[float(x) for x in line.split(",")] for line in out.strip().splitlines()])
    expected = np.column_stack([loop.series[f"plant.{o}"] for o in outputs])[1:]
    np.testing.assert_allclose(from_host, expected, rtol=0, atol=1e-12)
    assert any(m.name.startswith("libmujoco") and m.parent == tmp_path / "Plant" / "binaries" / "linux64" for m in mapped)  # MuJoCo from the FMU itself


def _run_in_c_host(c_host: Path, fmu: Path, folder: Path, steps: int, inputs: dict[str, float], outputs: list[str], rows: Path | None = None, timeout: float = 600) -> tuple[str, list[Path]]:
    """Extract ``fmu`` into ``folder`` and step it ``steps`` times by 1 ms in the C host, in an environment that
    names no Python: ``inputs`` held (or replayed from ``rows``, one line of values per step), ``outputs``
    printed. Asserts that it succeeded and that no libpython was mapped; returns its output and the libraries mapped."""
    md = read_model_description(fmu)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    with zipfile.ZipFile(fmu) as archive:
        archive.extractall(folder)
    argv = [str(c_host), str(folder), fmu.stem, md.guid, "0.001", str(steps), ",".join(str(vr[k]) for k in inputs), ",".join(repr(v) for v in inputs.values()), ",".join(str(vr[o]) for o in outputs)]
    done = subprocess.run([*argv, *([str(rows)] if rows else [])], env={"PATH": "/usr/bin:/bin"}, check=False, capture_output=True, text=True, timeout=timeout, cwd=folder.parent)
    assert done.returncode == 0, done.stderr[-2000:]
    mapped = [Path(line.split(" ", 1)[1].strip()) for line in done.stderr.splitlines() if line.startswith("mapped ")]
    assert mapped and not [m for m in mapped if "python" in m.name.lower()]
    return done.stdout, mapped


def test_fmu_container_runs_the_loop_with_the_native_plant_like_this_master(native_dirs, tmp_path):
    from fmpy import simulate_fmu

    beside = Path(sys.executable).parent / "fmucontainer"
    tool = str(beside) if beside.exists() else shutil.which("fmucontainer")
    assert tool is not None, "FMU Container (fmu-manipulation-toolbox) is in the test extra"
    ssp = tmp_path / "native_1ms.ssp"
    assert main(["export-ssp", "dsc", str(ssp), "--layout", "bank", "--step", "0.001", "--fmu-dir", str(native_dirs["paper"])]) == 0
    done = subprocess.run([tool, "-container", f"{ssp.name}:0.001", "-auto-local"], cwd=tmp_path, check=False, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stdout[-2000:] + done.stderr[-2000:]
    names = [f"plant.alpha_m[{k}]" for k in range(1, 5)]
    theirs = simulate_fmu(str(tmp_path / "native_1ms.fmu"), stop_time=1.0, output_interval=0.005, output=names)
    ours = cosim.run(ssp, stop_time=1.0, algorithm="jacobi")
    for name in names:
        np.testing.assert_allclose(ours[name], theirs[name], rtol=0, atol=1e-9)
    assert np.ptp(theirs["plant.alpha_m[2]"]) > 1e-3


def _stepped(slave, steps: int, start: int = 0) -> list[float]:
    for k in range(start, start + steps):
        slave.set({"v[1]": 1.0 + 0.5 * np.sin(k * 1e-2), "v[3]": 0.2})
        slave.slave.doStep(k * 1e-3, 1e-3)
    return slave.get([f"alpha[{k}]" for k in range(1, 5)] + [f"f[{i}]" for i in range(1, 6)] + ["voltage_noise", "f_m[2]"])


def test_state_saved_restored_and_serialised_replays_bit_for_bit(native_dirs, open_slave):
    s = open_slave("Plant", folder=native_dirs["paper"])
    s.slave.setupExperiment(startTime=0.0)
    s.slave.enterInitializationMode()
    s.set({"noise_force": 0.1})
    s.slave.setInteger([s.vr["noise_seed"]], [3])
    s.slave.exitInitializationMode()
    _stepped(s, 200)
    state = s.slave.getFMUstate()
    first = _stepped(s, 150, 200)
    s.slave.setFMUstate(state)
    assert _stepped(s, 150, 200) == first
    data = s.slave.serializeFMUstate(state)
    s.slave.freeFMUstate(state)
    other = open_slave("Plant", "other", folder=native_dirs["paper"])  # instantiated, never initialised
    restored = other.slave.deSerializeFMUstate(data)
    other.slave.setFMUstate(restored)
    other.slave.freeFMUstate(restored)
    assert _stepped(other, 150, 200) == first
    with pytest.raises(FMICallException):
        other.slave.deSerializeFMUstate(bytes(len(data)))
    assert "not a state of this FMU" in other.log_text()


def test_a_bad_parameter_is_fmi2error_naming_it(native_dirs, open_slave):
    s = open_slave("Plant", folder=native_dirs["paper"])
    with pytest.raises(FMICallException) as raised:
        s.initialize({"K": -1.0})
    assert raised.value.status == 3  # fmi2Error
    assert "K must be > 0 N/m, got -1" in s.log_text()
    t = open_slave("Plant", "pose", folder=native_dirs["paper"])
    with pytest.raises(FMICallException):
        t.initialize({"alpha0[1]": 2.0})
    assert "must be a unit quaternion" in t.log_text()


def test_a_non_finite_voltage_is_a_refused_step_naming_the_input(native_dirs, open_slave):
    s = open_slave("Plant", folder=native_dirs["paper"])
    s.initialize()
    s.set({"v[2]": float("nan")})
    with pytest.raises(FMICallException) as raised:
        s.slave.doStep(0.0, 1e-3)
    assert raised.value.status == 2  # fmi2Discard
    assert "non-finite voltage input v[2] = nan" in s.log_text()


def test_cosim_run_native_through_the_cli(tmp_path):
    out = tmp_path / "native"
    assert main(["run", "dsc", "--native", "--stop-time", "1", "--out", str(out)]) == 0
    native = read_csv(str(out / "results.csv"))
    python = cosim.run("dsc", stop_time=1.0)
    np.testing.assert_allclose(native["plant.alpha[2]"], python["plant.alpha[2]"], rtol=0, atol=1e-9)


def test_a_c_host_with_no_python_runs_the_native_dsc_muscle_like_the_python_fmu(native_dirs, fmu_dir, c_host, tmp_path, open_slave):
    inputs = {"phi1": 12.0, "phi2_ffw": 0.1, "f": 10.0, "theta_dot": 0.2}
    out, _ = _run_in_c_host(c_host, native_dirs["paper"] / "DSCMuscle.fmu", tmp_path / "DSCMuscle", 200, inputs, ["v"], timeout=300)
    s = open_slave("DSCMuscle", folder=fmu_dir)
    s.initialize(inputs)
    for k in range(200):
        s.set(inputs)
        s.slave.doStep(k * 1e-3, 1e-3)
    assert float(out) == s.get(["v"])[0]


def test_a_native_muscle_fmu_refuses_a_bad_gain_at_its_step_and_a_bad_muscle_at_initialisation(native_dirs, open_slave):
    s = open_slave("DSCMuscles", folder=native_dirs["paper"])
    s.initialize()
    s.slave.doStep(0.0, 1e-3)
    s.set({"mu1": -0.01})  # a tunable gain, set between steps
    with pytest.raises(FMICallException) as raised:
        s.slave.doStep(1e-3, 1e-3)
    assert raised.value.status == 2 and "mu1 must be > 0 s, got -0.01" in s.log_text()
    t = open_slave("ForceControl", "pi", folder=native_dirs["paper"])
    t.slave.setupExperiment(startTime=0.0)
    t.slave.enterInitializationMode()
    t.slave.setInteger([t.vr["muscle"]], [9])
    with pytest.raises(FMICallException):
        t.slave.exitInitializationMode()
    assert "muscle must be an integer in [1, 5], got 9" in t.log_text()


def test_a_native_muscle_fmus_state_replays_bit_for_bit(native_dirs, open_slave):
    s = open_slave("CFCMuscles", folder=native_dirs["paper"])
    s.initialize({"T_f": 0.002})
    names = [f"v[{i}]" for i in range(1, 6)]

    def run(steps: int, start: int) -> list[float]:
        for k in range(start, start + steps):
            s.set({**{f"f_d[{i}]": 10.0 + i for i in range(1, 6)}, **{f"f[{i}]": 9.0 + np.sin(k * 1e-2 * i) for i in range(1, 6)}})
            s.slave.doStep(k * 1e-3, 1e-3)
        return s.get(names)

    run(50, 0)
    state = s.slave.getFMUstate()
    data = s.slave.serializeFMUstate(state)
    first = run(50, 50)
    restored = s.slave.deSerializeFMUstate(data)
    s.slave.setFMUstate(restored)
    s.slave.freeFMUstate(restored)
    s.slave.freeFMUstate(state)
    assert run(50, 50) == first


@pytest.mark.parametrize("rig_file", ["finger", "upright", "stiff", "ball_light"])
def test_the_native_plant_equals_the_python_plant_on_rigs_written_to_be_hard(rig_file, tmp_path, open_slave):
    """Hinges, an upright chain, stiff springs on small moment arms, a light body on a ball joint: the
    native Plant FMU's initialisation (rig parameters on the model, pretension, substeps) and steps
    give the Python Plant FMU's outputs, under voltages that move the rig."""
    from fmus.build import build_fmu
    from fmus.native import build_native

    rig = Path(__file__).resolve().parents[2] / "examples" / "rigs" / f"{rig_file}.xml"
    build_fmu("Plant", tmp_path / "python", rig)
    build_native(tmp_path / "native", rig, names=("Plant",), python_fmus=tmp_path / "python")
    slaves = [open_slave("Plant", label, folder=tmp_path / label) for label in ("python", "native")]
    m = sum(v.name.startswith("v[") for v in slaves[0].md.modelVariables)
    outputs = [v.name for v in slaves[0].md.modelVariables if v.causality == "output"]
    hold = slaves[0].get([f"v[{i}]" for i in range(1, m + 1)])  # the inputs' start values: the holding voltages
    for s in slaves:
        s.initialize()
    poses = [n for n in outputs if n.startswith("alpha[")]
    start = np.array(slaves[0].get(poses))
    for k in range(300):
        volts = {f"v[{i}]": hold[i - 1] + 0.5 * np.sin(0.02 * k * i) for i in range(1, m + 1)}
        for s in slaves:
            s.set(volts)
            s.slave.doStep(k * 1e-3, 1e-3)
    python, native = (np.array(s.get(outputs)) for s in slaves)
    np.testing.assert_allclose(native, python, rtol=1e-9, atol=1e-12)
    assert np.abs(np.array(slaves[0].get(poses)) - start).max() > 1e-4  # the rig moved


def test_the_native_fmus_equal_the_python_ones_on_a_published_part(tmp_path, open_slave, c_host):
    """MyoHand's index part (tests/myosuite.py), whose physics model leaves out the stretches of its paths fixed to one
    body and carries their constant lengths: the native Plant FMU (in FMPy and in the C host with no Python) and the
    native DSC give the Python FMUs' outputs, the muscle lengths the scene's; moving a site that ends such a stretch is
    refused by both Plant FMUs, naming the parameter and the site."""
    from fmus.build import build_fmu
    from fmus.native import build_native
    from plant.mjskeleton import MuJoCoSkeleton
    from plant.physics import offset_sites, tendon_length_offset
    from tests.myosuite import index_part

    (tmp_path / "hand").mkdir()
    path = index_part(tmp_path / "hand")[1]
    rig = load_rig(path)
    assert tendon_length_offset(rig.model).max() > 1e-3
    for name in ("Plant", "DSC"):
        build_fmu(name, tmp_path / "python", path)
    build_native(tmp_path / "native", path, names=("Plant", "DSC"), python_fmus=tmp_path / "python")
    slaves = [open_slave("Plant", label, folder=tmp_path / label) for label in ("python", "native")]
    m = rig.n_muscles
    outputs = [v.name for v in slaves[0].md.modelVariables if v.causality == "output"]
    hold = slaves[0].get([f"v[{i}]" for i in range(1, m + 1)])
    for s in slaves:
        s.initialize()
    volts = [{f"v[{i}]": hold[i - 1] + 0.5 * np.sin(0.02 * k * i) for i in range(1, m + 1)} for k in range(300)]
    for k, v in enumerate(volts):
        for s in slaves:
            s.set(v)
            s.slave.doStep(k * 1e-3, 1e-3)
    python, native = (np.array(s.get(outputs)) for s in slaves)
    np.testing.assert_allclose(native, python, rtol=1e-9, atol=1e-12)
    pose = np.array(slaves[1].get([f"alpha[{k}]" for k in range(1, rig.nq + 1)]))
    scene = MuJoCoSkeleton(rig).drawn(pose)  # the whole scene's paths at the native plant's pose
    np.testing.assert_allclose(slaves[1].get([f"l[{i}]" for i in range(1, m + 1)]), scene.ten_length, rtol=0, atol=1e-12)
    assert np.abs(pose - rig.home).max() > 1e-4  # the finger moved
    rows = tmp_path / "v.csv"
    rows.write_text("\n".join(",".join(repr(float(x)) for x in v.values()) for v in volts) + "\n")
    poses = [f"alpha[{k}]" for k in range(1, rig.nq + 1)]
    out, _ = _run_in_c_host(c_host, tmp_path / "native" / "Plant.fmu", tmp_path / "host" / "Plant", len(volts), volts[0], poses, rows)
    np.testing.assert_allclose([float(x) for x in out.strip().splitlines()[-1].split(",")], pose, rtol=0, atol=1e-12)
    dsc = [open_slave("DSC", label, folder=tmp_path / label) for label in ("python", "native")]
    declared = {v.name for v in dsc[0].md.modelVariables}
    dsc_outputs = [v.name for v in dsc[0].md.modelVariables if v.causality == "output" and v.type == "Real"]
    for s in dsc:
        s.initialize({k: v for k, v in _desired_and_lagging(rig, 0.0).items() if k in declared})
    for k in range(100):
        inputs = {n: v for n, v in _desired_and_lagging(rig, 0.3 + k * 5e-3).items() if n in declared}
        for s in dsc:
            s.set(inputs)
            s.slave.doStep(k * 5e-3, 5e-3)
    np.testing.assert_allclose(*(np.array(s.get(dsc_outputs)) for s in reversed(dsc)), rtol=1e-9, atol=1e-9)
    end = sorted(offset_sites(rig.model))[0]
    i = next(i for i in range(m) if rig.muscle_sites(i)[0] == end)
    for label in ("python", "native"):
        s = open_slave("Plant", f"moved-{label}", folder=tmp_path / label)
        with pytest.raises(FMICallException):
            s.initialize({f"o[{i + 1},1]": float(rig.site_position(end)[0]) + 1e-3})
        assert f"site '{end}' ends a stretch of a tendon path fixed to one body" in s.log_text(), label


def _desired_and_lagging(rig, t: float, lag: float = 0.15) -> dict[str, float]:
    """A central controller's inputs at ``t``: the rig's default motion as desired, the same motion ``lag`` s
    earlier as measured (a pose, rate and forces a loop would give)."""
    from controllers.feasibility import default_trajectory

    trajectory = default_trajectory(rig).trajectory
    desired, measured = trajectory.at(t), trajectory.at(t - lag)
    values: dict[str, float] = {}
    for base, series in zip(("alpha_d", "omega_d", "omega_dot_d"), desired):
        values.update({f"{base}[{k}]": float(x) for k, x in enumerate(series, start=1)})
    for base, series in zip(("alpha", "omega"), measured[:2]):
        values.update({f"{base}[{k}]": float(x) for k, x in enumerate(series, start=1)})
    values.update({f"f[{i}]": 10.0 + 3.0 * np.sin(t * i) for i in range(1, rig.n_muscles + 1)})
    return values


@pytest.mark.parametrize("rig_file", ["finger", "upright", "stiff", "ball_light"])
def test_the_native_central_controllers_equal_the_python_ones_on_rigs_written_to_be_hard(rig_file, tmp_path, open_slave):
    """CFC, DSC and the adaptive DSC on hinges, an upright chain, stiff springs on small moment arms and a light
    body on a ball joint, their model of the rig off by a fifth in mass and a tenth in stiffness (--mismatch):
    the native FMUs' outputs (forces, feed-forward, friction estimates, relaxed distributions) are the Python
    FMUs' over 200 central steps of a lagging pose."""
    from fmus.build import build_fmu
    from fmus.native import build_native
    from plant import load_rig

    path = Path(__file__).resolve().parents[2] / "examples" / "rigs" / f"{rig_file}.xml"
    rig = load_rig(path)
    for name in CENTRAL:
        build_fmu(name, tmp_path / "python", path)
    build_native(tmp_path / "native", path, names=CENTRAL, python_fmus=tmp_path / "python")
    for name in CENTRAL:
        slaves = [open_slave(name, label, folder=tmp_path / label) for label in ("python", "native")]
        declared = {v.name for v in slaves[0].md.modelVariables}
        masses = {n: v.start for n, v in ((v.name, v) for v in slaves[0].md.modelVariables) if n == "m" or n.startswith("m[")}
        mismatch = {**{n: 1.2 * float(start) for n, start in masses.items()}, **({"K": 0.9 * rig.muscle["K"][0]} if "K" in declared else {})}
        outputs = [v.name for v in slaves[0].md.modelVariables if v.causality == "output" and v.type == "Real"]
        for s in slaves:
            s.initialize({**mismatch, **{k: v for k, v in _desired_and_lagging(rig, 0.0).items() if k in declared}})
        first = [np.array(s.get(outputs)) for s in slaves]
        np.testing.assert_allclose(first[1], first[0], rtol=1e-9, atol=1e-9, err_msg=f"{name}: initial outputs")
        for k in range(200):
            inputs = {n: v for n, v in _desired_and_lagging(rig, 0.3 + k * 5e-3).items() if n in declared}
            for s in slaves:
                s.set(inputs)
                s.slave.doStep(k * 5e-3, 5e-3)
        python, native = (np.array(s.get(outputs)) for s in slaves)
        np.testing.assert_allclose(native, python, rtol=1e-9, atol=1e-9, err_msg=name)
        fallbacks = [s.slave.getInteger([s.vr["qp_fallbacks"]])[0] for s in slaves]
        assert fallbacks[0] == fallbacks[1], name
        assert np.abs(python).max() > 1.0  # forces of newtons


def test_a_native_central_controller_refuses_bad_values_naming_them(native_dirs, open_slave):
    s = open_slave("DSC", folder=native_dirs["paper"])
    with pytest.raises(FMICallException) as raised:
        s.initialize({"K": -1.0})
    assert raised.value.status == 3 and "K must be > 0 N/m, got -1" in s.log_text()
    t = open_slave("AdaptiveDSC", "adsc", folder=native_dirs["paper"])
    t.initialize()
    t.slave.doStep(0.0, 5e-3)
    t.set({"Gamma_JF": -2.0})
    with pytest.raises(FMICallException) as raised:
        t.slave.doStep(5e-3, 5e-3)
    assert raised.value.status == 2 and "Gamma_JF must be >= 0, got -2" in t.log_text()
    u = open_slave("CFC", "cfc", folder=native_dirs["paper"])
    u.initialize()
    u.set({"omega[2]": float("nan")})
    with pytest.raises(FMICallException) as raised:
        u.slave.doStep(0.0, 5e-3)
    assert raised.value.status == 2 and "non-finite input omega[2] = nan" in u.log_text()
    w = open_slave("CFC", "failing", folder=native_dirs["paper"])
    w.slave.setupExperiment(startTime=0.0)
    w.slave.enterInitializationMode()
    w.slave.setInteger([w.vr["fail_muscle"]], [7])
    with pytest.raises(FMICallException):
        w.slave.exitInitializationMode()
    assert "fail_muscle must be an integer in [0, 5] (0: none), got 7" in w.log_text()


def test_a_native_adaptive_dscs_state_replays_bit_for_bit_and_a_known_failure_takes_effect(native_dirs, open_slave):
    from plant import load_rig

    rig = load_rig("paper")
    s = open_slave("AdaptiveDSC", folder=native_dirs["paper"])
    s.initialize()
    names = [f"phi1[{i}]" for i in range(1, 6)] + [f"tau_F_hat[{j}]" for j in range(1, 4)] + [f"f_F_hat[{i}]" for i in range(1, 6)]

    def run(steps: int, start: int) -> list[float]:
        for k in range(start, start + steps):
            s.set(_desired_and_lagging(rig, 0.5 + k * 5e-3))
            s.slave.doStep(k * 5e-3, 5e-3)
        return s.get(names)

    run(40, 0)
    state = s.slave.getFMUstate()
    data = s.slave.serializeFMUstate(state)
    first = run(40, 40)
    assert np.abs(first[5:8]).max() > 0.0  # it learnt
    restored = s.slave.deSerializeFMUstate(data)
    s.slave.setFMUstate(restored)
    s.slave.freeFMUstate(restored)
    s.slave.freeFMUstate(state)
    assert run(40, 40) == first
    t = open_slave("DSC", "failing", folder=native_dirs["paper"])
    t.slave.setupExperiment(startTime=0.0)
    t.slave.enterInitializationMode()
    t.slave.setInteger([t.vr["fail_muscle"]], [2])
    t.set({"fail_time": 0.01})
    t.slave.exitInitializationMode()
    before = None
    for k in range(4):
        t.set(_desired_and_lagging(rig, 0.5 + k * 5e-3))
        t.slave.doStep(k * 5e-3, 5e-3)
        before = before if before is not None else t.get(["phi1[2]"])[0]
    assert before > 1.0 and t.get(["phi1[2]"])[0] == 0.0  # from fail_time on, muscle 2 gets no force


def test_the_native_reference_refuses_what_the_python_one_refuses(native_dirs, fmu_dir, tmp_path, open_slave):
    """A peak beyond 180 deg, and a motion that leaves a joint's range (MyoSuite's finger, imported): the same
    one-line messages, fmi2Error."""
    from fmus.build import build_fmu
    from fmus.native import build_native
    from plant import import_mjcf

    for folder in (fmu_dir, native_dirs["paper"]):
        s = open_slave("Reference", str(folder.name), folder=folder)
        with pytest.raises(FMICallException):
            s.initialize({"amplitude_deg": 200.0})
        assert "amplitude_deg must be in [-180, 180] deg, got 200" in s.log_text()
    finger = tmp_path / "finger.xml"
    import_mjcf(Path(__file__).resolve().parents[1] / "data" / "myosuite" / "finger" / "myofinger_v0.xml", finger)
    build_fmu("Reference", tmp_path / "python", finger)
    build_native(tmp_path / "native", finger, names=("Reference",), python_fmus=tmp_path / "python")
    messages = []
    for label in ("python", "native"):
        s = open_slave("Reference", f"finger-{label}", folder=tmp_path / label)
        with pytest.raises(FMICallException):
            s.initialize({"amplitude_deg[2]": 170.0})
        messages.append(next(line for line in s.log_text().splitlines() if "leaves the workspace" in line))
    assert "the trajectory leaves the workspace at t = " in messages[1] and "is outside its range" in messages[1]
    assert messages[0].split("refused")[-1].split("failed:")[-1].strip().endswith(messages[1].split(": ", 1)[-1].strip())


def test_export_ssp_native_packs_the_native_fmus(tmp_path):
    ssp = tmp_path / "dsc.ssp"
    assert main(["export-ssp", "dsc", str(ssp), "--layout", "bank", "--native"]) == 0
    with zipfile.ZipFile(ssp) as archive:
        fmus = [n for n in archive.namelist() if n.endswith(".fmu")]
        for name in fmus:
            (tmp_path / Path(name).name).write_bytes(archive.read(name))
    assert len(fmus) == 4 and all("native" in read_model_description(str(tmp_path / Path(n).name)).generationTool for n in fmus)

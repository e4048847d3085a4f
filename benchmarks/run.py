"""What the co-simulation costs, measured: ``python -m benchmarks [--quick] [--out FILE]``.

- each 15 s loop (CFC, DSC, adaptive DSC) through the FMPy master, distributed and bank
  layouts, with the Python FMUs and with every FMU native (``cosim build --native``), as wall time
  and real-time factor; the same loop with the library called directly (no FMI), giving the
  master's overhead ratio; the all-native bank loops stepped by a C master with no Python
  (``tests/fmus/host/loop_host.c``, the whole process); the distributed loops under libcosim, Python
  and native FMUs; the all-native bank DSC loop as an FMU Container run by ``fmpy.simulate_fmu``;
- whole ``cosim run`` processes (start-up, FMUs, run, CSV, figure);
- per-call latency of each central controller step, the muscle-level steps, the QP and one
  plant step (library calls), of one no-op pythonfmu FMU cycle (set + doStep + get), of one
  Plant FMU cycle, Python and native, beside the kernel's step alone, and of one central
  controller FMU cycle, Python and native;
- the speed targets, measured against (``targets``);
- with ``--against REV``, the 15 s loops at an earlier commit beside this tree's, in this run;
- the plant step's cost for 5, 10, 20 and 40 muscles on generated rigs, and on a published part of
  37 muscles (MyoSuite's arm, shoulder and elbow: 4 independent joints, 11 coupled ones);
- ``cosim check``'s wall time on rigs of up to 4 degrees of freedom and 10 muscles (target: under 10 s),
  and on that part;
- the bank layout's loops on that part (Python and native FMUs, 2 s, once).

Medians over repeated runs; the spread (min and max) is reported as the machine's noise.
``--quick`` runs 1 s loops once each, for CI (no timing is asserted anywhere).
"""

from __future__ import annotations

import argparse
import json
import platform
import statistics
import subprocess
import sys
import tempfile
import time
import timeit
from functools import partial
from pathlib import Path
from typing import Any

import numpy as np

__all__ = ["main", "measure"]


def _stats(samples: list[float]) -> dict:
    return {"median": statistics.median(samples), "min": min(samples), "max": max(samples), "n": len(samples)}


def _timed(fn, repeats: int) -> dict:
    samples = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        samples.append(time.perf_counter() - start)
    return _stats(samples)


def _latency_us(fn, number: int, repeats: int) -> dict:
    return _stats([t / number * 1e6 for t in timeit.repeat(fn, number=number, repeat=repeats)])


#: The layouts a loop is measured in: the muscle controllers' layout and whether the FMUs are the
#: native ones (C, ``cosim build --native``: all nine).
LAYOUTS = (("distributed", False), ("bank", False), ("bank", True), ("distributed", True))


def loops(stop_time: float, repeats: int, rig: str = "paper", layouts=LAYOUTS) -> list[dict]:
    import cosim
    from cosim.direct import run_direct
    from cosim.fmucache import project_fmu_dir

    rows = []
    for loop in ("cfc", "dsc", "adsc"):
        friction = "low" if loop != "adsc" else "high"
        direct = _timed(partial(run_direct, loop, friction, stop_time, rig=rig), repeats)
        for layout, native in layouts:
            fmu_dir = project_fmu_dir(rig=rig, native=native)
            cosim.run(loop, friction, stop_time=min(stop_time, 0.2), fmu_dir=fmu_dir, layout=layout, rig=rig)  # warm
            fmi = _timed(partial(cosim.run, loop, friction, stop_time=stop_time, fmu_dir=fmu_dir, layout=layout, rig=rig), repeats)
            rows.append(
                {
                    "rig": rig,
                    "loop": loop,
                    "friction": friction,
                    "layout": layout + (", native" if native else ""),
                    "stop_time": stop_time,
                    "wall": fmi,
                    "real_time_factor": stop_time / fmi["median"],
                    "direct": direct,
                    "overhead_ratio": fmi["median"] / direct["median"],
                }
            )
    return rows


def libcosim(stop_time: float, repeats: int) -> list[dict]:
    """The distributed loops exported for libcosim (``cosim export-osp``), with the Python FMUs and the native ones."""
    try:
        import libcosimpy  # noqa: F401
    except ImportError:
        return []
    from cosim.api import friction_overrides, load_system, split_overrides
    from cosim.fmucache import project_fmu_dir
    from cosim.osp import export_osp, run_libcosim

    rows = []
    for native in (False, True):
        fmu_dir = project_fmu_dir(native=native)
        for loop in ("cfc", "dsc", "adsc"):
            friction = "low" if loop != "adsc" else "high"
            folder = Path(tempfile.mkdtemp(prefix=f"osp-{loop}-"))
            export_osp(load_system(loop), folder, fmu_dir, split_overrides(friction_overrides(friction)))
            wall = _timed(partial(run_libcosim, folder, stop_time, ["plant.alpha[1]"], 5e-3), repeats)
            rows.append({"loop": loop, "friction": friction, "layout": "distributed" + (", native" if native else ""), "wall": wall, "real_time_factor": stop_time / wall["median"]})
    return rows


def c_host(stop_time: float, repeats: int) -> list[dict]:
    """The all-native bank loops stepped by the C master of the tests (no Python in its process), each run a
    whole process (start, load the FMUs, run, print the recording), beside this master's run of the same FMUs."""
    from cosim.fmucache import project_fmu_dir
    from tests.fmus.host.plan import build_loop_host, run_capturing_the_master, write_plan

    work = Path(tempfile.mkdtemp(prefix="bench-c-host-"))
    host = build_loop_host(work)
    rows = []
    for loop in ("cfc", "dsc", "adsc"):
        friction = "low" if loop != "adsc" else "high"
        _, master, seen = run_capturing_the_master(loop=loop, friction=friction, stop_time=stop_time, fmu_dir=project_fmu_dir(native=True), layout="bank")
        plan, _ = write_plan(master, seen, work / loop)
        wall = _timed(partial(subprocess.run, [str(host), str(plan)], env={"PATH": "/usr/bin:/bin"}, check=True, capture_output=True), repeats)
        rows.append({"loop": loop, "friction": friction, "layout": "C host, bank, native", "wall": wall, "real_time_factor": stop_time / wall["median"]})
    return rows


def fmu_container(stop_time: float, repeats: int) -> list[dict]:
    """The all-native bank DSC loop as one FMU (FMU Container of fmu-manipulation-toolbox, from ``cosim
    export-ssp --native``), run by ``fmpy.simulate_fmu``; empty when the tool is not installed."""
    import shutil

    from fmpy import simulate_fmu

    from cosim.cli import main as cli

    beside = Path(sys.executable).parent / "fmucontainer"
    tool = str(beside) if beside.exists() else shutil.which("fmucontainer")
    if tool is None:
        return []
    work = Path(tempfile.mkdtemp(prefix="bench-container-"))
    ssp = work / "dsc_native.ssp"
    cli(["export-ssp", "dsc", str(ssp), "--layout", "bank", "--step", "0.001", "--native"])
    subprocess.run([tool, "-container", f"{ssp.name}:0.001", "-auto-local"], cwd=work, check=True, capture_output=True)
    container = str(work / "dsc_native.fmu")
    wall = _timed(partial(simulate_fmu, container, stop_time=stop_time, output_interval=0.005, output=["plant.alpha_m[1]"]), repeats)
    return [{"loop": "dsc", "friction": "low", "layout": "FMU Container, bank, native", "wall": wall, "real_time_factor": stop_time / wall["median"]}]


def processes(stop_time: float, repeats: int) -> list[dict]:
    """Whole ``cosim run dsc`` processes in each layout, and what a process costs before any run: starting
    Python and importing what a run imports."""
    rows = []
    for options in (["--layout", "distributed"], ["--layout", "bank"], ["--layout", "bank", "--native"]):
        out = tempfile.mkdtemp(prefix="bench-run-")
        argv = [sys.executable, "-m", "cosim.cli", "run", "dsc", *options, "--stop-time", repr(stop_time), "--out", out]
        subprocess.run([*argv[:-4], "--stop-time", "0.1", "--out", out], check=True, capture_output=True)  # the FMUs built
        wall = _timed(partial(subprocess.run, argv, check=True, capture_output=True), repeats)
        rows.append({"command": "cosim run dsc " + " ".join(options), "stop_time": stop_time, "wall": wall, "real_time_factor": stop_time / wall["median"]})
    imports = "import cosim.cli, cosim.api, fmpy, numpy, scipy, mujoco"
    wall = _timed(partial(subprocess.run, [sys.executable, "-c", imports], check=True, capture_output=True), repeats)
    rows.append({"command": f"python -c '{imports}'", "stop_time": 0.0, "wall": wall, "real_time_factor": 0.0})
    return rows


def latencies(number: int, repeats: int) -> dict:
    from controllers.adaptive import AdaptiveDSCCentral
    from controllers.cfc import CFCCentral, ForceController
    from controllers.distribution import ForceDistribution
    from controllers.dsc import DSCCentral, DSCMuscle
    from controllers.trajectory import ReferenceTrajectory
    from plant import Plant, RigParameters
    from plant import quaternion as quat

    p = RigParameters()
    a_d, w_d, wd_d = ReferenceTrajectory().at(3.0)
    alpha = quat.multiply(a_d, quat.from_rotation_vector([0.01, -0.02, 0.005]))
    omega, f = w_d + 0.01, np.full(5, 10.0)
    cfc, dsc, adsc = CFCCentral(p), DSCCentral(p), AdaptiveDSCCentral(p)
    L, qp = dsc.model.terms(alpha).L, ForceDistribution(p.f_min)
    one = (np.array([12.0]), np.array([0.1]), np.array([10.0]), np.array([0.2]))
    five = (np.full(5, 12.0), np.full(5, 0.1), np.full(5, 10.0), np.full(5, 0.2))
    dsc1, dsc5, pi1 = DSCMuscle(p), DSCMuscle(p, n=5), ForceController(p)
    plant = Plant(p)
    hold = plant.holding_voltage
    out = {
        "CFC central step": _latency_us(lambda: cfc.step(alpha, omega, a_d, w_d, wd_d), number, repeats),
        "DSC central step": _latency_us(lambda: dsc.step(alpha, omega, f, a_d, w_d, wd_d, 5e-3), number, repeats),
        "adaptive DSC central step": _latency_us(lambda: adsc.step(alpha, omega, f, a_d, w_d, wd_d, 5e-3), number, repeats),
        "QP (eq. 14)": _latency_us(lambda: qp(L, np.array([0.1, -0.2, 0.01])), number, repeats),
        "DSC muscle step (1 muscle)": _latency_us(lambda: dsc1.step(*one, 1e-3), number, repeats),
        "DSC muscle step (bank of 5)": _latency_us(lambda: dsc5.step(*five, 1e-3), number, repeats),
        "PI force step (1 muscle)": _latency_us(lambda: pi1.step(one[0], one[2], 1e-3), number, repeats),
        "plant step (1 ms, 2 RK4 substeps)": _latency_us(partial(plant.step, hold, 1e-3), number, repeats),
    }
    out["no-op pythonfmu FMU cycle (set + doStep + get)"] = _noop_cycle(number, repeats)
    out.update(fmu_cycles(number, repeats))
    out.update(central_cycles(number // 4, repeats))
    out.update(arm_latencies(number, repeats))
    return out


def fmu_cycles(number: int, repeats: int) -> dict:
    """One Plant FMU cycle (fmi2SetReal of the voltages, fmi2DoStep of 1 ms, fmi2GetReal of every output)
    through ctypes, Python and native, beside the kernel's step called alone through ctypes and one
    empty ctypes FMI call (fmi2GetReal of nothing): what the native FMU adds to the kernel is the
    cycle minus the kernel's step minus two empty calls (the cycle makes three calls, the kernel one)."""
    from ctypes import c_double, c_uint

    from cosim.fmi import FMUFile, Instance
    from cosim.fmucache import project_fmu_dir
    from plant import Plant

    plant = Plant("paper")
    hold = plant.holding_voltage.copy()
    kernel = plant._kernel
    x_ptr, v_ptr, substeps = plant.x.ctypes.data, hold.ctypes.data, plant.substeps
    out = {"kernel step alone (msk_plant_step through ctypes)": _latency_us(lambda: kernel.lib.msk_plant_step(kernel.ref, x_ptr, v_ptr, 1e-3, substeps), number, repeats)}
    for label, native in (("Python", False), ("native", True)):
        folder = project_fmu_dir(native=native)
        fmu = FMUFile(folder / "Plant.fmu", Path(tempfile.mkdtemp(prefix="bench-plant-")))
        instance = Instance("plant", fmu, 1e-3)
        instance.bind([f"v[{i}]" for i in range(1, 6)], [v.name for v in fmu.md.modelVariables if v.causality == "output"])
        instance.inputs[:] = hold
        instance.enter_initialization(0.0, 1e9)
        instance.exit_initialization()
        clock = iter(range(10**9))
        out[f"{label} Plant FMU cycle (set + doStep + get, ctypes)"] = _latency_us(lambda instance=instance, clock=clock: instance.do_step(next(clock) * 1e-3), number, repeats)
        if native:
            empty_vr, empty = (c_uint * 1)(), (c_double * 1)()
            get = instance.slave.fmi2GetReal
            component = instance.slave.component
            out["empty FMI call (fmi2GetReal of nothing, ctypes)"] = _latency_us(partial(get, component, empty_vr, 0, empty), number, repeats)
        instance.close()
    return out


def central_cycles(number: int, repeats: int) -> dict:
    """One central controller FMU cycle (fmi2SetReal of its inputs, fmi2DoStep of 5 ms, fmi2GetReal of its
    outputs) through ctypes, the Python FMU and the native one, on the paper rig at a pose off its trajectory."""
    from controllers.trajectory import ReferenceTrajectory
    from cosim.fmi import FMUFile, Instance
    from cosim.fmucache import project_fmu_dir
    from plant import quaternion as quat

    a_d, w_d, wd_d = ReferenceTrajectory().at(3.0)
    alpha = quat.multiply(a_d, quat.from_rotation_vector([0.01, -0.02, 0.005]))
    values = {"alpha": alpha, "omega": w_d + 0.01, "f": np.full(5, 10.0), "alpha_d": a_d, "omega_d": w_d, "omega_dot_d": wd_d}
    out = {}
    for name in ("CFC", "DSC", "AdaptiveDSC"):
        for label, native in (("Python", False), ("native", True)):
            fmu = FMUFile(project_fmu_dir(native=native) / f"{name}.fmu", Path(tempfile.mkdtemp(prefix="bench-central-")))
            inputs = [v.name for v in fmu.md.modelVariables if v.causality == "input"]
            instance = Instance(name.lower(), fmu, 5e-3)
            instance.bind(inputs, [v.name for v in fmu.md.modelVariables if v.causality == "output" and v.type == "Real"])
            instance.inputs[:] = [values[n.split("[")[0]][int(n.split("[")[1][:-1]) - 1] for n in inputs]
            instance.enter_initialization(0.0, 1e9)
            instance.write_inputs()
            instance.exit_initialization()
            clock = iter(range(10**9))
            out[f"{label} {name} FMU cycle (set + doStep + get, ctypes)"] = _latency_us(lambda instance=instance, clock=clock: instance.do_step(next(clock) * 5e-3), number, repeats)
            instance.close()
    return out


def arm_latencies(number: int, repeats: int) -> dict:
    """The plant step and the central steps on the shipped two-joint arm (4 dofs, 9 muscles)."""
    from controllers import RigTrajectory
    from controllers.adaptive import AdaptiveDSCCentral
    from controllers.cfc import CFCCentral
    from controllers.dsc import DSCCentral
    from plant import Plant, load_rig

    rig = load_rig("arm")
    a_d, w_d, wd_d = RigTrajectory(rig).at(3.0)
    alpha, omega, f = a_d + np.array([0.0, 0.01, -0.01, 0.0, 0.02]), w_d + 0.01, np.full(rig.n_muscles, 10.0)
    alpha[:4] /= np.linalg.norm(alpha[:4])
    cfc, dsc, adsc = CFCCentral(rig), DSCCentral(rig), AdaptiveDSCCentral(rig)
    plant = Plant(rig)
    hold = plant.holding_voltage
    return {
        "arm: plant step (1 ms, 2 RK4 substeps)": _latency_us(partial(plant.step, hold, 1e-3), number, repeats),
        "arm: CFC central step": _latency_us(lambda: cfc.step(alpha, omega, a_d, w_d, wd_d), number, repeats),
        "arm: DSC central step": _latency_us(lambda: dsc.step(alpha, omega, f, a_d, w_d, wd_d, 5e-3), number, repeats),
        "arm: adaptive DSC central step": _latency_us(lambda: adsc.step(alpha, omega, f, a_d, w_d, wd_d, 5e-3), number, repeats),
    }


def _noop_cycle(number: int, repeats: int) -> dict:
    from cosim.fmi import FMUFile, Instance
    from fmus.build import build_script

    folder = Path(tempfile.mkdtemp(prefix="bench-noop-"))
    script = Path(__file__).resolve().parent.parent / "tests" / "cosim" / "tiny_gain.py"
    fmu = FMUFile(build_script(script, "Gain", folder), folder)
    instance = Instance("noop", fmu, 1e-3)
    instance.bind(["u"], ["y"])
    instance.enter_initialization(0.0, 1e9)
    instance.exit_initialization()
    clock = iter(range(10**9))
    result = _latency_us(lambda instance=instance, clock=clock: instance.do_step(next(clock) * 1e-3), number, repeats)
    instance.close()
    return result


def plant_scaling(number: int, repeats: int) -> list[dict]:
    """The plant step and each central step (library calls, the compiled laws) on the paper rig's ball joint
    with 5, 10, 20 and 40 muscles in a ring (alternate pairs eccentric), at a pose off the trajectory."""
    from controllers.trajectory import ReferenceTrajectory
    from plant import quaternion as quat

    a_d, w_d, wd_d = ReferenceTrajectory().at(3.0)
    alpha = quat.multiply(a_d, quat.from_rotation_vector([0.01, -0.02, 0.005]))
    omega = w_d + 0.01
    return [_steps(_ring_rig(m), (alpha, omega, a_d, w_d, wd_d), number, repeats) | {"muscles": m} for m in (5, 10, 20, 40)]


def _steps(rig, state: tuple, number: int, repeats: int) -> dict:
    """The plant step and each central step of ``rig`` at ``state`` (alpha, omega, alpha_d, omega_d, omega_dot_d)."""
    from controllers.adaptive import AdaptiveDSCCentral
    from controllers.cfc import CFCCentral
    from controllers.dsc import DSCCentral
    from plant import Plant

    alpha, omega, a_d, w_d, wd_d = state
    plant = Plant(rig)
    hold = plant.holding_voltage
    f = np.full(rig.n_muscles, 10.0)
    cfc, dsc, adsc = CFCCentral(rig), DSCCentral(rig), AdaptiveDSCCentral(rig)
    return {
        "step_us": _latency_us(partial(plant.step, hold, 1e-3), number, repeats),
        "cfc_us": _latency_us(lambda: cfc.step(alpha, omega, a_d, w_d, wd_d), number, repeats),
        "dsc_us": _latency_us(lambda: dsc.step(alpha, omega, f, a_d, w_d, wd_d, 5e-3), number, repeats),
        "adsc_us": _latency_us(lambda: adsc.step(alpha, omega, f, a_d, w_d, wd_d, 5e-3), number, repeats),
    }


def published(number: int, repeats: int) -> tuple[dict, list[dict], list[dict]]:
    """On MyoSuite's arm, shoulder and elbow, imported (tests/myosuite.py; 37 muscles, 4 independent joints): the
    plant and central steps, ``cosim check dsc``, and the bank loops (Python and native FMUs, 2 s, once)."""
    from tests.myosuite import shoulder_part

    with tempfile.TemporaryDirectory(prefix="bench-myoarm-") as folder:
        part = str(shoulder_part(Path(folder))[1])
        scaling = _scaling_row(part, "MyoArm shoulder-elbow", number // 10, repeats)
        check = checks(False, [("MyoArm shoulder-elbow, 37 muscles", part, "dsc")])
        return scaling, check, loops(2.0, 1, part, (("bank", False), ("bank", True)))


def _scaling_row(path: str, label: str, number: int, repeats: int) -> dict:
    """:func:`_steps` on a rig file, 3 s into its default trajectory, a little off it."""
    from controllers.feasibility import default_trajectory
    from plant import load_rig

    rig = load_rig(path)
    a_d, w_d, wd_d = default_trajectory(rig).trajectory.at(3.0)
    return _steps(rig, (a_d + 0.01, w_d + 0.01, a_d, w_d, wd_d), max(number, 20), repeats) | {"muscles": rig.n_muscles, "rig": label}


def _ring_rig(m: int):
    """The paper rig's ball joint with ``m`` muscles in a ring, alternate pairs eccentric (as muscles 1 and 2)."""
    from plant import Rig, RigParameters

    az = np.linspace(0.0, 2 * np.pi, m, endpoint=False)
    origins = np.column_stack([0.12 * np.cos(az), 0.12 * np.sin(az), np.full(m, -0.03)])
    twist = np.where(np.arange(m) % 2 == 0, 0.35, -0.35)
    insertions = np.column_stack([0.04 * np.cos(az + twist), 0.04 * np.sin(az + twist), np.full(m, 0.10)])
    return Rig.from_parameters(RigParameters(origins=origins, insertions=insertions))


def checks(quick: bool, cases=None) -> list[dict]:
    """Wall time of ``cosim check`` (:func:`controllers.stability.loop_stability`: a run and its Jacobians every 0.25 s)
    on the paper rig, the arm (4 dof, 9 muscles) and a ball joint with 10 muscles (target: under 10 s each), or on
    ``cases`` (name, rig, loop)."""
    from controllers.gains import loop_defaults
    from controllers.stability import loop_stability

    if cases is None:
        cases = (
            [("paper", "paper", "dsc")] if quick else [("paper", "paper", "dsc"), ("paper", "paper", "adsc"), ("arm", "arm", "dsc"), ("arm", "arm", "adsc"), ("ball, 10 muscles", _ring_rig(10), "dsc")]
        )
    rows = []
    for name, rig, loop in cases:
        gains = loop_defaults(loop, rig)[0]  # the rig's default gains, derived once
        loop_stability(loop, rig, stop_time=0.1, **gains)  # and its model
        start = time.perf_counter()
        result = loop_stability(loop, rig, stop_time=1.0 if quick else None, **gains)
        rows.append({"rig": name, "loop": loop, "seconds": time.perf_counter() - start, "poses": len(result.poses), "stable": result.stable})
    return rows


def measure(quick: bool = False) -> dict:
    stop, repeats, number = (1.0, 1, 200) if quick else (15.0, 3, 2000)
    results: dict[str, Any] = {
        "machine": {"python": platform.python_version(), "processor": platform.processor() or platform.machine(), "cores": __import__("os").cpu_count()},
        "quick": quick,
        "loops": loops(stop, repeats) + loops(stop, repeats, "arm", LAYOUTS[:3]),
        "libcosim": libcosim(stop, repeats),
        "c_host": c_host(stop, repeats),
        "fmu_container": fmu_container(stop, repeats),
        "processes": processes(stop, 1 if quick else repeats),
        "latency_us": latencies(number, 3 if not quick else 1),
        "plant_scaling": plant_scaling(number, 3 if not quick else 1),
        "checks": checks(quick),
    }
    if not quick:  # minutes: a full run only
        scaling, check, published_loops = published(number, repeats)
        results["plant_scaling"].append(scaling)
        results["checks"] += check
        results["published_loops"] = published_loops
    results["targets"] = targets(results)
    return results


def targets(r: dict) -> list[dict]:
    """The speed targets, each with what was measured and whether it is met (paper rig, 15 s scenario).

    Where a target compares two ways of running, both were measured in this run: the machine's speed
    drifts by a factor of two between days, a ratio within one run does not."""
    rows = []

    def target(what: str, value: float, unit: str, met: bool) -> None:
        rows.append({"target": what, "value": value, "unit": unit, "met": bool(met)})

    paper = {(row["loop"], row["layout"]): row for row in r["loops"] if row["rig"] == "paper"}
    for row in r["loops"]:
        if row["rig"] != "paper":
            continue
        if row["layout"] == "bank":
            target(f"Python FMUs, {row['loop']}: bank / direct <= 1.3", row["overhead_ratio"], "", row["overhead_ratio"] <= 1.3)
            target(f"Python FMUs, {row['loop']}: in process, bank >= 15x real time", row["real_time_factor"], "x", row["real_time_factor"] >= 15.0)
        if row["layout"] == "bank, native":
            share = row["wall"]["median"] / paper[(row["loop"], "bank")]["wall"]["median"]
            target(f"all native, {row['loop']}: in process, bank <= 1/3 of the Python FMUs' bank loop", share, "", share <= 1 / 3)
    for row in r.get("c_host", []):
        share = row["wall"]["median"] / paper[(row["loop"], "bank")]["wall"]["median"]
        target(f"all native, {row['loop']}: the C host's whole process <= 1/5 of the Python FMUs' bank loop", share, "", share <= 0.2)
    for row in r["libcosim"]:
        if row["layout"] == "distributed, native":
            ratio = row["wall"]["median"] / paper[(row["loop"], "distributed, native")]["wall"]["median"]
            target(f"all native, {row['loop']}: libcosim / this master (distributed) <= 1.5", ratio, "", ratio <= 1.5)
    lat = r["latency_us"]
    added = (
        lat["native Plant FMU cycle (set + doStep + get, ctypes)"]["median"]
        - lat["kernel step alone (msk_plant_step through ctypes)"]["median"]
        - 2 * lat["empty FMI call (fmi2GetReal of nothing, ctypes)"]["median"]
    )
    target("native Plant FMU: set + doStep + get beyond the kernel's step <= 2 us", added, "us", added <= 2.0)
    plant = lat["native Plant FMU cycle (set + doStep + get, ctypes)"]["median"]
    for name in ("CFC", "DSC", "AdaptiveDSC"):
        ratio = lat[f"native {name} FMU cycle (set + doStep + get, ctypes)"]["median"] / plant
        target(f"native {name} FMU cycle within 3x of the native Plant's 1 ms cycle", ratio, "", ratio <= 3.0)
    whole = {row["command"]: row for row in r["processes"]}
    if "cosim run dsc --layout bank --native" in whole:
        native, python = whole["cosim run dsc --layout bank --native"], whole["cosim run dsc --layout bank"]
        share = native["wall"]["median"] / python["wall"]["median"]
        target("`cosim run dsc --layout bank --native` / `cosim run dsc --layout bank`, whole processes, <= 1/2", share, "", share <= 0.5)
    return rows


_TIMED_LOOP = """
import sys, time
sys.meta_path[:] = [f for f in sys.meta_path if "editable" not in type(f).__module__.lower()]
sys.path.insert(0, sys.argv[1])
import cosim
fmu_dir, loop, stop, repeats = sys.argv[2], sys.argv[3], float(sys.argv[4]), int(sys.argv[5])
friction = "high" if loop == "adsc" else "low"
cosim.run(loop, friction, stop_time=0.2, fmu_dir=fmu_dir, layout="bank")
walls = []
for _ in range(repeats):
    start = time.perf_counter()
    cosim.run(loop, friction, stop_time=stop, fmu_dir=fmu_dir, layout="bank")
    walls.append(time.perf_counter() - start)
print(" ".join(map(repr, walls)))
"""

_TIMED_CENTRAL = """
import sys, timeit
sys.meta_path[:] = [f for f in sys.meta_path if "editable" not in type(f).__module__.lower()]
sys.path.insert(0, sys.argv[1])
import numpy as np
from controllers.adaptive import AdaptiveDSCCentral
from controllers.cfc import CFCCentral
from controllers.dsc import DSCCentral
from controllers.trajectory import ReferenceTrajectory
from plant import RigParameters
from plant import quaternion as quat
p, number = RigParameters(), int(sys.argv[2])
a_d, w_d, wd_d = ReferenceTrajectory().at(3.0)
alpha = quat.multiply(a_d, quat.from_rotation_vector([0.01, -0.02, 0.005]))
omega, f = w_d + 0.01, np.full(5, 10.0)
cfc, dsc, adsc = CFCCentral(p), DSCCentral(p), AdaptiveDSCCentral(p)
calls = (lambda: cfc.step(alpha, omega, a_d, w_d, wd_d), lambda: dsc.step(alpha, omega, f, a_d, w_d, wd_d, 5e-3), lambda: adsc.step(alpha, omega, f, a_d, w_d, wd_d, 5e-3))
print(" ".join(repr(min(timeit.repeat(call, number=number, repeat=3)) / number * 1e6) for call in calls))
"""

_BUILD_ONE = """
import sys
sys.meta_path[:] = [f for f in sys.meta_path if "editable" not in type(f).__module__.lower()]
sys.path.insert(0, sys.argv[1])
from pathlib import Path
from fmus.build import build_fmu
if len(sys.argv) == 3:
    from fmus import FMUS
    print(" ".join(FMUS))
else:
    build_fmu(sys.argv[3], Path(sys.argv[2]))
"""


def against(rev: str, stop_time: float, repeats: int) -> list[dict]:
    """The paper rig's 15 s loops in process (bank layout) at commit ``rev`` and at this tree, side by side
    in this run: each loop in its own process, the two codes alternating, ``repeats`` runs each (best kept).
    The earlier commit runs from a git worktree with this environment's packages."""
    from cosim.fmucache import project_fmu_dir

    root = Path(__file__).resolve().parent.parent
    here = project_fmu_dir()
    work = Path(tempfile.mkdtemp(prefix="bench-against-"))
    tree, old_fmus = work / "tree", work / "fmus"
    subprocess.run(["git", "worktree", "add", "--detach", str(tree), rev], cwd=root, check=True, capture_output=True)
    try:
        names = subprocess.run([sys.executable, "-c", _BUILD_ONE, str(tree), str(old_fmus)], check=True, capture_output=True, text=True).stdout.split()
        for name in names:  # one process per FMU: an earlier build may not have survived several in one
            subprocess.run([sys.executable, "-c", _BUILD_ONE, str(tree), str(old_fmus), name], check=True, capture_output=True)
        rows = []
        for loop in ("cfc", "dsc", "adsc"):
            walls = {}
            for label, code, fmu_dir in ((rev, tree, old_fmus), ("this tree", root, here)):
                done = subprocess.run([sys.executable, "-c", _TIMED_LOOP, str(code), str(fmu_dir), loop, repr(stop_time), str(repeats)], check=True, capture_output=True, text=True)
                walls[label] = min(float(x) for x in done.stdout.split())
            rows.append({"loop": loop, "stop_time": stop_time, "earlier": rev, "earlier_best": walls[rev], "now_best": walls["this tree"]})
        steps = {}
        for label, code in ((rev, tree), ("this tree", root)):  # the library's central steps, each tree in its own process
            done = subprocess.run([sys.executable, "-c", _TIMED_CENTRAL, str(code), "2000"], check=True, capture_output=True, text=True)
            steps[label] = [float(x) for x in done.stdout.split()]
        for k, law in enumerate(("CFC", "DSC", "adaptive DSC")):
            rows.append({"loop": f"{law} central step (us)", "stop_time": 0.0, "earlier": rev, "earlier_best": steps[rev][k], "now_best": steps["this tree"][k]})
        return rows
    finally:
        subprocess.run(["git", "worktree", "remove", "--force", str(tree)], cwd=root, check=False, capture_output=True)


def table(r: dict) -> str:
    def spread(s):
        return f"{s['median']:.3g} ({s['min']:.3g}-{s['max']:.3g})"

    lines = ["| rig | loop | layout | wall (s), median (min-max) | real-time factor | direct, no FMI (s) | master / direct |", "| --- | --- | --- | --- | --- | --- | --- |"]
    for row in r["loops"]:
        lines.append(
            f"| {row.get('rig', 'paper')} | {row['loop']} ({row['friction']}) | {row['layout']} | {spread(row['wall'])} | {row['real_time_factor']:.1f}x | {spread(row['direct'])} | {row['overhead_ratio']:.2f} |"
        )
    for row in r["libcosim"]:
        lines.append(f"| paper | {row['loop']} ({row['friction']}) | libcosim, {row['layout']} | {spread(row['wall'])} | {row['real_time_factor']:.1f}x | | |")
    for row in r.get("published_loops", []):
        lines.append(
            f"| MyoArm shoulder-elbow | {row['loop']} ({row['friction']}) | {row['layout']}, {row['stop_time']:g} s | {spread(row['wall'])} | {row['real_time_factor']:.2f}x | {spread(row['direct'])} | {row['overhead_ratio']:.2f} |"
        )
    for row in r.get("c_host", []) + r.get("fmu_container", []):
        lines.append(f"| paper | {row['loop']} ({row['friction']}) | {row['layout']} | {spread(row['wall'])} | {row['real_time_factor']:.1f}x | | |")
    lines += ["", "| whole process | wall (s) | real-time factor |", "| --- | --- | --- |"]
    lines += [
        f"| `{row['command']}` ({row['stop_time']:g} s) | {spread(row['wall'])} | {row['real_time_factor']:.1f}x |"
        if row["stop_time"]
        else f"| `{row['command']}` (start-up) | {spread(row['wall'])} | |"
        for row in r["processes"]
    ]
    lines += ["", "| call | latency (us), median (min-max) |", "| --- | --- |"]
    lines += [f"| {name} | {spread(s)} |" for name, s in r["latency_us"].items()]
    lines += ["", "| muscles | plant step (us) | per muscle (us) | CFC central step (us) | DSC central step (us) | adaptive DSC central step (us) |", "| --- | --- | --- | --- | --- | --- |"]
    lines += [
        f"| {_muscles_label(row)} | {spread(row['step_us'])} | {row['step_us']['median'] / row['muscles']:.2f} | {spread(row['cfc_us'])} | {spread(row['dsc_us'])} | {spread(row['adsc_us'])} |"
        for row in r["plant_scaling"]
    ]
    lines += ["", "| cosim check: rig | loop | poses | wall (s) | verdict |", "| --- | --- | --- | --- | --- |"]
    lines += [f"| {row['rig']} | {row['loop']} | {row['poses']} | {row['seconds']:.2f} | {'stable' if row['stable'] else 'not stable'} |" for row in r["checks"]]
    lines += ["", "| target | measured | met |", "| --- | --- | --- |"]
    lines += [f"| {row['target']} | {row['value']:.3g}{row['unit']} | {'yes' if row['met'] else 'no'} |" for row in r["targets"]]
    if r.get("against"):
        lines += ["", "| loop, 15 s, bank, Python FMUs, in process; the library's central steps | earlier commit (best) | this tree (best) | change |", "| --- | --- | --- | --- |"]
        lines += [f"| {row['loop']} | {row['earlier']}: {row['earlier_best']:.3f} | {row['now_best']:.3f} | {100 * (row['now_best'] / row['earlier_best'] - 1):+.0f} % |" for row in r["against"]]
    return "\n".join(lines)


def _muscles_label(row: dict) -> str:
    return f"{row['muscles']} ({row['rig']})" if "rig" in row else str(row["muscles"])


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m benchmarks", description=__doc__.split("\n\n")[0])
    parser.add_argument("--quick", action="store_true", help="1 s loops, one repeat: a smoke run for CI")
    parser.add_argument("--out", default="benchmarks/results.json", help="JSON file to write (default: benchmarks/results.json)")
    parser.add_argument("--against", metavar="REV", default=None, help="also run the 15 s loops (bank, in process) at this git commit, side by side in this run")
    parser.add_argument("--published", metavar="REV", default=None, help="only the published models (benchmarks/published.py) at this git commit and at this tree, side by side")
    parser.add_argument("--steps", type=int, default=None, metavar="ROUNDS", help="with --published: the plant and central steps alone, the two trees alternating for this many rounds (medians)")
    args = parser.parse_args(argv)
    if args.published:
        from .published import published_against, published_table, steps_against

        rows = steps_against(args.published, args.steps) if args.steps else published_against(args.published)
        print(published_table(rows))
        default = "benchmarks/published-steps.json" if args.steps else "benchmarks/published.json"
        out = Path(args.out if args.out != parser.get_default("out") else default)
        out.write_text(json.dumps({"against": args.published, "rows": rows}, indent=2) + "\n")
        print(f"\nwrote {out}")
        return 0
    results = measure(args.quick)
    if args.against:
        results["against"] = against(args.against, 1.0 if args.quick else 15.0, 1 if args.quick else 3)
    print(table(results))
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(results, indent=2) + "\n")
    print(f"\nwrote {args.out}")
    return 0

"""What the co-simulation costs, measured: ``python -m benchmarks [--quick] [--out FILE]``.

- each 15 s loop (CFC, DSC, adaptive DSC) through the FMPy master, distributed and bank
  layouts, as wall time and real-time factor; the same loop with the library called
  directly (no FMI), giving the master's overhead ratio; the distributed loops under libcosim;
- whole ``cosim run`` processes (start-up, FMUs, run, CSV, figure);
- per-call latency of each central controller step, the muscle-level steps, the QP and one
  plant step (library calls), and of one no-op pythonfmu FMU cycle (set + doStep + get);
- the plant step's cost for 5, 10, 20 and 40 muscles on generated rigs;
- ``cosim check``'s wall time on rigs of up to 4 degrees of freedom and 10 muscles (target: under 10 s).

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
from pathlib import Path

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


def loops(stop_time: float, repeats: int, fmu_dir: Path, rig: str = "paper") -> list[dict]:
    import cosim
    from cosim.direct import run_direct

    rows = []
    for loop in ("cfc", "dsc", "adsc"):
        friction = "low" if loop != "adsc" else "high"
        direct = _timed(lambda: run_direct(loop, friction, stop_time, rig=rig), repeats)
        for layout in ("distributed", "bank"):
            cosim.run(loop, friction, stop_time=min(stop_time, 0.2), fmu_dir=fmu_dir, layout=layout, rig=rig)  # warm
            fmi = _timed(lambda: cosim.run(loop, friction, stop_time=stop_time, fmu_dir=fmu_dir, layout=layout, rig=rig), repeats)
            rows.append(
                {
                    "rig": rig, "loop": loop, "friction": friction, "layout": layout, "stop_time": stop_time, "wall": fmi,
                    "real_time_factor": stop_time / fmi["median"], "direct": direct, "overhead_ratio": fmi["median"] / direct["median"],
                }
            )
    return rows


def libcosim(stop_time: float, repeats: int, fmu_dir: Path) -> list[dict]:
    try:
        import libcosimpy  # noqa: F401
    except ImportError:
        return []
    from cosim.api import friction_overrides, load_system, split_overrides
    from cosim.osp import export_osp, run_libcosim

    rows = []
    for loop in ("cfc", "dsc", "adsc"):
        friction = "low" if loop != "adsc" else "high"
        folder = Path(tempfile.mkdtemp(prefix=f"osp-{loop}-"))
        export_osp(load_system(loop), folder, fmu_dir, split_overrides(friction_overrides(friction)))
        wall = _timed(lambda: run_libcosim(folder, stop_time, ["plant.alpha[1]"], 5e-3), repeats)
        rows.append({"loop": loop, "friction": friction, "layout": "distributed", "wall": wall, "real_time_factor": stop_time / wall["median"]})
    return rows


def processes(stop_time: float, repeats: int) -> list[dict]:
    rows = []
    for layout in ("distributed", "bank"):
        out = tempfile.mkdtemp(prefix="bench-run-")
        argv = [sys.executable, "-m", "cosim.cli", "run", "dsc", "--layout", layout, "--stop-time", repr(stop_time), "--out", out]
        wall = _timed(lambda: subprocess.run(argv, check=True, capture_output=True), repeats)
        rows.append({"command": f"cosim run dsc --layout {layout}", "stop_time": stop_time, "wall": wall, "real_time_factor": stop_time / wall["median"]})
    return rows


def latencies(number: int, repeats: int, fmu_dir: Path) -> dict:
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
    one = [np.array([12.0]), np.array([0.1]), np.array([10.0]), np.array([0.2])]
    five = [np.full(5, x[0]) for x in one]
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
        "plant step (1 ms, 2 RK4 substeps)": _latency_us(lambda: plant.step(hold, 1e-3), number, repeats),
    }
    out["no-op pythonfmu FMU cycle (set + doStep + get)"] = _noop_cycle(number, repeats)
    out.update(arm_latencies(number, repeats))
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
        "arm: plant step (1 ms, 2 RK4 substeps)": _latency_us(lambda: plant.step(hold, 1e-3), number, repeats),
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
    result = _latency_us(lambda: instance.do_step(next(clock) * 1e-3), number, repeats)
    instance.close()
    return result


def plant_scaling(number: int, repeats: int) -> list[dict]:
    from plant import Plant, RigParameters

    rows = []
    for m in (5, 10, 20, 40):
        az = np.linspace(0.0, 2 * np.pi, m, endpoint=False)
        origins = np.column_stack([0.12 * np.cos(az), 0.12 * np.sin(az), np.full(m, -0.03)])
        twist = np.where(np.arange(m) % 2 == 0, 0.35, -0.35)  # alternate eccentric pairs, as muscles 1 and 2
        insertions = np.column_stack([0.04 * np.cos(az + twist), 0.04 * np.sin(az + twist), np.full(m, 0.10)])
        plant = Plant(RigParameters(origins=origins, insertions=insertions))
        hold = plant.holding_voltage
        rows.append({"muscles": m, "step_us": _latency_us(lambda: plant.step(hold, 1e-3), number, repeats)})
    return rows


def _ring_rig(m: int):
    """The paper rig's ball joint with ``m`` muscles in a ring, alternate pairs eccentric (as muscles 1 and 2)."""
    from plant import Rig, RigParameters

    az = np.linspace(0.0, 2 * np.pi, m, endpoint=False)
    origins = np.column_stack([0.12 * np.cos(az), 0.12 * np.sin(az), np.full(m, -0.03)])
    twist = np.where(np.arange(m) % 2 == 0, 0.35, -0.35)
    insertions = np.column_stack([0.04 * np.cos(az + twist), 0.04 * np.sin(az + twist), np.full(m, 0.10)])
    return Rig.from_parameters(RigParameters(origins=origins, insertions=insertions))


def checks(quick: bool) -> list[dict]:
    """Wall time of ``cosim check`` (:func:`controllers.stability.loop_stability`: a run and its Jacobians every 0.25 s)
    on the paper rig, the arm (4 dof, 9 muscles) and a ball joint with 10 muscles; target: under 10 s each."""
    from controllers.stability import loop_stability

    cases = [("paper", "paper", "dsc")] if quick else [("paper", "paper", "dsc"), ("paper", "paper", "adsc"), ("arm", "arm", "dsc"), ("arm", "arm", "adsc"), ("ball, 10 muscles", _ring_rig(10), "dsc")]
    rows = []
    for name, rig, loop in cases:
        loop_stability(loop, rig, stop_time=0.1)  # the rig's default gains and model, derived once
        start = time.perf_counter()
        result = loop_stability(loop, rig, stop_time=1.0 if quick else None)
        rows.append({"rig": name, "loop": loop, "seconds": time.perf_counter() - start, "poses": len(result.poses), "stable": result.stable})
    return rows


def measure(quick: bool = False) -> dict:
    from cosim.fmucache import project_fmu_dir

    fmu_dir = project_fmu_dir()
    stop, repeats, number = (1.0, 1, 200) if quick else (15.0, 3, 2000)
    return {
        "machine": {"python": platform.python_version(), "processor": platform.processor() or platform.machine(), "cores": __import__("os").cpu_count()},
        "quick": quick,
        "loops": loops(stop, repeats, fmu_dir) + loops(stop, repeats, project_fmu_dir(rig="arm"), "arm"),
        "libcosim": libcosim(stop, repeats, fmu_dir),
        "processes": processes(stop, 1 if quick else repeats),
        "latency_us": latencies(number, 3 if not quick else 1, fmu_dir),
        "plant_scaling": plant_scaling(number, 3 if not quick else 1),
        "checks": checks(quick),
    }


def table(r: dict) -> str:
    def spread(s):
        return f"{s['median']:.3g} ({s['min']:.3g}-{s['max']:.3g})"

    lines = ["| rig | loop | layout | wall (s), median (min-max) | real-time factor | direct, no FMI (s) | master / direct |", "| --- | --- | --- | --- | --- | --- | --- |"]
    for row in r["loops"]:
        lines.append(f"| {row.get('rig', 'paper')} | {row['loop']} ({row['friction']}) | {row['layout']} | {spread(row['wall'])} | {row['real_time_factor']:.1f}x | {spread(row['direct'])} | {row['overhead_ratio']:.2f} |")
    for row in r["libcosim"]:
        lines.append(f"| paper | {row['loop']} ({row['friction']}) | libcosim, distributed | {spread(row['wall'])} | {row['real_time_factor']:.1f}x | | |")
    lines += ["", "| whole process | wall (s) | real-time factor |", "| --- | --- | --- |"]
    lines += [f"| `{row['command']}` ({row['stop_time']:g} s) | {spread(row['wall'])} | {row['real_time_factor']:.1f}x |" for row in r["processes"]]
    lines += ["", "| call | latency (us), median (min-max) |", "| --- | --- |"]
    lines += [f"| {name} | {spread(s)} |" for name, s in r["latency_us"].items()]
    lines += ["", "| muscles | plant step (us) | per muscle (us) |", "| --- | --- | --- |"]
    lines += [f"| {row['muscles']} | {spread(row['step_us'])} | {row['step_us']['median'] / row['muscles']:.2f} |" for row in r["plant_scaling"]]
    lines += ["", "| cosim check: rig | loop | poses | wall (s) | verdict |", "| --- | --- | --- | --- | --- |"]
    lines += [f"| {row['rig']} | {row['loop']} | {row['poses']} | {row['seconds']:.2f} | {'stable' if row['stable'] else 'not stable'} |" for row in r["checks"]]
    return "\n".join(lines)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m benchmarks", description=__doc__.split("\n\n")[0])
    parser.add_argument("--quick", action="store_true", help="1 s loops, one repeat: a smoke run for CI")
    parser.add_argument("--out", default="benchmarks/results.json", help="JSON file to write (default: benchmarks/results.json)")
    args = parser.parse_args(argv)
    results = measure(args.quick)
    print(table(results))
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(results, indent=2) + "\n")
    print(f"\nwrote {args.out}")
    return 0

"""The paper's loops without Python: every FMU native (cosim build --native), stepped by a C master
(tests/fmus/host/loop_host.c) in a process whose environment names no Python, equal to this project's
master stepping the same FMUs."""

from __future__ import annotations

import subprocess
from pathlib import Path

import numpy as np
import pytest

from cosim.fmucache import project_fmu_dir
from tests.fmus.host.plan import build_loop_host, run_capturing_the_master, write_plan


@pytest.fixture(scope="module")
def loop_host(tmp_path_factory) -> Path:
    return build_loop_host(tmp_path_factory.mktemp("loop-host"))


#: A rig with a coupled joint (its elbow follows its wrist): the native FMUs' reduced coordinates in the C host.
COUPLED = str(Path(__file__).resolve().parents[1] / "data" / "coupled" / "coupled_arm.xml")


@pytest.fixture(scope="module")
def native_dirs() -> dict[str, Path]:
    return {rig: project_fmu_dir(rig=rig, native=True) for rig in ("paper", "arm", COUPLED)}


CASES = [(rig, loop, "bank") for rig in ("paper", "arm") for loop in ("dsc", "adsc")]
#: Every other kind of native FMU in the C host too: CFC with the CFCMuscles bank, CFC with one ForceControl
#: per muscle, DSC with one DSCMuscle per muscle.
CASES += [("paper", "cfc", "bank"), ("paper", "cfc", "distributed"), ("paper", "dsc", "distributed"), pytest.param(COUPLED, "adsc", "bank", id="coupled_arm-adsc-bank")]


@pytest.mark.parametrize("rig, loop, layout", CASES)
def test_a_c_master_with_no_python_runs_the_15_s_loop_of_all_native_fmus_like_this_master(native_dirs, loop_host, tmp_path, rig, loop, layout):
    """Every kind of native FMU (Reference, Plant, each central controller, each muscle-level FMU): the C host
    steps them at their own rates in the master's order, with no libpython mapped and PATH=/usr/bin:/bin only;
    every recorded series equals this master's run of the same FMUs to 1e-9 (they run the same code in the
    same order: bit for bit here)."""
    friction = ("high" if loop == "adsc" else "low") if rig == "paper" else None
    ours, master, seen = run_capturing_the_master(loop=loop, friction=friction, stop_time=15.0, fmu_dir=native_dirs[rig], layout=layout, rig=rig)
    for instance in master.order:
        assert "native" in instance.fmu.md.generationTool, f"{instance.name} is not a native FMU"
    plan, recorded = write_plan(master, seen, tmp_path)
    done = subprocess.run([str(loop_host), str(plan)], env={"PATH": "/usr/bin:/bin"}, check=False, capture_output=True, text=True, timeout=600, cwd=tmp_path)
    assert done.returncode == 0, done.stderr[-3000:]
    mapped = [line.split(" ", 1)[1].strip() for line in done.stderr.splitlines() if line.startswith("mapped ")]
    assert mapped and not [m for m in mapped if "python" in Path(m).name.lower()]
    rows = np.array([[float(x) for x in line.split(",")] for line in done.stdout.strip().splitlines()])
    np.testing.assert_array_equal(rows[:, 0], ours.time)
    for k, name in enumerate(recorded, start=1):
        np.testing.assert_allclose(rows[:, k], ours.series[name], rtol=0, atol=1e-9, err_msg=name)
    assert not ours.metrics["diverged"] and ours.metrics["mean_error"] < 0.05
    central = {"cfc": "CFC", "dsc": "DSC", "adsc": "AdaptiveDSC"}[loop]
    muscles = {("cfc", "bank"): "CFCMuscles", ("cfc", "distributed"): "ForceControl"}.get((loop, layout), "DSCMuscles" if layout == "bank" else "DSCMuscle")
    assert {i.fmu.md.coSimulation.modelIdentifier for i in master.order} == {"Reference", "Plant", central, muscles}

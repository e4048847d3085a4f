"""An independent master: libcosim runs the exported loops, and the Jacobi mode reproduces it."""

import numpy as np
import pytest

from cosim.api import friction_overrides, load_system, split_overrides
from cosim.cli import main as cli
from cosim.master import Master

pytest.importorskip("libcosimpy")

from cosim.osp import run_libcosim

POSE = [f"plant.alpha[{k}]" for k in range(1, 5)] + [f"plant.omega[{k}]" for k in range(1, 4)]


@pytest.mark.parametrize("loop", ["dsc", "cfc"])
def test_jacobi_master_reproduces_libcosim_on_the_exported_loop(fmu_dir, tmp_path, loop):
    assert cli(["export-osp", loop, str(tmp_path), "--friction", "high", "--fmu-dir", str(fmu_dir)]) == 0
    assert (tmp_path / "OspSystemStructure.xml").is_file() and (tmp_path / "Plant.fmu").is_file()
    theirs = run_libcosim(tmp_path, 2.0, POSE, 5e-3)
    with Master(load_system(loop), fmu_dir, "jacobi") as master:
        ours = master.run(2.0, POSE, 5e-3, split_overrides(friction_overrides("high")))
    np.testing.assert_allclose(ours.time[1:], theirs.time, atol=1e-12)  # libcosim's first sample is after a step
    assert np.max(np.abs(ours.values[1:, :4] - theirs.values[:, :4])) < 1e-9
    moved = 2 * np.arccos(min(1.0, abs(theirs.values[-1, 0])))
    assert moved > 0.05  # the link really went up the trajectory


def test_jacobi_and_gauss_seidel_schedules_differ_and_both_track(fmu_dir):
    """Under Jacobi a muscle's voltage reaches the plant 1 ms later and a central output its muscles 5 ms later."""
    import cosim

    gs = cosim.run("dsc", stop_time=1.0, fmu_dir=fmu_dir, record_interval=1e-3)
    jacobi = cosim.run("dsc", stop_time=1.0, fmu_dir=fmu_dir, algorithm="jacobi", record_interval=1e-3)
    assert np.max(np.abs(gs.alpha - jacobi.alpha)) > 1e-6  # the schedules really differ
    assert jacobi.metrics["max_error"] < 2 * gs.metrics["max_error"]  # and both track


def test_libcosim_runs_the_all_native_loop_like_this_master(tmp_path):
    """Every FMU native (export-osp --native): libcosim and this master's Jacobi mode step the same FMUs alike."""
    from cosim.fmucache import project_fmu_dir

    native = project_fmu_dir(native=True)
    assert cli(["export-osp", "adsc", str(tmp_path), "--friction", "high", "--native"]) == 0
    from fmpy import read_model_description

    assert all("native" in read_model_description(str(f)).generationTool for f in tmp_path.glob("*.fmu"))
    theirs = run_libcosim(tmp_path, 2.0, POSE, 5e-3)
    with Master(load_system("adsc"), native, "jacobi") as master:
        assert all("native" in i.fmu.md.generationTool for i in master.instances)
        ours = master.run(2.0, POSE, 5e-3, split_overrides(friction_overrides("high")))
    assert np.max(np.abs(ours.values[1:, :4] - theirs.values[:, :4])) < 1e-9

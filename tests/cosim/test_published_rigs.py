"""Published models from their files to tracked runs through their FMUs: import, build (assets, a user's
trajectory), run through the master in a fresh folder, equal to the direct loop."""

from __future__ import annotations

import shutil
import zipfile
from pathlib import Path

import numpy as np
import pytest

import cosim
from controllers.trajectory import load_trajectory
from cosim.direct import run_direct
from fmus.build import build_all
from plant import import_mjcf, load_rig

DATA = Path(__file__).resolve().parent.parent / "data"


@pytest.fixture(scope="module")
def finger(tmp_path_factory):
    folder = tmp_path_factory.mktemp("finger")
    import_mjcf(DATA / "myosuite" / "finger" / "myofinger_v0.xml", folder / "finger.xml")
    motion = folder / "motion.csv"
    t = np.linspace(0.0, 3.0, 13)
    bend = 0.3 * np.sin(np.pi * t / 3.0) ** 2
    motion.write_text("time,IFmcp,IFpip_deg\n" + "\n".join(f"{a:g},{b:.9g},{np.degrees(b):.9g}" for a, b in zip(t, bend)) + "\n")
    return folder / "finger.xml", motion


def test_the_published_finger_is_tracked_by_the_adaptive_dsc(finger):
    rig, _ = finger
    result = run_direct("adsc", None, 4.0, rig=rig)
    assert result.metrics()["mean_error"] < 0.01  # rad; measured 0.0019 over 15 s
    assert result.trajectory_scale == 1.0


def test_fmus_carry_the_table_and_equal_the_direct_loop_in_a_fresh_folder(finger, tmp_path):
    rig, motion = finger
    build = tmp_path / "build"
    build_all(build, rig=rig, trajectory=motion)
    with zipfile.ZipFile(build / "Reference.fmu") as archive:
        assert archive.read("resources/trajectory.csv") == motion.read_bytes()
    fresh = tmp_path / "fresh"
    shutil.copytree(build, fresh)
    shutil.rmtree(build)
    through = cosim.run("dsc", fmu_dir=fresh, stop_time=2.0, rig=rig)
    direct = run_direct("dsc", None, 2.0, trajectory=motion, rig=rig)
    n = load_rig(rig).nq
    alpha = np.column_stack([through[f"plant.alpha[{k}]"] for k in range(1, n + 1)])
    np.testing.assert_allclose(alpha, direct.alpha, atol=1e-9)
    np.testing.assert_allclose(np.column_stack([through[f"reference.alpha_d[{k}]"] for k in range(1, n + 1)]), direct.alpha_d, atol=1e-12)


def test_the_reference_fmu_follows_the_table_outside_this_projects_master(finger, tmp_path):
    from fmpy import simulate_fmu

    rig, motion = finger
    fmu = build_all(tmp_path, ["Reference"], rig=rig, trajectory=motion)[0]
    result = simulate_fmu(str(fmu), stop_time=3.0, output_interval=0.25)
    table = load_trajectory(load_rig(rig), motion)
    for row in result:
        expected = table.at(float(row["time"]))[0]
        assert [row[f"alpha_d[{k}]"] for k in range(1, len(expected) + 1)] == pytest.approx(expected, abs=1e-12)


def test_a_meshed_rigs_fmus_carry_its_assets_and_run_in_a_fresh_folder(tmp_path):
    rig = tmp_path / "src" / "meshed.xml"
    import_mjcf(DATA / "meshed" / "meshed.xml", rig)
    build = tmp_path / "build"
    build_all(build, rig=rig)
    with zipfile.ZipFile(build / "Plant.fmu") as archive:
        assert archive.read("resources/rig/meshed_assets/cap.obj") == (DATA / "meshed" / "meshes" / "cap.obj").read_bytes()
    fresh = tmp_path / "fresh"
    shutil.move(str(build), fresh)
    shutil.rmtree(tmp_path / "src")
    shutil.copytree(DATA / "meshed", tmp_path / "elsewhere")  # nothing of the source at its old place either
    result = cosim.run("adsc", fmu_dir=fresh, stop_time=1.0, rig=_rig_from(fresh))
    assert result.metrics["mean_error"] < 0.05


def _rig_from(folder: Path):
    """The rig an FMU carries (what a user with only the FMUs has)."""
    from fmus.tables import fmu_rig

    with zipfile.ZipFile(folder / "Plant.fmu") as archive:
        archive.extractall(folder / "plant-unzipped")
    return fmu_rig(folder / "plant-unzipped" / "resources")


def test_an_infeasible_trajectory_is_refused_before_anything_runs(finger, tmp_path):
    rig, _ = finger
    steep = tmp_path / "steep.csv"
    steep.write_text("time,IFadb\n0,0\n1,0.9\n")  # 52 deg: outside the +-25 deg of abduction
    with pytest.raises(ValueError, match=r"row 3 \(t = 1 s\): joint 'IFadb' at 51.57 deg is outside its range"):
        cosim.run("dsc", stop_time=1.0, rig=rig, trajectory=steep)

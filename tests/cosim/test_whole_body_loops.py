"""MyoSuite's legs (tests/myolegs.py) tracked: the right knee and ankle, and the hip, knee and ankle, with default
gains at the file's friction, the check agreeing with the run (the geometry: tests/plant/test_whole_bodies.py)."""

import pytest

from cosim.check import check_loop
from cosim.direct import run_direct
from plant import load_rig
from tests.myolegs import HIP_KNEE_ANKLE, KNEE_ANKLE, legs_part


def test_the_knee_and_ankle_are_tracked_with_default_gains_and_the_check_agrees(tmp_path):
    rig = load_rig(legs_part(tmp_path, KNEE_ANKLE)[1])
    adaptive, dsc = run_direct("adsc", rig=rig).metrics(), run_direct("dsc", rig=rig).metrics()
    assert not adaptive["diverged"] and adaptive["mean_error"] < 0.01
    assert not dsc["diverged"] and dsc["mean_error"] < 0.05
    _, verdict = check_loop("dsc", rig)
    assert verdict.kept and verdict.mean_error == pytest.approx(dsc["mean_error"], rel=1e-9)


def test_the_hip_knee_and_ankle_import_and_are_tracked_by_the_adaptive_dsc(tmp_path):
    _, path, _ = legs_part(tmp_path, HIP_KNEE_ANKLE)
    rig = load_rig(path)
    assert [j.name for j in rig.joints] == HIP_KNEE_ANKLE
    result = run_direct("adsc", rig=rig).metrics()
    assert not result["diverged"] and result["mean_error"] < 0.01

"""MyoSuite's arm (MyoArm, 38 hinges, 11 joint couplings, 63 muscles): its shoulder and elbow as a
part, the clavicle, scapula and humerus rotations following the shoulder's elevation and plane.

The vendored files are the published ones (tests/data/README.md); their meshes are not vendored, so
the tests drop the visuals with MjSpec first (tests/myosuite.py): the skeleton and the muscles stay as
published.
"""

import mujoco
import numpy as np
import pytest

from cosim.direct import run_direct
from plant import load_rig
from plant.mjskeleton import MuJoCoSkeleton
from tests.myosuite import KEPT, shoulder_part


@pytest.fixture(scope="module")
def shoulder(tmp_path_factory):
    return shoulder_part(tmp_path_factory.mktemp("myoarm"))


def test_the_shoulder_part_keeps_its_couplings_and_moves_as_the_whole_arm(shoulder):
    """At random poses of the four independent joints every site of the part is where the whole arm
    (its couplings applied, the rest at home) puts it."""
    source, path, report = shoulder
    rig = load_rig(path)
    assert [j.name for j in rig.joints] == KEPT and len(rig.couplings) == 11 and rig.n_muscles == 37
    assert {c.source for c in rig.couplings} == {"shoulder_elv", "elv_angle"}
    assert any("follows `shoulder_elv`" in line for line in report.part)
    assert any("folded into `msk:mu_v:shoulder_elv`" in line for line in report.translated)
    assert rig.home[1] == pytest.approx(np.radians(30.0))
    whole = mujoco.MjModel.from_xml_path(str(source))
    data = mujoco.MjData(whole)
    skeleton = MuJoCoSkeleton(rig)
    rng = np.random.default_rng(0)
    for _ in range(5):
        pose = np.array([rng.uniform(*rig.joint_ranges[j.name]) for j in rig.joints])
        data.qpos[:] = 0.0
        for j, value in zip(rig.joints, pose):
            data.qpos[whole.joint(j.name).qposadr[0]] = value
        for c in rig.couplings:
            data.qpos[whole.joint(c.joint).qposadr[0]] = np.polynomial.polynomial.polyval(data.qpos[whole.joint(c.source).qposadr[0]], c.coefficients)
        mujoco.mj_kinematics(whole, data)
        part = skeleton.posed(pose)
        for k in range(rig.model.nsite):
            name = rig.model.site(k).name
            np.testing.assert_allclose(part.site_xpos[k], data.site_xpos[whole.site(name).id], atol=1e-6, err_msg=name)


def test_the_shoulder_part_is_tracked(shoulder):
    """DSC with the paper rig's gains, which are this rig's derived defaults (its bandwidth stays 10 rad/s and its
    filters pass the check: deriving them checks a 37-muscle loop, minutes, so docs/rigs.md has the 15 s runs
    with the derivation), the file's friction, the first 1.5 s of the default trajectory."""
    from controllers.gain_sets import DSCGains
    from controllers.gains import _bandwidth, _paper_gains, rig_scales

    _, path, _ = shoulder
    rig = load_rig(path)
    assert _bandwidth(rig, rig_scales(rig), _paper_gains().gains.scales)[0] == 10.0
    result = run_direct("dsc", None, 1.5, rig=rig, dsc=DSCGains())
    metrics = result.metrics()
    assert np.ptp(result.alpha_d[:, 1]) > np.radians(1.0)  # the shoulder really moves
    assert metrics["mean_error"] < 0.01 and not metrics["diverged"]

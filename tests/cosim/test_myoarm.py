"""MyoSuite's arm (MyoArm, 38 hinges, 11 joint couplings, 63 muscles): its shoulder and elbow as a
part, the clavicle, scapula and humerus rotations following the shoulder's elevation and plane.

The vendored files are the published ones (tests/data/README.md); their meshes are not vendored, so
the tests drop the mesh geoms, meshes, textures and materials with MjSpec first: visuals only (every
body carries its own <inertial>), the skeleton and the muscles stay as published.
"""

from pathlib import Path

import mujoco
import numpy as np
import pytest

from cosim.direct import run_direct
from cosim.rig_import import import_rig
from plant import load_rig
from plant.mjcf_import import _defaults
from plant.mjskeleton import MuJoCoSkeleton

ARM = Path(__file__).resolve().parents[1] / "data" / "myosuite" / "arm" / "myoarm.xml"
KEPT = ["elv_angle", "shoulder_elv", "shoulder_rot", "elbow_flexion"]
START = {"shoulder_elv": 30.0, "elbow_flexion": 30.0}


def without_meshes(tmp_path: Path) -> Path:
    spec = mujoco.MjSpec.from_file(str(ARM))
    for default in _defaults(spec):
        default.geom.material = default.site.material = default.tendon.material = ""
    for geom in list(spec.geoms):
        if geom.type == mujoco.mjtGeom.mjGEOM_MESH:
            spec.delete(geom)
        else:
            geom.material = ""
    for element in [*spec.tendons, *spec.sites]:
        element.material = ""
    for element in [*spec.meshes, *spec.textures, *spec.materials]:
        spec.delete(element)
    path = tmp_path / "myoarm.xml"
    path.write_text(spec.to_xml())
    return path


@pytest.fixture(scope="module")
def shoulder(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("myoarm")
    source = without_meshes(tmp)
    report = import_rig(source, tmp / "shoulder.xml", joints=KEPT, pose=START)
    return source, tmp / "shoulder.xml", report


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


def test_the_shoulder_part_is_tracked_with_default_gains(shoulder):
    """The adaptive DSC with the derived defaults, the file's friction, the first 1.5 s of the default
    trajectory (the whole 15 s: docs/rigs.md; a 37-muscle central step is slow for the suite)."""
    _, path, _ = shoulder
    result = run_direct("adsc", None, 1.5, rig=str(path))
    metrics = result.metrics()
    assert np.ptp(result.alpha_d[:, 1]) > np.radians(1.0)  # the shoulder really moves
    assert metrics["mean_error"] < 0.005 and not metrics["diverged"]

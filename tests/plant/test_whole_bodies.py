"""Whole-body published models (tests/myolegs.py): MyoSuite's legs with a free root welded by ``--joints``, the
knee's slide and hinge joints kept as couplings of the knee angle, against the whole model as published."""

import mujoco
import numpy as np
import pytest

from plant import load_rig
from plant.mjcf_import import import_mjcf
from plant.mjskeleton import MuJoCoSkeleton
from plant.rig import RigFileError
from tests.myolegs import KNEE_ANKLE, LEGS, legs_part
from tests.myosuite import without_meshes


@pytest.fixture(scope="module")
def knee(tmp_path_factory):
    """The right knee-and-ankle part and the mesh-free whole model it was cut from."""
    source, rig, report = legs_part(tmp_path_factory.mktemp("knee"), KNEE_ANKLE)
    return source, load_rig(rig), report


def placed(model, qpos: np.ndarray) -> np.ndarray:
    """``qpos`` with every joint equality's joint placed from its source (``q = q0 + sum_k a_k (s - s0)^k``)."""
    qpos = qpos.copy()
    for e in range(model.neq):
        q, s = int(model.eq_obj1id[e]), int(model.eq_obj2id[e])
        a = model.eq_data[e][:5]
        qa, sa = model.jnt_qposadr[q], model.jnt_qposadr[s]
        qpos[qa] = model.qpos0[qa] + np.polynomial.polynomial.polyval(qpos[sa] - model.qpos0[sa], a)
    return qpos


def test_a_free_root_is_welded_where_the_model_puts_it_and_the_knee_keeps_its_couplings(knee):
    _, rig, report = knee
    assert [j.name for j in rig.joints] == KNEE_ANKLE
    slides = [c.joint for c in rig.couplings if rig.scene.jnt_type[rig.scene.joint(c.joint).id] == mujoco.mjtJoint.mjJNT_SLIDE]
    assert set(slides) == {"knee_angle_r_translation1", "knee_angle_r_translation2", "knee_angle_r_beta_translation1", "knee_angle_r_beta_translation2"}
    assert all(c.source == "knee_angle_r" for c in rig.couplings)
    assert any(line.startswith("free joint `root` welded: body `root` held in the world at position [0.0, 0.0, 1.0] m") for line in report.part)
    np.testing.assert_array_equal(rig.gravity, [0.0, 0.0, -9.81])


def test_every_site_and_tendon_of_the_part_is_where_the_whole_model_puts_it(knee):
    """At random knee and ankle angles, the whole model with its root and every other joint held: each site of the
    part (world frame) and each muscle's length, the coupled translations and rotations included."""
    source, rig, _ = knee
    whole = mujoco.MjModel.from_xml_path(str(source))
    data = mujoco.MjData(whole)
    skeleton = MuJoCoSkeleton(rig)
    rng = np.random.default_rng(5)
    for _ in range(20):
        pose = np.array([rng.uniform(*rig.joint_ranges[name]) for name in KNEE_ANKLE])
        qpos = whole.qpos0.copy()
        for name, value in zip(KNEE_ANKLE, pose):
            qpos[whole.jnt_qposadr[whole.joint(name).id]] = value
        data.qpos[:] = placed(whole, qpos)
        mujoco.mj_kinematics(whole, data)
        mujoco.mj_tendon(whole, data)
        part = skeleton.drawn(pose)
        for s in range(rig.scene.nsite):
            name = rig.scene.site(s).name
            np.testing.assert_allclose(part.site_xpos[s], data.site_xpos[whole.site(name).id], atol=1e-6, err_msg=f"site {name}")  # MuJoCo's writer keeps 6 digits
        for i, name in enumerate(rig.muscle_names):
            assert part.ten_length[i] == pytest.approx(data.ten_length[whole.tendon(name).id], abs=1e-6), name


def test_the_coupled_joints_damping_folds_into_the_knee_as_the_whole_models_dissipation(knee):
    """The knee's viscous friction is the whole model's dissipation ``sum_j d_j q_dot_j^2`` per ``s_dot^2`` at home, the
    coupled joints' rates by finite differences of their couplings (a slide joint's force per m/s times (m/rad)^2)."""
    source, rig, _ = knee
    whole = mujoco.MjModel.from_xml_path(str(source))
    h, s_dot = 1e-6, 1.0
    knee_adr = whole.jnt_qposadr[whole.joint("knee_angle_r").id]
    rates = {}
    for sign in (1.0, -1.0):
        qpos = whole.qpos0.copy()
        qpos[knee_adr] += sign * h
        rates[sign] = placed(whole, qpos)
    dissipation = 0.0
    for j in range(whole.njnt):
        name = whole.joint(j).name
        if name == "knee_angle_r" or any(c.joint == name for c in rig.couplings):
            adr, dof = whole.jnt_qposadr[j], whole.jnt_dofadr[j]
            q_dot = (rates[1.0][adr] - rates[-1.0][adr]) / (2 * h) * s_dot
            dissipation += whole.dof_damping[dof] * q_dot**2
    knee_dof = rig.dof_names.index("knee_angle_r")
    assert rig.joint_friction["mu_v"][knee_dof] * s_dot**2 == pytest.approx(dissipation, rel=1e-6)
    assert dissipation > 0.5 * 1.01  # the slides and the rotations add to the knee's own 0.5 N m s/rad


def test_a_keyframe_places_the_welded_joints_and_is_the_rigs_home(tmp_path):
    """MyoLegs' keyframes are unnamed and sized for the whole model: --key 0 holds the root at its 0.92 m and the
    welded hip there, and the kept knee starts at the keyframe's angle."""
    source, path, report = legs_part(tmp_path, KNEE_ANKLE, key="0")
    whole = mujoco.MjModel.from_xml_path(str(source))
    rig = load_rig(path)
    knee_home = whole.key_qpos[0][whole.jnt_qposadr[whole.joint("knee_angle_r").id]]
    assert rig.home[rig.pose_names.index("knee_angle_r")] == pytest.approx(knee_home, abs=1e-12)
    assert any("held in the world at position [0.0, 0.0, 0.92] m" in line for line in report.part)
    assert any(line.startswith("keyframe #0 is the pose") for line in report.part)


def test_a_free_joint_kept_or_without_joints_is_refused_naming_joints(tmp_path):
    source = without_meshes(tmp_path, LEGS, keep=True)
    with pytest.raises(RigFileError, match=r"joint 'root' is a free joint; a rig is held in the world: --joints J1,J2,\.\.\. keeps a part"):
        import_mjcf(source, tmp_path / "whole.xml")
    with pytest.raises(RigFileError, match=r"\(a free joint cannot be kept\)"):
        import_mjcf(source, tmp_path / "root.xml", joints=["root", "knee_angle_r"])
    with pytest.raises(RigFileError, match=r"--key names '7', which is no keyframe of the model; its keyframes \(index and name\): 0, 1, 2, 3"):
        import_mjcf(source, tmp_path / "key.xml", joints=KNEE_ANKLE, key="7")


def test_an_independent_slide_joint_is_refused(tmp_path):
    path = tmp_path / "slider.xml"
    path.write_text(
        """<mujoco><worldbody><site name="o" pos="0 0 0.1"/><body name="cart"><joint name="rail" type="slide" axis="1 0 0"/>
        <geom type="box" size="0.05 0.05 0.05" mass="1"/><site name="i" pos="0.05 0 0"/></body></worldbody>
        <tendon><spatial name="m"><site site="o"/><site site="i"/></spatial></tendon></mujoco>"""
    )
    with pytest.raises(RigFileError, match="joint 'rail' is a slide joint that follows no other joint"):
        import_mjcf(path, tmp_path / "out.xml")
    with pytest.raises(RigFileError, match="joint 'rail' is a slide joint that follows no other joint"):
        load_rig(path, check_home=False)

"""A user's trajectory table (controllers.trajectory.load_trajectory) and the workspace fit of the default motion."""

from __future__ import annotations

import math

import numpy as np
import pytest

from controllers.trajectory import JointMotion, RigTrajectory, TrajectoryFileError, load_trajectory
from controllers.workspace import fit_motions
from plant import load_rig


def _write_table(path, rig, trajectory, times, ball_form="rv"):
    from scipy.spatial.transform import Rotation

    header, rows = ["time"], []
    for j in rig.joints:
        header += [f"{j.name}_r{a}" for a in "xyz"] if (j.kind == "ball" and ball_form == "rv") else ([f"{j.name}_q{a}" for a in "wxyz"] if j.kind == "ball" else [f"{j.name}_deg"])
    for t in times:
        alpha = trajectory.at(t)[0]
        row = [t]
        for j in rig.joints:
            if j.kind == "ball":
                q = alpha[j.qpos : j.qpos + 4]
                row += list(Rotation.from_quat(q[[1, 2, 3, 0]]).as_rotvec()) if ball_form == "rv" else list(q)
            else:
                row.append(math.degrees(alpha[j.qpos]))
        rows.append(row)
    path.write_text(",".join(header) + "\n" + "\n".join(",".join(f"{v:.12g}" for v in row) for row in rows) + "\n")
    return path


@pytest.mark.parametrize("rig_name, form", [("paper", "rv"), ("paper", "q"), ("arm", "rv")])
def test_a_table_of_the_profile_reproduces_pose_velocity_and_acceleration(tmp_path, rig_name, form):
    rig = load_rig(rig_name)
    profile = RigTrajectory(rig)
    table = load_trajectory(rig, _write_table(tmp_path / "motion.csv", rig, profile, np.linspace(0.0, 15.0, 301), form))
    for t in (1.3, 4.0, 7.5, 11.1):
        a, w, wd = profile.at(t)
        b, v, vd = table.at(t)
        np.testing.assert_allclose(b, a, atol=1e-6)  # rad (quaternion components)
        np.testing.assert_allclose(v, w, atol=2e-4)  # rad/s: body-frame rates of the ball joint
        np.testing.assert_allclose(vd, wd, atol=2e-3)


def test_velocity_and_acceleration_are_the_derivatives_of_the_pose(tmp_path):
    rig = load_rig("arm")
    table = load_trajectory(rig, _write_table(tmp_path / "m.csv", rig, RigTrajectory(rig), np.linspace(0.0, 15.0, 16)))
    h = 1e-5
    elbow = next(j for j in rig.joints if j.kind == "hinge")

    def q(s: float) -> float:
        return table.at(s)[0][elbow.qpos]

    def qd(s: float) -> float:
        return table.at(s)[1][elbow.dof]

    for t in (2.2, 6.9):
        assert table.at(t)[1][elbow.dof] == pytest.approx((q(t + h) - q(t - h)) / (2 * h), rel=1e-6, abs=1e-9)
        assert table.at(t)[2][elbow.dof] == pytest.approx((qd(t + h) - qd(t - h)) / (2 * h), rel=1e-5, abs=1e-8)


def test_held_at_its_last_row_after_its_end(tmp_path):
    rig = load_rig("arm")
    path = tmp_path / "m.csv"
    path.write_text("time,elbow\n0,0\n1,0.3\n2,0.5\n")
    table = load_trajectory(rig, path)
    alpha, omega, omega_dot = table.at(5.0)
    elbow = next(j for j in rig.joints if j.name == "elbow")
    assert alpha[elbow.qpos] == pytest.approx(rig.home[elbow.qpos] * 0 + 0.5)
    assert not omega.any() and not omega_dot.any()


@pytest.mark.parametrize(
    "text, message",
    [
        ("time,elbow\n0,0\n1,0.1\n0.5,0.2\n", r"row 4: time 0.5 s does not increase"),
        ("time,knee\n0,0\n1,0.1\n", r"column 'knee' names no joint coordinate of rig 'arm'"),
        ("time,elbow\n0,0\n1,nan\n", r"row 3, column 'elbow': 'nan' is not finite"),
        ("time,elbow\n0,0\n1,abc\n", r"row 3, column 'elbow': 'abc' is not a number"),
        ("t,elbow\n0,0\n1,0.1\n", r"first column must be 'time'"),
        ("time,shoulder_rx,shoulder_ry\n0,0,0\n1,0,0\n", r"needs all of shoulder_rx, shoulder_ry, shoulder_rz, missing shoulder_rz"),
    ],
)
def test_a_bad_table_names_its_row_or_column(tmp_path, text, message):
    path = tmp_path / "bad.csv"
    path.write_text(text)
    with pytest.raises(TrajectoryFileError, match=message) as error:
        load_trajectory(load_rig("arm"), path)
    assert str(path) in str(error.value) and "\n" not in str(error.value)


def test_paper_rig_and_arm_keep_the_paper_motion_on_every_joint():
    for name in ("paper", "arm"):
        rig = load_rig(name)
        assert fit_motions(rig) == {j.name: JointMotion() for j in rig.joints}


def test_a_joint_whose_range_is_too_small_turns_toward_the_interior(tmp_path):
    source = tmp_path / "r.xml"
    source.write_text("""<mujoco model="ranged"><compiler angle="degree"/>
  <worldbody><site name="o1" pos="0.05 0 0"/><site name="o2" pos="-0.05 0 0"/><site name="o3" pos="0 0.05 0"/>
    <body name="link" pos="0 0 0.1"><joint name="j" type="hinge" axis="0 1 0" range="-40 10"/>
      <inertial pos="0 0 0.1" mass="0.5" diaginertia="0.01 0.01 0.001"/>
      <site name="i1" pos="0.03 0 0.05"/><site name="i2" pos="-0.03 0 0.05"/><site name="i3" pos="0 0.03 0.05"/></body></worldbody>
  <tendon><spatial name="t1"><site site="o1"/><site site="i1"/></spatial><spatial name="t2"><site site="o2"/><site site="i2"/></spatial>
    <spatial name="t3"><site site="o3"/><site site="i3"/></spatial></tendon></mujoco>""")
    rig = load_rig(source)  # a hand-written rig may carry a range: it is its workspace
    motion = fit_motions(rig)["j"]
    assert motion.sign == -1.0 and motion.amplitude_deg == pytest.approx(35.0, abs=1e-4)  # 40 deg of room less the 5 deg margin
    from controllers.feasibility import InfeasibleTrajectory, check_trajectory

    with pytest.raises(InfeasibleTrajectory, match=r"leaves the workspace at t = [0-9.]+ s: joint 'j' at [0-9.]+ deg is outside its range \[-40, 10\] deg"):
        check_trajectory(rig, RigTrajectory(rig, motions={"j": JointMotion(45.0)}))

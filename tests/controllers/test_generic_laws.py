"""The control laws for any number of joints and muscles."""

import numpy as np
import pytest

from controllers import JointMotion, ReferenceTrajectory, RigTrajectory
from controllers.cfc import CFCCentral
from controllers.dsc import DSCCentral
from controllers.orientation import joint_errors, orientation_error, pose_error
from controllers.stability import check_stability
from plant import MuJoCoSkeleton, load_rig
from plant import quaternion as quat

ARM = load_rig("arm")


def test_pose_error_is_eq_27_per_ball_and_the_angle_difference_per_hinge():
    alpha = np.concatenate([quat.exp_map([0.1, -0.2, 0.05]), [0.3]])
    alpha_d = np.concatenate([quat.exp_map([0.0, 0.1, 0.0]), [0.5]])
    dq = pose_error(ARM.joints, alpha, alpha_d)
    np.testing.assert_allclose(dq[:3], orientation_error(alpha[:4], alpha_d[:4]))
    assert dq[3] == pytest.approx(0.2)
    e = joint_errors(ARM.joints, alpha, alpha_d)[0]
    assert e[1] == pytest.approx(0.2)
    assert e[0] == pytest.approx(2 * np.arcsin(np.linalg.norm(orientation_error(alpha[:4], alpha_d[:4]))))


def test_rig_trajectory_is_the_papers_reference_on_the_paper_rig():
    rig, reference = RigTrajectory(load_rig("paper")), ReferenceTrajectory()
    for t in np.linspace(0, 15, 16):
        for a, b in zip(rig.at(t), reference.at(t)):
            np.testing.assert_array_equal(a, b)


def test_rig_trajectory_rates_are_the_derivative_of_its_poses():
    trajectory = RigTrajectory(ARM, motions={"elbow": JointMotion(amplitude_deg=30.0, sign=-1.0)})
    skeleton = MuJoCoSkeleton(ARM)
    for t in (2.0, 6.0, 11.0):
        dt = 1e-6
        alpha, omega, omega_dot = trajectory.at(t)
        d_alpha = (trajectory.at(t + dt)[0] - trajectory.at(t - dt)[0]) / (2 * dt)
        np.testing.assert_allclose(skeleton.pose_map(alpha) @ omega, d_alpha, atol=1e-8)
        np.testing.assert_allclose((trajectory.at(t + dt)[1] - trajectory.at(t - dt)[1]) / (2 * dt), omega_dot, atol=1e-6)
    assert trajectory.at(7.5)[0][4] == pytest.approx(-np.radians(30.0))


def test_cfc_forces_at_rest_on_target_make_the_gravity_torque_on_the_arm():
    pose = RigTrajectory(ARM).at(5.0)[0]
    cfc = CFCCentral(ARM)
    f = cfc.step(pose, np.zeros(4), pose, np.zeros(4), np.zeros(4))
    L = MuJoCoSkeleton(ARM).muscle_jacobian(pose)
    np.testing.assert_allclose(-L.T @ f, MuJoCoSkeleton(ARM).gravity_torque(pose), atol=1e-8)  # eq. 13 at rest on target is tau_G
    assert np.all(f >= ARM.muscle["f_min"] - 1e-9)


def test_dsc_feedforward_uses_each_muscles_own_stiffness():
    rig = ARM.replace(K=np.linspace(4000.0, 6000.0, 9))
    dsc = DSCCentral(rig)
    L = MuJoCoSkeleton(rig).muscle_jacobian(rig.home)
    omega = np.array([0.1, 0.2, 0.0, 0.3])
    # on target and at the desired rate the generalised error r is 0: phi2_ffw = -K L omega (eq. 59)
    _, phi2_ffw = dsc.step(rig.home, omega, np.full(9, 10.0), rig.home, omega, np.zeros(4), 5e-3)
    np.testing.assert_allclose(phi2_ffw, -rig.muscle["K"] * (L @ omega), rtol=1e-12, atol=1e-12)


def test_stability_check_runs_on_the_arm():
    check = check_stability(rig="arm")
    assert check.holds
    assert check.max_LLt > 0.0

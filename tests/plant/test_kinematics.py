"""Muscle kinematics: the Jacobian against finite differences, torques against moments."""

import numpy as np
import pytest

from plant import RigParameters, SphericalJoint, muscle_jacobian, muscle_lengths
from plant import quaternion as quat

PARAMS = RigParameters()
JOINT = SphericalJoint.from_parameters(PARAMS)


def random_poses(n, seed=0, max_angle=0.8):
    rng = np.random.default_rng(seed)
    axes = rng.normal(size=(n, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    return [quat.from_rotation_vector(a * rng.uniform(0, max_angle)) for a in axes]


def rotate_body(alpha, rotation_vector):
    """``alpha ⊗ exp(rv / 2)``: a rotation of the link about its own (body) axes."""
    return quat.multiply(alpha, quat.from_rotation_vector(rotation_vector))


@pytest.mark.parametrize("alpha", random_poses(20))
def test_muscle_jacobian_matches_central_differences_of_lengths(alpha):
    L = muscle_jacobian(JOINT, alpha, PARAMS)
    eps = 1e-5
    fd = np.column_stack([(muscle_lengths(JOINT, rotate_body(alpha, eps * e), PARAMS) - muscle_lengths(JOINT, rotate_body(alpha, -eps * e), PARAMS)) / (2 * eps) for e in np.eye(3)])
    assert np.max(np.abs(L - fd)) < 1e-7


@pytest.mark.parametrize("alpha", random_poses(5, seed=1))
def test_muscle_torque_is_the_sum_of_moments_of_the_muscle_forces(alpha):
    f = np.random.default_rng(2).uniform(5.0, 60.0, PARAMS.n_muscles)
    tau = -muscle_jacobian(JOINT, alpha, PARAMS).T @ f
    R = quat.to_matrix(alpha)
    moments = np.zeros(3)
    for o, p, fi in zip(PARAMS.origins, PARAMS.insertions, f):
        w = R @ p - o
        u = w / np.linalg.norm(w)
        moments += np.cross(R @ p, -u * fi)  # world frame, about the joint centre
    np.testing.assert_allclose(tau, R.T @ moments, rtol=0, atol=1e-12)


@pytest.mark.parametrize("alpha", random_poses(5, seed=3))
def test_gravity_torque_is_the_gradient_of_the_potential_energy(alpha):
    eps = 1e-6
    grad = [(JOINT.potential_energy(rotate_body(alpha, eps * e)) - JOINT.potential_energy(rotate_body(alpha, -eps * e))) / (2 * eps) for e in np.eye(3)]
    np.testing.assert_allclose(JOINT.gravity_torque(alpha), grad, atol=1e-8)


def test_pose_map_is_half_the_quaternion_product_with_the_body_rate():
    alpha = random_poses(1, seed=4)[0]
    omega = np.array([0.3, -1.2, 2.0])
    np.testing.assert_allclose(JOINT.pose_map(alpha) @ omega, quat.multiply(alpha, np.r_[0.0, omega]) / 2, atol=1e-15)


def test_reference_rig_geometry_matches_the_spec():
    assert PARAMS.n_muscles == 5
    np.testing.assert_allclose(np.diag(PARAMS.H), [0.030625, 0.030625, 0.00125])
    np.testing.assert_allclose(np.hypot(*PARAMS.origins[:, :2].T), 0.12)
    np.testing.assert_allclose(np.degrees(np.arctan2(PARAMS.insertions[:, 1], PARAMS.insertions[:, 0])) % 360, [80, 100, 90, 210, 330])


def test_hand_written_rotation_matches_scipy():
    from scipy.spatial.transform import Rotation

    for alpha in random_poses(10, seed=5, max_angle=3.0):
        np.testing.assert_allclose(quat.to_matrix(2.5 * alpha), Rotation.from_quat(alpha, scalar_first=True).as_matrix(), atol=1e-15)


def test_metrics_error_vectors_match_scipys_rotation_vectors():
    from scipy.spatial.transform import Rotation

    from cosim.metrics import error_rotation_vectors

    a, d = np.array(random_poses(20, seed=6, max_angle=3.0)), np.array(random_poses(20, seed=7, max_angle=3.0))
    expected = (Rotation.from_quat(a, scalar_first=True).inv() * Rotation.from_quat(d, scalar_first=True)).as_rotvec()
    np.testing.assert_allclose(error_rotation_vectors(a, d), expected, atol=1e-12)

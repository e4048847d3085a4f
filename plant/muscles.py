"""Muscles: series elasticity (eq. 5) and motor (eq. 4) for every rig; straight-line kinematics (eqs. 6-9)
of the paper rig's analytic model (any rig's muscle paths come from MuJoCo's tendons).

Vectorised over muscles: the i-th row of every array belongs to muscle i.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from .parameters import MotorDrive, RigParameters
from .skeleton import SphericalJoint

__all__ = [
    "muscle_jacobian",
    "muscle_lengths",
    "muscle_vectors",
    "spindle_acceleration",
    "spring_energy",
    "spring_extension",
    "spring_force",
    "spring_stiffness",
]


def muscle_vectors(skeleton: SphericalJoint, alpha: np.ndarray, params: RigParameters) -> np.ndarray:
    """Vectors ``R p_i - o_i`` (m, world frame) from each origin to its insertion, shape (m, 3)."""
    return skeleton.point_positions(alpha, params.insertions) - params.origins


def muscle_lengths(skeleton: SphericalJoint, alpha: np.ndarray, params: RigParameters) -> np.ndarray:
    """Straight-line muscle lengths ``l_i = |R p_i - o_i|`` (m), shape (m,)."""
    return np.linalg.norm(muscle_vectors(skeleton, alpha, params), axis=1)


def muscle_jacobian(skeleton: SphericalJoint, alpha: np.ndarray, params: RigParameters, R: np.ndarray | None = None) -> np.ndarray:
    """Muscle Jacobian ``L = dl/dq`` (m/rad), shape (m, n_dof), eq. 9.

    Row i is ``u_i^T J_i`` with the unit direction ``u_i`` from origin to
    insertion and the point Jacobian ``J_i`` of the insertion; for the spherical
    joint ``L_i = -u_i^T R S(p_i)``. Then ``l_dot = L q_dot`` and the muscle
    torque on the joint is ``-L^T f`` (eq. 6). ``R`` may be passed when known.
    """
    if R is None:
        w = muscle_vectors(skeleton, alpha, params)
        return skeleton.projected_point_jacobians(alpha, params.insertions, w / np.linalg.norm(w, axis=1, keepdims=True))
    w = params.insertions @ R.T - params.origins
    return skeleton.projected_point_jacobians(alpha, params.insertions, w / np.linalg.norm(w, axis=1, keepdims=True), R)


def spring_force(delta: ArrayLike, params: MotorDrive) -> np.ndarray:
    """Muscle force (N) of spring extension ``delta`` (m): ``K delta + K_nl delta^2``, 0 when slack."""
    d = np.maximum(np.asarray(delta, dtype=float), 0.0)
    return params.K * d + params.K_nl * d * d


def spring_extension(f: ArrayLike, params: MotorDrive) -> np.ndarray:
    """Inverse of :func:`spring_force` for ``f >= 0`` (m)."""
    f = np.asarray(f, dtype=float)
    if params.K_nl == 0.0:
        return f / params.K
    return (np.sqrt(params.K**2 + 4.0 * params.K_nl * f) - params.K) / (2.0 * params.K_nl)


def spring_stiffness(f: ArrayLike, params: MotorDrive) -> np.ndarray:
    """Stiffness ``K(f) = df/ddelta`` (N/m) at force ``f`` (eq. 5): ``sqrt(K^2 + 4 K_nl f)``."""
    return np.sqrt(params.K**2 + 4.0 * params.K_nl * np.asarray(f, dtype=float))


def spring_energy(delta: ArrayLike, params: MotorDrive) -> float:
    """Elastic energy (J) stored in the springs at extensions ``delta``."""
    d = np.maximum(np.asarray(delta, dtype=float), 0.0)
    return float(np.sum(0.5 * params.K * d * d + params.K_nl * d**3 / 3.0))


def spindle_acceleration(theta_dot: np.ndarray, f: np.ndarray, v: np.ndarray, params: RigParameters) -> np.ndarray:
    """``theta_ddot = f2 + g2 v`` (rad/s^2), eq. 4 in the gear convention of docs/model.md section 1.

    ``f2 = -(N^2 eta_G c_M^2 / (R_A J_T)) theta_dot - (r_s / J_T) f`` and
    ``g2 = N eta_G c_M / (R_A J_T)``, with ``J_T = N^2 J_m`` and ``v`` the
    (already saturated) armature voltage.
    """
    return -params.motor_damping * theta_dot - (params.r_s / params.J_T) * f + params.g2 * v

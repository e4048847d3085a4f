"""Skeletal dynamics (eqs. 1-3) behind a small interface, and the paper rig's analytic skeleton.

The joint-space dynamics need ``H``, ``C``, ``tau_G`` and the pose map ``A``; muscle paths need
where body points are and how they move. :class:`plant.mjskeleton.MuJoCoSkeleton` implements
the interface for any rig (points named by their body); :class:`SphericalJoint`, one link on a
ball joint written out by hand, is the paper rig's and the test oracle's.
"""

from __future__ import annotations

from typing import Protocol

import numpy as np

from . import quaternion as quat

__all__ = ["Skeleton", "SphericalJoint"]


class Skeleton(Protocol):
    """What the dynamics and the controllers need from a skeleton.

    ``n_pose`` is the size of the pose vector ``alpha``, ``n_dof`` of the velocity ``q_dot``.
    ``coriolis`` returns the matrix ``C(alpha, q_dot)`` with ``H_dot - 2C`` skew-symmetric.
    """

    n_pose: int
    n_dof: int

    def mass_matrix(self, alpha: np.ndarray) -> np.ndarray: ...

    def coriolis(self, alpha: np.ndarray, q_dot: np.ndarray) -> np.ndarray: ...

    def gravity_torque(self, alpha: np.ndarray) -> np.ndarray: ...

    def pose_map(self, alpha: np.ndarray) -> np.ndarray: ...


class SphericalJoint:
    """One rigid link on a spherical joint at the world origin (docs/model.md section 1).

    Pose ``alpha``: unit quaternion (world <- body); velocity: body-frame angular
    velocity ``omega`` (rad/s).

    Parameters
    ----------
    H : array_like, shape (3, 3)
        Inertia about the joint centre in the body frame (kg m^2).
    m : float
        Link mass (kg).
    c : array_like, shape (3,)
        Centre of mass in the body frame (m).
    g : float
        Gravitational acceleration along world -z (m/s^2).
    """

    n_pose = 4
    n_dof = 3

    def __init__(self, H, m: float, c, g: float) -> None:
        self.H = np.asarray(H, dtype=float)
        self.m = float(m)
        self.c = np.asarray(c, dtype=float)
        self.g_world = np.array([0.0, 0.0, -float(g)])

    @classmethod
    def from_parameters(cls, params) -> SphericalJoint:
        """The joint of a :class:`~plant.parameters.RigParameters`."""
        return cls(params.H, params.m, params.c, params.g)

    def mass_matrix(self, alpha: np.ndarray) -> np.ndarray:
        """``H`` (kg m^2): constant in the body frame."""
        return self.H

    def coriolis(self, alpha: np.ndarray, omega: np.ndarray) -> np.ndarray:
        """``C(omega) = -S(H omega)``, so ``C omega = omega x (H omega)`` (eq. 2)."""
        return -quat.skew(self.H @ omega)

    def gravity_torque(self, alpha: np.ndarray, R: np.ndarray | None = None) -> np.ndarray:
        """``tau_G = -m c x (R^T g)`` (N m): the torque needed to hold the link (``R`` if already known)."""
        R = quat.to_matrix(alpha) if R is None else R
        g_body = R.T @ self.g_world
        c = self.c
        return -self.m * np.array([c[1] * g_body[2] - c[2] * g_body[1], c[2] * g_body[0] - c[0] * g_body[2], c[0] * g_body[1] - c[1] * g_body[0]])

    def pose_map(self, alpha: np.ndarray) -> np.ndarray:
        """``A(alpha)`` of eq. 3 (4x3)."""
        return quat.rate_map(alpha)

    def point_positions(self, alpha: np.ndarray, points: np.ndarray) -> np.ndarray:
        """World positions ``R p`` (m) of body points ``p`` (rows)."""
        return np.asarray(points) @ quat.to_matrix(alpha).T

    def point_jacobians(self, alpha: np.ndarray, points: np.ndarray) -> np.ndarray:
        """World velocity Jacobians of body points, shape (k, 3, 3): ``d(R p)/dt = -R S(p) omega``."""
        R = quat.to_matrix(alpha)
        return -R @ quat.skew(points)

    def projected_point_jacobians(self, alpha: np.ndarray, points: np.ndarray, directions: np.ndarray, R: np.ndarray | None = None) -> np.ndarray:
        """Rows ``d_i^T J_i`` (k, 3) for world directions ``d_i``: ``-d^T R S(p) = (p x R^T d)^T``."""
        R = quat.to_matrix(alpha) if R is None else R
        return quat.cross_rows(np.asarray(points), np.asarray(directions) @ R)

    def potential_energy(self, alpha: np.ndarray) -> float:
        """Gravitational potential energy ``-m g_world . (R c)`` (J)."""
        return float(-self.m * self.g_world @ (quat.to_matrix(alpha) @ self.c))

    def kinetic_energy(self, omega: np.ndarray) -> float:
        """``1/2 omega^T H omega`` (J)."""
        return float(0.5 * omega @ self.H @ omega)

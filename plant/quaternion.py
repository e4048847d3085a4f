"""Unit quaternions, scalar-first ``[eta, ex, ey, ez]``, world <- body.

Rotation matrices come from :mod:`scipy.spatial.transform`; the products and the
kinematic map of eq. 3 are written out because they act on non-unit quaternions
too (integrator stages, derivatives).
"""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

__all__ = ["multiply", "conjugate", "to_matrix", "from_rotation_vector", "normalize", "skew", "rate_map"]


def multiply(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Hamilton product ``a ⊗ b`` of two scalar-first quaternions."""
    a0, av = a[0], np.asarray(a[1:])
    b0, bv = b[0], np.asarray(b[1:])
    return np.concatenate(([a0 * b0 - av @ bv], a0 * bv + b0 * av + np.cross(av, bv)))


def conjugate(q: np.ndarray) -> np.ndarray:
    """``q^-1`` for a unit quaternion."""
    return np.array([q[0], -q[1], -q[2], -q[3]], dtype=float)


def normalize(q: np.ndarray) -> np.ndarray:
    """``q / |q|``."""
    q = np.asarray(q, dtype=float)
    return q / np.linalg.norm(q)


def to_matrix(q: np.ndarray) -> np.ndarray:
    """Rotation matrix R (world <- body) of a quaternion (normalised first)."""
    return Rotation.from_quat(np.asarray(q, dtype=float), scalar_first=True).as_matrix()


def from_rotation_vector(rv: np.ndarray) -> np.ndarray:
    """Quaternion ``exp(rv / 2)`` of a rotation vector (rad)."""
    return Rotation.from_rotvec(np.asarray(rv, dtype=float)).as_quat(scalar_first=True, canonical=False)


def skew(v: np.ndarray) -> np.ndarray:
    """Skew matrix ``S(v)`` with ``S(a) b = a x b``; ``v`` of shape (..., 3) gives (..., 3, 3)."""
    v = np.asarray(v, dtype=float)
    S = np.zeros(v.shape + (3,))
    S[..., 0, 1], S[..., 0, 2] = -v[..., 2], v[..., 1]
    S[..., 1, 0], S[..., 1, 2] = v[..., 2], -v[..., 0]
    S[..., 2, 0], S[..., 2, 1] = -v[..., 1], v[..., 0]
    return S


def rate_map(q: np.ndarray) -> np.ndarray:
    """The 4x3 map ``A(alpha)`` of eq. 3: ``alpha_dot = A omega = 1/2 alpha ⊗ [0, omega]``.

    ``omega`` is the body-frame angular velocity.
    """
    eta, ex, ey, ez = q
    return 0.5 * np.array(
        [
            [-ex, -ey, -ez],
            [eta, -ez, ey],
            [ez, eta, -ex],
            [-ey, ex, eta],
        ]
    )

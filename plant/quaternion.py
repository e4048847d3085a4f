"""Unit quaternions, scalar-first ``[eta, ex, ey, ez]``, world <- body.

The products, the rotation matrix and the kinematic map of eq. 3 are written out
(they act on non-unit quaternions too, and scipy's ``Rotation`` costs ~20 us a
call on the hot paths); the tests check them against :mod:`scipy.spatial.transform`.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike

__all__ = ["conjugate", "cross_rows", "exp_map", "from_rotation_vector", "multiply", "normalize", "rate_map", "skew", "to_matrix"]


def multiply(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Hamilton product ``a ⊗ b`` of two scalar-first quaternions."""
    a0, a1, a2, a3 = a
    b0, b1, b2, b3 = b
    return np.array(
        [
            a0 * b0 - a1 * b1 - a2 * b2 - a3 * b3,
            a0 * b1 + a1 * b0 + a2 * b3 - a3 * b2,
            a0 * b2 - a1 * b3 + a2 * b0 + a3 * b1,
            a0 * b3 + a1 * b2 - a2 * b1 + a3 * b0,
        ]
    )


def conjugate(q: np.ndarray) -> np.ndarray:
    """``q^-1`` for a unit quaternion."""
    return np.array([q[0], -q[1], -q[2], -q[3]], dtype=float)


def normalize(q: np.ndarray) -> np.ndarray:
    """``q / |q|``."""
    q = np.asarray(q, dtype=float)
    return q / np.linalg.norm(q)


def to_matrix(q: np.ndarray) -> np.ndarray:
    """Rotation matrix R (world <- body) of a quaternion (normalised first).

    Written out (scipy's ``Rotation`` costs ~20 us a call on this hot path; the
    tests check this against it).
    """
    w, x, y, z = q
    n = 2.0 / (w * w + x * x + y * y + z * z)
    return np.array(
        [
            [1.0 - n * (y * y + z * z), n * (x * y - w * z), n * (x * z + w * y)],
            [n * (x * y + w * z), 1.0 - n * (x * x + z * z), n * (y * z - w * x)],
            [n * (x * z - w * y), n * (y * z + w * x), 1.0 - n * (x * x + y * y)],
        ]
    )


def cross_rows(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise cross products of (k, 3) arrays (``np.cross`` costs ~40 us a call at this size)."""
    return np.column_stack((a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1], a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2], a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]))


def from_rotation_vector(rv: ArrayLike) -> np.ndarray:
    """Quaternion ``exp(rv / 2)`` of a rotation vector (rad)."""
    from scipy.spatial.transform import Rotation

    return Rotation.from_rotvec(np.asarray(rv, dtype=float)).as_quat(scalar_first=True, canonical=False)


def exp_map(rv: np.ndarray) -> np.ndarray:
    """Unit quaternion ``[cos(|rv|/2), sin(|rv|/2) rv/|rv|]`` of a rotation vector (rad), without scipy."""
    x, y, z = rv
    angle = math.sqrt(x * x + y * y + z * z)
    half = 0.5 if angle < 1e-12 else math.sin(angle / 2.0) / angle
    return np.array([math.cos(angle / 2.0), half * x, half * y, half * z])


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

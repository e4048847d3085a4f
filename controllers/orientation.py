"""Orientation error in the body frame (SPEC section 3) and the angle metric (SPEC section 5)."""

from __future__ import annotations

import math

import numpy as np

from plant import quaternion as quat

__all__ = ["orientation_error", "rotation_angle"]


def orientation_error(alpha: np.ndarray, alpha_d: np.ndarray) -> np.ndarray:
    """Body-frame error ``dq = vec(alpha^-1 ⊗ alpha_d)``, scalar part made non-negative.

    Equivalently ``dq = eta e_d - eta_d e + S(e_d) e`` (the paper's eq. 27 has
    the world-frame sign). For small errors ``dq`` is half the body-frame
    rotation vector from ``alpha`` to ``alpha_d``.
    """
    q = quat.multiply(quat.conjugate(alpha), alpha_d)
    return q[1:] if q[0] >= 0.0 else -q[1:]


def rotation_angle(alpha: np.ndarray, alpha_d: np.ndarray) -> float:
    """Angle (rad) of the rotation between ``alpha`` and ``alpha_d``: ``2 atan2(|vec q_e|, |eta_e|)``."""
    q = quat.multiply(quat.conjugate(alpha), alpha_d)
    return 2.0 * math.atan2(float(np.linalg.norm(q[1:])), abs(float(q[0])))

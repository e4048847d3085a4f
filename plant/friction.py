"""Friction: Stribeck joint friction (eq. 57 with its sign) and Coulomb tendon loss (eq. 58)."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from .parameters import RigParameters

__all__ = ["joint_friction", "tendon_transmission"]


def joint_friction(omega: np.ndarray, params: RigParameters) -> np.ndarray:
    """Joint friction torque ``tau_F`` (N m) per body axis at angular velocity ``omega`` (rad/s).

    ``tau_F,j = tanh(omega_j / omega_eps) (tau_c + (tau_s - tau_c) exp(-|omega_j / omega_s|^delta_s))
    + mu_v omega_j``. The tanh regularises the sign so that explicit integration
    does not chatter (docs/model.md section 1).
    """
    w = np.asarray(omega, dtype=float)
    stribeck = params.tau_c + (params.tau_s - params.tau_c) * np.exp(-(np.abs(w / params.omega_s) ** params.delta_s))
    return np.tanh(w / params.omega_eps) * stribeck + params.mu_v * w


def tendon_transmission(f: ArrayLike, params: RigParameters, l_dot: ArrayLike | None = None) -> np.ndarray:
    """Force (N) that reaches the link of the measured muscle force ``f`` (eq. 58).

    The ``loss`` reading: ``(1 - mu_c) f``. The ``coulomb`` reading: friction against the
    tendon's sliding at lengthening rate ``l_dot`` (m/s, 0 when not given):
    ``f (1 + mu_c tanh(l_dot / l_dot_eps))``.
    """
    f = np.asarray(f, dtype=float)
    if params.tendon_friction == "loss":
        return (1.0 - params.mu_c) * f
    l_dot = np.zeros_like(f) if l_dot is None else np.asarray(l_dot, dtype=float)
    return f * (1.0 + params.mu_c * np.tanh(l_dot / params.l_dot_eps))

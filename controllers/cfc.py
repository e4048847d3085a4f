"""Computed Force Control (eq. 13) and the low-level PI force controllers."""

from __future__ import annotations

import numpy as np

from plant import RigParameters

from .distribution import ForceDistribution
from .gains import CFCGains
from .model import RigModel
from .orientation import orientation_error

__all__ = ["CFCCentral", "ForceController"]


class CFCCentral:
    """Central CFC law, 200 Hz: ``tau_d = H (omega_dot_d + D (omega_d - omega) + P dq) + C omega + tau_G``, ``f_d = QP(tau_d)``."""

    def __init__(self, params: RigParameters, gains: CFCGains | None = None) -> None:
        self.model = RigModel(params)
        self.gains = gains or CFCGains()
        self.distribution = ForceDistribution(params.f_min)

    def reset(self) -> None:
        self.distribution.fallbacks = 0

    def torque(self, alpha, omega, alpha_d, omega_d, omega_dot_d) -> np.ndarray:
        """Desired joint torque ``tau_d`` (N m) of eq. 13."""
        g, m = self.gains, self.model
        dq = orientation_error(alpha, alpha_d)
        return m.H @ (omega_dot_d + g.D * (omega_d - omega) + g.P * dq) + m.coriolis(omega) @ omega + m.gravity(alpha)

    def step(self, alpha, omega, alpha_d, omega_d, omega_dot_d) -> np.ndarray:
        """Desired muscle forces ``f_d`` (N)."""
        return self.distribution(self.model.jacobian(alpha), self.torque(alpha, omega, alpha_d, omega_d, omega_dot_d))


class ForceController:
    """PI force control with static feed-forward and anti-windup, 1 kHz, for one or several muscles.

    ``v = v_ff + kp (f_d - f) + ki I`` with ``v_ff = R_A r_s f_d / (N eta_G c_M)``
    (the holding voltage of ``f_d``), saturated at ``+-V_max``. The integral
    ``I`` of the force error stops while the output is saturated in the
    direction the error pushes (conditional integration).

    Arrays are per muscle; one instance per muscle uses arrays of length 1.
    """

    def __init__(self, params: RigParameters, gains: CFCGains | None = None, n: int = 1) -> None:
        self.params = params
        self.gains = gains or CFCGains()
        self.n = n
        self.reset()

    def reset(self) -> None:
        self.integral = np.zeros(self.n)

    @property
    def state(self) -> np.ndarray:
        return self.integral.copy()

    def set_state(self, state) -> None:
        self.integral[:] = state

    def step(self, f_d, f, h: float) -> np.ndarray:
        """Voltages (V) for desired forces ``f_d`` and measured forces ``f`` (N); ``h`` is the step (s)."""
        p, g = self.params, self.gains
        e = np.asarray(f_d, dtype=float) - f
        v = p.holding_voltage(f_d) + g.kp * e + g.ki * self.integral
        saturated = np.abs(v) >= p.V_max
        winding_up = saturated & (np.sign(e) == np.sign(v))
        self.integral += np.where(winding_up, 0.0, e * h)
        return np.clip(v, -p.V_max, p.V_max)

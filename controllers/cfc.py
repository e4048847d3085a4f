"""Computed Force Control (eq. 13) and the low-level PI force controllers."""

from __future__ import annotations

import math

import numpy as np

from .distribution import ForceDistribution
from .gains import CFCGains
from .model import RigModel

__all__ = ["CFCCentral", "ForceController", "per_muscle"]


def per_muscle(params, n: int) -> list:
    """``n`` drives: ``params`` repeated when it is one drive, else the sequence itself (checked to have ``n``)."""
    if isinstance(params, (list, tuple)):
        if len(params) != n:
            raise ValueError(f"expected {n} muscle drives, got {len(params)}")
        return list(params)
    return [params] * n


class CFCCentral:
    """Central CFC law, 200 Hz: ``tau_d = H (omega_dot_d + D (omega_d - omega) + P dq) + C omega + tau_G``, ``f_d = QP(tau_d)``.

    For any rig: ``omega`` is the velocity ``q_dot`` (nv), ``dq`` the pose error per joint.

    Parameters
    ----------
    rig : Rig, str, path or RigParameters
        The controller's model of the rig (see :class:`~controllers.model.RigModel`).
    gains : CFCGains, optional
    """

    def __init__(self, rig, gains: CFCGains | None = None) -> None:
        self.model = RigModel(rig)
        self.gains = gains or CFCGains()
        self.distribution = ForceDistribution(self.model.f_min)
        #: Muscles known to have failed: they get no force and produce no torque.
        self.disabled = np.zeros(self.model.n_muscles, dtype=bool)
        self.omega_filtered = None

    def reset(self) -> None:
        self.distribution.fallbacks = 0
        self.disabled[:] = False
        self.omega_filtered = None

    def torque(self, alpha, omega, alpha_d, omega_d, omega_dot_d, terms=None) -> np.ndarray:
        """Desired joint torque ``tau_d`` (N m) of eq. 13 (``terms``: the model at ``alpha``, if already evaluated)."""
        g, m = self.gains, self.model
        terms = terms or m.terms(alpha)
        dq = m.pose_error(alpha, alpha_d)
        return terms.H @ (omega_dot_d + g.D * (omega_d - omega) + g.P * dq) + m.coriolis(terms, omega) @ omega + terms.tau_G

    def step(self, alpha, omega, alpha_d, omega_d, omega_dot_d, h: float = 5e-3) -> np.ndarray:
        """Desired muscle forces ``f_d`` (N); ``h`` (s) discretises the body-rate filter exactly."""
        omega = self._filter(np.asarray(omega, dtype=float), h)
        terms = self.model.terms(alpha)
        return self.distribution(terms.L, self.torque(alpha, omega, alpha_d, omega_d, omega_dot_d, terms), self.disabled)

    def _filter(self, omega: np.ndarray, h: float) -> np.ndarray:
        """First-order filter on the measured body rate (``T_omega``; none when 0)."""
        T = self.gains.T_omega
        if T <= 0.0:
            return omega
        if self.omega_filtered is None:
            self.omega_filtered = omega.copy()
        self.omega_filtered += (1.0 - math.exp(-h / T)) * (omega - self.omega_filtered)
        return self.omega_filtered


class ForceController:
    """PI force control with static feed-forward and anti-windup, 1 kHz, for one or several muscles.

    ``v = v_ff + kp (f_d - f) + ki I`` with ``v_ff = R_A r_s f_d / (N eta_G c_M)``
    (the holding voltage of ``f_d``), saturated at ``+-V_max``. The integral
    ``I`` of the force error stops while the output is saturated in the
    direction the error pushes (conditional integration).

    ``params`` is the muscles' drive (:class:`~plant.RigParameters` or a
    :class:`~plant.MuscleParameters`: ``R_A``, ``r_s``, ``N``, ``eta_G``, ``c_M``, ``V_max``), the
    same for all ``n`` muscles, or a sequence of ``n`` drives, one per muscle.
    Arrays are per muscle; one instance per muscle uses arrays of length 1. The
    law runs as scalar code per muscle: at five muscles that is faster than
    numpy, and one muscle computes the same numbers alone or in a bank.
    """

    def __init__(self, params, gains: CFCGains | None = None, n: int = 1) -> None:
        self.params = params
        self.gains = gains or CFCGains()
        self.n = n
        drives = per_muscle(params, n)
        self._feedforward = [p.R_A * p.r_s / (p.N * p.eta_G * p.c_M) for p in drives]
        self._v_max = [p.V_max for p in drives]
        self._v = np.zeros(n)
        self.reset()

    def reset(self) -> None:
        self.integral = [0.0] * self.n
        self.filtered = [math.nan] * self.n  # the force filter's state (T_f), nan until the first step

    @property
    def state(self) -> np.ndarray:
        return np.array(self.integral + self.filtered)

    def set_state(self, state) -> None:
        state = [float(x) for x in state]
        self.integral, self.filtered = state[: self.n], state[self.n :] if len(state) > self.n else [math.nan] * self.n

    def step(self, f_d, f, h: float) -> np.ndarray:
        """Voltages (V) for desired forces ``f_d`` and measured forces ``f`` (N); ``h`` is the step (s)."""
        kp, ki, T = self.gains.kp, self.gains.ki, self.gains.T_f
        out, integral, filtered, feedforward, limits = self._v, self.integral, self.filtered, self._feedforward, self._v_max
        a = 1.0 - math.exp(-h / T) if T > 0.0 else 1.0
        rows = (x.tolist() if isinstance(x, np.ndarray) else list(np.atleast_1d(x)) for x in (f_d, f))
        for i, (fd, fi) in enumerate(zip(*rows)):
            if T > 0.0:
                filtered[i] = fi if math.isnan(filtered[i]) else filtered[i] + a * (fi - filtered[i])
                fi = filtered[i]
            e = fd - fi
            v_max = limits[i]
            v = feedforward[i] * fd + kp * e + ki * integral[i]
            if not (abs(v) >= v_max and (e > 0.0) == (v > 0.0) and e != 0.0):
                integral[i] += e * h
            out[i] = min(max(v, -v_max), v_max)
        return out.copy()

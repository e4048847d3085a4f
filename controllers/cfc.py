"""Computed Force Control (eq. 13) and the low-level PI force controllers."""

from __future__ import annotations

import ctypes
import math

import numpy as np

from .central import CentralController
from .compiled import CompiledLaw
from .gain_sets import CFCGains

__all__ = ["CFCCentral", "ForceController", "per_muscle"]


def per_muscle(params, n: int) -> list:
    """``n`` drives: ``params`` repeated when it is one drive, else the sequence itself (checked to have ``n``)."""
    if isinstance(params, (list, tuple)):
        if len(params) != n:
            raise ValueError(f"expected {n} muscle drives, got {len(params)}")
        return list(params)
    return [params] * n


class CFCCentral(CentralController):
    """Central CFC law, 200 Hz: ``tau_d = H (omega_dot_d + D (omega_d - omega) + P dq) + C omega + tau_G``, ``f_d = QP(tau_d)``.

    For any rig: ``omega`` is the velocity ``q_dot`` (nv), ``dq`` the pose error per joint. The
    measured rate is first filtered with the time constant ``T_omega`` (none when 0). The law is
    compiled (``controllers/native/msk_central.c``, ``msk_cfc_step``): the code the native CFC
    FMU runs.

    Parameters
    ----------
    rig : Rig, str, path or RigParameters
        The controller's model of the rig (see :class:`~controllers.model.RigModel`).
    gains : CFCGains, optional
    """

    law = "msk_cfc_step"

    def __init__(self, rig, gains: CFCGains | None = None) -> None:
        super().__init__(rig)
        self.gains = gains or CFCGains()

    def gain_sets(self) -> tuple:
        return (self.gains,)

    @property
    def omega_filtered(self) -> np.ndarray | None:
        """The filtered rate (nv), or None before the filter's first step (it starts at the measurement)."""
        return self.record.omega_filtered.copy() if self.record.struct.filtered else None

    @omega_filtered.setter
    def omega_filtered(self, value) -> None:
        self.record.struct.filtered = int(value is not None)
        if value is not None:
            self.record.omega_filtered[:] = value

    def step(self, alpha, omega, alpha_d, omega_d, omega_dot_d, h: float = 5e-3) -> np.ndarray:
        """Desired muscle forces ``f_d`` (N); ``h`` (s) discretises the rate filter exactly."""
        self._run(h, alpha, omega, None, alpha_d, omega_d, omega_dot_d)
        return self.record.outputs["f_d"].copy()


class ForceController(CompiledLaw):
    """PI force control with static feed-forward and anti-windup, 1 kHz, for one or several muscles.

    ``v = v_ff + kp (f_d - f) + ki I`` with ``v_ff = R_A r_s f_d / (N eta_G c_M)``
    (the holding voltage of ``f_d``), saturated at ``+-V_max``. The integral
    ``I`` of the force error stops while the output is saturated in the
    direction the error pushes (conditional integration).

    ``params`` is the muscles' drive (:class:`~plant.RigParameters` or a
    :class:`~plant.MuscleParameters`: ``R_A``, ``r_s``, ``N``, ``eta_G``, ``c_M``, ``V_max``), the
    same for all ``n`` muscles, or a sequence of ``n`` drives, one per muscle.
    Arrays are per muscle; one instance per muscle uses arrays of length 1, and one muscle
    computes the same numbers alone or in a bank.
    """

    def __init__(self, params, gains: CFCGains | None = None, n: int = 1) -> None:
        from .compiled import ForceLaw, muscle_library, pointer

        self.params = params
        self.gains = gains or CFCGains()
        self.n = n
        drives = per_muscle(params, n)
        self._feedforward = np.array([p.R_A * p.r_s / (p.N * p.eta_G * p.c_M) for p in drives])
        self._v_max = np.array([float(p.V_max) for p in drives])
        self.integral = np.zeros(n)
        self.filtered = np.full(n, math.nan)  # the force filter's state (T_f), nan until the first step
        self._f_d, self._f, self._v = np.zeros(n), np.zeros(n), np.zeros(n)
        arrays = ("feedforward", "v_max", "integral", "filtered", "f_d", "f", "v")
        self._law = ForceLaw(n=n, **{a: pointer(getattr(self, a if a in ("integral", "filtered") else f"_{a}")) for a in arrays})
        self._ref, self._call, self._law_gains = ctypes.byref(self._law), muscle_library().msk_force_step, None

    def reset(self) -> None:
        self.integral[:] = 0.0
        self.filtered[:] = math.nan

    @property
    def state(self) -> np.ndarray:
        return np.concatenate([self.integral, self.filtered])

    def set_state(self, state) -> None:
        state = np.asarray(state, dtype=float)
        self.integral[:] = state[: self.n]
        self.filtered[:] = state[self.n :] if len(state) > self.n else math.nan

    def step(self, f_d, f, h: float) -> np.ndarray:
        """Voltages (V) for desired forces ``f_d`` and measured forces ``f`` (N); ``h`` is the step (s).

        The law is compiled (``controllers/native/msk_muscle.c``, ``msk_force_step``): the code the
        native ForceControl and CFCMuscles FMUs run.
        """
        if self.gains is not self._law_gains:
            g, law = self.gains, self._law
            law.kp, law.ki, law.T_f = g.kp, g.ki, g.T_f
            self._law_gains = g
        self._f_d[:] = f_d
        self._f[:] = f
        self._call(self._ref, h)
        return self._v.copy()

"""Dynamic Surface Control: central law (eqs. 15, 16, 59) and muscle-level law (eqs. 17, 21, 24, 25)."""

from __future__ import annotations

import ctypes

import numpy as np

from .central import CentralController
from .cfc import per_muscle
from .compiled import CompiledLaw
from .gain_sets import DSCGains

__all__ = ["DSCCentral", "DSCMuscle"]


class DSCCentral(CentralController):
    """Central DSC, 200 Hz: the virtual force ``phi1`` and the feed-forward ``phi2_ffw`` of each muscle.

    ``r = omega - omega_d - Lambda1 dq`` (eq. 16);
    ``phi1 = QP(H (omega_dot_d + Lambda1 (omega_d - omega)) + C (omega_d + Lambda1 dq) + tau_G - K_d H r)`` (eq. 15);
    ``phi2_ffw = L r - K L omega`` (eq. 59).

    For any rig: ``omega`` is the velocity ``q_dot`` (nv), ``dq`` the pose error per joint, ``C``
    the Coriolis matrix of :meth:`plant.MuJoCoSkeleton.coriolis` (eq. 15 multiplies it with
    ``omega_d + Lambda1 dq``). The law is compiled (``controllers/native/msk_central.c``,
    ``msk_dsc_step``): the code the native DSC FMU runs.

    Parameters
    ----------
    rig : Rig, str, path or RigParameters
        The controller's model of the rig (see :class:`~controllers.model.RigModel`).
    gains : DSCGains, optional
    """

    law = "msk_dsc_step"

    def __init__(self, rig, gains: DSCGains | None = None, networks=None) -> None:
        super().__init__(rig, networks)
        self.gains = gains or DSCGains()

    def gain_sets(self) -> tuple:
        return (self.gains,)

    def step(self, alpha, omega, f, alpha_d, omega_d, omega_dot_d, h: float) -> tuple[np.ndarray, np.ndarray]:
        """``phi1`` (N) and ``phi2_ffw`` (N/s) for every muscle; ``h`` is the central step (s)."""
        self._run(h, alpha, omega, f, alpha_d, omega_d, omega_dot_d)
        out = self.record.outputs
        return out["phi1"].copy(), out["phi2_ffw"].copy()


class DSCMuscle(CompiledLaw):
    """Muscle-level DSC, 1 kHz, for one or several muscles (arrays per muscle).

    ``z1 = f - s1``, ``phi2 = (s1_dot + phi2_ffw - Lambda2 z1) / g1`` (eq. 21);
    ``z2 = theta_dot - s2``, ``v = (s2_dot - g1 z1 - Lambda3 z2 - f2) / g2`` (eq. 24), saturated.
    The filters ``mu_i s_i_dot + s_i = phi_i`` (eq. 17) are discretised exactly:
    ``s_dot = (phi - s) / mu`` (eq. 25) before ``s += (1 - exp(-h/mu)) (phi - s)``.
    On the first step the filters start at their inputs (``s1 = phi1``, ``s2 = phi2``).

    ``params`` is the muscles' drive (:class:`~plant.RigParameters` or a
    :class:`~plant.MuscleParameters`: ``g1``, ``g2``, ``motor_damping``, ``r_s``, ``J_T``, ``V_max``),
    the same for all ``n`` muscles, or a sequence of ``n`` drives, one per muscle.
    One muscle computes the same numbers alone or in a bank.
    """

    def __init__(self, params, gains: DSCGains | None = None, n: int = 1) -> None:
        from .compiled import DSCLaw, muscle_library, pointer

        self.params = params
        self.gains = gains or DSCGains()
        self.n = n
        self._drive = np.array([(p.g1, p.g2, p.motor_damping, p.r_s / p.J_T, p.V_max) for p in per_muscle(params, n)], dtype=float).reshape(n, 5)
        self.s1, self.s2 = np.zeros(n), np.zeros(n)
        self._inputs = np.zeros((4, n))  # phi1, phi2_ffw, f, theta_dot
        self._v = np.zeros(n)
        phi1, ffw, f, td = (pointer(row) for row in self._inputs)
        self._law = DSCLaw(n=n, drive=pointer(self._drive), s1=pointer(self.s1), s2=pointer(self.s2), phi1=phi1, phi2_ffw=ffw, f=f, theta_dot=td, v=pointer(self._v))
        self._ref, self._call, self._law_gains = ctypes.byref(self._law), muscle_library().msk_dsc_muscle_step, None

    @property
    def started(self) -> bool:
        """Whether the filters have started (they start at their inputs on the first step)."""
        return bool(self._law.started)

    @started.setter
    def started(self, value: bool) -> None:
        self._law.started = int(bool(value))

    def reset(self) -> None:
        self.s1[:] = 0.0
        self.s2[:] = 0.0
        self._law.started = 0

    @property
    def state(self) -> np.ndarray:
        return np.concatenate([self.s1, self.s2, [float(self.started)]])

    def set_state(self, state) -> None:
        state = np.asarray(state, dtype=float)
        self.s1[:], self.s2[:] = state[: self.n], state[self.n : 2 * self.n]
        self._law.started = int(bool(state[-1]))

    def step(self, phi1, phi2_ffw, f, theta_dot, h: float) -> np.ndarray:
        """Voltages (V) from the central outputs and the measured force (N) and spindle velocity (rad/s).

        The law is compiled (``controllers/native/msk_muscle.c``, ``msk_dsc_muscle_step``): the code
        the native DSCMuscle and DSCMuscles FMUs run.
        """
        if self.gains is not self._law_gains:
            g, law = self.gains, self._law
            law.mu1, law.mu2, law.lambda2, law.lambda3 = g.mu1, g.mu2, g.Lambda2, g.Lambda3
            self._law_gains = g
        inputs = self._inputs
        inputs[0], inputs[1], inputs[2], inputs[3] = phi1, phi2_ffw, f, theta_dot
        self._call(self._ref, h)
        return self._v.copy()

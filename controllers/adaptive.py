"""Adaptive DSC (eqs. 46-51): RBF networks that learn joint and tendon friction."""

from __future__ import annotations

import numpy as np

from .dsc import DSCCentral
from .gain_sets import AdaptiveGains, DSCGains

__all__ = ["AdaptiveDSCCentral", "RBFNetwork", "joint_friction_network", "tendon_friction_network"]


class RBFNetwork:
    """Gaussian radial basis functions ``Phi_k(x) = exp(-(x - c_k)^2 / sigma_k^2)`` (eq. 47).

    Parameters
    ----------
    centres, widths : array_like (l,)
        Centres ``c_k`` and widths ``sigma_k`` (units of the input).
    """

    def __init__(self, centres, widths) -> None:
        self.centres = np.asarray(centres, dtype=float)
        self.widths = np.asarray(widths, dtype=float)
        if self.centres.shape != self.widths.shape or np.any(self.widths <= 0):
            raise ValueError("RBF centres and widths must have the same shape and widths must be > 0")

    @property
    def size(self) -> int:
        return int(self.centres.size)

    def __call__(self, x) -> np.ndarray:
        """Activations, shape ``x.shape + (l,)``."""
        d = (np.asarray(x, dtype=float)[..., None] - self.centres) / self.widths
        return np.exp(-d * d)


def joint_friction_network() -> RBFNetwork:
    """15 neurons on body rate (rad/s): 0 and +-logspace(1e-3, 1, 7), widths ``0.8 |c|`` (1e-3 at 0).

    Logarithmic spacing resolves the Stribeck peak near zero velocity.
    """
    positive = np.logspace(-3.0, 0.0, 7)
    centres = np.concatenate([-positive[::-1], [0.0], positive])
    return RBFNetwork(centres, np.where(centres == 0.0, 1e-3, 0.8 * np.abs(centres)))


def tendon_friction_network(f_max: float = 100.0) -> RBFNetwork:
    """11 equidistant neurons on muscle force over [0, f_max] (N), width f_max / 10."""
    return RBFNetwork(np.linspace(0.0, f_max, 11), np.full(11, f_max / 10.0))


class AdaptiveDSCCentral(DSCCentral):
    """Central DSC with friction compensation (eq. 46), weights adapted at the central rate.

    ``phi1 = QP(... + tau_F_hat) + f_F_hat`` with ``tau_F_hat,j = Theta_JF,j^T Phi(omega_j)`` and
    ``f_F_hat,i = Theta_MF,i^T Phi(f_i)`` (eq. 48): one joint network per degree of freedom,
    one tendon network per muscle. Each step the weights follow
    ``Theta_dot = -Gamma Phi r_i - Sigma Theta`` with ``r_JF = r``, ``r_MF = -L r``
    (eqs. 50, 51), integrated by explicit Euler over the step and clipped to
    ``+-Theta_max`` (bounded weights), outside a dead zone ``|r| <= r_dead`` only (inside it the
    error is noise, and adapting to it makes the weights drift). Weights start at 0. The law is
    compiled (``controllers/native/msk_central.c``, ``msk_adsc_step``): the code the native
    AdaptiveDSC FMU runs.
    """

    law = "msk_adsc_step"

    def __init__(self, rig, gains: DSCGains | None = None, adaptive: AdaptiveGains | None = None) -> None:
        self.joint_net = joint_friction_network()
        self.tendon_net = tendon_friction_network()
        super().__init__(rig, gains, (self.joint_net, self.tendon_net))
        self.adaptive = adaptive or AdaptiveGains()
        self.reset()

    def gain_sets(self) -> tuple:
        return (self.gains, self.adaptive)

    def reset(self) -> None:
        super().reset()
        r = self.record
        r.theta_jf[:], r.theta_mf[:] = 0.0, 0.0
        r.outputs["tau_F_hat"][:], r.outputs["f_F_hat"][:] = 0.0, 0.0

    @property
    def theta_jf(self) -> np.ndarray:
        """The joint-friction networks' weights (nv, neurons), N m (the law's own array)."""
        return self.record.theta_jf

    @property
    def theta_mf(self) -> np.ndarray:
        """The tendon-friction networks' weights (m, neurons), N (the law's own array)."""
        return self.record.theta_mf

    @property
    def tau_F_hat(self) -> np.ndarray:
        """The last step's joint friction estimate (nv), N m."""
        return self.record.outputs["tau_F_hat"]

    @tau_F_hat.setter
    def tau_F_hat(self, value) -> None:
        self.record.outputs["tau_F_hat"][:] = value

    @property
    def f_F_hat(self) -> np.ndarray:
        """The last step's tendon friction estimate (m), N."""
        return self.record.outputs["f_F_hat"]

    @f_F_hat.setter
    def f_F_hat(self, value) -> None:
        self.record.outputs["f_F_hat"][:] = value

    @property
    def state(self) -> np.ndarray:
        return np.concatenate([self.theta_jf.ravel(), self.theta_mf.ravel()])

    def set_state(self, state) -> None:
        state = np.asarray(state, dtype=float)
        self.theta_jf[:] = state[: self.theta_jf.size].reshape(self.theta_jf.shape)
        self.theta_mf[:] = state[self.theta_jf.size :].reshape(self.theta_mf.shape)

    def hold_joint_activations(self, omega) -> None:
        """Hold the joint networks' activations at the rate ``omega`` (nv, rad/s) whatever the rate the law is
        given, or evaluate them again (None): the linearisation's, about a run whose compensation switches
        with the rate's sign (:func:`controllers.stability.loop_stability`)."""
        self.record.hold(None if omega is None else self.joint_net(np.asarray(omega, dtype=float)))

    def joint_activations(self, omega) -> np.ndarray:
        """The joint networks' activations (nv, neurons) the law uses at rate ``omega``: the held ones while held."""
        return self.record.held_jf.copy() if self.record.holding else self.joint_net(omega)

    def joint_friction_estimate(self, omega) -> np.ndarray:
        """``tau_F_hat`` (N m) at body rate ``omega`` with the current weights (eq. 48, for analysis)."""
        return np.sum(self.theta_jf * self.joint_activations(omega), axis=-1)

    def tendon_friction_estimate(self, f) -> np.ndarray:
        """``f_F_hat`` (N) at muscle forces ``f`` with the current weights (eq. 48, for analysis)."""
        return np.sum(self.theta_mf * self.tendon_net(f), axis=-1)

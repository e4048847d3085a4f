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
    ``+-Theta_max`` (bounded weights). Weights start at 0.
    """

    def __init__(self, rig, gains: DSCGains | None = None, adaptive: AdaptiveGains | None = None) -> None:
        super().__init__(rig, gains)
        self.adaptive = adaptive or AdaptiveGains()
        self.joint_net = joint_friction_network()
        self.tendon_net = tendon_friction_network()
        self.reset()

    def reset(self) -> None:
        super().reset()
        self.theta_jf = np.zeros((self.model.n_dof, self.joint_net.size))
        self.theta_mf = np.zeros((self.model.n_muscles, self.tendon_net.size))
        self.tau_F_hat = np.zeros(self.model.n_dof)
        self.f_F_hat = np.zeros(self.model.n_muscles)

    @property
    def state(self) -> np.ndarray:
        return np.concatenate([self.theta_jf.ravel(), self.theta_mf.ravel()])

    def set_state(self, state) -> None:
        state = np.asarray(state, dtype=float)
        self.theta_jf[:] = state[: self.theta_jf.size].reshape(self.theta_jf.shape)
        self.theta_mf[:] = state[self.theta_jf.size :].reshape(self.theta_mf.shape)

    def joint_friction_estimate(self, omega) -> np.ndarray:
        """``tau_F_hat`` (N m) at body rate ``omega`` with the current weights."""
        return np.sum(self.theta_jf * self.joint_net(omega), axis=-1)

    def tendon_friction_estimate(self, f) -> np.ndarray:
        """``f_F_hat`` (N) at muscle forces ``f`` with the current weights."""
        return np.sum(self.theta_mf * self.tendon_net(f), axis=-1)

    def step(self, alpha, omega, f, alpha_d, omega_d, omega_dot_d, h: float) -> tuple[np.ndarray, np.ndarray]:
        a = self.adaptive
        dq, r = self.errors(alpha, omega, alpha_d, omega_d)
        terms = self.model.terms(alpha)
        L = terms.L
        phi_jf, phi_mf = self.joint_net(omega), self.tendon_net(f)
        self.tau_F_hat = np.sum(self.theta_jf * phi_jf, axis=-1)
        self.f_F_hat = np.sum(self.theta_mf * phi_mf, axis=-1)
        tau = self.torque(omega, omega_d, omega_dot_d, dq, r, terms) + self.tau_F_hat
        phi1 = np.where(self.disabled, 0.0, self.distribution(L, tau, self.disabled) + self.f_F_hat)
        phi2_ffw = self.feedforward(L, omega, r)
        r_mf = -L @ r
        # dead zone (Peterson and Narendra): inside it the error is noise, and adapting to it makes
        # the weights drift; outside it the gradient laws of eq. 50 run unchanged
        learn = 1.0 if float(np.linalg.norm(r)) > a.r_dead else 0.0
        self.theta_jf += h * (-learn * a.Gamma_JF * phi_jf * r[:, None] - a.Sigma * self.theta_jf)
        self.theta_mf += h * (-learn * a.Gamma_MF * phi_mf * r_mf[:, None] - a.Sigma * self.theta_mf)
        np.clip(self.theta_jf, -a.Theta_max_JF, a.Theta_max_JF, out=self.theta_jf)
        np.clip(self.theta_mf, -a.Theta_max_MF, a.Theta_max_MF, out=self.theta_mf)
        return phi1, phi2_ffw

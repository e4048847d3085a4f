"""The paper rig's plant dynamics (eqs. 2-5, 43, 57, 58) in plain numpy: the analytic test oracle.

One link on a spherical joint (:class:`~plant.skeleton.SphericalJoint`), written out by hand.
The state vector is ``x = [alpha (4), omega (3), theta (m), theta_dot (m)]``
(:class:`PlantState` gives it names). The plant of every rig, :class:`plant.Plant`, runs
MuJoCo's skeleton in the compiled C kernel (``plant/native/msk_plant.c``); the tests check it against
this module on the paper rig.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import quaternion as quat
from .friction import joint_friction, tendon_transmission
from .muscles import muscle_jacobian, muscle_lengths, spindle_acceleration, spring_energy, spring_force
from .parameters import RigParameters
from .skeleton import SphericalJoint

__all__ = ["PlantState", "muscle_forces", "rk4_step", "state_derivative", "total_energy"]


@dataclass
class PlantState:
    """Named view of the plant state.

    Attributes
    ----------
    alpha : ndarray (4,)
        Link orientation, unit quaternion world <- body.
    omega : ndarray (3,)
        Body-frame angular velocity (rad/s).
    theta : ndarray (m,)
        Spindle (gear output) angles (rad).
    theta_dot : ndarray (m,)
        Spindle velocities (rad/s).
    """

    alpha: np.ndarray
    omega: np.ndarray
    theta: np.ndarray
    theta_dot: np.ndarray

    def to_vector(self) -> np.ndarray:
        return np.concatenate([self.alpha, self.omega, self.theta, self.theta_dot]).astype(float)

    @classmethod
    def from_vector(cls, x: np.ndarray, n_muscles: int) -> PlantState:
        m = n_muscles
        return cls(x[0:4].copy(), x[4:7].copy(), x[7 : 7 + m].copy(), x[7 + m : 7 + 2 * m].copy())


def muscle_forces(x: np.ndarray, params: RigParameters, l_rest: np.ndarray, skeleton: SphericalJoint | None = None, active: np.ndarray | None = None) -> np.ndarray:
    """Muscle forces ``f`` (N) of state ``x``: spring of extension ``l + r_s theta - l_rest``.

    ``active[i] = 0`` marks a snapped tendon, which carries no force.
    """
    skeleton = skeleton or SphericalJoint.from_parameters(params)
    m = params.n_muscles
    alpha = quat.normalize(x[0:4])
    delta = muscle_lengths(skeleton, alpha, params) + params.r_s * x[7 : 7 + m] - l_rest
    f = spring_force(delta, params)
    return f if active is None else f * active


def state_derivative(x: np.ndarray, v: np.ndarray, params: RigParameters, l_rest: np.ndarray, skeleton: SphericalJoint | None = None, active: np.ndarray | None = None) -> np.ndarray:
    """Time derivative of the plant state.

    Parameters
    ----------
    x : ndarray (7 + 2m,)
        State ``[alpha, omega, theta, theta_dot]``.
    v : ndarray (m,)
        Armature voltages (V), already saturated.
    params : RigParameters
    l_rest : ndarray (m,)
        Spring rest lengths (m): extension ``delta = l + r_s theta - l_rest``.

    Returns
    -------
    ndarray (7 + 2m,)
        ``[alpha_dot (eq. 3), omega_dot (eq. 43), theta_dot, theta_ddot (eq. 4)]`` with
        ``H omega_dot = -L^T f_link - omega x (H omega) - tau_G - tau_F`` with ``f_link`` of
        :func:`~plant.friction.tendon_transmission` (eq. 58, either reading).
    """
    skeleton = skeleton or SphericalJoint.from_parameters(params)
    m = params.n_muscles
    q, omega = x[0:4], x[4:7]
    theta_dot = x[7 + m : 7 + 2 * m]
    alpha = quat.normalize(q)
    L = muscle_jacobian(skeleton, alpha, params)
    f = muscle_forces(x, params, l_rest, skeleton, active)
    torque = -L.T @ tendon_transmission(f, params, L @ omega) - skeleton.coriolis(alpha, omega) @ omega - skeleton.gravity_torque(alpha) - joint_friction(omega, params)
    omega_dot = np.linalg.solve(skeleton.mass_matrix(alpha), torque)
    alpha_dot = quat.multiply(q, np.concatenate(([0.0], omega))) / 2.0
    return np.concatenate([alpha_dot, omega_dot, theta_dot, spindle_acceleration(theta_dot, f, v, params)])


def rk4_step(x: np.ndarray, v: np.ndarray, h: float, substeps: int, params: RigParameters, l_rest: np.ndarray, active: np.ndarray | None = None) -> np.ndarray:
    """Advance the state by ``h`` seconds: ``substeps`` classical RK4 steps, voltage held.

    The quaternion is renormalised after every substep.
    """
    skeleton = SphericalJoint.from_parameters(params)
    v = np.clip(v, -params.V_max, params.V_max)
    dt = h / substeps
    x = np.array(x, dtype=float)
    for _ in range(substeps):
        k1 = state_derivative(x, v, params, l_rest, skeleton, active)
        k2 = state_derivative(x + 0.5 * dt * k1, v, params, l_rest, skeleton, active)
        k3 = state_derivative(x + 0.5 * dt * k2, v, params, l_rest, skeleton, active)
        k4 = state_derivative(x + dt * k3, v, params, l_rest, skeleton, active)
        x = x + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
        x[0:4] /= np.linalg.norm(x[0:4])
    return x


def total_energy(x: np.ndarray, params: RigParameters, l_rest: np.ndarray) -> float:
    """Mechanical energy (J): link kinetic + gravity + springs + spindle kinetic (``1/2 J_T theta_dot^2``)."""
    skeleton = SphericalJoint.from_parameters(params)
    m = params.n_muscles
    alpha = quat.normalize(x[0:4])
    delta = muscle_lengths(skeleton, alpha, params) + params.r_s * x[7 : 7 + m] - l_rest
    theta_dot = x[7 + m : 7 + 2 * m]
    return skeleton.kinetic_energy(x[4:7]) + skeleton.potential_energy(alpha) + spring_energy(delta, params) + 0.5 * params.J_T * float(theta_dot @ theta_dot)

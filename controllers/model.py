"""What a controller knows of the rig: its own copy of the parameters, evaluated at a pose."""

from __future__ import annotations

import numpy as np

from plant import RigParameters, SphericalJoint, muscle_jacobian
from plant import quaternion as quat

__all__ = ["RigModel"]


class RigModel:
    """The controller's model of the rig (its own :class:`~plant.RigParameters`, possibly wrong on purpose).

    Friction is not part of it: CFC and DSC ignore friction, the adaptive DSC learns it.
    """

    def __init__(self, params: RigParameters) -> None:
        self.params = params
        self.joint = SphericalJoint.from_parameters(params)
        self.H = np.array(params.H)

    def rotation(self, alpha: np.ndarray) -> np.ndarray:
        """``R(alpha)``, computed once per step and passed to :meth:`jacobian` and :meth:`gravity`."""
        return quat.to_matrix(alpha)

    def jacobian(self, alpha: np.ndarray, R: np.ndarray | None = None) -> np.ndarray:
        """Muscle Jacobian ``L`` (m/rad) at pose ``alpha``."""
        return muscle_jacobian(self.joint, alpha, self.params, R)

    def coriolis(self, omega: np.ndarray) -> np.ndarray:
        """``C(omega) = -S(H omega)``."""
        return self.joint.coriolis(None, omega)

    def gravity(self, alpha: np.ndarray, R: np.ndarray | None = None) -> np.ndarray:
        """``tau_G(alpha)`` (N m)."""
        return self.joint.gravity_torque(alpha, R)

    def f2(self, theta_dot: np.ndarray, f: np.ndarray) -> np.ndarray:
        """Drift of the spindle dynamics (rad/s^2), eq. 22: ``-(N^2 eta_G c_M^2/(R_A J_T)) theta_dot - (r_s/J_T) f``."""
        p = self.params
        return -p.motor_damping * theta_dot - (p.r_s / p.J_T) * f

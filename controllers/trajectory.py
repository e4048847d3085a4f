"""Reference trajectories: the paper's Section VI (SPEC section 2), for one ball joint or any rig.

A rotation by ``phi(t) = A (1 - cos(2 pi t / T)) / 2`` about a fixed axis in the
X-Y plane: up to ``A`` at ``T / 2`` and back to rest at ``T``. The motion is
periodic in ``T``, so a run longer than one duration repeats it. :class:`RigTrajectory`
moves every joint of a rig at once with this profile from its home pose.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from plant.parameters import Range, check_range

__all__ = ["ReferenceTrajectory", "JointMotion", "RigTrajectory"]


@dataclass(frozen=True)
class ReferenceTrajectory:
    """Desired orientation, body rate and acceleration over time.

    Parameters
    ----------
    axis_deg : float
        Azimuth of the rotation axis in the X-Y plane (deg); default 30.
    amplitude_deg : float
        Peak rotation angle ``A`` (deg), in [-180, 180]; default 45.
    duration : float
        Period ``T`` of the up-and-back motion (s), > 0; default 15.
    """

    axis_deg: float = 30.0
    amplitude_deg: float = 45.0
    duration: float = 15.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "axis_deg", check_range("axis_deg", self.axis_deg, Range(), "deg"))
        object.__setattr__(self, "amplitude_deg", check_range("amplitude_deg", self.amplitude_deg, Range(-180.0, 180.0), "deg"))
        object.__setattr__(self, "duration", check_range("duration", self.duration, Range(0.0, low_closed=False), "s"))

    @property
    def axis(self) -> np.ndarray:
        """Unit rotation axis ``a = [cos az, sin az, 0]``."""
        az = math.radians(self.axis_deg)
        return np.array([math.cos(az), math.sin(az), 0.0])

    def angle(self, t: float) -> tuple[float, float, float]:
        """``phi`` (rad), ``phi_dot`` (rad/s), ``phi_ddot`` (rad/s^2) at time ``t`` (s)."""
        A = math.radians(self.amplitude_deg)
        w = 2.0 * math.pi / self.duration
        return A * (1.0 - math.cos(w * t)) / 2.0, A * w * math.sin(w * t) / 2.0, A * w * w * math.cos(w * t) / 2.0

    def at(self, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``alpha_d`` (unit quaternion), ``omega_d`` (rad/s), ``omega_dot_d`` (rad/s^2) at ``t`` (s).

        About a fixed axis the body and world rates coincide: ``omega_d = a phi_dot``.
        """
        if not math.isfinite(t):
            raise ValueError(f"time must be finite, got {t!r}")
        phi, phi_dot, phi_ddot = self.angle(t)
        a = self.axis
        alpha_d = np.concatenate(([math.cos(phi / 2.0)], math.sin(phi / 2.0) * a))
        return alpha_d, a * phi_dot, a * phi_ddot


@dataclass(frozen=True)
class JointMotion:
    """How one joint follows the profile ``phi(t)``: its amplitude, axis and sign.

    Parameters
    ----------
    amplitude_deg : float
        Peak angle ``A`` (deg), in [-180, 180]; default 45.
    axis_deg : float
        A ball joint turns about the axis ``[cos az, sin az, 0]`` of its parent's frame (at the
        home pose), ``az`` in deg; default 30. A hinge turns about its own axis.
    sign : float
        +1 or -1: the direction of the motion.
    """

    amplitude_deg: float = 45.0
    axis_deg: float = 30.0
    sign: float = 1.0

    def __post_init__(self) -> None:
        ReferenceTrajectory(self.axis_deg, self.amplitude_deg)  # validates both
        if self.sign not in (1.0, -1.0):
            raise ValueError(f"sign must be +1 or -1, got {self.sign!r}")


class RigTrajectory:
    """Every joint of a rig at once along the paper's profile, from the rig's home pose.

    A ball joint at home orientation ``q_0`` follows ``alpha_d = exp(a phi / 2) ⊗ q_0`` (a rotation
    by ``phi`` about the axis ``a`` of its parent's frame), so its body rate is
    ``omega_d = R(q_0)^T a phi_dot``; a hinge follows ``q_0 + phi``. ``phi`` scales with each
    joint's amplitude and sign. On the paper rig (home: identity) this is
    :class:`ReferenceTrajectory`.

    Parameters
    ----------
    rig : Rig
    duration : float
        Period ``T`` (s), > 0; default 15.
    motions : mapping of joint name to JointMotion, optional
        Joints not named move by the default :class:`JointMotion`.
    """

    def __init__(self, rig, duration: float = 15.0, motions=None) -> None:
        from plant import quaternion as quat

        motions = dict(motions or {})
        unknown = set(motions) - {j.name for j in rig.joints}
        if unknown:
            raise ValueError(f"motions name unknown joint(s) {sorted(unknown)}; joints: {[j.name for j in rig.joints]}")
        self.rig = rig
        self.duration = check_range("duration", duration, Range(0.0, low_closed=False), "s")
        self.motions = {j.name: motions.get(j.name, JointMotion()) for j in rig.joints}
        self._profiles = {name: ReferenceTrajectory(duration=self.duration, amplitude_deg=m.sign * m.amplitude_deg) for name, m in self.motions.items()}
        self._home = np.array(rig.home, dtype=float)
        self._axes = {}
        for j in rig.joints:
            if j.kind == "ball":
                q0 = quat.normalize(self._home[j.qpos : j.qpos + 4])
                a = ReferenceTrajectory(axis_deg=self.motions[j.name].axis_deg).axis
                self._home[j.qpos : j.qpos + 4] = q0
                self._axes[j.name] = (a, quat.to_matrix(q0).T @ a)

    def at(self, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Desired pose ``alpha_d`` (nq), velocity ``omega_d`` (nv) and acceleration ``omega_dot_d`` (nv) at ``t`` (s)."""
        from plant import quaternion as quat

        if not math.isfinite(t):
            raise ValueError(f"time must be finite, got {t!r}")
        alpha = self._home.copy()
        omega = np.zeros(self.rig.nv)
        omega_dot = np.zeros(self.rig.nv)
        for j in self.rig.joints:
            phi, phi_dot, phi_ddot = self._profiles[j.name].angle(t)
            if j.kind == "ball":
                a, a_body = self._axes[j.name]
                turn = np.concatenate(([math.cos(phi / 2.0)], math.sin(phi / 2.0) * a))
                alpha[j.qpos : j.qpos + 4] = quat.multiply(turn, self._home[j.qpos : j.qpos + 4])
                omega[j.dof : j.dof + 3] = a_body * phi_dot
                omega_dot[j.dof : j.dof + 3] = a_body * phi_ddot
            else:
                alpha[j.qpos] += phi
                omega[j.dof] = phi_dot
                omega_dot[j.dof] = phi_ddot
        return alpha, omega, omega_dot

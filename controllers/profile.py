"""The paper's motion profile (Section VI; docs/model.md section 2) and how one joint follows it.

A rotation by ``phi(t) = A (1 - cos(2 pi t / T)) / 2`` about a fixed axis in the X-Y plane: up
to ``A`` at ``T / 2`` and back to rest at ``T``. :class:`ReferenceTrajectory` is the paper's
single ball joint on it; :class:`JointMotion` is one joint's amplitude, axis and sign along it
(:mod:`controllers.workspace` fits them inside a joint's range; :mod:`controllers.trajectory`
moves a whole rig).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from plant.parameters import Range, check_range

__all__ = ["AMPLITUDE_RANGE", "AXIS_RANGE", "DURATION_RANGE", "JointMotion", "ReferenceTrajectory"]

#: What the profile's parameters allow: any finite azimuth (deg), a peak in [-180, 180] deg, a period > 0 s.
AXIS_RANGE = Range()
AMPLITUDE_RANGE = Range(-180.0, 180.0)
DURATION_RANGE = Range(0.0, low_closed=False)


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
        object.__setattr__(self, "axis_deg", check_range("axis_deg", self.axis_deg, AXIS_RANGE, "deg"))
        object.__setattr__(self, "amplitude_deg", check_range("amplitude_deg", self.amplitude_deg, AMPLITUDE_RANGE, "deg"))
        object.__setattr__(self, "duration", check_range("duration", self.duration, DURATION_RANGE, "s"))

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

    @property
    def peak_deg(self) -> float:
        """The signed peak angle ``sign * amplitude_deg`` (deg), as the Reference FMU's ``amplitude_deg`` parameter holds it."""
        return self.sign * self.amplitude_deg

    @classmethod
    def from_peak(cls, peak_deg: float, axis_deg: float = 30.0) -> JointMotion:
        """The motion of a signed peak angle (deg), e.g. the Reference FMU's ``amplitude_deg`` parameter."""
        return cls(abs(peak_deg), axis_deg, -1.0 if peak_deg < 0 else 1.0)

"""Faults on the robot: noisy sensors, a failing muscle.

The plant's true state drives the physics and the metrics; controllers see the
measurements of :class:`Sensors`. Everything random is seeded, so a run is
reproducible bit for bit.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import quaternion as quat
from .parameters import NON_NEGATIVE, Range, check_range

__all__ = ["FAILURE_MODES", "MuscleFailure", "SensorNoise", "Sensors"]

#: Integer codes of the failure modes (FMU parameter ``fail_mode``).
FAILURE_MODES = {"snap": 1, "stuck": 2}


@dataclass(frozen=True)
class SensorNoise:
    """Standard deviations of zero-mean Gaussian measurement noise, one draw per plant step.

    The defaults of :meth:`realistic` are the reference rig's sensors:

    - ``force`` 0.1 N: a force sensor reading the spring's displacement. At K = 5000 N/m that is
      20 um of deflection noise, the order of a hall-effect or optical displacement sensor.
    - ``omega`` 0.005 rad/s: a MEMS gyroscope (rate noise density ~0.01 deg/s/sqrt(Hz), about
      0.005 rad/s rms over a 1 kHz bandwidth).
    - ``orientation`` 0.001 rad (0.06 deg): an attitude estimate fusing the gyroscope with an
      accelerometer or joint encoders; a small random body-frame rotation.
    - ``spindle`` 0.05 rad/s: spindle velocity from a motor encoder differentiated over one
      millisecond, seen through the 53:1 gearhead (quantisation of a 512-count encoder: about
      2 pi / (4 x 512 x 53) rad per count at the spindle, differentiated at 1 kHz).
    """

    force: float = 0.0
    omega: float = 0.0
    orientation: float = 0.0
    spindle: float = 0.0
    seed: int = 0

    def __post_init__(self) -> None:
        for name, unit in (("force", "N"), ("omega", "rad/s"), ("orientation", "rad"), ("spindle", "rad/s")):
            object.__setattr__(self, name, check_range(f"noise_{name}", getattr(self, name), NON_NEGATIVE, unit))
        if int(self.seed) != self.seed or self.seed < 0:
            raise ValueError(f"noise_seed must be an integer >= 0, got {self.seed!r}")

    @classmethod
    def realistic(cls, seed: int = 0) -> SensorNoise:
        """The reference rig's sensors (see the class docstring for the reasons)."""
        return cls(force=0.1, omega=0.005, orientation=0.001, spindle=0.05, seed=seed)

    @property
    def off(self) -> bool:
        return self.force == self.omega == self.orientation == self.spindle == 0.0


@dataclass(frozen=True)
class MuscleFailure:
    """Muscle ``muscle`` (1-based; 0 for none) fails at ``time`` (s).

    ``mode`` ``"snap"``: the tendon snaps and carries 0 N from then on;
    ``"stuck"``: its force sensor freezes at the value it read then.
    """

    muscle: int = 0
    time: float = 0.0
    mode: str = "snap"

    def __post_init__(self) -> None:
        if int(self.muscle) != self.muscle or self.muscle < 0:
            raise ValueError(f"fail_muscle must be an integer >= 0 (0: no failure), got {self.muscle!r}")
        check_range("fail_time", self.time, Range(0.0), "s")
        if self.mode not in FAILURE_MODES:
            raise ValueError(f"fail_mode must be one of {sorted(FAILURE_MODES)}, got {self.mode!r}")

    def due(self, t: float) -> bool:
        """Whether the failure has happened by time ``t`` (s)."""
        return self.muscle > 0 and t >= self.time - 1e-12


class Sensors:
    """Measurements of the plant's outputs: noise, and a force sensor that may stick.

    Each plant step draws, in this order: the pose noise (a small body-frame rotation of each
    ball joint, an angle for each hinge: nv numbers, std ``orientation``), the velocity noise
    (nv, std ``omega``), the force noise (m) and the spindle-velocity noise (m).

    Parameters
    ----------
    noise : SensorNoise
    n_muscles : int
    failure : MuscleFailure, optional
        Only a ``"stuck"`` failure concerns the sensors.
    joints : sequence of plant.rig.Joint, optional
        The rig's joints; default one ball joint (the paper rig).
    """

    def __init__(self, noise: SensorNoise, n_muscles: int, failure: MuscleFailure | None = None, joints=None) -> None:
        from .rig import Joint

        self.noise = noise
        self.n = n_muscles
        self.joints = tuple(joints) if joints is not None else (Joint("shoulder", "ball", 0, 0, "link"),)
        self.nv = sum(j.nv for j in self.joints)
        self.failure = failure if failure is not None and failure.mode == "stuck" else None
        self.reset()

    @property
    def exact(self) -> bool:
        """Whether every measurement is the true value (no noise, no sensor that sticks)."""
        return self.noise.off and self.failure is None

    def reset(self) -> None:
        self.rng = np.random.default_rng(int(self.noise.seed))
        self.stuck_value: float | None = None

    @property
    def state(self) -> dict:
        return {"rng": self.rng.bit_generator.state, "stuck": self.stuck_value}

    def set_state(self, state: dict) -> None:
        self.rng.bit_generator.state = state["rng"]
        self.stuck_value = state["stuck"]

    def measure(self, t: float, alpha, omega, f, theta_dot) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Measured pose ``alpha``, velocity ``omega``, ``f``, ``theta_dot`` at time ``t`` (s); no noise when all deviations are 0."""
        noise = self.noise
        f_m = np.array(f, dtype=float)
        if noise.off:
            alpha_m, omega_m, theta_dot_m = np.array(alpha, dtype=float), np.array(omega, dtype=float), np.array(theta_dot, dtype=float)
        else:
            nv, n = self.nv, self.n
            draw = self.rng.standard_normal(2 * nv + 2 * n)
            alpha_m = np.array(alpha, dtype=float)
            if noise.orientation:
                for j in self.joints:
                    if j.kind == "ball":
                        alpha_m[j.qpos : j.qpos + 4] = quat.multiply(alpha_m[j.qpos : j.qpos + 4], quat.exp_map(noise.orientation * draw[j.dof : j.dof + 3]))
                    else:
                        alpha_m[j.qpos] += noise.orientation * draw[j.dof]
            omega_m = np.asarray(omega, dtype=float) + noise.omega * draw[nv : 2 * nv]
            f_m += noise.force * draw[2 * nv : 2 * nv + n]
            theta_dot_m = np.asarray(theta_dot, dtype=float) + noise.spindle * draw[2 * nv + n :]
        if self.failure is not None and self.failure.due(t):
            i = self.failure.muscle - 1
            if self.stuck_value is None:
                self.stuck_value = float(f_m[i])
            f_m[i] = self.stuck_value
        return alpha_m, omega_m, f_m, theta_dot_m

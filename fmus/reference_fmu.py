"""Reference FMU: the desired trajectory of SPEC section 2 (thin slave over :mod:`controllers.trajectory`)."""

from __future__ import annotations

import dataclasses

from pythonfmu.default_experiment import DefaultExperiment

from controllers.trajectory import ReferenceTrajectory
from fmus.slave import TableSlave, Variable, array_variables

STEP = 5e-3
_UNITS = {"axis_deg": ("deg", "azimuth of the rotation axis in the X-Y plane"), "amplitude_deg": ("deg", "peak rotation angle"), "duration": ("s", "period of the up-and-back motion")}


class Reference(TableSlave):
    """Desired orientation, body rate and acceleration: a 45 deg rotation up and back about a fixed axis."""

    description = "Reference trajectory: rotation up and back about a fixed axis in the X-Y plane"
    default_experiment = DefaultExperiment(start_time=0.0, stop_time=15.0, step_size=STEP)
    feedthrough = False

    @classmethod
    def variables(cls) -> list[Variable]:
        default = ReferenceTrajectory()
        table = [Variable(f.name, "parameter", *_UNITS[f.name], getattr(default, f.name)) for f in dataclasses.fields(ReferenceTrajectory)]
        table += array_variables("alpha_d", 4, "output", "1", "desired orientation quaternion [eta, ex, ey, ez], component {i}")
        table += array_variables("omega_d", 3, "output", "rad/s", "desired body-frame angular velocity, axis {i}")
        table += array_variables("omega_dot_d", 3, "output", "rad/s2", "desired body-frame angular acceleration, axis {i}")
        return table

    def initialize(self) -> None:
        self.trajectory = ReferenceTrajectory(**self.parameters([f.name for f in dataclasses.fields(ReferenceTrajectory)]))
        self._outputs = (self.group("alpha_d"), self.group("omega_d"), self.group("omega_dot_d"))
        self._publish(self.start_time)

    def _publish(self, t: float) -> None:
        for view, value in zip(self._outputs, self.trajectory.at(t)):
            view[:] = value

    def step(self, t: float, h: float) -> None:
        self._publish(t + h)

"""Reference FMU: the desired trajectory of SPEC section 2 for every joint of the rig (thin slave over :mod:`controllers.trajectory`)."""

from __future__ import annotations

from pythonfmu.default_experiment import DefaultExperiment

from controllers.trajectory import JointMotion, RigTrajectory
from fmus.slave import TableSlave, Variable
from fmus.tables import signal_variables

STEP = 5e-3


def _names(rig, base: str) -> list[str]:
    """``base`` for a rig of one joint (the paper rig's names), else ``base[j]`` per joint."""
    return [base] if len(rig.joints) == 1 else [f"{base}[{j}]" for j in range(1, len(rig.joints) + 1)]


class Reference(TableSlave):
    """Desired pose, velocity and acceleration: every joint 45 deg up and back along the paper's profile."""

    description = "Reference trajectory: every joint up and back along phi(t) = A (1 - cos(2 pi t / T)) / 2 from the home pose"
    default_experiment = DefaultExperiment(start_time=0.0, stop_time=15.0, step_size=STEP)
    feedthrough = False
    uses_rig = True
    requirements = ("numpy", "scipy", "mujoco")

    @classmethod
    def variables(cls, rig) -> list[Variable]:
        default = JointMotion()
        table = [
            Variable(name, "parameter", "deg", f"azimuth of the rotation axis in the parent's X-Y plane, joint '{j.name}'" + ("" if j.kind == "ball" else " (unused: a hinge turns about its axis)"), default.axis_deg)
            for name, j in zip(_names(rig, "axis_deg"), rig.joints)
        ]
        table += [Variable(name, "parameter", "deg", f"peak angle (signed), joint '{j.name}'", default.amplitude_deg) for name, j in zip(_names(rig, "amplitude_deg"), rig.joints)]
        table.append(Variable("duration", "parameter", "s", "period of the up-and-back motion", 15.0))
        table += signal_variables(rig, "alpha_d", "pose", "output", "1", "desired pose")
        table += signal_variables(rig, "omega_d", "dof", "output", "rad/s", "desired velocity (ball: body-frame angular velocity)")
        table += signal_variables(rig, "omega_dot_d", "dof", "output", "rad/s2", "desired acceleration")
        return table

    def initialize(self) -> None:
        rig = self.rig
        motions = {}
        for j, axis, amplitude in zip(rig.joints, _names(rig, "axis_deg"), _names(rig, "amplitude_deg")):
            a = self.value(amplitude)
            motions[j.name] = JointMotion(amplitude_deg=abs(a), axis_deg=self.value(axis), sign=-1.0 if a < 0 else 1.0)
        self.trajectory = RigTrajectory(rig, self.value("duration"), motions)
        self._outputs = (self.group("alpha_d"), self.group("omega_d"), self.group("omega_dot_d"))
        self._publish(self.start_time)

    def _publish(self, t: float) -> None:
        for view, value in zip(self._outputs, self.trajectory.at(t)):
            view[:] = value

    def step(self, t: float, h: float) -> None:
        self._publish(t + h)

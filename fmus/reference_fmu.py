"""Reference FMU: the desired trajectory for every joint of the rig (thin slave over :mod:`controllers.trajectory`).

Built plainly, it moves every joint along the paper's profile from the home pose, inside the rig's
workspace (its default amplitudes are :func:`controllers.feasibility.default_trajectory`'s). Built
with a table (``cosim build --trajectory motion.csv``), it carries the table in its resources
(``resources/trajectory.csv``) and follows it; the profile's parameters are then unused. Either
way it checks the trajectory at initialisation (workspace, drives' limits) and fails with the
reason when the rig cannot follow it.
"""

from __future__ import annotations

from pathlib import Path

from pythonfmu.default_experiment import DefaultExperiment

from controllers.feasibility import check_trajectory, default_trajectory
from controllers.trajectory import JointMotion, RigTrajectory, TableTrajectory, load_trajectory
from fmus.slave import TableSlave, Variable
from fmus.tables import signal_variables

STEP = 5e-3
#: Where a Reference FMU built with a table carries it, relative to its resources folder.
TRAJECTORY_FILE = "trajectory.csv"


def parameter_names(rig, base: str) -> list[str]:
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
        motions = default_trajectory(rig).trajectory.motions
        table = [
            Variable(
                name,
                "parameter",
                "deg",
                f"azimuth of the rotation axis in the parent's X-Y plane, joint '{j.name}'" + ("" if j.kind == "ball" else " (unused: a hinge turns about its axis)"),
                motions[j.name].axis_deg,
            )
            for name, j in zip(parameter_names(rig, "axis_deg"), rig.joints)
        ]
        table += [Variable(name, "parameter", "deg", f"peak angle (signed), joint '{j.name}'", motions[j.name].peak_deg) for name, j in zip(parameter_names(rig, "amplitude_deg"), rig.joints)]
        table.append(Variable("duration", "parameter", "s", "period of the up-and-back motion", 15.0))
        table += signal_variables(rig, "alpha_d", "pose", "output", "1", "desired pose")
        table += signal_variables(rig, "omega_d", "dof", "output", "rad/s", "desired velocity (ball: body-frame angular velocity)")
        table += signal_variables(rig, "omega_dot_d", "dof", "output", "rad/s2", "desired acceleration")
        return table

    def initialize(self) -> None:
        rig = self.rig
        table = Path(self.resources or ".") / TRAJECTORY_FILE
        self.trajectory: RigTrajectory | TableTrajectory
        if table.is_file():
            self.trajectory = load_trajectory(rig, table)
        else:
            motions = {}
            for j, axis, amplitude in zip(rig.joints, parameter_names(rig, "axis_deg"), parameter_names(rig, "amplitude_deg")):
                motions[j.name] = JointMotion.from_peak(self.value(amplitude), self.value(axis))
            self.trajectory = RigTrajectory(rig, self.value("duration"), motions)
        check_trajectory(rig, self.trajectory)
        self._outputs = (self.group("alpha_d"), self.group("omega_d"), self.group("omega_dot_d"))
        self._publish(self.start_time)

    def _publish(self, t: float) -> None:
        for view, value in zip(self._outputs, self.trajectory.at(t)):
            view[:] = value

    def step(self, t: float, h: float) -> None:
        self._publish(t + h)

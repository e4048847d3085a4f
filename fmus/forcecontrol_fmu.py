"""ForceControl FMU: one muscle's PI force controller of CFC (thin slave over :mod:`controllers.cfc`)."""

from __future__ import annotations

import copy

from pythonfmu.default_experiment import DefaultExperiment

from controllers.cfc import ForceController
from controllers.gains import CFCGains
from fmus.controller_io import check_muscle_index, muscle_index
from fmus.slave import TableSlave, Variable
from fmus.tables import MUSCLE_RIG, GainReader, gain_variables, rig_parameters, rig_variables

STEP = 1e-3
_GAINS = ("kp", "ki", "T_f")


class ForceControl(TableSlave):
    """PI force control of one muscle with static feed-forward and anti-windup."""

    description = "Low-level PI force controller of one muscle (CFC), static feed-forward, anti-windup"
    default_experiment = DefaultExperiment(start_time=0.0, stop_time=15.0, step_size=STEP)
    requirements = ("numpy", "scipy", "qpsolvers", "quadprog")

    @classmethod
    def variables(cls) -> list[Variable]:
        table = [muscle_index()]
        table += rig_variables(MUSCLE_RIG) + [v for v in gain_variables(CFCGains) if v.name in _GAINS]
        table += [
            Variable("f_d", "input", "N", "desired muscle force"),
            Variable("f", "input", "N", "measured muscle force"),
            Variable("theta_dot", "input", "rad/s", "measured spindle velocity (not used by the PI law)"),
            Variable("v", "output", "V", "armature voltage"),
        ]
        return table

    def initialize(self) -> None:
        check_muscle_index(self)
        self.gains = GainReader(self, CFCGains)
        self.law = ForceController(rig_parameters(self, MUSCLE_RIG), self.gains.read())
        self._f_d, self._f, self._v = self.group("f_d"), self.group("f"), self.group("v")
        self._publish(copy.deepcopy(self.law), type(self).default_experiment.step_size)

    def _publish(self, law: ForceController, h: float) -> None:
        self._v[:] = law.step(self._f_d, self._f, h)

    def step(self, t: float, h: float) -> None:
        self.law.gains = self.gains.read()
        self._publish(self.law, h)

    def internal_state(self) -> dict:
        return {"law": self.law.state.tolist()}

    def restore_internal_state(self, state: dict) -> None:
        self.law.set_state(state["law"])

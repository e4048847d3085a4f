"""DSCMuscle FMU: one muscle's DSC force and spindle-velocity laws, eqs. 17, 21, 24, 25 (thin slave over :mod:`controllers.dsc`)."""

from __future__ import annotations

import copy

from pythonfmu.default_experiment import DefaultExperiment

from controllers.dsc import DSCMuscle as DSCMuscleLaw
from controllers.gains import DSCGains
from fmus.controller_io import check_muscle_index, muscle_index
from fmus.slave import TableSlave, Variable
from fmus.tables import MUSCLE_RIG, GainReader, gain_variables, rig_parameters, rig_variables

STEP = 1e-3
_GAINS = ("Lambda2", "Lambda3", "mu1", "mu2")


class DSCMuscle(TableSlave):
    """Muscle-level DSC: filtered force and spindle-velocity control of one muscle."""

    description = "Low-level Dynamic Surface Control of one muscle (eqs. 17, 21, 24, 25)"
    default_experiment = DefaultExperiment(start_time=0.0, stop_time=15.0, step_size=STEP)
    requirements = ("numpy", "scipy", "qpsolvers", "quadprog")

    @classmethod
    def variables(cls) -> list[Variable]:
        table = [muscle_index()]
        table += rig_variables(MUSCLE_RIG) + [v for v in gain_variables(DSCGains) if v.name in _GAINS]
        table += [
            Variable("phi1", "input", "N", "virtual control force from the central DSC"),
            Variable("phi2_ffw", "input", "N/s", "feed-forward L r - K l_dot from the central DSC"),
            Variable("f", "input", "N", "measured muscle force"),
            Variable("theta_dot", "input", "rad/s", "measured spindle velocity"),
            Variable("v", "output", "V", "armature voltage"),
        ]
        return table

    def initialize(self) -> None:
        check_muscle_index(self)
        self.gains = GainReader(self, DSCGains)
        self.law = DSCMuscleLaw(rig_parameters(self, MUSCLE_RIG), self.gains.read())
        self._inputs = [self.group(n) for n in ("phi1", "phi2_ffw", "f", "theta_dot")]
        self._v = self.group("v")
        self._publish(copy.deepcopy(self.law), type(self).default_experiment.step_size)

    def _publish(self, law, h: float) -> None:
        self._v[:] = law.step(*self._inputs, h)

    def step(self, t: float, h: float) -> None:
        self.law.gains = self.gains.read()
        self._publish(self.law, h)

    def internal_state(self) -> dict:
        return {"law": self.law.state.tolist()}

    def restore_internal_state(self, state: dict) -> None:
        self.law.set_state(state["law"])

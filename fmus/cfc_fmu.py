"""CFC FMU: central Computed Force Control, eq. 13 (thin slave over :mod:`controllers.cfc`)."""

from __future__ import annotations

import copy

import numpy as np
from pythonfmu.default_experiment import DefaultExperiment

from controllers.cfc import CFCCentral
from controllers.gains import CFCGains
from fmus.central_slave import CentralSlave
from fmus.controller_io import check_failure, failure_variables, plant_feedback, reference_inputs
from fmus.slave import Variable
from fmus.tables import CONTROLLER_RIG, GainReader, gain_variables, rig_from_slave, rig_variables, signal_variables

STEP = 5e-3
_GAINS = ("P", "D", "T_omega")


class CFC(CentralSlave):
    """Computed Force Control: desired muscle forces from the joint-space law and the force distribution QP."""

    description = "Central Computed Force Control (eq. 13) with minimum-norm force distribution (eq. 14)"
    default_experiment = DefaultExperiment(start_time=0.0, stop_time=15.0, step_size=STEP)
    uses_rig = True

    @classmethod
    def variables(cls, rig) -> list[Variable]:
        table = rig_variables(rig, CONTROLLER_RIG) + [v for v in gain_variables(rig, CFCGains) if v.name in _GAINS] + failure_variables()
        table += plant_feedback(rig, with_forces=False) + reference_inputs(rig)
        table += signal_variables(rig, "f_d", "muscle", "output", "N", "desired force")
        table.append(Variable("qp_fallbacks", "output", "1", "number of steps that used the relaxed force distribution", integer=True))
        return table

    def initialize(self) -> None:
        check_failure(self, self.rig.n_muscles)
        self.gains = GainReader(self, CFCGains)
        self.law = CFCCentral(rig_from_slave(self, self.rig, CONTROLLER_RIG), self.gains.read())
        self._inputs = (self.group("alpha"), self.group("omega"), self.group("alpha_d"), self.group("omega_d"), self.group("omega_dot_d"))
        self._f_d, self._fallbacks = self.group("f_d"), self.group("qp_fallbacks")
        self._publish(copy.deepcopy(self.law))

    def _publish(self, law: CFCCentral, h: float = STEP) -> None:
        self._f_d[:] = law.step(*self._inputs, h)
        self._fallbacks[:] = law.fallbacks

    def internal_state(self) -> dict:
        omega = self.law.omega_filtered
        return {**super().internal_state(), "omega_filtered": None if omega is None else omega.tolist()}

    def restore_internal_state(self, state: dict) -> None:
        super().restore_internal_state(state)
        self.law.omega_filtered = None if state["omega_filtered"] is None else np.array(state["omega_filtered"])

"""DSC FMU: the central Dynamic Surface Control law, eqs. 15, 16, 59 (thin slave over :mod:`controllers.dsc`)."""

from __future__ import annotations

import copy

from pythonfmu.default_experiment import DefaultExperiment

from controllers.dsc import DSCCentral
from controllers.gains import DSCGains
from fmus.central_slave import CentralSlave
from fmus.controller_io import check_failure, failure_variables, plant_feedback, reference_inputs
from fmus.slave import Variable
from fmus.tables import CONTROLLER_RIG, GainReader, gain_variables, rig_from_slave, rig_variables, signal_variables

STEP = 5e-3
CENTRAL_GAINS = ("Lambda1", "K_d")


class DSC(CentralSlave):
    """Central DSC: virtual muscle forces phi1 and the feed-forward phi2_ffw of each muscle."""

    description = "Central Dynamic Surface Control (eqs. 15, 16, 59)"
    default_experiment = DefaultExperiment(start_time=0.0, stop_time=15.0, step_size=STEP)
    uses_rig = True

    @classmethod
    def variables(cls, rig) -> list[Variable]:
        table = rig_variables(rig, CONTROLLER_RIG) + [v for v in gain_variables(rig, DSCGains) if v.name in CENTRAL_GAINS] + failure_variables()
        table += plant_feedback(rig, with_forces=True) + reference_inputs(rig)
        table += signal_variables(rig, "phi1", "muscle", "output", "N", "virtual control force (eq. 15)")
        table += signal_variables(rig, "phi2_ffw", "muscle", "output", "N/s", "feed-forward L r - K l_dot (eq. 59)")
        table.append(Variable("qp_fallbacks", "output", "1", "number of steps that used the relaxed force distribution", integer=True))
        return table

    def make_law(self):
        return DSCCentral(rig_from_slave(self, self.rig, CONTROLLER_RIG), self.gains.read())

    def initialize(self) -> None:
        check_failure(self, self.rig.n_muscles)
        self.gains = GainReader(self, DSCGains)
        self.law = self.make_law()
        self._inputs = [self.group(n) for n in ("alpha", "omega", "f", "alpha_d", "omega_d", "omega_dot_d")]
        self._phi1, self._phi2_ffw, self._fallbacks = self.group("phi1"), self.group("phi2_ffw"), self.group("qp_fallbacks")
        self._publish(copy.deepcopy(self.law), type(self).default_experiment.step_size)

    def _publish(self, law, h: float) -> None:
        self._phi1[:], self._phi2_ffw[:] = law.step(*self._inputs, h)
        self._fallbacks[:] = law.fallbacks

"""DSC FMU: the central Dynamic Surface Control law, eqs. 15, 16, 59 (thin slave over :mod:`controllers.dsc`)."""

from __future__ import annotations

import copy

from pythonfmu.default_experiment import DefaultExperiment

from controllers.dsc import DSCCentral
from controllers.gains import DSCGains
from fmus.central_slave import CentralSlave
from fmus.controller_io import M, failure_variables, plant_feedback, reference_inputs
from fmus.slave import Variable, array_variables
from fmus.tables import CONTROLLER_RIG, GainReader, gain_variables, rig_parameters, rig_variables

STEP = 5e-3
CENTRAL_GAINS = ("Lambda1", "K_d")


class DSC(CentralSlave):
    """Central DSC: virtual muscle forces phi1 and the feed-forward phi2_ffw of each muscle."""

    description = "Central Dynamic Surface Control (eqs. 15, 16, 59)"
    default_experiment = DefaultExperiment(start_time=0.0, stop_time=15.0, step_size=STEP)
    @classmethod
    def variables(cls) -> list[Variable]:
        table = rig_variables(CONTROLLER_RIG) + [v for v in gain_variables(DSCGains) if v.name in CENTRAL_GAINS] + failure_variables()
        table += plant_feedback(with_forces=True) + reference_inputs()
        table += array_variables("phi1", M, "output", "N", "virtual control force of muscle {i} (eq. 15)")
        table += array_variables("phi2_ffw", M, "output", "N/s", "feed-forward L r - K l_dot of muscle {i} (eq. 59)")
        table.append(Variable("qp_fallbacks", "output", "1", "number of steps that used the relaxed force distribution", integer=True))
        return table

    def make_law(self):
        return DSCCentral(rig_parameters(self, CONTROLLER_RIG), self.gains.read())

    def initialize(self) -> None:
        self.gains = GainReader(self, DSCGains)
        self.law = self.make_law()
        self._inputs = [self.group(n) for n in ("alpha", "omega", "f", "alpha_d", "omega_d", "omega_dot_d")]
        self._phi1, self._phi2_ffw, self._fallbacks = self.group("phi1"), self.group("phi2_ffw"), self.group("qp_fallbacks")
        self._publish(copy.deepcopy(self.law), type(self).default_experiment.step_size)

    def _publish(self, law, h: float) -> None:
        self._phi1[:], self._phi2_ffw[:] = law.step(*self._inputs, h)
        self._fallbacks[:] = law.distribution.fallbacks


"""AdaptiveDSC FMU: central DSC with RBF friction compensation, eqs. 46-51 (thin slave over :mod:`controllers.adaptive`)."""

from __future__ import annotations

import numpy as np
from pythonfmu.default_experiment import DefaultExperiment

from controllers.adaptive import AdaptiveDSCCentral
from controllers.gains import AdaptiveGains
from fmus.dsc_fmu import DSC
from fmus.slave import Variable
from fmus.tables import CONTROLLER_RIG, GainReader, gain_variables, rig_from_slave, signal_variables

STEP = 5e-3


class AdaptiveDSC(DSC):
    """Central DSC whose RBF networks learn joint (Stribeck) and tendon (Coulomb) friction online."""

    description = "Central adaptive Dynamic Surface Control with RBF friction compensation (eqs. 46-51)"
    default_experiment = DefaultExperiment(start_time=0.0, stop_time=15.0, step_size=STEP)

    @classmethod
    def variables(cls, rig) -> list[Variable]:
        table = DSC.variables(rig)
        split = next(k for k, v in enumerate(table) if v.name == "fail_time") + 1
        table[split:split] = gain_variables(rig, AdaptiveGains)
        table += signal_variables(rig, "tau_F_hat", "dof", "output", "N.m", "estimated joint friction torque")
        table += signal_variables(rig, "f_F_hat", "muscle", "output", "N", "estimated tendon friction force")
        return table

    def make_law(self):
        self.adaptive = GainReader(self, AdaptiveGains)
        return AdaptiveDSCCentral(rig_from_slave(self, self.rig, CONTROLLER_RIG), self.gains.read(), self.adaptive.read())

    def initialize(self) -> None:
        self._tau_F_hat, self._f_F_hat = self.group("tau_F_hat"), self.group("f_F_hat")
        super().initialize()

    def _publish(self, law, h: float) -> None:
        super()._publish(law, h)
        self._tau_F_hat[:], self._f_F_hat[:] = law.tau_F_hat, law.f_F_hat

    def step(self, t: float, h: float) -> None:
        self.law.adaptive = self.adaptive.read()
        super().step(t, h)

    def internal_state(self) -> dict:
        law = self.law
        return {**super().internal_state(), "weights": law.state.tolist(), "tau_F_hat": law.tau_F_hat.tolist(), "f_F_hat": law.f_F_hat.tolist()}

    def restore_internal_state(self, state: dict) -> None:
        super().restore_internal_state(state)
        self.law.set_state(state["weights"])
        self.law.tau_F_hat = np.array(state["tau_F_hat"])
        self.law.f_F_hat = np.array(state["f_F_hat"])

"""CFCMuscles FMU: the PI force controllers of all muscles in one FMU (the bank layout of the CFC loop)."""

from __future__ import annotations

from pythonfmu.default_experiment import DefaultExperiment

from controllers.cfc import ForceController
from controllers.gains import CFCGains
from fmus.controller_io import M
from fmus.slave import TableSlave, Variable, array_variables
from fmus.tables import MUSCLE_RIG, GainReader, gain_variables, rig_parameters, rig_variables

STEP = 1e-3
_GAINS = ("kp", "ki", "T_f")


class CFCMuscles(TableSlave):
    """PI force control of every muscle, with static feed-forward and anti-windup: ForceControl times five."""

    description = "Low-level PI force controllers of all muscles (CFC), one FMU"
    default_experiment = DefaultExperiment(start_time=0.0, stop_time=15.0, step_size=STEP)
    requirements = ("numpy", "scipy", "qpsolvers", "quadprog")

    @classmethod
    def variables(cls) -> list[Variable]:
        table = rig_variables(MUSCLE_RIG) + [v for v in gain_variables(CFCGains) if v.name in _GAINS]
        table += array_variables("f_d", M, "input", "N", "desired force of muscle {i}")
        table += array_variables("f", M, "input", "N", "measured force of muscle {i}")
        table += array_variables("theta_dot", M, "input", "rad/s", "measured spindle velocity of muscle {i} (not used by the PI law)")
        table += array_variables("v", M, "output", "V", "armature voltage of muscle {i}")
        return table

    def initialize(self) -> None:
        import copy

        self.gains = GainReader(self, CFCGains)
        self.law = ForceController(rig_parameters(self, MUSCLE_RIG), self.gains.read(), n=M)
        self._f_d, self._f, self._v = self.group("f_d"), self.group("f"), self.group("v")
        self._publish(copy.deepcopy(self.law), STEP)

    def _publish(self, law: ForceController, h: float) -> None:
        self._v[:] = law.step(self._f_d, self._f, h)

    def step(self, t: float, h: float) -> None:
        self.law.gains = self.gains.read()
        self._publish(self.law, h)

    def internal_state(self) -> dict:
        return {"law": self.law.state.tolist()}

    def restore_internal_state(self, state: dict) -> None:
        self.law.set_state(state["law"])

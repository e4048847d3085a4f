"""DSCMuscles FMU: the DSC force and spindle-velocity laws of all muscles in one FMU (the bank layout of the DSC loops)."""

from __future__ import annotations

from pythonfmu.default_experiment import DefaultExperiment

from controllers.dsc import DSCMuscle as DSCMuscleLaw
from controllers.gains import DSCGains
from fmus.controller_io import M
from fmus.slave import TableSlave, Variable, array_variables
from fmus.tables import MUSCLE_RIG, GainReader, gain_variables, rig_parameters, rig_variables

STEP = 1e-3
_GAINS = ("Lambda2", "Lambda3", "mu1", "mu2")


class DSCMuscles(TableSlave):
    """Muscle-level DSC of every muscle: DSCMuscle times five."""

    description = "Low-level Dynamic Surface Control of all muscles, one FMU (eqs. 17, 21, 24, 25)"
    default_experiment = DefaultExperiment(start_time=0.0, stop_time=15.0, step_size=STEP)
    requirements = ("numpy", "scipy", "qpsolvers", "quadprog")

    @classmethod
    def variables(cls) -> list[Variable]:
        table = rig_variables(MUSCLE_RIG) + [v for v in gain_variables(DSCGains) if v.name in _GAINS]
        table += array_variables("phi1", M, "input", "N", "virtual control force of muscle {i} from the central DSC")
        table += array_variables("phi2_ffw", M, "input", "N/s", "feed-forward L r - K l_dot of muscle {i} from the central DSC")
        table += array_variables("f", M, "input", "N", "measured force of muscle {i}")
        table += array_variables("theta_dot", M, "input", "rad/s", "measured spindle velocity of muscle {i}")
        table += array_variables("v", M, "output", "V", "armature voltage of muscle {i}")
        return table

    def initialize(self) -> None:
        import copy

        self.gains = GainReader(self, DSCGains)
        self.law = DSCMuscleLaw(rig_parameters(self, MUSCLE_RIG), self.gains.read(), n=M)
        self._inputs = [self.group(n) for n in ("phi1", "phi2_ffw", "f", "theta_dot")]
        self._v = self.group("v")
        self._publish(copy.deepcopy(self.law), STEP)

    def _publish(self, law, h: float) -> None:
        self._v[:] = law.step(*self._inputs, h)

    def step(self, t: float, h: float) -> None:
        self.law.gains = self.gains.read()
        self._publish(self.law, h)

    def internal_state(self) -> dict:
        return {"law": self.law.state.tolist()}

    def restore_internal_state(self, state: dict) -> None:
        self.law.set_state(state["law"])

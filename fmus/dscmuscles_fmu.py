"""DSCMuscles FMU: the DSC force and spindle-velocity laws of all muscles in one FMU (the bank layout of the DSC loops)."""

from __future__ import annotations

from pythonfmu.default_experiment import DefaultExperiment

from controllers.dsc import DSCMuscle as DSCMuscleLaw
from controllers.gains import DSCGains
from fmus.controller_io import M
from fmus.muscle_slave import MuscleLevelSlave
from fmus.slave import Variable, array_variables


class DSCMuscles(MuscleLevelSlave):
    """Muscle-level DSC of every muscle: DSCMuscle times five."""

    description = "Low-level Dynamic Surface Control of all muscles, one FMU (eqs. 17, 21, 24, 25)"
    default_experiment = DefaultExperiment(start_time=0.0, stop_time=15.0, step_size=1e-3)
    law_class, gain_class = DSCMuscleLaw, DSCGains
    gain_names, input_names = ("Lambda2", "Lambda3", "mu1", "mu2"), ("phi1", "phi2_ffw", "f", "theta_dot")
    muscles, per_muscle = M, False

    @classmethod
    def variables(cls) -> list[Variable]:
        table = cls.parameter_variables()
        table += array_variables("phi1", M, "input", "N", "virtual control force of muscle {i} from the central DSC")
        table += array_variables("phi2_ffw", M, "input", "N/s", "feed-forward L r - K l_dot of muscle {i} from the central DSC")
        table += array_variables("f", M, "input", "N", "measured force of muscle {i}")
        table += array_variables("theta_dot", M, "input", "rad/s", "measured spindle velocity of muscle {i}")
        return table + array_variables("v", M, "output", "V", "armature voltage of muscle {i}")

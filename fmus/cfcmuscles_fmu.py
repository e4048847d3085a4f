"""CFCMuscles FMU: the PI force controllers of all muscles in one FMU (the bank layout of the CFC loop)."""

from __future__ import annotations

from pythonfmu.default_experiment import DefaultExperiment

from controllers.cfc import ForceController
from controllers.gains import CFCGains
from fmus.controller_io import M
from fmus.muscle_slave import MuscleLevelSlave
from fmus.slave import Variable, array_variables


class CFCMuscles(MuscleLevelSlave):
    """PI force control of every muscle, with static feed-forward and anti-windup: ForceControl times five."""

    description = "Low-level PI force controllers of all muscles (CFC), one FMU"
    default_experiment = DefaultExperiment(start_time=0.0, stop_time=15.0, step_size=1e-3)
    law_class, gain_class, gain_names, input_names = ForceController, CFCGains, ("kp", "ki", "T_f"), ("f_d", "f")
    muscles, per_muscle = M, False

    @classmethod
    def variables(cls) -> list[Variable]:
        table = cls.parameter_variables()
        table += array_variables("f_d", M, "input", "N", "desired force of muscle {i}")
        table += array_variables("f", M, "input", "N", "measured force of muscle {i}")
        table += array_variables("theta_dot", M, "input", "rad/s", "measured spindle velocity of muscle {i} (not used by the PI law)")
        return table + array_variables("v", M, "output", "V", "armature voltage of muscle {i}")

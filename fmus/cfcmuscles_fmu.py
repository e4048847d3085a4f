"""CFCMuscles FMU: the PI force controllers of all muscles in one FMU (the bank layout of the CFC loop)."""

from __future__ import annotations

from pythonfmu.default_experiment import DefaultExperiment

from controllers.cfc import ForceController
from controllers.gains import CFCGains
from fmus.muscle_slave import MuscleLevelSlave
from fmus.slave import Variable
from fmus.tables import signal_variables


class CFCMuscles(MuscleLevelSlave):
    """PI force control of every muscle, with static feed-forward and anti-windup: ForceControl once per muscle."""

    description = "Low-level PI force controllers of all muscles (CFC), one FMU"
    default_experiment = DefaultExperiment(start_time=0.0, stop_time=15.0, step_size=1e-3)
    law_class, gain_class, gain_names, input_names = ForceController, CFCGains, ("kp", "ki", "T_f"), ("f_d", "f")
    per_muscle = False

    @classmethod
    def variables(cls, rig) -> list[Variable]:
        table = cls.parameter_variables(rig)
        table += signal_variables(rig, "f_d", "muscle", "input", "N", "desired force")
        table += signal_variables(rig, "f", "muscle", "input", "N", "measured force")
        table += signal_variables(rig, "theta_dot", "muscle", "input", "rad/s", "measured spindle velocity (not used by the PI law)")
        return table + signal_variables(rig, "v", "muscle", "output", "V", "armature voltage")

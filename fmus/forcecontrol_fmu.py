"""ForceControl FMU: one muscle's PI force controller of CFC (thin slave over :mod:`controllers.cfc`)."""

from __future__ import annotations

from pythonfmu.default_experiment import DefaultExperiment

from controllers.cfc import ForceController
from controllers.gains import CFCGains
from fmus.muscle_slave import MuscleLevelSlave
from fmus.slave import Variable


class ForceControl(MuscleLevelSlave):
    """PI force control of one muscle with static feed-forward and anti-windup."""

    description = "Low-level PI force controller of one muscle (CFC), static feed-forward, anti-windup"
    default_experiment = DefaultExperiment(start_time=0.0, stop_time=15.0, step_size=1e-3)
    law_class, gain_class, gain_names, input_names = ForceController, CFCGains, ("kp", "ki", "T_f"), ("f_d", "f")

    @classmethod
    def variables(cls, rig) -> list[Variable]:
        return cls.parameter_variables(rig) + [
            Variable("f_d", "input", "N", "desired muscle force"),
            Variable("f", "input", "N", "measured muscle force"),
            Variable("theta_dot", "input", "rad/s", "measured spindle velocity (not used by the PI law)"),
            Variable("v", "output", "V", "armature voltage"),
        ]

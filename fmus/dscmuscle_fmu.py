"""DSCMuscle FMU: one muscle's DSC force and spindle-velocity laws, eqs. 17, 21, 24, 25 (thin slave over :mod:`controllers.dsc`)."""

from __future__ import annotations

from pythonfmu.default_experiment import DefaultExperiment

from controllers.dsc import DSCMuscle as DSCMuscleLaw
from controllers.gains import DSCGains
from fmus.muscle_slave import MuscleLevelSlave
from fmus.slave import Variable


class DSCMuscle(MuscleLevelSlave):
    """Muscle-level DSC: filtered force and spindle-velocity control of one muscle."""

    description = "Low-level Dynamic Surface Control of one muscle (eqs. 17, 21, 24, 25)"
    default_experiment = DefaultExperiment(start_time=0.0, stop_time=15.0, step_size=1e-3)
    law_class, gain_class = DSCMuscleLaw, DSCGains
    gain_names, input_names = ("Lambda2", "Lambda3", "mu1", "mu2"), ("phi1", "phi2_ffw", "f", "theta_dot")

    @classmethod
    def variables(cls, rig) -> list[Variable]:
        return cls.parameter_variables(rig) + [
            Variable("phi1", "input", "N", "virtual control force from the central DSC"),
            Variable("phi2_ffw", "input", "N/s", "feed-forward L r - K l_dot from the central DSC"),
            Variable("f", "input", "N", "measured muscle force"),
            Variable("theta_dot", "input", "rad/s", "measured spindle velocity"),
            Variable("v", "output", "V", "armature voltage"),
        ]

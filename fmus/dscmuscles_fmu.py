"""DSCMuscles FMU: the DSC force and spindle-velocity laws of all muscles in one FMU (the bank layout of the DSC loops)."""

from __future__ import annotations

from pythonfmu.default_experiment import DefaultExperiment

from controllers.dsc import DSCMuscle as DSCMuscleLaw
from controllers.gains import DSCGains
from fmus.muscle_slave import MuscleLevelSlave
from fmus.slave import Variable
from fmus.tables import signal_variables


class DSCMuscles(MuscleLevelSlave):
    """Muscle-level DSC of every muscle: DSCMuscle once per muscle."""

    description = "Low-level Dynamic Surface Control of all muscles, one FMU (eqs. 17, 21, 24, 25)"
    default_experiment = DefaultExperiment(start_time=0.0, stop_time=15.0, step_size=1e-3)
    law_class, gain_class = DSCMuscleLaw, DSCGains
    gain_names, input_names = ("Lambda2", "Lambda3", "mu1", "mu2"), ("phi1", "phi2_ffw", "f", "theta_dot")
    per_muscle = False

    @classmethod
    def variables(cls, rig) -> list[Variable]:
        table = cls.parameter_variables(rig)
        table += signal_variables(rig, "phi1", "muscle", "input", "N", "virtual control force from the central DSC")
        table += signal_variables(rig, "phi2_ffw", "muscle", "input", "N/s", "feed-forward L r - K l_dot from the central DSC")
        table += signal_variables(rig, "f", "muscle", "input", "N", "measured force")
        table += signal_variables(rig, "theta_dot", "muscle", "input", "rad/s", "measured spindle velocity")
        return table + signal_variables(rig, "v", "muscle", "output", "V", "armature voltage")

"""A tiny FMU for testing the master's semantics exactly (built by the tests with fmus.build.build_script).

The module name is unique among the FMUs of a process, as pythonfmu requires.
"""

from pythonfmu.default_experiment import DefaultExperiment

from fmus.slave import TableSlave, Variable


class Gain(TableSlave):
    """``y = k u`` sampled at the start of each step (direct feedthrough); refuses steps from ``fail_at`` on."""

    description = "sampled gain"
    default_experiment = DefaultExperiment(start_time=0.0, stop_time=1.0, step_size=1e-3)

    @classmethod
    def variables(cls, rig=None):
        return [
            Variable("k", "parameter", "1", "gain", 1.0),
            Variable("fail_at", "parameter", "s", "time from which steps are refused", 1e9),
            Variable("u", "input", "1", "input"),
            Variable("y", "output", "1", "k u at the last step's start"),
            Variable("calls", "output", "1", "number of steps taken"),
        ]

    def initialize(self):
        self.group("y")[:] = self.value("k") * self.value("u")

    def step(self, t, h):
        if t >= self.value("fail_at") - 1e-12:
            raise ValueError(f"told to fail from t = {self.value('fail_at')} s")
        self.group("y")[:] = self.value("k") * self.value("u")
        self.group("calls")[:] += 1.0

"""A tiny FMU for testing the master's semantics exactly (built by the tests with fmus.build.build_script).

The module name is unique among the FMUs of a process, as pythonfmu requires.
"""

from pythonfmu.default_experiment import DefaultExperiment

from fmus.slave import TableSlave, Variable


class Integrator(TableSlave):
    """``x(t + h) = x(t) + h u(t)``: outputs depend on its state only."""

    description = "forward-Euler integrator"
    default_experiment = DefaultExperiment(start_time=0.0, stop_time=1.0, step_size=1e-3)
    feedthrough = False

    @classmethod
    def variables(cls, rig=None):
        return [Variable("u", "input", "1", "input"), Variable("x", "output", "1", "integral of u")]

    def initialize(self):
        self.group("x")[:] = 0.0

    def step(self, t, h):
        self.group("x")[:] += h * self.value("u")

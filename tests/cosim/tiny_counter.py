"""A tiny FMU for testing the master's semantics exactly (built by the tests with fmus.build.build_script).

The module name is unique among the FMUs of a process, as pythonfmu requires.
"""

from pythonfmu.default_experiment import DefaultExperiment

from fmus.slave import TableSlave, Variable


class Counter(TableSlave):
    """Counts its steps; outputs depend on its state only."""

    description = "counts doStep calls"
    default_experiment = DefaultExperiment(start_time=0.0, stop_time=1.0, step_size=1e-3)
    feedthrough = False

    @classmethod
    def variables(cls, rig=None):
        return [Variable("n", "output", "1", "number of steps taken"), Variable("t_end", "output", "s", "end time of the last step")]

    def initialize(self):
        self.group("n")[:] = 0.0
        self.group("t_end")[:] = self.start_time

    def step(self, t, h):
        self.group("n")[:] += 1.0
        self.group("t_end")[:] = t + h

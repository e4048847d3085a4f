"""The muscle-level FMUs' shared body: one library law over one muscle or a bank, gains re-read when set."""

from __future__ import annotations

import copy
from collections.abc import Sequence
from typing import ClassVar

from fmus.controller_io import check_muscle_index, muscle_index
from fmus.slave import TableSlave, Variable
from fmus.tables import MUSCLE_RIG, GainReader, drives_from_slave, gain_variables, rig_variables

__all__ = ["MuscleLevelSlave"]


class MuscleLevelSlave(TableSlave):
    """Subclasses name the law (``law_class(drives, gains, n)`` with ``step(*inputs, h)``), its gains and inputs.

    ``per_muscle`` FMUs (one instance per muscle) carry the Integer parameter ``muscle``; the
    others drive every muscle of the rig (the bank layout).
    """

    law_class: ClassVar[type]
    gain_class: ClassVar[type]
    gain_names: ClassVar[Sequence[str]]
    input_names: ClassVar[Sequence[str]]
    per_muscle: ClassVar[bool] = True
    uses_rig = True
    requirements = ("numpy", "scipy", "mujoco")

    @classmethod
    def parameter_variables(cls, rig) -> list[Variable]:
        table = [muscle_index()] if cls.per_muscle else []
        return table + rig_variables(rig, MUSCLE_RIG) + [v for v in gain_variables(rig, cls.gain_class) if v.name in cls.gain_names]

    def initialize(self) -> None:
        m = self.rig.n_muscles
        muscles = [check_muscle_index(self, m) - 1] if self.per_muscle else list(range(m))
        self.gains = GainReader(self, self.gain_class)
        self.law = self.law_class(drives_from_slave(self, self.rig, muscles), self.gains.read(), n=len(muscles))
        self._inputs = [self.group(n) for n in self.input_names]
        self._v = self.group("v")
        self._publish(copy.deepcopy(self.law), type(self).default_experiment.step_size)

    def _publish(self, law, h: float) -> None:
        self._v[:] = law.step(*self._inputs, h)

    def step(self, t: float, h: float) -> None:
        self.law.gains = self.gains.read()
        self._publish(self.law, h)

    def internal_state(self) -> dict:
        return {"law": self.law.state.tolist()}

    def restore_internal_state(self, state: dict) -> None:
        self.law.set_state(state["law"])

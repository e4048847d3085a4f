"""The central controller FMUs' shared body: gains re-read when set, a known muscle failure applied, the QP's state kept."""

from __future__ import annotations

from fmus.controller_io import apply_failure
from fmus.slave import TableSlave

__all__ = ["CentralSlave"]


class CentralSlave(TableSlave):
    """Subclasses build ``self.gains`` (a GainReader) and ``self.law`` in ``initialize`` and write outputs in ``_publish(law, h)``."""

    requirements = ("numpy", "scipy", "qpsolvers", "quadprog", "mujoco")

    def _publish(self, law, h: float) -> None:
        raise NotImplementedError

    def step(self, t: float, h: float) -> None:
        self.law.gains = self.gains.read()
        apply_failure(self, self.law, t)
        self._publish(self.law, h)

    def internal_state(self) -> dict:
        return {"fallbacks": self.law.fallbacks, "disabled": self.law.disabled.tolist()}

    def restore_internal_state(self, state: dict) -> None:
        self.law.fallbacks = state["fallbacks"]
        self.law.disabled[:] = state["disabled"]

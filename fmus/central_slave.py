"""The central controller FMUs' shared body: gains re-read when set, a known muscle failure applied, the QP's state (its fallbacks and warm start) kept."""

from __future__ import annotations

from fmus.controller_io import apply_failure
from fmus.slave import TableSlave

__all__ = ["CentralSlave"]


class CentralSlave(TableSlave):
    """Subclasses build ``self.gains`` (a GainReader) and ``self.law`` in ``initialize`` and write outputs in ``_publish(law, h)``."""

    requirements = ("numpy", "scipy", "mujoco")

    def _publish(self, law, h: float) -> None:
        raise NotImplementedError

    def step(self, t: float, h: float) -> None:
        self.law.gains = self.gains.read()
        apply_failure(self, self.law, t)
        self._publish(self.law, h)

    def internal_state(self) -> dict:
        return {"fallbacks": self.law.fallbacks, "disabled": self.law.disabled.tolist(), "active_set": self.law.active_set.tolist()}

    def restore_internal_state(self, state: dict) -> None:
        self.law.fallbacks = state["fallbacks"]
        self.law.disabled[:] = state["disabled"]
        self.law.active_set[:] = state["active_set"]  # the warm start of the next distribution, as saved

"""What the central controllers share: the controller's model of the rig and one compiled law over it.

Each central law (:class:`~controllers.cfc.CFCCentral`, :class:`~controllers.dsc.DSCCentral`,
:class:`~controllers.adaptive.AdaptiveDSCCentral`) is a typed Python face over one record of
``controllers/native/msk_central.c`` (:class:`~controllers.compiled.CentralRecord`): the model's
terms, the laws of eqs. 13-16, 46-51 and 59 and the force distribution of eq. 14 run compiled, the
code the native CFC, DSC and AdaptiveDSC FMUs run. The law's state (the rate filter, the networks'
weights, the failed muscles, the count of relaxed distributions, eq. 14's active set that warm-starts
the next step's distribution) lives in the record's arrays.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .compiled import CentralRecord
from .model import RigModel

__all__ = ["CentralController"]


class CentralController:
    """A central law on its own model of the rig (``rig``: see :class:`~controllers.model.RigModel`).

    Subclasses set :attr:`law` (the compiled step's name) and list their gain sets in :meth:`gain_sets`.
    Copies and pickles are rebuilt from the rig, the gains and the state, so that a copy never
    writes into the original's arrays.
    """

    #: The compiled step of this law in ``msk_central.c``.
    law = ""

    def __init__(self, rig, networks=None) -> None:
        self.model = RigModel(rig)
        self.record = CentralRecord(self.model, networks)
        self._step = getattr(self.record.lib, self.law)
        #: Muscles known to have failed: they get no force and produce no torque.
        self.disabled = self.record.disabled

    def gain_sets(self) -> tuple:
        """The law's gain sets, in the order its constructor takes them."""
        raise NotImplementedError

    @property
    def active_set(self) -> np.ndarray:
        """Eq. 14's active set at the last step (m, ``msk_central.h``), the next step's warm start (the law's own array; zeros: a cold start)."""
        return self.record.active_set

    @property
    def fallbacks(self) -> int:
        """How many steps used the relaxed force distribution (no admissible forces made the torque)."""
        return int(self.record.struct.fallbacks)

    @fallbacks.setter
    def fallbacks(self, value: int) -> None:
        self.record.struct.fallbacks = int(value)

    def reset(self) -> None:
        self.fallbacks = 0
        self.disabled[:] = False
        self.record.struct.filtered = 0
        self.active_set[:] = 0  # the next distribution starts cold: a run repeats exactly

    def _run(self, h: float, alpha, omega, f, alpha_d, omega_d, omega_dot_d) -> None:
        """One compiled step at these inputs, with the current gains."""
        self.record.set_gains(*self.gain_sets())
        self.record.step(self._step, h, alpha, omega, f, alpha_d, omega_d, omega_dot_d)

    def snapshot(self) -> dict[str, Any]:
        """Everything the law changes as it runs (a copy)."""
        r = self.record
        return {
            "omega_filtered": r.omega_filtered.copy(),
            "filtered": int(r.struct.filtered),
            "theta_jf": r.theta_jf.copy(),
            "theta_mf": r.theta_mf.copy(),
            "disabled": r.disabled.copy(),
            "active_set": r.active_set.copy(),
            "fallbacks": self.fallbacks,
            "held_jf": r.held_jf.copy() if r.holding else None,
            **{name: value.copy() for name, value in r.outputs.items()},
        }

    def restore(self, snapshot: dict[str, Any]) -> None:
        """Put back what :meth:`snapshot` returned."""
        r = self.record
        r.omega_filtered[:], r.theta_jf[:], r.theta_mf[:], r.disabled[:] = snapshot["omega_filtered"], snapshot["theta_jf"], snapshot["theta_mf"], snapshot["disabled"]
        r.active_set[:] = snapshot["active_set"]
        r.struct.filtered = snapshot["filtered"]
        self.fallbacks = snapshot["fallbacks"]
        r.hold(snapshot["held_jf"])
        for name, value in r.outputs.items():
            value[:] = snapshot[name]

    def __reduce__(self):
        return (_rebuild, (type(self), self.model.rig, self.gain_sets(), self.snapshot()))

    def __deepcopy__(self, memo) -> CentralController:
        return _rebuild(type(self), self.model.rig, self.gain_sets(), self.snapshot())


def _rebuild(cls, rig, gain_sets: tuple, snapshot: dict[str, Any]) -> CentralController:
    law = cls(rig, *gain_sets)
    law.restore(snapshot)
    return law

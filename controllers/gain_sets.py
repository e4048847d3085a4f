"""Controller gains: one frozen, validated dataclass per controller, defaults the paper rig's.

The joint level of CFC and DSC gets the closed-loop bandwidth ``w = 10 rad/s`` (CFC ``P = w^2``,
``D = 2 w``; DSC ``Lambda1 = w``, ``K_d = 2 w H``), the muscle levels and the adaptive laws the
paper rig's starting values. Every field carries its unit, a description and its allowed range;
a value outside it is refused with one line naming the gain. :func:`controllers.gains.rig_gains`
derives the defaults of other rigs.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any, Self

from plant.parameters import NON_NEGATIVE, POSITIVE, Range, check_range

__all__ = ["BANDWIDTH", "LOOP_GAINS", "AdaptiveGains", "CFCGains", "DSCGains"]

#: The gain sets each loop takes, by the keyword its functions take them with.
LOOP_GAINS = {"cfc": ("cfc",), "dsc": ("dsc",), "adsc": ("dsc", "adaptive")}

#: Joint-level closed-loop bandwidth of the default gains (rad/s).
BANDWIDTH = 10.0


def _gain(default: float, unit: str, description: str, allowed: Range = POSITIVE) -> Any:
    return field(default=default, metadata={"unit": unit, "description": description, "range": allowed})


@dataclass(frozen=True)
class _Validated:
    """A gain set: every field checked against its range when the set is made."""

    def __post_init__(self) -> None:
        for f in dataclasses.fields(self):
            object.__setattr__(self, f.name, check_range(f.name, getattr(self, f.name), f.metadata["range"], f.metadata["unit"]))

    @classmethod
    def field_info(cls) -> dict[str, dict[str, Any]]:
        """Each gain's ``unit``, ``description`` and allowed ``range``."""
        return {f.name: dict(f.metadata) for f in dataclasses.fields(cls)}

    def replace(self, **changes: Any) -> Self:
        """A copy with ``changes``; an unknown gain or a value out of its range is refused, naming it."""
        unknown = set(changes) - {f.name for f in dataclasses.fields(self)}
        if unknown:
            raise ValueError(f"unknown gain(s) {sorted(unknown)}; known: {[f.name for f in dataclasses.fields(self)]}")
        return dataclasses.replace(self, **changes)


@dataclass(frozen=True)
class CFCGains(_Validated):
    """Computed Force Control (eq. 13) and its PI force controllers."""

    P: float = _gain(BANDWIDTH**2, "1/s2", "orientation gain of eq. 13 (w^2)")
    D: float = _gain(2.0 * BANDWIDTH, "1/s", "velocity gain of eq. 13 (2 w)")
    kp: float = _gain(1.0, "V/N", "proportional gain of the force controller")
    ki: float = _gain(10.0, "V/(N.s)", "integral gain of the force controller", NON_NEGATIVE)
    T_omega: float = _gain(0.0, "s", "time constant of the first-order filter on the measured body rate (0: none)", NON_NEGATIVE)
    T_f: float = _gain(0.0, "s", "time constant of the first-order filter on the measured force (0: none)", NON_NEGATIVE)


@dataclass(frozen=True)
class DSCGains(_Validated):
    """Dynamic Surface Control (eqs. 15-25). ``K_d`` multiplies the inertia: ``K_d H``."""

    Lambda1: float = _gain(BANDWIDTH, "1/s", "orientation gain of the generalised error r (eq. 16)")
    K_d: float = _gain(2.0 * BANDWIDTH, "1/s", "damping gain: the matrix K_d H of eq. 15")
    Lambda2: float = _gain(50.0, "1/s", "force error gain (eq. 21)")
    Lambda3: float = _gain(200.0, "1/s", "spindle velocity error gain (eq. 24)", NON_NEGATIVE)
    mu1: float = _gain(0.01, "s", "time constant of the force filter s1 (eq. 17)")
    mu2: float = _gain(0.005, "s", "time constant of the spindle velocity filter s2 (eq. 17)")


@dataclass(frozen=True)
class AdaptiveGains(_Validated):
    """RBF friction compensation (eqs. 46-51) with sigma-modification and bounded weights."""

    Gamma_JF: float = _gain(2.0, "1", "learning rate of the joint-friction network", NON_NEGATIVE)
    Gamma_MF: float = _gain(2000.0, "1", "learning rate of the tendon-friction networks", NON_NEGATIVE)
    Sigma: float = _gain(0.01, "1/s", "sigma-modification (weight leakage)", NON_NEGATIVE)
    Theta_max_JF: float = _gain(1.0, "N.m", "bound on each joint-friction weight")
    Theta_max_MF: float = _gain(200.0, "N", "bound on each tendon-friction weight")
    r_dead: float = _gain(0.02, "rad/s", "dead zone: no adaptation while |r| is below it (robustness to sensor noise)", NON_NEGATIVE)

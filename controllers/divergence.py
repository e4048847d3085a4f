"""When a run has lost its trajectory: the rule every run is judged by (direct runs, co-simulations, sweeps, the gains' protocol)."""

from __future__ import annotations

import math

import numpy as np

__all__ = ["LOST_ERROR", "RULE", "SATURATION_HELD", "Divergence", "error_bounds"]

#: A joint whose error passes this (rad, 90 deg), or the width of its range if smaller, has lost its trajectory.
LOST_ERROR = math.pi / 2
_LOST_ERROR_MIN = 0.1  # rad: the bound of a joint with a tiny range
#: A run whose voltage sits at its limit on some muscle for longer than this (s) has lost its trajectory.
SATURATION_HELD = 1.0
#: The rule, in words.
RULE = f"a joint's error passed its bound ({math.degrees(LOST_ERROR):g} deg, or its range's width) or a voltage sat at its limit for over {SATURATION_HELD:g} s"


def error_bounds(rig) -> np.ndarray:
    """Per joint, the position error (rad) beyond which a run has lost its trajectory.

    :data:`LOST_ERROR`, or the width of the joint's range when that is smaller (a hinge's
    ``upper - lower``, a ball's twice its largest rotation), but not below 0.1 rad: an error as
    large as the whole workspace is not tracking.
    """
    ranges = rig.joint_ranges
    bounds = []
    for j in rig.joints:
        bound = ranges[j.name]
        width = math.inf if bound is None else (bound[1] - bound[0]) * (2.0 if j.kind == "ball" else 1.0)
        bounds.append(max(min(LOST_ERROR, width), _LOST_ERROR_MIN))
    return np.array(bounds)


class Divergence:
    """Whether and when a run lost its trajectory, folded over chunks of samples.

    The rule: a run has diverged at the first sample where a joint's error passes its bound
    (:func:`error_bounds`: 90 deg, or the width of the joint's range when
    smaller), or where a muscle's voltage has sat at its limit ``V_max`` for longer than
    :data:`SATURATION_HELD`. ``saturated_fraction`` is the share of samples with any voltage at
    its limit.
    """

    def __init__(self, bounds, v_max) -> None:
        self.bounds = np.asarray(bounds, dtype=float)
        self.v_max = np.asarray(v_max, dtype=float)
        self.at: float | None = None
        self._since: np.ndarray | None = None  # per muscle: the time its voltage reached the limit, or nan
        self.n = self.n_saturated = 0

    def update(self, time, per_joint, v) -> None:
        time, per_joint, v = np.asarray(time, dtype=float), np.asarray(per_joint, dtype=float), np.abs(np.asarray(v, dtype=float))
        at_limit = v >= self.v_max * (1.0 - 1e-9)
        self.n += len(time)
        self.n_saturated += int(np.count_nonzero(at_limit.any(axis=1)))
        if self._since is None:
            self._since = np.full(v.shape[1], np.nan)
        lost = ~np.all(np.isfinite(per_joint), axis=1) | np.any(per_joint > self.bounds, axis=1)
        for k, t in enumerate(time):
            since = self._since
            since[~at_limit[k]] = np.nan
            since[at_limit[k] & np.isnan(since)] = t
            if self.at is None and (lost[k] or np.any(t - since > SATURATION_HELD)):
                self.at = float(t)

    def result(self) -> dict:
        return {"diverged": self.at is not None, "diverged_at": self.at, "saturated_fraction": self.n_saturated / self.n if self.n else 0.0}

"""What both drawings of a run share (:mod:`cosim.animate` with matplotlib, :mod:`cosim.render` with MuJoCo):
who draws (:data:`RENDERERS`, and what is said where MuJoCo's renderer cannot), the muscles' colours
for their forces, the angle-error panel below the rig with its cursor and the lost time, the
legend, the clock, and which recorded sample each frame shows."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

__all__ = [
    "LIMIT_COLOUR",
    "NEAR_LIMIT",
    "RENDERERS",
    "SLACK_COLOUR",
    "SLACK_FORCE",
    "TAUT_RANGE",
    "ErrorArtists",
    "check_renderer",
    "clock",
    "error_panel",
    "force_colours",
    "legend",
    "matplotlib_instead",
    "nearest_samples",
]

#: The drawings of a run or a rig: MuJoCo's renderer, matplotlib's lines.
RENDERERS = ("mujoco", "matplotlib")

#: Below this force (N) a muscle is slack (drawn thin, in :data:`SLACK_COLOUR`).
SLACK_FORCE = 0.5
#: From this share of its drive's holding force (:func:`plant.statics.drive_force_limit`) a muscle is near its limit (red).
NEAR_LIMIT = 0.9
#: RGBA of a slack muscle and of one near its limit (and of the lost time's marks).
SLACK_COLOUR = (0.72, 0.72, 0.72, 1.0)
LIMIT_COLOUR = (0.84, 0.15, 0.16, 1.0)
#: The share of matplotlib's ``plasma`` map spanned from the pretension (its start) to near the limit.
TAUT_RANGE = (0.0, 0.8)


def check_renderer(renderer: str | None) -> None:
    """Refuse a ``renderer`` that is none of :data:`RENDERERS` (None: MuJoCo's where it can draw, else matplotlib)."""
    if renderer not in (None, *RENDERERS):
        raise ValueError(f"--renderer must be one of {', '.join(RENDERERS)}, got {renderer!r}")


def matplotlib_instead(renderer: str | None, why: Exception) -> str:
    """The one line said where matplotlib draws because MuJoCo's renderer cannot (``why``, from :mod:`cosim.opengl`);
    a ValueError instead where ``renderer`` asked for MuJoCo's."""
    if renderer == "mujoco":
        raise ValueError(f"--renderer mujoco: {why}; install OSMesa (apt-get install libosmesa6) or EGL (docs/master.md), or give --renderer matplotlib")
    return f"drawn with matplotlib: MuJoCo's renderer has {why}"


def force_colours(forces, f_min, f_limit) -> np.ndarray:
    """Each muscle's colour (RGBA, shape (m, 4)) for its force (N): slack below :data:`SLACK_FORCE`
    (:data:`SLACK_COLOUR`); from its pretension ``f_min`` (N) up to :data:`NEAR_LIMIT` of its drive's
    holding force ``f_limit`` (N) along matplotlib's ``plasma`` map on a log scale (blue at ``f_min``,
    orange near the limit); red (:data:`LIMIT_COLOUR`) from there on. A pretension below the slack
    force counts from the slack force."""
    from matplotlib import colormaps

    f = np.atleast_1d(np.asarray(forces, dtype=float))
    low = np.maximum(np.broadcast_to(np.asarray(f_min, dtype=float), f.shape), SLACK_FORCE)
    high = NEAR_LIMIT * np.broadcast_to(np.asarray(f_limit, dtype=float), f.shape)
    share = np.log(np.maximum(f, low) / low) / np.log(np.maximum(high / low, 1.0 + 1e-9))
    colours = colormaps["plasma"](TAUT_RANGE[0] + (TAUT_RANGE[1] - TAUT_RANGE[0]) * np.clip(share, 0.0, 1.0))
    colours[f >= high] = LIMIT_COLOUR
    colours[~(f >= SLACK_FORCE)] = SLACK_COLOUR  # a non-finite force too
    return colours


def nearest_samples(time: np.ndarray, times: np.ndarray) -> np.ndarray:
    """For each of ``times`` (s), the index of the recorded sample of ``time`` (s, increasing) nearest it; after the end, the last."""
    later = np.clip(np.searchsorted(time, times), 0, len(time) - 1)
    earlier = np.maximum(later - 1, 0)
    return np.where(np.abs(time[earlier] - times) <= np.abs(time[later] - times), earlier, later)


def clock(t: float, diverged_at: float | None) -> tuple[str, bool]:
    """The clock's text at ``t`` (s), saying since when once the run has lost its trajectory, and whether it has (drawn red)."""
    lost = diverged_at is not None and t >= diverged_at
    return f"t = {t:.2f} s" + (f", lost its trajectory at {diverged_at:.2f} s" if lost else ""), lost


@dataclass
class ErrorArtists:
    """The moving artists of a run's error panel: the time ``cursor`` and the ``dot`` on the curve ``error`` (rad per sample, or None)."""

    cursor: Any
    dot: Any
    error: np.ndarray | None

    def draw(self, t: float, time: np.ndarray, sample: int) -> None:
        """Move the cursor to ``t`` (s) and the dot to the recorded ``sample`` (index into ``time``), and draw both."""
        self.cursor.set_xdata([t, t])
        if self.error is not None:
            self.dot.set_data([time[sample]], [self.error[sample]])
        self.cursor.axes.draw_artist(self.cursor)
        self.dot.axes.draw_artist(self.dot)


def error_panel(ax, motion, start: float, end: float, fontsize: float = 9) -> ErrorArtists:
    """The angle error of ``motion`` (a :class:`cosim.animate.RunMotion`) from ``start`` to ``end`` (s) on ``ax``, drawn
    once, the lost time shaded, and a cursor and a dot that move (animated: left out of a blitted background)."""
    e = motion.angle_error
    ax.set_xlim(start, end if end > start else start + 1.0)
    ax.set_xlabel("time (s)", fontsize=fontsize)
    ax.set_ylabel("angle error (rad)", fontsize=fontsize)
    ax.grid(alpha=0.3)
    ax.tick_params(labelsize=fontsize - 1)
    if e is None:
        ax.text(0.5, 0.5, "no reference recorded (reference.alpha_d)", transform=ax.transAxes, ha="center", va="center", fontsize=fontsize)
    else:
        ax.plot(motion.time, e, color="k", lw=1)
        top = float(np.nanmax(e)) if np.any(np.isfinite(e)) else 1.0
        ax.set_ylim(0.0, 1.1 * top if top > 0 else 1.0)
    if motion.diverged_at is not None:
        ax.axvspan(motion.diverged_at, end, color=LIMIT_COLOUR, alpha=0.12, lw=0)
        ax.axvline(motion.diverged_at, color=LIMIT_COLOUR, ls="--", lw=1)
        ax.text(motion.diverged_at, 0.95, f" lost at {motion.diverged_at:.2f} s", transform=ax.get_xaxis_transform(), color=LIMIT_COLOUR, va="top", fontsize=fontsize - 1)
    cursor = ax.axvline(start, color="tab:green", lw=1.5, animated=True)
    dot = ax.plot([], [], "o", color="tab:green", ms=5, animated=True)[0]
    return ErrorArtists(cursor, dot, e)


def legend(figure, ghost: dict, ncol: int, fontsize: float = 8, anchor: tuple[float, float] = (0.5, 0.0)) -> None:
    """The muscles' colours and the reference's ghost (``ghost``: its line's style, e.g. ``{"color": "0.45", "lw": 7, "alpha": 0.25}``)
    at the bottom of ``figure``, in ``ncol`` columns (drawn once)."""
    from matplotlib import colormaps
    from matplotlib.lines import Line2D

    plasma = colormaps["plasma"]
    entries = [
        (SLACK_COLOUR, 1.0, f"muscle slack (< {SLACK_FORCE:g} N)"),
        (plasma(TAUT_RANGE[0]), 2.2, "at its pretension f_min"),
        (plasma(float(np.mean(TAUT_RANGE))), 2.2, "taut (colour: log of force)"),
        (LIMIT_COLOUR, 2.2, f">= {NEAR_LIMIT:.0%} of its drive's holding force"),
    ]
    handles = [Line2D([], [], color=c, lw=w) for c, w, _ in entries] + [Line2D([], [], **ghost)]
    labels = [text for *_, text in entries] + ["the reference pose"]
    figure.legend(handles, labels, loc="lower center", bbox_to_anchor=anchor, ncol=ncol, fontsize=fontsize, frameon=False)

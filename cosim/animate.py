"""A run watched: ``cosim animate RUN_DIR [--out run.mp4|run.gif|frame.png] [--fps 30] [--speed 1] [--at T] [--rig R]
[--renderer mujoco|matplotlib] [--camera AZ,EL[,DIST]|NAME]``.

The rig moves through the poses the plant recorded (``plant.alpha`` in ``results.csv``); each
muscle is coloured by its force (``plant.f``, :func:`~cosim.panels.force_colours`: slack,
pretension, near its drive's limit); the reference pose (``reference.alpha_d``) is a ghost;
below, the angle error ``e`` (rad, docs/model.md section 5) with a cursor at the frame's time, and
the time from which a run lost its trajectory (``diverged_at``) marked. Several runs go side by
side (``cosim reproduce --animate``: the five scenarios). Two drawings show it, framed alike on
what moves (:mod:`cosim.framing`):

- MuJoCo's renderer (:class:`cosim.render.RenderedAnimation`), with the rig's meshes and
  materials, where an OpenGL context can be had (:mod:`cosim.opengl`);
- otherwise, saying why in one line, matplotlib (:class:`RunAnimation`): the still drawing's
  geometry (:func:`cosim.draw.pose_geometry`) in a front view (x-z) and a top view (x-y).

Frames are drawn by blitting on matplotlib's Agg canvas (what does not move drawn once) and
stream to the writer: MP4 by the ffmpeg that imageio-ffmpeg ships (``pip install imageio-ffmpeg``),
GIF by Pillow (at 0.6 of the MP4's size), one frame after the other; no display is needed.
"""

from __future__ import annotations

import importlib.util
import json
import math
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from .panels import LIMIT_COLOUR, NEAR_LIMIT, RENDERERS, SLACK_COLOUR, SLACK_FORCE, ErrorArtists, check_renderer, clock, error_panel, force_colours, legend, matplotlib_instead, nearest_samples

__all__ = [
    "LIMIT_COLOUR",
    "NEAR_LIMIT",
    "RENDERERS",
    "SLACK_COLOUR",
    "SLACK_FORCE",
    "ErrorArtists",
    "RunAnimation",
    "RunMotion",
    "Video",
    "ViewArtists",
    "animate",
    "animate_run",
    "default_out",
    "force_colours",
    "frame_times",
    "mp4_available",
    "read_run",
]

#: The views of a run: (title, horizontal world axis, vertical world axis).
VIEWS = {"front": ("front view (x-z)", 0, 2), "top": ("top view (x-y)", 0, 1)}
#: Pixels per inch of an MP4's frames (a one-run figure is 10.24 x 5.76 in: 1024 x 576 px); a GIF's are :data:`GIF_SCALE` of them.
MP4_DPI = 100
GIF_SCALE = 0.6
GIF_DPI = MP4_DPI * GIF_SCALE
SUFFIXES = (".mp4", ".gif", ".png")


def mp4_available() -> bool:
    """Whether MP4 can be written here: imageio-ffmpeg (which ships its own ffmpeg) is installed."""
    return importlib.util.find_spec("imageio_ffmpeg") is not None


def frame_times(start: float, stop: float, fps: float = 30.0, speed: float = 1.0) -> np.ndarray:
    """The simulated times (s) of a video's frames from ``start`` to ``stop`` (both shown): one every
    ``speed / fps`` s, so ``floor((stop - start) fps / speed) + 1`` frames (15 s at 30 fps: 451)."""
    if not fps > 0.0 or not math.isfinite(fps):
        raise ValueError(f"--fps must be > 0 frames per second, got {fps:g}")
    if not speed > 0.0 or not math.isfinite(speed):
        raise ValueError(f"--speed must be > 0 simulated seconds per second of video, got {speed:g}")
    if not stop >= start:
        raise ValueError(f"a run's times must end after they start, got {start} to {stop} s")
    n = math.floor((stop - start) * fps / speed + 1e-9) + 1
    return start + np.arange(n) * (speed / fps)


@dataclass(frozen=True)
class RunMotion:
    """What an animation shows of one run.

    Attributes
    ----------
    rig : Rig
        The rig the run was made on (:func:`plant.load_rig`).
    time : ndarray (n,)
        Sample times (s).
    alpha : ndarray (n, nq)
        The plant's pose (``plant.alpha``): ball quaternions and hinge angles (rad).
    forces : ndarray (n, m)
        Muscle forces (N, ``plant.f``).
    alpha_d : ndarray (n, nq) or None
        The reference pose (``reference.alpha_d``), drawn as a ghost; None when the run recorded none.
    diverged_at : float or None
        When the run lost its trajectory (s, ``metrics.json``'s ``diverged_at``).
    label : str
        The run's title in the figure.
    """

    rig: Any
    time: np.ndarray
    alpha: np.ndarray
    forces: np.ndarray
    alpha_d: np.ndarray | None = None
    diverged_at: float | None = None
    label: str = ""

    def __post_init__(self) -> None:
        n = len(self.time)
        if n < 1:
            raise ValueError("a run to animate needs at least one recorded sample, got none")
        for name, value, columns in (("alpha", self.alpha, self.rig.nq), ("forces", self.forces, self.rig.n_muscles), ("alpha_d", self.alpha_d, self.rig.nq)):
            if value is not None and np.shape(value) != (n, columns):
                raise ValueError(f"{name} must have shape ({n}, {columns}) for rig '{self.rig.name}', got {np.shape(value)}")

    @property
    def angle_error(self) -> np.ndarray | None:
        """``e = sqrt(sum_j e_j^2)`` (rad) per sample (:func:`cosim.metrics.joint_errors`), or None without a reference."""
        if self.alpha_d is None:
            return None
        from .metrics import joint_errors

        return np.sqrt(np.sum(joint_errors(self.alpha, self.alpha_d, self.rig.joints) ** 2, axis=1))

    @property
    def poses(self) -> np.ndarray:
        """Every pose the run shows: the plant's, then the reference's, (n or 2 n, nq); what a view must hold."""
        return self.alpha if self.alpha_d is None else np.vstack([self.alpha, self.alpha_d])


def _columns(header: list[str], base: str, n: int) -> list[int] | None:
    """The indices of ``base[1]`` ... ``base[n]`` in ``header``, or None when one is missing."""
    where = {name: k for k, name in enumerate(header)}
    found = [where.get(f"{base}[{k}]") for k in range(1, n + 1)]
    return None if None in found else [k for k in found if k is not None]


def _run_rig(folder: Path, settings: dict, rig) -> Any:
    """The rig of a run folder: ``rig`` when given, else the file its settings record, else its shipped name."""
    from plant import RIGS, load_rig

    if rig is not None:
        return load_rig(rig, check_home=False)
    path, name = settings.get("rig_file"), settings.get("rig")
    if path is None and name not in RIGS:
        named = f"the run's rig {name!r} is not a shipped rig ({', '.join(RIGS)})" if name else "the run names no rig"
        raise ValueError(f"{named} and {folder / 'metrics.json'} records no rig file (a run from before cosim animate?); give the rig with --rig FILE")
    source = str(path if path is not None else name)
    if path is not None and not Path(path).is_file():
        raise ValueError(f"the run's rig file {path} no longer exists; give the rig with --rig FILE")
    loaded = load_rig(source, check_home=False)
    if settings.get("rig_digest") not in (None, loaded.digest):
        raise ValueError(f"the rig file {loaded.path} changed since the run (its SHA-256 is not the run's rig_digest); give --rig {source} to draw the run on it anyway")
    return loaded


def read_run(run_dir: str | Path, rig=None, label: str | None = None) -> RunMotion:
    """A run folder of ``cosim run`` (``results.csv``, ``metrics.json``) as a :class:`RunMotion`.

    ``rig`` (a name, a file or a Rig) overrides the rig the run's settings record (``rig_file``, else
    the shipped rig named ``rig``); needed for a folder written before runs recorded their rig file.

    Raises
    ------
    ValueError
        One line naming what is missing: the folder, ``results.csv``, the plant's pose or force
        columns, the rig.
    """
    folder = Path(run_dir)
    if not folder.is_dir():
        raise ValueError(f"RUN_DIR {folder} is not a folder; give a folder cosim run wrote (results.csv, metrics.json)")
    csv = folder / "results.csv"
    if not csv.is_file():
        raise ValueError(f"RUN_DIR {folder} has no results.csv; give a folder cosim run wrote")
    metrics: dict = {}
    if (folder / "metrics.json").is_file():
        metrics = json.loads((folder / "metrics.json").read_text())
    elif rig is None:
        raise ValueError(f"RUN_DIR {folder} has no metrics.json to name the run's rig; give the rig with --rig")
    settings = metrics.get("settings", {})
    with open(csv) as f:
        header = [name.strip().strip('"') for name in f.readline().strip().split(",")]
    loaded = _run_rig(folder, settings, rig)
    pose, forces = _columns(header, "plant.alpha", loaded.nq), _columns(header, "plant.f", loaded.n_muscles)
    if pose is None or forces is None:
        what = f"plant.alpha[1..{loaded.nq}]" if pose is None else f"plant.f[1..{loaded.n_muscles}]"
        raise ValueError(f"{csv} has no {what}: not the plant's outputs of a run on rig '{loaded.name}'; cosim animate needs the plant's poses and forces")
    reference = _columns(header, "reference.alpha_d", loaded.nq)
    data = np.loadtxt(csv, delimiter=",", skiprows=1, ndmin=2, usecols=[0, *pose, *forces, *(reference or [])])
    nq, m = loaded.nq, loaded.n_muscles
    return RunMotion(
        loaded,
        data[:, 0],
        data[:, 1 : 1 + nq],
        data[:, 1 + nq : 1 + nq + m],
        data[:, 1 + nq + m :] if reference else None,
        metrics.get("diverged_at") if metrics.get("diverged") else None,
        _label(settings, folder, loaded.name) if label is None else label,
    )


def _label(settings: dict, folder: Path, rig: str) -> str:
    """A run's title from its settings: the loop, the rig, the friction preset and the faults (``settings.faults``)."""
    parts = [f"{settings.get('loop', folder.name)} on rig '{rig}'"]
    if settings.get("friction"):
        parts.append(f"{settings['friction']} friction")
    faults = settings.get("faults") or {}
    failure = faults.get("failure")
    if failure:
        parts.append(f"tendon {failure['muscle']} {'snaps' if failure['mode'] == 'snap' else 'sensor sticks'} at {failure['time']:g} s")
    if faults.get("noise"):
        parts.append("sensor noise")
    if faults.get("voltage_limit") is not None:
        parts.append(f"V_max {faults['voltage_limit']:g} V")
    if faults.get("mismatch"):
        parts.append("model mismatch " + ", ".join(f"{k} x{v:g}" for k, v in faults["mismatch"].items()))
    return ", ".join(parts)


@dataclass(frozen=True)
class _Frame:
    """One run's geometry at one frame (world frame, m): links, outlines, muscle paths, joints; the ghost's links and outlines."""

    links: np.ndarray
    outlines: np.ndarray
    paths: list[np.ndarray]
    joints: np.ndarray
    ghost_links: np.ndarray | None
    ghost_outlines: np.ndarray | None
    sample: int


def _frames(motion: RunMotion, samples: np.ndarray) -> list[_Frame]:
    """The geometry of ``motion`` at each of the recorded ``samples`` (indices)."""
    from plant.mjskeleton import MuJoCoSkeleton

    from .draw import pose_geometry, strokes

    skeleton = MuJoCoSkeleton(motion.rig)
    frames = []
    for k in samples:
        g = pose_geometry(skeleton, motion.alpha[k])
        links, outlines, paths, joints = strokes(g["segments"]), strokes(g["outlines"]), g["paths"], g["joints"]
        ghost_links = ghost_outlines = None
        if motion.alpha_d is not None:
            ghost = pose_geometry(skeleton, motion.alpha_d[k])
            ghost_links, ghost_outlines = strokes(ghost["segments"]), strokes(ghost["outlines"])
        frames.append(_Frame(links, outlines, paths, joints, ghost_links, ghost_outlines, int(k)))
    return frames


@dataclass
class ViewArtists:
    """The moving artists of one view of one run: matplotlib lines (``links``, ``outlines``, ``joints`` and the
    reference's ``ghost_links``, ``ghost_outlines``), the muscles' ``LineCollection``, the world axes drawn
    (``axes``: horizontal, vertical; 0 x, 1 y, 2 z) and, in a run's first view, the ``clock`` text."""

    axes: tuple[int, int]
    links: Any
    outlines: Any
    joints: Any
    ghost_links: Any
    ghost_outlines: Any
    muscles: Any
    clock: Any = None

    def artists(self) -> list[Any]:
        """Back to front, as they are drawn each frame."""
        return [a for a in (self.ghost_links, self.ghost_outlines, self.links, self.outlines, self.muscles, self.joints, self.clock) if a is not None]


class RunAnimation:
    """The figure of one or more runs side by side and its frames, drawn with matplotlib by blitting on an Agg canvas.

    One run: its front and top views above its angle error; several: each run's front view above
    its angle error, one column each. The views hold what moves over the run (the reach of
    :class:`cosim.framing.Reach`, the reference's too), as MuJoCo's renderer frames it. :meth:`draw`
    draws a frame and returns its pixels; ``views`` holds each run's :class:`ViewArtists` by view
    name, ``errors`` each run's :class:`~cosim.panels.ErrorArtists`.

    Parameters
    ----------
    motions : sequence of RunMotion
    times : ndarray
        The frames' simulated times (s), e.g. :func:`frame_times`.
    dpi : float
        Pixels per inch (:data:`MP4_DPI`: a one-run figure of 1024 x 576 px, five runs 1600 x 576 px).
    """

    def __init__(self, motions: Sequence[RunMotion], times: np.ndarray, dpi: float = MP4_DPI) -> None:
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure

        from plant.mjskeleton import MuJoCoSkeleton
        from plant.statics import drive_force_limit

        from .framing import Reach

        if not motions:
            raise ValueError("give at least one run to animate")
        self.motions, self.times = list(motions), np.asarray(times, dtype=float)
        names = ("front", "top") if len(self.motions) == 1 else ("front",)
        width = 10.24 if len(self.motions) == 1 else 3.2 * len(self.motions)  # at 100 dpi: multiples of 16 px, as H.264 wants them
        self.figure = Figure(figsize=(width, 5.76), dpi=dpi)
        self.canvas = FigureCanvasAgg(self.figure)
        gap = 0.25 if len(self.motions) == 1 else 0.4
        grid = self.figure.add_gridspec(2, len(names) * len(self.motions), height_ratios=(3.3, 1.2), left=0.07, right=0.98, bottom=0.16, top=0.9, wspace=gap, hspace=0.35)
        samples = [nearest_samples(m.time, self.times) for m in self.motions]
        self.frames = [_frames(m, k) for m, k in zip(self.motions, samples)]
        reaches = [Reach(m.rig).over(MuJoCoSkeleton(m.rig), m.poses) for m in self.motions]
        self._bounds = [(m.rig.muscle["f_min"], drive_force_limit(m.rig)) for m in self.motions]
        self.views: list[dict[str, ViewArtists]] = []
        self.errors: list[ErrorArtists] = []
        start = min(float(m.time[0]) for m in self.motions)
        end = max(float(m.time[-1]) for m in self.motions)
        for r, (motion, reach) in enumerate(zip(self.motions, reaches)):
            views = {}
            for v, name in enumerate(names):
                views[name] = self._view(self.figure.add_subplot(grid[0, r * len(names) + v]), name, motion, reach, first=v == 0)
            self.views.append(views)
            self.errors.append(error_panel(self.figure.add_subplot(grid[1, r * len(names) : (r + 1) * len(names)]), motion, start, end))
        legend(self.figure, {"color": "0.45", "lw": 7, "alpha": 0.25}, ncol=5)
        if len(self.motions) == 1:
            self.figure.suptitle(self.motions[0].label, x=0.07, y=0.985, ha="left", fontsize=11)
        self.canvas.draw()  # everything that does not move, once
        # a little beyond each axes: an antialiased line clipped at its edge paints the edge's pixels too
        self._backgrounds = [self.canvas.copy_from_bbox(ax.bbox.padded(2)) for ax in self.figure.axes]

    def _view(self, ax, name: str, motion: RunMotion, reach: np.ndarray, first: bool) -> ViewArtists:
        """A view's axes, fixed to hold the run's reach, and its moving artists (animated: left out of the background)."""
        from matplotlib.collections import LineCollection
        from matplotlib.lines import Line2D

        from .framing import axis_limits

        title, a, b = VIEWS[name]
        xlim, ylim = axis_limits(reach, a, b)
        ax.set_xlim(*xlim)
        ax.set_ylim(*ylim)
        ax.set_aspect("equal", adjustable="box")
        ax.grid(alpha=0.3)
        ax.set_xlabel(f"{'xyz'[a]} (m)")
        ax.set_ylabel(f"{'xyz'[b]} (m)")
        ax.set_title(title if len(self.motions) == 1 else motion.label, fontsize=10)
        lines = [
            Line2D([], [], color="0.45", lw=7, alpha=0.18, solid_capstyle="round"),
            Line2D([], [], color="0.45", lw=1, alpha=0.35),
            Line2D([], [], color="tab:blue", lw=7, alpha=0.45, solid_capstyle="round"),
            Line2D([], [], color="tab:blue", lw=1, alpha=0.7),
            Line2D([], [], color="k", marker="o", ms=5, ls="none"),
        ]
        for line in lines:
            line.set_animated(True)
            ax.add_line(line)
        muscles = LineCollection([], lw=2.2, animated=True)
        ax.add_collection(muscles, autolim=False)
        clock_text = ax.text(0.03, 0.97, "", transform=ax.transAxes, va="top", fontsize=9, animated=True, bbox={"facecolor": "white", "alpha": 0.8, "lw": 0}) if first else None
        ghost_links, ghost_outlines, links, outlines, joints = lines
        return ViewArtists((a, b), links, outlines, joints, ghost_links, ghost_outlines, muscles, clock_text)

    @property
    def size(self) -> tuple[int, int]:
        """The frames' width and height (px)."""
        width, height = self.canvas.get_width_height()
        return int(width), int(height)

    def draw(self, k: int) -> np.ndarray:
        """Draw frame ``k`` (at ``times[k]``); its pixels, RGBA, shape (height, width, 4), valid until the next call."""
        t = float(self.times[k])
        for background in self._backgrounds:
            self.canvas.restore_region(background)
        for motion, frames, views, error, (f_min, f_limit) in zip(self.motions, self.frames, self.views, self.errors, self._bounds):
            frame = frames[k]
            forces = motion.forces[frame.sample]
            colours, widths = force_colours(forces, f_min, f_limit), np.where(forces >= SLACK_FORCE, 2.2, 1.0)
            for view in views.values():
                a, b = view.axes
                view.links.set_data(frame.links[:, a], frame.links[:, b])
                view.outlines.set_data(frame.outlines[:, a], frame.outlines[:, b])
                view.joints.set_data(frame.joints[:, a], frame.joints[:, b])
                view.muscles.set_segments([p[:, [a, b]] for p in frame.paths])
                view.muscles.set_color(colours)
                view.muscles.set_linewidth(widths)
                if frame.ghost_links is not None and frame.ghost_outlines is not None:
                    view.ghost_links.set_data(frame.ghost_links[:, a], frame.ghost_links[:, b])
                    view.ghost_outlines.set_data(frame.ghost_outlines[:, a], frame.ghost_outlines[:, b])
                if view.clock is not None:
                    text, lost = clock(t, motion.diverged_at)
                    view.clock.set_text(text)
                    view.clock.set_color(LIMIT_COLOUR if lost else "k")
                for artist in view.artists():
                    artist.axes.draw_artist(artist)
            error.draw(t, motion.time, frame.sample)
        return np.asarray(self.canvas.buffer_rgba())

    def close(self) -> None:
        """Nothing to free: matplotlib's figure goes with this object."""


class _Mp4:
    """Frames to an H.264 MP4 through the ffmpeg imageio-ffmpeg ships, each sent as it is drawn."""

    def __init__(self, path: Path, size: tuple[int, int], fps: float) -> None:
        import imageio_ffmpeg

        self._frames = imageio_ffmpeg.write_frames(str(path), size, pix_fmt_in="rgba", fps=fps, codec="libx264", quality=7, ffmpeg_log_level="error", output_params=["-preset", "veryfast"])
        self._frames.send(None)

    def write(self, rgba: np.ndarray) -> None:
        self._frames.send(np.ascontiguousarray(rgba))

    def close(self) -> None:
        self._frames.close()


class _Gif:
    """Frames to a looping GIF with Pillow, each frame on its own palette and written as it is drawn
    (Pillow's GIF helpers ``getheader`` and ``getdata``: its ``save_all`` would hold the whole video)."""

    def __init__(self, path: Path, size: tuple[int, int], fps: float) -> None:
        self.duration = round(1000.0 / fps)  # ms
        self._file = open(path, "wb")
        self._started = False

    def write(self, rgba: np.ndarray) -> None:
        from PIL import GifImagePlugin, Image

        frame = Image.fromarray(rgba[:, :, :3]).quantize(256, method=Image.Quantize.FASTOCTREE)
        if not self._started:
            header, _ = GifImagePlugin.getheader(frame, info={"loop": 0, "duration": self.duration})
            self._file.write(b"".join(header))
            self._started = True
        self._file.write(b"".join(GifImagePlugin.getdata(frame, duration=self.duration, include_color_table=True)))

    def close(self) -> None:
        self._file.write(b";")
        self._file.close()


def _video_kind(out: Path) -> str:
    """``"mp4"``, ``"gif"`` or ``"png"`` (one frame) from ``out``'s suffix; refused when unknown, or MP4 without imageio-ffmpeg."""
    suffix = out.suffix.lower()
    if suffix not in SUFFIXES:
        raise ValueError(f"--out {out}: the suffix must be .mp4 (a video), .gif (a looping image) or .png (one frame), got {suffix or 'none'!r}")
    if suffix == ".mp4" and not mp4_available():
        raise ValueError(f"--out {out}: MP4 needs imageio-ffmpeg (pip install imageio-ffmpeg, or the extra msk-cosim[animate]); or give a .gif")
    return suffix[1:]


@dataclass(frozen=True)
class Video:
    """What :func:`animate` wrote: its ``path``, the number of ``frames`` (one for a PNG), their ``fps``, the
    simulated ``span`` (s) they show, the wall time the writing took (``seconds``), the ``renderer`` that drew
    them (one of :data:`RENDERERS`) and, where matplotlib drew them because MuJoCo's renderer could not, ``note``: why."""

    path: Path
    frames: int
    fps: float
    span: float
    seconds: float
    renderer: str = "matplotlib"
    note: str = ""


def _animation(motions: Sequence[RunMotion], times: np.ndarray, kind: str, renderer: str | None, camera) -> tuple[Any, str, str]:
    """The animation that draws the frames, its renderer's name, and why matplotlib draws them where MuJoCo's renderer was wanted but cannot."""
    from .framing import check_camera
    from .opengl import OpenGLUnavailable
    from .render import RenderedAnimation

    check_renderer(renderer)
    for motion in motions:
        check_camera(motion.rig, camera)
    if renderer != "matplotlib":
        try:
            return RenderedAnimation(motions, times, 1.0 if kind != "gif" else GIF_SCALE, camera), "mujoco", ""
        except OpenGLUnavailable as error:
            return RunAnimation(motions, times, MP4_DPI if kind != "gif" else GIF_DPI), "matplotlib", matplotlib_instead(renderer, error)
    return RunAnimation(motions, times, MP4_DPI if kind != "gif" else GIF_DPI), "matplotlib", ""


def animate(motions: Sequence[RunMotion], out: str | Path, fps: float = 30.0, speed: float = 1.0, at: float | None = None, renderer: str | None = None, camera: str | None = None) -> Video:
    """Write runs (side by side when several) as a video, MP4 or GIF by ``out``'s suffix, or one frame as PNG.

    Parameters
    ----------
    motions : sequence of RunMotion
    out : path
        ``.mp4`` (H.264, needs imageio-ffmpeg), ``.gif`` (Pillow, 0.6 of the MP4's size) or ``.png`` (the frame at ``at``).
    fps : float
        Frames per second of the video (> 0).
    speed : float
        Simulated seconds per second of video (> 0; 1 plays the run in real time).
    at : float, optional
        For a PNG: the simulated time (s) of its frame; default the runs' end.
    renderer : {"mujoco", "matplotlib"}, optional
        Who draws the frames; default MuJoCo's renderer where an OpenGL context can be had
        (:func:`cosim.opengl.find_opengl`), else matplotlib, saying why in :attr:`Video.note`.
    camera : str, optional
        The view (:func:`cosim.framing.parse_camera`): ``"AZIMUTH,ELEVATION[,DISTANCE]"`` (deg, deg, m)
        or the name of a camera in the rig; default the one that frames what moves (:func:`cosim.framing.frame_view`).

    Returns
    -------
    Video
        ``out``, its frames, the time it took, and who drew them.
    """
    from .framing import parse_camera

    clock_start = time.perf_counter()
    out = Path(out)
    kind = _video_kind(out)
    view = parse_camera(camera)
    start = min(float(m.time[0]) for m in motions)
    stop = max(float(m.time[-1]) for m in motions)
    times = frame_times(start, stop, fps, speed)
    if kind == "png":
        at = stop if at is None else float(at)
        if not start <= at <= stop:
            raise ValueError(f"--at {at:g} s is outside the run's recorded {start:g} to {stop:g} s")
        times = np.array([at])
    animation, drawn_by, note = _animation(motions, times, kind, renderer, view)
    try:
        out.parent.mkdir(parents=True, exist_ok=True)
        if kind == "png":
            from PIL import Image

            Image.fromarray(animation.draw(0)[:, :, :3]).save(out)
            return Video(out, 1, fps, 0.0, time.perf_counter() - clock_start, drawn_by, note)
        writer = _Mp4(out, animation.size, fps) if kind == "mp4" else _Gif(out, animation.size, fps)
        try:
            for k in range(len(times)):
                writer.write(animation.draw(k))
        finally:
            writer.close()
    finally:
        animation.close()
    return Video(out, len(times), fps, stop - start, time.perf_counter() - clock_start, drawn_by, note)


def default_out(run_dir: str | Path) -> Path:
    """``RUN_DIR/run.mp4`` where imageio-ffmpeg is installed, else ``RUN_DIR/run.gif``."""
    return Path(run_dir) / ("run.mp4" if mp4_available() else "run.gif")


def animate_run(
    run_dir: str | Path, out: str | Path | None = None, fps: float = 30.0, speed: float = 1.0, rig=None, at: float | None = None, renderer: str | None = None, camera: str | None = None
) -> Video:
    """:func:`animate` one run folder (:func:`read_run`) to ``out`` (default :func:`default_out`)."""
    from .framing import parse_camera

    frame_times(0.0, 0.0, fps, speed)  # bad fps, speed, out, renderer or camera: refused before the folder is read
    target = default_out(run_dir) if out is None else Path(out)
    _video_kind(target)
    check_renderer(renderer)
    parse_camera(camera)
    return animate([read_run(run_dir, rig)], target, fps, speed, at, renderer, camera)

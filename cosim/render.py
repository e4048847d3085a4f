"""A run, or a rig at its home pose, as MuJoCo's renderer draws it: the meshes, materials and scene of the rig's file.

Each frame of a run (:class:`RenderedAnimation`) is the rig's scene (:attr:`plant.rig.Rig.scene`)
at the recorded pose (:meth:`plant.mjskeleton.MuJoCoSkeleton.drawn`) through the view that frames
what moves (:func:`cosim.framing.frame_view`), drawn by ``mujoco.Renderer``
(:func:`cosim.opengl.make_renderer`) after two changes to its ``MjvScene``:

- the tendons' geoms (``objtype`` ``mjOBJ_TENDON``) take their muscle's colour for its recorded
  force (:func:`cosim.panels.force_colours`), a slack one at :data:`SLACK_WIDTH` of its width;
- the reference pose is a translucent ghost: a second ``MjData`` at ``reference.alpha_d`` whose
  moving bodies' geoms ``mjv_addGeoms`` adds (category ``mjCAT_DYNAMIC``, without sites or
  tendons), coloured :data:`GHOST_RGBA` and set back by :data:`GHOST_BEHIND`, so that it shows
  where the pose is off and hides in the body where it is not.

The pixels go into a matplotlib Agg canvas above the run's angle-error panel (:mod:`cosim.panels`,
drawn once, its cursor each frame), the run's title and its clock written over them with Pillow. A still of a rig
(:func:`render_rig`, ``cosim draw``) numbers its muscles in file order, coloured as the matplotlib
drawing colours them, with their names beside.
"""

from __future__ import annotations

import copy
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from .panels import SLACK_FORCE, clock, error_panel, force_colours, legend, nearest_samples

__all__ = ["GHOST_BEHIND", "GHOST_RGBA", "PANEL_HEIGHT", "SLACK_WIDTH", "VIEW_SIZE", "RenderedAnimation", "project", "render_rig"]

#: The view of one run (px, width x height); several runs side by side get half of it each.
VIEW_SIZE = (640, 480)
#: The error panel and legend below the views (px at scale 1): 640 x 688 px frames, multiples of 16 as H.264 wants them.
PANEL_HEIGHT = 208
#: The reference's ghost: RGBA of its geoms.
GHOST_RGBA = (0.35, 0.85, 0.5, 0.35)
#: The ghost is drawn this share of the camera's distance farther from it: where the plant keeps its
#: reference the ghost hides inside the body, and shows only where the pose is off.
GHOST_BEHIND = 0.01
#: The clock's colour over the view once the run has lost its trajectory (a light red, legible on its dark box).
LOST_COLOUR = (1.0, 0.45, 0.4)
#: A slack muscle is drawn at this share of its tendon's width.
SLACK_WIDTH = 0.5
#: Pixels per inch of the panel's text at scale 1 (a GIF's scale shrinks it with the frame).
DPI = 100
#: A still of a rig (px).
STILL_SIZE = (960, 720)


def _even(value: float) -> int:
    """``value`` (px) rounded to an even number: H.264 wants even sizes."""
    return max(2, 2 * round(value / 2.0))


def _scene_model(rig, size: tuple[int, int], view):
    """A copy of ``rig``'s scene model to draw through ``view`` (a :class:`cosim.framing.View`) at ``size`` (px): an offscreen
    buffer that holds it, and a near clipping plane in front of what moves, however close the free camera came."""
    model = copy.copy(rig.scene)
    model.vis.global_.offwidth = max(int(model.vis.global_.offwidth), size[0])
    model.vis.global_.offheight = max(int(model.vis.global_.offheight), size[1])
    if view.camera is None:
        model.vis.map.znear = min(float(model.vis.map.znear), 0.05 * view.distance / float(model.stat.extent))  # a share of the extent
    return model


class _RunScene:
    """One run on MuJoCo's renderer: its scene model (a copy, with an offscreen buffer of the view's size), its view,
    the skeletons placing the plant's and the reference's poses, and each scene tendon's muscle."""

    def __init__(self, motion, samples: np.ndarray, size: tuple[int, int], camera) -> None:
        import mujoco

        from plant.mjskeleton import MuJoCoSkeleton
        from plant.statics import drive_force_limit

        from .framing import frame_view
        from .opengl import make_renderer

        rig = motion.rig
        self.motion, self.samples = motion, samples
        self.view = frame_view(rig, motion.poses, size[0] / size[1], camera)
        self.model = _scene_model(rig, size, self.view)
        self.camera = self.view.mjv_camera(self.model)
        self.skeleton = MuJoCoSkeleton(rig)
        self.ghost = MuJoCoSkeleton(rig) if motion.alpha_d is not None else None
        self.option, self.ghost_option = mujoco.MjvOption(), mujoco.MjvOption()
        self.ghost_option.sitegroup[:] = 0
        self.ghost_option.flags[mujoco.mjtVisFlag.mjVIS_TENDON] = 0
        self.perturb = mujoco.MjvPerturb()
        names = {name: i for i, name in enumerate(rig.muscle_names)}
        self.muscle = np.array([names.get(self.model.tendon(t).name, -1) for t in range(self.model.ntendon)], dtype=int)
        self.bounds = (rig.muscle["f_min"], drive_force_limit(rig))
        self.pixels = np.zeros((size[1], size[0], 3), dtype=np.uint8)
        self.renderer = make_renderer(self.model, *size)

    def render(self, k: int) -> np.ndarray:
        """The view's pixels (height, width, 3) at frame ``k``: the plant's pose, tendons coloured by force, the reference's ghost."""
        import mujoco

        sample = int(self.samples[k])
        self.renderer.update_scene(self.skeleton.drawn(self.motion.alpha[sample]), self.camera, self.option)
        scene = self.renderer.scene
        forces = self.motion.forces[sample]
        colours = force_colours(forces, *self.bounds)
        tendon = int(mujoco.mjtObj.mjOBJ_TENDON)
        for i in range(scene.ngeom):
            geom = scene.geoms[i]
            if geom.objtype != tendon or self.muscle[geom.objid] < 0:
                continue
            muscle = self.muscle[geom.objid]
            geom.rgba[:] = colours[muscle]
            if not forces[muscle] >= SLACK_FORCE:
                geom.size[:2] *= SLACK_WIDTH
        if self.ghost is not None and self.motion.alpha_d is not None:
            first = scene.ngeom
            mujoco.mjv_addGeoms(self.model, self.ghost.drawn(self.motion.alpha_d[sample]), self.ghost_option, self.perturb, int(mujoco.mjtCatBit.mjCAT_DYNAMIC), scene)
            behind = GHOST_BEHIND * self.view.distance * np.mean([scene.camera[0].forward, scene.camera[1].forward], axis=0)
            for i in range(first, scene.ngeom):
                geom = scene.geoms[i]
                geom.rgba[:] = GHOST_RGBA
                geom.matid = -1
                geom.pos[:] += behind
        return self.renderer.render(out=self.pixels)

    def close(self) -> None:
        self.renderer.close()


class RenderedAnimation:
    """The frames of one or more runs side by side as MuJoCo's renderer draws them, each run's angle error below it.

    One run: a view of :data:`VIEW_SIZE` above its error panel (640 x 688 px at ``scale`` 1); several: half
    that view each, one column each. :meth:`draw` draws a frame and returns its pixels; ``scenes`` holds each
    run's renderer, view and scene model, ``errors`` each run's :class:`~cosim.panels.ErrorArtists`.

    Parameters
    ----------
    motions : sequence of RunMotion
    times : ndarray
        The frames' simulated times (s), e.g. :func:`cosim.animate.frame_times`.
    scale : float
        The frames' size as a share of the MP4's (:data:`cosim.animate.GIF_SCALE` for a GIF).
    camera : cosim.framing.Camera, optional
        The view asked for; default the one that frames what moves.

    Raises
    ------
    cosim.opengl.OpenGLUnavailable
        No OpenGL context for MuJoCo's renderer.
    """

    def __init__(self, motions: Sequence, times: np.ndarray, scale: float = 1.0, camera=None) -> None:
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure

        if not motions:
            raise ValueError("give at least one run to animate")
        self.motions, self.times = list(motions), np.asarray(times, dtype=float)
        n = len(self.motions)
        share = scale if n == 1 else scale / 2.0
        self.view_size = (_even(VIEW_SIZE[0] * share), _even(VIEW_SIZE[1] * share))
        width, height = n * self.view_size[0], self.view_size[1] + _even(PANEL_HEIGHT * scale)
        dpi = DPI * scale
        self.figure = Figure(figsize=(width / dpi, height / dpi), dpi=dpi)
        self.canvas = FigureCanvasAgg(self.figure)
        self.scenes: list[_RunScene] = []
        try:
            for motion in self.motions:
                self.scenes.append(_RunScene(motion, nearest_samples(motion.time, self.times), self.view_size, camera))
        except BaseException:
            self.close()
            raise
        start = min(float(m.time[0]) for m in self.motions)
        end = max(float(m.time[-1]) for m in self.motions)
        panel = 1.0 - self.view_size[1] / height  # the panel's top, as a share of the frame's height
        font = 8 if n == 1 else 7
        self.errors = []
        for r, motion in enumerate(self.motions):
            left = (r + 0.13 if n == 1 else r + 0.2) / n
            ax = self.figure.add_axes((left, panel * 0.42, (0.83 if n == 1 else 0.75) / n, panel * 0.5))
            self.errors.append(error_panel(ax, motion, start, end, fontsize=font))
        self.captions = _Captions((14 if n == 1 else 10) * scale)
        legend(self.figure, {"color": GHOST_RGBA[:3], "lw": 7, "alpha": 0.6}, ncol=3 if n == 1 else 5, fontsize=font - 1, anchor=(0.5, 0.0))
        self.canvas.draw()  # the panels, the legend: what does not move, once
        self._background = self.canvas.copy_from_bbox(self.figure.bbox)

    @property
    def size(self) -> tuple[int, int]:
        """The frames' width and height (px)."""
        width, height = self.canvas.get_width_height()
        return int(width), int(height)

    def draw(self, k: int) -> np.ndarray:
        """Draw frame ``k`` (at ``times[k]``); its pixels, RGBA, shape (height, width, 4), valid until the next call."""
        t = float(self.times[k])
        self.canvas.restore_region(self._background)
        frame = np.asarray(self.canvas.buffer_rgba())  # the canvas's own buffer: the views go straight into it
        w, h = self.view_size
        for r, (scene, error) in enumerate(zip(self.scenes, self.errors)):
            text, lost = clock(t, scene.motion.diverged_at)
            pixels = self.captions.draw(scene.render(k), [(scene.motion.label, False), (text, lost)])
            frame[:h, r * w : (r + 1) * w, :3] = pixels
            error.draw(t, scene.motion.time, int(scene.samples[k]))
        return frame

    def close(self) -> None:
        """Free the renderers' OpenGL contexts."""
        for scene in self.scenes:
            scene.close()


class _Captions:
    """Lines of text over a view's top left, white (or :data:`LOST_COLOUR`) on a darkened box: the run's title and its
    clock. Drawn with Pillow in matplotlib's own font, straight onto the view's pixels: matplotlib takes about
    7 ms to draw one text over pixels that change every frame, Pillow a twentieth of that."""

    def __init__(self, size: float) -> None:
        from matplotlib import font_manager
        from PIL import ImageFont

        self.font = ImageFont.truetype(font_manager.findfont("DejaVu Sans"), max(6, round(size)))
        self.pad = max(2, round(size / 4))

    def draw(self, pixels: np.ndarray, lines: list[tuple[str, bool]]) -> np.ndarray:
        """``pixels`` (height, width, 3), changed in place, with each of ``lines`` (its text, and whether in :data:`LOST_COLOUR`) drawn one below the other."""
        from PIL import Image, ImageDraw

        top = self.pad
        for text, lost in lines:
            if not text:
                continue
            _, _, right, bottom = (int(v) for v in self.font.getbbox(text))
            box = pixels[top : top + bottom + 2 * self.pad, self.pad : self.pad + right + 2 * self.pad]
            box[:] = box * 0.45
            image = Image.fromarray(box)
            ImageDraw.Draw(image).text((self.pad, self.pad), text, font=self.font, fill=tuple(round(255 * c) for c in LOST_COLOUR) if lost else (255, 255, 255))
            box[:] = np.asarray(image)
            top += bottom + 3 * self.pad
        return pixels


def project(scene, points: np.ndarray, width: int, height: int) -> np.ndarray:
    """Where ``points`` (k, 3; world frame, m) fall in an image of ``width`` x ``height`` px drawn from ``scene`` (an
    ``MjvScene`` after ``mjv_updateScene``): (k, 2) pixel columns and rows from the top left, through the
    perspective of the scene's camera (both eyes' average, as ``mjr_render`` draws a mono view); NaN behind it."""
    eyes = [scene.camera[0], scene.camera[1]]
    pos, forward, up = (np.mean([np.asarray(getattr(e, a), dtype=float) for e in eyes], axis=0) for a in ("pos", "forward", "up"))
    near, top, bottom, centre, half = (float(np.mean([getattr(e, a) for e in eyes])) for a in ("frustum_near", "frustum_top", "frustum_bottom", "frustum_center", "frustum_width"))
    half = half or 0.5 * width / height * (top - bottom)  # mjr_render's rule: the frustum's half width matches the image's aspect
    right = np.cross(forward, up)
    relative = np.asarray(points, dtype=float) - pos
    depth = relative @ forward
    depth = np.where(depth > 0.0, depth, np.nan)  # behind the camera: nowhere in the image
    x, y = relative @ right / depth * near, relative @ up / depth * near
    return np.column_stack([(x - (centre - half)) / (2.0 * half) * width, (top - y) / (top - bottom) * height])


def _middle(path: np.ndarray) -> np.ndarray:
    """A tendon path's (k, 3; m) middle point, or the middle of its middle segment; NaN for an empty path."""
    if not len(path):
        return np.full(3, np.nan)
    return path[len(path) // 2] if len(path) % 2 else path[len(path) // 2 - 1 : len(path) // 2 + 1].mean(axis=0)


def render_rig(path: str | Path, rig, camera=None) -> Path:
    """A rig at its home pose as MuJoCo's renderer draws it, framed on what moves, its muscles numbered in file order
    (coloured as :func:`cosim.draw.draw_rig` colours them) and named beside, as PNG.

    Raises
    ------
    cosim.opengl.OpenGLUnavailable
        No OpenGL context for MuJoCo's renderer.
    """
    import matplotlib
    import mujoco
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    from matplotlib.lines import Line2D

    from plant.mjskeleton import MuJoCoSkeleton

    from .framing import frame_view
    from .opengl import make_renderer

    width, height = STILL_SIZE
    view = frame_view(rig, rig.home, width / height, camera)
    model = _scene_model(rig, STILL_SIZE, view)
    data = MuJoCoSkeleton(rig).drawn(rig.home)
    colours = matplotlib.colormaps["tab10"](np.arange(rig.n_muscles) % 10)
    names = {name: i for i, name in enumerate(rig.muscle_names)}
    renderer = make_renderer(model, width, height)
    try:
        renderer.update_scene(data, view.mjv_camera(model))
        scene = renderer.scene
        for i in range(scene.ngeom):
            geom = scene.geoms[i]
            if geom.objtype == int(mujoco.mjtObj.mjOBJ_TENDON) and model.tendon(geom.objid).name in names:
                geom.rgba[:] = colours[names[model.tendon(geom.objid).name]]
        pixels = renderer.render()
        labels = project(
            scene, np.array([_middle(data.wrap_xpos.reshape(-1, 3)[data.ten_wrapadr[t] : data.ten_wrapadr[t] + data.ten_wrapnum[t]]) for t in range(model.ntendon)]).reshape(-1, 3), width, height
        )
    finally:
        renderer.close()
    figure = Figure(figsize=((width + 240) / DPI, height / DPI), dpi=DPI)
    FigureCanvasAgg(figure)
    ax = figure.add_axes((0.0, 0.0, width / (width + 240), 1.0))
    ax.imshow(pixels, interpolation="none")
    ax.set_axis_off()
    for t, (u, v) in enumerate(labels):
        muscle = names.get(model.tendon(t).name)
        if muscle is not None and 0 <= u < width and 0 <= v < height:
            ax.text(u, v, f"{muscle + 1}", color="white", fontsize=9, weight="bold", ha="center", va="center", bbox={"facecolor": colours[muscle], "lw": 0, "boxstyle": "round,pad=0.25"})
    ax.text(8, 8, f"rig '{rig.name}' at its home pose", color="white", fontsize=11, va="top", bbox={"facecolor": "black", "alpha": 0.55, "lw": 0})
    handles = [Line2D([], [], color=c, lw=3) for c in colours]
    figure.legend(
        handles,
        [f"{i} {name}" for i, name in enumerate(rig.muscle_names, start=1)],
        loc="center right",
        fontsize=8 if rig.n_muscles <= 20 else 6,
        title="muscles",
        ncol=1 if rig.n_muscles <= 30 else 2,
        frameon=False,
    )
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    figure.savefig(path, dpi=DPI)
    return path

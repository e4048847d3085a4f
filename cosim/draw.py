"""Any rig drawn at its home pose, like the paper's Fig. 2: ``cosim draw [--rig R] [--renderer mujoco|matplotlib] [--camera C]``.

Where an OpenGL context can be had, MuJoCo's renderer draws it with the meshes and materials of
its file, framed on what moves (:func:`cosim.render.render_rig`). Otherwise, saying why, or with
``--renderer matplotlib``, matplotlib draws a 3D, a front and a top view of the same part.
Everything comes from the rig file through MuJoCo: the links (the segments from each body's
joint to its children's, and the body's capsules and cylinders), the outlines of its other geoms
(spheres and ellipsoids as their three principal ellipses; boxes, meshes and anything else as
their bounding boxes), the joints, and each muscle's path through its origin, via points and
insertion (MuJoCo's tendon path, so wrapping shows too). :func:`pose_geometry` is that geometry at
any pose: the still drawing and the animation of a run (:mod:`cosim.animate`) share it.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

__all__ = ["Drawing", "draw_rig", "pose_geometry", "rig_drawing", "strokes"]

#: Points on each ellipse of a sphere's or an ellipsoid's outline.
ELLIPSE_POINTS = 25
_CIRCLE = np.linspace(0.0, 2.0 * np.pi, ELLIPSE_POINTS)
#: A unit box's 12 edges as corner pairs (corners are the sign patterns of x, y, z).
_CORNERS = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], dtype=float)
_EDGES = [(a, b) for a in range(8) for b in range(a + 1, 8) if np.sum(_CORNERS[a] != _CORNERS[b]) == 1]


def strokes(arrays) -> np.ndarray:
    """Polylines (each a (k, 3) array) as one array with a NaN row after each: one matplotlib line draws them all
    (a NaN row alone when there are none)."""
    if not len(arrays):
        return np.full((1, 3), np.nan)
    return np.vstack([row for a in arrays for row in (a, np.full((1, 3), np.nan))])


def _outline(kind: int, size: np.ndarray, aabb: np.ndarray) -> np.ndarray | None:
    """A geom's outline in its own frame (m): strokes separated by NaN rows; None for a plane (no bounds)."""
    import mujoco

    if kind == int(mujoco.mjtGeom.mjGEOM_PLANE):
        return None
    if kind in (int(mujoco.mjtGeom.mjGEOM_SPHERE), int(mujoco.mjtGeom.mjGEOM_ELLIPSOID)):
        radii = np.full(3, size[0]) if kind == int(mujoco.mjtGeom.mjGEOM_SPHERE) else size[:3]
        rings = []
        for a, b in ((0, 1), (0, 2), (1, 2)):
            ring = np.zeros((ELLIPSE_POINTS, 3))
            ring[:, a], ring[:, b] = radii[a] * np.cos(_CIRCLE), radii[b] * np.sin(_CIRCLE)
            rings.append(ring)
        return strokes(rings)
    corners = aabb[:3] + _CORNERS * aabb[3:]  # MuJoCo's bounding box in the geom's frame: centre, half sizes
    return strokes([corners[[a, b]] for a, b in _EDGES])


def pose_geometry(skeleton, pose) -> dict:
    """A rig's geometry at ``pose`` (world frame, m): its scene (every body, geom and site of its file) as its
    :class:`~plant.mjskeleton.MuJoCoSkeleton` places it (:meth:`~plant.mjskeleton.MuJoCoSkeleton.drawn`).

    Returns
    -------
    dict
        ``segments``: the links, each a (2, 3) array from a body's joint to its child's, then each
        capsule's and cylinder's axis; ``outlines``: every other geom of a moving body (a plane
        aside), each a (k, 3) polyline whose strokes are separated by NaN rows (spheres and
        ellipsoids: their three principal ellipses; boxes, meshes and the rest: MuJoCo's bounding
        box, ``geom_aabb``); ``paths``: each muscle's path as MuJoCo computed it, a (k, 3) array
        (one point per site, two per wrapping geom); ``joints``: the joints' anchors, (njnt, 3).
    """
    import mujoco

    model = skeleton.rig.scene
    data = skeleton.drawn(pose)
    segments, outlines = [], []
    for b in range(1, model.nbody):
        parent = int(model.body_parentid[b])
        start = data.xanchor[model.body_jntadr[parent]] if parent > 0 and model.body_jntnum[parent] else data.xpos[parent]
        end = data.xanchor[model.body_jntadr[b]] if model.body_jntnum[b] else data.xpos[b]
        if parent > 0:
            segments.append(np.array([start, end]))
    for g in range(model.ngeom):
        if model.geom_bodyid[g] == 0:
            continue
        kind, frame = int(model.geom_type[g]), data.geom_xmat[g].reshape(3, 3)
        if kind in (int(mujoco.mjtGeom.mjGEOM_CAPSULE), int(mujoco.mjtGeom.mjGEOM_CYLINDER)):
            half = model.geom_size[g, 1] * frame[:, 2]
            segments.append(np.array([data.geom_xpos[g] - half, data.geom_xpos[g] + half]))
            continue
        local = _outline(kind, model.geom_size[g], model.geom_aabb[g])
        if local is not None:
            outlines.append(data.geom_xpos[g] + local @ frame.T)
    # the path points MuJoCo computed: one per site, two per wrapping geom
    paths = [np.array(data.wrap_xpos.reshape(-1, 3)[data.ten_wrapadr[t] : data.ten_wrapadr[t] + data.ten_wrapnum[t]]) for t in range(model.ntendon)]
    joints = np.array([data.xanchor[j] for j in range(model.njnt)])
    return {"segments": segments, "outlines": outlines, "paths": paths, "joints": joints}


def rig_drawing(rig, pose=None) -> dict:
    """:func:`pose_geometry` at ``pose`` (default: the rig's home), with the joints' and muscles' names and the rig's name."""
    from plant.mjskeleton import MuJoCoSkeleton

    geometry = pose_geometry(MuJoCoSkeleton(rig), rig.home if pose is None else pose)
    return {**geometry, "joint_names": [j.name for j in rig.joints], "muscle_names": list(rig.muscle_names), "name": rig.name}


def _view(ax, g, axes, colours, label_muscles: bool, reach: np.ndarray) -> None:
    from .framing import axis_limits

    for s in g["segments"]:
        ax.plot(s[:, axes[0]], s[:, axes[1]], color="tab:blue", lw=7, alpha=0.3, solid_capstyle="round")
    for o in g["outlines"]:
        ax.plot(o[:, axes[0]], o[:, axes[1]], color="tab:blue", lw=1, alpha=0.6)
    for i, (path, c) in enumerate(zip(g["paths"], colours), start=1):
        ax.plot(path[:, axes[0]], path[:, axes[1]], color=c, lw=2, marker="o", ms=3)
        if label_muscles:
            ax.text(path[0, axes[0]], path[0, axes[1]], f" {i}", color=c, fontsize=9, weight="bold", clip_on=True)
    ax.plot(g["joints"][:, axes[0]], g["joints"][:, axes[1]], "ko", ms=6)
    xlim, ylim = axis_limits(reach, *axes)
    ax.set_xlim(*xlim)
    ax.set_ylim(*ylim)
    ax.set_aspect("equal")
    ax.grid(alpha=0.3)


@dataclass(frozen=True)
class Drawing:
    """What :func:`draw_rig` wrote: its ``path``, the ``renderer`` that drew it and, where matplotlib drew it because
    MuJoCo's renderer could not, ``note``: why."""

    path: Path
    renderer: str
    note: str = ""


def draw_rig(path: str | Path = "rig.png", rig="paper", renderer: str | None = None, camera: str | None = None) -> Drawing:
    """A rig at its home pose as PNG, framed on what moves (:mod:`cosim.framing`): as MuJoCo's renderer draws it
    (:func:`cosim.render.render_rig`), or, with ``renderer="matplotlib"`` or without an OpenGL context (saying why
    in :attr:`Drawing.note`), a 3D view, a front view (x-z) and a top view (x-y), muscles numbered in file order.

    ``camera`` is ``--camera``'s text (:func:`cosim.framing.parse_camera`); refused in one line (ValueError) where
    it is malformed or names no camera of the rig, as is a ``renderer`` that is none of :data:`cosim.panels.RENDERERS`."""
    from plant import load_rig

    from .framing import check_camera, parse_camera
    from .opengl import OpenGLUnavailable
    from .panels import check_renderer, matplotlib_instead
    from .render import render_rig

    check_renderer(renderer)
    view = parse_camera(camera)
    rig = load_rig(rig)
    check_camera(rig, view)
    note = ""
    if renderer != "matplotlib":
        try:
            return Drawing(render_rig(path, rig, view), "mujoco")
        except OpenGLUnavailable as error:
            note = matplotlib_instead(renderer, error)
    return Drawing(_plot_rig(path, rig), "matplotlib", note)


def _plot_rig(path: str | Path, rig) -> Path:
    """The matplotlib drawing of :func:`draw_rig`: 3D, front and top views, the limits holding what moves."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from plant.mjskeleton import MuJoCoSkeleton

    from .framing import MARGIN, Reach

    g = rig_drawing(rig)
    reach = Reach(rig).over(MuJoCoSkeleton(rig), rig.home)
    colours = plt.cm.tab10(np.arange(len(g["paths"])) % 10)
    fig = plt.figure(figsize=(14, 5))
    ax = fig.add_subplot(1, 3, 1, projection="3d")
    low, high = np.nanmin(reach, axis=0), np.nanmax(reach, axis=0)
    centre, span = (high + low) / 2, float(np.max(high - low)) / 2 * MARGIN + 0.02

    def inside(points: np.ndarray) -> np.ndarray:
        """``points`` with those outside the 3D view's box left out (NaN): matplotlib's 3D axes do not clip."""
        return np.where(np.all(np.abs(points - centre) <= span, axis=1)[:, None], points, np.nan)

    for s in g["segments"]:
        ax.plot(*inside(s).T, color="tab:blue", lw=6, alpha=0.3)
    for o in g["outlines"]:
        ax.plot(*inside(o).T, color="tab:blue", lw=1, alpha=0.6)
    for i, (p, c) in enumerate(zip(g["paths"], colours), start=1):
        ax.plot(*inside(p).T, color=c, lw=2, marker="o", ms=3)
        if np.all(np.isfinite(inside(p[:1]))):
            ax.text(*p[0], f" {i}", color=c, fontsize=10, weight="bold")
    ax.scatter(*inside(g["joints"]).T, color="k", s=30)
    ax.set_xlim(centre[0] - span, centre[0] + span)
    ax.set_ylim(centre[1] - span, centre[1] + span)
    ax.set_zlim(centre[2] - span, centre[2] + span)
    ax.set_box_aspect((1, 1, 1))
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_zlabel("z (m)")
    ax.set_title(f"rig '{g['name']}' at its home pose")
    front = fig.add_subplot(1, 3, 2)
    _view(front, g, (0, 2), colours, True, reach)
    front.set_xlabel("x (m)")
    front.set_ylabel("z (m)")
    front.set_title("front view (x-z): joints (black), links, muscle paths")
    top = fig.add_subplot(1, 3, 3)
    _view(top, g, (0, 1), colours, True, reach)
    top.set_xlabel("x (m)")
    top.set_ylabel("y (m)")
    top.set_title("top view (x-y)")
    handles = [plt.Line2D([], [], color=c, lw=2) for c in colours]
    labels = [f"{i} {name}" for i, name in enumerate(g["muscle_names"], start=1)]
    fig.legend(handles, labels, loc="center right", fontsize=8, title="muscles")
    fig.tight_layout(rect=(0, 0, 0.9, 1))
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path

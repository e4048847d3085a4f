"""Any rig drawn at its home pose, like the paper's Fig. 2: ``cosim draw [--rig R]``.

Everything comes from the rig file through MuJoCo: the links (the segments from each body's
joint to its children's, and the body's geoms), the joints, and each muscle's path through its
origin, via points and insertion (MuJoCo's tendon path, so wrapping shows too).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

__all__ = ["draw_rig", "rig_drawing"]


def rig_drawing(rig) -> dict:
    """The home pose's geometry (world frame, m): joint positions, link segments, muscle paths, and names."""
    import mujoco

    from plant.mjskeleton import MuJoCoSkeleton

    model = rig.model
    data = MuJoCoSkeleton(rig).posed(rig.home)
    segments = []
    for b in range(1, model.nbody):
        parent = int(model.body_parentid[b])
        start = data.xanchor[model.body_jntadr[parent]] if parent > 0 and model.body_jntnum[parent] else data.xpos[parent]
        end = data.xanchor[model.body_jntadr[b]] if model.body_jntnum[b] else data.xpos[b]
        if parent > 0:
            segments.append(np.array([start, end]))
    for g in range(model.ngeom):
        if model.geom_bodyid[g] > 0 and int(model.geom_type[g]) in (int(mujoco.mjtGeom.mjGEOM_CAPSULE), int(mujoco.mjtGeom.mjGEOM_CYLINDER)):
            half = model.geom_size[g, 1] * data.geom_xmat[g].reshape(3, 3)[:, 2]
            segments.append(np.array([data.geom_xpos[g] - half, data.geom_xpos[g] + half]))
    # the path points MuJoCo computed: one per site, two per wrapping geom
    paths = [np.array(data.wrap_xpos.reshape(-1, 3)[data.ten_wrapadr[t] : data.ten_wrapadr[t] + data.ten_wrapnum[t]]) for t in range(model.ntendon)]
    joints = np.array([data.xanchor[j] for j in range(model.njnt)])
    return {"segments": segments, "paths": paths, "joints": joints, "joint_names": [j.name for j in rig.joints], "muscle_names": list(rig.muscle_names), "name": rig.name}


def _view(ax, g, axes, colours, label_muscles: bool) -> None:
    for s in g["segments"]:
        ax.plot(s[:, axes[0]], s[:, axes[1]], color="tab:blue", lw=7, alpha=0.3, solid_capstyle="round")
    for i, (path, c) in enumerate(zip(g["paths"], colours), start=1):
        ax.plot(path[:, axes[0]], path[:, axes[1]], color=c, lw=2, marker="o", ms=3)
        if label_muscles:
            ax.text(path[0, axes[0]], path[0, axes[1]], f" {i}", color=c, fontsize=9, weight="bold")
    ax.plot(g["joints"][:, axes[0]], g["joints"][:, axes[1]], "ko", ms=6)
    ax.set_aspect("equal")
    ax.grid(alpha=0.3)


def draw_rig(path: str | Path = "rig.png", rig="paper") -> Path:
    """A 3D view, a front view (x-z) and a top view (x-y) of a rig at its home pose, muscles numbered in file order, as PNG."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from plant import load_rig

    rig = load_rig(rig)
    g = rig_drawing(rig)
    colours = plt.cm.tab10(np.arange(len(g["paths"])) % 10)
    fig = plt.figure(figsize=(14, 5))
    ax = fig.add_subplot(1, 3, 1, projection="3d")
    for s in g["segments"]:
        ax.plot(*s.T, color="tab:blue", lw=6, alpha=0.3)
    for i, (p, c) in enumerate(zip(g["paths"], colours), start=1):
        ax.plot(*p.T, color=c, lw=2, marker="o", ms=3)
        ax.text(*p[0], f" {i}", color=c, fontsize=10, weight="bold")
    ax.scatter(*g["joints"].T, color="k", s=30)
    points = np.vstack([np.vstack(g["paths"])] + g["segments"])
    centre, span = (points.max(axis=0) + points.min(axis=0)) / 2, float(np.ptp(points, axis=0).max()) / 2 + 0.02
    ax.set_xlim(centre[0] - span, centre[0] + span)
    ax.set_ylim(centre[1] - span, centre[1] + span)
    ax.set_zlim(centre[2] - span, centre[2] + span)
    ax.set_box_aspect((1, 1, 1))
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_zlabel("z (m)")
    ax.set_title(f"rig '{g['name']}' at its home pose")
    front = fig.add_subplot(1, 3, 2)
    _view(front, g, (0, 2), colours, True)
    front.set_xlabel("x (m)")
    front.set_ylabel("z (m)")
    front.set_title("front view (x-z): joints (black), links, muscle paths")
    top = fig.add_subplot(1, 3, 3)
    _view(top, g, (0, 1), colours, True)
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

"""The reference rig drawn like the paper's Fig. 2: ``cosim draw``.

The geometry comes from the Plant FMU's parameters (start values of ``o[i,k]``,
``p[i,k]``, ``c[k]``, ``H[3,3]``, ``m``): what a master sees, not the model's internals.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

__all__ = ["draw_rig", "rig_geometry"]


def rig_geometry(fmu: str | Path | None = None) -> dict[str, np.ndarray | float]:
    """Origins (world), insertions (body), link length and radius from the Plant FMU's parameter start values."""
    from fmpy import read_model_description

    from .fmucache import project_fmu_dir

    fmu = Path(fmu) if fmu else project_fmu_dir() / "Plant.fmu"
    start = {v.name: float(v.start) for v in read_model_description(str(fmu)).modelVariables if v.causality == "parameter"}
    m = sum(1 for n in start if n.startswith("o[") and n.endswith(",1]"))
    origins = np.array([[start[f"o[{i},{k}]"] for k in range(1, 4)] for i in range(1, m + 1)])
    insertions = np.array([[start[f"p[{i},{k}]"] for k in range(1, 4)] for i in range(1, m + 1)])
    # a solid cylinder standing on the joint: length 2 c_z, radius from Izz = m r^2 / 2
    return {"origins": origins, "insertions": insertions, "length": 2.0 * start["c[3]"], "radius": float(np.sqrt(2.0 * start["H[3,3]"] / start["m"]))}


def _cylinder(ax, radius: float, z0: float, z1: float, **style) -> None:
    a = np.linspace(0, 2 * np.pi, 40)
    z = np.array([z0, z1])
    A, Z = np.meshgrid(a, z)
    ax.plot_surface(radius * np.cos(A), radius * np.sin(A), Z, **style)


def draw_rig(path: str | Path = "rig.png", fmu: str | Path | None = None) -> Path:
    """A 3D view and a top view of the rig at rest: base, link, and the numbered muscles (1 and 2 eccentric)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    g = rig_geometry(fmu)
    o, p = g["origins"], g["insertions"]
    colours = plt.cm.tab10(np.arange(len(o)))
    fig = plt.figure(figsize=(11, 5))
    ax = fig.add_subplot(1, 2, 1, projection="3d")
    base_r = 1.15 * np.max(np.hypot(o[:, 0], o[:, 1]))
    _cylinder(ax, base_r, o[0, 2] - 0.01, o[0, 2], color="0.8", alpha=0.5)
    _cylinder(ax, g["radius"], 0.0, g["length"], color="tab:blue", alpha=0.25)
    ax.scatter([0], [0], [0], color="k", s=40)
    for i, (oi, pi, c) in enumerate(zip(o, p, colours), start=1):
        ax.plot(*np.column_stack([oi, pi]), color=c, lw=2.5)
        ax.text(*(oi + [0, 0, -0.02]), str(i), color=c, fontsize=11, weight="bold")
    ax.set_title("3D view (link at rest, joint at the origin)")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_zlabel("z (m)")
    ax.set_box_aspect((1, 1, 1.2))
    ax.set_xlim(-base_r, base_r)
    ax.set_ylim(-base_r, base_r)
    ax.set_zlim(-0.05, g["length"] + 0.02)

    top = fig.add_subplot(1, 2, 2)
    top.add_patch(plt.Circle((0, 0), base_r, color="0.85"))
    top.add_patch(plt.Circle((0, 0), g["radius"], color="tab:blue", alpha=0.3))
    for i, (oi, pi, c) in enumerate(zip(o, p, colours), start=1):
        top.annotate("", xy=pi[:2], xytext=oi[:2], arrowprops=dict(arrowstyle="-|>", color=c, lw=2))
        top.plot(*oi[:2], "o", color=c)
        top.text(*(1.12 * oi[:2]), str(i), color=c, fontsize=12, weight="bold", ha="center", va="center")
    axis = np.array([np.cos(np.pi / 6), np.sin(np.pi / 6)])
    top.plot(*np.column_stack([-0.9 * base_r * axis, 0.9 * base_r * axis]), "k--", lw=1)
    top.text(*(0.45 * base_r * axis + [0.0, -0.012]), "rotation axis", fontsize=8, rotation=30, ha="center")
    top.set_aspect("equal")
    top.set_xlim(-1.25 * base_r, 1.25 * base_r)
    top.set_ylim(-1.25 * base_r, 1.25 * base_r)
    top.set_title("top view: origins (dots) to insertions (arrows);\nmuscles 1 and 2 pull tangentially and twist the link about z")
    top.set_xlabel("x (m)")
    top.set_ylabel("y (m)")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return Path(path)

"""Figures: the error plots of the paper's Fig. 3, one run or all five scenarios."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

__all__ = ["plot_errors", "plot_joint_errors", "plot_outputs", "plot_scenarios"]

AXES = ("X", "Y", "Z")


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _labels(result, n: int) -> list[str]:
    """Per-dof labels: X, Y, Z for the paper rig's one ball joint, else the rig's dof names."""
    rig = getattr(result, "rig", None)
    if rig is None or (len(rig.joints) == 1 and rig.joints[0].kind == "ball"):
        return list(AXES)[:n]
    return list(rig.dof_names)


def _draw(ax_velocity, ax_angle, result, title: str) -> None:
    t = result.time
    dw = result.omega_d - result.omega
    de = result.error_vectors
    for k, axis in enumerate(_labels(result, de.shape[1])):
        ax_velocity.plot(t, dw[:, k], lw=1, label=axis)
        ax_angle.plot(t, de[:, k], lw=1, label=axis)
    ax_velocity.set_title(title, fontsize=10)
    ax_velocity.set_ylabel("velocity error (rad/s)")
    ax_angle.set_ylabel("angle error (rad)")
    ax_angle.set_xlabel("time (s)")
    for ax in (ax_velocity, ax_angle):
        ax.grid(alpha=0.3)
    ax_angle.legend(loc="upper right", fontsize=8, ncol=3)


def plot_errors(result, path: str | Path, title: str | None = None) -> Path:
    """Velocity and angle errors over time per degree of freedom (per body axis on the paper rig), as in Fig. 3; written as PNG.

    A ball joint's angle errors are the body-frame rotation vector's components, a hinge's ``q_d - q``.
    """
    plt = _pyplot()
    fig, (a, b) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    m = result.metrics
    _draw(a, b, result, title or f"{result.name}: mean error {m['mean_error']:.4f} rad, mean |v| {m['mean_effort']:.2f} V")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return Path(path)


def plot_scenarios(results: Sequence[tuple[str, Any]], path: str | Path) -> Path:
    """Fig. 3 (a)-(e): one column per scenario, velocity errors above angle errors, each panel on its own scale."""
    plt = _pyplot()
    n = len(results)
    fig, axes = plt.subplots(2, n, figsize=(3.6 * n, 6), sharex=True, squeeze=False)
    for col, (label, result) in enumerate(results):
        m = result.metrics
        _draw(axes[0, col], axes[1, col], result, f"({chr(97 + col)}) {label}\nmean error {m['mean_error']:.4f} rad")
        if col:
            axes[0, col].set_ylabel("")
            axes[1, col].set_ylabel("")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return Path(path)


def plot_joint_errors(runs: dict, path: str | Path, title: str = "") -> Path:
    """Per-joint position errors (rad) of several direct runs (``{label: DirectResult}``), one panel per run, as PNG."""
    plt = _pyplot()
    labels = list(runs)
    columns = 2
    rows = (len(labels) + columns - 1) // columns
    fig, axes = plt.subplots(rows, columns, figsize=(11, 2.6 * rows), sharex=True, squeeze=False)
    for ax, label in zip(axes.flat, labels):
        result = runs[label]
        for joint, column in zip(result.rig.joints, result.joint_errors.T):
            ax.plot(result.time, column, lw=1, label=f"{joint.name} ({joint.kind})")
        ax.set_title(label, fontsize=10)
        ax.set_ylabel("error (rad)")
        ax.grid(alpha=0.3)
        ax.legend(loc="upper right", fontsize=8)
    for ax in axes.flat[len(labels) :]:
        ax.set_visible(False)
    for ax in axes[-1]:
        ax.set_xlabel("time (s)")
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_outputs(result, path: str | Path, most: int = 12) -> Path:
    """Every recorded output over time, one panel per component (at most ``most`` lines a panel), as PNG:
    the figure of a loop that is not a musculoskeletal one."""
    plt = _pyplot()
    by_component: dict[str, list[str]] = {}
    for name in result.series:
        by_component.setdefault(name.partition(".")[0], []).append(name)
    n = len(by_component)
    fig, axes = plt.subplots(n, 1, figsize=(8, 2.4 * n + 0.6), sharex=True, squeeze=False)
    for ax, (component, names) in zip(axes[:, 0], by_component.items()):
        for name in names[:most]:
            ax.plot(result.time, result.series[name], lw=1, label=name.partition(".")[2])
        ax.set_title(component + ("" if len(names) <= most else f" (first {most} of {len(names)} outputs)"), fontsize=10)
        ax.grid(alpha=0.3)
        ax.legend(loc="upper right", fontsize=7, ncol=min(4, len(names[:most])))
    axes[-1, 0].set_xlabel("time (s)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return Path(path)

"""The friction study: mean error of the three loops over tendon friction and joint stiction, ``cosim study friction``.

A grid over ``mu_c`` and ``tau_s`` (``tau_c = 0.8 tau_s`` as in both of the paper's presets) run
through the sweep engine (:func:`cosim.studies.sweep.sweep`) on a rig, each point with the
smallest stable number of RK4 substeps; writes ``friction.csv``, ``friction.png`` and
``REPORT.md``.
"""

from __future__ import annotations

import itertools
from pathlib import Path

from plant.parameters import FRICTION_PRESETS

from .sweep import Point, sweep, write_sweep

__all__ = ["MU_C", "TAU_C_RATIO", "TAU_S", "friction_study"]

MU_C = (0.0, 0.1, 0.2, 0.3, 0.4, 0.5)
TAU_S = (0.005, 0.01, 0.02, 0.05, 0.08)  # includes both of the paper's presets (0.01 and 0.05)
TAU_C_RATIO = FRICTION_PRESETS["high"]["tau_c"] / FRICTION_PRESETS["high"]["tau_s"]  # 0.8 in both of the paper's presets


def friction_study(
    out: str | Path = "results/friction",
    scheduler: str | None = None,
    workers: int = 2,
    stop_time: float = 15.0,
    quick: bool = False,
    log=print,
    rig: str = "paper",
    tendon_friction: str = "loss",
    resume: bool = False,
) -> list[dict]:
    """Mean error of CFC, DSC and adaptive DSC over tendon friction ``mu_c`` and stiction ``tau_s`` on a rig.

    Every finished run goes to ``out/friction.jsonl`` as it completes; ``resume`` runs only the
    points that file does not hold yet.

    ``tau_c = 0.8 tau_s`` as in both of the paper's presets; ``tendon_friction`` is the reading of
    eq. 58 (``"loss"`` or ``"coulomb"``). Writes ``friction.csv``, ``friction.png`` and
    ``REPORT.md`` into ``out``.
    """
    from plant import load_rig

    from ..api import plant_overrides, tendon_friction_overrides

    reading = tendon_friction_overrides(tendon_friction)
    model = load_rig(rig).replace(tendon_friction=tendon_friction)
    mu_c, tau_s = (MU_C[::2], TAU_S[::2]) if quick else (MU_C, TAU_S)
    points: list[Point] = []
    for loop in ("cfc", "dsc", "adsc"):
        for m, t in itertools.product(mu_c, tau_s):
            values = {"mu_c": m, "tau_s": t, "tau_c": TAU_C_RATIO * t}
            # high stiction needs more RK4 substeps (docs/model.md section 1): the smallest stable count, at least the default 2
            substeps = max(2, model.replace(**values).min_substeps(1e-3))
            overrides = {**plant_overrides(values, model), "plant.substeps": substeps, **(reading if tendon_friction != "loss" else {})}
            points.append(Point(len(points), loop, "low", overrides, stop_time, "bank", str(rig)))
    out = Path(out)
    rows = sweep(points, None, scheduler, workers, log=log, journal=out / "friction.jsonl", resume=resume)
    out.mkdir(parents=True, exist_ok=True)
    write_sweep(rows, out)
    (out / "sweep.csv").rename(out / "friction.csv")
    (out / "sweep.json").rename(out / "friction.json")
    (out / "sweep.png").unlink()
    _plot_friction(rows, mu_c, tau_s, out / "friction.png")
    (out / "REPORT.md").write_text(_friction_report(rows, mu_c, tau_s, stop_time, tendon_friction))
    if log:
        log(f"wrote {out / 'REPORT.md'}, {out / 'friction.png'} and {out / 'friction.csv'}")
    return rows


def _value(row: dict, name: str) -> float:
    """A rig parameter's value in a row: ``plant.NAME``, or ``plant.NAME[1]`` where the rig has one per muscle or dof."""
    return row[f"plant.{name}"] if f"plant.{name}" in row else row[f"plant.{name}[1]"]


def _error(rows, loop, m, t) -> float:
    for r in rows:
        if r["loop"] == loop and _value(r, "mu_c") == m and _value(r, "tau_s") == t:
            return r["mean_error"]
    return float("nan")


def _plot_friction(rows, mu_c, tau_s, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    labels = {"cfc": "CFC", "dsc": "DSC", "adsc": "adaptive DSC"}
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.2), sharey=True)
    for ax, loop in zip(axes, labels):
        for t in tau_s:
            ax.plot(mu_c, [_error(rows, loop, m, t) for m in mu_c], marker="o", label=f"tau_s = {t:g} N m")
        for preset, marker in (("low", "*"), ("high", "X")):
            p = FRICTION_PRESETS[preset]
            if p["mu_c"] in mu_c and p["tau_s"] in tau_s:
                ax.plot([p["mu_c"]], [_error(rows, loop, p["mu_c"], p["tau_s"])], marker, color="k", ms=13, label=f"paper's {preset} preset")
        ax.set_yscale("log")
        ax.set_title(labels[loop])
        ax.set_xlabel("tendon friction mu_c")
        ax.grid(alpha=0.3, which="both")
    axes[0].set_ylabel("mean error (rad)")
    axes[-1].legend(fontsize=8, loc="lower right")
    fig.suptitle("Mean tracking error over the paper's trajectory, by tendon friction and joint stiction (tau_c = 0.8 tau_s)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _friction_report(rows, mu_c, tau_s, stop_time, tendon_friction: str = "loss") -> str:
    substeps = sorted({int(_value(r, "substeps")) for r in rows if "plant.substeps" in r})
    reading = {
        "loss": "tendon friction read as a constant loss (the link receives `(1 - mu_c) f`, eq. 58's loss reading, docs/model.md section 1)",
        "coulomb": "tendon friction read as Coulomb friction against the tendon's sliding (the link receives `f (1 + mu_c tanh(l_dot / l_dot_eps))`)",
    }[tendon_friction]
    lines = [
        "# Friction study" + ("" if tendon_friction == "loss" else ", the coulomb reading of eq. 58"),
        "",
        f"Mean position error (rad) over the paper's {stop_time:g} s trajectory, default gains, bank layout; `tau_c = 0.8 tau_s`; {reading}.",
        f"The plant takes the smallest stable number of RK4 substeps at each point ({', '.join(map(str, substeps))}).",
        "The paper's Section VI shows two points of this surface: `mu_c = 0, tau_s = 0.01` (low) and `mu_c = 0.4, tau_s = 0.05` (high).",
        "",
        "![friction study](friction.png)",
        "",
    ]
    for loop, label in (("cfc", "CFC"), ("dsc", "DSC"), ("adsc", "adaptive DSC")):
        lines += [f"## {label}", "", "| mu_c \\\\ tau_s (N m) | " + " | ".join(f"{t:g}" for t in tau_s) + " |", "| --- | " + " | ".join("---" for _ in tau_s) + " |"]
        lines += [f"| {m:g} | " + " | ".join(f"{_error(rows, loop, m, t):.4f}" for t in tau_s) + " |" for m in mu_c]
        lines.append("")
    failed = [r for r in rows if r["status"] != "ok"]
    if failed:
        lines += ["Failed runs:", ""] + [f"- run {r['run']} ({r['loop']}): {r['error']}" for r in failed] + [""]
    return "\n".join(lines)

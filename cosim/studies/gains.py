"""Gains for rigs nobody tuned: the paper rig's gains against each rig's derived defaults, and the check against the runs.

``cosim study gains [--out docs/gains] [--rig R ...]``: for every rig (default :data:`RIGS`: the
shipped rigs, the hard rigs of ``examples/rigs`` and two published models imported), every loop
and the friction presets none, low and high, a 15 s direct run with the paper rig's gains (the
classes' defaults, what every rig got before :func:`controllers.gains.rig_gains`) and one with
the rig's derived defaults; and :func:`controllers.stability.loop_stability` for the derived
ones. Writes ``gains.json``, ``gains.md`` (the table) and ``gains.png``. Runs on Dask.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[2]
#: The rigs of the study: shipped, hard (written to be), and published (imported first).
RIGS = ("paper", "arm", *(str(ROOT / "examples" / "rigs" / f"{name}.xml") for name in ("finger", "upright", "stiff", "ball_light")))
PUBLISHED = {"myofinger": ROOT / "tests" / "data" / "myosuite" / "finger" / "myofinger_v0.xml", "arm26": ROOT / "tests" / "data" / "mujoco" / "tendon_arm" / "arm26.xml"}
LOOPS = ("cfc", "dsc", "adsc")
FRICTIONS = ("none", "low", "high")

__all__ = ["RIGS", "gains_study", "run_case"]


def run_case(rig: str, loop: str, friction: str, which: str) -> dict:
    """One 15 s direct run (``which``: ``"paper"`` gains or ``"derived"``), or the check of the derived gains (``"check"``)."""
    from controllers.gains import AdaptiveGains, CFCGains, DSCGains, loop_defaults
    from controllers.stability import loop_stability
    from plant import load_rig

    from ..direct import run_direct

    model = load_rig(rig)
    row = {"rig": model.name, "loop": loop, "friction": friction, "which": which}
    if which == "check":
        result = loop_stability(loop, model, friction, **loop_defaults(loop, model)[0])
        return {**row, "kept": result.kept, "stable": result.stable, "lost_at": result.lost_at, "amplification": result.amplification, "radius": result.worst.radius, "verdict": result.reason()}
    paper: dict[str, dict[str, Any]] = {"cfc": {"cfc": CFCGains()}, "dsc": {"dsc": DSCGains()}, "adsc": {"dsc": DSCGains(), "adaptive": AdaptiveGains()}}
    gains = loop_defaults(loop, model)[0] if which == "derived" else paper[loop]
    metrics = run_direct(loop, friction, 15.0, rig=model, **gains).metrics()
    return {**row, **{k: metrics[k] for k in ("mean_error", "max_error", "diverged", "diverged_at", "saturated_fraction", "max_effort")}}


def gains_study(out: str | Path = "docs/gains", rigs=None, scheduler=None, workers: int = 2, log=print) -> dict:
    """Run the study (see the module) and write its files into ``out``; returns the rows."""
    from dask.distributed import Client, LocalCluster, as_completed

    from plant import load_rig

    from ..rig_import import import_rig

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    if rigs is None:
        rigs = list(RIGS)
        for name, source in PUBLISHED.items():
            target = out / "rigs" / f"{name}.xml"
            if not target.is_file():
                import_rig(source, target)
            rigs.append(str(target))
    cases = [(rig, loop, friction, which) for rig in rigs for loop in LOOPS for friction in FRICTIONS for which in ("paper", "derived", "check")]
    cluster = None if scheduler else LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None)
    rows = []
    with Client(scheduler or cluster) as client:
        futures = [client.submit(run_case, *case, pure=False) for case in cases]
        for k, future in enumerate(as_completed(futures), start=1):
            rows.append(future.result())
            if log and (k % 10 == 0 or k == len(cases)):
                log(f"gains study: {k}/{len(cases)} runs")
    if cluster is not None:
        cluster.close()
    order = {load_rig(rig).name: k for k, rig in enumerate(rigs)}
    rows.sort(key=lambda r: (order[r["rig"]], LOOPS.index(r["loop"]), FRICTIONS.index(r["friction"]), r["which"]))
    (out / "gains.json").write_text(json.dumps({"rows": rows}, indent=2) + "\n")
    (out / "gains.md").write_text(table(rows) + "\n")
    _plot(rows, out / "gains.png")
    return {"rows": rows}


def _cell(row: dict | None) -> str:
    if row is None:
        return "-"
    return f"lost at {row['diverged_at']:.1f} s" if row["diverged"] else f"{row['mean_error']:.3g}"


def table(rows: list[dict]) -> str:
    """Markdown: per rig, loop and friction the mean error (rad) with the paper rig's gains and the derived ones, and the check's verdict."""
    index = {(r["rig"], r["loop"], r["friction"], r["which"]): r for r in rows}
    lines = ["| rig | loop | friction | paper's gains | derived gains | check (derived) | check agrees |", "| --- | --- | --- | --- | --- | --- | --- |"]
    for rig in dict.fromkeys(r["rig"] for r in rows):
        for loop in LOOPS:
            for friction in FRICTIONS:
                paper, derived, check = (index.get((rig, loop, friction, w)) for w in ("paper", "derived", "check"))
                if derived is None or check is None:
                    continue
                verdict = "lost" if check["lost_at"] is not None else ("stable" if check["stable"] else f"marginal (x{check['amplification']:.3g})")
                agrees = "yes" if (check["lost_at"] is None) != derived["diverged"] else "NO"
                lines.append(f"| {rig} | {loop} | {friction} | {_cell(paper)} | {_cell(derived)} | {verdict} | {agrees} |")
    return "\n".join(lines)


def _plot(rows: list[dict], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    rigs = list(dict.fromkeys(r["rig"] for r in rows))
    fig, axes = plt.subplots(1, len(FRICTIONS), figsize=(15, 4.5), sharey=True, squeeze=False)
    axes = axes[0]
    for ax, friction in zip(axes, FRICTIONS):
        for k, (loop, colour) in enumerate(zip(LOOPS, ("tab:blue", "tab:orange", "tab:green"))):
            for which, hatch, shift in (("paper", "//", -0.14), ("derived", "", 0.0)):
                values = []
                for rig in rigs:
                    row = next((r for r in rows if (r["rig"], r["loop"], r["friction"], r["which"]) == (rig, loop, friction, which)), None)
                    values.append(np.nan if row is None else (10.0 if row["diverged"] else row["mean_error"]))
                x = np.arange(len(rigs)) + (k - 1) * 0.28 + shift
                ax.bar(x, values, width=0.13, color=colour, hatch=hatch, edgecolor="k", linewidth=0.3, label=f"{loop}, {which} gains" if friction == FRICTIONS[0] else None)
        ax.set_yscale("log")
        ax.set_xticks(np.arange(len(rigs)), rigs, rotation=30, ha="right")
        ax.set_title(f"friction: {friction}")
        ax.axhline(10.0, color="r", lw=0.8, ls=":")
    axes[0].set_ylabel("mean error (rad); 10 = lost")
    fig.legend(loc="upper center", ncol=6, fontsize=8)
    fig.tight_layout(rect=(0, 0, 1, 0.9))
    fig.savefig(path, dpi=110)
    plt.close(fig)

"""Gains tuned against a voltage-noise budget, and the fair comparison of the controllers: ``cosim tune``, ``cosim study fairness``.

A gain set is admissible at a budget when, with realistic sensor noise and two noise
seeds, every run is stable over the whole trajectory, its ``voltage_noise`` is within
the budget, its peak ``|v|`` is at most 12 V and it never saturates. Among the
admissible sets the tuner keeps the one with the lowest mean error (mean over the
seeds). The search: seeded log-uniform samples of the loop's gain space (the
defaults among them), then, per budget, rounds of local refinement around the best
admissible set; every candidate runs on Dask through the sweep engine.
"""

from __future__ import annotations

import json
import math
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Sequence

import numpy as np

__all__ = ["SPACES", "search", "tune", "fairness_study", "BUDGETS", "PEAK_LIMIT"]

BUDGETS = (0.05, 0.1, 0.2, 0.5, 1.0, 2.0)
PEAK_LIMIT = 12.0  # V
SEEDS = (1, 2)

#: The gains each loop's tuner varies, with their bounds (log scale; 0 lower bounds mean "off" is allowed).
SPACES: dict[str, dict[str, tuple[float, float]]] = {
    "cfc": {"cfc.P": (10.0, 400.0), "cfc.D": (3.0, 40.0), "muscles.kp": (0.1, 4.0), "muscles.ki": (0.5, 40.0), "cfc.T_omega": (0.001, 0.1), "muscles.T_f": (0.0005, 0.05)},
    "dsc": {"dsc.Lambda1": (2.0, 30.0), "dsc.K_d": (4.0, 60.0), "muscles.Lambda2": (5.0, 200.0), "muscles.Lambda3": (20.0, 800.0), "muscles.mu1": (0.002, 0.1), "muscles.mu2": (0.001, 0.05)},
    "adsc": {"adsc.Lambda1": (2.0, 30.0), "adsc.K_d": (4.0, 60.0), "muscles.Lambda2": (5.0, 200.0), "muscles.Lambda3": (20.0, 800.0), "muscles.mu1": (0.002, 0.1), "muscles.mu2": (0.001, 0.05), "adsc.r_dead": (0.005, 0.1)},
}


@dataclass
class Candidate:
    gains: dict
    runs: list  # metrics per seed (None for a failed run)

    def admissible(self, budget: float) -> bool:
        return all(
            m is not None and m["status"] == "ok" and math.isfinite(m["mean_error"]) and m["mean_error"] < 0.5
            and m["voltage_noise"] <= budget and m["max_effort"] <= PEAK_LIMIT
            for m in self.runs
        )

    @property
    def error(self) -> float:
        return float(np.mean([m["mean_error"] for m in self.runs])) if all(m and m["status"] == "ok" for m in self.runs) else math.inf

    @property
    def voltage_noise(self) -> float:
        return float(np.max([m["voltage_noise"] for m in self.runs])) if all(m and m["status"] == "ok" for m in self.runs) else math.inf


def _log_sample(rng, bounds):
    lo, hi = bounds
    return float(math.exp(rng.uniform(math.log(lo), math.log(hi))))


def search(
    evaluate: Callable[[list[dict]], list[list[dict]]],
    space: dict[str, tuple[float, float]],
    budgets: Sequence[float],
    start: dict,
    samples: int = 24,
    rounds: int = 2,
    per_round: int = 6,
    seed: int = 0,
) -> tuple[dict[float, Candidate | None], list[Candidate]]:
    """Best admissible candidate per budget, and every candidate tried.

    ``evaluate`` takes gain sets and returns, for each, its metrics per noise seed.
    """
    rng = np.random.default_rng(seed)
    pool = [dict(start)] + [{k: _log_sample(rng, b) for k, b in space.items()} for _ in range(samples)]
    tried = [Candidate(g, r) for g, r in zip(pool, evaluate(pool))]

    def best(budget):
        ok = [c for c in tried if c.admissible(budget)]
        return min(ok, key=lambda c: c.error) if ok else None

    scale = 0.5  # log-width of the local moves, halved every round
    for _ in range(rounds):
        moves = []
        for budget in budgets:
            centre = best(budget)
            if centre is None:
                continue
            for _ in range(per_round):
                moves.append({k: float(np.clip(v * math.exp(rng.normal(0.0, scale)), *space[k])) if k in space else v for k, v in centre.gains.items()})
        if moves:
            tried += [Candidate(g, r) for g, r in zip(moves, evaluate(moves))]
        scale /= 2
    return {b: best(b) for b in budgets}, tried


def _dask_evaluator(loop: str, friction: str, stop_time: float, client, log, rig: str = "paper") -> Callable:
    from .sweep import Point, sweep

    def evaluate(gain_sets: list[dict]) -> list[list[dict]]:
        points = []
        for gains in gain_sets:
            for s in SEEDS:
                noise = {"plant.noise_force": 0.1, "plant.noise_omega": 0.005, "plant.noise_orientation": 0.001, "plant.noise_spindle": 0.05, "plant.noise_seed": s}
                points.append(Point(len(points), loop, friction, {**gains, **noise}, stop_time, "bank", str(rig)))
        rows = sweep(points, None, log=log, client=client)
        return [rows[k : k + len(SEEDS)] for k in range(0, len(rows), len(SEEDS))]

    return evaluate


def _defaults(loop: str) -> dict:
    from controllers.gains import AdaptiveGains, CFCGains, DSCGains

    central = {"cfc": CFCGains(), "dsc": DSCGains(), "adsc": DSCGains()}[loop]
    extra = AdaptiveGains() if loop == "adsc" else None
    out = {}
    for name in SPACES[loop]:
        component, _, gain = name.partition(".")
        source = extra if (extra is not None and hasattr(extra, gain)) else central
        default = getattr(source, gain)
        out[name] = default if default > 0 else SPACES[loop][name][0]
    return out


def tune(loop: str, friction: str, budget: float, out: str | Path | None = None, scheduler=None, workers: int = 2, stop_time: float = 15.0, samples: int = 24, rounds: int = 2, log=print, rig: str = "paper") -> dict:
    """The best admissible gains of ``loop`` on ``rig`` at one voltage-noise budget (V); writes ``tune_runs.json`` and ``best_gains.json``."""
    from plant import load_rig

    from .sweep import _client

    load_rig(rig)  # a bad rig file: its error, before the cluster starts
    client, cluster = _client(scheduler, workers)
    try:
        best, tried = search(_dask_evaluator(loop, friction, stop_time, client, log, rig), SPACES[loop], [budget], _defaults(loop), samples, rounds)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    result = best[budget]
    if out is not None:
        out = Path(out)
        out.mkdir(parents=True, exist_ok=True)
        (out / "tune_runs.json").write_text(json.dumps([{"gains": c.gains, "runs": c.runs} for c in tried], indent=1) + "\n")
        (out / "best_gains.json").write_text(json.dumps(result.gains if result else {}, indent=2) + "\n")
    return {"budget": budget, "gains": result.gains if result else None, "mean_error": result.error if result else None, "voltage_noise": result.voltage_noise if result else None}


def fairness_study(out: str | Path = "docs/fairness", quick: bool = False, scheduler=None, workers: int = 2, log=print, rig: str = "paper") -> dict:
    """Best error at each budget for CFC, DSC (low friction) and DSC, adaptive DSC (high friction) on ``rig``; figure, table, JSON, report."""
    from plant import load_rig

    from .sweep import _client

    load_rig(rig)

    stop_time, samples, rounds, per_round = (2.0, 4, 1, 2) if quick else (15.0, 24, 2, 6)
    budgets = BUDGETS[1::2] if quick else BUDGETS
    start = time.perf_counter()
    study = {"low": {}, "high": {}}
    client, cluster = _client(scheduler, workers)
    try:
        for friction, loops in (("low", ("cfc", "dsc")), ("high", ("dsc", "adsc"))):
            for loop in loops:
                best, _ = search(_dask_evaluator(loop, friction, stop_time, client, None, rig), SPACES[loop], budgets, _defaults(loop), samples, rounds, per_round)
                study[friction][loop] = [
                    {"budget": b, "mean_error": c.error if c else None, "voltage_noise": c.voltage_noise if c else None, "gains": c.gains if c else None} for b, c in best.items()
                ]
                if log:
                    log(f"{friction} friction, {loop}: " + ", ".join(f"{b:g} V: {c.error:.4f}" if c else f"{b:g} V: none" for b, c in best.items()))
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    study["ratios"] = {
        "dsc_over_cfc_low": [_ratio(study["low"]["dsc"][k], study["low"]["cfc"][k]) for k in range(len(budgets))],
        "adsc_over_dsc_high": [_ratio(study["high"]["adsc"][k], study["high"]["dsc"][k]) for k in range(len(budgets))],
        "budgets": list(budgets),
    }
    study["wall_time_s"] = time.perf_counter() - start
    study["quick"] = quick
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "fairness.json").write_text(json.dumps(study, indent=2) + "\n")
    _plot(study, out / "fairness.png")
    (out / "REPORT.md").write_text(_report(study, stop_time))
    return study


def _ratio(a, b):
    return a["mean_error"] / b["mean_error"] if a["mean_error"] and b["mean_error"] else None


def _plot(study, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 5))
    styles = {("low", "cfc"): "o-", ("low", "dsc"): "s-", ("high", "dsc"): "s--", ("high", "adsc"): "^--"}
    for (friction, loop), style in styles.items():
        rows = [r for r in study[friction][loop] if r["mean_error"] is not None]
        ax.plot([r["voltage_noise"] for r in rows], [r["mean_error"] for r in rows], style, label=f"{loop.upper()} ({friction} friction)")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("voltage noise: rms step-to-step change of v (V)")
    ax.set_ylabel("mean error (rad), best admissible gains")
    ax.grid(alpha=0.3, which="both")
    ax.legend()
    ax.set_title("Each controller at its best under sensor noise, by voltage-noise budget")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _report(study, stop_time) -> str:
    budgets = study["ratios"]["budgets"]
    lines = [
        "# A fair comparison under sensor noise",
        "",
        f"Realistic sensor noise (forces 0.1 N, body rate 0.005 rad/s, orientation 0.001 rad, spindle rate 0.05 rad/s), two noise seeds, {stop_time:g} s runs.",
        f"A gain set is admissible at a budget when both runs are stable, their voltage noise is within the budget and their peak |v| is at most {PEAK_LIMIT:g} V.",
        f"Wall time {study['wall_time_s']:.0f} s on this machine (Dask, two workers).",
        "",
        "![fairness](fairness.png)",
        "",
        "| budget (V) | CFC low | DSC low | DSC / CFC | DSC high | adaptive DSC high | adaptive / DSC |",
        "| --- | --- | --- | --- | --- | --- | --- |",
    ]

    def e(r):
        return f"{r['mean_error']:.4f}" if r["mean_error"] is not None else "none"

    def q(x):
        return f"{x:.2f}" if x is not None else "-"

    for k, b in enumerate(budgets):
        lines.append(
            f"| {b:g} | {e(study['low']['cfc'][k])} | {e(study['low']['dsc'][k])} | {q(study['ratios']['dsc_over_cfc_low'][k])} | "
            f"{e(study['high']['dsc'][k])} | {e(study['high']['adsc'][k])} | {q(study['ratios']['adsc_over_dsc_high'][k])} |"
        )
    return "\n".join(lines) + "\n"

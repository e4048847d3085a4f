"""The fair comparison of the controllers under sensor noise, by voltage-noise budget: ``cosim study fairness``.

CFC and DSC at low friction, DSC and the adaptive DSC at high friction, each at its best gains
within each budget, found by the search of :mod:`cosim.studies.tune` (one protocol for every
controller: the same spaces' construction, trials, noise seeds and admissibility).

- **Convergence**: two independent searches (sampler seeds) per controller and preset; pairs
  whose searches still disagree get more trials; the report compares their held-out bests at
  every budget, plots best-so-far against trials, and runs sets found by other searches
  (:data:`REFERENCES`) on the same seeds.
"""

from __future__ import annotations

import json
import math
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from .tune import BUDGETS, HELD_OUT_SEEDS, PEAK_LIMIT, SPACES, TRAIN_SEEDS, UNSTABLE, Search, admissible, default_trial, evaluate_all, finished, journal_storage, on_bound

__all__ = ["EXTEND", "PAIRS", "REFERENCES", "fairness_study", "reference_results", "reference_runs", "training_agreement", "write_report"]


#: Gain sets found by other searches, run on the study's seeds beside it (:func:`reference_results`):
#: a converged study finds sets at least as good. The independent search quoted in issue 15 (CFC at
#: low friction, DSC at high friction) and the first study's DSC sets at low friction (commit
#: f4ef331, a random search with local moves over narrow spaces, at 0.1, 0.2, 0.5 and 1 V).
REFERENCES: tuple[tuple[str, str, str, dict[str, float]], ...] = (
    ("issue 15's CFC set", "low", "cfc", {"cfc.P": 1600.0, "cfc.D": 57.0, "muscles.kp": 2.0, "muscles.ki": 20.0}),
    ("issue 15's DSC set", "high", "dsc", {"dsc.Lambda1": 56.57, "dsc.K_d": 226.28, "muscles.Lambda2": 3.125, "muscles.Lambda3": 200.0, "muscles.mu1": 0.32, "muscles.mu2": 0.16}),
    ("first study's DSC set, 0.1 V", "low", "dsc", {"dsc.Lambda1": 25.37, "dsc.K_d": 38.21, "muscles.Lambda2": 13.30, "muscles.Lambda3": 104.4, "muscles.mu1": 0.02794, "muscles.mu2": 0.03614}),
    ("first study's DSC set, 0.2 V", "low", "dsc", {"dsc.Lambda1": 15.45, "dsc.K_d": 60.0, "muscles.Lambda2": 19.23, "muscles.Lambda3": 210.0, "muscles.mu1": 0.01401, "muscles.mu2": 0.01392}),
    ("first study's DSC set, 0.5 V", "low", "dsc", {"dsc.Lambda1": 29.25, "dsc.K_d": 54.98, "muscles.Lambda2": 8.996, "muscles.Lambda3": 104.6, "muscles.mu1": 0.01163, "muscles.mu2": 0.008611}),
    ("first study's DSC set, 1 V", "low", "dsc", {"dsc.Lambda1": 30.0, "dsc.K_d": 60.0, "muscles.Lambda2": 18.24, "muscles.Lambda3": 171.3, "muscles.mu1": 0.01196, "muscles.mu2": 0.007684}),
)


#: Trials added at a time to a pair whose two searches disagree, in :func:`fairness_study`.
EXTEND = 40
#: The fair comparison's controller and preset pairs: CFC and DSC at low friction, DSC and the adaptive DSC at high.
PAIRS = (("low", "cfc"), ("low", "dsc"), ("high", "dsc"), ("high", "adsc"))


def _search_until(searches: dict, n_trials: int, batch: int, stop_time: float, client, rig: str, log=None, deadline: float | None = None) -> bool:
    """Ask-and-tell rounds over every search at once until each has ``n_trials`` trials (resumes where a journal left off).

    Stops between rounds once ``time.perf_counter()`` passes ``deadline``; returns whether every search got its trials.
    """
    start = time.perf_counter()
    while True:
        asked = {key: s.ask(min(batch, n_trials - s.done)) for key, s in searches.items() if s.done < n_trials}
        if not asked:
            return True
        if deadline is not None and time.perf_counter() > deadline:
            return False
        owners = [(key, trial) for key, trials in asked.items() for trial in trials]
        requests = [(key[1], key[0], trial.params, TRAIN_SEEDS) for key, trial in owners]  # key: (friction, loop, seed)
        for (key, trial), runs in zip(owners, evaluate_all(requests, stop_time, client, rig)):
            searches[key].tell(trial, [finished(r) for r in runs])
        if log:
            log(", ".join(f"{f} {l} {seed}: {s.done}" for (f, l, seed), s in searches.items()) + f" trials, {time.perf_counter() - start:.0f} s")


def training_agreement(searches: dict, pair: tuple[str, str], budgets: Sequence[float], tolerance: float = 1.2) -> bool:
    """Whether the two searches of ``pair`` agree at every budget on their best training error (within ``tolerance`` x), or both find nothing."""
    for b in budgets:
        errors = [found[1]["error"] for found in (searches[(*pair, seed)].best(b) for seed in (0, 1)) if found]
        if len(errors) == 1 or (len(errors) == 2 and max(errors) / min(errors) > tolerance):
            return False
    return True


def reference_runs(references: Sequence[tuple[str, str, str, dict]], stop_time: float, client, rig: str = "paper") -> list[list[dict]]:
    """Run each reference set (label, friction, loop, gains) on the training and then the held-out seeds."""
    return evaluate_all([(loop, friction, gains, (*TRAIN_SEEDS, *HELD_OUT_SEEDS)) for _, friction, loop, gains in references], stop_time, client, rig)


def reference_results(study: dict, references: Sequence[tuple[str, str, str, dict]], runs: list[list[dict]]) -> list[dict]:
    """Compare each reference set's runs (:func:`reference_runs`) with ``study``'s best.

    A set counts at the smallest budget where it is admissible on every seed; ``ratio`` is the
    study's held-out best there over the set's held-out mean error (below 1: the study found better).
    """
    out = []
    for (label, friction, loop, gains), rows in zip(references, runs):
        kept = [finished(r) for r in rows]
        done = [r for r in kept if r is not None]  # every run, where the set is admissible
        held = done[len(TRAIN_SEEDS) :]
        entry: dict[str, Any] = {"label": label, "friction": friction, "loop": loop, "gains": gains, "budget": None, "mean_error": None, "study_best": None, "ratio": None}
        fits = [b for b in study["budgets"] if admissible(kept, b)]
        if fits:
            errors = [r["mean_error"] for r in held]
            best = study["best"][f"{friction}-{loop}"][study["budgets"].index(fits[0])]["best"]
            entry.update(
                budget=fits[0], mean_error=float(np.mean(errors)), min_error=float(np.min(errors)), max_error=float(np.max(errors)), voltage_noise=float(max(r["voltage_noise"] for r in done))
            )
            if best is not None:
                entry.update(study_best=best["mean_error"], ratio=best["mean_error"] / entry["mean_error"])
        out.append(entry)
    return out


def fairness_study(
    out: str | Path = "docs/fairness",
    quick: bool = False,
    scheduler=None,
    workers: int = 2,
    log=print,
    rig: str = "paper",
    trials: int | None = None,
    max_trials: int | None = None,
    minutes: float | None = None,
    references: Sequence[tuple[str, str, str, dict]] = REFERENCES,
) -> dict:
    """Each controller at its best under noise, by budget: CFC, DSC (low friction) and DSC, adaptive DSC (high friction).

    Two independent searches per pair (sampler seeds 0 and 1), ``trials`` each (default 300;
    ``quick``: 8 trials of 2 s runs at three budgets), resumable from ``out/fairness.journal``.
    Then, up to ``max_trials`` per search, the pairs whose two searches still disagree on their
    training bests (:func:`training_agreement`) get :data:`EXTEND` more trials at a time. The
    search stops between rounds after ``minutes`` (no limit by default). Then held-out selection,
    and the ``references`` (default :data:`REFERENCES`; ``quick``: the first) on the same seeds.
    Writes ``fairness.json``, ``fairness.png``, ``convergence.png`` and ``REPORT.md`` into ``out``.
    """
    from plant import load_rig

    from .sweep import _client

    load_rig(rig)
    stop_time, n_trials, batch = (2.0, 8, 4) if quick else (15.0, trials or 300, 4)
    max_trials = max(n_trials, max_trials or n_trials)
    budgets = BUDGETS[1::2] if quick else BUDGETS
    out = Path(out)
    storage = journal_storage(out / "fairness.journal")
    searches = {
        (f, l, seed): Search(f"{f}-{l}-seed{seed}-{stop_time:g}s", SPACES[l], storage, seed, default_trial(l, rig), startup=min(20, n_trials // 2), budgets=budgets)
        for f, l in PAIRS
        for seed in (0, 1)
    }
    for (f, l, seed), search in searches.items():
        if search.inherited and log:
            log(f"{f} {l} search {seed}: {search.done} trials taken over from {search.inherited}")
    start = time.perf_counter()
    deadline = start + 60.0 * minutes if minutes else None
    client, cluster = _client(scheduler, workers)
    try:
        stopped = "trials" if _search_until(searches, n_trials, batch, stop_time, client, rig, log, deadline) else "time limit"
        while stopped == "trials":
            open_pairs = [p for p in PAIRS if not training_agreement(searches, p, budgets) and min(searches[(*p, seed)].done for seed in (0, 1)) < max_trials]
            if not open_pairs:
                stopped = "agreement" if all(training_agreement(searches, p, budgets) for p in PAIRS) else "max trials"
                break
            more = {k: s for k, s in searches.items() if k[:2] in open_pairs}
            target = min(max_trials, max(s.done for s in more.values()) + EXTEND)
            if log:
                log(f"searches still apart on training: {', '.join(LABELS[p] for p in open_pairs)}; to {target} trials")
            if not _search_until(more, target, batch, stop_time, client, rig, log, deadline):
                stopped = "time limit"
        search_time = time.perf_counter() - start
        picks = {key: {b: s.candidates(b, 2) for b in budgets} for key, s in searches.items()}
        unique: dict[tuple[str, str, str], dict] = {}
        for (friction, loop, _seed), by_budget in picks.items():
            for gains in (g for gs in by_budget.values() for g in gs):
                unique.setdefault((friction, loop, json.dumps(gains, sort_keys=True)), gains)
        keys = list(unique)
        held = dict(zip(keys, evaluate_all([(k[1], k[0], unique[k], HELD_OUT_SEEDS) for k in keys], stop_time, client, rig)))  # k: (friction, loop, gains)
        references = () if str(rig) != "paper" else (references[:1] if quick else references)  # sets tuned on the paper rig
        known = reference_runs(references, stop_time, client, rig)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    study: dict[str, Any] = {
        "budgets": list(budgets),
        "trials_per_search": n_trials,
        "max_trials": max_trials,
        "search_stopped": stopped,
        "training_agreement": {f"{f}-{l}": training_agreement(searches, (f, l), budgets) for f, l in PAIRS},
        "train_seeds": list(TRAIN_SEEDS),
        "held_out_seeds": list(HELD_OUT_SEEDS),
        "stop_time": stop_time,
        "quick": quick,
        "searches": {},
        "best": {},
    }
    for (friction, loop, seed), search in searches.items():
        entry: dict[str, Any] = {
            "trials": search.done,
            "inherited": search.inherited,
            "inherited_trials": search.inherited_trials,
            "points": [],
            "convergence": {f"{b:g}": search.best_so_far(b) for b in budgets},
        }
        for b in budgets:
            chosen = None
            failed = []
            for gains in picks[friction, loop, seed][b]:
                kept = [finished(r) for r in held[friction, loop, json.dumps(gains, sort_keys=True)]]
                if admissible(kept, b):
                    runs = [r for r in kept if r is not None]  # all of them: the set is admissible
                    errors = [r["mean_error"] for r in runs]
                    chosen = {
                        "budget": b,
                        "gains": gains,
                        "mean_error": float(np.mean(errors)),
                        "min_error": float(np.min(errors)),
                        "max_error": float(np.max(errors)),
                        "voltage_noise": float(max(r["voltage_noise"] for r in runs)),
                        "peak": float(max(r["max_effort"] for r in runs)),
                        "on_bound": on_bound(gains, SPACES[loop]),
                    }
                    break
                failed.append(gains)
            entry["points"].append(chosen or {"budget": b, "gains": None, "mean_error": None, "failed_held_out": failed})
        study["searches"][f"{friction}-{loop}-{seed}"] = entry
    for friction, loop in PAIRS:
        rows = []
        for k, b in enumerate(budgets):
            a, c = (study["searches"][f"{friction}-{loop}-{seed}"]["points"][k] for seed in (0, 1))
            found = [p for p in (a, c) if p["mean_error"] is not None]
            best = min(found, key=lambda p: p["mean_error"]) if found else None
            agree = None
            if len(found) == 2:
                agree = max(a["mean_error"], c["mean_error"]) / min(a["mean_error"], c["mean_error"]) <= 1.2
            rows.append({"budget": b, "best": best, "errors": [a["mean_error"], c["mean_error"]], "agree": agree})
        study["best"][f"{friction}-{loop}"] = rows
    study["references"] = reference_results(study, references, known)
    study["wall_time_s"] = time.perf_counter() - start
    study["search_time_s"] = search_time
    write_report(study, out)
    if log:
        log(f"wrote {out / 'REPORT.md'}, {out / 'fairness.json'}, {out / 'fairness.png'} and {out / 'convergence.png'}")
    return study


def write_report(study: dict, out: str | Path) -> None:
    """Write a fairness study's ``fairness.json``, ``fairness.png``, ``convergence.png`` and ``REPORT.md`` into ``out``."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "fairness.json").write_text(json.dumps(study, indent=1) + "\n")
    _plot(study, out / "fairness.png")
    _plot_convergence(study, out / "convergence.png")
    (out / "REPORT.md").write_text(_report(study))


LABELS = {("low", "cfc"): "CFC, low friction", ("low", "dsc"): "DSC, low friction", ("high", "dsc"): "DSC, high friction", ("high", "adsc"): "adaptive DSC, high friction"}


def _plot(study, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7.5, 5))
    styles = {("low", "cfc"): "o-", ("low", "dsc"): "s-", ("high", "dsc"): "s--", ("high", "adsc"): "^--"}
    for (friction, loop), style in styles.items():
        rows = [r for r in study["best"][f"{friction}-{loop}"] if r["best"] is not None]
        x = [r["budget"] for r in rows]
        y = np.array([r["best"]["mean_error"] for r in rows])
        spread = np.array([[r["best"]["mean_error"] - r["best"]["min_error"], r["best"]["max_error"] - r["best"]["mean_error"]] for r in rows]).T.reshape(2, -1)
        ax.errorbar(x, y, yerr=spread, fmt=style, capsize=3, label=LABELS[friction, loop])
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("voltage-noise budget (V)")
    ax.set_ylabel("mean error (rad), held-out seeds (bars: min-max)")
    ax.grid(alpha=0.3, which="both")
    ax.legend()
    ax.set_title("Each controller at its best under sensor noise, by budget")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _plot_convergence(study, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    budgets = study["budgets"]
    shown = [b for b in budgets if b in (0.1, 1.0)] or budgets[:2]
    fig, axes = plt.subplots(1, len(PAIRS), figsize=(4.2 * len(PAIRS), 3.8), squeeze=False)
    for ax, (friction, loop) in zip(axes[0], PAIRS):
        for b, colour in zip(shown, ("tab:blue", "tab:orange")):
            for seed, dash in ((0, "-"), (1, "--")):
                curve = study["searches"][f"{friction}-{loop}-{seed}"]["convergence"][f"{b:g}"]
                n = [c[0] for c in curve if math.isfinite(c[1])]
                e = [c[1] for c in curve if math.isfinite(c[1])]
                ax.plot(n, e, dash, color=colour, label=f"{b:g} V, search {seed}")
        taken = {study["searches"][f"{friction}-{loop}-{seed}"].get("inherited_trials", 0) for seed in (0, 1)} - {0}
        for n0 in taken:  # trials taken over from an earlier study (other objectives or a narrower space)
            ax.axvline(n0, color="grey", linestyle=":", linewidth=1)
        ax.set_yscale("log")
        ax.set_xlabel("trials")
        ax.set_title(LABELS[friction, loop], fontsize=10)
        ax.grid(alpha=0.3, which="both")
    axes[0, 0].set_ylabel("best training error so far (rad)")
    axes[0, -1].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _report(study) -> str:
    budgets = study["budgets"]
    lines = [
        "# A fair comparison under sensor noise",
        "",
        f"Realistic sensor noise (forces 0.1 N, body rate 0.005 rad/s, orientation 0.001 rad, spindle rate 0.05 rad/s), {study['stop_time']:g} s runs, bank layout.",
        f"Two independent Optuna searches (multi-objective TPE on log10 error and log10 voltage noise, sampler seeds 0 and 1) per controller and preset, trained on the noise seeds "
        f"{', '.join(map(str, study['train_seeds']))}; every reported point is evaluated on the held-out seeds {', '.join(map(str, study['held_out_seeds']))} (mean, and min-max in brackets).",
        f"A gain set is admissible at a budget when every run is stable (mean error < {UNSTABLE:g} rad), its voltage noise is within the budget and its peak |v| is at most {PEAK_LIMIT:g} V, on the training and on the held-out seeds.",
        f"Wall time {study['wall_time_s']:.0f} s on this machine (Dask, two workers), {study['search_time_s']:.0f} s of it searching.",
        f"Each search ran at least {study['trials_per_search']} trials; a pair whose two searches still disagreed on their training bests got {EXTEND} more at a time, up to {study['max_trials']}; the search ended by: {study['search_stopped']}. Trials per search: "
        + ", ".join(f"{LABELS[f, l]} {' / '.join(str(study['searches'][f'{f}-{l}-{seed}']['trials']) for seed in (0, 1))}" for f, l in PAIRS)
        + ".",
        "",
        "![fairness](fairness.png)",
        "",
        "| budget (V) | CFC low | DSC low | DSC / CFC | DSC high | adaptive DSC high | adaptive / DSC |",
        "| --- | --- | --- | --- | --- | --- | --- |",
    ]

    def cell(row):
        b = row["best"]
        if b is None:
            return "none"
        flag = " (on a bound: " + ", ".join(b["on_bound"]) + ")" if b["on_bound"] else ""
        return f"{b['mean_error']:.5f} [{b['min_error']:.5f}-{b['max_error']:.5f}]{flag}"

    def ratio(a, b):
        return f"{a['best']['mean_error'] / b['best']['mean_error']:.2f}" if a["best"] and b["best"] else "-"

    best = study["best"]
    for k, b in enumerate(budgets):
        lc, ld, hd, ha = best["low-cfc"][k], best["low-dsc"][k], best["high-dsc"][k], best["high-adsc"][k]
        lines.append(f"| {b:g} | {cell(lc)} | {cell(ld)} | {ratio(ld, lc)} | {cell(hd)} | {cell(ha)} | {ratio(ha, hd)} |")
    lines += ["", "## Do the two searches agree?", "", "Held-out mean error of the best admissible set of each search (search 0 / search 1), and whether they agree within 20 %:", ""]
    lines += ["| budget (V) | " + " | ".join(LABELS[p] for p in PAIRS) + " |", "| --- |" + " --- |" * len(PAIRS)]

    def pair(row):
        e = row["errors"]
        text = " / ".join(f"{x:.5f}" if x is not None else "none" for x in e)
        return text + ("" if row["agree"] is None else (" (agree)" if row["agree"] else " (**differ**)"))

    for k, b in enumerate(budgets):
        lines.append(f"| {b:g} | " + " | ".join(pair(best[f"{f}-{l}"][k]) for f, l in PAIRS) + " |")
    if study.get("references"):
        lines += [
            "",
            "## Sets found by other searches, on the same seeds",
            "",
            "Each set counts at the smallest budget where it is admissible on all six seeds; the last column is the study's held-out best there over the set's held-out mean (below 1: the study found better).",
            "",
            "| set | pair | budget (V) | held-out mean error (rad) | voltage noise (V) | study's best (rad) | study / set |",
            "| --- | --- | --- | --- | --- | --- | --- |",
        ]
        for r in study["references"]:
            if r["budget"] is None:
                lines.append(f"| {r['label']} | {LABELS[r['friction'], r['loop']]} | none admissible | - | - | - | - |")
                continue
            ratio_text = f"{r['ratio']:.2f}" if r["ratio"] is not None else "-"
            best_text = f"{r['study_best']:.5f}" if r["study_best"] is not None else "none"
            lines.append(
                f"| {r['label']} | {LABELS[r['friction'], r['loop']]} | {r['budget']:g} | {r['mean_error']:.5f} [{r['min_error']:.5f}-{r['max_error']:.5f}] | {r['voltage_noise']:.3f} | {best_text} | {ratio_text} |"
            )
    lines += ["", "![convergence](convergence.png)", ""]
    taken = sorted({e.get("inherited_trials", 0) for e in study["searches"].values()} - {0})
    if taken:
        lines += [
            f"Dotted lines: the first {' or '.join(map(str, taken))} trials of a search were taken over from an earlier study of the same pair (other objectives or a narrower space), their objectives recomputed from the runs they kept.",
            "",
        ]
    lines += ["## The chosen gains", ""]
    for f, l in PAIRS:
        lines.append(
            f"- {LABELS[f, l]}: "
            + "; ".join(f"{r['budget']:g} V: " + (", ".join(f"{k.partition('.')[2]} {v:.4g}" for k, v in r["best"]["gains"].items()) if r["best"] else "none") for r in best[f"{f}-{l}"])
        )
    return "\n".join(lines) + "\n"

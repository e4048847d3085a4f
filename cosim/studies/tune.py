"""Gains tuned against a voltage-noise budget under sensor noise: ``cosim tune``, and the search the fair comparison runs (:mod:`cosim.studies.fairness`).

Every gain set runs with realistic sensor noise (:meth:`plant.faults.SensorNoise.realistic`).

- **The search** is Optuna's multi-objective TPE sampler (``multivariate``, constraints): one
  search per controller and friction preset minimises the mean error and the voltage noise
  together (:func:`objectives`: each the worst over the *training* noise seeds, in log10, the
  voltage noise floored at the smallest budget) under the constraints peak ``|v|`` <= 12 V, a
  stable run (mean error < 0.5 rad) and voltage noise within the largest budget
  (:func:`constraints`); a failed run fails its trial. One search returns the whole front, so
  every budget is answered from it: a search per budget would cost the trials once per budget.
  Gains and filter constants are sampled in log scale over wide spaces (:data:`SPACES`). Trials
  run on Dask through the sweep engine in ask-and-tell batches, and the study lives in an Optuna
  journal file, so an interrupted study resumes.
- **Held-out selection**: at each budget the candidates are the best trials whose training
  voltage noise is within it; each is evaluated on the *held-out* seeds, and the reported set is
  the best one admissible there too (every held-out run stable, within the budget, peak <= 12 V).
  The reported error is the mean over the held-out seeds, with their min-max.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    import optuna

__all__ = [
    "BUDGETS",
    "HELD_OUT_SEEDS",
    "NO_BUDGET",
    "PEAK_LIMIT",
    "SPACES",
    "TRAIN_SEEDS",
    "UNSTABLE",
    "Search",
    "constraints",
    "default_trial",
    "describe_tune",
    "evaluate_all",
    "finished",
    "journal_storage",
    "objectives",
    "on_bound",
    "run_summary",
    "screen",
    "space_tag",
    "tune",
]

BUDGETS = (0.05, 0.1, 0.2, 0.5, 1.0, 2.0)
PEAK_LIMIT = 12.0  # V
UNSTABLE = 0.5  # rad: a mean error above this is not tracking
TRAIN_SEEDS = (1, 2)
HELD_OUT_SEEDS = (11, 12, 13, 14)
#: Fraction of a gain's log range next to either bound where a reported best counts as on the bound.
BOUND_MARGIN = 0.05

#: The gains each loop's search varies, with their bounds (all sampled in log scale).
SPACES: dict[str, dict[str, tuple[float, float]]] = {
    "cfc": {"cfc.P": (1.0, 1e5), "cfc.D": (0.3, 1e3), "muscles.kp": (0.01, 100.0), "muscles.ki": (0.01, 1e3), "cfc.T_omega": (1e-4, 1.0), "muscles.T_f": (1e-5, 0.5)},
    "dsc": {"dsc.Lambda1": (0.3, 1e3), "dsc.K_d": (0.3, 1e4), "muscles.Lambda2": (0.05, 1e4), "muscles.Lambda3": (0.5, 1e4), "muscles.mu1": (1e-4, 10.0), "muscles.mu2": (1e-4, 10.0)},
    # K_d down to 1e-3 and r_dead down to 1e-7: the 200-trial study's bests sat on the earlier bounds 0.3 and 1e-4.
    "adsc": {
        "adsc.Lambda1": (0.3, 1e3),
        "adsc.K_d": (1e-3, 1e4),
        "muscles.Lambda2": (0.05, 1e4),
        "muscles.Lambda3": (0.5, 1e4),
        "muscles.mu1": (1e-4, 10.0),
        "muscles.mu2": (1e-4, 10.0),
        "adsc.r_dead": (1e-7, 1.0),
    },
}


def finished(row: dict) -> dict | None:
    """A sweep row of a run that finished (kept its trajectory or lost it: status ok or diverged), or None for a failed one."""
    return row if row["status"] in ("ok", "diverged") else None


def run_summary(runs: Sequence[dict | None]) -> dict:
    """Worst-case training objectives of one gain set's runs (one per seed); a run that lost its trajectory finished (``lost``)."""
    done = [m for m in runs if m is not None and m.get("status") in ("ok", "diverged") and math.isfinite(m["mean_error"])]
    if len(done) < len(runs):
        return {"ok": False}
    return {
        "ok": True,
        "lost": any(m["status"] == "diverged" for m in done),
        "error": float(np.max([m["mean_error"] for m in done])),
        "mean_error": float(np.mean([m["mean_error"] for m in done])),
        "voltage_noise": float(np.max([m["voltage_noise"] for m in done])),
        "peak": float(np.max([m["max_effort"] for m in done])),
    }


def _admits(summary: dict, budget: float, peak: float = PEAK_LIMIT) -> bool:
    """A summary (:func:`run_summary`) of runs that all finished, kept their trajectory, are stable, within the voltage-noise budget (V) and the peak-voltage limit."""
    return summary["ok"] and not summary.get("lost", False) and summary["error"] < UNSTABLE and summary["voltage_noise"] <= budget and summary["peak"] <= peak


def admissible(runs: Sequence[dict | None], budget: float) -> bool:
    """Every run stable, within the voltage-noise budget (V) and the peak-voltage limit."""
    return _admits(run_summary(runs), budget)


def on_bound(gains: dict, space: dict[str, tuple[float, float]]) -> list[str]:
    """The gains within :data:`BOUND_MARGIN` of their log range from a bound of ``space``."""
    out = []
    for name, value in gains.items():
        if name in space:
            lo, hi = space[name]
            x = (math.log(value) - math.log(lo)) / (math.log(hi) - math.log(lo))
            if x < BOUND_MARGIN or x > 1.0 - BOUND_MARGIN:
                out.append(name)
    return out


def objectives(summary: dict, budgets: Sequence[float] = BUDGETS) -> list[float]:
    """The two minimised objectives of a trial: log10 of its error (rad) and of its voltage noise (V), the latter floored at the smallest budget.

    In log scale the multi-objective sampler weighs the front evenly over decades (in linear scale
    its hypervolume weights made the small errors, where the budgets differ, a sliver). Below the
    smallest budget every set is admissible at every budget, so less voltage noise is no longer
    worth anything there: floored, those sets compete on their error alone, and the search does
    not spend its trials on the quiet, useless end of the front.
    """
    return [math.log10(max(summary["error"], 1e-12)), math.log10(max(summary["voltage_noise"], min(budgets)))]


def constraints(summary: dict, budgets: Sequence[float] = BUDGETS, peak: float = PEAK_LIMIT) -> dict[str, float]:
    """A trial's constraints, feasible when <= 0: peak ``|v|`` <= ``peak`` (V), stable, voltage noise within the largest budget."""
    return {"peak": summary["peak"] - peak, "stable": summary["error"] - UNSTABLE, "budget": summary["voltage_noise"] - max(budgets)}


def space_tag(space: dict[str, tuple[float, float]], budgets: Sequence[float] = BUDGETS) -> str:
    """A short hash of a search space, the budgets and :data:`OBJECTIVES_VERSION`: the suffix of a study's name in the journal."""
    import hashlib

    text = json.dumps({"space": {k: list(v) for k, v in sorted(space.items())}, "objectives": [OBJECTIVES_VERSION, min(budgets), max(budgets)]}, sort_keys=True)
    return hashlib.sha1(text.encode()).hexdigest()[:8]


#: Bumped when :func:`objectives` or :func:`constraints` change, so that a journal's studies with other objectives are not mixed in.
OBJECTIVES_VERSION = 3


@dataclass
class Search:
    """One Optuna study over a loop's gain space: ask gain sets in batches, tell their runs.

    ``evaluate(gain_sets)`` returns, for each set, its metrics per training seed (None for a failed run).

    In a storage the study is named ``name@tag`` (:func:`space_tag`), so a widened space or new
    objectives make a new study; a new study first takes over the trials of the largest earlier
    study of the same ``name`` whose gains lie in the new space, their objectives recomputed from
    the runs they kept, so no run is repeated. Trials that an interrupted process asked but never
    told are asked again first.
    """

    name: str
    space: dict[str, tuple[float, float]]
    storage: optuna.storages.BaseStorage | None = None
    seed: int = 0
    defaults: dict | None = None
    startup: int = 20
    budgets: Sequence[float] = BUDGETS
    #: The largest admissible peak ``|v|`` (V).
    peak: float = PEAK_LIMIT
    study: optuna.Study = field(init=False)
    inherited: str | None = field(init=False, default=None)
    inherited_trials: int = field(init=False, default=0)
    _pending: list = field(init=False, default_factory=list, repr=False)

    def __post_init__(self) -> None:
        import optuna
        from optuna.trial import TrialState

        optuna.logging.set_verbosity(optuna.logging.WARNING)
        sampler = optuna.samplers.TPESampler(seed=self.seed, multivariate=True, constant_liar=True, n_startup_trials=self.startup)
        self.study = optuna.create_study(
            study_name=f"{self.name}@{space_tag(self.space, self.budgets)}", storage=self.storage, directions=["minimize", "minimize"], sampler=sampler, load_if_exists=True
        )
        known = self.study.get_trials(deepcopy=False)
        self._pending = [t for t in known if t.state == TrialState.RUNNING]
        if self.storage is not None and not known:
            self._inherit()
        if self.defaults and not self.study.get_trials(deepcopy=False):
            self.study.enqueue_trial({k: float(np.clip(v, *self.space[k])) for k, v in self.defaults.items()})

    def _distributions(self) -> dict:
        from optuna.distributions import FloatDistribution

        return {k: FloatDistribution(lo, hi, log=True) for k, (lo, hi) in self.space.items()}

    def _inherit(self) -> None:
        """Take over the runs of the largest earlier study of the same name in :attr:`storage` (see the class)."""
        import optuna
        from optuna.trial import TrialState

        storage = self.storage
        assert storage is not None  # called only for a study kept in a storage
        names = [n for n in optuna.get_all_study_names(storage) if n != self.study.study_name and (n == self.name or n.startswith(self.name + "@"))]

        def fits(t):
            return set(t.params) == set(self.space) and all(self.space[k][0] <= v <= self.space[k][1] for k, v in t.params.items())

        sources = [[t for t in optuna.load_study(study_name=n, storage=storage).trials if t.state in (TrialState.COMPLETE, TrialState.FAIL) and "runs" in t.user_attrs and fits(t)] for n in names]
        if not any(sources):
            return
        k = max(range(len(names)), key=lambda i: len(sources[i]))
        copies, distributions = [], self._distributions()
        for t in sorted(sources[k], key=lambda t: t.number):
            s = run_summary(t.user_attrs["runs"])
            if s["ok"]:
                copies.append(
                    optuna.trial.create_trial(
                        params=t.params, distributions=distributions, values=objectives(s, self.budgets), user_attrs={"runs": t.user_attrs["runs"]}, constraints=constraints(s, self.budgets, self.peak)
                    )
                )
            else:
                copies.append(optuna.trial.create_trial(state=TrialState.FAIL, params=t.params, distributions=distributions, user_attrs={"runs": t.user_attrs["runs"]}))
        self.study.add_trials(copies)
        self.inherited, self.inherited_trials = names[k], len(copies)

    @property
    def done(self) -> int:
        from optuna.trial import TrialState

        return len(self.study.get_trials(deepcopy=False, states=(TrialState.COMPLETE, TrialState.FAIL)))

    def ask(self, n: int) -> list:
        """``n`` trials: first those an interrupted process left running, then new ones."""
        import optuna

        again = [optuna.trial.Trial(self.study, t._trial_id) for t in self._pending[:n]]
        del self._pending[:n]
        return again + [self.study.ask(self._distributions()) for _ in range(n - len(again))]

    def tell(self, trial, runs: list[dict | None]) -> None:
        from optuna.trial import TrialState

        s = run_summary(runs)
        trial.set_user_attr("runs", runs)
        if not s["ok"]:
            self.study.tell(trial, state=TrialState.FAIL)
            return
        for key, value in constraints(s, self.budgets, self.peak).items():
            trial.set_constraint(key, value)
        self.study.tell(trial, objectives(s, self.budgets))

    def step(self, evaluate: Callable[[list[dict]], list[list]], n: int) -> None:
        """One batch: ask ``n`` trials, evaluate them, tell the results."""
        trials = self.ask(n)
        for trial, runs in zip(trials, evaluate([t.params for t in trials])):
            self.tell(trial, runs)

    def trials(self) -> list:
        """Completed trials in order, each as ``(number, gains, training summary)``."""
        from optuna.trial import TrialState

        return [(t.number, dict(t.params), run_summary(t.user_attrs["runs"])) for t in self.study.get_trials(deepcopy=False, states=(TrialState.COMPLETE,))]

    def _ranked(self, budget: float) -> list[tuple[dict, dict]]:
        """The trials admissible at ``budget`` on the training seeds, best training error first: ``(gains, summary)``."""
        return [(g, s) for _, g, s in sorted((t for t in self.trials() if _admits(t[2], budget, self.peak)), key=lambda t: t[2]["error"])]

    def candidates(self, budget: float, k: int = 2) -> list[dict]:
        """The ``k`` best gain sets admissible at ``budget`` on the training seeds."""
        return [g for g, _ in self._ranked(budget)[:k]]

    def best(self, budget: float) -> tuple[dict, dict] | None:
        """The best gain set admissible at ``budget`` on the training seeds and its training summary, or None."""
        ranked = self._ranked(budget)
        return ranked[0] if ranked else None

    def best_so_far(self, budget: float) -> list[tuple[int, float]]:
        """Best training error admissible at ``budget`` after each trial: ``(trials so far, error)``."""
        best, out = math.inf, []
        for n, (_, _, s) in enumerate(sorted(self.trials(), key=lambda t: t[0]), start=1):
            if _admits(s, budget, self.peak):
                best = min(best, s["error"])
            out.append((n, best))
        return out


NOISE = {"plant.noise_force": 0.1, "plant.noise_omega": 0.005, "plant.noise_orientation": 0.001, "plant.noise_spindle": 0.05}


def evaluate_all(requests: Sequence[tuple[str, str, dict, Sequence[int]]], stop_time: float, client, rig: str = "paper") -> list[list[dict]]:
    """Run every ``(loop, friction, gains, seeds)`` on Dask at once (bank layout); return the metrics per seed of each."""
    from .sweep import Point, sweep

    points: list[Point] = []
    spans: list[tuple[int, int]] = []
    for loop, friction, gains, seeds in requests:
        first = len(points)
        for seed in seeds:
            points.append(Point(len(points), loop, friction, {**gains, **NOISE, "plant.noise_seed": seed}, stop_time, "bank", str(rig)))
        spans.append((first, len(points)))
    rows = sweep(points, None, log=None, client=client) if points else []
    return [rows[a:b] for a, b in spans]


def default_trial(loop: str, rig="paper") -> dict:
    """The rig's default gains (:func:`controllers.gains.loop_defaults`) as a first trial, clipped into the space."""
    from controllers.gains import loop_defaults

    gains = loop_defaults(loop, rig)[0]
    central = gains["cfc"] if loop == "cfc" else gains["dsc"]
    extra = gains.get("adaptive")
    out = {}
    for name, (lo, hi) in SPACES[loop].items():
        gain = name.partition(".")[2]
        source = extra if (extra is not None and hasattr(extra, gain)) else central
        out[name] = float(np.clip(getattr(source, gain) or lo, lo, hi))
    return out


def journal_storage(path: Path):
    """An Optuna journal storage in the file ``path`` (its folder made): a study kept there resumes where it stopped."""
    import optuna
    from optuna.storages.journal import JournalFileBackend

    path.parent.mkdir(parents=True, exist_ok=True)
    return optuna.storages.JournalStorage(JournalFileBackend(str(path)))


#: ``cosim tune`` searches each gain within this factor of the rig's default, either way.
LOCAL = 10.0
#: "No budget": a voltage-noise bound no gain set reaches (V), so the search minimises the tracking error alone.
NO_BUDGET = 1e6


def screen(loop: str, friction: str, gains: dict, rig: str = "paper", stop_time: float = 15.0) -> str | None:
    """Why ``cosim check`` refuses a gain set over ``stop_time`` s (its verdict: the loop is lost), or None when the loop keeps its trajectory (stable or marginal; no noise, direct)."""
    from ..check import check_loop

    result = check_loop(loop, rig, friction, gains, spacing=0.5, stop_time=stop_time, spread_runs=0)[1]
    return None if result.kept else result.reason()


def tune(
    loop: str,
    friction: str,
    budget: float | None = None,
    out: str | Path | None = None,
    scheduler=None,
    workers: int = 2,
    stop_time: float = 15.0,
    samples: int = 24,
    rounds: int = 2,
    log=print,
    rig: str = "paper",
) -> dict:
    """The best gains of ``loop`` on ``rig``: the least tracking error under sensor noise, within a voltage-noise budget (V) if one is given.

    With a budget a set is admissible as in the fair comparison (stable, within the budget, peak
    ``|v|`` at most :data:`PEAK_LIMIT`); without one, every set whose runs keep their trajectory is.

    The search starts from the rig's defaults (:func:`controllers.gains.rig_gains`) and asks
    ``samples`` more trials in ``rounds`` batches, each gain within a factor :data:`LOCAL` of its
    default (and inside :data:`SPACES`); each trial is first checked
    (:func:`screen`: ``cosim check``'s verdict) and run on the training seeds only if the check
    finds it stable. The two best sets admissible on the training seeds, and the defaults, are
    then run on the held-out seeds; the best there is reported with its held-out error beside the
    defaults'. With a budget and nothing admissible, the result says so and carries the set of
    least error found, with its voltage noise. Writes ``tune_runs.json`` (every trial's gains,
    runs or refusal), ``best_gains.json`` (for ``cosim run --gains`` and ``cosim check --gains``) and
    ``tune.json`` (this result).
    """
    from plant import load_rig

    from .sweep import _client

    load_rig(rig)  # a bad rig file: its error, before the cluster starts
    if loop not in SPACES:
        raise ValueError(f"loop must be one of {sorted(SPACES)}, got {loop!r}")
    bound = NO_BUDGET if budget is None else float(budget)
    peak = NO_BUDGET if budget is None else PEAK_LIMIT  # without a budget only losing the trajectory refuses a set
    defaults = default_trial(loop, rig)
    space = {name: (max(lo, defaults[name] / LOCAL), min(hi, defaults[name] * LOCAL)) for name, (lo, hi) in SPACES[loop].items()}
    search = Search(f"tune-{loop}-{friction}", space, None, 0, defaults, startup=max(1, samples // 2), budgets=(bound,), peak=peak)
    refused: list[dict] = []
    client, cluster = _client(scheduler, workers)
    try:
        batch = max(1, math.ceil((samples + 1) / max(1, rounds)))
        while search.done < samples + 1:
            trials = search.ask(min(batch, samples + 1 - search.done))
            verdicts = client.gather([client.submit(screen, loop, friction, t.params, str(rig), stop_time, pure=False) for t in trials])
            accepted = [t for t, v in zip(trials, verdicts) if v is None]
            for trial, verdict in zip(trials, verdicts):
                if verdict is not None:
                    trial.set_user_attr("refused", verdict)
                    search.tell(trial, [None])
                    refused.append({"gains": trial.params, "check": verdict})
            for trial, runs in zip(accepted, evaluate_all([(loop, friction, t.params, TRAIN_SEEDS) for t in accepted], stop_time, client, rig)):
                search.tell(trial, [finished(r) for r in runs])
            if log:
                log(f"tune {loop} at {friction} friction: {search.done}/{samples + 1} trials, {len(refused)} refused by the check")
        candidates = [g for g in search.candidates(bound) if g != defaults]
        sets = [defaults, *candidates]
        held = evaluate_all([(loop, friction, g, HELD_OUT_SEEDS) for g in sets], stop_time, client, rig)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    summaries = [run_summary(runs) for runs in held]
    admitted = [(g, s) for g, s in zip(sets, summaries) if _admits(s, bound, peak)]
    best, best_summary = min(admitted, key=lambda gs: gs[1]["mean_error"]) if admitted else (None, None)
    default_summary = summaries[0]
    result = {
        "budget": budget,
        "gains": best,
        "mean_error": best_summary["mean_error"] if best_summary else None,
        "voltage_noise": best_summary["voltage_noise"] if best_summary else None,
        "defaults": {"gains": defaults, "mean_error": default_summary.get("mean_error"), "voltage_noise": default_summary.get("voltage_noise"), "admissible": _admits(default_summary, bound, peak)},
        "held_out_seeds": list(HELD_OUT_SEEDS),
        "refused_by_check": len(refused),
    }
    if best is None:
        found = min((t for t in search.trials() if t[2]["ok"]), key=lambda t: t[2]["error"], default=None)
        result["note"] = "no gain set tried is admissible" + ("" if budget is None else f" within {budget:g} V of voltage noise") + " on the held-out seeds"
        result["least_error_found"] = None if found is None else {"gains": found[1], "mean_error": found[2]["mean_error"], "voltage_noise": found[2]["voltage_noise"]}
    if out is not None:
        out = Path(out)
        out.mkdir(parents=True, exist_ok=True)
        (out / "tune_runs.json").write_text(json.dumps([{"gains": t.params, "runs": t.user_attrs.get("runs"), "refused": t.user_attrs.get("refused")} for t in search.study.trials], indent=1) + "\n")
        (out / "best_gains.json").write_text(json.dumps(best or {}, indent=2) + "\n")
        (out / "tune.json").write_text(json.dumps(result, indent=2) + "\n")
    return result


def describe_tune(result: dict) -> str:
    """What ``cosim tune`` prints: the best set's held-out error beside the defaults', or why there is none."""
    d = result["defaults"]
    lines = [
        f"defaults: mean error {d['mean_error']:.4g} rad, voltage noise {d['voltage_noise']:.3g} V on the held-out seeds"
        if d["mean_error"] is not None
        else "defaults: lost their trajectory (or failed) on the held-out seeds"
    ]
    if result["gains"] is not None:
        lines.append(
            f"best: mean error {result['mean_error']:.4g} rad, voltage noise {result['voltage_noise']:.3g} V on the held-out seeds: " + ", ".join(f"{k}={v:.4g}" for k, v in result["gains"].items())
        )
    else:
        lines.append(result["note"])
        found = result.get("least_error_found")
        if found:
            lines.append(
                f"least error found: {found['mean_error']:.4g} rad at voltage noise {found['voltage_noise']:.3g} V (training seeds): " + ", ".join(f"{k}={v:.4g}" for k, v in found["gains"].items())
            )
    lines.append(f"{result['refused_by_check']} gain set(s) refused by cosim check before running")
    return "\n".join(lines)

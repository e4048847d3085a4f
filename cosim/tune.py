"""Gains tuned against a voltage-noise budget, and the fair comparison of the controllers: ``cosim tune``, ``cosim study fairness``.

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
- **Convergence**: two independent searches (sampler seeds) per controller and preset; pairs
  whose searches still disagree get more trials; the report compares their held-out bests at
  every budget, plots best-so-far against trials, and runs sets found by other searches
  (:data:`REFERENCES`) on the same seeds.
"""

from __future__ import annotations

import json
import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

__all__ = [
    "BUDGETS",
    "HELD_OUT_SEEDS",
    "NO_BUDGET",
    "PEAK_LIMIT",
    "REFERENCES",
    "SPACES",
    "TRAIN_SEEDS",
    "Search",
    "constraints",
    "describe_tune",
    "fairness_study",
    "objectives",
    "on_bound",
    "reference_results",
    "reference_runs",
    "screen",
    "space_tag",
    "training_agreement",
    "tune",
    "write_report",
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
    "adsc": {"adsc.Lambda1": (0.3, 1e3), "adsc.K_d": (1e-3, 1e4), "muscles.Lambda2": (0.05, 1e4), "muscles.Lambda3": (0.5, 1e4), "muscles.mu1": (1e-4, 10.0), "muscles.mu2": (1e-4, 10.0), "adsc.r_dead": (1e-7, 1.0)},
}


def _finished(row: dict) -> dict | None:
    """A sweep row of a run that finished (kept its trajectory or lost it: status ok or diverged), or None for a failed one."""
    return row if row["status"] in ("ok", "diverged") else None


def _summary(runs: list[dict | None]) -> dict:
    """Worst-case training objectives of one gain set's runs (one per seed); a run that lost its trajectory finished (``lost``)."""
    ok = all(m is not None and m.get("status") in ("ok", "diverged") and math.isfinite(m["mean_error"]) for m in runs)
    if not ok:
        return {"ok": False}
    return {
        "ok": True,
        "lost": any(m["status"] == "diverged" for m in runs),
        "error": float(np.max([m["mean_error"] for m in runs])),
        "mean_error": float(np.mean([m["mean_error"] for m in runs])),
        "voltage_noise": float(np.max([m["voltage_noise"] for m in runs])),
        "peak": float(np.max([m["max_effort"] for m in runs])),
    }


def _admits(summary: dict, budget: float, peak: float = PEAK_LIMIT) -> bool:
    """A summary (:func:`_summary`) of runs that all finished, kept their trajectory, are stable, within the voltage-noise budget (V) and the peak-voltage limit."""
    return summary["ok"] and not summary.get("lost", False) and summary["error"] < UNSTABLE and summary["voltage_noise"] <= budget and summary["peak"] <= peak


def admissible(runs: list[dict | None], budget: float) -> bool:
    """Every run stable, within the voltage-noise budget (V) and the peak-voltage limit."""
    return _admits(_summary(runs), budget)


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
    storage: object = None
    seed: int = 0
    defaults: dict | None = None
    startup: int = 20
    budgets: Sequence[float] = BUDGETS
    #: The largest admissible peak ``|v|`` (V).
    peak: float = PEAK_LIMIT
    study: object = field(init=False)
    inherited: str | None = field(init=False, default=None)
    inherited_trials: int = field(init=False, default=0)
    _pending: list = field(init=False, default_factory=list, repr=False)

    def __post_init__(self) -> None:
        import optuna
        from optuna.trial import TrialState

        optuna.logging.set_verbosity(optuna.logging.WARNING)
        sampler = optuna.samplers.TPESampler(seed=self.seed, multivariate=True, constant_liar=True, n_startup_trials=self.startup)
        self.study = optuna.create_study(study_name=f"{self.name}@{space_tag(self.space, self.budgets)}", storage=self.storage, directions=["minimize", "minimize"], sampler=sampler, load_if_exists=True)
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
        import optuna
        from optuna.trial import TrialState

        names = [n for n in optuna.get_all_study_names(self.storage) if n != self.study.study_name and (n == self.name or n.startswith(self.name + "@"))]
        fits = lambda t: set(t.params) == set(self.space) and all(self.space[k][0] <= v <= self.space[k][1] for k, v in t.params.items())
        sources = [[t for t in optuna.load_study(study_name=n, storage=self.storage).trials if t.state in (TrialState.COMPLETE, TrialState.FAIL) and "runs" in t.user_attrs and fits(t)] for n in names]
        if not any(sources):
            return
        k = max(range(len(names)), key=lambda i: len(sources[i]))
        copies, distributions = [], self._distributions()
        for t in sorted(sources[k], key=lambda t: t.number):
            s = _summary(t.user_attrs["runs"])
            if s["ok"]:
                copies.append(optuna.trial.create_trial(params=t.params, distributions=distributions, values=objectives(s, self.budgets), user_attrs={"runs": t.user_attrs["runs"]}, constraints=constraints(s, self.budgets, self.peak)))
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

        s = _summary(runs)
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

        return [(t.number, dict(t.params), _summary(t.user_attrs["runs"])) for t in self.study.get_trials(deepcopy=False, states=(TrialState.COMPLETE,))]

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
NOISE = {"plant.noise_force": 0.1, "plant.noise_omega": 0.005, "plant.noise_orientation": 0.001, "plant.noise_spindle": 0.05}
#: The fair comparison's controller and preset pairs: CFC and DSC at low friction, DSC and the adaptive DSC at high.
PAIRS = (("low", "cfc"), ("low", "dsc"), ("high", "dsc"), ("high", "adsc"))


def _evaluate_all(requests: list[tuple[str, str, dict, Sequence[int]]], stop_time: float, client, rig: str = "paper") -> list[list[dict]]:
    """Run every ``(loop, friction, gains, seeds)`` on Dask at once (bank layout); return the metrics per seed of each."""
    from .sweep import Point, sweep

    points, spans = [], []
    for loop, friction, gains, seeds in requests:
        first = len(points)
        for seed in seeds:
            points.append(Point(len(points), loop, friction, {**gains, **NOISE, "plant.noise_seed": seed}, stop_time, "bank", str(rig)))
        spans.append((first, len(points)))
    rows = sweep(points, None, log=None, client=client) if points else []
    return [rows[a:b] for a, b in spans]


def _defaults(loop: str, rig="paper") -> dict:
    """The rig's default gains (:func:`controllers.gains.rig_gains`) as a first trial, clipped into the space."""
    from controllers.gains import rig_gains

    gains = rig_gains(rig)
    central = gains.cfc if loop == "cfc" else gains.dsc
    extra = gains.adaptive if loop == "adsc" else None
    out = {}
    for name, (lo, hi) in SPACES[loop].items():
        gain = name.partition(".")[2]
        source = extra if (extra is not None and hasattr(extra, gain)) else central
        out[name] = float(np.clip(getattr(source, gain) or lo, lo, hi))
    return out


def _storage(path: Path):
    import optuna
    from optuna.storages.journal import JournalFileBackend

    path.parent.mkdir(parents=True, exist_ok=True)
    return optuna.storages.JournalStorage(JournalFileBackend(str(path)))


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
        for (key, trial), runs in zip(owners, _evaluate_all(requests, stop_time, client, rig)):
            searches[key].tell(trial, [_finished(r) for r in runs])
        if log:
            log(", ".join(f"{f} {l} {seed}: {s.done}" for (f, l, seed), s in searches.items()) + f" trials, {time.perf_counter() - start:.0f} s")


def training_agreement(searches: dict, pair: tuple[str, str], budgets: Sequence[float], tolerance: float = 1.2) -> bool:
    """Whether the two searches of ``pair`` agree at every budget on their best training error (within ``tolerance`` x), or both find nothing."""
    for b in budgets:
        best = [found[1]["error"] if found else None for found in (searches[(*pair, seed)].best(b) for seed in (0, 1))]
        if (best[0] is None) != (best[1] is None):
            return False
        if best[0] is not None and max(best) / min(best) > tolerance:
            return False
    return True


def reference_runs(references: Sequence[tuple[str, str, str, dict]], stop_time: float, client, rig: str = "paper") -> list[list[dict]]:
    """Run each reference set (label, friction, loop, gains) on the training and then the held-out seeds."""
    return _evaluate_all([(loop, friction, gains, (*TRAIN_SEEDS, *HELD_OUT_SEEDS)) for _, friction, loop, gains in references], stop_time, client, rig)


def reference_results(study: dict, references: Sequence[tuple[str, str, str, dict]], runs: list[list[dict]]) -> list[dict]:
    """Compare each reference set's runs (:func:`reference_runs`) with ``study``'s best.

    A set counts at the smallest budget where it is admissible on every seed; ``ratio`` is the
    study's held-out best there over the set's held-out mean error (below 1: the study found better).
    """
    out = []
    for (label, friction, loop, gains), rows in zip(references, runs):
        rows = [_finished(r) for r in rows]
        held = rows[len(TRAIN_SEEDS):]
        entry = {"label": label, "friction": friction, "loop": loop, "gains": gains, "budget": None, "mean_error": None, "study_best": None, "ratio": None}
        fits = [b for b in study["budgets"] if admissible(rows, b)]
        if fits:
            errors = [r["mean_error"] for r in held]
            best = study["best"][f"{friction}-{loop}"][study["budgets"].index(fits[0])]["best"]
            entry.update(budget=fits[0], mean_error=float(np.mean(errors)), min_error=float(np.min(errors)), max_error=float(np.max(errors)), voltage_noise=float(max(r["voltage_noise"] for r in rows)))
            if best is not None:
                entry.update(study_best=best["mean_error"], ratio=best["mean_error"] / entry["mean_error"])
        out.append(entry)
    return out


#: ``cosim tune`` searches each gain within this factor of the rig's default, either way.
LOCAL = 10.0
#: "No budget": a voltage-noise bound no gain set reaches (V), so the search minimises the tracking error alone.
NO_BUDGET = 1e6


def screen(loop: str, friction: str, gains: dict, rig: str = "paper", stop_time: float = 15.0) -> str | None:
    """Why ``cosim check`` refuses a gain set over ``stop_time`` s (its verdict), or None when it finds the loop stable (no noise, direct)."""
    from controllers.stability import loop_stability

    from .check import gains_from_overrides

    result = loop_stability(loop, rig, friction, spacing=0.5, stop_time=stop_time, **gains_from_overrides(loop, gains, rig))
    return None if result.stable else result.reason()


def tune(loop: str, friction: str, budget: float | None = None, out: str | Path | None = None, scheduler=None, workers: int = 2, stop_time: float = 15.0, samples: int = 24, rounds: int = 2, log=print, rig: str = "paper") -> dict:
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
    defaults = _defaults(loop, rig)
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
            for trial, runs in zip(accepted, _evaluate_all([(loop, friction, t.params, TRAIN_SEEDS) for t in accepted], stop_time, client, rig)):
                search.tell(trial, [_finished(r) for r in runs])
            if log:
                log(f"tune {loop} at {friction} friction: {search.done}/{samples + 1} trials, {len(refused)} refused by the check")
        candidates = [g for g in search.candidates(bound) if g != defaults]
        sets = [defaults, *candidates]
        held = _evaluate_all([(loop, friction, g, HELD_OUT_SEEDS) for g in sets], stop_time, client, rig)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    summaries = [_summary(runs) for runs in held]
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
    lines = [f"defaults: mean error {d['mean_error']:.4g} rad, voltage noise {d['voltage_noise']:.3g} V on the held-out seeds" if d["mean_error"] is not None else "defaults: lost their trajectory (or failed) on the held-out seeds"]
    if result["gains"] is not None:
        lines.append(f"best: mean error {result['mean_error']:.4g} rad, voltage noise {result['voltage_noise']:.3g} V on the held-out seeds: " + ", ".join(f"{k}={v:.4g}" for k, v in result["gains"].items()))
    else:
        lines.append(result["note"])
        found = result.get("least_error_found")
        if found:
            lines.append(f"least error found: {found['mean_error']:.4g} rad at voltage noise {found['voltage_noise']:.3g} V (training seeds): " + ", ".join(f"{k}={v:.4g}" for k, v in found["gains"].items()))
    lines.append(f"{result['refused_by_check']} gain set(s) refused by cosim check before running")
    return "\n".join(lines)


def fairness_study(out: str | Path = "docs/fairness", quick: bool = False, scheduler=None, workers: int = 2, log=print, rig: str = "paper", trials: int | None = None, max_trials: int | None = None, minutes: float | None = None, references: Sequence[tuple[str, str, str, dict]] = REFERENCES) -> dict:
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
    storage = _storage(out / "fairness.journal")
    searches = {(f, l, seed): Search(f"{f}-{l}-seed{seed}-{stop_time:g}s", SPACES[l], storage, seed, _defaults(l, rig), startup=min(20, n_trials // 2), budgets=budgets) for f, l in PAIRS for seed in (0, 1)}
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
        unique = {}
        for (friction, loop, seed), by_budget in picks.items():
            for gains in (g for gs in by_budget.values() for g in gs):
                unique.setdefault((friction, loop, json.dumps(gains, sort_keys=True)), gains)
        keys = list(unique)
        held = dict(zip(keys, _evaluate_all([(k[1], k[0], unique[k], HELD_OUT_SEEDS) for k in keys], stop_time, client, rig)))  # k: (friction, loop, gains)
        references = () if str(rig) != "paper" else (references[:1] if quick else references)  # sets tuned on the paper rig
        known = reference_runs(references, stop_time, client, rig)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    study = {"budgets": list(budgets), "trials_per_search": n_trials, "max_trials": max_trials, "search_stopped": stopped, "training_agreement": {f"{f}-{l}": training_agreement(searches, (f, l), budgets) for f, l in PAIRS}, "train_seeds": list(TRAIN_SEEDS), "held_out_seeds": list(HELD_OUT_SEEDS), "stop_time": stop_time, "quick": quick, "searches": {}, "best": {}}
    for (friction, loop, seed), search in searches.items():
        entry = {"trials": search.done, "inherited": search.inherited, "inherited_trials": search.inherited_trials, "points": [], "convergence": {f"{b:g}": search.best_so_far(b) for b in budgets}}
        for b in budgets:
            chosen = None
            failed = []
            for gains in picks[friction, loop, seed][b]:
                runs = [_finished(r) for r in held[friction, loop, json.dumps(gains, sort_keys=True)]]
                if admissible(runs, b):
                    errors = [r["mean_error"] for r in runs]
                    chosen = {
                        "budget": b, "gains": gains, "mean_error": float(np.mean(errors)), "min_error": float(np.min(errors)), "max_error": float(np.max(errors)),
                        "voltage_noise": float(max(r["voltage_noise"] for r in runs)), "peak": float(max(r["max_effort"] for r in runs)), "on_bound": on_bound(gains, SPACES[loop]),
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
        + ", ".join(f"{LABELS[f, l]} {' / '.join(str(study['searches'][f'{f}-{l}-{seed}']['trials']) for seed in (0, 1))}" for f, l in PAIRS) + ".",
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
        lines.append(f"| {b:g} | " + " | ".join(pair(best[f'{f}-{l}'][k]) for f, l in PAIRS) + " |")
    if study.get("references"):
        lines += ["", "## Sets found by other searches, on the same seeds", "",
                  "Each set counts at the smallest budget where it is admissible on all six seeds; the last column is the study's held-out best there over the set's held-out mean (below 1: the study found better).", "",
                  "| set | pair | budget (V) | held-out mean error (rad) | voltage noise (V) | study's best (rad) | study / set |", "| --- | --- | --- | --- | --- | --- | --- |"]
        for r in study["references"]:
            if r["budget"] is None:
                lines.append(f"| {r['label']} | {LABELS[r['friction'], r['loop']]} | none admissible | - | - | - | - |")
                continue
            ratio = f"{r['ratio']:.2f}" if r["ratio"] is not None else "-"
            best_text = f"{r['study_best']:.5f}" if r["study_best"] is not None else "none"
            lines.append(f"| {r['label']} | {LABELS[r['friction'], r['loop']]} | {r['budget']:g} | {r['mean_error']:.5f} [{r['min_error']:.5f}-{r['max_error']:.5f}] | {r['voltage_noise']:.3f} | {best_text} | {ratio} |")
    lines += ["", "![convergence](convergence.png)", ""]
    taken = sorted({e.get("inherited_trials", 0) for e in study["searches"].values()} - {0})
    if taken:
        lines += [f"Dotted lines: the first {' or '.join(map(str, taken))} trials of a search were taken over from an earlier study of the same pair (other objectives or a narrower space), their objectives recomputed from the runs they kept.", ""]
    lines += ["## The chosen gains", ""]
    for f, l in PAIRS:
        lines.append(f"- {LABELS[f, l]}: " + "; ".join(
            f"{r['budget']:g} V: " + (", ".join(f"{k.partition('.')[2]} {v:.4g}" for k, v in r["best"]["gains"].items()) if r["best"] else "none") for r in best[f"{f}-{l}"]
        ))
    return "\n".join(lines) + "\n"

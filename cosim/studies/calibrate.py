"""Which of the quantities the paper leaves open reproduce its table: ``cosim study calibrate``.

The paper states the motor, the gearhead, the spring, ``f_min``, the friction magnitudes and the
trajectory; the reference rig's link, its muscle geometry, the friction's shape and the gains are
this project's choices (docs/model.md, section 2). The study searches those choices within
physical bounds (:data:`RIG_QUANTITIES`, :data:`GAIN_QUANTITIES`; docs/studies.md says why each
bound) for the set whose five mean errors come closest to the paper's, every stated quantity kept
as stated, under each reading of eq. 58.

- **Objective**: the mean square of ``ln(error / paper)`` over the fitted scenarios (:func:`misfit`);
  reported as factors: ``exp(max |ln|)`` (every number within it) and ``exp(rms)``.
- **One protocol for every controller** (:func:`constraints`): one gain set per controller for both
  friction presets (as the paper and the defaults have it); the adaptive DSC runs DSC's gains plus its
  own adaptation rates and dead zone (it is DSC with the networks added); at each preset the
  controllers' mean ``|v|`` agree within :data:`EFFORT_SPAN` (the paper's "similar control effort");
  every run keeps its trajectory.
- **Fits** (:data:`FITS`): all five numbers; the three high-friction numbers alone and the two
  low-friction numbers alone, each best then run on the other preset (the held-out check).
- **Convergence**: two independent searches (Optuna's multivariate TPE, sampler seeds 0 and 1) per
  fit and reading; a fit whose two searches still disagree (:func:`agree`) gets :data:`EXTEND` more
  trials at a time up to ``max_trials``; a best within 5 % of a bound is reported.

Trials run the loops called directly (:func:`cosim.direct.run_direct`, the same laws and plant as
the FMUs to the bit) on Dask; every trial is kept in an Optuna journal (``OUT/calibrate.journal``),
so the same command continues an interrupted study. The best sets are then run through the FMUs
(:func:`cosim.run`) and ``calibration.json`` gives each scenario's ``cosim.run`` arguments with the
mean error measured there.
"""

from __future__ import annotations

import functools
import hashlib
import json
import math
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from plant.parameters import REFERENCE_INSERTION_AZIMUTHS, REFERENCE_ORIGIN_AZIMUTHS, RigParameters, cylinder_inertia, muscle_ring

from .reproduce import LABELS, PAPER
from .reproduce import SCENARIOS as PAPER_SCENARIOS
from .tune import BOUND_MARGIN

__all__ = [
    "EFFORT_SPAN",
    "FITS",
    "GAIN_QUANTITIES",
    "RIG_QUANTITIES",
    "Quantity",
    "calibrate_study",
    "constraints",
    "misfit",
    "parse_bounds",
    "rig_parameters",
    "scenario_run",
]


@dataclass(frozen=True)
class Quantity:
    """One searched quantity: its bounds, whether it is sampled in log scale, the shipped rig's value and what may hold it."""

    name: str
    low: float
    high: float
    log: bool
    reference: float
    unit: str
    #: The values a bound may take: (lowest, highest, whether the lowest is allowed).
    allowed: tuple[float, float, bool] = (0.0, math.inf, False)


#: The rig's open quantities (docs/model.md section 2; docs/studies.md, "Calibrating the open quantities", says why each bound).
RIG_QUANTITIES: tuple[Quantity, ...] = (
    Quantity("link.mass", 0.3, 3.0, True, 1.0, "kg"),
    Quantity("link.length", 0.15, 0.6, True, 0.30, "m"),
    Quantity("link.radius", 0.03, 0.08, False, 0.05, "m"),
    Quantity("origins.radius", 0.06, 0.25, False, 0.12, "m"),
    Quantity("origins.z", -0.12, 0.0, False, -0.03, "m", (-math.inf, math.inf, True)),
    Quantity("insertions.radius", 0.02, 0.08, False, 0.04, "m"),
    Quantity("insertions.z", 0.03, 0.30, False, 0.10, "m"),
    Quantity("omega_s", 0.01, 1.0, True, 0.1, "rad/s"),
    Quantity("delta_s", 0.5, 3.0, False, 2.0, "1"),
    Quantity("mu_v", 0.0, 0.05, False, 0.0, "N m s/rad", (0.0, math.inf, True)),
    Quantity("omega_eps", 0.001, 0.05, True, 0.01, "rad/s"),
)

#: Each gain is searched within this factor of the shipped default, either way (as ``cosim tune`` searches, :data:`cosim.studies.tune.LOCAL`).
LOCAL = 10.0


def _local(name: str, default: float, unit: str, low: float | None = None) -> Quantity:
    return Quantity(name, low if low is not None else default / LOCAL, default * LOCAL, True, default, unit)


#: The gains, per controller, around the shipped defaults (docs/controllers.md); the dead zone down to where it is off (the paper's law has none).
GAIN_QUANTITIES: tuple[Quantity, ...] = (
    _local("cfc.P", 100.0, "1/s2"),
    _local("cfc.D", 20.0, "1/s"),
    _local("cfc.kp", 1.0, "V/N"),
    _local("cfc.ki", 10.0, "V/(N s)"),
    _local("dsc.Lambda1", 10.0, "1/s"),
    _local("dsc.K_d", 20.0, "1/s"),
    _local("dsc.Lambda2", 50.0, "1/s"),
    _local("dsc.Lambda3", 200.0, "1/s"),
    _local("dsc.mu1", 0.01, "s"),
    _local("dsc.mu2", 0.005, "s"),
    _local("adsc.Gamma_JF", 2.0, "1"),
    _local("adsc.Gamma_MF", 2000.0, "1"),
    _local("adsc.r_dead", 0.02, "rad/s", low=1e-6),
)

#: The five scenarios of the paper's table (:data:`cosim.studies.reproduce.SCENARIOS`): key -> (loop, friction preset).
SCENARIOS: dict[str, tuple[str, str]] = {s.key: (s.loop, s.friction) for s in PAPER_SCENARIOS}
#: What each fit matches: all five numbers, or one preset's (the other then held out).
FITS: dict[str, tuple[str, ...]] = {"all": tuple(SCENARIOS), "high": ("high-cfc", "high-dsc", "high-adsc"), "low": ("low-cfc", "low-dsc")}
#: At each preset the controllers' mean ``|v|`` may differ by at most this factor (the paper's "similar control effort").
EFFORT_SPAN = 1.5
#: The error (rad) a run that could not run, or whose error is not finite, counts with in the objective (its trial is infeasible).
FAILED_ERROR = 10.0
#: Trials added at a time to a fit whose two searches disagree.
EXTEND = 60
#: Two searches agree when their best ``exp(rms)`` factors are within this ratio.
AGREEMENT = 1.1
#: The friction's shape: the quantities of eq. 57 the paper leaves open.
SHAPE = ("omega_s", "delta_s", "mu_v", "omega_eps")
READINGS = ("loss", "coulomb")
LOOP_QUANTITIES = {"cfc": ("cfc.",), "dsc": ("dsc.",), "adsc": ("dsc.", "adsc.")}


def _values(values: Mapping[str, float]) -> dict[str, float]:
    """Every quantity: the shipped rig's and the default gains where ``values`` is silent."""
    return {**{q.name: q.reference for q in (*RIG_QUANTITIES, *GAIN_QUANTITIES)}, **values}


def _geometry(values: Mapping[str, float]) -> dict[str, Any]:
    q = _values(values)
    m, h, r = q["link.mass"], q["link.length"], q["link.radius"]
    return {
        "m": m,
        "c": np.array([0.0, 0.0, h / 2.0]),
        "H": cylinder_inertia(m, h, r),
        "origins": muscle_ring(q["origins.radius"], q["origins.z"], REFERENCE_ORIGIN_AZIMUTHS),
        "insertions": muscle_ring(q["insertions.radius"], q["insertions.z"], REFERENCE_INSERTION_AZIMUTHS),
    }


def rig_parameters(values: Mapping[str, float], friction: str = "low", reading: str = "loss") -> RigParameters:
    """The plant's parameters for ``values`` (quantity name -> value; the shipped rig's elsewhere) at a friction preset and reading of eq. 58.

    The link is a solid cylinder jointed at its base (centre of mass at half its length); the
    muscles keep the shipped rig's azimuths on their rings (which muscle pulls which way is the rig's layout, not a size).
    """
    q = _values(values)
    return RigParameters.reference(friction, **_geometry(values), **{k: q[k] for k in SHAPE}, tendon_friction=reading)


def controller_parameters(values: Mapping[str, float]) -> RigParameters:
    """The controllers' model of the same rig: its mass, inertia and muscle geometry (their models are friction-free)."""
    return RigParameters(**_geometry(values))


def gain_sets(values: Mapping[str, float]):
    """``(CFCGains, DSCGains, AdaptiveGains)`` of ``values`` (the defaults elsewhere)."""
    from controllers.gain_sets import AdaptiveGains, CFCGains, DSCGains

    q = _values(values)
    cfc = CFCGains(P=q["cfc.P"], D=q["cfc.D"], kp=q["cfc.kp"], ki=q["cfc.ki"])
    dsc = DSCGains(**{k: q[f"dsc.{k}"] for k in ("Lambda1", "K_d", "Lambda2", "Lambda3", "mu1", "mu2")})
    adaptive = AdaptiveGains(Gamma_JF=q["adsc.Gamma_JF"], Gamma_MF=q["adsc.Gamma_MF"], r_dead=q["adsc.r_dead"])
    return cfc, dsc, adaptive


def scenario_run(values: Mapping[str, float], key: str, reading: str, stop_time: float = 15.0) -> dict[str, Any]:
    """The arguments of :func:`cosim.run` that run scenario ``key`` (``"high-dsc"``, ...) through the FMUs with ``values``: ``cosim.run(**scenario_run(...))``.

    The overrides set the rig quantities on the plant and on the central controller (which holds its
    own model of the rig), the gains on the controllers, and the reading of eq. 58.
    """
    from ..api import tendon_friction_overrides

    loop, friction = SCENARIOS[key]
    g = _geometry(values)
    q = _values(values)
    body = {"m": float(g["m"])}
    body.update({f"c[{k + 1}]": float(g["c"][k]) for k in range(3)})
    body.update({f"H[{j + 1},{k + 1}]": float(g["H"][j, k]) for j in range(3) for k in range(3)})
    for name, points in (("o", g["origins"]), ("p", g["insertions"])):
        body.update({f"{name}[{i + 1},{k + 1}]": float(points[i, k]) for i in range(points.shape[0]) for k in range(3)})
    overrides: dict[str, float | int] = {f"plant.{k}": v for k, v in body.items()}
    overrides.update({f"plant.{k}": float(q[k]) for k in SHAPE})
    overrides.update({f"{loop}.{k}": v for k, v in body.items()})
    overrides.update(tendon_friction_overrides(reading))
    cfc, dsc, adaptive = gain_sets(values)
    if loop == "cfc":
        overrides.update({"cfc.P": cfc.P, "cfc.D": cfc.D, "muscles.kp": cfc.kp, "muscles.ki": cfc.ki})
    else:
        overrides.update({f"{loop}.Lambda1": dsc.Lambda1, f"{loop}.K_d": dsc.K_d})
        overrides.update({f"muscles.{k}": getattr(dsc, k) for k in ("Lambda2", "Lambda3", "mu1", "mu2")})
    if loop == "adsc":
        overrides.update({"adsc.Gamma_JF": adaptive.Gamma_JF, "adsc.Gamma_MF": adaptive.Gamma_MF, "adsc.r_dead": adaptive.r_dead})
    return {"loop": loop, "friction": friction, "overrides": overrides, "layout": "bank", "stop_time": stop_time}


@functools.cache
def _paper_trajectory():
    """The paper's trajectory as the Reference FMU of the shipped rig runs it (whatever the rig's size)."""
    from controllers.feasibility import default_trajectory
    from plant import load_rig

    return default_trajectory(load_rig("paper")).trajectory


def run_scenario(values: Mapping[str, float], key: str, reading: str, stop_time: float = 15.0) -> dict[str, Any]:
    """One scenario with ``values``, the loop called directly (on a worker): its mean error (rad), mean and peak ``|v|`` (V), whether it kept its trajectory; or ``failed``."""
    from .. import direct

    loop, friction = SCENARIOS[key]
    cfc, dsc, adaptive = gain_sets(values)
    try:
        result = direct.run_direct(
            loop,
            stop_time=stop_time,
            trajectory=_paper_trajectory(),
            plant_params=rig_parameters(values, friction, reading),
            controller_params=controller_parameters(values),
            cfc=cfc,
            dsc=dsc,
            adaptive=adaptive,
        )
        m = result.metrics()
    except (ValueError, ArithmeticError, RuntimeError, np.linalg.LinAlgError) as failure:
        return {"failed": f"{type(failure).__name__}: {failure}".splitlines()[0][:300]}
    error = m["mean_error"] if math.isfinite(m["mean_error"]) else FAILED_ERROR
    return {"mean_error": float(error), "mean_effort": float(m["mean_effort"]), "max_effort": float(m["max_effort"]), "kept": not m["diverged"]}


def misfit(errors: Mapping[str, float], keys: Sequence[str]) -> float:
    """Mean square of ``ln(error / paper)`` over the scenarios ``keys`` (the objective)."""
    return float(np.mean([math.log(max(errors[k], 1e-9) / _paper(k)) ** 2 for k in keys]))


def _paper(key: str) -> float:
    loop, friction = SCENARIOS[key]
    return PAPER[friction][loop]


def factors(errors: Mapping[str, float], keys: Sequence[str]) -> dict[str, float]:
    """``max``: every number within this factor of the paper's; ``rms``: ``exp`` of the root mean square of the log ratios."""
    logs = [abs(math.log(max(errors[k], 1e-9) / _paper(k))) for k in keys]
    return {"max": math.exp(max(logs)), "rms": math.exp(math.sqrt(float(np.mean(np.square(logs)))))}


def constraints(values: Mapping[str, float], runs: Mapping[str, dict]) -> dict[str, float]:
    """The protocol's constraints of one trial, met when <= 0: every run ran and kept its trajectory, the insertions on the link, efforts within :data:`EFFORT_SPAN` at each preset."""
    q = _values(values)
    out = {"kept": float(sum("failed" in r or not r["kept"] for r in runs.values())), "insertions": q["insertions.z"] - q["link.length"]}
    for friction in ("low", "high"):
        here = [r for k, r in runs.items() if SCENARIOS[k][1] == friction]
        if len(here) > 1:
            efforts = [r.get("mean_effort", math.nan) for r in here]
            out[f"effort_{friction}"] = max(efforts) / max(min(efforts), 1e-9) - EFFORT_SPAN if all(map(math.isfinite, efforts)) else 1.0
    return out


def parse_bounds(texts: Sequence[str]) -> dict[str, tuple[float, float]]:
    """``["link.mass=0.5,2", ...]`` as bounds; a one-line ``ValueError`` for an unknown quantity, a bad number, a lower bound above the upper or outside what the quantity allows."""
    known = {q.name: q for q in (*RIG_QUANTITIES, *GAIN_QUANTITIES)}
    out = {}
    for text in texts:
        name, _, rest = text.partition("=")
        name = name.strip()
        if name not in known:
            raise ValueError(f"--bound {text!r}: no quantity {name!r}; the study searches {', '.join(known)}")
        try:
            low, high = (float(x) for x in rest.split(","))
        except ValueError:
            raise ValueError(f"--bound {text!r}: give two numbers, NAME=LOW,HIGH") from None
        q = known[name]
        if not low < high:
            raise ValueError(f"--bound {name}: lower bound {low:g} is not below the upper bound {high:g}")
        lowest, highest, closed = q.allowed
        if (low < lowest or (low == lowest and not closed)) or high > highest or (q.log and low <= 0.0):
            allowed = f"{'[' if closed and not q.log else '('}{lowest:g}, {highest:g}]"
            raise ValueError(f"--bound {name}: [{low:g}, {high:g}] leaves the values it can take, {allowed} {q.unit}")
        out[name] = (low, high)
    return out


def _space(fit: str, bounds: Mapping[str, tuple[float, float]]) -> list[Quantity]:
    loops = {SCENARIOS[k][0] for k in FITS[fit]}
    prefixes = tuple(p for loop in loops for p in LOOP_QUANTITIES[loop])
    chosen = [*RIG_QUANTITIES, *(q for q in GAIN_QUANTITIES if q.name.startswith(prefixes))]
    return [Quantity(q.name, *bounds.get(q.name, (q.low, q.high)), q.log, q.reference, q.unit, q.allowed) for q in chosen]


def _tag(space: Sequence[Quantity], keys: Sequence[str], reading: str, stop_time: float) -> str:
    text = json.dumps({"space": [(q.name, q.low, q.high, q.log) for q in space], "keys": list(keys), "reading": reading, "stop_time": stop_time, "span": EFFORT_SPAN, "version": 2})
    return hashlib.sha1(text.encode()).hexdigest()[:8]


def _factor(trial) -> float:
    """A completed trial's ``exp(rms ln(error / paper))``."""
    return math.exp(math.sqrt(trial.value or 0.0))


class Search:
    """One Optuna study of a fit under one reading: ask value sets in batches, tell their runs (kept in the trial)."""

    def __init__(self, fit: str, reading: str, seed: int, space: Sequence[Quantity], storage, stop_time: float, startup: int) -> None:
        import optuna
        from optuna.distributions import BaseDistribution, FloatDistribution
        from optuna.trial import TrialState

        optuna.logging.set_verbosity(optuna.logging.WARNING)
        self.fit, self.reading, self.seed, self.space, self.keys = fit, reading, seed, list(space), FITS[fit]
        self.distributions: dict[str, BaseDistribution] = {q.name: FloatDistribution(q.low, q.high, log=q.log) for q in self.space}
        sampler = optuna.samplers.TPESampler(seed=seed, multivariate=True, constant_liar=True, n_startup_trials=startup)
        name = f"{fit}-{reading}-seed{seed}@{_tag(self.space, self.keys, reading, stop_time)}"
        self.study = optuna.create_study(study_name=name, storage=storage, direction="minimize", sampler=sampler, load_if_exists=True)
        for t in self.study.get_trials(deepcopy=False, states=(TrialState.RUNNING,)):  # asked by a process that was stopped: asked again
            self.study.tell(t.number, state=TrialState.FAIL)
        if not self.study.get_trials(deepcopy=False):
            self.study.enqueue_trial({q.name: float(np.clip(q.reference, q.low, q.high)) for q in self.space})

    @property
    def label(self) -> str:
        return f"{self.fit} ({self.reading})" if self.fit != "low" else "low"

    @property
    def done(self) -> int:
        from optuna.trial import TrialState

        return len(self.study.get_trials(deepcopy=False, states=(TrialState.COMPLETE,)))  # a FAIL: asked by a process that was stopped

    def ask(self, n: int) -> list:
        return [self.study.ask(self.distributions) for _ in range(n)]

    def tell(self, trial, runs: dict[str, dict]) -> None:

        trial.set_user_attr("runs", runs)
        failed = [r["failed"] for r in runs.values() if "failed" in r]
        if failed:  # a rig that cannot run the trajectory: infeasible, and the sampler learns where
            trial.set_user_attr("failed", failed[0])
        found = constraints(trial.params, runs)
        trial.set_user_attr("constraints", list(found.values()))
        for key, value in found.items():
            trial.set_constraint(key, value)
        self.study.tell(trial, misfit({k: r.get("mean_error", FAILED_ERROR) for k, r in runs.items()}, self.keys))

    def feasible(self) -> list:
        """The completed trials that meet every constraint, in order."""
        from optuna.trial import TrialState

        return [t for t in self.study.get_trials(deepcopy=False, states=(TrialState.COMPLETE,)) if max(t.user_attrs["constraints"]) <= 0.0]

    def best(self):
        """The best feasible trial, or None."""
        trials = self.feasible()
        return min(trials, key=lambda t: t.value) if trials else None

    def best_factor(self) -> float:
        """The best feasible trial's ``exp(rms)`` factor (inf while none is feasible)."""
        best = self.best()
        return _factor(best) if best is not None else math.inf

    def best_so_far(self) -> list[float]:
        """The best feasible ``exp(rms)`` factor after each trial."""
        from optuna.trial import TrialState

        best, out = math.inf, []
        for t in self.study.get_trials(deepcopy=False, states=(TrialState.COMPLETE,)):
            if max(t.user_attrs["constraints"]) <= 0.0:
                best = min(best, _factor(t))
            out.append(best)
        return out


def agree(searches: Sequence[Search]) -> bool:
    """Whether the independent searches of one fit found the same best ``exp(rms)`` factor within :data:`AGREEMENT`."""
    found = [s.best_factor() for s in searches]
    return all(math.isfinite(f) for f in found) and max(found) / min(found) <= AGREEMENT


def _evaluate(client, requests: list[tuple[dict, str, str]], stop_time: float) -> list[dict]:
    """Run ``(values, scenario key, reading)`` requests on Dask, one task each, in order."""
    futures = client.map(run_scenario, [r[0] for r in requests], [r[1] for r in requests], [r[2] for r in requests], [stop_time] * len(requests), pure=False)
    return client.gather(futures)


def _search_until(searches: list[Search], n_trials: int, batch: int, stop_time: float, client, log, deadline: float | None, start: float) -> bool:
    """Ask-and-tell rounds over every search at once until each has ``n_trials``; False when ``deadline`` passed first."""
    while True:
        if not any(s.done < n_trials for s in searches):
            return True
        if deadline is not None and time.perf_counter() > deadline:
            return False
        asked = [(s, t) for s in searches if s.done < n_trials for t in s.ask(min(batch, n_trials - s.done))]
        requests = [(t.params, key, s.reading) for s, t in asked for key in s.keys]
        results = iter(_evaluate(client, requests, stop_time))
        for s, t in asked:
            s.tell(t, {key: next(results) for key in s.keys})
        if log:
            best = ", ".join(f"{s.label} {s.seed}: {s.done} trials, x{s.best_factor():.2f}" for s in searches)
            log(f"calibrate: {best}; {time.perf_counter() - start:.0f} s")


def _on_bound(params: Mapping[str, float], space: Sequence[Quantity]) -> list[str]:
    out = []
    for q in space:
        if q.name in params:
            scale = math.log if q.log else float
            x = (scale(params[q.name]) - scale(q.low)) / (scale(q.high) - scale(q.low))
            if x < BOUND_MARGIN or x > 1.0 - BOUND_MARGIN:
                out.append(q.name)
    return out


def calibrate_study(
    out: str | Path = "docs/calibration",
    quick: bool = False,
    scheduler: str | None = None,
    workers: int = 2,
    log: Callable[[str], None] | None = print,
    trials: int | None = None,
    max_trials: int | None = None,
    minutes: float | None = None,
    readings: Sequence[str] = READINGS,
    bounds: Mapping[str, tuple[float, float]] | None = None,
) -> dict:
    """Search the open quantities for the paper's five numbers; write ``calibration.json``, ``calibration.png``, ``profiles.png`` and ``REPORT.md`` into ``out``; return the study.

    Per reading of eq. 58 (``readings``), the fits of :data:`FITS` (the low-friction fit once: with
    ``mu_c = 0`` both readings are the same plant), two searches each of ``trials`` trials (default
    400; ``quick``: 6 trials of 2 s runs), then up to ``max_trials`` for the fits whose searches still
    disagree, stopping between rounds after ``minutes``. ``bounds`` replaces quantities' bounds
    (:func:`parse_bounds`).
    """
    from .sweep import _client

    for reading in readings:
        if reading not in READINGS:
            raise ValueError(f"reading of eq. 58 must be one of {', '.join(READINGS)}, got {reading!r}")
    bounds = dict(bounds or {})
    stop_time, n_trials, batch, startup = (2.0, trials or 6, 3, 3) if quick else (15.0, trials or 400, 8, 40)
    max_trials = max(n_trials, max_trials or n_trials)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    from .tune import journal_storage

    storage = journal_storage(out / "calibrate.journal")
    plan = [(fit, reading) for reading in readings for fit in ("all", "high")] + [("low", readings[0])]
    groups = {(fit, reading): [Search(fit, reading, seed, _space(fit, bounds), storage, stop_time, startup) for seed in (0, 1)] for fit, reading in plan}
    start = time.perf_counter()
    deadline = start + 60.0 * minutes if minutes else None
    client, cluster = _client(scheduler, workers)
    try:
        every = [s for g in groups.values() for s in g]
        stopped = "trials" if _search_until(every, n_trials, batch, stop_time, client, log, deadline, start) else "time limit"
        while stopped == "trials":
            apart = [k for k, g in groups.items() if not agree(g) and min(s.done for s in g) < max_trials]
            if not apart:
                stopped = "agreement" if all(agree(g) for g in groups.values()) else "max trials"
                break
            more = [s for k in apart for s in groups[k]]
            target = min(max_trials, max(s.done for s in more) + EXTEND)
            if log:
                log(f"calibrate: searches still apart: {', '.join(groups[k][0].label for k in apart)}; to {target} trials")
            if not _search_until(more, target, batch, stop_time, client, log, deadline, start):
                stopped = "time limit"
        search_seconds = time.perf_counter() - start
        study = _summarise(groups, readings, stop_time, quick, stopped, search_seconds, client, bounds)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    _through_fmus(study, log)
    write_report(study, out)
    if log:
        log(f"wrote {out / 'REPORT.md'}, {out / 'calibration.json'}, {out / 'calibration.png'} and {out / 'profiles.png'}")
    return study


def _best_of(group: Sequence[Search]):
    """The better search's best trial of a fit, and that search."""
    found = [(s.best(), s) for s in group]
    found = [(t, s) for t, s in found if t is not None]
    return min(found, key=lambda f: f[0].value) if found else (None, None)


def _importances(group: Sequence[Search]) -> dict[str, float]:
    """PED-ANOVA importances of the quantities (Optuna's evaluator: how differently each is distributed among the best trials than among all) over both searches' feasible trials."""
    import optuna

    trials = [t for s in group for t in s.feasible()]
    if len(trials) < 10:
        return {}
    pooled = optuna.create_study(direction="minimize")
    pooled.add_trials(trials)
    try:
        found = optuna.importance.get_param_importances(pooled, evaluator=optuna.importance.PedAnovaImportanceEvaluator())
    except (ImportError, RuntimeError, ValueError):  # too few distinct trials
        return {}
    return {k: float(v) for k, v in found.items()}


def _profiles(group: Sequence[Search], space: Sequence[Quantity], bins: int = 12) -> dict[str, dict[str, Any]]:
    """Per quantity, the best feasible ``exp(rms)`` factor found with the quantity in each of ``bins`` equal parts of its range (sampling scale)."""
    trials = [t for s in group for t in s.feasible()]
    out = {}
    for q in space:
        edges = np.geomspace(q.low, q.high, bins + 1) if q.log else np.linspace(q.low, q.high, bins + 1)
        best = [math.inf] * bins
        for t in trials:
            k = min(int(np.searchsorted(edges, t.params[q.name], side="right")) - 1, bins - 1)
            best[max(k, 0)] = min(best[max(k, 0)], _factor(t))
        centres = np.sqrt(edges[:-1] * edges[1:]) if q.log else (edges[:-1] + edges[1:]) / 2
        out[q.name] = {"centres": [float(c) for c in centres], "best": [None if not math.isfinite(b) else float(b) for b in best]}
    return out


#: The controllers run at both presets: their error's growth from low to high friction is what a rig has to give.
BOTH_PRESETS = ("cfc", "dsc")


def _growth(group: Sequence[Search]) -> dict[str, list[float]]:
    """Per controller run at both presets, the range (min, median, max) over both searches' feasible trials of its error at high friction over its error at low."""
    trials = [t for s in group for t in s.feasible()]
    out = {}
    for loop in BOTH_PRESETS:
        ratios = [
            t.user_attrs["runs"][f"high-{loop}"]["mean_error"] / t.user_attrs["runs"][f"low-{loop}"]["mean_error"]
            for t in trials
            if f"low-{loop}" in t.user_attrs["runs"] and f"high-{loop}" in t.user_attrs["runs"]
        ]
        if ratios:
            out[loop] = [float(np.min(ratios)), float(np.median(ratios)), float(np.max(ratios))]
    return out


def _trial_hours(groups) -> float:
    """Wall time (h) from the first trial's start to the last trial's end over every search (the journal's, across the runs that continued it)."""
    times = [(t.datetime_start, t.datetime_complete) for g in groups.values() for s in g for t in s.study.get_trials(deepcopy=False) if t.datetime_start and t.datetime_complete]
    return (max(b for _, b in times) - min(a for a, _ in times)).total_seconds() / 3600.0 if times else 0.0


def _summarise(groups, readings, stop_time, quick, stopped, search_seconds, client, bounds) -> dict:
    """Bests, agreement, importances, profiles; the held-out runs of the one-preset fits (on Dask)."""
    study: dict[str, Any] = {
        "paper": {k: _paper(k) for k in SCENARIOS},
        "shipped": {},
        "stop_time": stop_time,
        "quick": quick,
        "search_stopped": stopped,
        "search_minutes": search_seconds / 60.0,
        "trial_hours": _trial_hours(groups),
        "effort_span": EFFORT_SPAN,
        "bounds": {q.name: [q.low, q.high] for q in _space("all", bounds)},
        "log_scale": [q.name for q in _space("all", bounds) if q.log],
        "fits": {},
    }
    held_requests: list[tuple[dict, str, str]] = []
    held_owner: list[tuple[str, str]] = []
    shipped_requests: list[tuple[dict, str, str]] = [({}, key, reading) for reading in readings for key in SCENARIOS]
    for (fit, reading), group in groups.items():
        best, search = _best_of(group)
        space = group[0].space
        entry: dict[str, Any] = {
            "fit": fit,
            "reading": reading,
            "keys": list(FITS[fit]),
            "trials": [s.done for s in group],
            "feasible": [len(s.feasible()) for s in group],
            "agree": agree(group),
            "best_factors": [s.best_factor() for s in group],
            "convergence": [s.best_so_far() for s in group],
            "searches": [
                {"seed": s.seed, "values": dict(b.params), "errors": {k: r["mean_error"] for k, r in b.user_attrs["runs"].items()}} if (b := s.best()) is not None else {"seed": s.seed, "values": None}
                for s in group
            ],
            "importances": _importances(group),
            "growth": _growth(group),
            "profiles": _profiles(group, space),
        }
        if best is not None:
            runs = best.user_attrs["runs"]
            errors = {k: r["mean_error"] for k, r in runs.items()}
            entry.update(
                values=dict(best.params),
                seed=search.seed,
                errors=errors,
                efforts={k: r["mean_effort"] for k, r in runs.items()},
                factors=factors(errors, FITS[fit]),
                on_bound=_on_bound(best.params, space),
            )
            others = [k for k in SCENARIOS if k not in FITS[fit]]
            for key in others:
                for r in readings if fit == "low" else (reading,):
                    held_requests.append((dict(best.params), key, r))
                    held_owner.append((f"{fit}-{reading}", f"{key}@{r}"))
        study["fits"][f"{fit}-{reading}"] = entry
    results = _evaluate(client, held_requests + shipped_requests, stop_time)
    for (name, label), result in zip(held_owner, results[: len(held_requests)]):
        study["fits"][name].setdefault("held_out", {})[label] = result
    for (_, key, reading), result in zip(shipped_requests, results[len(held_requests) :]):
        study["shipped"].setdefault(reading, {})[key] = result
    return study


def _through_fmus(study: dict, log) -> None:
    """Run each reading's best set of the five-number fit through the FMUs (:func:`cosim.run`): the numbers ``calibration.json`` states."""
    from ..api import run

    study["scenarios"] = {}
    for entry in study["fits"].values():
        if entry["fit"] != "all" or "values" not in entry:
            continue
        scenarios = {}
        for key in SCENARIOS:
            arguments = scenario_run(entry["values"], key, entry["reading"], study["stop_time"])
            metrics = run(**arguments).metrics
            scenarios[key] = {"run": arguments, "mean_error": metrics["mean_error"], "mean_effort": metrics["mean_effort"], "paper": _paper(key)}
            if log:
                log(f"calibrate: {LABELS[SCENARIOS[key][0]]} at {SCENARIOS[key][1]} friction ({entry['reading']}), through the FMUs: {metrics['mean_error']:.4f} rad (paper {_paper(key)})")
        entry["fmu"] = scenarios
        entry["fmu_factors"] = factors({k: s["mean_error"] for k, s in scenarios.items()}, tuple(SCENARIOS))
    fitted = [e for e in study["fits"].values() if "fmu" in e]
    if fitted:
        best = min(fitted, key=lambda e: e["fmu_factors"]["rms"])
        study["best_reading"] = best["reading"]
        study["scenarios"] = best["fmu"]


def write_report(study: dict, out: str | Path) -> None:
    """Write ``calibration.json``, ``calibration.png``, ``profiles.png`` and ``REPORT.md`` of a study into ``out``."""
    out = Path(out)
    (out / "calibration.json").write_text(json.dumps(study, indent=1, default=_json) + "\n")
    _plot(study, out / "calibration.png")
    _plot_profiles(study, out / "profiles.png")
    (out / "REPORT.md").write_text(_report(study))


def _json(value):
    if isinstance(value, float) and not math.isfinite(value):
        return None
    raise TypeError(f"not JSON: {value!r}")


def _plot(study: dict, path: Path) -> None:
    """The five errors (paper, shipped rig, each reading's calibrated set through the FMUs) and each search's best-so-far."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    keys = list(SCENARIOS)
    fig, (ax, conv) = plt.subplots(1, 2, figsize=(12, 4.6), gridspec_kw={"width_ratios": [1.3, 1]})
    series = [("paper", [study["paper"][k] for k in keys], "black")]
    for reading, runs in study["shipped"].items():
        series.append((f"shipped rig, default gains ({reading})", [runs[k]["mean_error"] if "mean_error" in runs[k] else np.nan for k in keys], "0.6" if reading == "loss" else "0.8"))
    for entry in study["fits"].values():
        if "fmu" in entry:
            series.append(
                (f"calibrated ({entry['reading']}), x{entry['fmu_factors']['max']:.2f}", [entry["fmu"][k]["mean_error"] for k in keys], "tab:blue" if entry["reading"] == "loss" else "tab:orange")
            )
    width = 0.8 / len(series)
    for n, (label, values, colour) in enumerate(series):
        ax.bar(np.arange(len(keys)) + (n - (len(series) - 1) / 2) * width, values, width, label=label, color=colour)
    ax.set_yscale("log")
    ax.set_xticks(range(len(keys)), [f"{LABELS[SCENARIOS[k][0]]}\n{SCENARIOS[k][1]} friction" for k in keys], fontsize=8)
    ax.set_ylabel("mean position error (rad)")
    ax.set_title("The paper's five numbers", fontsize=10)
    ax.legend(fontsize=7)
    for name, entry in study["fits"].items():
        for seed, curve in enumerate(entry["convergence"]):
            values = [c if c is not None and math.isfinite(c) else np.nan for c in curve]
            conv.plot(range(1, len(values) + 1), values, label=f"{name}, search {seed}", lw=1.2, ls="-" if seed == 0 else "--")
    if any(c is not None and math.isfinite(c) for e in study["fits"].values() for curve in e["convergence"] for c in curve):
        conv.set_yscale("log")
    conv.set_xlabel("trials")
    conv.set_ylabel("best exp(rms ln(error / paper))")
    conv.set_title("Best so far, each search", fontsize=10)
    conv.legend(fontsize=6, ncol=2)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _plot_profiles(study: dict, path: Path) -> None:
    """Per quantity, the best factor reached with it in each part of its range: flat where the fit does not care."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import FormatStrFormatter, NullFormatter

    fits = [(n, e) for n, e in study["fits"].items() if e["fit"] == "all"]
    names = list(next(iter(fits))[1]["profiles"]) if fits else []
    cols = 6
    rows = max(1, math.ceil(len(names) / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(2.6 * cols, 2.1 * rows), squeeze=False)
    for ax, name in zip(axes.flat, names):
        for _, entry in fits:
            profile = entry["profiles"][name]
            ax.plot(profile["centres"], [b if b is not None else np.nan for b in profile["best"]], marker=".", label=entry["reading"])
            if "values" in entry:
                ax.axvline(entry["values"][name], color="tab:blue" if entry["reading"] == "loss" else "tab:orange", lw=0.8, ls=":")
        if name in study["log_scale"]:
            ax.set_xscale("log")
            ax.xaxis.set_minor_formatter(NullFormatter())
        if any(b is not None for _, e in fits for b in e["profiles"][name]["best"]):
            ax.set_yscale("log")
            ax.yaxis.set_major_formatter(FormatStrFormatter("%g"))
            ax.yaxis.set_minor_formatter(FormatStrFormatter("%g"))
        ax.set_title(name, fontsize=8)
        ax.tick_params(labelsize=6)
    for ax in list(axes.flat)[len(names) :]:
        ax.axis("off")
    if names:
        axes.flat[0].legend(fontsize=6)
        axes.flat[0].set_ylabel("best factor", fontsize=7)
    fig.suptitle("Best exp(rms) factor of the five-number fit with each quantity in each part of its range (dotted: the best set)", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def _report(study: dict) -> str:
    keys = list(SCENARIOS)
    lines = [
        "# Calibrating the quantities the paper leaves open",
        "",
        f"`cosim study calibrate`{' --quick' if study['quick'] else ''}: {study['stop_time']:g} s runs; the trials span {study['trial_hours']:.2f} h of wall time "
        f"(first to last, over every run of the command that continued the journal{_last_run(study)}). Objective: the mean square of ln(error / paper) over the fitted numbers; factors are exp(max |ln|) "
        f"(every number within it) and exp(rms). Protocol: one gain set per controller for both presets, the adaptive DSC on DSC's gains plus its "
        f"adaptation rates and dead zone, mean |v| within x{study['effort_span']:g} at each preset, every run keeps its trajectory.",
        "",
        "![calibration](calibration.png)",
        "",
        "## The five numbers",
        "",
        "| scenario | paper | "
        + " | ".join(f"shipped ({r})" for r in study["shipped"])
        + " | "
        + " | ".join(f"calibrated ({e['reading']}, FMUs)" for e in study["fits"].values() if "fmu" in e)
        + " |",
        "| --- " * (2 + len(study["shipped"]) + sum("fmu" in e for e in study["fits"].values())) + "|",
    ]
    for k in keys:
        cells = [f"{LABELS[SCENARIOS[k][0]]}, {SCENARIOS[k][1]}", f"{study['paper'][k]:g}"]
        cells += [f"{runs[k].get('mean_error', float('nan')):.4f}" for runs in study["shipped"].values()]
        cells += [f"{e['fmu'][k]['mean_error']:.4f}" for e in study["fits"].values() if "fmu" in e]
        lines.append("| " + " | ".join(cells) + " |")
    lines += [
        "",
        "## Each fit",
        "",
        "| fit | trials per search | feasible | best factor per search (rms) | agree | best: max factor | rms factor | on a bound |",
        "| --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    for name, e in study["fits"].items():
        best = e.get("factors", {})
        lines.append(
            f"| {name} | {', '.join(map(str, e['trials']))} | {', '.join(map(str, e['feasible']))} | {', '.join(f'{f:.3f}' for f in e['best_factors'])} | "
            f"{'yes' if e['agree'] else 'no'} | {best.get('max', float('nan')):.3f} | {best.get('rms', float('nan')):.3f} | {', '.join(e.get('on_bound', [])) or '-'} |"
        )
    lines += ["", "## The best sets", "", "| quantity | unit | bounds | shipped | " + " | ".join(n for n, e in study["fits"].items() if "values" in e) + " |"]
    lines.append("| --- " * (4 + sum("values" in e for e in study["fits"].values())) + "|")
    for q in (*RIG_QUANTITIES, *GAIN_QUANTITIES):
        low, high = study["bounds"][q.name]
        cells = [q.name, q.unit, f"{low:g} - {high:g}", f"{q.reference:g}"] + [f"{e['values'][q.name]:.4g}" if q.name in e["values"] else "-" for e in study["fits"].values() if "values" in e]
        lines.append("| " + " | ".join(cells) + " |")
    lines += ["", "## Held out", "", "Each one-preset fit's best set run on the other preset (the adaptive DSC of the low-friction fit with the default adaptation rates).", ""]
    lines += ["| fit | scenario | reading | error (rad) | paper | ratio |", "| --- | --- | --- | --- | --- | --- |"]
    for name, e in study["fits"].items():
        for label, r in e.get("held_out", {}).items():
            key, _, reading = label.partition("@")
            error = r.get("mean_error", float("nan"))
            lines.append(f"| {name} | {LABELS[SCENARIOS[key][0]]}, {SCENARIOS[key][1]} | {reading} | {error:.4f} | {_paper(key):g} | {error / _paper(key):.2f} |")
    lines += ["", "## Growth from low to high friction", "", "Each controller's error at high friction over its error at low, over every trial of the five-number fits that keeps the protocol.", ""]
    lines += ["| fit | controller | least | median | most | paper |", "| --- | --- | --- | --- | --- | --- |"]
    for name, e in study["fits"].items():
        for loop, (least, median, most) in e.get("growth", {}).items():
            lines.append(f"| {name} | {LABELS[loop]} | {least:.2f} | {median:.2f} | {most:.2f} | {PAPER['high'][loop] / PAPER['low'][loop]:.2f} |")
    lines += [
        "",
        "## What the fit needs",
        "",
        "PED-ANOVA importance of each quantity for the objective (Optuna's: how differently it is distributed among the best tenth of the trials than among all), over both searches' feasible trials of each five-number fit; the profiles show the best factor reached with a quantity in each part of its range.",
        "",
    ]
    fits = [(n, e) for n, e in study["fits"].items() if e["fit"] == "all" and e["importances"]]
    if fits:
        lines += ["| quantity | " + " | ".join(n for n, _ in fits) + " |", "| --- " * (1 + len(fits)) + "|"]
        for q in (*RIG_QUANTITIES, *GAIN_QUANTITIES):
            lines.append(f"| {q.name} | " + " | ".join(f"{e['importances'].get(q.name, 0.0):.3f}" for _, e in fits) + " |")
    lines += ["", "![profiles](profiles.png)", "", "## The answer", "", answer(study), ""]
    return "\n".join(lines)


def _last_run(study: dict) -> str:
    """What the run that wrote the report searched (nothing, when it only reported on a journal)."""
    return f"; the last searched {study['search_minutes']:.0f} min and stopped by {study['search_stopped']}" if study["search_minutes"] >= 0.5 else ""


def answer(study: dict) -> str:
    """The study's answer in one paragraph, from its numbers."""
    fitted = [e for e in study["fits"].values() if "fmu" in e]
    if not fitted:
        return "No set within the bounds met the protocol's constraints."
    best = min(fitted, key=lambda e: e["fmu_factors"]["rms"])
    errors = {k: s["mean_error"] for k, s in best["fmu"].items()}
    worst = max(SCENARIOS, key=lambda k: abs(math.log(errors[k] / _paper(k))))
    factor = best["fmu_factors"]["max"]
    verdict = "reproduces the paper's table with" if factor <= 1.25 else "does not reproduce the paper's table; the closest it comes is"
    bound = f"; its set has {', '.join(best['on_bound'])} on a bound" if best.get("on_bound") else ""
    agreed = "the two searches agree" if best["agree"] else "the two searches do not agree yet"
    text = (
        f"Under the {best['reading']} reading of eq. 58 (the closer one), a rig within the bounds {verdict} every number within a factor "
        f"{factor:.2f} (rms {best['fmu_factors']['rms']:.2f}); the farthest is {LABELS[SCENARIOS[worst][0]]} at {SCENARIOS[worst][1]} friction, "
        f"{errors[worst]:.4f} rad against {_paper(worst):g}{bound} ({agreed}; {', '.join(map(str, best['trials']))} trials)."
    )
    alone = {n: e["factors"]["max"] for n, e in study["fits"].items() if e["fit"] != "all" and "factors" in e}
    if alone:
        text += " One preset at a time is another matter: " + ", ".join(f"the {n} fit comes within {f:.2f}" for n, f in alone.items()) + "."
    ranges = {}
    for loop in BOTH_PRESETS:
        found = [e["growth"][loop] for e in study["fits"].values() if loop in e.get("growth", {})]
        if found:
            ranges[loop] = (min(f[0] for f in found), max(f[2] for f in found))

    def outside(loop: str) -> float:  # how far (in log) the paper's growth lies outside the range the trials span
        paper, (low, high) = PAPER["high"][loop] / PAPER["low"][loop], ranges[loop]
        return max(math.log(low / paper), math.log(paper / high), 0.0)

    if ranges and factor > 1.25 and max(map(outside, ranges)) > 0.0:
        loop = max(ranges, key=outside)
        paper, (low, high) = PAPER["high"][loop] / PAPER["low"][loop], ranges[loop]
        bound = f"at least {low:.1f}" if paper < low else f"at most {high:.1f}"
        text += (
            f" What one rig and one gain set cannot give is {LABELS[loop]}'s growth from low to high friction: the paper's error grows {paper:.2f} times, "
            f"and in every trial of the five-number fits that keeps the protocol it grows {bound} times."
        )
    return text

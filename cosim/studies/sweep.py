"""Parameter sweeps and Monte Carlo studies on Dask: ``cosim sweep``.

Every point is an independent co-simulation. Each Dask worker extracts the FMUs
once and keeps its loaded master, resetting the instances (``fmi2Reset``)
between runs. A run that fails is a row with its error, not a failed sweep.
By default a local cluster of worker processes runs the points; ``scheduler``
names an existing Dask scheduler instead.
"""

from __future__ import annotations

import csv
import itertools
import json
import math
import re
import sys
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

__all__ = ["METRICS", "Point", "SweepInterrupted", "as_table", "grid_points", "parse_distribution", "read_journal", "run_point", "sample_points", "sweep", "write_sweep"]

METRICS = ("mean_error", "rms_error", "max_error", "mean_velocity_error", "mean_effort", "max_effort", "voltage_noise", "qp_fallbacks")


@dataclass(frozen=True)
class Point:
    """One run of a sweep: a loop and the parameter values it overrides."""

    index: int
    loop: str
    friction: str
    overrides: dict = field(default_factory=dict)
    stop_time: float = 15.0
    layout: str = "bank"
    rig: str = "paper"
    #: A CSV trajectory table the Reference FMU follows (its FMUs are built for it), or None.
    trajectory: str | None = None


def grid_points(loop: str, grid: Mapping[str, Sequence[float]], friction: str = "low", stop_time: float = 15.0, layout: str = "bank", rig: str = "paper", trajectory: str | None = None) -> list[Point]:
    """Every combination of the grid's values (``{"dsc.Lambda1": [5, 10, 20], ...}``)."""
    names = list(grid)
    combos = itertools.product(*(list(grid[n]) for n in names)) if names else [()]
    return [Point(k, loop, friction, dict(zip(names, values)), stop_time, layout, str(rig), trajectory) for k, values in enumerate(combos)]


_DISTRIBUTION = re.compile(r"^\s*(uniform|loguniform|normal|choice)\s*\((.*)\)\s*$")


def parse_distribution(text: str) -> Callable[[np.random.Generator], float]:
    """``uniform(a, b)``, ``loguniform(a, b)``, ``normal(mean, std)`` or ``choice(v1, v2, ...)`` as a sampler."""
    match = _DISTRIBUTION.match(text)
    if not match:
        raise ValueError(f"distribution {text!r} must read uniform(a, b), loguniform(a, b), normal(mean, std) or choice(v1, v2, ...)")
    kind, args = match.group(1), [float(a) for a in match.group(2).split(",") if a.strip()]
    if kind == "choice":
        if not args:
            raise ValueError(f"{text!r}: choice needs at least one value")
        return lambda rng: float(args[rng.integers(len(args))])
    if len(args) != 2:
        raise ValueError(f"{text!r}: {kind} takes two numbers")
    a, b = args
    if kind == "uniform":
        return lambda rng: float(rng.uniform(a, b))
    if kind == "loguniform":
        if a <= 0 or b <= 0:
            raise ValueError(f"{text!r}: loguniform bounds must be > 0")
        return lambda rng: float(math.exp(rng.uniform(math.log(a), math.log(b))))
    return lambda rng: float(rng.normal(a, b))


def sample_points(
    loop: str, samples: int, vary: dict[str, str], seed: int = 0, friction: str = "low", stop_time: float = 15.0, layout: str = "bank", rig: str = "paper", trajectory: str | None = None
) -> list[Point]:
    """``samples`` random points, each parameter drawn from its distribution with one seeded generator."""
    if samples < 1:
        raise ValueError(f"samples must be >= 1, got {samples}")
    rng = np.random.default_rng(seed)
    samplers = {name: parse_distribution(text) for name, text in vary.items()}
    return [Point(k, loop, friction, {name: draw(rng) for name, draw in samplers.items()}, stop_time, layout, str(rig), trajectory) for k in range(samples)]


# one loaded master per worker process and system, reused between runs (reset in between)
_MASTERS: dict = {}


def run_point(point: Point, fmu_dir: str) -> dict:
    """Run one point (on a worker); a failure becomes a row with status ``"error"``."""
    from ..api import load_system, metric_outputs, run_on
    from ..master import Master

    key = (point.loop, point.layout, point.rig, fmu_dir)
    row = {"run": point.index, "loop": point.loop, "friction": point.friction, **point.overrides}
    start = time.perf_counter()
    try:
        master = _MASTERS.get(key)
        if master is None:
            master = _MASTERS[key] = Master(load_system(point.loop, point.layout, point.rig), fmu_dir)
        else:
            master.reset()
        result = run_on(master, point.friction, point.overrides, point.stop_time, record=metric_outputs(master.system, master.rig_model))
        row.update({m: result.metrics.get(m, float("nan")) for m in METRICS}, status="ok", error="")
        row.update({m: v for m, v in result.metrics.items() if m not in row})  # the per-joint errors, whether it diverged
        if result.metrics.get("diverged"):
            row.update(status="diverged", error=f"lost its trajectory at t = {result.metrics['diverged_at']:.3f} s")
        elif result.metrics.get("reference_still"):  # no tracking was tested: its error is no tracking error
            row.update({m: float("nan") for m in METRICS if m.endswith("error")}, status="still", error="the reference does not move")
    except Exception as error:  # a failed run is a row, and its master is not reused
        broken = _MASTERS.pop(key, None)
        if broken is not None:
            broken.close()
        row.update({m: float("nan") for m in METRICS}, status="error", error=f"{type(error).__name__}: {error}".replace("\n", " ")[:2000])
    row["seconds"] = time.perf_counter() - start
    return row


def _client(scheduler: str | None, workers: int):
    import dask
    from dask.distributed import Client, LocalCluster

    if scheduler:
        return Client(scheduler), None
    # a worker that dies takes its one running point with it, reported as such, instead of retrying it
    with dask.config.set({"distributed.scheduler.allowed-failures": 0}):
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None)
    return Client(cluster), cluster


class SweepInterrupted(Exception):
    """A sweep stopped by SIGINT or SIGTERM: ``done`` of ``total`` runs finished and are on disk."""

    def __init__(self, signal: int, done: int, total: int) -> None:
        super().__init__(f"interrupted after {done} of {total} runs")
        self.signal, self.done, self.total = signal, done, total

    @property
    def exit_code(self) -> int:
        return 128 + int(self.signal)


def _same_point(row: dict, point: Point) -> bool:
    return row.get("point") == _point_key(point)


def _point_key(point: Point) -> str:
    identity = [point.loop, point.friction, point.overrides, point.stop_time, point.layout, point.rig] + ([point.trajectory] if point.trajectory else [])
    return json.dumps(identity, sort_keys=True, default=float)


def read_journal(path: Path, points: Sequence[Point]) -> dict[int, dict]:
    """The finished rows of an earlier sweep over the same points, by point index (others are ignored)."""
    rows: dict[int, dict] = {}
    if not path.is_file():
        return rows
    by_index = {p.index: p for p in points}
    for line in path.read_text().splitlines():
        try:
            row = json.loads(line)
        except ValueError:  # a line cut short by a crash
            continue
        point = by_index.get(row.get("run"))
        if point is not None and _same_point(row, point):
            rows[point.index] = row
    return rows


def sweep(
    points: Sequence[Point],
    out: str | Path | None = None,
    scheduler: str | None = None,
    workers: int = 2,
    fmu_dir: str | Path | None = None,
    log: Callable[[str], None] | None = print,
    client=None,
    journal: str | Path | None = None,
    resume: bool = False,
) -> list[dict]:
    """Run every point on Dask; return the rows (one per point, in point order) and write ``sweep.csv`` and a figure.

    Every finished run is appended to a journal (``out/sweep.jsonl`` unless ``journal`` says
    otherwise) as it completes, so an interrupted or crashed sweep keeps its finished rows; with
    ``resume`` the points the journal already holds are not run again. A point whose worker
    dies becomes a failed row (``worker died``) and the sweep goes on with a replacement worker.
    SIGINT or SIGTERM stop the cluster cleanly, write the partial table and raise
    :class:`SweepInterrupted`.

    Parameters
    ----------
    points : sequence of Point
    out : path, optional
        Folder for ``sweep.csv``, ``sweep.json``, ``sweep.png`` and the journal.
    scheduler : str, optional
        Address of an existing Dask scheduler; default: a local cluster of ``workers`` processes.
    client : dask.distributed.Client, optional
        A client to reuse (it is left open), instead of making one for this sweep.
    """
    import signal
    import threading

    from dask.distributed import as_completed

    from ..fmucache import project_fmu_dir

    journal = Path(journal) if journal else (Path(out) / "sweep.jsonl" if out is not None else None)
    rows: dict[int, dict] = read_journal(journal, points) if (journal is not None and resume) else {}
    if journal is not None:
        journal.parent.mkdir(parents=True, exist_ok=True)
        if not resume:
            journal.write_text("")
    pending = [p for p in points if p.index not in rows]
    rigs = {(p.rig, p.trajectory) for p in pending}
    if fmu_dir is not None and len(rigs) > 1:
        raise ValueError(f"one fmu_dir holds the FMUs of one rig and trajectory; these points use {sorted(rigs, key=str)}")
    fmu_dirs = {key: str(fmu_dir or project_fmu_dir(progress=log, rig=key[0], trajectory=key[1])) for key in rigs}
    own = client is None
    stop: list[int] = []
    handlers = {}
    if threading.current_thread() is threading.main_thread():

        def request(signum, frame):
            stop.append(signum)
            raise KeyboardInterrupt

        handlers = {sig: signal.signal(sig, request) for sig in (signal.SIGINT, signal.SIGTERM)}
    start = time.perf_counter()
    try:
        client, cluster = _client(scheduler, workers) if own else (client, None)
        try:
            in_flight = max(1, len(client.nthreads()))  # one point per worker: a dying worker takes one point with it
            queue = list(pending)
            futures = {}

            def submit(point):
                future = client.submit(run_point, point, fmu_dirs[(point.rig, point.trajectory)], pure=False)
                futures[future] = point
                return future

            running = as_completed([submit(queue.pop(0)) for _ in range(min(in_flight, len(queue)))])
            for n, future in enumerate(running, start=1):
                point = futures.pop(future)
                try:
                    row = future.result()
                except Exception as error:  # the worker died under it (KilledWorker), or the task could not run
                    row = {"run": point.index, "loop": point.loop, "friction": point.friction, **point.overrides}
                    row.update({m: float("nan") for m in METRICS}, status="error", error=f"worker died ({type(error).__name__}: {error})"[:2000], seconds=float("nan"))
                row["point"] = _point_key(point)
                rows[point.index] = row
                if journal is not None:
                    with open(journal, "a") as f:
                        f.write(json.dumps(row, default=float) + "\n")
                if queue:
                    running.add(submit(queue.pop(0)))
                if log:
                    total = len(pending)
                    bar = "#" * int(25 * n / max(1, total))
                    log(f"\r[{bar:<25}] {n}/{total} runs, {time.perf_counter() - start:.0f} s" + ("\n" if n == total else ""))
        finally:
            if own:
                client.close()
                if cluster is not None:
                    cluster.close()
    except KeyboardInterrupt:
        done = [rows[p.index] for p in points if p.index in rows]
        if out is not None and done:
            write_sweep(done, Path(out))
        raise SweepInterrupted(stop[0] if stop else signal.SIGINT, len(done), len(points)) from None
    finally:
        for sig, handler in handlers.items():
            signal.signal(sig, handler)
    ordered = [rows[p.index] for p in points]
    if out is not None:
        write_sweep(ordered, Path(out))
    return ordered


def write_sweep(rows: list[dict], out: Path) -> None:
    """``sweep.csv`` (one row per run), ``sweep.json`` and ``sweep.png``."""
    out.mkdir(parents=True, exist_ok=True)
    rows = [{k: v for k, v in row.items() if k != "point"} for row in rows]
    columns = list(dict.fromkeys(k for row in rows for k in row))
    with open(out / "sweep.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, columns)
        writer.writeheader()
        writer.writerows(rows)
    (out / "sweep.json").write_text(json.dumps(rows, indent=1) + "\n")
    plot_sweep(rows, out / "sweep.png")


def plot_sweep(rows: list[dict], path: Path) -> None:
    """Mean error against each varied parameter (a heat map for a two-parameter grid)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fixed = {"run", "loop", "friction", "status", "error", "seconds", "diverged", "diverged_at", "saturated_fraction", "trajectory_scale", "trajectory_note", *METRICS}
    params = [k for k in rows[0] if k not in fixed and not k.startswith(("mean_error_", "max_error_"))] if rows else []
    ok = [r for r in rows if r["status"] == "ok"]
    fig, axes = plt.subplots(1, max(1, len(params)), figsize=(4.5 * max(1, len(params)), 3.8), squeeze=False)
    for ax, name in zip(axes[0], params or ["run"]):
        x = [r[name] for r in ok]
        ax.scatter(x, [r["mean_error"] for r in ok], s=18)
        ax.set_xlabel(name)
        ax.set_ylabel("mean error (rad)")
        ax.set_yscale("log")
        ax.grid(alpha=0.3)
    failed = len(rows) - len(ok)
    fig.suptitle(f"{len(rows)} runs" + (f", {failed} failed" if failed else ""))
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def as_table(rows: list[dict]):
    """The rows as a pandas DataFrame if pandas is installed, else the list of records itself."""
    try:
        import pandas
    except ImportError:
        return rows
    return pandas.DataFrame(rows)


def main_sweep(args) -> int:
    grid = {}
    for item in args.grid or []:
        key, sep, values = item.partition("=")
        if not sep or "." not in key:
            raise ValueError(f"--grid {item!r} must read COMPONENT.PARAM=V1,V2,...")
        grid[key] = [float(v) for v in values.split(",") if v]
    vary = {}
    for item in args.vary or []:
        key, sep, dist = item.partition("=")
        if not sep or "." not in key:
            raise ValueError(f"--vary {item!r} must read COMPONENT.PARAM=DIST(...)")
        vary[key] = dist
    if bool(grid) == bool(args.samples):
        raise ValueError("give either --grid (one or more) or --samples N with --vary")
    from plant import load_rig

    load_rig(args.rig)  # a bad rig file: its error, before any run
    if grid:
        points = grid_points(args.loop, grid, args.friction, args.stop_time, args.layout, args.rig, args.trajectory)
    else:
        points = sample_points(args.loop, args.samples, vary, args.seed, args.friction, args.stop_time, args.layout, args.rig, args.trajectory)
    try:
        rows = sweep(points, args.out, args.scheduler, args.workers, log=lambda s: print(s, end="", file=sys.stderr, flush=True), resume=args.resume)
    except SweepInterrupted as stopped:
        print(f"\ninterrupted: {stopped.done} of {stopped.total} runs finished; wrote {Path(args.out) / 'sweep.csv'} (run the same command with --resume to finish the rest)", file=sys.stderr)
        return stopped.exit_code
    failed = sum(r["status"] == "error" for r in rows)
    lost = sum(r["status"] == "diverged" for r in rows)
    print(f"{len(rows)} runs, {failed} failed, {lost} lost their trajectory (status diverged); wrote {Path(args.out) / 'sweep.csv'} and {Path(args.out) / 'sweep.png'}")
    return 0

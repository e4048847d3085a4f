"""Published models against an earlier commit, side by side in one run: ``python -m benchmarks --published REV``.

Four rigs as a user brings them: MuJoCo's ``arm26`` and MyoSuite's finger whole, MyoHand's index
finger and MyoArm's shoulder-elbow part (tests/myosuite.py: mesh-free copies of the vendored files).
Each quantity runs in its own process, at commit ``REV`` (a git worktree with this environment's
packages) and at this tree one after the other, each tree with its own cache folder:

- ``import``: ``cosim import-rig`` of the model (s, whole process), with no physics model or gains
  kept yet;
- ``gains``: the DSC loop's default gains derived in a process that finds none kept (s, the
  derivation alone: ``controllers.gains.loop_defaults``, or ``rig_gains`` where the commit has no
  other);
- ``plant_us``, ``central_us``: one 1 ms plant step and one DSC central step, library calls, 3 s into
  the default trajectory (us, best of 3 repeats);
- ``check``: ``cosim check dsc`` in a process after another one (s, whole process; what the first
  derived is kept where the code keeps it) and, where the code has it, with ``--workers 2``;
- ``loop_python``, ``loop_native``: ``cosim run dsc --layout bank`` over 15 s with the Python FMUs and
  with native ones (s, whole process, the FMUs built by a run before).

The ratios this tree / ``REV`` are the figures to read: this machine's speed drifts within an hour.
"""

from __future__ import annotations

import contextlib
import os
import shutil
import subprocess
import sys
import tempfile
import time
from collections.abc import Iterator
from pathlib import Path

import numpy as np

__all__ = ["QUANTITIES", "models", "published_against", "published_table", "steps_against"]

ROOT = Path(__file__).resolve().parent.parent
#: The measured quantities, in the table's order, with their units.
QUANTITIES = {
    "import": "s",
    "gains": "s",
    "plant_us": "us",
    "central_us": "us",
    "check": "s",
    "check_workers": "s",
    "loop_python": "s",
    "loop_native": "s",
}

_CHILD = """
import sys, time, timeit
sys.meta_path[:] = [f for f in sys.meta_path if "editable" not in type(f).__module__.lower()]
sys.path.insert(0, sys.argv[1])
import numpy as np
from plant import Plant, load_rig
what, rig = sys.argv[2], load_rig(sys.argv[3])
try:
    from controllers.gains import loop_defaults
    derive = lambda: loop_defaults("dsc", rig)[0]["dsc"]
except ImportError:  # a commit before the gains' parts
    from controllers.gains import rig_gains
    derive = lambda: rig_gains(rig).dsc
if what == "gains":
    start = time.perf_counter()
    derive()
    print(time.perf_counter() - start)
else:
    from controllers.dsc import DSCCentral
    from controllers.feasibility import default_trajectory
    a_d, w_d, wd_d = default_trajectory(rig).trajectory.at(3.0)
    plant, central, f = Plant(rig), DSCCentral(rig, derive()), np.full(rig.n_muscles, 10.0)
    hold = plant.holding_voltage
    step = lambda: plant.step(hold, 1e-3)
    law = lambda: central.step(a_d + 0.01, w_d + 0.01, f, a_d, w_d, wd_d, 5e-3)
    print(" ".join(repr(min(timeit.repeat(call, number=300, repeat=3)) / 300 * 1e6) for call in (step, law)))
"""


def models(folder: Path) -> list[tuple[str, Path, list[str]]]:
    """The four models as (label, source file, ``cosim import-rig`` options), sources written into ``folder``."""
    from tests.myosuite import ARM, HAND, INDEX, KEPT, START, without_meshes

    data = ROOT / "tests" / "data"
    (folder / "hand").mkdir(parents=True, exist_ok=True)
    (folder / "arm").mkdir(parents=True, exist_ok=True)
    pose = ",".join(f"{name}={deg:g}" for name, deg in START.items())
    return [
        ("MuJoCo arm26", data / "mujoco" / "tendon_arm" / "arm26.xml", []),
        ("MyoSuite finger", data / "myosuite" / "finger" / "myofinger_v0.xml", []),
        ("MyoHand index part", without_meshes(folder / "hand", HAND), ["--joints", ",".join(INDEX)]),
        ("MyoArm shoulder-elbow part", without_meshes(folder / "arm", ARM), ["--joints", ",".join(KEPT), "--pose", pose]),
    ]


def _wall(command: list[str], env: dict, cwd: Path) -> float:
    """Wall time (s) of a whole process in ``cwd`` (never a code tree: ``python -m`` imports from there first); its
    failure is an error naming the command."""
    start = time.perf_counter()
    done = subprocess.run(command, env=env, cwd=cwd, capture_output=True, text=True)
    if done.returncode not in (0, 1):  # a check that says lost exits 1 and is still a measurement
        raise RuntimeError(f"{' '.join(command)} failed ({done.returncode}): {done.stderr.strip()[-500:]}")
    return time.perf_counter() - start


def _forget(cache: Path) -> None:
    """Empty a cache folder of its kept physics models and gains (the kernels and FMUs stay)."""
    for kept in [*cache.glob("gains-*"), *cache.glob("physics-*")]:
        shutil.rmtree(kept, ignore_errors=True)


#: Compiles a tree's kernel and laws into its cache before anything is timed.
_COMPILE = """
import sys
sys.meta_path[:] = [f for f in sys.meta_path if "editable" not in type(f).__module__.lower()]
sys.path.insert(0, sys.argv[1])
from controllers.compiled import central_library, muscle_library
from plant.compiled import kernel_library
kernel_library(), central_library(), muscle_library()
"""


def _environment(tree: Path, cache: Path) -> dict:
    return {**os.environ, "PYTHONPATH": str(tree), "MSK_COSIM_CACHE": str(cache)}


def _steps(tree: Path, cache: Path, work: Path, rig: Path) -> tuple[float, float]:
    """One 1 ms plant step and one DSC central step (us), in a process of their own."""
    out = subprocess.run([sys.executable, "-c", _CHILD, str(tree), "steps", str(rig)], env=_environment(tree, cache), cwd=work, check=True, capture_output=True, text=True).stdout.split()
    return float(out[0]), float(out[1])


def _imported(tree: Path, cache: Path, work: Path, source: Path, options: list[str]) -> tuple[Path, float]:
    """The model imported at ``tree`` (its kernels compiled first, nothing kept): the rig file and the import's wall time (s)."""
    env = _environment(tree, cache)
    subprocess.run([sys.executable, "-c", _COMPILE, str(tree)], env=env, cwd=work, check=True, capture_output=True)
    rig = work / f"{source.stem}-rig.xml"
    _forget(cache)
    return rig, _wall([sys.executable, "-m", "cosim", "import-rig", str(source), "--out", str(rig), *options], env, work)


def _measure(tree: Path, cache: Path, work: Path, source: Path, options: list[str]) -> dict:
    """Every quantity of one model at one code tree."""
    env = _environment(tree, cache)
    python = [sys.executable]
    row: dict[str, float | None] = {}
    rig, row["import"] = _imported(tree, cache, work, source, options)
    _forget(cache)
    row["gains"] = float(subprocess.run([*python, "-c", _CHILD, str(tree), "gains", str(rig)], env=env, cwd=work, check=True, capture_output=True, text=True).stdout)
    row["plant_us"], row["central_us"] = _steps(tree, cache, work, rig)
    check = [*python, "-m", "cosim", "check", "dsc", "--rig", str(rig)]
    _wall(check, env, work)
    row["check"] = _wall(check, env, work)
    has_workers = "--workers" in subprocess.run([*python, "-m", "cosim", "check", "--help"], env=env, cwd=work, capture_output=True, text=True).stdout
    row["check_workers"] = _wall([*check, "--workers", "2"], env, work) if has_workers else None
    for key, native in (("loop_python", []), ("loop_native", ["--native"])):
        run = [*python, "-m", "cosim", "run", "dsc", "--rig", str(rig), "--layout", "bank", *native]
        _wall([*run, "--stop-time", "0.05", "--out", str(work / "warm")], env, work)
        row[key] = _wall([*run, "--stop-time", "15", "--out", str(work / key)], env, work)
    return row


@contextlib.contextmanager
def _trees(rev: str, prefix: str) -> Iterator[tuple[Path, dict[str, Path]]]:
    """A work folder and the two code trees, ``{rev: a git worktree of rev, "this tree": ROOT}``; the worktree removed after."""
    work = Path(tempfile.mkdtemp(prefix=prefix))
    tree = work / "tree"
    subprocess.run(["git", "worktree", "add", "--detach", str(tree), rev], cwd=ROOT, check=True, capture_output=True)
    try:
        yield work, {rev: tree, "this tree": ROOT}
    finally:
        subprocess.run(["git", "worktree", "remove", "--force", str(tree)], cwd=ROOT, check=False, capture_output=True)


def _places(work: Path, label: str, name: str) -> tuple[Path, Path]:
    """The folder a model's runs at tree ``name`` work in (made), and that tree's cache folder."""
    folder = work / f"{label}-{name}".replace(" ", "_")
    folder.mkdir()
    return folder, work / f"cache-{name}".replace(" ", "_")


def published_against(rev: str) -> list[dict]:
    """Each model's quantities at ``rev`` and at this tree, side by side (one row per model and tree)."""
    rows = []
    with _trees(rev, "bench-published-") as (work, trees):
        for label, source, options in models(work / "sources"):
            for name, code in trees.items():
                folder, cache = _places(work, label, name)
                print(f"published models: {label} at {name} ...", file=sys.stderr, flush=True)
                rows.append({"rig": label, "code": name} | _measure(code, cache, folder, source, options))
    return rows


def steps_against(rev: str, rounds: int = 7) -> list[dict]:
    """The plant and central steps alone of each model at ``rev`` and at this tree, the two trees alternating for
    ``rounds`` rounds (one process each); each row holds the median and every round's figure."""
    rows = []
    with _trees(rev, "bench-steps-") as (work, trees):
        for label, source, options in models(work / "sources"):
            places = {name: _places(work, label, name) for name in trees}
            rigs = {name: _imported(code, places[name][1], places[name][0], source, options)[0] for name, code in trees.items()}
            figures: dict[str, list[tuple[float, float]]] = {name: [] for name in trees}
            for k in range(rounds):
                print(f"published models, steps: {label}, round {k + 1} of {rounds} ...", file=sys.stderr, flush=True)
                for name, code in trees.items():
                    folder, cache = places[name]
                    figures[name].append(_steps(code, cache, folder, rigs[name]))
            for name in trees:
                plant, central = zip(*figures[name])
                rows.append({"rig": label, "code": name, "plant_us": float(np.median(plant)), "central_us": float(np.median(central)), "rounds": figures[name]})
    return rows


def published_table(rows: list[dict]) -> str:
    """Markdown: per model and quantity, the earlier commit's figure, this tree's and their ratio."""
    lines = ["| model | quantity | earlier commit | this tree | this / earlier |", "| --- | --- | --- | --- | --- |"]
    for label in dict.fromkeys(row["rig"] for row in rows):
        earlier, now = (row for row in rows if row["rig"] == label)
        for key, unit in QUANTITIES.items():
            if key not in earlier and key not in now:
                continue
            before, after = earlier.get(key), now.get(key)
            ratio = f"{after / before:.2f}" if before and after else ""
            lines.append(f"| {label} | {key} | {_figure(before, unit)} | {_figure(after, unit)} | {ratio} |")
    return "\n".join(lines)


def _figure(value: float | None, unit: str) -> str:
    return "" if value is None else f"{value:.3g} {unit}"

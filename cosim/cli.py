"""The ``cosim`` command line: build, run, check, tune, reproduce, draw, demo."""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from .system import Value

__all__ = ["main", "parse_set"]

#: ``--friction``: the rig file's own values, or a preset on top of them (:data:`plant.FRICTION_PRESETS`).
FRICTION_PRESETS_ONLY = ("low", "high", "none")
FRICTION_CHOICES = ("file", *FRICTION_PRESETS_ONLY)


def parse_set(items: list[str]) -> dict[str, Value]:
    """``["dsc.Lambda1=8", "muscle1.muscle=1", "ft.String_parameter=text"]`` -> ``{"dsc.Lambda1": 8, ...}``.

    A number becomes an int or a float; anything else stays text, for a Boolean (true/false) or
    String parameter: the FMU's type decides, and a text for a number is refused when it is set.
    """
    out: dict[str, Value] = {}
    for item in items or []:
        key, sep, value = item.partition("=")
        component, dot, name = key.partition(".")
        if not sep or not dot or not component or not name:
            raise ValueError(f"--set {item!r} must read COMPONENT.PARAMETER=VALUE, e.g. plant.mu_c=0.2")
        try:
            out[key] = int(value)
        except ValueError:
            try:
                out[key] = float(value)
            except ValueError:
                out[key] = value
    return out


class Progress:
    """A one-line progress bar on ``stream`` (default: the process's stderr when the bar is made)."""

    def __init__(self, label: str, stream=None) -> None:
        self.label, self.stream, self.start = label, stream if stream is not None else sys.stderr, time.perf_counter()
        self.shown = -1

    def __call__(self, fraction: float) -> None:
        percent = int(100 * fraction)
        if percent == self.shown:
            return
        if not self.stream.isatty():  # a log file: a few lines, not a redrawn bar
            if percent % 25 == 0:
                self.stream.write(f"{self.label}: {percent}% ({time.perf_counter() - self.start:.1f} s)\n")
                self.stream.flush()
            self.shown = percent
            return
        self.shown = percent
        bar = "#" * (percent // 4)
        self.stream.write(f"\r{self.label} [{bar:<25}] {percent:3d}% {time.perf_counter() - self.start:5.1f} s")
        if percent >= 100:
            self.stream.write("\n")
        self.stream.flush()


def load_gains(path: str, layout: str, n_muscles: int = 5) -> dict:
    """A gain file of ``cosim tune`` as overrides; ``muscles.X`` becomes ``muscle1.X`` ... ``muscle<n>.X`` in the distributed layout."""
    gains = json.loads(Path(path).read_text())
    if layout == "distributed":
        expanded = {}
        for key, value in gains.items():
            if key.startswith("muscles."):
                expanded.update({f"muscle{i}.{key.partition('.')[2]}": value for i in range(1, n_muscles + 1)})
            else:
                expanded[key] = value
        return expanded
    return gains


def output_folder_problem(out: Path) -> str | None:
    """Why ``out`` cannot take a run's files (a sentence naming it), or None; nothing is created."""
    import os

    if out.exists() and not out.is_dir():
        return f"--out {out} is an existing file, not a folder; give a folder for results.csv, metrics.json and errors.png"
    parent = next((p for p in [out, *out.parents] if p.exists()), Path("."))
    if not parent.is_dir() or not os.access(parent, os.W_OK | os.X_OK):
        return f"--out {out}: the folder {parent} is not writable"
    return None


def faults_from(args):
    """The :class:`~cosim.faults.Faults` of ``cosim run``'s fault options, or None."""
    from plant.faults import MuscleFailure, SensorNoise

    from .faults import Faults

    noise = None
    stds = {k: getattr(args, f"noise_{k}") for k in ("force", "omega", "orientation", "spindle")}
    if args.noise or any(v is not None for v in stds.values()):
        base = SensorNoise.realistic(args.seed) if args.noise else SensorNoise(seed=args.seed)
        noise = SensorNoise(**{k: (v if v is not None else getattr(base, k)) for k, v in stds.items()}, seed=args.seed)
    mismatch = {}
    for item in (args.mismatch or "").split(","):
        if item:
            kind, sep, value = item.partition("=")
            if not sep:
                raise ValueError(f"--mismatch {item!r} must read KIND=FACTOR, e.g. mass=1.2")
            mismatch[kind.strip()] = float(value)
    failure = MuscleFailure(args.fail_muscle, args.fail_time, args.fail_mode) if args.fail_muscle else None
    if noise is None and failure is None and args.voltage_limit is None and not mismatch:
        return None
    return Faults(noise, failure, args.voltage_limit, mismatch)


def _run(args) -> int:
    from plant import load_rig

    from .api import run
    from .fmi import CosimError, Interrupted

    try:
        rig = load_rig(args.rig)  # a bad rig file: its error, before anything is built or written
    except ValueError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    suffix = "" if args.rig == "paper" else f"-{rig.name}"
    friction = None if args.friction == "file" else args.friction
    out = Path(args.out or f"results/{Path(args.loop).stem}{'' if friction is None else '-' + friction}{suffix}")
    problem = output_folder_problem(out)
    if problem:
        print(f"error: {problem}", file=sys.stderr)
        return 2

    def watched(code: int) -> int:
        """The run's exit code; with --animate, after writing the run's video (OUT/run.mp4): 2 when that is refused and the run succeeded."""
        if not args.animate:
            return code
        animated = _animate(out)
        return code or animated

    for what, path in (("--resume", args.resume), ("--gains", args.gains), ("--trajectory", args.trajectory)):
        if path and not Path(path).is_file():
            print(f"error: {what} {path} does not exist (or is not a file)", file=sys.stderr)
            return 2
    try:
        overrides = {**load_gains(args.gains, args.layout, rig.n_muscles), **parse_set(args.set)} if args.gains else parse_set(args.set)
        faults = faults_from(args)
        result = run(
            args.loop,
            friction,
            overrides,
            args.stop_time,
            args.algorithm,
            args.fmu_dir,
            progress=Progress(f"{Path(args.loop).stem} {args.friction}"),
            checkpoint=args.checkpoint,
            checkpoint_every=args.checkpoint_every,
            resume=args.resume,
            layout=args.layout,
            faults=faults,
            stream_to=(out / "results.csv") if args.stream else None,
            rig=rig,
            tendon_friction=args.tendon_friction,
            trajectory=args.trajectory,
            native=args.native,
            fmi_version=args.fmi,
            platforms=_platforms(args),
            record_interval=args.record_interval,
        )
    except Interrupted as error:  # Ctrl-C or SIGTERM: what was computed, one line, the shell's exit code
        wrote = ""
        if error.result is not None and len(error.result.time):
            if getattr(error.result, "csv_path", None) is None:
                error.result.save(out)
            else:
                (out / "metrics.json").write_text(json.dumps({**error.result.metrics, "settings": error.result.settings}, indent=2) + "\n")
            wrote = f"; wrote {out / 'results.csv'}, {out / 'metrics.json'}" + ("" if getattr(error.result, "csv_path", None) else f" and {out / 'errors.png'}")
        if args.checkpoint:
            wrote += f"; checkpoint {args.checkpoint} (continue with --resume {args.checkpoint})"
        print(f"\ninterrupted at t = {error.time:.2f} s{wrote}", file=sys.stderr)
        return error.exit_code
    except CosimError as error:
        print(f"\nerror: {error}", file=sys.stderr)
        if error.result is not None and len(error.result.time):
            if getattr(error.result, "csv_path", None) is None:
                error.result.save(out)
            print(f"wrote what was recorded up to t = {error.result.time[-1]:g} s to {out}", file=sys.stderr)
            if error.result.metrics.get("diverged"):
                print(f"the loop diverged at t = {error.result.metrics['diverged_at']:g} s (the plant's state became non-finite)", file=sys.stderr)
                return watched(3)
            return watched(1)
        return 1
    except ValueError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    result.save(out)
    if args.save_reference:
        from .testing import save_reference

        print(f"wrote the reference {save_reference(result, args.save_reference)}")
    m = result.metrics
    if result.settings.get("ended"):
        ended = result.settings["ended"]
        print(f"component {ended['component']!r} ended the simulation at t = {ended['time']:g} s (before the stop time {args.stop_time:g} s)")
    if "mean_error" not in m:  # not a musculoskeletal loop: what it recorded
        print(f"recorded {len(result.series)} outputs at {len(result.time)} points to t = {result.time[-1]:g} s" if len(result.time) else "recorded nothing")
        print(f"wrote {out / 'results.csv'}, {out / 'metrics.json'} (min, max and final value of each output) and {out / result.figure_name}")
        return watched(0)
    if m.get("trajectory_note"):
        print(m["trajectory_note"])
    if m.get("qp_fallbacks"):
        print(f"the force distribution fell back to the relaxed problem {m['qp_fallbacks']} times")
    if m.get("reference_still"):
        print(f"wrote {out / 'results.csv'}, {out / 'metrics.json'} and {out / 'errors.png'}")
        print(
            f"the reference does not move (it gets {m['reference_excursion']:.2g} rad from its start at most): the run tests no tracking, and its"
            " error is no tracking error (exit 4); give a trajectory that moves (--trajectory FILE) or a part that can (cosim import-rig --pose, --set msk:...)",
            file=sys.stderr,
        )
        return watched(4)
    print(f"mean error {m['mean_error']:.5f} rad, RMS {m['rms_error']:.5f} rad, max {m['max_error']:.5f} rad; mean |v| {m['mean_effort']:.3f} V, max |v| {m['max_effort']:.2f} V")
    print(f"wrote {out / 'results.csv'}, {out / 'metrics.json'} and {out / 'errors.png'}")
    if m.get("diverged"):
        from controllers.divergence import RULE

        print(f"the loop lost its trajectory at t = {m['diverged_at']:.3f} s: {RULE}; voltages at their limit {100 * m['saturated_fraction']:.0f} % of the time (exit 3)", file=sys.stderr)
        return watched(3)
    return watched(0)


def _import_rig(args) -> int:
    from plant import RigFileError

    from .rig_import import import_rig

    try:
        joints = [j.strip() for j in args.joints.split(",") if j.strip()] if args.joints else None
        muscles = [m.strip() for m in args.muscles.split(",") if m.strip()] if args.muscles else None
        pose = {}
        for item in (args.pose or "").split(","):
            if not item.strip():
                continue
            name, equals, value = item.partition("=")
            try:
                pose[name.strip()] = float(value)
            except ValueError:
                print(f"error: --pose {item.strip()!r}: give JOINT=DEGREES, e.g. mcp2_flexion=30", file=sys.stderr)
                return 2
            if not equals:
                print(f"error: --pose {item.strip()!r}: give JOINT=DEGREES, e.g. mcp2_flexion=30", file=sys.stderr)
                return 2
        parameters = {}
        for item in args.set:
            name, equals, value = item.partition("=")
            try:
                parameters[name.strip()] = float(value)
            except ValueError:
                equals = ""
            if not equals:
                print(f"error: --set {item!r}: give msk:PARAM=VALUE or msk:PARAM:ELEMENT=VALUE, e.g. msk:V_max=48", file=sys.stderr)
                return 2
        report = import_rig(args.source, args.out, joints, pose, muscles, parameters, key=args.key)
    except RigFileError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    print(report.to_markdown())
    print(f"wrote {args.out} and {Path(args.out).with_suffix('.import.md')}" + (f" and {len(report.assets)} asset(s) in {Path(args.out).stem}_assets/" if report.assets else ""))
    print(f"next: cosim build --rig {args.out} --out build/fmus-{Path(args.out).stem}; cosim run dsc --rig {args.out}")
    return 0


def _export(args) -> int:
    from plant import load_rig

    from .api import friction_overrides, load_system, split_overrides
    from .fmi import CosimError
    from .fmucache import project_fmu_dir
    from .osp import export_osp

    try:
        rig = load_rig(args.rig)
        system = load_system(args.loop, rig=rig)
        preset = friction_overrides(args.friction, rig) if any(c.name == "plant" for c in system.components) else {}
        path = export_osp(system, args.dir, args.fmu_dir or project_fmu_dir(rig=rig, native=args.native, platforms=_platforms(args)), split_overrides({**preset, **parse_set(args.set)}))
    except (CosimError, ValueError) as error:
        print(f"error: {error}", file=sys.stderr)
        return 1
    print(path)
    return 0


def _export_ssp(args) -> int:
    from plant import load_rig

    from .api import friction_overrides, load_system, split_overrides
    from .fmi import CosimError
    from .fmucache import project_fmu_dir
    from .ssp import export_ssp

    try:
        rig = load_rig(args.rig)
        system = load_system(args.loop, args.layout, rig)
        preset = friction_overrides(args.friction, rig) if any(c.name == "plant" for c in system.components) else {}
        path = export_ssp(
            system,
            args.out,
            args.fmu_dir or project_fmu_dir(rig=rig, native=args.native, fmi_version=args.fmi, platforms=_platforms(args)),
            split_overrides({**preset, **parse_set(args.set)}),
            args.step,
        )
    except (CosimError, ValueError) as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    print(path)
    return 0


def _platforms(args):
    """``--platforms``, which only the native FMUs have: :class:`ValueError` without ``--native``."""
    if args.platforms is not None and not args.native:
        raise ValueError("--platforms names the native FMUs' platforms (add --native); the Python FMUs run wherever their Python does")
    return args.platforms


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="cosim", description="Musculoskeletal co-simulation with FMUs.")
    commands = parser.add_subparsers(dest="command", required=True)

    build = commands.add_parser("build", help="build all FMUs (same as python -m fmus)")
    build.add_argument("--out", default="build/fmus", help="destination folder (default: build/fmus)")
    build.add_argument("--rig", default="paper", help="paper, arm or the path of an MJCF rig file (default: paper)")
    build.add_argument("--trajectory", default=None, help="a CSV table of joint coordinates over time (time, then a column per joint coordinate) for the Reference FMU to carry and follow")
    build.add_argument(
        "--native",
        action="store_true",
        help="build every FMU native (Plant, Reference, CFC, DSC, AdaptiveDSC and the muscle-level ones): C binaries with their sources; no Python at run time",
    )
    build.add_argument("--fmi", type=int, choices=(2, 3), default=2, help="with --native: the FMI version of the FMUs, 2.0 or 3.0 Co-Simulation (default: 2)")
    build.add_argument(
        "--platforms",
        default=None,
        metavar="all|P1,P2,...",
        help="with --native: the platforms each FMU carries a binary for: all, or a comma list of x86_64-linux, aarch64-linux (FMI 3.0 only), x86_64-windows, aarch64-darwin (default: this machine's)",
    )

    import_rig = commands.add_parser("import-rig", help="translate a published MuJoCo model (MyoSuite, MuJoCo's model folder) into a rig, with a report")
    import_rig.add_argument("source", help="the MJCF file as published")
    import_rig.add_argument("--out", required=True, help="the rig file to write (.xml); its report goes beside it as .import.md")
    import_rig.add_argument("--joints", default=None, metavar="J1,J2,...", help="a part of the model: keep these joints, weld the others (at --pose, default the model's home)")
    import_rig.add_argument("--pose", default=None, metavar="J=DEG,...", help="the angles (deg) at which hinges welded by --joints are held, and at which kept hinges start (the rig's home)")
    import_rig.add_argument(
        "--set", action="append", default=[], metavar="msk:PARAM[:ELEMENT]=VALUE", help="set a rig parameter before the checks (repeatable): msk:V_max=48 for every muscle, msk:K:flexor=8000 for one"
    )
    import_rig.add_argument("--muscles", default=None, metavar="M1,M2,...", help="keep these muscles only (default: every muscle that crosses a kept joint somewhere on its range)")
    import_rig.add_argument(
        "--key", default=None, metavar="NAME|INDEX", help="with --joints: the keyframe (its name, or its index) at which the welded joints (a free root too) are held and the kept ones start"
    )

    run = commands.add_parser("run", help="run a closed loop through its FMUs")
    run.add_argument("loop", help="cfc, dsc, adsc, or a path to an .ssd file")
    run.add_argument(
        "--friction", choices=FRICTION_CHOICES, default="file", help="friction of the plant: the rig file's own values (default; the paper rig's are the low preset) or a preset on top of them"
    )
    run.add_argument("--trajectory", default=None, help="a CSV table of joint coordinates over time to follow (default: the rig's default trajectory)")
    run.add_argument("--set", action="append", default=[], metavar="COMPONENT.PARAM=VALUE", help="override a parameter (repeatable)")
    run.add_argument("--stop-time", type=float, default=15.0, help="simulated time in s (default: 15)")
    run.add_argument("--algorithm", choices=("gauss-seidel", "jacobi"), default="gauss-seidel", help="master algorithm (default: gauss-seidel)")
    run.add_argument("--layout", choices=("distributed", "bank"), default="distributed", help="muscle controllers: one FMU per muscle (default) or one for all")
    run.add_argument("--rig", default="paper", help="paper, arm or the path of an MJCF rig file (default: paper)")
    run.add_argument("--tendon-friction", choices=("loss", "coulomb"), default=None, help="reading of eq. 58: a constant loss (the default) or Coulomb friction against the tendon's sliding")
    run.add_argument("--fmu-dir", default=None, help="folder of FMUs for sources not found beside the .ssd (default: the project's, built on demand)")
    run.add_argument(
        "--record-interval",
        type=float,
        default=None,
        help="sampling interval of the recorded series (s), a multiple of the base tick (default: 5 ms where that is one, else the smallest component step)",
    )
    run.add_argument("--native", action="store_true", help="the native FMUs (C, no Python; built on demand) instead of the Python ones")
    run.add_argument("--fmi", type=int, choices=(2, 3), default=2, help="with --native: the FMUs' FMI version, 2.0 or 3.0 Co-Simulation (default: 2)")
    run.add_argument(
        "--platforms",
        default=None,
        metavar="all|P1,P2,...",
        help="with --native: the platforms each FMU carries a binary for: all, or a comma list of x86_64-linux, aarch64-linux (FMI 3.0 only), x86_64-windows, aarch64-darwin (default: this machine's)",
    )
    run.add_argument("--out", default=None, help="output folder (default: results/LOOP-FRICTION)")
    run.add_argument("--checkpoint", default=None, metavar="FILE", help="write the whole co-simulation to FILE as it runs")
    run.add_argument("--checkpoint-every", type=float, default=None, metavar="S", help="checkpoint interval in simulated seconds (default: half the stop time)")
    run.add_argument("--resume", default=None, metavar="FILE", help="continue from a checkpoint FILE to --stop-time")
    run.add_argument("--stream", action="store_true", help="write results.csv as the run goes instead of keeping it (long runs; no errors.png)")
    run.add_argument("--gains", default=None, metavar="FILE", help="a gain set from cosim tune (best_gains.json), applied before --set")
    run.add_argument("--save-reference", default=None, metavar="FILE", help="also write the pose and voltages as a reference CSV (FMPy cross-check format)")
    run.add_argument("--animate", action="store_true", help="also the run as a video, OUT/run.mp4 (OUT/run.gif without imageio-ffmpeg), as cosim animate OUT writes it")
    faults = run.add_argument_group("faults (seeded; recorded in metrics.json)")
    faults.add_argument("--noise", action="store_true", help="realistic sensor noise: forces 0.1 N, body rate 0.005 rad/s, orientation 0.001 rad, spindle rate 0.05 rad/s")
    for name, unit in (("force", "N"), ("omega", "rad/s"), ("orientation", "rad"), ("spindle", "rad/s")):
        faults.add_argument(f"--noise-{name}", type=float, default=None, metavar="STD", help=f"standard deviation of the {name} measurement noise ({unit})")
    faults.add_argument("--seed", type=int, default=0, help="seed of the noise (default 0)")
    faults.add_argument("--fail-muscle", type=int, default=0, metavar="I", help="muscle that fails (1-based)")
    faults.add_argument("--fail-time", type=float, default=0.0, metavar="T", help="time of the failure (s)")
    faults.add_argument("--fail-mode", choices=("snap", "stuck"), default="snap", help="the tendon snaps, or its force sensor sticks")
    faults.add_argument("--voltage-limit", type=float, default=None, metavar="V", help="a lower supply voltage: the plant's V_max (V)")
    faults.add_argument("--mismatch", default=None, metavar="KIND=FACTOR,...", help="controllers' model off by factors: mass, stiffness; or the plant's friction")

    reproduce = commands.add_parser("reproduce", help="the paper's five scenarios: table, figures, REPORT.md")
    reproduce.add_argument("--out", default="results", help="output folder (default: results)")
    reproduce.add_argument("--stop-time", type=float, default=15.0, help="simulated time per run in s (default: 15)")
    reproduce.add_argument("--study", action="store_true", help="also the friction study (90 runs on Dask), in the report")
    reproduce.add_argument("--rig", default="paper", help="paper, arm or the path of an MJCF rig file (default: paper)")
    reproduce.add_argument("--tendon-friction", choices=("loss", "coulomb"), default="loss", help="reading of eq. 58 of the main table (the report shows both side by side)")
    reproduce.add_argument("--animate", action="store_true", help="also OUT/fig3.mp4 (OUT/fig3.gif without imageio-ffmpeg): the five scenarios moving side by side")

    export = commands.add_parser("export-osp", help="write a loop as an OSP system structure for libcosim")
    export.add_argument("loop", help="cfc, dsc, adsc, or a path to an .ssd file")
    export.add_argument("dir", help="folder to write OspSystemStructure.xml and the FMUs into")
    export.add_argument("--friction", choices=FRICTION_CHOICES, default="file", help="friction of the plant: the rig file's own values (default) or a preset")
    export.add_argument("--set", action="append", default=[], metavar="COMPONENT.PARAM=VALUE", help="override a parameter (repeatable)")
    export.add_argument("--fmu-dir", default=None, help="folder of FMUs (default: the project's, built on demand)")
    export.add_argument("--native", action="store_true", help="the project's native FMUs (C, no Python at run time) instead of the Python ones")
    export.add_argument(
        "--platforms",
        default=None,
        metavar="all|P1,P2,...",
        help="with --native: the platforms each FMU carries a binary for: all, or a comma list of x86_64-linux, aarch64-linux (FMI 3.0 only), x86_64-windows, aarch64-darwin (default: this machine's)",
    )
    export.add_argument("--rig", default="paper", help="paper, arm or the path of an MJCF rig file (default: paper)")

    ssp = commands.add_parser("export-ssp", help="write a loop and its FMUs as an SSP archive (.ssp) for other tools")
    ssp.add_argument("loop", help="cfc, dsc, adsc, or a path to an .ssd file")
    ssp.add_argument("out", help="the .ssp file to write")
    ssp.add_argument("--rig", default="paper", help="paper, arm or the path of an MJCF rig file (default: paper)")
    ssp.add_argument("--layout", choices=("distributed", "bank"), default="distributed")
    ssp.add_argument("--friction", choices=FRICTION_CHOICES, default="file", help="friction of the plant: the rig file's own values (default) or a preset")
    ssp.add_argument("--set", action="append", default=[], metavar="COMPONENT.PARAM=VALUE", help="a parameter value, written as a parameter binding (repeatable)")
    ssp.add_argument("--step", type=float, default=None, metavar="S", help="one communication step for every component (default: each its own)")
    ssp.add_argument("--fmu-dir", default=None, help="folder of FMUs (default: the project's for the rig, built on demand)")
    ssp.add_argument("--native", action="store_true", help="the project's native FMUs (C, no Python at run time) instead of the Python ones")
    ssp.add_argument("--fmi", type=int, choices=(2, 3), default=2, help="with --native: the FMUs' FMI version, 2.0 or 3.0 Co-Simulation (default: 2)")
    ssp.add_argument(
        "--platforms",
        default=None,
        metavar="all|P1,P2,...",
        help="with --native: the platforms each FMU carries a binary for: all, or a comma list of x86_64-linux, aarch64-linux (FMI 3.0 only), x86_64-windows, aarch64-darwin (default: this machine's)",
    )

    sweep = commands.add_parser("sweep", help="many independent runs on Dask: a grid or Monte Carlo samples")
    sweep.add_argument("loop", help="cfc, dsc or adsc")
    sweep.add_argument("--grid", action="append", metavar="COMPONENT.PARAM=V1,V2,...", help="values of one parameter (repeatable: every combination runs)")
    sweep.add_argument("--samples", type=int, default=0, metavar="N", help="number of Monte Carlo samples (with --vary)")
    sweep.add_argument("--vary", action="append", metavar="COMPONENT.PARAM=DIST(...)", help="uniform(a,b), loguniform(a,b), normal(m,s) or choice(v1,...) (repeatable)")
    sweep.add_argument("--seed", type=int, default=0, help="seed of the samples (default 0)")
    sweep.add_argument("--friction", choices=FRICTION_CHOICES, default="file", help="the rig file's own values (default) or a preset")
    sweep.add_argument("--stop-time", type=float, default=15.0)
    sweep.add_argument("--layout", choices=("distributed", "bank"), default="bank", help="muscle-controller layout of every run (default: bank, the faster)")
    sweep.add_argument("--scheduler", default=None, metavar="ADDRESS", help="an existing Dask scheduler (default: a local cluster)")
    sweep.add_argument("--workers", type=int, default=2, help="worker processes of the local cluster (default 2)")
    sweep.add_argument("--out", default="results/sweep", help="output folder (default: results/sweep)")
    sweep.add_argument("--rig", default="paper", help="paper, arm or the path of an MJCF rig file (default: paper)")
    sweep.add_argument("--trajectory", default=None, help="a CSV table of joint coordinates over time for every run to follow")
    sweep.add_argument("--resume", action="store_true", help="skip the points the output's journal (sweep.jsonl) already holds")

    check = commands.add_parser(
        "check", help="is a loop stable on a rig as it runs? (the sampled-data loop linearised along the trajectory; exit 0 when it keeps its trajectory, stable or marginal; 1 when lost)"
    )
    check.add_argument("loop", choices=("cfc", "dsc", "adsc"))
    check.add_argument("--rig", default="paper", help="paper, arm or the path of an MJCF rig file (default: paper)")
    check.add_argument("--friction", choices=FRICTION_CHOICES, default="file", help="friction of the plant: the rig file's own values (default) or a preset")
    check.add_argument("--trajectory", default=None, help="a CSV table of joint coordinates over time (default: the rig's default trajectory)")
    check.add_argument("--gains", default=None, metavar="FILE", help="a gain set from cosim tune (best_gains.json), applied before --set")
    check.add_argument("--set", action="append", default=[], metavar="COMPONENT.GAIN=VALUE", help="a gain, as cosim run --set takes it (dsc.Lambda1=20, muscles.mu1=0.002; repeatable)")
    check.add_argument("--workers", type=int, default=1, help="processes of a Dask local cluster for the nudged runs and the linearisations (default 1: this process alone)")
    check.add_argument("--scheduler", default=None, metavar="ADDRESS", help="a running Dask scheduler to use instead of a local cluster")

    tune = commands.add_parser("tune", help="gains that track on a rig under sensor noise, optionally within a voltage-noise budget (on Dask)")
    tune.add_argument("loop", choices=("cfc", "dsc", "adsc"))
    tune.add_argument("--friction", choices=FRICTION_PRESETS_ONLY, default="low")
    tune.add_argument("--budget", type=float, default=None, metavar="V", help="largest admissible voltage noise (V); without it, the least tracking error")
    tune.add_argument("--scheduler", default=None, metavar="ADDRESS")
    tune.add_argument("--workers", type=int, default=2)
    tune.add_argument("--stop-time", type=float, default=15.0)
    tune.add_argument("--out", default="results/tune", help="output folder: tune_runs.json and best_gains.json (for cosim run --gains)")
    tune.add_argument("--samples", type=int, default=24, help="random gain sets besides the defaults (default 24)")
    tune.add_argument("--rounds", type=int, default=2, help="rounds of local refinement (default 2)")
    tune.add_argument("--rig", default="paper", help="paper, arm or the path of an MJCF rig file (default: paper)")

    study = commands.add_parser("study", help="studies of many runs on Dask")
    study.add_argument(
        "name",
        choices=("friction", "fairness", "gains", "calibrate"),
        help="friction: error over tendon friction and stiction; fairness: each controller at its best under noise, by budget; gains: the paper rig's gains against each rig's derived defaults, and the check against the runs; calibrate: which of the quantities the paper leaves open reproduce its table",
    )
    study.add_argument("--out", default=None, help="output folder (default: results/friction, docs/fairness, docs/gains or docs/calibration)")
    study.add_argument("--scheduler", default=None, metavar="ADDRESS")
    study.add_argument("--workers", type=int, default=2)
    study.add_argument("--stop-time", type=float, default=15.0)
    study.add_argument("--quick", action="store_true", help="a small, short version (friction: a 3 x 3 grid; fairness: few candidates, 2 s runs)")
    study.add_argument("--rig", default="paper", help="paper, arm or the path of an MJCF rig file (default: paper)")
    study.add_argument("--tendon-friction", choices=("loss", "coulomb"), default=None, help="friction: the reading of eq. 58 (default loss); calibrate: search under this reading only (default: both)")
    study.add_argument("--bound", action="append", default=[], metavar="NAME=LOW,HIGH", help="calibrate: search a quantity within these bounds instead of the study's (repeatable)")
    study.add_argument("--resume", action="store_true", help="friction: skip the runs friction.jsonl already holds (fairness always continues its Optuna journal)")
    study.add_argument("--trials", type=int, default=None, help="fairness, calibrate: trials per search (default 300, 400); a rerun with more resumes the journal and adds them")
    study.add_argument("--max-trials", type=int, default=None, help="fairness, calibrate: then up to this many per search for the pairs (fits) whose two searches still disagree (default: --trials)")
    study.add_argument(
        "--minutes",
        type=float,
        default=None,
        help="fairness, calibrate: stop searching after this many minutes (between rounds), then select on the held-out seeds (calibrate: run the held-out presets)",
    )

    animate = commands.add_parser(
        "animate",
        help="watch a run: the rig moving through its recorded poses as MuJoCo's renderer draws it (or matplotlib), framed on what moves, muscles coloured by force, the reference pose as a ghost, the angle error below (MP4, GIF or one PNG frame)",
    )
    animate.add_argument("run_dir", metavar="RUN_DIR", help="a folder cosim run wrote (results.csv, metrics.json)")
    animate.add_argument(
        "--out",
        default=None,
        help="the video: .mp4 (H.264 by the ffmpeg imageio-ffmpeg ships: pip install imageio-ffmpeg), .gif (Pillow) or .png (one frame, at --at); default RUN_DIR/run.mp4, RUN_DIR/run.gif without imageio-ffmpeg",
    )
    animate.add_argument("--fps", type=float, default=30.0, help="frames per second of the video (default 30)")
    animate.add_argument("--speed", type=float, default=1.0, help="simulated seconds per second of video (default 1: real time; 0.25 plays it four times slower)")
    animate.add_argument("--at", type=float, default=None, metavar="T", help="for a .png: the simulated time (s) of its frame (default: the run's end)")
    animate.add_argument("--rig", default=None, help="the run's rig (paper, arm or an MJCF file) where its metrics.json does not say where it is (a run from before cosim animate)")
    view_options(animate)

    draw = commands.add_parser("draw", help="draw a rig at its home pose as PNG: as MuJoCo's renderer draws it, or in 3D, front and top views with matplotlib")
    draw.add_argument("--out", default="rig.png", help="PNG file (default: rig.png)")
    draw.add_argument("--rig", default="paper", help="paper, arm or the path of an MJCF rig file (default: paper)")
    view_options(draw)

    demo = commands.add_parser("demo", help="run the Plant FMU alone under a voltage profile and plot it")
    demo.add_argument("--out", default="results/demo", help="output folder (default: results/demo)")
    demo.add_argument("--stop-time", type=float, default=3.0, help="simulated time (s)")

    args = parser.parse_args(argv)
    from .opengl import mujoco_gl_problem

    if mujoco_gl_problem():  # MuJoCo would refuse to import, with a traceback
        print(f"error: {mujoco_gl_problem()}", file=sys.stderr)
        return 2
    from plant.compiled import KernelError

    try:
        return _command(args, parser)
    except KernelError as error:  # no C compiler for the plant's kernel: what to install, one line
        print(f"error: {error}", file=sys.stderr)
        return 2


def _command(args: argparse.Namespace, parser: argparse.ArgumentParser) -> int:
    """Carry out the parsed command; returns the exit code."""
    if args.command == "build":
        from controllers.gains import rig_gains
        from fmus.build import build_all

        try:
            if args.fmi == 3 and not args.native:
                print("error: --fmi 3 builds the native FMUs (add --native); the Python FMUs are FMI 2.0 only", file=sys.stderr)
                return 2
            _platforms(args)
            if args.native:
                from fmus.native import build_native

                for path in build_native(Path(args.out), args.rig, trajectory=args.trajectory, fmi_version=args.fmi, platforms=args.platforms):
                    print(path)
                return 0
            for path in build_all(Path(args.out), rig=args.rig, trajectory=args.trajectory):
                print(path)
        except ValueError as error:
            print(f"error: {error}", file=sys.stderr)
            return 2
        for note in rig_gains(args.rig).notes:  # derived for the build: the FMUs' start values
            print(f"note: {note}")
        return 0
    if args.command == "run":
        return _run(args)
    if args.command == "import-rig":
        return _import_rig(args)
    if args.command == "reproduce":
        from .studies.reproduce import main as reproduce_main

        return reproduce_main(args.out, args.stop_time, args.study, args.rig, args.tendon_friction, args.animate)
    if args.command == "export-osp":
        return _export(args)
    if args.command == "export-ssp":
        return _export_ssp(args)
    if args.command == "sweep":
        from .studies.sweep import main_sweep

        try:
            return main_sweep(args)
        except ValueError as error:
            print(f"error: {error}", file=sys.stderr)
            return 2
    if args.command == "study":
        from plant import load_rig

        try:
            load_rig(args.rig)
        except ValueError as error:
            print(f"error: {error}", file=sys.stderr)
            return 2
        from .studies.friction import friction_study
        from .studies.sweep import SweepInterrupted

        if args.name == "calibrate":
            return _calibrate(args)
        if args.name == "gains":
            from .studies.gains import gains_study

            rigs = None if args.rig == "paper" else [args.rig]
            gains_study(args.out or "docs/gains", rigs, args.scheduler, args.workers, log=lambda s: print(s, file=sys.stderr, flush=True))
            print((Path(args.out or "docs/gains") / "gains.md").read_text())
            return 0
        try:
            if args.name == "fairness":
                from .studies.fairness import fairness_study

                fairness_study(
                    args.out or "docs/fairness",
                    args.quick,
                    args.scheduler,
                    args.workers,
                    log=lambda s: print(s, file=sys.stderr, flush=True),
                    rig=args.rig,
                    trials=args.trials,
                    max_trials=args.max_trials,
                    minutes=args.minutes,
                )
                return 0
            friction_study(
                args.out or "results/friction",
                args.scheduler,
                args.workers,
                args.stop_time,
                args.quick,
                log=lambda s: print(s, end="" if s.startswith("\r") else "\n", file=sys.stderr, flush=True),
                rig=args.rig,
                tendon_friction=args.tendon_friction or "loss",
                resume=args.resume,
            )
        except SweepInterrupted as stopped:
            if args.name == "fairness":
                where = "every trial of the earlier rounds is in its Optuna journal (fairness.journal); the same command continues it and asks this round's trials again"
            else:
                where = "every finished run is in friction.jsonl; the same command with --resume finishes the rest"
            print(f"\ninterrupted: {stopped.done} of {stopped.total} runs of the last batch finished; {where}", file=sys.stderr)
            return stopped.exit_code
        return 0
    if args.command == "check":
        return _check(args)
    if args.command == "tune":
        from .studies.tune import describe_tune, tune

        try:
            best = tune(args.loop, args.friction, args.budget, args.out, args.scheduler, args.workers, args.stop_time, args.samples, args.rounds, log=None, rig=args.rig)
        except ValueError as error:
            print(f"error: {error}", file=sys.stderr)
            return 2
        print(describe_tune(best))
        if args.out:
            print(f"wrote {Path(args.out) / 'best_gains.json'} (cosim run --gains, cosim check --gains), {Path(args.out) / 'tune.json'} and {Path(args.out) / 'tune_runs.json'}")
        return 0 if best["gains"] else 1
    if args.command == "animate":
        return _animate(args.run_dir, args.out, args.fps, args.speed, args.rig, args.at, args.renderer, args.camera)
    if args.command == "draw":
        from plant import RigFileError

        from .draw import draw_rig

        try:
            drawing = draw_rig(args.out, args.rig, args.renderer, args.camera)
        except RigFileError as error:
            parser.error(str(error))
        except ValueError as error:
            print(f"error: {error}", file=sys.stderr)
            return 2
        if drawing.note:
            print(f"note: {drawing.note}")
        print(drawing.path)
        return 0
    if args.command == "demo":
        from .demo import plant_demo

        if not args.stop_time > 2.0:
            parser.error(f"--stop-time must be > 2 s (the profile ends at 1.5 s), got {args.stop_time}")
        plant_demo(args.out, args.stop_time)
        return 0
    return 2


def view_options(command) -> None:
    """``--renderer`` and ``--camera``, shared by ``cosim animate`` and ``cosim draw``."""
    from .panels import RENDERERS

    command.add_argument(
        "--renderer",
        choices=RENDERERS,
        default=None,
        help="who draws: MuJoCo's renderer (the rig's meshes and materials; needs an OpenGL context: EGL, OSMesa or GLFW, or as MUJOCO_GL says) or matplotlib's lines; default MuJoCo's where it can draw, else matplotlib, saying why",
    )
    command.add_argument(
        "--camera",
        default=None,
        metavar="AZ,EL[,DIST]|NAME",
        help="the view: azimuth and elevation (deg) and optionally the distance (m) of MuJoCo's free camera, aimed at what moves; or the name of a camera in the rig; default the direction where what moves shows most, as close as holds it",
    )


def _animate(run_dir, out=None, fps: float = 30.0, speed: float = 1.0, rig=None, at: float | None = None, renderer: str | None = None, camera: str | None = None) -> int:
    """``cosim animate RUN_DIR [--out F] [--fps N] [--speed S] [--rig R] [--at T] [--renderer R] [--camera C]`` (and ``cosim run --animate``): exit 0, or 2 for bad input."""
    from .animate import animate_run

    try:
        video = animate_run(run_dir, out, fps, speed, rig, at, renderer, camera)
    except ValueError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    if video.note:
        print(f"note: {video.note}")
    if video.frames == 1:
        print(f"wrote {video.path} in {video.seconds:.1f} s")
    else:
        print(f"wrote {video.path}: {video.frames} frames at {fps:g} fps, {video.span:g} s of the run at {speed:g}x, in {video.seconds:.1f} s")
    return 0


def _calibrate(args) -> int:
    """``cosim study calibrate``: the search of the paper's open quantities (:mod:`cosim.studies.calibrate`)."""
    from .studies.calibrate import READINGS, calibrate_study, parse_bounds

    if args.rig != "paper":
        print(f"error: --rig {args.rig}: the study calibrates the paper's reference rig, whose table it fits; it takes no other rig", file=sys.stderr)
        return 2
    try:
        bounds = parse_bounds(args.bound)
    except ValueError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    readings = (args.tendon_friction,) if args.tendon_friction else READINGS
    out = args.out or "docs/calibration"
    calibrate_study(
        out,
        args.quick,
        args.scheduler,
        args.workers,
        log=lambda s: print(s, file=sys.stderr, flush=True),
        trials=args.trials,
        max_trials=args.max_trials,
        minutes=args.minutes,
        readings=readings,
        bounds=bounds,
    )
    print((Path(out) / "REPORT.md").read_text())
    return 0


def _check(args) -> int:
    """``cosim check LOOP --rig R [--friction F] [--trajectory CSV] [--gains FILE] [--set C.P=V ...]``: exit 0 when the loop keeps its trajectory (stable or marginal), 1 when lost, 2 bad input."""
    from controllers.gains import loop_defaults
    from controllers.trajectory import load_trajectory
    from plant import load_rig

    from .check import check_loop

    try:
        rig = load_rig(args.rig)
        overrides = {**(load_gains(args.gains, "bank") if args.gains else {}), **parse_set(args.set)}
        trajectory = load_trajectory(rig, args.trajectory) if args.trajectory else None
        gains, result = check_loop(args.loop, rig, None if args.friction == "file" else args.friction, overrides, trajectory, workers=args.workers, scheduler=args.scheduler)
    except (ValueError, FileNotFoundError) as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    print(f"{args.loop} on {Path(str(args.rig)).name} at {args.friction} friction: " + ", ".join(f"{g}" for g in gains.values()))
    for note in loop_defaults(args.loop, rig)[1]:
        print(f"note: {note}")
    print(result.report())
    return 0 if result.kept else 1


if __name__ == "__main__":
    sys.exit(main())

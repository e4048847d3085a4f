"""Python API: ``cosim.run("dsc", friction="high")`` runs a loop through the FMUs and returns a :class:`CosimResult`."""

from __future__ import annotations

import json
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from plant.parameters import FRICTION_PRESETS

from .faults import Faults
from .master import Master, Recording
from .metrics import (
    Divergence,
    StreamingMetrics,
    error_vectors,
    joint_errors,
    tracking_metrics,
)
from .system import LOOPS, SystemDescription, SystemError, Value, read_ssd, rig_system

__all__ = ["CosimResult", "StreamingRecording", "friction_overrides", "load_system", "metric_outputs", "plant_overrides", "run", "run_on", "tendon_friction_overrides"]


@dataclass
class CosimResult:
    """A co-simulation's time series by variable name (``"plant.alpha[1]"``), with its metrics.

    Attributes
    ----------
    name : str
        The system (loop) name.
    time : ndarray
        Sample times (s).
    series : dict[str, ndarray]
        Every recorded output, ``component.variable``.
    metrics : dict[str, float]
        docs/model.md section 5 (rad, rad/s, V), plus ``qp_fallbacks`` when the central controller reports them.
    settings : dict
        How the run was made (loop, friction, overrides, algorithm, stop time, rig).
    rig : Rig or None
        The rig the FMUs were built for (None: FMUs that name no rig, taken as the paper rig).
    """

    name: str
    time: np.ndarray
    series: dict[str, np.ndarray]
    metrics: dict[str, Any] = field(default_factory=dict)
    settings: dict = field(default_factory=dict)
    csv_path: Path | None = None
    rig: Any = None
    #: Recorded String outputs, one text per sample (``time``), by name; written to ``strings.csv``.
    strings: dict[str, list[str]] = field(default_factory=dict)

    def __getitem__(self, name: str) -> np.ndarray:
        if name == "time":
            return self.time
        return self.series[name]

    def _stack(self, component: str, base: str) -> np.ndarray:
        columns, k = [], 1
        while f"{component}.{base}[{k}]" in self.series:
            columns.append(self.series[f"{component}.{base}[{k}]"])
            k += 1
        return np.column_stack(columns)

    @property
    def joints(self):
        """The rig's joints (the paper rig's one ball joint when the FMUs name no rig)."""
        from .metrics import PAPER_JOINTS

        return self.rig.joints if self.rig is not None else PAPER_JOINTS

    @property
    def alpha(self) -> np.ndarray:
        """Pose (samples, nq)."""
        return self._stack("plant", "alpha")

    @property
    def omega(self) -> np.ndarray:
        """Velocity (samples, nv)."""
        return self._stack("plant", "omega")

    @property
    def alpha_d(self) -> np.ndarray:
        return self._stack("reference", "alpha_d")

    @property
    def omega_d(self) -> np.ndarray:
        return self._stack("reference", "omega_d")

    @property
    def error_vectors(self) -> np.ndarray:
        """Per-dof errors (rad), per sample: a ball joint's body-frame rotation vector from actual to desired, a hinge's ``q_d - q``."""
        return error_vectors(self.alpha, self.alpha_d, self.joints)

    @property
    def joint_errors(self) -> np.ndarray:
        """Per-joint position errors (rad), shape (samples, joints)."""
        return joint_errors(self.alpha, self.alpha_d, self.joints)

    @property
    def angle_error(self) -> np.ndarray:
        """``e = sqrt(sum_j e_j^2)`` (rad) per sample; on the paper rig the rotation angle."""
        e = self.joint_errors
        return e[:, 0] if e.shape[1] == 1 else np.sqrt(np.sum(e * e, axis=1))

    def to_csv(self, path: str | Path) -> Path:
        """Write every series as CSV in FMI cross-check form (``fmpy.util.read_csv`` reads it)."""
        return write_series_csv(path, self.time, self.series)

    def plot(self, path: str | Path, title: str | None = None) -> Path:
        """The velocity and angle errors of Fig. 3 as PNG."""
        from .plots import plot_errors

        return plot_errors(self, path, title)

    def save(self, out: str | Path) -> Path:
        """Write ``results.csv``, ``metrics.json`` and ``errors.png`` into ``out`` (a streamed run has its CSV already)."""
        out = Path(out)
        out.mkdir(parents=True, exist_ok=True)
        if getattr(self, "csv_path", None) is None:
            self.to_csv(out / "results.csv")
        (out / "metrics.json").write_text(json.dumps({**self.metrics, "settings": self.settings}, indent=2) + "\n")
        if self.strings:
            import csv

            with open(out / "strings.csv", "w", newline="") as f:
                writer = csv.writer(f)
                writer.writerow(["time", *self.strings])
                writer.writerows([repr(float(t)), *(texts[k] for texts in self.strings.values())] for k, t in enumerate(self.time))
        if len(self.time) > 1 and "mean_error" in self.metrics:
            self.plot(out / "errors.png")
        elif len(self.time) > 1 and self.series:
            from .plots import plot_outputs

            plot_outputs(self, out / "outputs.png")
        return out

    @property
    def figure_name(self) -> str:
        """The figure :meth:`save` writes: ``errors.png`` for a musculoskeletal loop, else ``outputs.png``."""
        return "errors.png" if "mean_error" in self.metrics else "outputs.png"


class StreamingRecording:
    """Receives recorded rows in chunks: writes them to CSV and folds them into the metrics, keeping neither.

    Used by the master through ``Master.run(..., sink=...)`` for long runs.
    """

    def __init__(self, path: str | Path, names: list[str], effort: list[str], joints=None, divergence: Divergence | None = None) -> None:
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.names = list(names)
        self._file = open(self.path, "w")
        self._file.write(",".join(f'"{n}"' for n in ["time"] + self.names) + "\n")
        from .metrics import PAPER_JOINTS

        joints = joints or PAPER_JOINTS
        nq, nv = sum(j.nq for j in joints), sum(j.nv for j in joints)
        col = {n: k for k, n in enumerate(self.names)}
        self._columns: dict[str, list] = {
            "alpha": [col.get(f"plant.alpha[{k}]") for k in range(1, nq + 1)],
            "omega": [col.get(f"plant.omega[{k}]") for k in range(1, nv + 1)],
            "alpha_d": [col.get(f"reference.alpha_d[{k}]") for k in range(1, nq + 1)],
            "omega_d": [col.get(f"reference.omega_d[{k}]") for k in range(1, nv + 1)],
            "v": [col.get(n) for n in effort],
        }
        self._fallbacks = [k for k, n in enumerate(self.names) if n.endswith(".qp_fallbacks")]
        self.metrics = StreamingMetrics(joints, divergence) if all(None not in c for c in self._columns.values()) else None
        self.last_time: float | None = None
        self._last_row: np.ndarray | None = None

    def write(self, times: np.ndarray, rows: np.ndarray) -> None:
        if not len(times):
            return
        np.savetxt(self._file, np.column_stack([times, rows]), fmt="%.17g", delimiter=",")
        if self.metrics is not None:
            c = self._columns
            self.metrics.update(rows[:, c["alpha"]], rows[:, c["omega"]], rows[:, c["alpha_d"]], rows[:, c["omega_d"]], rows[:, c["v"]], times)
        self.last_time, self._last_row = float(times[-1]), rows[-1].copy()

    def close(self) -> None:
        if not self._file.closed:
            self._file.close()

    def result(self, name: str, settings: dict) -> CosimResult:
        metrics = self.metrics.result() if self.metrics is not None and self.metrics.n else {}
        if self._fallbacks and self._last_row is not None:
            metrics["qp_fallbacks"] = int(sum(self._last_row[k] for k in self._fallbacks))
        if "plant.voltage_noise" in self.names and self._last_row is not None:
            metrics["voltage_noise"] = float(self._last_row[self.names.index("plant.voltage_noise")])
        series: dict[str, np.ndarray] = {}
        return CosimResult(name, np.array([] if self.last_time is None else [self.last_time]), series, metrics, settings, self.path)


def write_series_csv(path: str | Path, time: np.ndarray, series: dict[str, np.ndarray]) -> Path:
    names = ["time"] + list(series)
    data = np.column_stack([time] + [series[n] for n in series]) if len(time) else np.zeros((0, len(names)))
    path = Path(path)
    with open(path, "w") as f:
        f.write(",".join(f'"{n}"' for n in names) + "\n")
        np.savetxt(f, data, fmt="%.17g", delimiter=",")
    return path


def load_system(loop: str | Path, layout: str = "distributed", rig="paper") -> SystemDescription:
    """A built-in loop (``"cfc"``, ``"dsc"``, ``"adsc"``) in a layout for a rig, or an ``.ssd`` file (its own layout and rig)."""
    if str(loop) in LOOPS:
        return rig_system(str(loop), layout, rig)
    path = Path(loop)
    if path.suffix == ".ssp":
        from .ssp import read_ssp

        return read_ssp(path)
    if path.suffix != ".ssd":
        raise SystemError(f"loop must be one of {', '.join(LOOPS)}, a path to an .ssd file or an .ssp archive, got {str(loop)!r}")
    return read_ssd(path)


def friction_overrides(friction: str | None, rig=None) -> dict[str, float]:
    """The plant parameters of a friction preset, as ``{"plant.tau_s": ...}`` (per muscle or dof where the rig's FMUs have them so);
    none for ``None`` or ``"file"`` (the rig file's own values)."""
    if friction in (None, "file"):
        return {}
    if friction not in FRICTION_PRESETS:
        raise SystemError(f"friction must be one of {', '.join(FRICTION_PRESETS)}, got {friction!r}")
    return plant_overrides(FRICTION_PRESETS[friction], rig)


def tendon_friction_overrides(reading: str) -> dict[str, int]:
    """``{"plant.tendon_friction": 1 or 2}`` for the reading ``"loss"`` or ``"coulomb"`` of eq. 58."""
    from plant.parameters import TENDON_FRICTION, check_tendon_friction

    try:
        return {"plant.tendon_friction": TENDON_FRICTION[check_tendon_friction(reading)]}
    except ValueError as error:
        raise SystemError(str(error)) from None


def plant_overrides(values: dict[str, float], rig=None, component: str = "plant") -> dict[str, float]:
    """``{"tau_s": 0.05}`` as overrides of a component's rig parameters: ``{"plant.tau_s": 0.05}``, or one per
    muscle or dof (``plant.tau_s[1]`` ...) where the rig's FMUs declare that parameter so."""
    if rig is None:
        return {f"{component}.{k}": v for k, v in values.items()}
    from fmus.tables import rig_variables

    return {f"{component}.{v.name}": value for k, value in values.items() for v in rig_variables(rig, (k,))}


def split_overrides(overrides: Mapping[str, Value]) -> dict[str, dict[str, Value]]:
    """``{"plant.mu_c": 0.2}`` -> ``{"plant": {"mu_c": 0.2}}``."""
    by_component: dict[str, dict[str, Value]] = {}
    for key, value in overrides.items():
        component, _, name = key.partition(".")
        if not name:
            raise SystemError(f"override {key!r} must be COMPONENT.PARAMETER, e.g. plant.mu_c")
        by_component.setdefault(component, {})[name] = value
    return by_component


def effort_sources(system: SystemDescription) -> list[str]:
    """The outputs that drive the plant's voltage inputs ``v[i]`` (the control effort)."""
    return [f"{c.start_element}.{c.start_connector}" for c in system.connections if c.end_element == "plant" and c.end_connector.startswith("v[")]


def divergence_rule(rig, parameters: Mapping[str, Mapping[str, Value]] | None = None) -> Divergence | None:
    """The rule that tells a lost run (:class:`~cosim.metrics.Divergence`) for a loop on ``rig``, with the plant's
    voltage limit as ``parameters`` set it (a lower supply voltage); None without a rig."""
    if rig is None:
        return None
    from controllers.divergence import error_bounds

    plant = (parameters or {}).get("plant", {})
    v_max = np.array([plant.get(f"V_max[{i + 1}]", plant.get("V_max", limit)) for i, limit in enumerate(rig.muscle["V_max"])], dtype=float)
    return Divergence(error_bounds(rig), v_max)


def is_musculoskeletal(master: Master) -> bool:
    """Whether a loop is one of this project's: it holds this project's Plant FMU (built for a rig) as ``plant``."""
    from fmus.build import fmu_rig_info

    plant = master.by_name.get("plant")
    return plant is not None and plant.fmu.md.coSimulation.modelIdentifier == "Plant" and fmu_rig_info(plant.fmu.path) is not None


def output_summary(series: dict[str, np.ndarray]) -> dict[str, dict[str, float]]:
    """Per recorded variable: its minimum, maximum and final value (the metrics of a loop that is not this project's)."""
    return {name: {"min": float(np.min(v)), "max": float(np.max(v)), "final": float(v[-1])} for name, v in series.items() if len(v)}


def result_from(system: SystemDescription, recording: Recording, settings: dict, rig=None, divergence: Divergence | None = None, musculoskeletal: bool = True) -> CosimResult:
    """The result of a run: the tracking metrics of a musculoskeletal loop, else the summary of every recorded output."""
    series = {name: recording.values[:, k].copy() for k, name in enumerate(recording.names)}
    result = CosimResult(system.name, recording.time.copy(), series, {}, settings, rig=rig, strings=dict(recording.strings))
    if not musculoskeletal or "plant.alpha[1]" not in series or "reference.alpha_d[1]" not in series:
        result.metrics = {"summary": output_summary(series)} if len(result.time) else {}
        return result
    if len(result.time):
        v = np.column_stack([series[s] for s in effort_sources(system)])
        result.metrics = tracking_metrics(result.alpha, result.omega, result.alpha_d, result.omega_d, v, result.joints, result.time, divergence)
        fallbacks = [series[n][-1] for n in series if n.endswith(".qp_fallbacks")]
        if fallbacks:
            result.metrics["qp_fallbacks"] = int(sum(fallbacks))
        if "plant.voltage_noise" in series:
            result.metrics["voltage_noise"] = float(series["plant.voltage_noise"][-1])
    return result


def _with_host(platforms, fmi_version: int) -> list[str] | None:
    """``platforms`` (None, ``"all"`` or FMI 3.0 platform tuples) with this machine's among them, or None."""
    from plant.toolchain import parse_platforms

    return None if platforms is None else [p.name for p in parse_platforms(platforms, fmi_version, with_host=True)]


def run(
    loop: str | Path | SystemDescription = "dsc",
    friction: str | None = None,
    overrides: Mapping[str, Value] | None = None,
    stop_time: float = 15.0,
    algorithm: str = "gauss-seidel",
    fmu_dir: str | Path | None = None,
    record_interval: float | None = None,
    progress: Callable[[float], None] | None = None,
    checkpoint: str | Path | None = None,
    checkpoint_every: float | None = None,
    resume: str | Path | None = None,
    layout: str = "distributed",
    faults: Faults | None = None,
    stream_to: str | Path | None = None,
    rig="paper",
    tendon_friction: str | None = None,
    trajectory=None,
    native: bool = False,
    fmi_version: int = 2,
    platforms=None,
) -> CosimResult:
    """Run a closed loop through its FMUs with the multi-rate master.

    Before anything runs, the trajectory is checked against the rig at the chosen friction
    (:func:`controllers.feasibility.check_trajectory`: workspace and drives' limits); an
    infeasible one raises its one-line reason. The metrics carry ``trajectory_scale`` (the share of
    the default amplitude used, 1 unless the default had to shrink) and, when it shrank,
    ``trajectory_note``.

    Parameters
    ----------
    loop : {"cfc", "dsc", "adsc"}, path to an ``.ssd`` file, or a SystemDescription
    friction : {"low", "high"} or None
        Friction preset applied to the component ``plant`` when the system has one (before
        ``overrides``); None (default) keeps the rig file's values (for the paper rig: ``low``).
    overrides : dict, optional
        ``{"component.parameter": value}``, e.g. ``{"dsc.Lambda1": 8}``.
    stop_time : float
        Simulated time (s).
    algorithm : {"gauss-seidel", "jacobi"}
    fmu_dir : path, optional
        Where to find FMUs that are not beside the system description;
        default: the project's FMUs, built on first use.
    record_interval : float, optional
        Sampling interval of the recorded series and the metrics (s), a multiple of the base tick
        (the greatest common divisor of the component steps). Default: 5 ms where that is a multiple
        of the tick (every loop of this project), else the smallest component step.
    checkpoint, checkpoint_every, resume
        Write the whole co-simulation to ``checkpoint`` every ``checkpoint_every``
        simulated seconds; or continue from the checkpoint file ``resume``.
    layout : {"distributed", "bank"}
        For a built-in loop: one muscle-controller FMU instance per muscle, or one for all.
    faults : Faults, optional
        Sensor noise, a failing muscle, a lower voltage limit, model mismatch (:mod:`cosim.faults`).
    stream_to : path, optional
        Write the series to this CSV file as they are recorded instead of keeping them: memory
        stays bounded for long runs; the result then carries the metrics and ``csv_path``.
    rig : str, path or Rig
        For a built-in loop: the rig (``"paper"``, ``"arm"`` or an MJCF file); its loop is
        generated and its FMUs built on first use (cached by the rig file's hash).
    tendon_friction : {"loss", "coulomb"}, optional
        The plant's reading of eq. 58 (``plant.tendon_friction``; default: the rig's, ``loss``).
    trajectory : path or TableTrajectory, optional
        The user's motion, a CSV table (:func:`controllers.trajectory.load_trajectory`): the Reference
        FMU is built carrying it (cached by the table's hash). A
        :class:`~controllers.trajectory.RigTrajectory` sets the Reference FMU's profile parameters.
        Default: the rig's default trajectory.
    native : bool
        Without ``fmu_dir``: the native FMUs (C, no Python at run time; ``cosim build --native``)
        instead of the Python ones.
    fmi_version : int
        With ``native``: 2, or 3 for the native FMUs as FMI 3.0 Co-Simulation FMUs (``cosim build --native --fmi 3``).
    platforms : str or list of str, optional
        With ``native``: the platforms each FMU built has a binary for (``"all"`` or FMI 3.0 platform
        tuples, ``cosim build --native --platforms``), this machine's among them (the one this master runs).
        Default: this machine's.

    Raises
    ------
    CosimError
        With the component, variable and time of the failure; its ``result``
        holds the series recorded up to the failure.
    """
    from controllers.trajectory import RigTrajectory, TableTrajectory

    from .fmucache import project_fmu_dir

    system = loop if isinstance(loop, SystemDescription) else load_system(loop, layout, rig)
    table = None
    if isinstance(trajectory, TableTrajectory):
        table = Path(trajectory.source)
    elif isinstance(trajectory, RigTrajectory):
        overrides = {**profile_overrides(trajectory), **(overrides or {})}
    elif trajectory is not None:
        table = Path(trajectory)
    fmu_dir = Path(fmu_dir) if fmu_dir else project_fmu_dir(rig=rig, trajectory=table, native=native, fmi_version=fmi_version, platforms=_with_host(platforms, fmi_version))
    if tendon_friction is not None:
        overrides = {**tendon_friction_overrides(tendon_friction), **(overrides or {})}
    with Master(system, fmu_dir, algorithm) as master:
        known = {} if table is None else {"trajectory": str(table)}
        source = rig_file(rig, master.rig_model)
        if source is not None:
            known["rig_file"] = source
        return run_on(master, friction, overrides, stop_time, record_interval, progress, checkpoint, checkpoint_every, resume, faults, stream_to, known=known)


def rig_file(rig, built) -> str | None:
    """The resolved path of ``rig``'s file when it is not a shipped rig and is the rig ``built`` (the FMUs' rig,
    compared by digest): what reloads a run's rig later (``cosim animate``); None where the rig's name does."""
    from plant import RIGS, load_rig

    if built is None or (isinstance(rig, str) and rig in RIGS):
        return None
    loaded = load_rig(rig, check_home=False)  # a Rig stays itself
    if loaded.path is None or loaded.digest != built.digest:
        return None
    path = Path(loaded.path).resolve()
    return None if path in {p.resolve() for p in RIGS.values()} else str(path)


def profile_overrides(trajectory) -> dict[str, float]:
    """A :class:`~controllers.trajectory.RigTrajectory` as the Reference FMU's parameters (amplitude, axis per joint; duration)."""
    from fmus.reference_fmu import parameter_names

    rig = trajectory.rig
    out: dict[str, float] = {"reference.duration": trajectory.duration}
    for j, amplitude, axis in zip(rig.joints, parameter_names(rig, "amplitude_deg"), parameter_names(rig, "axis_deg")):
        out[f"reference.{amplitude}"] = trajectory.motions[j.name].peak_deg
        out[f"reference.{axis}"] = trajectory.motions[j.name].axis_deg
    return out


def check_before_run(master: Master, friction, overrides) -> tuple[float, str | None]:
    """Check the loop's trajectory against its rig at ``friction`` before it runs (a loop of this project's:
    a Plant and a Reference FMU built for a rig; the table its Reference FMU carries, or the profile its
    parameters give); the default trajectory's scale and note.

    Raises
    ------
    InfeasibleTrajectory
        The one-line reason (time, pose, torque, muscles at their limits).
    """
    from controllers.feasibility import check_trajectory, default_trajectory
    from controllers.trajectory import JointMotion, RigTrajectory, load_trajectory
    from fmus.reference_fmu import TRAJECTORY_FILE, parameter_names

    rig = master.rig_model
    if rig is None or not {"plant", "reference"} <= set(master.by_name):
        return 1.0, None
    default = default_trajectory(rig)
    table = Path(master.by_name["reference"].fmu.unzip_dir) / "resources" / TRAJECTORY_FILE
    if table.is_file():
        check_trajectory(rig.with_friction(friction), load_trajectory(rig, table))
        return 1.0, None
    values = {k.partition(".")[2]: v for k, v in (overrides or {}).items() if k.startswith("reference.")}
    motions = {}
    for j, amplitude, axis in zip(rig.joints, parameter_names(rig, "amplitude_deg"), parameter_names(rig, "axis_deg")):
        base = default.trajectory.motions[j.name]
        motions[j.name] = JointMotion.from_peak(float(values.get(amplitude, base.peak_deg)), float(values.get(axis, base.axis_deg)))
    trajectory = RigTrajectory(rig, float(values.get("duration", default.trajectory.duration)), motions)
    check_trajectory(rig.with_friction(friction), trajectory)
    changed = any(m != default.trajectory.motions[name] for name, m in motions.items())
    return (1.0, None) if changed else (default.scale, default.note)


def run_on(
    master: Master,
    friction: str | None = None,
    overrides: Mapping[str, Value] | None = None,
    stop_time: float = 15.0,
    record_interval: float | None = None,
    progress: Callable[[float], None] | None = None,
    checkpoint: str | Path | None = None,
    checkpoint_every: float | None = None,
    resume: str | Path | None = None,
    faults: Faults | None = None,
    stream_to: str | Path | None = None,
    record: list[str] | None = None,
    known: Mapping[str, Any] | None = None,
) -> CosimResult:
    """:func:`run` on a master that is already loaded (a sweep worker reuses one, :meth:`Master.reset` between runs).

    ``record`` limits the recorded outputs (default: every output of every component); ``known`` are
    settings the caller knows and the master does not (the rig's file, the trajectory's table), recorded
    with the run's settings. A rig's settings are its ``rig`` name and ``rig_digest`` (SHA-256 of its file).
    """
    from .fmi import CosimError

    system = master.system
    musculoskeletal = is_musculoskeletal(master)
    settings: dict[str, Any] = {"loop": system.name, "friction": friction, "overrides": dict(overrides or {}), "algorithm": master.algorithm, "stop_time": stop_time}
    rig = master.rig_model
    if rig is not None:
        settings.update(rig=rig.name, rig_digest=rig.digest)
    settings.update(known or {})
    scale, note = check_before_run(master, friction, overrides)
    preset = friction_overrides(friction, rig) if any(c.name == "plant" for c in system.components) else {}
    scenario = {}
    if faults is not None:
        scenario = faults.overrides(system, friction, rig if rig is not None else "paper")
        settings["faults"] = faults.describe()
    parameters = split_overrides({**preset, **scenario, **(overrides or {})})
    if record is None:  # every output the master carries (String ones beside the numbers: CosimResult.strings, strings.csv)
        record = [f"{i.name}.{v.name}" for i in master.instances for v in i.fmu.md.modelVariables if v.causality == "output" and i.fmu.carried(v)]
    sink = StreamingRecording(stream_to, record, effort_sources(system), rig.joints if rig is not None else None, divergence_rule(rig, parameters)) if stream_to is not None else None
    try:
        with master.interruptible():
            recording = master.run(stop_time, record, record_interval, parameters, progress, checkpoint, checkpoint_every, resume, sink)
    except CosimError as error:
        if sink is not None:
            sink.close()
            error.result = sink.result(system.name, settings)
        elif error.result is not None:
            error.result = result_from(system, error.result, settings, rig, divergence_rule(rig, parameters), musculoskeletal)
        if error.result is not None and error.result.metrics and _plant_diverged(error):
            metrics = error.result.metrics
            if not metrics.get("diverged"):
                metrics.update(diverged=True, diverged_at=error.time)
        from .fmi import Interrupted

        if isinstance(error, Interrupted) and error.result is not None:
            error.result.metrics.update(interrupted=True, time_reached=error.time)
        raise
    if master.ended is not None:
        settings["ended"] = {"component": master.ended[0], "time": master.ended[1]}
    if sink is not None:
        sink.close()
        result = sink.result(system.name, settings)
    else:
        result = result_from(system, recording, settings, rig, divergence_rule(rig, parameters), musculoskeletal)
    if not musculoskeletal:
        return result
    result.metrics["trajectory_scale"] = scale
    if note:
        result.metrics["trajectory_note"] = note
    return result


def _plant_diverged(error) -> bool:
    """Whether a co-simulation failed because the plant's state became non-finite (the loop diverged)."""
    return error.component == "plant" and any("diverged" in text for text in [str(error), *error.log])


def metric_outputs(system: SystemDescription, rig=None) -> list[str]:
    """The outputs the metrics need: pose, reference, effort and QP fallbacks (what a sweep records)."""
    nq, nv = (rig.nq, rig.nv) if rig is not None else (4, 3)
    names = [f"plant.alpha[{k}]" for k in range(1, nq + 1)] + [f"plant.omega[{k}]" for k in range(1, nv + 1)]
    names += [f"reference.alpha_d[{k}]" for k in range(1, nq + 1)] + [f"reference.omega_d[{k}]" for k in range(1, nv + 1)]
    names += effort_sources(system)
    names += [f"{c.name}.qp_fallbacks" for c in system.components if c.name in ("cfc", "dsc", "adsc")]
    return names + ["plant.voltage_noise"]

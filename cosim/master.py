"""The multi-rate co-simulation master on FMPy.

Semantics (what the tests check):

- The base tick is the greatest common divisor of the components' step sizes;
  a component steps at the ticks its period divides, from ``t`` by its own
  step, and its outputs are held in between.
- **Gauss-Seidel** (default, the paper's Simulink setup): within a tick,
  components with direct feedthrough (the controllers) step first, in the
  topological order of the connections among them (central controller before
  the muscle controllers), each reading the newest values; components without
  direct feedthrough (plant, reference: outputs that depend on their state
  only, declared by ``dependencies=""`` in their model description) are read
  as they are at ``t`` and step last. So controller outputs computed from
  the plant's outputs at ``t`` drive the plant over ``[t, t + h)``.
- **Jacobi** (libcosim's fixed-step algorithm, reproduced exactly): every due
  component steps from the inputs last transferred to it; after the tick,
  a connection transfers its value when the new step count is a multiple of
  the least common multiple of its two components' periods. A sampled
  controller's output then reaches its consumer one controller period later.
- Variables are recorded every ``record_interval`` as the consumers see them
  at ``t``, and at the stop time.
- Every instance is terminated and freed, also when a step fails; the error
  then carries what was recorded so far.
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import shutil
import signal
import tempfile
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .fmi import CosimError, FMUFile, Instance, Interrupted, bus_kind
from .system import SystemDescription, Value

__all__ = ["ALGORITHMS", "CosimError", "Interrupted", "Master", "Recording"]

ALGORITHMS = ("gauss-seidel", "jacobi")
_NS = 1e9  # step sizes are handled as integer nanoseconds
#: The recording's interval (s) where it is a multiple of the base tick (:meth:`Master.default_record_interval`).
DEFAULT_RECORD_INTERVAL = 5e-3


@dataclass
class Recording:
    """Recorded time series: ``time`` (s) and ``values`` (samples x variables) named ``component.variable``."""

    time: np.ndarray
    names: list[str]
    values: np.ndarray
    #: Recorded String outputs, one text per sample, by name.
    strings: dict[str, list[str]] = field(default_factory=dict)

    def __getitem__(self, name: str) -> np.ndarray:
        try:
            return self.values[:, self.names.index(name)]
        except ValueError:
            raise KeyError(f"{name!r} was not recorded") from None


class _Recorder:
    """Recorded samples: kept in memory, or handed to a sink in chunks (constant memory for long runs)."""

    CHUNK = 2000

    def __init__(self, n_columns: int, sink=None) -> None:
        self.times: list[float] = []
        self.rows: list[np.ndarray] = []
        self.strings: list[list[str]] = []
        self.n_columns = n_columns
        self.sink = sink

    def add(self, t: float, row: np.ndarray) -> None:
        self.times.append(t)
        self.rows.append(row)
        if self.sink is not None and len(self.times) >= self.CHUNK:
            self.flush()

    def flush(self) -> None:
        if self.sink is not None:
            self.sink.write(np.array(self.times), self.values())
            self.times.clear()
            self.rows.clear()

    def values(self) -> np.ndarray:
        return np.array(self.rows) if self.rows else np.zeros((0, self.n_columns))


def _ticks(step: float, what: str) -> int:
    if not (isinstance(step, (int, float)) and math.isfinite(step) and step > 0):
        raise CosimError(f"{what} must be a positive number of seconds, got {step!r}")
    n = round(step * _NS)
    if n < 1 or abs(n - step * _NS) > 1e-3:
        raise CosimError(f"{what} = {step!r} s is not a whole number of nanoseconds; step sizes must be commensurate")
    return int(n)


class Master:
    """Load a system's FMUs, connect and initialise the components, and step them at their own rates.

    Parameters
    ----------
    system : SystemDescription
        Components (instance names, FMU sources, steps, parameters) and connections.
    fmu_dir : path, optional
        Folder in which to look for FMU sources that are not found beside the
        system description (the project's FMU cache for the built-in loops).
    algorithm : {"gauss-seidel", "jacobi"}

    Use as a context manager, or call :meth:`close`: every instance is freed.
    """

    def __init__(self, system: SystemDescription, fmu_dir: str | Path | None = None, algorithm: str = "gauss-seidel") -> None:
        if algorithm not in ALGORITHMS:
            raise CosimError(f"algorithm must be one of {', '.join(ALGORITHMS)}, got {algorithm!r}")
        self.system = system
        self.algorithm = algorithm
        self.instances: list[Instance] = []
        #: The number of a signal that asked the run to stop; the loop stops at the next tick.
        self.stop_requested: int | None = None
        self._unzip_root = Path(tempfile.mkdtemp(prefix="msk-cosim-"))
        try:
            self._load(Path(fmu_dir) if fmu_dir else None)
            self._wire()
        except BaseException:
            self.close()
            raise

    # -- loading and wiring ------------------------------------------------------------------

    def _resolve(self, spec) -> Path:
        candidates = []
        source = Path(spec.source)
        if source.is_absolute():
            candidates.append(source)
        else:
            if self.system.path is not None:
                candidates.append(self.system.path.parent / source)
            if self._fmu_dir is not None:
                candidates.append(self._fmu_dir / source.name)
        for c in candidates:
            if c.is_file():
                return c
        looked = ", ".join(str(c) for c in candidates) or spec.source
        raise CosimError(f"component {spec.name!r}: FMU file {spec.source!r} not found (looked in {looked})", spec.name)

    def _load(self, fmu_dir: Path | None) -> None:
        self._fmu_dir = fmu_dir
        files: dict[Path, FMUFile] = {}
        names = [c.name for c in self.system.components]
        if len(set(names)) != len(names):
            raise CosimError(f"component names must be unique, got {names}")
        for spec in self.system.components:
            path = self._resolve(spec).resolve()
            if path not in files:
                try:
                    files[path] = FMUFile(path, self._unzip_root)
                except Exception as error:
                    raise CosimError(f"component {spec.name!r}: cannot read FMU {path}: {error}", spec.name) from None
            instance = Instance(spec.name, files[path], spec.step)
            self.instances.append(instance)
        self.by_name = {i.name: i for i in self.instances}
        self.rig = self._common_rig(files)

    def _common_rig(self, files: dict) -> dict | None:
        """The rig every FMU was built for (``{"name", "sha256", ...}``); refuse FMUs of two rigs."""
        from fmus.build import fmu_rig_info

        seen: dict[str, tuple[str, dict]] = {}
        for instance in self.instances:
            info = fmu_rig_info(instance.fmu.path)
            if info is not None:
                seen.setdefault(info["sha256"], (instance.name, info))
        if len(seen) > 1:
            (a, ra), (b, rb) = list(seen.values())[:2]
            raise CosimError(
                f"components {a!r} and {b!r} were built for different rigs: {a!r} for rig '{ra['name']}' (sha256 {ra['sha256'][:12]}), "
                f"{b!r} for rig '{rb['name']}' (sha256 {rb['sha256'][:12]}); build every FMU of a loop for one rig (cosim build --rig R)"
            )
        return next(iter(seen.values()))[1] if seen else None

    @property
    def rig_model(self):
        """The :class:`~plant.rig.Rig` the FMUs were built for (read from one FMU's resources), or None."""
        if self.rig is None:
            return None
        if not hasattr(self, "_rig_model"):
            from fmus.build import fmu_rig_info
            from fmus.resources import fmu_rig

            instance = next(i for i in self.instances if fmu_rig_info(i.fmu.path) is not None)
            self._rig_model = fmu_rig(Path(instance.fmu.unzip_dir) / "resources")
        return self._rig_model

    def _wire(self) -> None:
        system = self.system
        # step sizes: integer ticks of the greatest common divisor
        steps = {i.name: _ticks(i.step, f"step size of component {i.name!r}") for i in self.instances}
        tick = 0
        for s in steps.values():
            tick = math.gcd(tick, s)
        self.tick_ns = tick
        self.tick = tick / _NS
        self.period = {name: s // tick for name, s in steps.items()}
        # connections: one source per input, outputs to inputs
        sources: dict[tuple[str, str], tuple[str, str]] = {}
        strings: dict[tuple[str, str], tuple[str, str]] = {}
        for c in system.connections:
            for element in (c.start_element, c.end_element):
                if element not in self.by_name:
                    raise CosimError(f"connection {c}: no component {element!r}; components: {', '.join(self.by_name)}")
            out = self.by_name[c.start_element].fmu.variable(c.start_connector, c.start_element, "output")
            into = self.by_name[c.end_element].fmu.variable(c.end_connector, c.end_element, "input")
            kinds = [bus_kind(v.type) for v in (out, into)]
            if kinds[0] != kinds[1]:
                raise CosimError(
                    f"connection {c}: {c.start_element}.{c.start_connector} is {out.type} and {c.end_element}.{c.end_connector} is {into.type}; "
                    "a connection joins variables of one kind (floating-point, integer, Boolean or String)"
                )
            key = (c.end_element, c.end_connector)
            if key in sources or key in strings:
                raise CosimError(f"input {c.end_element}.{c.end_connector} is connected twice: from {'.'.join(sources.get(key) or strings[key])} and {c.start_element}.{c.start_connector}")
            if "string" in kinds:  # off the numeric bus: the consumer reads its source's string before each of its steps
                strings[key] = (c.start_element, c.start_connector)
                continue
            sources[key] = (c.start_element, c.start_connector)
        self.sources = sources
        for (dst, var), (src, out) in strings.items():
            self.by_name[dst].string_inputs.append((self.by_name[dst].fmu.variables[var].valueReference, self.by_name[src], self.by_name[src].fmu.variables[out].valueReference))
        outputs: dict[str, list[str]] = {i.name: [] for i in self.instances}
        for src, var in sources.values():
            if var not in outputs[src]:
                outputs[src].append(var)
        self._extra_outputs = outputs
        # order: feedthrough components topologically, then the state-only ones
        feed = [i for i in self.instances if i.fmu.feedthrough]
        after: dict[str, set[str]] = {i.name: set() for i in feed}
        for (dst, _), (src, _) in sources.items():
            if dst in after and src in after and src != dst:
                after[dst].add(src)
        order: list[Instance] = []
        placed: set[str] = set()
        while len(order) < len(feed):
            ready = [i for i in feed if i.name not in placed and after[i.name] <= placed]
            if not ready:
                loop = sorted(set(after) - placed)
                raise CosimError(f"algebraic loop among components with direct feedthrough: {', '.join(loop)}")
            order.append(ready[0])
            placed.add(ready[0].name)
        self.order = order + [i for i in self.instances if not i.fmu.feedthrough]

    def _bind(self, record: Sequence[str]) -> None:
        """Lay every output on one bus and every input on another; work out where each input comes from.

        ``self.bus`` holds the live outputs (``bus[:N]``) and the tick-start snapshot
        (``bus[N:]``), so an input of either kind is gathered with one ``take``.
        """
        recorded: dict[str, list[str]] = {i.name: [] for i in self.instances}
        self._string_record = []  # (instance, value reference) of each String output recorded
        self._string_names: list[str] = []
        numeric = []
        for name in record:
            component, _, variable = name.partition(".")
            if component not in self.by_name:
                raise CosimError(f"cannot record {name!r}: no component {component!r}; components: {', '.join(self.by_name)}")
            v = self.by_name[component].fmu.variable(variable, component, "output")
            if v.type == "String":
                self._string_record.append((self.by_name[component], v.valueReference))
                self._string_names.append(name)
                continue
            recorded[component].append(variable)
            numeric.append(name)
        record = numeric
        names = {i.name: list(dict.fromkeys(self._extra_outputs[i.name] + recorded[i.name])) for i in self.instances}
        inputs = {i.name: [var for (dst, var) in self.sources if dst == i.name] for i in self.instances}
        n_out = sum(len(v) for v in names.values())
        n_in = sum(len(v) for v in inputs.values())
        self.bus = np.zeros(2 * n_out)
        self.inbus = np.zeros(n_in)
        self._out_offset, self._in_offset = {}, {}
        o = i = 0
        for instance in self.instances:
            no, ni = len(names[instance.name]), len(inputs[instance.name])
            instance.bind(inputs[instance.name], names[instance.name], self.inbus[i : i + ni], self.bus[o : o + no])
            self._out_offset[instance.name], self._in_offset[instance.name] = o, i
            o, i = o + no, i + ni
        self.n_out = n_out

        def flat(component: str, variable: str) -> int:
            return self._out_offset[component] + self.by_name[component].output_names.index(variable)

        # per input: its source's place on the live bus
        self._sources_flat = {instance.name: np.array([flat(*self.sources[(instance.name, var)]) for var in instance.input_names], dtype=int) for instance in self.instances}
        self._recorded_flat = np.array([flat(n.partition(".")[0], n.partition(".")[2]) for n in record], dtype=int)
        self._record_names = record

    # -- running -------------------------------------------------------------------------------

    def default_record_interval(self) -> float:
        """The recording's interval when none is given (s): 5 ms where that is a multiple of the base
        tick (every loop of this project: its numbers stay), else the smallest component step."""
        if _ticks(DEFAULT_RECORD_INTERVAL, "record interval") % self.tick_ns == 0:
            return DEFAULT_RECORD_INTERVAL
        return min(i.step for i in self.instances)

    def run(
        self,
        stop_time: float,
        record: Sequence[str] = (),
        record_interval: float | None = None,
        parameters: Mapping[str, Mapping[str, Value]] | None = None,
        progress: Callable[[float], None] | None = None,
        checkpoint: str | Path | None = None,
        checkpoint_every: float | None = None,
        resume: str | Path | None = None,
        sink=None,
    ) -> Recording:
        """Initialise every component and run from 0 to ``stop_time`` seconds.

        ``record_interval`` (s) must be a multiple of the base tick; default
        :meth:`default_record_interval`. ``parameters`` (``{component: {name: value}}``) are applied on top of the
        system description's. With ``checkpoint``, the whole co-simulation (every
        FMU's serialised state, the master's position and the recording so far)
        is written to that file every ``checkpoint_every`` seconds of simulated
        time; ``resume`` continues from such a file to ``stop_time``. With a
        ``sink`` (an object with ``write(times, rows)``), rows go to it in chunks
        instead of being kept, and the returned recording is empty. Raises
        :class:`CosimError`; its ``result`` then holds the recording up to the failure.
        """
        stop_ticks = _ticks(stop_time, "stop time")
        if stop_ticks % self.tick_ns:
            raise CosimError(f"stop time {stop_time} s is not a multiple of the base tick {self.tick} s")
        n_ticks = stop_ticks // self.tick_ns
        record_interval = record_interval or self.default_record_interval()
        every = _ticks(record_interval, "record interval")
        if every % self.tick_ns:
            raise CosimError(f"record interval {record_interval} s is not a multiple of the base tick {self.tick} s")
        every //= self.tick_ns
        self._bind(record)
        record = self._record_names  # the numbers; String outputs go beside them (Recording.strings)
        #: ``(component, time)`` when a component ended the simulation before ``stop_time`` (FMI 2.0: a
        #: completed step returning fmi2Discard with fmi2Terminated true), else None.
        self.ended: tuple[str, float | None] | None = None
        for instance in self.instances:
            instance.ended_at = None
        if sink is not None and (checkpoint is not None or resume is not None):
            raise CosimError("streaming the recording to a file cannot be combined with checkpoints: the checkpoint keeps the recording")
        recorder = _Recorder(len(record), sink)
        self._checkpoint = None
        if checkpoint is not None:
            interval = _ticks(checkpoint_every or stop_time / 2, "checkpoint interval")
            if interval % self.tick_ns:
                raise CosimError(f"checkpoint interval {checkpoint_every} s is not a multiple of the base tick {self.tick} s")
            self._checkpoint = (Path(checkpoint), interval // self.tick_ns, list(record))

        def recording() -> Recording:
            strings = {name: [row[k] for row in recorder.strings] for k, name in enumerate(self._string_names)}
            return Recording(np.array(recorder.times), list(record), recorder.values(), strings)

        try:
            self._initialize(stop_time, parameters or {})
            start = self._resume(Path(resume), list(record), recorder) if resume is not None else 0
            if start > n_ticks:
                raise CosimError(f"the checkpoint {resume} is at t = {start * self.tick:g} s, after the stop time {stop_time:g} s")
            self._loop(start, n_ticks, every, recorder, progress)
        except CosimError as error:
            recorder.flush()
            error.result = recording()
            raise
        recorder.flush()
        return recording()

    # -- interruption ----------------------------------------------------------------------------

    @contextlib.contextmanager
    def interruptible(self, signals=(signal.SIGINT, signal.SIGTERM)):
        """While inside, SIGINT and SIGTERM only ask the run to stop: the loop finishes no FMU call
        halfway and stops at the next tick with :class:`~cosim.fmi.Interrupted`. Outside the main
        thread (a Dask worker) nothing is installed."""
        import threading

        if threading.current_thread() is not threading.main_thread():
            yield self
            return

        def request(signum, frame):
            self.stop_requested = signum

        previous = {s: signal.signal(s, request) for s in signals}
        try:
            yield self
        finally:
            for s, handler in previous.items():
                signal.signal(s, handler)

    def _check_stop(self, k: int, start: int, n_ticks: int, recorder: _Recorder) -> None:
        if self.stop_requested is None:
            return
        if self._checkpoint is not None and k > start:
            self._maybe_checkpoint(k, start, n_ticks, recorder, force=True)
        raise Interrupted(self.stop_requested, k * self.tick)

    # -- checkpoints ---------------------------------------------------------------------------

    def _fingerprint(self) -> list:
        return [[i.name, i.fmu.md.guid, self.period[i.name]] for i in self.instances] + [self.algorithm, self.tick_ns]

    def _maybe_checkpoint(self, k: int, start: int, n_ticks: int, recorder: _Recorder, force: bool = False) -> None:
        if self._checkpoint is None or k == start or k >= n_ticks or (k % self._checkpoint[1] and not force):
            return
        path, _, record = self._checkpoint
        meta = {"tick": k, "fingerprint": self._fingerprint(), "record": record}
        arrays: dict[str, np.ndarray] = {f"state_{n}": np.frombuffer(i.save_state(), dtype=np.uint8) for n, i in enumerate(self.instances)}
        arrays.update({f"inputs_{n}": i.inputs for n, i in enumerate(self.instances)})
        arrays["times"] = np.array(recorder.times)
        arrays["rows"] = recorder.values()
        tmp = path.with_name(path.name + ".tmp")
        with open(tmp, "wb") as f:
            np.savez(f, meta=np.array(json.dumps(meta)), **arrays)  # type: ignore[arg-type]  # mypy matches the unpacked dict against allow_pickle: bool
        os.replace(tmp, path)

    def _resume(self, path: Path, record: list, recorder: _Recorder) -> int:
        if not path.is_file():
            raise CosimError(f"checkpoint {path} does not exist")
        try:
            with np.load(path, allow_pickle=False) as data:
                meta = json.loads(str(data["meta"]))
                if not isinstance(meta, dict) or {"tick", "fingerprint", "record"} - set(meta):
                    raise ValueError("no checkpoint header")
                arrays = {k: np.array(data[k]) for k in data.files}
        except Exception as error:  # numpy, zipfile and json all have their own words for a bad file
            raise CosimError(f"checkpoint {path} is not a checkpoint of this project (corrupt, truncated or another kind of file): {type(error).__name__}") from None
        if meta["fingerprint"] != self._fingerprint() or meta["record"] != record:
            raise CosimError(f"checkpoint {path} was written by a different system, algorithm or recording; it cannot resume this one")
        for n, instance in enumerate(self.instances):
            instance.restore_state(arrays[f"state_{n}"].tobytes())
            instance.inputs[:] = arrays[f"inputs_{n}"]
        recorder.times.extend(arrays["times"].tolist())
        recorder.rows.extend(list(arrays["rows"]))
        return int(meta["tick"])

    def _initialize(self, stop_time: float, overrides: Mapping[str, Mapping[str, Value]]) -> None:
        specs = {c.name: c for c in self.system.components}
        for name in overrides:
            if name not in self.by_name:
                raise CosimError(f"no component {name!r} to set parameters on; components: {', '.join(self.by_name)}")
        # state-only components first, so that the controllers start from their outputs
        order = [i for i in self.order if not i.fmu.feedthrough] + [i for i in self.order if i.fmu.feedthrough]
        live = self.bus[: self.n_out]
        for instance in order:
            instance.enter_initialization(0.0, stop_time)
            instance.set_parameters({**specs[instance.name].parameters, **overrides.get(instance.name, {})})
            instance.inputs[:] = live[self._sources_flat[instance.name]]
            instance.write_inputs()
            instance.exit_initialization()

    def _loop(self, start: int, n_ticks: int, every: int, recorder: _Recorder, progress) -> None:
        if self.algorithm == "gauss-seidel":
            self._loop_gauss_seidel(start, n_ticks, every, recorder, progress)
        else:
            self._loop_jacobi(start, n_ticks, every, recorder, progress)

    def _loop_gauss_seidel(self, start: int, n_ticks: int, every: int, recorder: _Recorder, progress) -> None:
        n, bus = self.n_out, self.bus
        live, snapshot = bus[:n], bus[n:]
        feeds = {i.name: i.fmu.feedthrough for i in self.instances}
        plan = []
        for instance in self.order:  # controllers read the newest values, state-only sources as they were at t
            src = self._sources_flat[instance.name]
            from_state = np.array([not feeds[self.sources[(instance.name, v)][0]] for v in instance.input_names], dtype=bool)
            plan.append((instance, self.period[instance.name], src + n * from_state, instance.fmu.feedthrough))
        controllers = [p[:3] for p in plan if p[3]]
        state_only = [p[:3] for p in plan if not p[3]]
        recorded = self._recorded_flat + n * np.array([not feeds[name.partition(".")[0]] for name in self._record_names], dtype=bool)
        report = max(1, n_ticks // 100)
        k, last = start, n_ticks  # last: the final tick, earlier when a component ends the simulation
        while k <= last:
            t = k * self.tick
            self._check_stop(k, start, n_ticks, recorder)
            self._maybe_checkpoint(k, start, n_ticks, recorder)
            snapshot[:] = live
            for instance, period, index in controllers:
                if k % period == 0:
                    bus.take(index, out=instance.inputs)
                    if k < last:
                        if instance.do_step(t):
                            last = self._ended(instance, k, last)
                    elif instance.ended_at is None:  # the stop time: the outputs from the inputs at t, as at every other tick
                        instance.settle(t)
            if k % every == 0 or k == last:
                recorder.add(t, bus[recorded])
                if self._string_record:
                    recorder.strings.append(self._read_strings())
            if k < last:
                for instance, period, index in state_only:
                    if k % period == 0:
                        bus.take(index, out=instance.inputs)
                        if instance.do_step(t):
                            last = self._ended(instance, k, last)
            if progress and (k % report == 0 or k == last):
                progress(k / n_ticks if n_ticks else 1.0)
            k += 1

    def _loop_jacobi(self, start: int, n_ticks: int, every: int, recorder: _Recorder, progress) -> None:
        live, inbus = self.bus[: self.n_out], self.inbus
        by_lcm: dict[int, tuple[list, list]] = {}  # transfers grouped by the lcm of the two periods
        for instance in self.instances:
            for k, var in enumerate(instance.input_names):
                source = self.sources[(instance.name, var)][0]
                lcm = math.lcm(self.period[instance.name], self.period[source])
                dst_list, src_list = by_lcm.setdefault(lcm, ([], []))
                dst_list.append(self._in_offset[instance.name] + k)
                src_list.append(self._sources_flat[instance.name][k])
        groups = [(lcm, np.array(d, dtype=int), np.array(s, dtype=int)) for lcm, (d, s) in sorted(by_lcm.items())]
        if start == 0:
            for _, dst, src in groups:  # after initialisation every connection transfers
                inbus[dst] = live[src]
        plan = [(i, self.period[i.name]) for i in self.instances]
        recorded = self._recorded_flat
        report = max(1, n_ticks // 100)
        k, last = start, n_ticks  # last: the final tick, earlier when a component ends the simulation
        while k <= last:
            t = k * self.tick
            self._check_stop(k, start, n_ticks, recorder)
            self._maybe_checkpoint(k, start, n_ticks, recorder)
            if k % every == 0 or k == last:
                recorder.add(t, live[recorded])
                if self._string_record:
                    recorder.strings.append(self._read_strings())
            if k == last:
                break
            for instance, period in plan:
                if k % period == 0 and instance.do_step(t):
                    last = self._ended(instance, k, last)
            count = k + 1
            for lcm, dst, src in groups:
                if count % lcm == 0:
                    inbus[dst] = live[src]
            if progress and (k % report == 0 or k == n_ticks - 1):
                progress((k + 1) / n_ticks)
            k += 1

    def _read_strings(self) -> list[str]:
        """The recorded String outputs' current values (read at the recording times only)."""
        return [instance.get_string(vr) for instance, vr in self._string_record]

    def _ended(self, instance: Instance, k: int, last: int) -> int:
        """The final tick once ``instance`` ended the simulation with its step at tick ``k`` (the end of that
        step; the others step up to it), kept in :attr:`ended` as ``(component, time)``."""
        self.ended = (instance.name, instance.ended_at)
        return min(last, k + self.period[instance.name])

    def reset(self) -> None:
        """Put every instance back to its state after instantiation (``fmi2Reset``), for another run."""
        for instance in self.instances:
            instance.reset()

    # -- tear-down -----------------------------------------------------------------------------

    def close(self) -> None:
        """Terminate and free every instance and remove the extracted FMUs."""
        for instance in self.instances:
            instance.close()
        shutil.rmtree(self._unzip_root, ignore_errors=True)

    def __enter__(self) -> Master:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

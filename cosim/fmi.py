"""One FMU instance driven through FMPy's ``FMU2Slave``: typed parameters, batched inputs and outputs, a kept log.

Inputs and outputs are exchanged as whole numpy arrays with one ``fmi2SetReal``
and one ``fmi2GetReal`` call per step (value references and ctypes views made
once). Every FMI failure becomes a :class:`CosimError` naming the component,
the call, the time and what the FMU logged.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Mapping
from ctypes import CFUNCTYPE, POINTER, byref, c_double, c_int, c_size_t, c_uint, c_void_p
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    FMU2Slave,
    calloc,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    fmi2LastSuccessfulTime,
    fmi2Terminated,
    fmi2ValueReference,
    free,
)
from fmpy.logging import addLoggerProxy

if TYPE_CHECKING:
    from .system import Value

__all__ = ["CosimError", "FMUFile", "Instance", "logging_callbacks", "release_log"]

STATUS = ("OK", "WARNING", "DISCARD", "ERROR", "FATAL", "PENDING")

# FMPy's native logger proxy (``fmpy.logging.addLoggerProxy``) keeps one logger for the whole
# process, so every instance shares one logger function, and each message is routed by the
# ``componentEnvironment`` pointer of its instance's callbacks to that instance's log.
_LOGS: dict[int, list[str]] = {}
_NEXT_ENVIRONMENT = itertools.count(1)


def _route(environment, instance_name, status, category, message) -> None:
    log = _LOGS.get(environment or 0)
    if log is not None:
        log.append(f"[{STATUS[status]}] {message.decode('utf-8', 'replace')}")


_LOGGER = fmi2CallbackLoggerTYPE(_route)


def logging_callbacks(log: list[str]) -> fmi2CallbackFunctions:
    """FMI callbacks whose log messages are appended to ``log``; keep the result alive as long as the instance."""
    callbacks = fmi2CallbackFunctions()
    callbacks.logger = _LOGGER
    callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    environment = next(_NEXT_ENVIRONMENT)
    callbacks.componentEnvironment = environment
    _LOGS[environment] = log
    addLoggerProxy(byref(callbacks))
    return callbacks


def release_log(callbacks: fmi2CallbackFunctions) -> None:
    """Stop routing messages to the log of ``callbacks`` (after the instance is freed)."""
    _LOGS.pop(callbacks.componentEnvironment or 0, None)


class CosimError(RuntimeError):
    """A co-simulation failure, with the component, variable and time where it happened.

    ``result`` holds what was recorded up to the failure, when there is any.
    """

    def __init__(self, message: str, component: str | None = None, time: float | None = None, log: list[str] | None = None) -> None:
        super().__init__(message)
        self.component = component
        self.time = time
        self.log = log or []
        self.result: Any = None


class Interrupted(CosimError):
    """The run was stopped by a signal (SIGINT or SIGTERM) between two ticks: ``signal`` is its number,
    ``time`` the simulated time reached (s), ``result`` what was recorded up to there."""

    def __init__(self, signal: int, time: float) -> None:
        import signal as signals

        super().__init__(f"interrupted by {signals.Signals(signal).name} at t = {time:.2f} s", None, time)
        self.signal = signal

    @property
    def exit_code(self) -> int:
        """The shell's convention: 128 + the signal's number (130 for SIGINT, 143 for SIGTERM)."""
        return 128 + int(self.signal)


def check_archive(path: Path) -> None:
    """Refuse an FMU archive with a member that would land outside its folder (``..``, absolute, drive, link)."""
    import stat
    import zipfile
    from pathlib import PurePosixPath

    with zipfile.ZipFile(path) as archive:
        for info in archive.infolist():
            name = info.filename
            parts = PurePosixPath(name).parts
            link = stat.S_ISLNK(info.external_attr >> 16)
            if name.startswith(("/", "\\")) or "\\" in name or ":" in name or ".." in parts or link:
                raise CosimError(f"{path.name}: archive member {name!r} would be extracted outside the FMU's folder; refusing to extract it")


class FMUFile:
    """An FMU on disk, its model description and its extracted folder (extracted once, shared by instances)."""

    def __init__(self, path: Path, unzip_root: Path) -> None:
        self.path = Path(path)
        self.md = read_model_description(str(self.path))
        check_archive(self.path)
        self.unzip_dir = extract(str(self.path), unzipdir=str(unzip_root / self.path.stem))
        self.variables = {v.name: v for v in self.md.modelVariables}
        outputs = self.md.outputs
        # no direct feedthrough when every output declares an empty dependency list, or when there is
        # no input to feed through (an absent `dependencies` means "all inputs": none here)
        has_inputs = any(v.causality == "input" for v in self.md.modelVariables)
        self.feedthrough = has_inputs and not (outputs and all(u.dependencies == [] for u in outputs))

    def variable(self, name: str, component: str, causality: str | None = None):
        """The model variable ``name``, or a :class:`CosimError` naming the component and the close matches."""
        import difflib

        v = self.variables.get(name)
        if v is None:
            close = difflib.get_close_matches(name, self.variables, n=3)
            hint = f"; did you mean {', '.join(close)}?" if close else ""
            raise CosimError(f"component {component!r} ({self.path.name}) has no variable {name!r}{hint}", component)
        if causality is not None and v.causality != causality:
            raise CosimError(f"variable {component}.{name} is a {v.causality}, not an {causality}", component)
        return v


class Instance:
    """One instantiated component: ``instance = Instance("plant", fmu, 1e-3)``."""

    def __init__(self, name: str, fmu: FMUFile, step: float) -> None:
        self.name = name
        self.fmu = fmu
        self.step = step
        self.log: list[str] = []
        #: String inputs fed from other components: (own value reference, source instance, its value reference).
        self.string_inputs: list[tuple[int, Instance, int]] = []
        self.slave = FMU2Slave(guid=fmu.md.guid, unzipDirectory=fmu.unzip_dir, modelIdentifier=fmu.md.coSimulation.modelIdentifier, instanceName=name)
        callbacks = logging_callbacks(self.log)
        self._callbacks = callbacks  # must outlive the instance
        self.alive = False
        #: The time (s) at which the FMU ended the simulation itself (a completed step that returned
        #: fmi2Discard with fmi2Terminated true), or None.
        self.ended_at: float | None = None
        # pythonfmu forwards no message at all, errors included, unless logging is on
        self._call("fmi2Instantiate", lambda: self.slave.instantiate(callbacks=callbacks, loggingOn=True))
        self.alive = True
        # the hot calls go straight to the FMU's functions, without FMPy's Python wrapper
        dll = self.slave.dll
        self._set_real = CFUNCTYPE(c_int, c_void_p, POINTER(c_uint), c_size_t, POINTER(c_double))(("fmi2SetReal", dll))
        self._get_real = CFUNCTYPE(c_int, c_void_p, POINTER(c_uint), c_size_t, POINTER(c_double))(("fmi2GetReal", dll))
        self._do_step = CFUNCTYPE(c_int, c_void_p, c_double, c_double, c_int)(("fmi2DoStep", dll))
        self.bind([], [])

    def _call(self, what: str, fn, *args, time: float | None = None):
        """``fn(*args)``, an FMI call; a failure becomes a :class:`CosimError` naming ``what``, the time and the FMU's log."""
        try:
            return fn(*args)
        except FMICallException as error:
            raise self._failed(what, error.status, time) from None
        except Exception as error:  # e.g. "Failed to instantiate model"
            raise CosimError(f"component {self.name!r}: {what} failed: {error}; FMU log: {' | '.join(self.log[-5:])}", self.name, time, list(self.log)) from None

    # -- set-up ---------------------------------------------------------------------------------

    def set_parameters(self, values: Mapping[str, Value]) -> None:
        """Set parameters (and input start values) by name, typed as the model description declares:
        Real, Integer and Enumeration (integers), Boolean (0/1, true/false) and String."""
        for name, value in values.items():
            v = self.fmu.variable(name, self.name)
            if v.causality not in ("parameter", "input"):
                raise CosimError(f"{self.name}.{name} is a {v.causality}; only parameters and inputs can be set", self.name)
            kind = "Integer" if v.type == "Enumeration" else v.type
            if kind == "String":
                self._call(f"setting {name}", self.slave.setString, [v.valueReference], [str(value)])
                continue
            if kind == "Boolean" and isinstance(value, str):
                if value.lower() not in ("true", "false", "0", "1"):
                    raise CosimError(f"{self.name}.{name} is a Boolean (true/false or 1/0), got {value!r}", self.name)
                value = value.lower() in ("true", "1")
            try:
                number = float(value)
            except (TypeError, ValueError):
                raise CosimError(f"{self.name}.{name} is a {v.type}, got {value!r}", self.name) from None
            if kind in ("Integer", "Boolean") and number != int(number):
                raise CosimError(f"{self.name}.{name} is {'an' if kind == 'Integer' else 'a'} {v.type}, got {value!r}", self.name)
            if kind == "Boolean" and number not in (0.0, 1.0):
                raise CosimError(f"{self.name}.{name} is a Boolean (true/false or 1/0), got {value!r}", self.name)
            if kind == "Real":
                self._call(f"setting {name}", self.slave.setReal, [v.valueReference], [number])
            elif kind == "Integer":
                self._call(f"setting {name}", self.slave.setInteger, [v.valueReference], [int(number)])
            else:
                self._call(f"setting {name}", self.slave.setBoolean, [v.valueReference], [bool(number)])

    def bind(self, inputs: list[str], outputs: list[str], input_array: np.ndarray | None = None, output_array: np.ndarray | None = None) -> None:
        """Fix the inputs set and the outputs read every step (arrays :attr:`inputs`, :attr:`outputs`, floats).

        Real variables go through ``fmi2SetReal``/``fmi2GetReal``, Integer and Enumeration ones through
        ``fmi2SetInteger``/``fmi2GetInteger``, Boolean ones through ``fmi2SetBoolean``/``fmi2GetBoolean``
        (as 0 and 1): one call per type per step. String variables are not carried (they are not
        numbers on the bus). ``input_array`` and ``output_array`` are contiguous views to use (a master's buses).
        """

        def refs(names):
            return (fmi2ValueReference * len(names))(*[self.fmu.variables[n].valueReference for n in names])

        def typed(names, what):
            groups: dict[str, list] = {"Real": [], "Integer": [], "Boolean": []}
            for n in names:
                kind = self.fmu.variables[n].type
                kind = "Integer" if kind == "Enumeration" else kind
                if kind not in groups:
                    raise CosimError(f"{what} {self.name}.{n} is a {kind}; this master carries Real, Integer, Enumeration and Boolean values", self.name)
                groups[kind].append(n)
            return groups

        self.input_names, self.output_names = list(inputs), list(outputs)
        ins, outs = typed(inputs, "input"), typed(outputs, "output")
        reals = outs["Real"]
        self._real_index = np.array([outputs.index(n) for n in reals], dtype=int)
        self._in_vr, self._real_vr = refs(inputs), refs(reals)
        self.inputs = np.zeros(len(inputs)) if input_array is None else input_array
        self.outputs = np.zeros(len(outputs)) if output_array is None else output_array
        self._simple_outputs = bool(reals) and len(reals) == len(outputs)  # outputs read in place with one call
        self._simple_inputs = len(ins["Real"]) == len(inputs)  # inputs written from the bus with one call
        self._reals = self.outputs if self._simple_outputs else np.zeros(len(reals))
        self._in_ptr = self.inputs.ctypes.data_as(POINTER(c_double))
        self._n_reals = len(reals)
        self._real_ptr = self._reals.ctypes.data_as(POINTER(c_double))
        slave = self.slave
        setters = {"Real": slave.fmi2SetReal, "Integer": slave.fmi2SetInteger, "Boolean": slave.fmi2SetBoolean}
        getters = {"Integer": slave.fmi2GetInteger, "Boolean": slave.fmi2GetBoolean}

        def typed_calls(groups, names, calls):
            """Per type: its FMI call, references, buffer (and its address) and positions among ``names``."""
            out = []
            for kind, group in groups.items():
                if group and kind in calls:
                    buffer = np.zeros(len(group), dtype=np.float64 if kind == "Real" else np.int32)
                    pointer = buffer.ctypes.data_as(POINTER(c_double if kind == "Real" else c_int))
                    out.append((kind, calls[kind], refs(group), len(group), pointer, buffer, np.array([names.index(n) for n in group], dtype=int)))
            return out

        # the inputs when not all Real, the Integer and Boolean outputs: one call per type, set up once
        self._typed_inputs = [] if self._simple_inputs else typed_calls(ins, inputs, setters)
        self._typed_outputs = typed_calls(outs, outputs, getters)

    def enter_initialization(self, start_time: float, stop_time: float) -> None:
        self._call("fmi2SetupExperiment", lambda: self.slave.setupExperiment(startTime=start_time, stopTime=stop_time))
        self._call("fmi2EnterInitializationMode", self.slave.enterInitializationMode)

    def exit_initialization(self) -> None:
        self._call("fmi2ExitInitializationMode", self.slave.exitInitializationMode)
        self.read_outputs()

    # -- stepping -------------------------------------------------------------------------------

    def _failed(self, what: str, status: int, time: float | None) -> CosimError:
        when = f" at t = {time:g} s" if time is not None else ""
        log = "\n  ".join(self.log[-5:]) or "(nothing logged)"
        return CosimError(f"component {self.name!r}: {what} failed{when} with status {STATUS[status]}; FMU log:\n  {log}", self.name, time, list(self.log))

    def write_inputs(self, time: float | None = None) -> None:
        n = len(self.inputs)
        if not n:
            return
        if self._simple_inputs:
            status = self._set_real(self.slave.component, self._in_vr, n, self._in_ptr)
            if status > 1:
                raise self._failed("fmi2SetReal", status, time)
            return
        for kind, call, vr, count, pointer, buffer, index in self._typed_inputs:  # one call per type
            buffer[:] = self.inputs[index]
            self._call(f"fmi2Set{kind}", call, self.slave.component, vr, count, pointer, time=time)

    def read_outputs(self, time: float | None = None) -> None:
        n = len(self._real_index)
        if n:
            status = self._get_real(self.slave.component, self._real_vr, n, self._real_ptr)
            if status > 1:
                raise self._failed("fmi2GetReal", status, time)
            if not self._simple_outputs:
                self.outputs[self._real_index] = self._reals
        for kind, call, vr, count, pointer, buffer, index in self._typed_outputs:
            self._call(f"fmi2Get{kind}", call, self.slave.component, vr, count, pointer, time=time)
            self.outputs[index] = buffer

    def do_step(self, time: float) -> bool:
        """Set the inputs, step from ``time`` by :attr:`step`, read the outputs; True when the FMU
        ended the simulation with this step (:attr:`ended_at`)."""
        component = self.slave.component
        n = len(self.inputs)
        if self.string_inputs:
            for vr, source, source_vr in self.string_inputs:
                value = source.get_string(source_vr)
                self._call("fmi2SetString", self.slave.setString, [vr], [value], time=time)
        if not self._simple_inputs:
            self.write_inputs(time)
        elif n and (status := self._set_real(component, self._in_vr, n, self._in_ptr)) > 1:
            raise self._failed("fmi2SetReal", status, time)
        if (status := self._do_step(component, time, self.step, 1)) > 1:
            if status == 2 and self._ended_itself(time):
                self.ended_at = time + self.step
            else:
                raise self._failed("fmi2DoStep", status, time)
        if self._simple_outputs:
            if (status := self._get_real(component, self._real_vr, self._n_reals, self._real_ptr)) > 1:
                raise self._failed("fmi2GetReal", status, time)
        else:
            self.read_outputs(time)
        return self.ended_at is not None

    def get_string(self, vr: int) -> str:
        """The current value of the String variable ``vr``."""
        value = self._call("fmi2GetString", lambda: self.slave.getString([vr])[0])
        return value.decode("utf-8") if isinstance(value, bytes) else value

    def _ended_itself(self, time: float) -> bool:
        """Whether a step that returned ``fmi2Discard`` is the FMU ending the simulation (FMI 2.0, 4.2.3):
        ``fmi2Terminated`` is true and the step was completed (``fmi2LastSuccessfulTime`` reached its end).
        A refused step (this project's FMUs: terminated, the time not advanced) is not."""
        terminated, reached = c_int(0), c_double(math.nan)
        slave = self.slave
        try:
            if slave.fmi2GetBooleanStatus(slave.component, fmi2Terminated, byref(terminated)) > 1 or not terminated.value:
                return False
            if slave.fmi2GetRealStatus(slave.component, fmi2LastSuccessfulTime, byref(reached)) > 1:
                return False
        except Exception:  # FMPy raises on a status above warning
            return False
        return reached.value >= time + self.step - 1e-9 * max(1.0, abs(time))

    def reset(self) -> None:
        """``fmi2Reset``: back to the instantiated state, ready for another initialisation."""
        self._call("fmi2Reset", self.slave.reset)

    # -- FMU state -------------------------------------------------------------------------------

    def save_state(self) -> bytes:
        """The instance's whole state, serialised by the FMU (``fmi2SerializeFMUstate``)."""

        def save():
            state = self.slave.getFMUstate()
            try:
                return bytes(self.slave.serializeFMUstate(state))
            finally:
                self.slave.freeFMUstate(state)

        return self._call("saving the FMU state", save)

    def restore_state(self, data: bytes) -> None:
        """Put back a state from :meth:`save_state` and read the outputs it holds."""

        def restore():
            state = self.slave.deSerializeFMUstate(data)
            try:
                self.slave.setFMUstate(state)
            finally:
                self.slave.freeFMUstate(state)

        self._call("restoring the FMU state", restore)
        self.read_outputs()

    # -- tear-down ------------------------------------------------------------------------------

    def close(self) -> None:
        """Terminate and free the instance; never raises (a failed instance may refuse to terminate)."""
        if not self.alive:
            return
        self.alive = False
        try:
            self.slave.terminate()
        except Exception:
            pass
        try:
            self.slave.freeInstance()
        except Exception:
            pass
        release_log(self._callbacks)

"""One FMU instance (FMI 2.0 or 3.0 Co-Simulation) driven through FMPy: typed parameters, batched inputs and outputs, a kept log.

Inputs and outputs are exchanged as whole numpy arrays with one ``fmi2SetReal`` (``fmi3SetFloat64``)
and one ``fmi2GetReal`` (``fmi3GetFloat64``) call per step (value references and ctypes views made
once). Every FMI failure becomes a :class:`CosimError` naming the component,
the call, the time and what the FMU logged.

Both versions go through one :class:`Instance`; what differs is a table per version
(:data:`FMI2_TYPES`, :data:`FMI3_TYPES`: each variable type's get and set functions and its C
type) and the calls that changed their signature (instantiation, initialisation, the step and
its end, the FMU state). FMI 3.0's types land on the master's numeric bus as float64: Float32
and Float64, the integer types Int8 to UInt64 and Enumeration (exact up to 2^53), Boolean as 0
and 1; String goes beside it. Binary and Clock variables, array variables, Model Exchange and
Scheduled Execution are refused by name.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Mapping
from ctypes import CFUNCTYPE, POINTER, byref, c_bool, c_double, c_float, c_int, c_int8, c_int16, c_int32, c_int64, c_size_t, c_uint, c_uint8, c_uint16, c_uint32, c_uint64, c_void_p
from pathlib import Path
from typing import TYPE_CHECKING, Any, NamedTuple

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
from fmpy.fmi3 import FMU3Slave
from fmpy.logging import addLoggerProxy

if TYPE_CHECKING:
    from .system import Value

__all__ = ["FMI2_TYPES", "FMI3_TYPES", "CosimError", "FMUFile", "Instance", "bus_kind", "logging_callbacks", "release_log"]

STATUS = ("OK", "WARNING", "DISCARD", "ERROR", "FATAL", "PENDING")


class TypeCalls(NamedTuple):
    """How one FMI variable type is read and written: the FMI functions' type name and the C type of a value."""

    function: str
    ctype: Any
    dtype: Any


#: FMI 2.0: per variable type, ``fmi2Get<function>``/``fmi2Set<function>`` and its C type.
FMI2_TYPES = {
    "Real": TypeCalls("Real", c_double, np.float64),
    "Integer": TypeCalls("Integer", c_int, np.int32),
    "Enumeration": TypeCalls("Integer", c_int, np.int32),
    "Boolean": TypeCalls("Boolean", c_int, np.int32),
}
#: FMI 3.0: per variable type, ``fmi3Get<function>``/``fmi3Set<function>`` and its C type (an Enumeration is an Int64).
FMI3_TYPES = {
    "Float64": TypeCalls("Float64", c_double, np.float64),
    "Float32": TypeCalls("Float32", c_float, np.float32),
    **{
        f"{u}Int{n}": TypeCalls(f"{u}Int{n}", ct, np.dtype(f"{u.lower()}int{n}"))
        for u, n, ct in (("", 8, c_int8), ("U", 8, c_uint8), ("", 16, c_int16), ("U", 16, c_uint16), ("", 32, c_int32), ("U", 32, c_uint32), ("", 64, c_int64), ("U", 64, c_uint64))
    },
    "Enumeration": TypeCalls("Int64", c_int64, np.int64),
    "Boolean": TypeCalls("Boolean", c_bool, np.bool_),
}


def bus_kind(type_name: str) -> str:
    """What a variable of FMI type ``type_name`` is on the master's bus: ``"float"``, ``"integer"`` (Integer,
    Enumeration, Int8 to UInt64), ``"boolean"``, ``"string"``, or the type itself (Binary, Clock: not carried)."""
    if type_name in ("Real", "Float64", "Float32"):
        return "float"
    if type_name in ("Integer", "Enumeration") or "Int" in type_name:
        return "integer"
    return type_name.lower() if type_name in ("Boolean", "String") else type_name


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
    """An FMU on disk, its model description and its extracted folder (extracted once, shared by instances).

    Raises :class:`CosimError` for what this master does not run: FMI 1.0, an FMU without Co-Simulation
    (Model Exchange or Scheduled Execution only), an FMI 3.0 FMU with clocks.
    """

    def __init__(self, path: Path, unzip_root: Path) -> None:
        self.path = Path(path)
        self.md = read_model_description(str(self.path))
        refusal = _unsupported(self.md)
        if refusal:
            raise CosimError(f"{self.path.name}: {refusal}")
        #: FMI 3.0 (else 2.0).
        self.fmi3 = self.md.fmiVersion.startswith("3")
        self.types = FMI3_TYPES if self.fmi3 else FMI2_TYPES
        check_archive(self.path)
        self.unzip_dir = extract(str(self.path), unzipdir=str(unzip_root / self.path.stem))
        self.variables = {v.name: v for v in self.md.modelVariables}
        outputs = self.md.outputs
        # no direct feedthrough when every output declares an empty dependency list, or when there is
        # no input to feed through (an absent `dependencies` means "all inputs": none here)
        has_inputs = any(v.causality == "input" for v in self.md.modelVariables)
        self.feedthrough = has_inputs and not (outputs and all(u.dependencies == [] for u in outputs))

    def carried(self, v) -> bool:
        """Whether the master carries variable ``v``: a scalar of a type on its bus or a String."""
        return not getattr(v, "dimensions", None) and (v.type in self.types or v.type == "String")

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

    def refuse_uncarried(self, v, component: str, what: str) -> None:
        """A :class:`CosimError` when ``v`` is an array or of a type the master does not carry (Binary, Clock)."""
        if getattr(v, "dimensions", None):
            raise CosimError(f"{what} {component}.{v.name} is an array variable; this master carries scalar variables", component)
        if not self.carried(v):
            carried = ", ".join(dict.fromkeys([*self.types, "String"]))
            raise CosimError(f"{what} {component}.{v.name} is a {v.type}; this master carries {carried} variables of FMI {self.md.fmiVersion}", component)


def _unsupported(md) -> str | None:
    """Why this master cannot run an FMU of model description ``md``, in words, or None."""
    version = md.fmiVersion
    if not version.startswith(("2", "3")):
        return f"an FMI {version} FMU; this master runs FMI 2.0 and 3.0 Co-Simulation FMUs"
    if md.coSimulation is None:
        kinds = [k for k, present in (("Model Exchange", md.modelExchange), ("Scheduled Execution", getattr(md, "scheduledExecution", None))) if present]
        return f"an FMI {version} FMU for {' and '.join(kinds) or 'no interface'} only; this master runs Co-Simulation FMUs"
    clocks = [v.name for v in md.modelVariables if v.type == "Clock"]
    if clocks:
        return f"an FMI {version} FMU with clocks ({', '.join(clocks[:3])}{', ...' if len(clocks) > 3 else ''}); this master does not run clocked FMUs"
    return None


class Instance:
    """One instantiated component, FMI 2.0 or 3.0 as its FMU is: ``instance = Instance("plant", fmu, 1e-3)``."""

    def __init__(self, name: str, fmu: FMUFile, step: float) -> None:
        self.name = name
        self.fmu = fmu
        self.step = step
        self.log: list[str] = []
        #: String inputs fed from other components: (own value reference, source instance, its value reference).
        self.string_inputs: list[tuple[int, Instance, int]] = []
        self.fmi3 = fmu.fmi3
        self.alive = False
        #: The time (s) at which the FMU ended the simulation itself (a completed step that returned
        #: fmi2Discard with fmi2Terminated true; in FMI 3.0 terminateSimulation), or None.
        self.ended_at: float | None = None
        kwargs = {"guid": fmu.md.guid, "unzipDirectory": fmu.unzip_dir, "modelIdentifier": fmu.md.coSimulation.modelIdentifier, "instanceName": name}
        self.slave: Any
        if self.fmi3:
            self.slave = FMU3Slave(**kwargs)
            self._callbacks = None
            self._call("fmi3InstantiateCoSimulation", lambda: self.slave.instantiate(loggingOn=True, logMessage=self._log3))
        else:
            self.slave = FMU2Slave(**kwargs)
            callbacks = logging_callbacks(self.log)
            self._callbacks = callbacks  # must outlive the instance
            # pythonfmu forwards no message at all, errors included, unless logging is on
            self._call("fmi2Instantiate", lambda: self.slave.instantiate(callbacks=callbacks, loggingOn=True))
        self.alive = True
        # the hot calls go straight to the FMU's functions, without FMPy's Python wrapper
        self._float = "Float64" if self.fmi3 else "Real"
        self._set_real = self._function(self._float, True)
        self._get_real = self._function(self._float, False)
        if self.fmi3:
            self._do_step3 = CFUNCTYPE(c_int, c_void_p, c_double, c_double, c_bool, POINTER(c_bool), POINTER(c_bool), POINTER(c_bool), POINTER(c_double))(("fmi3DoStep", self.slave.dll))
            self._flags = (c_bool(), c_bool(), c_bool(), c_double())  # fmi3DoStep's eventHandlingNeeded, terminateSimulation, earlyReturn, lastSuccessfulTime
            self._flag_refs = tuple(byref(flag) for flag in self._flags)
        else:
            self._do_step = CFUNCTYPE(c_int, c_void_p, c_double, c_double, c_int)(("fmi2DoStep", self.slave.dll))
        self.bind([], [])

    def _log3(self, environment, status, category, message) -> None:
        self.log.append(f"[{STATUS[status]}] {message.decode('utf-8', 'replace')}")

    def _function(self, kind: str, setting: bool):
        """The FMU's get or set function of variable type ``kind``, called as ``f(instance, *self._args(vr, n, values))``."""
        calls = self.fmu.types[kind]
        name = f"fmi{3 if self.fmi3 else 2}{'Set' if setting else 'Get'}{calls.function}"
        counts = (c_size_t, c_size_t) if self.fmi3 else (c_size_t,)  # FMI 3.0: the number of values after the values
        return CFUNCTYPE(c_int, c_void_p, POINTER(c_uint), counts[0], POINTER(calls.ctype), *counts[1:])((name, self.slave.dll))

    def _args(self, vr, n: int, values) -> tuple:
        """A get or set function's arguments after the instance (FMI 3.0: as many values as references, every variable a scalar)."""
        return (vr, n, values, n) if self.fmi3 else (vr, n, values)

    def _call(self, what: str, fn, *args, time: float | None = None):
        """``fn(*args)``, an FMI call; a failure becomes a :class:`CosimError` naming ``what``, the time and the FMU's log."""
        try:
            return fn(*args)
        except FMICallException as error:
            raise self._failed(what, error.status, time) from None
        except Exception as error:  # e.g. "Failed to instantiate model"
            raise CosimError(f"component {self.name!r}: {what} failed: {error}; FMU log: {' | '.join(self.log[-5:])}", self.name, time, list(self.log)) from None

    def _prefix(self, call: str) -> str:
        return f"fmi{3 if self.fmi3 else 2}{call}"

    # -- set-up ---------------------------------------------------------------------------------

    def set_parameters(self, values: Mapping[str, Value]) -> None:
        """Set parameters (and input start values) by name, typed as the model description declares:
        the floating-point types (Real, Float64, Float32), the integer ones (Integer, Enumeration,
        Int8 to UInt64, each within its range), Boolean (0/1, true/false) and String."""
        for name, value in values.items():
            v = self.fmu.variable(name, self.name)
            if v.causality not in ("parameter", "input"):
                raise CosimError(f"{self.name}.{name} is a {v.causality}; only parameters and inputs can be set", self.name)
            self.fmu.refuse_uncarried(v, self.name, "parameter")
            kind = bus_kind(v.type)
            if kind == "string":
                self._call(f"setting {name}", self.slave.setString, [v.valueReference], [str(value)])
                continue
            if kind == "boolean" and isinstance(value, str):
                if value.lower() not in ("true", "false", "0", "1"):
                    raise CosimError(f"{self.name}.{name} is a Boolean (true/false or 1/0), got {value!r}", self.name)
                value = value.lower() in ("true", "1")
            try:
                number = float(value)
            except (TypeError, ValueError):
                raise CosimError(f"{self.name}.{name} is a {v.type}, got {value!r}", self.name) from None
            if kind in ("integer", "boolean") and number != int(number):
                raise CosimError(f"{self.name}.{name} is {'an' if kind == 'integer' else 'a'} {v.type}, got {value!r}", self.name)
            if kind == "boolean" and number not in (0.0, 1.0):
                raise CosimError(f"{self.name}.{name} is a Boolean (true/false or 1/0), got {value!r}", self.name)
            calls = self.fmu.types[v.type]
            if kind == "integer":
                limits = np.iinfo(calls.dtype)
                if not limits.min <= int(number) <= limits.max:
                    raise CosimError(f"{self.name}.{name} is a {v.type} ({limits.min} to {limits.max}), got {value!r}", self.name)
                typed: Any = int(number)
            else:
                typed = bool(number) if kind == "boolean" else number
            self._call(f"setting {name}", getattr(self.slave, f"set{calls.function}"), [v.valueReference], [typed])

    def bind(self, inputs: list[str], outputs: list[str], input_array: np.ndarray | None = None, output_array: np.ndarray | None = None) -> None:
        """Fix the inputs set and the outputs read every step (arrays :attr:`inputs`, :attr:`outputs`, floats).

        Each variable type goes through its own get and set functions (:data:`FMI2_TYPES`,
        :data:`FMI3_TYPES`; Boolean as 0 and 1): one call per type per step, the floats of
        ``fmi2GetReal``/``fmi3GetFloat64`` straight into the bus. String variables are not carried
        (they are not numbers on the bus). ``input_array`` and ``output_array`` are contiguous views to use (a master's buses).
        """

        def refs(names):
            return (fmi2ValueReference * len(names))(*[self.fmu.variables[n].valueReference for n in names])

        def typed(names, what):
            groups: dict[str, list] = {}
            for n in names:
                v = self.fmu.variables[n]
                if v.type == "String":
                    raise CosimError(f"{what} {self.name}.{n} is a String; this master carries it beside the bus, not on it", self.name)
                self.fmu.refuse_uncarried(v, self.name, what)
                groups.setdefault(v.type, []).append(n)
            return groups

        self.input_names, self.output_names = list(inputs), list(outputs)
        ins, outs = typed(inputs, "input"), typed(outputs, "output")
        reals = outs.get(self._float, [])
        self._real_index = np.array([outputs.index(n) for n in reals], dtype=int)
        self._in_vr, self._real_vr = refs(inputs), refs(reals)
        self.inputs = np.zeros(len(inputs)) if input_array is None else input_array
        self.outputs = np.zeros(len(outputs)) if output_array is None else output_array
        self._simple_outputs = bool(reals) and len(reals) == len(outputs)  # outputs read in place with one call
        self._simple_inputs = len(ins.get(self._float, [])) == len(inputs)  # inputs written from the bus with one call
        self._reals = self.outputs if self._simple_outputs else np.zeros(len(reals))
        self._in_ptr = self.inputs.ctypes.data_as(POINTER(c_double))
        self._real_ptr = self._reals.ctypes.data_as(POINTER(c_double))
        self._in_args, self._real_args = self._args(self._in_vr, len(inputs), self._in_ptr), self._args(self._real_vr, len(reals), self._real_ptr)

        def typed_calls(groups, names, setting):
            """Per type: its FMI call, the call's arguments (references, buffer address, counts), the buffer and its positions among ``names``."""
            out = []
            for kind, group in groups.items():
                if group and (setting or kind != self._float):
                    calls = self.fmu.types[kind]
                    buffer = np.zeros(len(group), dtype=calls.dtype)
                    arguments = self._args(refs(group), len(group), buffer.ctypes.data_as(POINTER(calls.ctype)))
                    out.append((kind, self._function(kind, setting), arguments, buffer, np.array([names.index(n) for n in group], dtype=int)))
            return out

        # the inputs when not all floats, the outputs of the other types: one call per type, set up once
        self._typed_inputs = [] if self._simple_inputs else typed_calls(ins, inputs, True)
        self._typed_outputs = typed_calls(outs, outputs, False)

    def enter_initialization(self, start_time: float, stop_time: float) -> None:
        """Initialisation from ``start_time`` to ``stop_time`` (s), at the tolerance of the FMU's default experiment where it gives one."""
        experiment = self.fmu.md.defaultExperiment
        tolerance = float(experiment.tolerance) if experiment is not None and experiment.tolerance is not None else None
        if self.fmi3:
            self._call("fmi3EnterInitializationMode", lambda: self.slave.enterInitializationMode(tolerance=tolerance, startTime=start_time, stopTime=stop_time))
            return
        self._call("fmi2SetupExperiment", lambda: self.slave.setupExperiment(tolerance=tolerance, startTime=start_time, stopTime=stop_time))
        self._call("fmi2EnterInitializationMode", self.slave.enterInitializationMode)

    def exit_initialization(self) -> None:
        self._call(self._prefix("ExitInitializationMode"), self.slave.exitInitializationMode)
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
            status = self._set_real(self.slave.component, *self._in_args)
            if status > 1:
                raise self._failed(self._prefix(f"Set{self._float}"), status, time)
            return
        for kind, call, arguments, buffer, index in self._typed_inputs:  # one call per type
            buffer[:] = self.inputs[index]
            if (status := call(self.slave.component, *arguments)) > 1:
                raise self._failed(self._prefix(f"Set{self.fmu.types[kind].function}"), status, time)

    def read_outputs(self, time: float | None = None) -> None:
        n = len(self._real_index)
        if n:
            status = self._get_real(self.slave.component, *self._real_args)
            if status > 1:
                raise self._failed(self._prefix(f"Get{self._float}"), status, time)
            if not self._simple_outputs:
                self.outputs[self._real_index] = self._reals
        for kind, call, arguments, buffer, index in self._typed_outputs:
            if (status := call(self.slave.component, *arguments)) > 1:
                raise self._failed(self._prefix(f"Get{self.fmu.types[kind].function}"), status, time)
            self.outputs[index] = buffer

    def settle(self, time: float) -> None:
        """Set the inputs and read the outputs without a step: a direct-feedthrough component's outputs at
        the stop time, after its last step (both versions allow this after the last ``DoStep``)."""
        self._write_strings(time)
        self.write_inputs(time)
        self.read_outputs(time)

    def _write_strings(self, time: float) -> None:
        """Each String input the current text of its source (:attr:`string_inputs`)."""
        for vr, source, source_vr in self.string_inputs:
            self._call(self._prefix("SetString"), self.slave.setString, [vr], [source.get_string(source_vr)], time=time)

    def do_step(self, time: float) -> bool:
        """Set the inputs, step from ``time`` by :attr:`step`, read the outputs; True when the FMU
        ended the simulation with this step (:attr:`ended_at`)."""
        component = self.slave.component
        n = len(self.inputs)
        if self.string_inputs:
            self._write_strings(time)
        if not self._simple_inputs:
            self.write_inputs(time)
        elif n and (status := self._set_real(component, *self._in_args)) > 1:
            raise self._failed(self._prefix(f"Set{self._float}"), status, time)
        if self.fmi3:
            self._step3(component, time)
        elif (status := self._do_step(component, time, self.step, 1)) > 1:
            if status == 2 and self._ended_itself(time):
                self.ended_at = time + self.step
            else:
                raise self._failed("fmi2DoStep", status, time)
        if self._simple_outputs:
            if (status := self._get_real(component, *self._real_args)) > 1:
                raise self._failed(self._prefix(f"Get{self._float}"), status, time)
        else:
            self.read_outputs(time)
        return self.ended_at is not None

    def _step3(self, component, time: float) -> None:
        """``fmi3DoStep``: a step that ends with ``terminateSimulation`` having reached its end, or returned early
        past its start, ends the simulation there (:attr:`ended_at`), as FMI 2.0's terminated step; a step refused
        (terminated without advancing), failed, or returning early though the master did not allow it raises."""
        _, terminate, early, reached = self._flags
        terminate.value = early.value = False
        status = self._do_step3(component, time, self.step, True, *self._flag_refs)
        if status <= 1 and not terminate.value and not early.value:
            return
        end = time + self.step
        completed = reached.value >= end - 1e-9 * max(1.0, abs(end))
        if terminate.value and status <= 2 and (completed or (early.value and reached.value > time)):
            self.ended_at = end if completed else float(reached.value)
            return
        if status > 1:
            raise self._failed("fmi3DoStep", status, time)
        if early.value and not completed:
            raise CosimError(
                f"component {self.name!r}: fmi3DoStep at t = {time:g} s returned early at t = {reached.value:g} s, which this master does not allow (earlyReturnAllowed = false)",
                self.name,
                time,
                list(self.log),
            )

    def get_string(self, vr: int) -> str:
        """The current value of the String variable ``vr``."""
        value = self._call(self._prefix("GetString"), lambda: self.slave.getString([vr])[0])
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
        """``fmi2Reset`` (``fmi3Reset``): back to the instantiated state, ready for another initialisation."""
        self._call(self._prefix("Reset"), self.slave.reset)

    # -- FMU state -------------------------------------------------------------------------------

    def save_state(self) -> bytes:
        """The instance's whole state, serialised by the FMU (``fmi2SerializeFMUstate``, ``fmi3SerializeFMUState``)."""
        slave = self.slave
        get, serialize, release = (slave.getFMUState, slave.serializeFMUState, slave.freeFMUState) if self.fmi3 else (slave.getFMUstate, slave.serializeFMUstate, slave.freeFMUstate)

        def save():
            state = get()
            try:
                return bytes(serialize(state))
            finally:
                release(state)

        return self._call("saving the FMU state", save)

    def restore_state(self, data: bytes) -> None:
        """Put back a state from :meth:`save_state` and read the outputs it holds."""
        slave = self.slave
        deserialize, put, release = (slave.deserializeFMUState, slave.setFMUState, slave.freeFMUState) if self.fmi3 else (slave.deSerializeFMUstate, slave.setFMUstate, slave.freeFMUstate)

        def restore():
            state = deserialize(data)
            try:
                put(state)
            finally:
                release(state)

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
        if self._callbacks is not None:
            release_log(self._callbacks)

"""One FMU instance driven through FMPy's ``FMU2Slave``: typed parameters, batched inputs and outputs, a kept log.

Inputs and outputs are exchanged as whole numpy arrays with one ``fmi2SetReal``
and one ``fmi2GetReal`` call per step (value references and ctypes views made
once). Every FMI failure becomes a :class:`CosimError` naming the component,
the call, the time and what the FMU logged.
"""

from __future__ import annotations

import itertools
from ctypes import CFUNCTYPE, POINTER, byref, c_double, c_int, c_size_t, c_uint, c_void_p
from pathlib import Path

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
    fmi2ValueReference,
    free,
)
from fmpy.logging import addLoggerProxy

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
        self.result = None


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
        # no direct feedthrough when every output declares an empty dependency list
        self.feedthrough = not (outputs and all(u.dependencies == [] for u in outputs))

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
        self.slave = FMU2Slave(
            guid=fmu.md.guid, unzipDirectory=fmu.unzip_dir, modelIdentifier=fmu.md.coSimulation.modelIdentifier, instanceName=name
        )
        callbacks = logging_callbacks(self.log)
        self._callbacks = callbacks  # must outlive the instance
        self.alive = False
        # pythonfmu forwards no message at all, errors included, unless logging is on
        self._call("fmi2Instantiate", lambda: self.slave.instantiate(callbacks=callbacks, loggingOn=True))
        self.alive = True
        # the hot calls go straight to the FMU's functions, without FMPy's Python wrapper
        dll = self.slave.dll
        self._set_real = CFUNCTYPE(c_int, c_void_p, POINTER(c_uint), c_size_t, POINTER(c_double))(("fmi2SetReal", dll))
        self._get_real = CFUNCTYPE(c_int, c_void_p, POINTER(c_uint), c_size_t, POINTER(c_double))(("fmi2GetReal", dll))
        self._do_step = CFUNCTYPE(c_int, c_void_p, c_double, c_double, c_int)(("fmi2DoStep", dll))
        self.bind([], [])

    def _call(self, what: str, fn, time: float | None = None):
        try:
            return fn()
        except FMICallException as error:
            raise self._failed(what, error.status, time) from None
        except Exception as error:  # e.g. "Failed to instantiate model"
            raise CosimError(f"component {self.name!r}: {what} failed: {error}; FMU log: {' | '.join(self.log[-5:])}", self.name, time, list(self.log)) from None

    # -- set-up ---------------------------------------------------------------------------------

    def set_parameters(self, values: dict[str, float | int]) -> None:
        """Set parameters (and input start values) by name, typed as the model description declares."""
        for name, value in values.items():
            v = self.fmu.variable(name, self.name)
            if v.causality not in ("parameter", "input"):
                raise CosimError(f"{self.name}.{name} is a {v.causality}; only parameters and inputs can be set", self.name)
            if v.type == "Integer":
                if float(value) != int(float(value)):
                    raise CosimError(f"{self.name}.{name} is an Integer, got {value!r}", self.name)
                self._call(f"setting {name}", lambda: self.slave.setInteger([v.valueReference], [int(float(value))]))
            elif v.type == "Real":
                self._call(f"setting {name}", lambda: self.slave.setReal([v.valueReference], [float(value)]))
            else:
                raise CosimError(f"{self.name}.{name} has type {v.type}; only Real and Integer parameters are supported", self.name)

    def bind(self, inputs: list[str], outputs: list[str], input_array: np.ndarray | None = None, output_array: np.ndarray | None = None) -> None:
        """Fix the inputs set and the outputs read every step (arrays :attr:`inputs`, :attr:`outputs`).

        Inputs must be Real; Integer outputs are read with ``fmi2GetInteger`` and stored as floats.
        ``input_array`` and ``output_array`` are contiguous views to use (a master's buses).
        """
        def refs(names):
            return (fmi2ValueReference * len(names))(*[self.fmu.variables[n].valueReference for n in names])

        for name in inputs:
            if self.fmu.variables[name].type != "Real":
                raise CosimError(f"input {self.name}.{name} is {self.fmu.variables[name].type}; connections carry Real values only", self.name)
        self.input_names, self.output_names = list(inputs), list(outputs)
        reals = [n for n in outputs if self.fmu.variables[n].type == "Real"]
        integers = [n for n in outputs if self.fmu.variables[n].type == "Integer"]
        if len(reals) + len(integers) != len(outputs):
            raise CosimError(f"component {self.name!r}: only Real and Integer outputs can be read", self.name)
        self._real_index = np.array([outputs.index(n) for n in reals], dtype=int)
        self._int_index = np.array([outputs.index(n) for n in integers], dtype=int)
        self._in_vr, self._real_vr, self._int_vr = refs(inputs), refs(reals), refs(integers)
        self.inputs = np.zeros(len(inputs)) if input_array is None else input_array
        self.outputs = np.zeros(len(outputs)) if output_array is None else output_array
        self._reals = np.zeros(len(reals)) if len(integers) else self.outputs
        self._ints = np.zeros(len(integers), dtype=np.int32)
        self._in_ptr = self.inputs.ctypes.data_as(POINTER(c_double))
        self._n_reals = len(reals)
        self._simple_outputs = bool(reals) and not integers  # outputs read in place with one call
        self._real_ptr = self._reals.ctypes.data_as(POINTER(c_double))
        self._int_ptr = self._ints.ctypes.data_as(POINTER(c_int))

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
        if n:
            status = self._set_real(self.slave.component, self._in_vr, n, self._in_ptr)
            if status > 1:
                raise self._failed("fmi2SetReal", status, time)

    def read_outputs(self, time: float | None = None) -> None:
        n = len(self._real_index)
        if n:
            status = self._get_real(self.slave.component, self._real_vr, n, self._real_ptr)
            if status > 1:
                raise self._failed("fmi2GetReal", status, time)
            if len(self._int_index):
                self.outputs[self._real_index] = self._reals
        if len(self._ints):
            self._call("fmi2GetInteger", lambda: self.slave.fmi2GetInteger(self.slave.component, self._int_vr, len(self._ints), self._int_ptr), time)
            self.outputs[self._int_index] = self._ints

    def do_step(self, time: float) -> None:
        """Set the inputs, step from ``time`` by :attr:`step`, read the outputs."""
        component = self.slave.component
        n = len(self.inputs)
        if n and (status := self._set_real(component, self._in_vr, n, self._in_ptr)) > 1:
            raise self._failed("fmi2SetReal", status, time)
        if (status := self._do_step(component, time, self.step, 1)) > 1:
            raise self._failed("fmi2DoStep", status, time)
        if self._simple_outputs:
            if (status := self._get_real(component, self._real_vr, self._n_reals, self._real_ptr)) > 1:
                raise self._failed("fmi2GetReal", status, time)
        else:
            self.read_outputs(time)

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


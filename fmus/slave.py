"""Table-driven pythonfmu slaves: variables declared once, values in one flat buffer.

Every FMU class lists its variables (:class:`Variable`: name, causality, unit,
description, start) and implements :meth:`TableSlave.initialize` and
:meth:`TableSlave.step` over the library. Values live in one float buffer in
value-reference order, so an array such as ``v[1]..v[5]`` is a contiguous slice
(:meth:`TableSlave.group`) that ``step`` reads or writes in one operation.

Failures never escape as Python exceptions mid-run: pythonfmu 0.7.0 turns any
exception into ``fmi2Fatal`` and releases the instance. A failed step is logged
at error level and returns ``fmi2Discard`` (the FMI 2.0 way of refusing a
step; ``fmi2GetBooleanStatus(fmi2Terminated)`` is then true). A failed
initialisation is logged at error level and raised, which pythonfmu reports
as ``fmi2Fatal``: its wrapper has no way for Python to return ``fmi2Error``.

This module ships inside every FMU; it imports nothing of this project but
the library it wraps.
"""

from __future__ import annotations

import ctypes
import math
import sys
import traceback
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import ClassVar

import numpy as np
from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Integer, Real
from pythonfmu.enums import Fmi2Initial, Fmi2Status

__all__ = ["TableSlave", "Variable", "array_variables"]


@dataclass(frozen=True)
class Variable:
    """One FMU variable.

    Attributes
    ----------
    name : str
        FMI structured name, e.g. ``v[1]`` or ``H[2,3]``.
    causality : {"parameter", "input", "output"}
    unit : str
        Unit symbol (``"1"`` for dimensionless), also written into the description.
    description : str
    start : float
        Start value of parameters and inputs.
    integer : bool
        An Integer variable instead of a Real.
    tunable : bool
        A parameter that may change between steps.
    """

    name: str
    causality: str
    unit: str
    description: str
    start: float = 0.0
    integer: bool = False
    tunable: bool = False

    @property
    def base(self) -> str:
        """The name without its index: ``v`` of ``v[1]``."""
        return self.name.split("[")[0]


def array_variables(base: str, shape: int | tuple[int, ...], causality: str, unit: str, description: str, start=0.0) -> list[Variable]:
    """Variables ``base[1]``...``base[n]`` (or ``base[i,j]`` for a 2-d shape) in row-major order.

    ``description`` may contain ``{i}`` (and ``{j}``) for the 1-based indices;
    ``start`` is a scalar or an array of the shape.
    """
    shape = (shape,) if isinstance(shape, int) else tuple(shape)
    starts = np.broadcast_to(np.asarray(start, dtype=float), shape)
    out = []
    for index in np.ndindex(*shape):
        one_based = [k + 1 for k in index]
        label = ",".join(str(k) for k in one_based)
        names = dict(zip("ij", one_based))
        out.append(Variable(f"{base}[{label}]", causality, unit, description.format(**names), float(starts[index])))
    return out


_CAUSALITY = {"parameter": Fmi2Causality.parameter, "input": Fmi2Causality.input, "output": Fmi2Causality.output}

# Process-wide on purpose: one exit handler per loaded FMU library (see _register_orderly_teardown).
_TEARDOWN_REGISTERED: set[str] = set()


def _register_orderly_teardown(resources: str | None, model_identifier: str) -> None:
    """Make the FMU library tear its interpreter state down once at process exit, not twice.

    pythonfmu 0.7.0's export library holds a static ``std::shared_ptr<PyState>``
    and also resets it in an ``__attribute__((destructor))`` function
    (``finalizePythonInterpreter``). At exit the C++ static destructor runs first
    and the destructor function then assigns to the destroyed pointer: a double
    release that corrupts the heap (in a C host it aborts in libgfortran's
    finaliser with ``free(): corrupted unsorted chunks``). Registering
    ``finalizePythonInterpreter`` itself with ``__cxa_atexit`` after the library
    has loaded makes it run before the static destructor (exit handlers run in
    reverse order), so the pointer is released once and both later calls find it
    empty. The library is never unmapped (it has STB_GNU_UNIQUE symbols), so the
    handler stays valid.
    """
    if not sys.platform.startswith("linux") or not resources:
        return
    library = Path(resources).parent / "binaries" / "linux64" / f"{model_identifier}.so"
    key = str(library)
    if key in _TEARDOWN_REGISTERED or not library.is_file():
        return
    _TEARDOWN_REGISTERED.add(key)
    finalize = ctypes.CDLL(key).finalizePythonInterpreter  # already loaded: the same handle
    register = ctypes.CDLL(None).__cxa_atexit
    register.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p]
    register(ctypes.cast(finalize, ctypes.c_void_p), None, None)


class TableSlave(Fmi2Slave):
    """A pythonfmu slave whose variables come from :meth:`variables`.

    Subclasses set :attr:`description`, :attr:`default_experiment` and
    implement :meth:`variables`, :meth:`initialize` and :meth:`step`.
    """

    #: Extra wheels the FMU needs at run time (written into its requirements.txt).
    requirements: ClassVar[Sequence[str]] = ("numpy",)
    #: Whether outputs after ``doStep(t, h)`` depend on the inputs set at ``t`` (a sampled controller).
    #: ``False`` for models whose outputs are functions of their state only (the plant, the
    #: reference); the model description then lists their outputs with ``dependencies=""``.
    feedthrough: ClassVar[bool] = True
    #: Whether the FMU is built for a rig: its variables then come from ``variables(rig)``, with the
    #: rig read from the FMU's resources (:func:`fmus.resources.fmu_rig`) into :attr:`rig`.
    uses_rig: ClassVar[bool] = False

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        if self.uses_rig:
            from fmus.resources import fmu_rig

            self.rig = fmu_rig(kwargs.get("resources"))
        table = self.variables(self.rig if self.uses_rig else None)
        self._table = table
        self._buffer = np.array([v.start for v in table], dtype=float)
        self._index = {v.name: k for k, v in enumerate(table)}
        self._groups: dict[str, slice] = {}
        for k, var in enumerate(table):
            first = self._groups.get(var.base)
            self._groups[var.base] = slice(first.start if first else k, k + 1)
            self._register(k, var)
        self.start_time = 0.0
        self._initializing = False
        self._stale = True
        #: Counts parameter and input sets, so that readers of tunable parameters can skip unchanged ones.
        self.generation = 0
        self._is_real = np.array([not v.integer for v in table])
        self._settable = np.array([v.causality != "output" for v in table])
        self._tunable = np.array([v.causality == "parameter" for v in table])
        self._input_index = np.array([k for k, v in enumerate(table) if v.causality == "input"], dtype=int)
        self._index_cache: dict = {}
        #: Whether a value set since the last step was not finite (then :meth:`check_inputs` looks at the inputs).
        self._suspect_inputs = False
        _register_orderly_teardown(kwargs.get("resources"), type(self).__name__)

    def _register(self, k: int, var: Variable) -> None:
        buffer = self._buffer
        causality = _CAUSALITY[var.causality]
        if var.causality == "parameter":
            variability = Fmi2Variability.tunable if var.tunable else Fmi2Variability.fixed
            initial = Fmi2Initial.exact
        elif var.causality == "input":
            variability = Fmi2Variability.discrete if var.integer else Fmi2Variability.continuous
            initial = None
        else:
            variability = Fmi2Variability.discrete if var.integer else Fmi2Variability.continuous
            initial = Fmi2Initial.calculated
        description = var.description if var.unit in ("", "1") else f"{var.description} ({var.unit})"
        cls = Integer if var.integer else Real
        getter: Callable[[], float | int] = (lambda: int(buffer[k])) if var.integer else (lambda: float(buffer[k]))

        def setter(value) -> None:
            buffer[k] = value
            self._stale = True
            self.generation += 1
            if not math.isfinite(value):
                self._suspect_inputs = True

        self.register_variable(
            cls(
                var.name,
                causality=causality,
                variability=variability,
                initial=initial,
                description=description,
                getter=getter,
                setter=None if var.causality == "output" else setter,
            )
        )

    # -- to be provided by each FMU ---------------------------------------------------------

    @classmethod
    def variables(cls, rig) -> list[Variable]:
        """The FMU's variables in value-reference order, for ``rig`` when :attr:`uses_rig` (else None)."""
        raise NotImplementedError

    def initialize(self) -> None:
        """Build the library objects from the parameters and write the initial outputs."""
        raise NotImplementedError

    def step(self, t: float, h: float) -> None:
        """Advance from ``t`` by ``h`` seconds; raise ``ValueError`` to refuse the step."""
        raise NotImplementedError

    def internal_state(self) -> dict:
        """The library objects' state beyond the variables (JSON-serialisable), for FMU state."""
        return {}

    def restore_internal_state(self, state: dict) -> None:
        """Put back what :meth:`internal_state` returned."""

    # -- FMU state (fmi2GetFMUstate / fmi2SetFMUstate and their serialisation) ------------

    def _get_fmu_state(self) -> dict:
        initialized = not self._initializing and hasattr(self, "_ready")
        return {
            "buffer": self._buffer.tolist(),
            "start_time": self.start_time,
            "internal": self.internal_state() if initialized else None,
        }

    def _set_fmu_state(self, state: dict) -> None:
        self.generation += 1
        self._suspect_inputs = True
        self._buffer[:] = state["buffer"]
        self.start_time = state["start_time"]
        if state["internal"] is not None:
            if not hasattr(self, "_ready"):
                self.initialize()
                self._ready = True
            self.restore_internal_state(state["internal"])
            self._buffer[:] = state["buffer"]  # outputs exactly as saved

    # -- helpers ---------------------------------------------------------------------------------

    def group(self, base: str) -> np.ndarray:
        """The values of ``base[...]`` (or of the scalar ``base``) as a writable view of the buffer."""
        return self._buffer[self._groups[base]]

    def declares(self, name: str) -> bool:
        """Whether the FMU has a variable of this name."""
        return name in self._index

    def value(self, name: str) -> float:
        return float(self._buffer[self._index[name]])

    def parameters(self, names: Sequence[str]) -> dict[str, float]:
        """Current values of scalar variables by name."""
        return {n: self.value(n) for n in names}

    # -- FMI ------------------------------------------------------------------------------------

    def setup_experiment(self, start_time: float, stop_time=None, tolerance=None) -> None:
        self.start_time = float(start_time)

    def enter_initialization_mode(self) -> None:
        self._initializing = True
        self._stale = True

    # one numpy operation per call instead of pythonfmu's getter and setter per variable

    def _reals(self, vrs, setting: bool) -> tuple[np.ndarray, bool]:
        """Buffer indices of value references ``vrs`` (and whether any is a parameter), checked once per distinct list."""
        key = (setting, tuple(vrs))
        cached = self._index_cache.get(key)
        if cached is None:
            index = np.asarray(vrs, dtype=int)
            if index.size and (index.min() < 0 or index.max() >= len(self._buffer)):
                raise TypeError(f"valueReference out of range in {list(vrs)}")
            if index.size and not self._is_real[index].all():
                raise TypeError(f"a variable among valueReference {list(vrs)} is not of type Real")
            if setting and index.size and not self._settable[index].all():
                raise TypeError(f"valueReference {list(vrs)}: only inputs and parameters can be set")
            cached = self._index_cache[key] = (index, bool(index.size and self._tunable[index].any()))
        return cached

    def get_real(self, vrs):
        self._refresh_initial_outputs()
        return self._buffer[self._reals(vrs, False)[0]].tolist()

    def set_real(self, vrs, values) -> None:
        index, tunable = self._reals(vrs, True)
        self._buffer[index] = values
        self._stale = True
        if tunable:
            self.generation += 1
        if not math.isfinite(sum(values)):  # a NaN or an infinity among them (inf - inf is NaN too)
            self._suspect_inputs = True

    def get_integer(self, vrs):
        self._refresh_initial_outputs()
        return super().get_integer(vrs)

    def _refresh_initial_outputs(self) -> None:
        """In initialisation mode, outputs follow the parameters and inputs set so far (FMI 2.0 4.2.4).

        Hosts such as libcosim read outputs there to propagate initial values. A
        value that is not (yet) valid leaves the outputs as they were; the error
        surfaces at ``fmi2ExitInitializationMode``.
        """
        if self._initializing and self._stale:
            self._stale = False
            try:
                self.initialize()
            except Exception:
                pass

    def exit_initialization_mode(self) -> None:
        self._initializing = False
        try:
            self.initialize()
            self._ready = True
        except Exception as error:
            self.log(f"{self.instance_name}: initialisation failed: {error}", Fmi2Status.error)
            self._survive_release_on_exception()
            raise

    def _survive_release_on_exception(self) -> None:
        """Take the extra references that pythonfmu 0.7.0 releases when a call raises.

        Its ``PySlaveInstance::handle_py_exception`` releases the instance, its
        class and its log queue without clearing the pointers, and
        ``fmi2FreeInstance`` releases them a second time: without these extra
        references a failed initialisation followed by ``fmi2FreeInstance``
        (what every master does) crashes the host process.
        """
        import ctypes

        for obj in (self, type(self), self.log_queue):
            ctypes.pythonapi.Py_IncRef(ctypes.py_object(obj))

    def check_inputs(self) -> None:
        """Raise ``ValueError`` naming every input that is not a finite number (a NaN never travels on).

        Only after a set that carried a non-finite value (the sets test their values as they come):
        a step whose inputs were all set finite costs nothing here.
        """
        if not self._suspect_inputs:
            return
        values = self._buffer[self._input_index]
        if not np.isfinite(values.sum()):
            bad = ", ".join(f"{self._table[k].name} = {self._buffer[k]}" for k in self._input_index[~np.isfinite(values)])
            raise ValueError(f"non-finite {self.input_kind} {bad}")
        self._suspect_inputs = False

    #: What the inputs are, for the message of :meth:`check_inputs`.
    input_kind: ClassVar[str] = "input"

    def do_step(self, current_time: float, step_size: float) -> bool:
        try:
            self.check_inputs()
            self.step(current_time, step_size)
        except ValueError as error:
            self.log(f"{self.instance_name}: step at t = {current_time:g} s refused: {error}", Fmi2Status.error)
            return False
        except Exception:
            self.log(f"{self.instance_name}: step at t = {current_time:g} s failed:\n{traceback.format_exc()}", Fmi2Status.error)
            return False
        return True

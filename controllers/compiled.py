"""The muscle-level laws' compiled code (``controllers/native/msk_muscle.c``), built on first use.

The library's :class:`~controllers.cfc.ForceController` and :class:`~controllers.dsc.DSCMuscle`
and the native muscle-level FMUs run this one C implementation (compiled and cached as the
plant's kernel is, :func:`plant.compiled.cached_library`).
"""

from __future__ import annotations

import ctypes
import functools
from ctypes import c_double, c_int
from pathlib import Path
from typing import Any

import numpy as np

__all__ = ["NATIVE_SOURCES", "CompiledLaw", "DSCLaw", "ForceLaw", "muscle_library", "pointer"]

#: The muscle laws' C sources (shipped inside every FMU that runs them).
NATIVE_SOURCES = Path(__file__).with_name("native")


_D = ctypes.POINTER(c_double)


class ForceLaw(ctypes.Structure):
    """``msk_force_law`` of ``msk_muscle.h``, field for field."""

    _fields_ = [("n", c_int), ("feedforward", _D), ("v_max", _D), ("kp", c_double), ("ki", c_double), ("T_f", c_double), ("integral", _D), ("filtered", _D), ("f_d", _D), ("f", _D), ("v", _D)]


class DSCLaw(ctypes.Structure):
    """``msk_dsc_law`` of ``msk_muscle.h``, field for field."""

    _fields_ = [
        ("n", c_int), ("drive", _D), ("mu1", c_double), ("mu2", c_double), ("lambda2", c_double), ("lambda3", c_double),
        ("s1", _D), ("s2", _D), ("started", c_int), ("phi1", _D), ("phi2_ffw", _D), ("f", _D), ("theta_dot", _D), ("v", _D),
    ]  # fmt: skip


@functools.cache
def muscle_library() -> ctypes.CDLL:
    """The compiled muscle laws, with their functions' signatures declared."""
    from plant.compiled import cached_library

    return cached_library(
        NATIVE_SOURCES,
        "msk_muscle",
        (("msk_force_step", [ctypes.POINTER(ForceLaw), c_double], None), ("msk_dsc_muscle_step", [ctypes.POINTER(DSCLaw), c_double], None)),
        mujoco=False,
    )


def pointer(array: np.ndarray):
    """A ctypes pointer to a float array's data (the array must outlive it)."""
    return array.ctypes.data_as(_D)


class CompiledLaw:
    """A muscle law whose state lives in arrays the compiled code is handed the addresses of.

    Copies and pickles are rebuilt (``type(law)(params, gains, n)``, then its state), so that a copy
    never writes into the original's arrays. Subclasses have ``params``, ``gains``, ``n``,
    ``state`` and ``set_state``.
    """

    params: Any
    gains: Any
    n: int

    @property
    def state(self) -> np.ndarray:
        raise NotImplementedError

    def set_state(self, state) -> None:
        raise NotImplementedError

    def __reduce__(self):
        return (_rebuild, (type(self), self.params, self.gains, self.n, self.state))

    def __deepcopy__(self, memo) -> CompiledLaw:
        import copy

        return _rebuild(type(self), copy.deepcopy(self.params, memo), self.gains, self.n, self.state)


def _rebuild(cls, params, gains, n: int, state: np.ndarray) -> CompiledLaw:
    law = cls(params, gains, n)
    law.set_state(state)
    return law

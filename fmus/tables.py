"""Variable tables generated from the library's dataclasses: rig parameters and gains, declared once."""

from __future__ import annotations

from typing import Sequence

import numpy as np

from plant import RigParameters

from .slave import TableSlave, Variable, array_variables

__all__ = ["rig_variables", "rig_parameters", "gain_variables", "GainReader", "CONTROLLER_RIG", "MUSCLE_RIG"]

_DEFAULT = RigParameters()
_INFO = RigParameters.field_info()
_ARRAYS = {"c": (3,), "H": (3, 3), "origins": (_DEFAULT.n_muscles, 3), "insertions": (_DEFAULT.n_muscles, 3)}

#: Rig parameters a central controller uses (its model; friction is not part of it).
CONTROLLER_RIG = ("m", "g", "K", "r_s", "N", "eta_G", "R_A", "c_M", "J_m", "V_max", "f_min", "c", "H", "origins", "insertions")
#: Rig parameters a muscle-level controller uses.
MUSCLE_RIG = ("K", "r_s", "N", "eta_G", "R_A", "c_M", "J_m", "V_max")


def rig_variables(names: Sequence[str] | None = None) -> list[Variable]:
    """Parameters named as :class:`~plant.RigParameters` fields (arrays as ``c[k]``, ``H[j,k]``, ``o[i,k]``, ``p[i,k]``)."""
    names = list(names) if names is not None else RigParameters.scalar_names() + list(_ARRAYS)
    table = []
    for name in names:
        info = _INFO[name]
        if name in _ARRAYS:
            shape = _ARRAYS[name]
            suffix = " of muscle {i}, axis {j}" if name in ("origins", "insertions") else ", entry {i},{j}" if len(shape) == 2 else ", axis {i}"
            table += array_variables(info["fmi_name"], shape, "parameter", info["unit"], info["description"] + suffix, getattr(_DEFAULT, name))
        else:
            table.append(Variable(name, "parameter", info["unit"], info["description"], getattr(_DEFAULT, name)))
    return table


def rig_parameters(slave: TableSlave, names: Sequence[str] | None = None) -> RigParameters:
    """The :class:`~plant.RigParameters` of a slave's current parameter values (others at their defaults)."""
    names = list(names) if names is not None else RigParameters.scalar_names() + list(_ARRAYS)
    values = {}
    for name in names:
        if name in _ARRAYS:
            values[name] = slave.group(_INFO[name]["fmi_name"]).reshape(_ARRAYS[name])
        else:
            values[name] = slave.value(name)
    return RigParameters(**values)


def gain_variables(*gain_classes) -> list[Variable]:
    """Tunable parameters for the fields of gain dataclasses, with their defaults."""
    table = []
    for cls in gain_classes:
        default = cls()
        for name, info in cls.field_info().items():
            table.append(Variable(name, "parameter", info["unit"], info["description"], getattr(default, name), tunable=True))
    return table


class GainReader:
    """Rebuilds a gain dataclass from a slave's tunable parameters only when they have changed.

    Gains the slave does not declare keep their defaults.
    """

    def __init__(self, slave: TableSlave, cls) -> None:
        self.cls = cls
        self.names = [n for n in cls.field_info() if slave.declares(n)]
        self.slave = slave
        self._last = None
        self._generation = -1
        self.gains = None

    def read(self):
        if self.slave.generation == self._generation:  # nothing was set since the last read
            return self.gains
        self._generation = self.slave.generation
        values = np.array([self.slave.value(n) for n in self.names])
        if self._last is None or not np.array_equal(values, self._last):
            self.gains = self.cls(**dict(zip(self.names, values)))
            self._last = values
        return self.gains

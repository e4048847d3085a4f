"""Variable tables generated from a rig and the library's dataclasses: rig parameters, signals and gains, declared once.

An FMU is built for one rig (:func:`fmu_rig` reads it from the FMU's resources). Its parameters
follow the rig at the granularity the rig file defines:

- a muscle parameter (``K``, ``r_s``, ...) is one scalar when every muscle has the same value,
  else one per muscle (``K[i]``); a joint-friction parameter likewise, one per degree of freedom;
- each moving body's mass, centre of mass (body frame) and inertia about the body frame's origin
  (body axes): ``m``, ``c[k]``, ``H[j,k]`` for a rig with one moving body, ``m[b]``, ``c[b,k]``,
  ``H[b,j,k]`` for several;
- each muscle's origin ``o[i,k]`` and insertion ``p[i,k]`` (in their bodies' frames), and the
  via-point sites ``via[n,k]``.

So the paper rig keeps exactly its parameter set (``m``, ``g``, ``K``, ..., ``mu_c``, ``c``,
``H``, ``o``, ``p``) and its value references.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from controllers.gains import AdaptiveGains, CFCGains, DSCGains, rig_gains
from plant import JOINT_FRICTION_FIELDS, MUSCLE_FIELDS, Rig, RigParameters

from .resources import GAINS_FILE, RIG_FILE, fmu_rig
from .slave import TableSlave, Variable

__all__ = [
    "ALL_RIG",
    "CONTROLLER_RIG",
    "GAINS_FILE",
    "MUSCLE_RIG",
    "RIG_FILE",
    "GainReader",
    "drives_from_slave",
    "fmu_rig",
    "gain_variables",
    "rig_default",
    "rig_from_slave",
    "rig_variables",
    "signal_variables",
]


_INFO = RigParameters.field_info()
#: Every rig parameter group, in declaration order (the paper rig's FMU order).
ALL_RIG = ("m", "g") + tuple(n for n in MUSCLE_FIELDS if n != "mu_c") + JOINT_FRICTION_FIELDS + ("mu_c", "c", "H", "origins", "insertions", "via")
#: Rig parameters a central controller uses (its model; friction is not part of it).
CONTROLLER_RIG = ("m", "g", "K", "r_s", "N", "eta_G", "R_A", "c_M", "J_m", "V_max", "f_min", "c", "H", "origins", "insertions", "via")
#: Rig parameters a muscle-level controller uses.
MUSCLE_RIG = ("K", "r_s", "N", "eta_G", "R_A", "c_M", "J_m", "V_max")


def _via_sites(rig: Rig) -> list[str]:
    ends = {s for i in range(rig.n_muscles) for s in (rig.muscle_sites(i)[0], rig.muscle_sites(i)[-1])}
    out: list[str] = []
    for i in range(rig.n_muscles):
        for s in rig.muscle_sites(i)[1:-1]:
            if s not in ends and s not in out:
                out.append(s)
    return out


def _per(rig: Rig, name: str) -> bool:
    """Whether a muscle or joint-friction parameter is declared per muscle / per dof (the file sets it so)."""
    values = rig.muscle[name] if name in MUSCLE_FIELDS else rig.joint_friction[name]
    return bool(np.any(values != values[0]))


def rig_variables(rig: Rig, names: Sequence[str] | None = None) -> list[Variable]:
    """Parameters of a rig's groups ``names`` (default :data:`ALL_RIG`), with the rig's values as start values."""
    names = list(names) if names is not None else list(ALL_RIG)
    bodies = rig.bodies
    single = len(bodies) == 1
    table: list[Variable] = []
    for name in ALL_RIG:
        if name not in names:
            continue
        if name in MUSCLE_FIELDS or name in JOINT_FRICTION_FIELDS:
            info = _INFO[name]
            if not _per(rig, name):
                value = (rig.muscle if name in MUSCLE_FIELDS else rig.joint_friction)[name][0]
                table.append(Variable(name, "parameter", info["unit"], info["description"], float(value)))
            elif name in MUSCLE_FIELDS:
                table += [Variable(f"{name}[{i + 1}]", "parameter", info["unit"], f"{info['description']}, muscle '{m}'", float(v)) for i, (m, v) in enumerate(zip(rig.muscle_names, rig.muscle[name]))]
            else:
                table += [
                    Variable(f"{name}[{j + 1}]", "parameter", info["unit"], f"{info['description']}, dof '{d}'", float(v)) for j, (d, v) in enumerate(zip(rig.dof_names, rig.joint_friction[name]))
                ]
        elif name == "g":
            table.append(Variable("g", "parameter", "m/s2", _INFO["g"]["description"], float(-rig.gravity[2])))
        elif name in ("m", "c", "H"):
            for b, body in enumerate(bodies, start=1):
                mass, com, H = rig.body_inertial(body)
                prefix = "" if single else f"{b},"
                what = f" of body '{body}'"
                if name == "m":
                    table.append(Variable("m" if single else f"m[{b}]", "parameter", "kg", f"mass{what}", mass))
                elif name == "c":
                    table += [Variable(f"c[{prefix}{k + 1}]", "parameter", "m", f"centre of mass{what}, body frame, axis {k + 1}", float(com[k])) for k in range(3)]
                else:
                    table += [
                        Variable(f"H[{prefix}{j + 1},{k + 1}]", "parameter", "kg.m2", f"inertia{what} about its frame's origin, body axes, entry {j + 1},{k + 1}", float(H[j, k]))
                        for j in range(3)
                        for k in range(3)
                    ]
        elif name in ("origins", "insertions"):
            base, what = ("o", "origin") if name == "origins" else ("p", "insertion")
            for i in range(rig.n_muscles):
                site = rig.muscle_sites(i)[0 if name == "origins" else -1]
                body = rig.model.body(int(rig.model.site_bodyid[rig.model.site(site).id])).name or "world"
                pos = rig.site_position(site)
                table += [
                    Variable(f"{base}[{i + 1},{k + 1}]", "parameter", "m", f"{what} of muscle '{rig.muscle_names[i]}' (site '{site}', frame of body '{body}'), axis {k + 1}", float(pos[k]))
                    for k in range(3)
                ]
        elif name == "via":
            for n, site in enumerate(_via_sites(rig), start=1):
                pos = rig.site_position(site)
                table += [Variable(f"via[{n},{k + 1}]", "parameter", "m", f"via point '{site}' of the muscle paths, body frame, axis {k + 1}", float(pos[k])) for k in range(3)]
    return table


def rig_from_slave(slave: TableSlave, rig: Rig, names: Sequence[str] | None = None) -> Rig:
    """The rig with a slave's current values of the parameter groups ``names`` (default :data:`ALL_RIG`).

    Raises ``ValueError`` naming the parameter for a value out of range, and naming both
    parameters when two of them place one site (shared by two muscles) differently.
    """
    names = list(names) if names is not None else list(ALL_RIG)
    changes = {}
    for name in MUSCLE_FIELDS + JOINT_FRICTION_FIELDS:
        if name in names:
            changes[name] = slave.value(name) if slave.declares(name) else slave.group(name).copy()
    rig = rig.replace(**changes)
    bodies = {}
    if "m" in names or "c" in names or "H" in names:
        single = len(rig.bodies) == 1
        for b, body in enumerate(rig.bodies, start=1):
            mass, com, H = rig.body_inertial(body)
            if "m" in names:
                mass = slave.value("m" if single else f"m[{b}]")
            if "c" in names:
                com = np.array([slave.value(f"c[{'' if single else f'{b},'}{k}]") for k in (1, 2, 3)])
            if "H" in names:
                H = np.array([[slave.value(f"H[{'' if single else f'{b},'}{j},{k}]") for k in (1, 2, 3)] for j in (1, 2, 3)])
            bodies[body] = (mass, com, H)
    sites: dict[str, np.ndarray] = {}
    placed: dict[str, str] = {}

    def place(site: str, parameter: str, pos: np.ndarray) -> None:
        if site in sites and not np.array_equal(sites[site], pos):
            raise ValueError(f"{placed[site]} and {parameter} both place site '{site}' (shared by two muscles) but differ: {sites[site].tolist()} and {pos.tolist()}")
        sites[site], placed[site] = pos, parameter

    for group, base, end in (("origins", "o", 0), ("insertions", "p", -1)):
        if group in names:
            for i in range(rig.n_muscles):
                place(rig.muscle_sites(i)[end], f"{base}[{i + 1},*]", np.array([slave.value(f"{base}[{i + 1},{k}]") for k in (1, 2, 3)]))
    if "via" in names:
        for n, site in enumerate(_via_sites(rig), start=1):
            place(site, f"via[{n},*]", np.array([slave.value(f"via[{n},{k}]") for k in (1, 2, 3)]))
    g = slave.value("g") if "g" in names else None
    return rig.modified(gravity=g, bodies=bodies, sites=sites)


def drives_from_slave(slave: TableSlave, rig: Rig, muscles: Sequence[int]) -> list:
    """The drive (:class:`~plant.MuscleParameters`) of each muscle (0-based) from a slave's :data:`MUSCLE_RIG` values."""
    from plant import MuscleParameters

    changes = {n: slave.value(n) if slave.declares(n) else slave.group(n).copy() for n in MUSCLE_RIG}
    rig = rig.replace(**changes)
    return [MuscleParameters(**{k: float(rig.muscle[k][i]) for k in MUSCLE_FIELDS}) for i in muscles]


def signal_variables(rig: Rig, base: str, kind: str, causality: str, unit: str, what: str, start=None) -> list[Variable]:
    """One variable per pose entry (``kind="pose"``: ``nq``), degree of freedom (``"dof"``: ``nv``) or muscle
    (``"muscle"``: ``m``), named ``base[i]``; the description names the joint or muscle each index belongs to.

    For ``"pose"`` the unit is ``1`` for quaternion components and ``rad`` for hinge angles (``unit`` is ignored).
    """
    if kind == "pose":
        pairs = [_pose_label(rig, k) for k in range(rig.nq)]
        labels, units = [label for label, _ in pairs], [unit for _, unit in pairs]
    elif kind == "dof":
        labels, units = [_dof_label(rig, k) for k in range(rig.nv)], [unit] * rig.nv
    elif kind == "muscle":
        labels, units = [f"muscle '{name}'" for name in rig.muscle_names], [unit] * rig.n_muscles
    else:
        raise ValueError(f"kind must be pose, dof or muscle, got {kind!r}")
    start = np.zeros(len(labels)) if start is None else np.broadcast_to(np.asarray(start, dtype=float), (len(labels),))
    return [Variable(f"{base}[{i + 1}]", causality, u, f"{what}, {label}", float(start[i])) for i, (label, u) in enumerate(zip(labels, units))]


def _pose_label(rig: Rig, k: int) -> tuple[str, str]:
    for j in rig.joints:
        if j.kind == "ball" and j.qpos <= k < j.qpos + 4:
            return f"joint '{j.name}' quaternion (parent <- body) component {('eta', 'ex', 'ey', 'ez')[k - j.qpos]}", "1"
        if j.kind == "hinge" and j.qpos == k:
            return f"joint '{j.name}' angle", "rad"
    raise IndexError(k)


def _dof_label(rig: Rig, k: int) -> str:
    for j in rig.joints:
        if j.kind == "ball" and j.dof <= k < j.dof + 3:
            return f"joint '{j.name}' body axis {'xyz'[k - j.dof]}"
        if j.kind == "hinge" and j.dof == k:
            return f"joint '{j.name}' axis"
    raise IndexError(k)


def rig_default(rig: Rig, cls):
    """The rig's default instance of a gain class (:func:`controllers.gains.rig_gains`)."""
    gains = rig_gains(rig)
    return {CFCGains: gains.cfc, DSCGains: gains.dsc, AdaptiveGains: gains.adaptive}[cls]


def gain_variables(rig: Rig, *gain_classes) -> list[Variable]:
    """Tunable parameters for the fields of gain dataclasses, starting at the rig's default gains."""
    table = []
    for cls in gain_classes:
        default = rig_default(rig, cls)
        for name, info in cls.field_info().items():
            table.append(Variable(name, "parameter", info["unit"], info["description"], getattr(default, name), tunable=True))
    return table


class GainReader:
    """Rebuilds a gain dataclass from a slave's tunable parameters only when they have changed.

    Gains the slave does not declare keep the rig's defaults.
    """

    def __init__(self, slave: TableSlave, cls) -> None:
        self.cls = cls
        self.default = rig_default(slave.rig, cls)
        self.names = [n for n in cls.field_info() if slave.declares(n)]
        self.slave = slave
        self._last: np.ndarray | None = None
        self._generation = -1
        self.gains = None

    def read(self):
        if self.slave.generation == self._generation:  # nothing was set since the last read
            return self.gains
        self._generation = self.slave.generation
        values = np.array([self.slave.value(n) for n in self.names])
        if self._last is None or not np.array_equal(values, self._last):
            self.gains = self.default.replace(**dict(zip(self.names, (float(v) for v in values))))
            self._last = values
        return self.gains

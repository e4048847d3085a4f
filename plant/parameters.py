"""Rig parameters: one validated, immutable object per musculoskeletal rig.

The default is the reference rig of docs/model.md section 2 (one spherical joint, five
muscles) at the ``low`` friction preset. Every field carries its unit, a
description and its allowed range as dataclass metadata; the FMUs generate their
parameter tables from these fields, so names and units are declared once.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

__all__ = [
    "FRICTION_PRESETS",
    "JOINT_FRICTION_FIELDS",
    "MUSCLE_FIELDS",
    "REFERENCE_INSERTION_AZIMUTHS",
    "REFERENCE_ORIGIN_AZIMUTHS",
    "TENDON_FRICTION",
    "MotorDrive",
    "MuscleParameters",
    "Range",
    "RigParameters",
    "check_range",
    "check_tendon_friction",
    "cylinder_inertia",
    "muscle_ring",
    "parallel_axis",
    "reference_insertions",
    "reference_origins",
]


@dataclass(frozen=True)
class Range:
    """Allowed interval of a scalar parameter, with open or closed ends."""

    low: float = -math.inf
    high: float = math.inf
    low_closed: bool = True
    high_closed: bool = True

    def contains(self, x: float) -> bool:
        above = x >= self.low if self.low_closed else x > self.low
        below = x <= self.high if self.high_closed else x < self.high
        return bool(above and below)

    def describe(self) -> str:
        if self.high == math.inf:
            return f"{'>=' if self.low_closed else '>'} {self.low:g}"
        if self.low == -math.inf:
            return f"{'<=' if self.high_closed else '<'} {self.high:g}"
        left = "[" if self.low_closed else "("
        right = "]" if self.high_closed else ")"
        return f"in {left}{self.low:g}, {self.high:g}{right}"


POSITIVE = Range(0.0, low_closed=False)
NON_NEGATIVE = Range(0.0)


def check_range(name: str, value: Any, allowed: Range, unit: str = "") -> float:
    """Return ``value`` as a float, or raise ``ValueError`` naming the parameter.

    The message reads like ``K must be > 0 N/m, got -1.0``.
    """
    suffix = f" {unit}" if unit and unit != "1" else ""
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number {allowed.describe()}{suffix}, got {value!r}") from None
    if not math.isfinite(x) or not allowed.contains(x):
        raise ValueError(f"{name} must be {allowed.describe()}{suffix}, got {x!r}")
    return x


def _scalar(default: float, unit: str, description: str, allowed: Range = POSITIVE) -> Any:
    return field(default=default, metadata={"unit": unit, "description": description, "range": allowed})


def _array(factory, unit: str, description: str, fmi_name: str) -> Any:
    return field(default_factory=factory, metadata={"unit": unit, "description": description, "fmi_name": fmi_name})


def cylinder_inertia(m: float, length: float, radius: float) -> np.ndarray:
    """Inertia (kg m^2) of a solid cylinder about the centre of its base, body axes.

    ``Ixx = Iyy = m (3 r^2 + h^2) / 12 + m (h/2)^2``, ``Izz = m r^2 / 2``.
    """
    ixx = m * (3.0 * radius**2 + length**2) / 12.0 + m * (length / 2.0) ** 2
    return np.diag([ixx, ixx, m * radius**2 / 2.0])


def parallel_axis(mass: float, com) -> np.ndarray:
    """``m (|c|^2 I - c c^T)`` (kg m^2): what moving an inertia from the centre of mass ``c`` to the origin adds (Steiner)."""
    c = np.asarray(com, dtype=float)
    return mass * (float(c @ c) * np.eye(3) - np.outer(c, c))


#: Azimuths (deg) of the reference rig's muscle origins and insertions, muscles 1-5 (docs/model.md section 2).
REFERENCE_ORIGIN_AZIMUTHS = (30.0, 150.0, 90.0, 210.0, 330.0)
REFERENCE_INSERTION_AZIMUTHS = (80.0, 100.0, 90.0, 210.0, 330.0)


def muscle_ring(radius: float, z: float, azimuths_deg) -> np.ndarray:
    """Points (m), one row each, on a ring of ``radius`` about the z axis at height ``z``, at the azimuths given (deg)."""
    a = np.radians(np.asarray(azimuths_deg, dtype=float))
    return np.column_stack([radius * np.cos(a), radius * np.sin(a), np.full(a.shape, z)])


def reference_origins() -> np.ndarray:
    """Muscle origins o_i (world, m) of the reference rig (docs/model.md section 2)."""
    return muscle_ring(0.12, -0.03, REFERENCE_ORIGIN_AZIMUTHS)


def reference_insertions() -> np.ndarray:
    """Muscle insertions p_i (body, m) of the reference rig; muscles 1 and 2 are eccentric."""
    return muscle_ring(0.04, 0.10, REFERENCE_INSERTION_AZIMUTHS)


#: Joint and tendon friction of the paper's two scenarios (Section VI), and none at all (viscous damping too).
FRICTION_PRESETS: dict[str, dict[str, float]] = {
    "low": {"tau_s": 0.01, "tau_c": 0.008, "mu_c": 0.0},
    "high": {"tau_s": 0.05, "tau_c": 0.04, "mu_c": 0.4},
    "none": {"tau_s": 0.0, "tau_c": 0.0, "mu_c": 0.0, "mu_v": 0.0},
}


class MotorDrive:
    """Derived quantities of the drive of eq. 4 (motor, gearhead, spindle, spring), for a dataclass with
    the fields ``K, K_nl, r_s, N, eta_G, R_A, c_M, J_m, mu_c`` (SI; one value, or one per muscle)."""

    K: Any
    K_nl: Any
    r_s: Any
    N: Any
    eta_G: Any
    R_A: Any
    c_M: Any
    J_m: Any
    mu_c: Any

    @property
    def J_T(self) -> float:
        """Rotor inertia reflected to the spindle, ``N^2 J_m`` (kg m^2)."""
        return self.N**2 * self.J_m

    @property
    def motor_damping(self) -> float:
        """``N^2 eta_G c_M^2 / (R_A J_T)`` (1/s): the back-EMF term of f2 (eq. 4)."""
        return self.N**2 * self.eta_G * self.c_M**2 / (self.R_A * self.J_T)

    @property
    def g1(self) -> float:
        """Input gain of the force dynamics, ``K r_s`` (N/rad), eq. 11 (linear spring)."""
        return self.K * self.r_s

    @property
    def g2(self) -> float:
        """Input gain of the spindle dynamics, ``N eta_G c_M / (R_A J_T)`` (rad/(V s^2)), eq. 12."""
        return self.N * self.eta_G * self.c_M / (self.R_A * self.J_T)

    def holding_voltage(self, f) -> np.ndarray:
        """Voltage (V) that holds the spindles still against muscle forces ``f`` (N).

        From eq. 4 with ``theta_dot = theta_ddot = 0``: ``v = R_A r_s f / (N eta_G c_M)``.
        """
        return self.R_A * self.r_s * np.asarray(f, dtype=float) / (self.N * self.eta_G * self.c_M)


@dataclass(frozen=True)
class RigParameters(MotorDrive):
    """Parameters of a musculoskeletal rig: one link on a spherical joint, m muscles.

    All quantities are SI. Arrays are stored read-only as ``numpy.ndarray``.
    Construct variants with :meth:`replace` or :meth:`reference`; every
    construction validates all fields and raises ``ValueError`` with a message
    naming the parameter and its allowed range.

    Attributes
    ----------
    m : float
        Link mass (kg), > 0.
    c : ndarray, shape (3,)
        Centre of mass in the body frame (m).
    H : ndarray, shape (3, 3)
        Link inertia about the joint centre, body frame (kg m^2), symmetric
        positive definite.
    g : float
        Gravitational acceleration along world -z (m/s^2), >= 0.
    origins : ndarray, shape (m, 3)
        Muscle origins o_i on the base, world frame (m). FMI name ``o[i,k]``.
    insertions : ndarray, shape (m, 3)
        Muscle insertions p_i on the link, body frame (m). FMI name ``p[i,k]``.
    K, K_nl : float
        Series-elastic spring: ``f = K delta + K_nl delta^2`` for extension
        ``delta > 0`` (N/m, N/m^2); ``K_nl = 0`` is the linear default.
    r_s : float
        Spindle radius (m).
    N, eta_G : float
        Gear reduction (motor turns per spindle turn) and gear efficiency.
    R_A, c_M, J_m, V_max : float
        Armature resistance (ohm), motor constant (N m/A), rotor inertia
        (kg m^2), voltage limit (V).
    f_min : float
        Minimum muscle force of the force distribution (N).
    tau_s, tau_c, mu_v, omega_s, delta_s, omega_eps : float
        Stribeck joint friction (eq. 57 with sign, docs/model.md section 1): stiction
        and Coulomb torques (N m), viscous coefficient (N m s/rad), Stribeck
        velocity (rad/s), Stribeck exponent, regularisation velocity (rad/s).
    mu_c : float
        Coulomb tendon friction coefficient in [0, 1) (eq. 58).
    tendon_friction : {"loss", "coulomb"}
        The reading of eq. 58: ``"loss"`` (default), the link receives ``(1 - mu_c) f`` whatever
        the tendon does; ``"coulomb"``, friction opposes the tendon's sliding: the link receives
        ``f (1 + mu_c tanh(l_dot / l_dot_eps))`` (less while the muscle shortens, more while it
        lengthens, ``f`` at rest).
    l_dot_eps : float
        Regularisation speed (m/s) of the ``coulomb`` reading's sign, > 0.
    """

    m: float = _scalar(1.0, "kg", "link mass")
    c: np.ndarray = _array(lambda: np.array([0.0, 0.0, 0.15]), "m", "centre of mass in the body frame", "c")
    H: np.ndarray = _array(lambda: cylinder_inertia(1.0, 0.30, 0.05), "kg.m2", "link inertia about the joint centre, body frame", "H")
    g: float = _scalar(9.81, "m/s2", "gravitational acceleration along world -z", NON_NEGATIVE)
    origins: np.ndarray = _array(reference_origins, "m", "muscle origin on the base, world frame", "o")
    insertions: np.ndarray = _array(reference_insertions, "m", "muscle insertion on the link, body frame", "p")
    K: float = _scalar(5000.0, "N/m", "series spring stiffness")
    K_nl: float = _scalar(0.0, "N/m2", "quadratic series spring coefficient (0: linear spring)", NON_NEGATIVE)
    r_s: float = _scalar(0.006, "m", "spindle radius")
    N: float = _scalar(53.0, "1", "gear reduction (motor turns per spindle turn)")
    eta_G: float = _scalar(0.75, "1", "gear efficiency", Range(0.0, 1.0, low_closed=False))
    R_A: float = _scalar(2.32, "Ohm", "armature resistance")
    c_M: float = _scalar(0.0234, "N.m/A", "motor torque constant")
    J_m: float = _scalar(1.03e-6, "kg.m2", "motor rotor inertia")
    V_max: float = _scalar(24.0, "V", "motor voltage limit (symmetric saturation)")
    f_min: float = _scalar(5.0, "N", "minimum muscle force of the force distribution", NON_NEGATIVE)
    tau_s: float = _scalar(0.01, "N.m", "joint stiction torque", NON_NEGATIVE)
    tau_c: float = _scalar(0.008, "N.m", "joint Coulomb friction torque", NON_NEGATIVE)
    mu_v: float = _scalar(0.0, "N.m.s/rad", "joint viscous friction coefficient", NON_NEGATIVE)
    omega_s: float = _scalar(0.1, "rad/s", "Stribeck velocity")
    delta_s: float = _scalar(2.0, "1", "Stribeck exponent")
    omega_eps: float = _scalar(0.01, "rad/s", "friction sign regularisation velocity (tanh)")
    mu_c: float = _scalar(0.0, "1", "Coulomb tendon friction coefficient", Range(0.0, 1.0, high_closed=False))
    l_dot_eps: float = _scalar(0.005, "m/s", "tendon friction sign regularisation speed (tanh), the coulomb reading of eq. 58")
    tendon_friction: str = field(default="loss", metadata={"description": "reading of eq. 58: 'loss' (the link receives (1 - mu_c) f) or 'coulomb' (f (1 + mu_c tanh(l_dot / l_dot_eps)))"})

    def __post_init__(self) -> None:
        object.__setattr__(self, "tendon_friction", check_tendon_friction(self.tendon_friction))
        for f in dataclasses.fields(self):
            if "range" in f.metadata:
                value = check_range(f.name, getattr(self, f.name), f.metadata["range"], f.metadata["unit"])
                object.__setattr__(self, f.name, value)
        self._set_array("c", (3,))
        self._set_array("H", (3, 3))
        self._set_array("origins", (None, 3))
        self._set_array("insertions", (None, 3))
        if self.origins.shape != self.insertions.shape:
            raise ValueError(f"origins and insertions must have the same number of muscles, got {self.origins.shape[0]} and {self.insertions.shape[0]}")
        if self.origins.shape[0] < 1:
            raise ValueError("a rig needs at least one muscle, got 0 origins")
        if not np.allclose(self.H, self.H.T, rtol=1e-12, atol=1e-15):
            raise ValueError(f"H must be symmetric, got {self.H.tolist()}")
        eigenvalues = np.linalg.eigvalsh(self.H)
        if eigenvalues[0] <= 0.0:
            raise ValueError(f"H must be positive definite (eigenvalues > 0 kg.m2), got eigenvalues {eigenvalues.tolist()}")

    def _set_array(self, name: str, shape: tuple) -> None:
        value = np.array(getattr(self, name), dtype=float)
        if value.ndim != len(shape) or any(s is not None and s != n for s, n in zip(shape, value.shape)):
            expected = "x".join("m" if s is None else str(s) for s in shape)
            raise ValueError(f"{name} must have shape {expected}, got {value.shape}")
        if not np.all(np.isfinite(value)):
            raise ValueError(f"{name} must be finite, got {value.tolist()}")
        value.setflags(write=False)
        object.__setattr__(self, name, value)

    # -- construction ---------------------------------------------------------------------

    @classmethod
    def reference(cls, friction: str = "low", **overrides: Any) -> RigParameters:
        """The reference rig of docs/model.md section 2 at a friction preset (``"low"`` or ``"high"``)."""
        if friction not in FRICTION_PRESETS:
            raise ValueError(f"friction must be one of {sorted(FRICTION_PRESETS)}, got {friction!r}")
        return cls(**{**FRICTION_PRESETS[friction], **overrides})

    def replace(self, **changes: Any) -> RigParameters:
        """A copy with some fields changed, validated again."""
        unknown = set(changes) - {f.name for f in dataclasses.fields(self)}
        if unknown:
            raise ValueError(f"unknown rig parameter(s) {sorted(unknown)}; known: {sorted(self.scalar_names())}")
        return dataclasses.replace(self, **changes)

    @classmethod
    def scalar_names(cls) -> list[str]:
        """Names of the real scalar fields."""
        return [f.name for f in dataclasses.fields(cls) if "range" in f.metadata]

    @classmethod
    def field_info(cls) -> Mapping[str, Mapping[str, Any]]:
        """Unit, description, range and FMI name of every field, by field name."""
        return {f.name: dict(f.metadata) for f in dataclasses.fields(cls)}

    # -- derived quantities ------------------------------------------------------------------

    @property
    def n_muscles(self) -> int:
        return int(self.origins.shape[0])

    def max_stable_substep(self) -> float:
        """Largest RK4 substep (s) for which the regularised joint friction is stable.

        Near rest the friction is a damper of slope ``b = tau_s / omega_eps + mu_v``
        on the lightest axis ``I_min``; RK4 needs ``dt b / I_min < 2.78``
        (docs/model.md section 1).
        """
        b = self.tau_s / self.omega_eps + self.mu_v
        if b == 0.0:
            return math.inf
        return RK4_STABILITY_LIMIT * float(np.linalg.eigvalsh(self.H)[0]) / b

    def min_substeps(self, step: float) -> int:
        """Smallest number of RK4 substeps that keeps a communication step ``step`` (s) stable."""
        return math.floor(step / self.max_stable_substep()) + 1


#: Real-axis extent of the RK4 stability region, rounded down (exact: 2.785...).
RK4_STABILITY_LIMIT = 2.78


#: The readings of eq. 58 (FMU parameter ``tendon_friction``): 1 a constant loss, 2 Coulomb friction against the tendon's sliding.
TENDON_FRICTION = {"loss": 1, "coulomb": 2}


def check_tendon_friction(value) -> str:
    """``value`` as a reading's name (``"loss"``, ``"coulomb"``, or their codes 1, 2), or ``ValueError``."""
    names = {str(code): name for name, code in TENDON_FRICTION.items()}
    key = str(int(value)) if isinstance(value, (int, float)) and not isinstance(value, bool) and float(value).is_integer() else str(value)
    if key in TENDON_FRICTION:
        return key
    if key in names:
        return names[key]
    raise ValueError(f"tendon_friction must be 'loss' (1) or 'coulomb' (2), got {value!r}")


#: Muscle, motor, spring and tendon-friction parameters: one value per muscle on a rig (docs/model.md section 2).
MUSCLE_FIELDS = ("K", "K_nl", "r_s", "N", "eta_G", "R_A", "c_M", "J_m", "V_max", "f_min", "mu_c")
#: Joint-friction parameters: one value per degree of freedom on a rig (eq. 57).
JOINT_FRICTION_FIELDS = ("tau_s", "tau_c", "mu_v", "omega_s", "delta_s", "omega_eps")


_RIG_FIELDS = {f.name: f for f in dataclasses.fields(RigParameters)}


def _rig_default(name: str) -> float:
    """The default of the scalar :class:`RigParameters` field ``name``."""
    default = _RIG_FIELDS[name].default
    assert isinstance(default, (int, float)), name
    return float(default)


@dataclass(frozen=True)
class MuscleParameters(MotorDrive):
    """One muscle's drive: motor, gearhead, spindle, series spring and tendon friction (SI).

    The fields, units and allowed ranges are those of :class:`RigParameters` of the same
    names; the defaults are the reference rig's.
    """

    K: float = _rig_default("K")
    K_nl: float = _rig_default("K_nl")
    r_s: float = _rig_default("r_s")
    N: float = _rig_default("N")
    eta_G: float = _rig_default("eta_G")
    R_A: float = _rig_default("R_A")
    c_M: float = _rig_default("c_M")
    J_m: float = _rig_default("J_m")
    V_max: float = _rig_default("V_max")
    f_min: float = _rig_default("f_min")
    mu_c: float = _rig_default("mu_c")

    def __post_init__(self) -> None:
        info = RigParameters.field_info()
        for name in MUSCLE_FIELDS:
            object.__setattr__(self, name, check_range(name, getattr(self, name), info[name]["range"], info[name]["unit"]))

    @classmethod
    def of(cls, params: RigParameters) -> MuscleParameters:
        """The muscle fields of a :class:`RigParameters` (every muscle of that rig)."""
        return cls(**{name: getattr(params, name) for name in MUSCLE_FIELDS})

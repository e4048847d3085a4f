"""Input and output declarations shared by the controller FMUs (docs/model.md section 4), for the FMU's rig."""

from __future__ import annotations

from .slave import Variable
from .tables import signal_variables

__all__ = ["apply_failure", "check_failure", "check_muscle_index", "failure_variables", "muscle_index", "plant_feedback", "reference_inputs"]


def plant_feedback(rig, with_forces: bool) -> list[Variable]:
    """Inputs from the plant: the measured pose, velocity (and muscle forces)."""
    table = signal_variables(rig, "alpha", "pose", "input", "1", "measured pose", rig.home)
    table += signal_variables(rig, "omega", "dof", "input", "rad/s", "measured velocity (ball: body-frame angular velocity)")
    if with_forces:
        table += signal_variables(rig, "f", "muscle", "input", "N", "measured force")
    return table


def reference_inputs(rig) -> list[Variable]:
    """Inputs from the reference trajectory."""
    table = signal_variables(rig, "alpha_d", "pose", "input", "1", "desired pose", rig.home)
    table += signal_variables(rig, "omega_d", "dof", "input", "rad/s", "desired velocity (ball: body-frame angular velocity)")
    table += signal_variables(rig, "omega_dot_d", "dof", "input", "rad/s2", "desired acceleration")
    return table


def muscle_index() -> Variable:
    """The Integer parameter ``muscle`` of a per-muscle FMU (docs/model.md section 4)."""
    return Variable("muscle", "parameter", "1", "1-based index of the muscle this controller drives", 1, integer=True)


def check_muscle_index(slave, n_muscles: int) -> int:
    """The slave's ``muscle`` parameter (1-based), or ``ValueError`` unless it is in [1, n_muscles]."""
    muscle = int(slave.value("muscle"))
    if not 1 <= muscle <= n_muscles:
        raise ValueError(f"muscle must be an integer in [1, {n_muscles}], got {muscle}")
    return muscle


def failure_variables() -> list[Variable]:
    """Parameters telling a central controller which muscle fails when (the plant's names)."""
    return [
        Variable("fail_muscle", "parameter", "1", "muscle known to fail (1-based; 0: none); from fail_time on it gets no force", 0, integer=True),
        Variable("fail_time", "parameter", "s", "time from which fail_muscle is excluded from the force distribution", 0.0),
    ]


def check_failure(slave, n_muscles: int) -> None:
    """Raise ``ValueError`` unless ``fail_muscle`` is in [0, n_muscles] and ``fail_time`` is finite and >= 0."""
    muscle = int(slave.value("fail_muscle"))
    if not 0 <= muscle <= n_muscles:
        raise ValueError(f"fail_muscle must be an integer in [0, {n_muscles}] (0: none), got {muscle}")
    t = slave.value("fail_time")
    if not (t >= 0.0 and t < float("inf")):
        raise ValueError(f"fail_time must be a finite number >= 0 s, got {t!r}")


def apply_failure(slave, law, t: float) -> None:
    """Exclude the failed muscle from ``law``'s force distribution once ``t`` reaches ``fail_time``."""
    muscle = int(slave.value("fail_muscle"))
    if muscle > 0 and t >= slave.value("fail_time") - 1e-12:
        law.disabled[muscle - 1] = True

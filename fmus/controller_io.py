"""Input and output declarations shared by the controller FMUs (SPEC section 4)."""

from __future__ import annotations

from plant import RigParameters

from .slave import Variable, array_variables

__all__ = ["plant_feedback", "reference_inputs", "muscle_index", "check_muscle_index", "failure_variables", "apply_failure", "M"]

#: Number of muscles of the rig the FMUs are built for.
M = RigParameters().n_muscles


def plant_feedback(with_forces: bool) -> list[Variable]:
    """Inputs from the plant: orientation, body rate (and muscle forces)."""
    table = array_variables("alpha", 4, "input", "1", "measured link orientation quaternion [eta, ex, ey, ez], component {i}", [1.0, 0.0, 0.0, 0.0])
    table += array_variables("omega", 3, "input", "rad/s", "measured body-frame angular velocity, axis {i}")
    if with_forces:
        table += array_variables("f", M, "input", "N", "measured force of muscle {i}")
    return table


def reference_inputs() -> list[Variable]:
    """Inputs from the reference trajectory."""
    table = array_variables("alpha_d", 4, "input", "1", "desired orientation quaternion [eta, ex, ey, ez], component {i}", [1.0, 0.0, 0.0, 0.0])
    table += array_variables("omega_d", 3, "input", "rad/s", "desired body-frame angular velocity, axis {i}")
    table += array_variables("omega_dot_d", 3, "input", "rad/s2", "desired body-frame angular acceleration, axis {i}")
    return table


def muscle_index() -> Variable:
    """The Integer parameter ``muscle`` of a per-muscle FMU (SPEC section 4)."""
    return Variable("muscle", "parameter", "1", "1-based index of the muscle this controller drives", 1, integer=True)


def check_muscle_index(slave) -> None:
    """Raise ``ValueError`` unless the slave's ``muscle`` parameter is >= 1."""
    if slave.value("muscle") < 1:
        raise ValueError(f"muscle must be an integer >= 1, got {int(slave.value('muscle'))}")


def failure_variables() -> list[Variable]:
    """Parameters telling a central controller which muscle fails when (the plant's names)."""
    return [
        Variable("fail_muscle", "parameter", "1", "muscle known to fail (1-based; 0: none); from fail_time on it gets no force", 0, integer=True),
        Variable("fail_time", "parameter", "s", "time from which fail_muscle is excluded from the force distribution", 0.0),
    ]


def apply_failure(slave, law, t: float) -> None:
    """Exclude the failed muscle from ``law``'s force distribution once ``t`` reaches ``fail_time``."""
    muscle = int(slave.value("fail_muscle"))
    if muscle > 0 and t >= slave.value("fail_time") - 1e-12:
        law.disabled[muscle - 1] = True

"""Musculoskeletal plant: a rigid link on a spherical joint driven by series-elastic muscles.

Plain numpy/scipy (plus an optional numba kernel); no FMI. See SPEC section 1.
"""

from .dynamics import PlantState, muscle_forces, rk4_step, state_derivative, total_energy
from .friction import joint_friction, tendon_transmission
from .muscles import muscle_jacobian, muscle_lengths, spindle_acceleration, spring_extension, spring_force
from .parameters import FRICTION_PRESETS, RigParameters
from .simulator import Plant
from .skeleton import Skeleton, SphericalJoint
from .statics import minimum_norm_forces, static_pretension

__all__ = [
    "FRICTION_PRESETS",
    "Plant",
    "PlantState",
    "RigParameters",
    "Skeleton",
    "SphericalJoint",
    "joint_friction",
    "minimum_norm_forces",
    "muscle_forces",
    "muscle_jacobian",
    "muscle_lengths",
    "rk4_step",
    "spindle_acceleration",
    "spring_extension",
    "spring_force",
    "state_derivative",
    "static_pretension",
    "tendon_transmission",
    "total_energy",
]

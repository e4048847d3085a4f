"""Musculoskeletal plant for any rig: a skeleton of ball and hinge joints (MuJoCo) driven by
series-elastic muscles (spatial tendons), with DC motors, gearheads, spindles and friction.

Plain numpy/scipy/MuJoCo plus one C kernel (``plant/native``, compiled on first use); no FMI. See docs/model.md section 1. A rig is an MJCF
file (:func:`load_rig`); the paper's test bench is the shipped rig ``"paper"``, and
:mod:`plant.dynamics` keeps its analytic model as the test oracle.
"""

from .dynamics import PlantState, muscle_forces, rk4_step, state_derivative, total_energy
from .friction import joint_friction, tendon_transmission
from .mjcf_import import ImportReport, import_mjcf
from .mjskeleton import MuJoCoSkeleton, SkeletonTerms
from .muscles import muscle_jacobian, muscle_lengths, spindle_acceleration, spring_extension, spring_force
from .parameters import FRICTION_PRESETS, JOINT_FRICTION_FIELDS, MUSCLE_FIELDS, MuscleParameters, RigParameters
from .rig import RIGS, Joint, Rig, RigFileError, load_rig
from .simulator import Plant, PlantDiverged
from .skeleton import Skeleton, SphericalJoint
from .statics import minimum_norm_forces, rig_pretension, static_pretension

__all__ = [
    "FRICTION_PRESETS",
    "JOINT_FRICTION_FIELDS",
    "MUSCLE_FIELDS",
    "RIGS",
    "ImportReport",
    "Joint",
    "MuJoCoSkeleton",
    "MuscleParameters",
    "Plant",
    "PlantDiverged",
    "PlantState",
    "Rig",
    "RigFileError",
    "RigParameters",
    "Skeleton",
    "SkeletonTerms",
    "SphericalJoint",
    "import_mjcf",
    "joint_friction",
    "load_rig",
    "minimum_norm_forces",
    "muscle_forces",
    "muscle_jacobian",
    "muscle_lengths",
    "rig_pretension",
    "rk4_step",
    "spindle_acceleration",
    "spring_extension",
    "spring_force",
    "state_derivative",
    "static_pretension",
    "tendon_transmission",
    "total_energy",
]

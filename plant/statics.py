"""Static force distribution (eq. 14) and the plant's initial pretension."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from .friction import tendon_transmission
from .muscles import muscle_jacobian
from .parameters import RigParameters
from .skeleton import SphericalJoint

__all__ = ["HOLDING_SHARE", "Shortfall", "check_pose_holdable", "drive_force_limit", "holding_forces", "minimum_norm_forces", "rig_pretension", "static_pretension", "torque_shortfall"]

#: Share of a drive's voltage limit that holding a pose at rest may take: the rest is the controllers'
#: headroom for motion, friction and disturbances (docs/rigs.md, "Any robot: rigs in MJCF": "Feasible before it runs").
HOLDING_SHARE = 0.5


def minimum_norm_forces(L: np.ndarray, tau: np.ndarray, f_min) -> np.ndarray | None:
    """Solve eq. 14: ``min |f|^2`` s.t. ``-L^T f = tau``, ``f >= f_min``, with the kernel's solver.

    The one eq. 14 solver of the project (``msk_least_norm_forces`` of ``plant/native/msk_plant.c``),
    the code the central laws and the native FMUs run; the tests check it against quadprog.

    Parameters
    ----------
    L : ndarray, shape (m, n)
        Muscle Jacobian (m/rad).
    tau : ndarray, shape (n,)
        Joint torque to produce (N m).
    f_min : float or ndarray (m,)
        Lower bound on every force, or on each (N).

    Returns
    -------
    ndarray of shape (m,) or None
        The forces (N), or ``None`` when the problem is infeasible.
    """
    from .compiled import least_norm_forces

    return least_norm_forces(L, tau, f_min)


def static_pretension(skeleton: SphericalJoint, alpha: np.ndarray, params: RigParameters) -> np.ndarray:
    """Muscle forces ``f_0`` (N) that hold the paper rig's link at rest at pose ``alpha`` (the analytic oracle; any rig: :func:`rig_pretension`).

    The minimum-norm solution of eq. 14 for the gravity torque, with the tendon
    loss of eq. 58: ``-L^T (1 - mu_c) f_0 = tau_G``, ``f_0 >= f_min``.

    Raises
    ------
    ValueError
        When no forces above ``f_min`` can hold the pose.
    """
    L = muscle_jacobian(skeleton, alpha, params)
    tau = skeleton.gravity_torque(alpha)
    transmission = float(tendon_transmission(1.0, params))  # at rest: 1 - mu_c (loss) or 1 (coulomb)
    f_link = minimum_norm_forces(L, tau, transmission * params.f_min)
    if f_link is None:
        raise ValueError(f"no muscle forces >= f_min = {params.f_min} N hold the link at pose alpha = {np.round(alpha, 6).tolist()}; the muscles cannot balance gravity there")
    return f_link / transmission


def rig_pretension(rig, pose) -> np.ndarray:
    """Muscle forces ``f_0`` (N) that hold a :class:`~plant.rig.Rig` at rest at ``pose``.

    The minimum-norm solution of eq. 14 for the gravity torque with each muscle's tendon loss
    (eq. 58): ``-L^T ((1 - mu_c) f_0) = tau_G``, ``f_0 >= f_min``; under the coulomb reading
    there is no friction at rest, ``-L^T f_0 = tau_G``. The kernel's solver (:func:`minimum_norm_forces`),
    as the native Plant FMU's: one pretension.

    Raises
    ------
    ValueError
        Naming the pose and the joint torques it needs, when no admissible forces hold it.
    """
    from .mjskeleton import MuJoCoSkeleton

    skeleton = MuJoCoSkeleton(rig)
    terms = skeleton.terms(pose)
    # the loss reading: f_link = (1 - mu_c) f, also at rest; the coulomb reading: no friction at rest
    transmission = 1.0 - rig.muscle["mu_c"] if rig.tendon_friction == "loss" else np.ones(rig.n_muscles)
    # -L^T f_link = tau_G, f_link >= transmission f_min
    f_link = minimum_norm_forces(terms.L, terms.tau_G, transmission * rig.muscle["f_min"])
    if f_link is None:
        torques = ", ".join(f"{n} {t:.4g}" for n, t in zip(rig.dof_names, terms.tau_G))
        raise ValueError(
            f"the muscles cannot hold the pose {np.round(np.asarray(pose, dtype=float), 6).tolist()}: it needs the joint torques "
            f"[{torques}] N m against gravity, and no muscle forces >= f_min produce them (check the muscle paths' moment arms)"
        )
    return f_link / transmission


def check_pose_holdable(rig, pose) -> None:
    """Raise ``ValueError`` (naming the pose and its torques) if the muscles cannot hold ``pose`` at rest."""
    rig_pretension(rig, pose)


def drive_force_limit(rig) -> np.ndarray:
    """Per muscle, the largest force (N) its drive holds at rest on :data:`HOLDING_SHARE` of its voltage limit.

    From eq. 4 at rest, ``v = R_A r_s f / (N eta_G c_M)``: ``f_max = HOLDING_SHARE V_max N eta_G c_M / (R_A r_s)``.
    """
    return HOLDING_SHARE * rig.muscle["V_max"] / rig.drive.holding_voltage(np.ones(rig.n_muscles))


def _link_bounds(rig) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Transmission of eq. 58 at rest and the bounds on the force reaching the link (N)."""
    transmission = 1.0 - rig.muscle["mu_c"] if rig.tendon_friction == "loss" else np.ones(rig.n_muscles)
    return transmission, transmission * rig.muscle["f_min"], transmission * drive_force_limit(rig)


def holding_forces(rig, L: np.ndarray, tau: np.ndarray) -> np.ndarray | None:
    """Muscle forces (N) of least norm that make the joint torque ``tau`` (N m) through ``L`` within the drives'
    limits (``f_min <= f <= f_max`` of :func:`drive_force_limit`, eq. 58's loss included), or None."""
    transmission, low, high = _link_bounds(rig)
    f_link = minimum_norm_forces_bounded(L, tau, low, high)
    return None if f_link is None else f_link / transmission


def minimum_norm_forces_bounded(L: np.ndarray, tau: np.ndarray, f_min, f_max) -> np.ndarray | None:
    """Eq. 14 with upper bounds too: ``min |f|^2`` s.t. ``-L^T f = tau``, ``f_min <= f <= f_max`` (N; the kernel's
    solver, as :func:`minimum_norm_forces`); None when infeasible."""
    from .compiled import least_norm_forces

    return least_norm_forces(L, tau, f_min, f_max)


class Shortfall(NamedTuple):
    """Why no admissible forces make a torque: the closest forces (N), the torque they miss (N m, per dof),
    and the muscles held at their upper and lower bounds (indices)."""

    forces: np.ndarray
    missing: np.ndarray
    at_max: tuple[int, ...]
    at_min: tuple[int, ...]


def torque_shortfall(rig, L: np.ndarray, tau: np.ndarray) -> Shortfall:
    """The bounded least-squares forces closest to making ``tau`` (scipy's ``lsq_linear``), for a diagnosis."""
    from scipy.optimize import lsq_linear

    transmission, low, high = _link_bounds(rig)
    solution = lsq_linear(-L.T, np.asarray(tau, dtype=float), bounds=(low, high), method="bvls")
    f_link = solution.x
    missing = np.asarray(tau, dtype=float) + L.T @ f_link
    tol = 1e-6 * np.maximum(high, 1.0)
    return Shortfall(f_link / transmission, missing, tuple(np.flatnonzero(f_link >= high - tol)), tuple(np.flatnonzero(f_link <= low + tol)))

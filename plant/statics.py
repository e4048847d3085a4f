"""Static force distribution (eq. 14) and the plant's initial pretension."""

from __future__ import annotations

import numpy as np
import quadprog

from .friction import tendon_transmission
from .muscles import muscle_jacobian
from .parameters import RigParameters
from .skeleton import SphericalJoint

__all__ = ["minimum_norm_forces", "static_pretension", "rig_pretension", "check_pose_holdable"]


def _quadprog(L: np.ndarray, tau: np.ndarray, f_min: float) -> np.ndarray | None:
    """Eq. 14 with quadprog itself: ``min 1/2 f^T f`` s.t. ``C^T f >= b``, the first n (torques) as equalities.

    Skips qpsolvers' conversions and checks (~30 us a call here); the tests
    check it against qpsolvers' daqp.
    """
    m, n = L.shape
    C = np.empty((m, n + m))
    C[:, :n] = -L
    C[:, n:] = np.eye(m)
    b = np.empty(n + m)
    b[:n] = tau
    b[n:] = f_min  # a number, or one bound per muscle
    try:
        return quadprog.solve_qp(np.eye(m), np.zeros(m), C, b, n)[0]
    except ValueError:  # "constraints are inconsistent, no solution"
        return None


def minimum_norm_forces(L: np.ndarray, tau: np.ndarray, f_min, solver: str = "quadprog") -> np.ndarray | None:
    """Solve eq. 14: ``min |f|^2`` s.t. ``-L^T f = tau``, ``f >= f_min``.

    Parameters
    ----------
    L : ndarray, shape (m, n)
        Muscle Jacobian (m/rad).
    tau : ndarray, shape (n,)
        Joint torque to produce (N m).
    f_min : float or ndarray (m,)
        Lower bound on every force, or on each (N).
    solver : str
        A :mod:`qpsolvers` solver name.

    Returns
    -------
    ndarray of shape (m,) or None
        The forces (N), or ``None`` when the problem is infeasible.
    """
    if solver == "quadprog":
        return _quadprog(L, np.asarray(tau, dtype=float), f_min)
    import qpsolvers  # only for other solvers: it imports scipy.sparse (~0.2 s)

    m = L.shape[0]
    return qpsolvers.solve_qp(
        P=np.eye(m),
        q=np.zeros(m),
        A=-L.T,
        b=np.asarray(tau, dtype=float),
        lb=np.broadcast_to(np.asarray(f_min, dtype=float), (m,)).copy(),
        solver=solver,
    )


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
        raise ValueError(
            f"no muscle forces >= f_min = {params.f_min} N hold the link at pose alpha = {np.round(alpha, 6).tolist()}; "
            "the muscles cannot balance gravity there"
        )
    return f_link / transmission


def rig_pretension(rig, pose) -> np.ndarray:
    """Muscle forces ``f_0`` (N) that hold a :class:`~plant.rig.Rig` at rest at ``pose``.

    The minimum-norm solution of eq. 14 for the gravity torque with each muscle's tendon loss
    (eq. 58): ``-L^T ((1 - mu_c) f_0) = tau_G``, ``f_0 >= f_min``; under the coulomb reading
    there is no friction at rest, ``-L^T f_0 = tau_G``.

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

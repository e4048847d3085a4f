"""Static force distribution (eq. 14) and the plant's initial pretension."""

from __future__ import annotations

import numpy as np
import quadprog

from .friction import tendon_transmission
from .muscles import muscle_jacobian
from .parameters import RigParameters
from .skeleton import Skeleton

__all__ = ["minimum_norm_forces", "static_pretension"]


def _quadprog(L: np.ndarray, tau: np.ndarray, f_min: float) -> np.ndarray | None:
    """Eq. 14 with quadprog itself: ``min 1/2 f^T f`` s.t. ``C^T f >= b``, the first three as equalities.

    Skips qpsolvers' conversions and checks (~30 us a call here); the tests
    check it against qpsolvers' daqp.
    """
    m, n = L.shape
    C = np.empty((m, n + m))
    C[:, :n] = -L
    C[:, n:] = np.eye(m)
    b = np.empty(n + m)
    b[:n] = tau
    b[n:] = f_min
    try:
        return quadprog.solve_qp(np.eye(m), np.zeros(m), C, b, n)[0]
    except ValueError:  # "constraints are inconsistent, no solution"
        return None


def minimum_norm_forces(L: np.ndarray, tau: np.ndarray, f_min: float, solver: str = "quadprog") -> np.ndarray | None:
    """Solve eq. 14: ``min |f|^2`` s.t. ``-L^T f = tau``, ``f >= f_min``.

    Parameters
    ----------
    L : ndarray, shape (m, n)
        Muscle Jacobian (m/rad).
    tau : ndarray, shape (n,)
        Joint torque to produce (N m).
    f_min : float
        Lower bound on every force (N).
    solver : str
        A :mod:`qpsolvers` solver name.

    Returns
    -------
    ndarray of shape (m,) or None
        The forces (N), or ``None`` when the problem is infeasible.
    """
    if solver == "quadprog":
        return _quadprog(L, np.asarray(tau, dtype=float), float(f_min))
    import qpsolvers  # only for other solvers: it imports scipy.sparse (~0.2 s)

    m = L.shape[0]
    return qpsolvers.solve_qp(
        P=np.eye(m),
        q=np.zeros(m),
        A=-L.T,
        b=np.asarray(tau, dtype=float),
        lb=np.full(m, float(f_min)),
        solver=solver,
    )


def static_pretension(skeleton: Skeleton, alpha: np.ndarray, params: RigParameters) -> np.ndarray:
    """Muscle forces ``f_0`` (N) that hold the link at rest at pose ``alpha``.

    The minimum-norm solution of eq. 14 for the gravity torque, with the tendon
    loss of eq. 58: ``-L^T (1 - mu_c) f_0 = tau_G``, ``f_0 >= f_min``.

    Raises
    ------
    ValueError
        When no forces above ``f_min`` can hold the pose.
    """
    L = muscle_jacobian(skeleton, alpha, params)
    tau = skeleton.gravity_torque(alpha)
    f_link = minimum_norm_forces(L, tau, float(tendon_transmission(params.f_min, params)))
    if f_link is None:
        raise ValueError(
            f"no muscle forces >= f_min = {params.f_min} N hold the link at pose alpha = {np.round(alpha, 6).tolist()}; "
            "the muscles cannot balance gravity there"
        )
    return f_link / (1.0 - params.mu_c)

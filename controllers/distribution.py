"""Force distribution (eq. 14) with a relaxed fallback that never raises mid-run."""

from __future__ import annotations

import numpy as np

from plant.statics import minimum_norm_forces

__all__ = ["ForceDistribution"]


class ForceDistribution:
    """``min |f|^2`` s.t. ``-L^T f = tau``, ``f >= f_min`` (eq. 14), solved with qpsolvers.

    When no admissible forces produce ``tau`` exactly (muscles only pull), the
    relaxed problem ``min |L^T f + tau|^2 + eps |f|^2`` s.t. ``f >= f_min`` is
    solved instead: the closest torque the muscles can make. Every use of the
    fallback is counted in :attr:`fallbacks`.

    Parameters
    ----------
    f_min : float or array_like (m,)
        Lower force bound (N), for every muscle or per muscle.
    solver : str
        qpsolvers solver name; the reference is ``"quadprog"``.
    """

    #: Regularisation of the relaxed problem, relative to ``|L|^2``: picks the smallest forces among equal torque errors.
    RELAXATION = 1e-6

    def __init__(self, f_min: float | np.ndarray, solver: str = "quadprog") -> None:
        self.f_min: np.ndarray | float = np.array(f_min, dtype=float) if np.ndim(f_min) else float(f_min)
        self.solver = solver
        self.fallbacks = 0

    def __call__(self, L: np.ndarray, tau: np.ndarray, disabled: np.ndarray | None = None) -> np.ndarray:
        """Forces (N) for Jacobian ``L`` (m x n) and torque ``tau`` (N m); always finite.

        Muscles marked in ``disabled`` (a failed tendon) get 0 N and produce no torque.
        """
        if not (np.all(np.isfinite(L)) and np.all(np.isfinite(tau))):
            raise ValueError("force distribution got a non-finite muscle Jacobian or torque")
        f_min = self.f_min
        if disabled is not None and disabled.any():
            keep = ~disabled
            f = np.zeros(L.shape[0])
            f[keep] = self._solve(L[keep], tau, f_min[keep] if isinstance(f_min, np.ndarray) else f_min)
            return f
        return self._solve(L, tau, f_min)

    def _solve(self, L: np.ndarray, tau: np.ndarray, f_min) -> np.ndarray:
        try:
            f = minimum_norm_forces(L, tau, f_min, self.solver)
        except ValueError:  # some solvers raise on inconsistent constraints instead of returning None
            f = None
        if f is not None and np.all(np.isfinite(f)):
            return f
        self.fallbacks += 1
        return self.relaxed(L, tau, f_min)

    def relaxed(self, L: np.ndarray, tau: np.ndarray, f_min=None) -> np.ndarray:
        """Least-squares torque error subject to ``f >= f_min`` (never infeasible)."""
        import qpsolvers

        m = L.shape[0]
        lower = np.broadcast_to(np.asarray(self.f_min if f_min is None else f_min, dtype=float), (m,)).copy()
        eps = self.RELAXATION * max(float(np.sum(L * L)), 1e-12)
        f = qpsolvers.solve_qp(P=L @ L.T + eps * np.eye(m), q=L @ tau, lb=lower, solver=self.solver)
        if f is None or not np.all(np.isfinite(f)):
            return lower
        return f

"""Force distribution (eq. 14) with a relaxed fallback that never raises mid-run: the compiled code the central laws run."""

from __future__ import annotations

import numpy as np

__all__ = ["ForceDistribution"]


class ForceDistribution:
    """``min |f|^2`` s.t. ``-L^T f = tau``, ``f >= f_min`` (eq. 14).

    When no admissible forces produce ``tau`` exactly (muscles only pull), the relaxed problem
    ``min |L^T f + tau|^2 + eps |f|^2`` s.t. ``f >= f_min``, ``eps = 1e-6 max(|L|_F^2, 1e-12)``, is
    solved instead: the closest torque the muscles can make, the smallest forces among equal
    errors. Every use of the fallback is counted in :attr:`fallbacks`.

    Both are ``msk_force_distribution`` of ``controllers/native/msk_central.c``, the code the central
    laws and their native FMUs run: the plant kernel's eq. 14 solver and an active-set method for the
    relaxed problem. Each call starts from the last call's active set (:attr:`active_set`, which forces
    sit on their bound), a warm start that settles in one or two solves of ``n x n`` where the
    problem changed little, and falls back to the cold solve (Goldfarb and Idnani's dual active-set
    method) where it does not: the same forces to the solver's rounding. :meth:`reset` forgets it.
    The tests check both against quadprog and daqp.

    Parameters
    ----------
    f_min : float or array_like (m,)
        Lower force bound (N), for every muscle or per muscle.
    """

    def __init__(self, f_min: float | np.ndarray) -> None:
        from .compiled import central_library

        self.f_min: np.ndarray | float = np.array(f_min, dtype=float) if np.ndim(f_min) else float(f_min)
        self.fallbacks = 0
        #: The last call's active set (``msk_central.h``; empty: none, the next call starts cold).
        self.active_set = np.zeros(0, dtype=np.uint8)
        self._call = central_library().msk_force_distribution
        self._size = central_library().msk_force_distribution_work_size

    def reset(self) -> None:
        """Forget the last active set: the next call starts cold, as the first did."""
        self.active_set = np.zeros(0, dtype=np.uint8)

    def __call__(self, L: np.ndarray, tau: np.ndarray, disabled: np.ndarray | None = None) -> np.ndarray:
        """Forces (N) for Jacobian ``L`` (m x n) and torque ``tau`` (N m); always finite.

        Muscles marked in ``disabled`` (a failed tendon) get 0 N and produce no torque.
        """
        L = np.ascontiguousarray(L, dtype=float)
        m, n = L.shape
        tau = np.ascontiguousarray(tau, dtype=float)
        f_min = np.ascontiguousarray(np.broadcast_to(np.asarray(self.f_min, dtype=float), (m,)))
        mask = None if disabled is None else np.ascontiguousarray(disabled, dtype=np.uint8)
        if self.active_set.shape != (m,):  # another number of muscles: a cold start
            self.active_set = np.zeros(m, dtype=np.uint8)
        f, work = np.zeros(m), np.zeros(self._size(m, n))
        status = self._call(m, n, L.ctypes.data, tau.ctypes.data, f_min.ctypes.data, None if mask is None else mask.ctypes.data, self.active_set.ctypes.data, f.ctypes.data, work.ctypes.data)
        if status < 0:
            raise ValueError("force distribution got a non-finite muscle Jacobian or torque")
        self.fallbacks += status
        return f

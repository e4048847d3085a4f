"""Eq. 14 by quadprog: the reference the kernel's solver is tested against (quadprog, GPL-2.0-or-later, is in the
test extra only; nothing at run time needs it)."""

from __future__ import annotations

import numpy as np
import quadprog


def quadprog_forces(L: np.ndarray, tau: np.ndarray, lo, hi=None) -> np.ndarray | None:
    """``min 1/2 |f|^2`` s.t. ``-L^T f = tau``, ``lo <= f <= hi`` (N; ``hi`` None: no upper bounds) by quadprog's
    ``C^T f >= b`` with the n torques as equalities; None when quadprog finds the constraints inconsistent."""
    m, n = L.shape
    rows = n + m if hi is None else n + 2 * m
    C = np.empty((m, rows))
    C[:, :n] = -L
    C[:, n : n + m] = np.eye(m)
    b = np.empty(rows)
    b[:n] = tau
    b[n : n + m] = lo  # a number, or one bound per muscle
    if hi is not None:
        C[:, n + m :] = -np.eye(m)
        b[n + m :] = -np.asarray(hi, dtype=float)
    try:
        return quadprog.solve_qp(np.eye(m), np.zeros(m), C, b, n)[0]
    except ValueError:  # "constraints are inconsistent, no solution"
        return None

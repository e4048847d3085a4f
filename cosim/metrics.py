"""Metrics of a closed-loop run (SPEC section 5), sampled at the recording rate (200 Hz)."""

from __future__ import annotations

import numpy as np

__all__ = ["error_rotation_vectors", "tracking_metrics", "StreamingMetrics", "METRIC_UNITS"]

#: Units of every metric, as written into metrics.json's companion text.
METRIC_UNITS = {
    "mean_error": "rad",
    "rms_error": "rad",
    "max_error": "rad",
    "mean_velocity_error": "rad/s",
    "mean_effort": "V",
    "max_effort": "V",
    "voltage_noise": "V",
}


def error_rotation_vectors(alpha: np.ndarray, alpha_d: np.ndarray) -> np.ndarray:
    """Body-frame rotation vectors (rad) from actual to desired orientation, shape (n, 3).

    ``log(alpha^-1 ⊗ alpha_d)``, sign chosen so that the angle is at most pi; their
    norms are the angle errors ``e(t) = 2 atan2(|vec q_e|, |eta_e|)``.
    """
    a, d = np.asarray(alpha, dtype=float), np.asarray(alpha_d, dtype=float)
    a0, av = a[:, :1], a[:, 1:]
    d0, dv = d[:, :1], d[:, 1:]
    eta = a0 * d0 + np.sum(av * dv, axis=1, keepdims=True)  # conj(a) ⊗ d
    vec = a0 * dv - d0 * av - np.cross(av, dv)
    vec = np.where(eta < 0.0, -vec, vec)
    s = np.linalg.norm(vec, axis=1, keepdims=True)
    angle = 2.0 * np.arctan2(s, np.abs(eta))
    return np.divide(angle * vec, s, out=np.zeros_like(vec), where=s > 0.0)


def tracking_metrics(alpha, omega, alpha_d, omega_d, v) -> dict[str, float]:
    """Position error ``e = 2 atan2(|vec q_e|, |eta_e|)`` (mean, RMS, max, rad), mean velocity error
    ``|omega - omega_d|`` (rad/s) and control effort (mean and max ``|v|`` over muscles and samples, V).
    """
    e = np.linalg.norm(error_rotation_vectors(alpha, alpha_d), axis=1)
    v = np.abs(np.asarray(v))
    return {
        "mean_error": float(np.mean(e)),
        "rms_error": float(np.sqrt(np.mean(e * e))),
        "max_error": float(np.max(e)),
        "mean_velocity_error": float(np.mean(np.linalg.norm(np.asarray(omega) - np.asarray(omega_d), axis=1))),
        "mean_effort": float(np.mean(v)),
        "max_effort": float(np.max(v)),
    }


class StreamingMetrics:
    """:func:`tracking_metrics` folded over chunks of samples, in constant memory."""

    def __init__(self) -> None:
        self.n = 0
        self.n_v = 0
        self.sum_e = self.sum_e2 = self.max_e = 0.0
        self.sum_w = 0.0
        self.sum_v = self.max_v = 0.0

    def update(self, alpha, omega, alpha_d, omega_d, v) -> None:
        e = np.linalg.norm(error_rotation_vectors(alpha, alpha_d), axis=1)
        w = np.linalg.norm(np.asarray(omega) - np.asarray(omega_d), axis=1)
        v = np.abs(np.asarray(v))
        self.n += len(e)
        self.n_v += v.size
        self.sum_e += float(e.sum())
        self.sum_e2 += float((e * e).sum())
        self.max_e = max(self.max_e, float(e.max()))
        self.sum_w += float(w.sum())
        self.sum_v += float(v.sum())
        self.max_v = max(self.max_v, float(v.max()))

    def result(self) -> dict[str, float]:
        return {
            "mean_error": self.sum_e / self.n,
            "rms_error": float(np.sqrt(self.sum_e2 / self.n)),
            "max_error": self.max_e,
            "mean_velocity_error": self.sum_w / self.n,
            "mean_effort": self.sum_v / self.n_v,
            "max_effort": self.max_v,
        }

"""Metrics of a closed-loop run (docs/model.md section 5), sampled at the recording rate (200 Hz), for any rig.

Per sample the position error is ``e = sqrt(sum_j e_j^2)`` over the joints (a ball joint's
rotation angle between actual and desired, a hinge's ``|q - q_d|``); on the paper rig (one ball
joint) it is the rotation angle of docs/model.md section 5. ``joints`` are the rig's
:class:`~plant.rig.Joint` rows; ``None`` means one ball joint (the paper rig).
"""

from __future__ import annotations

import numpy as np

from controllers.divergence import SATURATION_HELD, Divergence

__all__ = [
    "METRIC_UNITS",
    "PAPER_JOINTS",
    "SATURATION_HELD",
    "STILL_REFERENCE",
    "STILL_WINDOW",
    "Divergence",
    "StreamingMetrics",
    "error_rotation_vectors",
    "error_vectors",
    "joint_errors",
    "reference_excursion",
    "still_reference",
    "tracking_metrics",
]

#: Units of every metric, as written into metrics.json's companion text.
METRIC_UNITS = {
    "mean_error": "rad",
    "rms_error": "rad",
    "max_error": "rad",
    "mean_velocity_error": "rad/s",
    "mean_effort": "V",
    "max_effort": "V",
    "voltage_noise": "V",
    "diverged_at": "s",
    "saturated_fraction": "1",
    "reference_excursion": "rad",
}
#: A reference whose pose never gets this far (rad) from where it starts does not move: its run tests no
#: tracking, and its metrics say so (``reference_still``) instead of standing for a tracking error.
STILL_REFERENCE = 1e-3
#: A reference is judged still over at least this much of a run (s): a shorter run (a smoke test) cannot tell a
#: reference that stands from one that starts slowly.
STILL_WINDOW = 1.0


def still_reference(excursion: float, duration: float | None) -> bool:
    """Whether a run of ``duration`` (s; None: unknown) whose reference got ``excursion`` (rad) from its start tested no tracking."""
    return duration is not None and duration >= STILL_WINDOW and excursion < STILL_REFERENCE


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


def _paper_joints():
    from plant.rig import Joint

    return (Joint("shoulder", "ball", 0, 0, "link"),)


#: The paper rig's one ball joint.
PAPER_JOINTS = _paper_joints()


def error_vectors(alpha, alpha_d, joints=None) -> np.ndarray:
    """Per-dof errors (samples, nv): a ball joint's body-frame rotation vector from actual to desired (rad), a hinge's ``q_d - q``."""
    joints = joints or PAPER_JOINTS
    a, d = np.atleast_2d(np.asarray(alpha, dtype=float)), np.atleast_2d(np.asarray(alpha_d, dtype=float))
    out = np.empty((a.shape[0], sum(j.nv for j in joints)))
    for j in joints:
        if j.kind == "ball":
            out[:, j.dof : j.dof + 3] = error_rotation_vectors(a[:, j.qpos : j.qpos + 4], d[:, j.qpos : j.qpos + 4])
        else:
            out[:, j.dof] = d[:, j.qpos] - a[:, j.qpos]
    return out


def joint_errors(alpha, alpha_d, joints=None) -> np.ndarray:
    """Per-joint position errors (samples, joints) in rad, the norms of each joint's :func:`error_vectors`:
    :func:`controllers.orientation.joint_errors`, the direct loops' own (one computation, bit for bit)."""
    from controllers.orientation import joint_errors as per_joint

    return per_joint(joints or PAPER_JOINTS, alpha, alpha_d)


def _combined(per_joint: np.ndarray) -> np.ndarray:
    """``e = sqrt(sum_j e_j^2)``; with one joint exactly ``e_1``."""
    return per_joint[:, 0] if per_joint.shape[1] == 1 else np.sqrt(np.sum(per_joint**2, axis=1))


def reference_excursion(alpha_d, joints=None, start=None) -> float:
    """The largest distance (rad, measured as the position error ``e``) of the reference poses ``alpha_d`` (samples,
    nq) from ``start`` (default their first)."""
    alpha_d = np.atleast_2d(np.asarray(alpha_d, dtype=float))
    start = alpha_d[:1] if start is None else np.atleast_2d(np.asarray(start, dtype=float))
    return float(np.max(_combined(joint_errors(np.repeat(start, len(alpha_d), axis=0), alpha_d, joints or PAPER_JOINTS))))


def tracking_metrics(alpha, omega, alpha_d, omega_d, v, joints=None, time=None, divergence: Divergence | None = None) -> dict[str, float]:
    """Position error ``e`` (mean, RMS, max, rad) and per joint (``mean_error_<joint>``, ``max_error_<joint>``),
    mean velocity error ``|omega - omega_d|`` (rad/s) and control effort (mean and max ``|v|`` over muscles and samples, V);
    the reference's largest distance from its start (``reference_excursion``, rad, measured as ``e``) and whether
    it stays within :data:`STILL_REFERENCE` of it over at least :data:`STILL_WINDOW` (``reference_still``: no
    tracking was tested; ``time`` tells the run's length);
    with ``time`` (s) and a fresh ``divergence``, also ``diverged``, ``diverged_at`` and ``saturated_fraction``.
    """
    joints = joints or PAPER_JOINTS
    per_joint = joint_errors(alpha, alpha_d, joints)
    excursion = reference_excursion(alpha_d, joints)
    e = _combined(per_joint)
    v = np.abs(np.asarray(v))
    out = {
        "mean_error": float(np.mean(e)),
        "rms_error": float(np.sqrt(np.mean(e * e))),
        "max_error": float(np.max(e)),
        "mean_velocity_error": float(np.mean(np.linalg.norm(np.asarray(omega) - np.asarray(omega_d), axis=1))),
        "mean_effort": float(np.mean(v)),
        "max_effort": float(np.max(v)),
        "reference_excursion": excursion,
        "reference_still": still_reference(excursion, None if time is None or len(time) == 0 else float(time[-1] - time[0])),
    }
    for j, column in zip(joints, per_joint.T):
        out[f"mean_error_{j.name}"] = float(np.mean(column))
        out[f"max_error_{j.name}"] = float(np.max(column))
    if divergence is not None and time is not None:
        divergence.update(time, per_joint, v)
        out.update(divergence.result())
    return out


class StreamingMetrics:
    """:func:`tracking_metrics` folded over chunks of samples, in constant memory."""

    def __init__(self, joints=None, divergence: Divergence | None = None) -> None:
        self.joints = joints or PAPER_JOINTS
        self.divergence = divergence
        self.n = 0
        self.n_v = 0
        self.sum_e = self.sum_e2 = self.max_e = 0.0
        self.sum_w = 0.0
        self.sum_v = self.max_v = 0.0
        self.sum_j = np.zeros(len(self.joints))
        self.max_j = np.zeros(len(self.joints))
        self.start: np.ndarray | None = None  # the reference's first pose
        self.excursion = 0.0
        self.first_time: float | None = None
        self.duration: float | None = None  # from the first sample to the last (s), when times are given

    def update(self, alpha, omega, alpha_d, omega_d, v, time=None) -> None:
        per_joint = joint_errors(alpha, alpha_d, self.joints)
        if self.divergence is not None and time is not None:
            self.divergence.update(time, per_joint, v)
        e = _combined(per_joint)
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
        self.sum_j += per_joint.sum(axis=0)
        self.max_j = np.maximum(self.max_j, per_joint.max(axis=0))
        if time is not None and len(time):
            self.first_time = float(time[0]) if self.first_time is None else self.first_time
            self.duration = float(time[-1]) - self.first_time
        if self.start is None:
            self.start = np.atleast_2d(np.asarray(alpha_d, dtype=float))[:1].copy()
        self.excursion = max(self.excursion, reference_excursion(alpha_d, self.joints, self.start))

    def result(self) -> dict[str, float]:
        out = {
            "mean_error": self.sum_e / self.n,
            "rms_error": float(np.sqrt(self.sum_e2 / self.n)),
            "max_error": self.max_e,
            "mean_velocity_error": self.sum_w / self.n,
            "mean_effort": self.sum_v / self.n_v,
            "max_effort": self.max_v,
            "reference_excursion": self.excursion,
            "reference_still": still_reference(self.excursion, self.duration),
        }
        for j, total, peak in zip(self.joints, self.sum_j, self.max_j):
            out[f"mean_error_{j.name}"] = float(total / self.n)
            out[f"max_error_{j.name}"] = float(peak)
        if self.divergence is not None:
            out.update(self.divergence.result())
        return out

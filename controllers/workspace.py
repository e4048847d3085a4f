"""A rig's workspace: its joints' ranges, and the default motion fitted inside them.

A joint's ``range`` in the rig file (hinge: lower and upper angle; ball: the largest rotation from
the zero pose, MuJoCo's convention) is where trajectories may go; the plant computes no limit
forces. Trajectories stay :func:`margin` inside it. The default motion of a joint is the paper's
profile with 45 deg amplitude (:class:`~controllers.profile.JointMotion`); where that does not
fit, :func:`fit_motions` turns the joint from its home pose toward the side with more room and
shrinks the amplitude to that room. Joints without a range keep the paper's motion, so the paper
rig and the arm move exactly as before.
"""

from __future__ import annotations

import math

import numpy as np

from plant import quaternion as quat

from .profile import JointMotion, ReferenceTrajectory

__all__ = ["MARGIN_DEG", "MARGIN_SHARE", "ball_rotation", "fit_motions", "margin", "workspace_violation"]

#: A trajectory keeps this far (deg) inside a joint's range, or :data:`MARGIN_SHARE` of the range if smaller.
MARGIN_DEG = 5.0
MARGIN_SHARE = 0.1
_TOLERANCE = 1e-9  # rad: rounding at the bounds


def margin(low: float, high: float) -> float:
    """The margin (rad) a trajectory keeps inside the range ``[low, high]`` (rad)."""
    return min(math.radians(MARGIN_DEG), MARGIN_SHARE * (high - low))


def ball_rotation(q: np.ndarray) -> float:
    """Rotation angle (rad) of the unit quaternion ``q`` from the zero pose, in [0, pi]."""
    q = np.asarray(q, dtype=float)
    return 2.0 * math.atan2(float(np.linalg.norm(q[1:])), abs(float(q[0])))


def fit_motions(rig, motions=None) -> dict:
    """One :class:`~controllers.profile.JointMotion` per joint: ``motions``' where given, else the
    default motion fitted inside the joint's range (see the module docstring).

    Raises
    ------
    ValueError
        When a joint's home pose lies outside its range.
    """
    given = dict(motions or {})
    out = {}
    ranges = rig.joint_ranges
    for j in rig.joints:
        if j.name in given:
            out[j.name] = given[j.name]
            continue
        default = JointMotion()
        limits = ranges[j.name]
        if limits is None:
            out[j.name] = default
            continue
        low, high = limits
        room = margin(low, high)
        if j.kind == "hinge":
            home = float(rig.home[j.qpos])
            if not low - _TOLERANCE <= home <= high + _TOLERANCE:
                raise ValueError(f"joint '{j.name}': the home pose {math.degrees(home):.4g} deg lies outside its range [{math.degrees(low):.4g}, {math.degrees(high):.4g}] deg")
            up, down = (high - room) - home, home - (low + room)
            if up >= math.radians(default.amplitude_deg):
                out[j.name] = default
                continue
            space, sign = max((up, 1.0), (down, -1.0))
        else:
            space, sign = _ball_room(rig.home[j.qpos : j.qpos + 4], default.axis_deg, high - room, j.name, high)
            if space >= math.radians(default.amplitude_deg):
                out[j.name] = default
                continue
        out[j.name] = JointMotion(amplitude_deg=math.floor(max(0.0, math.degrees(space)) * 1e6) / 1e6, axis_deg=default.axis_deg, sign=sign)
    return out


def _ball_room(home, axis_deg: float, limit: float, name: str, high: float) -> tuple[float, float]:
    """The largest turn (rad, up to pi) about the default axis from ``home`` that keeps the rotation within ``limit``, and its sign."""
    q0 = quat.normalize(np.asarray(home, dtype=float))
    if ball_rotation(q0) > high + _TOLERANCE:
        raise ValueError(f"ball joint '{name}': the home pose turns {math.degrees(ball_rotation(q0)):.4g} deg from the zero pose, beyond its range of {math.degrees(high):.4g} deg")
    a = ReferenceTrajectory(axis_deg=axis_deg).axis
    best = (0.0, 1.0)
    for sign in (1.0, -1.0):
        angles = np.linspace(0.0, math.pi, 721)
        rotations = [ball_rotation(quat.multiply(np.concatenate(([math.cos(sign * phi / 2)], math.sin(sign * phi / 2) * a)), q0)) for phi in angles]
        outside = np.flatnonzero(np.array(rotations) > limit)
        reach = angles[outside[0] - 1] if len(outside) and outside[0] > 0 else (0.0 if len(outside) else math.pi)
        if reach > best[0]:
            best = (float(reach), sign)
    return best


def workspace_violation(rig, alpha: np.ndarray) -> str | None:
    """Which joint of pose ``alpha`` leaves its range, and by how much (a phrase), or None when all are inside."""
    for j in rig.joints:
        limits = rig.joint_ranges[j.name]
        if limits is None:
            continue
        low, high = limits
        if j.kind == "hinge":
            q = float(alpha[j.qpos])
            if not low - _TOLERANCE <= q <= high + _TOLERANCE:
                return f"joint '{j.name}' at {math.degrees(q):.4g} deg is outside its range [{math.degrees(low):.4g}, {math.degrees(high):.4g}] deg"
        else:
            angle = ball_rotation(alpha[j.qpos : j.qpos + 4])
            if angle > high + _TOLERANCE:
                return f"ball joint '{j.name}' turns {math.degrees(angle):.4g} deg from its zero pose, beyond its range of {math.degrees(high):.4g} deg"
    return None

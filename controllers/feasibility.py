"""Is a trajectory feasible for a rig? Inside the workspace, and within what the drives can hold.

At times sampled along the trajectory (:meth:`sample_times` of the trajectory: 41 over the
profile's period, or every row and midpoint of a table), the desired pose must lie inside the
joints' ranges and the joint torque of the motion, ``tau = H(q) q_ddot_d + C q_dot_d + tau_G(q) +
tau_F(q_dot_d)`` (inverse dynamics with the rig's joint friction), must be made by muscle forces
within the drives' limits: the statics QP of eq. 14 with ``f_min <= f <= f_max``
(:func:`plant.statics.holding_forces`; ``f_max`` the force a drive holds on half its voltage
limit). An infeasible trajectory is refused before anything runs, with the time, the pose, the
torque the muscles cannot make, the muscles at their limits and what to change.

:func:`default_trajectory` is the rig's default motion (:class:`~controllers.trajectory.RigTrajectory`
fitted inside the workspace) with its amplitude shrunk, where needed, until it is feasible.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .trajectory import RigTrajectory

__all__ = ["MIN_PEAK_DEG", "MIN_SCALE", "DefaultTrajectory", "InfeasibleTrajectory", "NoMotion", "TrajectoryCheck", "check_trajectory", "default_trajectory"]


class InfeasibleTrajectory(ValueError):
    """A trajectory the rig cannot follow; the message names the time, the pose and the reason."""


@dataclass(frozen=True)
class TrajectoryCheck:
    """What :func:`check_trajectory` found on a feasible trajectory.

    Attributes
    ----------
    times : ndarray
        The sampled times (s).
    max_force : float
        Largest holding force (N) over the samples.
    max_force_share : float
        Largest ratio of a holding force to its drive's limit ``f_max`` (0-1).
    """

    times: np.ndarray
    max_force: float
    max_force_share: float


def _torque(skeleton, friction, alpha, omega, omega_dot) -> np.ndarray:
    from plant.friction import joint_friction

    return skeleton.mass_matrix(alpha) @ omega_dot + skeleton.bias(alpha, omega) + joint_friction(omega, friction)


def check_trajectory(rig, trajectory) -> TrajectoryCheck:
    """Check ``trajectory`` against ``rig``'s workspace and drives at its sample times (module docstring).

    Raises
    ------
    InfeasibleTrajectory
        At the first sampled time where the pose leaves the workspace or no admissible muscle
        forces make the torque.
    """
    from types import SimpleNamespace

    from plant.mjskeleton import MuJoCoSkeleton
    from plant.statics import drive_force_limit, holding_forces, torque_shortfall

    from .workspace import workspace_violation

    skeleton = MuJoCoSkeleton(rig)
    friction = SimpleNamespace(**rig.joint_friction)
    limit = drive_force_limit(rig)
    for name, f_max, f_min in zip(rig.muscle_names, limit, rig.muscle["f_min"]):
        if f_max < f_min:
            raise InfeasibleTrajectory(
                f"muscle '{name}': its drive holds at most {f_max:.4g} N on half its voltage limit, below its f_min = {f_min:g} N; raise msk:N or msk:V_max, or lower msk:r_s, of that muscle"
            )
    times = np.asarray(trajectory.sample_times(), dtype=float)
    largest, share = 0.0, 0.0
    for t in times:
        alpha, omega, omega_dot = trajectory.at(float(t))
        problem = workspace_violation(rig, alpha)
        if problem:
            raise InfeasibleTrajectory(f"the trajectory leaves the workspace at t = {t:.3f} s: {problem}; give a smaller amplitude or another home pose")
        tau = _torque(skeleton, friction, alpha, omega, omega_dot)
        L = skeleton.muscle_jacobian(alpha)
        forces = holding_forces(rig, L, tau)
        if forces is None:
            raise InfeasibleTrajectory(_explain(rig, t, alpha, tau, torque_shortfall(rig, L, tau), limit))
        largest = max(largest, float(forces.max()))
        share = max(share, float(np.max(forces / limit)))
    return TrajectoryCheck(times, largest, share)


def _explain(rig, t: float, alpha, tau, shortfall, limit) -> str:
    """One line: when, where, the torque, what is missing, the muscles at their limits, what to change."""
    pose = ", ".join(f"{j.name} {math.degrees(float(alpha[j.qpos])):.3g} deg" if j.kind == "hinge" else f"{j.name} {np.round(alpha[j.qpos : j.qpos + 4], 4).tolist()}" for j in rig.joints)
    torque = ", ".join(f"{n} {x:.4g}" for n, x in zip(rig.dof_names, tau))
    missing = ", ".join(f"{n} {x:.3g}" for n, x in zip(rig.dof_names, shortfall.missing) if abs(x) > 1e-9 * max(1.0, float(np.abs(tau).max())))
    names = rig.muscle_names
    at_max = ", ".join(f"{names[i]} ({limit[i]:.4g} N)" for i in shortfall.at_max)
    at_min = ", ".join(names[i] for i in shortfall.at_min)
    parts = [
        f"the muscles cannot follow the trajectory at t = {t:.3f} s (pose: {pose}): it needs the joint torques [{torque}] N m, and within the drives' limits they fall short by [{missing or 'rounding'}] N m"
    ]
    if at_max:
        parts.append(f"at their force limit (half the voltage limit): {at_max}; raise msk:N or msk:V_max, or lower msk:r_s, of those muscles")
    if at_min:
        parts.append(f"at f_min: {at_min}")
    parts.append("or give a smaller amplitude or another home pose")
    return "; ".join(parts)


@dataclass(frozen=True)
class DefaultTrajectory:
    """A rig's default trajectory and how it was made.

    Attributes
    ----------
    trajectory : RigTrajectory
    scale : float
        The factor (0-1] on the workspace-fitted amplitudes; 1 when the default motion is feasible as it is.
    note : str or None
        One line saying that, and why, the amplitude was shrunk (None when it was not).
    """

    trajectory: RigTrajectory
    scale: float
    note: str | None


_DEFAULTS: dict = {}


def _key(rig, duration: float) -> tuple:
    values = tuple(np.concatenate([*rig.muscle.values(), *rig.joint_friction.values()]).tolist())
    return (rig.digest, rig.tendon_friction, float(duration), values, tuple(np.asarray(rig.home).tolist()))


#: The share of the largest feasible amplitude a shrunk default trajectory takes (:func:`default_trajectory`).
SHRINK_MARGIN = 0.8
#: A default trajectory shrunk below this share of its workspace-fitted amplitude, or with no joint's peak
#: reaching :data:`MIN_PEAK_DEG`, moves too little to test a loop: it is refused (:class:`NoMotion`).
MIN_SCALE = 0.1
MIN_PEAK_DEG = 2.0


class NoMotion(InfeasibleTrajectory):
    """A default trajectory the drives can follow only at an amplitude too small to test a loop."""


def default_trajectory(rig, duration: float = 15.0) -> DefaultTrajectory:
    """The default motion of :class:`~controllers.trajectory.RigTrajectory` for ``rig``, shrunk until feasible.

    When the motion fitted inside the workspace is infeasible (:func:`check_trajectory`), every
    joint's amplitude is multiplied by :data:`SHRINK_MARGIN` times the largest factor (to 1 %, by
    bisection) at which it is: the edge of what the drives hold is where the forces climb steeply
    (on MyoSuite's thumb, 83 % of the limit at the edge, 31 % at 0.97 of it, 5 % at 0.68), and a
    loop shrunk to the edge loses its trajectory in the excursions of its tracking error.
    The result is remembered per rig, parameters and duration (it is a pure function of them).

    Raises
    ------
    InfeasibleTrajectory
        When even the home pose cannot be held (no factor works).
    NoMotion
        When the feasible amplitude is below :data:`MIN_SCALE` of the fitted one or no joint's peak reaches
        :data:`MIN_PEAK_DEG`: the line names what limits it (the time, pose, torque and muscles at their
        limits at full amplitude) and the options that help.
    """
    key = _key(rig, duration)
    if key in _DEFAULTS:
        return _DEFAULTS[key]
    full = RigTrajectory(rig, duration)
    try:
        check_trajectory(rig, full)
        result = DefaultTrajectory(full, 1.0, None)
    except InfeasibleTrajectory as error:
        check_trajectory(rig, full.scaled(0.0))  # the home pose itself: its own error when it cannot be held
        low, high = 0, 100  # percent: low feasible, high not
        while high - low > 1:
            middle = (low + high) // 2
            try:
                check_trajectory(rig, full.scaled(middle / 100.0))
                low = middle
            except InfeasibleTrajectory:
                high = middle
        scale = math.floor(SHRINK_MARGIN * low) / 100.0
        peaks = ", ".join(f"{name} {m.peak_deg * scale:.3g} deg" for name, m in full.motions.items())
        if scale < MIN_SCALE or all(abs(m.peak_deg * scale) < MIN_PEAK_DEG for m in full.motions.values()):
            raise NoMotion(
                f"the default trajectory moves too little to test a loop: the muscles follow it at {scale:.0%} of its amplitude"
                f" (peaks: {peaks}; at least {MIN_SCALE:.0%} and one peak of {MIN_PEAK_DEG:g} deg are needed); at full amplitude {error};"
                " start the part elsewhere (cosim import-rig --pose), change the drives (--set msk:N=..., msk:V_max=...), or give a trajectory (--trajectory FILE)"
            ) from None
        note = f"the default amplitude is shrunk to {scale:.0%} (peaks: {peaks}) so that the muscles can follow it; at full amplitude {error}"
        result = DefaultTrajectory(full.scaled(scale), scale, note)
    if len(_DEFAULTS) > 64:
        _DEFAULTS.clear()
    _DEFAULTS[key] = result
    return result

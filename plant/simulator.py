"""The plant of any rig as a stepped simulator: initial equilibrium, validated fixed-step RK4.

One implementation for every rig: MuJoCo's skeleton and the muscle, motor and friction laws in
one compiled C kernel (``plant/native/msk_plant.c``, :mod:`plant.compiled`), the same code the native Plant FMU runs. The paper rig's analytic model
(:mod:`plant.dynamics`) is kept as the test oracle.
"""

from __future__ import annotations

import math

import numpy as np

from .compiled import FRICTION_ROWS, MUSCLE_ROWS, KernelPlant
from .faults import MuscleFailure
from .muscles import spring_energy, spring_extension
from .parameters import TENDON_FRICTION, RigParameters
from .rig import Rig, load_rig, stable_substeps
from .statics import rig_pretension

__all__ = ["DEFAULT_STEP", "Plant", "PlantDiverged", "check_alpha", "check_pose"]

#: The communication step (s) the default number of substeps is chosen for: the plant's 1 kHz.
DEFAULT_STEP = 1e-3


def check_alpha(alpha, name: str = "alpha0") -> np.ndarray:
    """Return ``alpha`` as a unit quaternion, or raise ``ValueError`` if it is not one (``|alpha| = 1`` within 1e-6)."""
    a = np.asarray(alpha, dtype=float)
    if a.shape != (4,) or not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be 4 finite numbers (a unit quaternion [eta, ex, ey, ez]), got {a.tolist()}")
    norm = float(np.linalg.norm(a))
    if abs(norm - 1.0) > 1e-6:
        raise ValueError(f"{name} must be a unit quaternion (norm 1 within 1e-6), got norm {norm:.6g}")
    return a / norm


def check_pose(rig: Rig, pose, name: str = "alpha0") -> np.ndarray:
    """Return a rig's pose vector (``nq``), every ball quaternion normalised, or raise ``ValueError``."""
    a = np.asarray(pose, dtype=float)
    if a.shape != (rig.nq,) or not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be {rig.nq} finite numbers (the pose {', '.join(rig.pose_names)}), got {a.tolist()}")
    a = a.copy()
    for j in rig.joints:
        if j.kind == "ball":
            a[j.qpos : j.qpos + 4] = check_alpha(a[j.qpos : j.qpos + 4], f"{name} of joint '{j.name}'" if rig.nq > 4 else name)
    return a


def _as_rig(rig) -> tuple[Rig, RigParameters | None]:
    if rig is None:
        rig = RigParameters()
    if isinstance(rig, RigParameters):
        return Rig.from_parameters(rig), rig
    return load_rig(rig), None


class PlantDiverged(ValueError):
    """The plant's state became non-finite within a step (the loop driving it diverged)."""


class Plant:
    """Musculoskeletal plant of docs/model.md section 1 for any rig, stepped at fixed communication steps.

    State ``x = [alpha (nq), q_dot (nv), theta (m), theta_dot (m)]``. At construction the plant is
    put in static equilibrium at ``alpha0``: muscle forces equal the minimum-norm pretension
    ``f_0`` (spring rest lengths are chosen so), spindles at rest at ``theta = 0``, and
    :attr:`holding_voltage` keeps it there.

    Parameters
    ----------
    rig : Rig, str, path or RigParameters
        The rig: a :class:`~plant.rig.Rig`, a shipped rig's name (``"paper"``, ``"arm"``), an
        MJCF path, or the paper rig's :class:`~plant.RigParameters` (default: the reference rig
        at low friction).
    alpha0 : array_like (nq,), optional
        Initial pose (ball quaternions world <- body, hinge angles); default the rig's home pose.
    substeps : int, optional
        RK4 substeps per communication step, >= 1. Default (``None``): automatic, the smallest
        number that the stability bound allows at the communication step, and at least 2
        (:attr:`substeps` shows it for a 1 ms step until another step is taken).
    failure : MuscleFailure, optional
        A tendon that snaps at a given time (a ``"stuck"`` failure concerns
        the sensors, :class:`plant.faults.Sensors`, not the plant).
    """

    def __init__(self, rig=None, alpha0=None, substeps: int | None = None, failure: MuscleFailure | None = None) -> None:
        self.rig, self.params = _as_rig(rig)
        rig = self.rig
        if substeps is not None and (isinstance(substeps, bool) or not float(substeps).is_integer() or int(substeps) < 1):
            raise ValueError(f"substeps must be an integer >= 1, got {substeps!r}")
        self.alpha0 = check_pose(rig, rig.home if alpha0 is None else alpha0)
        self.f0 = rig_pretension(rig, self.alpha0)
        #: ``lambda_max(H^-1 B)`` (1/s) of the friction near rest at the initial pose: the RK4 bound, computed once.
        self.friction_rate = rig.friction_rate(self.alpha0, self.f0)
        self.automatic_substeps = substeps is None
        self.substeps = max(2, stable_substeps(DEFAULT_STEP, self.friction_rate)) if substeps is None else int(substeps)
        drive = rig.drive
        self._nq, self._nv, self._m = rig.nq, rig.nv, rig.n_muscles
        muscle = {
            "K": drive.K,
            "K_nl": drive.K_nl,
            "r_s": drive.r_s,
            "mu_c": drive.mu_c,
            "motor_damping": drive.motor_damping,
            "r_s_over_J_T": drive.r_s / drive.J_T,
            "g2": drive.g2,
            "V_max": drive.V_max,
        }
        muscle |= {"tendon_mode": TENDON_FRICTION[rig.tendon_friction], "l_dot_eps": rig.l_dot_eps}
        friction = rig.joint_friction
        self._kernel = KernelPlant(rig, [np.broadcast_to(muscle[name], (rig.n_muscles,)) for name in MUSCLE_ROWS], [friction[name] for name in FRICTION_ROWS])
        k = self._kernel
        self.l_rest = k.l_rest
        self.active = k.active
        self.x = np.concatenate([self.alpha0, np.zeros(rig.nv + 2 * rig.n_muscles)])
        self._muscle_state(self.x)
        self.l_rest[:] = k.l - np.array([spring_extension(f, rig.muscle_parameters(i)) for i, f in enumerate(self.f0)])
        if np.any(self.l_rest <= 0.0):
            raise ValueError(f"the pretension stretches a muscle beyond its length (rest length <= 0 m): {self.l_rest.tolist()}")
        self.holding_voltage = drive.holding_voltage(self.f0)
        self.failure = failure if failure is not None and failure.mode == "snap" and failure.muscle > 0 else None
        if self.failure is not None and self.failure.muscle > rig.n_muscles:
            raise ValueError(f"fail_muscle must be in [0, {rig.n_muscles}], got {self.failure.muscle}")
        self._checked_step = math.nan
        self._x_ptr = self.x.ctypes.data
        self._kernel_step = self._kernel.lib.msk_plant_step
        self._v_last: np.ndarray | None = None
        self._v_ptr = 0
        self.reset()

    def _muscle_state(self, x: np.ndarray) -> None:
        k = self._kernel
        k.lib.msk_muscle_state(k.ref, np.ascontiguousarray(x, dtype=float).ctypes.data)

    # -- state ------------------------------------------------------------------------------

    def reset(self) -> None:
        """Return to the initial equilibrium at time 0."""
        self.time = 0.0
        self.active[:] = 1.0  # in place: the kernel holds these arrays
        self._kernel.stats[:] = 0.0  # voltage statistics: sum of squared changes, count, has a previous voltage
        self.x[: self._nq] = self.alpha0
        self.x[self._nq :] = 0.0
        self._muscle_state(self.x)

    def set_state(self, x: np.ndarray, time: float | None = None, active=None) -> None:
        """Overwrite the state vector ``[alpha, q_dot, theta, theta_dot]`` (and the time, and which tendons are intact)."""
        x = np.asarray(x, dtype=float)
        if x.shape != self.x.shape or not np.all(np.isfinite(x)):
            raise ValueError(f"state must be {self.x.shape[0]} finite numbers, got shape {x.shape}")
        self.x[:] = x
        if time is not None:
            self.time = float(time)
        if active is not None:
            self.active[:] = active
        self._muscle_state(self.x)

    # -- outputs ------------------------------------------------------------------------------

    @property
    def n_muscles(self) -> int:
        return self.rig.n_muscles

    @property
    def alpha(self) -> np.ndarray:
        """Pose (nq): ball quaternions (world <- body) and hinge angles (rad)."""
        return self.x[: self._nq]

    @property
    def omega(self) -> np.ndarray:
        """Velocity ``q_dot`` (nv): ball body-frame rates and hinge rates (rad/s)."""
        return self.x[self._nq : self._nq + self._nv]

    @property
    def theta(self) -> np.ndarray:
        a = self._nq + self._nv
        return self.x[a : a + self._m]

    @property
    def theta_dot(self) -> np.ndarray:
        return self.x[self._nq + self._nv + self._m :]

    @property
    def f(self) -> np.ndarray:
        """Muscle forces (N) at the current state."""
        return self._kernel.f

    @property
    def l(self) -> np.ndarray:
        """Muscle lengths (m) at the current state."""
        return self._kernel.l

    def muscle_jacobian(self) -> np.ndarray:
        """``L`` (m/rad) at the current pose, shape (m, nv)."""
        return self._kernel.L.copy()

    def energy(self) -> float:
        """Mechanical energy (J): skeleton kinetic + gravity + springs + spindles (``1/2 J_T theta_dot^2``)."""
        from .mjskeleton import MuJoCoSkeleton

        rig = self.rig
        skeleton = MuJoCoSkeleton(rig)
        delta = self.l + rig.muscle["r_s"] * self.theta - self.l_rest
        springs = sum(spring_energy(delta[i : i + 1] * self.active[i], rig.muscle_parameters(i)) for i in range(rig.n_muscles))
        return skeleton.kinetic_energy(self.alpha, self.omega) + skeleton.potential_energy(self.alpha) + springs + 0.5 * float(rig.drive.J_T @ self.theta_dot**2)

    @property
    def voltage_noise(self) -> float:
        """RMS over muscles and steps of the change of the applied voltage from step to step (V)."""
        total, count = self._kernel.stats[0], self._kernel.stats[1]
        return math.sqrt(total / count) if count else 0.0

    @property
    def voltage_statistics(self) -> list:
        """``[sum of squared changes (V^2), count, previous applied voltages or None]``, for saving the state."""
        stats = self._kernel.stats
        return [float(stats[0]), int(stats[1]), self._kernel.v_prev.tolist() if stats[2] else None]

    def set_voltage_statistics(self, stats) -> None:
        k = self._kernel
        k.stats[0], k.stats[1] = float(stats[0]), int(stats[1])
        k.stats[2] = 0.0 if stats[2] is None else 1.0
        if stats[2] is not None:
            k.v_prev[:] = stats[2]

    # -- stepping -----------------------------------------------------------------------------

    def check_step(self, h: float) -> None:
        """Raise ``ValueError`` if a communication step of ``h`` seconds is invalid or unstable for RK4."""
        if not (math.isfinite(h) and h > 0.0):
            raise ValueError(f"step size must be > 0 s, got {h!r}")
        if h == self._checked_step:
            return
        rate, needed = self.friction_rate, stable_substeps(h, self.friction_rate)
        if self.automatic_substeps:
            self.substeps = max(2, needed)
        dt = h / self.substeps
        if self.substeps < needed:
            tendon = " + mu_c f L^T L / l_dot_eps (coulomb tendon friction)" if self.rig.tendon_friction == "coulomb" else ""
            raise ValueError(
                f"step {h:g} s with substeps = {self.substeps} is unstable for RK4 under the joint friction "
                f"(dt lambda_max(H^-1 B) = {dt * rate:.3g} with B = diag(tau_s / omega_eps + mu_v){tendon}, must be < 2.78; "
                f"on one body, dt tau_s / (omega_eps I_min)); use substeps >= {needed} or a larger omega_eps"
            )
        self._checked_step = h

    def step(self, v, h: float) -> None:
        """Advance by ``h`` seconds under armature voltages ``v`` (V), saturated at ``+-V_max``.

        Raises ``ValueError`` for non-finite voltages or an unstable step; the
        state is then unchanged.
        """
        v = np.ascontiguousarray(v, dtype=float)
        if v.shape != (self._m,):
            raise ValueError(f"v must have {self.rig.n_muscles} entries, got shape {v.shape}")
        if h != self._checked_step:  # a step size checked already (finite, stable) is not checked again
            self.check_step(h)
        failure = self.failure
        if failure is not None and self.active[failure.muscle - 1] and failure.due(self.time):
            self.active[failure.muscle - 1] = 0.0
        if v is not self._v_last:  # a caller stepping from one buffer (an FMU) gets its address once
            self._v_last, self._v_ptr = v, v.ctypes.data
        status = self._kernel_step(self._kernel.ref, self._x_ptr, self._v_ptr, h, self.substeps)
        if status == 1:
            bad = ", ".join(f"v[{i + 1}] = {v[i]}" for i in np.flatnonzero(~np.isfinite(v)))
            raise ValueError(f"non-finite voltage input {bad}")
        if status == 2:
            raise PlantDiverged(f"the plant state became non-finite at t = {self.time + h:g} s (diverged)")
        self.time += h

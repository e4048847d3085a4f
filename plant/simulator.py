"""The plant of any rig as a stepped simulator: initial equilibrium, validated fixed-step RK4.

One implementation for every rig: MuJoCo's skeleton and the muscle, motor and friction laws in
one compiled kernel (:mod:`plant._mjkernel`). The paper rig's analytic model
(:mod:`plant.dynamics`) is kept as the test oracle.
"""

from __future__ import annotations

import math

import numpy as np

from .compiled import load_mj_kernel
from .faults import MuscleFailure
from .mjskeleton import joint_table
from .muscles import spring_energy, spring_extension
from .parameters import TENDON_FRICTION, RigParameters
from .rig import Rig, load_rig, stable_substeps
from .statics import rig_pretension

__all__ = ["Plant", "PlantDiverged", "check_alpha", "check_pose", "DEFAULT_STEP"]

#: The communication step (s) the default number of substeps is chosen for: the plant's 1 kHz.
DEFAULT_STEP = 1e-3


def check_alpha(alpha, name: str = "alpha0") -> np.ndarray:
    """Return ``alpha`` as a unit quaternion, or raise ``ValueError`` if it is not one (|alpha| = 1 within 1e-6)."""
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
    """Musculoskeletal plant of SPEC section 1 for any rig, stepped at fixed communication steps.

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
        import mujoco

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
        self._data = mujoco.MjData(rig.model)
        self._kernel = load_mj_kernel()
        self._joints = joint_table(rig)
        self._mj = np.array([rig.model._address, self._data._address], dtype=np.uint64)
        self._structure = (np.array(rig.model.ten_J_rownnz), np.array(rig.model.ten_J_rowadr), np.array(rig.model.ten_J_colind))
        k = self._kernel
        mus = np.zeros((k.N_MUSCLE_ROWS, rig.n_muscles))
        for row, value in ((k.K, drive.K), (k.K_NL, drive.K_nl), (k.R_S, drive.r_s), (k.MU_C, drive.mu_c), (k.MOTOR_DAMPING, drive.motor_damping), (k.R_S_OVER_JT, drive.r_s / drive.J_T), (k.G2, drive.g2), (k.V_MAX, drive.V_max)):
            mus[row] = value
        mus[k.TENDON_MODE] = TENDON_FRICTION[rig.tendon_friction]
        mus[k.L_DOT_EPS] = rig.l_dot_eps
        fr = np.zeros((k.N_FRICTION_ROWS, rig.nv))
        friction = rig.joint_friction
        for row, name in ((k.TAU_S, "tau_s"), (k.TAU_C, "tau_c"), (k.OMEGA_S, "omega_s"), (k.DELTA_S, "delta_s"), (k.MU_V, "mu_v"), (k.OMEGA_EPS, "omega_eps")):
            fr[row] = friction[name]
        self._mus, self._fr = mus, fr
        m, nq, nv = rig.n_muscles, rig.nq, rig.nv
        n = nq + nv + 2 * m
        self._f = np.zeros(m)
        self._l = np.zeros(m)
        self._L = np.zeros((m, nv))
        self._torque = np.zeros(nv)
        self._acc = np.zeros(nv)
        self._work = np.zeros((6, n))
        self._v_prev = np.zeros(m)
        self._stats = np.zeros(3)
        self._x_next = np.zeros(n)
        self.l_rest = np.zeros(m)
        self.active = np.ones(m)
        x0 = np.concatenate([self.alpha0, np.zeros(nv + 2 * m)])
        self._muscle_state(x0)
        self.l_rest = self._l - np.array([spring_extension(f, rig.muscle_parameters(i)) for i, f in enumerate(self.f0)])
        if np.any(self.l_rest <= 0.0):
            raise ValueError(f"the pretension stretches a muscle beyond its length (rest length <= 0 m): {self.l_rest.tolist()}")
        self.holding_voltage = drive.holding_voltage(self.f0)
        self.failure = failure if failure is not None and failure.mode == "snap" and failure.muscle > 0 else None
        if self.failure is not None and self.failure.muscle > m:
            raise ValueError(f"fail_muscle must be in [0, {m}], got {self.failure.muscle}")
        self._checked_step = math.nan
        d = self._data
        self._model_args = (self._mj, self._joints, d.qpos, d.qvel, d.ten_length, d.ten_J, *self._structure, self._mus, self._fr, self.l_rest)
        self._buffers = (self._work, self._f, self._l, self._L, self.active, self._torque, self._acc)
        self.reset()

    def _muscle_state(self, x: np.ndarray) -> None:
        d = self._data
        self._kernel.muscle_state(x, self._mj, self._joints, d.qpos, d.ten_length, d.ten_J, *self._structure, self._mus, self.l_rest, self._f, self._l, self._L, self.active)

    # -- state ------------------------------------------------------------------------------

    def reset(self) -> None:
        """Return to the initial equilibrium at time 0."""
        rig = self.rig
        self.time = 0.0
        self.active[:] = 1.0  # in place: the kernel's buffers hold this array
        self._stats[:] = 0.0  # voltage statistics: sum of squared changes, count, has a previous voltage
        self.x = np.concatenate([self.alpha0, np.zeros(rig.nv + 2 * rig.n_muscles)])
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
        return self.x[: self.rig.nq]

    @property
    def omega(self) -> np.ndarray:
        """Velocity ``q_dot`` (nv): ball body-frame rates and hinge rates (rad/s)."""
        return self.x[self.rig.nq : self.rig.nq + self.rig.nv]

    @property
    def theta(self) -> np.ndarray:
        a = self.rig.nq + self.rig.nv
        return self.x[a : a + self.rig.n_muscles]

    @property
    def theta_dot(self) -> np.ndarray:
        return self.x[self.rig.nq + self.rig.nv + self.rig.n_muscles :]

    @property
    def f(self) -> np.ndarray:
        """Muscle forces (N) at the current state."""
        return self._f

    @property
    def l(self) -> np.ndarray:
        """Muscle lengths (m) at the current state."""
        return self._l

    def muscle_jacobian(self) -> np.ndarray:
        """``L`` (m/rad) at the current pose, shape (m, nv)."""
        return self._L.copy()

    def energy(self) -> float:
        """Mechanical energy (J): skeleton kinetic + gravity + springs + spindles (``1/2 J_T theta_dot^2``)."""
        from .mjskeleton import MuJoCoSkeleton

        rig = self.rig
        skeleton = MuJoCoSkeleton(rig)
        delta = self._l + rig.muscle["r_s"] * self.theta - self.l_rest
        springs = sum(spring_energy(delta[i : i + 1] * self.active[i], rig.muscle_parameters(i)) for i in range(rig.n_muscles))
        return skeleton.kinetic_energy(self.alpha, self.omega) + skeleton.potential_energy(self.alpha) + springs + 0.5 * float(rig.drive.J_T @ self.theta_dot**2)

    @property
    def voltage_noise(self) -> float:
        """RMS over muscles and steps of the change of the applied voltage from step to step (V)."""
        total, count = self._stats[0], self._stats[1]
        return math.sqrt(total / count) if count else 0.0

    @property
    def voltage_statistics(self) -> list:
        """``[sum of squared changes (V^2), count, previous applied voltages or None]``, for saving the state."""
        return [float(self._stats[0]), int(self._stats[1]), self._v_prev.tolist() if self._stats[2] else None]

    def set_voltage_statistics(self, stats) -> None:
        self._stats[0], self._stats[1] = float(stats[0]), int(stats[1])
        self._stats[2] = 0.0 if stats[2] is None else 1.0
        if stats[2] is not None:
            self._v_prev[:] = stats[2]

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
        v = np.asarray(v, dtype=float)
        if v.shape != self._v_prev.shape:
            raise ValueError(f"v must have {self.rig.n_muscles} entries, got shape {v.shape}")
        self.check_step(h)
        if self.failure is not None and self.active[self.failure.muscle - 1] and self.failure.due(self.time):
            self.active[self.failure.muscle - 1] = 0.0
        status = self._kernel.plant_step(self.x, self._x_next, v, h, self.substeps, *self._model_args, *self._buffers, self._v_prev, self._stats)
        if status == 1:
            bad = ", ".join(f"v[{i + 1}] = {v[i]}" for i in np.flatnonzero(~np.isfinite(v)))
            raise ValueError(f"non-finite voltage input {bad}")
        if status == 2:
            raise PlantDiverged(f"the plant state became non-finite at t = {self.time + h:g} s (diverged)")
        self.time += h


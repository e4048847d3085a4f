"""The plant as a stepped simulator: initial equilibrium, validated fixed-step RK4."""

from __future__ import annotations

import math

import numpy as np

from . import quaternion as quat
from .compiled import kernel_available, load_kernel, pack
from .dynamics import PlantState, rk4_step
from .faults import MuscleFailure
from .muscles import muscle_jacobian, muscle_lengths, spring_extension
from .parameters import RigParameters
from .skeleton import SphericalJoint
from .statics import static_pretension

__all__ = ["Plant", "check_alpha"]

BACKENDS = ("compiled", "numpy")


def check_alpha(alpha, name: str = "alpha0") -> np.ndarray:
    """Return ``alpha`` as a unit quaternion, or raise ``ValueError`` if it is not one (|alpha| = 1 within 1e-6)."""
    a = np.asarray(alpha, dtype=float)
    if a.shape != (4,) or not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be 4 finite numbers (a unit quaternion [eta, ex, ey, ez]), got {a.tolist()}")
    norm = float(np.linalg.norm(a))
    if abs(norm - 1.0) > 1e-6:
        raise ValueError(f"{name} must be a unit quaternion (norm 1 within 1e-6), got norm {norm:.6g}")
    return a / norm


class Plant:
    """Musculoskeletal plant of SPEC section 1, stepped at fixed communication steps.

    At construction the plant is put in static equilibrium at ``alpha0``: muscle
    forces equal the minimum-norm pretension ``f_0`` (spring rest lengths are
    chosen so), spindles at rest at ``theta = 0``, and :attr:`holding_voltage`
    keeps it there.

    Parameters
    ----------
    params : RigParameters
        The rig; default the reference rig at low friction.
    alpha0 : array_like (4,)
        Initial orientation (unit quaternion, world <- body).
    substeps : int
        RK4 substeps per communication step, >= 1.
    backend : {"compiled", "numpy"}
        The numba kernel (default; falls back to numpy if numba is missing) or
        the plain numpy reference model.
    failure : MuscleFailure, optional
        A tendon that snaps at a given time (a ``"stuck"`` failure concerns
        the sensors, :class:`plant.faults.Sensors`, not the plant).
    """

    def __init__(
        self,
        params: RigParameters | None = None,
        alpha0=(1.0, 0.0, 0.0, 0.0),
        substeps: int = 2,
        backend: str = "compiled",
        failure: MuscleFailure | None = None,
    ) -> None:
        self.params = params if params is not None else RigParameters()
        if isinstance(substeps, bool) or not float(substeps).is_integer() or int(substeps) < 1:
            raise ValueError(f"substeps must be an integer >= 1, got {substeps!r}")
        if backend not in BACKENDS:
            raise ValueError(f"backend must be one of {BACKENDS}, got {backend!r}")
        self.substeps = int(substeps)
        self.backend = backend if (backend == "numpy" or kernel_available()) else "numpy"
        self.alpha0 = check_alpha(alpha0)
        self.skeleton = SphericalJoint.from_parameters(self.params)
        self.f0 = static_pretension(self.skeleton, self.alpha0, self.params)
        self.l_rest = muscle_lengths(self.skeleton, self.alpha0, self.params) - spring_extension(self.f0, self.params)
        if np.any(self.l_rest <= 0.0):
            raise ValueError(f"the pretension stretches a muscle beyond its length (rest length <= 0 m): {self.l_rest.tolist()}")
        self.holding_voltage = self.params.holding_voltage(self.f0)
        m = self.params.n_muscles
        n = 7 + 2 * m
        self._packed = pack(self.params, self.l_rest)
        self._work = np.zeros((6, n))
        self._x_next = np.zeros(n)
        self._R = np.zeros((3, 3))
        self._f = np.zeros(m)
        self._l = np.zeros(m)
        self._L = np.zeros((m, 3))
        self._kernel = load_kernel() if self.backend == "compiled" else None
        self.failure = failure if failure is not None and failure.mode == "snap" and failure.muscle > 0 else None
        if self.failure is not None and self.failure.muscle > m:
            raise ValueError(f"fail_muscle must be in [0, {m}], got {self.failure.muscle}")
        self.active = np.ones(m)
        self._checked_step = math.nan
        self.reset()

    # -- state ------------------------------------------------------------------------------

    def reset(self) -> None:
        """Return to the initial equilibrium at time 0."""
        m = self.params.n_muscles
        self.time = 0.0
        self.active = np.ones(m)
        self._dv2, self._dv_n, self._v_prev = 0.0, 0, None
        self.x = PlantState(self.alpha0.copy(), np.zeros(3), np.zeros(m), np.zeros(m)).to_vector()
        self._update_outputs()

    @property
    def state(self) -> PlantState:
        return PlantState.from_vector(self.x, self.params.n_muscles)

    def set_state(self, x: np.ndarray, time: float | None = None, active=None) -> None:
        """Overwrite the state vector ``[alpha, omega, theta, theta_dot]`` (and the time, and which tendons are intact)."""
        x = np.asarray(x, dtype=float)
        if x.shape != self.x.shape or not np.all(np.isfinite(x)):
            raise ValueError(f"state must be {self.x.shape[0]} finite numbers, got shape {x.shape}")
        self.x[:] = x
        if time is not None:
            self.time = float(time)
        if active is not None:
            self.active[:] = active
        self._update_outputs()

    # -- outputs ------------------------------------------------------------------------------

    @property
    def alpha(self) -> np.ndarray:
        return self.x[0:4]

    @property
    def omega(self) -> np.ndarray:
        return self.x[4:7]

    @property
    def theta(self) -> np.ndarray:
        m = self.params.n_muscles
        return self.x[7 : 7 + m]

    @property
    def theta_dot(self) -> np.ndarray:
        m = self.params.n_muscles
        return self.x[7 + m :]

    @property
    def f(self) -> np.ndarray:
        """Muscle forces (N) at the current state."""
        return self._f

    @property
    def l(self) -> np.ndarray:
        """Muscle lengths (m) at the current state."""
        return self._l

    def muscle_jacobian(self) -> np.ndarray:
        """``L`` (m/rad) at the current pose."""
        return muscle_jacobian(self.skeleton, self.alpha, self.params)

    def _update_outputs(self) -> None:
        if self._kernel is not None:
            k = self._packed
            self._kernel.muscle_state(self.x, k.sc, k.o, k.p, k.l_rest, self._R, self._f, self._l, self._L, self.active)
        else:
            from .dynamics import muscle_forces

            self._l[:] = muscle_lengths(self.skeleton, quat.normalize(self.alpha), self.params)
            self._f[:] = muscle_forces(self.x, self.params, self.l_rest, self.skeleton, self.active)

    @property
    def voltage_noise(self) -> float:
        """RMS over muscles and steps of the change of the applied voltage from step to step (V)."""
        return math.sqrt(self._dv2 / self._dv_n) if self._dv_n else 0.0

    @property
    def voltage_statistics(self) -> list:
        return [self._dv2, self._dv_n, None if self._v_prev is None else self._v_prev.tolist()]

    def set_voltage_statistics(self, stats) -> None:
        self._dv2, self._dv_n = float(stats[0]), int(stats[1])
        self._v_prev = None if stats[2] is None else np.array(stats[2])

    # -- stepping -----------------------------------------------------------------------------

    def check_step(self, h: float) -> None:
        """Raise ``ValueError`` if a communication step of ``h`` seconds is invalid or unstable for RK4."""
        if not (math.isfinite(h) and h > 0.0):
            raise ValueError(f"step size must be > 0 s, got {h!r}")
        if h == self._checked_step:
            return
        dt = h / self.substeps
        if dt >= self.params.max_stable_substep():
            p = self.params
            ratio = dt * (p.tau_s / p.omega_eps + p.mu_v) / float(np.linalg.eigvalsh(p.H)[0])
            raise ValueError(
                f"step {h:g} s with substeps = {self.substeps} is unstable for RK4 under the joint friction "
                f"(dt tau_s / (omega_eps I_min) = {ratio:.3g}, must be < 2.78); "
                f"use substeps >= {p.min_substeps(h)} or a larger omega_eps"
            )
        self._checked_step = h

    def step(self, v, h: float) -> None:
        """Advance by ``h`` seconds under armature voltages ``v`` (V), saturated at ``+-V_max``.

        Raises ``ValueError`` for non-finite voltages or an unstable step; the
        state is then unchanged.
        """
        v = np.asarray(v, dtype=float)
        if v.shape != (self.params.n_muscles,):
            raise ValueError(f"v must have {self.params.n_muscles} entries, got shape {v.shape}")
        if not math.isfinite(v.sum()):  # one cheap test; the message below names the culprits
            bad = ", ".join(f"v[{i + 1}] = {v[i]}" for i in np.flatnonzero(~np.isfinite(v)))
            raise ValueError(f"non-finite voltage input {bad}")
        self.check_step(h)
        applied = np.clip(v, -self.params.V_max, self.params.V_max)
        if self._v_prev is not None:
            d = applied - self._v_prev
            self._dv2 += float(d @ d)
            self._dv_n += d.size
        self._v_prev = applied
        if self.failure is not None and self.active[self.failure.muscle - 1] and self.failure.due(self.time):
            self.active[self.failure.muscle - 1] = 0.0
        if self._kernel is not None:
            k = self._packed
            x_new = self._x_next
            x_new[:] = self.x
            self._kernel.rk4_step(x_new, v, h, self.substeps, k.sc, k.o, k.p, k.H, k.Hinv, k.c, k.l_rest, self._work, self._R, self._f, self._l, self._L, self.active)
        else:
            x_new = rk4_step(self.x, v, h, self.substeps, self.params, self.l_rest, self.active)
        if not math.isfinite(x_new.sum()):
            self._update_outputs()
            raise ValueError(f"the plant state became non-finite at t = {self.time + h:g} s (diverged)")
        self.x[:] = x_new
        self.time += h
        if self._kernel is None:
            self._update_outputs()

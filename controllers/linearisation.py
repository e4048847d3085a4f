"""The sampled-data closed loop linearised about a state of its run: the Jacobian of one central period.

The map is the loop as it runs (:class:`~controllers.closed_loop.ClosedLoop`): the central
controller at ``t``, then ``every`` muscle ticks, each the muscle controllers and the plant over
one step with its RK4 substeps and the voltages held. Its state in local coordinates:

- per degree of freedom the pose (a ball joint's body-frame rotation vector, a hinge's angle; rad)
  and velocity (rad/s);
- per muscle the spindle angle (rad) and rate (rad/s), and the muscle controller's states (DSC:
  the filters ``s1`` in N and ``s2`` in rad/s; CFC: the force integral in N s, and the force
  filter when ``T_f > 0``);
- the central controller's states: CFC's body-rate filter when ``T_omega > 0``; the adaptive
  DSC's weights, one coordinate per network: the weight change along the network's activations
  at the nominal point. Changes orthogonal to them produce no output to first order (the
  activations do not change within a period), so they only decay by ``1 - h Sigma`` and are left
  out of the Jacobian.

The nominal point is a state of the loop's own run (:func:`snapshot`, taken before the tick's
controllers); the Jacobian is taken by central differences.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from plant.mjskeleton import integrate_pose, pose_difference
from plant.muscles import spring_stiffness

from .adaptive import AdaptiveDSCCentral
from .cfc import CFCCentral
from .closed_loop import ClosedLoop

__all__ = ["PeriodJacobian", "period_jacobian", "snapshot"]

#: Central-difference step in every local coordinate (rad, rad/s, N, N s).
STEP = 1e-6


@dataclass(frozen=True)
class PeriodJacobian:
    """The Jacobian ``J`` of one central period at time ``time`` and what its coordinates are."""

    time: float
    J: np.ndarray
    #: Per coordinate: ``(group, index)``, group one of "pose", "velocity" (index: the dof), "spindle", "spindle rate",
    #: "s1", "s2", "force integral", "force filter" (index: the muscle), "controller filter" (the dof) or
    #: "weights" (index: ``("joint", dof)`` or ``("muscle", i)``).
    labels: tuple
    #: Muscle forces (N) at the nominal point, and the largest ``|v|`` (V) per muscle over its period.
    forces: np.ndarray
    voltages: np.ndarray
    #: The muscle Jacobian ``L`` (m/rad) and the springs' stiffness (N/m) at the nominal point.
    L: np.ndarray
    stiffness: np.ndarray


def snapshot(closed: ClosedLoop) -> tuple:
    """The loop's whole state: the plant's, the muscle controllers' and the central controller's (with eq. 14's
    active set, the next distribution's warm start: a restored loop rounds as the run did, wherever it is restored)."""
    central = closed.central
    filtered = getattr(central, "omega_filtered", None)
    central_state = central.state.copy() if isinstance(central, AdaptiveDSCCentral) else (None if filtered is None else filtered.copy())
    return closed.plant.x.copy(), closed.muscle_states(), central_state, central.active_set.copy()


def _restore(closed: ClosedLoop, snapshot: tuple, time: float) -> None:
    x, muscles, central_state, active_set = snapshot
    closed.plant.set_state(x, time)
    closed.set_muscle_states(muscles)
    closed.central.active_set[:] = active_set
    if isinstance(closed.central, AdaptiveDSCCentral):
        closed.central.set_state(central_state)
    elif isinstance(closed.central, CFCCentral):
        closed.central.omega_filtered = None if central_state is None else central_state.copy()


class _Coordinates:
    """Local coordinates of the loop's state about a nominal snapshot."""

    def __init__(self, closed: ClosedLoop, nominal: tuple) -> None:
        rig = closed.plant.rig
        self.closed, self.nominal = closed, nominal
        self.rig = rig
        self.nq, self.nv, self.m = rig.nq, rig.nv, rig.n_muscles
        x, muscles, central_state, _ = nominal
        self.muscle_slots = [np.flatnonzero(np.isfinite(s if closed.force_law else s[:-1])) for s in muscles]
        labels: list[tuple[str, int | tuple[str, int]]] = [("pose", j) for j in range(self.nv)]
        labels += [("velocity", j) for j in range(self.nv)]
        labels += [("spindle", i) for i in range(self.m)] + [("spindle rate", i) for i in range(self.m)]
        names = ("force integral", "force filter") if closed.force_law else ("s1", "s2")
        labels += [(name, i) for i, slots in enumerate(self.muscle_slots) for name in names[: slots.size]]
        central = closed.central
        self.bases: list[np.ndarray] = []
        if isinstance(central, AdaptiveDSCCentral) and (central.adaptive.Gamma_JF > 0.0 or central.adaptive.Gamma_MF > 0.0):
            phi_jf = central.joint_activations(x[self.nq : self.nq + self.nv])
            phi_mf = central.tendon_net(closed.plant.f)
            n_jf = central.theta_jf.size
            for j in range(self.nv):
                basis = np.zeros(central_state.size)
                basis[j * phi_jf.shape[1] : (j + 1) * phi_jf.shape[1]] = _direction(phi_jf[j])
                self.bases.append(basis)
                labels.append(("weights", ("joint", j)))
            for i in range(self.m):
                basis = np.zeros(central_state.size)
                basis[n_jf + i * phi_mf.shape[1] : n_jf + (i + 1) * phi_mf.shape[1]] = _direction(phi_mf[i])
                self.bases.append(basis)
                labels.append(("weights", ("muscle", i)))
        self.filtered = isinstance(central, CFCCentral) and central_state is not None  # None before its first step: it starts at the measurement
        if self.filtered:
            labels += [("controller filter", j) for j in range(self.nv)]
        self.labels = tuple(labels)

    @property
    def size(self) -> int:
        return len(self.labels)

    def state(self, dx: np.ndarray) -> tuple:
        """The snapshot at ``nominal + dx`` (eq. 14's active set the nominal's)."""
        x, muscles, central_state, active_set = self.nominal
        nq, nv = self.nq, self.nv
        x = x.copy()
        integrate_pose(self.rig, x[:nq], dx[:nv])
        x[nq:] += dx[nv : 2 * nv + 2 * self.m]
        k = 2 * nv + 2 * self.m
        laws = []
        for s, slots in zip(muscles, self.muscle_slots):
            s = s.copy()
            s[slots] += dx[k : k + slots.size]
            k += slots.size
            laws.append(s)
        if self.bases:
            central_state = central_state + np.asarray(self.bases).T @ dx[k:]
        elif self.filtered:
            central_state = central_state + dx[k:]
        return x, laws, central_state, active_set

    def offset(self, snapshot: tuple, reference: tuple) -> np.ndarray:
        """Local coordinates of ``snapshot`` relative to ``reference``."""
        x, muscles, central_state, _ = snapshot
        x0, muscles0, central0, _ = reference
        nq = self.nq
        dq = pose_difference(self.rig, x[:nq], x0[:nq])
        parts = [dq, x[nq:] - x0[nq:]]
        parts += [(s - s0)[slots] for s, s0, slots in zip(muscles, muscles0, self.muscle_slots)]
        if self.bases:
            parts.append(np.asarray(self.bases) @ (central_state - central0))
        elif self.filtered:
            parts.append(central_state - central0)
        return np.concatenate(parts)


def period_jacobian(closed: ClosedLoop, k0: int, nominal: tuple) -> PeriodJacobian:
    """The Jacobian of one central period of ``closed`` from tick ``k0`` about the state ``nominal`` (a :func:`snapshot`; the loop's state is overwritten)."""
    t = k0 * closed.h
    _restore(closed, nominal, t)
    coordinates = _Coordinates(closed, nominal)
    rig = closed.plant.rig
    L = closed.plant.muscle_jacobian()
    forces = closed.plant.f.copy()
    stiffness = np.array([float(spring_stiffness(max(f, 0.0), rig.muscle_parameters(i))) for i, f in enumerate(forces)])
    voltages = np.zeros(rig.n_muscles)
    for k in range(k0, k0 + closed.every):
        closed.tick(k)
        voltages = np.maximum(voltages, np.abs(closed.v))
    n = coordinates.size
    J = np.empty((n, n))

    def image(dx: np.ndarray) -> tuple:
        _restore(closed, coordinates.state(dx), t)
        closed.period(k0)
        return snapshot(closed)

    for i in range(n):
        e = np.zeros(n)
        e[i] = STEP
        plus, minus = image(e), image(-e)
        J[:, i] = coordinates.offset(plus, minus) / (2.0 * STEP)
    return PeriodJacobian(t, J, coordinates.labels, forces, voltages, L, stiffness)


def _direction(activations: np.ndarray) -> np.ndarray:
    """Unit vector along a network's activations (scaled first: far from every centre they underflow when squared)."""
    peak = float(np.max(activations))
    if peak == 0.0:  # every neuron silent: no direction couples to the loop; any unit vector will do
        return np.eye(activations.size)[int(np.argmax(activations))]
    direction = activations / peak
    return direction / np.linalg.norm(direction)

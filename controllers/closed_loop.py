"""One closed loop (plant, central controller, muscle controllers) stepped as the master steps it.

Every 1 ms tick at time ``t``, in Gauss-Seidel order: the reference and the central controller
(when their 5 ms period divides the tick) from the plant's outputs at ``t``; the muscle
controllers from the central outputs (held between central steps) and the plant's outputs at
``t``; then the plant over ``[t, t + 1 ms)`` with the muscle voltages held. The direct runs
(:func:`cosim.direct.run_direct`) and the sampled-data stability analysis
(:func:`controllers.stability.loop_stability`) both step this object, so they analyse and run
the same loop.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from plant import Plant, PlantDiverged, Rig

from .adaptive import AdaptiveDSCCentral
from .cfc import CFCCentral, ForceController
from .divergence import Divergence, error_bounds
from .dsc import DSCCentral, DSCMuscle
from .gain_sets import AdaptiveGains, CFCGains, DSCGains
from .orientation import joint_errors

__all__ = ["CENTRAL_EVERY", "LOOPS", "PLANT_STEP", "ClosedLoop"]

LOOPS = ("cfc", "dsc", "adsc")
#: The plant's and the muscle controllers' step (s).
PLANT_STEP = 1e-3
#: Plant steps per central step: the central controller and the reference run at 5 ms.
CENTRAL_EVERY = 5


class ClosedLoop:
    """``loop`` (``"cfc"``, ``"dsc"``, ``"adsc"``) on ``plant_rig``, the controllers modelling ``model_rig``.

    ``trajectory`` has ``at(t) -> (alpha_d, omega_d, omega_dot_d)``. The plant starts at rest in
    its pretension equilibrium at ``alpha0`` (default: the trajectory's start). Gains default to
    the classes' defaults.
    """

    def __init__(
        self,
        loop: str,
        plant_rig: Rig,
        model_rig: Rig,
        trajectory,
        cfc: CFCGains | None = None,
        dsc: DSCGains | None = None,
        adaptive: AdaptiveGains | None = None,
        alpha0=None,
        central_step: float = CENTRAL_EVERY * PLANT_STEP,
        muscle_step: float = PLANT_STEP,
    ) -> None:
        if loop not in LOOPS:
            raise ValueError(f"loop must be one of {LOOPS}, got {loop!r}")
        self.loop = loop
        self.trajectory = trajectory
        self.h = float(muscle_step)
        ratio = central_step / muscle_step
        if not (ratio >= 1.0 and abs(ratio - round(ratio)) < 1e-9):
            raise ValueError(f"the central step ({central_step:g} s) must be a whole multiple of the muscle step ({muscle_step:g} s)")
        self.every = round(ratio)
        self.plant = Plant(plant_rig, alpha0=trajectory.at(0.0)[0] if alpha0 is None else alpha0)
        drives = [model_rig.muscle_parameters(i) for i in range(plant_rig.n_muscles)]
        self.central: CFCCentral | DSCCentral
        #: The muscle controllers of the loop, one bank of every muscle stepped by one call: CFC's force
        #: controllers or DSC's muscle-level laws (a muscle computes the same numbers alone or in a bank).
        self.bank: ForceController | DSCMuscle = ForceController(drives, cfc, n=len(drives)) if loop == "cfc" else DSCMuscle(drives, dsc, n=len(drives))
        #: Whether the muscle controllers are CFC's force controllers (else DSC's muscle-level laws).
        self.force_law = isinstance(self.bank, ForceController)
        if loop == "cfc":
            self.central = CFCCentral(model_rig, cfc)
        else:
            self.central = DSCCentral(model_rig, dsc) if loop == "dsc" else AdaptiveDSCCentral(model_rig, dsc, adaptive)
        m = plant_rig.n_muscles
        #: The voltages the muscle controllers gave on the last tick (V).
        self.v = np.zeros(m)
        #: The central controller's held outputs: ``f_d`` (CFC) or ``phi1`` and ``phi2_ffw`` (DSC).
        self.held: tuple[np.ndarray, ...] = (np.zeros(m),) if loop == "cfc" else (np.zeros(m), np.zeros(m))
        self.alpha_d, self.omega_d, self.omega_dot_d = trajectory.at(0.0)

    @property
    def central_step(self) -> float:
        return self.every * self.h

    def central_tick(self, t: float) -> None:
        """The reference and the central controller at time ``t`` (s), from the plant's outputs."""
        p, central = self.plant, self.central
        self.alpha_d, self.omega_d, self.omega_dot_d = self.trajectory.at(t)
        if isinstance(central, CFCCentral):
            self.held = (central.step(p.alpha, p.omega, self.alpha_d, self.omega_d, self.omega_dot_d, self.central_step),)
        else:
            self.held = central.step(p.alpha, p.omega, p.f, self.alpha_d, self.omega_d, self.omega_dot_d, self.central_step)

    def muscle_states(self) -> list[np.ndarray]:
        """Each muscle's controller state as the law of that muscle alone holds it (force: the integral and the
        filter; DSC: ``s1``, ``s2`` and whether the filters have started), copies."""
        b = self.bank
        if isinstance(b, ForceController):
            return list(np.column_stack([b.integral, b.filtered]))
        return list(np.column_stack([b.s1, b.s2, np.full(b.n, float(b.started))]))

    def set_muscle_states(self, states) -> None:
        """Set every muscle's controller state (rows as :meth:`muscle_states` gives them; DSC's filters start together)."""
        b, rows = self.bank, np.asarray(states, dtype=float).reshape(len(states), -1)
        if isinstance(b, ForceController):
            b.integral[:], b.filtered[:] = rows[:, 0], rows[:, 1]
        else:
            b.s1[:], b.s2[:] = rows[:, 0], rows[:, 1]
            b.started = bool(rows[0, -1])

    def muscle_tick(self) -> np.ndarray:
        """The muscle controllers from the held central outputs and the plant's outputs: :attr:`v` (V)."""
        p, bank = self.plant, self.bank
        if isinstance(bank, ForceController):
            self.v[:] = bank.step(self.held[0], p.f, self.h)
        else:
            self.v[:] = bank.step(self.held[0], self.held[1], p.f, p.theta_dot, self.h)
        return self.v

    def control(self, k: int) -> np.ndarray:
        """The controllers of tick ``k`` (time ``k h``): the central one when its period divides ``k``, then the muscles'.

        The central tick's reference is sampled at ``(k - every) h + central_step`` (:meth:`reference_time`), the time a Reference FMU
        stepped from the previous central tick reports (FMI's ``t + h``), which differs from ``k h`` in the
        last bit at a third of the ticks: so the direct loop and the loop through the FMUs compute alike."""
        if k % self.every == 0:
            self.central_tick(self.reference_time(k))
        return self.muscle_tick()

    def reference_time(self, k: int) -> float:
        """The time (s) at which the reference of central tick ``k`` is sampled (:meth:`control`)."""
        return 0.0 if k == 0 else (k - self.every) * self.h + self.central_step

    def tick(self, k: int) -> None:
        """Tick ``k``: the controllers, then the plant over one muscle step."""
        self.control(k)
        self.plant.step(self.v, self.h)

    def run(self, ticks: int, sample: Callable[[float], bool | None] | None = None, before: Callable[[int], None] | None = None) -> float | None:
        """Ticks ``0 .. ticks - 1``: ``before(k)`` first (when given), then the controllers, ``sample(t)`` at every
        central tick, then the plant. A ``sample`` that returns True stops the run there.

        Returns the time (s) at which the plant's state became non-finite, where the run stopped, or None.
        """
        for k in range(ticks):
            if before is not None:
                before(k)
            self.control(k)
            if sample is not None and k % self.every == 0 and sample(k * self.h):
                return None
            try:
                self.plant.step(self.v, self.h)
            except PlantDiverged:
                return (k + 1) * self.h
        return None

    def run_judged(self, ticks: int, before: Callable[[int], None] | None = None) -> tuple[float | None, list[float]]:
        """:meth:`run` judged by the rule of a lost run (:class:`~controllers.divergence.Divergence` on the plant's
        rig) at every central tick, stopping when it is lost.

        Returns the time (s) at which the run lost its trajectory or its state became non-finite (or None),
        and the position error ``e`` (rad) of every central tick it ran; :attr:`judged` keeps the rule's
        record (``saturated_fraction`` in its ``result()``).
        """
        rig = self.plant.rig
        rule = Divergence(error_bounds(rig), rig.muscle["V_max"])
        errors: list[float] = []

        def sample(t: float) -> bool:
            error = joint_errors(rig.joints, self.plant.alpha[None], self.alpha_d[None])
            errors.append(float(np.linalg.norm(error)))
            rule.update([t], error, self.v[None])
            return rule.at is not None

        blew_up = self.run(ticks, sample, before)
        self.judged = rule
        return (rule.at if blew_up is None else (rule.at or blew_up)), errors

    def period(self, k0: int) -> None:
        """One central period from tick ``k0`` (a multiple of :attr:`every`)."""
        for k in range(k0, k0 + self.every):
            self.tick(k)

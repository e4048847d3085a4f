"""The closed loops with the library called directly, no FMI: same step sizes and order as the master.

Every 1 ms tick at time ``t``, in Gauss-Seidel order: the reference and the
central controller (when their 5 ms period divides the tick) from the plant's
outputs at ``t``; the muscle controllers from the central outputs (held) and
the plant's outputs at ``t``; then the plant over ``[t, t + 1 ms)``. Samples
every 5 ms and at the stop time, where nothing steps, as :mod:`cosim.master`.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from controllers import ReferenceTrajectory
from controllers.adaptive import AdaptiveDSCCentral
from controllers.cfc import CFCCentral, ForceController
from controllers.dsc import DSCCentral, DSCMuscle
from controllers.gains import AdaptiveGains, CFCGains, DSCGains
from controllers.orientation import rotation_angle
from plant import Plant, RigParameters

__all__ = ["DirectResult", "run_direct", "LOOPS"]

LOOPS = ("cfc", "dsc", "adsc")
PLANT_STEP = 1e-3
CENTRAL_EVERY = 5  # central controller and reference at 5 ms


@dataclass
class DirectResult:
    """Time series sampled at the central rate (200 Hz) and the controller objects at the end."""

    time: np.ndarray
    alpha: np.ndarray
    omega: np.ndarray
    alpha_d: np.ndarray
    omega_d: np.ndarray
    v: np.ndarray
    f: np.ndarray
    controllers: dict = field(default_factory=dict)

    @property
    def angle_error(self) -> np.ndarray:
        """Rotation angle between actual and desired orientation (rad)."""
        return np.array([rotation_angle(a, d) for a, d in zip(self.alpha, self.alpha_d)])


def run_direct(
    loop: str,
    friction: str = "low",
    stop_time: float = 15.0,
    trajectory: ReferenceTrajectory | None = None,
    plant_params: RigParameters | None = None,
    controller_params: RigParameters | None = None,
    cfc: CFCGains | None = None,
    dsc: DSCGains | None = None,
    adaptive: AdaptiveGains | None = None,
) -> DirectResult:
    """Run one closed loop (``"cfc"``, ``"dsc"`` or ``"adsc"``) from rest for ``stop_time`` seconds."""
    if loop not in LOOPS:
        raise ValueError(f"loop must be one of {LOOPS}, got {loop!r}")
    plant_params = plant_params or RigParameters.reference(friction)
    controller_params = controller_params or RigParameters()
    trajectory = trajectory or ReferenceTrajectory()
    plant = Plant(plant_params, alpha0=trajectory.at(0.0)[0])
    m = plant_params.n_muscles
    if loop == "cfc":
        central = CFCCentral(controller_params, cfc)
        muscles = [ForceController(controller_params, cfc) for _ in range(m)]
    else:
        central = DSCCentral(controller_params, dsc) if loop == "dsc" else AdaptiveDSCCentral(controller_params, dsc, adaptive)
        muscles = [DSCMuscle(controller_params, dsc) for _ in range(m)]
    n_ticks = int(round(stop_time / PLANT_STEP))
    rows = {k: [] for k in ("time", "alpha", "omega", "alpha_d", "omega_d", "v", "f")}
    v = np.zeros(m)
    def record(t):
        for name, value in (("time", t), ("alpha", plant.alpha), ("omega", plant.omega), ("alpha_d", alpha_d), ("omega_d", omega_d), ("v", v), ("f", plant.f)):
            rows[name].append(np.array(value, dtype=float))

    for k in range(n_ticks):
        t = k * PLANT_STEP
        if k % CENTRAL_EVERY == 0:
            alpha_d, omega_d, omega_dot_d = trajectory.at(t)
            if loop == "cfc":
                f_d = central.step(plant.alpha, plant.omega, alpha_d, omega_d, omega_dot_d)
            else:
                phi1, phi2_ffw = central.step(plant.alpha, plant.omega, plant.f, alpha_d, omega_d, omega_dot_d, CENTRAL_EVERY * PLANT_STEP)
        for i, muscle in enumerate(muscles):
            if loop == "cfc":
                v[i] = muscle.step(f_d[i : i + 1], plant.f[i : i + 1], PLANT_STEP)[0]
            else:
                v[i] = muscle.step(phi1[i : i + 1], phi2_ffw[i : i + 1], plant.f[i : i + 1], plant.theta_dot[i : i + 1], PLANT_STEP)[0]
        if k % CENTRAL_EVERY == 0:
            record(t)
        plant.step(v, PLANT_STEP)
    alpha_d, omega_d, _ = trajectory.at(n_ticks * PLANT_STEP)
    record(n_ticks * PLANT_STEP)  # the stop time: recorded, nothing steps
    return DirectResult(**{k: np.array(val) for k, val in rows.items()}, controllers={"central": central, "muscles": muscles})

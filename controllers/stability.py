"""Stability of a loop on a rig: the sampled-data loop as it runs, and the paper's conditions (28)-(32).

:func:`loop_stability` analyses the loop as it runs: it runs it (the multi-rate, sampled-data
closed loop: plant with its RK4 substeps, muscle controllers at their rate, the central
controller at its rate, zero-order holds between them) and linearises it about its own states
at poses along the trajectory (:mod:`controllers.linearisation`). Per pose: the spectral radius
of the map over one central period, its mode's frequency and where it lives, and the margins to
the voltage and force limits. Verdict (:meth:`LoopStability.reason`): whether the loop keeps its
trajectory is its run's (the run's rule, :class:`controllers.divergence.Divergence`): **lost**
when the run loses it. A run that keeps it is **stable** when its worst mode, growing at each
pose's rate for the time the run spends there, grows at most :data:`AMPLIFICATION_LOST`-fold
over every stretch of the trajectory (growth and decay of consecutive poses both counted: a few
growing poses between decaying ones are a transient), and **marginal** when it grows more: the
linearised loop would amplify a small perturbation, and the nonlinear loop (slack muscles,
drives at their limits, the friction's switching) holds it within the run's bound, with the
run's largest error stated. Poses where a drive is saturated (a voltage at its limit over the
period) are left out of the growth and named: a saturated drive is open loop, and its
linearisation is of the open loop; whether the loop comes back from a saturation is what the run
answers.

The conditions of Lemma 1 (below) are sufficient conditions of the continuous, unsaturated loop
with exact derivatives; they say nothing of the sampled loop and are reported beside it as that.

Lemma 1 for a DSC gain set on a rig:

``mu1 <= k_e / (c1 lambda_max(L L^T) + 1)`` (28), ``mu2 <= k_e / (c2 g1^2 + 1)`` (29),
``K_d H >= 1 / (4 c1)`` (30), ``Lambda2 >= 1 / (4 c2)`` (31), ``Lambda3 >= 0`` (32),
for design constants ``c1, c2, k_e > 0``. ``L L^T`` and ``H`` are taken at their worst over
the poses of the reference trajectory, ``g1 = K r_s`` at its largest over the muscles.
``cosim check dsc [--rig R]`` prints the check for the rig's default gains.

The conditions can always be met by a large enough ``k_e``: (30) and (31) fix
the largest admissible ``c1, c2``, and (28)-(29) then give the smallest ``k_e``.
The ultimate bound of the proof grows with ``k_e^2``, so that smallest ``k_e`` is
the figure of merit reported here.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from plant import RigParameters
from plant.statics import drive_force_limit

from .adaptive import AdaptiveDSCCentral
from .gain_sets import LOOP_GAINS, AdaptiveGains, CFCGains, DSCGains
from .model import RigModel
from .trajectory import RigTrajectory

__all__ = ["AMPLIFICATION_LOST", "SATURATED_SHARE", "SPREAD_RUNS", "LoopStability", "PoseStability", "StabilityCheck", "check_stability", "loop_stability"]

#: The loop is lost when its worst mode would grow by more than this factor along the trajectory.
AMPLIFICATION_LOST = 1000.0
#: A pose whose largest voltage share reaches this is saturated (:attr:`PoseStability.saturated`).
SATURATED_SHARE = 0.999
#: Runs from the initial pose nudged by one unit in the last place, for the loop's own spread (:attr:`LoopStability.spread`).
SPREAD_RUNS = 2
#: The spread is stated when the nudged runs' mean errors differ by more than this share of the largest.
SPREAD_SHOWN = 1e-9
#: Poses analysed along the trajectory, every ... s of it.
POSE_SPACING = 0.25


@dataclass(frozen=True)
class StabilityCheck:
    """Which of the conditions (28)-(32) hold for given ``c1, c2, k_e``."""

    c1: float
    c2: float
    k_e: float
    max_LLt: float
    conditions: dict[str, bool]
    k_e_min: float

    @property
    def holds(self) -> bool:
        return all(self.conditions.values())

    def report(self, verbose: bool = False) -> str:
        """The table (every second of the trajectory, and every pose where the worst mode grows; all poses with ``verbose``), the verdict, and (28)-(32)."""
        lines = [f"c1 = {self.c1:.4g}, c2 = {self.c2:.4g}, k_e = {self.k_e:.4g} (smallest admissible k_e {self.k_e_min:.4g}), max eig L L^T = {self.max_LLt:.4g} m^2"]
        lines += [f"  ({name}) {'holds' if ok else 'FAILS'}" for name, ok in self.conditions.items()]
        return "\n".join(lines)


def check_stability(
    gains: DSCGains | None = None,
    params: RigParameters | None = None,
    c1: float | None = None,
    c2: float | None = None,
    k_e: float | None = None,
    trajectory=None,
    rig=None,
) -> StabilityCheck:
    """Check (28)-(32); by default with the largest ``c1, c2`` that (30), (31) admit and the smallest ``k_e``.

    ``rig`` (a rig, name or path) or ``params`` (the paper rig's parameters) is the rig; default the paper rig.
    """
    gains = gains or DSCGains()
    model = RigModel(rig if rig is not None else (params or RigParameters()))
    trajectory = trajectory or RigTrajectory(model.rig)
    terms = [model.terms(trajectory.at(t)[0]) for t in np.linspace(0, trajectory.duration, 61)]
    max_llt = max(np.linalg.eigvalsh(t.L @ t.L.T)[-1] for t in terms)
    kd_min = min(float(np.linalg.eigvalsh(gains.K_d * t.H)[0]) for t in terms)
    c1 = 1.0 / (4.0 * kd_min) if c1 is None else c1
    c2 = 1.0 / (4.0 * gains.Lambda2) if c2 is None else c2
    g1 = float(np.max(model.rig.drive.g1))
    k_e_min = max(gains.mu1 * (c1 * max_llt + 1.0), gains.mu2 * (c2 * g1 * g1 + 1.0))
    k_e = k_e_min if k_e is None else k_e
    tol = 1e-12
    conditions = {
        "28": gains.mu1 <= k_e / (c1 * max_llt + 1.0) * (1 + tol),
        "29": gains.mu2 <= k_e / (c2 * g1 * g1 + 1.0) * (1 + tol),
        "30": kd_min >= (1.0 / (4.0 * c1)) * (1 - tol),
        "31": gains.Lambda2 >= (1.0 / (4.0 * c2)) * (1 - tol),
        "32": gains.Lambda3 >= 0.0,
    }
    return StabilityCheck(c1, c2, k_e, float(max_llt), conditions, float(k_e_min))


@dataclass(frozen=True)
class PoseStability:
    """The linearised loop at one point of its run."""

    time: float
    #: Spectral radius of the map over one central period (stable below 1).
    radius: float
    #: Frequency (Hz) of the worst mode, up to half the central rate.
    frequency: float
    #: Joints and muscles the worst mode moves most (at least half of its largest joint velocity or muscle force).
    joints: tuple[str, ...]
    muscles: tuple[str, ...]
    #: Largest share of a muscle's voltage limit used over the period, and of its force limit (:func:`plant.statics.drive_force_limit`).
    voltage_share: float
    force_share: float
    period: float

    @property
    def saturated(self) -> bool:
        """Whether a drive's voltage sat at its limit during the period (the linearisation is then of an open loop)."""
        return self.voltage_share >= SATURATED_SHARE

    @property
    def growth(self) -> float:
        """Growth rate of the worst mode (1/s): ``ln(radius) / period``; negative when it decays."""
        return math.log(self.radius) / self.period

    @property
    def per_second(self) -> float:
        """The worst mode's growth factor over one second (at most 1e304)."""
        return math.exp(min(self.growth, 700.0))


@dataclass(frozen=True)
class LoopStability:
    """:func:`loop_stability`'s result: the run, the linearised loop per pose, and the verdict."""

    loop: str
    rig: str
    poses: tuple[PoseStability, ...]
    #: Growth factor of the worst mode over the stretch of unsaturated poses where it grows most (:func:`_amplification`).
    amplification: float
    central_step: float
    muscle_step: float
    #: When the run lost its trajectory (:class:`controllers.divergence.Divergence`), or None; and its mean error (rad).
    lost_at: float | None
    mean_error: float
    conditions: StabilityCheck | None = None
    #: The mean errors (rad) of the same run from its initial pose nudged by one unit in the last place
    #: (:data:`SPREAD_RUNS` runs): the loop's own spread under one rounding.
    spread: tuple[float, ...] = ()
    #: The run's largest position error ``|e|`` (rad) and when (s).
    largest_error: float = 0.0
    largest_at: float = 0.0

    @property
    def worst(self) -> PoseStability:
        """The pose of the largest radius among the unsaturated ones (all, when every pose is saturated)."""
        return max([p for p in self.poses if not p.saturated] or self.poses, key=lambda p: p.radius)

    @property
    def saturated_times(self) -> tuple[float, ...]:
        return tuple(p.time for p in self.poses if p.saturated)

    @property
    def kept(self) -> bool:
        """Whether the run kept its trajectory (the verdict is stable or marginal; ``cosim check`` exits 0)."""
        return self.lost_at is None

    @property
    def stable(self) -> bool:
        """Kept, and no mode of the linearised loop grows more than :data:`AMPLIFICATION_LOST`-fold along the trajectory."""
        return self.kept and self.amplification <= AMPLIFICATION_LOST

    @property
    def marginal(self) -> bool:
        """Kept, while a mode of the linearised loop grows more than :data:`AMPLIFICATION_LOST`-fold: the nonlinear loop holds it."""
        return self.kept and not self.stable

    def reason(self) -> str:
        """One line: the verdict, and where and how the loop is lost."""
        worst = self.worst
        mode = (
            f"worst at t = {worst.time:.2f} s, radius {worst.radius:.4f} per {1e3 * worst.period:g} ms (x{worst.per_second:.3g} per s), "
            f"{worst.frequency:.1f} Hz, in joints {', '.join(worst.joints) or '-'} and muscles {', '.join(worst.muscles) or '-'}"
        )
        if self.lost_at is not None:
            return f"lost: the loop lost its trajectory at t = {self.lost_at:.2f} s; before that, {mode}"
        saturated = self.saturated_times
        open_loop = (
            f"; saturated at {len(saturated)} of {len(self.poses)} poses (t = {saturated[0]:.2f}-{saturated[-1]:.2f} s: open loop there, which the linearisation does not judge; the run came back)"
            if saturated
            else ""
        )
        if self.marginal:
            first = next(p for p in self.poses if p.radius > 1.0 and not p.saturated)
            return (
                f"marginal: the loop keeps its trajectory (mean error {self.mean_error:.3g} rad{self._spread()}, largest {self.largest_error:.3g} rad at t = {self.largest_at:.2f} s) "
                f"while a mode of its linearisation grows from t = {first.time:.2f} s (x{self.amplification:.3g} along the trajectory), held by the nonlinear loop; {mode}{open_loop}"
            )
        slow = "" if worst.radius <= 1.0 else f"; a slow mode grows near t = {worst.time:.2f} s (x{worst.per_second:.3g} per s, x{self.amplification:.3g} along the trajectory)"
        return f"stable along the trajectory (mean error {self.mean_error:.3g} rad{self._spread()}): largest radius {worst.radius:.4f} at t = {worst.time:.2f} s{slow}{open_loop}"

    def _spread(self) -> str:
        """``, 0.00275-0.00281 from the start nudged by one ulp`` when the nudged runs differ from this one by more
        than :data:`SPREAD_SHOWN` of its mean error (a loop that does not amplify the rounding differs in the last digits)."""
        errors = (self.mean_error, *self.spread)
        if len(errors) < 2 or max(errors) - min(errors) <= SPREAD_SHOWN * max(errors):
            return ""
        return f", {min(errors):.3g}-{max(errors):.3g} from its start nudged by one ulp: gain sets closer than {max(errors) - min(errors):.2g} rad are not told apart"

    def report(self, verbose: bool = False) -> str:
        """The table (every second, and every pose where the worst mode grows; all poses with ``verbose``), the verdict, and (28)-(32)."""
        lines = [
            f"loop {self.loop} on rig {self.rig!r}: central step {1e3 * self.central_step:g} ms, muscle step {1e3 * self.muscle_step:g} ms",
            "   t (s)   radius  growth (1/s)  mode (Hz)  |v|/V_max  f/f_max  joints / muscles of the worst mode",
        ]
        shown = {id(self.worst)} | {id(p) for p in self.poses if p.radius > 1.0}
        step = max(1, round(1.0 / (self.poses[1].time - self.poses[0].time))) if len(self.poses) > 1 else 1
        for k, p in enumerate(self.poses):
            if verbose or k % step == 0 or id(p) in shown:
                lines.append(f"  {p.time:6.2f}  {p.radius:7.4f}  {p.growth:12.2f}  {p.frequency:9.1f}  {p.voltage_share:9.2f}  {p.force_share:7.2f}  {', '.join(p.joints)} / {', '.join(p.muscles)}")
        lines.append(f"verdict: {self.reason()}")
        if self.conditions is not None:
            lines.append("conditions (28)-(32) of Lemma 1 (sufficient for the continuous, unsaturated loop; not a verdict on this sampled loop):")
            lines.append("  " + self.conditions.report().replace("\n", "\n  "))
        return "\n".join(lines)


def _mode_location(pj, vector: np.ndarray, rig) -> tuple[tuple[str, ...], tuple[str, ...]]:
    """Joints (by pose and velocity) and muscles (by force ``K (L dq + r_s dtheta)``) with at least half the largest share."""
    nv, m = rig.nv, rig.n_muscles
    dq, dqdot, dtheta = vector[:nv], vector[nv : 2 * nv], vector[2 * nv : 2 * nv + m]
    joint_share = np.array([np.linalg.norm(dqdot[j.dof : j.dof + j.nv]) + np.linalg.norm(dq[j.dof : j.dof + j.nv]) for j in rig.joints])
    force = np.abs(pj.stiffness * (pj.L @ dq + rig.muscle["r_s"] * dtheta))
    joints = tuple(j.name for j, share in zip(rig.joints, joint_share) if share >= 0.5 * joint_share.max() > 0.0)
    muscles = tuple(rig.muscle_names[i] for i in np.flatnonzero(force >= 0.5 * force.max()) if force.max() > 0.0)
    return joints, muscles


def loop_stability(
    loop: str,
    rig="paper",
    friction: str | None = None,
    cfc: CFCGains | None = None,
    dsc: DSCGains | None = None,
    adaptive: AdaptiveGains | None = None,
    trajectory=None,
    central_step: float = 5e-3,
    muscle_step: float = 1e-3,
    spacing: float = POSE_SPACING,
    stop_time: float | None = None,
    spread_runs: int = SPREAD_RUNS,
    executor=None,
    batches: int = 2,
) -> LoopStability:
    """Analyse ``loop`` (``"cfc"``, ``"dsc"``, ``"adsc"``) on ``rig`` at ``friction`` as it runs.

    The loop runs its trajectory (default: the rig's, :func:`controllers.feasibility.default_trajectory`;
    up to ``stop_time``, default its duration) from rest, judged by the rule of
    :class:`controllers.divergence.Divergence`; every ``spacing`` s of the run (until it is lost)
    its state is the nominal point of the Jacobian of one central period
    (:func:`controllers.linearisation.period_jacobian`); ``spread_runs`` more runs from the initial pose
    nudged by one ulp give the loop's own spread (:attr:`LoopStability.spread`). The gains the loop takes are required
    (:data:`controllers.gain_sets.LOOP_GAINS`; the rig's defaults:
    ``controllers.gains.rig_gains(rig).for_loop(loop)``); ``central_step`` and ``muscle_step`` (s) are the loop's
    rates (the system description's step sizes). Verdict (:meth:`LoopStability.reason`): lost when the
    run loses its trajectory; else stable when its worst mode, growing at each pose's rate for the time
    the run spends there, grows at most :data:`AMPLIFICATION_LOST`-fold, and marginal when it grows more.

    Friction is not linearised (the run has it): breakaway and Coulomb friction switch with the
    sign of the velocity, and the Stribeck curve's falling branch, frozen at a pose where the
    motion passes slowly through it, looks like a lasting negative damping that a tracking motion
    crosses in milliseconds. The Jacobians are of the plant without the friction that switches
    (breakaway and Coulomb joint friction, Coulomb tendon friction); viscous damping and the
    tendons' constant loss (eq. 58's loss reading, a factor on the force) stay. Likewise the adaptive DSC's
    adaptive part: its learned compensation switches with the velocity through the narrow neurons
    near rest as the friction it learns does, and its learning with the dead zone, so that
    linearised they look like a huge velocity feedback and a learning loop that grows while the
    runs stay on track (the paper rig and the arm at both presets). The adaptive DSC is linearised
    at the states of its own run with its learning off, its tendon networks as they are (smooth in
    the force; they compensate the tendon loss) and its joint networks held at the run's velocity;
    the adaptive laws' nonlinear failures (the switching driving the voltages into their limits)
    show in that run.

    ``executor`` (a ``concurrent.futures.Executor``: a process pool, a Dask client's ``get_executor()``)
    runs the nudged runs while the run itself goes on here, then the linearisations in ``batches``
    batches (one per worker); the result is the same to the bit as without it.
    """
    from plant import load_rig

    from .closed_loop import ClosedLoop
    from .feasibility import default_trajectory
    from .linearisation import snapshot

    missing = [name for name, gains in {"cfc": cfc, "dsc": dsc, "adaptive": adaptive}.items() if gains is None and name in LOOP_GAINS.get(loop, ())]
    if missing:
        raise ValueError(f"loop_stability({loop!r}): give {', '.join(f'{m}=' for m in missing)} (the rig's defaults: controllers.gains.rig_gains(rig).for_loop({loop!r}))")
    model_rig = load_rig(rig)
    plant_rig = model_rig.with_friction(friction)
    trajectory = trajectory or default_trajectory(model_rig).trajectory
    setting = (loop, plant_rig, model_rig, trajectory, (cfc, dsc, adaptive), central_step, muscle_step)
    actual = ClosedLoop(loop, plant_rig, model_rig, trajectory, cfc, dsc, adaptive, central_step=central_step, muscle_step=muscle_step)
    duration = float(getattr(trajectory, "duration", 15.0)) if stop_time is None else float(stop_time)
    every = actual.every
    ticks = round(duration / actual.h) + 1
    nudged = [np.array(actual.plant.alpha0, dtype=float) for _ in range(spread_runs)]
    for k, alpha0 in enumerate(nudged, start=1):  # the last entry (a hinge angle or a quaternion's) moved by k units in the last place of 1
        alpha0[-1] += k * np.spacing(1.0)
    spread_runs_ahead = [executor.submit(_nudged_error, setting, alpha0, ticks) for alpha0 in nudged] if executor is not None else []
    wanted = {every * round(t / central_step) for t in np.arange(0.0, duration + 1e-9, spacing)}
    nominal: dict[int, tuple] = {}

    def before(k: int) -> None:
        if k in wanted:
            nominal[k] = snapshot(actual)

    lost_at, errors = actual.run_judged(ticks, before)
    largest = int(np.argmax(errors))
    points = [(k, nominal[k]) for k in sorted(k for k in nominal if lost_at is None or k * actual.h < lost_at)]
    if executor is None:
        spread = tuple(_nudged_error(setting, alpha0, ticks) for alpha0 in nudged)
        poses = _linearised(setting, points)
    else:
        shares = max(1, min(len(points), int(batches)))
        ahead = [executor.submit(_linearised, setting, points[b::shares]) for b in range(shares)]
        spread = tuple(float(f.result()) for f in spread_runs_ahead)
        poses = sorted((p for f in ahead for p in f.result()), key=lambda p: p.time)
    times = np.array([p.time for p in poses])
    dwell = np.diff(np.concatenate([[times[0]], 0.5 * (times[1:] + times[:-1]), [times[-1]]])) if len(times) > 1 else np.array([spacing])
    amplification = _amplification([(p.growth, d) for p, d in zip(poses, dwell) if not p.saturated])
    conditions = check_stability(dsc, rig=model_rig, trajectory=trajectory) if loop != "cfc" else None
    return LoopStability(
        loop, model_rig.name, tuple(poses), amplification, actual.central_step, actual.h, lost_at, float(np.mean(errors)), conditions, spread, float(errors[largest]), largest * actual.central_step
    )


def _nudged_error(setting: tuple, alpha0: np.ndarray, ticks: int) -> float:
    """Mean error (rad) over ``ticks`` of the loop of ``setting`` run from the initial pose ``alpha0`` (its own, nudged)."""
    from .closed_loop import ClosedLoop

    loop, plant_rig, model_rig, trajectory, (cfc, dsc, adaptive), central_step, muscle_step = setting
    nudged = ClosedLoop(loop, plant_rig, model_rig, trajectory, cfc, dsc, adaptive, alpha0=alpha0, central_step=central_step, muscle_step=muscle_step)
    return float(np.mean(nudged.run_judged(ticks)[1]))


def _linearised(setting: tuple, points: list) -> list[PoseStability]:
    """The linearised loop of ``setting`` (without the friction that switches, the adaptive laws' learning off) at each
    ``(tick, snapshot)`` of its run in ``points``."""
    from .closed_loop import ClosedLoop
    from .linearisation import period_jacobian

    loop, plant_rig, model_rig, trajectory, (cfc, dsc, adaptive), central_step, muscle_step = setting
    frozen = None if adaptive is None else adaptive.replace(Gamma_JF=0.0, Gamma_MF=0.0, Sigma=0.0)
    smooth = ClosedLoop(loop, _smooth(plant_rig), model_rig, trajectory, cfc, dsc, frozen, central_step=central_step, muscle_step=muscle_step)
    f_max = drive_force_limit(plant_rig)
    v_max = plant_rig.muscle["V_max"]
    poses = []
    for k0, state in points:
        if isinstance(smooth.central, AdaptiveDSCCentral):  # the joint networks' compensation held at the run's velocity: it switches with its sign
            smooth.central.hold_joint_activations(state[0][model_rig.nq : model_rig.nq + model_rig.nv])
        pj = period_jacobian(smooth, k0, state)
        values, vectors = np.linalg.eig(pj.J)
        worst = int(np.argmax(np.abs(values)))
        joints, muscles = _mode_location(pj, vectors[:, worst], plant_rig)
        radius = max(float(abs(values[worst])), 1e-300)
        frequency = abs(float(np.angle(values[worst]))) / (2.0 * math.pi * smooth.central_step)
        poses.append(PoseStability(pj.time, radius, frequency, joints, muscles, float(np.max(pj.voltages / v_max)), float(np.max(pj.forces / f_max)), smooth.central_step))
    return poses


def _amplification(growths: list[tuple[float, float]]) -> float:
    """The largest growth factor of the worst mode over a stretch of consecutive poses, ``exp(max over
    stretches of sum growth x dwell)`` (1 when every pose decays), from (growth (1/s), dwell (s)) pairs."""
    best = running = 0.0
    for growth, dwell in growths:
        running = max(0.0, running + growth * dwell)
        best = max(best, running)
    return math.exp(min(best, 700.0))


def _smooth(rig):
    """The plant linearised: without the friction that switches with the sign of a velocity (breakaway and
    Coulomb joint friction, Coulomb tendon friction); viscous damping and the tendons' constant loss stay."""
    smooth = rig.replace(tau_s=0.0, tau_c=0.0)
    return smooth.replace(mu_c=0.0) if rig.tendon_friction == "coulomb" else smooth

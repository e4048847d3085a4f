"""The closed loops with the library called directly, no FMI: same step sizes and order as the master.

Every 1 ms tick at time ``t``, in Gauss-Seidel order: the reference and the
central controller (when their 5 ms period divides the tick) from the plant's
outputs at ``t``; the muscle controllers from the central outputs (held) and
the plant's outputs at ``t``; then the plant over ``[t, t + 1 ms)``. Samples
every 5 ms and at the stop time, where nothing steps, as :mod:`cosim.master`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from controllers import ReferenceTrajectory, RigTrajectory
from controllers.closed_loop import LOOPS, PLANT_STEP, ClosedLoop
from controllers.divergence import error_bounds
from controllers.feasibility import check_trajectory, default_trajectory
from controllers.gains import AdaptiveGains, CFCGains, DSCGains, loop_gains
from controllers.orientation import joint_errors
from controllers.trajectory import TableTrajectory, load_trajectory
from plant import Rig, RigParameters, load_rig

from .metrics import Divergence

__all__ = ["LOOPS", "DirectResult", "main", "run_direct", "run_table"]


@dataclass
class DirectResult:
    """Time series sampled at the central rate (200 Hz), the rig, and the controller objects at the end.

    ``alpha`` and ``alpha_d`` are poses (samples, nq), ``omega`` and ``omega_d`` velocities
    (samples, nv), ``v`` and ``f`` per muscle.
    """

    time: np.ndarray
    alpha: np.ndarray
    omega: np.ndarray
    alpha_d: np.ndarray
    omega_d: np.ndarray
    v: np.ndarray
    f: np.ndarray
    rig: Rig
    controllers: dict = field(default_factory=dict)
    #: The share of the default amplitude used (1 unless the default trajectory had to shrink), and why it shrank.
    trajectory_scale: float = 1.0
    trajectory_note: str | None = None
    #: The time (s) at which the plant's state became non-finite and the run stopped, or None.
    blew_up_at: float | None = None

    @property
    def joint_errors(self) -> np.ndarray:
        """Per-joint errors (rad), shape (samples, joints): rotation angle of a ball joint, ``|q - q_d|`` of a hinge."""
        return joint_errors(self.rig.joints, self.alpha, self.alpha_d)

    @property
    def angle_error(self) -> np.ndarray:
        """``e = sqrt(sum_j e_j^2)`` (rad) per sample; on the paper rig the rotation angle between actual and desired orientation."""
        return np.sqrt(np.sum(self.joint_errors**2, axis=1))

    def metrics(self) -> dict[str, float]:
        """Mean, RMS and max of :attr:`angle_error` (rad), the mean and max of each joint's error, mean and peak ``|v|`` (V),
        the reference's ``reference_excursion`` and ``reference_still`` (:func:`cosim.metrics.tracking_metrics`),
        and whether the run lost its trajectory (``diverged``, ``diverged_at``, ``saturated_fraction``: :class:`cosim.metrics.Divergence`)."""
        from .metrics import reference_excursion, still_reference

        e, v = self.angle_error, np.abs(self.v)
        excursion = reference_excursion(self.alpha_d, self.rig.joints)
        out = {
            "mean_error": float(e.mean()),
            "rms_error": float(np.sqrt(np.mean(e * e))),
            "max_error": float(e.max()),
            "mean_effort": float(v.mean()),
            "max_effort": float(v.max()),
            "trajectory_scale": self.trajectory_scale,
            "reference_excursion": excursion,
            "reference_still": still_reference(excursion, float(self.time[-1] - self.time[0]) if len(self.time) else None),
        }
        per_joint = self.joint_errors
        for j, column in zip(self.rig.joints, per_joint.T):
            out[f"mean_error_{j.name}"] = float(column.mean())
            out[f"max_error_{j.name}"] = float(column.max())
        divergence = Divergence(error_bounds(self.rig), self.rig.muscle["V_max"])
        divergence.update(self.time, per_joint, self.v)
        out.update(divergence.result())
        if self.blew_up_at is not None and not out["diverged"]:
            out.update(diverged=True, diverged_at=self.blew_up_at)
        return out


def run_direct(
    loop: str,
    friction: str | None = None,
    stop_time: float = 15.0,
    trajectory: ReferenceTrajectory | RigTrajectory | TableTrajectory | str | Path | None = None,
    plant_params: RigParameters | None = None,
    controller_params: RigParameters | None = None,
    cfc: CFCGains | None = None,
    dsc: DSCGains | None = None,
    adaptive: AdaptiveGains | None = None,
    *,
    rig: str | Rig = "paper",
) -> DirectResult:
    """Run one closed loop (``"cfc"``, ``"dsc"`` or ``"adsc"``) on a rig from rest for ``stop_time`` seconds.

    Parameters
    ----------
    loop : {"cfc", "dsc", "adsc"}
    friction : {"low", "high"} or None
        The plant's friction preset; ``None`` (default) keeps the rig file's values (for the paper
        rig and the arm: the ``low`` preset). The controllers' models are friction-free.
    trajectory : optional
        A trajectory object, or the path of a CSV table (:func:`controllers.trajectory.load_trajectory`).
        Default: the rig's default trajectory (:func:`controllers.feasibility.default_trajectory`:
        the paper's profile on every joint, inside the workspace, shrunk where the drives cannot
        follow it). Checked against the plant's rig before the run
        (:func:`controllers.feasibility.check_trajectory`).
    plant_params, controller_params : RigParameters, optional
        The paper rig's parameter sets for the plant and the controllers' model (model mismatch);
        they replace ``rig`` and ``friction``.
    cfc, dsc, adaptive : gains, optional
        Default: the rig's (:func:`controllers.gains.rig_gains`; on the paper rig the classes' defaults).
    rig : str, path or Rig
        ``"paper"`` (default), ``"arm"`` or an MJCF file (:func:`plant.load_rig`).

    A run that loses its trajectory is flagged in :meth:`DirectResult.metrics` (``diverged``); one
    whose plant state becomes non-finite stops there, keeping its samples (:attr:`DirectResult.blew_up_at`).
    """
    if loop not in LOOPS:
        raise ValueError(f"loop must be one of {LOOPS}, got {loop!r}")
    if plant_params is not None or controller_params is not None:
        plant_rig = Rig.from_parameters(plant_params or RigParameters.reference(friction or "low"))
        model_rig = Rig.from_parameters(controller_params or RigParameters())
    else:
        model_rig = load_rig(rig)
        plant_rig = model_rig.with_friction(friction)
    scale, note = 1.0, None
    if trajectory is None:
        default = default_trajectory(model_rig)
        trajectory, scale, note = default.trajectory, default.scale, default.note
    elif isinstance(trajectory, (str, Path)):
        trajectory = load_trajectory(model_rig, trajectory)
    if not isinstance(trajectory, ReferenceTrajectory):
        check_trajectory(plant_rig, trajectory)
    cfc, dsc, adaptive = loop_gains(loop, model_rig, cfc, dsc, adaptive)
    closed = ClosedLoop(loop, plant_rig, model_rig, trajectory, cfc, dsc, adaptive)
    plant = closed.plant
    n_ticks = round(stop_time / PLANT_STEP)
    rows: dict[str, list[np.ndarray]] = {k: [] for k in ("time", "alpha", "omega", "alpha_d", "omega_d", "v", "f")}

    def record(t):
        for name, value in (("time", t), ("alpha", plant.alpha), ("omega", plant.omega), ("alpha_d", closed.alpha_d), ("omega_d", closed.omega_d), ("v", closed.v), ("f", plant.f)):
            rows[name].append(np.array(value, dtype=float))

    blew_up_at = closed.run(n_ticks, record)  # a non-finite state stops the run; its samples stay
    if blew_up_at is None:
        closed.alpha_d, closed.omega_d, _ = trajectory.at(closed.reference_time(n_ticks))
        record(n_ticks * PLANT_STEP)  # the stop time: recorded, nothing steps (the reference as a Reference FMU reports it there)
    return DirectResult(
        **{k: np.array(val) for k, val in rows.items()},
        rig=plant_rig,
        controllers={"central": closed.central, "muscles": closed.bank},
        trajectory_scale=scale,
        trajectory_note=note,
        blew_up_at=blew_up_at,
    )


#: The runs of :func:`run_table`: each loop with default gains at both friction presets.
TABLE_RUNS = (("cfc", "low"), ("dsc", "low"), ("adsc", "low"), ("cfc", "high"), ("dsc", "high"), ("adsc", "high"))
LOOP_NAMES = {"cfc": "CFC", "dsc": "DSC", "adsc": "adaptive DSC"}


def run_table(rig: str | Rig, out: str | Path, stop_time: float = 15.0) -> Path:
    """Run the three loops at both presets on a rig with default gains; write ``direct.json``,
    ``direct.md`` (mean and max error, mean and peak ``|v|``, per joint) and ``joint_errors.png`` into ``out``."""
    import json

    from .plots import plot_joint_errors

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    runs, rows = {}, []
    for loop, friction in TABLE_RUNS:
        print(f"  {loop} ({friction} friction), {stop_time:g} s", flush=True)
        result = run_direct(loop, friction, stop_time, rig=rig)
        runs[f"{LOOP_NAMES[loop]}, {friction} friction"] = result
        rows.append({"loop": loop, "friction": friction, "max_force": float(result.f.max()), "qp_fallbacks": result.controllers["central"].fallbacks, **result.metrics()})
    joints = [j.name for j in result.rig.joints]
    (out / "direct.json").write_text(json.dumps({"rig": result.rig.name, "stop_time": stop_time, "runs": rows}, indent=2) + "\n")
    columns = ["friction", "controller", "mean error (rad)", "max error (rad)"] + [f"mean {j} (rad)" for j in joints] + ["mean \\|v\\| (V)", "max \\|v\\| (V)", "max f (N)"]
    lines = ["| " + " | ".join(columns) + " |", "|" + " --- |" * len(columns)]
    for r in rows:
        per_joint = " | ".join(f"{r[f'mean_error_{j}']:.3g}" for j in joints)
        lines.append(
            f"| {r['friction']} | {LOOP_NAMES[r['loop']]} | {r['mean_error']:.3g} | {r['max_error']:.3g} | {per_joint} | {r['mean_effort']:.2f} | {r['max_effort']:.2f} | {r['max_force']:.1f} |"
        )
    (out / "direct.md").write_text("\n".join(lines) + "\n")
    plot_joint_errors(runs, out / "joint_errors.png", f"rig '{result.rig.name}': per-joint errors, default gains, direct runs")
    return out


def main(argv=None) -> int:
    """``python -m cosim.direct --rig arm --out DIR``: the table and figure of :func:`run_table`."""
    import argparse

    parser = argparse.ArgumentParser(prog="python -m cosim.direct", description="The three loops at both friction presets on a rig, called directly (no FMI).")
    parser.add_argument("--rig", default="paper", help="paper, arm or an MJCF file (default: paper)")
    parser.add_argument("--out", required=True, help="output folder")
    parser.add_argument("--stop-time", type=float, default=15.0)
    args = parser.parse_args(argv)
    from plant import RigFileError

    try:
        out = run_table(args.rig, args.out, args.stop_time)
    except (RigFileError, ValueError) as error:
        parser.error(str(error))
    print((out / "direct.md").read_text())
    print(f"wrote {out / 'direct.json'}, {out / 'direct.md'}, {out / 'joint_errors.png'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

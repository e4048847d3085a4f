"""Fault scenarios for a run: sensor noise, a failing muscle, a lower voltage limit, model mismatch.

A :class:`Faults` becomes parameter overrides of the loop's components by their
the FMUs' names (docs/model.md section 4) (``plant.noise_force``, ``adsc.fail_muscle``, ``dsc.m``, ...), so the
same scenario works for every loop and layout, and the settings go into the
run's metrics.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

import numpy as np

from plant.faults import FAILURE_MODES, MuscleFailure, SensorNoise
from plant.parameters import FRICTION_PRESETS, POSITIVE, check_range

from .system import SystemDescription, SystemError

__all__ = ["MISMATCH_KINDS", "Faults"]

#: What a mismatch factor scales: the controllers' model (mass and inertia, spring stiffness),
#: or the plant's friction against the preset the controllers were tuned for.
MISMATCH_KINDS = ("mass", "stiffness", "friction")
CENTRAL = ("cfc", "dsc", "adsc")


@dataclass(frozen=True)
class Faults:
    """What goes wrong in a run.

    Attributes
    ----------
    noise : SensorNoise, optional
        Measurement noise (seeded); controllers see only measurements.
    failure : MuscleFailure, optional
        A tendon that snaps, or a force sensor that sticks, at a time. The central
        controller is told at that time and distributes forces over the others.
    voltage_limit : float, optional
        A lower supply voltage (V): ``V_max`` of the plant and of the muscle controllers.
    mismatch : dict, optional
        Factors ``{"mass": 1.2, "stiffness": 0.8, "friction": 2.0}``.
    """

    noise: SensorNoise | None = None
    failure: MuscleFailure | None = None
    voltage_limit: float | None = None
    mismatch: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        if self.voltage_limit is not None:
            check_range("voltage_limit", self.voltage_limit, POSITIVE, "V")
        for kind, factor in self.mismatch.items():
            if kind not in MISMATCH_KINDS:
                raise SystemError(f"mismatch kind must be one of {', '.join(MISMATCH_KINDS)}, got {kind!r}")
            check_range(f"mismatch {kind}", factor, POSITIVE)

    def describe(self) -> dict:
        """The scenario as plain data, for metrics.json."""
        return {
            "noise": dataclasses.asdict(self.noise) if self.noise else None,
            "failure": dataclasses.asdict(self.failure) if self.failure and self.failure.muscle else None,
            "voltage_limit": self.voltage_limit,
            "mismatch": dict(self.mismatch),
        }

    def overrides(self, system: SystemDescription, friction: str | None, rig="paper") -> dict[str, float | int]:
        """``{"component.parameter": value}`` that put this scenario into ``system`` of ``rig`` (its FMU parameter names)."""
        from fmus.tables import rig_variables
        from plant import load_rig

        rig = load_rig(rig, check_home=False)

        def nominal(group: str) -> dict[str, float]:
            return {v.name: v.start for v in rig_variables(rig, (group,))}

        names = {c.name for c in system.components}
        if "plant" not in names:
            raise SystemError("fault scenarios need a component named 'plant'")
        central = [n for n in CENTRAL if n in names]
        controllers = central + [n for n in names if n.startswith("muscle")]
        out: dict[str, float | int] = {}
        if self.noise is not None:
            for k in ("force", "omega", "orientation", "spindle"):
                out[f"plant.noise_{k}"] = getattr(self.noise, k)
            out["plant.noise_seed"] = int(self.noise.seed)
        if self.failure is not None and self.failure.muscle:
            out.update({"plant.fail_muscle": self.failure.muscle, "plant.fail_time": self.failure.time, "plant.fail_mode": FAILURE_MODES[self.failure.mode]})
            if self.failure.mode == "snap":
                for c in central:
                    out.update({f"{c}.fail_muscle": self.failure.muscle, f"{c}.fail_time": self.failure.time})
        if self.voltage_limit is not None:  # the supply: the drivers saturate there too
            for c in ["plant"] + [n for n in names if n.startswith("muscle")]:
                out.update({f"{c}.{name}": self.voltage_limit for name in nominal("V_max")})
        if "mass" in self.mismatch:
            factor = self.mismatch["mass"]
            for c in central:
                out.update({f"{c}.{name}": value * factor for group in ("m", "H") for name, value in nominal(group).items()})
        if "stiffness" in self.mismatch:
            for c in controllers:
                out.update({f"{c}.{name}": value * self.mismatch["stiffness"] for name, value in nominal("K").items()})
        if "friction" in self.mismatch:
            if friction in FRICTION_PRESETS:
                base = FRICTION_PRESETS[friction]
            else:  # the rig file's own values (the first dof's and muscle's where they differ)
                loaded = load_rig(rig)
                base = {"tau_s": float(loaded.joint_friction["tau_s"][0]), "tau_c": float(loaded.joint_friction["tau_c"][0]), "mu_c": float(loaded.muscle["mu_c"][0])}
            for k, v in base.items():
                out[f"plant.{k}"] = float(np.clip(v * self.mismatch["friction"], 0.0, 0.95 if k == "mu_c" else np.inf))
        return out

"""``cosim import-rig``: a published model translated into a rig (:func:`plant.import_mjcf`) and checked
against its drives along the rig's default trajectory (:mod:`controllers.feasibility`): the check needs
both the plant and the controllers' trajectories, so it lives here, above both."""

from __future__ import annotations

import math
from pathlib import Path

__all__ = ["check_drives", "import_rig"]


def import_rig(source: str | Path, destination: str | Path, joints=None, pose=None, muscles=None, parameters=None, key=None):
    """:func:`plant.import_mjcf` (a part of the model: ``joints``, ``pose``, ``muscles``, the keyframe ``key``; the
    drives' ``parameters``) with :func:`check_drives`: the report, or ``RigFileError`` (nothing written)."""
    from plant import import_mjcf

    return import_mjcf(source, destination, check=check_drives, joints=joints, pose=pose, muscles=muscles, parameters=parameters, key=key)


def check_drives(rig, report) -> None:
    """The statics QP within the drives' limits at home and along the default trajectory, into the report;
    ``ValueError`` (the reason) when the drives cannot hold the home pose, or follow the default trajectory
    only at an amplitude too small to test a loop (:class:`controllers.feasibility.NoMotion`)."""
    from controllers.feasibility import InfeasibleTrajectory, NoMotion, check_trajectory, default_trajectory
    from plant.statics import drive_force_limit

    limit = drive_force_limit(rig)
    try:
        default = default_trajectory(rig)
        home = check_trajectory(rig, default.trajectory.scaled(0.0))
        along = check_trajectory(rig, default.trajectory)
    except NoMotion as error:
        raise ValueError(str(error)) from None
    except (InfeasibleTrajectory, ValueError) as error:
        raise ValueError(
            f"the drives cannot hold the home pose: {error} (cosim import-rig: --set msk:PARAM=VALUE or msk:PARAM:MUSCLE=VALUE sets a drive; --joints and --pose keep a part at another pose)"
        ) from None
    report.drive.append(f"the drives hold up to {limit.min():.4g}-{limit.max():.4g} N on half their voltage limit (`msk:V_max`, `msk:N`, `msk:r_s`, `msk:R_A`, `msk:c_M`)")
    report.drive.append(f"holding the home pose takes at most {home.max_force:.4g} N ({home.max_force_share:.1%} of the limit)")
    report.drive.append(f"along the default trajectory at most {along.max_force:.4g} N ({along.max_force_share:.1%} of the limit)")
    motions = ", ".join(f"`{name}` {m.peak_deg:.3g} deg" for name, m in default.trajectory.motions.items())
    report.trajectory = f"Every joint up and back along the paper's profile over 15 s, peaks: {motions}." + (f" {default.note[0].upper()}{default.note[1:]}." if default.note else "")
    if any(math.isclose(0.0, m.amplitude_deg) for m in default.trajectory.motions.values()):
        report.trajectory += " A joint with peak 0 deg has no room inside its range from the home pose."

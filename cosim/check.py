"""``cosim check``: is a loop stable on a rig as it runs, with the gains a user would run it with?

Gains are given as the FMUs' parameters are set (``cosim run --set``, ``best_gains.json``):
``cfc.P``, ``dsc.Lambda1``, ``adsc.Gamma_JF``, ``muscles.mu1`` (or ``muscle3.mu1``: the
muscle-level gains are one value for all muscles here). Everything else starts from the rig's
defaults (:func:`controllers.gains.loop_defaults`: the loop's only).
"""

from __future__ import annotations

from collections.abc import Mapping

from controllers.gains import AdaptiveGains, CFCGains, DSCGains, loop_defaults
from controllers.stability import LoopStability, loop_stability
from plant import load_rig

from .system import Value

__all__ = ["check_loop", "gains_from_overrides"]


def gains_from_overrides(loop: str, overrides: Mapping[str, Value], rig) -> dict:
    """The gain objects of ``loop`` (as :meth:`controllers.gains.RigGains.for_loop`) with ``overrides`` applied to the rig's defaults.

    Raises ``ValueError`` naming an override that is no gain of the loop, or muscle-level values that differ between muscles.
    """
    gains = loop_defaults(loop, rig)[0]
    classes = {"cfc": CFCGains, "dsc": DSCGains, "adaptive": AdaptiveGains}
    changes: dict[str, dict[str, float]] = {key: {} for key in gains}
    muscle_values: dict[str, float] = {}
    for key, given in overrides.items():
        component, _, name = key.partition(".")
        try:
            value = float(given)
        except ValueError:
            raise ValueError(f"{key} = {given!r}: a gain is a number") from None
        if component == "muscles" or (component.startswith("muscle") and component[6:].isdigit()):
            if name in muscle_values and muscle_values[name] != value:
                raise ValueError(f"{key} = {value:g}: the check takes one value of {name} for every muscle, got {muscle_values[name]:g} too")
            muscle_values[name] = value
            target = "cfc" if loop == "cfc" else "dsc"
        elif component == loop:
            target = "adaptive" if loop == "adsc" and name in AdaptiveGains.field_info() else ("cfc" if loop == "cfc" else "dsc")
        else:
            raise ValueError(f"{key}: not a gain of the {loop} loop; give {loop}.NAME or muscles.NAME")
        if name not in classes[target].field_info():
            raise ValueError(f"{key}: {name} is not a gain of {classes[target].__name__}; known: {', '.join(classes[target].field_info())}")
        changes[target][name] = float(value)
    return {key: gain.replace(**changes[key]) for key, gain in gains.items()}


def check_loop(
    loop: str, rig, friction: str | None = None, overrides: Mapping[str, Value] | None = None, trajectory=None, workers: int = 1, scheduler: str | None = None, **options
) -> tuple[dict, LoopStability]:
    """The gains ``loop`` runs with on ``rig`` (:func:`gains_from_overrides`) and the verdict of
    :func:`controllers.stability.loop_stability` on them (``options``: its ``spacing``, ``stop_time``, ...).

    ``friction`` is a preset (``"low"``, ``"high"``, ``"none"``) or None for the rig file's values.
    ``workers`` > 1 runs the nudged runs and the linearisations on a Dask local cluster of that many
    processes (the sweeps'), or on the cluster at ``scheduler``; the verdict is the same to the bit.
    """
    if isinstance(workers, bool) or int(workers) != workers or workers < 1:
        raise ValueError(f"workers must be an integer >= 1, got {workers!r}")
    rig = load_rig(rig)  # once: the gains, the still-reference check and the analysis share it
    if trajectory is not None:
        _refuse_still(trajectory, rig.joints)
    gains = gains_from_overrides(loop, overrides or {}, rig)
    client = cluster = executor = None
    batches = 1
    try:
        if workers > 1 or scheduler is not None:
            from .studies.sweep import _client

            client, cluster = _client(scheduler, int(workers))
            executor = client.get_executor(pure=False)
            batches = len(client.scheduler_info()["workers"]) if scheduler else int(workers)
        return gains, loop_stability(loop, rig, friction, trajectory=trajectory, executor=executor, batches=batches, **options, **gains)
    finally:
        if client is not None:
            client.close()
        if cluster is not None:
            cluster.close()


def _refuse_still(trajectory, joints) -> None:
    """``ValueError`` when ``trajectory``'s pose (of the rig's ``joints``) never leaves its start
    (:data:`cosim.metrics.STILL_REFERENCE`): a check of it would report a regulation error as the loop's tracking error."""
    import numpy as np

    from .metrics import STILL_REFERENCE, reference_excursion

    duration = float(getattr(trajectory, "duration", 15.0))
    poses = np.array([trajectory.at(t)[0] for t in np.linspace(0.0, duration, 301)])
    excursion = reference_excursion(poses, joints)
    if excursion < STILL_REFERENCE:
        raise ValueError(f"the trajectory does not move (it gets {excursion:.2g} rad from its start at most): a check of it tests no tracking; give one that moves")

"""The default gains of a rig: the paper rig's, carried to any rig by a dimensionless protocol.

The gain sets themselves (one frozen, validated dataclass per controller, their defaults the
paper rig's gains) are in :mod:`controllers.gain_sets` and importable from here too; the same gains serve both friction presets. :func:`rig_gains` carries them to any rig by the
dimensionless protocol of docs/controllers.md ("Gains for your robot"); on the paper rig it returns
the classes' defaults exactly.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from .gain_sets import BANDWIDTH, LOOP_GAINS, AdaptiveGains, CFCGains, DSCGains

__all__ = ["BANDWIDTH", "LOOP_GAINS", "AdaptiveGains", "CFCGains", "DSCGains", "RigGains", "RigScales", "loop_defaults", "loop_gains", "remember_gains", "rig_dsc_gains", "rig_gains", "rig_scales"]


@dataclass(frozen=True)
class RigScales:
    """What the gains scale with, taken along the rig's default trajectory (61 poses) on its friction-free model.

    ``inertia``: the smallest mean inertia of a degree of freedom, ``tr(H) / n`` (kg m^2);
    ``transmission``: the largest mean ``tr(H^-1 L^T L) / n`` (1/kg), how strongly muscle forces
    accelerate the joints; ``torque``: the largest inverse-dynamics torque of a degree of freedom
    (N m); ``force``: the largest muscle force of the distribution (N). Means, not extreme
    eigenvalues: one scalar learning rate serves every degree of freedom.
    """

    inertia: float
    transmission: float
    torque: float
    force: float


@dataclass(frozen=True)
class RigGains:
    """The default gains of one rig (:func:`rig_gains`), with the protocol's notes on it."""

    cfc: CFCGains
    dsc: DSCGains
    adaptive: AdaptiveGains
    #: The share of the paper rig's filter time constants ``mu1, mu2`` the rig's loop needs.
    filter_scale: float
    scales: RigScales
    #: Sentences for the user: where the protocol had to leave the paper rig's values, and why.
    notes: tuple[str, ...] = ()

    def to_dict(self) -> dict[str, Any]:
        return {
            "cfc": dataclasses.asdict(self.cfc),
            "dsc": dataclasses.asdict(self.dsc),
            "adaptive": dataclasses.asdict(self.adaptive),
            "filter_scale": self.filter_scale,
            "scales": dataclasses.asdict(self.scales),
            "notes": list(self.notes),
        }

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> RigGains:
        return cls(CFCGains(**data["cfc"]), DSCGains(**data["dsc"]), AdaptiveGains(**data["adaptive"]), float(data["filter_scale"]), RigScales(**data["scales"]), tuple(data["notes"]))

    def for_loop(self, loop: str) -> dict[str, Any]:
        """The gain objects a loop takes: ``{"cfc": ...}``, ``{"dsc": ...}`` or ``{"dsc": ..., "adaptive": ...}``."""
        return {name: getattr(self, name) for name in LOOP_GAINS[loop]}


#: Filter time-constant shares tried from the paper rig's down, largest first (:func:`rig_gains`).
FILTER_LADDER = (1.0, 0.7, 0.5, 0.35, 0.25, 0.2)
#: Learning-rate shares tried from the inertia-scaled rates down, largest first (:func:`rig_gains`).
LEARNING_LADDER = (1.0, 0.5, 0.25, 0.1, 0.05, 0.02)
#: The largest share of the run a learning rate may drive a voltage into its limit (:func:`_learning_share`): the adaptive
#: laws' failure is the voltages driven into their limits, which a run survives for a while.
LEARNING_SATURATION = 0.05
#: Faster steps (central, muscle; s) tried when no filters keep the DSC loop at the 5 ms / 1 ms steps, to name one that does.
FASTER_STEPS = ((2e-3, 1e-3), (1e-3, 1e-3), (1e-3, 5e-4))
_GAINS: dict[str, RigGains] = {}
#: The parts of rigs' gains this process has (:func:`_part`), by rig digest and part.
_PARTS: dict[tuple[str, str], Any] = {}


def remember_gains(rig, gains: RigGains) -> None:
    """Take ``gains`` as the defaults of ``rig`` without deriving them (an FMU carries the ones derived when it was built)."""
    _GAINS[rig.digest] = gains


def rig_scales(rig, trajectory=None) -> RigScales:
    """:class:`RigScales` of ``rig`` (a rig, name or path) along ``trajectory`` (default: the rig's default)."""
    import numpy as np

    from .distribution import ForceDistribution
    from .feasibility import default_trajectory
    from .model import RigModel

    model = RigModel(rig)
    trajectory = trajectory or default_trajectory(model.rig).trajectory
    distribution = ForceDistribution(model.f_min)
    inertia, transmission, torque, force = math.inf, 0.0, 0.0, 0.0
    n = model.n_dof
    for t in np.linspace(0.0, float(getattr(trajectory, "duration", 15.0)), 61):
        alpha, omega, omega_dot = trajectory.at(t)
        terms = model.terms(alpha)
        inertia = min(inertia, float(np.trace(terms.H)) / n)
        transmission = max(transmission, float(np.trace(np.linalg.solve(terms.H, terms.L.T @ terms.L))) / n)
        tau = terms.H @ omega_dot + model.coriolis(terms, omega) @ omega + terms.tau_G
        torque = max(torque, float(np.max(np.abs(tau))))
        force = max(force, float(np.max(distribution(terms.L, tau))))
    return RigScales(inertia, transmission, torque, force)


def rig_gains(rig) -> RigGains:
    """The default gains of ``rig`` (a rig, name or path), each part derived once for every process
    (:mod:`controllers.gain_cache`: on disk, by the rig's digest and the code's) and memoised here.

    The protocol (docs/controllers.md, "Gains for your robot"), against the paper rig's values ``*_p`` and
    scales (:func:`rig_scales`):

    - joint level: the bandwidth ``w`` of every degree of freedom, as on the paper rig
      (``Lambda1 = w``, ``K_d = 2 w``, ``P = w^2``, ``D = 2 w``: already relative to ``H``);
    - muscle level: ``Lambda2``, ``Lambda3`` as on the paper rig (rates against the 1 ms step,
      already relative to the drive through ``g1``, ``g2``); the DSC filters ``mu1, mu2`` the
      paper rig's times the largest share of :data:`FILTER_LADDER` for which the DSC loop at the
      rig's friction passes :func:`controllers.stability.loop_stability`;
    - CFC's force loop: ``kp, ki`` as on the paper rig. In volts per newton they give a stiffer
      spring a faster force loop, which the stiff rig of ``examples/rigs`` tracks ten times better
      with than with gains scaled to the same bandwidth; at 1 kHz the reference drive's loop uses
      2 % of the sampling limit (``kp K r_s / (c_M N) h = 0.024``), and the check guards the rest;
    - adaptive laws: ``Gamma_JF`` times ``inertia / inertia_p`` and ``Gamma_MF``
      times ``transmission_p / transmission`` (the same adaptation rate of the joint error), but
      never above the paper rig's rates (faster learning than the paper's is not derived, only tuned),
      then both times the largest share of :data:`LEARNING_LADDER` whose adaptive DSC keeps its
      trajectory in runs at the low and the high friction presets (:func:`_learning_share`),
      ``Theta_max_JF`` times ``torque / torque_p`` and ``Theta_max_MF`` times ``force / force_p``
      (the same share of the torques and forces the weights may carry); ``Sigma``, ``r_dead`` as they are.
    """
    from plant import load_rig

    rig = load_rig(rig)
    if rig.digest in _GAINS:
        return _GAINS[rig.digest]
    paper = _paper_gains()
    if rig.digest == paper.digest_of:
        result = paper.gains
    else:
        _, bandwidth_notes = _central_bandwidth(rig)
        cfc, cfc_notes = _cfc_part(rig)
        dsc, share, notes = _dsc_part(rig)
        adaptive, learning_notes = _adaptive_part(rig)
        result = RigGains(cfc, dsc, adaptive, share, _rig_scales(rig), bandwidth_notes + cfc_notes + notes + learning_notes)
    _GAINS[rig.digest] = result
    return result


def loop_defaults(loop: str, rig) -> tuple[dict[str, Any], tuple[str, ...]]:
    """The default gain objects of ``loop`` on ``rig`` (as :meth:`RigGains.for_loop`) and the protocol's notes on them,
    deriving only what the loop needs: CFC its bandwidth, DSC its filters, the adaptive DSC its filters and learning rates."""
    from plant import load_rig

    rig = load_rig(rig)
    if loop not in LOOP_GAINS:
        raise ValueError(f"loop must be one of {', '.join(LOOP_GAINS)}, got {loop!r}")
    if rig.digest in _GAINS or rig.digest == _paper_gains().digest_of:
        gains = rig_gains(rig)
        return gains.for_loop(loop), gains.notes
    _, notes = _central_bandwidth(rig)
    if loop == "cfc":
        cfc, cfc_notes = _cfc_part(rig)
        return {"cfc": cfc}, notes + cfc_notes
    dsc, _, dsc_notes = _dsc_part(rig)
    if loop == "dsc":
        return {"dsc": dsc}, notes + dsc_notes
    adaptive, learning_notes = _adaptive_part(rig)
    return {"dsc": dsc, "adaptive": adaptive}, notes + dsc_notes + learning_notes


def loop_gains(loop: str, rig, cfc: CFCGains | None = None, dsc: DSCGains | None = None, adaptive: AdaptiveGains | None = None) -> tuple:
    """``(cfc, dsc, adaptive)`` a loop runs with: those given, and the rig's defaults for the ones it needs and lacks
    (derived only then: deriving them runs the rig's loops)."""
    if any({"cfc": cfc, "dsc": dsc, "adaptive": adaptive}[name] is None for name in LOOP_GAINS[loop]):
        defaults = loop_defaults(loop, rig)[0]
        cfc, dsc, adaptive = cfc or defaults.get("cfc"), dsc or defaults.get("dsc"), adaptive or defaults.get("adaptive")
    return cfc, dsc, adaptive


def rig_dsc_gains(rig) -> DSCGains:
    """The DSC gains of :func:`rig_gains` alone (the filter ladder, none of the adaptive laws' runs), memoised."""
    from plant import load_rig

    rig = load_rig(rig)
    return _GAINS[rig.digest].dsc if rig.digest in _GAINS else _dsc_part(rig)[0]


def _part(rig, part: str, what: str | None, derive, encode, decode):
    """A part of ``rig``'s gains, once per process (:data:`_PARTS`) and, derived, once for every process
    (:func:`controllers.gain_cache.cached_part`; ``what`` None: a measurement, not announced)."""
    from .gain_cache import cached_part

    key = (rig.digest, part)
    if key not in _PARTS:
        _PARTS[key] = cached_part(rig, part, what, derive, encode, decode)
    return _PARTS[key]


def _rig_scales(rig) -> RigScales:
    """:func:`rig_scales` along the rig's default trajectory, kept."""
    return _part(rig, "scales", None, lambda: rig_scales(rig), dataclasses.asdict, lambda d: RigScales(**d))


def _central_bandwidth(rig) -> tuple[float, tuple[str, ...]]:
    """:func:`_bandwidth` of a rig against the paper rig's scales; ``ValueError`` where no muscle moves a joint."""
    scales = _rig_scales(rig)
    if scales.transmission <= 0.0:
        raise ValueError(f"rig '{rig.name}': no muscle moves any joint along the default trajectory (the muscle Jacobian L is zero); gains cannot be derived")
    return _bandwidth(rig, scales, _paper_gains().gains.scales)


def _notes(data) -> tuple[str, ...]:
    return tuple(str(n) for n in data)


def _cfc_part(rig) -> tuple[CFCGains, tuple[str, ...]]:
    """CFC's gains at the bandwidth of :func:`_cfc_bandwidth` and its notes (kept)."""
    w, _ = _central_bandwidth(rig)
    v, notes = _part(
        rig,
        "cfc",
        "CFC bandwidth (15 s runs at three presets)",
        lambda: _cfc_bandwidth(rig, w),
        lambda x: {"bandwidth": x[0], "notes": list(x[1])},
        lambda d: (float(d["bandwidth"]), _notes(d["notes"])),
    )
    return CFCGains(P=v * v, D=2.0 * v), notes


def _dsc_part(rig) -> tuple[DSCGains, float, tuple[str, ...]]:
    """DSC gains with the filters of :func:`_filter_share`, the share and its notes (kept)."""
    paper = _paper_gains()
    if rig.digest == paper.digest_of:
        return DSCGains(), 1.0, ()

    def derive() -> tuple[DSCGains, float, tuple[str, ...]]:
        w, _ = _central_bandwidth(rig)
        dsc = DSCGains(Lambda1=w, K_d=2.0 * w)
        share, notes = _filter_share(rig, dsc)
        return dsc.replace(mu1=dsc.mu1 * share, mu2=dsc.mu2 * share), share, notes

    def encode(x) -> dict[str, Any]:
        return {"dsc": dataclasses.asdict(x[0]), "share": x[1], "notes": list(x[2])}

    return _part(rig, "dsc", "DSC filters (the check along the default trajectory)", derive, encode, lambda d: (DSCGains(**d["dsc"]), float(d["share"]), _notes(d["notes"])))


def _adaptive_part(rig) -> tuple[AdaptiveGains, tuple[str, ...]]:
    """The adaptive laws' gains: the paper rig's scaled by the rig's scales, the learning rates times the share of
    :func:`_learning_share` (kept), and its notes."""
    scales, p = _rig_scales(rig), _paper_gains().gains.scales
    adaptive = AdaptiveGains()
    adaptive = adaptive.replace(
        Gamma_JF=adaptive.Gamma_JF * min(1.0, scales.inertia / p.inertia),
        Gamma_MF=adaptive.Gamma_MF * min(1.0, p.transmission / scales.transmission),
        Theta_max_JF=adaptive.Theta_max_JF * scales.torque / p.torque,
        Theta_max_MF=adaptive.Theta_max_MF * scales.force / p.force,
    )
    dsc = _dsc_part(rig)[0]
    learning, notes = _part(
        rig,
        "learning",
        "adaptive laws' learning rates (15 s runs at two presets)",
        lambda: _learning_share(rig, dsc, adaptive),
        lambda x: {"share": x[0], "notes": list(x[1])},
        lambda d: (float(d["share"]), _notes(d["notes"])),
    )
    return adaptive.replace(Gamma_JF=adaptive.Gamma_JF * learning, Gamma_MF=adaptive.Gamma_MF * learning), notes


#: The highest central bandwidth (rad/s) the defaults choose: 0.2 per central step of 5 ms.
MAX_BANDWIDTH = 40.0


def _bandwidth(rig, scales: RigScales, paper: RigScales) -> tuple[float, tuple[str, ...]]:
    """The central bandwidth ``w`` (rad/s) of a rig and its note (docs/controllers.md, "The defaults of a rig").

    The paper rig's ``w_p`` = :data:`BANDWIDTH`, raised where the rig's friction needs more: so that
    the stiction's share of the torque the gains make at a given error (``2 w^2 H e``) is the paper
    rig's, ``w_p sqrt(sigma / sigma_p)`` with ``sigma = max(tau_s, tau_c) / inertia`` (the file's or the
    low preset's, the larger), and so that the gains' damping ``2 w inertia`` is at least the viscous
    friction ``mu_v``; never above :data:`MAX_BANDWIDTH`, what the 200 Hz central rate allows.
    """
    from plant.parameters import FRICTION_PRESETS

    low = FRICTION_PRESETS["low"]
    f = rig.joint_friction
    stiction = max(float(f["tau_s"].max()), float(f["tau_c"].max()), low["tau_s"], low["tau_c"])
    stiction_p = max(low["tau_s"], low["tau_c"])
    sigma, sigma_p = stiction / scales.inertia, stiction_p / paper.inertia
    by_stiction = BANDWIDTH * math.sqrt(max(1.0, sigma / sigma_p))
    by_viscous = float(f["mu_v"].max()) / (2.0 * scales.inertia)
    wanted = max(BANDWIDTH, by_stiction, by_viscous)
    w = min(MAX_BANDWIDTH, wanted)
    if w == BANDWIDTH:
        return w, ()
    why = "its stiction against its inertia" if by_stiction >= by_viscous else "its viscous friction against its inertia"
    cap = f" (it would want {wanted:.3g}; {MAX_BANDWIDTH:g} is what the 200 Hz central rate allows)" if wanted > MAX_BANDWIDTH else ""
    return w, (f"the central bandwidth is {w:.3g} rad/s, not the paper rig's {BANDWIDTH:g}, for {why}{cap}: Lambda1 = w, K_d = 2w, P = w^2, D = 2w",)


#: Shares of a raised central bandwidth tried for CFC, largest first, down to the paper rig's (:func:`_cfc_bandwidth`).
CFC_BANDWIDTH_LADDER = (1.0, 0.7, 0.5, 0.35)


def _cfc_bandwidth(rig, w: float) -> tuple[float, tuple[str, ...]]:
    """CFC's bandwidth: the raised ``w`` of :func:`_bandwidth`, or the largest share of it on :data:`CFC_BANDWIDTH_LADDER`
    (not below the paper rig's) whose CFC loop keeps its trajectory in 15 s runs at the none, low and high presets
    (CFC's joint law has no filter stage the DSC ladder checks; runs, as the adaptive laws')."""
    if w <= BANDWIDTH:
        return w, ()
    for share in CFC_BANDWIDTH_LADDER:
        v = max(BANDWIDTH, share * w)
        if _keeps_track("cfc", rig, ("none", "low", "high"), cfc=CFCGains(P=v * v, D=2.0 * v)):
            return v, () if v == w else (f"CFC's bandwidth is {v:.3g} rad/s: at {w:.3g} its loop loses the trajectory at the none, low or high preset",)
        if v == BANDWIDTH:
            break
    return BANDWIDTH, (f"CFC keeps the paper rig's bandwidth {BANDWIDTH:g} rad/s: at the raised ones its loop loses the trajectory at a preset",)


def _keeps_track(loop: str, rig, frictions: tuple[str, ...], saturation: float = 1.0, **gains) -> bool:
    """Whether ``loop`` with ``gains`` keeps the rig's default trajectory in a run at each of the ``frictions`` presets
    (in order, stopping at the first that fails), with a voltage at its limit at most ``saturation`` of the time."""
    from .closed_loop import ClosedLoop
    from .feasibility import default_trajectory

    trajectory = default_trajectory(rig).trajectory
    ticks = round(float(getattr(trajectory, "duration", 15.0)) / 1e-3)
    for friction in frictions:
        closed = ClosedLoop(loop, rig.with_friction(friction), rig, trajectory, **gains)
        if closed.run_judged(ticks)[0] is not None or closed.judged.result()["saturated_fraction"] > saturation:
            return False
    return True


@dataclass(frozen=True)
class _Paper:
    gains: RigGains
    digest_of: str


_PAPER: list[_Paper] = []


def _paper_gains() -> _Paper:
    """The paper rig's gains (the classes' defaults) and scales: the protocol's reference."""
    if not _PAPER:
        from plant import load_rig

        paper = load_rig("paper")
        _PAPER.append(_Paper(RigGains(CFCGains(), DSCGains(), AdaptiveGains(), 1.0, rig_scales(paper)), paper.digest))
    return _PAPER[0]


def _learning_share(rig, dsc: DSCGains, adaptive: AdaptiveGains) -> tuple[float, tuple[str, ...]]:
    """The largest share on :data:`LEARNING_LADDER` of the learning rates whose adaptive DSC keeps its trajectory, with a
    voltage at its limit at most :data:`LEARNING_SATURATION` of the time, over the rig's default trajectory at the low
    and the high friction presets (runs: the adaptive laws fail
    nonlinearly, weights switching with the velocity through the narrow neurons near rest, and a linearisation
    does not see it)."""
    for share in LEARNING_LADDER:
        gains = adaptive.replace(Gamma_JF=adaptive.Gamma_JF * share, Gamma_MF=adaptive.Gamma_MF * share)
        if _keeps_track("adsc", rig, ("low", "high"), LEARNING_SATURATION, dsc=dsc, adaptive=gains):
            return share, () if share == 1.0 else (
                f"the adaptive laws learn at {share:g} of the inertia-scaled rates: faster, the adaptive DSC loses its trajectory or saturates its drives "
                f"over {LEARNING_SATURATION:.0%} of the time at the low or the high friction preset",
            )
    return LEARNING_LADDER[-1], (
        f"the adaptive DSC loses its trajectory at the low or the high friction preset even at {LEARNING_LADDER[-1]:g} of the inertia-scaled learning rates; cosim tune adsc --rig RIG searches further",
    )


def _filter_share(rig, dsc: DSCGains) -> tuple[float, tuple[str, ...]]:
    """The largest share of the paper rig's ``mu1, mu2`` on :data:`FILTER_LADDER` whose DSC loop passes the check."""
    from .stability import loop_stability

    verdicts: list[str] = []
    for share in FILTER_LADDER:
        gains = dsc.replace(mu1=dsc.mu1 * share, mu2=dsc.mu2 * share)
        verdict = loop_stability("dsc", rig, dsc=gains, spacing=0.5, spread_runs=0)
        if verdict.stable:
            notes = () if share == 1.0 else (f"the DSC filters are {share:g} of the paper rig's (mu1 = {gains.mu1:g} s, mu2 = {gains.mu2:g} s): with larger ones the loop is {verdicts[0]}",)
            return share, notes
        verdicts.append(verdict.reason())
    faster = next((steps for steps in FASTER_STEPS if loop_stability("dsc", rig, dsc=dsc, spacing=0.5, central_step=steps[0], muscle_step=steps[1], spread_runs=0).stable), None)
    rate = (
        f"with the paper rig's filters the loop keeps it at a central step of {1e3 * faster[0]:g} ms and a muscle step of {1e3 * faster[1]:g} ms "
        "(the step sizes of the dsc, muscle and plant components in the system description)"
        if faster is not None
        else f"faster steps, down to {1e3 * FASTER_STEPS[-1][0]:g} ms central and {1e3 * FASTER_STEPS[-1][1]:g} ms muscle, do not keep it either"
    )
    return FILTER_LADDER[0], (
        f"no DSC filter time constants down to {FILTER_LADDER[-1]:g} of the paper rig's keep the DSC loop on its trajectory at the 5 ms / 1 ms steps (with the paper rig's: {verdicts[0]}); {rate}; cosim check dsc --rig RIG shows where and how",
    )

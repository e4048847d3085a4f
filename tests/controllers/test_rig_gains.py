"""Default gains derived from the rig, the sampled-data loop check, and the rule for a lost run, on rigs they were not written for."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from controllers.closed_loop import ClosedLoop
from controllers.divergence import SATURATION_HELD, Divergence, error_bounds
from controllers.feasibility import default_trajectory
from controllers.gains import AdaptiveGains, CFCGains, DSCGains, RigGains, rig_gains
from controllers.linearisation import (
    STEP,
    _Coordinates,
    _restore,
    period_jacobian,
    snapshot,
)
from controllers.stability import loop_stability
from cosim.direct import run_direct
from plant import load_rig
from tests.generated_rigs import Link, chain_rig

RIGS = Path(__file__).resolve().parents[2] / "examples" / "rigs"
HARD = ("finger", "upright", "stiff", "ball_light")


def test_the_paper_rig_keeps_its_gains_exactly():
    gains = rig_gains("paper")
    assert (gains.cfc, gains.dsc, gains.adaptive) == (CFCGains(), DSCGains(), AdaptiveGains())
    assert gains.filter_scale == 1.0 and gains.notes == ()


def test_the_protocol_scales_the_adaptive_rates_by_inertia_and_transmission_and_the_bounds_by_torque_and_force():
    paper, arm = rig_gains("paper"), rig_gains("arm")
    assert arm.dsc == DSCGains() and arm.cfc == CFCGains()  # same bandwidth, same drives, a stable DSC loop at the paper's filters
    p, a = paper.scales, arm.scales
    assert arm.adaptive.Gamma_JF == pytest.approx(2.0 * min(1.0, a.inertia / p.inertia))
    assert arm.adaptive.Gamma_MF == pytest.approx(2000.0 * min(1.0, p.transmission / a.transmission))
    assert arm.adaptive.Theta_max_JF == pytest.approx(1.0 * a.torque / p.torque)
    assert arm.adaptive.Theta_max_MF == pytest.approx(200.0 * a.force / p.force)
    assert RigGains.from_dict(arm.to_dict()) == arm


def test_stiff_springs_keep_the_force_loop_gains_and_track_better_with_them():
    stiff = rig_gains(RIGS / "stiff.xml")  # K ten times the reference: ten times the force per volt and second
    assert (stiff.cfc.kp, stiff.cfc.ki) == (CFCGains().kp, CFCGains().ki)
    kept = run_direct("cfc", "none", 15.0, rig=RIGS / "stiff.xml").metrics()["mean_error"]
    scaled = run_direct("cfc", "none", 15.0, rig=RIGS / "stiff.xml", cfc=stiff.cfc.replace(kp=0.1, ki=1.0)).metrics()["mean_error"]
    assert kept < 0.2 * scaled


def test_the_bandwidth_carries_the_rigs_friction_and_stays_within_the_central_rate():
    """The paper rig and the arm keep 10 rad/s; a light finger at the low preset's stiction gets the paper rig's
    stiction share (sqrt of the stiction-to-inertia ratio), a heavy damper its damping, and no rig more than 40."""
    from controllers.gains import MAX_BANDWIDTH, _bandwidth, rig_scales

    paper = rig_gains("paper").scales
    assert rig_gains("arm").dsc.Lambda1 == 10.0
    finger = load_rig(RIGS / "finger.xml")
    scales = rig_scales(finger)
    w, notes = _bandwidth(finger, scales, paper)
    assert w == pytest.approx(10.0 * np.sqrt((0.01 / scales.inertia) / (0.01 / paper.inertia))) and "stiction" in notes[0]
    assert rig_gains(finger).dsc.Lambda1 == w and rig_gains(finger).dsc.K_d == 2 * w and rig_gains(finger).cfc.P == w * w
    arm = load_rig("arm")
    arm_scales = rig_scales(arm)
    damped, notes = _bandwidth(arm.replace(mu_v=30 * arm_scales.inertia), arm_scales, paper)  # the damping of a 15 rad/s bandwidth
    assert damped == pytest.approx(15.0) and "viscous" in notes[0]
    heavy = finger.replace(mu_v=200 * scales.inertia)
    w_heavy, notes = _bandwidth(heavy, scales, paper)
    assert w_heavy == MAX_BANDWIDTH and "200 Hz" in notes[0]


def test_dsc_with_the_derived_defaults_tracks_the_upright_finger_at_the_low_preset():
    """The joints no longer stick for seconds under the preset's stiction: 0.187 rad at the paper rig's bandwidth."""
    metrics = run_direct("dsc", "low", 15.0, rig=RIGS / "finger.xml").metrics()
    assert metrics["mean_error"] < 0.05 and not metrics["diverged"]


def test_the_period_jacobian_predicts_a_small_perturbation():
    rig = load_rig(RIGS / "finger.xml")
    gains = rig_gains(rig).for_loop("adsc")
    trajectory = default_trajectory(rig).trajectory
    run = ClosedLoop("adsc", rig.with_friction("none"), rig, trajectory, **gains)
    k0 = 3000
    run.run(k0)
    nominal = snapshot(run)  # a state of the run, adaptive weights learned
    closed = ClosedLoop("adsc", rig.with_friction("none"), rig, trajectory, **gains)
    pj = period_jacobian(closed, k0, nominal)
    coordinates = _Coordinates(closed, nominal)
    dx = 20 * STEP * np.random.default_rng(3).standard_normal(coordinates.size)
    images = []
    for x in (dx, np.zeros_like(dx)):
        _restore(closed, coordinates.state(x), k0 * closed.h)
        closed.period(k0)
        images.append(snapshot(closed))
    moved = coordinates.offset(images[0], images[1])
    assert np.linalg.norm(moved - pj.J @ dx) < 1e-3 * np.linalg.norm(moved)


def test_the_check_and_a_run_agree_on_a_stable_and_an_unstable_loop():
    stable = loop_stability("dsc", "paper", "none", dsc=DSCGains(), spacing=1.0)
    assert stable.stable and stable.worst.radius < 1.0
    fast = DSCGains(K_d=400.0)  # damping of 400/s at a 5 ms central step: the sampled loop overshoots
    unstable = loop_stability("dsc", "paper", "none", dsc=fast, spacing=1.0)
    assert not unstable.stable and unstable.reason().startswith("lost")
    assert unstable.poses[0].radius > 1.1 and unstable.poses[0].frequency > 10.0  # seen at t = 0, seconds before the run loses it
    run = run_direct("dsc", "none", 15.0, dsc=fast).metrics()
    assert run["diverged"] and run["diverged_at"] == pytest.approx(unstable.lost_at)
    assert not run_direct("dsc", "none", 3.0).metrics()["diverged"]


def test_a_loop_that_saturates_and_comes_back_is_not_called_unstable():
    """The upright finger's adaptive DSC learning ten times faster than its defaults drives its voltages into their
    limits for seconds (the run keeps its trajectory): the saturated poses' linearisation, an open loop, read as
    growth, said "unstable" (x1.8e6); the saturated poses are named and left out, the verdict agrees with the run.

    10 s of it: saturated from about 7 s on, the loop loses its trajectory after 11.9 s in about a quarter of the
    runs from its start nudged by one ulp (3 of 22 with eq. 14 solved cold every step, 8 of 22 warm-started, none
    before 11.9 s), which rounding decides."""
    rig = load_rig(RIGS / "finger.xml")
    gains = rig_gains(rig)
    fast = gains.adaptive.replace(Gamma_JF=10 * gains.adaptive.Gamma_JF, Gamma_MF=10 * gains.adaptive.Gamma_MF)
    result = loop_stability("adsc", rig, dsc=gains.dsc, adaptive=fast, spacing=0.5, stop_time=10.0)
    run = run_direct("adsc", None, 10.0, rig=rig, dsc=gains.dsc, adaptive=fast).metrics()
    assert not run["diverged"] and run["saturated_fraction"] > 0.05
    assert result.stable and result.saturated_times and "saturated at" in result.reason()
    assert not result.worst.saturated
    # a loop this nonlinear amplifies one rounding of its start into its mean error: the check states the spread
    assert len(result.spread) == 2 and max(abs(e - result.mean_error) for e in result.spread) > 1e-6
    assert "from its start nudged by one ulp" in result.reason()


def test_a_growing_mode_the_run_holds_is_marginal_not_lost(capsys):
    """CFC on the upright finger at no friction: a 7 Hz mode of the linearised loop grows about 1 % per 5 ms for most
    of the trajectory (x1e10 over it), while the run keeps its trajectory (the nonlinear loop bounds it). The verdict
    is the run's, the growth named: marginal, the run's largest error stated, ``cosim check`` exits 0."""
    from cosim.cli import main as cli

    rig = load_rig(RIGS / "finger.xml")
    gains = rig_gains(rig).for_loop("cfc")
    result = loop_stability("cfc", rig, "none", **gains, spread_runs=0)
    run = run_direct("cfc", "none", 15.0, rig=rig, **gains).metrics()
    assert not run["diverged"] and result.kept and result.marginal and not result.stable
    assert result.amplification > 1e6 and max(p.radius for p in result.poses) > 1.0
    assert result.largest_error == pytest.approx(run["max_error"], rel=1e-9) and 0.0 < result.largest_at <= 15.0
    assert result.reason().startswith("marginal: the loop keeps its trajectory") and f"largest {result.largest_error:.3g} rad" in result.reason()
    # the spread is stated where the nudged runs differ beyond the last digits
    from dataclasses import replace

    assert "nudged" not in replace(result, spread=(result.mean_error * (1 + 1e-12),)).reason()
    assert "gain sets closer than 0.00053 rad are not told apart" in replace(result, spread=(result.mean_error * 1.01,)).reason()
    assert cli(["check", "cfc", "--rig", str(RIGS / "finger.xml"), "--friction", "none"]) == 0
    assert "verdict: marginal" in capsys.readouterr().out


def test_a_transient_growth_between_decays_is_not_amplification():
    """Growth over a few poses followed by decay: the largest net growth over a stretch, not the sum of the growths."""
    from controllers.stability import _amplification

    assert _amplification([(10.0, 0.25), (-20.0, 0.25), (10.0, 0.25)]) == pytest.approx(np.exp(2.5))
    assert _amplification([(10.0, 0.25), (10.0, 0.25), (-5.0, 0.25)]) == pytest.approx(np.exp(5.0))
    assert _amplification([(-1.0, 1.0)]) == 1.0


def test_the_check_reports_the_papers_conditions_as_what_they_are():
    result = loop_stability("dsc", "paper", dsc=DSCGains(), spacing=5.0)
    assert result.conditions is not None and result.conditions.holds
    assert "sufficient for the continuous, unsaturated loop" in result.report()


def test_the_divergence_rule():
    rule = Divergence([0.5, 1.0], [24.0])
    t = np.arange(0.0, 3.0, 0.005)
    errors = np.zeros((t.size, 2))
    v = np.zeros((t.size, 1))
    v[(t > 0.5) & (t < 0.5 + 0.9 * SATURATION_HELD)] = 24.0  # held at the limit, but not for long enough
    rule.update(t[:300], errors[:300], v[:300])
    rule.update(t[300:], errors[300:], v[300:])
    assert not rule.result()["diverged"] and rule.result()["saturated_fraction"] == pytest.approx(0.3, abs=0.01)
    errors[t >= 2.5, 1] = 1.2  # the second joint passes its bound
    again = Divergence([0.5, 1.0], [24.0])
    again.update(t, errors, v)
    assert again.result()["diverged"] and again.result()["diverged_at"] == pytest.approx(2.5)
    held = Divergence([0.5, 1.0], [24.0])
    pinned = np.where(t[:, None] > 1.0, -24.0, 0.0)
    held.update(t, np.zeros_like(errors), pinned)
    assert held.at == pytest.approx(1.0 + SATURATION_HELD + 0.005, abs=0.006)


def test_error_bounds_follow_the_workspace(tmp_path):
    assert np.allclose(error_bounds(load_rig("paper")), [np.pi / 2])
    links = [Link(0.5, 0.2, 0.02), Link(0.2, 0.15, 0.015), Link(0.1, 0.1, 0.01)]
    path = tmp_path / "ranged.xml"
    path.write_text(chain_rig(links, ranges=[(-0.5, 0.5), (-0.02, 0.03), (-2.0, 2.0)]))
    assert np.allclose(error_bounds(load_rig(path)), [1.0, 0.1, np.pi / 2])  # the range's width, 0.1 rad at least, 90 deg at most


@pytest.mark.parametrize("name", HARD)
def test_hard_rigs_are_tracked_with_their_derived_gains(name):
    """DSC and the adaptive DSC at the low preset, the adaptive DSC at the high preset: none loses its trajectory."""
    rig = load_rig(RIGS / f"{name}.xml")
    gains = rig_gains(rig)
    for loop, friction in (("dsc", "low"), ("adsc", "low"), ("adsc", "high")):
        metrics = run_direct(loop, friction, 15.0, rig=rig, **gains.for_loop(loop)).metrics()
        assert not metrics["diverged"], (name, loop, friction, metrics["diverged_at"])


def test_a_light_finger_loses_the_adaptive_dsc_with_the_paper_rigs_learning_rates_and_the_run_says_so():
    rig = load_rig(RIGS / "finger.xml")
    paper = run_direct("adsc", "low", 15.0, rig=rig, dsc=DSCGains(), adaptive=AdaptiveGains()).metrics()
    derived = run_direct("adsc", "low", 15.0, rig=rig, **rig_gains(rig).for_loop("adsc")).metrics()
    assert paper["diverged"] and paper["saturated_fraction"] > 0.1
    assert not derived["diverged"] and derived["mean_error"] < 0.1

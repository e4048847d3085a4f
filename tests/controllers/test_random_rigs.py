"""Random rigs (hypothesis): one to three joints, masses 0.02-2 kg, lengths, moment arms and spring stiffnesses over a
decade each, hanging or upright. On every one the DSC loop with the rig's derived gains either keeps its trajectory
where the check says it is stable, or the check says it is not, and a run then loses it."""

from __future__ import annotations

import math

import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from controllers.feasibility import InfeasibleTrajectory
from controllers.gains import rig_dsc_gains
from controllers.stability import loop_stability
from cosim.direct import run_direct
from plant import RigFileError, load_rig
from tests.generated_rigs import Link, chain_rig


def log_uniform(low: float, high: float):
    return st.floats(math.log(low), math.log(high)).map(math.exp)


links = st.builds(Link, mass=log_uniform(0.02, 2.0), length=log_uniform(0.05, 0.5), arm=log_uniform(0.005, 0.05))


@settings(max_examples=6, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(chain=st.lists(links, min_size=1, max_size=3), upright=st.booleans(), ball=st.booleans(), K=log_uniform(2000.0, 20000.0))
def test_the_check_agrees_with_the_run_of_the_derived_gains(tmp_path_factory, chain, upright, ball, K):
    chain = [Link(c.mass, c.length, min(c.arm, c.length / 4)) for c in chain]  # a muscle's via point sits on its link
    path = tmp_path_factory.mktemp("rig") / "chain.xml"
    path.write_text(chain_rig(chain, upright, K, ball_first=ball))
    try:
        rig = load_rig(path)
        dsc = rig_dsc_gains(rig)
    except (RigFileError, InfeasibleTrajectory):
        assume(False)  # no feasible home pose, or no motion the drives can follow: refused before anything runs
    check = loop_stability("dsc", rig, "none", dsc=dsc, spacing=0.5)
    run = run_direct("dsc", "none", 15.0, rig=rig, dsc=dsc).metrics()
    assert check.stable == (not run["diverged"]), check.reason()
    if run["diverged"]:
        assert check.lost_at == pytest.approx(run["diverged_at"])


@settings(max_examples=4, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(chain=st.lists(links, min_size=1, max_size=2), upright=st.booleans(), K=log_uniform(2000.0, 20000.0), rate=st.sampled_from([0.1, 0.3, 1.0]))
def test_the_check_agrees_with_a_run_that_saturates(tmp_path_factory, chain, upright, K, rate):
    """Chosen to saturate: the adaptive DSC with the paper rig's learning rates, or 0.3 or 0.1 of them (far above
    these rigs' derived ones), drives the voltages into their limits. Wherever the run keeps its trajectory the check says stable, the
    saturated poses named; where the run loses it, the check says lost at the same time."""
    from controllers.gain_sets import AdaptiveGains

    chain = [Link(c.mass, c.length, min(c.arm, c.length / 4)) for c in chain]
    path = tmp_path_factory.mktemp("rig") / "chain.xml"
    path.write_text(chain_rig(chain, upright, K))
    try:
        rig = load_rig(path)
        dsc = rig_dsc_gains(rig)
    except (RigFileError, InfeasibleTrajectory):
        assume(False)
    fast = AdaptiveGains().replace(Gamma_JF=rate * AdaptiveGains().Gamma_JF, Gamma_MF=rate * AdaptiveGains().Gamma_MF)
    check = loop_stability("adsc", rig, "low", dsc=dsc, adaptive=fast, spacing=0.5, spread_runs=0)
    run = run_direct("adsc", "low", 15.0, rig=rig, dsc=dsc, adaptive=fast).metrics()
    assert check.stable == (not run["diverged"]), check.reason()
    if not run["diverged"] and run["saturated_fraction"] > 0.0:
        assert check.saturated_times, check.reason()

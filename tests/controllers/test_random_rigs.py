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

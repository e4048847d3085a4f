"""Regression of the three loops against committed 1 s references, with the project's own pytest plugin.

Regenerate the references with ``python -m cosim.testing --regenerate tests/references``.
"""

from pathlib import Path

import pytest

from cosim.testing import assert_trajectory_close

REFERENCES = Path(__file__).resolve().parent.parent / "references"
# the pose: smooth signals. FMPy's band resamples the reference between its samples, so the sharp
# voltage spikes of a switching law (the adaptive DSC's dead zone) leave a tight band even when equal
POSE = [f"plant.alpha[{k}]" for k in range(1, 5)] + [f"plant.omega[{k}]" for k in range(1, 4)]


@pytest.mark.parametrize("loop, friction", [("cfc", "low"), ("dsc", "low"), ("adsc", "high")])
def test_loop_matches_its_committed_reference(cosim_system, loop, friction):
    result = cosim_system(loop, friction=friction).run(stop_time=1.0)
    # FMPy's band, 0.1 % of each signal's range wide: narrow enough that a change in the models shows
    # (the band resamples the reference between its samples, so a band of zero width fails even an equal run)
    assert_trajectory_close(result, REFERENCES / f"{loop}.csv", variables=POSE, rtol=1e-3, atol=1e-9)


def test_a_one_percent_gain_change_fails_the_regression(cosim_system):
    result = cosim_system("dsc", overrides={"dsc.Lambda1": 10.1}).run(stop_time=1.0)
    with pytest.raises(AssertionError, match="leaves the band"):
        assert_trajectory_close(result, REFERENCES / "dsc.csv", variables=POSE, rtol=1e-3, atol=1e-9)

"""The pytest plugin, tested with pytest's own pytester: assertions, their messages, fixture clean-up."""

import numpy as np
import pytest

from cosim.testing import assert_metrics, assert_trajectory_close

CHECKS = """
import numpy as np
from cosim.testing import assert_trajectory_close

def reference():
    t = np.linspace(0, 1, 201)
    data = np.empty(201, dtype=[("time", float), ("x", float)])
    data["time"], data["x"] = t, np.sin(2 * np.pi * t)
    return data

def test_inside_the_band():
    result = reference()
    result["x"] += 0.01
    assert_trajectory_close(result, reference(), rtol=0.1)

def test_outside_the_band():
    result = reference()
    result["x"][120:] += 1.0
    assert_trajectory_close(result, reference(), rtol=0.1)
"""


def test_trajectory_assertion_passes_inside_the_band_and_names_the_first_exit(pytester):
    pytester.makepyfile(CHECKS)
    outcome = pytester.runpytest_subprocess("-p", "no:cacheprovider")  # FMUs in the inner session stay out of this process
    outcome.assert_outcomes(passed=1, failed=1)
    outcome.stdout.fnmatch_lines(["*x leaves the band first at t = 0.6 s: * not in [[]*, *[]] (81 samples outside)*"])


CLEANUP = """
import pytest

made = []

def test_fails_after_making_a_system(cosim_system):
    made.append(cosim_system("cfc"))
    raise RuntimeError("the test fails")

def test_the_failed_tests_system_was_freed():
    assert made and not any(i.alive for i in made[0].master.instances)
"""


def test_cosim_system_frees_its_instances_when_the_test_fails(pytester, fmu_dir):
    pytester.makepyfile(CLEANUP)
    outcome = pytester.runpytest_subprocess("-p", "no:cacheprovider")  # FMUs in the inner session stay out of this process
    outcome.assert_outcomes(passed=1, failed=1)


def test_cosim_system_runs_like_cosim_run_and_reuses_its_instances(cosim_system, fmu_dir):
    import cosim

    system = cosim_system("dsc", friction="high", overrides={"dsc.Lambda1": 8.0})
    first, second = system.run(stop_time=0.5), system.run(stop_time=0.5)
    direct = cosim.run("dsc", "high", {"dsc.Lambda1": 8.0}, stop_time=0.5, fmu_dir=fmu_dir)
    assert first.metrics == second.metrics == direct.metrics
    assert_metrics(first, mean_error=0.01, max_effort=24.0)


def test_metrics_assertion_names_every_bound_exceeded():
    class Result:
        metrics = {"mean_error": 0.02, "max_effort": 30.0, "mean_effort": 1.0}

    with pytest.raises(AssertionError) as error:
        assert_metrics(Result(), mean_error=0.01, max_effort=24.0, mean_effort=2.0, peak=1.0)
    text = str(error.value)
    assert "mean_error = 0.02 exceeds 0.01" in text and "max_effort = 30 exceeds 24" in text
    assert "peak: no such metric" in text and "mean_effort" not in text.split("\n", 1)[1].replace("known:", "").split("peak")[0]


def test_trajectory_assertion_reports_a_missing_variable():
    t = np.linspace(0, 1, 11)
    ref = np.empty(11, dtype=[("time", float), ("a", float)])
    ref["time"], ref["a"] = t, t
    with pytest.raises(AssertionError, match="b: not in the reference"):
        assert_trajectory_close(ref, ref, variables=["b"])

"""Fuzzed inputs: random parameter and input values run or are refused with a message; the host never crashes.

Bounded and seeded (hypothesis, derandomised, a fixed number of examples per FMU).
"""

import math

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from fmus import FMUS

from ..conftest import LoggedSlave

VALUES = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([0.0, -1.0, 1e300, -1e300, math.nan, math.inf, -math.inf, 1e-300]),
    st.floats(min_value=-10.0, max_value=10.0),
)
FUZZ = settings(max_examples=12, derandomize=True, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])


@pytest.fixture(scope="module")
def unzipped(fmu_dir, tmp_path_factory):
    root = tmp_path_factory.mktemp("fuzz")
    return {name: (fmu_dir / f"{name}.fmu", extract(fmu_dir / f"{name}.fmu", unzipdir=root / name)) for name in FMUS}


def refused_with_a_sentence(slave: LoggedSlave) -> None:
    text = slave.log_text()
    assert "[ERROR]" in text, text
    error = text.split("[ERROR]", 1)[1]
    assert "Traceback" not in error, error  # a sentence, not a crash report


@pytest.mark.parametrize("name", sorted(FMUS))
def test_random_parameters_and_inputs_run_or_are_refused_and_never_crash_the_host(unzipped, name):
    fmu, folder = unzipped[name]
    md = read_model_description(fmu)
    reals = [v for v in md.modelVariables if v.type == "Real" and v.causality in ("parameter", "input")]
    integers = [v for v in md.modelVariables if v.type == "Integer" and v.causality == "parameter"]
    outputs = [v.name for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
    step = float(md.defaultExperiment.stepSize)

    @FUZZ
    @given(
        picks=st.lists(st.tuples(st.sampled_from(reals), VALUES), min_size=1, max_size=4),
        ints=st.lists(st.tuples(st.sampled_from(integers), st.integers(-3, 12)), max_size=2) if integers else st.just([]),
    )
    def case(picks, ints):
        s = LoggedSlave(fmu, folder)
        try:
            s.slave.setupExperiment(startTime=0.0)
            s.slave.enterInitializationMode()
            s.slave.setReal([s.vr[v.name] for v, _ in picks], [x for _, x in picks])
            if ints:
                s.slave.setInteger([s.vr[v.name] for v, _ in ints], [x for _, x in ints])
            try:
                s.slave.exitInitializationMode()
            except FMICallException:
                refused_with_a_sentence(s)
                return
            for k in range(3):
                try:
                    s.slave.doStep(k * step, step)
                except FMICallException:
                    refused_with_a_sentence(s)
                    return
            values = s.slave.getReal([s.vr[n] for n in outputs])
            assert np.all(np.isfinite(values)), "a step that was not refused left non-finite outputs"
        finally:
            try:
                s.close()  # the instance can always be freed
            except FMICallException:
                pass

    case()


@FUZZ
@given(value=VALUES, target=st.sampled_from(["plant.K", "plant.m", "dsc.Lambda1", "plant.tau_s", "muscle1.mu1", "plant.alpha0[2]", "reference.amplitude_deg"]))
def test_random_overrides_through_the_api_run_or_raise_a_cosim_error(fmu_dir, value, target):
    import cosim
    from cosim.fmi import CosimError

    try:
        result = cosim.run("dsc", stop_time=0.05, fmu_dir=fmu_dir, overrides={target: value}, layout="distributed")
    except CosimError as error:
        assert str(error) and "Traceback" not in str(error).split("FMU log:")[0]
        return
    assert np.isfinite(result.metrics["mean_error"])

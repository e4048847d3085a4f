"""The master's multi-rate semantics, exactly, with tiny FMUs; and its error paths."""

import math

import numpy as np
import pytest

from cosim import CosimError, Master
from cosim.system import Connection

from .conftest import chain

RECORD = ["counter.n", "gain.y", "gain.calls", "integrator.x"]


def expected_chain(n_ticks: int, jacobi: bool):
    """The chain counter (3 ticks) -> gain (2 ticks, k = 10) -> integrator (1 tick), tick 1 ms, by hand.

    Gauss-Seidel: the gain reads the counter as it is at t, the integrator the gain's newest output.
    Jacobi (libcosim): inputs change only when a transfer happens, after a tick whose new count is
    a multiple of the lcm of the two periods: counter -> gain every 6 ticks, gain -> integrator every 2.
    """
    h = 1e-3

    def n(k):
        return math.ceil(k / 3)  # counter steps at 0, 3, 6, ...: steps taken before tick k

    y, x = 0.0, 0.0
    gain_u, integrator_u = 0.0, 0.0  # transferred at initialisation: counter 0, gain 10 * 0
    rows = []
    for k in range(n_ticks + 1):
        if not jacobi:
            if k < n_ticks and k % 2 == 0:
                y = 10.0 * n(k)
            rows.append([n(k), y, x])
            if k < n_ticks:
                x += h * y
            continue
        rows.append([n(k), y, x])
        if k == n_ticks:
            break
        if k % 2 == 0:
            y = 10.0 * gain_u
        x += h * integrator_u
        count = k + 1
        if count % 6 == 0:
            gain_u = float(n(count))
        if count % 2 == 0:
            integrator_u = y
    return np.array(rows)


@pytest.mark.parametrize("algorithm", ["gauss-seidel", "jacobi"])
def test_multi_rate_hold_order_and_step_counts(tiny_dir, algorithm):
    with Master(chain(), tiny_dir, algorithm) as master:
        assert master.tick == pytest.approx(1e-3) and master.period == {"counter": 3, "gain": 2, "integrator": 1}
        rec = master.run(12e-3, RECORD, record_interval=1e-3)
    np.testing.assert_allclose(rec.time, np.arange(13) * 1e-3, atol=1e-15)
    expected = expected_chain(12, algorithm == "jacobi")
    np.testing.assert_allclose(rec.values[:, [0, 1, 3]], expected, rtol=0, atol=1e-12)
    # step counts: the gain stepped at 0, 2, ..., 10 ms; the counter at 0, 3, 6, 9 ms
    assert rec["gain.calls"][-1] == 6 and rec["counter.n"][-1] == 4
    # hold: between its steps the gain's output does not change
    y = rec["gain.y"]
    if algorithm == "gauss-seidel":
        assert np.all(y[1:12:2] == y[0:11:2])


def test_gauss_seidel_steps_controllers_before_state_only_components(tiny_dir):
    with Master(chain(), tiny_dir) as master:
        assert [i.name for i in master.order] == ["gain", "counter", "integrator"]
        assert not master.by_name["counter"].fmu.feedthrough and master.by_name["gain"].fmu.feedthrough


def test_a_failing_step_names_the_component_and_time_frees_everything_and_keeps_the_record(tiny_dir):
    master = Master(chain(fail_at=5e-3), tiny_dir)
    with master, pytest.raises(CosimError) as error:
        master.run(12e-3, RECORD, record_interval=1e-3)
    assert error.value.component == "gain" and error.value.time == pytest.approx(6e-3)
    assert "told to fail from t = 0.005 s" in str(error.value)
    assert error.value.result.time[-1] == pytest.approx(5e-3)  # everything up to the failure
    assert not any(i.alive for i in master.instances)


def test_missing_fmu_file_is_named(tiny_dir):
    system = chain()
    system.components[1].source = "Nope.fmu"
    with pytest.raises(CosimError, match=r"component 'gain': FMU file 'Nope\.fmu' not found"):
        Master(system, tiny_dir)


def test_unknown_variable_in_a_connection_is_named_with_close_matches(tiny_dir):
    system = chain()
    system.connections.append(Connection("gain", "yy", "integrator", "u"))
    with pytest.raises(CosimError, match=r"component 'gain' \(Gain.fmu\) has no variable 'yy'; did you mean y\?"):
        Master(system, tiny_dir)


def test_an_input_connected_twice_and_an_output_used_as_input_are_refused(tiny_dir):
    system = chain()
    system.connections.append(Connection("counter", "t_end", "gain", "u"))
    with pytest.raises(CosimError, match=r"input gain\.u is connected twice"):
        Master(system, tiny_dir)
    system = chain()
    system.connections.append(Connection("gain", "y", "counter", "n"))
    with pytest.raises(CosimError, match=r"counter\.n is a output, not an input"):
        Master(system, tiny_dir)


def test_incompatible_step_sizes_and_stop_times_are_refused(tiny_dir):
    with pytest.raises(CosimError, match="not a whole number of nanoseconds"):
        Master(chain(counter=1e-3 / 3), tiny_dir)
    with Master(chain(), tiny_dir) as master, pytest.raises(CosimError, match="not a multiple of the base tick"):
        master.run(12.5e-3)

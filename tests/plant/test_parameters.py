"""Bad input: a clear ValueError naming the parameter and its allowed range."""

import numpy as np
import pytest

from plant import Plant, RigParameters


@pytest.mark.parametrize(
    "name, value, message",
    [
        ("m", 0.0, "m must be > 0 kg, got 0.0"),
        ("K", -1.0, "K must be > 0 N/m, got -1.0"),
        ("r_s", -0.006, "r_s must be > 0 m"),
        ("R_A", 0.0, "R_A must be > 0 Ohm"),
        ("mu_c", 1.0, "mu_c must be in [0, 1), got 1.0"),
        ("mu_c", -0.1, "mu_c must be in [0, 1)"),
        ("tau_s", float("nan"), "tau_s must be >= 0 N.m, got nan"),
        ("eta_G", 1.5, "eta_G must be in (0, 1]"),
    ],
)
def test_out_of_range_parameter_names_itself_and_its_range(name, value, message):
    with pytest.raises(ValueError, match=message.replace("[", r"\[").replace("(", r"\(").replace(")", r"\)")):
        RigParameters().replace(**{name: value})


def test_inertia_must_be_positive_definite():
    with pytest.raises(ValueError, match="H must be positive definite"):
        RigParameters(H=np.diag([0.03, 0.03, -0.001]))


def test_friction_presets_are_the_papers():
    high = RigParameters.reference("high")
    assert (high.tau_s, high.tau_c, high.mu_c) == (0.05, 0.04, 0.4)
    assert RigParameters.reference("low").mu_c == 0.0
    with pytest.raises(ValueError, match="friction must be one of"):
        RigParameters.reference("medium")


@pytest.mark.parametrize("substeps", [0, -1, 1.5])
def test_substeps_must_be_a_positive_integer(substeps):
    with pytest.raises(ValueError, match="substeps must be an integer >= 1"):
        Plant(substeps=substeps)


def test_non_unit_initial_quaternion_is_refused():
    with pytest.raises(ValueError, match="alpha0 must be a unit quaternion"):
        Plant(alpha0=[2.0, 0.0, 0.0, 0.0])


def test_an_rk4_unstable_step_is_refused_with_the_smallest_stable_substeps():
    params = RigParameters.reference("high", omega_eps=2e-3)  # ratio 10 at 2 substeps of 1 ms
    plant = Plant(params, substeps=2)
    with pytest.raises(ValueError, match=r"use substeps >= 8\b"):
        plant.step(plant.holding_voltage, 1e-3)
    Plant(params, substeps=8).step(plant.holding_voltage, 1e-3)  # the suggested value works
    assert params.min_substeps(1e-3) == 8


def test_non_finite_voltage_is_refused_and_leaves_the_state_unchanged():
    plant = Plant()
    before = plant.x.copy()
    v = plant.holding_voltage.copy()
    v[2] = np.nan
    with pytest.raises(ValueError, match=r"non-finite voltage input v\[3\]"):
        plant.step(v, 1e-3)
    np.testing.assert_array_equal(plant.x, before)

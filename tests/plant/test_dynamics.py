"""Physics invariants of the plant on the paper rig, and the generic plant against the analytic oracle."""

import numpy as np
import pytest

from plant import Plant, RigParameters, SphericalJoint, muscle_jacobian, rk4_step, state_derivative, total_energy
from plant import quaternion as quat

FRICTIONLESS = {"tau_s": 0.0, "tau_c": 0.0, "mu_v": 0.0, "mu_c": 0.0}


def rotation_angle(a, b):
    """Angle (rad) of the rotation between two unit quaternions."""
    d = quat.multiply(quat.conjugate(a), b)
    return 2 * np.arctan2(np.linalg.norm(d[1:]), abs(d[0]))


def test_energy_never_rises_with_shorted_motors_and_no_friction():
    plant = Plant(RigParameters(**FRICTIONLESS))
    x = plant.x.copy()
    x[0:4] = quat.from_rotation_vector([0.25, -0.15, 0.3])  # released away from equilibrium
    x[4:7] = [0.5, -0.3, 1.0]
    plant.set_state(x)
    energies = [total_energy(plant.x, plant.params, plant.l_rest)]
    for _ in range(2000):
        plant.step(np.zeros(5), 1e-3)
        energies.append(total_energy(plant.x, plant.params, plant.l_rest))
    rises = np.diff(energies)
    assert energies[0] - energies[-1] > 1e-3  # the motors really do dissipate
    assert rises.max() <= 1e-12 * energies[0]


@pytest.mark.parametrize("friction", ["low", "high"])
def test_rest_stays_at_rest_under_holding_voltages(friction):
    plant = Plant(RigParameters.reference(friction))
    for _ in range(5000):
        plant.step(plant.holding_voltage, 1e-3)
        assert abs(np.linalg.norm(plant.alpha) - 1.0) < 1e-12
    assert rotation_angle(plant.alpha0, plant.alpha) < 1e-4
    np.testing.assert_allclose(plant.f, plant.f0, atol=1e-6)


def test_initial_state_is_a_static_equilibrium_at_a_gravity_loaded_pose():
    alpha0 = quat.from_rotation_vector([0.3, -0.2, 0.1])
    params = RigParameters.reference("high")
    plant = Plant(params, alpha0=alpha0)
    dx = state_derivative(plant.x, plant.holding_voltage, params, plant.l_rest)
    assert np.max(np.abs(dx)) < 1e-10
    assert np.all(plant.f0 >= params.f_min - 1e-9)
    assert np.linalg.norm(SphericalJoint.from_parameters(params).gravity_torque(alpha0)) > 0.1  # gravity really loads this pose


def test_a_muscle_lengthened_past_its_rest_length_carries_exactly_zero_force():
    plant = Plant()
    x = plant.x.copy()
    m = plant.params.n_muscles
    # unwind spindle 3 until its spring extension is negative
    x[7 + 2] = -2.0 * plant.f0[2] / (plant.params.K * plant.params.r_s)
    plant.set_state(x)
    assert plant.f[2] == 0.0
    assert np.all(plant.f[[0, 1, 3, 4]] > 0.0)
    dx = state_derivative(plant.x, np.zeros(m), plant.params, plant.l_rest)
    assert dx[7 + m + 2] == 0.0  # a slack tendon loads its spindle with nothing


@pytest.mark.parametrize("friction", ["low", "high"])
def test_generic_plant_equals_the_analytic_oracle(friction):
    params = RigParameters.reference(friction, K_nl=2e5)
    plant = Plant(params)  # MuJoCo's skeleton in the compiled kernel
    x = plant.x.copy()
    for k in range(300):
        v = plant.holding_voltage + 2.0 * np.sin(0.02 * k + np.arange(5))
        plant.step(v, 1e-3)
        x = rk4_step(x, v, 1e-3, 2, params, plant.l_rest)  # the hand-written single-link model
    np.testing.assert_allclose(plant.x, x, rtol=0, atol=1e-12)
    assert rotation_angle(plant.alpha0, plant.alpha) > 1e-3  # it really moved


def test_rk4_error_falls_with_the_fourth_power_of_the_step():
    params = RigParameters(**FRICTIONLESS)

    def final_state(substeps):
        plant = Plant(params, substeps=substeps)
        for k in range(200):
            plant.step(plant.holding_voltage + np.sin(0.05 * k + np.arange(5)), 1e-3)
        return plant.x

    exact = final_state(64)
    e1 = np.max(np.abs(final_state(1) - exact))
    e2 = np.max(np.abs(final_state(2) - exact))
    assert 12.0 < e1 / e2 < 20.0  # 2^4 = 16


def test_voltage_saturates_at_v_max():
    a, b = Plant(), Plant()
    a.step(np.full(5, 24.0), 1e-3)
    b.step(np.full(5, 1000.0), 1e-3)
    np.testing.assert_array_equal(a.x, b.x)


@pytest.mark.parametrize("reading", ["loss", "coulomb"])
def test_both_readings_of_tendon_friction_equal_the_analytic_oracle(reading):
    params = RigParameters.reference("high", tendon_friction=reading)
    plant = Plant(params)
    x = plant.x.copy()
    for k in range(300):
        v = plant.holding_voltage + 2.0 * np.sin(0.02 * k + np.arange(5))
        plant.step(v, 1e-3)
        x = rk4_step(x, v, 1e-3, plant.substeps, params, plant.l_rest)
    np.testing.assert_allclose(plant.x, x, rtol=0, atol=1e-12)
    assert rotation_angle(plant.alpha0, plant.alpha) > 1e-3


def test_coulomb_tendon_friction_only_removes_energy_with_shorted_motors():
    params = RigParameters(tau_s=0.0, tau_c=0.0, mu_v=0.0, mu_c=0.4, tendon_friction="coulomb")
    plant = Plant(params)
    x = plant.x.copy()
    x[0:4] = quat.from_rotation_vector([0.25, -0.15, 0.3])
    x[4:7] = [0.5, -0.3, 1.0]
    plant.set_state(x)
    energies = [plant.energy()]
    for _ in range(1500):
        plant.step(np.zeros(5), 1e-3)
        energies.append(plant.energy())
    assert np.diff(energies).max() <= 1e-10 * energies[0]
    motors_only = Plant(RigParameters(tau_s=0.0, tau_c=0.0, mu_v=0.0, mu_c=0.0))
    motors_only.set_state(x)
    for _ in range(1500):
        motors_only.step(np.zeros(5), 1e-3)
    assert energies[-1] < motors_only.energy() - 1e-4  # the tendon friction really dissipates, on top of the motors


def test_coulomb_tendon_friction_has_no_loss_at_rest():
    alpha0 = quat.from_rotation_vector([0.3, -0.2, 0.1])
    loss, coulomb = (Plant(RigParameters.reference("high", tendon_friction=r), alpha0=alpha0) for r in ("loss", "coulomb"))
    joint = SphericalJoint.from_parameters(loss.params)
    L, tau_G = muscle_jacobian(joint, alpha0, loss.params), joint.gravity_torque(alpha0)
    np.testing.assert_allclose(-L.T @ (0.6 * loss.f0), tau_G, atol=1e-9)  # the loss reading loses 40 % at rest too
    np.testing.assert_allclose(-L.T @ coulomb.f0, tau_G, atol=1e-9)  # the coulomb reading: all of it arrives
    assert coulomb.f0.sum() < loss.f0.sum()
    dx = state_derivative(coulomb.x, coulomb.holding_voltage, coulomb.params, coulomb.l_rest)
    assert np.max(np.abs(dx)) < 1e-10
    for _ in range(2000):
        coulomb.step(coulomb.holding_voltage, 1e-3)
    assert rotation_angle(coulomb.alpha0, coulomb.alpha) < 1e-4


def test_an_unstable_coulomb_regularisation_is_refused_with_the_smallest_substeps():
    params = RigParameters.reference("high", tendon_friction="coulomb", l_dot_eps=2e-5)
    with pytest.raises(ValueError, match=r"coulomb tendon friction.*use substeps >= \d+"):
        Plant(params, substeps=2).step(np.zeros(5) + Plant(params).holding_voltage, 1e-3)
    automatic = Plant(params)
    assert automatic.substeps > 2
    automatic.step(automatic.holding_voltage, 1e-3)
    with pytest.raises(ValueError, match=r"tendon_friction must be 'loss' \(1\) or 'coulomb' \(2\)"):
        RigParameters(tendon_friction="sticky")

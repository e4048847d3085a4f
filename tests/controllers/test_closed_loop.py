"""The controllers with the plant library (no FMI): hold still, follow a move, learn friction."""

import numpy as np
import pytest

from controllers import ReferenceTrajectory
from controllers.dsc import DSCMuscle
from controllers.gains import AdaptiveGains, DSCGains
from controllers.orientation import rotation_angle
from cosim.direct import run_direct
from plant import Plant, RigParameters, joint_friction


@pytest.mark.parametrize("loop", ["cfc", "dsc", "adsc"])
def test_each_controller_holds_the_rest_pose(loop):
    hold = ReferenceTrajectory(amplitude_deg=0.0)
    result = run_direct(loop, "high", stop_time=1.0, trajectory=hold)
    assert result.angle_error.max() < 1e-4
    assert np.all(np.abs(result.v) < 1.0)


# CFC lags this fast move (peak 0.55 rad/s) by about half its amplitude: the series elasticity
# it neglects; the DSC laws account for it (measured: max error 0.093, 0.0067, 0.0021 rad)
@pytest.mark.parametrize("loop, bound", [("cfc", 0.12), ("dsc", 0.01), ("adsc", 0.005)])
def test_each_controller_follows_a_one_second_move(loop, bound):
    move = ReferenceTrajectory(amplitude_deg=10.0, duration=1.0)
    result = run_direct(loop, "low", stop_time=1.0, trajectory=move)
    assert result.angle_error.max() < bound
    reached = max(rotation_angle(np.array([1.0, 0, 0, 0]), a) for a in result.alpha)
    assert reached > 0.5 * np.radians(10.0)


def test_dsc_muscle_level_tracks_a_ten_newton_force_step_within_50_ms():
    # a link so heavy that it stays put: the muscle level alone
    params = RigParameters(m=1e4, H=np.diag([3e4, 3e4, 1.25e3]), g=0.0)
    plant = Plant(params)
    muscle = DSCMuscle(params, DSCGains(), n=params.n_muscles)
    target = plant.f0.copy()
    target[0] += 10.0
    for _k in range(50):
        v = muscle.step(target, np.zeros(5), plant.f, plant.theta_dot, 1e-3)
        plant.step(v, 1e-3)
    assert abs(plant.f[0] - target[0]) < 1.0  # within 10 % of the step after 50 ms
    np.testing.assert_allclose(plant.f[1:], target[1:], atol=0.5)


def test_adaptive_joint_friction_estimate_matches_the_stribeck_torque_it_visited():
    """Joint friction alone (high preset, no tendon loss), so that the joint network's share is identifiable.

    With the tendon loss on as well, both networks cancel one torque deficit together and the
    split between them is not unique (the joint network can end with the opposite sign while
    tracking stays at ~1e-3 rad); see the issue's closing note.
    """
    params = RigParameters.reference("high", mu_c=0.0)
    result = run_direct("adsc", plant_params=params, stop_time=15.0, adaptive=AdaptiveGains(Gamma_MF=0.0))
    central = result.controllers["central"]
    late = result.time > 10.0  # the last third: the way back down, after the network met these rates
    omega = result.omega[late][:, :2].ravel()  # the tilting axes; the z rate stays below 4e-3 rad/s
    axis = np.tile([0, 1], int(late.sum()))
    seen = (np.abs(omega) > 0.02) & (np.abs(omega) < 0.2)
    estimate = np.array([central.joint_friction_estimate(np.full(3, w))[j] for w, j in zip(omega[seen], axis[seen])])
    true = joint_friction(omega[seen], params)
    assert seen.sum() > 100
    assert np.median(np.abs(estimate - true)) < 0.01  # of a 0.04-0.05 N m Stribeck torque
    assert result.angle_error.mean() < 0.005


def test_adaptive_dsc_recovers_tracking_under_high_friction():
    adaptive = run_direct("adsc", "high", stop_time=15.0).angle_error.mean()
    plain = run_direct("dsc", "high", stop_time=15.0).angle_error.mean()
    assert adaptive < 0.25 * plain and adaptive < 0.01


def test_held_joint_activations_make_the_adaptive_law_blind_to_the_rates_sign_and_keep_the_check_stable():
    """The linearisation of ``cosim check`` holds the joint networks' activations at the run's rate (the
    compensation switches with the rate's sign, which a Jacobian by differences would read as a gain of
    1e3): held, the compiled law's friction estimate does not follow the rate; released, it does. Without
    the hold the paper rig's default adaptive loop reads as growing from t = 4.25 s (radius 1.04, 1.12 at
    13.75 s); with it every pose stays below 0.99, as with the Python laws before."""
    from controllers.adaptive import AdaptiveDSCCentral
    from controllers.gains import rig_gains
    from controllers.stability import loop_stability
    from plant import quaternion as quat

    law = AdaptiveDSCCentral(RigParameters())
    weights = np.concatenate([np.tile(0.05 * np.sign(law.joint_net.centres), 3), np.zeros(law.theta_mf.size)])  # an odd friction estimate
    a_d, w_d, wd_d = ReferenceTrajectory().at(3.0)
    alpha = quat.multiply(a_d, quat.from_rotation_vector([0.01, -0.02, 0.005]))
    f = np.full(5, 10.0)

    def estimate(omega):
        law.set_state(weights)
        law.step(alpha, omega, f, a_d, w_d, wd_d, 5e-3)
        return law.tau_F_hat.copy()

    law.hold_joint_activations(np.full(3, 0.02))
    np.testing.assert_array_equal(estimate(np.full(3, 0.02)), estimate(np.full(3, -0.02)))
    law.hold_joint_activations(None)
    assert np.abs(estimate(np.full(3, 0.02)) - estimate(np.full(3, -0.02))).max() > 1e-4
    check = loop_stability("adsc", "paper", stop_time=6.0, **rig_gains("paper").for_loop("adsc"))
    assert max(p.radius for p in check.poses) < 0.99

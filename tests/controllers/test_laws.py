"""Force distribution, orientation error and the stability check."""

import numpy as np
import pytest

from controllers.distribution import ForceDistribution
from controllers.gains import DSCGains
from controllers.orientation import orientation_error, rotation_angle
from controllers.stability import check_stability
from plant import RigParameters, SphericalJoint, muscle_jacobian
from plant import quaternion as quat
from tests.quadprog_reference import quadprog_forces

PARAMS = RigParameters()
JOINT = SphericalJoint.from_parameters(PARAMS)


def feasible_instances(n, seed=0):
    """Random poses and torques that some forces >= f_min produce exactly."""
    rng = np.random.default_rng(seed)
    for _ in range(n):
        alpha = quat.from_rotation_vector(rng.normal(scale=0.3, size=3))
        L = muscle_jacobian(JOINT, alpha, PARAMS)
        f = rng.uniform(PARAMS.f_min + 1.0, 80.0, PARAMS.n_muscles)
        yield L, -L.T @ f


def test_qp_meets_the_torque_and_the_bounds_and_agrees_with_quadprog_and_daqp():
    import qpsolvers

    distribution = ForceDistribution(PARAMS.f_min)
    for L, tau in feasible_instances(100):
        f = distribution(L, tau)
        np.testing.assert_allclose(-L.T @ f, tau, atol=1e-8)
        assert np.all(f >= PARAMS.f_min - 1e-9)
        np.testing.assert_allclose(f, quadprog_forces(L, tau, PARAMS.f_min), rtol=1e-9, atol=1e-9)
        daqp = qpsolvers.solve_qp(P=np.eye(5), q=np.zeros(5), A=-L.T, b=tau, lb=np.full(5, PARAMS.f_min), solver="daqp")
        np.testing.assert_allclose(f, daqp, atol=1e-6)
    assert distribution.fallbacks == 0


def test_relaxed_fallback_is_the_bounded_least_squares_solution_of_quadprog_on_random_infeasible_torques():
    """Muscles that only pull, asked for torques they cannot make: the compiled active-set solution equals quadprog's."""
    import qpsolvers

    rng = np.random.default_rng(7)
    distribution = ForceDistribution(2.0)
    for trial in range(60):
        m, n = int(rng.integers(2, 12)), int(rng.integers(1, 5))
        L = rng.normal(size=(m, n))
        L[:, 0] = np.abs(L[:, 0]) + 0.01  # every muscle pulls -x: +x torque is out of reach
        tau = rng.normal(size=n)
        tau[0] = abs(tau[0]) + 0.1
        before = distribution.fallbacks
        f = distribution(L, tau)
        assert distribution.fallbacks == before + 1, trial
        eps = 1e-6 * max(float(np.sum(L * L)), 1e-12)
        expected = qpsolvers.solve_qp(P=L @ L.T + eps * np.eye(m), q=L @ tau, lb=np.full(m, 2.0), solver="quadprog")
        np.testing.assert_allclose(f, expected, rtol=1e-7, atol=1e-7 * max(1.0, float(np.abs(expected).max())), err_msg=f"trial {trial}")


def test_the_warm_started_distribution_gives_the_cold_forces_and_a_dropped_muscle_starts_cold():
    """Poses and torques that drift as along a trajectory, a tendon failing half-way, an infeasible torque: each call's
    forces are those of a distribution that starts cold every time, and the kept active set forgets what no longer holds."""
    rng = np.random.default_rng(11)
    warm, cold = ForceDistribution(PARAMS.f_min), ForceDistribution(PARAMS.f_min)
    rotation, f = rng.normal(scale=0.3, size=3), rng.uniform(PARAMS.f_min + 1.0, 60.0, PARAMS.n_muscles)
    disabled = np.zeros(PARAMS.n_muscles, dtype=bool)
    for step in range(200):
        rotation, f = rotation + rng.normal(scale=3e-3, size=3), np.clip(f + rng.normal(scale=0.5, size=PARAMS.n_muscles), PARAMS.f_min, None)
        L = muscle_jacobian(JOINT, quat.from_rotation_vector(rotation), PARAMS)
        disabled[2] = step >= 100
        tau = -L.T @ np.where(disabled, 0.0, f)
        if step == 150:
            tau = np.array([50.0, 0.0, 0.0])  # beyond what four muscles pull
        cold.reset()
        got, expected = warm(L, tau, disabled), cold(L, tau, disabled)
        np.testing.assert_allclose(got, expected, rtol=0, atol=1e-9 * max(1.0, np.abs(expected).max()), err_msg=f"step {step}")
        assert got[2] == 0.0 if disabled[2] else got[2] >= PARAMS.f_min - 1e-9
        if step == 150:
            assert not warm.active_set.any()  # after the relaxed problem: the next call starts cold
        else:
            assert (warm.active_set[2] == 4) == disabled[2]  # MSK_OFF: a disabled muscle's place
    assert warm.fallbacks == cold.fallbacks == 1


@pytest.mark.parametrize("law", ["cfc", "dsc", "adsc"])
def test_a_reset_central_law_repeats_its_run_to_the_bit_and_a_restored_one_continues_it(law):
    """The active set that warm-starts eq. 14 is state: a reset clears it (a new run is the first one again, to the
    bit) and a snapshot carries it (a restored law steps as the original does)."""
    from controllers.adaptive import AdaptiveDSCCentral
    from controllers.cfc import CFCCentral
    from controllers.dsc import DSCCentral
    from controllers.trajectory import ReferenceTrajectory

    central = {"cfc": CFCCentral, "dsc": DSCCentral, "adsc": AdaptiveDSCCentral}[law](PARAMS)
    trajectory = ReferenceTrajectory()

    def run(times) -> np.ndarray:
        outputs = []
        for t in times:
            a_d, w_d, wd_d = trajectory.at(t)
            alpha, omega = quat.multiply(a_d, quat.from_rotation_vector([0.01, -0.02, 0.005])), w_d + 0.01
            if law == "cfc":
                outputs.append(central.step(alpha, omega, a_d, w_d, wd_d))
            else:
                outputs.append(np.concatenate(central.step(alpha, omega, np.full(5, 10.0), a_d, w_d, wd_d, 5e-3)))
        return np.array(outputs)

    times = np.arange(0.0, 1.0, 5e-3)
    first = run(times)
    assert central.active_set.any()  # the next step would start warm
    central.reset()
    np.testing.assert_array_equal(run(times), first)
    central.reset()
    run(times[:100])
    saved = central.snapshot()
    rest = run(times[100:])
    central.restore(saved)
    np.testing.assert_array_equal(run(times[100:]), rest)


def test_infeasible_torque_takes_the_counted_fallback_and_gives_finite_forces():
    distribution = ForceDistribution(PARAMS.f_min)
    # the reference rig's muscles positively span torque space: every torque is feasible there.
    # With all moment arms about x of one sign (as after losing muscles), +x torque is not.
    L = muscle_jacobian(JOINT, np.array([1.0, 0, 0, 0]), PARAMS)
    L[:, 0] = np.abs(L[:, 0]) + 0.01
    tau = np.array([0.5, 0.0, 0.0])
    f = distribution(L, tau)
    assert distribution.fallbacks == 1
    assert np.all(np.isfinite(f)) and np.all(f >= PARAMS.f_min - 1e-9)
    np.testing.assert_allclose(f, PARAMS.f_min, atol=1e-6)  # the least -x torque it can make


@pytest.mark.parametrize("seed", range(5))
def test_orientation_error_is_half_a_small_body_rotation(seed):
    rng = np.random.default_rng(seed)
    alpha = quat.from_rotation_vector(rng.normal(size=3))
    rho = rng.normal(scale=1e-3, size=3)
    alpha_d = quat.multiply(alpha, quat.from_rotation_vector(rho))
    np.testing.assert_allclose(orientation_error(alpha, alpha_d), rho / 2, atol=1e-9)
    assert rotation_angle(alpha, alpha_d) == pytest.approx(np.linalg.norm(rho), rel=1e-6)
    np.testing.assert_allclose(orientation_error(alpha, -alpha_d), rho / 2, atol=1e-9)  # sign-invariant


def test_stability_conditions_hold_for_the_defaults_and_fail_for_a_violating_set():
    assert check_stability().holds
    assert check_stability(DSCGains(), c1=10.0, c2=0.005, k_e=1.0).holds
    bad = check_stability(DSCGains(Lambda2=1.0), c1=10.0, c2=0.005, k_e=1.0)
    assert not bad.conditions["31"] and bad.conditions["28"]
    assert not check_stability(DSCGains(mu1=0.5), c1=10.0, c2=0.005, k_e=0.1).conditions["28"]


def test_the_check_command_prints_every_condition(capsys):
    from cosim.cli import main

    for rig in ("paper", "arm"):
        assert main(["check", "dsc", "--rig", rig]) == 0
        out = capsys.readouterr().out
        assert f"rig '{rig}'" in out and all(f"({n}) holds" in out for n in range(28, 33))

"""The controller FMUs through FMPy: equal to the library laws, independent instances, tunable gains."""

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from controllers.adaptive import AdaptiveDSCCentral
from controllers.cfc import CFCCentral
from controllers.dsc import DSCMuscle
from controllers.gains import CFCGains, DSCGains
from controllers.trajectory import ReferenceTrajectory
from plant import RigParameters
from plant import quaternion as quat

PARAMS = RigParameters()


def names(base, n):
    return [f"{base}[{k}]" for k in range(1, n + 1)]


def central_inputs(t):
    alpha_d, omega_d, omega_dot_d = ReferenceTrajectory().at(t)
    alpha = quat.multiply(alpha_d, quat.from_rotation_vector([0.01 * np.sin(t), -0.02, 0.005]))
    omega = omega_d + np.array([0.01, -0.02, 0.03]) * np.cos(t)
    f = 10.0 + 5.0 * np.sin(t + np.arange(5))
    return alpha, omega, f, alpha_d, omega_d, omega_dot_d


def test_five_dscmuscle_instances_keep_independent_state(open_slave):
    slaves = [open_slave("DSCMuscle", f"muscle{i}") for i in range(1, 6)]
    laws = [DSCMuscle(PARAMS, DSCGains()) for _ in range(5)]
    for i, s in enumerate(slaves, start=1):
        s.slave.setupExperiment(startTime=0.0)
        s.slave.enterInitializationMode()
        s.slave.setInteger([s.vr["muscle"]], [i])
        s.slave.exitInitializationMode()
    for k in range(200):
        t = k * 1e-3
        for i, (s, law) in enumerate(zip(slaves, laws)):
            u = {"phi1": 10.0 + i + np.sin(5 * t), "phi2_ffw": 0.3 * i, "f": 9.0 + i, "theta_dot": 0.1 * np.cos(3 * t)}
            s.set(u)
            s.slave.doStep(t, 1e-3)
            expected = law.step(*[np.array([u[n]]) for n in ("phi1", "phi2_ffw", "f", "theta_dot")], 1e-3)
            assert s.get(["v"])[0] == pytest.approx(float(expected[0]), abs=1e-12)
    assert len({round(s.get(["v"])[0], 9) for s in slaves}) == 5


def test_adaptive_dsc_fmu_equals_the_library_law(open_slave):
    s = open_slave("AdaptiveDSC")
    s.initialize()
    law = AdaptiveDSCCentral(PARAMS)
    inputs = ["alpha", "omega", "f", "alpha_d", "omega_d", "omega_dot_d"]
    sizes = [4, 3, 5, 4, 3, 3]
    for k in range(100):
        t = k * 5e-3
        u = central_inputs(t)
        s.set({n: v for base, size, value in zip(inputs, sizes, u) for n, v in zip(names(base, size), value)})
        s.slave.doStep(t, 5e-3)
        phi1, phi2 = law.step(*u, 5e-3)
        np.testing.assert_allclose(s.get(names("phi1", 5) + names("phi2_ffw", 5)), np.r_[phi1, phi2], rtol=0, atol=1e-9)
    np.testing.assert_allclose(s.get(names("tau_F_hat", 3)), law.tau_F_hat, atol=1e-12)
    assert np.abs(law.tau_F_hat).max() > 0  # it really adapted


def test_cfc_gains_are_tunable_between_steps(open_slave):
    s = open_slave("CFC")
    s.initialize()
    u = central_inputs(1.0)
    inputs = ["alpha", "omega", "alpha_d", "omega_d", "omega_dot_d"]
    values = {n: v for base, size, value in zip(inputs, [4, 3, 4, 3, 3], [u[0], u[1], u[3], u[4], u[5]]) for n, v in zip(names(base, size), value)}
    s.set(values)
    s.slave.doStep(0.0, 5e-3)
    s.set({"P": 400.0})
    s.slave.doStep(5e-3, 5e-3)
    expected = CFCCentral(PARAMS, CFCGains(P=400.0)).step(u[0], u[1], u[3], u[4], u[5])
    np.testing.assert_allclose(s.get(names("f_d", 5)), expected, atol=1e-9)


def test_bad_gain_fails_initialisation_naming_it(open_slave):
    s = open_slave("DSCMuscle")
    with pytest.raises(FMICallException):
        s.initialize({"mu1": 0.0})
    assert "mu1 must be > 0 s, got 0.0" in s.log_text()

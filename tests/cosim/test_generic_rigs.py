"""The closed loops on any rig: the paper rig through the generic path equals the analytic plant, the arm runs."""

import numpy as np
import pytest

import controllers.closed_loop
from controllers import RigTrajectory
from cosim.direct import run_direct
from plant import RigParameters, SphericalJoint, load_rig, muscle_forces, muscle_lengths, rk4_step, spring_extension, static_pretension


class AnalyticPlant:
    """The paper rig's plant written out by hand (:mod:`plant.dynamics`), with the stepped plant's interface."""

    def __init__(self, params, alpha0):
        self.params = params
        joint = SphericalJoint.from_parameters(params)
        self.f0 = static_pretension(joint, alpha0, params)
        self.l_rest = muscle_lengths(joint, alpha0, params) - spring_extension(self.f0, params)
        self.x = np.concatenate([alpha0, np.zeros(3 + 2 * params.n_muscles)])
        self.f = muscle_forces(self.x, params, self.l_rest)

    alpha = property(lambda self: self.x[:4])
    omega = property(lambda self: self.x[4:7])
    theta_dot = property(lambda self: self.x[7 + self.params.n_muscles :])

    def step(self, v, h):
        self.x = rk4_step(self.x, v, h, 2, self.params, self.l_rest)
        self.f = muscle_forces(self.x, self.params, self.l_rest)


def test_the_paper_rig_through_the_generic_path_equals_the_analytic_plant(monkeypatch):
    generic = run_direct("dsc", friction="low", stop_time=15.0)
    params = RigParameters.reference("low")
    built = []
    monkeypatch.setattr(controllers.closed_loop, "Plant", lambda rig, alpha0: built.append(AnalyticPlant(params, alpha0)) or built[-1])
    analytic = run_direct("dsc", friction="low", stop_time=15.0)
    assert len(built) == 1 and built[0].x.shape == (17,)  # the loop really ran on the analytic plant
    assert np.abs(generic.angle_error - analytic.angle_error).max() < 1e-9
    np.testing.assert_allclose(generic.alpha, analytic.alpha, rtol=0, atol=1e-9)
    assert generic.angle_error.mean() == pytest.approx(0.0030, abs=5e-5)  # the reproduction's number


# measured over these 4 s: max error 0.067 (CFC), 0.019 (DSC), 0.0033 rad (adaptive DSC)
@pytest.mark.parametrize("loop, bound", [("cfc", 0.08), ("dsc", 0.025), ("adsc", 0.005)])
def test_each_controller_follows_the_default_trajectory_on_the_arm(loop, bound):
    result = run_direct(loop, rig="arm", friction="low", stop_time=4.0)
    assert result.angle_error.max() < bound
    assert result.joint_errors.shape == (len(result.time), 2)
    reached = result.alpha[-1, 4]  # the elbow really flexes: 45 deg at 7.5 s, 25 deg at 4 s
    assert reached > 0.9 * RigTrajectory(load_rig("arm")).at(4.0)[0][4]
    assert result.controllers["central"].fallbacks == 0


def test_the_adaptive_dsc_has_one_joint_network_per_dof_and_one_tendon_network_per_muscle():
    result = run_direct("adsc", rig="arm", friction="high", stop_time=0.5)
    central = result.controllers["central"]
    assert central.theta_jf.shape == (4, 15) and central.theta_mf.shape == (9, 11)
    assert np.abs(central.theta_jf).max() > 0.0  # it learns


def test_metrics_of_several_joints_combine_the_per_joint_errors():
    result = run_direct("cfc", rig="arm", friction="high", stop_time=2.0)
    e = result.joint_errors
    np.testing.assert_allclose(result.angle_error, np.sqrt(e[:, 0] ** 2 + e[:, 1] ** 2))
    metrics = result.metrics()
    assert metrics["mean_error"] == pytest.approx(result.angle_error.mean())
    assert metrics["max_error_elbow"] == pytest.approx(e[:, 1].max())


def test_the_drawing_follows_each_muscle_through_its_via_points():
    from cosim.draw import rig_drawing

    rig = load_rig("arm")
    drawing = rig_drawing(rig)
    paths = dict(zip(drawing["muscle_names"], drawing["paths"]))
    assert len(paths["biceps"]) == 3 and len(paths["flexor"]) == 2
    np.testing.assert_allclose(paths["biceps"][0], rig.model.site("o_biceps").pos)  # origin on the torso (world)
    np.testing.assert_allclose(paths["biceps"][2], [0.025, 0.0, -0.34])  # insertion on the forearm, home pose
    assert len(drawing["joints"]) == 2 and len(drawing["segments"]) >= 2


def test_cosim_draw_and_the_direct_table_take_a_rig(tmp_path):
    from cosim.cli import main
    from cosim.direct import run_table

    assert main(["draw", "--rig", "arm", "--out", str(tmp_path / "arm.png")]) == 0
    assert (tmp_path / "arm.png").stat().st_size > 10_000
    out = run_table("arm", tmp_path / "table", stop_time=0.5)
    rows = (out / "direct.md").read_text().splitlines()
    assert len(rows) == 2 + 6 and "mean elbow (rad)" in rows[0]
    assert (out / "joint_errors.png").exists()
    with pytest.raises(SystemExit):
        main(["draw", "--rig", str(tmp_path / "missing.xml")])


def test_the_coulomb_reading_runs_through_the_fmus_as_in_the_library(fmu_dir):
    import cosim
    from plant import RigParameters

    fmi = cosim.run("dsc", "high", stop_time=2.0, fmu_dir=fmu_dir, layout="bank", tendon_friction="coulomb")
    direct = run_direct("dsc", plant_params=RigParameters.reference("high", tendon_friction="coulomb"), stop_time=2.0)
    assert np.abs(fmi.angle_error - direct.angle_error).max() < 1e-9
    loss = cosim.run("dsc", "high", stop_time=2.0, fmu_dir=fmu_dir, layout="bank")
    assert abs(loss.metrics["mean_error"] - fmi.metrics["mean_error"]) > 1e-3  # the readings really differ

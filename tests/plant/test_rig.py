"""Rigs described in MJCF: loading and refusing files, the generic skeleton and plant on the arm."""

import numpy as np
import pytest

from controllers import RigTrajectory
from plant import MuJoCoSkeleton, Plant, RigFileError, RigParameters, load_rig, rig_pretension
from plant import quaternion as quat
from plant.mjcf import paper_mjcf
from plant.rig import RIGS
from tests.plant.invariants import energies_with_shorted_motors

ARM = load_rig("arm")
FRICTIONLESS = {"tau_s": 0.0, "tau_c": 0.0, "mu_v": 0.0, "mu_c": 0.0}


def random_poses(rig, n, seed=0):
    """Poses spread over the workspace: each ball turned up to ~40 deg, each hinge in [-0.3, 1.2] rad."""
    rng = np.random.default_rng(seed)
    poses = []
    for _ in range(n):
        q = np.array(rig.home, dtype=float)
        for j in rig.joints:
            if j.kind == "ball":
                q[j.qpos : j.qpos + 4] = quat.multiply(q[j.qpos : j.qpos + 4], quat.exp_map(rng.uniform(-0.4, 0.4, 3)))
            else:
                q[j.qpos] = rng.uniform(-0.3, 1.2)
        poses.append(q)
    return poses


def moved(rig, pose, dof, eps):
    """``pose`` moved by ``eps`` along one degree of freedom (a ball about its body axis)."""
    q = np.array(pose, dtype=float)
    for j in rig.joints:
        if j.kind == "ball" and j.dof <= dof < j.dof + 3:
            e = np.zeros(3)
            e[dof - j.dof] = eps
            q[j.qpos : j.qpos + 4] = quat.multiply(q[j.qpos : j.qpos + 4], quat.exp_map(e))
        elif j.kind == "hinge" and j.dof == dof:
            q[j.qpos] += eps
    return q


def test_the_shipped_paper_rig_is_the_mjcf_of_the_reference_parameters():
    assert RIGS["paper"].read_text() == paper_mjcf(RigParameters())
    rig = load_rig("paper")
    assert (rig.nq, rig.nv, rig.n_muscles) == (4, 3, 5)
    H = MuJoCoSkeleton(rig).mass_matrix(rig.home)
    np.testing.assert_allclose(H, RigParameters().H, rtol=0, atol=1e-15)


def test_arm_has_a_ball_shoulder_a_hinge_elbow_and_biarticular_muscles():
    assert [(j.name, j.kind) for j in ARM.joints] == [("shoulder", "ball"), ("elbow", "hinge")]
    assert ARM.n_muscles >= 8
    L = MuJoCoSkeleton(ARM).muscle_jacobian(ARM.home)
    crosses = (np.abs(L[:, :3]).sum(axis=1) > 1e-3) & (np.abs(L[:, 3]) > 1e-3)
    assert crosses.sum() >= 1  # at least one muscle moves with both joints
    assert [ARM.muscle_names[i] for i in np.flatnonzero(crosses)] == ["biceps", "triceps"]


def test_muscle_jacobian_matches_finite_differences_of_tendon_lengths_on_the_arm():
    skeleton = MuJoCoSkeleton(ARM)
    eps = 1e-6
    for pose in random_poses(ARM, 20):
        L = skeleton.terms(pose).L
        fd = np.column_stack([(skeleton.tendon_lengths(moved(ARM, pose, k, eps)) - skeleton.tendon_lengths(moved(ARM, pose, k, -eps))) / (2 * eps) for k in range(ARM.nv)])
        np.testing.assert_allclose(L, fd, rtol=0, atol=1e-8)


def test_coriolis_matrix_gives_the_bias_torque_and_H_dot_minus_2C_is_skew_on_the_arm():
    skeleton = MuJoCoSkeleton(ARM)
    rng = np.random.default_rng(1)
    for pose in random_poses(ARM, 10, seed=2):
        q_dot = rng.uniform(-2.0, 2.0, ARM.nv)
        terms = skeleton.terms(pose)
        C = skeleton.coriolis(pose, q_dot, terms)
        # C q_dot is MuJoCo's recursive Newton-Euler Coriolis and centripetal torque
        np.testing.assert_allclose(C @ q_dot, skeleton.bias(pose, q_dot) - terms.tau_G, rtol=0, atol=1e-8)
        # H_dot along the motion, by differences of H over a short integration of the pose
        dt = 1e-6
        A = skeleton.pose_map(pose)
        H_dot = (skeleton.mass_matrix(pose + dt * A @ q_dot) - skeleton.mass_matrix(pose - dt * A @ q_dot)) / (2 * dt)
        N = H_dot - 2.0 * C
        np.testing.assert_allclose(N + N.T, 0.0, atol=1e-7)
        assert np.abs(C).max() > 1e-3  # a real Coriolis matrix, not zero


def test_energy_never_rises_with_shorted_motors_and_no_friction_on_the_arm():
    plant = Plant(ARM.replace(**FRICTIONLESS))
    x = plant.x.copy()
    x[plant.rig.nq : plant.rig.nq + plant.rig.nv] = [0.6, -0.4, 1.0, 1.5]  # released with a swing
    plant.set_state(x)
    energies = energies_with_shorted_motors(plant, 1500)
    assert energies[0] - energies[-1] > 1e-3  # the motors really do dissipate
    assert np.diff(energies).max() <= 1e-10 * energies[0]


@pytest.mark.parametrize("friction", ["low", "high"])
def test_the_arm_holds_its_home_pose_for_five_seconds(friction):
    plant = Plant(ARM.with_friction(friction))
    for _ in range(5000):
        plant.step(plant.holding_voltage, 1e-3)
    assert np.abs(plant.alpha - plant.alpha0).max() < 1e-4
    np.testing.assert_allclose(plant.f, plant.f0, atol=1e-6)


@pytest.mark.parametrize("friction", ["low", "high"])
def test_the_arms_pretension_is_feasible_along_the_trajectory_under_150_N(friction):
    rig = ARM.with_friction(friction)
    trajectory = RigTrajectory(rig)
    forces = [rig_pretension(rig, trajectory.at(t)[0]) for t in np.linspace(0.0, 15.0, 31)]
    assert np.max(forces) <= 150.0
    assert np.max(forces) > 10.0  # the poses really load the muscles


def test_a_rig_file_can_override_parameters_for_the_rig_and_per_muscle(tmp_path):
    text = (
        RIGS["arm"]
        .read_text()
        .replace("<worldbody>", '<custom><numeric name="msk:K" data="4000"/><numeric name="msk:K:flexor" data="6000"/><numeric name="msk:tau_s:elbow" data="0.03"/></custom>\n  <worldbody>', 1)
    )
    path = tmp_path / "mine.xml"
    path.write_text(text)
    rig = load_rig(path)
    K = dict(zip(rig.muscle_names, rig.muscle["K"]))
    assert K["flexor"] == 6000.0 and K["sh1"] == 4000.0 and K["biceps"] == 4000.0
    assert rig.joint_friction["tau_s"].tolist() == [0.01, 0.01, 0.01, 0.03]
    assert rig.muscle_parameters(5).g1 == 6000.0 * 0.006


def test_a_light_distal_link_gets_enough_substeps_by_default(tmp_path):
    # a 0.05 kg distal link: its friction damper needs more than two RK4 substeps at the high preset
    text = RIGS["arm"].read_text().replace('mass="0.5" diaginertia="0.002717 0.002717 0.000225"', 'mass="0.05" diaginertia="0.00002 0.00002 0.000002"')
    path = tmp_path / "light.xml"
    path.write_text(text)
    rig = load_rig(path).with_friction("high")
    plant = Plant(rig)
    assert plant.substeps == rig.min_substeps(1e-3) > 2
    with pytest.raises(ValueError, match=rf"use substeps >= {plant.substeps}\b"):
        Plant(rig, substeps=2).step(plant.holding_voltage, 1e-3)
    plant.step(plant.holding_voltage, 1e-3)
    assert Plant("paper").substeps == 2


BAD_FILES = {
    "a free joint": ('<joint name="shoulder" type="ball"/>', '<freejoint name="shoulder"/>', "joint 'shoulder' is a free joint"),
    "a slide joint": ('<joint name="elbow" type="hinge" axis="0 -1 0"/>', '<joint name="elbow" type="slide" axis="0 -1 0"/>', "joint 'elbow' is a slide joint"),
    "a joint frictionloss": ('<joint name="elbow" type="hinge" axis="0 -1 0"/>', '<joint name="elbow" type="hinge" axis="0 -1 0" frictionloss="0.1"/>', "joint 'elbow' has frictionloss"),
    "a joint damping": (
        '<joint name="elbow" type="hinge" axis="0 -1 0"/>',
        '<joint name="elbow" type="hinge" axis="0 -1 0" damping="0.1"/>',
        "joint 'elbow' has damping = 0.1; the plant models joint friction itself (msk:tau_s, msk:tau_c, msk:mu_v ...), so MuJoCo's would count twice; cosim import-rig FILE --out RIG.xml translates a published model",
    ),
    "a body without mass": ('<inertial pos="0 0 -0.125" mass="0.5" diaginertia="0.002717 0.002717 0.000225"/>', "", "forearm"),
    "a tendon stiffness": ('<spatial name="flexor" width="0.002">', '<spatial name="flexor" width="0.002" stiffness="100">', "tendon 'flexor' has stiffness"),
    "an unknown msk parameter": ("<worldbody>", '<custom><numeric name="msk:Kx" data="1"/></custom><worldbody>', 'unknown parameter <numeric name="msk:Kx">'),
    "an msk parameter out of range": ("<worldbody>", '<custom><numeric name="msk:eta_G:biceps" data="1.5"/></custom><worldbody>', "msk:eta_G:biceps must be in (0, 1]"),
    "an unknown muscle": ("<worldbody>", '<custom><numeric name="msk:K:deltoid" data="1"/></custom><worldbody>', "muscle 'deltoid', which is not a tendon"),
    "an actuator": ("</tendon>", '</tendon><actuator><motor joint="elbow"/></actuator>', "actuator"),
}


@pytest.mark.parametrize("case", sorted(BAD_FILES))
def test_a_bad_rig_file_is_refused_naming_the_file_and_the_element(tmp_path, case):
    old, new, message = BAD_FILES[case]
    text = RIGS["arm"].read_text()
    assert old in text
    path = tmp_path / "bad.xml"
    path.write_text(text.replace(old, new, 1))
    with pytest.raises(RigFileError) as error:
        load_rig(path)
    assert str(path) in str(error.value)
    assert message in str(error.value)


def test_a_rig_without_spatial_tendons_is_refused(tmp_path):
    text = RIGS["paper"].read_text()
    start, end = text.index("  <tendon>"), text.index("</tendon>") + len("</tendon>\n")
    path = tmp_path / "no_muscles.xml"
    path.write_text(text[:start] + text[end:])
    with pytest.raises(RigFileError, match=r"no_muscles.xml: no spatial tendons"):
        load_rig(path)


def test_a_home_pose_the_muscles_cannot_hold_is_refused_with_its_torques(tmp_path):
    # the paper's link tilted 80 deg: gravity needs more than the muscles' moment arms allow at this pose
    text = RIGS["paper"].read_text().replace("</tendon>", '</tendon>\n  <keyframe><key name="home" qpos="0.64279 0.76604 0 0"/></keyframe>')
    path = tmp_path / "tilted.xml"
    path.write_text(text)
    with pytest.raises(RigFileError) as error:
        load_rig(path)
    message = str(error.value)
    assert "tilted.xml: home pose: the muscles cannot hold the pose" in message
    assert "shoulder_x" in message and "N m against gravity" in message


def test_an_unknown_rig_name_is_refused():
    with pytest.raises(RigFileError, match="neither a shipped rig"):
        load_rig("octopus")


def test_a_muscle_wrapping_over_a_geom_has_the_jacobian_of_its_wrapped_length(tmp_path):
    # the extensor wraps over a cylinder at the elbow (axis along the hinge): MuJoCo computes the path
    text = RIGS["arm"].read_text()
    text = text.replace(
        '<site name="i_flexor"',
        '<geom name="trochlea" type="cylinder" size="0.028 0.03" quat="0.7071068 0.7071068 0 0" contype="0" conaffinity="0" mass="0"/>\n        <site name="side_elbow" pos="-0.05 0 0" size="0.004"/>\n        <site name="i_flexor"',
        1,
    )
    text = text.replace(
        '<spatial name="extensor" width="0.002"><site site="o_extensor"/><site site="i_extensor"/></spatial>',
        '<spatial name="extensor" width="0.002"><site site="o_extensor"/><geom geom="trochlea" sidesite="side_elbow"/><site site="i_extensor"/></spatial>',
    )
    path = tmp_path / "wrapped.xml"
    path.write_text(text)
    rig = load_rig(path)
    skeleton = MuJoCoSkeleton(rig)
    e = rig.muscle_names.index("extensor")
    flexed = np.array(rig.home, dtype=float)
    flexed[4] = 2.0
    straight = MuJoCoSkeleton(load_rig("arm")).tendon_lengths(flexed)[e]
    assert skeleton.tendon_lengths(flexed)[e] > straight + 1e-3  # the path really wraps around the geom
    eps = 1e-6
    for pose in random_poses(rig, 5, seed=3):
        pose[4] = 1.6 + 0.4 * abs(pose[4])  # flexed far enough for the path to wrap
        fd = [(skeleton.tendon_lengths(moved(rig, pose, k, eps))[e] - skeleton.tendon_lengths(moved(rig, pose, k, -eps))[e]) / (2 * eps) for k in range(rig.nv)]
        np.testing.assert_allclose(skeleton.terms(pose).L[e], fd, atol=1e-7)


def test_sensor_noise_perturbs_every_joint_of_a_rig():
    from plant.faults import SensorNoise, Sensors

    plant = Plant(ARM)
    sensors = Sensors(SensorNoise.realistic(seed=3), ARM.n_muscles, joints=ARM.joints)
    alpha_m, omega_m, f_m, theta_dot_m = sensors.measure(0.0, plant.alpha, plant.omega, plant.f, plant.theta_dot)
    assert alpha_m.shape == (5,) and omega_m.shape == (4,) and f_m.shape == (9,) and theta_dot_m.shape == (9,)
    assert np.linalg.norm(alpha_m[:4]) == pytest.approx(1.0)
    assert 0.0 < abs(alpha_m[4] - plant.alpha[4]) < 0.01  # the elbow angle is measured with noise
    assert np.all(omega_m != plant.omega)


def test_point_jacobians_of_the_forearm_match_finite_differences():
    skeleton = MuJoCoSkeleton(ARM)
    points = np.array([[0.0, 0.0, -0.25], [0.03, 0.01, -0.1]])
    eps = 1e-6
    for pose in random_poses(ARM, 5, seed=8):
        J = skeleton.point_jacobians(pose, "forearm", points)
        fd = np.stack(
            [(skeleton.point_positions(moved(ARM, pose, k, eps), "forearm", points) - skeleton.point_positions(moved(ARM, pose, k, -eps), "forearm", points)) / (2 * eps) for k in range(ARM.nv)],
            axis=-1,
        )
        np.testing.assert_allclose(J, fd, atol=1e-8)


def test_a_rig_modified_to_its_own_values_is_the_rig_itself():
    """An FMU sets its rig's own start values back into the model: that must not round the inertia through its
    decomposition (the loops through the FMUs equal the direct loops bit for bit on rigs whose inertia is not
    diagonal in the body frame)."""
    from pathlib import Path

    for rig in (load_rig("arm"), load_rig(Path(__file__).resolve().parents[2] / "examples" / "rigs" / "finger.xml")):
        bodies = {b: rig.body_inertial(b) for b in rig.bodies}
        sites = {rig.model.site(k).name: rig.site_position(rig.model.site(k).name) for k in range(rig.model.nsite)}
        assert rig.modified(gravity=-float(rig.model.opt.gravity[2]), bodies=bodies, sites=sites) is rig
        body = rig.bodies[-1]
        mass, com, H = rig.body_inertial(body)
        changed = rig.modified(bodies={body: (2 * mass, com, 2 * H)})
        assert changed is not rig and changed.body_inertial(body)[0] == 2 * mass
        assert all(np.array_equal(changed.body_inertial(b)[2], rig.body_inertial(b)[2]) for b in rig.bodies if b != body)

"""Coupled joints (MuJoCo joint equalities) as reduced coordinates: the plant against MuJoCo's own
constrained simulation, the reduced terms against derivatives of the full model, the invariants, the
refusals, the loop through the FMUs and a published model's shoulder (docs/model.md "Coupled joints")."""

from pathlib import Path

import mujoco
import numpy as np
import pytest

import cosim
from cosim.direct import run_direct
from plant import Plant, load_rig
from plant.compiled import FRICTION_ROWS, KernelPlant
from plant.mjskeleton import MuJoCoSkeleton, christoffel_coriolis, integrate_pose
from plant.rig import RigFileError
from tests.plant.invariants import energies_with_shorted_motors

DATA = Path(__file__).resolve().parents[1] / "data"
ARM = DATA / "coupled" / "coupled_arm.xml"
FRICTIONLESS = {"tau_s": 0.0, "tau_c": 0.0, "mu_v": 0.0, "mu_c": 0.0}


def elbow_of(wrist):
    """The file's coupling: elbow = 0.1 + 0.8 w + 0.5 w^2 + 0.2 w^3 (reference positions 0)."""
    return 0.1 + 0.8 * wrist + 0.5 * wrist**2 + 0.2 * wrist**3


def released(rig):
    """A state away from rest: shoulder turned 0.4 rad, wrist at 0.3 rad, all joints moving."""
    x = np.zeros(rig.nq + rig.nv + 2 * rig.n_muscles)
    axis = np.array([0.3, 0.5, 0.2]) / np.linalg.norm([0.3, 0.5, 0.2])
    x[:4] = [np.cos(0.2), *(np.sin(0.2) * axis)]
    x[4] = 0.3
    x[rig.nq : rig.nq + 4] = [0.5, -0.3, 1.0, -2.0]
    return x


def test_the_rig_holds_the_independent_joints_only():
    rig = load_rig(ARM, check_home=False)
    assert [j.name for j in rig.joints] == ["shoulder", "wrist"] and (rig.nq, rig.nv) == (5, 4)
    (c,) = rig.couplings
    assert (c.joint, c.source, c.coefficients) == ("elbow", "wrist", (0.1, 0.8, 0.5, 0.2, 0.0))
    data = MuJoCoSkeleton(rig).posed(np.array([1.0, 0, 0, 0, 0.3]))
    assert data.qpos[4] == pytest.approx(elbow_of(0.3), abs=1e-15) and data.qpos[5] == 0.3


def free_swing_kernel(rig, x0, seconds, h=1e-3):
    """The plant's kernel with every muscle off and no friction: the bare skeleton in reduced coordinates."""
    fr = np.zeros((len(FRICTION_ROWS), rig.nv))
    for row in ("omega_s", "delta_s", "omega_eps"):
        fr[FRICTION_ROWS.index(row)] = 1.0
    kernel = KernelPlant(rig, fr=fr)
    kernel.active[:] = 0.0
    x, v, out = x0.copy(), np.zeros(rig.n_muscles), []
    for _ in range(round(seconds / h)):
        kernel.lib.msk_plant_step(kernel.ref, x.ctypes.data, v.ctypes.data, h, 4)
        out.append(x[:5].copy())
    return np.array(out)


def free_swing_mujoco(rig, x0, seconds, timestep, timeconst):
    """MuJoCo's own simulation of the same skeleton, the coupling a (soft) equality constraint, no limits."""
    model = mujoco.MjModel.from_xml_path(str(ARM))
    model.opt.timestep, model.opt.integrator = timestep, mujoco.mjtIntegrator.mjINT_RK4
    model.jnt_limited[:] = 0
    model.eq_solref[0], model.eq_solimp[0] = [timeconst, 1.0], [0.9999, 0.9999, 0.001, 0.5, 2]
    data = mujoco.MjData(model)
    posed = MuJoCoSkeleton(rig).posed(x0[: rig.nq], x0[rig.nq : rig.nq + rig.nv])
    data.qpos[:], data.qvel[:] = posed.qpos, posed.qvel
    out = []
    for _ in range(round(seconds / 1e-3)):
        for _ in range(round(1e-3 / timestep)):
            mujoco.mj_step(model, data)
        out.append(np.concatenate([data.qpos[:4], data.qpos[5:6]]))
    return np.array(out)


def test_the_plants_free_swing_is_mujocos_constrained_one_as_its_constraint_stiffens():
    """Released moving, 0.5 s of swinging under gravity: MuJoCo's soft constraint converges on the
    reduced coordinates as its time constant falls (2 ms, then 0.5 ms)."""
    rig = load_rig(ARM, check_home=False)
    x0 = released(rig)
    ours = free_swing_kernel(rig, x0, 0.5)
    assert np.ptp(ours[:, 4]) > 0.5  # the wrist really swings
    soft = np.abs(free_swing_mujoco(rig, x0, 0.5, 1e-4, 0.002) - ours).max()
    stiff = np.abs(free_swing_mujoco(rig, x0, 0.5, 2e-5, 0.0005) - ours).max()
    assert stiff < 1e-4 and stiff < soft / 5


def test_the_reduced_terms_are_the_derivatives_of_the_full_models():
    """At random poses: ``L`` is the finite-difference Jacobian of the tendon lengths and ``tau_G`` the
    gradient of the potential energy in the independent coordinates; ``1/2 q_dot^T H q_dot`` is MuJoCo's
    kinetic energy of the coupled motion; and ``C q_dot + tau_G`` from the Christoffel symbols of the
    reduced ``H`` (the controllers' model) is MuJoCo's Newton-Euler with the coupling's ``s'' s_dot^2``."""
    rig = load_rig(ARM, check_home=False)
    skeleton = MuJoCoSkeleton(rig)
    rng = np.random.default_rng(3)
    eps = 1e-6
    for _ in range(6):
        pose = np.concatenate([np.array([1.0, 0, 0, 0]), [rng.uniform(-0.7, 0.7)]])
        integrate_pose(rig, pose, np.concatenate([rng.normal(scale=0.5, size=3), [0.0]]))
        q_dot = rng.normal(size=rig.nv)
        terms = skeleton.terms(pose)
        L_fd, g_fd = np.zeros((rig.n_muscles, rig.nv)), np.zeros(rig.nv)
        for k in range(rig.nv):
            plus, minus = pose.copy(), pose.copy()
            integrate_pose(rig, plus, eps * np.eye(rig.nv)[k])
            integrate_pose(rig, minus, -eps * np.eye(rig.nv)[k])
            L_fd[:, k] = (skeleton.tendon_lengths(plus) - skeleton.tendon_lengths(minus)) / (2 * eps)
            g_fd[k] = (skeleton.potential_energy(plus) - skeleton.potential_energy(minus)) / (2 * eps)
        np.testing.assert_allclose(terms.L, L_fd, atol=1e-8)
        np.testing.assert_allclose(terms.tau_G, g_fd, atol=1e-7)
        plus, minus = pose.copy(), pose.copy()
        integrate_pose(rig, plus, eps * q_dot)
        integrate_pose(rig, minus, -eps * q_dot)
        v_full = np.zeros(rig.model.nv)
        mujoco.mj_differentiatePos(rig.model, v_full, 2 * eps, skeleton.posed(minus).qpos.copy(), skeleton.posed(plus).qpos.copy())
        H_full = np.zeros((rig.model.nv, rig.model.nv))
        mujoco.mj_fullM(rig.model, skeleton.posed(pose), H_full)
        assert 0.5 * q_dot @ terms.H @ q_dot == pytest.approx(0.5 * v_full @ H_full @ v_full, rel=1e-8)
        C = christoffel_coriolis(terms.H, terms.dH, q_dot, skeleton.balls)
        np.testing.assert_allclose(C @ q_dot + terms.tau_G, skeleton.bias(pose, q_dot), atol=2e-7)


def test_energy_never_rises_on_a_coupled_rig_with_shorted_motors_and_no_friction():
    rig = load_rig(ARM).replace(**FRICTIONLESS)
    plant = Plant(rig)
    x = released(rig)
    x[rig.nq + rig.nv :] = plant.x[rig.nq + rig.nv :]
    plant.set_state(x)
    energies = energies_with_shorted_motors(plant, 1000)
    assert energies[0] - energies[-1] > 1e-3  # the motors really do dissipate
    assert np.diff(energies).max() <= 1e-9 * abs(energies[0])


def edited(tmp_path, change) -> Path:
    spec = mujoco.MjSpec.from_file(str(ARM))
    change(spec)
    path = tmp_path / "edited.xml"
    path.write_text(spec.to_xml())
    return path


def add_equality(spec, kind, name1, name2, name):
    e = spec.add_equality()
    e.type, e.name1, e.name2, e.name = kind, name1, name2 or "", name
    if kind == mujoco.mjtEq.mjEQ_JOINT:
        e.data[:5] = [0.0, 1.0, 0.0, 0.0, 0.0]
    else:
        e.objtype = mujoco.mjtObj.mjOBJ_BODY
    return e


@pytest.mark.parametrize(
    "change, message",
    [
        (lambda s: add_equality(s, mujoco.mjtEq.mjEQ_JOINT, "elbow", None, "twice"), r"joint 'elbow' is coupled twice \(equalities 'elbow_follows_wrist' and 'twice'\)"),
        (lambda s: add_equality(s, mujoco.mjtEq.mjEQ_JOINT, "wrist", "elbow", "back"), r"the joint couplings form a cycle \((elbow -> wrist -> elbow|wrist -> elbow -> wrist)\)"),
        (lambda s: add_equality(s, mujoco.mjtEq.mjEQ_WELD, "upper", "fore", "glue"), r"equality constraint 'glue' is not a joint equality"),
    ],
)
def test_couplings_the_plant_cannot_reduce_are_refused_in_one_line(tmp_path, change, message):
    with pytest.raises(RigFileError, match=message):
        load_rig(edited(tmp_path, change), check_home=False)


def test_the_coupled_rigs_loop_through_the_native_and_python_fmus_equals_the_direct_loop():
    direct = run_direct("adsc", None, 2.0, rig=str(ARM))
    for native in (False, True):
        through = cosim.run("adsc", stop_time=2.0, rig=str(ARM), native=native)
        alpha = np.column_stack([through[f"plant.alpha[{k}]"] for k in range(1, 6)])
        np.testing.assert_allclose(alpha, direct.alpha, atol=1e-9, err_msg=f"native={native}")
    assert direct.metrics()["mean_error"] < 0.05 and not direct.metrics()["diverged"]

"""The physics model of a rig (plant/physics.py): the file's model without the bodies, geoms and sites
that neither move nor pull, equal to the whole scene in everything the plant computes."""

from operator import attrgetter

import mujoco
import numpy as np
import pytest

from plant import Plant, load_rig
from plant.rig import Rig
from tests.myosuite import index_part, shoulder_part


@pytest.fixture(scope="module")
def parts(tmp_path_factory):
    """MyoSuite's hand cut to the index finger and arm cut to shoulder and elbow, imported (tests/myosuite.py)."""
    folder = tmp_path_factory.mktemp("parts")
    (folder / "hand").mkdir()
    (folder / "arm").mkdir()
    return {"index": load_rig(index_part(folder / "hand")[1]), "shoulder": load_rig(shoulder_part(folder / "arm")[1])}


def on_scene(rig: Rig) -> Rig:
    """The same rig with its whole scene as its physics model: what every rig was before the physics model."""
    return Rig(
        rig.scene, name=rig.name, path=rig.path, text=rig.text, muscle=rig.muscle, joint_friction=rig.joint_friction,
        home=rig.home, tendon_friction=rig.tendon_friction, l_dot_eps=rig.l_dot_eps, assets=rig.assets,
    )  # fmt: skip


def state(model, data, qpos, qvel):
    """Site positions, tendon lengths and Jacobian, mass matrix and bias torque of a model at a state."""
    data.qpos[:], data.qvel[:] = qpos, qvel
    mujoco.mj_normalizeQuat(model, data.qpos)
    for stage in (mujoco.mj_kinematics, mujoco.mj_comPos, mujoco.mj_tendon, mujoco.mj_makeM, mujoco.mj_comVel):
        stage(model, data)
    H = np.zeros((model.nv, model.nv))
    mujoco.mj_fullM(model, data, H)
    bias = np.zeros(model.nv)
    mujoco.mj_rne(model, data, 0, bias)
    sites = {model.site(s).name: data.site_xpos[s].copy() for s in range(model.nsite)}
    return sites, data.ten_length.copy(), data.ten_J.copy(), H, bias


def compare_at_random_states(rig: Rig, seed: int, count: int = 25, exact: bool = False) -> None:
    physics, scene = rig.model, rig.scene
    assert (physics.nq, physics.nv, physics.ntendon, physics.njnt) == (scene.nq, scene.nv, scene.ntendon, scene.njnt)
    d_physics, d_scene = mujoco.MjData(physics), mujoco.MjData(scene)
    rng = np.random.default_rng(seed)
    for _ in range(count):
        qpos = scene.qpos0 + rng.uniform(-0.4, 0.4, scene.nq)
        qvel = rng.normal(0.0, 2.0, scene.nv)
        got, want = state(physics, d_physics, qpos, qvel), state(scene, d_scene, qpos, qvel)
        for name, position in got[0].items():  # every site of the physics model where the scene has it
            np.testing.assert_allclose(position, want[0][name], rtol=0, atol=0 if exact else 1e-14, err_msg=f"site {name}")
        for a, b, what in zip(got[1:], want[1:], ("tendon lengths", "tendon Jacobian", "H", "bias")):
            if exact:
                np.testing.assert_array_equal(a, b, err_msg=what)
            else:
                np.testing.assert_allclose(a, b, rtol=1e-12, atol=1e-14 * max(1.0, np.abs(b).max()), err_msg=what)


@pytest.mark.parametrize("name", ["paper", "arm"])
def test_the_shipped_rigs_physics_is_their_scenes_to_the_bit(name):
    """Nothing to fuse on the shipped rigs, only drawing geoms to drop: every number the plant uses is the file's."""
    rig = load_rig(name)
    assert rig.model.ngeom == 0 and rig.scene.ngeom > 0 and rig.model.nbody == rig.scene.nbody
    for field in ("body_pos", "body_quat", "body_ipos", "body_iquat", "body_mass", "body_inertia", "body_subtreemass", "jnt_axis", "dof_armature", "site_pos", "wrap_objid"):
        np.testing.assert_array_equal(getattr(rig.model, field), getattr(rig.scene, field), err_msg=field)
    compare_at_random_states(rig, seed=1, exact=True)


@pytest.mark.parametrize(("part", "bodies", "sites"), [("index", (39, 4), (328, 67)), ("shoulder", (40, 9), (507, 244))])
def test_a_published_parts_physics_keeps_what_moves_and_pulls_and_equals_its_scene(parts, part, bodies, sites):
    """Static bodies fused, unused sites and drawing geoms dropped; sites, tendons, H and the bias the scene's to rounding."""
    rig = parts[part]
    assert (rig.scene.nbody, rig.model.nbody) == bodies and (rig.scene.nsite, rig.model.nsite) == sites
    wrapped = {int(rig.scene.wrap_objid[w]) for w in range(rig.scene.nwrap) if rig.scene.wrap_type[w] in (4, 5)}
    assert rig.model.ngeom == len(wrapped) < rig.scene.ngeom  # the wrapping geoms only
    assert [rig.model.joint(j).name for j in range(rig.model.njnt)] == [rig.scene.joint(j).name for j in range(rig.scene.njnt)]
    compare_at_random_states(rig, seed=2)


@pytest.mark.parametrize("part", ["index", "shoulder"])
def test_a_published_parts_plant_moves_as_on_its_whole_scene(parts, part):
    """One second of the plant under voltages away from holding, on the physics model and on the scene: equal to rounding."""
    rig = parts[part]
    runs = []
    for model_rig in (rig, on_scene(rig)):
        plant = Plant(model_rig)
        v = plant.holding_voltage * (1.0 + 0.3 * np.sin(np.arange(rig.n_muscles)))
        trajectory = []
        for _ in range(1000):
            plant.step(v, 1e-3)
            trajectory.append(plant.x.copy())
        runs.append((plant.substeps, np.array(trajectory)))
    (substeps, lean), (substeps_scene, whole) = runs
    assert substeps == substeps_scene
    assert np.ptp(whole[:, : rig.nq], axis=0).max() > 0.005  # it moves
    np.testing.assert_allclose(lean, whole, rtol=0, atol=1e-9 * np.abs(whole).max())


def test_a_body_whose_inertia_came_from_a_dropped_geom_keeps_it(tmp_path):
    """A link with no <inertial> whose mass is its drawing geom's: the physics model has no geom and the same inertia."""
    path = tmp_path / "geom_mass.xml"
    path.write_text(
        """<mujoco><worldbody><site name="o1" pos="0.05 0 0"/><site name="o2" pos="-0.05 0 0"/><site name="o3" pos="0 0.05 0"/>
        <body name="base"><body name="link"><joint name="hinge" axis="1 0 0"/><geom type="capsule" fromto="0 0 0 0 0 -0.3" size="0.03" density="1000"/>
        <site name="i1" pos="0.02 0 -0.1"/><site name="i2" pos="-0.02 0 -0.1"/><site name="marker" pos="0 0 -0.3"/></body></body></worldbody>
        <tendon><spatial name="a"><site site="o1"/><site site="i1"/></spatial><spatial name="b"><site site="o2"/><site site="i2"/></spatial></tendon></mujoco>"""
    )
    rig = load_rig(path, check_home=False)
    assert rig.model.ngeom == 0 and rig.model.nbody == 2 and rig.scene.nbody == 3  # the static base fused into the world
    assert rig.model.nsite == 4 and "marker" not in {rig.model.site(s).name for s in range(rig.model.nsite)}
    link_scene, link = rig.scene.body("link").id, rig.model.body("link").id
    assert rig.model.body_mass[link] == pytest.approx(rig.scene.body_mass[link_scene], rel=1e-14) and rig.model.body_mass[link] > 0.5
    np.testing.assert_allclose(rig.model.body_inertia[link], rig.scene.body_inertia[link_scene], rtol=1e-14)
    compare_at_random_states(rig, seed=3)


def test_the_drawing_shows_the_scene(parts):
    """cosim draw and animate draw every geom of the file (the scene), not the physics model's few."""
    from cosim.draw import rig_drawing

    rig = parts["index"]
    drawing = rig_drawing(rig)
    moving_geoms = sum(1 for g in range(rig.scene.ngeom) if rig.scene.geom_bodyid[g] != 0)
    assert len(drawing["segments"]) + len(drawing["outlines"]) >= moving_geoms > rig.model.ngeom


def test_a_physics_model_is_made_once_and_read_back_to_the_bit(tmp_path, monkeypatch):
    """The first load of a rig keeps its physics model in the cache; the next load reads it, equal in every array."""
    monkeypatch.setenv("MSK_COSIM_CACHE", str(tmp_path / "cache"))
    made = load_rig("arm", check_home=False)
    (kept,) = (tmp_path / "cache").glob("physics-*/*.mjb")
    read = load_rig("arm", check_home=False)
    assert read.model is not made.model and kept.stat().st_size > 0
    for field in ("body_mass", "body_inertia", "site_pos", "wrap_objid", "jnt_axis", "opt.gravity"):
        np.testing.assert_array_equal(attrgetter(field)(read.model), attrgetter(field)(made.model), err_msg=field)

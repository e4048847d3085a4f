"""The physics model of a rig (plant/physics.py): the file's model without the bodies, geoms and sites
that neither move nor pull, equal to the whole scene in everything the plant computes."""

from operator import attrgetter

import mujoco
import numpy as np
import pytest

from plant import MuJoCoSkeleton, Plant, load_rig
from plant.physics import offset_sites, tendon_length_offset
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
    """Site positions, tendon lengths (with the stretches a physics model leaves out) and Jacobian, mass matrix
    and bias torque of a model at a state."""
    data.qpos[:], data.qvel[:] = qpos, qvel
    mujoco.mj_normalizeQuat(model, data.qpos)
    for stage in (mujoco.mj_kinematics, mujoco.mj_comPos, mujoco.mj_tendon, mujoco.mj_makeM, mujoco.mj_comVel):
        stage(model, data)
    H = np.zeros((model.nv, model.nv))
    mujoco.mj_fullM(model, data, H)
    bias = np.zeros(model.nv)
    mujoco.mj_rne(model, data, 0, bias)
    sites = {model.site(s).name: data.site_xpos[s].copy() for s in range(model.nsite)}
    return sites, data.ten_length + tendon_length_offset(model), data.ten_J.copy(), H, bias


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
    """Nothing to fuse on the shipped rigs and no stretch of a path on one body, only drawing geoms to drop: every
    number the plant uses is the file's."""
    rig = load_rig(name)
    assert rig.model.ngeom == 0 and rig.scene.ngeom > 0 and rig.model.nbody == rig.scene.nbody
    assert rig.model.nwrap == rig.scene.nwrap and rig.model.nnumeric == rig.scene.nnumeric and not offset_sites(rig.model)  # no path shortened
    for field in ("body_pos", "body_quat", "body_ipos", "body_iquat", "body_mass", "body_inertia", "body_subtreemass", "jnt_axis", "dof_armature", "site_pos", "wrap_objid"):
        np.testing.assert_array_equal(getattr(rig.model, field), getattr(rig.scene, field), err_msg=field)
    compare_at_random_states(rig, seed=1, exact=True)


def wrapping_geoms(model) -> set[int]:
    return {int(model.wrap_objid[w]) for w in range(model.nwrap) if model.wrap_type[w] in (4, 5)}


@pytest.mark.parametrize(("part", "bodies", "sites", "wraps", "geoms"), [("index", (39, 4), (328, 52), (67, 52), (7, 3)), ("shoulder", (40, 9), (507, 148), (258, 159), (47, 20))])
def test_a_published_parts_physics_keeps_what_moves_and_pulls_and_equals_its_scene(parts, part, bodies, sites, wraps, geoms):
    """Static bodies fused, unused sites and drawing geoms dropped, the paths' stretches fixed to one body left out
    (their constant lengths carried); sites, tendon lengths, the Jacobian, H and the bias the scene's to rounding."""
    rig = parts[part]
    assert (rig.scene.nbody, rig.model.nbody) == bodies and (rig.scene.nsite, rig.model.nsite) == sites
    assert (rig.scene.nwrap, rig.model.nwrap) == wraps and (len(wrapping_geoms(rig.scene)), len(wrapping_geoms(rig.model))) == geoms
    assert rig.model.ngeom == len(wrapping_geoms(rig.model)) < rig.scene.ngeom  # the geoms the paths left wrap around, only
    assert tendon_length_offset(rig.model).min() >= 0.0 and tendon_length_offset(rig.model).max() > 1e-3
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


#: Two links on hinges, a static plate fused into the first: a path with a stretch on the first link around a
#: cylinder with a side site (left out) and one past a cylinder whose side site is on the world (kept), a path
#: through a pulley with a stretch in each branch, and a path from a site that the first leaves out.
RIGID = """<mujoco model="rigid stretches">
  <worldbody>
    <site name="o" pos="0 0.01 0.05"/><site name="o2" pos="0 -0.01 0.05"/><site name="far" pos="0 0.05 -0.2"/>
    <body name="link1">
      <joint name="j1" type="hinge" axis="1 0 0"/><inertial pos="0 0 -0.15" mass="0.5" diaginertia="0.004 0.004 0.0005"/>
      <site name="a1" pos="0 0.005 -0.05"/><site name="a2" pos="0 0.005 -0.15"/><site name="side1" pos="0 0.03 -0.1"/>
      <geom name="cyl" type="cylinder" fromto="-0.02 0 -0.1 0.02 0 -0.1" size="0.01"/>
      <site name="c1" pos="0 -0.01 -0.05"/><site name="c2" pos="0 -0.015 -0.1"/><site name="c3" pos="0 -0.01 -0.2"/>
      <site name="c4" pos="0 -0.02 -0.22"/><site name="c5" pos="0 -0.015 -0.25"/>
      <geom name="cyl2" type="cylinder" fromto="-0.02 0.01 -0.25 0.02 0.01 -0.25" size="0.008"/>
      <body name="plate" pos="0 0 -0.2">
        <site name="a3" pos="0 0.012 0"/><site name="a4" pos="0 0.01 -0.08"/>
        <body name="link2" pos="0 0 -0.1">
          <joint name="j2" type="hinge" axis="1 0 0"/><inertial pos="0 0 -0.1" mass="0.3" diaginertia="0.002 0.002 0.0003"/>
          <site name="b" pos="0 0.01 -0.05"/><site name="b2" pos="0 0.005 -0.06"/><site name="d" pos="0 -0.01 -0.05"/>
        </body>
      </body>
    </body>
  </worldbody>
  <tendon>
    <spatial name="wrapped"><site site="o"/><site site="a1"/><geom geom="cyl" sidesite="side1"/><site site="a2"/><site site="a3"/>
      <geom geom="cyl2" sidesite="far"/><site site="a4"/><site site="b"/></spatial>
    <spatial name="pulleyed"><site site="o2"/><site site="c1"/><site site="c2"/><site site="c3"/><pulley divisor="2"/>
      <site site="c3"/><site site="c4"/><site site="c5"/><site site="d"/></spatial>
    <spatial name="shared"><site site="a2"/><site site="b2"/></spatial>
  </tendon>
</mujoco>"""


def path_of(model, t: int) -> list:
    """Tendon ``t``'s path: site and geom names, a pulley's divisor."""
    out = []
    for w in range(model.tendon_adr[t], model.tendon_adr[t] + model.tendon_num[t]):
        kind, obj = int(model.wrap_type[w]), int(model.wrap_objid[w])
        out.append(model.site(obj).name if kind == 3 else model.geom(obj).name if kind in (4, 5) else float(model.wrap_prm[w]))
    return out


def test_a_paths_stretches_fixed_to_one_body_are_left_out_with_their_lengths_kept(tmp_path, monkeypatch):
    """A wrap around a cylinder with its side site on the link, and a pulley's two branches, each a stretch on one
    body (across a fused static body): the physics model keeps the stretch's first and last site, the constant
    rest of its length in the model, and the scene's lengths, Jacobian (finite differences of the lengths agree)
    and plant run; a wrap whose side site is on another body stays, and so does a site another path starts from."""
    monkeypatch.setenv("MSK_COSIM_CACHE", str(tmp_path / "cache"))
    path = tmp_path / "rigid.xml"
    path.write_text(RIGID)
    rig = load_rig(path, check_home=False)
    model, scene = rig.model, rig.scene
    assert path_of(model, 0) == ["o", "a1", "a3", "cyl2", "a4", "b"] and path_of(scene, 0) == ["o", "a1", "cyl", "a2", "a3", "cyl2", "a4", "b"]
    assert path_of(model, 1) == ["o2", "c1", "c3", 2.0, "c3", "c5", "d"] and path_of(model, 2) == ["a2", "b2"]
    assert {model.geom(g).name for g in range(model.ngeom)} == {"cyl2"} and offset_sites(model) == {"a1", "a3", "c1", "c3", "c5"}
    data = mujoco.MjData(scene)
    mujoco.mj_forward(scene, data)
    assert data.ten_wrapnum[0] == 10  # both cylinders really wrap: two tangent points each
    offset = tendon_length_offset(model)
    assert offset[0] > 5e-4 and offset[1] > 5e-4 and offset[2] == 0.0
    compare_at_random_states(rig, seed=4)
    skeleton, eps = MuJoCoSkeleton(rig), 1e-6
    for pose in np.random.default_rng(5).uniform(-0.6, 0.6, (5, 2)):
        L = skeleton.muscle_jacobian(pose)
        fd = np.column_stack([(skeleton.tendon_lengths(pose + eps * e) - skeleton.tendon_lengths(pose - eps * e)) / (2 * eps) for e in np.eye(2)])
        np.testing.assert_allclose(L, fd, rtol=0, atol=1e-8)
        np.testing.assert_allclose(L, MuJoCoSkeleton(on_scene(rig)).muscle_jacobian(pose), rtol=0, atol=1e-15)
    runs = []
    for model_rig in (rig, on_scene(rig)):
        plant = Plant(model_rig, alpha0=[0.3, -0.2], substeps=2)
        trajectory = []
        for k in range(300):
            plant.step(np.full(3, 2.0 * np.sin(0.02 * k)), 1e-3)
            trajectory.append(np.concatenate([plant.x, plant.l]))
        runs.append(np.array(trajectory))
    assert np.ptp(runs[1][:, :2], axis=0).min() > 1e-3  # it moves
    np.testing.assert_allclose(runs[0], runs[1], rtol=0, atol=1e-12)
    read = load_rig(path, check_home=False)  # from the cache: the constant lengths and their sites kept in the .mjb
    assert read.model is not model and np.array_equal(tendon_length_offset(read.model), offset) and offset_sites(read.model) == offset_sites(model)


def test_a_site_that_ends_a_left_out_stretch_stays_where_the_file_puts_it(tmp_path):
    """The constant length assumes the stretch's ends in place: moving one is refused, naming it; other sites move."""
    path = tmp_path / "rigid.xml"
    path.write_text(RIGID)
    rig = load_rig(path, check_home=False)
    moved = rig.modified(sites={"a4": rig.site_position("a4") + 0.001})
    assert moved.site_position("a4")[1] == pytest.approx(0.011)
    assert rig.modified(sites={"a3": rig.site_position("a3")}) is rig
    with pytest.raises(ValueError, match=r"site 'a3' ends a stretch of a tendon path fixed to one body"):
        rig.modified(sites={"a3": rig.site_position("a3") + 0.001})


@pytest.mark.parametrize("name", ["paper", "index"])
def test_the_kinematics_a_step_reuses_leave_its_trajectory_to_the_bit(parts, name):
    """The first RK4 stage of a step reuses the kinematics and tendons of the outputs computed at the end of the
    last: without the reuse (``posed`` NULL), the same states and lengths to the bit."""
    rig = load_rig("paper") if name == "paper" else parts[name]
    runs = []
    for reuse in (True, False):
        plant = Plant(rig)
        if not reuse:
            plant._kernel.struct.posed = None
        v = plant.holding_voltage * (1.0 + 0.5 * np.sin(np.arange(rig.n_muscles)))
        trajectory = []
        for k in range(400):
            plant.step(v * (1.0 + 0.5 * np.sin(0.02 * k)), 1e-3)
            trajectory.append(np.concatenate([plant.x, plant.l, plant.f]))
        runs.append(np.array(trajectory))
        if reuse:  # what the next step's first stage finds: the outputs' pose
            assert plant._kernel.posed[0] == 1.0 and np.array_equal(plant._kernel.posed[1:], plant.alpha)
    assert np.ptp(runs[0][:, : rig.nq], axis=0).max() > 1e-4
    np.testing.assert_array_equal(runs[0], runs[1])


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

"""Published MuJoCo models imported as rigs (plant.import_mjcf): translation, report, refusals, assets."""

from __future__ import annotations

import math
import shutil
from pathlib import Path

import numpy as np
import pytest

from controllers.feasibility import InfeasibleTrajectory, check_trajectory, default_trajectory
from controllers.workspace import margin
from plant import RigFileError, import_mjcf, load_rig
from plant.mjskeleton import MuJoCoSkeleton
from plant.physics import tendon_length_offset

DATA = Path(__file__).resolve().parent.parent / "data"
FINGER = DATA / "myosuite" / "finger" / "myofinger_v0.xml"
ARM26 = DATA / "mujoco" / "tendon_arm" / "arm26.xml"
MESHED = DATA / "meshed" / "meshed.xml"


@pytest.fixture(scope="module")
def finger(tmp_path_factory):
    out = tmp_path_factory.mktemp("finger") / "finger.xml"
    return import_mjcf(FINGER, out), load_rig(out)


def test_myosuite_finger_translates_damping_armature_and_ranges(finger):
    report, rig = finger
    assert rig.muscle_names == ("extn", "mflx", "dflx", "adabR", "adabL")
    np.testing.assert_allclose(rig.joint_friction["mu_v"], 0.5)  # damping="0.5" of the file's default class
    np.testing.assert_allclose(rig.joint_friction["tau_s"], 0.0)  # no frictionloss in the file
    np.testing.assert_allclose(rig.model.dof_armature, 0.01)
    # the armature is in the mass matrix the plant and the controllers' models use
    import copy

    import mujoco

    H = MuJoCoSkeleton(rig).mass_matrix(rig.home)
    bare = copy.copy(rig.model)
    bare.dof_armature[:] = 0.0
    data = mujoco.MjData(bare)
    data.qpos[:] = rig.home
    mujoco.mj_forward(bare, data)
    H_bare = np.zeros((bare.nv, bare.nv))
    mujoco.mj_fullM(bare, data, H_bare)
    np.testing.assert_allclose(H - H_bare, 0.01 * np.eye(rig.nv), atol=1e-12)
    assert rig.model.nu == 0 and not rig.model.tendon_limited.any()
    ranges = rig.joint_ranges
    assert ranges["IFadb"] == pytest.approx((-math.radians(25), math.radians(25)), rel=1e-5)
    assert ranges["IFpip"] == pytest.approx((0.0, math.radians(60)), abs=1e-5)
    text = report.to_markdown()
    for line in ("damping 0.5 N m s/rad -> viscous friction `msk:mu_v:IFadb`", "actuator `extn` (MuJoCo muscle", "1 plane", "tendon `extn` range [0, 0.33] m", "armature 0.01"):
        assert line in text
    assert (Path(report.destination).with_suffix(".import.md")).read_text() == text


def test_myosuite_finger_default_trajectory_stays_inside_the_ranges_and_is_feasible(finger):
    _, rig = finger
    default = default_trajectory(rig)
    motions = default.trajectory.motions
    assert motions["IFadb"].amplitude_deg == pytest.approx(20.0)  # 25 deg range less the 5 deg margin
    assert motions["IFmcp"].amplitude_deg == 45.0
    for t in np.linspace(0.0, 15.0, 61):
        alpha = default.trajectory.at(t)[0]
        for j in rig.joints:
            low, high = rig.joint_ranges[j.name]
            assert low - 1e-9 <= alpha[j.qpos] <= high - margin(low, high) + 1e-9
    assert check_trajectory(rig, default.trajectory).max_force_share < 1.0


def test_mujoco_arm26_imports_and_keeps_its_muscles(tmp_path):
    report = import_mjcf(ARM26, tmp_path / "arm26.xml")
    rig = load_rig(tmp_path / "arm26.xml")
    assert rig.muscle_names == ("SF", "SE", "EF", "EE", "BF", "BE")
    assert [j.name for j in rig.joints] == ["shoulder", "elbow"]
    np.testing.assert_allclose(rig.joint_friction["mu_v"], 0.1)
    assert any("light" in line for line in report.dropped) and any("texture" in line for line in report.dropped)
    assert default_trajectory(rig).scale == 1.0


def test_includes_are_resolved_and_meshes_carried(tmp_path):
    out = tmp_path / "deep" / "rig.xml"
    report = import_mjcf(MESHED, out)
    assert (out.parent / "rig_assets" / "cap.obj").is_file()
    rig = load_rig(out)
    assert list(rig.assets) == ["rig_assets/cap.obj"]
    assert rig.assets["rig_assets/cap.obj"] == (DATA / "meshed" / "meshes" / "cap.obj").read_bytes()
    # the copy moves as one folder
    moved = tmp_path / "moved"
    shutil.copytree(out.parent, moved)
    assert load_rig(moved / "rig.xml").digest == rig.digest
    assert report.assets and any("plane" in line for line in report.dropped)


def test_hand_written_files_are_refused_with_the_way_out(tmp_path):
    with pytest.raises(RigFileError, match=r"includes other files .*cosim import-rig FILE --out RIG.xml"):
        load_rig(MESHED)
    with pytest.raises(RigFileError, match=r"joint 'IFadb' has damping = 0.5.*cosim import-rig"):
        load_rig(DATA / "myosuite" / "finger" / "finger_v0.xml")


def _write(path: Path, body: str, extra: str = "") -> Path:
    path.write_text(f"""<mujoco model="bad">{extra}
  <worldbody>
    <site name="o1" pos="0.05 0 0"/><site name="o2" pos="-0.05 0 0"/><site name="o3" pos="0 0.05 0"/>
    <body name="link" pos="0 0 0.1">
      {body}
      <inertial pos="0 0 0.1" mass="0.5" diaginertia="0.01 0.01 0.001"/>
      <site name="i1" pos="0.03 0 0.05"/><site name="i2" pos="-0.03 0 0.05"/><site name="i3" pos="0 0.03 0.05"/>
    </body>
  </worldbody>
  <tendon>
    <spatial name="t1"><site site="o1"/><site site="i1"/></spatial>
    <spatial name="t2"><site site="o2"/><site site="i2"/></spatial>
    <spatial name="t3"><site site="o3"/><site site="i3"/></spatial>
  </tendon>
</mujoco>""")
    return path


@pytest.mark.parametrize(
    "body, extra, message",
    [
        ('<freejoint name="float"/>', "", r"joint 'float' is a free joint"),
        ('<joint name="j" type="slide" axis="1 0 0"/>', "", r"joint 'j' is a slide joint"),
        ('<joint name="j" type="hinge" axis="0 1 0"/>', '<equality><connect name="tie" body1="link" anchor="0 0 0.2"/></equality>', r"equality constraint 'tie' is a connect constraint"),
        ('<joint name="j" type="hinge" axis="0 1 0"/>', '<actuator><motor name="m" joint="j"/></actuator>', r"actuator 'm' acts on the joint 'j'"),
        ('<joint name="j" type="hinge" axis="0 1 0"/>', '<asset><mesh name="gone" file="nowhere.stl"/></asset>', r"mesh 'gone': file .*nowhere.stl not found"),
    ],
)
def test_what_the_plant_cannot_model_is_refused_by_name_and_nothing_is_written(tmp_path, body, extra, message):
    source = _write(tmp_path / "bad.xml", body, extra)
    out = tmp_path / "out" / "rig.xml"
    with pytest.raises(RigFileError, match=message) as error:
        import_mjcf(source, out)
    assert "\n" not in str(error.value)
    assert not out.parent.exists()


def test_a_home_pose_the_drives_cannot_hold_is_refused_naming_the_muscles(tmp_path):
    """cosim import-rig checks the drives (cosim.rig_import); the plant's import alone translates the file."""
    from cosim.rig_import import import_rig

    source = _write(tmp_path / "weak.xml", '<joint name="j" type="hinge" axis="0 1 0"/>', '<custom><numeric name="msk:V_max" data="0.01"/></custom>')
    out = tmp_path / "out" / "rig.xml"
    with pytest.raises(RigFileError, match=r"drives cannot hold the home pose.*muscle 't1': its drive holds at most .* N .* below its f_min"):
        import_rig(source, out)
    assert not out.exists()
    assert import_mjcf(source, out).drive == [] and out.exists()


def test_an_infeasible_trajectory_names_time_torque_and_muscles(finger):
    _, rig = finger
    weak = rig.replace(V_max=1.2)  # the drives hold 40 N each on half of 1.2 V
    with pytest.raises(InfeasibleTrajectory, match=r"t = [0-9.]+ s \(pose: IFadb .*joint torques \[IFadb .*N m.*at their force limit"):
        check_trajectory(weak, default_trajectory(rig).trajectory)
    shrunk = default_trajectory(rig.replace(V_max=2.0))
    assert 0.0 < shrunk.scale < 1.0 and "shrunk" in shrunk.note
    check_trajectory(rig.replace(V_max=2.0), shrunk.trajectory)


def test_mujocos_arm26_runs_through_the_fmus_with_its_unnamed_bodies_named(tmp_path):
    """arm26 names none of its bodies: the import names them from their parents (and says so), and the
    FMUs built for it address them by the names MuJoCo knows (this once ended in a KeyError)."""
    import cosim

    report = import_mjcf(ARM26, tmp_path / "arm26.xml")
    assert "unnamed body #1 of body `world`: named `world_body1`" in report.translated
    rig = load_rig(tmp_path / "arm26.xml")
    assert rig.bodies == ("world_body1", "world_body1_body1")
    run = cosim.run("adsc", stop_time=2.0, rig=tmp_path / "arm26.xml", layout="bank")
    assert not run.metrics["diverged"] and run.metrics["mean_error"] < 0.01


def test_a_rig_written_without_names_is_named_where_it_loads(tmp_path):
    """A hand-written rig whose bodies, joints and tendons have no names (edited with MjSpec from the upright
    finger): the loaded rig names them as the import would, and its FMU tables and native Plant build."""
    import mujoco

    from fmus.native import build_native
    from fmus.tables import rig_variables

    spec = mujoco.MjSpec.from_file(str(Path(__file__).resolve().parents[2] / "examples" / "rigs" / "finger.xml"))
    for element in [*spec.bodies[1:], *spec.joints, *spec.tendons]:
        element.name = ""
    path = tmp_path / "unnamed.xml"
    path.write_text(spec.to_xml())
    rig = load_rig(path)
    assert rig.bodies == ("world_body1", "world_body1_body1")
    assert [j.name for j in rig.joints] == ["world_body1_joint1", "world_body1_body1_joint1"]
    assert rig.muscle_names == tuple(f"muscle{i}" for i in range(1, 6))
    names = [v.name for v in rig_variables(rig)]
    assert "m[2]" in names and "H[2,3,3]" in names
    (fmu,) = build_native(tmp_path / "native", path, names=("Plant",))
    assert fmu.is_file()


def _site_positions(model, qpos) -> dict[str, np.ndarray]:
    import mujoco

    data = mujoco.MjData(model)
    data.qpos[:] = qpos
    mujoco.mj_kinematics(model, data)
    return {model.site(k).name: data.site_xpos[k].copy() for k in range(model.nsite)}


def test_a_part_of_a_model_moves_as_the_whole_model_with_the_other_joints_held(tmp_path):
    """MyoSuite's finger with its MCP flexion and PIP kept, the abduction welded at 5 deg (--pose) and the DIP at
    home: at random angles of the kept joints every site of the part is where the whole model puts it with the
    welded joints held, and every kept muscle has the whole model's length (its physics model's path and the
    stretches it leaves out; to 1 um: MuJoCo's writer keeps six digits of the rig's numbers)."""
    import mujoco

    report = import_mjcf(FINGER, tmp_path / "part.xml", joints=["IFmcp", "IFpip"], pose={"IFadb": 5.0})
    part, whole = load_rig(tmp_path / "part.xml"), mujoco.MjModel.from_xml_path(str(FINGER))
    assert [j.name for j in part.joints] == ["IFmcp", "IFpip"] and "joint `IFadb` welded at 5 deg (--pose)" in report.part
    rng = np.random.default_rng(3)
    for _ in range(20):
        kept = {name: rng.uniform(*part.model.jnt_range[part.model.joint(name).id]) for name in ("IFmcp", "IFpip")}
        q = np.array(whole.qpos0)
        q[whole.jnt_qposadr[whole.joint("IFadb").id]] = np.radians(5.0)
        for name, value in kept.items():
            q[whole.jnt_qposadr[whole.joint(name).id]] = value
        ours = _site_positions(part.model, [kept["IFmcp"], kept["IFpip"]])
        theirs = _site_positions(whole, q)
        for name, position in ours.items():
            np.testing.assert_allclose(position, theirs[name], rtol=0, atol=1e-6, err_msg=name)
        lengths = {}
        for model, qpos in ((part.model, [kept["IFmcp"], kept["IFpip"]]), (whole, q)):
            data = mujoco.MjData(model)
            data.qpos[:] = qpos
            mujoco.mj_kinematics(model, data)
            mujoco.mj_tendon(model, data)
            lengths[id(model)] = {model.tendon(i).name: float(data.ten_length[i] + tendon_length_offset(model)[i]) for i in range(model.ntendon)}
        for name, length in lengths[id(part.model)].items():
            assert length == pytest.approx(lengths[id(whole)][name], abs=1e-6)


@pytest.mark.parametrize(
    "options, message",
    [
        ({"joints": ["IFmcp", "nail"]}, r"--joints names 'nail', which the model does not have; its joints: IFadb, IFmcp, IFpip, IFdip"),
        ({"joints": ["IFmcp"], "muscles": ["extn", "tendon9"]}, r"--muscles names 'tendon9'"),
    ],
)
def test_a_part_named_wrong_is_refused_in_one_line_and_nothing_is_written(tmp_path, options, message):
    out = tmp_path / "out" / "part.xml"
    with pytest.raises(RigFileError, match=message):
        import_mjcf(FINGER, out, **options)
    assert not out.parent.exists()


def test_muscles_that_cross_no_kept_joint_are_dropped_and_a_named_subset_is_kept(tmp_path):
    report = import_mjcf(FINGER, tmp_path / "dip.xml", joints=["IFdip"])
    rig = load_rig(tmp_path / "dip.xml")
    assert [j.name for j in rig.joints] == ["IFdip"] and set(rig.muscle_names) < {"extn", "mflx", "dflx", "adabR", "adabL"}
    assert any("cross no kept joint" in line for line in report.part)
    import_mjcf(FINGER, tmp_path / "two.xml", joints=["IFmcp", "IFpip"], muscles=["extn", "mflx", "dflx"])
    assert load_rig(tmp_path / "two.xml").muscle_names == ("extn", "mflx", "dflx")


def test_the_drives_set_at_import_rescue_a_home_pose_they_could_not_hold(tmp_path, capsys):
    """A drive too weak for the home pose is refused naming --set; the same import with --set msk:V_max holds it."""
    from cosim.cli import main as cli

    source = _write(tmp_path / "weak.xml", '<joint name="j" type="hinge" axis="0 1 0"/>', '<custom><numeric name="msk:V_max" data="0.01"/></custom>')
    out = tmp_path / "out" / "rig.xml"
    assert cli(["import-rig", str(source), "--out", str(out)]) == 2
    assert "--set msk:PARAM=VALUE" in capsys.readouterr().err and not out.exists()
    assert cli(["import-rig", str(source), "--out", str(out), "--set", "msk:V_max=24", "--set", "msk:K:t1=6000"]) == 0
    rig = load_rig(out)
    assert rig.muscle["V_max"][0] == 24.0 and rig.muscle["K"][0] == 6000.0
    assert cli(["import-rig", str(source), "--out", str(tmp_path / "x.xml"), "--set", "V_max=24"]) == 2
    assert "a rig parameter is msk:PARAM" in capsys.readouterr().err

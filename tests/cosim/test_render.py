"""A run as MuJoCo's renderer draws it: framed on what moves, tendons coloured by force, the reference's ghost; and
matplotlib, framed alike, where no OpenGL context can be made."""

import json
import math
from pathlib import Path

import matplotlib
import mujoco
import numpy as np
import pytest
from PIL import Image

from cosim.animate import GIF_SCALE, RunAnimation, RunMotion, animate
from cosim.cli import main
from cosim.framing import Camera, Reach, axis_limits, frame_view, parse_camera
from cosim.opengl import find_opengl, make_renderer
from cosim.panels import LIMIT_COLOUR, SLACK_COLOUR, force_colours
from cosim.render import SLACK_WIDTH, RenderedAnimation, project
from plant import load_rig
from plant.mjskeleton import MuJoCoSkeleton
from plant.statics import drive_force_limit
from tests.myosuite import index_part

needs_opengl = pytest.mark.skipif(find_opengl().backend is None, reason=f"MuJoCo's renderer: {find_opengl().reason} (apt-get install libosmesa6)")


@pytest.fixture(scope="module")
def finger(tmp_path_factory):
    """The MyoHand index-finger part with its phalanges' meshes, and a motion that curls the finger over 2 s
    (knuckle and both finger joints from straight to 70 deg), its reference 0.2 rad ahead in the knuckle."""
    rig = load_rig(index_part(tmp_path_factory.mktemp("finger"), meshes=True)[1])
    t = np.linspace(0.0, 2.0, 41)
    curl = np.radians(70.0) * t[:, None] / 2.0
    alpha = np.zeros((len(t), rig.nq))
    for name in ("mcp2_flexion", "pm2_flexion", "md2_flexion"):
        alpha[:, [j.qpos for j in rig.joints if j.name == name]] = curl
    reference = alpha.copy()
    reference[:, 0] += 0.2
    forces = np.broadcast_to(rig.muscle["f_min"], (len(t), rig.n_muscles)).copy()
    return RunMotion(rig, t, alpha, forces, reference, None, "a curling index finger")


def _paper_motion(forces=None, error: float = 0.0) -> RunMotion:
    """The paper rig's link held upright for 1 s; the reference tilted by ``error`` (rad, about x) in the last half."""
    rig = load_rig("paper")
    t = np.linspace(0.0, 1.0, 21)
    alpha = np.tile(rig.home, (len(t), 1))
    reference = alpha.copy()
    reference[t > 0.5] = [math.cos(error / 2), math.sin(error / 2), 0.0, 0.0]
    f = np.tile(rig.muscle["f_min"], (len(t), 1)) if forces is None else forces
    return RunMotion(rig, t, alpha, f, reference, None, "paper, held")


def _changed(frames: list[np.ndarray]) -> float:
    """The share of pixels that change (by more than a tenth of full scale in a channel) between any two frames."""
    stack = np.array(frames, dtype=int)
    return float(np.mean(np.any(np.abs(stack - stack[0]).max(axis=3) > 25, axis=0)))


@needs_opengl
def test_the_moving_finger_fills_a_large_share_of_the_frame_where_the_whole_scene_leaves_it_a_few_pixels(finger):
    times = np.linspace(0.0, 2.0, 5)
    animation = RenderedAnimation([finger], times, scale=0.5)
    try:
        framed = [animation.scenes[0].render(k).copy() for k in range(len(times))]
        view = animation.scenes[0].view
    finally:
        animation.close()
    reach = Reach(finger.rig).over(MuJoCoSkeleton(finger.rig), finger.poses)
    assert np.all(np.abs(np.asarray(view.lookat) - (reach.min(axis=0) + reach.max(axis=0)) / 2) < 0.05)  # aimed at the finger
    assert view.distance < 0.3  # m: the finger's reach, not the 5 m scene
    renderer = make_renderer(finger.rig.scene, 320, 240)  # MuJoCo's default free camera on the whole scene
    skeleton = MuJoCoSkeleton(finger.rig)
    try:
        whole = []
        for k in range(len(times)):
            renderer.update_scene(skeleton.drawn(finger.alpha[int(animation.scenes[0].samples[k])]))
            whole.append(renderer.render().copy())
    finally:
        renderer.close()
    assert _changed(framed) > 0.1 and _changed(whole) < 0.01


@needs_opengl
def test_the_ghost_shows_where_the_pose_error_is_large_and_hides_in_the_link_where_it_is_none():
    """Green pixels where the link alone leaves the background: none on track, a large patch 0.6 rad off."""
    times = np.array([0.25, 0.75])
    ghosted, plain = (RenderedAnimation([m], times, scale=0.5) for m in (_paper_motion(error=0.6), _paper_motion(error=0.6)))
    plain.scenes[0].ghost = None
    try:
        for k, expected in ((0, False), (1, True)):
            with_ghost, without = ghosted.scenes[0].render(k).astype(int), plain.scenes[0].render(k).astype(int)
            background = without.sum(axis=2) < 30
            green = (with_ghost[:, :, 1] > with_ghost[:, :, 0] + 20) & (with_ghost[:, :, 1] > with_ghost[:, :, 2] + 10)
            share = float(np.mean(background & green))
            assert (share > 0.02) == expected, share
    finally:
        ghosted.close()
        plain.close()


@needs_opengl
def test_a_tendons_colour_follows_its_recorded_force():
    """Muscle 4 at 95 % of its drive's holding force in the first half, slack in the second: its tendon's geoms
    take the limit's red, then the slack grey at half its width, and the pixels at its middle go with them."""
    rig = load_rig("paper")
    forces = np.tile(rig.muscle["f_min"], (21, 1))
    forces[:11, 3] = 0.95 * drive_force_limit(rig)[3]
    forces[11:, 3] = 0.0
    animation = RenderedAnimation([_paper_motion(forces)], np.array([0.25, 0.75]))
    scene = animation.scenes[0]
    try:
        for k, colour in ((0, LIMIT_COLOUR), (1, SLACK_COLOUR)):
            pixels = scene.render(k).astype(int)
            geoms = [g for g in scene.renderer.scene.geoms[: scene.renderer.scene.ngeom] if g.objtype == mujoco.mjtObj.mjOBJ_TENDON and g.objid == 3]
            assert geoms and all(np.allclose(g.rgba, colour) for g in geoms)
            assert all(g.size[0] == pytest.approx(rig.scene.tendon_width[3] * (SLACK_WIDTH if k else 1.0), rel=1e-6) for g in geoms)
            data = scene.skeleton.drawn(rig.home)
            ends = data.wrap_xpos.reshape(-1, 3)[data.ten_wrapadr[3] : data.ten_wrapadr[3] + 2]
            u, v = project(scene.renderer.scene, ends.mean(axis=0, keepdims=True), *animation.view_size).round().astype(int)[0]
            patch = pixels[v - 2 : v + 3, u - 2 : u + 3].reshape(-1, 3)
            redness = np.max(patch[:, 0] - np.maximum(patch[:, 1], patch[:, 2]))
            assert (redness > 40) == (colour == LIMIT_COLOUR), redness
    finally:
        animation.close()
    np.testing.assert_allclose(force_colours([0.95 * drive_force_limit(rig)[3]], rig.muscle["f_min"][3], drive_force_limit(rig)[3])[0], LIMIT_COLOUR)


@needs_opengl
def test_a_run_of_the_finger_is_written_as_mp4_gif_and_png_with_its_error_below(finger, tmp_path):
    pytest.importorskip("imageio_ffmpeg")
    import imageio_ffmpeg

    short = RunMotion(finger.rig, finger.time[:6], finger.alpha[:6], finger.forces[:6], finger.alpha_d[:6], None, finger.label)
    mp4 = animate([short], tmp_path / "finger.mp4", fps=10)
    gif = animate([short], tmp_path / "finger.gif", fps=10)
    png = animate([short], tmp_path / "finger.png", at=0.1)
    assert (mp4.renderer, gif.renderer, png.renderer) == ("mujoco", "mujoco", "mujoco") and not mp4.note
    assert imageio_ffmpeg.count_frames_and_secs(str(mp4.path))[0] == mp4.frames == 3
    with Image.open(gif.path) as image:
        assert image.n_frames == 3 and image.info["duration"] == 100 and image.size == (round(640 * GIF_SCALE), round(480 * GIF_SCALE) + 124)
    frame = np.asarray(Image.open(png.path).convert("RGB")).astype(int)
    assert frame.shape == (688, 640, 3)
    panel = frame[480:, 60:620]
    assert np.mean(panel.sum(axis=2) > 700) > 0.5  # the error panel below the view: white with its curve and axes


def test_without_an_opengl_context_matplotlib_draws_framed_on_what_moves(finger, tmp_path, monkeypatch, capsys):
    """MUJOCO_GL=glfw without a display: no context, so the run is drawn by matplotlib, saying why in one line; its
    views hold the finger's reach (the MuJoCo view's), not the scene's 1.75 m. --renderer mujoco is then refused."""
    monkeypatch.setenv("MUJOCO_GL", "glfw")
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    assert find_opengl().backend is None and "glfw" in find_opengl().reason
    run = _run_folder(tmp_path, finger)
    assert main(["animate", str(run), "--out", str(tmp_path / "frame.png"), "--at", "1"]) == 0
    out = capsys.readouterr().out
    notes = [line for line in out.splitlines() if line.startswith("note:")]
    assert len(notes) == 1 and "drawn with matplotlib" in notes[0] and "no OpenGL context (glfw:" in notes[0]
    assert Image.open(tmp_path / "frame.png").size == (1024, 576)
    animation = RunAnimation([finger], np.array([1.0]))
    reach = Reach(finger.rig).over(MuJoCoSkeleton(finger.rig), finger.poses)
    for name, (a, b) in (("front", (0, 2)), ("top", (0, 1))):
        ax = animation.views[0][name].links.axes
        (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
        np.testing.assert_allclose([(x0, x1), (y0, y1)], axis_limits(reach, a, b))
        assert x0 <= reach[:, a].min() and reach[:, a].max() <= x1 and y0 <= reach[:, b].min() and reach[:, b].max() <= y1
        assert x1 - x0 < 0.2  # m
    assert main(["animate", str(run), "--out", str(tmp_path / "frame.png"), "--renderer", "mujoco"]) == 2
    error = capsys.readouterr().err
    assert error.count("\n") == 1 and error.startswith("error: --renderer mujoco: no OpenGL context")


def _run_folder(tmp_path: Path, motion: RunMotion) -> Path:
    """``motion`` written as cosim run writes a run: results.csv with the plant's and the reference's columns, metrics.json naming the rig file."""
    folder = tmp_path / "run"
    folder.mkdir()
    rig = motion.rig
    header = ["time", *(f"plant.alpha[{k}]" for k in range(1, rig.nq + 1)), *(f"plant.f[{k}]" for k in range(1, rig.n_muscles + 1)), *(f"reference.alpha_d[{k}]" for k in range(1, rig.nq + 1))]
    np.savetxt(folder / "results.csv", np.column_stack([motion.time, motion.alpha, motion.forces, motion.alpha_d]), delimiter=",", header=",".join(f'"{h}"' for h in header), comments="")
    (folder / "metrics.json").write_text(json.dumps({"settings": {"loop": "dsc", "rig": rig.name, "rig_file": str(rig.path)}}))
    return folder


@needs_opengl
def test_the_camera_is_set_by_direction_and_distance_or_by_a_camera_of_the_rig(tmp_path):
    text = load_rig("paper").text.replace("<worldbody>", '<worldbody>\n    <camera name="side" pos="1 0 0.15" xyaxes="0 1 0 0 0 1"/>', 1)
    (tmp_path / "paper_camera.xml").write_text(text)
    rig = load_rig(tmp_path / "paper_camera.xml")
    motion = RunMotion(rig, np.array([0.0]), rig.home[None], rig.muscle["f_min"][None], None, None, "")
    view = frame_view(rig, rig.home, 4 / 3, parse_camera("45,-20,0.9"))
    assert (view.azimuth, view.elevation, view.distance) == (45.0, -20.0, 0.9)
    fitted = frame_view(rig, rig.home, 4 / 3, parse_camera("45,-20"))
    assert fitted.azimuth == 45.0 and 0.2 < fitted.distance < 1.5
    animation = RenderedAnimation([motion], np.array([0.0]), scale=0.5, camera=Camera(name="side"))
    try:
        camera = animation.scenes[0].camera
        assert camera.type == mujoco.mjtCamera.mjCAMERA_FIXED and camera.fixedcamid == rig.scene.camera("side").id
        side = animation.scenes[0].render(0).copy()
    finally:
        animation.close()
    free = RenderedAnimation([motion], np.array([0.0]), scale=0.5, camera=parse_camera("45,-20"))
    try:
        assert np.mean(np.any(free.scenes[0].render(0) != side, axis=2)) > 0.05
    finally:
        free.close()


@pytest.mark.parametrize(
    ("args", "says"),
    [
        (["--camera", "nowhere"], "--camera 'nowhere': rig 'paper' has no camera of that name (it has none)"),
        (["--camera", "10,100"], "--camera must be AZIMUTH,ELEVATION[,DISTANCE]"),
        (["--camera", "10,-20,0"], "--camera must be AZIMUTH,ELEVATION[,DISTANCE]"),
        (["--fps", "0"], "--fps must be > 0"),
    ],
)
def test_a_bad_view_is_refused_in_one_line(tmp_path, capsys, args, says):
    rig = load_rig("paper")
    run = _run_folder(tmp_path, RunMotion(rig, np.array([0.0, 0.1]), np.tile(rig.home, (2, 1)), np.tile(rig.muscle["f_min"], (2, 1)), np.tile(rig.home, (2, 1))))
    assert main(["animate", str(run), "--out", str(tmp_path / "frame.png"), *args]) == 2
    error = capsys.readouterr().err
    assert error.startswith("error: ") and error.count("\n") == 1 and says in error, error
    if args[0] == "--camera":
        assert main(["draw", "--out", str(tmp_path / "rig.png"), *args]) == 2
        error = capsys.readouterr().err
        assert error.count("\n") == 1 and says in error, error


@needs_opengl
def test_cosim_draw_renders_the_rig_with_its_muscles_numbered(finger, tmp_path, capsys):
    assert main(["draw", "--rig", str(finger.rig.path), "--out", str(tmp_path / "rig.png")]) == 0
    assert "note:" not in capsys.readouterr().out
    pixels = np.asarray(Image.open(tmp_path / "rig.png").convert("RGB")).astype(int)
    assert pixels.shape == (720, 1200, 3)
    first = np.round(np.array(matplotlib.colormaps["tab10"](0)[:3]) * 255)
    assert np.sum(np.all(np.abs(pixels[:, :960] - first) <= 1, axis=2)) > 30  # muscle 1's numbered label on the view
    assert main(["draw", "--rig", str(finger.rig.path), "--out", str(tmp_path / "lines.png"), "--renderer", "matplotlib"]) == 0
    assert Image.open(tmp_path / "lines.png").size == (1540, 550)


def test_a_mujoco_gl_that_mujoco_refuses_is_said_in_one_line(tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("MUJOCO_GL", "bogus")
    assert main(["draw", "--out", str(tmp_path / "rig.png")]) == 2
    error = capsys.readouterr().err
    assert error.startswith("error: MUJOCO_GL=bogus is none of ") and error.count("\n") == 1
    assert not (tmp_path / "rig.png").exists()

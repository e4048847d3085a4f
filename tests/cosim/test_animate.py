"""``cosim animate``: a run's recorded poses drawn frame by frame, muscles coloured by force, the lost time marked."""

import json
import shutil
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from cosim.animate import LIMIT_COLOUR, SLACK_COLOUR, SLACK_FORCE, RunAnimation, force_colours, frame_times, mp4_available, read_run
from cosim.cli import main
from plant import load_rig
from plant import quaternion as quat
from plant.statics import drive_force_limit

MESHED = Path(__file__).resolve().parent.parent / "data" / "meshed" / "meshed.xml"


@pytest.fixture(scope="module")
def snapped(tmp_path_factory):
    """The paper rig's DSC loop whose tendon 4 snaps at 0.2 s: it loses its trajectory at 0.57 s (exit 3),
    written with its video (``cosim run --animate``)."""
    out = tmp_path_factory.mktemp("snapped")
    code = main(["run", "dsc", "--fail-muscle", "4", "--fail-time", "0.2", "--stop-time", "1.5", "--layout", "bank", "--out", str(out), "--animate"])
    assert code == 3
    return out


def test_the_frame_count_follows_the_duration_and_fps(snapped, tmp_path, capsys):
    assert len(frame_times(0.0, 15.0, 30.0)) == 451  # both ends shown
    assert len(frame_times(0.0, 15.0, 30.0, speed=2.0)) == 226
    np.testing.assert_allclose(frame_times(0.0, 1.5, 10.0)[[1, -1]], [0.1, 1.5])
    assert (snapped / ("run.mp4" if mp4_available() else "run.gif")).stat().st_size > 10_000  # cosim run --animate wrote it
    assert main(["animate", str(snapped), "--out", str(tmp_path / "run.gif"), "--fps", "10"]) == 0
    assert "16 frames at 10 fps" in capsys.readouterr().out
    with Image.open(tmp_path / "run.gif") as gif:
        assert gif.n_frames == 16 and gif.info["duration"] == 100
    if mp4_available():
        import imageio_ffmpeg

        assert main(["animate", str(snapped), "--out", str(tmp_path / "run.mp4"), "--fps", "20", "--speed", "0.5"]) == 0
        frames, seconds = imageio_ffmpeg.count_frames_and_secs(str(tmp_path / "run.mp4"))
        assert frames == 61 and seconds == pytest.approx(3.05, abs=0.01)


def test_the_drawn_link_moves_between_frames_as_the_recorded_pose_does(snapped):
    """The link's drawn tip is the recorded quaternion applied to the link's 0.3 m axis, frame by frame, and the pixels change with it."""
    motion = read_run(snapped)
    times = np.array([0.0, 0.6, 1.2])
    animation = RunAnimation([motion], times)
    tips, pixels = [], []
    for k, t in enumerate(times):
        pixels.append(animation.draw(k)[:, :, :3].copy())
        sample = animation.frames[0][k].sample
        assert motion.time[sample] == pytest.approx(t)
        expected = quat.to_matrix(motion.alpha[sample]) @ [0.0, 0.0, 0.3]
        for name, (a, b) in (("front", (0, 2)), ("top", (0, 1))):
            x, y = animation.views[0][name].links.get_data()
            ends = np.column_stack([x, y])[:2]  # the link's axis, either way round
            np.testing.assert_allclose(ends[np.argsort(np.linalg.norm(ends, axis=1))], [[0.0, 0.0], expected[[a, b]]], atol=1e-9)
        tips.append(expected)
    assert np.linalg.norm(tips[2] - tips[0]) > 0.05  # the link fell after the snap: the drawing moved with it
    assert np.mean(np.any(pixels[2] != pixels[0], axis=2)) > 0.002
    np.testing.assert_array_equal(animation.draw(0)[:, :, :3], pixels[0])  # blitting leaves no trace of the frames between


def test_a_slack_muscle_is_drawn_in_the_slack_colour_and_the_lost_time_is_marked(snapped):
    rig = load_rig("paper")
    f_min, f_limit = rig.muscle["f_min"], drive_force_limit(rig)
    colours = force_colours([0.0, 5.0, 40.0, 0.95 * f_limit[3], np.nan], f_min, f_limit)
    np.testing.assert_allclose(colours[[0, 4]], [SLACK_COLOUR, SLACK_COLOUR])
    np.testing.assert_allclose(colours[3], LIMIT_COLOUR)
    assert not np.allclose(colours[1], colours[2]) and not np.allclose(colours[1], SLACK_COLOUR)
    motion = read_run(snapped)
    assert motion.diverged_at == pytest.approx(0.57) and motion.label == "dsc_bank on rig 'paper', tendon 4 snaps at 0.2 s"
    animation = RunAnimation([motion], np.array([0.1, 1.0]))
    for k, slack in ((0, False), (1, True)):
        animation.draw(k)
        force = motion.forces[animation.frames[0][k].sample, 3]
        muscles = animation.views[0]["front"].muscles
        assert (force < SLACK_FORCE) == slack
        assert np.allclose(muscles.get_colors()[3], SLACK_COLOUR) == slack
        assert muscles.get_linewidths()[3] == (1.0 if slack else 2.2)
        clock = animation.views[0]["front"].clock
        assert ("lost its trajectory at 0.57 s" in clock.get_text()) == (k == 1)


def test_an_imported_rig_with_meshes_animates(tmp_path, capsys):
    """An imported rig whose link carries a mesh: its run records the rig's file, the mesh is drawn as its bounding box
    and moves with the link; moved away from its file, the run is refused in one line until --rig names it."""
    from cosim.rig_import import import_rig

    rig_file = tmp_path / "rig" / "meshed.xml"
    import_rig(MESHED, rig_file)
    run = tmp_path / "run"
    assert main(["run", "dsc", "--rig", str(rig_file), "--stop-time", "1", "--layout", "bank", "--out", str(run)]) == 0
    assert json.loads((run / "metrics.json").read_text())["settings"]["rig_file"] == str(rig_file.resolve())
    assert main(["animate", str(run), "--out", str(tmp_path / "meshed.gif"), "--fps", "10"]) == 0
    with Image.open(tmp_path / "meshed.gif") as gif:
        assert gif.n_frames == 11
    motion = read_run(run)
    animation = RunAnimation([motion], np.array([0.0, 1.0]))
    outlines = []
    for k in range(2):
        animation.draw(k)
        x, z = animation.views[0]["front"].outlines.get_data()
        assert len(x) == 12 * 3 + 1  # the mesh's bounding box: 12 edges, NaN between them
        outlines.append(np.column_stack([x, z]))
    assert np.nanmax(np.abs(outlines[1] - outlines[0])) > 1e-4  # the hinge turned, the box with it
    capsys.readouterr()
    shutil.move(rig_file.parent, tmp_path / "moved")
    assert main(["animate", str(run)]) == 2
    error = capsys.readouterr().err
    assert error.count("\n") == 1 and "no longer exists" in error and "--rig" in error
    assert main(["animate", str(run), "--rig", str(tmp_path / "moved" / "meshed.xml"), "--out", str(tmp_path / "frame.png"), "--at", "0.5", "--renderer", "matplotlib"]) == 0
    assert Image.open(tmp_path / "frame.png").size == (1024, 576)


def _folder(tmp_path: Path, header: list[str], settings: dict | None = None) -> Path:
    folder = tmp_path / "run"
    folder.mkdir(exist_ok=True)
    (folder / "results.csv").write_text(",".join(f'"{h}"' for h in header) + "\n" + ",".join("0" for _ in header) + "\n")
    (folder / "metrics.json").write_text(json.dumps({"settings": settings if settings is not None else {"rig": "paper"}}))
    return folder


@pytest.mark.parametrize(
    ("make", "args", "says"),
    [
        (lambda p: _folder(p, ["time", "plant.f[1]"]), [], "has no plant.alpha[1..4]"),
        (lambda p: _folder(p, ["time", *(f"plant.alpha[{k}]" for k in range(1, 5))]), [], "has no plant.f[1..5]"),
        (lambda p: p, [], "has no results.csv"),
        (lambda p: p / "missing", [], "is not a folder"),
        (lambda p: _folder(p, ["time"], {"rig": "finger"}), [], "records no rig file"),
        (lambda p: _folder(p, ["time"]), ["--out", "run.avi"], "the suffix must be .mp4"),
        (lambda p: _folder(p, ["time"]), ["--fps", "0"], "--fps must be > 0"),
        (lambda p: _folder(p, ["time"]), ["--speed", "-1"], "--speed must be > 0"),
    ],
)
def test_bad_input_is_refused_in_one_line(tmp_path, capsys, make, args, says):
    assert main(["animate", str(make(tmp_path)), *args]) == 2
    error = capsys.readouterr().err
    assert error.startswith("error: ") and error.count("\n") == 1 and says in error


def test_reproduce_animates_the_five_scenarios_side_by_side(snapped, tmp_path):
    from cosim.studies.reproduce import SCENARIOS, animate_scenarios

    for s in SCENARIOS:
        shutil.copytree(snapped, tmp_path / "runs" / s.key)
    video = animate_scenarios(tmp_path, load_rig("paper"))
    assert video.path.name == ("fig3.mp4" if mp4_available() else "fig3.gif") and video.frames == 46
    animation = RunAnimation([read_run(tmp_path / "runs" / s.key, label=s.label) for s in SCENARIOS], np.array([1.0]))
    assert animation.size == (1600, 576) and [v["front"].links.axes.get_title() for v in animation.views] == [s.label for s in SCENARIOS]

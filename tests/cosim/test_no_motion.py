"""No run without motion: a default trajectory that shrinks too far is refused where it is made (the import,
the run), and a run whose reference does not move reports no tracking error and exits 4."""

from __future__ import annotations

import json

import pytest

from cosim.cli import main as cli
from plant.rig import RigFileError
from tests.myosuite import KEPT, without_meshes


def test_a_part_whose_default_motion_shrinks_to_nothing_is_refused_naming_the_torque_and_the_options(tmp_path):
    """MyoArm's shoulder and elbow kept where the arm hangs (no --pose): the drives follow its motion at 0 % of its amplitude."""
    from cosim.rig_import import import_rig

    source = without_meshes(tmp_path)
    with pytest.raises(RigFileError, match=r"the default trajectory moves too little to test a loop: the muscles follow it at 0% of its amplitude") as refused:
        import_rig(source, tmp_path / "hanging.xml", joints=KEPT)
    message = str(refused.value)
    assert "fall short by [elv_angle" in message and "--pose" in message and "--set msk:N" in message and "--trajectory FILE" in message
    assert not (tmp_path / "hanging.xml").exists()


def test_a_run_whose_reference_does_not_move_reports_no_tracking_error_and_exits_4(tmp_path, capsys):
    table = tmp_path / "still.csv"
    table.write_text("time,shoulder_rx,shoulder_ry,shoulder_rz\n0,0.1,0,0\n1,0.1,0,0\n2,0.1,0,0\n")
    out = tmp_path / "run"
    assert cli(["run", "dsc", "--trajectory", str(table), "--stop-time", "1", "--layout", "bank", "--out", str(out)]) == 4
    captured = capsys.readouterr()
    assert "the reference does not move" in captured.err and "mean error" not in captured.out
    metrics = json.loads((out / "metrics.json").read_text())
    assert metrics["reference_still"] is True and metrics["reference_excursion"] < 1e-3


def test_a_moving_reference_is_a_tracking_test():
    from cosim.direct import run_direct

    metrics = run_direct("dsc", stop_time=1.0).metrics()
    assert metrics["reference_still"] is False and metrics["reference_excursion"] > 0.01
    smoke = run_direct("dsc", stop_time=0.05).metrics()  # too short to tell: a smoke test's run is no still reference
    assert smoke["reference_excursion"] < 1e-3 and smoke["reference_still"] is False


def test_a_check_of_a_reference_that_does_not_move_is_refused(tmp_path, capsys):
    table = tmp_path / "still.csv"
    table.write_text("time,shoulder_rx,shoulder_ry,shoulder_rz\n0,0.1,0,0\n1,0.1,0,0\n2,0.1,0,0\n")
    assert cli(["check", "dsc", "--trajectory", str(table)]) == 2
    assert "the trajectory does not move (it gets 0 rad from its start at most)" in capsys.readouterr().err

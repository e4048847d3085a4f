"""The loops of any rig through its FMUs: equal to the direct loops, the command line, the plugin, a user's own file."""

import json

import numpy as np
import pytest

import cosim
from cosim.direct import run_direct
from cosim.system import loop_system

FINGER = """<mujoco model="finger">
  <option gravity="0 0 -9.81"/>
  <custom><numeric name="msk:K" data="3000"/><numeric name="msk:tau_s:knuckle" data="0.005"/></custom>
  <worldbody>
    <site name="palm_top" pos="0.02 0 0.0"/>
    <site name="palm_bottom" pos="-0.02 0 0.0"/>
    <body name="phalanx" pos="0 0 -0.05">
      <joint name="knuckle" type="hinge" axis="0 1 0"/>
      <geom type="capsule" fromto="0 0 0 0 0 -0.08" size="0.01" mass="0.05"/>
      <site name="tip_front" pos="0.012 0 -0.03"/>
      <site name="tip_back" pos="-0.012 0 -0.03"/>
    </body>
  </worldbody>
  <tendon>
    <spatial name="flexor"><site site="palm_top"/><site site="tip_front"/></spatial>
    <spatial name="extensor"><site site="palm_bottom"/><site site="tip_back"/></spatial>
  </tendon>
</mujoco>
"""


@pytest.mark.parametrize("loop", ["cfc", "dsc", "adsc"])
def test_the_arms_fmu_loops_equal_its_direct_loops(arm_fmu_dir, loop):
    friction = "high" if loop == "adsc" else "low"
    for layout in ("distributed", "bank"):
        fmi = cosim.run(loop, friction, stop_time=2.0, rig="arm", layout=layout, fmu_dir=arm_fmu_dir)
        direct = run_direct(loop, friction, 2.0, rig="arm")
        np.testing.assert_array_equal(fmi.alpha, direct.alpha)  # one computation: bit for bit
        np.testing.assert_array_equal(fmi.joint_errors, direct.joint_errors)
        assert fmi.metrics["mean_error_elbow"] == direct.metrics()["mean_error_elbow"]


def test_an_adaptive_loop_on_derived_gains_through_the_fmus_is_the_direct_loop_bit_for_bit():
    """The upright finger of examples/rigs: derived gains that are no round numbers (a bandwidth of 28.15 rad/s)
    reach the FMUs exactly, the rig's own parameters leave the Plant's model as the file's, and the Reference
    reports the time the direct loop samples; 15 s of this loop amplify one rounding to its mean error."""
    from pathlib import Path

    rig = str(Path(__file__).resolve().parents[2] / "examples" / "rigs" / "finger.xml")
    direct = run_direct("adsc", None, 4.0, rig=rig)
    for layout in ("distributed", "bank"):
        fmi = cosim.run("adsc", stop_time=4.0, rig=rig, layout=layout)
        np.testing.assert_array_equal(fmi.alpha, direct.alpha)


def test_the_arms_distributed_loop_has_one_muscle_controller_per_muscle():
    system = loop_system("dsc", "distributed", "arm")
    assert [c.name for c in system.components if c.name.startswith("muscle")] == [f"muscle{i}" for i in range(1, 10)]
    central = system.component("dsc")
    assert "alpha[5]" in central.connectors and "omega[4]" in central.connectors and "f[9]" in central.connectors


def test_cosim_run_on_the_arm_writes_per_joint_errors(arm_fmu_dir, tmp_path):
    from cosim.cli import main

    out = tmp_path / "adsc-arm"
    assert main(["run", "adsc", "--rig", "arm", "--friction", "high", "--stop-time", "1", "--layout", "bank", "--fmu-dir", str(arm_fmu_dir), "--out", str(out)]) == 0
    metrics = json.loads((out / "metrics.json").read_text())
    assert {"mean_error_shoulder", "max_error_elbow"} <= set(metrics) and metrics["settings"]["rig"] == "arm"
    header = (out / "results.csv").read_text().splitlines()[0]
    assert '"plant.alpha[5]"' in header and '"muscles.v[9]"' in header
    assert (out / "errors.png").stat().st_size > 10_000


def test_faults_and_export_take_the_rig(arm_fmu_dir, tmp_path):
    from cosim.cli import main
    from cosim.faults import Faults

    nominal = cosim.run("cfc", stop_time=1.0, rig="arm", layout="bank", fmu_dir=arm_fmu_dir)
    heavy = cosim.run("cfc", stop_time=1.0, rig="arm", layout="bank", fmu_dir=arm_fmu_dir, faults=Faults(mismatch={"mass": 1.3}))
    assert heavy.metrics["mean_error"] != nominal.metrics["mean_error"]  # the controllers' model of both bodies changed
    assert main(["export-osp", "dsc", str(tmp_path / "osp"), "--rig", "arm", "--fmu-dir", str(arm_fmu_dir)]) == 0
    structure = (tmp_path / "osp" / "OspSystemStructure.xml").read_text()
    assert "muscle9" in structure and (tmp_path / "osp" / "Plant.fmu").exists()


def test_the_plugin_runs_the_arm(cosim_system):
    from cosim.testing import assert_metrics

    result = cosim_system("dsc", rig="arm", layout="bank").run(stop_time=1.0)
    assert result.alpha.shape[1] == 5
    assert_metrics(result, mean_error=0.02, max_error_elbow=0.03)


def test_a_users_own_rig_file_builds_runs_and_is_drawn(tmp_path):
    from cosim.cli import main

    rig = tmp_path / "finger.xml"
    rig.write_text(FINGER)
    result = cosim.run("dsc", rig=str(rig), stop_time=2.0, layout="bank")
    assert result.metrics["mean_error"] < 0.05 and "mean_error_knuckle" in result.metrics
    direct = run_direct("dsc", None, 2.0, rig=str(rig))  # both keep the file's friction (its knuckle stiction is not the low preset's)
    assert np.max(np.abs(result.angle_error - direct.angle_error)) < 1e-9
    assert main(["draw", "--rig", str(rig), "--out", str(tmp_path / "finger.png")]) == 0


def test_a_sweep_on_the_arm_keeps_per_joint_errors(arm_fmu_dir, tmp_path):
    pytest.importorskip("dask.distributed")
    from cosim.studies.sweep import grid_points, sweep

    points = grid_points("dsc", {"dsc.Lambda1": [6.0, 12.0]}, "low", stop_time=0.5, rig="arm")
    rows = sweep(points, tmp_path, workers=2, fmu_dir=arm_fmu_dir, log=None)
    assert [r["status"] for r in rows] == ["ok", "ok"]
    serial = cosim.run("dsc", "low", {"dsc.Lambda1": 12.0}, stop_time=0.5, rig="arm", layout="bank", fmu_dir=arm_fmu_dir)
    assert rows[1]["mean_error_elbow"] == serial.metrics["mean_error_elbow"]

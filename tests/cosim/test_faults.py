"""Reliability: faults as scenario options, determinism, long runs in bounded memory, nothing lost."""

import os
import subprocess
import sys
import zipfile

import numpy as np
import pytest
from fmpy.util import read_csv

import cosim
from cosim.api import StreamingRecording
from cosim.faults import Faults
from cosim.fmi import CosimError, FMUFile
from cosim.master import Master
from plant.faults import MuscleFailure, SensorNoise

from .conftest import chain


def run(fmu_dir, faults=None, loop="dsc", friction="low", stop_time=2.0, **kw):
    return cosim.run(loop, friction, stop_time=stop_time, fmu_dir=fmu_dir, layout="bank", faults=faults, **kw)


def test_sensor_noise_reaches_the_controllers_but_not_the_metrics(fmu_dir):
    clean = run(fmu_dir)
    noisy = run(fmu_dir, Faults(noise=SensorNoise.realistic(seed=1)))
    f_true, f_meas = noisy["plant.f[1]"], noisy["plant.f_m[1]"]
    assert 0.05 < np.std(f_meas - f_true) < 0.2  # 0.1 N
    assert np.array_equal(clean["plant.f_m[1]"], clean["plant.f[1]"])  # no noise: measurement = truth
    assert noisy.metrics["mean_error"] < 0.01 and noisy.metrics["mean_error"] != clean.metrics["mean_error"]
    assert noisy.settings["faults"]["noise"]["seed"] == 1


def test_a_snapped_tendon_carries_nothing_and_the_fallback_engages(fmu_dir):
    result = run(fmu_dir, Faults(failure=MuscleFailure(4, 0.5, "snap")), stop_time=3.0)
    after = result.time > 0.5 + 1e-9
    assert np.all(result["plant.f[4]"][after] == 0.0) and np.all(result["plant.f[4]"][~after] > 0.0)
    assert result["dsc.phi1[4]"][-1] == 0.0  # the central controller stopped asking muscle 4
    assert result.metrics["qp_fallbacks"] > 0  # the other four cannot make every torque
    assert all(np.isfinite(v) for k, v in result.metrics.items() if k not in ("diverged", "diverged_at"))


def test_a_stuck_force_sensor_freezes_the_measurement_not_the_force(fmu_dir):
    result = run(fmu_dir, Faults(failure=MuscleFailure(2, 1.0, "stuck")))
    after = result.time > 1.0 + 1e-9
    assert np.ptp(result["plant.f_m[2]"][after]) == 0.0 and np.ptp(result["plant.f[2]"][after]) > 0.1


def test_a_lower_voltage_limit_bounds_the_effort(fmu_dir):
    result = run(fmu_dir, Faults(voltage_limit=1.5), loop="cfc", friction="high")
    assert result.metrics["max_effort"] <= 1.5 + 1e-12


def test_model_mismatch_changes_what_the_controllers_assume(fmu_dir):
    nominal = run(fmu_dir, loop="cfc", stop_time=15.0)
    heavy = run(fmu_dir, Faults(mismatch={"mass": 1.2, "stiffness": 0.9}), loop="cfc", stop_time=15.0)
    assert heavy.metrics["mean_error"] > 2 * nominal.metrics["mean_error"]  # measured: 0.052 against 0.011 rad
    assert heavy.settings["faults"]["mismatch"] == {"mass": 1.2, "stiffness": 0.9}
    with pytest.raises(cosim.system.SystemError, match="mismatch kind must be one of mass, stiffness, friction"):
        Faults(mismatch={"inertia": 2.0})


def test_same_inputs_and_seed_write_byte_identical_csvs(fmu_dir, tmp_path):
    from cosim.cli import main as cli

    for name in ("a", "b"):
        assert cli(["run", "adsc", "--noise", "--seed", "7", "--stop-time", "1", "--layout", "bank", "--fmu-dir", str(fmu_dir), "--out", str(tmp_path / name)]) == 0
    assert (tmp_path / "a" / "results.csv").read_bytes() == (tmp_path / "b" / "results.csv").read_bytes()
    assert cli(["run", "adsc", "--noise", "--seed", "8", "--stop-time", "1", "--layout", "bank", "--fmu-dir", str(fmu_dir), "--out", str(tmp_path / "c")]) == 0
    assert (tmp_path / "c" / "results.csv").read_bytes() != (tmp_path / "a" / "results.csv").read_bytes()


def peak_rss_mb(argv) -> float:
    """Peak resident memory (MB) of a child process."""
    child = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    _, status, usage = os.wait4(child.pid, 0)
    assert os.waitstatus_to_exitcode(status) == 0
    return usage.ru_maxrss / 1024.0


def test_a_ten_minute_run_streams_to_disk_in_the_memory_of_a_one_minute_run(tmp_path):
    from cosim.fmucache import project_fmu_dir

    native = project_fmu_dir(native=True)  # the master's memory is what is measured: the native FMUs run it three times faster

    def argv(stop, out):
        return [sys.executable, "-m", "cosim.cli", "run", "cfc", "--layout", "bank", "--stream", "--stop-time", str(stop), "--fmu-dir", str(native), "--out", str(out)]

    one = peak_rss_mb(argv(60, tmp_path / "one"))
    ten = peak_rss_mb(argv(600, tmp_path / "ten"))
    assert ten < one + 20.0, f"peak memory grew from {one:.0f} MB to {ten:.0f} MB"
    table = read_csv(tmp_path / "ten" / "results.csv")
    assert table["time"][-1] == pytest.approx(600.0) and len(table) == 120001  # the trajectory repeated 40 times


def test_a_failing_step_leaves_everything_recorded_so_far_on_disk(tiny_dir, tmp_path):
    record = ["counter.n", "gain.y", "integrator.x"]
    sink = StreamingRecording(tmp_path / "partial.csv", record, [])
    master = Master(chain(fail_at=5e-3), tiny_dir)
    with master, pytest.raises(CosimError, match="component 'gain'"):
        master.run(12e-3, record, 1e-3, sink=sink)
    sink.close()
    assert read_csv(tmp_path / "partial.csv")["time"][-1] == pytest.approx(5e-3)
    assert not any(i.alive for i in master.instances)


def test_an_fmu_archive_with_a_path_outside_its_folder_is_refused(fmu_dir, tmp_path):
    evil = tmp_path / "Evil.fmu"
    with zipfile.ZipFile(fmu_dir / "Reference.fmu") as good, zipfile.ZipFile(evil, "w") as bad:
        for item in good.infolist():
            bad.writestr(item, good.read(item.filename))
        bad.writestr("../../outside.txt", "escaped")
    with pytest.raises(CosimError, match=r"archive member '../../outside.txt' would be extracted outside"):
        FMUFile(evil, tmp_path / "unzip")
    assert not (tmp_path / "outside.txt").exists()


def test_controllers_stay_robust_on_another_trajectory_with_a_heavier_model(fmu_dir):
    trajectory = {"reference.axis_deg": 120.0, "reference.amplitude_deg": 30.0, "reference.duration": 10.0}
    heavy = Faults(mismatch={"mass": 1.2})
    errors = {}
    for loop, friction in (("cfc", "low"), ("dsc", "low"), ("adsc", "high")):
        r = cosim.run(loop, friction, trajectory, stop_time=10.0, fmu_dir=fmu_dir, layout="bank", faults=heavy)
        errors[loop] = r.metrics
    assert errors["dsc"]["mean_error"] <= 0.03 and errors["adsc"]["mean_error"] <= 0.03
    assert np.isfinite(errors["cfc"]["max_error"]) and errors["cfc"]["max_error"] < 0.5 and errors["cfc"]["max_effort"] < 24.0  # stable


def test_bad_fault_options_are_named():
    with pytest.raises(ValueError, match="voltage_limit must be > 0 V"):
        Faults(voltage_limit=-1.0)
    with pytest.raises(ValueError, match="fail_mode must be one of"):
        MuscleFailure(1, 1.0, "melt")
    with pytest.raises(ValueError, match="noise_force must be >= 0 N"):
        SensorNoise(force=-0.1)

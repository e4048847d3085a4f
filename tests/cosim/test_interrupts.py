"""Interrupted or failing work loses nothing: signals to a real run, file errors as sentences."""

import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from fmpy.util import read_csv

ROOT = Path(__file__).resolve().parent.parent.parent


def start_run(args, tmp_path, fmu_dir):
    """``cosim run`` in a subprocess; returns it once its progress shows that the loop runs."""
    process = subprocess.Popen([sys.executable, "-m", "cosim.cli", "run", *args, "--fmu-dir", str(fmu_dir)], cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    while process.poll() is None and "%" not in process.stderr.readline():  # the progress line: the loop has started
        pass
    time.sleep(0.3)  # inside the loop: a 30 s run of the bank DSC loop lasts about 1.2 s after its first progress line here
    return process


@pytest.mark.parametrize("signum, code", [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_a_signal_stops_the_run_between_ticks_and_keeps_what_was_computed(fmu_dir, tmp_path, signum, code):
    out = tmp_path / "run"
    process = start_run(["dsc", "--stop-time", "60", "--layout", "bank", "--out", str(out)], tmp_path, fmu_dir)
    process.send_signal(signum)
    _stdout, stderr = process.communicate(timeout=120)
    assert process.returncode == code, stderr[-2000:]
    assert "Traceback" not in stderr and "interrupted at t = " in stderr
    metrics = json.loads((out / "metrics.json").read_text())
    assert metrics["interrupted"] is True and 0.0 < metrics["time_reached"] < 60.0
    table = read_csv(str(out / "results.csv"))
    assert table["time"][-1] <= metrics["time_reached"] + 1e-9 and np.isfinite(metrics["mean_error"])
    assert (out / "errors.png").exists()


def test_an_interrupted_run_with_a_checkpoint_resumes_to_the_same_end(fmu_dir, tmp_path):
    import cosim

    out, checkpoint = tmp_path / "run", tmp_path / "run.ckpt"
    args = ["dsc", "--stop-time", "30", "--layout", "bank", "--checkpoint", str(checkpoint), "--checkpoint-every", "25"]
    process = start_run([*args, "--out", str(out)], tmp_path, fmu_dir)
    process.send_signal(signal.SIGINT)
    _, stderr = process.communicate(timeout=120)
    assert process.returncode == 130 and f"--resume {checkpoint}" in stderr
    reached = json.loads((out / "metrics.json").read_text())["time_reached"]
    assert reached < 25.0  # stopped before the periodic checkpoint: the interrupt wrote it
    from cosim.cli import main

    assert main(["run", *args[:-4], "--resume", str(checkpoint), "--fmu-dir", str(fmu_dir), "--out", str(tmp_path / "resumed")]) == 0
    resumed = json.loads((tmp_path / "resumed" / "metrics.json").read_text())
    whole = cosim.run("dsc", stop_time=30.0, layout="bank", fmu_dir=fmu_dir).metrics
    assert resumed["mean_error"] == pytest.approx(whole["mean_error"], rel=1e-12)


def test_file_errors_are_one_sentence_and_write_nothing(fmu_dir, tmp_path, capsys):
    from cosim.cli import main

    existing = tmp_path / "a_file"
    existing.write_text("x")
    assert main(["run", "dsc", "--stop-time", "0.1", "--out", str(existing)]) == 2
    assert "is an existing file, not a folder" in capsys.readouterr().err
    corrupt = tmp_path / "corrupt.ckpt"
    corrupt.write_bytes(b"PK\x03\x04 not really a zip")
    assert main(["run", "dsc", "--stop-time", "0.1", "--resume", str(corrupt), "--fmu-dir", str(fmu_dir), "--out", str(tmp_path / "r")]) != 0
    err = capsys.readouterr().err
    assert f"checkpoint {corrupt} is not a checkpoint of this project" in err and "pickle" not in err and "Traceback" not in err
    assert main(["run", str(tmp_path / "missing.ssd"), "--stop-time", "0.1", "--out", str(tmp_path / "m")]) != 0
    assert "missing.ssd does not exist" in capsys.readouterr().err
    assert main(["run", "dsc", "--resume", str(tmp_path / "nope.ckpt"), "--out", str(tmp_path / "n")]) == 2
    assert "--resume" in capsys.readouterr().err and not (tmp_path / "n").exists()


def test_an_interrupted_sweep_keeps_its_finished_rows_and_resumes_the_rest(fmu_dir, tmp_path):
    out = tmp_path / "sweep"
    command = [sys.executable, "-m", "cosim.cli", "sweep", "dsc", "--grid", "dsc.Lambda1=5,6,7,8,9,10", "--stop-time", "3", "--workers", "2", "--out", str(out)]
    process = subprocess.Popen(command, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    journal = out / "sweep.jsonl"
    deadline = time.time() + 300
    while time.time() < deadline and process.poll() is None:
        if journal.exists() and len(journal.read_text().splitlines()) >= 2:
            break
        time.sleep(0.2)
    process.send_signal(signal.SIGINT)
    _, stderr = process.communicate(timeout=120)
    assert process.returncode == 130, stderr[-2000:]
    assert "Traceback" not in stderr and "runs finished" in stderr
    done = len(journal.read_text().splitlines())
    with open(out / "sweep.csv") as f:
        assert 2 <= len(f.read().strip().splitlines()) - 1 == done < 6
    resumed = subprocess.run([*command, "--resume"], cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert resumed.returncode == 0, resumed.stderr[-2000:]
    assert f"{6 - done}/{6 - done} runs" in resumed.stderr  # only the rest ran
    with open(out / "sweep.csv") as f:
        rows = list(__import__("csv").DictReader(f))
    assert sorted(float(r["dsc.Lambda1"]) for r in rows) == [5.0, 6.0, 7.0, 8.0, 9.0, 10.0] and all(r["status"] == "ok" for r in rows)


def test_a_worker_killed_during_a_sweep_becomes_a_failed_row_and_the_rest_finish(fmu_dir, tmp_path):
    import os
    import threading

    from cosim.studies.sweep import _client, grid_points, sweep

    client, cluster = _client(None, 2)
    try:
        points = grid_points("dsc", {"dsc.Lambda1": [5.0, 6.0, 7.0, 8.0, 9.0, 10.0]}, "low", stop_time=4.0)
        journal = tmp_path / "sweep.jsonl"

        def kill_one_worker():
            while not (journal.exists() and journal.read_text().strip()):  # after the first row: both workers are busy
                time.sleep(0.05)
            pid = next(iter(client.run(os.getpid).values()))
            os.kill(pid, signal.SIGKILL)

        killer = threading.Thread(target=kill_one_worker, daemon=True)
        killer.start()
        rows = sweep(points, tmp_path, fmu_dir=fmu_dir, log=None, client=client)
        killer.join(timeout=60)
    finally:
        client.close()
        cluster.close()
    assert len(rows) == 6 and sorted(r["dsc.Lambda1"] for r in rows) == [5.0, 6.0, 7.0, 8.0, 9.0, 10.0]
    failed = [r for r in rows if r["status"] != "ok"]
    assert len(failed) == 1 and "worker died" in failed[0]["error"]
    assert all(np.isfinite(r["mean_error"]) for r in rows if r["status"] == "ok")

"""``cosim check``: the verdict, its exit codes, gains as ``cosim run`` takes them; a lost run exits 3."""

from __future__ import annotations

import json
import re

import pytest
from fmpy.util import read_csv

from controllers.gains import rig_gains
from cosim.check import gains_from_overrides
from cosim.cli import main as cli


def test_check_says_stable_for_the_paper_rigs_dsc(capsys):
    assert cli(["check", "dsc"]) == 0
    out = capsys.readouterr().out
    assert "verdict: stable along the trajectory" in out and "conditions (28)-(32) of Lemma 1" in out


def _lost_at(text: str) -> float:
    found = re.search(r"lost its trajectory at t = ([0-9.]+) s", text)
    assert found, text
    return float(found.group(1))


def test_check_says_lost_for_a_damping_the_central_rate_cannot_carry(capsys):
    assert cli(["check", "dsc", "--friction", "none", "--set", "dsc.K_d=400"]) == 1
    out = capsys.readouterr().out
    assert "verdict: lost: the loop lost its trajectory at t = " in out and "in joints shoulder" in out
    # the unstable mode grows x5e12 per s from the rounding of the start: the loss comes within seconds
    assert 2.0 < _lost_at(out) < 4.0


def test_check_refuses_a_gain_the_loop_does_not_have(capsys):
    assert cli(["check", "dsc", "--set", "dsc.Lambda9=3"]) == 2
    assert "Lambda9 is not a gain of DSCGains" in capsys.readouterr().err


def test_check_refuses_a_gain_that_is_not_a_number(capsys):
    assert cli(["check", "dsc", "--set", "dsc.K_d=abc"]) == 2
    assert "dsc.K_d = 'abc': a gain is a number" in capsys.readouterr().err


def test_check_takes_a_tuned_gain_file(tmp_path, capsys):
    path = tmp_path / "best_gains.json"
    path.write_text(json.dumps({"adsc.Lambda1": 12.0, "muscles.mu1": 0.008, "adsc.Gamma_JF": 1.0}))
    assert cli(["check", "adsc", "--gains", str(path), "--set", "adsc.K_d=25"]) == 0
    out = capsys.readouterr().out
    assert "Lambda1=12.0, K_d=25.0" in out and "mu1=0.008" in out and "Gamma_JF=1.0" in out


def test_a_check_on_workers_gives_the_same_verdict_to_the_bit():
    """The nudged runs and the linearisations on a Dask local cluster of two processes: every number as in this process."""
    from cosim.check import check_loop

    options = {"stop_time": 3.0, "spacing": 0.5}
    _, alone = check_loop("adsc", "arm", "high", **options)
    _, shared = check_loop("adsc", "arm", "high", workers=2, **options)
    assert len(alone.poses) == 7 and shared == alone


def test_check_refuses_workers_below_one(capsys):
    assert cli(["check", "dsc", "--workers", "0"]) == 2
    assert "workers must be an integer >= 1, got 0" in capsys.readouterr().err


def test_muscle_gains_are_one_value_for_every_muscle():
    gains = gains_from_overrides("dsc", {"muscle1.mu2": 0.004, "muscle2.mu2": 0.004}, "paper")
    assert gains["dsc"].mu2 == 0.004 and gains["dsc"].mu1 == rig_gains("paper").dsc.mu1
    with pytest.raises(ValueError, match="one value of mu2 for every muscle"):
        gains_from_overrides("dsc", {"muscle1.mu2": 0.004, "muscle2.mu2": 0.005}, "paper")


def test_a_run_that_loses_its_trajectory_says_so_keeps_its_data_and_exits_3(fmu_dir, tmp_path, capsys):
    out = tmp_path / "lost"
    code = cli(["run", "dsc", "--friction", "none", "--set", "dsc.K_d=400", "--stop-time", "5", "--fmu-dir", str(fmu_dir), "--out", str(out)])
    assert code == 3
    metrics = json.loads((out / "metrics.json").read_text())
    said = capsys.readouterr().err
    assert cli(["check", "dsc", "--friction", "none", "--set", "dsc.K_d=400"]) == 1
    checked = _lost_at(capsys.readouterr().out)
    assert metrics["diverged"] and metrics["diverged_at"] == pytest.approx(checked, abs=0.05)  # the FMU run loses it where cosim check does
    assert _lost_at(said) == pytest.approx(metrics["diverged_at"], abs=0.01)
    assert read_csv(out / "results.csv")["time"][-1] == pytest.approx(5.0)

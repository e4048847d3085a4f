"""The tuner on a synthetic problem, noise and the adaptive law's robustness, the fairness study's quick run."""

import itertools
import json
import math

import numpy as np
import pytest

import cosim
from cosim.faults import Faults
from cosim.studies.tune import Search, on_bound
from plant.faults import SensorNoise


def synthetic(gain_sets):
    """Error 0.1 |log(x / 3)| + 0.01 (stable everywhere), voltage noise x / 10, peak 1 V: the best admissible x is min(3, 10 budget)."""
    out = []
    for g in gain_sets:
        x = g["x"]
        m = {"status": "ok", "mean_error": 0.1 * abs(math.log(x / 3.0)) + 0.01, "voltage_noise": x / 10.0, "max_effort": 1.0}
        out.append([m, dict(m)])
    return out


def test_the_search_finds_the_known_front_and_never_an_inadmissible_set():
    search = Search("synthetic", {"x": (0.1, 100.0)}, seed=3, defaults={"x": 1.0}, startup=10, budgets=(0.2, 0.5))
    for _ in range(15):
        search.step(synthetic, 4)
    assert search.done == 60
    assert search.candidates(0.2)[0]["x"] == pytest.approx(2.0, rel=0.1)  # on the budget's boundary
    assert search.candidates(0.5)[0]["x"] == pytest.approx(3.0, rel=0.1)  # the unconstrained optimum fits the budget
    for budget in (0.2, 0.5):
        assert all(g["x"] / 10.0 <= budget for g in search.candidates(budget, 5))
    curve = search.best_so_far(0.2)
    assert len(curve) == 60 and all(a[1] >= b[1] for a, b in itertools.pairwise(curve))  # best so far never rises
    nothing = Search("none", {"x": (5.0, 100.0)}, seed=0, startup=2, budgets=(0.2, 0.5))
    nothing.step(synthetic, 5)
    assert nothing.candidates(0.2) == []  # nothing admissible: none returned, not the least bad
    assert on_bound({"x": 99.0}, {"x": (0.1, 100.0)}) == ["x"] and on_bound({"x": 3.0}, {"x": (0.1, 100.0)}) == []


def test_a_widened_space_takes_over_the_trials_and_an_interrupted_batch_is_asked_again(tmp_path):
    from cosim.studies.tune import journal_storage, objectives, run_summary

    storage = journal_storage(tmp_path / "journal")
    first = Search("s", {"x": (0.1, 100.0)}, storage, seed=3, startup=4)
    for _ in range(3):
        first.step(synthetic, 4)
    wide = Search("s", {"x": (0.01, 100.0)}, storage, seed=3, startup=4)
    assert wide.inherited == first.study.study_name and wide.done == 12 and not wide.study.study_name == first.study.study_name
    for old, new in zip(first.trials(), wide.trials()):
        assert old[1] == new[1] and old[2] == new[2]  # the same gains and runs: nothing evaluated again
    t = wide.study.trials[0]
    assert t.values == pytest.approx(objectives(run_summary(t.user_attrs["runs"])))  # log10 error, log10 voltage noise
    narrow = Search("s", {"x": (1.0, 100.0)}, storage, seed=3, startup=4)
    assert narrow.done == sum(1 for _, g, _ in first.trials() if g["x"] >= 1.0)  # only the trials inside the new space
    left = wide.ask(2)  # asked, never told: the process stops here
    again = Search("s", {"x": (0.01, 100.0)}, storage, seed=3, startup=4)
    asked = again.ask(3)
    assert [t.params for t in asked[:2]] == [t.params for t in left] and len(asked) == 3
    for trial, runs in zip(asked, synthetic([t.params for t in asked])):
        again.tell(trial, runs)
    assert again.done == 15


def test_training_agreement_compares_the_two_searches_at_every_budget():
    from cosim.studies.fairness import training_agreement

    searches = {("low", "x", seed): Search(f"agree{seed}", {"x": (0.1, 100.0)}, seed=seed, startup=4) for seed in (0, 1)}
    for gains in ({"x": 3.0}, {"x": 0.5}):  # each search finds the optimum and one poor set
        for s in searches.values():
            s.study.enqueue_trial(gains)
            s.step(synthetic, 1)
    assert training_agreement(searches, ("low", "x"), (0.05, 0.5))
    searches["low", "x", 1].study.enqueue_trial({"x": 1.0})  # search 1 alone finds a set within 0.1 V
    searches["low", "x", 1].step(synthetic, 1)
    assert not training_agreement(searches, ("low", "x"), (0.1, 0.5))
    assert training_agreement(searches, ("low", "x"), (0.5,))


def test_noise_off_reproduces_the_noise_free_run_exactly(fmu_dir):
    plain = cosim.run("dsc", stop_time=1.0, fmu_dir=fmu_dir, layout="bank")
    silent = cosim.run("dsc", stop_time=1.0, fmu_dir=fmu_dir, layout="bank", faults=Faults(noise=SensorNoise()))
    assert np.array_equal(plain.alpha, silent.alpha)


def test_adaptive_dsc_at_its_defaults_stays_out_of_saturation_under_noise_at_low_friction(fmu_dir):
    result = cosim.run("adsc", "low", stop_time=15.0, fmu_dir=fmu_dir, layout="bank", faults=Faults(noise=SensorNoise.realistic(seed=1)))
    assert result.metrics["max_effort"] < 12.0 and result.metrics["mean_effort"] < 2.0  # without the dead zone: 24 V, 7.2 V mean
    assert result.metrics["mean_error"] < 0.005


def test_fairness_study_quick_writes_its_table_json_and_figure(tmp_path):
    from cosim.cli import main as cli

    assert cli(["study", "fairness", "--quick", "--max-trials", "12", "--out", str(tmp_path)]) == 0
    study = json.loads((tmp_path / "fairness.json").read_text())
    assert set(study["best"]) == {"low-cfc", "low-dsc", "high-dsc", "high-adsc"} and len(study["searches"]) == 8
    assert all(len(rows) == len(study["budgets"]) == 3 for rows in study["best"].values())
    for pair in study["best"]:  # 8 trials each, then 4 more for the pairs whose searches were apart at 8
        first = [[curve[7][1] for curve in study["searches"][f"{pair}-{seed}"]["convergence"].values()] for seed in (0, 1)]
        apart = any((math.isinf(a) != math.isinf(b)) or (math.isfinite(a) and max(a, b) / min(a, b) > 1.2) for a, b in zip(*first))
        assert [study["searches"][f"{pair}-{seed}"]["trials"] for seed in (0, 1)] == ([12, 12] if apart else [8, 8])
    assert study["search_stopped"] in ("agreement", "max trials") and study["max_trials"] == 12
    for entry in study["searches"].values():
        for point in entry["points"]:  # a reported point is a held-out evaluation
            assert point["mean_error"] is None or point["min_error"] <= point["mean_error"] <= point["max_error"]
    report = (tmp_path / "REPORT.md").read_text()
    assert "| budget (V) |" in report and "Do the two searches agree?" in report
    (ref,) = study["references"]  # quick: the first reference set, on the same six seeds
    assert ref["label"] == "issue 15's CFC set" and (ref["budget"] is None or ref["min_error"] <= ref["mean_error"] <= ref["max_error"])
    assert "Sets found by other searches" in report
    assert (tmp_path / "fairness.png").stat().st_size > 10_000 and (tmp_path / "convergence.png").stat().st_size > 10_000
    journal = tmp_path / "fairness.journal"
    size = journal.stat().st_size
    assert cli(["study", "fairness", "--quick", "--max-trials", "12", "--out", str(tmp_path)]) == 0  # resumes: every trial is already there
    assert journal.stat().st_size < 1.2 * size


def test_cosim_tune_writes_every_run_and_gains_that_cosim_run_loads(tmp_path, capsys):
    from cosim.cli import main as cli

    out = tmp_path / "tune"
    code = cli(["tune", "cfc", "--budget", "1.0", "--stop-time", "0.5", "--samples", "2", "--rounds", "1", "--out", str(out)])
    printed = capsys.readouterr().out
    best = json.loads((out / "tune.json").read_text())
    assert code == 0 and best["voltage_noise"] <= 1.0 and "defaults: mean error" in printed and "on the held-out seeds" in printed
    assert best["defaults"]["gains"]["cfc.P"] == 100.0 and best["defaults"]["mean_error"] > 0.0
    runs = json.loads((out / "tune_runs.json").read_text())
    assert len(runs) >= 3 and all(len(r["runs"]) == 2 for r in runs if not r["refused"])  # two noise seeds per candidate
    gains = json.loads((out / "best_gains.json").read_text())
    assert gains == best["gains"]
    assert cli(["run", "cfc", "--gains", str(out / "best_gains.json"), "--stop-time", "0.2", "--out", str(tmp_path / "run")]) == 0
    settings = json.loads((tmp_path / "run" / "metrics.json").read_text())["settings"]
    assert settings["overrides"]["cfc.P"] == gains["cfc.P"] and settings["overrides"]["muscle3.kp"] == gains["muscles.kp"]


def test_tune_without_a_budget_refuses_what_the_check_finds_unstable_and_reports_the_defaults(tmp_path, capsys):
    from cosim.cli import main as cli
    from cosim.studies.tune import screen

    assert screen("dsc", "none", {"dsc.K_d": 400.0}, "paper", 5.0).startswith("lost")  # refused before any FMU runs
    assert screen("dsc", "low", {}, "paper", 2.0) is None
    out = tmp_path / "tune"
    code = cli(["tune", "dsc", "--stop-time", "0.5", "--samples", "3", "--rounds", "1", "--out", str(out)])
    result = json.loads((out / "tune.json").read_text())
    assert code == 0 and result["budget"] is None and result["gains"] is not None
    assert result["mean_error"] <= result["defaults"]["mean_error"] * 1.0001  # the defaults are a candidate: the best is no worse on the held-out seeds
    assert "refused by cosim check" in capsys.readouterr().out

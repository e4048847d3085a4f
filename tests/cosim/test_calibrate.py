"""``cosim study calibrate``: the search of the quantities the paper leaves open (cosim/studies/calibrate.py)."""

import json
import math
from pathlib import Path

import numpy as np
import pytest

import cosim
from cosim.studies.calibrate import EFFORT_SPAN, FITS, GAIN_QUANTITIES, RIG_QUANTITIES, SCENARIOS, constraints, factors, misfit, parse_bounds, rig_parameters, run_scenario, scenario_run
from plant.parameters import RigParameters

CALIBRATION = Path(__file__).parents[2] / "docs" / "calibration" / "calibration.json"

#: A set away from the shipped rig in every quantity.
ELSEWHERE = {
    "link.mass": 0.7,
    "link.length": 0.4,
    "link.radius": 0.04,
    "origins.radius": 0.15,
    "origins.z": -0.05,
    "insertions.radius": 0.03,
    "insertions.z": 0.2,
    "omega_s": 0.05,
    "delta_s": 1.2,
    "mu_v": 0.01,
    "omega_eps": 0.003,
    "cfc.P": 300.0,
    "cfc.ki": 5.0,
    "dsc.Lambda1": 20.0,
    "dsc.mu1": 0.02,
    "adsc.Gamma_JF": 5.0,
    "adsc.r_dead": 0.001,
}


@pytest.mark.parametrize("friction", ["low", "high"])
def test_the_shipped_values_are_the_reference_rig_to_the_bit(friction):
    ours, reference = rig_parameters({}, friction), RigParameters.reference(friction)
    for name in ("m", "c", "H", "origins", "insertions", "omega_s", "delta_s", "mu_v", "omega_eps", "tau_s", "tau_c", "mu_c", "K", "f_min", "tendon_friction"):
        assert np.array_equal(getattr(ours, name), getattr(reference, name)), name
    assert {q.name: q.reference for q in GAIN_QUANTITIES}["cfc.P"] == 100.0  # the defaults of docs/controllers.md
    assert all(q.low < q.reference < q.high or (q.name == "mu_v" and q.reference == q.low) for q in (*RIG_QUANTITIES, *GAIN_QUANTITIES))


def test_the_stated_quantities_stay_as_the_paper_states_them():
    """The searched values change the link, the rings, the friction's shape: never the motor, spring, f_min or friction magnitudes."""
    moved, reference = rig_parameters(ELSEWHERE, "high", "coulomb"), RigParameters.reference("high")
    for name in ("K", "K_nl", "r_s", "N", "eta_G", "R_A", "c_M", "J_m", "V_max", "f_min", "tau_s", "tau_c", "mu_c", "g", "l_dot_eps"):
        assert np.array_equal(getattr(moved, name), getattr(reference, name)), name
    assert moved.tendon_friction == "coulomb" and moved.m == 0.7 and moved.c[2] == 0.2
    assert np.allclose(np.hypot(moved.insertions[:, 0], moved.insertions[:, 1]), 0.03) and np.all(moved.insertions[:, 2] == 0.2)
    assert np.allclose(np.hypot(moved.origins[:, 0], moved.origins[:, 1]), 0.15) and np.all(moved.origins[:, 2] == -0.05)
    assert np.isclose(moved.H[0, 0], 0.7 * (3 * 0.04**2 + 0.4**2) / 12 + 0.7 * 0.2**2) and np.isclose(moved.H[2, 2], 0.7 * 0.04**2 / 2)


@pytest.mark.parametrize(("key", "reading"), [("low-cfc", "loss"), ("high-dsc", "coulomb"), ("high-adsc", "loss")])
def test_a_scenarios_overrides_run_through_the_fmus_exactly_as_the_search_ran_it(key, reading):
    """The search runs the loops directly; the same values through ``cosim.run`` (plant and central controller both moved) give its numbers to the bit."""
    direct = run_scenario(ELSEWHERE, key, reading, stop_time=2.0)
    arguments = scenario_run(ELSEWHERE, key, reading, stop_time=2.0)
    loop = SCENARIOS[key][0]
    assert arguments["overrides"][f"{loop}.m"] == arguments["overrides"]["plant.m"] == 0.7
    through = cosim.run(**arguments).metrics
    assert direct["kept"] and through["mean_error"] == direct["mean_error"] and through["mean_effort"] == direct["mean_effort"]
    shipped = run_scenario({}, key, reading, stop_time=2.0)
    assert shipped["mean_error"] != direct["mean_error"]  # the values do reach the loop


def test_the_objective_factors_and_constraints_by_hand():
    paper = {"low-cfc": 0.052, "low-dsc": 0.004, "high-cfc": 0.080, "high-dsc": 0.069, "high-adsc": 0.009}
    errors = {k: v * (2.0 if k == "high-cfc" else 1.0) for k, v in paper.items()}
    assert misfit(errors, FITS["all"]) == pytest.approx(math.log(2.0) ** 2 / 5) and misfit(errors, FITS["low"]) == 0.0
    found = factors(errors, FITS["all"])
    assert found["max"] == pytest.approx(2.0) and found["rms"] == pytest.approx(math.exp(math.log(2.0) / math.sqrt(5)))
    runs = {k: {"mean_error": e, "mean_effort": 1.0, "kept": True} for k, e in errors.items()}
    runs["high-adsc"]["mean_effort"] = 1.6
    c = constraints({}, runs)
    assert c["kept"] == 0 and c["insertions"] < 0 and c["effort_low"] == 1.0 - EFFORT_SPAN and c["effort_high"] == pytest.approx(1.6 - EFFORT_SPAN)
    runs["high-dsc"] = {"failed": "InfeasibleTrajectory: ..."}
    c = constraints({"insertions.z": 0.5}, runs)
    assert c["kept"] == 1 and c["effort_high"] == 1.0 and c["insertions"] == pytest.approx(0.2)


@pytest.mark.parametrize(
    ("text", "says"),
    [
        ("link.mass=2,1", "lower bound 2 is not below the upper bound 1"),
        ("link.weight=1,2", "no quantity 'link.weight'"),
        ("link.mass=0,2", "leaves the values it can take"),
        ("mu_v=-0.1,0.1", "leaves the values it can take, [0, inf]"),
        ("omega_s=0.1", "give two numbers"),
    ],
)
def test_bad_bounds_get_one_line(text, says, capsys):
    from cosim.cli import main as cli

    with pytest.raises(ValueError, match=r"^--bound ") as error:
        parse_bounds([text])
    assert says in str(error.value) and "\n" not in str(error.value)
    assert cli(["study", "calibrate", "--bound", text, "--out", "unused"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("error: --bound") and says in err and "\n" not in err
    assert parse_bounds(["link.mass=0.5,2", "origins.z=-0.2,0.05"]) == {"link.mass": (0.5, 2.0), "origins.z": (-0.2, 0.05)}


def test_the_quick_study_writes_its_report_and_its_overrides_reproduce_its_numbers(tmp_path):
    from cosim.studies.calibrate import calibrate_study

    study = calibrate_study(tmp_path, quick=True, log=None, readings=("loss",), bounds={"link.mass": (0.5, 2.0)})
    assert set(study["fits"]) == {"all-loss", "high-loss", "low-loss"} and study["bounds"]["link.mass"] == [0.5, 2.0]
    for entry in study["fits"].values():
        assert entry["trials"] == [6, 6]
        if "values" in entry:
            assert 0.5 <= entry["values"]["link.mass"] <= 2.0
            assert entry["factors"]["rms"] == pytest.approx(math.exp(math.sqrt(misfit(entry["errors"], FITS[entry["fit"]]))))
    held = study["fits"]["high-loss"].get("held_out", {})
    assert "values" not in study["fits"]["high-loss"] or set(held) == {"low-cfc@loss", "low-dsc@loss"}
    written = json.loads((tmp_path / "calibration.json").read_text())
    assert set(written["scenarios"]) == set(SCENARIOS)  # the quick fit finds a set that keeps the protocol
    for key, scenario in written["scenarios"].items():  # the overrides give the number stated, through the FMUs
        assert cosim.run(**scenario["run"]).metrics["mean_error"] == scenario["mean_error"], key
    report = (tmp_path / "REPORT.md").read_text()
    assert "## The five numbers" in report and "## Held out" in report and "## The answer" in report
    assert (tmp_path / "calibration.png").stat().st_size > 10_000 and (tmp_path / "profiles.png").stat().st_size > 10_000
    journal = tmp_path / "calibrate.journal"
    size = journal.stat().st_size
    again = calibrate_study(tmp_path, quick=True, log=None, readings=("loss",), bounds={"link.mass": (0.5, 2.0)})  # resumes: every trial is there
    assert journal.stat().st_size < 1.2 * size and again["fits"]["all-loss"]["trials"] == [6, 6]
    assert again["fits"]["all-loss"].get("values") == study["fits"]["all-loss"].get("values")


@pytest.mark.skipif(not CALIBRATION.is_file(), reason="the study's result is not in docs/calibration")
def test_the_calibration_the_docs_state_reproduces_through_the_master():
    """Each of the five scenarios of docs/calibration/calibration.json, re-run through ``cosim.run``, gives the number it states."""
    written = json.loads(CALIBRATION.read_text())
    assert not written["quick"] and set(written["scenarios"]) == set(SCENARIOS)
    for key, scenario in written["scenarios"].items():
        assert scenario["run"]["stop_time"] == 15.0
        assert cosim.run(**scenario["run"]).metrics["mean_error"] == pytest.approx(scenario["mean_error"], rel=1e-9, abs=1e-12), key

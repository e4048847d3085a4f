"""``cosim study gains``: the paper rig's gains against the derived ones, and the check against the runs, as files."""

from __future__ import annotations

import json

import cosim.studies.gains as study


def test_the_gains_study_writes_its_table_json_and_figure(tmp_path, monkeypatch):
    monkeypatch.setattr(study, "LOOPS", ("dsc",))
    monkeypatch.setattr(study, "FRICTIONS", ("none",))
    rows = study.gains_study(tmp_path, rigs=["paper", str(study.ROOT / "examples" / "rigs" / "finger.xml")], workers=2, log=None)["rows"]
    assert {(r["rig"], r["which"]) for r in rows} == {(rig, w) for rig in ("paper", "finger") for w in ("paper", "derived", "check")}
    paper = {r["which"]: r for r in rows if r["rig"] == "paper"}
    assert paper["paper"]["mean_error"] == paper["derived"]["mean_error"] and paper["check"]["stable"]  # the paper rig's gains are its defaults
    table = (tmp_path / "gains.md").read_text()
    assert "| paper | dsc | none | 0.00149 | 0.00149 | stable | yes |" in table and "| finger | dsc | none |" in table
    assert json.loads((tmp_path / "gains.json").read_text())["rows"] == json.loads(json.dumps(rows))
    assert (tmp_path / "gains.png").stat().st_size > 5000

"""Derived gains are derived once for every process (controllers/gain_cache.py): a second process reads them
from disk, to the bit, and pays nothing; a command that needs one loop derives that loop's part only."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

from controllers.gain_cache import code_digest, part_path
from plant import load_rig

STIFF = str(Path(__file__).resolve().parents[2] / "examples" / "rigs" / "stiff.xml")

#: A process that asks for one loop's defaults on a rig and prints them exactly (repr), as JSON.
PROBE = (
    "import json, sys; from controllers.gains import loop_defaults; g, notes = loop_defaults(sys.argv[1], sys.argv[2]); print(json.dumps({k: repr(v) for k, v in g.items()} | {'notes': list(notes)}))"
)


def _defaults(loop: str, cache: Path) -> tuple[dict, str]:
    done = subprocess.run([sys.executable, "-c", PROBE, loop, STIFF], capture_output=True, text=True, env={**os.environ, "MSK_COSIM_CACHE": str(cache)}, timeout=600)
    assert done.returncode == 0, done.stderr[-2000:]
    return json.loads(done.stdout), done.stderr


def test_a_second_process_reads_the_derived_gains_to_the_bit_and_derives_nothing(tmp_path, monkeypatch):
    monkeypatch.setenv("MSK_COSIM_CACHE", str(tmp_path))  # where this process looks for the parts too
    first, said = _defaults("dsc", tmp_path)
    assert [line for line in said.splitlines() if line.startswith("derived ")] == [
        line for line in said.splitlines() if line.startswith("derived the DSC filters (the check along the default trajectory) of rig 'stiff' in ")
    ]
    assert said.count("derived ") == 1 and " s (kept for every process: " in said
    second, said_again = _defaults("dsc", tmp_path)
    assert second == first and "derived" not in said_again
    rig = load_rig(STIFF)
    assert part_path(rig, "dsc").is_file() and part_path(rig, "dsc").parent.name == f"gains-{code_digest()}"
    assert not part_path(rig, "learning").exists() and not part_path(rig, "cfc").exists(), "the DSC loop's command derived another loop's gains"


def test_the_adaptive_loop_derives_its_learning_rates_on_top_of_the_kept_dsc_filters(tmp_path, monkeypatch):
    monkeypatch.setenv("MSK_COSIM_CACHE", str(tmp_path))
    dsc, _ = _defaults("dsc", tmp_path)
    adsc, said = _defaults("adsc", tmp_path)
    assert adsc["dsc"] == dsc["dsc"]
    assert [line.split(" of rig ")[0] for line in said.splitlines() if line.startswith("derived ")] == ["derived the adaptive laws' learning rates (15 s runs at two presets)"]
    assert not part_path(load_rig(STIFF), "cfc").exists()

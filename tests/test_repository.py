"""The repository's promises: CI runs the README's test command, and the demo writes what it says."""

import re
from pathlib import Path

import numpy as np
from fmpy.util import read_csv

ROOT = Path(__file__).resolve().parent.parent


def readme_commands() -> list[str]:
    return re.findall(r"```\n(python3 -m venv .+?)\n```", (ROOT / "README.md").read_text())


def test_ci_runs_exactly_the_readmes_test_command():
    main, tests = readme_commands()[:2]
    assert "pytest" in tests and "cosim" in main
    assert tests in (ROOT / ".ci" / "run").read_text().splitlines()


def test_plant_demo_writes_a_readable_csv_and_a_plot(tmp_path):
    from cosim.demo import plant_demo

    out = plant_demo(tmp_path, stop_time=2.5)
    result = read_csv(out / "plant_demo.csv")
    assert result["time"][-1] == 2.5
    assert np.all(np.isfinite(result["f[1]"])) and result["f[1]"].max() > 10.0  # muscle 1 pulled
    assert (out / "plant_demo.png").stat().st_size > 10_000

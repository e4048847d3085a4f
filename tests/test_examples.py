"""Every script in examples/ runs to completion."""

import subprocess
import sys
from pathlib import Path

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


def run(argv, cwd=EXAMPLES.parent):
    done = subprocess.run([sys.executable, *argv], cwd=cwd, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stdout[-2000:] + done.stderr[-3000:]
    return done.stdout


def test_plain_fmpy_master_example(fmu_dir):
    out = run([str(EXAMPLES / "plain_fmpy_dsc.py"), str(fmu_dir), "1"])
    error = float(out.split("mean orientation error")[1].split()[0])
    assert 0 < error < 0.01


def test_changed_wiring_example():
    out = run([str(EXAMPLES / "changed_wiring.py"), "1"])
    assert "central DSC at 100 Hz" in out


def test_own_controller_example_with_the_plugin():
    out = run(["-m", "pytest", "-q", "-p", "no:cacheprovider", str(EXAMPLES / "own_controller")])
    assert "1 passed" in out

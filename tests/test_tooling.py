"""The code's own checks, run with the tests so that CI runs them: ruff (lint and format), mypy over the
packages, and the API reference built from the docstrings with warnings as errors. Their configuration is
in pyproject.toml (ruff, mypy) and docs/api/conf.py (Sphinx)."""

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
BIN = Path(sys.executable).parent


def _tool(name: str) -> str:
    """The tool installed beside this interpreter (the test extra), else on the path."""
    found = BIN / name if (BIN / name).is_file() else shutil.which(name)
    if found is None:
        pytest.fail(f"{name} is not installed: pip install -e '.[test]'")
    return str(found)


def _run(command: list[str], timeout: float = 600) -> subprocess.CompletedProcess:
    return subprocess.run(command, cwd=ROOT, capture_output=True, text=True, timeout=timeout, check=False)


def test_ruff_finds_nothing_to_lint_or_reformat():
    lint = _run([_tool("ruff"), "check", "--no-cache", "."])
    assert lint.returncode == 0, lint.stdout[-4000:] + lint.stderr[-2000:]
    form = _run([_tool("ruff"), "format", "--check", "--no-cache", "."])
    assert form.returncode == 0, form.stdout[-4000:] + form.stderr[-2000:]


def test_mypy_finds_no_type_errors():
    done = _run([_tool("mypy"), "--no-incremental"])
    assert done.returncode == 0 and "Success" in done.stdout, done.stdout[-4000:] + done.stderr[-2000:]


def test_the_api_reference_builds_without_a_warning(tmp_path):
    done = _run([sys.executable, "-m", "sphinx", "-W", "--keep-going", "-q", "-b", "html", "-d", str(tmp_path / "doctrees"), "docs/api", str(tmp_path / "html")])
    assert done.returncode == 0, done.stdout[-4000:] + done.stderr[-4000:]
    assert (tmp_path / "html" / "generated" / "controllers.dsc.html").is_file()
    assert "DSCCentral" in (tmp_path / "html" / "generated" / "controllers.dsc.html").read_text()

"""The code's own checks, run with the tests so that CI runs them: ruff (lint and format), mypy over the
packages, and the API reference built from the docstrings with warnings as errors. Their configuration is
in pyproject.toml (ruff, mypy) and docs/api/conf.py (Sphinx); their versions are pinned in the test extra,
so that the verdict depends on the commit alone (``.ci/latest`` runs these checks under the newest releases)."""

import shutil
import subprocess
import sys
import tomllib
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path

import pytest
from packaging.requirements import Requirement
from packaging.utils import canonicalize_name

ROOT = Path(__file__).resolve().parent.parent
BIN = Path(sys.executable).parent
CHECKERS = ("ruff", "mypy", "sphinx", "numpydoc")  # the tools whose verdict changes with their version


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


def test_the_checkers_are_pinned_and_installed_at_their_pins():
    """Each checker appears in the test extra as ``name==version``, and that version is the one installed."""
    extra = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["optional-dependencies"]["test"]
    wanted = {canonicalize_name(r.name): r for r in map(Requirement, extra)}
    problems = []
    for name in CHECKERS:
        spec = list(wanted[name].specifier) if name in wanted else []
        if len(spec) != 1 or spec[0].operator != "==":
            problems.append(f"{name} is not pinned with == in the test extra (got {wanted[name] if name in wanted else 'nothing'})")
            continue
        try:
            installed = version(name)
        except PackageNotFoundError:
            installed = "not installed"
        if installed != spec[0].version:
            problems.append(f"{name} is pinned at {spec[0].version} but {installed} is installed")
    assert not problems, "; ".join(problems) + ": pin each checker with == in pyproject.toml's test extra and reinstall (pip install -e '.[test]')"

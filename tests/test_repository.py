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


def _tracked_text_files() -> list[Path]:
    """The repository's own text files (git's list; the vendored Reference FMUs' sources aside)."""
    import subprocess

    names = subprocess.run(["git", "ls-files"], cwd=ROOT, check=True, capture_output=True, text=True).stdout.split()
    out = []
    for name in names:
        path = ROOT / name
        if "reference_fmus" in path.parts or path.suffix not in (".py", ".md", ".c", ".h", ".xml", ".toml", ".txt", ".ssd") or not path.is_file():
            continue
        out.append(path)
    return out


def test_no_file_names_a_document_the_repository_does_not_hold():
    """Every markdown document under docs/ that a file names exists, and nothing cites the specification
    this project was once written against outside the repository."""
    missing, outside = [], []
    for path in _tracked_text_files():
        text = path.read_text(errors="replace")
        for doc in set(re.findall(r"docs/[A-Za-z0-9_./-]*\.md", text)):
            if not (ROOT / doc).is_file():
                missing.append(f"{path.relative_to(ROOT)}: {doc}")
        if re.search(r"\bSPEC\b", text):
            outside.append(str(path.relative_to(ROOT)))
    assert not missing and not outside, f"missing documents {missing}; files citing an outside specification: {outside}"
    assert "section 7" in (ROOT / "docs" / "model.md").read_text()  # the paper's slips


def _slug(heading: str) -> str:
    """A heading's anchor as GitHub renders it: lower case, punctuation dropped, spaces to hyphens."""
    return re.sub(r"[^\w\- ]", "", heading.strip().lower()).replace(" ", "-")


def test_the_readme_is_a_front_door_and_every_link_in_the_docs_resolves():
    """The README is a page (at most 250 lines) that links every document of docs/; every relative link in
    the README and docs/ names a file that exists and, with ``#anchor``, a heading in it."""
    readme = (ROOT / "README.md").read_text()
    assert len(readme.splitlines()) <= 250
    documents = sorted(p.name for p in (ROOT / "docs").glob("*.md"))
    assert {"model.md", "fmus.md", "master.md", "rigs.md", "studies.md", "performance.md", "reliability.md"} <= set(documents)
    assert not [d for d in documents if f"](docs/{d})" not in readme]
    broken = []
    for page in [ROOT / "README.md", *(ROOT / "docs").glob("*.md")]:
        for target, _, fragment in re.findall(r"\]\(([^)#\s]*)(#([^)\s]+))?\)", page.read_text()):
            if target.startswith(("http://", "https://")):
                continue
            path = (page.parent / target) if target else page
            if not path.is_file():
                broken.append(f"{page.name}: {target}")
            elif fragment and fragment not in {_slug(h) for h in re.findall(r"^#+ (.+)$", path.read_text(), re.M)}:
                broken.append(f"{page.name}: {target}#{fragment}")
    assert not broken, broken


def test_plant_demo_writes_a_readable_csv_and_a_plot(tmp_path):
    from cosim.demo import plant_demo

    out = plant_demo(tmp_path, stop_time=2.5)
    result = read_csv(out / "plant_demo.csv")
    assert result["time"][-1] == 2.5
    assert np.all(np.isfinite(result["f[1]"])) and result["f[1]"].max() > 10.0  # muscle 1 pulled
    assert (out / "plant_demo.png").stat().st_size > 10_000


def test_the_docs_plain_fmpy_master_runs(fmu_dir, tmp_path):
    import shutil
    import subprocess
    import sys

    code = re.findall(r"```python\n(from fmpy import extract.+?)```", (ROOT / "docs" / "fmus.md").read_text(), re.S)[0]
    shutil.copy(fmu_dir / "Plant.fmu", tmp_path)
    (tmp_path / "example.py").write_text(code)
    done = subprocess.run([sys.executable, "example.py"], cwd=tmp_path, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    alpha1, _omega1, f1 = eval(done.stdout.strip())
    assert 0.99 < alpha1 < 1.0 and f1 > 10.0  # the extra volt on muscle 1 pulled the link


def _import_graph() -> dict[str, set[str]]:
    """Which of the project's modules each of its modules imports (at the top or inside a function), read from their source."""
    import ast

    modules = {}
    for package in ("plant", "controllers", "fmus", "cosim", "benchmarks"):
        for path in (ROOT / package).rglob("*.py"):
            parts = list(path.relative_to(ROOT).with_suffix("").parts)
            modules[".".join(parts[:-1] if parts[-1] == "__init__" else parts)] = path

    def targets(module: str, node) -> list[str]:
        if isinstance(node, ast.Import):
            return [a.name for a in node.names]
        base = module.split(".")[: None if modules[module].name == "__init__.py" else -1]
        prefix = ".".join(base[: len(base) - node.level + 1] + [node.module or ""]).strip(".") if node.level else node.module
        return [prefix] + [f"{prefix}.{a.name}" for a in node.names]

    graph = {}
    for module, path in modules.items():
        found = set()
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, (ast.Import, ast.ImportFrom)):
                for name in targets(module, node):
                    while name and name not in modules:
                        name = name.rpartition(".")[0]
                    if name and name != module and not module.startswith(name + "."):
                        found.add(name)
        graph[module] = found
    return graph


def test_the_fmus_know_nothing_of_the_master_and_no_two_modules_import_each_other():
    """``fmus`` (what every FMU carries) imports nothing from ``cosim``; no two modules import each other
    (a package importing its own modules is not counted)."""
    graph = _import_graph()
    assert "fmus.build" in graph and "cosim.studies.sweep" in graph["cosim.studies.friction"]  # the graph is read
    assert not {m: sorted(d for d in deps if d.split(".")[0] == "cosim") for m, deps in graph.items() if m.split(".")[0] == "fmus" and any(d.split(".")[0] == "cosim" for d in deps)}
    assert sorted({tuple(sorted((a, b))) for a, deps in graph.items() for b in deps if a in graph.get(b, ())}) == []


def test_the_studies_live_in_cosim_studies():
    """``cosim`` itself holds the master, its system descriptions, the API, the command line and the plugin; studies of many runs are in ``cosim.studies``."""
    import cosim

    studies = {p.stem for p in (ROOT / "cosim" / "studies").glob("*.py")} - {"__init__"}
    assert {"sweep", "friction", "tune", "fairness", "reproduce", "gains"} <= studies
    assert not studies & {p.stem for p in (ROOT / "cosim").glob("*.py")}
    assert cosim.sweep.__module__ == "cosim.studies.sweep" and cosim.friction_study.__module__ == "cosim.studies.friction"


def test_the_layers_import_downward_only():
    """``plant`` imports nothing of ``controllers``, ``fmus`` or ``cosim``, and ``controllers`` nothing of ``fmus`` or
    ``cosim`` (the import's drive check along the controllers' trajectories lives in ``cosim.rig_import``)."""
    graph = _import_graph()
    above = {"plant": ("controllers", "fmus", "cosim", "benchmarks"), "controllers": ("fmus", "cosim", "benchmarks")}
    back = {module: sorted(d for d in deps if d.split(".")[0] in above[module.split(".")[0]]) for module, deps in graph.items() if module.split(".")[0] in above}
    assert {module: deps for module, deps in back.items() if deps} == {}


def test_nothing_at_run_time_needs_quadprog_or_qpsolvers():
    """quadprog (GPL-2.0-or-later) and qpsolvers (LGPL-3.0) are the test extra's references for eq. 14, not run-time
    dependencies: not in the package's dependencies nor an FMU's requirements, and with both made unimportable a
    plant, a central law, a rig's pretension and the feasibility check's bounded forces run (the kernel's solver)."""
    import subprocess
    import sys
    import tomllib

    from fmus.central_slave import CentralSlave
    from fmus.muscle_slave import MuscleLevelSlave
    from fmus.plant_fmu import Plant
    from fmus.reference_fmu import Reference

    dependencies = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["dependencies"]
    assert not [d for d in dependencies if re.match(r"(quadprog|qpsolvers)\b", d)]
    assert not [(s.__name__, r) for s in (CentralSlave, MuscleLevelSlave, Plant, Reference) for r in s.requirements if r in ("quadprog", "qpsolvers")]
    script = (
        "import sys; sys.modules['quadprog'] = sys.modules['qpsolvers'] = None\n"
        "import numpy as np\n"
        "from controllers.dsc import DSCCentral\n"
        "from controllers.feasibility import default_trajectory\n"
        "from plant import Plant, load_rig, rig_pretension\n"
        "from plant.statics import holding_forces\n"
        "rig = load_rig('arm'); plant = Plant(rig); plant.step(plant.holding_voltage, 1e-3)\n"
        "a, w, wd = default_trajectory(rig).trajectory.at(1.0)\n"
        "phi1, _ = DSCCentral(rig).step(a, w, plant.f, a, w, wd, 5e-3)\n"
        "terms = DSCCentral(rig).model.terms(a)\n"
        "assert holding_forces(rig, terms.L, terms.tau_G) is not None and np.all(rig_pretension(rig, rig.home) > 0) and np.all(np.isfinite(phi1))\n"
    )
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, cwd=ROOT, timeout=600)
    assert done.returncode == 0, done.stderr[-2000:]

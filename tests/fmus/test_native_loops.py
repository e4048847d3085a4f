"""The paper's loops without Python: every FMU native (cosim build --native), stepped by a C master
(tests/fmus/host/loop_host.c) in a process whose environment names no Python, equal to this project's
master stepping the same FMUs."""

from __future__ import annotations

import subprocess
import zipfile
from pathlib import Path

import numpy as np
import pytest

import cosim
from cosim.fmucache import project_fmu_dir
from cosim.master import Master

LOOP_HOST = Path(__file__).parent / "host" / "loop_host.c"


@pytest.fixture(scope="module")
def loop_host(tmp_path_factory) -> Path:
    exe = tmp_path_factory.mktemp("loop-host") / "loop_host"
    subprocess.run(["cc", "-O2", "-Wall", str(LOOP_HOST), "-o", str(exe), "-ldl"], check=True)
    return exe


@pytest.fixture(scope="module")
def native_dirs() -> dict[str, Path]:
    return {rig: project_fmu_dir(rig=rig, native=True) for rig in ("paper", "arm")}


def _run_capturing_the_master(monkeypatch, **run) -> tuple[cosim.CosimResult, Master, dict]:
    """``cosim.run(**run)``, and the master it ran with and the parameters it set (its system's and the run's)."""
    seen: dict = {}
    original = Master.run

    def run_and_keep(self, stop_time, record=(), record_interval=None, parameters=None, *args, **kwargs):
        seen.update(master=self, stop_time=stop_time, record_interval=record_interval or self.default_record_interval(), parameters=parameters or {})
        return original(self, stop_time, record, record_interval, parameters, *args, **kwargs)

    monkeypatch.setattr(Master, "run", run_and_keep)
    result = cosim.run(**run)
    monkeypatch.setattr(Master, "run", original)
    return result, seen["master"], seen


def _write_plan(master: Master, seen: dict, folder: Path) -> tuple[Path, list[str]]:
    """The loop as ``loop_host`` reads it: the FMUs (extracted into ``folder``), their steps and order, the
    parameters in the order the master set them, the connections and the recorded outputs."""
    lines = [f"tick {master.tick!r}", f"ticks {round(seen['stop_time'] / master.tick)}", f"every {round(seen['record_interval'] / master.tick)}"]
    specs = {c.name: c for c in master.system.components}
    for instance in master.order:
        unzipped = folder / instance.name
        with zipfile.ZipFile(instance.fmu.path) as archive:
            archive.extractall(unzipped)
        md = instance.fmu.md
        lines.append(f"component {instance.name} {unzipped} {md.coSimulation.modelIdentifier} {md.guid} {instance.step!r} {master.period[instance.name]} {int(instance.fmu.feedthrough)}")
    for instance in master.order:
        values = {**specs[instance.name].parameters, **seen["parameters"].get(instance.name, {})}
        for name, value in values.items():
            v = instance.fmu.variable(name, instance.name)
            assert v.type in ("Real", "Integer", "Enumeration"), f"{instance.name}.{name} is a {v.type}"
            lines.append(f"parameter {instance.name} {'R' if v.type == 'Real' else 'I'} {v.valueReference} {float(value)!r}")
    for (dst, var), (src, out) in master.sources.items():
        lines.append(f"input {dst} {master.by_name[dst].fmu.variables[var].valueReference} {src} {master.by_name[src].fmu.variables[out].valueReference}")
    recorded = list(master._record_names)
    for name in recorded:
        component, _, variable = name.partition(".")
        v = master.by_name[component].fmu.variables[variable]
        lines.append(f"record {component} {'R' if v.type == 'Real' else 'I'} {v.valueReference}")
    plan = folder / "plan.txt"
    plan.write_text("\n".join(lines) + "\n")
    return plan, recorded


@pytest.mark.parametrize("rig", ["paper", "arm"])
@pytest.mark.parametrize("loop", ["dsc", "adsc"])
def test_a_c_master_with_no_python_runs_the_15_s_loop_of_all_native_fmus_like_this_master(native_dirs, loop_host, tmp_path, monkeypatch, rig, loop):
    """All nine FMUs' kinds native (Reference, Plant, the central controller, the muscle bank): the C host
    steps them at their own rates in the master's order, with no libpython mapped and PATH=/usr/bin:/bin only;
    every recorded series equals this master's run of the same FMUs to 1e-9 (they run the same code in the
    same order: bit for bit here)."""
    friction = ("high" if loop == "adsc" else "low") if rig == "paper" else None
    ours, master, seen = _run_capturing_the_master(monkeypatch, loop=loop, friction=friction, stop_time=15.0, fmu_dir=native_dirs[rig], layout="bank", rig=rig)
    for instance in master.order:
        assert "native" in instance.fmu.md.generationTool, f"{instance.name} is not a native FMU"
    plan, recorded = _write_plan(master, seen, tmp_path)
    done = subprocess.run([str(loop_host), str(plan)], env={"PATH": "/usr/bin:/bin"}, check=False, capture_output=True, text=True, timeout=600, cwd=tmp_path)
    assert done.returncode == 0, done.stderr[-3000:]
    mapped = [line.split(" ", 1)[1].strip() for line in done.stderr.splitlines() if line.startswith("mapped ")]
    assert mapped and not [m for m in mapped if "python" in Path(m).name.lower()]
    rows = np.array([[float(x) for x in line.split(",")] for line in done.stdout.strip().splitlines()])
    np.testing.assert_array_equal(rows[:, 0], ours.time)
    for k, name in enumerate(recorded, start=1):
        np.testing.assert_allclose(rows[:, k], ours.series[name], rtol=0, atol=1e-9, err_msg=name)
    assert not ours.metrics["diverged"] and ours.metrics["mean_error"] < 0.05

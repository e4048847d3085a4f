"""A loop of this project's master as the C master ``loop_host.c`` reads it (its plan), and the C master built.

Shared by the tests (tests/fmus/test_native_loops.py) and the benchmarks (``python -m benchmarks``).
"""

from __future__ import annotations

import subprocess
import zipfile
from pathlib import Path

LOOP_HOST = Path(__file__).with_name("loop_host.c")

__all__ = ["LOOP_HOST", "build_loop_host", "run_capturing_the_master", "write_plan"]


def build_loop_host(folder: Path) -> Path:
    """``loop_host.c`` compiled into ``folder`` with the system C compiler."""
    exe = Path(folder) / "loop_host"
    subprocess.run(["cc", "-O2", "-Wall", str(LOOP_HOST), "-o", str(exe), "-ldl"], check=True)
    return exe


def run_capturing_the_master(**run):
    """``cosim.run(**run)``, the master it ran with, and what it ran (stop time, record interval, the run's parameters)."""
    import cosim
    from cosim.master import Master

    seen: dict = {}
    original = Master.run

    def run_and_keep(self, stop_time, record=(), record_interval=None, parameters=None, *args, **kwargs):
        seen.update(master=self, stop_time=stop_time, record_interval=record_interval or self.default_record_interval(), parameters=parameters or {})
        return original(self, stop_time, record, record_interval, parameters, *args, **kwargs)

    setattr(Master, "run", run_and_keep)  # noqa: B010 (the method, replaced for this run only)
    try:
        result = cosim.run(**run)
    finally:
        setattr(Master, "run", original)  # noqa: B010
    return result, seen["master"], seen


def write_plan(master, seen: dict, folder: Path) -> tuple[Path, list[str]]:
    """The loop as ``loop_host`` reads it: the FMUs (extracted into ``folder``), their steps and order, the
    parameters in the order the master set them, the connections and the recorded outputs; and the
    recorded names, in the order of the host's columns after time."""
    folder = Path(folder)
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
            if v.type not in ("Real", "Integer", "Enumeration"):
                raise ValueError(f"{instance.name}.{name} is a {v.type}: the C master sets Real and Integer parameters only")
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

"""A loop of this project's master as the C master ``loop_host.c`` reads it (its plan), and the C master built.

Shared by the tests (tests/fmus/test_native_loops.py) and the benchmarks (``python -m benchmarks``). The host
is built for this machine or cross-built for another platform (``target``, see ``toolchain.py``).
"""

from __future__ import annotations

import zipfile
from pathlib import Path

from tests.fmus.host.toolchain import build_host, host_path

LOOP_HOST = Path(__file__).with_name("loop_host.c")

__all__ = ["LOOP_HOST", "build_loop_host", "run_capturing_the_master", "write_plan"]

#: The variable types the C master sets and reads, as a plan's R (fmi2SetReal, fmi3SetFloat64) and I
#: (fmi2SetInteger, fmi3SetInt32); FMI 2.0's Enumeration is an Integer there, FMI 3.0's an Int64, not carried.
_KINDS = {"Real": "R", "Float64": "R", "Integer": "I", "Enumeration": "I", "Int32": "I"}


def build_loop_host(folder: Path, target: str | None = None) -> Path:
    """``loop_host.c`` compiled into ``folder``: with the system C compiler, or for ``target`` with zig cc."""
    return build_host(LOOP_HOST, folder, target)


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


def _kind(fmu, v, what: str) -> str:
    kind = _KINDS.get(v.type)
    if kind is None or (v.type == "Enumeration" and fmu.md.fmiVersion.startswith("3")):
        raise ValueError(f"{what} is a {v.type} of FMI {fmu.md.fmiVersion}: the C master carries Real and Integer (FMI 3.0: Float64 and Int32) variables only")
    return kind


def write_plan(master, seen: dict, folder: Path, target: str | None = None) -> tuple[Path, list[str]]:
    """The loop as ``loop_host`` reads it: the FMUs (extracted into ``folder``), their steps and order, the
    parameters in the order the master set them, the connections and the recorded outputs; and the
    recorded names, in the order of the host's columns after time. The FMUs' folders are written as a host
    built for ``target`` must receive them (for Windows ``Z:\\...``); by default as they are."""
    folder = Path(folder)
    lines = [f"tick {master.tick!r}", f"ticks {round(seen['stop_time'] / master.tick)}", f"every {round(seen['record_interval'] / master.tick)}"]
    specs = {c.name: c for c in master.system.components}
    for instance in master.order:
        unzipped = folder / instance.name
        with zipfile.ZipFile(instance.fmu.path) as archive:
            archive.extractall(unzipped)
        md = instance.fmu.md
        lines.append(
            f"component {instance.name} {host_path(unzipped, target)} {md.coSimulation.modelIdentifier} {md.guid} {instance.step!r} {master.period[instance.name]} {int(instance.fmu.feedthrough)}"
        )
    for instance in master.order:
        values = {**specs[instance.name].parameters, **seen["parameters"].get(instance.name, {})}
        for name, value in values.items():
            v = instance.fmu.variable(name, instance.name)
            lines.append(f"parameter {instance.name} {_kind(instance.fmu, v, f'{instance.name}.{name}')} {v.valueReference} {float(value)!r}")
    for (dst, var), (src, out) in master.sources.items():
        lines.append(f"input {dst} {master.by_name[dst].fmu.variables[var].valueReference} {src} {master.by_name[src].fmu.variables[out].valueReference}")
    recorded = list(master._record_names)
    for name in recorded:
        component, _, variable = name.partition(".")
        fmu = master.by_name[component].fmu
        v = fmu.variables[variable]
        lines.append(f"record {component} {_kind(fmu, v, name)} {v.valueReference}")
    plan = folder / "plan.txt"
    plan.write_text("\n".join(lines) + "\n")
    return plan, recorded

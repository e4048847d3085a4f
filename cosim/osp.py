"""A loop as an Open Simulation Platform system structure, for libcosim: ``cosim export-osp LOOP DIR``.

``OspSystemStructure.xml`` holds the simulators (instance name, FMU file,
step size, initial values) and the connections; the FMUs are copied beside
it. libcosim's fixed-step algorithm is Jacobi; ``cosim run --algorithm jacobi``
reproduces it (:mod:`cosim.master`). :func:`run_libcosim` runs such a folder
with libcosimpy (a test dependency) and records like the master.
"""

from __future__ import annotations

import shutil
from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np
from lxml import etree

from .master import Recording
from .system import SystemDescription, Value

__all__ = ["OSP_NAMESPACE", "export_osp", "run_libcosim"]

OSP_NAMESPACE = "http://opensimulationplatform.com/MSMI/OSPSystemStructure"
_NS = 1e9


def _q(tag: str) -> str:
    return f"{{{OSP_NAMESPACE}}}{tag}"


def export_osp(system: SystemDescription, out: str | Path, fmu_dir: str | Path, parameters: Mapping[str, Mapping[str, Value]] | None = None) -> Path:
    """Write ``out/OspSystemStructure.xml`` and copy the system's FMUs into ``out``.

    ``parameters`` (``{component: {name: value}}``) are written as initial values
    on top of the system description's parameter bindings.
    """
    from .master import Master

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    parameters = parameters or {}
    with Master(system, fmu_dir) as master:  # resolves and checks the FMUs, connections and step sizes
        sources = {i.name: i.fmu.path for i in master.instances}
        base = master.tick
    root = etree.Element(_q("OspSystemStructure"), nsmap={None: OSP_NAMESPACE}, version="0.1")
    etree.SubElement(root, _q("StartTime")).text = "0.0"
    etree.SubElement(root, _q("BaseStepSize")).text = repr(base)
    etree.SubElement(root, _q("Algorithm")).text = "fixedStep"
    simulators = etree.SubElement(root, _q("Simulators"))
    for c in system.components:
        shutil.copy2(sources[c.name], out / sources[c.name].name)
        s = etree.SubElement(simulators, _q("Simulator"), name=c.name, source=sources[c.name].name, stepSize=repr(c.step))
        values = {**c.parameters, **parameters.get(c.name, {})}
        if values:
            initial = etree.SubElement(s, _q("InitialValues"))
            for name, value in values.items():
                entry = etree.SubElement(initial, _q("InitialValue"), variable=name)
                integer = isinstance(value, int) and not isinstance(value, bool)
                etree.SubElement(entry, _q("Integer" if integer else "Real"), value=str(value) if integer else repr(float(value)))
    connections = etree.SubElement(root, _q("Connections"))
    for k in system.connections:
        vc = etree.SubElement(connections, _q("VariableConnection"))
        etree.SubElement(vc, _q("Variable"), simulator=k.start_element, name=k.start_connector)
        etree.SubElement(vc, _q("Variable"), simulator=k.end_element, name=k.end_connector)
    path = out / "OspSystemStructure.xml"
    path.write_bytes(etree.tostring(root, pretty_print=True, xml_declaration=True, encoding="UTF-8"))
    return path


def run_libcosim(folder: str | Path, stop_time: float, record: Sequence[str], record_interval: float) -> Recording:
    """Run an exported folder with libcosim (libcosimpy), recording ``component.variable`` outputs.

    Samples every ``record_interval`` (from the first one after t = 0) and at
    ``stop_time``, read after libcosim's steps as its last-value observer sees them.
    """
    try:
        from libcosimpy.CosimExecution import CosimExecution
        from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
        from libcosimpy.CosimObserver import CosimObserver
    except ImportError as error:
        raise ImportError("running under libcosim needs libcosimpy: pip install libcosimpy") from error

    log_output_level(CosimLogLevel.WARNING)
    root = etree.parse(str(Path(folder) / "OspSystemStructure.xml")).getroot()
    base = float(root.find(_q("BaseStepSize")).text)
    execution = CosimExecution.from_osp_config_file(str(folder))
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    wanted: list[tuple[int, list[int]]] = []
    for name in record:
        component, _, variable = name.partition(".")
        index = execution.slave_index_from_instance_name(component)
        refs = {v.name.decode(): v.reference for v in execution.slave_variables(index)}
        wanted.append((index, [refs[variable]]))
    every = round(record_interval / base)
    n_steps = round(stop_time / base)
    times, rows = [], []

    def sample(step: int) -> None:
        times.append(step * base)
        rows.append([observer.last_real_values(index, refs)[0] for index, refs in wanted])

    # libcosim initialises inside its first step, so the state before any step is not
    # observable through it: the first sample is after one step
    for step in range(1, n_steps + 1):
        execution.step(1)
        if step % every == 0 or step == n_steps:
            sample(step)
    return Recording(np.array(times), list(record), np.array(rows))

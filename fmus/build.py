"""Build every FMU of the project for a rig into a folder: ``python -m fmus [--rig R] --out DIR``.

Each FMU is built by pythonfmu from its slave script, carrying copies of the
packages it needs (``plant``, ``controllers``, ``fmus``), the rig file
(``resources/rig/<name>.xml``) and a ``resources/requirements.txt`` listing the
wheels it needs at run time. The model description names the rig and the
SHA-256 of its file (``VendorAnnotations/Tool[@name="msk-cosim"]/Rig``), and its
GUID is derived from the FMU, the rig's hash and the sources, so FMUs of two
rigs never share a GUID. The model description is then completed where
pythonfmu 0.7.0 leaves gaps:

- ``unit`` attributes on every Real and the matching ``UnitDefinitions``;
- ``ModelStructure/InitialUnknowns`` listing the outputs (they are
  ``initial="calculated"``: valid right after initialisation);
- ``dependencies=""`` on the outputs of FMUs without direct feedthrough
  (plant, reference), which a Gauss-Seidel master uses to order the steps.
"""

from __future__ import annotations

import importlib.util
import json
import math
import shutil
import sys
import tempfile
import zipfile
from pathlib import Path
from xml.dom import minidom
from xml.etree import ElementTree as ET

from . import FMUS
from .sources import PACKAGES, ROOT

__all__ = ["TOOL", "UNITS", "build_all", "build_fmu", "build_script", "fmu_rig_info", "main"]

#: The VendorAnnotations tool name under which an FMU names its rig.
TOOL = "msk-cosim"


#: SI base-unit exponents (and factor) of every unit the FMUs use, for UnitDefinitions.
UNITS: dict[str, dict[str, float]] = {
    "kg": {"kg": 1},
    "m": {"m": 1},
    "s": {"s": 1},
    "m/s": {"m": 1, "s": -1},
    "m/s2": {"m": 1, "s": -2},
    "kg.m2": {"kg": 1, "m": 2},
    "N": {"kg": 1, "m": 1, "s": -2},
    "N/m": {"kg": 1, "s": -2},
    "N/m2": {"kg": 1, "m": -1, "s": -2},
    "N.m": {"kg": 1, "m": 2, "s": -2},
    "N.m/A": {"kg": 1, "m": 2, "s": -2, "A": -1},
    "N.m.s/rad": {"kg": 1, "m": 2, "s": -1, "rad": -1},
    "V": {"kg": 1, "m": 2, "s": -3, "A": -1},
    "Ohm": {"kg": 1, "m": 2, "s": -3, "A": -2},
    "rad": {"rad": 1},
    "rad/s": {"rad": 1, "s": -1},
    "rad/s2": {"rad": 1, "s": -2},
    "deg": {"rad": 1, "factor": math.pi / 180.0},
    "N/s": {"kg": 1, "m": 1, "s": -3},
    "1/s": {"s": -1},
    "1/s2": {"s": -2},
    "V/N": {"m": -1, "s": 1, "A": -1},
    "V/(N.s)": {"m": -1, "A": -1},
}


def child(parent: ET.Element, path: str) -> ET.Element:
    """The element at ``path`` below ``parent`` in a model description; its absence is refused, naming it."""
    found = parent.find(path)
    if found is None:
        raise ValueError(f"modelDescription.xml has no <{path}> in <{parent.tag}>")
    return found


def load_slave_class(script: Path, name: str):
    """Import a slave script under its own module name and return its FMU class ``name``."""
    spec = importlib.util.spec_from_file_location(script.stem, script)
    if spec is None or spec.loader is None:
        raise ImportError(f"cannot import the slave script {script}")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return getattr(module, name)


def _complete_model_description(xml: bytes, table, feedthrough: bool, rig=None, name: str = "", trajectory_digest: str = "") -> bytes:
    root = ET.fromstring(xml)
    if rig is not None:
        import uuid

        from .sources import source_hash

        tail = f":{trajectory_digest}" if trajectory_digest else ""
        root.set("guid", "{" + str(uuid.uuid5(uuid.NAMESPACE_URL, f"msk-cosim:{name}:{rig.digest}:{source_hash()}{tail}")) + "}")
        root.set("description", f"{root.get('description', '')} (rig '{rig.name}')")
    for element in root.iter():
        element.text = element.text.strip() or None if element.text else None
        element.tail = None
    units = {v.name: v.unit for v in table}
    starts = {v.name: v.start for v in table}
    used: list[str] = []
    variables = child(root, "ModelVariables")
    output_indices = []
    for index, sv in enumerate(variables.findall("ScalarVariable"), start=1):
        real = sv.find("Real")
        unit = units.get(sv.get("name"), "")
        if real is not None and real.get("start") is not None and isinstance(starts.get(sv.get("name")), float):
            real.set("start", repr(starts[sv.get("name")]))  # round-trip exact (pythonfmu writes 16 digits): a derived gain as the library has it
        if real is not None and unit not in ("", "1"):
            if unit not in UNITS:
                raise ValueError(f"unit {unit!r} of variable {sv.get('name')!r} has no entry in fmus.build.UNITS")
            real.set("unit", unit)
            if unit not in used:
                used.append(unit)
        if sv.get("causality") == "output":
            output_indices.append(index)
    if used:
        definitions = ET.Element("UnitDefinitions")
        for unit in used:
            element = ET.SubElement(definitions, "Unit", name=unit)
            ET.SubElement(element, "BaseUnit", {k: repr(float(v)) if k == "factor" else str(int(v)) for k, v in UNITS[unit].items()})
        # UnitDefinitions precede TypeDefinitions/LogCategories/DefaultExperiment/ModelVariables
        position = list(root).index(child(root, "CoSimulation")) + 1
        root.insert(position, definitions)
    structure = child(root, "ModelStructure")
    if not feedthrough:
        for unknown in structure.findall("Outputs/Unknown"):
            unknown.set("dependencies", "")
    if output_indices and structure.find("InitialUnknowns") is None:
        initial = ET.SubElement(structure, "InitialUnknowns")
        for index in output_indices:
            ET.SubElement(initial, "Unknown", index=str(index))
    if rig is not None:
        # VendorAnnotations follow UnitDefinitions/TypeDefinitions/LogCategories/DefaultExperiment, precede ModelVariables
        annotations = ET.Element("VendorAnnotations")
        tool = ET.SubElement(annotations, "Tool", name=TOOL)
        ET.SubElement(tool, "Rig", name=rig.name, sha256=rig.digest, joints=str(len(rig.joints)), muscles=str(rig.n_muscles))
        root.insert(list(root).index(variables), annotations)
    return minidom.parseString(ET.tostring(root, encoding="UTF-8")).toprettyxml(indent="  ", encoding="UTF-8")


def fmu_rig_info(fmu: str | Path) -> dict | None:
    """The rig an FMU was built for, from its model description (FMI 2.0's ``VendorAnnotations``, FMI 3.0's
    ``Annotations``): ``{"name", "sha256", ...}``, or None."""
    with zipfile.ZipFile(fmu) as archive:
        root = ET.fromstring(archive.read("modelDescription.xml"))
    rig = root.find(f"VendorAnnotations/Tool[@name='{TOOL}']/Rig")
    if rig is None:
        rig = root.find(f"Annotations/Annotation[@type='{TOOL}']/Rig")
    return None if rig is None else dict(rig.attrib)


def build_fmu(name: str, out: Path, rig="paper", trajectory=None) -> Path:
    """Build the FMU ``name`` (a key of :data:`fmus.FMUS`) for ``rig`` into ``out/<name>.fmu``.

    ``trajectory`` (the path of a CSV table, :func:`controllers.trajectory.load_trajectory`) goes
    into the Reference FMU's resources; the other FMUs ignore it.
    """
    if name not in FMUS:
        raise ValueError(f"unknown FMU {name!r}; known: {sorted(FMUS)}")
    return build_script(ROOT / "fmus" / FMUS[name], name, out, rig, trajectory if name == "Reference" else None)


def check_table(rig, trajectory) -> Path:
    """The trajectory table ``trajectory`` checked for ``rig`` (columns, rows, workspace, drives); its path."""
    from controllers.feasibility import check_trajectory
    from controllers.trajectory import load_trajectory

    check_trajectory(rig, load_trajectory(rig, trajectory))
    return Path(trajectory)


def build_script(script: Path, name: str, out: Path, rig="paper", trajectory=None) -> Path:
    """Build the slave class ``name`` of ``script`` (a :class:`~fmus.slave.TableSlave`) into ``out/<name>.fmu``.

    The script's file name is its module name inside the FMU: it must be unique
    among all FMUs loaded into one process. A slave that ``uses_rig`` is built for
    ``rig`` (a rig, its name or an MJCF path), which it then carries in its resources
    with its assets (meshes). ``trajectory``: a CSV table carried as ``resources/trajectory.csv``.
    """
    from pythonfmu.builder import FmuBuilder

    from controllers.gains import rig_gains
    from plant import load_rig

    from .resources import GAINS_FILE, RIG_FILE, write_rig

    rig = load_rig(rig)
    script = Path(script)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    target = out / f"{name}.fmu"
    with tempfile.TemporaryDirectory(prefix="msk-fmu-") as tmp:
        staging = Path(tmp)
        for package in PACKAGES:
            shutil.copytree(ROOT / package, staging / package, ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
        staged_script = staging / script.name
        shutil.copy2(script, staged_script)
        write_rig(staging / RIG_FILE, rig)
        (staging / RIG_FILE / GAINS_FILE).write_text(json.dumps(rig_gains(rig).to_dict(), indent=2) + "\n")
        extra = []
        digest = ""
        if trajectory is not None:
            import hashlib

            from .reference_fmu import TRAJECTORY_FILE

            table = check_table(rig, trajectory)
            shutil.copyfile(table, staging / TRAJECTORY_FILE)
            extra.append(staging / TRAJECTORY_FILE)
            digest = hashlib.sha256(table.read_bytes()).hexdigest()
        if str(staging) not in sys.path:
            sys.path.insert(0, str(staging))
        try:
            built = FmuBuilder.build_FMU(
                staged_script,
                dest=staging / "fmu",
                project_files=[staging / p for p in PACKAGES] + [staging / RIG_FILE] + extra,
                canGetAndSetFMUstate=True,
                canSerializeFMUstate=True,
            )
        finally:
            sys.path.remove(str(staging))
            sys.modules.pop(script.stem, None)
        slave = load_slave_class(script, name)
        table = slave.variables(rig if getattr(slave, "uses_rig", False) else None)
        requirements = "\n".join(slave.requirements) + "\n"
        with zipfile.ZipFile(built) as source, zipfile.ZipFile(target, "w", zipfile.ZIP_DEFLATED) as sink:
            for item in source.infolist():
                data = source.read(item.filename)
                if item.filename == "modelDescription.xml":
                    data = _complete_model_description(data, table, slave.feedthrough, rig if getattr(slave, "uses_rig", False) else None, name, digest)
                sink.writestr(item, data)
            sink.writestr("resources/requirements.txt", requirements)
    return target


def build_all(out: Path, names=None, rig="paper", trajectory=None) -> list[Path]:
    """Build the FMUs ``names`` (default: all of :data:`fmus.FMUS`) for ``rig`` into ``out``; the Reference
    FMU carries the trajectory table ``trajectory`` when one is given."""
    from plant import load_rig

    rig = load_rig(rig)  # a bad rig file or table fails here, before anything is built
    if trajectory is not None:
        check_table(rig, trajectory)
    return [build_fmu(name, out, rig, trajectory) for name in (names or FMUS)]


def main(argv=None) -> int:
    import argparse

    parser = argparse.ArgumentParser(prog="python -m fmus", description="Build the project's FMUs.")
    parser.add_argument("--out", default="build/fmus", help="destination folder (default: build/fmus)")
    parser.add_argument("--rig", default="paper", help="paper, arm or the path of an MJCF rig file (default: paper)")
    parser.add_argument("--trajectory", default=None, help="a CSV table of joint coordinates over time for the Reference FMU to carry and follow")
    parser.add_argument("names", nargs="*", help=f"FMUs to build (default: all of {', '.join(FMUS)})")
    args = parser.parse_args(argv)
    try:
        for path in build_all(Path(args.out), args.names or None, args.rig, args.trajectory):
            print(path)
    except ValueError as error:
        parser.error(str(error))
    return 0

"""System descriptions: SSP 1.0 System Structure Descriptions (``.ssd``) of the closed loops.

An SSD names the components (instance name, FMU file, step size, parameter
values) and the connections between their variables. It is read with
:mod:`fmpy.ssp.ssd` (schema validation and the system tree), except each
component's step size: SSP 1.0 puts it in ``ssd:SimulationInformation/
ssd:FixedStepMaster stepSize`` on the component, which fmpy neither parses
nor has in its bundled schema, so it is read here and removed before
validation.

The loops of this project (``cfc``, ``dsc``, ``adsc``) are built by
:func:`loop_system` and stored as ``cosim/systems/<loop>.ssd``; ``python -m
cosim.system`` writes those files again.
"""

from __future__ import annotations

import copy
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

from lxml import etree

__all__ = [
    "LAYOUTS",
    "LOOPS",
    "SYSTEMS_DIR",
    "ComponentSpec",
    "Connection",
    "SystemDescription",
    "SystemError",
    "loop_path",
    "loop_system",
    "read_ssd",
    "rig_system",
    "write_ssd",
]

SYSTEMS_DIR = Path(__file__).resolve().parent / "systems"
LOOPS = ("cfc", "dsc", "adsc")
LAYOUTS = ("distributed", "bank")

NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
}


class SystemError(ValueError):
    """A system description that cannot be used: names the file, element and what is wrong."""


@dataclass(frozen=True)
class Connection:
    """``start_element.start_connector -> end_element.end_connector``."""

    start_element: str
    start_connector: str
    end_element: str
    end_connector: str

    def __str__(self) -> str:
        return f"{self.start_element}.{self.start_connector} -> {self.end_element}.{self.end_connector}"


#: A parameter's value as a system description or ``--set`` gives it: Real, Integer (and Enumeration), Boolean or String.
Value = float | int | bool | str


@dataclass
class ComponentSpec:
    """One component instance: its FMU, communication step (s) and parameter values by variable name."""

    name: str
    source: str
    step: float
    parameters: dict[str, Value] = field(default_factory=dict)
    connectors: dict[str, str] = field(default_factory=dict)  # name -> "input" | "output"


@dataclass
class SystemDescription:
    """A co-simulation system: components and connections, and the file it came from."""

    name: str
    components: list[ComponentSpec]
    connections: list[Connection]
    path: Path | None = None

    def component(self, name: str) -> ComponentSpec:
        for c in self.components:
            if c.name == name:
                return c
        known = ", ".join(c.name for c in self.components)
        raise SystemError(f"{self._where()}no component {name!r}; components: {known}")

    def with_parameters(self, overrides: Mapping[str, Value]) -> SystemDescription:
        """A copy with ``{"component.parameter": value}`` applied (the component must exist)."""
        system = copy.deepcopy(self)
        for key, value in overrides.items():
            name, _, parameter = key.partition(".")
            if not parameter:
                raise SystemError(f"parameter override {key!r} must be COMPONENT.PARAMETER, e.g. plant.mu_c")
            system.component(name).parameters[parameter] = value
        return system

    def _where(self) -> str:
        return f"{self.path}: " if self.path else ""


# -- reading ---------------------------------------------------------------------------------


def _ssd_error(path, element, message: str) -> SystemError:
    line = getattr(element, "sourceline", None)
    where = f"{path}" + (f", line {line}" if line else "")
    tag = etree.QName(element).localname if element is not None else "SystemStructureDescription"
    return SystemError(f"{where}: element <ssd:{tag}>: {message}")


def read_ssd(path: str | Path) -> SystemDescription:
    """Read an ``.ssd`` file (SSP 1.0) into a :class:`SystemDescription`.

    Raises :class:`SystemError` naming the file and element for malformed input.
    """
    from fmpy.ssp.ssd import handle_system, validate_tree

    path = Path(path)
    if not path.is_file():
        raise SystemError(f"system description {path} does not exist")
    try:
        tree = etree.parse(str(path))
    except etree.XMLSyntaxError as error:
        raise SystemError(f"{path}: not well-formed XML: {error}") from None
    root = tree.getroot()
    system = root.find("ssd:System", NS)
    if etree.QName(root).localname != "SystemStructureDescription" or system is None:
        raise _ssd_error(path, root, "expected an ssd:SystemStructureDescription holding an ssd:System")
    steps: dict[str, float] = {}
    for component in system.findall("ssd:Elements/ssd:Component", NS):
        name = component.get("name")
        info = component.find("ssd:SimulationInformation", NS)
        master = info.find("ssd:FixedStepMaster", NS) if info is not None else None
        if master is None or master.get("stepSize") is None:
            raise _ssd_error(path, component, f"component {name!r} needs ssd:SimulationInformation/ssd:FixedStepMaster with a stepSize (s)")
        try:
            steps[name] = float(master.get("stepSize"))
        except ValueError:
            raise _ssd_error(path, master, f"stepSize of component {name!r} must be a number of seconds, got {master.get('stepSize')!r}") from None
        component.remove(info)
    try:
        validate_tree(root, "SystemStructureDescription.xsd")
    except Exception as error:  # fmpy raises a plain Exception with the schema log
        raise SystemError(f"{path}: {error}".replace("SystemStructure.ssd", path.name)) from None
    parsed = handle_system(system, filename=str(path))
    components = []
    for element in parsed.elements:
        parameters: dict[str, Value] = {}
        for binding in element.parameterBindings:
            for parameter_set in binding.parameterValues:
                for p in parameter_set.parameters:
                    if p.type == "Real":
                        parameters[p.name] = float(p.value)
                    elif p.type in ("Integer", "Enumeration"):
                        parameters[p.name] = int(p.value)
                    elif p.type == "Boolean":
                        parameters[p.name] = str(p.value).lower() in ("true", "1")
                    elif p.type == "String":
                        parameters[p.name] = str(p.value)
                    else:
                        raise SystemError(f"{path}: parameter {element.name}.{p.name} has type {p.type}; Real, Integer, Enumeration, Boolean and String are read")
        connectors = {c.name: c.kind for c in element.connectors}
        components.append(ComponentSpec(element.name, element.source, steps[element.name], parameters, connectors))
    connections = [Connection(c.startElement, c.startConnector, c.endElement, c.endConnector) for c in parsed.connections]
    return SystemDescription(parsed.name, components, connections, path)


# -- writing ---------------------------------------------------------------------------------


def _q(prefix: str, tag: str) -> str:
    return f"{{{NS[prefix]}}}{tag}"


def write_ssd(system: SystemDescription, path: str | Path) -> Path:
    """Write ``system`` as an SSP 1.0 ``.ssd`` file."""
    root = etree.Element(_q("ssd", "SystemStructureDescription"), nsmap=NS, version="1.0", name=system.name)
    sys_el = etree.SubElement(root, _q("ssd", "System"), name=system.name)
    elements = etree.SubElement(sys_el, _q("ssd", "Elements"))
    for c in system.components:
        comp = etree.SubElement(elements, _q("ssd", "Component"), name=c.name, source=c.source, type="application/x-fmu-sharedlibrary")
        if c.connectors:
            connectors = etree.SubElement(comp, _q("ssd", "Connectors"))
            for name, kind in c.connectors.items():
                connector = etree.SubElement(connectors, _q("ssd", "Connector"), name=name, kind=kind)
                etree.SubElement(connector, _q("ssc", "Real"))
        if c.parameters:
            bindings = etree.SubElement(comp, _q("ssd", "ParameterBindings"))
            binding = etree.SubElement(bindings, _q("ssd", "ParameterBinding"))
            values = etree.SubElement(binding, _q("ssd", "ParameterValues"))
            pset = etree.SubElement(values, _q("ssv", "ParameterSet"), version="1.0", name=f"{c.name}-parameters")
            params = etree.SubElement(pset, _q("ssv", "Parameters"))
            for name, value in c.parameters.items():
                p = etree.SubElement(params, _q("ssv", "Parameter"), name=name)
                if isinstance(value, bool):
                    etree.SubElement(p, _q("ssv", "Boolean"), value=str(value).lower())
                elif isinstance(value, str):
                    etree.SubElement(p, _q("ssv", "String"), value=value)
                elif isinstance(value, int):
                    etree.SubElement(p, _q("ssv", "Integer"), value=str(value))
                else:
                    etree.SubElement(p, _q("ssv", "Real"), value=repr(float(value)))
        info = etree.SubElement(comp, _q("ssd", "SimulationInformation"))
        etree.SubElement(info, _q("ssd", "FixedStepMaster"), description="communication step of this component", stepSize=repr(c.step))
    connections = etree.SubElement(sys_el, _q("ssd", "Connections")) if system.connections else None  # the schema wants one or more
    for k in system.connections:
        etree.SubElement(connections, _q("ssd", "Connection"), startElement=k.start_element, startConnector=k.start_connector, endElement=k.end_element, endConnector=k.end_connector)
    path = Path(path)
    path.write_bytes(etree.tostring(root, pretty_print=True, xml_declaration=True, encoding="UTF-8"))
    return path


# -- the project's loops ---------------------------------------------------------------------


def _indexed(base: str, n: int) -> list[str]:
    return [f"{base}[{k}]" for k in range(1, n + 1)]


def loop_system(loop: str, layout: str = "distributed", rig="paper") -> SystemDescription:
    """The closed loop ``"cfc"``, ``"dsc"`` or ``"adsc"`` of a rig with the paper's rates (plant and muscles 1 ms, reference and central 5 ms).

    ``layout="distributed"``: one muscle-controller instance per muscle (``muscle1`` ... ``muscle<m>``),
    the paper's distributed architecture; ``"bank"``: all muscle controllers in one FMU
    instance ``muscles`` (CFCMuscles or DSCMuscles), the same laws with fewer FMI calls.
    ``rig`` (a rig, its name or an MJCF path) sets the sizes: ``nq`` pose entries, ``nv``
    velocities, ``m`` muscles.
    """
    from plant import load_rig

    rig = load_rig(rig)
    M, NQ, NV = rig.n_muscles, rig.nq, rig.nv
    if loop not in LOOPS:
        raise SystemError(f"loop must be one of {', '.join(LOOPS)} or a path to an .ssd file, got {loop!r}")
    if layout not in LAYOUTS:
        raise SystemError(f"layout must be one of {', '.join(LAYOUTS)}, got {layout!r}")
    central_name = loop
    central_fmu = {"cfc": "CFC", "dsc": "DSC", "adsc": "AdaptiveDSC"}[loop]
    muscle_fmu = "ForceControl" if loop == "cfc" else "DSCMuscle"
    pose = _indexed("alpha", NQ) + _indexed("omega", NV)
    reference_out = _indexed("alpha_d", NQ) + _indexed("omega_d", NV) + _indexed("omega_dot_d", NV)
    central_in = pose + ([] if loop == "cfc" else _indexed("f", M)) + reference_out
    central_out = _indexed("f_d", M) if loop == "cfc" else _indexed("phi1", M) + _indexed("phi2_ffw", M)
    muscle_in = ["f_d", "f", "theta_dot"] if loop == "cfc" else ["phi1", "phi2_ffw", "f", "theta_dot"]
    plant_out = _indexed("alpha_m", NQ) + _indexed("omega_m", NV) + _indexed("f_m", M) + _indexed("theta_dot_m", M)
    measured = {n: n.replace("[", "_m[", 1) for n in pose + _indexed("f", M) + _indexed("theta_dot", M)}  # controllers see measurements

    def kinds(inputs, outputs):
        return {**dict.fromkeys(inputs, "input"), **dict.fromkeys(outputs, "output")}

    components = [
        ComponentSpec("reference", "Reference.fmu", 5e-3, {}, kinds([], reference_out)),
        ComponentSpec("plant", "Plant.fmu", 1e-3, {}, kinds(_indexed("v", M), plant_out)),
        ComponentSpec(central_name, f"{central_fmu}.fmu", 5e-3, {}, kinds(central_in, central_out)),
    ]
    connections = [Connection("reference", n, central_name, n) for n in reference_out]
    connections += [Connection("plant", measured[n], central_name, n) for n in central_in if n not in reference_out]
    if layout == "bank":
        bank_in = [f"{base}[{i}]" for base in muscle_in for i in range(1, M + 1)]
        components.append(ComponentSpec("muscles", f"{'CFC' if loop == 'cfc' else 'DSC'}Muscles.fmu", 1e-3, {}, kinds(bank_in, _indexed("v", M))))
        connections += [Connection(central_name, n, "muscles", n) for n in central_out]
        connections += [Connection("plant", f"{base}_m[{i}]", "muscles", f"{base}[{i}]") for base in ("f", "theta_dot") for i in range(1, M + 1)]
        connections += [Connection("muscles", f"v[{i}]", "plant", f"v[{i}]") for i in range(1, M + 1)]
        return SystemDescription(f"{loop}_bank", components, connections)
    components += [ComponentSpec(f"muscle{i}", f"{muscle_fmu}.fmu", 1e-3, {"muscle": i}, kinds(muscle_in, ["v"])) for i in range(1, M + 1)]
    for i in range(1, M + 1):
        muscle = f"muscle{i}"
        if loop == "cfc":
            connections.append(Connection(central_name, f"f_d[{i}]", muscle, "f_d"))
        else:
            connections += [Connection(central_name, f"phi1[{i}]", muscle, "phi1"), Connection(central_name, f"phi2_ffw[{i}]", muscle, "phi2_ffw")]
        connections += [Connection("plant", f"f_m[{i}]", muscle, "f"), Connection("plant", f"theta_dot_m[{i}]", muscle, "theta_dot")]
        connections.append(Connection(muscle, "v", "plant", f"v[{i}]"))
    return SystemDescription(loop, components, connections)


def loop_path(loop: str, layout: str = "distributed") -> Path:
    """Path of the stored ``.ssd`` of a loop in a layout (``cfc.ssd``, ``cfc_bank.ssd``, ...)."""
    if loop not in LOOPS:
        raise SystemError(f"loop must be one of {', '.join(LOOPS)} or a path to an .ssd file, got {loop!r}")
    if layout not in LAYOUTS:
        raise SystemError(f"layout must be one of {', '.join(LAYOUTS)}, got {layout!r}")
    return SYSTEMS_DIR / (f"{loop}.ssd" if layout == "distributed" else f"{loop}_bank.ssd")


def rig_system(loop: str, layout: str = "distributed", rig="paper") -> SystemDescription:
    """A built-in loop for a rig: the stored ``.ssd`` for the paper rig, else :func:`loop_system` for that rig."""
    from plant import load_rig

    rig = load_rig(rig)
    if rig.digest == load_rig("paper", check_home=False).digest:
        return read_ssd(loop_path(loop, layout))
    return loop_system(loop, layout, rig)


def main() -> int:
    SYSTEMS_DIR.mkdir(exist_ok=True)
    for loop in LOOPS:
        for layout in LAYOUTS:
            print(write_ssd(loop_system(loop, layout), loop_path(loop, layout)))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

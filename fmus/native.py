"""Native FMUs: ``cosim build --native [--fmi 2|3] [--platforms all|P,...] [--rig R] [--trajectory T]`` writes
all nine FMUs with C binaries (Plant, Reference, CFC, DSC, AdaptiveDSC, ForceControl, CFCMuscles, DSCMuscle, DSCMuscles);
no Python at run time.

Each has its Python FMU's model description (the same variables, value references, units and start
values; its GUID by the same rule under the name ``<FMU> (native)``) and runs the library's own
compiled code as its model, under one FMI-agnostic model layer (``fmus/native/msk_fmu.c``) and a thin
FMI wrapper over it: ``msk_fmi2.c`` (FMI 2.0, the default) or ``msk_fmi3.c`` (FMI 3.0 Co-Simulation:
the same variables as scalars, Float64 and Int32, and the independent variable ``time`` after them;
its own instantiation token). The models:

- the plant's kernel (``plant/native/msk_plant.c``, what :class:`plant.Plant` runs) in
  ``fmus/native/plant_model.c``;
- the central laws (``controllers/native/msk_central.c`` over the kernel's model terms and eq. 14,
  what :class:`~controllers.cfc.CFCCentral`, :class:`~controllers.dsc.DSCCentral` and
  :class:`~controllers.adaptive.AdaptiveDSCCentral` run) in ``fmus/native/central_model.c``, the
  controller's model of the rig the rig's MuJoCo model with the FMU's rig parameters applied by the
  code the Plant uses for its own (``fmus/native/rig_fmu.c``);
- the muscle laws (``controllers/native/msk_muscle.c``, what :class:`~controllers.cfc.ForceController`
  and :class:`~controllers.dsc.DSCMuscle` run) in ``fmus/native/muscle_model.c``;
- the trajectories (``controllers/native/msk_trajectory.c``: the profile, and a table's piecewise
  polynomials as the library fitted them when the FMU was built, carried in its layout) in
  ``fmus/native/reference_model.c``; the tests hold its samples equal to the library's.

An FMU carries a binary for each of its platforms (:data:`plant.toolchain.PLATFORMS`; by default this
machine's): ``binaries/<folder>/<FMU>.so``, ``.dll`` or ``.dylib`` (FMI 2.0's ``linux64``, ``win64``,
``darwin64``; FMI 3.0's platform tuples), and for the Plant and the central controllers MuJoCo's library
for that platform beside it (found through ``$ORIGIN``, ``@loader_path`` or, on Windows, the binary's
folder: no environment variables); ``resources/rig/``, the rig file (and its assets; the Plant's and
the central controllers' with its compiled MuJoCo model); ``sources/``: every C source and header it
was built from, the generated variable table (``*_layout.h``), the FMI headers (and MuJoCo's headers),
``BUILD.txt``, the command that built each binary, so that another tool can rebuild it, and for FMI 3.0
``buildDescription.xml``.
"""

from __future__ import annotations

import hashlib
import math
import os
import shutil
import tempfile
import uuid
import zipfile
from collections.abc import Sequence
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from xml.dom import minidom
from xml.etree import ElementTree as ET

import numpy as np

from .build import child

__all__ = ["NATIVE_FMUS", "NATIVE_SOURCES", "TIME", "build_native", "layout_header"]

#: The FMI wrapper's sources.
NATIVE_SOURCES = Path(__file__).with_name("native")
#: The rig's compiled model inside the Plant FMU's resources.
RIG_MODEL = "rig/model.mjb"
#: The FMUs built natively: their wrapper and their laws (``None``: the plant).
NATIVE_FMUS = {
    "Plant": None,
    "Reference": None,
    "CFC": "MSK_LAW_CFC",
    "DSC": "MSK_LAW_DSC",
    "AdaptiveDSC": "MSK_LAW_ADSC",
    "ForceControl": "MSK_LAW_FORCE",
    "CFCMuscles": "MSK_LAW_FORCE",
    "DSCMuscle": "MSK_LAW_DSC",
    "DSCMuscles": "MSK_LAW_DSC",
}
#: The central controllers among them.
CENTRAL_FMUS = ("CFC", "DSC", "AdaptiveDSC")
#: FMI 2.0's variable types as FMI 3.0 names them.
_FMI3_TYPES = {"Real": "Float64", "Integer": "Int32"}
#: The model description's attributes an FMI 3.0 one keeps.
_FMI3_HEADER = ("modelName", "description", "author", "version", "copyright", "license", "generationTool", "generationDateAndTime", "variableNamingConvention")
#: What an FMI 3.0 native FMU can do (and, false, what it does not: events, intermediate update, early return).
_FMI3_CAPABILITIES = {
    "needsExecutionTool": "false",
    "canBeInstantiatedOnlyOncePerProcess": "false",
    "canGetAndSetFMUState": "true",
    "canSerializeFMUState": "true",
    "canHandleVariableCommunicationStepSize": "true",
    "providesIntermediateUpdate": "false",
    "mightReturnEarlyFromDoStep": "false",
    "hasEventMode": "false",
}
#: The independent variable of an FMI 3.0 native FMU, after the FMI 2.0 build's variables (value reference: their number).
TIME = "time"

_OUTPUTS = ("alpha", "omega", "f", "theta_dot", "theta", "l", "alpha_m", "omega_m", "f_m", "theta_dot_m", "voltage_noise")
_NOISE = ("force", "omega", "orientation", "spindle")
_SCALARS = {
    "substeps": "MSK_ROLE_SUBSTEPS",
    "noise_seed": "MSK_ROLE_NOISE_SEED",
    "fail_muscle": "MSK_ROLE_FAIL_MUSCLE",
    "fail_time": "MSK_ROLE_FAIL_TIME",
    "fail_mode": "MSK_ROLE_FAIL_MODE",
    "tendon_friction": "MSK_ROLE_TENDON_FRICTION",
    "l_dot_eps": "MSK_ROLE_L_DOT_EPS",
}


def _c_double(x: float) -> str:
    if math.isinf(x):
        return "INFINITY" if x > 0 else "-INFINITY"
    return float(x).hex()


def _c_string(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _indices(name: str) -> list[int]:
    return [int(k) for k in name[name.index("[") + 1 : -1].split(",")] if "[" in name else []


def _rig_meaning(rig, name: str, base: str) -> tuple[str, int, int, str] | None:
    """Role, a, b and the message label of a rig parameter (see ``fmus/native/rig_fmu.h``), or None."""
    from plant import JOINT_FRICTION_FIELDS, MUSCLE_FIELDS

    from .tables import _via_sites

    index = _indices(name)
    bodies = rig.bodies
    if base in MUSCLE_FIELDS:
        i = index[0] - 1 if index else -1
        return "MSK_ROLE_MUSCLE_PARAMETER", MUSCLE_FIELDS.index(base), i, base if i < 0 else f"{base} of {rig.muscle_names[i]}"
    if base in JOINT_FRICTION_FIELDS:
        j = index[0] - 1 if index else -1
        return "MSK_ROLE_FRICTION_PARAMETER", JOINT_FRICTION_FIELDS.index(base), j, base if j < 0 else f"{base} of {rig.dof_names[j]}"
    if base in ("m", "c", "H"):
        per_body = len(index) == {"m": 1, "c": 2, "H": 3}[base]  # m[b], c[b,k], H[b,j,k] on a rig of several bodies
        body, rest = (bodies[index[0] - 1], index[1:]) if per_body else (bodies[0], index)
        body_id = rig.model.body(body).id
        if base == "m":
            return "MSK_ROLE_MASS", body_id, 0, f"mass of body '{body}'"
        if base == "c":
            return "MSK_ROLE_COM", body_id, rest[0] - 1, f"centre of mass of body '{body}'"
        return "MSK_ROLE_INERTIA", body_id, 3 * (rest[0] - 1) + rest[1] - 1, f"H of body '{body}'"
    if base in ("o", "p"):
        i, k = index
        site = rig.muscle_sites(i - 1)[0 if base == "o" else -1]
        return "MSK_ROLE_SITE", rig.model.site(site).id, k - 1, f"{base}[{i},*]"
    if base == "via":
        n, k = index
        return "MSK_ROLE_SITE", rig.model.site(_via_sites(rig)[n - 1]).id, k - 1, f"via[{n},*]"
    if base == "g":
        return "MSK_ROLE_GRAVITY", 0, 0, base
    return None


def _plant_meaning(rig, slave, name: str, base: str) -> tuple[str, int, int, str]:
    """Role, a, b and the message label of one Plant FMU variable (see ``fmus/native/plant_fmu.h``)."""
    meaning = _rig_meaning(rig, name, base)
    if meaning is not None:
        return meaning
    index = _indices(name)
    if base == "alpha0":
        return "MSK_ROLE_ALPHA0", index[0] - 1, 0, name
    if base.startswith("noise_") and base[6:] in _NOISE:
        return "MSK_ROLE_NOISE", _NOISE.index(base[6:]), 0, base
    if base in _SCALARS:
        return _SCALARS[base], 0, 0, base
    if base == "v":
        return "MSK_ROLE_VOLTAGE", index[0] - 1, 0, name
    if base in _OUTPUTS:
        return "MSK_ROLE_OUTPUT", _OUTPUTS.index(base), index[0] - 1 if index else 0, name
    raise ValueError(f"the native Plant FMU does not know the variable {name!r}: add it to fmus/native.py and plant_model.c")


#: The central laws' gains, inputs and outputs in the order of ``fmus/native/central_fmu.h``.
_CENTRAL_GAINS = ("P", "D", "T_omega", "Lambda1", "K_d", "Gamma_JF", "Gamma_MF", "Sigma", "Theta_max_JF", "Theta_max_MF", "r_dead")
_CENTRAL_INPUTS = ("alpha", "omega", "f", "alpha_d", "omega_d", "omega_dot_d")
_CENTRAL_OUTPUTS = ("f_d", "phi1", "phi2_ffw", "tau_F_hat", "f_F_hat")


def _central_meaning(rig, slave, name: str, base: str) -> tuple[str, int, int, str]:
    """Role, a, b and the message label of one central controller FMU variable (see ``fmus/native/central_fmu.h``)."""
    meaning = _rig_meaning(rig, name, base)
    if meaning is not None:
        return meaning
    index = _indices(name)
    if base in _CENTRAL_GAINS:
        return "MSK_ROLE_GAIN", _CENTRAL_GAINS.index(base), 0, base
    if base in ("fail_muscle", "fail_time"):
        return f"MSK_ROLE_{base.upper()}", 0, 0, base
    if base in _CENTRAL_INPUTS:
        return "MSK_ROLE_INPUT", _CENTRAL_INPUTS.index(base), index[0] - 1, name
    if base in _CENTRAL_OUTPUTS:
        return "MSK_ROLE_OUTPUT", _CENTRAL_OUTPUTS.index(base), index[0] - 1, name
    if base == "qp_fallbacks":
        return "MSK_ROLE_FALLBACKS", 0, 0, name
    raise ValueError(f"the native {slave.__name__} FMU does not know the variable {name!r}: add it to fmus/native.py and central_model.c")


def _reference_meaning(rig, slave, name: str, base: str) -> tuple[str, int, int, str]:
    """Role, a, b and the message label of one Reference FMU variable (see ``fmus/native/reference_fmu.h``)."""
    index = _indices(name)
    if base in ("axis_deg", "amplitude_deg"):
        return "MSK_ROLE_AXIS" if base == "axis_deg" else "MSK_ROLE_AMPLITUDE", index[0] - 1 if index else 0, 0, name
    if base == "duration":
        return "MSK_ROLE_DURATION", 0, 0, name
    if base in ("alpha_d", "omega_d", "omega_dot_d"):
        return "MSK_ROLE_OUTPUT", ("alpha_d", "omega_d", "omega_dot_d").index(base), index[0] - 1, name
    raise ValueError(f"the native Reference FMU does not know the variable {name!r}: add it to fmus/native.py and reference_model.c")


def _reference_trajectory(rig, text: bytes | None) -> tuple[dict[str, object], list[str]]:
    """The Reference's joints, home, ranges and (for the table ``text`` its Python twin carries, if any) the
    table's fitted polynomials, as the defines and declarations of ``reference_layout.h``."""
    from controllers.trajectory import load_trajectory

    from .reference_fmu import TRAJECTORY_FILE

    declarations: list[str] = []
    pointers = {}
    table = None
    if text is not None:
        with tempfile.TemporaryDirectory() as tmp:
            path = Path(tmp) / TRAJECTORY_FILE
            path.write_bytes(text)
            table = load_trajectory(rig, path)
        for k, j in enumerate(rig.joints):
            if j.name in table._splines:
                coefficients, rotations = table._splines[j.name].c, None
            elif j.name in table._rotations:
                spline = table._rotations[j.name]
                coefficients, rotations = spline.interpolator.c, spline.rotations.as_quat()[:, [3, 0, 1, 2]]
            else:
                pointers[k] = ("NULL", "NULL")
                continue
            declarations.append(f"static const double MSK_COEFFICIENTS_{k}[] = {_c_array(coefficients)};")
            if rotations is not None:
                declarations.append(f"static const double MSK_ROTATIONS_{k}[] = {_c_array(rotations)};")
            pointers[k] = (f"MSK_COEFFICIENTS_{k}", f"MSK_ROTATIONS_{k}" if rotations is not None else "NULL")
    kinds = {"ball": "MSK_TRAJECTORY_BALL", "hinge": "MSK_TRAJECTORY_HINGE"}
    joints = [f"{{{kinds[j.kind]}, {j.qpos}, {j.dof}, 0.0, 0.0, {', '.join(pointers.get(k, ('NULL', 'NULL')))}}}" for k, j in enumerate(rig.joints)]
    ranges = [f"{{1, {_c_double(r[0])}, {_c_double(r[1])}}}" if r is not None else "{0, 0.0, 0.0}" for r in (rig.joint_ranges[j.name] for j in rig.joints)]
    defines: dict[str, object] = {
        "MSK_NQ": rig.nq,
        "MSK_NV": rig.nv,
        "MSK_NJOINT": len(rig.joints),
        "MSK_JOINTS": "{" + ", ".join(joints) + "}",
        "MSK_JOINT_NAMES": "{" + ", ".join(_c_string(j.name) for j in rig.joints) + "}",
        "MSK_RANGES": "{" + ", ".join(ranges) + "}",
        "MSK_HOME": _c_array(rig.home),
        "MSK_ROWS": 0 if table is None else len(table.time),
    }
    if table is not None:
        defines["MSK_TIMES"] = _c_array(table.time)
    return defines, declarations


def _skeleton_defines(rig) -> dict[str, object]:
    """The kernel's joint table and coupling fields of a rig (``msk_plant.h``; :func:`plant.compiled.coupling_tables`),
    as C initialisers (an unused one-entry array where a table is empty)."""
    from plant.compiled import coupling_tables, joint_table

    def ints(a) -> str:
        return "{" + ", ".join(str(int(x)) for x in np.ravel(a)) + "}" if np.size(a) else "{0}"

    mj_joints, couple, coef, full = coupling_tables(rig)
    return {
        "MSK_NJOINT": len(rig.joints),
        "MSK_JOINT_TABLE": ints(joint_table(rig)),
        "MSK_NCOUPLE": len(rig.couplings),
        "MSK_MJ_JOINTS": ints(mj_joints),
        "MSK_COUPLE": ints(couple),
        "MSK_COEF": _c_array(coef) if coef.size else "{0.0}",
        "MSK_COUPLED_SCRATCH": full.size,
    }


def _carried_table(python_fmu: Path) -> bytes | None:
    """The trajectory table a Python Reference FMU carries (``resources/trajectory.csv``), or None."""
    from .reference_fmu import TRAJECTORY_FILE

    with zipfile.ZipFile(python_fmu) as archive:
        member = f"resources/{TRAJECTORY_FILE}"
        return archive.read(member) if member in archive.namelist() else None


def _c_array(values) -> str:
    """A C initialiser of every value of an array, row-major, exactly (hexadecimal floats)."""
    return "{" + ", ".join(_c_double(float(x)) for x in np.asarray(values, dtype=float).ravel()) + "}"


def _central_gains(name: str) -> tuple:
    """The gain classes a central controller FMU declares gains of."""
    from controllers.gain_sets import AdaptiveGains, CFCGains, DSCGains

    return {"CFC": (CFCGains,), "DSC": (DSCGains,), "AdaptiveDSC": (DSCGains, AdaptiveGains)}[name]


def _muscle_meaning(rig, slave, name: str, base: str) -> tuple[str, int, int, str]:
    """Role, a, b and the message label of one muscle-level FMU variable (see ``fmus/native/muscle_fmu.h``)."""
    from .tables import MUSCLE_RIG

    index = _indices(name)
    if base == "muscle":
        return "MSK_ROLE_MUSCLE", 0, 0, base
    if base in MUSCLE_RIG:
        i = index[0] - 1 if index else -1
        return "MSK_ROLE_DRIVE", MUSCLE_RIG.index(base), i, base if i < 0 else f"{base} of {rig.muscle_names[i]}"
    if base in slave.gain_names:
        return "MSK_ROLE_GAIN", list(slave.gain_names).index(base), 0, base
    if base == "v":
        return "MSK_ROLE_VOLTAGE", 0, index[0] - 1 if index else 0, name
    if base in slave.input_names or base == "theta_dot":  # the PI law's theta_dot input is declared, unused
        return "MSK_ROLE_SIGNAL", list(slave.input_names).index(base) if base in slave.input_names else -1, index[0] - 1 if index else 0, name
    raise ValueError(f"the native {slave.__name__} FMU does not know the variable {name!r}: add it to fmus/native.py and muscle_model.c")


def _profile_ranges() -> dict:
    """The Reference's profile parameters: their allowed ranges and units."""
    from controllers.profile import AMPLITUDE_RANGE, AXIS_RANGE, DURATION_RANGE

    return {"axis_deg": (AXIS_RANGE, "deg"), "amplitude_deg": (AMPLITUDE_RANGE, "deg"), "duration": (DURATION_RANGE, "s")}


def _allowed(base: str, gains=(), own=None):
    """The range a parameter is checked against and its unit, or None (``gains``: the FMU's gain classes;
    ``own``: ranges of the FMU's own parameters, by name)."""
    from plant import RigParameters
    from plant.parameters import NON_NEGATIVE, Range

    if own and base in own:
        return own[base]
    for info in [g.field_info() for g in gains] + [RigParameters.field_info()]:
        if "range" in info.get(base, {}):  # the rig's scalars (muscle and friction fields, m, g, l_dot_eps), the gains
            return info[base]["range"], info[base]["unit"]
    if base.startswith("noise_") and base != "noise_seed":
        return NON_NEGATIVE, ""
    if base == "fail_time":
        return Range(0.0), "s"
    return None


def layout_header(rig, slave, table, token: str, defines: dict[str, object], declarations: Sequence[str] = ()) -> str:
    """The FMU's ``*_layout.h``: its sizes (``defines``), constant arrays (``declarations``), GUID or
    instantiation token and the meaning of every value reference."""
    kind = _kind(slave.__name__)
    meaning = {"plant": _plant_meaning, "central": _central_meaning, "muscle": _muscle_meaning, "reference": _reference_meaning}[kind]
    gains = _central_gains(slave.__name__) if kind == "central" else (slave.gain_class,) if kind == "muscle" else ()
    own = _profile_ranges() if kind == "reference" else None
    rows = []
    for var in table:
        role, a, b, label = meaning(rig, slave, var.name, var.base)
        allowed = _allowed(var.base, gains, own) if var.causality == "parameter" else None
        if allowed is None:
            check = '0, 0.0, 0.0, 1, 1, ""'
        else:
            r, unit = allowed
            text = r.describe() + (f" {unit}" if unit and unit != "1" else "")
            check = f"1, {_c_double(r.low)}, {_c_double(r.high)}, {int(r.low_closed)}, {int(r.high_closed)}, {_c_string(text)}"
        causality = {"parameter": "MSK_PARAMETER", "input": "MSK_INPUT", "output": "MSK_OUTPUT"}[var.causality]
        rows.append(f"    {{{_c_string(var.name)}, {_c_string(label)}, {causality}, {int(var.tunable)}, {role}, {a}, {b}, {int(var.integer)}, {_c_double(var.start)}, {check}}},")
    guard = f"{kind.upper()}_LAYOUT_H"
    return "\n".join(
        [
            f"/* Generated by fmus/native.py for {slave.__name__} on the rig '{rig.name}' (sha256 {rig.digest}): do not edit. */",
            f"#ifndef {guard}",
            f"#define {guard}",
            f'#include "{kind}_fmu.h"',
            "#include <math.h>",
            f"#define MSK_TOKEN {_c_string(token)}",
            *(f"#define {k} {v}" for k, v in defines.items()),
            *declarations,
            f"#define MSK_NVARS {len(table)}",
            "static const msk_variable MSK_VARIABLES[MSK_NVARS] = {",
            *rows,
            "};",
            "#endif",
            "",
        ]
    )


def _kind(name: str) -> str:
    """Which wrapper a native FMU has: ``"plant"``, ``"reference"``, ``"central"`` or ``"muscle"``."""
    return "plant" if name == "Plant" else "reference" if name == "Reference" else "central" if name in CENTRAL_FMUS else "muscle"


def _networks_initializer() -> str:
    """The adaptive law's networks as a C initialiser: joint centres, joint widths, tendon centres, tendon widths (padded)."""
    from controllers.adaptive import joint_friction_network, tendon_friction_network

    joint, tendon = joint_friction_network(), tendon_friction_network()
    rows = (joint.centres, joint.widths, tendon.centres, tendon.widths)
    return "{" + ", ".join("{" + ", ".join(_c_double(float(x)) for x in row) + "}" for row in rows) + "}"


def _mujoco_licences() -> list[Path]:
    """MuJoCo's licence files, as its installed distribution carries them (``mujoco-core``'s, else ``mujoco``'s)."""
    from importlib.metadata import PackageNotFoundError, distribution

    for name in ("mujoco-core", "mujoco"):
        try:
            files = distribution(name).files or []
        except PackageNotFoundError:
            continue
        found = [Path(str(f.locate())) for f in files if Path(str(f)).name.upper().startswith("LICENSE")]
        if found:
            return sorted(found)
    raise ImportError("no licence file found in the installed MuJoCo's distribution: a native FMU that carries MuJoCo carries its licence")


def _fmi_headers(fmi_version: int) -> list[Path]:
    """The FMI headers of ``fmi_version`` (FMPy's copies)."""
    import fmpy

    return sorted((Path(fmpy.__file__).parent / "c-code").glob(f"fmi{fmi_version}*.h"))


def _native_root(python_fmu: Path, guid: str, sources: list[str]) -> ET.Element:
    """The Python FMU's model description, made the native one's (FMI 2.0)."""
    with zipfile.ZipFile(python_fmu) as archive:
        root = ET.fromstring(archive.read("modelDescription.xml"))
    root.set("guid", guid)
    root.set("generationTool", "msk-cosim (native C, fmus/native)")
    root.set("description", root.get("description", "") + ", native C binary")
    cs = child(root, "CoSimulation")
    for key in list(cs.attrib):
        if key != "modelIdentifier":
            del cs.attrib[key]
    for key, value in (
        ("needsExecutionTool", "false"),
        ("canHandleVariableCommunicationStepSize", "true"),
        ("canBeInstantiatedOnlyOncePerProcess", "false"),
        ("canNotUseMemoryManagementFunctions", "true"),
        ("canGetAndSetFMUstate", "true"),
        ("canSerializeFMUstate", "true"),
    ):
        cs.set(key, value)
    for element in list(cs):
        cs.remove(element)
    files = ET.SubElement(cs, "SourceFiles")
    for name in sources:
        ET.SubElement(files, "File", name=name)
    return root


def _pretty(root: ET.Element) -> bytes:
    """An XML document, indented by two spaces."""
    for element in root.iter():
        element.text = element.text.strip() or None if element.text else None
        element.tail = None
    return minidom.parseString(ET.tostring(root, encoding="UTF-8")).toprettyxml(indent="  ", encoding="UTF-8")


def _model_description(python_fmu: Path, guid: str, sources: list[str]) -> bytes:
    """The Python FMU's model description, made the native one's."""
    return _pretty(_native_root(python_fmu, guid, sources))


def _model_description_fmi3(python_fmu: Path, token: str) -> bytes:
    """The FMI 3.0 model description of the native FMU whose FMI 2.0 one :func:`_model_description` writes:
    the same variables, scalars (Real as Float64, Integer as Int32) with their names, value references,
    causalities, variabilities, initial and start values and units, then the independent variable
    :data:`TIME`; the ModelStructure's outputs and initial unknowns by value reference; the rig in
    ``Annotations``."""
    from .build import TOOL, UNITS

    old = _native_root(python_fmu, token, [])
    header = {k: v for k, v in old.attrib.items() if k in _FMI3_HEADER}
    root = ET.Element("fmiModelDescription", {"fmiVersion": "3.0", **header, "instantiationToken": token})
    ET.SubElement(root, "CoSimulation", {"modelIdentifier": child(old, "CoSimulation").attrib["modelIdentifier"], **_FMI3_CAPABILITIES})
    if old.find("TypeDefinitions") is not None:
        raise ValueError("the native FMI 3.0 model description does not translate TypeDefinitions: add them to fmus/native.py")
    units = old.find("UnitDefinitions")
    if units is None:
        units = ET.Element("UnitDefinitions")
    if units.find("Unit[@name='s']") is None:  # the unit of time
        ET.SubElement(ET.SubElement(units, "Unit", name="s"), "BaseUnit", {k: str(int(v)) for k, v in UNITS["s"].items()})
    root.append(units)
    for name in ("LogCategories", "DefaultExperiment"):
        if old.find(name) is not None:
            root.append(child(old, name))
    scalars = old.findall("ModelVariables/ScalarVariable")
    variables = ET.SubElement(root, "ModelVariables")
    for scalar in scalars:
        (value,) = list(scalar)
        if value.tag not in _FMI3_TYPES or "derivative" in value.attrib or scalar.get("name") == TIME:
            raise ValueError(f"the native FMI 3.0 model description has no place for the {value.tag} {scalar.get('name')!r}: add it to fmus/native.py")
        ET.SubElement(variables, _FMI3_TYPES[value.tag], {**scalar.attrib, **value.attrib})
    ET.SubElement(variables, "Float64", name=TIME, valueReference=str(len(scalars)), causality="independent", variability="continuous", unit="s", description="simulation time")
    structure = ET.SubElement(root, "ModelStructure")

    def reference(index: str) -> str:  # FMI 2.0 names a variable by its index (from 1), FMI 3.0 by its value reference
        return scalars[int(index) - 1].attrib["valueReference"]

    for fmi2, fmi3 in (("Outputs", "Output"), ("InitialUnknowns", "InitialUnknown")):
        for unknown in old.findall(f"ModelStructure/{fmi2}/Unknown"):
            attributes = {"valueReference": reference(unknown.attrib["index"])}
            if "dependencies" in unknown.attrib:
                attributes["dependencies"] = " ".join(reference(i) for i in unknown.attrib["dependencies"].split())
            if "dependenciesKind" in unknown.attrib:
                attributes["dependenciesKind"] = unknown.attrib["dependenciesKind"]
            ET.SubElement(structure, fmi3, attributes)
    tool = old.find(f"VendorAnnotations/Tool[@name='{TOOL}']")
    if tool is not None:
        ET.SubElement(ET.SubElement(root, "Annotations"), "Annotation", type=TOOL).extend(list(tool))
    return _pretty(root)


def _compile(name: str, compiled: list[Path], sources: Path, binaries: Path, platform, with_model: bool) -> list[str]:
    """The binary of ``name`` for ``platform`` compiled from ``compiled`` into ``binaries`` (with the kernel's
    flags, the FMI functions its only exports), beside it MuJoCo's library for that platform when the model
    loads one (found through ``$ORIGIN``, ``@loader_path`` or, on Windows, the binary's folder); the command."""
    from plant.toolchain import bundled_path, compile_shared, mujoco_library

    binaries.mkdir(parents=True)
    libraries = []
    if with_model:
        library = mujoco_library(platform)
        bundled = binaries / bundled_path(platform, library)
        bundled.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(library, bundled)
        libraries = [bundled]
    rpath = "@loader_path" if platform.system == "darwin" else "$ORIGIN"
    return compile_shared(compiled, binaries / f"{name}{platform.suffix}", [sources], libraries, rpath, extra=["-fvisibility=hidden"], platform=platform)


def _readable(argument: str, sources: Path, fmu: Path) -> str:
    """An argument of a build command as ``sources/BUILD.txt`` gives it: relative to ``sources/``, zig as ``python -m ziglang``."""
    import sys

    return "python" if argument == sys.executable else str(argument).replace(str(sources) + "/", "").replace(str(fmu) + "/", "../")


def _build_description(name: str, sources: list[str], platforms, with_model: bool) -> bytes:
    """``sources/buildDescription.xml`` (FMI 3.0): for each of ``platforms`` the C sources of ``name``, built
    with the kernel's flags, and the libraries it links."""
    import mujoco as mj

    from plant.toolchain import cflags

    root = ET.Element("fmiBuildDescription", fmiVersion="3.0")
    for platform in platforms:
        configuration = ET.SubElement(root, "BuildConfiguration", modelIdentifier=name, platform=platform.name)
        files = ET.SubElement(configuration, "SourceFileSet", language="C99", compilerOptions=" ".join(cflags(platform)))
        for source in sources:
            ET.SubElement(files, "SourceFile", name=source)
        ET.SubElement(files, "IncludeDirectory", name=".")
        if with_model:
            ET.SubElement(configuration, "Library", name="mujoco", version=mj.__version__, description=f"MuJoCo's shared library, in binaries/{platform.name}")
        if platform.system != "windows":
            ET.SubElement(configuration, "Library", name="m", external="true", description="the C mathematics library")
    return _pretty(root)


def build_native(out: Path, rig="paper", names=tuple(NATIVE_FMUS), python_fmus: Path | None = None, trajectory=None, fmi_version: int = 2, platforms: str | Sequence[str] | None = None) -> list[Path]:
    """Build the native FMUs ``names`` (default: all of :data:`NATIVE_FMUS`) for ``rig`` (a rig, its
    name or an MJCF path) into ``out/<name>.fmu``, FMI 2.0 or (``fmi_version=3``) FMI 3.0 Co-Simulation
    FMUs from the same C sources (the model layer under ``msk_fmi2.c`` or ``msk_fmi3.c``), each with a
    binary for every one of ``platforms`` (:func:`plant.toolchain.parse_platforms`: None, this machine's;
    ``"all"``; or FMI 3.0 platform tuples).

    Each takes its Python twin's model description: from ``python_fmus`` (a folder of the Python
    FMUs built for this rig from these sources, as :func:`cosim.fmucache.project_fmu_dir` holds
    them), else from a Python FMU built for the purpose (the Reference with ``trajectory``, a CSV
    table, when given: the native Reference then follows the table's fitted polynomials).

    Raises :class:`plant.compiled.KernelError` when there is no C compiler, it fails, or MuJoCo's library
    for a platform cannot be fetched.
    """
    from plant import load_rig
    from plant.toolchain import parse_platforms

    if fmi_version not in (2, 3):
        raise ValueError(f"fmi_version must be 2 or 3, got {fmi_version!r}")
    chosen = parse_platforms(platforms, fmi_version)
    rig = load_rig(rig)
    unknown = [n for n in names if n not in NATIVE_FMUS]
    if unknown:
        raise ValueError(f"no native build of {', '.join(unknown)}; native FMUs: {', '.join(NATIVE_FMUS)}")
    return [_build_one(name, Path(out), rig, python_fmus, trajectory, fmi_version, chosen) for name in names]


def _build_one(name: str, out: Path, rig, python_fmus: Path | None, trajectory, fmi_version: int, platforms) -> Path:
    import mujoco

    from controllers.adaptive import joint_friction_network, tendon_friction_network
    from controllers.compiled import CENTRAL_SOURCES, MUSCLE_SOURCES, TRAJECTORY_SOURCES
    from plant.compiled import NATIVE_SOURCES as KERNEL_SOURCES
    from plant.compiled import mujoco_include
    from plant.mjskeleton import DH_STEP

    from . import FMUS
    from .build import build_fmu, load_slave_class
    from .reference_fmu import TRAJECTORY_FILE
    from .resources import RIG_FILE, write_rig
    from .sources import source_hash

    out.mkdir(parents=True, exist_ok=True)
    slave = load_slave_class(Path(__file__).with_name(FMUS[name]), name)
    kind = _kind(name)
    plant, with_model = kind == "plant", kind in ("plant", "central")
    table = slave.variables(rig)
    if plant:
        defines = {"MSK_RIG_MODEL": _c_string(RIG_MODEL), "MSK_NQ": rig.nq, "MSK_NV": rig.nv, "MSK_NM": rig.n_muscles, **_skeleton_defines(rig)}
        own = [*sorted(KERNEL_SOURCES.glob("*.[ch]")), *(NATIVE_SOURCES / f for f in ("plant_model.c", "plant_fmu.h", "rig_fmu.c", "rig_fmu.h", "msk_sensors.c", "msk_sensors.h", "npy_normal.c"))]
    elif kind == "reference":
        defines = {}  # from the Python twin (the table it carries), below
        own = [*TRAJECTORY_SOURCES, *(NATIVE_SOURCES / f for f in ("reference_model.c", "reference_fmu.h"))]
    elif kind == "central":
        defines = {
            "MSK_LAW": NATIVE_FMUS[name],
            "MSK_RIG_MODEL": _c_string(RIG_MODEL),
            "MSK_NQ": rig.nq,
            "MSK_NV": rig.nv,
            "MSK_NM": rig.n_muscles,
            **_skeleton_defines(rig),
            "MSK_NJF": joint_friction_network().size,
            "MSK_NMF": tendon_friction_network().size,
            "MSK_NETWORKS": _networks_initializer() if name == "AdaptiveDSC" else "{{0.0}, {0.0}, {0.0}, {0.0}}",
            "MSK_STEP": repr(slave.default_experiment.step_size),
            "MSK_DH_STEP": repr(DH_STEP),
        }
        own = [*sorted(KERNEL_SOURCES.glob("*.[ch]")), *CENTRAL_SOURCES, *(NATIVE_SOURCES / f for f in ("central_model.c", "central_fmu.h", "rig_fmu.c", "rig_fmu.h"))]
    else:
        defines = {
            "MSK_LAW": NATIVE_FMUS[name],
            "MSK_PER_MUSCLE": int(slave.per_muscle),
            "MSK_RIG_MUSCLES": rig.n_muscles,
            "MSK_SLOTS": 1 if slave.per_muscle else rig.n_muscles,
            "MSK_STEP": repr(slave.default_experiment.step_size),
        }
        own = [*MUSCLE_SOURCES, *(NATIVE_SOURCES / f for f in ("muscle_model.c", "muscle_fmu.h"))]
    c_files = [*own, *(NATIVE_SOURCES / f for f in ("msk_fmu.c", "msk_fmu.h", f"msk_fmi{fmi_version}.c")), *_fmi_headers(fmi_version)]
    with tempfile.TemporaryDirectory(prefix="msk-native-") as tmp:
        staging = Path(tmp)
        python_fmu = python_fmus / f"{name}.fmu" if python_fmus is not None else build_fmu(name, staging / "python", rig, trajectory)
        fmu = staging / "fmu"
        sources = fmu / "sources"
        sources.mkdir(parents=True)
        for path in c_files:
            shutil.copy2(path, sources / path.name)
        table_text = _carried_table(python_fmu) if kind == "reference" else None
        carried = f":{hashlib.sha256(table_text).hexdigest()[:12]}" if table_text is not None else ""  # a table's Reference has a GUID of its own
        version = "" if fmi_version == 2 else ", FMI 3.0"  # an FMI 3.0 build's instantiation token is its own
        token = "{" + str(uuid.uuid5(uuid.NAMESPACE_URL, f"msk-cosim:{name} (native{version}):{rig.digest}:{source_hash()}{carried}")) + "}"
        declarations: list[str] = []
        if kind == "reference":
            defines, declarations = _reference_trajectory(rig, table_text)
            if table_text is not None:  # the master checks a loop's table from the Reference's resources
                (fmu / "resources").mkdir(parents=True, exist_ok=True)
                (fmu / "resources" / TRAJECTORY_FILE).write_bytes(table_text)
            write_rig(fmu / "resources" / RIG_FILE, rig)  # the rig it was built for, as its Python twin carries it
        (sources / f"{kind}_layout.h").write_text(layout_header(rig, slave, table, token, defines, declarations))
        if with_model:
            (sources / "mujoco").mkdir()
            for header in (mujoco_include() / "mujoco").glob("*.h"):
                shutil.copy2(header, sources / "mujoco" / header.name)
            licences = fmu / "documentation" / "licenses" / "mujoco"  # the library it redistributes, under Apache-2.0
            licences.mkdir(parents=True)
            for licence in _mujoco_licences():
                shutil.copy2(licence, licences / licence.name)
            resources = fmu / "resources" / RIG_FILE
            write_rig(resources, rig)
            mujoco.mj_saveModel(rig.model, str(resources / "model.mjb"), None)
        compiled = [sources / p.name for p in c_files if p.suffix == ".c"]
        with ThreadPoolExecutor(max_workers=min(len(platforms), os.cpu_count() or 1)) as pool:  # one compiler process per platform at a time
            commands = list(pool.map(lambda platform: _compile(name, compiled, sources, fmu / "binaries" / platform.folder(fmi_version), platform, with_model), platforms))
        (sources / "BUILD.txt").write_text(
            "Rebuild a binary from this folder, sources/ (a C99 compiler"
            + ("; MuJoCo's shared library of the same version where the command links it, found there at run time" if with_model else "")
            + "), for the platform it names:\n\n"
            + "".join(f"{platform.name}: " + " ".join(_readable(a, sources, fmu) for a in command) + "\n" for platform, command in zip(platforms, commands))
        )
        listed = sorted(p.name for p in compiled)
        if fmi_version == 2:
            (fmu / "modelDescription.xml").write_bytes(_model_description(python_fmu, token, listed))
        else:
            (fmu / "modelDescription.xml").write_bytes(_model_description_fmi3(python_fmu, token))
            (sources / "buildDescription.xml").write_bytes(_build_description(name, listed, platforms, with_model))
        target = out / f"{name}.fmu"
        with zipfile.ZipFile(target, "w", zipfile.ZIP_DEFLATED) as archive:
            for path in sorted(fmu.rglob("*")):
                if path.is_file():
                    archive.write(path, path.relative_to(fmu).as_posix())
    return target

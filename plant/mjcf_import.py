"""Import a published MuJoCo model as a rig: read with ``mujoco.MjSpec``, translate, write one self-contained file.

:func:`import_mjcf` reads any MJCF file with MuJoCo's model-editing API (includes, defaults and
``childclass`` resolved by MuJoCo), and writes a rig that :func:`plant.load_rig` loads, with a
report of every element and what became of it (docs/rigs.md, "Bring a published model"):

- **translated**: joint ``damping`` -> the joint's viscous friction ``msk:mu_v``; ``frictionloss``
  -> its Coulomb and stiction torques ``msk:tau_c``, ``msk:tau_s`` (0 where the file has none: the
  file's joints are frictionless); ``armature`` kept (MuJoCo's mass matrix has it, so the plant and
  the controllers' models agree); joint ``range`` kept as the workspace (no limit forces);
- **replaced**: each actuator on a spatial tendon (``muscle``, ``motor``, ``general``): the tendon
  becomes one of this project's muscles (motor, gearhead, spindle, series spring), the file's force
  law is dropped. Where a file has actuators, its unactuated spatial tendons are left out (they
  carry no force in the published model either); a file without actuators keeps every tendon;
- **dropped**: tendon ranges, contacts (geoms' ``contype``/``conaffinity``, pairs, excludes),
  planes, lights, cameras, textures and materials, sensors, keyframes other than ``home``;
- **refused**, with the element and the reason: free joints (a part, ``--joints``, welds a free
  root), slide joints that no joint equality couples to another joint, joint springs, equality
  constraints other than joint couplings, actuators on joints or fixed tendons, fixed tendons,
  tendon springs, dampers and friction, gravity compensation, flexes and plugins;
- **the drive must be able to do the work** (``cosim import-rig``, :func:`cosim.rig_import.import_rig`,
  which knows the controllers' trajectories): the default trajectory is checked with the statics QP
  within the drives' limits; a home pose the drives cannot hold is refused naming the muscles and
  the parameters to change, a default motion they cannot follow is shrunk and said so;
- **assets carried**: meshes (height fields, skins) are copied beside the rig into
  ``<RIG>_assets/`` with relative paths, so the rig's folder is self-contained.

Nothing is written when the import is refused.
"""

from __future__ import annotations

import os
import shutil
import tempfile
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .mjcf_part import chain_root, joint_couplings, keep_part, use_key
from .names import name_unnamed
from .parameters import RigParameters
from .rig import RigFileError

__all__ = ["ImportReport", "import_mjcf"]


@dataclass
class ImportReport:
    """What :func:`import_mjcf` did, element by element.

    Attributes
    ----------
    source, destination : Path
    name : str
        The rig's name.
    translated, replaced, dropped, kept : list of str
        One line per element (or group of alike elements) and what became of it.
    part : list of str
        A part of the model (``--joints``, ``--pose``, ``--muscles``): the joints kept and welded, the muscles dropped.
    drive : list of str
        The drive check: holding forces at home and along the default trajectory against the limits.
    trajectory : str
        The default trajectory (fitted to the workspace, shrunk where infeasible).
    assets : list of str
        The files copied beside the rig (relative paths).
    """

    source: Path
    destination: Path
    name: str = ""
    translated: list[str] = field(default_factory=list)
    replaced: list[str] = field(default_factory=list)
    dropped: list[str] = field(default_factory=list)
    kept: list[str] = field(default_factory=list)
    drive: list[str] = field(default_factory=list)
    part: list[str] = field(default_factory=list)
    trajectory: str = ""
    assets: list[str] = field(default_factory=list)

    def to_markdown(self) -> str:
        """The report as a Markdown page (written beside the rig as ``RIG.import.md``)."""
        lines = [f"# Import of `{self.source.name}` as rig `{self.name}`", "", f"Source: `{self.source}`  ", f"Rig: `{self.destination.name}`", ""]
        for title, items in (
            ("Translated", self.translated),
            ("Replaced", self.replaced),
            ("Dropped", self.dropped),
            ("Kept", self.kept),
            ("Assets carried", self.assets),
            ("Part of the model", self.part),
            ("Drive check", self.drive),
        ):
            lines += [f"## {title}", ""] + ([f"- {item}" for item in items] or ["- nothing"]) + [""]
        lines += ["## Default trajectory", "", self.trajectory, "", "The plant computes no contact and no joint-limit forces: the ranges bound the trajectories, they do not act on the skeleton.", ""]
        return "\n".join(lines)

    def __str__(self) -> str:
        return self.to_markdown()


def _enum(value) -> str:
    return str(value).split(".")[-1].split("_", 1)[-1].lower()


def _refuse(source: Path, message: str) -> RigFileError:
    return RigFileError(f"{source}: {message}")


def _scalar(values) -> float:
    return float(np.ravel(values)[0])


def import_mjcf(
    source: str | Path,
    destination: str | Path,
    check=None,
    joints: Sequence[str] | None = None,
    pose: Mapping[str, float] | None = None,
    muscles: Sequence[str] | None = None,
    parameters: Mapping[str, float] | None = None,
    key: str | None = None,
) -> ImportReport:
    """Read the MJCF file ``source`` and write it as a rig to ``destination`` (``.xml``), with its report.

    Writes ``destination``, its assets in ``<stem>_assets/`` beside it, and ``<stem>.import.md``.
    ``joints`` keeps those joints and welds the others (a free root too) at ``pose`` (deg per hinge; default
    the model's home, or the keyframe ``key``: its name or its index), keeping the muscles that cross a kept joint on its workspace, or the ``muscles`` named
    (:mod:`plant.mjcf_part`). ``parameters`` (``{"msk:V_max": 48.0, "msk:K:flexor": 8000.0}``) set the
    rig's ``msk:`` parameters, for every muscle or joint or for the one named, over the file's and the
    translation's, before the checks. ``check(rig, report)``, when given, looks at the translated rig before anything is written and
    raises ``ValueError`` (the reason) to refuse it, or adds to the report (``cosim import-rig`` checks
    the drives along the default trajectory: :func:`cosim.rig_import.import_rig`).

    Raises
    ------
    RigFileError
        For a file MuJoCo cannot read, or an element the plant cannot model (named, with the reason),
        or a rig ``check`` refuses; nothing is written then.
    """
    import mujoco

    source, destination = Path(source), Path(destination)
    if not source.is_file():
        raise RigFileError(f"{source}: no such MJCF file")
    if destination.suffix != ".xml":
        raise RigFileError(f"--out {destination}: a rig file ends in .xml")
    if destination.resolve() == source.resolve():
        raise RigFileError(f"--out {destination}: would overwrite the source; give another file")
    try:
        spec = mujoco.MjSpec.from_file(str(source))
    except ValueError as error:
        raise _refuse(source, f"not a valid MJCF model: {' '.join(str(error).split())}") from None
    report = ImportReport(source, destination)
    _check_asset_files(spec, source)
    _refuse_unmodelled(spec, source, joints)
    spatial = _spatial_tendons(spec)
    actuated = _replace_actuators(spec, report, source, spatial)
    held = None
    if key is not None:  # before the keyframes other than home are dropped
        if joints is None:
            raise _refuse(source, f"--key {key}: a keyframe places the joints --joints welds; give --joints too")
        try:
            held = use_key(spec, key)
        except ValueError as error:
            raise _refuse(source, str(error)) from None
    _drop(spec, report)
    numerics = _fold_coupled_friction(spec, _translate_joints(spec, report, source), report)
    _tendons(spec, report, source, actuated, spatial)
    report.translated += name_unnamed(spec)  # the rig addresses every element it keeps by name
    if joints is not None or pose or muscles is not None:
        try:
            report.part, dropped, welded = keep_part(spec, joints, pose, muscles)
        except ValueError as error:
            raise _refuse(source, str(error)) from None
        report.part[:0] = [held] if held else []
        gone = {*dropped, *welded}

        def of_gone(name: str) -> bool:  # a parameter of one element that is no more: msk:PARAM:NAME
            return name.count(":") == 2 and name.rsplit(":", 1)[-1] in gone

        numerics = [(name, value) for name, value in numerics if not of_gone(name)]
        for numeric in [n for n in spec.numerics if of_gone(n.name)]:
            spec.delete(numeric)
    for name, value in (parameters or {}).items():  # the user's, over the file's and the translation's
        if not name.startswith("msk:"):
            raise _refuse(source, f"--set {name}={value:g}: a rig parameter is msk:PARAM or msk:PARAM:ELEMENT (a muscle or a joint)")
        numerics = [(n, v) for n, v in numerics if n != name]
        for numeric in [n for n in spec.numerics if n.name == name]:
            spec.delete(numeric)
        numerics.append((name, float(value)))
        report.translated.append(f"`{name}` = {value:g} (--set)")
    for name, value in numerics:
        numeric = spec.add_numeric()
        numeric.name, numeric.size, numeric.data = name, 1, [value]
    spec.comment = f" Rig imported by msk-cosim (cosim import-rig) from {source.name}; see {destination.stem}.import.md. The source's license applies. "
    try:
        edited = spec.compile()
    except ValueError as error:
        raise _refuse(source, f"MuJoCo cannot compile the model: {' '.join(str(error).split())}") from None
    assets = _assets(spec, source, destination, report)
    with tempfile.TemporaryDirectory(prefix="msk-import-") as tmp:
        staged = Path(tmp) / destination.name
        for relative, origin in assets.items():
            (staged.parent / relative).parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(origin, staged.parent / relative)
        spec.modelfiledir = tmp  # MuJoCo's writer reads the meshes, now at their new place
        staged.write_text(spec.to_xml())
        rig = _load_written(staged, edited, source)
        report.name = rig.name
        if check is not None:
            try:
                check(rig, report)
            except ValueError as error:
                raise _refuse(source, str(error)) from None
        destination.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(staged, destination)
        for relative in assets:
            target = destination.parent / relative
            target.parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(staged.parent / relative, target)
    destination.with_suffix(".import.md").write_text(report.to_markdown())
    return report


def _refuse_unmodelled(spec, source: Path, joints: Sequence[str] | None) -> None:
    import mujoco

    coupled = set(joint_couplings(spec))
    for joint in spec.joints:
        kind = _enum(joint.type)
        label = joint.name or "(unnamed)"
        if kind == "free" and (joints is None or joint.name in joints):
            raise _refuse(
                source,
                f"joint '{label}' is a free joint; a rig is held in the world: --joints J1,J2,... keeps a part and welds the free root"
                " at the model's home pose (or at a keyframe, --key)" + (" (a free joint cannot be kept)" if joints is not None else ""),
            )
        if kind == "slide" and joint.name not in coupled:
            raise _refuse(source, f"joint '{label}' is a slide joint that follows no other joint; a rig's joints are ball and hinge joints, and slide joints that a joint equality couples to one")
        if np.any(np.asarray(joint.stiffness) != 0.0):
            raise _refuse(source, f"joint '{joint.name}' has a spring (stiffness = {_scalar(joint.stiffness):g}); the plant has no passive joint springs")
    for k, equality in enumerate(spec.equalities):
        if equality.type != mujoco.mjtEq.mjEQ_JOINT:
            raise _refuse(
                source,
                f"equality constraint '{equality.name or f'#{k + 1}'}' is a {_enum(equality.type)} constraint; the plant computes no constraint forces (joint couplings, <equality><joint>, are kept)",
            )
    if spec.flexes:
        raise _refuse(source, f"flex '{spec.flexes[0].name or '#1'}' found; the plant models rigid bodies only")
    if spec.plugins:
        raise _refuse(source, "the model uses an engine plugin; the plant does not run MuJoCo plugins")
    for body in spec.bodies:
        if body.gravcomp != 0.0:
            raise _refuse(source, f"body '{body.name}' has gravity compensation (gravcomp = {body.gravcomp:g}); the plant applies full gravity")
    for tendon in spec.tendons:
        for attribute in ("stiffness", "damping", "frictionloss", "armature"):
            if np.any(np.asarray(getattr(tendon, attribute)) != 0.0):
                raise _refuse(
                    source, f"tendon '{tendon.name}' has {attribute} = {_scalar(getattr(tendon, attribute)):g}; the plant models the muscle's spring and tendon friction itself (msk:K, msk:mu_c)"
                )


def _replace_actuators(spec, report: ImportReport, source: Path, spatial: set[str]) -> set[str]:
    """Every actuator on a tendon is dropped, its tendon becoming a muscle; the names of those tendons."""
    import mujoco

    actuated: set[str] = set()
    for actuator in list(spec.actuators):
        name = actuator.name or "(unnamed)"
        if actuator.trntype != mujoco.mjtTrn.mjTRN_TENDON:
            raise _refuse(source, f"actuator '{name}' acts on the {_enum(actuator.trntype)} '{actuator.target}'; only actuators on spatial tendons become muscles, so the plant cannot drive it")
        if actuator.target not in spatial:
            raise _refuse(source, f"actuator '{name}' acts on the fixed tendon '{actuator.target}'; muscles are spatial tendons")
        law = _force_law(actuator)
        report.replaced.append(
            f"actuator `{name}` ({law}) on tendon `{actuator.target}`: the tendon is a muscle of this project's drive (motor, gearhead, spindle, series spring); the file's force law is dropped"
        )
        actuated.add(actuator.target)
        spec.delete(actuator)
    return actuated


def _force_law(actuator) -> str:
    gain, bias, dynamics = _enum(actuator.gaintype), _enum(actuator.biastype), _enum(actuator.dyntype)
    if gain == "muscle":
        peak = actuator.gainprm[2]
        return "MuJoCo muscle, " + (f"peak force {peak:g} N" if peak > 0 else f"peak force from scale {actuator.gainprm[3]:g}")
    return f"{gain} gain, {bias} bias, {dynamics} dynamics, gear {actuator.gear[0]:g}"


def _spatial_tendons(spec) -> set[str]:
    """Names of the spatial tendons (those whose path has sites), from a compiled copy without actuators."""
    copy = spec.copy()
    for actuator in list(copy.actuators):
        copy.delete(actuator)
    for key in list(copy.keys):
        copy.delete(key)
    model = copy.compile()
    return {model.tendon(t).name for t in range(model.ntendon) if model.wrap_type[model.tendon_adr[t]] != 1}


def _drop(spec, report: ImportReport) -> None:
    import mujoco

    planes = [g for g in spec.geoms if g.type == mujoco.mjtGeom.mjGEOM_PLANE]
    for kind, items in (
        ("plane", planes),
        ("light", list(spec.lights)),
        ("camera", list(spec.cameras)),
        ("sensor", list(spec.sensors)),
        ("contact pair", list(spec.pairs)),
        ("contact exclude", list(spec.excludes)),
    ):
        if items:
            names = ", ".join(f"`{i.name}`" for i in items if i.name)
            report.dropped.append(f"{len(items)} {kind}{'s' if len(items) > 1 else ''}{f' ({names})' if names else ''}: not part of the plant")
            for item in items:
                spec.delete(item)
    keys = [k for k in spec.keys if k.name != "home"]
    if keys:
        report.dropped.append(f"{len(keys)} keyframe(s) other than `home` ({', '.join(f'`{k.name}`' for k in keys if k.name) or 'unnamed'}): the rig starts at `home` or `qpos0`")
        for key in keys:
            spec.delete(key)
    textures, materials = list(spec.textures), list(spec.materials)
    if textures or materials:
        report.dropped.append(f"{len(textures)} texture(s) and {len(materials)} material(s): appearance only")
        for element in list(spec.geoms) + list(spec.sites) + list(spec.tendons) + list(spec.skins):
            element.material = ""
        for default in _defaults(spec):
            default.geom.material = default.site.material = default.tendon.material = ""
        for item in materials + textures:
            spec.delete(item)
    touching = [g for g in spec.geoms if g.contype or g.conaffinity]
    if touching:
        report.dropped.append(f"contacts of {len(touching)} geom(s) (contype/conaffinity set to 0): the plant computes no contacts")
        for geom in touching:
            geom.contype = geom.conaffinity = 0
    for default in _defaults(spec):
        default.geom.contype = default.geom.conaffinity = 0
    used = {g.meshname for g in spec.geoms if g.type == mujoco.mjtGeom.mjGEOM_MESH}
    unused = [m for m in spec.meshes if m.name not in used]
    if unused:
        report.dropped.append(f"{len(unused)} mesh asset(s) no geom shows ({', '.join(f'`{m.name}`' for m in unused)}): not copied")
        for mesh in unused:
            spec.delete(mesh)
    report.dropped.append("simulation options (time step, solver, integrator): the FMUs' step sizes and the plant's RK4 replace them")


def _translate_joints(spec, report: ImportReport, source: Path) -> list[tuple[str, float]]:
    """Joint damping, frictionloss and armature translated; the ``msk:`` numerics to add."""
    import mujoco

    numerics: list[tuple[str, float]] = []
    frictionless = True
    for joint in spec.joints:
        slide = joint.type == mujoco.mjtJoint.mjJNT_SLIDE  # a coupled translation: a force, folded into its source's torque
        per_rate, force, what = ("N s/m", "N", "forces") if slide else ("N m s/rad", "N m", "torques")
        damping = np.asarray(joint.damping, dtype=float)
        if np.any(damping[1:] != 0.0):
            raise _refuse(source, f"joint '{joint.name}' has nonlinear damping {damping.tolist()}; the plant's viscous friction is linear (msk:mu_v)")
        if damping[0] != 0.0:
            numerics.append((f"msk:mu_v:{joint.name}", float(damping[0])))
            report.translated.append(f"joint `{joint.name}` damping {damping[0]:g} {per_rate} -> viscous friction `msk:mu_v:{joint.name}`")
        joint.damping = np.zeros_like(damping)
        if joint.frictionloss != 0.0:
            frictionless = False
            numerics += [(f"msk:tau_c:{joint.name}", float(joint.frictionloss)), (f"msk:tau_s:{joint.name}", float(joint.frictionloss))]
            report.translated.append(f"joint `{joint.name}` frictionloss {joint.frictionloss:g} {force} -> Coulomb and stiction {what} `msk:tau_c:{joint.name}`, `msk:tau_s:{joint.name}`")
            joint.frictionloss = 0.0
        if joint.armature != 0.0:
            report.kept.append(f"joint `{joint.name}` armature {joint.armature:g} kg m^2: part of the mass matrix of the plant and of the controllers' models")
        if joint.limited != mujoco.mjtLimited.mjLIMITED_FALSE and (joint.range[0] != 0.0 or joint.range[1] != 0.0):
            unit = "deg" if spec.compiler.degree else "rad"
            report.kept.append(f"joint `{joint.name}` range [{joint.range[0]:g}, {joint.range[1]:g}] {unit}: the workspace of the trajectories, not a limit")
    for default in _defaults(spec):  # so that a joint added to the rig later inherits no MuJoCo friction, and angles in radians
        default.joint.damping = np.zeros_like(np.asarray(default.joint.damping, dtype=float))
        default.joint.frictionloss = 0.0
        if spec.compiler.degree:
            default.joint.range = np.radians(np.asarray(default.joint.range, dtype=float))
    numerics = [("msk:tau_s", 0.0), ("msk:tau_c", 0.0)] + sorted(numerics, key=lambda n: n[0].count(":"))
    report.translated.append(
        "joint Coulomb friction: " + ("0 where the file has no frictionloss" if not frictionless else "none in the file, so `msk:tau_s` = `msk:tau_c` = 0 (the `low`/`high` presets add the paper's)")
    )
    return numerics


def _fold_coupled_friction(spec, numerics: list[tuple[str, float]], report: ImportReport) -> list[tuple[str, float]]:
    """A coupled joint's translated friction moved onto the independent joint it follows (docs/rigs.md):
    viscous ``mu`` times the squared slope ``a1^2`` of the coupling at the reference pose, Coulomb and
    stiction ``tau`` times ``|a1|`` (the work it does over the source's motion); a fixed joint's dropped."""
    couplings = joint_couplings(spec)
    if not couplings:
        return numerics
    for joint, (src, coef, equality) in couplings.items():
        report.kept.append(
            f"joint equality `{equality.name or '(unnamed)'}`: `{joint}` = q0 + "
            + (" + ".join(f"{a:g} (s - s0)^{k}" for k, a in enumerate(coef) if a != 0.0) or "0")
            + (f" of `{src}` (s): a coupled joint, reduced coordinates (the pose holds `{src}` only)" if src else ": fixed")
        )

    values = dict(numerics)
    out = [(n, v) for n, v in numerics if n.count(":") != 2 or n.rsplit(":", 1)[1] not in couplings]
    for name, value in numerics:
        field, _, joint = name[4:].partition(":")
        if joint not in couplings:
            continue
        src, slope = chain_root(joint, couplings)
        if src is None:
            report.dropped.append(f"`{name}` = {value:g}: `{joint}` is fixed by its coupling")
            continue
        factor = slope * slope if field == "mu_v" else abs(slope)
        target = f"msk:{field}:{src}"
        values[target] = values.get(target, values.get(f"msk:{field}", float(getattr(RigParameters(), field)))) + factor * value
        out = [(n, v) for n, v in out if n != target] + [(target, values[target])]
        report.translated.append(f"`{name}` = {value:g} of the coupled joint `{joint}` folded into `{target}` (x {factor:.4g}, its slope{'²' if field == 'mu_v' else ''})")
    return out


def _tendons(spec, report: ImportReport, source: Path, actuated: set[str], spatial: set[str]) -> None:
    import mujoco

    for tendon in list(spec.tendons):
        if tendon.name not in spatial:
            raise _refuse(source, f"tendon '{tendon.name}' is a fixed tendon (a sum of joint angles); muscles are spatial tendons")
        if actuated and tendon.name not in actuated:
            report.dropped.append(f"tendon `{tendon.name}`: no actuator acts on it in the file, so it carries no force there and is no muscle here")
            spec.delete(tendon)
            continue
        if tendon.limited != mujoco.mjtLimited.mjLIMITED_FALSE and (tendon.range[0] != 0.0 or tendon.range[1] != 0.0):
            report.dropped.append(f"tendon `{tendon.name}` range [{tendon.range[0]:g}, {tendon.range[1]:g}] m: tendon limits are not modelled")
        tendon.limited = mujoco.mjtLimited.mjLIMITED_FALSE
        tendon.range = [0.0, 0.0]
    if not spec.tendons:
        raise _refuse(source, "no spatial tendons: nothing to become a muscle")
    report.kept.append(f"{len(spec.tendons)} spatial tendon(s) as the muscles, in file order: {', '.join(f'`{t.name}`' for t in spec.tendons)}")


def _asset_elements(spec):
    for kind, elements in (("mesh", spec.meshes), ("hfield", spec.hfields), ("skin", spec.skins)):
        for element in elements:
            if element.file:
                yield kind, element


def _check_asset_files(spec, source: Path) -> None:
    """Refuse a missing mesh (height field, skin) file by name, before MuJoCo's compiler meets it."""
    base = Path(spec.modelfiledir or source.parent)
    for kind, element in _asset_elements(spec):
        origin = base / spec.meshdir / element.file
        if not origin.is_file():
            raise _refuse(source, f"{kind} '{element.name or element.file}': file {origin.resolve()} not found")


def _defaults(spec) -> list:
    """The default classes the model's elements use (and the main one)."""
    out, seen = [spec.default], {spec.default.name}
    for element in list(spec.joints) + list(spec.geoms) + list(spec.sites):
        default = element.classname
        if default is not None and default.name not in seen:
            seen.add(default.name)
            out.append(default)
    return out


def _assets(spec, source: Path, destination: Path, report: ImportReport) -> dict[str, Path]:
    """Mesh (height field, skin) files to copy, by path relative to the destination's folder; the spec points at them."""
    folder = f"{destination.stem}_assets"
    base = Path(spec.modelfiledir or source.parent)
    plan: dict[str, Path] = {}
    taken: set[str] = set()
    for _, element in _asset_elements(spec):
        origin = (base / spec.meshdir / element.file).resolve()
        name = origin.name
        stem = 1
        while name in taken and plan.get(name) != origin:
            stem += 1
            name = f"{origin.stem}_{stem}{origin.suffix}"
        taken.add(name)
        plan[name] = origin
        element.file = name
    spec.meshdir = folder if plan else ""
    report.assets = [f"`{folder}/{name}` (from `{os.path.relpath(origin, source.parent)}`)" for name, origin in plan.items()]
    return {f"{folder}/{name}": origin for name, origin in plan.items()}


def _load_written(path: Path, edited, source: Path):
    """Load the written rig and check that it is the edited model (MuJoCo's writer, read back)."""
    from .rig import load_rig

    try:
        rig = load_rig(path, check_home=False)
    except RigFileError as error:
        raise _refuse(source, f"the translated rig does not load: {str(error).split(': ', 1)[-1]}") from None
    model = rig.scene
    for name in ("jnt_range", "jnt_axis", "qpos0", "body_pos", "body_quat", "body_mass", "body_inertia", "dof_armature", "site_pos", "geom_size"):
        if not np.allclose(getattr(model, name), getattr(edited, name), rtol=1e-5, atol=1e-9):  # the writer keeps 6 digits
            raise _refuse(source, f"MuJoCo's writer changed {name} of the translated model; please report this file")
    return rig

"""The physics model of a rig: its MJCF model without what neither moves nor pulls.

A rig file is a scene: a published model cut to a part keeps the bones, meshes and markers of the
whole body, welded where they were. The plant computes the skeleton's kinematics, mass matrix,
bias torques and tendon paths (``mj_kinematics``, ``mj_comPos``, ``mj_tendon``, ``mj_makeM``,
``mj_rne``), and each of them pays for every body, geom and site of the model. The physics model
leaves out, with MuJoCo's own passes over the model's ``MjSpec``:

- contact pairs and exclusions, and sensors (the plant computes no contacts and reads no sensors);
- the sites that no tendon passes through or wraps beside (a wrapping geom's side site);
- the geoms that no tendon wraps around (``MjSpec.discard_visual``, with every geom first made
  non-colliding; a body whose inertia came from a discarded geom keeps it as its explicit inertial);
- the bodies that no joint moves relative to their parent (``MjSpec.fuse_static``): each becomes a
  frame of its parent, its mass and inertia merged into the parent's, its sites and wrapping geoms
  carried along in the parent's frame;
- the inside of every stretch of a tendon path fixed to one body (one ``body_weldid``): a run of sites,
  and of wrapping geoms between two of them with their side sites, within one branch of a pulley, has
  a constant length and no moment arm. The path keeps the stretch's first and last site; the rest of
  its length (its length less the straight segment left, over its branch's divisor) is a constant of
  the tendon. On MyoArm's shoulder-elbow part this leaves 159 of 258 path entries, 20 of 47 wrapping
  geoms.

The constants travel in the physics model itself (and so in its ``.mjb``): the numeric
``msk_tendon_length_offset`` (:data:`LENGTH_OFFSET`, one entry per tendon, metres, the sum over its
stretches, computed at ``qpos0`` as the scene's length less the shortened path's), and
``msk_tendon_offset_sites`` (:data:`OFFSET_SITES`, the ids of the sites that end a stretch). A model
without them has no stretch left out (the shipped rigs: their paths have none). MuJoCo's
``ten_length`` on the physics model is the shortened path's; every length the project uses adds the
constant: the kernel (``tendons()`` in ``plant/native/msk_plant.c``, through ``msk_length_offset``:
:class:`plant.Plant`, the compiled laws' model terms, the native FMUs), and
:meth:`plant.MuJoCoSkeleton.tendon_lengths` (:func:`tendon_length_offset`). The constant assumes a
stretch's ends where the file puts them, so a site parameter that moves one is refused
(:meth:`plant.rig.Rig.modified`, the native FMUs' ``msk_apply_rig``; :func:`offset_sites`). ``MjSpec``
cannot delete a path element: the tendons from the first shortened one on are made again, in order,
with every attribute.

What stays has the file's joints in the file's order (the same ``qpos`` and ``qvel``), its tendons,
and every site and geom a shortened tendon path uses, by name. Tendon lengths, the muscle Jacobian,
``H`` and ``tau_G`` equal the scene's to rounding (bit for bit where nothing is fused or left out of a
path; tests/plant/test_physics_model.py). Drawing uses the scene (:attr:`plant.rig.Rig.scene`), where
every geom and site of the file is.

MuJoCo deletes a site from a spec in about a millisecond, so a published part's physics model takes
0.1-0.4 s to make: :func:`plant.rig.load_rig` makes it once, kept as MuJoCo's binary model in
``cache_root()/physics-<code>/<rig digest>.mjb`` (:func:`keep_physics_model`; ``<code>``: the sources
that make and validate it and MuJoCo's version), and every later load reads it (about a millisecond)
without compiling the scene, which is compiled when first drawn.
"""

from __future__ import annotations

import functools
import hashlib
import itertools
import os
from pathlib import Path
from typing import NamedTuple

import numpy as np

__all__ = ["LENGTH_OFFSET", "OFFSET_SITES", "keep_physics_model", "kept_physics_model", "offset_sites", "physics_model", "scene_spec", "tendon_length_offset"]

_WRAP_PULLEY, _WRAP_SITE, _WRAP_SPHERE, _WRAP_CYLINDER = 2, 3, 4, 5  # mjtWrap
#: The numerics of a physics model whose paths left out stretches fixed to one body: each tendon's constant length
#: beyond its path (m, ``ntendon``), and the ids of the sites that end those stretches.
LENGTH_OFFSET, OFFSET_SITES = "msk_tendon_length_offset", "msk_tendon_offset_sites"


def physics_model(spec, scene):
    """The physics model (``mujoco.MjModel``) of a rig whose ``spec`` (an ``MjSpec``, every element the rig
    addresses named; it is changed) compiled to ``scene``."""
    import mujoco

    paths = [_path(scene, t) for t in range(scene.ntendon)]
    shortened = [_without_rigid_stretches(path) for path in paths]
    changed = [t for t in range(scene.ntendon) if len(shortened[t]) < len(paths[t])]
    used = {e.name for path in shortened for e in path if e.kind == _WRAP_SITE}
    used |= {e.side for path in shortened for e in path if e.side}
    for element in [*spec.pairs, *spec.excludes, *spec.sensors, *(n for n in spec.numerics if n.name in (LENGTH_OFFSET, OFFSET_SITES))]:
        spec.delete(element)
    if changed:
        _rebuild_tendons(spec, shortened, changed[0])
        ends = sorted({paths[t][k].name for t in changed for stretch in _rigid_stretches(paths[t]) for k in stretch})
        spec.add_numeric(name=LENGTH_OFFSET, size=scene.ntendon, data=[0.0] * scene.ntendon)
        spec.add_numeric(name=OFFSET_SITES, size=len(ends), data=[0.0] * len(ends))
    for site in [s for s in spec.sites if s.name not in used]:
        spec.delete(site)
    for geom in spec.geoms:
        geom.contype = geom.conaffinity = 0
    spec.discard_visual()
    spec.fuse_static()
    model = spec.compile()
    if changed:  # the stretches' constant lengths, at qpos0 (any pose would do): the scene's less the shortened paths'
        lengths = []
        for m in (scene, model):
            data = mujoco.MjData(m)
            mujoco.mj_kinematics(m, data)
            mujoco.mj_comPos(m, data)
            mujoco.mj_tendon(m, data)
            lengths.append(data.ten_length.copy())
        offset = lengths[0] - lengths[1]
        unchanged = np.setdiff1d(np.arange(scene.ntendon), changed)
        offset[unchanged] = 0.0
        _numeric(model, LENGTH_OFFSET)[:] = offset
        _numeric(model, OFFSET_SITES)[:] = [model.site(name).id for name in ends]
    return model


def _numeric(model, name: str) -> np.ndarray:
    """The data of ``model``'s numeric ``name`` (a view: writable), or an empty array if it has none."""
    import mujoco

    k = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_NUMERIC, name)
    if k < 0:
        return np.zeros(0)
    adr = int(model.numeric_adr[k])
    return model.numeric_data[adr : adr + int(model.numeric_size[k])]


def tendon_length_offset(model) -> np.ndarray:
    """The constant length (m) each tendon of a physics model has beyond its path's (zeros where none is left out)."""
    offset = _numeric(model, LENGTH_OFFSET)
    return offset.copy() if offset.size == model.ntendon else np.zeros(model.ntendon)


def offset_sites(model) -> set[str]:
    """The sites of a physics model whose positions the tendons' constant lengths assume: the ends of the stretches left out."""
    return {model.site(int(k)).name for k in _numeric(model, OFFSET_SITES)}


class _Element(NamedTuple):
    """One element of a spatial tendon's path: its kind (mjtWrap), the site's or geom's name, a geom's side
    site (``""``: none), a pulley's divisor, and the weld (``body_weldid``) of the body it is fixed to (-1: a pulley;
    -2: a geom whose side site is on another rigid body)."""

    kind: int
    name: str
    side: str
    divisor: float
    weld: int


def _path(scene, t: int) -> list[_Element]:
    """Tendon ``t``'s path in the compiled ``scene``."""
    out = []
    for w in range(int(scene.tendon_adr[t]), int(scene.tendon_adr[t] + scene.tendon_num[t])):
        kind, obj, prm = int(scene.wrap_type[w]), int(scene.wrap_objid[w]), float(scene.wrap_prm[w])
        if kind == _WRAP_SITE:
            out.append(_Element(kind, scene.site(obj).name, "", 0.0, int(scene.body_weldid[scene.site_bodyid[obj]])))
        elif kind in (_WRAP_SPHERE, _WRAP_CYLINDER):
            side = scene.site(int(prm)).name if prm >= 0 else ""
            weld = int(scene.body_weldid[scene.geom_bodyid[obj]])
            if prm >= 0 and int(scene.body_weldid[scene.site_bodyid[int(prm)]]) != weld:
                weld = -2  # a side site on another body: the wrap moves with both
            out.append(_Element(kind, scene.geom(obj).name, side, 0.0, weld))
        elif kind == _WRAP_PULLEY:
            out.append(_Element(kind, "", "", prm, -1))
        else:
            raise ValueError(f"tendon {scene.tendon(t).name!r}: path element of type {kind} on a spatial tendon")
    return out


def _rigid_stretches(path: list[_Element]) -> list[tuple[int, int]]:
    """The maximal stretches ``(first, last)`` of ``path`` (indices of two sites, more than one element apart) whose
    sites and wrapping geoms (and their side sites) are all fixed to one body: a constant length, no moment arm.
    A stretch does not pass a pulley (which ends a branch)."""
    stretches, start = [], None
    sites = [k for k, e in enumerate(path) if e.kind == _WRAP_SITE]
    for a, b in itertools.pairwise(sites):
        between = path[a + 1 : b]
        rigid = path[a].weld == path[b].weld and all(e.kind in (_WRAP_SPHERE, _WRAP_CYLINDER) and e.weld == path[a].weld for e in between)
        if rigid and start is None:
            start = a
        if not rigid and start is not None:
            stretches.append((start, a))
            start = None
    if start is not None:
        stretches.append((start, sites[-1]))
    return [(a, b) for a, b in stretches if b - a > 1]


def _without_rigid_stretches(path: list[_Element]) -> list[_Element]:
    """``path`` with the elements inside its rigid stretches left out (each stretch's first and last site kept)."""
    inside = {k for a, b in _rigid_stretches(path) for k in range(a + 1, b)}
    return [e for k, e in enumerate(path) if k not in inside]


#: The attributes of an ``MjsTendon`` a rebuilt tendon keeps (everything but its path and what MuJoCo assigns).
_TENDON_FIELDS = (
    "name", "actfrclimited", "actfrcrange", "armature", "damping", "frictionloss", "group", "info", "limited", "margin", "material", "range",
    "rgba", "solimp_friction", "solimp_limit", "solref_friction", "solref_limit", "springlength", "springyield", "stiffness", "tensionref",
    "userdata", "width",
)  # fmt: skip


def _rebuild_tendons(spec, paths: list[list[_Element]], first: int) -> None:
    """Tendons ``first`` onwards made again, in order, with the ``paths`` given (MjSpec cannot delete a path element)."""
    for old, path in zip(list(spec.tendons)[first:], paths[first:]):
        values = {name: getattr(old, name) for name in _TENDON_FIELDS}
        values["userdata"] = list(values["userdata"])
        spec.delete(old)
        new = spec.add_tendon()
        for name, value in values.items():
            setattr(new, name, value)
        for e in path:
            if e.kind == _WRAP_SITE:
                new.wrap_site(e.name)
            elif e.kind == _WRAP_PULLEY:
                new.wrap_pulley(e.divisor)
            else:
                new.wrap_geom(e.name, e.side)


def scene_spec(text: str, assets=None):
    """The ``MjSpec`` of a rig file's text (and its assets), every element the rig addresses named (:mod:`plant.names`)."""
    import mujoco

    from .names import name_unnamed

    spec = mujoco.MjSpec.from_string(text, assets=assets or {})
    name_unnamed(spec)
    return spec


@functools.cache
def _code_digest() -> str:
    """This module's, plant/names.py's and plant/rig.py's sources (what a kept model was made and validated by) and MuJoCo's version."""
    import mujoco

    digest = hashlib.sha256(mujoco.__version__.encode())
    for name in ("physics.py", "names.py", "rig.py"):
        digest.update(Path(__file__).with_name(name).read_bytes())
    return digest.hexdigest()[:16]


def _kept_path(digest: str) -> Path:
    from .toolchain import cache_root

    return cache_root() / f"physics-{_code_digest()}" / f"{digest[:32]}.mjb"


def kept_physics_model(digest: str):
    """The physics model kept for the rig file (and assets) of ``digest``, or None."""
    import mujoco

    path = _kept_path(digest)
    try:
        return mujoco.MjModel.from_binary_path(str(path)) if path.is_file() else None
    except ValueError:  # a damaged file: made again
        return None


def keep_physics_model(model, digest: str):
    """Keep ``model`` as the physics model of the rig file of ``digest`` (a read-only cache keeps nothing); returns it."""
    import mujoco

    path = _kept_path(digest)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        partial = path.with_name(f".{path.name}.{os.getpid()}")
        mujoco.mj_saveModel(model, str(partial), None)
        os.replace(partial, path)
    except OSError:
        pass
    return model

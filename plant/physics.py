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
  carried along in the parent's frame.

What stays has the file's joints in the file's order (the same ``qpos`` and ``qvel``), its tendons,
and every site and geom a tendon path uses, by name. Tendon lengths, the muscle Jacobian, ``H`` and
``tau_G`` equal the scene's to rounding (bit for bit where nothing is fused; tests/plant/test_physics_model.py).
Drawing uses the scene (:attr:`plant.rig.Rig.scene`), where every geom and site of the file is.

MuJoCo deletes a site from a spec in about a millisecond, so a published part's physics model takes
0.1-0.4 s to make: :func:`plant.rig.load_rig` makes it once, kept as MuJoCo's binary model in
``cache_root()/physics-<code>/<rig digest>.mjb`` (:func:`keep_physics_model`; ``<code>``: the sources
that make and validate it and MuJoCo's version), and every later load reads it (about a millisecond)
without compiling the scene, which is compiled when first drawn.
"""

from __future__ import annotations

import functools
import hashlib
import os
from pathlib import Path

__all__ = ["keep_physics_model", "kept_physics_model", "physics_model", "scene_spec"]

_WRAP_SITE, _WRAP_SPHERE, _WRAP_CYLINDER = 3, 4, 5  # mjtWrap


def physics_model(spec, scene):
    """The physics model (``mujoco.MjModel``) of a rig whose ``spec`` (an ``MjSpec``, every element the rig
    addresses named; it is changed) compiled to ``scene``."""
    used = set()
    for w in range(scene.nwrap):
        kind = int(scene.wrap_type[w])
        if kind == _WRAP_SITE:
            used.add(scene.site(int(scene.wrap_objid[w])).name)
        elif kind in (_WRAP_SPHERE, _WRAP_CYLINDER) and scene.wrap_prm[w] >= 0:
            used.add(scene.site(int(scene.wrap_prm[w])).name)
    for element in [*spec.pairs, *spec.excludes, *spec.sensors, *(s for s in spec.sites if s.name not in used)]:
        spec.delete(element)
    for geom in spec.geoms:
        geom.contype = geom.conaffinity = 0
    spec.discard_visual()
    spec.fuse_static()
    return spec.compile()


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

"""MyoSuite's arm and hand as vendored in tests/data (their meshes are not, but for the index finger's three
phalanges): mesh-free copies, the arm's shoulder-elbow part and the hand's index finger, with or without
the finger's meshes.

Used by the tests (tests/cosim/test_myoarm.py, tests/plant/test_physics_model.py, tests/cosim/test_render.py)
and the benchmarks (published parts of 37 and 7 muscles).
"""

from __future__ import annotations

from pathlib import Path

ARM = Path(__file__).resolve().parent / "data" / "myosuite" / "arm" / "myoarm.xml"
HAND = Path(__file__).resolve().parent / "data" / "myosuite" / "hand" / "myohand.xml"
#: The meshes vendored (MyoHub/myo_sim's meshes/ at 2cef885): the index finger's phalanges (kept here) and the legs' (tests/myolegs.py).
MESHES = Path(__file__).resolve().parent / "data" / "myosuite" / "meshes"
#: The part: the shoulder's plane and elevation, its rotation and the elbow; 11 joints follow the first two.
KEPT = ["elv_angle", "shoulder_elv", "shoulder_rot", "elbow_flexion"]
#: Where the kept joints start (deg): the arm hangs at 0, the elevation's lower bound.
START = {"shoulder_elv": 30.0, "elbow_flexion": 30.0}
#: The hand's index finger: its knuckle's flexion and abduction and the two finger joints (7 muscles cross them).
INDEX = ["mcp2_flexion", "mcp2_abduction", "pm2_flexion", "md2_flexion"]


def without_meshes(folder: Path, source: Path = ARM, keep: bool = False) -> Path:
    """A model (default the arm) with its mesh geoms, meshes, textures and materials dropped (MjSpec): visuals
    only where every moving body carries its own <inertial> (the arm's and the hand's do); the skeleton and
    the muscles stay as published. With ``keep``, the meshes vendored in :data:`MESHES` stay, read from there.
    Written as ``folder/<source's name>``."""
    import mujoco

    from plant.mjcf_import import _defaults

    spec = mujoco.MjSpec.from_file(str(source))
    for default in _defaults(spec):
        default.geom.material = default.site.material = default.tendon.material = ""
    vendored = {m.name: MESHES / Path(m.file).name for m in spec.meshes if keep and (MESHES / Path(m.file).name).is_file()}
    for geom in list(spec.geoms):
        if geom.type == mujoco.mjtGeom.mjGEOM_MESH and geom.meshname not in vendored:
            spec.delete(geom)
        else:
            geom.material = ""
    for element in [*spec.tendons, *spec.sites]:
        element.material = ""
    for element in [*(m for m in spec.meshes if m.name not in vendored), *spec.textures, *spec.materials]:
        spec.delete(element)
    for mesh in spec.meshes:
        mesh.file = str(vendored[mesh.name])
    path = Path(folder) / source.name
    path.write_text(spec.to_xml())
    return path


def shoulder_part(folder: Path):
    """Import the shoulder-elbow part into ``folder``: the mesh-free source, the rig file and the import's report."""
    from cosim.rig_import import import_rig

    source = without_meshes(folder)
    report = import_rig(source, Path(folder) / "shoulder.xml", joints=KEPT, pose=START)
    return source, Path(folder) / "shoulder.xml", report


def index_part(folder: Path, meshes: bool = False):
    """Import the hand's index-finger part into ``folder``: the source (mesh-free, or with the finger's vendored meshes),
    the rig file and the import's report."""
    from cosim.rig_import import import_rig

    source = without_meshes(folder, HAND, keep=meshes)
    report = import_rig(source, Path(folder) / "index.xml", joints=INDEX)
    return source, Path(folder) / "index.xml", report

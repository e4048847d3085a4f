"""MyoSuite's arm as vendored in tests/data (its meshes are not): a mesh-free copy, and its shoulder-elbow part.

Used by the tests (tests/cosim/test_myoarm.py) and the benchmarks (a published part of 37 muscles).
"""

from __future__ import annotations

from pathlib import Path

ARM = Path(__file__).resolve().parent / "data" / "myosuite" / "arm" / "myoarm.xml"
#: The part: the shoulder's plane and elevation, its rotation and the elbow; 11 joints follow the first two.
KEPT = ["elv_angle", "shoulder_elv", "shoulder_rot", "elbow_flexion"]
#: Where the kept joints start (deg): the arm hangs at 0, the elevation's lower bound.
START = {"shoulder_elv": 30.0, "elbow_flexion": 30.0}


def without_meshes(folder: Path) -> Path:
    """The arm with its mesh geoms, meshes, textures and materials dropped (MjSpec): visuals only, every
    body carries its own <inertial>; the skeleton and the muscles stay as published."""
    import mujoco

    from plant.mjcf_import import _defaults

    spec = mujoco.MjSpec.from_file(str(ARM))
    for default in _defaults(spec):
        default.geom.material = default.site.material = default.tendon.material = ""
    for geom in list(spec.geoms):
        if geom.type == mujoco.mjtGeom.mjGEOM_MESH:
            spec.delete(geom)
        else:
            geom.material = ""
    for element in [*spec.tendons, *spec.sites]:
        element.material = ""
    for element in [*spec.meshes, *spec.textures, *spec.materials]:
        spec.delete(element)
    path = Path(folder) / "myoarm.xml"
    path.write_text(spec.to_xml())
    return path


def shoulder_part(folder: Path):
    """Import the shoulder-elbow part into ``folder``: the mesh-free source, the rig file and the import's report."""
    from cosim.rig_import import import_rig

    source = without_meshes(folder)
    report = import_rig(source, Path(folder) / "shoulder.xml", joints=KEPT, pose=START)
    return source, Path(folder) / "shoulder.xml", report

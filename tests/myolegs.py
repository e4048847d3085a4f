"""MyoSuite's legs as vendored in tests/data (a free root, 28 joints, 80 muscles; the knees follow OpenSim's
knee model through joint equalities): a copy without the meshes but the six whose bodies take their
inertia from them (talus, toes and patella of each leg), and its parts.

Used by the tests (tests/plant/test_whole_bodies.py).
"""

from __future__ import annotations

from pathlib import Path

from tests.myosuite import without_meshes

LEGS = Path(__file__).resolve().parent / "data" / "myosuite" / "leg" / "myolegs.xml"
#: The right knee and ankle; the knee's translations, rotations and the patella follow the knee angle.
KNEE_ANKLE = ["knee_angle_r", "ankle_angle_r"]
#: The right hip's three joints, the knee and the ankle.
HIP_KNEE_ANKLE = ["hip_flexion_r", "hip_adduction_r", "hip_rotation_r", "knee_angle_r", "ankle_angle_r"]


def legs_part(folder: Path, joints: list[str], key: str | None = None):
    """Import a part of the legs into ``folder``: the source, the rig file and the import's report."""
    from cosim.rig_import import import_rig

    source = without_meshes(folder, LEGS, keep=True)
    rig = Path(folder) / f"legs-{len(joints)}.xml"
    return source, rig, import_rig(source, rig, joints=joints, key=key)

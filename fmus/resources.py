"""What an FMU of this project carries in its resources: its rig and the rig's default gains."""

from __future__ import annotations

import json
from pathlib import Path

from controllers.gains import RigGains, remember_gains
from plant import Rig, load_rig

__all__ = ["GAINS_FILE", "RIG_FILE", "fmu_rig", "write_rig"]

#: Where an FMU carries its rig, relative to its resources folder.
RIG_FILE = "rig"
#: The rig's default gains (:func:`controllers.gains.rig_gains`), written beside it in the FMU's resources.
GAINS_FILE = "gains.json"


def write_rig(folder: Path, rig: Rig) -> Path:
    """Write ``rig``'s MJCF file (named for the rig) and its assets into ``folder`` (made), as :func:`fmu_rig` reads them; returns the file."""
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"{''.join(c if c.isalnum() or c in '-_' else '_' for c in rig.name) or 'rig'}.xml"
    path.write_text(rig.text)
    for relative, data in rig.assets.items():
        (folder / relative).parent.mkdir(parents=True, exist_ok=True)
        (folder / relative).write_bytes(data)
    return path


def fmu_rig(resources: str | Path | None) -> Rig:
    """The rig an FMU was built for: the one MJCF file in ``resources/rig/``, with the default gains derived for it at the build (``gains.json``)."""
    folder = Path(resources or ".") / RIG_FILE
    files = sorted(folder.glob("*.xml"))
    if len(files) != 1:
        raise FileNotFoundError(f"an FMU carries its rig as one MJCF file in {folder}, found {len(files)}")
    rig = load_rig(files[0], check_home=False)
    if (folder / GAINS_FILE).is_file():
        remember_gains(rig, RigGains.from_dict(json.loads((folder / GAINS_FILE).read_text())))
    return rig

"""SSP archives: a whole loop as one ``.ssp`` file other tools import (``cosim export-ssp``), and run here.

An SSP 1.0 archive is a zip holding ``SystemStructure.ssd`` at its root and the FMUs under
``resources/``; the components' sources point there, parameter values are inline parameter
bindings and each component's communication step is its ``ssd:SimulationInformation/
ssd:FixedStepMaster stepSize``. FMPy's bundled SSD schema predates ``SimulationInformation``, so
``fmpy.ssp.ssd.read_ssd(path, validate=False)`` reads the archive (this project's reader validates
the rest with FMPy's schema and reads the steps itself).
"""

from __future__ import annotations

import copy
import hashlib
import shutil
import tempfile
import zipfile
from collections.abc import Mapping
from pathlib import Path

from .system import SystemDescription, SystemError, Value, read_ssd, write_ssd

__all__ = ["SSD_NAME", "export_ssp", "read_ssp"]

SSD_NAME = "SystemStructure.ssd"


def export_ssp(system: SystemDescription, out: str | Path, fmu_dir: str | Path, parameters: Mapping[str, Mapping[str, Value]] | None = None, step: float | None = None) -> Path:
    """Write ``system`` with its FMUs (from ``fmu_dir``) and ``parameters`` (``{component: {name: value}}``) as an SSP archive.

    ``step`` (s), if given, becomes every component's communication step (a host that steps every
    FMU at one rate, such as FMU Container, then runs what this master runs).
    """
    from .fmi import check_archive

    out = Path(out)
    if out.suffix != ".ssp":
        raise SystemError(f"an SSP archive's file name ends in .ssp, got {out}")
    if out.exists() and out.is_dir():
        raise SystemError(f"{out} is a folder; give the path of the .ssp file to write")
    system = copy.deepcopy(system)
    fmus: dict[str, Path] = {}
    for component in system.components:
        name = Path(component.source).name
        source = Path(fmu_dir) / name
        if not source.is_file() and system.path is not None:
            source = system.path.parent / component.source
        if not source.is_file():
            raise SystemError(f"component {component.name!r}: FMU {name} not found in {fmu_dir}")
        check_archive(source)
        fmus[name] = source
        component.source = f"resources/{name}"
        component.parameters.update((parameters or {}).get(component.name, {}))
        if step is not None:
            component.step = float(step)
    unknown = set(parameters or {}) - {c.name for c in system.components}
    if unknown:
        raise SystemError(f"parameters for unknown component(s) {sorted(unknown)}; components: {', '.join(c.name for c in system.components)}")
    out.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        ssd = write_ssd(system, Path(tmp) / SSD_NAME)
        partial = out.with_name(out.name + ".partial")
        with zipfile.ZipFile(partial, "w", zipfile.ZIP_DEFLATED) as archive:
            archive.write(ssd, SSD_NAME)
            for name, source in fmus.items():
                archive.write(source, f"resources/{name}")
        partial.replace(out)
    return out


def read_ssp(path: str | Path) -> SystemDescription:
    """The system of an SSP archive, its FMUs extracted once into a cache folder named by the archive's hash."""
    from plant.compiled import cache_root

    path = Path(path)
    if not path.is_file():
        raise SystemError(f"SSP archive {path} does not exist")
    digest = hashlib.sha256(path.read_bytes()).hexdigest()[:16]
    folder = cache_root() / f"ssp-{digest}"
    if not (folder / SSD_NAME).is_file():
        folder.parent.mkdir(parents=True, exist_ok=True)
        try:
            with zipfile.ZipFile(path) as archive:
                names = archive.namelist()
                if SSD_NAME not in names:
                    raise SystemError(f"{path} holds no {SSD_NAME} at its root; it is not an SSP archive")
                for name in names:
                    if name.startswith("/") or ".." in Path(name).parts:
                        raise SystemError(f"{path}: member {name!r} would land outside the archive's folder")
                staging = Path(tempfile.mkdtemp(prefix=".ssp-", dir=folder.parent))
                archive.extractall(staging)
        except zipfile.BadZipFile:
            raise SystemError(f"{path} is not an SSP archive (not a zip file)") from None
        try:
            staging.replace(folder)
        except OSError:  # another process extracted it first
            shutil.rmtree(staging, ignore_errors=True)
    return read_ssd(folder / SSD_NAME)

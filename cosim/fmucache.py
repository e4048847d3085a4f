"""The project's FMUs for a rig, built on demand into a cache folder keyed by a hash of their sources and of the rig file."""

from __future__ import annotations

import contextlib
import hashlib
import os
import shutil
import tempfile
from pathlib import Path

from fmus.sources import source_hash

__all__ = ["PROJECT_FMUS", "project_fmu_dir", "source_hash"]


def _fmus():
    from fmus import FMUS

    return FMUS


PROJECT_FMUS = tuple(_fmus())


def project_fmu_dir(progress=None, rig="paper", trajectory=None, native: bool = False, fmi_version: int = 2, platforms=None) -> Path:
    """A folder holding every project FMU built for ``rig`` from the current sources (built once, then reused).

    ``rig`` is a rig, its name or an MJCF path; a bad rig file raises its error before anything is built.
    ``trajectory``, the path of a CSV table: the Reference FMU carries it (the other FMUs are the rig's).
    ``native``: every FMU is the native one (:func:`fmus.native.build_native`; C, no Python at run time),
    built from the Python FMUs of this folder (their model descriptions, and the table their Reference carries).
    ``fmi_version``: 2, or 3 for the native FMUs as FMI 3.0 Co-Simulation FMUs (the Python FMUs are FMI 2.0 only).
    ``platforms``: with ``native``, the platforms each native FMU has a binary for (:func:`plant.toolchain.parse_platforms`:
    None, this machine's; ``"all"``; or FMI 3.0 platform tuples).
    """
    from fmus.build import build_all, build_fmu, check_table
    from plant import load_rig
    from plant.compiled import cache_root

    if fmi_version not in (2, 3):
        raise ValueError(f"fmi_version must be 2 or 3, got {fmi_version!r}")
    if fmi_version == 3 and not native:
        raise ValueError("the project's Python FMUs are FMI 2.0 only: FMI 3.0 FMUs are the native ones (native=True)")
    if platforms is not None and not native:
        raise ValueError("platforms are those of the native FMUs (native=True); the Python FMUs run wherever their Python does")
    rig = load_rig(rig)
    if native:
        from fmus.native import NATIVE_FMUS, build_native
        from plant.toolchain import host_platform, parse_platforms

        chosen = parse_platforms(platforms, fmi_version)
        plain = project_fmu_dir(progress, rig, trajectory)
        others = "" if chosen == (host_platform(),) else "-" + "+".join(sorted(p.name for p in chosen))
        target = plain.with_name(f"{plain.name}-native" + ("-fmi3" if fmi_version == 3 else "") + others)
        if not all((target / f"{name}.fmu").is_file() for name in PROJECT_FMUS):
            if progress:
                progress(f"building the native FMUs into {target}")

            def fill_native(staging: Path) -> None:
                for name in PROJECT_FMUS:
                    if name not in NATIVE_FMUS:
                        shutil.copy2(plain / f"{name}.fmu", staging / f"{name}.fmu")
                build_native(staging, rig, python_fmus=plain, fmi_version=fmi_version, platforms=[p.name for p in chosen])

            _publish(target, fill_native)
        return target
    if trajectory is not None:
        table = check_table(rig, trajectory)
        plain = project_fmu_dir(progress, rig)
        target = cache_root() / f"{plain.name}-{hashlib.sha256(table.read_bytes()).hexdigest()[:12]}"
        if not (target / "Reference.fmu").is_file():

            def fill(staging: Path) -> None:
                for name in PROJECT_FMUS:
                    if name != "Reference":
                        shutil.copy2(plain / f"{name}.fmu", staging / f"{name}.fmu")
                build_fmu("Reference", staging, rig, table)

            _publish(target, fill)
        return target
    target = cache_root() / f"fmus-{source_hash()}-{rig.digest[:12]}"
    if all((target / f"{name}.fmu").is_file() for name in PROJECT_FMUS):
        return target
    if progress:
        progress(f"building the FMUs into {target}")
    _publish(target, lambda staging: build_all(staging, rig=rig))
    return target


def _publish(target: Path, fill) -> None:
    """Make ``target`` by ``fill``-ing a staging folder beside it and renaming it into place. Processes that want
    the same ``target`` at once build it once: the others wait for it (a lock file beside it, where the system
    has ``fcntl``) and take it as built."""
    target.parent.mkdir(parents=True, exist_ok=True)
    with _locked(target.with_name(f".{target.name}.lock")):
        if target.exists():  # another process built it while this one waited
            return
        staging = Path(tempfile.mkdtemp(prefix=".fmus-", dir=target.parent))
        try:
            fill(staging)
            try:
                os.replace(staging, target)
            except OSError:  # another process built them first
                shutil.rmtree(staging, ignore_errors=True)
        finally:
            if staging.exists():
                shutil.rmtree(staging, ignore_errors=True)


@contextlib.contextmanager
def _locked(path: Path):
    """An exclusive lock on the file ``path`` while the block runs (none where the system has no ``fcntl``)."""
    try:
        import fcntl
    except ImportError:  # Windows: builds of the same target may run twice, and one of them is kept
        yield
        return
    with open(path, "a") as handle:
        fcntl.flock(handle, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(handle, fcntl.LOCK_UN)

"""Derived gains kept on disk: each part of a rig's default gains (:mod:`controllers.gains`) derived once,
by whichever process first needs it, and read by every other (commands, direct runs, FMU builds, Dask
workers).

A part is a JSON file ``cache_root()/gains-<code>/<rig digest>-<part>.json``, ``<code>`` the digest of
the code that derives it: the sources of :mod:`plant` and :mod:`controllers` (Python and C) and the
versions of numpy, scipy and MuJoCo. Floats are written as ``repr`` writes them, so a part read back
is the part derived, to the bit. When a part is derived, one line on stderr says which, for which rig,
and how long it took.
"""

from __future__ import annotations

import functools
import hashlib
import json
import os
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

__all__ = ["cached_part", "code_digest", "part_path"]

#: The packages whose sources derive the gains.
_PACKAGES = ("plant", "controllers")


@functools.cache
def code_digest() -> str:
    """The digest of the code that derives gains: :data:`_PACKAGES`' sources and the numerical libraries' versions."""
    import mujoco
    import numpy
    import scipy

    root = Path(__file__).resolve().parent.parent
    digest = hashlib.sha256(f"numpy {numpy.__version__} scipy {scipy.__version__} mujoco {mujoco.__version__}".encode())
    for package in _PACKAGES:
        for path in sorted(p for p in (root / package).rglob("*") if p.suffix in (".py", ".c", ".h", ".xml")):
            digest.update(str(path.relative_to(root)).encode())
            digest.update(path.read_bytes())
    return digest.hexdigest()[:16]


def part_path(rig, part: str) -> Path:
    """Where the ``part`` of ``rig``'s gains is kept."""
    from plant.toolchain import cache_root

    return cache_root() / f"gains-{code_digest()}" / f"{rig.digest[:16]}-{part}.json"


def cached_part(rig, part: str, what: str | None, derive: Callable[[], Any], encode: Callable[[Any], Any], decode: Callable[[Any], Any]) -> Any:
    """The ``part`` of ``rig``'s gains: read from disk, else ``derive()``-d, written (``encode``: to JSON data) and
    announced on stderr as ``what`` (None: not announced, a quick measurement) (``decode``: from JSON data). An
    unreadable file is derived again."""
    path = part_path(rig, part)
    try:
        return decode(json.loads(path.read_text()))
    except (OSError, ValueError, KeyError, TypeError):
        pass
    start = time.perf_counter()
    value = derive()
    took = time.perf_counter() - start
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        partial = path.with_name(f".{path.name}.{os.getpid()}")
        partial.write_text(json.dumps(encode(value), indent=1) + "\n")
        os.replace(partial, path)
    except OSError as error:  # a read-only cache: derived, not kept
        print(f"note: the {what or part} of rig '{rig.name}' could not be kept in {path.parent}: {error.strerror}", file=sys.stderr)
    if what is not None:
        print(f"derived the {what} of rig '{rig.name}' in {took:.1f} s (kept for every process: {path.parent})", file=sys.stderr)
    return value

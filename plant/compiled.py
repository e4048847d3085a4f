"""Loading the compiled plant kernel and packing parameters for it.

numba's on-disk cache is keyed by the path of the source file. An FMU unpacks
its copy of this package into a fresh temporary folder each time it is
extracted, which would recompile the kernel (seconds) on every run. So the
kernel source is copied once to a folder named by its content hash under a
user cache directory and imported from there; every FMU, test and process then
shares one compiled cache.

The cache root is ``$MSK_COSIM_CACHE`` if set, else ``$XDG_CACHE_HOME/msk-cosim``
or ``~/.cache/msk-cosim``, else the system temporary directory.
"""

from __future__ import annotations

import functools
import hashlib
import importlib.util
import os
import sys
import tempfile
from pathlib import Path
from types import ModuleType
from typing import NamedTuple

import numpy as np

from .parameters import RigParameters

__all__ = ["load_kernel", "kernel_available", "KernelParameters", "pack", "cache_root"]

_SOURCE = Path(__file__).with_name("_kernel.py")


def cache_root() -> Path:
    """The directory under which compiled artefacts are kept."""
    if os.environ.get("MSK_COSIM_CACHE"):
        return Path(os.environ["MSK_COSIM_CACHE"])
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "msk-cosim"


def _writable_dir(candidates: list[Path]) -> Path:
    for d in candidates:
        try:
            d.mkdir(parents=True, exist_ok=True)
            probe = d / f".probe-{os.getpid()}"
            probe.write_text("")
            probe.unlink()
            return d
        except OSError:
            continue
    raise OSError(f"no writable cache directory among {[str(d) for d in candidates]}")


def _stable_copy() -> Path:
    source = _SOURCE.read_bytes()
    digest = hashlib.sha256(source).hexdigest()[:16]
    root = _writable_dir([cache_root(), Path(tempfile.gettempdir()) / f"msk-cosim-{os.getuid() if hasattr(os, 'getuid') else 'user'}"])
    folder = root / f"kernel-{digest}"
    folder.mkdir(parents=True, exist_ok=True)
    target = folder / f"msk_plant_kernel_{digest}.py"
    if not target.exists() or target.read_bytes() != source:
        tmp = folder / f".{target.name}.{os.getpid()}.tmp"
        tmp.write_bytes(source)
        os.replace(tmp, target)
    return target


@functools.lru_cache(maxsize=None)
def load_kernel() -> ModuleType:
    """Import the numba kernel from its stable location (compiled once per machine).

    Raises ``ImportError`` when numba is not installed.
    """
    import numba  # noqa: F401  (fail early with a clear ImportError)

    path = _stable_copy()
    name = path.stem
    if name in sys.modules:
        return sys.modules[name]
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    return module


def kernel_available() -> bool:
    """Whether numba is installed, so that the compiled kernel can be used."""
    return importlib.util.find_spec("numba") is not None


class KernelParameters(NamedTuple):
    """Parameters packed as contiguous float64 arrays for the kernel (see :mod:`plant._kernel`)."""

    sc: np.ndarray
    o: np.ndarray
    p: np.ndarray
    H: np.ndarray
    Hinv: np.ndarray
    c: np.ndarray
    l_rest: np.ndarray


def pack(params: RigParameters, l_rest: np.ndarray) -> KernelParameters:
    """Pack ``params`` and the spring rest lengths once, at initialisation."""
    sc = np.array(
        [
            params.m,
            params.g,
            params.K,
            params.K_nl,
            params.r_s,
            params.mu_c,
            params.tau_s,
            params.tau_c,
            params.omega_s,
            params.delta_s,
            params.mu_v,
            params.omega_eps,
            params.motor_damping,
            params.r_s / params.J_T,
            params.g2,
            params.V_max,
        ]
    )

    def arr(a) -> np.ndarray:
        return np.ascontiguousarray(a, dtype=np.float64)

    return KernelParameters(
        sc, arr(params.origins), arr(params.insertions), arr(params.H), arr(np.linalg.inv(params.H)), arr(params.c), arr(l_rest)
    )

"""Loading the compiled plant kernel (:mod:`plant._mjkernel`).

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

__all__ = ["load_mj_kernel", "mujoco_library", "cache_root"]

_MJ_SOURCE = Path(__file__).with_name("_mjkernel.py")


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


def _stable_copy(path: Path, prefix: str, salt: str = "") -> Path:
    source = path.read_bytes()
    digest = hashlib.sha256(source + salt.encode()).hexdigest()[:16]
    root = _writable_dir([cache_root(), Path(tempfile.gettempdir()) / f"msk-cosim-{os.getuid() if hasattr(os, 'getuid') else 'user'}"])
    folder = root / f"kernel-{digest}"
    folder.mkdir(parents=True, exist_ok=True)
    target = folder / f"{prefix}_{digest}.py"
    if not target.exists() or target.read_bytes() != source:
        tmp = folder / f".{target.name}.{os.getpid()}.tmp"
        tmp.write_bytes(source)
        os.replace(tmp, target)
    return target


def mujoco_library() -> Path:
    """Path of the MuJoCo shared library that the ``mujoco`` package loaded."""
    import mujoco

    folder = Path(mujoco.__file__).parent
    candidates = sorted(folder.glob(f"libmujoco.so.{mujoco.__version__}")) + sorted(folder.glob("libmujoco*.so*")) + sorted(folder.glob("*mujoco*.dylib")) + sorted(folder.glob("mujoco*.dll"))
    if not candidates:
        raise ImportError(f"no MuJoCo shared library found beside {mujoco.__file__}")
    return candidates[0]


@functools.lru_cache(maxsize=None)
def load_mj_kernel() -> ModuleType:
    """Import the generic plant kernel (:mod:`plant._mjkernel`), which calls MuJoCo's C functions by name.

    The MuJoCo library is loaded into the process first, so that numba resolves the symbols
    when it links the (cached) code. The cache is keyed by the kernel source and the MuJoCo version.
    """
    import mujoco
    import numba  # noqa: F401
    from llvmlite import binding

    binding.load_library_permanently(str(mujoco_library()))
    return _import(_stable_copy(_MJ_SOURCE, "msk_mj_kernel", mujoco.__version__))


def _import(path: Path) -> ModuleType:
    name = path.stem
    if name in sys.modules:
        return sys.modules[name]
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    return module

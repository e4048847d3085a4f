"""The C toolchain, the one place where platforms differ: the compiler, the platforms a binary is built
for, how each links MuJoCo, and MuJoCo's library for each.

The compiler of a build for this machine is ``$CC`` if set, else ``cc``, ``gcc`` or ``clang``, the first
found, else ``zig cc`` (PyPI's ``ziglang``, a dependency): so the kernel and the FMUs build on a machine
with no C compiler of its own. A build for another platform (:data:`PLATFORMS`) is always ``zig cc
-target``, linked against that platform's MuJoCo, the installed mujoco's version taken from MuJoCo's
wheel for that platform (``pip download`` once, kept under :func:`cache_root`). Every build compiles with
:data:`CFLAGS`. zig keeps what it builds once per target (its C library: about 90 s for Windows' MinGW)
in ``$ZIG_GLOBAL_CACHE_DIR``, by default ``cache_root()/zig``.
"""

from __future__ import annotations

import functools
import importlib.util
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import zipfile
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

__all__ = [
    "CFLAGS",
    "PLATFORMS",
    "KernelError",
    "Platform",
    "cache_root",
    "cflags",
    "compile_shared",
    "compiler",
    "compiler_environment",
    "host_platform",
    "mujoco_include",
    "mujoco_library",
    "parse_platforms",
    "writable_dir",
]

#: Flags of every build of the kernel: no contraction into fused multiply-adds, so that every
#: build (library, native FMU, another tool's rebuild from the FMU's sources) rounds alike.
CFLAGS = ("-O2", "-ffp-contract=off", "-fPIC", "-std=c99", "-Wall", "-Werror=implicit-function-declaration")


class KernelError(RuntimeError):
    """The compiled kernel cannot be built here (no C compiler, the compiler failed, or no MuJoCo for a platform)."""


@dataclass(frozen=True)
class Platform:
    """A platform a binary is built for.

    ``name`` is its FMI 3.0 platform tuple (the folder under ``binaries/``), ``fmi2`` its FMI 2.0 folder
    (None: FMI 2.0 names none), ``target`` zig's ``-target``, ``wheel`` the platform tag of MuJoCo's
    wheel for it, ``system`` one of ``linux``, ``windows``, ``darwin``.
    """

    name: str
    fmi2: str | None
    target: str
    wheel: str
    system: str

    @property
    def suffix(self) -> str:
        """The suffix of a shared library."""
        return {"linux": ".so", "windows": ".dll", "darwin": ".dylib"}[self.system]

    def folder(self, fmi_version: int) -> str:
        """The folder under ``binaries/`` of an FMU of ``fmi_version``."""
        if fmi_version == 3:
            return self.name
        if self.fmi2 is None:
            raise ValueError(f"FMI 2.0 has no binaries folder for {self.name}: build it as FMI 3.0 (--fmi 3)")
        return self.fmi2


#: The platforms a native FMU can carry, by FMI 3.0 platform tuple. FMI 2.0 names no folder for aarch64
#: Linux (FMPy looks in ``linux64`` there too, the folder of x86_64 Linux); ``darwin64`` holds arm64.
PLATFORMS = {
    p.name: p
    for p in (
        Platform("x86_64-linux", "linux64", "x86_64-linux-gnu.2.28", "manylinux_2_28_x86_64", "linux"),
        Platform("aarch64-linux", None, "aarch64-linux-gnu.2.28", "manylinux_2_28_aarch64", "linux"),
        Platform("x86_64-windows", "win64", "x86_64-windows-gnu", "win_amd64", "windows"),
        Platform("aarch64-darwin", "darwin64", "aarch64-macos.11.0", "macosx_11_0_arm64", "darwin"),
    )
}


def host_platform() -> Platform | None:
    """This machine's platform among :data:`PLATFORMS`, or None."""
    import platform

    machine = {"amd64": "x86_64", "arm64": "aarch64"}.get(platform.machine().lower(), platform.machine().lower())
    system = {"win32": "windows"}.get(sys.platform, sys.platform)
    return PLATFORMS.get(f"{machine}-{system}")


def parse_platforms(text: str | Sequence[str] | None, fmi_version: int = 2, with_host: bool = False) -> tuple[Platform, ...]:
    """The platforms of ``text``: None (this machine's), ``"all"`` (every platform ``fmi_version`` has a
    folder for) or a comma list of FMI 3.0 platform tuples, first this machine's when ``with_host``;
    :class:`ValueError` naming what is allowed."""
    host = host_platform()
    if with_host and text is not None:
        rest = parse_platforms(text, fmi_version)
        return rest if host is None or host in rest else (host, *rest)
    if text is None:
        if host is None:
            raise ValueError(f"this machine is none of the platforms {', '.join(PLATFORMS)}: name one with --platforms")
        return (host,)
    names = [n.strip() for n in (text.split(",") if isinstance(text, str) else text) if n.strip()]
    if names == ["all"]:
        return tuple(p for p in PLATFORMS.values() if fmi_version == 3 or p.fmi2 is not None)
    unknown = [n for n in names if n not in PLATFORMS]
    if unknown or not names:
        raise ValueError(f"--platforms: unknown platform {', '.join(map(repr, unknown)) or 'none given'}; allowed: all, or a comma list of {', '.join(PLATFORMS)}")
    chosen = tuple(PLATFORMS[n] for n in dict.fromkeys(names))
    for p in chosen:
        p.folder(fmi_version)  # FMI 2.0 has no aarch64 Linux
    return chosen


def cache_root() -> Path:
    """The directory under which compiled artefacts are kept: ``$MSK_COSIM_CACHE`` if set, else
    ``$XDG_CACHE_HOME/msk-cosim`` or ``~/.cache/msk-cosim``."""
    if os.environ.get("MSK_COSIM_CACHE"):
        return Path(os.environ["MSK_COSIM_CACHE"])
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "msk-cosim"


def writable_dir(candidates: list[Path]) -> Path:
    """The first of ``candidates`` that can be created and written."""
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


def _zig() -> list[str] | None:
    """``zig cc`` from PyPI's ziglang, or None when it is not installed."""
    return [sys.executable, "-m", "ziglang", "cc"] if importlib.util.find_spec("ziglang") is not None else None


def compiler(platform: Platform | None = None) -> list[str]:
    """The C compiler's command for ``platform`` (None: this machine): for this machine ``$CC``, else the
    first of ``cc``, ``gcc``, ``clang`` on the path, else ``zig cc``; for another, ``zig cc``.
    :class:`KernelError` if there is none."""
    zig = _zig()
    if platform is None or platform == host_platform():
        for name in ([os.environ["CC"]] if os.environ.get("CC") else []) + ["cc", "gcc", "clang"]:
            found = shutil.which(name)
            if found:
                return [found]
        if zig is not None:
            return zig
        raise KernelError("no C compiler found: the plant's kernel is C, built on first use; pip install ziglang (zig cc), or install gcc or clang (e.g. apt install gcc), or set CC")
    if zig is None:
        raise KernelError(f"building for {platform.name} needs zig cc: pip install ziglang")
    return [*zig, "-target", platform.target]


@functools.cache
def compiler_identity(platform: Platform | None = None) -> str:
    """What names the compiler in a cache key: its command, and zig's version when it is zig."""
    command = compiler(platform)
    if command[0] != sys.executable:
        return Path(command[0]).name
    from importlib.metadata import version

    return " ".join([f"zig {version('ziglang')}", *command[4:]])


def compiler_environment(command: Sequence[str]) -> dict[str, str] | None:
    """The environment to run the compiler ``command`` in: for zig cc, this one with zig's cache where every
    build of this project keeps what zig builds once per target (its C library); None (this one) otherwise."""
    if command[0] != sys.executable:
        return None
    return {**os.environ, "ZIG_GLOBAL_CACHE_DIR": os.environ.get("ZIG_GLOBAL_CACHE_DIR", str(cache_root() / "zig"))}


def _link(platform: Platform | None, libraries: Sequence[Path], rpath: str, target: Path) -> list[str]:
    """The link arguments of a shared library for ``platform`` (None: this machine with its own compiler)."""
    system = platform.system if platform is not None else {"win32": "windows"}.get(sys.platform, sys.platform)
    if platform is None and system == "linux":  # this machine's own compiler, as every build here has always linked
        arguments = [a for library in libraries for a in (f"-L{library.parent}", f"-l:{library.name}")]
        return [*arguments, f"-Wl,-rpath,{rpath}", "-lm"]
    arguments = [str(library) for library in libraries]  # each linker takes a shared library by its file (a DLL itself, too)
    if system == "darwin":
        return [*arguments, f"-Wl,-rpath,{rpath}", f"-Wl,-install_name,@rpath/{target.name}"]
    if system == "windows":
        return arguments
    return [*arguments, f"-Wl,-rpath,{rpath}", "-lm"]


def cflags(platform: Platform | None = None) -> list[str]:
    """:data:`CFLAGS` as a build for ``platform`` (None: this machine) passes them: on Windows without
    ``-fPIC`` (every DLL is position independent)."""
    return [f for f in CFLAGS if not (f == "-fPIC" and platform is not None and platform.system == "windows")]


def compile_shared(sources: list[Path], target: Path, include: list[Path], libraries: list[Path], rpath: str, extra: Sequence[str] = (), platform: Platform | None = None) -> list[str]:
    """Compile C ``sources`` into the shared library ``target`` for ``platform`` (None: this machine) linked
    against ``libraries`` (by file), with ``rpath`` (``$ORIGIN``, ``@loader_path``; none on Windows) and
    ``extra`` arguments; returns the command. Only ``target`` is written beside it (no import library or
    debug database of a Windows build)."""
    if platform is not None and platform == host_platform():
        platform = None  # this machine: its own compiler, if it has one
    command = compiler(platform)
    if command[0] == sys.executable and platform is None:
        platform = host_platform()  # zig cc for this machine links as for any platform
    flags = cflags(platform)
    with tempfile.TemporaryDirectory(prefix="msk-cc-") as tmp:
        built = Path(tmp) / target.name
        full = [*command, *flags, "-shared", *(f"-I{d}" for d in include), *map(str, sources), *extra, "-o", str(built), *_link(platform, libraries, rpath, target)]
        done = subprocess.run(full, check=False, capture_output=True, text=True, env=compiler_environment(command))
        if done.returncode != 0:
            lines = done.stderr.strip().splitlines() or ["(no message)"]
            first = next((line for line in lines if "error" in line), lines[0])
            name = "zig cc" if command[0] == sys.executable else Path(command[0]).name
            raise KernelError(f"compiling {sources[0].name} for {platform.name if platform else 'this machine'} failed ({name} exit {done.returncode}): {first}")
        shutil.move(str(built), str(target))
    full[full.index(str(built))] = str(target)
    return full


def mujoco_include() -> Path:
    """MuJoCo's C headers, shipped in its wheel (``include/mujoco/mujoco.h``); the same for every platform."""
    import mujoco

    return Path(mujoco.__file__).parent / "include"


def _installed_mujoco() -> Path:
    import mujoco

    folder = Path(mujoco.__file__).parent
    candidates = sorted(folder.glob(f"libmujoco.so.{mujoco.__version__}")) + sorted(folder.glob("libmujoco*.so*")) + sorted(folder.glob("*mujoco*.dylib")) + sorted(folder.glob("mujoco*.dll"))
    if not candidates:
        raise ImportError(f"no MuJoCo shared library found beside {mujoco.__file__}")
    return candidates[0]


def _library_member(platform: Platform, version: str) -> str:
    """The path of MuJoCo's shared library inside its wheel for ``platform``."""
    return {"linux": f"mujoco/libmujoco.so.{version}", "windows": "mujoco/mujoco.dll", "darwin": f"mujoco/libmujoco.{version}.dylib"}[platform.system]


def mujoco_library(platform: Platform | None = None) -> Path:
    """MuJoCo's shared library for ``platform`` (None: the one the ``mujoco`` package loaded): for another
    platform, the installed version's, from MuJoCo's wheel for it (``mujoco-core``, else ``mujoco``),
    fetched with pip once into ``cache_root()/mujoco-<version>-<platform>/``."""
    if platform is None or platform == host_platform():
        return _installed_mujoco()
    import mujoco

    version = mujoco.__version__
    member = _library_member(platform, version)
    folder = writable_dir([cache_root(), Path(tempfile.gettempdir()) / "msk-cosim"]) / f"mujoco-{version}-{platform.name}"
    library = folder / Path(member).name
    if library.is_file():
        return library
    with tempfile.TemporaryDirectory(prefix="msk-mujoco-") as tmp:
        reasons = []
        for package in ("mujoco-core", "mujoco"):
            command = [sys.executable, "-m", "pip", "download", "-q", "--no-deps", "--only-binary=:all:", "--platform", platform.wheel, "-d", tmp, f"{package}=={version}"]
            done = subprocess.run(command, check=False, capture_output=True, text=True)
            wheels = sorted(Path(tmp).glob("*.whl"))
            with_library = [w for w in wheels if member in zipfile.ZipFile(w).namelist()]
            if done.returncode == 0 and with_library:
                folder.mkdir(parents=True, exist_ok=True)
                partial = folder / f".{library.name}.{os.getpid()}"
                partial.write_bytes(zipfile.ZipFile(with_library[0]).read(member))
                os.replace(partial, library)
                return library
            lines = [line for line in done.stderr.splitlines() if line.strip() and "is ignored" not in line]
            reasons.append(f"{package}: {lines[-1].strip() if lines else f'no {member} in its wheel'}")
    raise KernelError(f"MuJoCo {version}'s library for {platform.name} could not be fetched (pip download --platform {platform.wheel}; {'; '.join(reasons)})")


def install_name(dylib: Path) -> str:
    """The install name (``LC_ID_DYLIB``) of a 64-bit Mach-O shared library."""
    data = dylib.read_bytes()
    magic, _, _, _, ncmds = struct.unpack_from("<IiiII", data, 0)
    if magic != 0xFEEDFACF:
        raise KernelError(f"{dylib} is not a 64-bit Mach-O library")
    offset = 32
    for _ in range(ncmds):
        command, size = struct.unpack_from("<II", data, offset)
        if command == 0xD:  # LC_ID_DYLIB: its dylib's name starts at the offset it gives
            (name,) = struct.unpack_from("<I", data, offset + 8)
            return data[offset + name : offset + size].split(b"\0", 1)[0].decode()
        offset += size
    raise KernelError(f"{dylib} has no install name (LC_ID_DYLIB)")


def bundled_path(platform: Platform, library: Path) -> str:
    """Where MuJoCo's ``library`` goes in a folder beside a binary for ``platform`` that loads it: its
    file name, or on macOS the path its install name gives below ``@rpath`` (its framework's layout)."""
    if platform.system != "darwin":
        return library.name
    name = install_name(library)
    if not name.startswith("@rpath/"):
        raise KernelError(f"MuJoCo's library for {platform.name} has the install name {name!r}; a bundled library needs one below @rpath/")
    return name.removeprefix("@rpath/")

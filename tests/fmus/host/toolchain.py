"""The C hosts of the tests (``fmi_host.c``, ``loop_host.c``) built for this machine or cross-built with ``zig cc``,
and how to run them here: natively, a Windows x86_64 build under wine, a Linux aarch64 build under qemu-user.

Shared by the tests and the benchmarks. A ``target`` is ``None`` (this machine, x86_64 Linux), ``"x86_64-windows"``
or ``"aarch64-linux"``; what differs between them inside the hosts is in ``host_platform.h``.
"""

from __future__ import annotations

import fcntl
import importlib.util
import os
import shutil
import subprocess
from pathlib import Path, PurePosixPath

from plant.toolchain import PLATFORMS, compiler, compiler_environment

__all__ = ["TARGETS", "build_host", "from_host_path", "host_command", "host_environment", "host_path", "missing_runner"]

#: The cross targets, as FMI 3.0 names their platforms (:data:`plant.toolchain.PLATFORMS`: zig's target for each).
TARGETS = {name: PLATFORMS[name].target for name in ("x86_64-windows", "aarch64-linux")}

#: Where Debian's arm64 C library lives (package libc6-arm64-cross), qemu-aarch64's -L.
AARCH64_SYSROOT = Path("/usr/aarch64-linux-gnu")


def _check(target: str | None) -> None:
    if target is not None and target not in TARGETS:
        raise ValueError(f"target must be None (this machine) or one of {', '.join(TARGETS)}, got {target!r}")


def build_host(source: Path, folder: Path, target: str | None = None) -> Path:
    """The host ``source`` (``fmi_host.c`` or ``loop_host.c``) compiled into ``folder``: with the system C compiler
    for this machine, or with ``zig cc`` (the ``ziglang`` package) for ``target``, as ``folder/<stem>.exe`` on
    Windows (linked against psapi, for the list of loaded modules). Returns the executable."""
    _check(target)
    source, folder = Path(source), Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    exe = folder / (source.stem + (".exe" if target == "x86_64-windows" else ""))
    flags = ["-O2", "-Wall", str(source), "-o", str(exe)]
    if target is None:
        command = ["cc", *flags, "-ldl"]
    else:
        libraries = ["-lpsapi"] if target == "x86_64-windows" else ["-ldl"]  # glibc 2.28 still keeps dlopen in libdl
        command = [*compiler(PLATFORMS[target]), *flags, *libraries]
    subprocess.run(command, check=True, env=compiler_environment(command))  # zig's cache: the FMUs' builds' own
    return exe


def _wine() -> str | None:
    """wine64 where a distribution installs it, else ``wine`` (Debian 12: a script that starts wine64 when
    wine32 is missing; /usr/bin/wine64 does not exist there)."""
    return shutil.which("wine64") or shutil.which("wine")


def missing_runner(target: str | None) -> str | None:
    """Why a host for ``target`` cannot be built and run here, as a sentence (for a test's skip); None when it can."""
    _check(target)
    if target is None:
        return None if shutil.which("cc") else "no C compiler (cc) on PATH"
    if importlib.util.find_spec("ziglang") is None:
        return "the ziglang package (zig cc, the cross compiler) is not installed"
    if target == "x86_64-windows":
        return None if _wine() else "neither wine64 nor wine is on PATH (apt-get install wine wine64)"
    if not shutil.which("qemu-aarch64"):
        return "qemu-aarch64 is not on PATH (apt-get install qemu-user)"
    if not (AARCH64_SYSROOT / "lib" / "ld-linux-aarch64.so.1").is_file():
        return f"no arm64 C library in {AARCH64_SYSROOT} (apt-get install libc6-arm64-cross)"
    return None


def host_command(target: str | None) -> list[str]:
    """What to put before a host built for ``target`` (and its arguments) to run it here: nothing natively,
    wine for Windows, qemu-aarch64 with the arm64 C library for aarch64 Linux."""
    _check(target)
    if target is None:
        return []
    if target == "x86_64-windows":
        wine = _wine()
        if wine is None:
            raise RuntimeError(missing_runner(target))
        return [wine]
    return ["qemu-aarch64", "-L", str(AARCH64_SYSROOT)]


def _wine_prefix() -> Path:
    from plant.compiled import cache_root

    return cache_root() / "wine"


def _quietly(command: list[str], env: dict, timeout: float) -> subprocess.CompletedProcess:
    """``command`` run with no terminal or pipe of ours for it (or what it starts) to keep."""
    return subprocess.run(command, env=env, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=timeout, check=False)


def host_environment(target: str | None, base_env: dict | None = None) -> dict:
    """The environment to run a host built for ``target`` in: ``base_env`` (default: this process's), and for
    Windows wine quiet (WINEDEBUG=-all) in a prefix of this user's own (WINEPREFIX, under the project's cache).

    For Windows this also readies wine, so call it right before the run: the prefix is created on first use
    (wineboot, some 20-90 s; one process at a time) so that no run's timeout pays for it, and wine's server
    and services are started here, apart from the caller's pipes. Started by the host's own wine process they
    would inherit its stdout and stderr and hold them open until they exit, 3 s after the last wine process:
    ``subprocess.run(..., capture_output=True)`` would wait that long after every run, or as long as other
    runs (pytest-xdist's) keep them busy. Started here, they serve the runs that follow within those 3 s.
    """
    _check(target)
    env = dict(os.environ if base_env is None else base_env)
    if target != "x86_64-windows":
        return env
    prefix = _wine_prefix()
    env.update(WINEDEBUG="-all", WINEPREFIX=str(prefix))
    if not (prefix / "system.reg").is_file():
        prefix.parent.mkdir(parents=True, exist_ok=True)
        with open(prefix.parent / "wine.lock", "w") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)  # pytest-xdist's workers: the first creates the prefix, the others wait
            if not (prefix / "system.reg").is_file():
                _quietly([*host_command(target), "wineboot", "--init"], env, 600).check_returncode()
    _quietly([*host_command(target), "cmd", "/c", "exit"], env, 120)
    return env


def host_path(path: Path | str, target: str | None) -> str:
    """``path`` (of this machine) as a host built for ``target`` must receive it: unchanged, or for Windows
    absolute on wine's drive Z: (the root of this machine), ``/tmp/x`` as ``Z:\\tmp\\x``."""
    _check(target)
    if target != "x86_64-windows":
        return str(path)
    return "Z:" + str(Path(path).absolute()).replace("/", "\\")


def from_host_path(text: str, target: str | None) -> Path:
    """A path a host built for ``target`` printed (a "mapped" line's) as a path of this machine: ``Z:\\tmp\\x``
    as ``/tmp/x``; Windows' own folders (``C:\\windows\\system32\\...``) stay as they are, as a POSIX path."""
    _check(target)
    if target != "x86_64-windows":
        return Path(text)
    if text[:3].upper() == "Z:\\":
        return Path(PurePosixPath("/", *text[3:].split("\\")))
    return Path(text.replace("\\", "/"))

"""The native FMUs' Windows binaries run here under wine: the tests' C hosts cross-built for Windows (zig cc)
step each of the nine FMUs' ``win64`` (FMI 2.0) and ``x86_64-windows`` (FMI 3.0) DLLs, which load the MuJoCo
DLL beside them, and run the paper rig's and the arm's 15 s all-native DSC and adaptive DSC loops, with no
Python in the process.

Against the x86_64 Linux binaries of the same FMUs: the Windows build is another compiler's (zig's clang
for MinGW) and calls another C library's mathematics and another MuJoCo build (MSVC's). Measured on this
machine: each FMU's outputs over 300 steps equal to 3e-14 (the muscle-level FMUs and the Reference bit for
bit); over the 15 s loops poses and rates equal to 4e-11 rad (rad/s), every recorded series to 6e-9 in its
own unit. The bounds below leave a margin of more than a hundred."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from cosim.fmucache import project_fmu_dir
from fmus.native import NATIVE_FMUS
from tests.fmus.cross import assert_loop_alike, build_hosts, run_loop, step_fmu
from tests.fmus.host.toolchain import missing_runner

TARGET = "x86_64-windows"
pytestmark = pytest.mark.skipif(missing_runner(TARGET) is not None, reason=f"Windows binaries run here under wine: {missing_runner(TARGET)}")

#: The bounds: each FMU's outputs relative to max(1, |value|); the loops' poses and rates (rad, rad/s);
#: every recorded series relative to 1 + its largest magnitude.
STEP_BOUND, POSE_BOUND, SERIES_BOUND = 1e-12, 1e-8, 1e-6


@pytest.fixture(scope="module")
def hosts(tmp_path_factory) -> dict[str | None, Path]:
    return build_hosts(tmp_path_factory.mktemp("hosts"), TARGET)


@pytest.fixture(scope="module")
def fmu_dirs() -> dict[int, Path]:
    """The paper rig's nine native FMUs with a binary for every platform, FMI 2.0 and 3.0."""
    return {version: project_fmu_dir(native=True, fmi_version=version, platforms="all") for version in (2, 3)}


@pytest.mark.parametrize("version", [2, 3])
@pytest.mark.parametrize("name", NATIVE_FMUS)
def test_each_native_fmus_windows_binary_steps_under_wine_like_its_linux_binary(hosts, fmu_dirs, tmp_path, name, version):
    fmu = fmu_dirs[version] / f"{name}.fmu"
    linux, _ = step_fmu(hosts[None], fmu, tmp_path / "linux", None)
    windows, mapped = step_fmu(hosts[TARGET], fmu, tmp_path / "windows", TARGET)
    assert windows.shape == linux.shape
    np.testing.assert_array_less(np.abs(windows - linux), STEP_BOUND * np.maximum(1.0, np.abs(linux)))
    folder = tmp_path / "windows" / "binaries" / ("win64" if version == 2 else TARGET)
    assert folder / f"{name}.dll" in mapped
    assert (folder / "mujoco.dll" in mapped) == (folder / "mujoco.dll").is_file()
    assert not [m for m in mapped if "python" in m.name.lower()]


@pytest.mark.parametrize("rig, loop", [(rig, loop) for rig in ("paper", "arm") for loop in ("dsc", "adsc")])
def test_the_15_s_loops_of_all_native_fmus_run_from_their_windows_binaries_under_wine_like_on_linux(hosts, tmp_path, rig, loop):
    """FMI 2.0: the loop host for Windows steps every FMU's win64 DLL at its rate in this master's order."""
    friction = ("high" if loop == "adsc" else "low") if rig == "paper" else None
    fmus = project_fmu_dir(rig=rig, native=True, platforms=f"x86_64-linux,{TARGET}")
    ours, rows, recorded, mapped = run_loop(hosts["loop"], tmp_path, TARGET, loop=loop, friction=friction, stop_time=15.0, fmu_dir=fmus, layout="bank", rig=rig)
    assert_loop_alike(ours, rows, recorded, POSE_BOUND, SERIES_BOUND)
    assert sum(m.suffix.lower() == ".dll" and m.parent.name == "win64" for m in mapped) >= 5  # the four FMUs' DLLs and MuJoCo's
    assert not [m for m in mapped if "python" in m.name.lower()]

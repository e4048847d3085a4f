"""The native FMUs' aarch64 Linux binaries run here under qemu-user: the tests' C hosts cross-built for
aarch64 Linux (zig cc, glibc 2.28) step each of the nine FMUs' ``aarch64-linux`` binaries (FMI 3.0: FMI 2.0
names no folder for aarch64 Linux), which load the aarch64 MuJoCo beside them, and run the paper rig's and
the arm's 15 s all-native DSC and adaptive DSC loops, with no Python in the process.

Against the x86_64 Linux binaries of the same FMUs: another compiler's code (zig's clang), another C
library's mathematics and another MuJoCo build. Measured on this machine: each FMU's outputs over 300 steps
equal to 3e-14 (the Plant, the muscle-level FMUs and the Reference bit for bit); over the 15 s loops poses
and rates equal to 3e-10 rad (rad/s), every recorded series to 5e-8 in its own unit (the adaptive laws
integrate the differences). The bounds below leave a margin of twenty or more."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from cosim.fmucache import project_fmu_dir
from fmus.native import NATIVE_FMUS
from tests.fmus.cross import assert_loop_alike, build_hosts, run_loop, step_fmu
from tests.fmus.host.toolchain import missing_runner

TARGET = "aarch64-linux"
pytestmark = pytest.mark.skipif(missing_runner(TARGET) is not None, reason=f"aarch64 binaries run here under qemu-user: {missing_runner(TARGET)}")

#: The bounds: each FMU's outputs relative to max(1, |value|); the loops' poses and rates (rad, rad/s);
#: every recorded series relative to 1 + its largest magnitude.
STEP_BOUND, POSE_BOUND, SERIES_BOUND = 1e-12, 1e-8, 1e-6


@pytest.fixture(scope="module")
def hosts(tmp_path_factory) -> dict[str | None, Path]:
    return build_hosts(tmp_path_factory.mktemp("hosts"), TARGET)


@pytest.fixture(scope="module")
def fmu_dir() -> Path:
    """The paper rig's nine native FMI 3.0 FMUs with a binary for every platform."""
    return project_fmu_dir(native=True, fmi_version=3, platforms="all")


@pytest.mark.parametrize("name", NATIVE_FMUS)
def test_each_native_fmus_aarch64_binary_steps_under_qemu_like_its_x86_64_binary(hosts, fmu_dir, tmp_path, name):
    fmu = fmu_dir / f"{name}.fmu"
    x86_64, _ = step_fmu(hosts[None], fmu, tmp_path / "x86_64", None)
    aarch64, mapped = step_fmu(hosts[TARGET], fmu, tmp_path / "aarch64", TARGET)
    assert aarch64.shape == x86_64.shape
    np.testing.assert_array_less(np.abs(aarch64 - x86_64), STEP_BOUND * np.maximum(1.0, np.abs(x86_64)))
    folder = tmp_path / "aarch64" / "binaries" / TARGET
    assert folder / f"{name}.so" in mapped
    mujoco = sorted(folder.glob("libmujoco.so*"))
    assert all(m in mapped for m in mujoco)
    assert not [m for m in mapped if "python" in m.name.lower()]


@pytest.mark.parametrize("rig, loop", [(rig, loop) for rig in ("paper", "arm") for loop in ("dsc", "adsc")])
def test_the_15_s_loops_of_all_native_fmus_run_from_their_aarch64_binaries_under_qemu_like_on_x86_64(hosts, tmp_path, rig, loop):
    """FMI 3.0: the loop host for aarch64 steps every FMU's aarch64-linux binary at its rate in this master's order."""
    friction = ("high" if loop == "adsc" else "low") if rig == "paper" else None
    fmus = project_fmu_dir(rig=rig, native=True, fmi_version=3, platforms=f"x86_64-linux,{TARGET}")
    ours, rows, recorded, mapped = run_loop(hosts["loop"], tmp_path, TARGET, loop=loop, friction=friction, stop_time=15.0, fmu_dir=fmus, layout="bank", rig=rig)
    assert_loop_alike(ours, rows, recorded, POSE_BOUND, SERIES_BOUND)
    assert sum(m.parent.name == TARGET for m in mapped) >= 5  # the four FMUs' binaries and MuJoCo's
    assert not [m for m in mapped if "python" in m.name.lower()]

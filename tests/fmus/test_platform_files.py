"""The native FMUs for every desktop platform (cosim build --native --platforms all): nine FMUs, FMI 2.0 and 3.0,
each with a binary per platform and MuJoCo's library for that platform beside it where the model loads one,
valid; the macOS binaries, which cannot run here, checked as files (LIEF); and the kernel and the FMUs built
on a machine with no C compiler of its own (zig cc).

The Windows and aarch64 Linux binaries run under wine and qemu-user in test_platform_windows.py and
test_platform_aarch64.py."""

from __future__ import annotations

import os
import subprocess
import sys
import zipfile
from pathlib import Path, PurePosixPath

import pytest
from fmpy import read_model_description, supported_platforms
from fmpy.validation import validate_fmu

from cosim.cli import main
from cosim.fmucache import project_fmu_dir
from fmus.native import CENTRAL_FMUS, NATIVE_FMUS
from plant.toolchain import PLATFORMS, cache_root, parse_platforms

lief = pytest.importorskip("lief", reason="LIEF checks the macOS binaries as files (the test extra)")

#: The FMUs that load MuJoCo (the plant's kernel and the central laws' model terms).
WITH_MUJOCO = ("Plant", *CENTRAL_FMUS)
#: What every arm64 macOS has: its libraries (in the dyld shared cache) and its frameworks.
SYSTEM = ("/usr/lib/", "/System/Library/")
#: The FMI functions an FMU of each version exports (a sample of each group the standard defines).
FMI_FUNCTIONS = {
    2: ("fmi2Instantiate", "fmi2DoStep", "fmi2GetReal", "fmi2SetReal", "fmi2GetFMUstate", "fmi2SerializeFMUstate", "fmi2FreeInstance", "fmi2GetVersion"),
    3: ("fmi3InstantiateCoSimulation", "fmi3DoStep", "fmi3GetFloat64", "fmi3SetInt32", "fmi3GetFMUState", "fmi3SerializeFMUState", "fmi3FreeInstance", "fmi3GetVersion"),
}


@pytest.fixture(scope="module")
def every_platform() -> dict[int, Path]:
    """The paper rig's nine native FMUs for every platform, FMI 2.0 (three) and FMI 3.0 (four)."""
    return {version: project_fmu_dir(native=True, fmi_version=version, platforms="all") for version in (2, 3)}


@pytest.mark.parametrize("version", [2, 3])
def test_every_native_fmu_carries_a_binary_for_each_platform_and_mujoco_beside_it(every_platform, version):
    platforms = parse_platforms("all", version)
    assert [p.name for p in platforms] == (["x86_64-linux", "x86_64-windows", "aarch64-darwin"] if version == 2 else list(PLATFORMS))
    for name in NATIVE_FMUS:
        fmu = every_platform[version] / f"{name}.fmu"
        with zipfile.ZipFile(fmu) as archive:
            names = set(archive.namelist())
            build = archive.read("sources/BUILD.txt").decode()
        for p in platforms:
            folder = f"binaries/{p.folder(version)}"
            assert f"{folder}/{name}{p.suffix}" in names, f"{name}: no {p.name} binary"
            mujoco = {n for n in names if n.startswith(folder) and "mujoco" in n.lower()}
            assert bool(mujoco) == (name in WITH_MUJOCO), f"{name} on {p.name}: {sorted(mujoco)}"
            assert f"{p.name}: " in build
        assert {n.split("/")[1] for n in names if n.startswith("binaries/")} == {p.folder(version) for p in platforms}
        assert ("documentation/licenses/mujoco/LICENSE" in names) == (name in WITH_MUJOCO), f"{name} redistributes MuJoCo without its licence"
        assert validate_fmu(str(fmu)) == [], name
        assert set(supported_platforms(str(fmu))) >= {"linux64", "win64", "darwin64"}
        if version == 3:
            with zipfile.ZipFile(fmu) as archive:
                description = archive.read("sources/buildDescription.xml").decode()
            assert all(f'platform="{p.name}"' in description for p in platforms)


def test_the_platforms_builds_model_descriptions_are_the_single_platform_builds(every_platform):
    """A binary more changes nothing of the model: the variables, the GUID (the instantiation token) are the same."""
    for version in (2, 3):
        single = project_fmu_dir(native=True, fmi_version=version)
        for name in ("Plant", "DSC", "DSCMuscles"):
            md, md1 = read_model_description(every_platform[version] / f"{name}.fmu"), read_model_description(single / f"{name}.fmu")
            assert md.guid == md1.guid
            assert [(v.name, v.valueReference, v.start) for v in md.modelVariables] == [(v.name, v.valueReference, v.start) for v in md1.modelVariables]


def _resolve(install_name: str, binary: str, rpaths: list[str]) -> list[str]:
    """The paths inside the FMU's binaries folder that dyld would try for ``install_name`` of ``binary``."""
    here = PurePosixPath(binary).parent
    if install_name.startswith("@rpath/"):
        return [str(PurePosixPath(r.replace("@loader_path", str(here))) / install_name.removeprefix("@rpath/")) for r in rpaths]
    if install_name.startswith("@loader_path/"):
        return [str(here / install_name.removeprefix("@loader_path/"))]
    return [install_name]


@pytest.mark.parametrize("version", [2, 3])
def test_each_macos_binary_is_a_signed_arm64_dylib_exporting_fmi_whose_libraries_resolve_inside_the_fmu(every_platform, version, tmp_path):
    """macOS on Apple silicon loads only signed code: every Mach-O in binaries/darwin64 (aarch64-darwin) is
    arm64, carries a code signature, and every library it loads outside the system's own resolves, through
    its run paths (@loader_path), to a file inside the FMU; the model's binary exports the FMI functions."""
    folder = PLATFORMS["aarch64-darwin"].folder(version)
    for name in NATIVE_FMUS:
        with zipfile.ZipFile(every_platform[version] / f"{name}.fmu") as archive:
            archive.extractall(tmp_path / name)
        root = tmp_path / name
        inside = {str(p.relative_to(root)) for p in root.rglob("*") if p.is_file()}
        machos = sorted(n for n in inside if n.startswith(f"binaries/{folder}/"))
        assert f"binaries/{folder}/{name}.dylib" in machos
        for member in machos:
            binary = lief.MachO.parse(str(root / member)).at(0)
            assert binary.header.cpu_type == lief.MachO.Header.CPU_TYPE.ARM64, member
            assert binary.header.file_type == lief.MachO.Header.FILE_TYPE.DYLIB, member
            assert binary.has_code_signature, f"{member} is not signed"
            rpaths = [command.path for command in binary.rpaths]
            own = binary.get(lief.MachO.LoadCommand.TYPE.ID_DYLIB).name
            for library in (lib.name for lib in binary.libraries if lib.name != own):
                if library.startswith(SYSTEM):
                    continue
                tried = _resolve(library, member, rpaths)
                assert any(t in inside for t in tried), f"{member} loads {library}: none of {tried} is in the FMU"
            if member.endswith(f"/{name}.dylib"):
                exported = {s.name.removeprefix("_") for s in binary.exported_symbols}
                assert set(FMI_FUNCTIONS[version]) <= exported, f"{member} exports {sorted(exported)[:8]}"
                assert not [s for s in exported if s.startswith(("msk_", "mj_", "random_"))], "only the FMI functions are exported"
                assert own == f"@rpath/{name}.dylib"


def test_the_platforms_option_says_what_is_allowed(capsys):
    assert main(["build", "--native", "--platforms", "x86_64-linux,solaris", "--out", "unused"]) == 2
    assert capsys.readouterr().err.strip() == "error: --platforms: unknown platform 'solaris'; allowed: all, or a comma list of x86_64-linux, aarch64-linux, x86_64-windows, aarch64-darwin"
    assert main(["build", "--native", "--platforms", "aarch64-linux", "--out", "unused"]) == 2
    assert capsys.readouterr().err.strip() == "error: FMI 2.0 has no binaries folder for aarch64-linux: build it as FMI 3.0 (--fmi 3)"
    assert main(["build", "--platforms", "all", "--out", "unused"]) == 2
    assert "--platforms names the native FMUs' platforms (add --native)" in capsys.readouterr().err
    assert not Path("unused").exists()


def test_the_kernel_and_a_native_fmu_build_with_no_c_compiler_on_the_path_and_compute_the_same(tmp_path):
    """No cc, gcc or clang: zig cc (the ziglang dependency) builds the kernel and the native Plant FMU; the
    kernel's plant steps as the system compiler's build does, to the bit."""
    probe = (
        "import hashlib, numpy as np, plant\n"
        "from plant import toolchain\n"
        "p = plant.Plant('paper')\n"
        "for _ in range(2000): p.step(np.array([3.0, -2.0, 1.0, 0.5, -1.0]), 1e-3)\n"
        "print(toolchain.compiler_identity().split()[0], hashlib.sha256(p.x.tobytes()).hexdigest(), repr(float(p.x[0])))\n"
    )
    here = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True).stdout.split()
    # a cache of its own (the kernel built anew), zig's own cache shared (its C library for this machine, built once)
    bare = {"HOME": os.environ.get("HOME", str(tmp_path)), "PATH": str(tmp_path / "nothing"), "MSK_COSIM_CACHE": str(tmp_path / "cache")}
    bare["ZIG_GLOBAL_CACHE_DIR"] = os.environ.get("ZIG_GLOBAL_CACHE_DIR", str(cache_root() / "zig"))
    zig = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, env=bare)
    assert zig.returncode == 0, zig.stderr[-2000:]
    assert zig.stdout.split()[0] == "zig" and here[0] != "zig"
    assert zig.stdout.split()[1:] == here[1:]
    build = [sys.executable, "-c", f"from fmus.native import build_native; print(build_native({str(tmp_path / 'fmus')!r}, names=('Plant',))[0])"]
    done = subprocess.run(build, capture_output=True, text=True, env=bare)
    assert done.returncode == 0, done.stderr[-2000:]
    with zipfile.ZipFile(tmp_path / "fmus" / "Plant.fmu") as archive:
        assert "ziglang cc" in archive.read("sources/BUILD.txt").decode()
    assert validate_fmu(str(tmp_path / "fmus" / "Plant.fmu")) == []


def test_export_ssp_and_export_osp_pack_the_fmus_of_every_platform(every_platform, tmp_path):
    """``--platforms`` where FMUs are built for a loop: the SSP archive and the OSP folder carry the FMUs with every platform's binaries."""
    ssp = tmp_path / "dsc.ssp"
    assert main(["export-ssp", "dsc", str(ssp), "--layout", "bank", "--native", "--platforms", "all"]) == 0
    with zipfile.ZipFile(ssp) as archive:
        packed = [n for n in archive.namelist() if n.endswith(".fmu")]
        for name in packed:
            (tmp_path / Path(name).name).write_bytes(archive.read(name))
    assert len(packed) == 4
    assert all(set(supported_platforms(str(tmp_path / Path(n).name))) >= {"linux64", "win64", "darwin64"} for n in packed)
    assert main(["export-osp", "dsc", str(tmp_path / "osp"), "--native", "--platforms", "x86_64-linux,x86_64-windows"]) == 0
    written = sorted((tmp_path / "osp").glob("*.fmu"))
    assert written and all("win64" in supported_platforms(str(f)) for f in written)

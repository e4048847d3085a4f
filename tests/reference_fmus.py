"""The Modelica Reference FMUs (vendored under tests/data/reference_fmus), built once per source hash with cmake."""

from __future__ import annotations

import hashlib
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

from cosim.fmucache import _publish
from plant.compiled import cache_root

SOURCES = Path(__file__).resolve().parent / "data" / "reference_fmus"
MODELS = ("BouncingBall", "Dahlquist", "Feedthrough", "Resource", "Stair", "VanDerPol")
#: The models their CMake project adds for FMI 3.0 (Clocks: Scheduled Execution only; StateSpace: array variables).
MODELS_3 = (*MODELS, "Clocks", "Roberts", "StateSpace")


def reference_fmus(fmi_version: int = 2) -> Path:
    """A folder with ``<Model>.fmu`` for every model of :data:`MODELS` (FMI 2.0, linux64) or, with ``fmi_version=3``,
    of :data:`MODELS_3` (FMI 3.0, x86_64-linux), built on first use."""
    models = MODELS_3 if fmi_version == 3 else MODELS
    files = sorted(p for p in SOURCES.rglob("*") if p.is_file())
    digest = hashlib.sha256(b"".join(str(p.relative_to(SOURCES)).encode() + p.read_bytes() for p in files)).hexdigest()[:16]
    target = cache_root() / f"reference-fmus{'' if fmi_version == 2 else f'-fmi{fmi_version}'}-{digest}"
    if all((target / f"{m}.fmu").is_file() for m in models):
        return target
    beside = Path(sys.executable).parent / "cmake"  # the test extra's cmake, in a venv not on PATH
    cmake = str(beside) if beside.is_file() else shutil.which("cmake")
    assert cmake, "cmake builds the Reference FMUs for these tests (it is in the test extra: pip install -e '.[test]')"

    def fill(staging: Path) -> None:
        with tempfile.TemporaryDirectory(prefix="reference-fmus-") as tmp:
            build = Path(tmp) / "build"
            # Resource's strncpy(..., 4096) into a 4096-byte buffer is a warning that their -Werror makes fatal under FMI 3.0's headers
            flags = ["-DCMAKE_C_FLAGS=-Wno-error=stringop-truncation"] if fmi_version == 3 else []
            subprocess.run([cmake, "-S", str(SOURCES), "-B", str(build), f"-DFMI_VERSION={fmi_version}", "-DCMAKE_BUILD_TYPE=Release", *flags], check=True, capture_output=True)
            subprocess.run([cmake, "--build", str(build), "-j2"], check=True, capture_output=True)
            for m in models:
                shutil.copy2(build / "fmus" / f"{m}.fmu", staging / f"{m}.fmu")

    _publish(target, fill)  # built beside the target and renamed into place, as the project's FMUs are
    return target

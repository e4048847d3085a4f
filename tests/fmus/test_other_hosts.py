"""The FMUs outside this project's master: a C host, and a fresh venv with only their requirements."""

import os
import shutil
import subprocess
import sys
import sysconfig
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description

HOST_SOURCE = Path(__file__).parent / "host" / "fmi_host.c"


def libpython() -> Path:
    return Path(sysconfig.get_config_var("LIBDIR")) / sysconfig.get_config_var("INSTSONAME")


@pytest.fixture(scope="module")
def host(tmp_path_factory) -> Path:
    if shutil.which("gcc") is None or not libpython().is_file():
        pytest.skip("needs gcc and a shared libpython")
    exe = tmp_path_factory.mktemp("host") / "fmi_host"
    subprocess.run(["gcc", "-O1", "-Wall", "-Werror", "-o", str(exe), str(HOST_SOURCE), "-ldl"], check=True)
    return exe


def host_environment() -> dict:
    """What a non-Python host needs for a pythonfmu FMU on Linux: libpython preloaded, and where Python and the requirements live."""
    env = {k: v for k, v in os.environ.items() if not k.startswith("PYTHON")}
    env["LD_PRELOAD"] = str(libpython())
    env["PYTHONHOME"] = sys.base_prefix
    env["PYTHONPATH"] = os.pathsep.join(p for p in sys.path if p.endswith("site-packages"))
    return env


CASES = {
    ("paper", "Plant"): ({"v[1]": 1.2, "v[2]": 0.3, "v[4]": 0.0}, [f"alpha[{k}]" for k in range(1, 5)] + [f"f[{i}]" for i in range(1, 6)], 1e-3, 500),
    ("paper", "DSCMuscle"): ({"phi1": 12.0, "phi2_ffw": 0.1, "f": 10.0, "theta_dot": 0.2}, ["v"], 1e-3, 200),
    ("arm", "Plant"): ({"v[1]": 1.2, "v[6]": 0.8, "v[8]": 0.0}, [f"alpha[{k}]" for k in range(1, 6)] + [f"f[{i}]" for i in range(1, 10)], 1e-3, 500),
    ("arm", "DSC"): ({"alpha[5]": 0.1, "omega[4]": 0.2, "f[6]": 12.0}, [f"phi1[{i}]" for i in range(1, 10)], 5e-3, 100),
}


@pytest.mark.parametrize("rig, name", sorted(CASES))
def test_c_host_runs_the_fmu_like_fmpy_and_exits_cleanly(fmu_dir, arm_fmu_dir, host, tmp_path, open_slave, rig, name):
    inputs, outputs, step, n = CASES[rig, name]
    folder = fmu_dir if rig == "paper" else arm_fmu_dir
    fmu = folder / f"{name}.fmu"
    md = read_model_description(fmu)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzipped = tmp_path / name
    with zipfile.ZipFile(fmu) as z:
        z.extractall(unzipped)
    argv = [
        str(host),
        str(unzipped),
        md.coSimulation.modelIdentifier,
        md.guid,
        repr(step),
        str(n),
        ",".join(str(vr[k]) for k in inputs),
        ",".join(repr(v) for v in inputs.values()),
        ",".join(str(vr[k]) for k in outputs),
    ]
    done = subprocess.run(argv, env=host_environment(), capture_output=True, text=True, timeout=300, cwd=tmp_path)
    assert done.returncode == 0, done.stderr[-2000:]
    from_host = [float(x) for x in done.stdout.strip().split(",")]

    s = open_slave(name, folder=folder)
    s.initialize(inputs)
    for k in range(n):
        s.set(inputs)
        s.slave.doStep(k * step, step)
    np.testing.assert_allclose(from_host, s.get(outputs), rtol=0, atol=1e-12)


def test_fmus_run_with_fmpy_simulate_in_a_venv_holding_only_their_requirements(fmu_dir, arm_fmu_dir, tmp_path):
    fmus = sorted(fmu_dir.glob("*.fmu")) + sorted(arm_fmu_dir.glob("*.fmu"))  # the paper rig's and the arm's
    requirements = set()
    for fmu in fmus:
        with zipfile.ZipFile(fmu) as z:
            requirements |= set(z.read("resources/requirements.txt").decode().split())
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
    python = venv / "bin" / "python"
    # the host (fmpy) and the FMUs' own requirements, not this project
    subprocess.run([str(python), "-m", "pip", "install", "-q", "fmpy", *sorted(requirements)], check=True, timeout=900)
    env = {k: v for k, v in os.environ.items() if not k.startswith("PYTHON")}
    probe = subprocess.run([str(python), "-c", "import plant"], capture_output=True, env=env, cwd=tmp_path)
    assert probe.returncode != 0  # the project is not importable there
    for fmu in fmus:
        out = tmp_path / f"{fmu.parent.name}-{fmu.stem}.csv"
        done = subprocess.run(
            [str(venv / "bin" / "fmpy"), "simulate", str(fmu), "--stop-time", "1", "--output-file", str(out)],
            capture_output=True,
            text=True,
            env=env,
            cwd=tmp_path,
            timeout=600,
        )
        assert done.returncode == 0, f"{fmu}: {done.stdout[-1000:]} {done.stderr[-2000:]}"
        rows = out.read_text().strip().splitlines()
        assert len(rows) > 10 and "nan" not in out.read_text().lower(), fmu.name

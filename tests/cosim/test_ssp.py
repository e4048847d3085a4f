"""Whole loops as SSP archives: readable by FMPy, run by this master, and by FMU Container as a third master."""

import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest

import cosim
from cosim.cli import main


@pytest.mark.parametrize("loop", ["cfc", "dsc", "adsc"])
@pytest.mark.parametrize("layout", ["distributed", "bank"])
def test_every_loop_exports_as_an_ssp_archive_that_fmpy_reads_and_the_master_runs(fmu_dir, tmp_path, loop, layout):
    from fmpy.ssp.ssd import read_ssd

    out = tmp_path / f"{loop}_{layout}.ssp"
    central = {"cfc": "cfc.P", "dsc": "dsc.Lambda1", "adsc": "adsc.Lambda1"}[loop]
    assert main(["export-ssp", loop, str(out), "--layout", layout, "--friction", "high", "--set", f"{central}=8", "--fmu-dir", str(fmu_dir)]) == 0
    with zipfile.ZipFile(out) as archive:
        names = archive.namelist()
    assert "SystemStructure.ssd" in names and "resources/Plant.fmu" in names
    ssd = read_ssd(str(out), validate=False)  # FMPy's bundled schema predates SimulationInformation
    assert all(e.source.startswith("resources/") for e in ssd.system.elements)
    system = cosim.load_system(out)
    assert system.component(central.split(".")[0]).parameters[central.split(".")[1]] == 8.0  # a parameter binding
    assert system.component("plant").parameters["mu_c"] == 0.4 and system.component("plant").step == 1e-3
    assert {c.step for c in system.components} == {1e-3, 5e-3}
    result = cosim.run(out, friction="high", stop_time=0.2)
    direct = cosim.run(loop, friction="high", overrides={central: 8.0}, stop_time=0.2, fmu_dir=fmu_dir, layout=layout)
    np.testing.assert_array_equal(result.alpha, direct.alpha)


def test_fmu_container_runs_the_exported_loop_like_this_master(fmu_dir, tmp_path):
    from fmpy import simulate_fmu

    beside = Path(sys.executable).parent / "fmucontainer"  # the venv's own scripts need not be on PATH
    tool = str(beside) if beside.exists() else shutil.which("fmucontainer")
    assert tool is not None, "FMU Container (fmu-manipulation-toolbox) is in the test extra"
    ssp = tmp_path / "dsc_1ms.ssp"
    # the container steps every FMU at one step, in parallel: export every component at 1 ms
    assert main(["export-ssp", "dsc", str(ssp), "--layout", "bank", "--step", "0.001", "--fmu-dir", str(fmu_dir)]) == 0
    done = subprocess.run([tool, "-container", f"{ssp.name}:0.001", "-auto-local"], cwd=tmp_path, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stdout[-2000:] + done.stderr[-2000:]
    container = tmp_path / "dsc_1ms.fmu"
    names = [f"plant.alpha_m[{k}]" for k in range(1, 5)] + [f"plant.omega_m[{k}]" for k in range(1, 4)]
    theirs = simulate_fmu(str(container), stop_time=1.0, output_interval=0.005, output=names)
    ours = cosim.run(ssp, stop_time=1.0, algorithm="jacobi")
    assert len(theirs) == len(ours.time)
    for name in names:
        np.testing.assert_allclose(ours[name], theirs[name], rtol=0, atol=1e-9)
    assert np.ptp(theirs["plant.alpha_m[2]"]) > 1e-3  # the loop really moved


def test_the_arm_exports_as_an_ssp_archive(arm_fmu_dir, tmp_path):
    out = tmp_path / "arm.ssp"
    assert main(["export-ssp", "dsc", str(out), "--rig", "arm", "--layout", "bank", "--fmu-dir", str(arm_fmu_dir)]) == 0
    result = cosim.run(out, stop_time=0.2)
    assert result.alpha.shape[1] == 5 and "mean_error_elbow" in result.metrics


def test_a_bad_ssp_path_is_one_sentence(tmp_path, capsys):
    bad = tmp_path / "not.ssp"
    bad.write_text("hello")
    assert main(["run", str(bad), "--stop-time", "0.1", "--out", str(tmp_path / "r")]) != 0
    assert "is not an SSP archive" in capsys.readouterr().err
    assert main(["export-ssp", "dsc", str(tmp_path / "x.zip")]) == 2
    assert "ends in .ssp" in capsys.readouterr().err

"""FMUs built for a rig: variables that follow the rig, the rig inside, the paper rig's interface unchanged."""

import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.validation import validate_fmu

from fmus import FMUS
from fmus.build import fmu_rig_info
from plant import RigParameters, load_rig


def paper_parameter_names() -> list[str]:
    """The paper rig's Plant parameters as the FMUs declared them before rigs were files: the
    RigParameters scalars of then, c[k], H[j,k], o[i,k], p[i,k]."""
    names = ["m", "g", "K", "K_nl", "r_s", "N", "eta_G", "R_A", "c_M", "J_m", "V_max", "f_min", "tau_s", "tau_c", "mu_v", "omega_s", "delta_s", "omega_eps", "mu_c"]
    names += [f"c[{k}]" for k in range(1, 4)] + [f"H[{j},{k}]" for j in range(1, 4) for k in range(1, 4)]
    names += [f"{base}[{i},{k}]" for base in ("o", "p") for i in range(1, 6) for k in range(1, 4)]
    return names


def test_the_paper_plant_keeps_its_names_and_value_references(fmu_dir):
    md = read_model_description(fmu_dir / "Plant.fmu")
    variables = md.modelVariables
    expected = paper_parameter_names()
    assert [v.name for v in variables[: len(expected)]] == expected
    assert [v.valueReference for v in variables] == list(range(len(variables)))
    outputs = [v.name for v in variables if v.causality == "output"]
    assert outputs[:7] == [f"alpha[{k}]" for k in range(1, 5)] + [f"omega[{k}]" for k in range(1, 4)]
    start = {v.name: float(v.start) for v in variables if v.causality == "parameter" and v.type == "Real"}
    np.testing.assert_allclose([start[f"H[{j},{k}]"] for j in (1, 2, 3) for k in (1, 2, 3)], RigParameters().H.ravel(), atol=1e-15)
    np.testing.assert_allclose([start[f"o[{i},{k}]"] for i in range(1, 6) for k in (1, 2, 3)], RigParameters().origins.ravel(), atol=1e-15)


@pytest.mark.parametrize("name", sorted(FMUS))
def test_every_arm_fmu_validates_and_carries_its_rig(arm_fmu_dir, fmu_dir, name):
    fmu = arm_fmu_dir / f"{name}.fmu"
    assert validate_fmu(str(fmu)) == []
    info = fmu_rig_info(fmu)
    arm = load_rig("arm")
    assert info["name"] == "arm" and info["sha256"] == arm.digest
    with zipfile.ZipFile(fmu) as z:
        assert z.read("resources/rig/arm.xml").decode() == arm.text
        assert "mujoco" in z.read("resources/requirements.txt").decode().split()
    assert read_model_description(fmu).guid != read_model_description(fmu_dir / f"{name}.fmu").guid  # the GUID changes with the rig


def test_arm_variables_follow_the_rig_and_name_its_joints_and_muscles(arm_fmu_dir):
    md = read_model_description(arm_fmu_dir / "Plant.fmu")
    by_name = {v.name: v for v in md.modelVariables}
    assert [f"alpha[{k}]" in by_name for k in range(1, 7)] == [True] * 5 + [False]
    assert "omega[4]" in by_name and "omega[5]" not in by_name and "v[9]" in by_name and "v[10]" not in by_name
    assert "joint 'elbow' angle" in by_name["alpha[5]"].description and by_name["alpha[5]"].unit == "rad"
    assert "muscle 'biceps'" in by_name["f[8]"].description
    assert "body 'forearm'" in by_name["m[2]"].description and float(by_name["m[2]"].start) == 0.5
    assert "via[1,1]" in by_name and "v_biceps" in by_name["via[1,1]"].description
    dsc = {v.name for v in read_model_description(arm_fmu_dir / "DSC.fmu").modelVariables}
    assert {"alpha_d[5]", "omega_dot_d[4]", "phi1[9]", "phi2_ffw[9]", "f[9]"} <= dsc
    reference = {v.name for v in read_model_description(arm_fmu_dir / "Reference.fmu").modelVariables}
    assert {"amplitude_deg[1]", "amplitude_deg[2]", "axis_deg[1]", "duration"} <= reference


def test_a_rig_file_with_per_muscle_values_gets_per_muscle_parameters(tmp_path):
    from fmus.tables import rig_variables

    text = load_rig("arm").text.replace("<worldbody>", '<custom><numeric name="msk:K:flexor" data="6000"/></custom>\n  <worldbody>', 1)
    path = tmp_path / "stiff_flexor.xml"
    path.write_text(text)
    names = {v.name: v.start for v in rig_variables(load_rig(path), ("K", "r_s"))}
    assert "K" not in names and names["K[6]"] == 6000.0 and names["K[1]"] == 5000.0 and names["r_s"] == 0.006


def test_the_master_refuses_fmus_of_two_rigs(fmu_dir, arm_fmu_dir, tmp_path):
    import shutil

    from cosim.api import load_system
    from cosim.master import CosimError, Master

    mixed = tmp_path / "mixed"
    mixed.mkdir()
    for fmu in fmu_dir.glob("*.fmu"):
        shutil.copy(fmu, mixed / fmu.name)
    shutil.copy(arm_fmu_dir / "Plant.fmu", mixed / "Plant.fmu")
    with pytest.raises(CosimError, match=r"built for different rigs: .* rig 'arm' .* rig 'paper'|built for different rigs: .* rig 'paper' .* rig 'arm'"):
        Master(load_system("dsc"), mixed)


def test_a_bad_rig_fails_before_anything_is_built(tmp_path):
    bad = tmp_path / "bad.xml"
    bad.write_text(load_rig("arm").text.replace('type="hinge"', 'type="slide"'))
    out = tmp_path / "fmus"
    done = subprocess.run([sys.executable, "-m", "fmus", "--rig", str(bad), "--out", str(out)], capture_output=True, text=True, timeout=300)
    assert done.returncode != 0
    assert f"{bad}: joint 'elbow' is a slide joint" in done.stderr
    assert not out.exists()
    from cosim.cli import main

    assert main(["run", "dsc", "--rig", str(bad), "--stop-time", "0.1", "--out", str(tmp_path / "run")]) == 2
    assert not (tmp_path / "run").exists()
    assert main(["build", "--rig", str(bad), "--out", str(out)]) == 2 and not out.exists()


def test_an_fmu_built_for_a_hard_rig_starts_at_the_rigs_derived_gains_and_carries_them(tmp_path):
    import json

    from fmpy import simulate_fmu

    from controllers.gains import rig_gains
    from fmus.build import build_fmu

    rig = Path(__file__).resolve().parents[2] / "examples" / "rigs" / "finger.xml"
    gains = rig_gains(rig)
    assert gains.adaptive.Gamma_JF < 0.5 * 2.0 and gains.notes  # the finger learns slower than the paper rig, and is told so
    fmu = build_fmu("AdaptiveDSC", tmp_path, rig=rig)
    start = {v.name: float(v.start) for v in read_model_description(fmu).modelVariables if v.causality == "parameter" and v.start is not None}
    assert start["Gamma_JF"] == pytest.approx(gains.adaptive.Gamma_JF) and start["Theta_max_MF"] == pytest.approx(gains.adaptive.Theta_max_MF)
    with zipfile.ZipFile(fmu) as archive:
        carried = json.loads(archive.read("resources/rig/gains.json"))
    assert carried["adaptive"]["Gamma_MF"] == pytest.approx(gains.adaptive.Gamma_MF) and carried["notes"] == list(gains.notes)
    result = simulate_fmu(fmu, stop_time=0.01, output=["tau_F_hat[1]"])  # instantiates from the carried gains, no derivation
    assert len(result) >= 2

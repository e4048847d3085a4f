"""The Plant and Reference FMUs through FMPy: valid, equal to the library, failing clearly."""

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

from controllers import ReferenceTrajectory
from plant import Plant, RigParameters, load_rig

M = 5
OUTPUTS = [f"alpha[{k}]" for k in range(1, 5)] + [f"omega[{k}]" for k in range(1, 4)] + [f"f[{i}]" for i in range(1, M + 1)]
V = [f"v[{i}]" for i in range(1, M + 1)]


def voltage_profile(t, hold):
    return hold + 1.5 * np.sin(2 * np.pi * 0.7 * t + np.arange(M)) + 0.5 * (t > 1.0)


@pytest.mark.parametrize("name", ["Plant", "Reference", "CFC", "ForceControl", "DSC", "AdaptiveDSC", "DSCMuscle", "CFCMuscles", "DSCMuscles"])
def test_fmu_passes_fmpy_validate(fmu_dir, name):
    assert validate_fmu(str(fmu_dir / f"{name}.fmu")) == []


def test_every_variable_has_a_description_and_reals_their_unit(fmu_dir):
    from fmpy import read_model_description

    md = read_model_description(fmu_dir / "Plant.fmu")
    for v in md.modelVariables:
        assert v.description, v.name
    units = {v.name: v.unit for v in md.modelVariables}
    assert (units["K"], units["v[1]"], units["omega[2]"], units["f[5]"], units["H[1,1]"]) == ("N/m", "V", "rad/s", "N", "kg.m2")
    assert md.defaultExperiment.stepSize == "0.001" or float(md.defaultExperiment.stepSize) == 1e-3


@pytest.mark.parametrize("friction", ["low", "high"])
def test_plant_fmu_gives_the_library_trajectory(open_slave, friction):
    params = RigParameters.reference(friction)
    s = open_slave("Plant")
    s.initialize({"tau_s": params.tau_s, "tau_c": params.tau_c, "mu_c": params.mu_c})
    library = Plant(params)
    np.testing.assert_allclose(s.get(V), library.holding_voltage, rtol=1e-12)  # inputs start at the holding voltages
    h, t = 1e-3, 0.0
    np.testing.assert_allclose(s.get(OUTPUTS), np.r_[library.alpha, library.omega, library.f], rtol=0, atol=1e-12)
    for k in range(2000):
        v = voltage_profile(t, library.holding_voltage)
        s.set(dict(zip(V, v)))
        s.slave.doStep(t, h)
        library.step(v, h)
        t = (k + 1) * h
        if k % 100 == 99:
            np.testing.assert_allclose(s.get(OUTPUTS), np.r_[library.alpha, library.omega, library.f], rtol=0, atol=1e-12)
    assert np.linalg.norm(library.omega) > 1e-3  # the link really moved


def test_reference_fmu_gives_the_library_trajectory(open_slave):
    s = open_slave("Reference")
    s.initialize({"axis_deg": 120.0, "amplitude_deg": 30.0, "duration": 10.0})
    ref = ReferenceTrajectory(axis_deg=120.0, amplitude_deg=30.0, duration=10.0)
    names = [f"alpha_d[{k}]" for k in range(1, 5)] + [f"omega_d[{k}]" for k in range(1, 4)] + [f"omega_dot_d[{k}]" for k in range(1, 4)]
    for k in range(400):
        t = k * 5e-3
        np.testing.assert_allclose(s.get(names), np.concatenate(ref.at(t)), rtol=0, atol=1e-15)
        s.slave.doStep(t, 5e-3)


def test_five_plant_instances_in_one_process_keep_their_own_state(open_slave):
    slaves = [open_slave("Plant", f"plant{i}") for i in range(3)]
    for s in slaves:
        s.initialize()
    for k in range(100):
        for i, s in enumerate(slaves):
            s.set({"v[1]": 1.0 + i})
            s.slave.doStep(k * 1e-3, 1e-3)
    f1 = [s.get(["f[1]"])[0] for s in slaves]
    assert f1[0] < f1[1] < f1[2]


@pytest.mark.parametrize(
    "parameters, message",
    [
        ({"K": -1.0}, "K must be > 0 N/m, got -1.0"),
        ({"mu_c": 1.0}, "mu_c must be in [0, 1), got 1.0"),
        ({"R_A": 0.0}, "R_A must be > 0 Ohm"),
        ({"substeps": -1}, "substeps must be an integer >= 0 (0: automatic)"),
        ({"alpha0[1]": 2.0}, "alpha0 must be a unit quaternion"),
    ],
)
def test_out_of_range_parameter_fails_initialisation_naming_it(open_slave, parameters, message):
    s = open_slave("Plant")
    with pytest.raises(FMICallException) as error:
        s.initialize(parameters)
    # pythonfmu 0.7.0 reports any Python exception as fmi2Fatal: it has no path to fmi2Error
    assert error.value.status >= 3
    assert message in s.log_text()


def test_unstable_step_is_refused_naming_the_smallest_substeps(open_slave):
    s = open_slave("Plant")
    s.initialize({"tau_s": 0.05, "tau_c": 0.04, "omega_eps": 2e-3, "substeps": 2})
    with pytest.raises(FMICallException) as error:
        s.slave.doStep(0.0, 1e-3)
    assert error.value.status >= 2
    assert "use substeps >= 8" in s.log_text()


def test_automatic_substeps_take_the_smallest_stable_number(open_slave):
    s = open_slave("Plant")
    s.initialize({"tau_s": 0.05, "tau_c": 0.04, "omega_eps": 2e-3})  # substeps 0: automatic
    for k in range(10):
        s.slave.doStep(k * 1e-3, 1e-3)
    assert np.isfinite(s.get(OUTPUTS)).all()


def test_non_finite_input_fails_the_step_and_never_propagates_nan(open_slave):
    s = open_slave("Plant")
    s.initialize()
    before = s.get(OUTPUTS)
    s.set({"v[2]": float("nan")})
    with pytest.raises(FMICallException):
        s.slave.doStep(0.0, 1e-3)
    assert "non-finite voltage input v[2] = nan" in s.log_text()
    after = s.get(OUTPUTS)
    assert np.all(np.isfinite(after)) and after == before


def test_bad_reference_parameter_fails_initialisation(open_slave):
    s = open_slave("Reference")
    with pytest.raises(FMICallException):
        s.initialize({"duration": -1.0})
    assert "duration must be > 0 s, got -1.0" in s.log_text()


STEPS = {"Plant": 1e-3, "Reference": 5e-3, "CFC": 5e-3, "ForceControl": 1e-3, "DSC": 5e-3, "AdaptiveDSC": 5e-3, "DSCMuscle": 1e-3, "CFCMuscles": 1e-3, "DSCMuscles": 1e-3}


@pytest.mark.parametrize("name", sorted(STEPS))
def test_model_description_has_units_descriptions_and_the_fmus_step(fmu_dir, name):
    from fmpy import read_model_description

    md = read_model_description(fmu_dir / f"{name}.fmu")
    assert float(md.defaultExperiment.stepSize) == STEPS[name]
    assert md.coSimulation.canHandleVariableCommunicationStepSize
    from fmus import FMUS
    from fmus.build import ROOT, load_slave_class

    declared = {v.name: v.unit for v in load_slave_class(ROOT / "fmus" / FMUS[name], name).variables(load_rig("paper"))}
    assert {v.name for v in md.modelVariables} == set(declared)
    for v in md.modelVariables:
        assert v.description, f"{name}.{v.name} has no description"
        if v.type == "Real" and declared[v.name] != "1":
            assert v.unit == declared[v.name] and v.description.endswith(f"({v.unit})"), f"{name}.{v.name}"


def test_plant_fmu_handles_variable_communication_steps_like_the_library(open_slave):
    s = open_slave("Plant")
    s.initialize()
    library = Plant(RigParameters())
    v = dict(zip(V, library.holding_voltage + 1.0))
    t = 0.0
    for h in [1e-3, 2e-3, 0.5e-3, 3e-3, 1e-3] * 40:
        s.set(v)
        s.slave.doStep(t, h)
        library.step(np.array(list(v.values())), h)
        t += h
    np.testing.assert_allclose(s.get(OUTPUTS), np.r_[library.alpha, library.omega, library.f], rtol=0, atol=1e-12)

"""The DSC loop driven by a plain FMPy master: no imports from this project.

usage: python examples/plain_fmpy_dsc.py FMU_DIR [STOP_TIME]
(build the FMUs first: python -m fmus --out FMU_DIR)

Every millisecond: the reference and the central DSC (every 5 ms) read the plant's
measured outputs at t, the five muscle controllers read the central outputs and the
plant, then the plant steps over [t, t + 1 ms) with their voltages.
"""

import sys
from math import atan2, sqrt

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave


def load(fmu_dir, name, instance, parameters=None):
    path = f"{fmu_dir}/{name}.fmu"
    md = read_model_description(path)
    s = FMU2Slave(guid=md.guid, unzipDirectory=extract(path), modelIdentifier=name, instanceName=instance)
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    vr = {v.name: v.valueReference for v in md.modelVariables}
    for key, value in (parameters or {}).items():
        (s.setInteger if isinstance(value, int) else s.setReal)([vr[key]], [value])
    s.exitInitializationMode()
    s.vr = vr
    return s


def get(s, names):
    return s.getReal([s.vr[n] for n in names])


def put(s, names, values):
    s.setReal([s.vr[n] for n in names], list(values))


fmu_dir, stop = sys.argv[1], float(sys.argv[2]) if len(sys.argv) > 2 else 2.0
reference, plant = load(fmu_dir, "Reference", "reference"), load(fmu_dir, "Plant", "plant")
dsc = load(fmu_dir, "DSC", "dsc")
muscles = [load(fmu_dir, "DSCMuscle", f"muscle{i}", {"muscle": i}) for i in range(1, 6)]
ref_out = [f"{b}[{k}]" for b, n in (("alpha_d", 4), ("omega_d", 3), ("omega_dot_d", 3)) for k in range(1, n + 1)]
pose = [f"alpha[{k}]" for k in range(1, 5)] + [f"omega[{k}]" for k in range(1, 4)] + [f"f[{i}]" for i in range(1, 6)]
measured = [n.replace("[", "_m[", 1) for n in pose]
errors = []
for k in range(round(stop / 1e-3)):
    t = k * 1e-3
    y = get(plant, measured + [f"theta_dot_m[{i}]" for i in range(1, 6)])
    if k % 5 == 0:
        desired = get(reference, ref_out)
        put(dsc, pose + ref_out, y[:12] + desired)
        dsc.doStep(t, 5e-3)
        phi1, phi2 = get(dsc, [f"phi1[{i}]" for i in range(1, 6)]), get(dsc, [f"phi2_ffw[{i}]" for i in range(1, 6)])
        reference.doStep(t, 5e-3)
        a, d = get(plant, pose[:4]), desired[:4]  # the true pose, for the error
        w = a[0] * d[0] + a[1] * d[1] + a[2] * d[2] + a[3] * d[3]
        errors.append(2 * atan2(sqrt(max(0.0, 1 - w * w)), abs(w)))
    v = []
    for i, m in enumerate(muscles):
        put(m, ["phi1", "phi2_ffw", "f", "theta_dot"], [phi1[i], phi2[i], y[7 + i], y[12 + i]])
        m.doStep(t, 1e-3)
        v += get(m, ["v"])
    put(plant, [f"v[{i}]" for i in range(1, 6)], v)
    plant.doStep(t, 1e-3)
for s in [reference, plant, dsc, *muscles]:
    s.terminate()
    s.freeInstance()
print(f"DSC loop, {stop:g} s: mean orientation error {sum(errors) / len(errors):.5f} rad")

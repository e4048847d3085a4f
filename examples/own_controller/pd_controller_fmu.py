"""A user's own controller FMU, written with plain pythonfmu: a PD on the spherical joint with
gravity compensation and minimum-norm force distribution over the reference rig's five muscles.

Inputs alpha[1..4], omega[1..3] (measured), alpha_d[1..4], omega_d[1..3]; outputs f_d[1..5]
(desired muscle forces, N) for this project's ForceControl FMUs.
"""

import numpy as np
import quadprog
from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Real
from pythonfmu.default_experiment import DefaultExperiment

# the reference rig (docs/model.md section 2): origins on the base (world), insertions on the link (body)
_AZ_O, _AZ_P = np.radians([30, 150, 90, 210, 330]), np.radians([80, 100, 90, 210, 330])
ORIGINS = np.column_stack([0.12 * np.cos(_AZ_O), 0.12 * np.sin(_AZ_O), np.full(5, -0.03)])
INSERTIONS = np.column_stack([0.04 * np.cos(_AZ_P), 0.04 * np.sin(_AZ_P), np.full(5, 0.10)])
MASS, COM, G = 1.0, np.array([0.0, 0.0, 0.15]), np.array([0.0, 0.0, -9.81])


def rotation(q):
    w, x, y, z = q / np.linalg.norm(q)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


class PDController(Fmi2Slave):
    author = "an example user"
    description = "PD on the joint with gravity compensation and force distribution"
    default_experiment = DefaultExperiment(start_time=0.0, stop_time=10.0, step_size=5e-3)

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.Kp, self.Kd, self.f_min = 4.0, 0.6, 5.0
        self.u = np.zeros(14)  # alpha, omega, alpha_d, omega_d
        self.u[0] = self.u[7] = 1.0
        self.f_d = np.full(5, 5.0)
        for name in ("Kp", "Kd", "f_min"):
            self.register_variable(Real(name, causality=Fmi2Causality.parameter, variability=Fmi2Variability.tunable))
        names = [f"alpha[{k}]" for k in range(1, 5)] + [f"omega[{k}]" for k in range(1, 4)]
        names += [f"alpha_d[{k}]" for k in range(1, 5)] + [f"omega_d[{k}]" for k in range(1, 4)]
        for k, name in enumerate(names):
            self.register_variable(Real(name, causality=Fmi2Causality.input, getter=lambda k=k: self.u[k], setter=lambda v, k=k: self.u.__setitem__(k, v)))
        for i in range(5):
            self.register_variable(Real(f"f_d[{i + 1}]", causality=Fmi2Causality.output, getter=lambda i=i: self.f_d[i]))

    def do_step(self, current_time, step_size):
        alpha, omega, alpha_d, omega_d = self.u[0:4], self.u[4:7], self.u[7:11], self.u[11:14]
        # body-frame orientation error: vec(alpha^-1 ⊗ alpha_d), scalar part made non-negative
        w, v = alpha[0], -alpha[1:]
        qe = np.concatenate(([w * alpha_d[0] - v @ alpha_d[1:]], w * alpha_d[1:] + alpha_d[0] * v + np.cross(v, alpha_d[1:])))
        dq = qe[1:] if qe[0] >= 0 else -qe[1:]
        R = rotation(alpha)
        tau = self.Kp * 2 * dq + self.Kd * (omega_d - omega) - MASS * np.cross(COM, R.T @ G)
        u = INSERTIONS @ R.T - ORIGINS
        L = np.cross(INSERTIONS, (u / np.linalg.norm(u, axis=1, keepdims=True)) @ R)  # muscle Jacobian
        C = np.hstack([-L, np.eye(5)])  # -L^T f = tau (equalities), f >= f_min
        try:
            self.f_d = quadprog.solve_qp(np.eye(5), np.zeros(5), C, np.concatenate([tau, np.full(5, self.f_min)]), 3)[0]
        except ValueError:
            self.f_d = np.full(5, self.f_min)  # no admissible forces: hold the pretension
        return True

"""Plant FMU: the musculoskeletal plant of docs/model.md section 1 for the rig it is built for (thin slave over :mod:`plant`)."""

from __future__ import annotations

import numpy as np
from pythonfmu.default_experiment import DefaultExperiment

from fmus.slave import TableSlave, Variable
from fmus.tables import rig_from_slave, rig_variables, signal_variables
from plant import Plant as PlantModel
from plant import RigParameters
from plant.faults import FAILURE_MODES, MuscleFailure, SensorNoise, Sensors
from plant.parameters import TENDON_FRICTION

_MODES = {code: name for name, code in FAILURE_MODES.items()}

STEP = 1e-3


class Plant(TableSlave):
    """A skeleton of ball and hinge joints driven by series-elastic muscles (DC motor, gearhead, spindle, spring)."""

    description = "Musculoskeletal plant: ball and hinge joints, series-elastic muscles, Stribeck joint and Coulomb tendon friction"
    default_experiment = DefaultExperiment(start_time=0.0, stop_time=15.0, step_size=STEP)
    feedthrough = False
    uses_rig = True
    input_kind = "voltage input"
    requirements = ("numpy", "scipy", "mujoco")

    @classmethod
    def variables(cls, rig) -> list[Variable]:
        model = PlantModel(rig)  # the equilibrium at the home pose: the inputs' start values
        table = rig_variables(rig)
        table += signal_variables(rig, "alpha0", "pose", "parameter", "1", "initial pose", rig.home)
        table.append(Variable("substeps", "parameter", "1", "RK4 substeps per communication step (0: automatic, the smallest number the RK4 stability bound allows, at least 2)", 0, integer=True))
        table += [
            Variable("noise_force", "parameter", "N", "standard deviation of the force measurement noise", 0.0),
            Variable("noise_omega", "parameter", "rad/s", "standard deviation of the body-rate measurement noise", 0.0),
            Variable("noise_orientation", "parameter", "rad", "standard deviation of the orientation measurement noise (body-frame rotation)", 0.0),
            Variable("noise_spindle", "parameter", "rad/s", "standard deviation of the spindle-velocity measurement noise", 0.0),
            Variable("noise_seed", "parameter", "1", "seed of the measurement noise", 0, integer=True),
            Variable("fail_muscle", "parameter", "1", "muscle that fails (1-based; 0: none)", 0, integer=True),
            Variable("fail_time", "parameter", "s", "time of the failure", 0.0),
            Variable("fail_mode", "parameter", "1", "failure: 1 the tendon snaps (0 N from then on), 2 its force sensor sticks", 1, integer=True),
        ]
        # inputs start at the voltages that hold the rig at rest at its home pose
        table += signal_variables(rig, "v", "muscle", "input", "V", "armature voltage", model.holding_voltage)
        table += signal_variables(rig, "alpha", "pose", "output", "1", "pose")
        table += signal_variables(rig, "omega", "dof", "output", "rad/s", "velocity (ball: body-frame angular velocity)")
        table += signal_variables(rig, "f", "muscle", "output", "N", "force (spring tension)")
        table += signal_variables(rig, "theta_dot", "muscle", "output", "rad/s", "spindle velocity")
        table += signal_variables(rig, "theta", "muscle", "output", "rad", "spindle angle")
        table += signal_variables(rig, "l", "muscle", "output", "m", "length along the muscle path")
        table += signal_variables(rig, "alpha_m", "pose", "output", "1", "measured pose")
        table += signal_variables(rig, "omega_m", "dof", "output", "rad/s", "measured velocity")
        table += signal_variables(rig, "f_m", "muscle", "output", "N", "measured force")
        table += signal_variables(rig, "theta_dot_m", "muscle", "output", "rad/s", "measured spindle velocity")
        table.append(Variable("voltage_noise", "output", "V", "rms over muscles and steps of the step-to-step change of the applied voltages so far"))
        # appended last, so that every earlier value reference stays as it was
        table.append(
            Variable(
                "tendon_friction",
                "parameter",
                "1",
                "reading of eq. 58: 1 loss (the link receives (1 - mu_c) f), 2 coulomb (f (1 + mu_c tanh(l_dot / l_dot_eps)), against the sliding)",
                TENDON_FRICTION[rig.tendon_friction],
                integer=True,
            )
        )
        info = RigParameters.field_info()["l_dot_eps"]
        table.append(Variable("l_dot_eps", "parameter", info["unit"], info["description"], rig.l_dot_eps))
        return table

    def initialize(self) -> None:
        rig = rig_from_slave(self, self.rig).replace(tendon_friction=int(self.value("tendon_friction")), l_dot_eps=self.value("l_dot_eps"))
        mode = int(self.value("fail_mode"))
        if mode not in _MODES:
            raise ValueError(f"fail_mode must be 1 (snap) or 2 (stuck sensor), got {mode}")
        failure = MuscleFailure(int(self.value("fail_muscle")), self.value("fail_time"), _MODES[mode])
        noise = SensorNoise(**{k: self.value(f"noise_{k}") for k in ("force", "omega", "orientation", "spindle")}, seed=int(self.value("noise_seed")))
        substeps = int(self.value("substeps"))
        if substeps < 0:
            raise ValueError(f"substeps must be an integer >= 0 (0: automatic), got {substeps}")
        self.model = PlantModel(rig, alpha0=self.group("alpha0"), substeps=substeps or None, failure=failure)
        self.sensors = Sensors(noise, rig.n_muscles, failure, rig.joints)
        self._v = self.group("v")
        model = self.model
        # the model's arrays are updated in place: the pairs (output view, model view) are made once
        truth = [model.alpha, model.omega, model.f, model.theta_dot]
        self._copies = list(zip((self.group(name) for name in ("alpha", "omega", "f", "theta_dot", "theta", "l")), [*truth, model.theta, model.l]))
        self._measured = [self.group(name) for name in ("alpha_m", "omega_m", "f_m", "theta_dot_m")]
        if self.sensors.exact:
            self._copies += zip(self._measured, truth)
        self._voltage_noise = self.group("voltage_noise")
        self._publish()

    def _publish(self) -> None:
        model = self.model
        for view, values in self._copies:
            np.copyto(view, values)
        if not self.sensors.exact:
            for view, value in zip(self._measured, self.sensors.measure(model.time, model.alpha, model.omega, model.f, model.theta_dot)):
                view[:] = value
        self._voltage_noise[0] = model.voltage_noise

    def step(self, t: float, h: float) -> None:
        self.model.step(self._v, h)
        self._publish()

    def internal_state(self) -> dict:
        model = self.model
        return {"x": model.x.tolist(), "time": model.time, "active": model.active.tolist(), "sensors": self.sensors.state, "dv": model.voltage_statistics}

    def restore_internal_state(self, state: dict) -> None:
        self.model.set_state(state["x"], state["time"], state["active"])
        self.model.set_voltage_statistics(state["dv"])
        self.sensors.set_state(state["sensors"])

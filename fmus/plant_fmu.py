"""Plant FMU: the musculoskeletal rig of SPEC sections 1-2 (thin slave over :mod:`plant`)."""

from __future__ import annotations

from pythonfmu.default_experiment import DefaultExperiment

from fmus.slave import TableSlave, Variable, array_variables
from fmus.tables import rig_parameters, rig_variables
from plant import Plant as PlantModel
from plant import RigParameters
from plant.faults import FAILURE_MODES, MuscleFailure, SensorNoise, Sensors

_MODES = {code: name for name, code in FAILURE_MODES.items()}

STEP = 1e-3
_DEFAULT = RigParameters()


class Plant(TableSlave):
    """One link on a spherical joint driven by five series-elastic muscles (DC motor, gearhead, spindle, spring)."""

    description = "Musculoskeletal plant: spherical joint, five series-elastic muscles, Stribeck joint and Coulomb tendon friction"
    default_experiment = DefaultExperiment(start_time=0.0, stop_time=15.0, step_size=STEP)
    feedthrough = False
    requirements = ("numpy", "scipy", "qpsolvers", "quadprog", "numba", "mujoco")

    @classmethod
    def variables(cls) -> list[Variable]:
        m = _DEFAULT.n_muscles
        table = rig_variables()
        table += array_variables("alpha0", 4, "parameter", "1", "initial orientation quaternion [eta, ex, ey, ez], component {i}", [1.0, 0.0, 0.0, 0.0])
        table.append(Variable("substeps", "parameter", "1", "RK4 substeps per communication step", 2, integer=True))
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
        # inputs start at the voltages that hold the default rig at rest
        table += array_variables("v", m, "input", "V", "armature voltage of muscle {i}", PlantModel(_DEFAULT).holding_voltage)
        table += array_variables("alpha", 4, "output", "1", "link orientation quaternion world<-body [eta, ex, ey, ez], component {i}")
        table += array_variables("omega", 3, "output", "rad/s", "body-frame angular velocity, axis {i}")
        table += array_variables("f", m, "output", "N", "force of muscle {i} (spring tension)")
        table += array_variables("theta_dot", m, "output", "rad/s", "spindle velocity of muscle {i}")
        table += array_variables("theta", m, "output", "rad", "spindle angle of muscle {i}")
        table += array_variables("l", m, "output", "m", "length of muscle {i} (origin to insertion)")
        table += array_variables("alpha_m", 4, "output", "1", "measured orientation quaternion [eta, ex, ey, ez], component {i}")
        table += array_variables("omega_m", 3, "output", "rad/s", "measured body-frame angular velocity, axis {i}")
        table += array_variables("f_m", m, "output", "N", "measured force of muscle {i}")
        table += array_variables("theta_dot_m", m, "output", "rad/s", "measured spindle velocity of muscle {i}")
        table.append(Variable("voltage_noise", "output", "V", "rms over muscles and steps of the step-to-step change of the applied voltages so far"))
        return table

    def initialize(self) -> None:
        params = rig_parameters(self)
        mode = int(self.value("fail_mode"))
        if mode not in _MODES:
            raise ValueError(f"fail_mode must be 1 (snap) or 2 (stuck sensor), got {mode}")
        failure = MuscleFailure(int(self.value("fail_muscle")), self.value("fail_time"), _MODES[mode])
        noise = SensorNoise(*(self.value(f"noise_{k}") for k in ("force", "omega", "orientation", "spindle")), seed=int(self.value("noise_seed")))
        self.model = PlantModel(params, alpha0=self.group("alpha0"), substeps=self.value("substeps"), failure=failure)
        self.sensors = Sensors(noise, params.n_muscles, failure)
        self._v = self.group("v")
        self._outputs = [(self.group(name), name) for name in ("alpha", "omega", "f", "theta_dot", "theta", "l")]
        self._measured = [self.group(name) for name in ("alpha_m", "omega_m", "f_m", "theta_dot_m")]
        self._voltage_noise = self.group("voltage_noise")
        self._publish()

    def _publish(self) -> None:
        model = self.model
        for view, name in self._outputs:
            view[:] = getattr(model, name)
        for view, value in zip(self._measured, self.sensors.measure(model.time, model.alpha, model.omega, model.f, model.theta_dot)):
            view[:] = value
        self._voltage_noise[:] = model.voltage_noise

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

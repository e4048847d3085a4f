"""Plant FMU: the musculoskeletal rig of SPEC sections 1-2 (thin slave over :mod:`plant`)."""

from __future__ import annotations

from pythonfmu.default_experiment import DefaultExperiment

from fmus.slave import TableSlave, Variable, array_variables
from fmus.tables import rig_parameters, rig_variables
from plant import Plant as PlantModel
from plant import RigParameters

STEP = 1e-3
_DEFAULT = RigParameters()


class Plant(TableSlave):
    """One link on a spherical joint driven by five series-elastic muscles (DC motor, gearhead, spindle, spring)."""

    description = "Musculoskeletal plant: spherical joint, five series-elastic muscles, Stribeck joint and Coulomb tendon friction"
    default_experiment = DefaultExperiment(start_time=0.0, stop_time=15.0, step_size=STEP)
    feedthrough = False
    requirements = ("numpy", "scipy", "qpsolvers", "quadprog", "numba")

    @classmethod
    def variables(cls) -> list[Variable]:
        m = _DEFAULT.n_muscles
        table = rig_variables()
        table += array_variables("alpha0", 4, "parameter", "1", "initial orientation quaternion [eta, ex, ey, ez], component {i}", [1.0, 0.0, 0.0, 0.0])
        table.append(Variable("substeps", "parameter", "1", "RK4 substeps per communication step", 2, integer=True))
        # inputs start at the voltages that hold the default rig at rest
        table += array_variables("v", m, "input", "V", "armature voltage of muscle {i}", PlantModel(_DEFAULT).holding_voltage)
        table += array_variables("alpha", 4, "output", "1", "link orientation quaternion world<-body [eta, ex, ey, ez], component {i}")
        table += array_variables("omega", 3, "output", "rad/s", "body-frame angular velocity, axis {i}")
        table += array_variables("f", m, "output", "N", "force of muscle {i} (spring tension)")
        table += array_variables("theta_dot", m, "output", "rad/s", "spindle velocity of muscle {i}")
        table += array_variables("theta", m, "output", "rad", "spindle angle of muscle {i}")
        table += array_variables("l", m, "output", "m", "length of muscle {i} (origin to insertion)")
        return table

    def initialize(self) -> None:
        params = rig_parameters(self)
        substeps = self.value("substeps")
        self.model = PlantModel(params, alpha0=self.group("alpha0"), substeps=substeps)
        self._v = self.group("v")
        self._outputs = [(self.group(name), name) for name in ("alpha", "omega", "f", "theta_dot", "theta", "l")]
        self._publish()

    def _publish(self) -> None:
        model = self.model
        for view, name in self._outputs:
            view[:] = getattr(model, name)

    def step(self, t: float, h: float) -> None:
        self.model.step(self._v, h)
        self._publish()

    def internal_state(self) -> dict:
        return {"x": self.model.x.tolist(), "time": self.model.time}

    def restore_internal_state(self, state: dict) -> None:
        self.model.set_state(state["x"], state["time"])

"""Shared fixtures: an FMPy slave that records its log. ``fmu_dir`` and ``cosim_system`` come from the
project's own pytest plugin (``cosim.pytest_plugin``, installed with the package)."""

from __future__ import annotations

from pathlib import Path

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from cosim.fmi import logging_callbacks, release_log

pytest_plugins = ["pytester"]


class LoggedSlave:
    """An instantiated FMPy ``FMU2Slave`` whose log messages are kept in :attr:`messages`."""

    def __init__(self, fmu: Path, unzip_dir: str, instance_name: str = "instance") -> None:
        self.md = read_model_description(fmu)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.messages: list[str] = []
        self.slave = FMU2Slave(guid=self.md.guid, unzipDirectory=unzip_dir, modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=instance_name)
        self._callbacks = logging_callbacks(self.messages)
        self.slave.instantiate(callbacks=self._callbacks, loggingOn=True)

    def log_text(self) -> str:
        return "\n".join(self.messages)

    def set(self, values: dict[str, float]) -> None:
        reals = {k: v for k, v in values.items() if k != "substeps"}
        if reals:
            self.slave.setReal([self.vr[k] for k in reals], [float(v) for v in reals.values()])
        if "substeps" in values:
            self.slave.setInteger([self.vr["substeps"]], [int(values["substeps"])])

    def get(self, names) -> list[float]:
        return self.slave.getReal([self.vr[n] for n in names])

    def initialize(self, parameters: dict[str, float] | None = None, start_time: float = 0.0) -> None:
        self.slave.setupExperiment(startTime=start_time)
        self.slave.enterInitializationMode()
        if parameters:
            self.set(parameters)
        self.slave.exitInitializationMode()

    def close(self) -> None:
        try:
            self.slave.terminate()
        finally:
            self.slave.freeInstance()
            release_log(self._callbacks)


@pytest.fixture
def open_slave(fmu_dir, tmp_path):
    """Factory: ``open_slave("Plant")`` gives an instantiated :class:`LoggedSlave`, freed at teardown."""
    opened: list[LoggedSlave] = []
    extracted: dict[str, str] = {}

    def factory(name: str, instance_name: str = "instance", folder: Path | None = None) -> LoggedSlave:
        """``folder``: where the FMU is (default: the paper rig's FMUs)."""
        fmu = Path(folder or fmu_dir) / f"{name}.fmu"
        key = str(fmu)
        if key not in extracted:
            extracted[key] = extract(fmu, unzipdir=tmp_path / f"{name}-{len(extracted)}")
        name = key
        s = LoggedSlave(fmu, extracted[key], instance_name)
        opened.append(s)
        return s

    yield factory
    for s in opened:
        try:
            s.close()
        except Exception:
            pass


@pytest.fixture(scope="session")
def arm_fmu_dir(rig_fmu_dir) -> Path:
    """The shipped arm's FMUs, built once per session (and cached by the sources' and the rig file's hash)."""
    return rig_fmu_dir("arm")

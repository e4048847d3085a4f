"""pytest plugin installed with the package (entry point ``pytest11``): fixtures ``fmu_dir``, ``rig_fmu_dir`` and ``cosim_system``.

def test_dsc_tracks(cosim_system):
    system = cosim_system("dsc", friction="high", overrides={"dsc.Lambda1": 8})
    assert_metrics(system.run(stop_time=2.0), mean_error=0.2)

def test_my_arm(cosim_system):
    system = cosim_system("dsc", rig="path/to/my_arm.xml")   # FMUs built once per rig file content
    assert_metrics(system.run(stop_time=2.0), mean_error=0.05)
"""

from __future__ import annotations

from pathlib import Path

import pytest

__all__ = ["ReadySystem", "cosim_system", "fmu_dir", "rig_fmu_dir"]


class ReadySystem:
    """A loaded co-simulation: FMUs extracted and instantiated once; :meth:`run` as often as needed."""

    def __init__(self, loop, fmu_dir: Path, friction: str | None = None, overrides: dict | None = None, layout: str = "distributed", algorithm: str = "gauss-seidel", faults=None, rig="paper") -> None:
        from cosim.api import load_system
        from cosim.master import Master
        from cosim.system import SystemDescription

        system = loop if isinstance(loop, SystemDescription) else load_system(loop, layout, rig)
        self.friction, self.overrides, self.faults = friction, dict(overrides or {}), faults
        self.master = Master(system, fmu_dir, algorithm)
        self._runs = 0

    def run(self, stop_time: float = 15.0, **kwargs):
        """Run from rest; the same :class:`cosim.CosimResult` as :func:`cosim.run`."""
        from cosim.api import run_on

        if self._runs:
            self.master.reset()
        self._runs += 1
        return run_on(self.master, self.friction, self.overrides, stop_time, faults=self.faults, **kwargs)

    def close(self) -> None:
        self.master.close()


@pytest.fixture(scope="session")
def fmu_dir() -> Path:
    """This project's FMUs for the paper rig, built once and cached by a hash of their sources (a second session reuses them)."""
    from cosim.fmucache import project_fmu_dir

    return project_fmu_dir()


@pytest.fixture(scope="session")
def rig_fmu_dir():
    """Factory: ``rig_fmu_dir("arm")`` or ``rig_fmu_dir("path/to/mine.xml")``: the FMUs of a rig, built once
    per session and cached by the hash of the sources and of the rig file's content."""
    from cosim.fmucache import project_fmu_dir

    return lambda rig="paper", trajectory=None: project_fmu_dir(rig=rig, trajectory=trajectory)


@pytest.fixture
def cosim_system(fmu_dir, rig_fmu_dir):
    """Factory: ``cosim_system("dsc", friction="low", overrides={...}, rig="arm", trajectory="motion.csv")`` or ``cosim_system("path/to/loop.ssd")``.

    Every system it made is freed at teardown, also when the test fails.
    """
    made: list[ReadySystem] = []

    def factory(loop, friction: str | None = None, overrides: dict | None = None, layout: str = "distributed", algorithm: str = "gauss-seidel", faults=None, fmus=None, rig="paper", trajectory=None):
        folder = Path(fmus) if fmus else (fmu_dir if str(rig) == "paper" and trajectory is None else rig_fmu_dir(rig, trajectory))
        system = ReadySystem(loop, folder, friction, overrides, layout, algorithm, faults, rig)
        made.append(system)
        return system

    yield factory
    for system in made:
        system.close()

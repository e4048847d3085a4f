"""Co-simulation of the FMUs: the master, system descriptions, scenarios, metrics, plots and the command line."""

from .api import CosimResult, load_system, run
from .faults import Faults
from .fmi import CosimError
from .master import Master
from .sweep import as_table, friction_study, grid_points, sample_points, sweep
from .system import SystemDescription, read_ssd, write_ssd

__all__ = [
    "run",
    "load_system",
    "CosimResult",
    "CosimError",
    "Faults",
    "Master",
    "SystemDescription",
    "read_ssd",
    "write_ssd",
    "sweep",
    "grid_points",
    "sample_points",
    "friction_study",
    "as_table",
]

"""Co-simulation of the FMUs: the master, system descriptions, the API, metrics, plots, the command line and the pytest plugin; studies of many runs in :mod:`cosim.studies`."""

from .api import CosimResult, load_system, run
from .faults import Faults
from .fmi import CosimError
from .master import Master
from .studies.friction import friction_study
from .studies.sweep import as_table, grid_points, sample_points, sweep
from .system import SystemDescription, read_ssd, write_ssd

__all__ = [
    "CosimError",
    "CosimResult",
    "Faults",
    "Master",
    "SystemDescription",
    "as_table",
    "friction_study",
    "grid_points",
    "load_system",
    "read_ssd",
    "run",
    "sample_points",
    "sweep",
    "write_ssd",
]

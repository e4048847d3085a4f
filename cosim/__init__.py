"""Co-simulation of the FMUs: the master, system descriptions, scenarios, metrics, plots and the command line."""

from .api import CosimResult, load_system, run
from .fmi import CosimError
from .master import Master
from .system import SystemDescription, read_ssd, write_ssd

__all__ = ["run", "load_system", "CosimResult", "CosimError", "Master", "SystemDescription", "read_ssd", "write_ssd"]

"""Co-simulation of the FMUs: the master, system descriptions, scenarios, metrics, plots and the command line."""

__all__: list[str] = []

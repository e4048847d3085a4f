"""Controllers of the paper (CFC, DSC, adaptive DSC) and their reference trajectory. No FMI."""

from .trajectory import ReferenceTrajectory

__all__ = ["ReferenceTrajectory"]

"""Controllers of the paper (CFC, DSC, adaptive DSC) for any rig, and their reference trajectories. No FMI."""

from .trajectory import JointMotion, ReferenceTrajectory, RigTrajectory

__all__ = ["JointMotion", "ReferenceTrajectory", "RigTrajectory"]

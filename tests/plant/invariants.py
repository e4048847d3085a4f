"""Invariants shared by the plant's tests."""

from __future__ import annotations

import numpy as np


def energies_with_shorted_motors(plant, steps: int) -> np.ndarray:
    """The plant's mechanical energy (J) at its state and after each of ``steps`` 1 ms steps at zero voltage."""
    energies = [plant.energy()]
    for _ in range(steps):
        plant.step(np.zeros(plant.rig.n_muscles), 1e-3)
        energies.append(plant.energy())
    return np.array(energies)

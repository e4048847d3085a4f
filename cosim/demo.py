"""A short demonstration of the Plant FMU, run by FMPy alone: ``cosim demo``.

The plant starts in static equilibrium with its inputs at the holding voltages
(their start values); muscle 1 then gets +2 V for half a second and muscle 4
-0.1 V from 1.5 s on. The run is written as CSV (``fmpy.util.read_csv`` reads
it) and plotted as PNG.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from fmpy import read_model_description, simulate_fmu
from fmpy.util import write_csv

from fmus.build import build_fmu

__all__ = ["plant_demo"]


def _voltage_input(md, stop_time: float) -> np.ndarray:
    names = [f"v[{i}]" for i in range(1, 6)]
    hold = {v.name: float(v.start) for v in md.modelVariables if v.name in names}
    times = [0.0, 0.5, 0.5, 1.0, 1.0, 1.5, 1.5, stop_time]
    rows = []
    for k, t in enumerate(times):
        v = dict(hold)
        if 1 <= k <= 3:  # [0.5, 1.0): +2 V on muscle 1
            v["v[1]"] += 2.0
        if k >= 6:  # from 1.5 s: muscle 4 lets go a little
            v["v[4]"] -= 0.1
        rows.append((t, *[v[n] for n in names]))
    return np.array(rows, dtype=[("time", float)] + [(n, float) for n in names])


def plant_demo(out: Path | str = "results/demo", stop_time: float = 3.0) -> Path:
    """Build the Plant FMU, simulate it under a voltage profile, write ``plant_demo.csv`` and ``plant_demo.png``.

    Returns the folder written to.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    fmu = build_fmu("Plant", out / "fmus")
    md = read_model_description(fmu)
    outputs = [f"alpha[{k}]" for k in range(1, 5)] + [f"omega[{k}]" for k in range(1, 4)] + [f"f[{i}]" for i in range(1, 6)]
    result = simulate_fmu(fmu, stop_time=stop_time, step_size=1e-3, output_interval=1e-3, input=_voltage_input(md, stop_time), output=outputs + [f"v[{i}]" for i in range(1, 6)])
    write_csv(str(out / "plant_demo.csv"), result)

    t = result["time"]
    angle = np.degrees(2 * np.arccos(np.clip(np.abs(result["alpha[1]"]), 0, 1)))
    fig, axes = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    axes[0].plot(t, angle)
    axes[0].set_ylabel("rotation from rest (deg)")
    for k, axis in zip(range(1, 4), "xyz"):
        axes[1].plot(t, result[f"omega[{k}]"], label=f"omega_{axis}")
    axes[1].set_ylabel("body rate (rad/s)")
    axes[1].legend(loc="upper right")
    for i in range(1, 6):
        axes[2].plot(t, result[f"f[{i}]"], label=f"muscle {i}")
    axes[2].set_ylabel("muscle force (N)")
    axes[2].set_xlabel("time (s)")
    axes[2].legend(loc="upper right", ncol=5)
    fig.suptitle("Plant FMU: +2 V on muscle 1 for 0.5 s, then -0.1 V on muscle 4")
    fig.tight_layout()
    fig.savefig(out / "plant_demo.png", dpi=120)
    plt.close(fig)
    print(f"peak rotation {angle.max():.2f} deg; forces {result['f[1]'].min():.1f}..{result['f[1]'].max():.1f} N on muscle 1")
    print(f"wrote {out / 'plant_demo.csv'} and {out / 'plant_demo.png'}")
    return out

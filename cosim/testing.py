"""Assertions for testing FMU outputs with pytest: ``from cosim.testing import assert_metrics``.

The pytest plugin (:mod:`cosim.pytest_plugin`, installed with the package) adds the
fixtures ``fmu_dir`` and ``cosim_system``. ``python -m cosim.testing --regenerate DIR``
writes the project's 1 s regression references.
"""

from __future__ import annotations

import argparse
from collections.abc import Sequence
from pathlib import Path

import numpy as np

__all__ = ["REFERENCE_VARIABLES", "assert_metrics", "assert_trajectory_close", "to_structured"]


def to_structured(result) -> np.ndarray:
    """A structured array with ``time`` first, from a CosimResult, a CSV path or a structured array."""
    from fmpy.util import read_csv

    if isinstance(result, (str, Path)):
        return read_csv(str(result))
    if isinstance(result, np.ndarray):
        return result
    names = ["time"] + list(result.series)
    data = np.empty(len(result.time), dtype=[(n, float) for n in names])
    data["time"] = result.time
    for n in result.series:
        data[n] = result.series[n]
    return data


def assert_trajectory_close(result, reference, variables: Sequence[str] | None = None, rtol: float = 0.1, atol: float = 0.0) -> None:
    """Assert that each variable stays inside the band around its reference, as ``fmpy.util.validate_result`` builds it.

    The band is FMPy's (``fmpy.util.validate_signal``): the reference resampled on 1000 points,
    widened by 20 samples in time, and by ``rtol`` times the reference's range (or ``rtol``
    times its value if it is constant) plus ``atol`` in value.

    Parameters
    ----------
    result : CosimResult, structured array or CSV path
    reference : structured array or CSV path (FMPy's cross-check format)
    variables : names to compare; default every variable of the reference
    """
    from fmpy.util import validate_signal

    res, ref = to_structured(result), to_structured(reference)
    ref_names, res_names = ref.dtype.names or (), res.dtype.names or ()
    names = list(variables) if variables is not None else [n for n in ref_names if n != "time"]
    failures = []
    for name in names:
        if name not in ref_names:
            failures.append(f"{name}: not in the reference (it has {', '.join(ref_names[1:6])}, ...)")
            continue
        if name not in res_names:
            failures.append(f"{name}: not in the result")
            continue
        t, y = res["time"], res[name]
        t_band, y_min, y_max, _ = validate_signal(t=t, y=y, t_ref=np.array(ref["time"], dtype=float), y_ref=ref[name], dy=rtol)
        lo = np.interp(t, t_band, y_min) - atol
        hi = np.interp(t, t_band, y_max) + atol
        out = np.flatnonzero(((y < lo) | (y > hi)) & (t >= t_band[0]) & (t <= t_band[-1]))
        if out.size:
            k = out[0]
            failures.append(f"{name} leaves the band first at t = {t[k]:g} s: {y[k]:.10g} not in [{lo[k]:.10g}, {hi[k]:.10g}] ({out.size} samples outside)")
    if failures:
        raise AssertionError("trajectory differs from the reference:\n  " + "\n  ".join(failures))


def assert_metrics(result, **bounds: float) -> None:
    """Assert upper bounds on a result's metrics, e.g. ``assert_metrics(r, mean_error=0.01, max_effort=12)``."""
    metrics = result.metrics if hasattr(result, "metrics") else dict(result)
    failures = []
    for name, bound in bounds.items():
        if name not in metrics:
            failures.append(f"{name}: no such metric (known: {', '.join(sorted(metrics))})")
        elif not metrics[name] <= bound:
            failures.append(f"{name} = {metrics[name]:.6g} exceeds {bound:g}")
    if failures:
        raise AssertionError("metrics out of bounds:\n  " + "\n  ".join(failures))


#: What a regression reference holds: the true pose and the voltages.
def REFERENCE_VARIABLES(result) -> list[str]:
    pose = [n for n in result.series if n.startswith(("plant.alpha[", "plant.omega["))]
    voltages = [n for n in result.series if n.endswith(".v") or (n.startswith("muscles.v["))]
    return pose + voltages


def save_reference(result, path: str | Path) -> Path:
    """Write a reference CSV in FMPy's cross-check format (``fmpy.util.write_csv``)."""
    from fmpy.util import write_csv

    data = to_structured(result)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    write_csv(str(path), data, columns=REFERENCE_VARIABLES(result))
    return path


def main(argv=None) -> int:
    import cosim

    parser = argparse.ArgumentParser(prog="python -m cosim.testing", description="Regenerate the 1 s regression references of the three loops.")
    parser.add_argument("--regenerate", metavar="DIR", required=True, help="folder to write cfc.csv, dsc.csv and adsc.csv into")
    args = parser.parse_args(argv)
    for loop, friction in (("cfc", "low"), ("dsc", "low"), ("adsc", "high")):
        print(save_reference(cosim.run(loop, friction, stop_time=1.0), Path(args.regenerate) / f"{loop}.csv"))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

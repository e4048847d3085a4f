"""The stability conditions (28)-(32) of Lemma 1 for a DSC gain set on a rig.

``mu1 <= k_e / (c1 lambda_max(L L^T) + 1)`` (28), ``mu2 <= k_e / (c2 g1^2 + 1)`` (29),
``K_d H >= 1 / (4 c1)`` (30), ``Lambda2 >= 1 / (4 c2)`` (31), ``Lambda3 >= 0`` (32),
for design constants ``c1, c2, k_e > 0``. ``L L^T`` and ``H`` are taken at their worst over
the poses of the reference trajectory, ``g1 = K r_s`` at its largest over the muscles. Run
``python -m controllers.stability [--rig R]`` to print the check for the default gains.

The conditions can always be met by a large enough ``k_e``: (30) and (31) fix
the largest admissible ``c1, c2``, and (28)-(29) then give the smallest ``k_e``.
The ultimate bound of the proof grows with ``k_e^2``, so that smallest ``k_e`` is
the figure of merit reported here.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from plant import RigParameters

from .gains import DSCGains
from .model import RigModel
from .trajectory import RigTrajectory

__all__ = ["StabilityCheck", "check_stability", "main"]


@dataclass(frozen=True)
class StabilityCheck:
    """Which of the conditions (28)-(32) hold for given ``c1, c2, k_e``."""

    c1: float
    c2: float
    k_e: float
    max_LLt: float
    conditions: dict[str, bool]
    k_e_min: float

    @property
    def holds(self) -> bool:
        return all(self.conditions.values())

    def report(self) -> str:
        lines = [f"c1 = {self.c1:.4g}, c2 = {self.c2:.4g}, k_e = {self.k_e:.4g} (smallest admissible k_e {self.k_e_min:.4g}), max eig L L^T = {self.max_LLt:.4g} m^2"]
        lines += [f"  ({name}) {'holds' if ok else 'FAILS'}" for name, ok in self.conditions.items()]
        return "\n".join(lines)


def check_stability(
    gains: DSCGains | None = None,
    params: RigParameters | None = None,
    c1: float | None = None,
    c2: float | None = None,
    k_e: float | None = None,
    trajectory=None,
    rig=None,
) -> StabilityCheck:
    """Check (28)-(32); by default with the largest ``c1, c2`` that (30), (31) admit and the smallest ``k_e``.

    ``rig`` (a rig, name or path) or ``params`` (the paper rig's parameters) is the rig; default the paper rig.
    """
    gains = gains or DSCGains()
    model = RigModel(rig if rig is not None else (params or RigParameters()))
    trajectory = trajectory or RigTrajectory(model.rig)
    terms = [model.terms(trajectory.at(t)[0]) for t in np.linspace(0, trajectory.duration, 61)]
    max_llt = max(np.linalg.eigvalsh(t.L @ t.L.T)[-1] for t in terms)
    kd_min = min(float(np.linalg.eigvalsh(gains.K_d * t.H)[0]) for t in terms)
    c1 = 1.0 / (4.0 * kd_min) if c1 is None else c1
    c2 = 1.0 / (4.0 * gains.Lambda2) if c2 is None else c2
    g1 = float(np.max(model.rig.drive.g1))
    k_e_min = max(gains.mu1 * (c1 * max_llt + 1.0), gains.mu2 * (c2 * g1 * g1 + 1.0))
    k_e = k_e_min if k_e is None else k_e
    tol = 1e-12
    conditions = {
        "28": gains.mu1 <= k_e / (c1 * max_llt + 1.0) * (1 + tol),
        "29": gains.mu2 <= k_e / (c2 * g1 * g1 + 1.0) * (1 + tol),
        "30": kd_min >= (1.0 / (4.0 * c1)) * (1 - tol),
        "31": gains.Lambda2 >= (1.0 / (4.0 * c2)) * (1 - tol),
        "32": gains.Lambda3 >= 0.0,
    }
    return StabilityCheck(c1, c2, k_e, float(max_llt), conditions, float(k_e_min))


def main(argv=None) -> int:
    import argparse

    parser = argparse.ArgumentParser(prog="python -m controllers.stability", description="Check the DSC stability conditions (28)-(32) for the default gains on a rig.")
    parser.add_argument("--rig", default="paper", help="paper, arm or the path of an MJCF rig file (default: paper)")
    args = parser.parse_args(argv)
    from plant import RigFileError

    try:
        check = check_stability(rig=args.rig)
    except RigFileError as error:
        parser.error(str(error))
    print(f"DSC default gains on the rig {args.rig!r}:", DSCGains())
    print(check.report())
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

"""Reference trajectories: the paper's Section VI (docs/model.md section 2), for one ball joint or any rig, or a user's table.

A rotation by ``phi(t) = A (1 - cos(2 pi t / T)) / 2`` about a fixed axis in the
X-Y plane: up to ``A`` at ``T / 2`` and back to rest at ``T``. The motion is
periodic in ``T``, so a run longer than one duration repeats it. :class:`RigTrajectory`
moves every joint of a rig at once with this profile from its home pose, inside the rig's
workspace (:mod:`controllers.workspace`). :class:`TableTrajectory` follows a CSV table of joint
coordinates over time.
"""

from __future__ import annotations

import math

import numpy as np

from plant.parameters import Range, check_range

from .profile import JointMotion, ReferenceTrajectory
from .workspace import fit_motions, workspace_violation

__all__ = ["JointMotion", "ReferenceTrajectory", "RigTrajectory", "TableTrajectory", "TrajectoryFileError", "load_trajectory"]


class RigTrajectory:
    """Every joint of a rig at once along the paper's profile, from the rig's home pose.

    A ball joint at home orientation ``q_0`` follows ``alpha_d = exp(a phi / 2) ⊗ q_0`` (a rotation
    by ``phi`` about the axis ``a`` of its parent's frame), so its body rate is
    ``omega_d = R(q_0)^T a phi_dot``; a hinge follows ``q_0 + phi``. ``phi`` scales with each
    joint's amplitude and sign. On the paper rig (home: identity) this is
    :class:`ReferenceTrajectory`.

    Parameters
    ----------
    rig : Rig
    duration : float
        Period ``T`` (s), > 0; default 15.
    motions : mapping of joint name to JointMotion, optional
        Joints not named move by the default :class:`JointMotion`, fitted inside the joint's range
        where it has one (:func:`controllers.workspace.fit_motions`).
    """

    def __init__(self, rig, duration: float = 15.0, motions=None) -> None:
        from plant import quaternion as quat

        motions = dict(motions or {})
        unknown = set(motions) - {j.name for j in rig.joints}
        if unknown:
            raise ValueError(f"motions name unknown joint(s) {sorted(unknown)}; joints: {[j.name for j in rig.joints]}")
        self.rig = rig
        self.duration = check_range("duration", duration, Range(0.0, low_closed=False), "s")
        self.motions = fit_motions(rig, motions)
        self._profiles = {name: ReferenceTrajectory(duration=self.duration, amplitude_deg=m.peak_deg) for name, m in self.motions.items()}
        self._home = np.array(rig.home, dtype=float)
        self._axes = {}
        for j in rig.joints:
            if j.kind == "ball":
                q0 = quat.normalize(self._home[j.qpos : j.qpos + 4])
                a = ReferenceTrajectory(axis_deg=self.motions[j.name].axis_deg).axis
                self._home[j.qpos : j.qpos + 4] = q0
                self._axes[j.name] = (a, quat.to_matrix(q0).T @ a)

    def scaled(self, factor: float) -> RigTrajectory:
        """The same motion with every joint's amplitude multiplied by ``factor`` in [0, 1]."""
        motions = {name: JointMotion(m.amplitude_deg * factor, m.axis_deg, m.sign) for name, m in self.motions.items()}
        return RigTrajectory(self.rig, self.duration, motions)

    def sample_times(self) -> np.ndarray:
        """Times (s) at which a check of the whole motion looks: 41 over one period."""
        return np.linspace(0.0, self.duration, 41)

    def at(self, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Desired pose ``alpha_d`` (nq), velocity ``omega_d`` (nv) and acceleration ``omega_dot_d`` (nv) at ``t`` (s)."""
        from plant import quaternion as quat

        if not math.isfinite(t):
            raise ValueError(f"time must be finite, got {t!r}")
        alpha = self._home.copy()
        omega = np.zeros(self.rig.nv)
        omega_dot = np.zeros(self.rig.nv)
        for j in self.rig.joints:
            phi, phi_dot, phi_ddot = self._profiles[j.name].angle(t)
            if j.kind == "ball":
                a, a_body = self._axes[j.name]
                turn = np.concatenate(([math.cos(phi / 2.0)], math.sin(phi / 2.0) * a))
                alpha[j.qpos : j.qpos + 4] = quat.multiply(turn, self._home[j.qpos : j.qpos + 4])
                omega[j.dof : j.dof + 3] = a_body * phi_dot
                omega_dot[j.dof : j.dof + 3] = a_body * phi_ddot
            else:
                alpha[j.qpos] += phi
                omega[j.dof] = phi_dot
                omega_dot[j.dof] = phi_ddot
        return alpha, omega, omega_dot


class TrajectoryFileError(ValueError):
    """A trajectory table that cannot be used; the message names the file, and the row or column."""


class TableTrajectory:
    """A user's motion: joint coordinates over time from a table, interpolated so that pose, velocity
    and acceleration agree.

    Each hinge coordinate is a C2 cubic spline (``scipy.interpolate.CubicSpline``, zero velocity at
    both ends: the motion starts and ends at rest); each ball joint a rotation spline through its
    orientations (``scipy.spatial.transform.RotationSpline``, C2), whose body-frame rate and
    acceleration are ``R^T`` times the spline's world-frame ones. Before the first time the pose is
    the first row's, after the last the last row's, at rest. Joints without columns stay at the
    rig's home pose.

    Build one with :func:`load_trajectory` (a CSV file) or from arrays.

    Parameters
    ----------
    rig : Rig
    time : ndarray (k,)
        Strictly increasing times (s), k >= 2.
    hinges : mapping of joint name to ndarray (k,)
        Hinge angles (rad).
    balls : mapping of joint name to ndarray (k, 4)
        Ball-joint orientations as unit quaternions (w, x, y, z), in the parent's frame.
    source : str
        Where the table came from (for messages).
    """

    def __init__(self, rig, time, hinges=None, balls=None, source: str = "table") -> None:
        from scipy.interpolate import CubicSpline
        from scipy.spatial.transform import Rotation, RotationSpline

        self.rig, self.source = rig, source
        self.time = np.asarray(time, dtype=float)
        self.hinges = {k: np.asarray(v, dtype=float) for k, v in (hinges or {}).items()}
        self.balls = {k: np.asarray(v, dtype=float) for k, v in (balls or {}).items()}
        self.duration = float(self.time[-1])
        self._splines = {name: CubicSpline(self.time, values, bc_type="clamped") for name, values in self.hinges.items()}
        self._rotations = {}
        for name, q in self.balls.items():
            rotations = Rotation.from_quat(q[:, [1, 2, 3, 0]])
            self._rotations[name] = RotationSpline(self.time, rotations)

    def sample_times(self) -> np.ndarray:
        """Every row's time and the midpoints between rows (s)."""
        middle = 0.5 * (self.time[1:] + self.time[:-1])
        return np.sort(np.concatenate((self.time, middle)))

    def at(self, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Desired pose ``alpha_d`` (nq), velocity ``omega_d`` (nv) and acceleration ``omega_dot_d`` (nv) at ``t`` (s)."""
        if not math.isfinite(t):
            raise ValueError(f"time must be finite, got {t!r}")
        rig = self.rig
        alpha = np.array(rig.home, dtype=float)
        omega = np.zeros(rig.nv)
        omega_dot = np.zeros(rig.nv)
        inside = self.time[0] <= t <= self.time[-1]
        s = min(max(t, self.time[0]), self.time[-1])
        for j in rig.joints:
            if j.name in self._splines:
                spline = self._splines[j.name]
                alpha[j.qpos] = spline(s)
                if inside:
                    omega[j.dof], omega_dot[j.dof] = spline(s, 1), spline(s, 2)
            elif j.name in self._rotations:
                spline = self._rotations[j.name]
                x, y, z, w = spline(s).as_quat()
                alpha[j.qpos : j.qpos + 4] = (w, x, y, z)
                if inside:
                    R = spline(s).as_matrix()
                    omega[j.dof : j.dof + 3] = R.T @ spline(s, 1)
                    omega_dot[j.dof : j.dof + 3] = R.T @ spline(s, 2)
        return alpha, omega, omega_dot


def load_trajectory(rig, path) -> TableTrajectory:
    """Read a trajectory table (CSV with a header row) for ``rig``.

    Columns: ``time`` (s) first, then per joint coordinate: a hinge's angle in rad under the joint's
    name (``elbow``) or in degrees under ``elbow_deg``; a ball joint as its rotation vector from the
    rig's zero pose (``shoulder_rx``, ``shoulder_ry``, ``shoulder_rz``, rad) or as its quaternion
    (``shoulder_qw``, ``shoulder_qx``, ``shoulder_qy``, ``shoulder_qz``). Times strictly increasing,
    values finite.

    Raises
    ------
    TrajectoryFileError
        Naming the file and the row (1-based, the header is row 1) or column at fault.
    """
    import csv
    from pathlib import Path

    from scipy.spatial.transform import Rotation

    path = Path(path)
    source = str(path)
    if not path.is_file():
        raise TrajectoryFileError(f"trajectory {source}: no such file")
    with path.open(newline="") as handle:
        rows = [row for row in csv.reader(handle) if row and any(cell.strip() for cell in row)]
    if len(rows) < 3:
        raise TrajectoryFileError(f"trajectory {source}: needs a header row and at least two rows of values, got {len(rows)} rows")
    header = [cell.strip() for cell in rows[0]]
    if header[0] != "time":
        raise TrajectoryFileError(f"trajectory {source}: the first column must be 'time' (s), got {header[0]!r}")
    if len(set(header)) != len(header):
        raise TrajectoryFileError(f"trajectory {source}: column {next(h for h in header if header.count(h) > 1)!r} appears twice")
    values = np.empty((len(rows) - 1, len(header)))
    for r, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            raise TrajectoryFileError(f"trajectory {source}, row {r}: {len(row)} values for {len(header)} columns")
        for c, cell in enumerate(row):
            try:
                values[r - 2, c] = float(cell)
            except ValueError:
                raise TrajectoryFileError(f"trajectory {source}, row {r}, column {header[c]!r}: {cell.strip()!r} is not a number") from None
            if not math.isfinite(values[r - 2, c]):
                raise TrajectoryFileError(f"trajectory {source}, row {r}, column {header[c]!r}: {cell.strip()!r} is not finite")
    time = values[:, 0]
    for r in range(1, len(time)):
        if not time[r] > time[r - 1]:
            raise TrajectoryFileError(f"trajectory {source}, row {r + 2}: time {time[r]:g} s does not increase (the row before has {time[r - 1]:g} s)")
    if time[0] < 0.0:
        raise TrajectoryFileError(f"trajectory {source}, row 2: time {time[0]:g} s is negative")
    columns = {name: values[:, c] for c, name in enumerate(header) if c > 0}
    kinds = {j.name: j.kind for j in rig.joints}
    used: set[str] = set()
    hinges, balls = {}, {}
    for name, kind in kinds.items():
        if kind == "hinge":
            if name in columns and f"{name}_deg" in columns:
                raise TrajectoryFileError(f"trajectory {source}: joint '{name}' has both columns {name!r} (rad) and '{name}_deg'; give one")
            if name in columns:
                hinges[name] = columns[name]
                used.add(name)
            elif f"{name}_deg" in columns:
                hinges[name] = np.radians(columns[f"{name}_deg"])
                used.add(f"{name}_deg")
        else:
            rv = [f"{name}_r{a}" for a in "xyz"]
            qv = [f"{name}_q{a}" for a in "wxyz"]
            has_rv, has_q = [c in columns for c in rv], [c in columns for c in qv]
            if any(has_rv) and any(has_q):
                raise TrajectoryFileError(f"trajectory {source}: ball joint '{name}' has both rotation-vector and quaternion columns; give one form")
            if any(has_rv):
                if not all(has_rv):
                    raise TrajectoryFileError(f"trajectory {source}: ball joint '{name}' needs all of {', '.join(rv)}, missing {', '.join(c for c, h in zip(rv, has_rv) if not h)}")
                xyzw = Rotation.from_rotvec(np.column_stack([columns[c] for c in rv])).as_quat()
                balls[name] = xyzw[:, [3, 0, 1, 2]]
                used.update(rv)
            elif any(has_q):
                if not all(has_q):
                    raise TrajectoryFileError(f"trajectory {source}: ball joint '{name}' needs all of {', '.join(qv)}, missing {', '.join(c for c, h in zip(qv, has_q) if not h)}")
                q = np.column_stack([columns[c] for c in qv])
                norms = np.linalg.norm(q, axis=1)
                bad = np.flatnonzero(norms < 1e-9)
                if len(bad):
                    raise TrajectoryFileError(f"trajectory {source}, row {bad[0] + 2}: the quaternion of ball joint '{name}' is zero")
                balls[name] = q / norms[:, None]
                used.update(qv)
    unknown = [c for c in columns if c not in used]
    if unknown:
        expected: list[str] = []
        for name, kind in kinds.items():
            expected += [name, f"{name}_deg"] if kind == "hinge" else [f"{name}_rx|ry|rz", f"{name}_qw|qx|qy|qz"]
        raise TrajectoryFileError(f"trajectory {source}: column {unknown[0]!r} names no joint coordinate of rig '{rig.name}'; columns: {', '.join(expected)}")
    if not hinges and not balls:
        raise TrajectoryFileError(f"trajectory {source}: no column names a joint of rig '{rig.name}' (joints: {', '.join(kinds)})")
    table = TableTrajectory(rig, time, hinges, balls, source)
    for r, t in enumerate(time, start=2):
        problem = workspace_violation(rig, table.at(float(t))[0])
        if problem:
            raise TrajectoryFileError(f"trajectory {source}, row {r} (t = {t:g} s): {problem}")
    return table

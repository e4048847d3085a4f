"""A musculoskeletal rig described in MJCF and read with MuJoCo: skeleton, muscles, parameters.

A rig file is an ordinary MJCF model:

- **Skeleton**: bodies with ``<inertial>`` (or geom-derived inertia) and joints of type ``ball``
  (pose: quaternion, velocity: body-frame angular velocity, as docs/model.md) or ``hinge``. Geoms are for
  drawing only: the plant computes no contacts.
- **Muscles**: every ``<spatial>`` tendon is one muscle, in file order, from its origin site via
  any via-point sites (and wrapping geoms) to its insertion site. Its length is MuJoCo's
  ``ten_length`` (plus the constant stretches its physics model leaves out, :mod:`plant.physics`) and
  its row of the muscle Jacobian ``L = dl/dq`` MuJoCo's tendon Jacobian.
- **Parameters** (docs/model.md section 2) default to the reference rig's. Override them in ``<custom>``:
  ``<numeric name="msk:K" data="4000"/>`` for the whole rig, ``<numeric name="msk:K:flexor"
  data="6000"/>`` for the muscle (tendon) named ``flexor``. Muscle parameters are
  :data:`~plant.parameters.MUSCLE_FIELDS` (one value per muscle); joint-friction parameters are
  :data:`~plant.parameters.JOINT_FRICTION_FIELDS`, set for the whole rig or per joint
  (``msk:tau_s:elbow``; a ball joint's value holds for its three body axes); the reading of
  eq. 58 for the whole rig: ``msk:tendon_friction`` 1 (loss) or 2 (coulomb), ``msk:l_dot_eps``.
  Every value is validated with the range of the :class:`~plant.RigParameters` field of the same name.
- **Initial pose**: the keyframe named ``home`` if there is one, else ``qpos0``.
- **Workspace**: a joint's ``range`` (hinge: lower and upper angle; ball: the largest rotation
  from the zero pose) bounds where the trajectories go (:mod:`controllers.workspace`). It is not a
  limit: the plant computes no limit or contact forces.
- **Rotor and reflected inertia**: a joint's ``armature`` is part of MuJoCo's mass matrix, so the
  plant and the controllers' models both have it.
- **Assets**: meshes (and textures, height fields, skins) at paths inside the rig's folder are part
  of the rig (:attr:`Rig.assets`) and travel with it into its FMUs.

- **Coupled joints**: a MuJoCo joint equality (``<equality><joint joint1="q" joint2="s"
  polycoef="a0 a1 a2 a3 a4"/>``, ``q - q0 = sum_k a_k (s - s0)^k`` with ``q0``, ``s0`` the joints'
  ``qpos0``; without ``joint2``, ``q`` fixed at ``q0 + a0``) makes ``q`` a function of ``s``: the
  rig's pose, rates, ``H``, ``tau_G`` and ``L`` are in the independent joints only
  (:attr:`Rig.couplings`, docs/model.md "Coupled joints"). Inactive equalities are ignored, as
  MuJoCo does.

Refused, with an error naming the file and the element: free joints, slide joints that follow no
joint (a slide joint that a joint equality couples to another is part of the couplings), other equality
constraints, actuators, fixed tendons, tendon limits, ``<include>`` (a rig is one file), assets
outside the rig's folder, and MuJoCo's own passive elements that would count twice (joint
``damping``, ``frictionloss``, ``stiffness``; tendon ``stiffness``, ``damping``,
``frictionloss``, ``armature``). Each of these messages ends with the way out:
``cosim import-rig FILE --out RIG.xml`` (:func:`plant.import_mjcf`) translates a published model.
"""

from __future__ import annotations

import hashlib
import math
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from .parameters import FRICTION_PRESETS, JOINT_FRICTION_FIELDS, MUSCLE_FIELDS, RK4_STABILITY_LIMIT, MotorDrive, MuscleParameters, RigParameters, check_range, check_tendon_friction, parallel_axis
from .physics import keep_physics_model, kept_physics_model, offset_sites, physics_model, scene_spec

__all__ = ["RIGS", "Coupling", "Joint", "Rig", "RigFileError", "load_rig", "stable_substeps"]

#: The rigs shipped with the package, by name.
RIGS = {"paper": Path(__file__).with_name("rigs") / "paper.xml", "arm": Path(__file__).with_name("rigs") / "arm.xml"}

_PREFIX = "msk:"
#: The way out that ends every refusal of a file as published (:func:`plant.import_mjcf`).
IMPORT_HINT = "cosim import-rig FILE --out RIG.xml translates a published model"
_JOINT_TYPES = {0: "free", 1: "ball", 2: "slide", 3: "hinge"}
_WRAP_JOINT, _WRAP_SITE = 1, 3  # mjtWrap: a fixed tendon's element, a site on a spatial tendon's path


class RigFileError(ValueError):
    """A rig file that cannot be used; the message names the file and the element."""


@dataclass(frozen=True)
class Joint:
    """One joint of a rig: ``kind`` ``"ball"`` (4 pose entries, 3 body-frame rates) or ``"hinge"`` (1, 1).

    ``qpos`` and ``dof`` are the first indices of the joint in the pose and velocity vectors;
    ``id``, ``mj_qpos`` and ``mj_dof`` its index and addresses in MuJoCo's model (-1: unknown), which
    differ from the rig's where coupled joints (:class:`Coupling`) precede it.
    """

    name: str
    kind: str
    qpos: int
    dof: int
    body: str
    id: int = -1
    mj_qpos: int = -1
    mj_dof: int = -1

    @property
    def nq(self) -> int:
        return 4 if self.kind == "ball" else 1

    @property
    def nv(self) -> int:
        return 3 if self.kind == "ball" else 1


@dataclass(frozen=True)
class Coupling:
    """A hinge or slide joint that follows another (MuJoCo's joint equality): ``q = q0 + sum_k a_k (s - s0)^k``
    (rad, or m for a slide joint).

    ``source`` is the hinge ``s`` it follows (None: ``q`` is fixed at ``q0 + a0``); ``qpos``, ``dof``
    and ``source_qpos``, ``source_dof`` are MuJoCo's addresses (-1 for no source).
    """

    joint: str
    source: str | None
    q0: float
    s0: float
    coefficients: tuple[float, ...]
    qpos: int
    dof: int
    source_qpos: int
    source_dof: int
    constraint: str


class Rig:
    """A validated musculoskeletal rig: the MuJoCo model, its muscles, joints and parameters.

    Build one with :func:`load_rig`. It is immutable: :meth:`replace` and :meth:`with_friction`
    return new rigs that share the (never modified) MuJoCo models. Everything that simulates or
    controls the rig (the plant, the controllers' models, the trajectory) builds its own
    ``MjData`` from :attr:`model`.

    Attributes
    ----------
    name : str
        The model's name (``<mujoco model="...">``) or the file's stem.
    path : Path or None
        The file it was read from.
    model : mujoco.MjModel
        The physics model (:func:`plant.physics.physics_model`): the file's joints, tendons and what
        their paths use, with static bodies fused into their parents. Body and site ids, and a site's
        frame, are this model's.
    scene : mujoco.MjModel
        The file's model with every body, geom and site, for drawing (same joints and ``qpos``;
        compiled when first asked for).
    joints : tuple of Joint
        The independent joints in MuJoCo's order (the order of ``qpos`` and ``qvel`` without couplings).
    couplings : tuple of Coupling
        The joints that follow others (a source before what it drives); not part of the pose.
    muscle_names : tuple of str
        Tendon names in file order (unnamed tendons are ``muscle<i>``).
    muscle : dict of str to ndarray (m,)
        Per-muscle values of :data:`~plant.parameters.MUSCLE_FIELDS`.
    joint_friction : dict of str to ndarray (nv,)
        Per-degree-of-freedom values of :data:`~plant.parameters.JOINT_FRICTION_FIELDS`.
    home : ndarray (nq,)
        Initial pose.
    tendon_friction : {"loss", "coulomb"}
        The reading of eq. 58 (see :class:`~plant.RigParameters`); ``l_dot_eps`` (m/s) its
        regularisation speed.
    assets : dict of str to bytes
        The files the rig file names (meshes, textures), by their paths relative to its folder.
    digest : str
        SHA-256 of the rig file's text (and of its assets, when it has any).
    """

    def __init__(
        self,
        model,
        *,
        name: str,
        path: Path | None,
        text: str,
        muscle: Mapping[str, np.ndarray],
        joint_friction: Mapping[str, np.ndarray],
        home: np.ndarray,
        tendon_friction: str = "loss",
        l_dot_eps: float = 0.005,
        assets: Mapping[str, bytes] | None = None,
        scene=None,
    ) -> None:
        self.model = model
        self._scene = scene
        self.name = name
        self.path = path
        self.text = text
        self.assets = dict(sorted((assets or {}).items()))
        self.digest = self.file_digest(text, self.assets)
        self.joints, self.couplings = _layout(model)
        self.muscle_names = tuple(model.tendon(i).name for i in range(model.ntendon))
        self.muscle = {k: _frozen(muscle[k]) for k in MUSCLE_FIELDS}
        self.joint_friction = {k: _frozen(joint_friction[k]) for k in JOINT_FRICTION_FIELDS}
        self.home = _frozen(home)
        self.tendon_friction = check_tendon_friction(tendon_friction)
        self.l_dot_eps = check_range("l_dot_eps", l_dot_eps, RigParameters.field_info()["l_dot_eps"]["range"], "m/s")

    @property
    def scene(self):
        """The file's whole model (``mujoco.MjModel``), compiled when first asked for (drawing)."""
        if self._scene is None:
            self._scene = scene_spec(self.text, self.assets).compile()
        return self._scene

    def __getstate__(self) -> dict:
        """Pickled without the scene (a published model's compiled meshes run to tens of MB): compiled again where drawn."""
        return {**self.__dict__, "_scene": None}

    @staticmethod
    def file_digest(text: str, assets: Mapping[str, bytes] | None = None) -> str:
        """SHA-256 of a rig file's text and its assets (by their relative paths): :attr:`digest`."""
        digest = hashlib.sha256(text.encode())
        for relative, data in sorted((assets or {}).items()):
            digest.update(relative.encode())
            digest.update(data)
        return digest.hexdigest()

    def __deepcopy__(self, memo) -> Rig:
        return self  # immutable, and its MuJoCo model is never modified

    # -- sizes and names ------------------------------------------------------------------------

    @property
    def nq(self) -> int:
        """Size of the pose vector ``alpha`` (the independent joints': MuJoCo's ``nq`` without couplings)."""
        return sum(j.nq for j in self.joints)

    @property
    def nv(self) -> int:
        """Number of skeletal degrees of freedom ``n`` (size of ``q_dot``; MuJoCo's ``nv`` without couplings)."""
        return sum(j.nv for j in self.joints)

    @property
    def n_muscles(self) -> int:
        return int(self.model.ntendon)

    @property
    def gravity(self) -> np.ndarray:
        """Gravity (m/s^2, world frame)."""
        return np.array(self.model.opt.gravity)

    @property
    def dof_names(self) -> tuple[str, ...]:
        """One name per degree of freedom: ``shoulder_x``, ``shoulder_y``, ``shoulder_z`` for a ball (body axes), the name for a hinge."""
        names: list[str] = []
        for j in self.joints:
            names += [f"{j.name}_{a}" for a in "xyz"] if j.kind == "ball" else [j.name]
        return tuple(names)

    @property
    def pose_names(self) -> tuple[str, ...]:
        """One name per pose entry: ``shoulder_eta``, ``shoulder_ex``, ... for a ball, the name for a hinge."""
        names: list[str] = []
        for j in self.joints:
            names += [f"{j.name}_{a}" for a in ("eta", "ex", "ey", "ez")] if j.kind == "ball" else [j.name]
        return tuple(names)

    @property
    def joint_ranges(self) -> dict[str, tuple[float, float] | None]:
        """Each joint's range (rad) from the file, or None: a hinge's ``(lower, upper)`` angle, a
        ball's ``(0, largest rotation from the zero pose)``. The workspace, not a limit."""
        m = self.model
        return {j.name: (float(m.jnt_range[j.id][0]), float(m.jnt_range[j.id][1])) if m.jnt_limited[j.id] else None for j in self.joints}

    @property
    def drive(self) -> MotorDrive:
        """The muscles' drive quantities as arrays over muscles (``drive.g2[i]`` is muscle i's ``g2``)."""
        return _Drive(self.muscle)

    @property
    def bodies(self) -> tuple[str, ...]:
        """Names of the moving bodies (those carried by a joint), in MuJoCo's order."""
        m = self.model
        return tuple(m.body(b).name for b in range(1, m.nbody) if m.body_weldid[b] != 0)

    def body_inertial(self, body: str) -> tuple[float, np.ndarray, np.ndarray]:
        """Mass (kg), centre of mass (m, body frame) and inertia ``H`` about the body frame's origin (kg m^2, body axes) of a body."""
        m = self.model
        b = m.body(body).id
        R = _quat_matrix(m.body_iquat[b])
        com = np.array(m.body_ipos[b])
        mass = float(m.body_mass[b])
        H = R @ np.diag(m.body_inertia[b]) @ R.T + parallel_axis(mass, com)
        return mass, com, H

    def muscle_sites(self, i: int) -> tuple[str, ...]:
        """Names of the sites along muscle ``i``'s (0-based) path: origin, via points, insertion."""
        m = self.model
        adr, num = int(m.tendon_adr[i]), int(m.tendon_num[i])
        return tuple(m.site(int(m.wrap_objid[w])).name for w in range(adr, adr + num) if m.wrap_type[w] == _WRAP_SITE)

    def site_position(self, site: str) -> np.ndarray:
        """A site's position (m) in the frame of its body."""
        return np.array(self.model.site(site).pos)

    def modified(self, gravity: float | None = None, bodies: Mapping[str, tuple] | None = None, sites: Mapping[str, Any] | None = None) -> Rig:
        """A copy of the rig with its MuJoCo model changed: gravity along -z (m/s^2), bodies' ``(mass, com, H)``
        (as :meth:`body_inertial` gives them), sites' positions (body frame, m). The muscle and friction
        parameters are kept. Each value is validated (mass > 0, ``H`` symmetric and its central inertia
        positive definite). Values equal to the rig's own leave its model as it is (no rounding through
        the inertia's decomposition): an FMU given its rig's start values computes what the library does.
        A site that ends a stretch of a path its physics model leaves out (:func:`plant.physics.offset_sites`)
        stays where it is: moving it is refused."""
        import copy

        import mujoco

        if gravity is not None and float(gravity) == -float(self.model.opt.gravity[2]) and not np.any(self.model.opt.gravity[:2]):
            gravity = None
        bodies = {b: v for b, v in (bodies or {}).items() if not all(np.array_equal(np.asarray(x, dtype=float), np.asarray(y)) for x, y in zip(v, self.body_inertial(b)))}
        sites = {k: v for k, v in (sites or {}).items() if not np.array_equal(np.asarray(v, dtype=float), self.site_position(k))}
        fixed = sorted(offset_sites(self.model) & set(sites))
        if fixed:
            raise ValueError(
                f"site '{fixed[0]}' ends a stretch of a tendon path fixed to one body, whose constant length the physics model "
                f"carries (plant/physics.py): it stays where the rig file puts it (move it in the file), got {np.asarray(sites[fixed[0]], dtype=float).tolist()}"
            )
        if gravity is None and not bodies and not sites:
            return self
        model = copy.copy(self.model)
        if gravity is not None:
            model.opt.gravity[:] = [0.0, 0.0, -check_range("g", gravity, RigParameters.field_info()["g"]["range"], "m/s2")]
        for body, (mass, com, H) in (bodies or {}).items():
            b = model.body(body).id
            mass = check_range(f"mass of body '{body}'", mass, RigParameters.field_info()["m"]["range"], "kg")
            com = np.asarray(com, dtype=float)
            H = np.asarray(H, dtype=float)
            if com.shape != (3,) or H.shape != (3, 3) or not (np.all(np.isfinite(com)) and np.all(np.isfinite(H))):
                raise ValueError(f"body '{body}': com must be 3 and H 3 x 3 finite numbers, got shapes {com.shape} and {H.shape}")
            if not np.allclose(H, H.T, rtol=1e-12, atol=1e-15):
                raise ValueError(f"H of body '{body}' must be symmetric, got {H.tolist()}")
            central = H - parallel_axis(mass, com)
            if np.count_nonzero(central - np.diag(np.diag(central))) == 0:
                values, quat = np.diag(central).copy(), np.array([1.0, 0.0, 0.0, 0.0])
            else:
                values, vectors = np.linalg.eigh(central)
                if np.linalg.det(vectors) < 0:
                    vectors[:, 0] = -vectors[:, 0]
                quat = np.zeros(4)
                mujoco.mju_mat2Quat(quat, vectors.ravel())
            if values.min() <= 0.0:
                raise ValueError(f"the inertia of body '{body}' about its centre of mass must be positive definite, got eigenvalues {np.sort(values).tolist()} kg.m2")
            model.body_mass[b], model.body_ipos[b], model.body_inertia[b], model.body_iquat[b] = mass, com, values, quat
        for site, pos in (sites or {}).items():
            pos = np.asarray(pos, dtype=float)
            if pos.shape != (3,) or not np.all(np.isfinite(pos)):
                raise ValueError(f"the position of site '{site}' must be 3 finite numbers (m), got {pos.tolist()}")
            model.site_pos[model.site(site).id] = pos
        mujoco.mj_setConst(model, mujoco.MjData(model))
        return Rig(
            model,
            name=self.name,
            path=self.path,
            text=self.text,
            muscle=self.muscle,
            joint_friction=self.joint_friction,
            home=self.home,
            tendon_friction=self.tendon_friction,
            l_dot_eps=self.l_dot_eps,
            assets=self.assets,
            scene=self._scene,
        )

    def muscle_parameters(self, i: int) -> MuscleParameters:
        """Muscle ``i``'s (0-based) drive parameters as one object."""
        return MuscleParameters(**{k: float(v[i]) for k, v in self.muscle.items()})

    def __repr__(self) -> str:
        joints = ", ".join(f"{j.name} ({j.kind})" for j in self.joints)
        return f"Rig({self.name!r}: {joints}; {self.n_muscles} muscles)"

    # -- variants -------------------------------------------------------------------------------

    def replace(self, **values: Any) -> Rig:
        """A copy with parameters changed for the whole rig (a scalar) or per muscle / per dof (an array);
        also ``tendon_friction`` and ``l_dot_eps``."""
        muscle = dict(self.muscle)
        friction = dict(self.joint_friction)
        tendon: dict[str, Any] = {"tendon_friction": self.tendon_friction, "l_dot_eps": self.l_dot_eps}
        for name, value in values.items():
            if name in tendon:
                tendon[name] = value
            elif name in MUSCLE_FIELDS:
                muscle[name] = _broadcast(name, value, self.n_muscles, self.muscle_names, "muscle")
            elif name in JOINT_FRICTION_FIELDS:
                friction[name] = _broadcast(name, value, self.nv, self.dof_names, "degree of freedom")
            else:
                raise ValueError(f"unknown rig parameter {name!r}; known: {sorted(MUSCLE_FIELDS + JOINT_FRICTION_FIELDS + tuple(tendon))}")
        return Rig(self.model, name=self.name, path=self.path, text=self.text, muscle=muscle, joint_friction=friction, home=self.home, assets=self.assets, scene=self._scene, **tendon)

    def with_friction(self, friction: str | None) -> Rig:
        """The rig at a friction preset (``"low"`` or ``"high"``: ``tau_s``, ``tau_c`` for every dof and ``mu_c`` for every muscle); ``None`` or ``"file"`` keeps the file's values."""
        if friction in (None, "file"):
            return self
        if friction not in FRICTION_PRESETS:
            raise ValueError(f"friction must be one of {sorted(FRICTION_PRESETS)}, got {friction!r}")
        return self.replace(**FRICTION_PRESETS[friction])

    @classmethod
    def from_parameters(cls, params: RigParameters) -> Rig:
        """The paper rig with the parameters of a :class:`~plant.RigParameters` (geometry, inertia, every scalar)."""

        from .mjcf import paper_mjcf

        text = paper_mjcf(params)
        spec = scene_spec(text)
        scene = spec.compile()
        model = physics_model(spec, scene)
        muscle = {k: np.full(params.n_muscles, float(getattr(params, k))) for k in MUSCLE_FIELDS}
        friction = {k: np.full(model.nv, float(getattr(params, k))) for k in JOINT_FRICTION_FIELDS}
        return cls(
            model, name="paper", path=None, text=text, muscle=muscle, joint_friction=friction, home=np.array(model.qpos0),
            tendon_friction=params.tendon_friction, l_dot_eps=params.l_dot_eps, scene=scene,
        )  # fmt: skip

    # -- the RK4 stability bound (docs/model.md section 1, generalised) ------------------------------------

    def friction_slopes(self) -> np.ndarray:
        """Slope ``b_j = tau_s / omega_eps + mu_v`` (N m s/rad) of each dof's friction near rest."""
        f = self.joint_friction
        return f["tau_s"] / f["omega_eps"] + f["mu_v"]

    def friction_rate(self, pose: np.ndarray | None = None, forces: np.ndarray | None = None) -> float:
        """Largest eigenvalue (1/s) of ``H^-1 B`` at ``pose`` (default the home pose).

        Near rest the joint friction acts as the damper ``B = diag(b_j)`` on the skeleton; under the
        coulomb reading of eq. 58 each muscle adds ``mu_c f_i L_i^T L_i / l_dot_eps`` at its force
        ``f_i`` (N; default: the pretension at the pose). Explicit RK4 is stable while ``dt`` times
        this rate stays below 2.78. On one body on a ball joint with the loss reading it is
        ``b / I_min``, the bound of docs/model.md section 1.
        """
        from scipy.linalg import eigh

        from .mjskeleton import MuJoCoSkeleton

        pose = self.home if pose is None else pose
        B = np.diag(self.friction_slopes())
        terms = MuJoCoSkeleton(self).terms(pose)
        if self.tendon_friction == "coulomb" and np.any(self.muscle["mu_c"] > 0.0):
            if forces is None:
                from .statics import rig_pretension

                forces = rig_pretension(self, pose)
            weights = self.muscle["mu_c"] * np.asarray(forces, dtype=float) / self.l_dot_eps
            B = B + terms.L.T @ (weights[:, None] * terms.L)
        if not np.any(B):
            return 0.0
        return float(eigh(B, terms.H, eigvals_only=True)[-1])

    def max_stable_substep(self, pose: np.ndarray | None = None, forces: np.ndarray | None = None) -> float:
        """Largest stable RK4 substep (s) under the regularised joint (and coulomb tendon) friction."""
        rate = self.friction_rate(pose, forces)
        return math.inf if rate == 0.0 else RK4_STABILITY_LIMIT / rate

    def min_substeps(self, step: float, pose: np.ndarray | None = None, forces: np.ndarray | None = None) -> int:
        """Smallest number of RK4 substeps that keeps a communication step ``step`` (s) stable."""
        return stable_substeps(step, self.friction_rate(pose, forces))


def stable_substeps(step: float, rate: float) -> int:
    """Smallest number of RK4 substeps of a step ``step`` (s) with ``dt rate < 2.78`` (``rate`` of :meth:`Rig.friction_rate`)."""
    return math.floor(step * rate / RK4_STABILITY_LIMIT) + 1


class _Drive(MotorDrive):
    """Per-muscle arrays with the formulas of :class:`~plant.parameters.MotorDrive`, evaluated elementwise."""

    def __init__(self, muscle: Mapping[str, np.ndarray]) -> None:
        self.__dict__.update(muscle)


def _quat_matrix(q) -> np.ndarray:
    from . import quaternion

    return quaternion.to_matrix(np.asarray(q, dtype=float))


def _frozen(a) -> np.ndarray:
    a = np.array(a, dtype=float)
    a.setflags(write=False)
    return a


def _broadcast(name: str, value, n: int, labels, what: str) -> np.ndarray:
    info = RigParameters.field_info()[name]
    if np.ndim(value) == 0:  # one value for the whole rig: named as it was given
        return np.full(n, check_range(name, value, info["range"], info["unit"]))
    values = np.asarray(value, dtype=float)
    if values.shape != (n,):
        raise ValueError(f"{name} must be one number or {n} (one per {what}), got shape {values.shape}")
    return np.array([check_range(f"{name} of {label}", v, info["range"], info["unit"]) for label, v in zip(labels, values)])


_EQ_JOINT = 2  # mjtEq: a joint equality


def _layout(model, source: str = "") -> tuple[tuple[Joint, ...], tuple[Coupling, ...]]:
    """The independent joints (MuJoCo's order, the rig's addresses) and the couplings (a source before
    what it drives) of a model; refuses a joint coupled twice or a cycle of couplings."""
    name = lambda j: model.joint(j).name or f"#{j + 1}"  # noqa: E731
    driven: dict[int, tuple[int, int]] = {}  # coupled joint id -> (source id or -1, equality id)
    for e in range(model.neq):
        if model.eq_type[e] != _EQ_JOINT or not model.eq_active0[e]:
            continue
        q, src = int(model.eq_obj1id[e]), int(model.eq_obj2id[e])
        label = model.eq(e).name or f"#{e + 1}"
        if q in driven:
            raise _refuse(source, f"joint '{name(q)}' is coupled twice (equalities '{model.eq(driven[q][1]).name or driven[q][1] + 1}' and '{label}'); a joint follows one source")
        driven[q] = (src, e)
    order: list[int] = []

    def visit(j: int, path: tuple[int, ...]) -> None:
        if j in order or j not in driven:
            return
        if j in path:
            raise _refuse(source, f"the joint couplings form a cycle ({' -> '.join(name(k) for k in (*path[path.index(j) :], j))}); one joint of it must be free")
        visit(driven[j][0], (*path, j))
        order.append(j)

    for j in sorted(driven):
        visit(j, ())
    joints, qpos, dof = [], 0, 0
    for j in range(model.njnt):
        if j in driven:
            continue
        kind = _JOINT_TYPES[int(model.jnt_type[j])]
        joints.append(Joint(model.joint(j).name, kind, qpos, dof, model.body(int(model.jnt_bodyid[j])).name, j, int(model.jnt_qposadr[j]), int(model.jnt_dofadr[j])))
        qpos, dof = qpos + (4 if kind == "ball" else 1), dof + (3 if kind == "ball" else 1)
    couplings = []
    for q in order:
        src, e = driven[q]
        couplings.append(
            Coupling(
                name(q), name(src) if src >= 0 else None, float(model.qpos0[model.jnt_qposadr[q]]), float(model.qpos0[model.jnt_qposadr[src]]) if src >= 0 else 0.0,
                tuple(float(a) for a in model.eq_data[e][:5]), int(model.jnt_qposadr[q]), int(model.jnt_dofadr[q]),
                int(model.jnt_qposadr[src]) if src >= 0 else -1, int(model.jnt_dofadr[src]) if src >= 0 else -1, model.eq(e).name or f"#{e + 1}",
            )
        )  # fmt: skip
    return tuple(joints), tuple(couplings)


def _independent(joints, qpos) -> np.ndarray:
    """The rig's pose (its independent ``joints``) of a MuJoCo ``qpos`` of its model."""
    qpos = np.asarray(qpos, dtype=float)
    return np.concatenate([qpos[j.mj_qpos : j.mj_qpos + j.nq] for j in joints]) if joints else np.zeros(0)


def _refuse(source: str, message: str, hint: bool = False) -> RigFileError:
    return RigFileError(f"{source}: {message}" + (f"; {IMPORT_HINT}" if hint else ""))


def _validate_model(model, source: str) -> tuple[tuple[Joint, ...], tuple[Coupling, ...]]:
    """Refuse what the plant does not model, or would model twice (with the import's way out); the model's
    joints and couplings (:func:`_layout`)."""
    layout = _layout(model, source)
    coupled = {c.joint for c in layout[1]}
    for j in range(model.njnt):
        name = model.joint(j).name or f"#{j + 1}"
        kind = _JOINT_TYPES[int(model.jnt_type[j])]
        if kind not in ("ball", "hinge") and not (kind == "slide" and name in coupled):
            follows = " that follows no other joint" if kind == "slide" else ""
            raise _refuse(source, f"joint '{name}' is a {kind} joint{follows}; a rig has ball and hinge joints, and slide joints a joint equality couples to one", hint=kind == "free")
        if kind == "ball" and model.jnt_limited[j] and model.jnt_range[j][0] != 0.0:
            raise _refuse(source, f"ball joint '{name}' has range {model.jnt_range[j].tolist()} rad; a ball joint's range is 0 and its largest rotation")
        if model.jnt_limited[j] and not model.jnt_range[j][0] < model.jnt_range[j][1]:
            raise _refuse(source, f"joint '{name}' has an empty range {model.jnt_range[j].tolist()} rad; its lower bound must be below its upper bound")
        if np.any(model.jnt_stiffness[j] != 0.0):
            raise _refuse(source, f"joint '{name}' has stiffness = {float(np.ravel(model.jnt_stiffness[j])[0]):g}; MuJoCo's passive joint springs are not part of the plant")
        dofs = range(int(model.jnt_dofadr[j]), int(model.jnt_dofadr[j]) + (3 if kind == "ball" else 1))
        for attribute, field in (("damping", model.dof_damping), ("frictionloss", model.dof_frictionloss)):
            if any(np.any(field[d] != 0.0) for d in dofs):
                value = float(np.ravel(field[dofs[0]])[0])
                raise _refuse(
                    source, f"joint '{name}' has {attribute} = {value:g}; the plant models joint friction itself (msk:tau_s, msk:tau_c, msk:mu_v ...), so MuJoCo's would count twice", hint=True
                )
    for b in range(1, model.nbody):
        if model.body_dofnum[b] > 0 and model.body_mass[b] <= 0.0:
            raise _refuse(source, f"body '{model.body(b).name}' moves but has no mass; give it an <inertial> or a geom with mass")
    for e in range(model.neq):
        if model.eq_type[e] != _EQ_JOINT:
            raise _refuse(source, f"equality constraint '{model.eq(e).name or f'#{e + 1}'}' is not a joint equality; a rig's only constraints are joint couplings")
    if model.nu:
        raise _refuse(source, f"actuator '{model.actuator(0).name or '#1'}' found; the muscles are the rig's only actuators (spatial tendons)", hint=True)
    if model.ntendon == 0:
        raise _refuse(source, "no spatial tendons; every muscle is a <spatial> tendon from an origin site to an insertion site")
    for t in range(model.ntendon):
        name = model.tendon(t).name or f"#{t + 1}"
        if model.wrap_type[model.tendon_adr[t]] == _WRAP_JOINT:
            raise _refuse(source, f"tendon '{name}' is a fixed tendon; muscles are <spatial> tendons")
        if model.tendon_limited[t]:
            raise _refuse(source, f"tendon '{name}' has a range (limit); tendon limits are not modelled", hint=True)
        for attribute, field in (("stiffness", model.tendon_stiffness), ("damping", model.tendon_damping), ("frictionloss", model.tendon_frictionloss), ("armature", model.tendon_armature)):
            if np.any(field[t] != 0.0):
                raise _refuse(
                    source, f"tendon '{name}' has {attribute} = {float(np.ravel(field[t])[0]):g}; the plant models the muscle's spring and tendon friction itself (msk:K, msk:mu_c ...)", hint=True
                )
    return layout


def _asset_files(path: Path, source: str) -> dict[str, bytes]:
    """The files a rig file names (meshes, height fields, skins, textures), by path relative to its folder.

    Read with MuJoCo's parser (compiler ``meshdir``/``texturedir`` applied); a file outside the rig's
    folder or missing is refused, so that the rig and its assets can be copied as one folder.
    """
    import os

    import mujoco

    try:
        spec = mujoco.MjSpec.from_file(str(path))
    except ValueError as error:
        raise _refuse(source, f"not a valid MJCF model: {_first_line(error)}") from None
    named = [("mesh", e.name, spec.meshdir, e.file) for e in spec.meshes] + [("hfield", e.name, spec.meshdir, e.file) for e in spec.hfields]
    named += [("skin", e.name, spec.meshdir, e.file) for e in spec.skins]
    for texture in spec.textures:
        named += [("texture", texture.name, spec.texturedir, f) for f in [texture.file, *texture.cubefiles]]
    assets: dict[str, bytes] = {}
    for kind, name, folder, file in named:
        if not file:
            continue
        relative = os.path.normpath(os.path.join(folder or "", file))
        label = f"{kind} '{name or file}'"
        if os.path.isabs(relative) or relative.startswith(".."):
            raise _refuse(source, f"{label} reads {file!r}, outside the rig's folder; a rig carries its assets in its folder", hint=True)
        full = path.parent / relative
        if not full.is_file():
            raise _refuse(source, f"{label}: file {relative!r} not found beside the rig")
        assets[Path(relative).as_posix()] = full.read_bytes()
    return assets


def _first_line(error: Exception) -> str:
    return " ".join(str(error).split())


def _overrides(model, source: str, muscle_names, joints) -> tuple[dict[str, np.ndarray], dict[str, np.ndarray], dict[str, Any]]:
    """Parameters of the file: reference defaults, then ``msk:NAME``, then ``msk:NAME:ELEMENT``."""
    info = RigParameters.field_info()
    default = RigParameters()
    m, nv = model.ntendon, sum(j.nv for j in joints)
    muscle = {k: np.full(m, float(getattr(default, k))) for k in MUSCLE_FIELDS}
    friction = {k: np.full(nv, float(getattr(default, k))) for k in JOINT_FRICTION_FIELDS}
    tendon: dict[str, Any] = {"tendon_friction": default.tendon_friction, "l_dot_eps": default.l_dot_eps}
    joint_dofs = {j.name: range(j.dof, j.dof + j.nv) for j in joints}
    entries = []
    for k in range(model.nnumeric):
        name = model.numeric(k).name
        if not name.startswith(_PREFIX):
            continue
        parts = name[len(_PREFIX) :].split(":")
        field = parts[0]
        if field in ("tendon_friction", "l_dot_eps") and len(parts) == 1:
            data = model.numeric_data[model.numeric_adr[k] : model.numeric_adr[k] + model.numeric_size[k]]
            try:
                tendon[field] = check_tendon_friction(data[0]) if field == "tendon_friction" else check_range(name, data[0], info[field]["range"], info[field]["unit"])
            except (ValueError, IndexError) as error:
                raise _refuse(source, f'<numeric name="{name}">: {error}') from None
            continue
        if field not in MUSCLE_FIELDS + JOINT_FRICTION_FIELDS or len(parts) > 2:
            raise _refuse(source, f'unknown parameter <numeric name="{name}">; known: msk:NAME or msk:NAME:ELEMENT with NAME one of {", ".join(MUSCLE_FIELDS + JOINT_FRICTION_FIELDS)}')
        data = model.numeric_data[model.numeric_adr[k] : model.numeric_adr[k] + model.numeric_size[k]]
        if data.size != 1:
            raise _refuse(source, f'<numeric name="{name}"> must hold one number, got {data.size}')
        try:
            value = check_range(name, data[0], info[field]["range"], info[field]["unit"])
        except ValueError as error:
            raise _refuse(source, str(error)) from None
        entries.append((len(parts), field, parts[1] if len(parts) == 2 else None, value, name))
    for _, field, element, value, name in sorted(entries, key=lambda e: e[0]):  # rig-wide first, then per element
        if field in MUSCLE_FIELDS:
            target = muscle[field]
            if element is None:
                target[:] = value
            elif element in muscle_names:
                target[muscle_names.index(element)] = value
            else:
                raise _refuse(source, f"<numeric name=\"{name}\"> names muscle '{element}', which is not a tendon of the rig; tendons: {', '.join(muscle_names)}")
        else:
            target = friction[field]
            if element is None:
                target[:] = value
            elif element in joint_dofs:
                target[list(joint_dofs[element])] = value
            else:
                raise _refuse(source, f"<numeric name=\"{name}\"> names joint '{element}', which is not a joint of the rig; joints: {', '.join(joint_dofs)}")
    return muscle, friction, tendon


def load_rig(rig: str | Path | Rig, check_home: bool = True) -> Rig:
    """Load a rig: ``"paper"`` or ``"arm"`` (shipped with the package), or the path of an MJCF file.

    ``check_home`` refuses a home pose that the muscles cannot hold (the FMUs skip it for the
    rig they carry, which was checked when they were built).

    Raises
    ------
    RigFileError
        For a file that is missing, not valid MJCF, or describes something the plant does not
        model; the message names the file and the element.
    """
    if isinstance(rig, Rig):
        return rig

    if isinstance(rig, str) and rig in RIGS:
        path = RIGS[rig]
    else:
        path = Path(rig)
        if not path.is_file():
            raise RigFileError(f"rig {str(rig)!r} is neither a shipped rig ({', '.join(RIGS)}) nor an existing MJCF file")
    source = str(path)
    text = path.read_text()
    assets = _asset_files(path, source)
    digest = Rig.file_digest(text, assets)
    model, scene = kept_physics_model(digest), None
    if model is None:
        try:  # the text and its assets alone: what an FMU carries
            spec = scene_spec(text, assets)
            scene = spec.compile()
        except ValueError as error:
            if "include" in str(error).lower():
                raise _refuse(source, "includes other files (<include>); a rig is one MJCF file", hint=True) from None
            raise _refuse(source, f"not a valid MJCF model: {_first_line(error)}") from None
        _validate_model(scene, source)
        model = keep_physics_model(physics_model(spec, scene), digest)  # kept once validated: a kept model is valid
    joints, _ = _layout(model, source)
    muscle_names = tuple(model.tendon(i).name for i in range(model.ntendon))
    muscle, friction, tendon = _overrides(model, source, muscle_names, joints)
    key = next((k for k in range(model.nkey) if model.key(k).name == "home"), None)
    home = np.array(model.key_qpos[key]) if key is not None else np.array(model.qpos0)
    home = _independent(joints, home)
    name = _model_name(model)
    loaded = Rig(model, name=path.stem if name in ("", "MuJoCo Model") else name, path=path, text=text, muscle=muscle, joint_friction=friction, home=home, assets=assets, scene=scene, **tendon)
    if check_home:
        from .statics import check_pose_holdable

        try:
            check_pose_holdable(loaded, loaded.home)
        except ValueError as error:
            raise _refuse(source, f"home pose: {error}") from None
    return loaded


def _model_name(model) -> str:
    """The ``model`` attribute of ``<mujoco>`` (MuJoCo stores it first in ``names``)."""
    raw = bytes(model.names)
    return raw[: raw.index(b"\0")].decode() if raw else ""

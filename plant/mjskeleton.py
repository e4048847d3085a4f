"""The skeleton of any rig, from MuJoCo: ``H``, ``C``, ``tau_G``, ``A``, muscle lengths and ``L``.

MuJoCo gives the mass matrix (``mj_fullM``), the bias ``C q_dot + tau_G`` (``mj_rne``), tendon
lengths and the tendon Jacobian. The controllers of eq. 15 need ``C(alpha, q_dot)`` as a matrix
(it multiplies ``q_dot_d + Lambda1 dq``, not ``q_dot``), with ``H_dot - 2C`` skew-symmetric (the
property behind Lemma 1). :meth:`MuJoCoSkeleton.coriolis` builds it from the Christoffel symbols of
``H``, with ``dH/dq`` by central differences along each degree of freedom, plus, for every ball
joint, the term of its body-frame rates (quasi-velocities, whose directions do not commute):
``-S(p_b)`` with ``p_b`` the ball's rows of ``H q_dot``. For one body on a ball joint this is
the ``C = -S(H omega)`` of docs/model.md section 1.
"""

from __future__ import annotations

from typing import Any, NamedTuple

import numpy as np

from . import quaternion as quat
from .physics import tendon_length_offset

__all__ = ["MuJoCoSkeleton", "SkeletonTerms", "christoffel_coriolis", "integrate_pose", "pose_difference"]

#: Step (rad) of the central differences of ``H``: truncation ~1e-12, rounding ~1e-10 relative.
DH_STEP = 1e-6


class SkeletonTerms(NamedTuple):
    """The skeleton at one pose: ``H`` (nv, nv), ``dH`` (nv, nv, nv) with ``dH[k] = dH/dq_k``,
    ``tau_G`` (nv,), muscle lengths ``l`` (m,) and the muscle Jacobian ``L`` (m, nv)."""

    H: np.ndarray
    dH: np.ndarray
    tau_G: np.ndarray
    l: np.ndarray
    L: np.ndarray


def christoffel_coriolis(H: np.ndarray, dH: np.ndarray, q_dot: np.ndarray, balls=()) -> np.ndarray:
    """``C(alpha, q_dot)`` (nv, nv) with ``C q_dot`` the Coriolis and centripetal torque and ``H_dot - 2C`` skew.

    ``C_ij = 1/2 sum_k (dH_k[i,j] + dH_j[i,k] - dH_i[j,k]) q_dot_k``, then ``-S(p_b)`` on the block of
    each ball joint (``balls``: first dof indices), ``p_b`` its rows of ``H q_dot``.
    """
    Cq = np.einsum("kij,k->ij", dH, q_dot)
    C = 0.5 * (Cq + np.einsum("jik,k->ij", dH, q_dot) - np.einsum("ijk,k->ij", dH, q_dot))
    if len(balls):
        p = H @ q_dot
        for b in balls:
            C[b : b + 3, b : b + 3] -= quat.skew(p[b : b + 3])
    return C


class MuJoCoSkeleton:
    """The skeleton of a :class:`~plant.rig.Rig`, evaluated on its own ``MjData``.

    Poses are the rig's pose vectors (``nq``: ball quaternions and hinge angles), velocities
    its ``q_dot`` (``nv``: ball body-frame rates and hinge rates).
    """

    def __init__(self, rig) -> None:
        import mujoco

        from .compiled import KernelPlant

        self.rig = rig
        self.model = rig.model
        #: The kernel struct on this skeleton's MjData (the compiled central laws evaluate the model through it).
        self.kernel = KernelPlant(rig)
        self.data = self.kernel.data
        self._mujoco = mujoco
        self.balls = tuple(j.dof for j in rig.joints if j.kind == "ball")
        self.n_pose, self.n_dof = rig.nq, rig.nv
        nv, m = rig.nv, rig.n_muscles
        # the kernel reads and writes these (their addresses taken once); terms() hands out copies
        self._pose, self._rates = np.zeros(rig.nq), np.zeros(rig.nv)
        self._out = SkeletonTerms(np.zeros((nv, nv)), np.zeros((nv, nv, nv)), np.zeros(nv), np.zeros(m), np.zeros((m, nv)))
        self._scratch = (np.zeros(rig.nq), np.zeros((nv, nv)))
        self._scene: Any = None  # the scene's MjData, made when first drawn
        offset = tendon_length_offset(rig.model)
        #: The tendons' constant lengths beyond their paths in the physics model (:func:`plant.physics.tendon_length_offset`), or None.
        self.length_offset = offset if offset.any() else None
        self._pose_pointer = self._pose.ctypes.data
        self._pointers = tuple(a.ctypes.data for a in (*self._out, *self._scratch))

    def __deepcopy__(self, memo) -> MuJoCoSkeleton:
        """A skeleton of the same (immutable) rig on its own ``MjData``: the copy holds no state worth copying."""
        return MuJoCoSkeleton(self.rig)

    def terms(self, pose: np.ndarray) -> SkeletonTerms:
        """``H``, ``dH/dq``, ``tau_G``, ``l`` and ``L`` at ``pose`` (one compiled call)."""
        k = self.kernel
        self._pose[:] = pose
        k.lib.msk_model_terms(k.ref, self._pose_pointer, DH_STEP, *self._pointers)
        return SkeletonTerms(*(a.copy() for a in self._out))

    def _forward(self, pose, q_dot=None) -> None:
        """MuJoCo's state of ``pose`` and ``q_dot`` (coupled joints from their sources, ``msk_expand``), its kinematics."""
        d, mj, k = self.data, self._mujoco, self.kernel
        self._pose[:] = pose
        self._rates[:] = 0.0 if q_dot is None else q_dot
        k.lib.msk_expand(k.ref, self._pose_pointer, self._rates.ctypes.data if q_dot is not None else None)
        mj.mj_kinematics(self.model, d)
        mj.mj_comPos(self.model, d)
        mj.mj_tendon(self.model, d)
        mj.mj_makeM(self.model, d)
        mj.mj_comVel(self.model, d)

    def posed(self, pose, q_dot=None):
        """This skeleton's ``MjData`` at ``pose`` (and ``q_dot``): positions, frames and tendon paths
        computed, coupled joints placed from their sources. Valid until the next call. Its ``ten_length`` is
        the physics model's paths' (:meth:`tendon_lengths` adds the stretches they leave out)."""
        self._forward(pose, q_dot)
        return self.data

    def drawn(self, pose):
        """The rig's scene (:attr:`~plant.rig.Rig.scene`: every body, geom and site of its file) as an
        ``MjData`` at ``pose``: frames and tendon paths computed. Valid until the next call."""
        if self._scene is None:
            self._scene = self._mujoco.MjData(self.rig.scene)
        scene, d = self.rig.scene, self._scene
        d.qpos[:] = self.posed(pose).qpos
        self._mujoco.mj_kinematics(scene, d)
        self._mujoco.mj_tendon(scene, d)
        return d

    def _reduced(self, A: np.ndarray) -> np.ndarray:
        """``A J`` (the last axis over MuJoCo's dofs to the rig's) with ``J = dq_MuJoCo/dq`` at the pose set."""
        return A @ self.kernel.full[: self.model.nv * self.n_dof].reshape(self.model.nv, self.n_dof) if self.kernel.coupled else A

    def mass_matrix(self, pose) -> np.ndarray:
        """``H(alpha)`` (kg m^2 for rotational dofs; ``J^T H_MuJoCo J`` on a coupled rig)."""
        self._forward(pose)
        H = np.zeros((self.model.nv, self.model.nv))
        self._mujoco.mj_fullM(self.model, self.data, H)
        return self._reduced(self._reduced(H).T).T if self.kernel.coupled else H

    def bias(self, pose, q_dot) -> np.ndarray:
        """``C(alpha, q_dot) q_dot + tau_G(alpha)`` (N m) from MuJoCo's recursive Newton-Euler (on a
        coupled rig with the coupled joints' acceleration ``s'' s_dot^2``, then ``J^T``)."""
        self._forward(pose, q_dot)
        out = np.zeros(self.model.nv)
        self._mujoco.mj_rne(self.model, self.data, int(self.kernel.coupled), out)
        return self._reduced(out)

    def gravity_torque(self, pose) -> np.ndarray:
        """``tau_G(alpha)`` (N m): the torque needed to hold the skeleton against gravity."""
        return self.bias(pose, None)

    def coriolis(self, pose, q_dot, terms: SkeletonTerms | None = None) -> np.ndarray:
        """``C(alpha, q_dot)`` (nv, nv) of :func:`christoffel_coriolis`; pass ``terms`` if already evaluated at ``pose``."""
        terms = terms or self.terms(pose)
        return christoffel_coriolis(terms.H, terms.dH, np.asarray(q_dot, dtype=float), self.balls)

    def tendon_lengths(self, pose) -> np.ndarray:
        """Muscle lengths ``l`` (m) along their paths (via points, wrapping), with the constant stretches the
        physics model leaves out (:func:`plant.physics.tendon_length_offset`)."""
        self._forward(pose)
        return np.array(self.data.ten_length) if self.length_offset is None else self.data.ten_length + self.length_offset

    def muscle_jacobian(self, pose) -> np.ndarray:
        """``L = dl/dq`` (m/rad), shape (m, nv), from MuJoCo's sparse tendon Jacobian."""
        self._forward(pose)
        L = np.zeros((self.rig.n_muscles, self.model.nv))
        m = self.model
        self._mujoco.mju_sparse2dense(L, self.data.ten_J, m.ten_J_rownnz, m.ten_J_rowadr, m.ten_J_colind)
        return self._reduced(L)

    def pose_map(self, pose) -> np.ndarray:
        """``A(alpha)`` of eq. 3, shape (nq, nv): ``alpha_dot = A q_dot``, block-diagonal (4x3 per ball, 1 per hinge)."""
        A = np.zeros((self.rig.nq, self.rig.nv))
        for j in self.rig.joints:
            if j.kind == "ball":
                A[j.qpos : j.qpos + 4, j.dof : j.dof + 3] = quat.rate_map(np.asarray(pose[j.qpos : j.qpos + 4], dtype=float))
            else:
                A[j.qpos, j.dof] = 1.0
        return A

    def kinetic_energy(self, pose, q_dot) -> float:
        """``1/2 q_dot^T H q_dot`` (J)."""
        q_dot = np.asarray(q_dot, dtype=float)
        return float(0.5 * q_dot @ self.mass_matrix(pose) @ q_dot)

    def potential_energy(self, pose) -> float:
        """Gravitational potential energy ``-sum_b m_b g . x_b`` (J) of the bodies' centres of mass."""
        self._forward(pose)
        return float(-np.sum(self.model.body_mass[:, None] * self.data.xipos * self.model.opt.gravity))

    def point_positions(self, pose, body: str, points) -> np.ndarray:
        """World positions (m) of points given in the frame of ``body`` (rows), at ``pose``."""
        self._forward(pose)
        b = self.model.body(body).id
        return np.asarray(points, dtype=float) @ self.data.xmat[b].reshape(3, 3).T + self.data.xpos[b]

    def point_jacobians(self, pose, body: str, points) -> np.ndarray:
        """World velocity Jacobians (k, 3, nv) of points fixed in ``body`` (rows, body frame): ``x_dot = J q_dot``."""
        world = self.point_positions(pose, body, points)
        b = self.model.body(body).id
        out = np.zeros((len(world), 3, self.model.nv))
        for k, x in enumerate(world):
            self._mujoco.mj_jac(self.model, self.data, out[k], None, x, b)
        return self._reduced(out)

    def site_positions(self, pose) -> np.ndarray:
        """World positions (m) of every site, shape (nsite, 3)."""
        self._forward(pose)
        return np.array(self.data.site_xpos)


def integrate_pose(rig, pose: np.ndarray, dq: np.ndarray) -> None:
    """``pose (+) dq`` in place: a hinge angle plus its entry, a ball turned by its body-frame rotation vector
    (MuJoCo's ``mj_integratePos`` joint by joint, on the rig's independent joints)."""
    import mujoco

    for j in rig.joints:
        if j.kind == "ball":
            q = pose[j.qpos : j.qpos + 4]
            mujoco.mju_quatIntegrate(q, np.ascontiguousarray(dq[j.dof : j.dof + 3]), 1.0)
            pose[j.qpos : j.qpos + 4] = q
        else:
            pose[j.qpos] += dq[j.dof]


def pose_difference(rig, pose: np.ndarray, reference: np.ndarray) -> np.ndarray:
    """``pose (-) reference`` (nv): the ``dq`` with ``reference (+) dq = pose`` (MuJoCo's ``mj_differentiatePos``
    joint by joint, on the rig's independent joints)."""
    import mujoco

    dq = np.zeros(rig.nv)
    for j in rig.joints:
        if j.kind == "ball":
            out = np.zeros(3)
            mujoco.mju_subQuat(out, np.ascontiguousarray(pose[j.qpos : j.qpos + 4]), np.ascontiguousarray(reference[j.qpos : j.qpos + 4]))
            dq[j.dof : j.dof + 3] = out
        else:
            dq[j.dof] = pose[j.qpos] - reference[j.qpos]
    return dq

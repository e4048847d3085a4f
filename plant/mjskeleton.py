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

from typing import NamedTuple

import numpy as np

from . import quaternion as quat

__all__ = ["MuJoCoSkeleton", "SkeletonTerms", "christoffel_coriolis"]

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
        self._pose = np.zeros(rig.nq)
        self._out = SkeletonTerms(np.zeros((nv, nv)), np.zeros((nv, nv, nv)), np.zeros(nv), np.zeros(m), np.zeros((m, nv)))
        self._scratch = (np.zeros(rig.nq), np.zeros((nv, nv)))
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
        d, mj = self.data, self._mujoco
        d.qpos[:] = normalized_pose(self.rig, pose)
        d.qvel[:] = 0.0 if q_dot is None else q_dot
        mj.mj_kinematics(self.model, d)
        mj.mj_comPos(self.model, d)
        mj.mj_tendon(self.model, d)
        mj.mj_makeM(self.model, d)
        mj.mj_comVel(self.model, d)

    def mass_matrix(self, pose) -> np.ndarray:
        """``H(alpha)`` (kg m^2 for rotational dofs)."""
        self._forward(pose)
        H = np.zeros((self.rig.nv, self.rig.nv))
        self._mujoco.mj_fullM(self.model, self.data, H)
        return H

    def bias(self, pose, q_dot) -> np.ndarray:
        """``C(alpha, q_dot) q_dot + tau_G(alpha)`` (N m) from MuJoCo's recursive Newton-Euler."""
        self._forward(pose, q_dot)
        out = np.zeros(self.rig.nv)
        self._mujoco.mj_rne(self.model, self.data, 0, out)
        return out

    def gravity_torque(self, pose) -> np.ndarray:
        """``tau_G(alpha)`` (N m): the torque needed to hold the skeleton against gravity."""
        return self.bias(pose, None)

    def coriolis(self, pose, q_dot, terms: SkeletonTerms | None = None) -> np.ndarray:
        """``C(alpha, q_dot)`` (nv, nv) of :func:`christoffel_coriolis`; pass ``terms`` if already evaluated at ``pose``."""
        terms = terms or self.terms(pose)
        return christoffel_coriolis(terms.H, terms.dH, np.asarray(q_dot, dtype=float), self.balls)

    def tendon_lengths(self, pose) -> np.ndarray:
        """Muscle lengths ``l`` (m) along their paths (via points, wrapping)."""
        self._forward(pose)
        return np.array(self.data.ten_length)

    def muscle_jacobian(self, pose) -> np.ndarray:
        """``L = dl/dq`` (m/rad), shape (m, nv), from MuJoCo's sparse tendon Jacobian."""
        self._forward(pose)
        L = np.zeros((self.rig.n_muscles, self.rig.nv))
        m = self.model
        self._mujoco.mju_sparse2dense(L, self.data.ten_J, m.ten_J_rownnz, m.ten_J_rowadr, m.ten_J_colind)
        return L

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
        out = np.zeros((len(world), 3, self.rig.nv))
        for k, x in enumerate(world):
            self._mujoco.mj_jac(self.model, self.data, out[k], None, x, b)
        return out

    def site_positions(self, pose) -> np.ndarray:
        """World positions (m) of every site, shape (nsite, 3)."""
        self._forward(pose)
        return np.array(self.data.site_xpos)


def normalized_pose(rig, pose) -> np.ndarray:
    """``pose`` with each ball quaternion normalised."""
    q = np.array(pose, dtype=float)
    for j in rig.joints:
        if j.kind == "ball":
            q[j.qpos : j.qpos + 4] /= np.linalg.norm(q[j.qpos : j.qpos + 4])
    return q

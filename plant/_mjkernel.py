"""Compiled plant step for any rig: MuJoCo's skeleton, the muscle laws of :mod:`plant.muscles`, fused for numba.

Self-contained (numba and math only): :mod:`plant.compiled` copies it to a content-addressed
folder so that numba's on-disk cache, keyed by the source file's path, survives FMUs being
extracted to fresh folders. MuJoCo's C functions are called by name
(``numba.types.ExternalFunction``): :func:`plant.compiled.load_mj_kernel` loads the MuJoCo
library into the process first, and the symbols are resolved when the cached code is linked, so
the compiled code carries no addresses and can be cached.

Arguments, by name:

- ``mj``: ``[model address, data address]`` (uint64) of one ``MjModel`` and one ``MjData``
  that belongs to the caller alone; ``qpos, qvel, ten_length, ten_J``: numpy views of that
  ``MjData``; ``rownnz, rowadr, colind``: the sparse structure of ``ten_J`` (model fields).
- ``joints``: int rows ``[kind, qpos address, dof address]``, kind 1 ball, 3 hinge (mjtJoint).
- ``mus``: rows of per-muscle parameters at the indices below; ``fr``: rows of per-dof joint
  friction parameters at the indices below.
- The state ``x = [qpos (nq), qvel (nv), theta (m), theta_dot (m)]``.
"""

import math

from numba import njit, types

_SIG = types.void(types.uintp, types.uintp)
mj_kinematics = types.ExternalFunction("mj_kinematics", _SIG)
mj_comPos = types.ExternalFunction("mj_comPos", _SIG)
mj_tendon = types.ExternalFunction("mj_tendon", _SIG)
mj_makeM = types.ExternalFunction("mj_makeM", _SIG)
mj_factorM = types.ExternalFunction("mj_factorM", _SIG)
mj_comVel = types.ExternalFunction("mj_comVel", _SIG)
mj_rne = types.ExternalFunction("mj_rne", types.void(types.uintp, types.uintp, types.intc, types.voidptr))
mj_solveM = types.ExternalFunction("mj_solveM", types.void(types.uintp, types.uintp, types.voidptr, types.voidptr, types.intc))
mj_fullM = types.ExternalFunction("mj_fullM", types.void(types.uintp, types.uintp, types.voidptr))

BALL, HINGE = 1, 3
# rows of ``mus`` (per muscle); TENDON_MODE 1: the loss reading of eq. 58, 2: the coulomb reading
K, K_NL, R_S, MU_C, MOTOR_DAMPING, R_S_OVER_JT, G2, V_MAX, TENDON_MODE, L_DOT_EPS = range(10)
N_MUSCLE_ROWS = 10
# rows of ``fr`` (per degree of freedom)
TAU_S, TAU_C, OMEGA_S, DELTA_S, MU_V, OMEGA_EPS = range(6)
N_FRICTION_ROWS = 6


@njit(cache=True)
def _spring(delta, i, mus):
    if delta <= 0.0:
        return 0.0
    return mus[K, i] * delta + mus[K_NL, i] * delta * delta


@njit(cache=True)
def _friction(w, j, fr):
    """Regularised Stribeck torque (N m) of degree of freedom j at velocity w (rad/s), eq. 57."""
    stribeck = fr[TAU_C, j] + (fr[TAU_S, j] - fr[TAU_C, j]) * math.exp(-(abs(w / fr[OMEGA_S, j]) ** fr[DELTA_S, j]))
    return math.tanh(w / fr[OMEGA_EPS, j]) * stribeck + fr[MU_V, j] * w


@njit(cache=True)
def _transmission(i, mus, L, qvel):
    """Fraction of muscle i's force that reaches the skeleton (eq. 58): ``1 - mu_c`` (loss), or
    ``1 + mu_c tanh(l_dot / l_dot_eps)`` with ``l_dot = L_i q_dot`` (coulomb: against the sliding)."""
    if mus[TENDON_MODE, i] == 1.0:
        return 1.0 - mus[MU_C, i]
    l_dot = 0.0
    for j in range(L.shape[1]):
        l_dot += L[i, j] * qvel[j]
    return 1.0 + mus[MU_C, i] * math.tanh(l_dot / mus[L_DOT_EPS, i])


@njit(cache=True)
def set_pose(x, joints, qpos):
    """Copy the pose part of x into MuJoCo's qpos, ball quaternions normalised."""
    for r in range(joints.shape[0]):
        a = joints[r, 1]
        if joints[r, 0] == BALL:
            n = math.sqrt(x[a] * x[a] + x[a + 1] * x[a + 1] + x[a + 2] * x[a + 2] + x[a + 3] * x[a + 3])
            for k in range(4):
                qpos[a + k] = x[a + k] / n
        else:
            qpos[a] = x[a]


@njit(cache=True)
def _tendons(mj, ten_length, ten_J, rownnz, rowadr, colind, l, L):
    """Tendon lengths and the dense muscle Jacobian ``L = dl/dq`` from MuJoCo's sparse ``ten_J``."""
    m = l.shape[0]
    for i in range(m):
        l[i] = ten_length[i]
        for j in range(L.shape[1]):
            L[i, j] = 0.0
        a = rowadr[i]
        for k in range(rownnz[i]):
            L[i, colind[a + k]] = ten_J[a + k]


@njit(cache=True)
def muscle_state(x, mj, joints, qpos, ten_length, ten_J, rownnz, rowadr, colind, mus, l_rest, f, l, L, active):
    """Lengths l (m), forces f (N) and Jacobian L (m/rad) of state x, into the given arrays."""
    nq = qpos.shape[0]
    nv = L.shape[1]
    m = l.shape[0]
    set_pose(x, joints, qpos)
    mj_kinematics(mj[0], mj[1])
    mj_comPos(mj[0], mj[1])
    mj_tendon(mj[0], mj[1])
    _tendons(mj, ten_length, ten_J, rownnz, rowadr, colind, l, L)
    theta = nq + nv
    for i in range(m):
        f[i] = active[i] * _spring(l[i] + mus[R_S, i] * x[theta + i] - l_rest[i], i, mus)


@njit(cache=True)
def derivative(x, v, mj, joints, qpos, qvel, ten_length, ten_J, rownnz, rowadr, colind, mus, fr, l_rest, dx, f, l, L, active, torque, acc):
    """State derivative of x under (saturated) voltages v into dx.

    ``H q_ddot = -L^T f_link - (C q_dot + tau_G) - tau_F`` (eqs. 2, 43, 57, 58; ``f_link`` by :func:`_transmission`), with
    ``H``, ``C q_dot + tau_G`` (``mj_rne``) and ``L`` from MuJoCo; ``theta_ddot = f2 + g2 v`` (eq. 4).
    ``torque`` and ``acc`` are scratch arrays of length nv.
    """
    nq = qpos.shape[0]
    nv = qvel.shape[0]
    m = l.shape[0]
    muscle_state(x, mj, joints, qpos, ten_length, ten_J, rownnz, rowadr, colind, mus, l_rest, f, l, L, active)
    for j in range(nv):
        qvel[j] = x[nq + j]
    mj_makeM(mj[0], mj[1])
    mj_factorM(mj[0], mj[1])
    mj_comVel(mj[0], mj[1])
    mj_rne(mj[0], mj[1], 0, torque.ctypes.data)  # torque <- C q_dot + tau_G
    for j in range(nv):
        torque[j] = -torque[j] - _friction(qvel[j], j, fr)
    for i in range(m):
        f_link = _transmission(i, mus, L, qvel) * f[i]
        for j in range(nv):
            torque[j] -= L[i, j] * f_link
    mj_solveM(mj[0], mj[1], acc.ctypes.data, torque.ctypes.data, 1)
    for j in range(nv):
        dx[nq + j] = acc[j]
    for r in range(joints.shape[0]):
        a, b = joints[r, 1], joints[r, 2]
        if joints[r, 0] == BALL:
            # alpha_dot = 1/2 alpha ⊗ [0, omega] (eq. 3), omega in the body frame
            qw, qx, qy, qz = x[a], x[a + 1], x[a + 2], x[a + 3]
            w0, w1, w2 = x[nq + b], x[nq + b + 1], x[nq + b + 2]
            dx[a] = -0.5 * (qx * w0 + qy * w1 + qz * w2)
            dx[a + 1] = 0.5 * (qw * w0 + qy * w2 - qz * w1)
            dx[a + 2] = 0.5 * (qw * w1 + qz * w0 - qx * w2)
            dx[a + 3] = 0.5 * (qw * w2 + qx * w1 - qy * w0)
        else:
            dx[a] = x[nq + b]
    theta = nq + nv
    for i in range(m):
        td = x[theta + m + i]
        dx[theta + i] = td
        dx[theta + m + i] = -mus[MOTOR_DAMPING, i] * td - mus[R_S_OVER_JT, i] * f[i] + mus[G2, i] * v[i]


@njit(cache=True)
def rk4_step(x, v_in, h, substeps, mj, joints, qpos, qvel, ten_length, ten_J, rownnz, rowadr, colind, mus, fr, l_rest, work, f, l, L, active, torque, acc):
    """Advance x in place by h seconds with ``substeps`` RK4 steps; voltages saturated and held.

    ``work`` is a (6, len(x)) scratch array. Ball quaternions are renormalised after every substep.
    """
    n = x.shape[0]
    m = l.shape[0]
    v = work[5, :m]
    for i in range(m):
        v[i] = min(max(v_in[i], -mus[V_MAX, i]), mus[V_MAX, i])
    dt = h / substeps
    k1, k2, k3, k4, xs = work[0], work[1], work[2], work[3], work[4]
    args = (mj, joints, qpos, qvel, ten_length, ten_J, rownnz, rowadr, colind, mus, fr, l_rest)
    for _ in range(substeps):
        derivative(x, v, *args, k1, f, l, L, active, torque, acc)
        for j in range(n):
            xs[j] = x[j] + 0.5 * dt * k1[j]
        derivative(xs, v, *args, k2, f, l, L, active, torque, acc)
        for j in range(n):
            xs[j] = x[j] + 0.5 * dt * k2[j]
        derivative(xs, v, *args, k3, f, l, L, active, torque, acc)
        for j in range(n):
            xs[j] = x[j] + dt * k3[j]
        derivative(xs, v, *args, k4, f, l, L, active, torque, acc)
        for j in range(n):
            x[j] += dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])
        for r in range(joints.shape[0]):
            if joints[r, 0] == BALL:
                a = joints[r, 1]
                qn = math.sqrt(x[a] * x[a] + x[a + 1] * x[a + 1] + x[a + 2] * x[a + 2] + x[a + 3] * x[a + 3])
                for k in range(4):
                    x[a + k] /= qn
    muscle_state(x, mj, joints, qpos, ten_length, ten_J, rownnz, rowadr, colind, mus, l_rest, f, l, L, active)


@njit(cache=True)
def _perturb(x, joints, dof, eps, out):
    """``out = x ⊕ eps e_dof``: a hinge angle plus eps, a ball turned by eps about its body axis."""
    for k in range(out.shape[0]):
        out[k] = x[k]
    for r in range(joints.shape[0]):
        a, b = joints[r, 1], joints[r, 2]
        if joints[r, 0] == BALL and b <= dof < b + 3:
            s, c = math.sin(eps / 2.0), math.cos(eps / 2.0)
            e = [0.0, 0.0, 0.0]
            e[dof - b] = s
            qw, qx, qy, qz = x[a], x[a + 1], x[a + 2], x[a + 3]
            # q ⊗ [c, e]
            out[a] = qw * c - qx * e[0] - qy * e[1] - qz * e[2]
            out[a + 1] = qw * e[0] + qx * c + qy * e[2] - qz * e[1]
            out[a + 2] = qw * e[1] - qx * e[2] + qy * c + qz * e[0]
            out[a + 3] = qw * e[2] + qx * e[1] - qy * e[0] + qz * c
        elif joints[r, 0] == HINGE and b == dof:
            out[a] = x[a] + eps


@njit(cache=True)
def _mass_matrix(pose, mj, joints, qpos, H):
    set_pose(pose, joints, qpos)
    mj_kinematics(mj[0], mj[1])
    mj_comPos(mj[0], mj[1])
    mj_makeM(mj[0], mj[1])
    mj_fullM(mj[0], mj[1], H.ctypes.data)


@njit(cache=True)
def model_terms(pose, mj, joints, qpos, qvel, ten_length, ten_J, rownnz, rowadr, colind, eps, H, dH, tau_G, l, L, scratch, Hs):
    """What a controller needs at a pose: ``H`` (nv x nv), ``dH[k] = dH/dq_k`` by central differences
    of step ``eps`` along each degree of freedom (body axes for a ball), ``tau_G``, ``l`` and ``L``.

    ``scratch`` is a pose-sized array, ``Hs`` an nv x nv array.
    """
    nv = qvel.shape[0]
    for k in range(nv):
        _perturb(pose, joints, k, eps, scratch)
        _mass_matrix(scratch, mj, joints, qpos, H)
        _perturb(pose, joints, k, -eps, scratch)
        _mass_matrix(scratch, mj, joints, qpos, Hs)
        for i in range(nv):
            for j in range(nv):
                dH[k, i, j] = (H[i, j] - Hs[i, j]) / (2.0 * eps)
    _mass_matrix(pose, mj, joints, qpos, H)
    mj_tendon(mj[0], mj[1])
    _tendons(mj, ten_length, ten_J, rownnz, rowadr, colind, l, L)
    for j in range(nv):
        qvel[j] = 0.0
    mj_comVel(mj[0], mj[1])
    mj_rne(mj[0], mj[1], 0, tau_G.ctypes.data)


@njit(cache=True)
def plant_step(x, x_new, v_in, h, substeps, mj, joints, qpos, qvel, ten_length, ten_J, rownnz, rowadr, colind, mus, fr, l_rest, work, f, l, L, active, torque, acc, v_prev, stats):
    """One communication step of the plant: x advanced in place by h under voltages v_in.

    Also folds the applied (saturated) voltages' step-to-step change into
    ``stats = [sum of squares, count, has previous]`` with the previous voltages in ``v_prev``.
    Returns 0 on success, 1 for a non-finite voltage (nothing changed), 2 when the state
    became non-finite (x unchanged, outputs of x restored).
    """
    m = l.shape[0]
    for i in range(m):
        if not math.isfinite(v_in[i]):
            return 1
    for i in range(m):
        a = min(max(v_in[i], -mus[V_MAX, i]), mus[V_MAX, i])
        if stats[2] != 0.0:
            d = a - v_prev[i]
            stats[0] += d * d
            stats[1] += 1.0
        v_prev[i] = a
    stats[2] = 1.0
    for j in range(x.shape[0]):
        x_new[j] = x[j]
    rk4_step(x_new, v_in, h, substeps, mj, joints, qpos, qvel, ten_length, ten_J, rownnz, rowadr, colind, mus, fr, l_rest, work, f, l, L, active, torque, acc)
    for j in range(x.shape[0]):
        if not math.isfinite(x_new[j]):
            muscle_state(x, mj, joints, qpos, ten_length, ten_J, rownnz, rowadr, colind, mus, l_rest, f, l, L, active)
            return 2
    for j in range(x.shape[0]):
        x[j] = x_new[j]
    return 0

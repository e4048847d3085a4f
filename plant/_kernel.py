"""Compiled plant step: the equations of :mod:`plant.dynamics`, fused for numba.

This file is self-contained (numba and math only) because
:mod:`plant.compiled` copies it to a content-addressed cache folder and imports
it from there, so that numba's on-disk cache, which is keyed by the source
file's path, survives FMUs being extracted to fresh folders.

The parameters arrive packed (:func:`plant.compiled.pack`): ``sc`` holds the
scalars at the indices below, ``o``/``p`` the origins (world) and insertions
(body), ``H``/``Hinv`` the inertia and its inverse, ``c`` the centre of mass.
"""

import math

from numba import njit

# indices into the packed scalar array ``sc``
M, G, K, K_NL, R_S, MU_C, TAU_S, TAU_C, OMEGA_S, DELTA_S, MU_V, OMEGA_EPS, MOTOR_DAMPING, R_S_OVER_JT, G2, V_MAX = range(16)
N_SCALARS = 16


@njit(cache=True)
def _rotation(q, R):
    """R (world <- body) of the normalised quaternion q into R."""
    n = math.sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3])
    w, x, y, z = q[0] / n, q[1] / n, q[2] / n, q[3] / n
    R[0, 0] = 1.0 - 2.0 * (y * y + z * z)
    R[0, 1] = 2.0 * (x * y - w * z)
    R[0, 2] = 2.0 * (x * z + w * y)
    R[1, 0] = 2.0 * (x * y + w * z)
    R[1, 1] = 1.0 - 2.0 * (x * x + z * z)
    R[1, 2] = 2.0 * (y * z - w * x)
    R[2, 0] = 2.0 * (x * z - w * y)
    R[2, 1] = 2.0 * (y * z + w * x)
    R[2, 2] = 1.0 - 2.0 * (x * x + y * y)


@njit(cache=True)
def _spring(delta, sc):
    if delta <= 0.0:
        return 0.0
    return sc[K] * delta + sc[K_NL] * delta * delta


@njit(cache=True)
def _friction(w, sc):
    """Regularised Stribeck torque (N m) of one axis at angular velocity w (rad/s)."""
    stribeck = sc[TAU_C] + (sc[TAU_S] - sc[TAU_C]) * math.exp(-(abs(w / sc[OMEGA_S]) ** sc[DELTA_S]))
    return math.tanh(w / sc[OMEGA_EPS]) * stribeck + sc[MU_V] * w


@njit(cache=True)
def muscle_state(x, sc, o, p, l_rest, R, f, l, L, active):
    """Lengths l (m), forces f (N) and Jacobian rows L (m/rad) of state x, into the given arrays.

    ``active[i]`` is 1.0 for an intact muscle and 0.0 for a snapped tendon.
    """
    m = o.shape[0]
    _rotation(x, R)
    for i in range(m):
        # body point to world, minus origin
        wx = R[0, 0] * p[i, 0] + R[0, 1] * p[i, 1] + R[0, 2] * p[i, 2] - o[i, 0]
        wy = R[1, 0] * p[i, 0] + R[1, 1] * p[i, 1] + R[1, 2] * p[i, 2] - o[i, 1]
        wz = R[2, 0] * p[i, 0] + R[2, 1] * p[i, 1] + R[2, 2] * p[i, 2] - o[i, 2]
        li = math.sqrt(wx * wx + wy * wy + wz * wz)
        ux, uy, uz = wx / li, wy / li, wz / li
        # body-frame direction R^T u; L_i = p_i x (R^T u_i)
        bx = R[0, 0] * ux + R[1, 0] * uy + R[2, 0] * uz
        by = R[0, 1] * ux + R[1, 1] * uy + R[2, 1] * uz
        bz = R[0, 2] * ux + R[1, 2] * uy + R[2, 2] * uz
        L[i, 0] = p[i, 1] * bz - p[i, 2] * by
        L[i, 1] = p[i, 2] * bx - p[i, 0] * bz
        L[i, 2] = p[i, 0] * by - p[i, 1] * bx
        l[i] = li
        f[i] = active[i] * _spring(li + sc[R_S] * x[7 + i] - l_rest[i], sc)


@njit(cache=True)
def derivative(x, v, sc, o, p, H, Hinv, c, l_rest, dx, R, f, l, L, active):
    """State derivative of x under voltages v into dx (see plant.dynamics.state_derivative)."""
    m = o.shape[0]
    muscle_state(x, sc, o, p, l_rest, R, f, l, L, active)
    w0, w1, w2 = x[4], x[5], x[6]
    transmission = 1.0 - sc[MU_C]
    # muscle torque -L^T (1 - mu_c) f
    t0 = 0.0
    t1 = 0.0
    t2 = 0.0
    for i in range(m):
        fl = transmission * f[i]
        t0 -= L[i, 0] * fl
        t1 -= L[i, 1] * fl
        t2 -= L[i, 2] * fl
    # gyroscopic term omega x (H omega)
    h0 = H[0, 0] * w0 + H[0, 1] * w1 + H[0, 2] * w2
    h1 = H[1, 0] * w0 + H[1, 1] * w1 + H[1, 2] * w2
    h2 = H[2, 0] * w0 + H[2, 1] * w1 + H[2, 2] * w2
    t0 -= w1 * h2 - w2 * h1
    t1 -= w2 * h0 - w0 * h2
    t2 -= w0 * h1 - w1 * h0
    # gravity: tau_G = -m c x (R^T g), g = [0, 0, -g]
    gb0, gb1, gb2 = -sc[G] * R[2, 0], -sc[G] * R[2, 1], -sc[G] * R[2, 2]
    t0 += sc[M] * (c[1] * gb2 - c[2] * gb1)
    t1 += sc[M] * (c[2] * gb0 - c[0] * gb2)
    t2 += sc[M] * (c[0] * gb1 - c[1] * gb0)
    # Stribeck joint friction per body axis
    t0 -= _friction(w0, sc)
    t1 -= _friction(w1, sc)
    t2 -= _friction(w2, sc)
    dx[4] = Hinv[0, 0] * t0 + Hinv[0, 1] * t1 + Hinv[0, 2] * t2
    dx[5] = Hinv[1, 0] * t0 + Hinv[1, 1] * t1 + Hinv[1, 2] * t2
    dx[6] = Hinv[2, 0] * t0 + Hinv[2, 1] * t1 + Hinv[2, 2] * t2
    # alpha_dot = 1/2 alpha ⊗ [0, omega]
    qw, qx, qy, qz = x[0], x[1], x[2], x[3]
    dx[0] = -0.5 * (qx * w0 + qy * w1 + qz * w2)
    dx[1] = 0.5 * (qw * w0 + qy * w2 - qz * w1)
    dx[2] = 0.5 * (qw * w1 + qz * w0 - qx * w2)
    dx[3] = 0.5 * (qw * w2 + qx * w1 - qy * w0)
    # spindles: theta_ddot = f2 + g2 v
    for i in range(m):
        td = x[7 + m + i]
        dx[7 + i] = td
        dx[7 + m + i] = -sc[MOTOR_DAMPING] * td - sc[R_S_OVER_JT] * f[i] + sc[G2] * v[i]


@njit(cache=True)
def rk4_step(x, v_in, h, substeps, sc, o, p, H, Hinv, c, l_rest, work, R, f, l, L, active):
    """Advance x in place by h seconds with ``substeps`` RK4 steps; voltages saturated and held.

    ``work`` is a (6, len(x)) scratch array: the four stages, the stage state and the voltages.
    """
    n = x.shape[0]
    m = o.shape[0]
    v = work[5, :m]
    for i in range(m):
        v[i] = min(max(v_in[i], -sc[V_MAX]), sc[V_MAX])
    dt = h / substeps
    k1, k2, k3, k4, xs = work[0], work[1], work[2], work[3], work[4]
    for _ in range(substeps):
        derivative(x, v, sc, o, p, H, Hinv, c, l_rest, k1, R, f, l, L, active)
        for j in range(n):
            xs[j] = x[j] + 0.5 * dt * k1[j]
        derivative(xs, v, sc, o, p, H, Hinv, c, l_rest, k2, R, f, l, L, active)
        for j in range(n):
            xs[j] = x[j] + 0.5 * dt * k2[j]
        derivative(xs, v, sc, o, p, H, Hinv, c, l_rest, k3, R, f, l, L, active)
        for j in range(n):
            xs[j] = x[j] + dt * k3[j]
        derivative(xs, v, sc, o, p, H, Hinv, c, l_rest, k4, R, f, l, L, active)
        for j in range(n):
            x[j] += dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])
        qn = math.sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3])
        for j in range(4):
            x[j] /= qn
    muscle_state(x, sc, o, p, l_rest, R, f, l, L, active)

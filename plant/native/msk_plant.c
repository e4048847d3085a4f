/* The musculoskeletal plant's compiled kernel (see msk_plant.h and docs/model.md). */
#include "msk_plant.h"

#include <math.h>
#include <string.h>

#define MUS(p, row, i) ((p)->mus[(row) * (p)->m + (i)])
#define FR(p, row, j) ((p)->fr[(row) * (p)->nv + (j)])

static double spring(const msk_plant *p, double delta, int i)
{
    if (delta <= 0.0) return 0.0;
    return MUS(p, MSK_K, i) * delta + MUS(p, MSK_K_NL, i) * delta * delta;
}

/* Regularised Stribeck torque (N m) of degree of freedom j at velocity w (rad/s), eq. 57. */
static double friction(const msk_plant *p, double w, int j)
{
    double tau_c = FR(p, MSK_TAU_C, j);
    double stribeck = tau_c + (FR(p, MSK_TAU_S, j) - tau_c) * exp(-pow(fabs(w / FR(p, MSK_OMEGA_S, j)), FR(p, MSK_DELTA_S, j)));
    return tanh(w / FR(p, MSK_OMEGA_EPS, j)) * stribeck + FR(p, MSK_MU_V, j) * w;
}

/* Fraction of muscle i's force that reaches the skeleton (eq. 58): 1 - mu_c (loss), or
 * 1 + mu_c tanh(l_dot / l_dot_eps) with l_dot = L_i q_dot (coulomb: against the sliding). */
static double transmission(const msk_plant *p, int i, const double *qvel)
{
    if (MUS(p, MSK_TENDON_MODE, i) == 1.0) return 1.0 - MUS(p, MSK_MU_C, i);
    double l_dot = 0.0;
    for (int j = 0; j < p->nv; j++) l_dot += p->L[i * p->nv + j] * qvel[j];
    return 1.0 + MUS(p, MSK_MU_C, i) * tanh(l_dot / MUS(p, MSK_L_DOT_EPS, i));
}

/* Copy the pose part of x into MuJoCo's qpos, ball quaternions normalised. */
static void set_pose(const msk_plant *p, const double *x)
{
    double *qpos = p->data->qpos;
    for (int r = 0; r < p->njoint; r++) {
        int a = p->joints[3 * r + 1];
        if (p->joints[3 * r] == MSK_BALL) {
            double n = sqrt(x[a] * x[a] + x[a + 1] * x[a + 1] + x[a + 2] * x[a + 2] + x[a + 3] * x[a + 3]);
            for (int k = 0; k < 4; k++) qpos[a + k] = x[a + k] / n;
        } else {
            qpos[a] = x[a];
        }
    }
}

/* Tendon lengths and the dense muscle Jacobian L = dl/dq from MuJoCo's sparse ten_J. */
static void tendons(const msk_plant *p, double *l, double *L)
{
    const mjModel *m = p->model;
    const mjData *d = p->data;
    for (int i = 0; i < p->m; i++) {
        l[i] = d->ten_length[i];
        for (int j = 0; j < p->nv; j++) L[i * p->nv + j] = 0.0;
        int a = m->ten_J_rowadr[i];
        for (int k = 0; k < m->ten_J_rownnz[i]; k++) L[i * p->nv + m->ten_J_colind[a + k]] = d->ten_J[a + k];
    }
}

void msk_muscle_state(const msk_plant *p, const double *x)
{
    set_pose(p, x);
    mj_kinematics(p->model, p->data);
    mj_comPos(p->model, p->data);
    mj_tendon(p->model, p->data);
    tendons(p, p->l, p->L);
    const int theta = p->nq + p->nv;
    for (int i = 0; i < p->m; i++) p->f[i] = p->active[i] * spring(p, p->l[i] + MUS(p, MSK_R_S, i) * x[theta + i] - p->l_rest[i], i);
}

void msk_derivative(const msk_plant *p, const double *x, const double *v, double *dx)
{
    const int nq = p->nq, nv = p->nv, m = p->m;
    double *qvel = p->data->qvel, *torque = p->torque;
    msk_muscle_state(p, x);
    for (int j = 0; j < nv; j++) qvel[j] = x[nq + j];
    mj_makeM(p->model, p->data);
    mj_factorM(p->model, p->data);
    mj_comVel(p->model, p->data);
    mj_rne(p->model, p->data, 0, torque); /* torque <- C q_dot + tau_G */
    for (int j = 0; j < nv; j++) torque[j] = -torque[j] - friction(p, qvel[j], j);
    for (int i = 0; i < m; i++) {
        double f_link = transmission(p, i, qvel) * p->f[i];
        for (int j = 0; j < nv; j++) torque[j] -= p->L[i * nv + j] * f_link;
    }
    mj_solveM(p->model, p->data, p->acc, torque, 1);
    for (int j = 0; j < nv; j++) dx[nq + j] = p->acc[j];
    for (int r = 0; r < p->njoint; r++) {
        int a = p->joints[3 * r + 1], b = p->joints[3 * r + 2];
        if (p->joints[3 * r] == MSK_BALL) {
            /* alpha_dot = 1/2 alpha (x) [0, omega] (eq. 3), omega in the body frame */
            double qw = x[a], qx = x[a + 1], qy = x[a + 2], qz = x[a + 3];
            double w0 = x[nq + b], w1 = x[nq + b + 1], w2 = x[nq + b + 2];
            dx[a] = -0.5 * (qx * w0 + qy * w1 + qz * w2);
            dx[a + 1] = 0.5 * (qw * w0 + qy * w2 - qz * w1);
            dx[a + 2] = 0.5 * (qw * w1 + qz * w0 - qx * w2);
            dx[a + 3] = 0.5 * (qw * w2 + qx * w1 - qy * w0);
        } else {
            dx[a] = x[nq + b];
        }
    }
    const int theta = nq + nv;
    for (int i = 0; i < m; i++) {
        double td = x[theta + m + i];
        dx[theta + i] = td;
        dx[theta + m + i] = -MUS(p, MSK_MOTOR_DAMPING, i) * td - MUS(p, MSK_R_S_OVER_JT, i) * p->f[i] + MUS(p, MSK_G2, i) * v[i];
    }
}

static void normalise_balls(const msk_plant *p, double *x)
{
    for (int r = 0; r < p->njoint; r++) {
        if (p->joints[3 * r] != MSK_BALL) continue;
        int a = p->joints[3 * r + 1];
        double qn = sqrt(x[a] * x[a] + x[a + 1] * x[a + 1] + x[a + 2] * x[a + 2] + x[a + 3] * x[a + 3]);
        for (int k = 0; k < 4; k++) x[a + k] /= qn;
    }
}

void msk_rk4(const msk_plant *p, double *x, const double *v_in, double h, int substeps)
{
    const int n = p->nq + p->nv + 2 * p->m;
    double *k1 = p->work, *k2 = k1 + n, *k3 = k2 + n, *k4 = k3 + n, *xs = k4 + n, *v = xs + n;
    for (int i = 0; i < p->m; i++) {
        double vmax = MUS(p, MSK_V_MAX, i);
        v[i] = fmin(fmax(v_in[i], -vmax), vmax);
    }
    const double dt = h / substeps;
    for (int s = 0; s < substeps; s++) {
        msk_derivative(p, x, v, k1);
        for (int j = 0; j < n; j++) xs[j] = x[j] + 0.5 * dt * k1[j];
        msk_derivative(p, xs, v, k2);
        for (int j = 0; j < n; j++) xs[j] = x[j] + 0.5 * dt * k2[j];
        msk_derivative(p, xs, v, k3);
        for (int j = 0; j < n; j++) xs[j] = x[j] + dt * k3[j];
        msk_derivative(p, xs, v, k4);
        for (int j = 0; j < n; j++) x[j] += dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
        normalise_balls(p, x);
    }
    msk_muscle_state(p, x);
}

int msk_plant_step(const msk_plant *p, double *x, const double *v_in, double h, int substeps)
{
    const int n = p->nq + p->nv + 2 * p->m;
    for (int i = 0; i < p->m; i++)
        if (!isfinite(v_in[i])) return 1;
    double *stats = p->stats;
    for (int i = 0; i < p->m; i++) {
        double vmax = MUS(p, MSK_V_MAX, i);
        double a = fmin(fmax(v_in[i], -vmax), vmax);
        if (stats[2] != 0.0) {
            double d = a - p->v_prev[i];
            stats[0] += d * d;
            stats[1] += 1.0;
        }
        p->v_prev[i] = a;
    }
    stats[2] = 1.0;
    memcpy(p->x_next, x, n * sizeof(double));
    msk_rk4(p, p->x_next, v_in, h, substeps);
    for (int j = 0; j < n; j++) {
        if (!isfinite(p->x_next[j])) {
            msk_muscle_state(p, x);
            return 2;
        }
    }
    memcpy(x, p->x_next, n * sizeof(double));
    return 0;
}

/* out = x (+) eps e_dof: a hinge angle plus eps, a ball turned by eps about its body axis. */
static void perturb(const msk_plant *p, const double *x, int dof, double eps, double *out)
{
    memcpy(out, x, p->nq * sizeof(double));
    for (int r = 0; r < p->njoint; r++) {
        int kind = p->joints[3 * r], a = p->joints[3 * r + 1], b = p->joints[3 * r + 2];
        if (kind == MSK_BALL && b <= dof && dof < b + 3) {
            double s = sin(eps / 2.0), c = cos(eps / 2.0), e[3] = {0.0, 0.0, 0.0};
            e[dof - b] = s;
            double qw = x[a], qx = x[a + 1], qy = x[a + 2], qz = x[a + 3];
            /* q (x) [c, e] */
            out[a] = qw * c - qx * e[0] - qy * e[1] - qz * e[2];
            out[a + 1] = qw * e[0] + qx * c + qy * e[2] - qz * e[1];
            out[a + 2] = qw * e[1] - qx * e[2] + qy * c + qz * e[0];
            out[a + 3] = qw * e[2] + qx * e[1] - qy * e[0] + qz * c;
        } else if (kind == MSK_HINGE && b == dof) {
            out[a] = x[a] + eps;
        }
    }
}

static void mass_matrix(const msk_plant *p, const double *pose, double *H)
{
    set_pose(p, pose);
    mj_kinematics(p->model, p->data);
    mj_comPos(p->model, p->data);
    mj_makeM(p->model, p->data);
    mj_fullM(p->model, p->data, H);
}

void msk_model_terms(const msk_plant *p, const double *pose, double eps, double *H, double *dH, double *tau_G, double *l, double *L, double *scratch, double *Hs)
{
    const int nv = p->nv;
    for (int k = 0; k < nv; k++) {
        perturb(p, pose, k, eps, scratch);
        mass_matrix(p, scratch, H);
        perturb(p, pose, k, -eps, scratch);
        mass_matrix(p, scratch, Hs);
        for (int i = 0; i < nv * nv; i++) dH[k * nv * nv + i] = (H[i] - Hs[i]) / (2.0 * eps);
    }
    mass_matrix(p, pose, H);
    mj_tendon(p->model, p->data);
    tendons(p, l, L);
    for (int j = 0; j < nv; j++) p->data->qvel[j] = 0.0;
    mj_comVel(p->model, p->data);
    mj_rne(p->model, p->data, 0, tau_G);
}

/* -- the static pretension (eq. 14) ---------------------------------------------------------- */

/* Cholesky factor (lower, in place) of the n x n matrix A; 1 if A is not positive definite. */
int msk_cholesky(int n, double *A)
{
    for (int j = 0; j < n; j++) {
        double s = A[j * n + j];
        for (int k = 0; k < j; k++) s -= A[j * n + k] * A[j * n + k];
        if (!(s > 0.0)) return 1;
        A[j * n + j] = sqrt(s);
        for (int i = j + 1; i < n; i++) {
            double t = A[i * n + j];
            for (int k = 0; k < j; k++) t -= A[i * n + k] * A[j * n + k];
            A[i * n + j] = t / A[j * n + j];
        }
        for (int i = 0; i < j; i++) A[i * n + j] = 0.0;
    }
    return 0;
}

/* Solve (R R^T) x = b in place with the lower factor R. */
void msk_cholesky_solve(int n, const double *R, double *b)
{
    for (int i = 0; i < n; i++) {
        double s = b[i];
        for (int k = 0; k < i; k++) s -= R[i * n + k] * b[k];
        b[i] = s / R[i * n + i];
    }
    for (int i = n - 1; i >= 0; i--) {
        double s = b[i];
        for (int k = i + 1; k < n; k++) s -= R[k * n + i] * b[k];
        b[i] = s / R[i * n + i];
    }
}

/* The forces of multipliers lam: f = max(lo, -L lam) (the minimiser of the Lagrangian over f >= lo),
 * and the dual function's value 1/2 |f|^2 + (L lam) . f + tau . lam. */
static double dual(int m, int nv, const double *L, const double *tau, const double *lo, const double *lam, double *f)
{
    double value = 0.0;
    for (int i = 0; i < m; i++) {
        double g = 0.0;
        for (int j = 0; j < nv; j++) g -= L[i * nv + j] * lam[j];
        f[i] = g > lo[i] ? g : lo[i];
        value += 0.5 * f[i] * f[i] - g * f[i];
    }
    for (int j = 0; j < nv; j++) value += tau[j] * lam[j];
    return value;
}

/* The least-norm forces of the muscles above their bound (f > lo) for the torque the others leave,
 * f_F = L_F mu with (L_F^T L_F) mu = -tau - L_B^T lo_B: the exact solution once the set is right.
 * Kept when they stay above their bounds. */
static void polish(int m, int nv, const double *L, const double *tau, const double *lo, double *f, double *M, double *c)
{
    for (int j = 0; j < nv; j++) c[j] = -tau[j];
    memset(M, 0, nv * nv * sizeof(double));
    for (int i = 0; i < m; i++) {
        if (f[i] > lo[i]) {
            for (int a = 0; a < nv; a++)
                for (int b = 0; b < nv; b++) M[a * nv + b] += L[i * nv + a] * L[i * nv + b];
        } else {
            for (int j = 0; j < nv; j++) c[j] -= L[i * nv + j] * lo[i];
        }
    }
    if (msk_cholesky(nv, M)) return;
    msk_cholesky_solve(nv, M, c);
    for (int i = 0; i < m; i++) {
        if (!(f[i] > lo[i])) continue;
        double g = 0.0;
        for (int j = 0; j < nv; j++) g += L[i * nv + j] * c[j];
        if (!(g >= lo[i])) return;
    }
    for (int i = 0; i < m; i++) {
        if (!(f[i] > lo[i])) continue;
        double g = 0.0;
        for (int j = 0; j < nv; j++) g += L[i * nv + j] * c[j];
        f[i] = g;
    }
}

int msk_least_norm_forces(int m, int nv, const double *L, const double *tau, const double *lo, double *f, double *work)
{
    /* The dual of min 1/2 |f|^2 s.t. -L^T f = tau, f >= lo is the concave, piecewise quadratic
     * d(lam) = min_{f >= lo} 1/2 |f|^2 - lam . (-L^T f - tau), maximised by a semismooth Newton
     * method with backtracking; its gradient is -r, r = -L^T f - tau the torque residual, and its
     * generalised Hessian -M, M = sum of L_i^T L_i over the muscles above their bound. At the
     * maximiser's active set the Newton step is exact, so it ends at rounding level. */
    double *lam = work, *r = lam + nv, *step = r + nv, *M = step + nv, *trial = M + nv * nv, *f_trial = trial + m;
    double bound = 1.0;
    for (int j = 0; j < nv; j++) bound = fmax(bound, fabs(tau[j]));
    for (int i = 0; i < m; i++) bound = fmax(bound, fabs(lo[i]));
    memset(lam, 0, nv * sizeof(double));
    double value = dual(m, nv, L, tau, lo, lam, f);
    for (int iter = 0; iter < 200; iter++) {
        /* done when the residual is at the rounding level of the torques the forces make */
        double worst = 0.0, slope = 0.0, scale = fmax(1.0, bound);
        for (int j = 0; j < nv; j++) {
            double s = -tau[j];
            for (int i = 0; i < m; i++) {
                s -= L[i * nv + j] * f[i];
                scale += fabs(L[i * nv + j] * f[i]);
            }
            r[j] = s;
            worst = fmax(worst, fabs(s));
        }
        if (worst <= 1e-12 * scale) {
            polish(m, nv, L, tau, lo, f, M, r);
            return 0;
        }
        /* M = sum over the muscles above their bound of L_i^T L_i (the generalised Hessian's negative) */
        double trace = 0.0;
        memset(M, 0, nv * nv * sizeof(double));
        for (int i = 0; i < m; i++) {
            double g = 0.0;
            for (int j = 0; j < nv; j++) g -= L[i * nv + j] * lam[j];
            if (g <= lo[i] && iter > 0) continue;
            for (int a = 0; a < nv; a++)
                for (int b = 0; b < nv; b++) M[a * nv + b] += L[i * nv + a] * L[i * nv + b];
        }
        for (int a = 0; a < nv; a++) trace += M[a * nv + a];
        for (int a = 0; a < nv; a++) M[a * nv + a] += 1e-14 * (trace > 0.0 ? trace : 1.0);
        if (msk_cholesky(nv, M)) return 1;
        /* the Newton (ascent) direction -M^-1 r, and the dual's slope along it */
        for (int j = 0; j < nv; j++) step[j] = r[j];
        msk_cholesky_solve(nv, M, step);
        for (int j = 0; j < nv; j++) {
            step[j] = -step[j];
            slope += -r[j] * step[j];
        }
        double t = 1.0, trial_value = value;
        for (int k = 0; k < 60; k++, t *= 0.5) {
            for (int j = 0; j < nv; j++) trial[j] = lam[j] + t * step[j];
            trial_value = dual(m, nv, L, tau, lo, trial, f_trial);
            if (trial_value >= value + 1e-4 * t * slope) break;
        }
        memcpy(lam, trial, nv * sizeof(double));
        memcpy(f, f_trial, m * sizeof(double));
        value = trial_value;
        double norm = 0.0;
        for (int j = 0; j < nv; j++) norm = fmax(norm, fabs(lam[j]));
        if (!isfinite(norm) || norm > 1e15 * bound) return 1; /* the dual is unbounded: infeasible */
    }
    return 1;
}

/* -- the RK4 stability rate ------------------------------------------------------------------- */

double msk_largest_generalized_eigenvalue(int nv, const double *H, const double *B, double *work)
{
    /* H = R R^T, C = R^-1 B R^-T (symmetric, the same eigenvalues as H^-1 B), cyclic Jacobi on C. */
    double *R = work, *C = R + nv * nv, *T = C + nv * nv;
    memcpy(R, H, nv * nv * sizeof(double));
    if (msk_cholesky(nv, R)) return -1.0;
    for (int col = 0; col < nv; col++) { /* T = R^-1 B */
        for (int i = 0; i < nv; i++) {
            double s = B[i * nv + col];
            for (int k = 0; k < i; k++) s -= R[i * nv + k] * T[k * nv + col];
            T[i * nv + col] = s / R[i * nv + i];
        }
    }
    for (int row = 0; row < nv; row++) { /* C = T R^-T, i.e. C^T = R^-1 T^T */
        for (int i = 0; i < nv; i++) {
            double s = T[row * nv + i];
            for (int k = 0; k < i; k++) s -= R[i * nv + k] * C[row * nv + k];
            C[row * nv + i] = s / R[i * nv + i];
        }
    }
    for (int sweep = 0; sweep < 100; sweep++) {
        double off = 0.0, diag = 0.0;
        for (int i = 0; i < nv; i++) {
            diag += C[i * nv + i] * C[i * nv + i];
            for (int j = i + 1; j < nv; j++) off += C[i * nv + j] * C[i * nv + j];
        }
        if (off <= 1e-30 * diag || off == 0.0) break;
        for (int a = 0; a < nv; a++) {
            for (int b = a + 1; b < nv; b++) {
                double apq = 0.5 * (C[a * nv + b] + C[b * nv + a]);
                if (apq == 0.0) continue;
                double theta = (C[b * nv + b] - C[a * nv + a]) / (2.0 * apq);
                double t = (theta >= 0.0 ? 1.0 : -1.0) / (fabs(theta) + sqrt(theta * theta + 1.0));
                double c = 1.0 / sqrt(t * t + 1.0), s = t * c;
                for (int k = 0; k < nv; k++) { /* C <- G^T C G */
                    double ka = C[k * nv + a], kb = C[k * nv + b];
                    C[k * nv + a] = c * ka - s * kb;
                    C[k * nv + b] = s * ka + c * kb;
                }
                for (int k = 0; k < nv; k++) {
                    double ak = C[a * nv + k], bk = C[b * nv + k];
                    C[a * nv + k] = c * ak - s * bk;
                    C[b * nv + k] = s * ak + c * bk;
                }
            }
        }
    }
    double largest = -INFINITY;
    for (int i = 0; i < nv; i++) largest = fmax(largest, C[i * nv + i]);
    return largest;
}

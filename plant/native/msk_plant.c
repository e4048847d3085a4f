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

/* Regularised Stribeck torque (N m) of degree of freedom j at velocity w (rad/s), eq. 57. Where tau_s = tau_c the
 * Stribeck term's weight is 0 and its exponential is not computed, and where both are 0 (a published model's
 * import: viscous friction alone) neither is the tanh that 0 scales: the same numbers to the bit. */
static double friction(const msk_plant *p, double w, int j)
{
    double tau_c = FR(p, MSK_TAU_C, j), excess = FR(p, MSK_TAU_S, j) - tau_c, viscous = FR(p, MSK_MU_V, j) * w;
    if (excess == 0.0 && tau_c == 0.0) return viscous;
    double stribeck = excess == 0.0 ? tau_c + excess : tau_c + excess * exp(-pow(fabs(w / FR(p, MSK_OMEGA_S, j)), FR(p, MSK_DELTA_S, j)));
    return tanh(w / FR(p, MSK_OMEGA_EPS, j)) * stribeck + viscous;
}

/* Fraction of muscle i's force that reaches the skeleton (eq. 58): 1 - mu_c (loss), or
 * 1 + mu_c tanh(l_dot / l_dot_eps) with l_dot = L_i q_dot (coulomb: against the sliding). */
static double transmission(const msk_plant *p, int i, const double *q_dot)
{
    if (MUS(p, MSK_TENDON_MODE, i) == 1.0) return 1.0 - MUS(p, MSK_MU_C, i);
    double l_dot = 0.0;
    for (int j = 0; j < p->nv; j++) l_dot += p->L[i * p->nv + j] * q_dot[j];
    return 1.0 + MUS(p, MSK_MU_C, i) * tanh(l_dot / MUS(p, MSK_L_DOT_EPS, i));
}

/* A coupled joint's angle offset sum_k a_k u^k at u = s - s0, with its first and second derivatives. */
static double coupling(const double *coef, double u, double *d1, double *d2)
{
    const double *a = coef + 2;
    *d1 = a[1] + u * (2.0 * a[2] + u * (3.0 * a[3] + u * 4.0 * a[4]));
    *d2 = 2.0 * a[2] + u * (6.0 * a[3] + u * 12.0 * a[4]);
    return a[0] + u * (a[1] + u * (a[2] + u * (a[3] + u * a[4])));
}

/* MuJoCo's address of joint r's first qpos (k = 0) or dof (k = 1) entry. */
static int mj_address(const msk_plant *p, int r, int k) { return p->ncouple ? p->mj_joints[2 * r + k] : p->joints[3 * r + 1 + k]; }

/* Copy the pose part of x into MuJoCo's qpos, ball quaternions normalised; coupled joints from their
 * sources, and (coupled) J = dq_MuJoCo/dq into p->full. */
static void set_pose(const msk_plant *p, const double *x)
{
    double *qpos = p->data->qpos;
    for (int r = 0; r < p->njoint; r++) {
        int a = p->joints[3 * r + 1], A = mj_address(p, r, 0);
        if (p->joints[3 * r] == MSK_BALL) {
            double n = sqrt(x[a] * x[a] + x[a + 1] * x[a + 1] + x[a + 2] * x[a + 2] + x[a + 3] * x[a + 3]);
            for (int k = 0; k < 4; k++) qpos[A + k] = x[a + k] / n;
        } else {
            qpos[A] = x[a];
        }
    }
    if (!p->ncouple) return;
    const int nv = p->nv, nvf = p->model->nv;
    double *J = p->full;
    for (int i = 0; i < nvf * nv; i++) J[i] = 0.0;
    for (int r = 0; r < p->njoint; r++) {
        int b = p->joints[3 * r + 2], B = mj_address(p, r, 1);
        for (int k = 0; k < (p->joints[3 * r] == MSK_BALL ? 3 : 1); k++) J[(B + k) * nv + b + k] = 1.0;
    }
    for (int c = 0; c < p->ncouple; c++) {
        const int *e = p->couple + 4 * c;
        const double *coef = p->coef + 7 * c;
        double d1, d2;
        qpos[e[0]] = coef[0] + coupling(coef, e[2] < 0 ? 0.0 : qpos[e[2]] - coef[1], &d1, &d2);
        for (int j = 0; j < nv; j++) J[e[1] * nv + j] = e[3] < 0 ? 0.0 : d1 * J[e[3] * nv + j];
    }
}

/* MuJoCo's qvel and qacc (the coupled joints' acceleration at zero independent acceleration) of the
 * independent rates q_dot (NULL: at rest), at the pose set. */
static void set_rates(const msk_plant *p, const double *q_dot)
{
    const int nvf = p->model->nv;
    double *qvel = p->data->qvel, *qacc = p->data->qacc;
    for (int j = 0; j < nvf; j++) qvel[j] = qacc[j] = 0.0;
    if (!q_dot) return;
    if (!p->ncouple) {
        for (int j = 0; j < nvf; j++) qvel[j] = q_dot[j];
        return;
    }
    const double *J = p->full;
    for (int i = 0; i < nvf; i++)
        for (int j = 0; j < p->nv; j++) qvel[i] += J[i * p->nv + j] * q_dot[j];
    for (int c = 0; c < p->ncouple; c++) { /* q = s(q_src): q'' = s' q_src'' + s'' q_src'^2 */
        const int *e = p->couple + 4 * c;
        if (e[2] < 0) continue;
        double d1, d2;
        coupling(p->coef + 7 * c, p->data->qpos[e[2]] - p->coef[7 * c + 1], &d1, &d2);
        qacc[e[1]] = d2 * qvel[e[3]] * qvel[e[3]] + d1 * qacc[e[3]];
    }
}

size_t msk_coupled_work_size(int nvf, int nv, int m) { return (void)m, (size_t)MSK_COUPLED_WORK(nvf, nv, m); }

/* The data's kinematics no longer those msk_muscle_state left (see posed in msk_plant.h). */
static void forget_pose(const msk_plant *p)
{
    if (p->posed) p->posed[0] = 0.0;
}

const double *msk_length_offset(const mjModel *m)
{
    int k = mj_name2id(m, mjOBJ_NUMERIC, "msk_tendon_length_offset");
    return k >= 0 && m->numeric_size[k] == m->ntendon ? m->numeric_data + m->numeric_adr[k] : NULL;
}

void msk_expand(const msk_plant *p, const double *alpha, const double *q_dot)
{
    forget_pose(p);
    set_pose(p, alpha);
    set_rates(p, q_dot);
}

/* out (nv) = J^T v (nvf), with the coupled rig's J. */
static void jacobian_transpose_times(const msk_plant *p, const double *v, double *out)
{
    const int nv = p->nv, nvf = p->model->nv;
    for (int j = 0; j < nv; j++) out[j] = 0.0;
    for (int k = 0; k < nvf; k++)
        for (int j = 0; j < nv; j++) out[j] += p->full[k * nv + j] * v[k];
}

/* The coupled rig's scratch (MSK_COUPLED_WORK): J, MuJoCo's H, H J, a bias, the reduced H. */
typedef struct {
    double *J, *Hf, *HJ, *bias, *H;
} coupled_work;

static coupled_work coupled_scratch(const msk_plant *p)
{
    const int nv = p->nv, nvf = p->model->nv;
    coupled_work w;
    w.J = p->full, w.Hf = w.J + nvf * nv, w.HJ = w.Hf + nvf * nvf, w.bias = w.HJ + nvf * nv, w.H = w.bias + nvf;
    return w;
}

/* The reduced mass matrix H = J^T H_MuJoCo J (nv x nv) of a coupled rig, from MuJoCo's M at the current pose. */
static void reduced_mass_matrix(const msk_plant *p, double *H)
{
    const int nv = p->nv, nvf = p->model->nv;
    coupled_work w = coupled_scratch(p);
    mj_fullM(p->model, p->data, w.Hf);
    /* HJ = H_MuJoCo J over J's nonzero entries (J is sparse: a coupled dof follows one source), each sum in the
     * order of l and without its zero products: the same to the bit as the dense product */
    for (int i = 0; i < nvf * nv; i++) w.HJ[i] = 0.0;
    for (int l = 0; l < nvf; l++)
        for (int j = 0; j < nv; j++) {
            double g = w.J[l * nv + j];
            if (g != 0.0)
                for (int k = 0; k < nvf; k++) {
                    double h = w.Hf[k * nvf + l];
                    if (h != 0.0) w.HJ[k * nv + j] += h * g;
                }
        }
    for (int i = 0; i < nv * nv; i++) H[i] = 0.0;
    for (int k = 0; k < nvf; k++)
        for (int a = 0; a < nv; a++) {
            double j = w.J[k * nv + a];
            if (j != 0.0)
                for (int b = 0; b < nv; b++) H[a * nv + b] += j * w.HJ[k * nv + b];
        }
}

/* Tendon lengths (with the model's constant stretches, length_offset) and the dense muscle Jacobian L = dl/dq
 * from MuJoCo's sparse ten_J; coupled, L = ten_J J from ten_J's nonzeros in their column order (the dense product's
 * sums, term for term). */
static void tendons(const msk_plant *p, double *l, double *L)
{
    const mjModel *m = p->model;
    const mjData *d = p->data;
    const int nv = p->ncouple ? p->nv : m->nv;
    for (int i = 0; i < p->m; i++) {
        l[i] = p->length_offset ? d->ten_length[i] + p->length_offset[i] : d->ten_length[i];
        double *row = L + i * nv;
        for (int j = 0; j < nv; j++) row[j] = 0.0;
        const int a = m->ten_J_rowadr[i], nnz = m->ten_J_rownnz[i];
        if (!p->ncouple) {
            for (int k = 0; k < nnz; k++) row[m->ten_J_colind[a + k]] = d->ten_J[a + k];
            continue;
        }
        for (int k = 0; k < nnz; k++) {
            const double g = d->ten_J[a + k];
            if (g == 0.0) continue;
            const double *J = p->full + m->ten_J_colind[a + k] * nv;
            for (int j = 0; j < nv; j++) row[j] += g * J[j];
        }
    }
}

void msk_muscle_state(const msk_plant *p, const double *x)
{
    double *posed = p->posed;
    if (!posed || posed[0] != 1.0 || memcmp(posed + 1, x, p->nq * sizeof(double))) {
        set_pose(p, x);
        mj_kinematics(p->model, p->data);
        mj_comPos(p->model, p->data);
        mj_tendon(p->model, p->data);
        tendons(p, p->l, p->L);
        if (posed) posed[0] = 1.0, memcpy(posed + 1, x, p->nq * sizeof(double));
    }
    const int theta = p->nq + p->nv;
    for (int i = 0; i < p->m; i++) p->f[i] = p->active[i] * spring(p, p->l[i] + MUS(p, MSK_R_S, i) * x[theta + i] - p->l_rest[i], i);
}

/* The skeleton's acceleration (into p->acc) of a coupled rig at the pose set, under the joint torques
 * `torque` (friction and muscles, overwritten): H acc = torque - J^T (C_MuJoCo J q_dot + tau_G +
 * H_MuJoCo q_ddot0), the chain rule's q_ddot0 = s'' s_dot^2 through MuJoCo's recursive Newton-Euler. */
static void coupled_acceleration(const msk_plant *p, const double *q_dot, double *torque)
{
    coupled_work w = coupled_scratch(p);
    set_rates(p, q_dot);
    mj_makeM(p->model, p->data);
    reduced_mass_matrix(p, w.H);
    mj_comVel(p->model, p->data);
    mj_rne(p->model, p->data, 1, w.bias);
    jacobian_transpose_times(p, w.bias, p->acc);
    for (int j = 0; j < p->nv; j++) torque[j] -= p->acc[j];
    msk_cholesky(p->nv, w.H);
    msk_cholesky_solve(p->nv, w.H, torque);
    memcpy(p->acc, torque, p->nv * sizeof(double));
}

void msk_derivative(const msk_plant *p, const double *x, const double *v, double *dx)
{
    const int nq = p->nq, nv = p->nv, m = p->m;
    const double *q_dot = x + nq;
    double *torque = p->torque;
    msk_muscle_state(p, x);
    if (!p->ncouple) {
        double *qvel = p->data->qvel;
        for (int j = 0; j < nv; j++) qvel[j] = q_dot[j];
        mj_makeM(p->model, p->data);
        mj_factorM(p->model, p->data);
        mj_comVel(p->model, p->data);
        mj_rne(p->model, p->data, 0, torque); /* torque <- C q_dot + tau_G */
        for (int j = 0; j < nv; j++) torque[j] = -torque[j];
    } else {
        for (int j = 0; j < nv; j++) torque[j] = 0.0;
    }
    for (int j = 0; j < nv; j++) torque[j] -= friction(p, q_dot[j], j);
    for (int i = 0; i < m; i++) {
        double f_link = transmission(p, i, q_dot) * p->f[i];
        for (int j = 0; j < nv; j++) torque[j] -= p->L[i * nv + j] * f_link;
    }
    if (!p->ncouple)
        mj_solveM(p->model, p->data, p->acc, torque, 1);
    else
        coupled_acceleration(p, q_dot, torque);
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

void msk_mass_model(mjModel *copy)
{
    for (int b = 0; b < copy->nbody; b++) copy->body_geomnum[b] = 0;
    for (int s = 0; s < copy->nsite; s++) copy->site_sameframe[s] = mjSAMEFRAME_BODY;
}

/* H at `pose`, from the kinematics of `model` (the rig's, or its msk_mass_model: the same H) */
static void mass_matrix(const msk_plant *p, const mjModel *model, const double *pose, double *H)
{
    forget_pose(p);
    set_pose(p, pose);
    mj_kinematics(model, p->data);
    mj_comPos(model, p->data);
    mj_makeM(model, p->data);
    if (p->ncouple)
        reduced_mass_matrix(p, H);
    else
        mj_fullM(p->model, p->data, H);
}

void msk_model_terms(const msk_plant *p, const double *pose, double eps, double *H, double *dH, double *tau_G, double *l, double *L, double *scratch, double *Hs)
{
    const int nv = p->nv;
    const mjModel *bodies = p->mass_model ? p->mass_model : p->model; /* the perturbed poses need H alone */
    for (int k = 0; k < nv; k++) {
        perturb(p, pose, k, eps, scratch);
        mass_matrix(p, bodies, scratch, H);
        perturb(p, pose, k, -eps, scratch);
        mass_matrix(p, bodies, scratch, Hs);
        for (int i = 0; i < nv * nv; i++) dH[k * nv * nv + i] = (H[i] - Hs[i]) / (2.0 * eps);
    }
    mass_matrix(p, p->model, pose, H); /* the full kinematics: the tendons' paths follow */
    mj_tendon(p->model, p->data);
    tendons(p, l, L);
    set_rates(p, NULL);
    mj_comVel(p->model, p->data);
    if (p->ncouple) { /* tau_G = J^T tau_G_MuJoCo */
        double *bias = coupled_scratch(p).bias;
        mj_rne(p->model, p->data, 0, bias);
        jacobian_transpose_times(p, bias, tau_G);
    } else {
        mj_rne(p->model, p->data, 0, tau_G);
    }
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

/* Goldfarb and Idnani's dual active-set method for eq. 14, the algorithm of quadprog: from the
 * unconstrained minimiser f = 0, constraints are added one at a time (the torque equalities first, then
 * the most violated force bound), each by a step along the primal direction z (the new constraint's
 * normal projected off the active ones) and the dual direction r (the active multipliers' change), a
 * bound whose multiplier would turn negative leaving the active set on the way. The active normals
 * N = Q [R; 0] are kept as an orthogonal Q and an upper triangular R, updated by Givens rotations.
 *
 * Constraint c < nv is the torque equality -L[:, c] . f = tau[c], nv <= c < nv + m the bound
 * f[c - nv] >= lo, nv + m <= c < nv + 2m (with upper bounds) the bound f[c - nv - m] <= hi. */

typedef struct {
    int m, nv, q;
    const double *L, *tau, *lo, *hi; /* hi NULL: no upper bounds */
    double *Q, *R, *d, *z, *r, *u, *active; /* active: the constraints in the active set, as doubles */
} dual_set;

/* the normal of constraint c, signed: -L[:, c] for an equality, e_i for a lower bound, -e_i for an upper one */
static void normal(const dual_set *a, int c, double sign, double *n)
{
    const int m = a->m, nv = a->nv;
    for (int i = 0; i < m; i++) n[i] = c < nv ? -sign * a->L[i * nv + c] : 0.0;
    if (c >= nv + m) n[c - nv - m] = -sign;
    else if (c >= nv) n[c - nv] = sign;
}

/* (x, y) <- (c x + s y, -s x + c y) */
static void rotate(double *x, double *y, double c, double s)
{
    double t = c * *x + s * *y;
    *y = -s * *x + c * *y;
    *x = t;
}

/* Q's columns j and j + 1 turned so that Q^T n changes by the rotation (c, s) of its entries j, j + 1 */
static void rotate_q(dual_set *a, int j, double c, double s)
{
    for (int i = 0; i < a->m; i++) rotate(&a->Q[i * a->m + j], &a->Q[i * a->m + j + 1], c, s);
}

/* d = Q^T n, z = Q[:, q:] d[q:], r = R^-1 d[:q]; returns |d[q:]|^2 = z . n */
static double directions(dual_set *a, const double *n)
{
    const int m = a->m, q = a->q;
    double zz = 0.0;
    for (int k = 0; k < m; k++) {
        double s = 0.0;
        for (int i = 0; i < m; i++) s += a->Q[i * m + k] * n[i];
        a->d[k] = s;
        if (k >= q) zz += s * s;
    }
    for (int i = 0; i < m; i++) {
        double s = 0.0;
        for (int k = q; k < m; k++) s += a->Q[i * m + k] * a->d[k];
        a->z[i] = s;
    }
    for (int j = q - 1; j >= 0; j--) {
        double s = a->d[j];
        for (int k = j + 1; k < q; k++) s -= a->R[j * m + k] * a->r[k];
        a->r[j] = s / a->R[j * m + j];
    }
    return zz;
}

/* constraint c joins the active set with multiplier u (d = Q^T n from directions) */
static void add(dual_set *a, int c, double u)
{
    const int m = a->m, q = a->q;
    for (int k = m - 1; k > q; k--) { /* zero d[q+1:] from the bottom up */
        double h = hypot(a->d[k - 1], a->d[k]);
        if (h == 0.0) continue;
        double cs = a->d[k - 1] / h, sn = a->d[k] / h;
        a->d[k - 1] = h, a->d[k] = 0.0;
        rotate_q(a, k - 1, cs, sn);
    }
    for (int j = 0; j <= q; j++) a->R[j * m + q] = a->d[j];
    a->active[q] = c, a->u[q] = u;
    a->q = q + 1;
}

/* the active constraint at position k leaves; R made triangular again */
static void drop(dual_set *a, int k)
{
    const int m = a->m, q = a->q;
    for (int j = k; j < q - 1; j++) {
        a->active[j] = a->active[j + 1], a->u[j] = a->u[j + 1];
        for (int i = 0; i < q; i++) a->R[i * m + j] = a->R[i * m + j + 1];
    }
    for (int j = k; j < q - 1; j++) { /* the subdiagonal entry R[j+1][j] */
        double h = hypot(a->R[j * m + j], a->R[(j + 1) * m + j]);
        if (h == 0.0) continue;
        double cs = a->R[j * m + j] / h, sn = a->R[(j + 1) * m + j] / h;
        for (int col = j; col < q - 1; col++) rotate(&a->R[j * m + col], &a->R[(j + 1) * m + col], cs, sn);
        a->R[(j + 1) * m + j] = 0.0;
        rotate_q(a, j, cs, sn);
    }
    a->q = q - 1;
}

static int is_active(const dual_set *a, int c)
{
    for (int j = 0; j < a->q; j++)
        if ((int)a->active[j] == c) return 1;
    return 0;
}

/* the bound of constraint c >= nv and the force it bounds */
static double bound_of(const dual_set *a, int c, int *i)
{
    *i = c - a->nv < a->m ? c - a->nv : c - a->nv - a->m;
    return c - a->nv < a->m ? a->lo[*i] : a->hi[*i];
}

/* slack of constraint c at f (its normal with the sign +1) */
static double slack(const dual_set *a, int c, const double *f)
{
    if (c >= a->nv + a->m) return a->hi[c - a->nv - a->m] - f[c - a->nv - a->m];
    if (c >= a->nv) return f[c - a->nv] - a->lo[c - a->nv];
    double s = -a->tau[c];
    for (int i = 0; i < a->m; i++) s -= a->L[i * a->nv + c] * f[i];
    return s;
}

/* the torques' scale at f (N m): the largest of |tau_c| + sum_i |L_ic| max(|f_i|, |lo_i|) over the degrees of
 * freedom (the forces are at least their bounds), against which a torque residual is judged: moment arms of
 * 1e-25 m on a degree of freedom that other muscles move are rounding, and so is the torque they would make */
static double torque_scale(const dual_set *a, const double *f)
{
    double scale = 0.0;
    for (int c = 0; c < a->nv; c++) {
        double size = fabs(a->tau[c]);
        for (int i = 0; i < a->m; i++) size += fabs(a->L[i * a->nv + c]) * fmax(fabs(f[i]), fabs(a->lo[i]));
        scale = fmax(scale, size);
    }
    return scale;
}

/* Whether f meets every constraint within rounding (whatever the active set says: steps of huge length lose
 * the active constraints' precision) and is finite. */
static int admissible(const dual_set *a, const double *f)
{
    double torques = torque_scale(a, f);
    if (!isfinite(torques)) return 0;
    for (int c = 0; c < a->nv; c++)
        if (!(fabs(slack(a, c, f)) <= 1e-9 * torques)) return 0;
    for (int i = 0; i < a->m; i++) {
        if (!(f[i] - a->lo[i] >= -1e-9 * fmax(1.0, fabs(a->lo[i])))) return 0;
        if (a->hi && !(a->hi[i] - f[i] >= -1e-9 * fmax(1.0, fabs(a->hi[i])))) return 0;
    }
    return 1;
}

/* The cold solve: Goldfarb and Idnani's method from f = 0; 0 (and, with set, the active bounds) or 1. */
static int dual_active_set(dual_set *a, double *f, unsigned char *set, double *n)
{
    const int m = a->m, nv = a->nv, bounds = a->hi ? 2 * m : m;
    for (int i = 0; i < m * m; i++) a->Q[i] = i % (m + 1) == 0 ? 1.0 : 0.0;
    for (int i = 0; i < m; i++) f[i] = 0.0;
    const double tol = 1e-12;
    for (int iteration = 0; iteration < 10 * (bounds + nv) + 20; iteration++) {
        /* the constraint to add: the first torque equality not met, else the most violated bound */
        int p = -1;
        double s = 0.0, torques = torque_scale(a, f);
        for (int c = 0; c < nv && p < 0; c++) {
            double sl = slack(a, c, f);
            if (fabs(sl) > tol * torques && !is_active(a, c)) p = c, s = sl;
        }
        for (int c = nv; c < nv + bounds && (p < 0 || p >= nv); c++) {
            int i;
            double sl = slack(a, c, f), bound = bound_of(a, c, &i);
            if (sl < -tol * fmax(1.0, fabs(bound)) && (p < 0 || sl < s) && !is_active(a, c)) p = c, s = sl;
        }
        if (p < 0) {
            if (!admissible(a, f)) return 1;
            if (set) {
                for (int i = 0; i < m; i++) set[i] = MSK_FREE;
                for (int j = 0; j < a->q; j++) {
                    int c = (int)a->active[j], i;
                    if (c < nv) continue; /* a torque */
                    bound_of(a, c, &i);
                    set[i] = c < nv + m ? MSK_AT_LO : MSK_AT_HI;
                }
            }
            return 0;
        }
        double sign = s > 0.0 ? -1.0 : 1.0, up = 0.0; /* an equality above its value is met from the other side */
        s *= sign;
        normal(a, p, sign, n);
        double nn = 0.0;
        for (int i = 0; i < m; i++) nn += n[i] * n[i];
        for (int drops = 0; drops <= m + 1; drops++) {
            double zz = directions(a, n), t1 = INFINITY;
            int k = -1;
            for (int j = 0; j < a->q; j++)
                if (a->active[j] >= nv && a->r[j] > 0.0 && a->u[j] / a->r[j] < t1) t1 = a->u[j] / a->r[j], k = j;
            int dependent = zz <= 1e-20 * nn;
            double t2 = dependent ? INFINITY : -s / zz, t = fmin(t1, t2);
            if (!isfinite(t)) return 1; /* no step: the constraints cannot all hold */
            if (!dependent)
                for (int i = 0; i < m; i++) f[i] += t * a->z[i];
            for (int j = 0; j < a->q; j++) a->u[j] -= t * a->r[j];
            up += t;
            if (!dependent) s += t * zz;
            if (t2 <= t1) {
                add(a, p, up);
                break;
            }
            drop(a, k);
        }
    }
    return 1;
}

/* The warm solve from the active set of an earlier solve (set: each force free or held at a bound). With
 * the held forces f_B at their bounds, eq. 14's stationarity f = -L lambda + mu_lo - mu_hi (the bounds'
 * multipliers, >= 0, zero on the free forces) and its torque give the free forces f_F = -L_F lambda with
 * (L_F^T L_F) lambda = tau + L_B^T f_B, nv equations. y = -L lambda then places every force: beyond a
 * bound, held there (a free force outside its bounds, or a held one whose multiplier keeps its sign);
 * inside both, free. The solve repeats until the set does (the primal-dual active-set method): one or
 * two solves of nv x nv where eq. 14 changed little since the set was found, and then f meets the KKT
 * conditions as the cold solve's does, the same forces to rounding. Returns 0 and f (set: the new active
 * set), or 1 when the set keeps changing, L_F^T L_F is singular or ill-conditioned, or f does not meet
 * the constraints (the cold solve then decides). */
static int warm_active_set(const dual_set *a, double *f, unsigned char *set, double *G, double *lambda)
{
    const int m = a->m, nv = a->nv;
    for (int round = 0; round < nv + 8; round++) {
        int free_forces = 0;
        for (int k = 0; k < nv * nv; k++) G[k] = 0.0;
        for (int k = 0; k < nv; k++) lambda[k] = a->tau[k];
        for (int i = 0; i < m; i++) {
            const double *row = a->L + i * nv;
            if (set[i] == MSK_FREE) {
                free_forces++;
                for (int j = 0; j < nv; j++)
                    for (int k = 0; k <= j; k++) G[j * nv + k] += row[j] * row[k];
            } else {
                double held = set[i] == MSK_AT_LO ? a->lo[i] : a->hi[i];
                for (int k = 0; k < nv; k++) lambda[k] += row[k] * held;
            }
        }
        if (free_forces < nv) return 1;
        double largest = 0.0;
        for (int j = 0; j < nv; j++) largest = fmax(largest, G[j * nv + j]);
        if (msk_cholesky(nv, G)) return 1; /* it reads the lower triangle */
        for (int j = 0; j < nv; j++) /* a pivot at rounding's size: L_F^T L_F is as good as singular */
            if (!(G[j * nv + j] * G[j * nv + j] > 1e-10 * largest)) return 1;
        msk_cholesky_solve(nv, G, lambda);
        int changed = 0;
        for (int i = 0; i < m; i++) {
            double y = 0.0;
            for (int k = 0; k < nv; k++) y -= a->L[i * nv + k] * lambda[k];
            double tol_lo = 1e-12 * fmax(1.0, fabs(a->lo[i])), tol_hi = a->hi ? 1e-12 * fmax(1.0, fabs(a->hi[i])) : 0.0;
            unsigned char place = set[i]; /* within rounding of a bound, a force stays where it is */
            if (y < a->lo[i] - tol_lo) place = MSK_AT_LO;
            else if (a->hi && y > a->hi[i] + tol_hi) place = MSK_AT_HI;
            else if (y > a->lo[i] + tol_lo && (!a->hi || y < a->hi[i] - tol_hi)) place = MSK_FREE;
            changed |= place != set[i];
            set[i] = place;
            f[i] = place == MSK_AT_LO ? a->lo[i] : place == MSK_AT_HI ? a->hi[i] : y;
        }
        if (!changed) return !admissible(a, f);
    }
    return 1;
}

size_t msk_least_norm_forces_work_size(int m, int nv) { return (size_t)MSK_LEAST_NORM_WORK(m, nv); }

int msk_least_norm_forces(int m, int nv, const double *L, const double *tau, const double *lo, const double *hi, unsigned char *set, double *f, double *work)
{
    dual_set a = {m, nv, 0, L, tau, lo, hi, work, work + m * m, work + 2 * m * m, 0, 0, 0, 0};
    a.z = a.d + m, a.r = a.z + m, a.u = a.r + m, a.active = a.u + m;
    double *n = a.active + m, *G = n + m, *lambda = G + nv * nv;
    int bounds_meet = 1; /* no force can be both at least lo and at most a lower hi */
    for (int i = 0; i < m && hi; i++) bounds_meet &= lo[i] <= hi[i];
    int warm = bounds_meet && set != NULL;
    for (int i = 0; i < m && warm; i++) warm = set[i] == MSK_FREE || set[i] == MSK_AT_LO || (hi && set[i] == MSK_AT_HI);
    if (warm && !warm_active_set(&a, f, set, G, lambda)) return 0;
    if (bounds_meet && !dual_active_set(&a, f, set, n)) return 0;
    if (set) memset(set, MSK_UNKNOWN, (size_t)m);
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

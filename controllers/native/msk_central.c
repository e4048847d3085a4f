/* The central control laws, compiled (see msk_central.h). */
#include "msk_central.h"

#include <math.h>
#include <string.h>
#include <stddef.h>

/* -- scratch ---------------------------------------------------------------------------------- */

/* Where each piece of a law's scratch starts. */
typedef struct {
    double *terms, *C, *dq, *r, *tau, *u, *b, *rate;
    double *r_mf, *distribution, *phi_jf, *phi_mf;
} scratch;

/* The pieces laid out from base (none when base is NULL); returns the doubles they take. */
static size_t layout(int nq, int nv, int m, int n_jf, int n_mf, double *base, scratch *s)
{
    size_t used = 0;
#define TAKE(field, count) (s->field = base ? base + used : NULL, used += (size_t)(count))
    TAKE(terms, nq + nv * nv);
    TAKE(C, nv * nv);
    TAKE(dq, nv);
    TAKE(r, nv);
    TAKE(tau, nv);
    TAKE(u, nv);
    TAKE(b, nv);
    TAKE(rate, nv);
    TAKE(r_mf, m);
    TAKE(distribution, msk_force_distribution_work_size(m, nv));
    TAKE(phi_jf, nv * n_jf);
    TAKE(phi_mf, m * n_mf);
#undef TAKE
    return used;
}

size_t msk_central_work_size(int nq, int nv, int m, int n_jf, int n_mf)
{
    scratch s;
    return layout(nq, nv, m, n_jf, n_mf, NULL, &s);
}

static scratch scratch_of(const msk_central *law)
{
    const msk_plant *sk = law->skeleton;
    scratch s;
    layout(sk->nq, sk->nv, sk->m, law->n_jf, law->n_mf, law->work, &s);
    return s;
}

/* y = A x for an n x k row-major A */
static void mat_vec(int n, int k, const double *A, const double *x, double *y)
{
    for (int i = 0; i < n; i++) {
        double s = 0.0;
        for (int j = 0; j < k; j++) s += A[i * k + j] * x[j];
        y[i] = s;
    }
}

static int all_finite(int n, const double *x)
{
    for (int i = 0; i < n; i++)
        if (!isfinite(x[i])) return 0;
    return 1;
}

/* -- the model at a pose ------------------------------------------------------------------------ */

/* H, dH/dq, tau_G, l and L at `alpha` (the kernel's msk_model_terms). */
static void model_at(msk_central *law, const double *alpha, const scratch *s)
{
    const msk_plant *sk = law->skeleton;
    msk_model_terms(sk, alpha, law->dh_step, law->H, law->dH, law->tau_G, law->l, law->L, s->terms, s->terms + sk->nq);
}

void msk_pose_error(const msk_plant *skeleton, const double *alpha, const double *alpha_d, double *dq)
{
    for (int r = 0; r < skeleton->njoint; r++) {
        int kind = skeleton->joints[3 * r], a = skeleton->joints[3 * r + 1], b = skeleton->joints[3 * r + 2];
        if (kind == MSK_BALL) {
            /* q = conj(p) (x) d, the Hamilton product of plant.quaternion.multiply */
            const double *p = alpha + a, *d = alpha_d + a;
            double a0 = p[0], a1 = -p[1], a2 = -p[2], a3 = -p[3], b0 = d[0], b1 = d[1], b2 = d[2], b3 = d[3];
            double q0 = a0 * b0 - a1 * b1 - a2 * b2 - a3 * b3;
            double q1 = a0 * b1 + a1 * b0 + a2 * b3 - a3 * b2;
            double q2 = a0 * b2 - a1 * b3 + a2 * b0 + a3 * b1;
            double q3 = a0 * b3 + a1 * b2 - a2 * b1 + a3 * b0;
            double sign = q0 >= 0.0 ? 1.0 : -1.0;
            dq[b] = sign * q1, dq[b + 1] = sign * q2, dq[b + 2] = sign * q3;
        } else {
            dq[b] = alpha_d[a] - alpha[a];
        }
    }
}

void msk_coriolis(const msk_plant *skeleton, const double *H, const double *dH, const double *q_dot, double *C)
{
    const int nv = skeleton->nv, nn = nv * nv;
    for (int i = 0; i < nv; i++)
        for (int j = 0; j < nv; j++) {
            double first = 0.0, second = 0.0, third = 0.0;
            for (int k = 0; k < nv; k++) {
                first += dH[k * nn + i * nv + j] * q_dot[k];
                second += dH[j * nn + i * nv + k] * q_dot[k];
                third += dH[i * nn + j * nv + k] * q_dot[k];
            }
            C[i * nv + j] = 0.5 * (first + second - third);
        }
    for (int r = 0; r < skeleton->njoint; r++) {
        if (skeleton->joints[3 * r] != MSK_BALL) continue;
        int b = skeleton->joints[3 * r + 2];
        double p[3];
        for (int a = 0; a < 3; a++) {
            double s = 0.0;
            for (int k = 0; k < nv; k++) s += H[(b + a) * nv + k] * q_dot[k];
            p[a] = s;
        }
        /* C -= S(p): S(p) = [[0, -p3, p2], [p3, 0, -p1], [-p2, p1, 0]] */
        double *c = C + b * nv + b;
        c[1] += p[2], c[2] -= p[1];
        c[nv] -= p[2], c[nv + 2] += p[0];
        c[2 * nv] += p[1], c[2 * nv + 1] -= p[0];
    }
}

/* -- eq. 14 and its relaxed fallback --------------------------------------------------------------- */

/* min 1/2 g^T P g + c^T g s.t. g >= 0 for a symmetric positive definite P (m x m): the active-set
 * method of Lawson and Hanson's NNLS with the Hessian in place of A^T A; exact once the set of free
 * variables is right. work: m m + 4 m doubles. Returns 0, or 1 when it did not settle. */
static int bounded_qp(int m, const double *P, const double *c, double *g, double *work)
{
    double *M = work, *z = M + m * m, *w = z + m, *free_ = w + m, *rhs = free_ + m;
    double scale = 1.0;
    for (int i = 0; i < m; i++) scale = fmax(scale, fabs(c[i]));
    const double tol = 1e-12 * scale;
    for (int i = 0; i < m; i++) g[i] = 0.0, free_[i] = 0.0;
    for (int outer = 0; outer < 3 * m + 3; outer++) {
        /* the negative gradient; the most promising bound variable enters the free set */
        int enter = -1;
        double best = tol;
        for (int i = 0; i < m; i++) {
            double s = c[i];
            for (int k = 0; k < m; k++) s += P[i * m + k] * g[k];
            w[i] = -s;
            if (free_[i] == 0.0 && w[i] > best) best = w[i], enter = i;
        }
        if (enter < 0) return 0;
        free_[enter] = 1.0;
        for (int inner = 0; inner <= m; inner++) {
            /* z: the minimiser over the free variables, the others at their bound */
            int n = 0;
            for (int i = 0; i < m; i++) {
                if (free_[i] == 0.0) continue;
                int k = 0;
                for (int j = 0; j < m; j++)
                    if (free_[j] != 0.0) M[n * m + k++] = P[i * m + j];
                rhs[n++] = -c[i];
            }
            for (int row = 0; row < n; row++) /* pack the n x n block contiguously */
                for (int col = 0; col < n; col++) M[row * n + col] = M[row * m + col];
            if (msk_cholesky(n, M)) return 1;
            msk_cholesky_solve(n, M, rhs);
            int k = 0, all_positive = 1;
            for (int i = 0; i < m; i++) {
                z[i] = free_[i] != 0.0 ? rhs[k++] : 0.0;
                if (free_[i] != 0.0 && !(z[i] > 0.0)) all_positive = 0;
            }
            if (all_positive) {
                memcpy(g, z, m * sizeof(double));
                break;
            }
            /* step towards z until a free variable reaches its bound; it leaves the free set */
            double step = 1.0;
            int blocking = -1;
            for (int i = 0; i < m; i++)
                if (free_[i] != 0.0 && !(z[i] > 0.0)) {
                    double t = g[i] / (g[i] - z[i]);
                    if (blocking < 0 || t < step) step = t, blocking = i;
                }
            for (int i = 0; i < m; i++) {
                g[i] += step * (z[i] - g[i]);
                if (free_[i] != 0.0 && (i == blocking || !(g[i] > 0.0))) free_[i] = 0.0, g[i] = 0.0;
            }
        }
    }
    return 1;
}

/* The relaxed problem's scratch (doubles): P, c and g, then bounded_qp's m m + 4 m. */
static size_t relaxed_work_size(int m) { return (size_t)(2 * m * m + 6 * m); }

/* min |L^T f + tau|^2 + eps |f|^2 s.t. f >= lo, eps = 1e-6 max(|L|_F^2, 1e-12) (the closest torque
 * the muscles can make, the smallest forces among equal errors); lo where it does not settle. */
static void relaxed(int m, int nv, const double *L, const double *tau, const double *lo, double *f, double *work)
{
    double *P = work, *c = P + m * m, *g = c + m, *qp = g + m;
    double frobenius = 0.0;
    for (int k = 0; k < m * nv; k++) frobenius += L[k] * L[k];
    const double eps = 1e-6 * fmax(frobenius, 1e-12);
    for (int i = 0; i < m; i++)
        for (int j = 0; j < m; j++) {
            double s = 0.0;
            for (int k = 0; k < nv; k++) s += L[i * nv + k] * L[j * nv + k];
            P[i * m + j] = s + (i == j ? eps : 0.0);
        }
    /* f = lo + g: c = L tau + P lo */
    for (int i = 0; i < m; i++) {
        double s = 0.0;
        for (int k = 0; k < nv; k++) s += L[i * nv + k] * tau[k];
        for (int j = 0; j < m; j++) s += P[i * m + j] * lo[j];
        c[i] = s;
    }
    if (bounded_qp(m, P, c, g, qp) || !all_finite(m, g)) {
        memcpy(f, lo, m * sizeof(double));
        return;
    }
    for (int i = 0; i < m; i++) f[i] = lo[i] + g[i];
}

/* The kept muscles' L, bounds, forces and active set (m bytes in m doubles), the relaxed problem's and eq. 14's scratch. */
size_t msk_force_distribution_work_size(int m, int nv) { return (size_t)(m * nv + 3 * m) + relaxed_work_size(m) + msk_least_norm_forces_work_size(m, nv); }

int msk_force_distribution(int m, int nv, const double *L, const double *tau, const double *f_min, const unsigned char *disabled, unsigned char *set, double *f, double *work)
{
    if (!all_finite(m * nv, L) || !all_finite(nv, tau)) return -1;
    double *kept_L = work, *kept_lo = kept_L + m * nv, *kept_f = kept_lo + m, *qp = kept_f + m, *least_norm = qp + relaxed_work_size(m);
    unsigned char *kept_set = set ? (unsigned char *)(least_norm + msk_least_norm_forces_work_size(m, nv)) : NULL;
    int k = 0, relaxed_used = 0, same_muscles = 1;
    for (int i = 0; i < m; i++) {
        int off = disabled && disabled[i];
        if (set) same_muscles &= off == (set[i] == MSK_OFF);
        if (off) continue;
        memcpy(kept_L + k * nv, L + i * nv, nv * sizeof(double));
        if (set) kept_set[k] = set[i];
        kept_lo[k++] = f_min[i];
    }
    if (set && !same_muscles) memset(kept_set, MSK_UNKNOWN, (size_t)k); /* a muscle disabled or enabled: a cold start */
    if (k == 0 || msk_least_norm_forces(k, nv, kept_L, tau, kept_lo, NULL, kept_set, kept_f, least_norm) || !all_finite(k, kept_f)) {
        relaxed_used = 1;
        if (k > 0) relaxed(k, nv, kept_L, tau, kept_lo, kept_f, qp);
    }
    for (int i = 0, j = 0; i < m; i++) {
        int off = disabled && disabled[i];
        f[i] = off ? 0.0 : kept_f[j];
        if (set) set[i] = relaxed_used ? MSK_UNKNOWN : off ? MSK_OFF : kept_set[j];
        j += !off;
    }
    return relaxed_used;
}

int msk_distribute(msk_central *law, const double *tau, double *f)
{
    scratch s = scratch_of(law);
    int status = msk_force_distribution(law->skeleton->m, law->skeleton->nv, law->L, tau, law->f_min, law->disabled, law->active_set, f, s.distribution);
    if (status < 0) return 1;
    law->fallbacks += status;
    return 0;
}

/* -- the laws ------------------------------------------------------------------------------------- */

/* CFC's first-order filter on the measured rate (T_omega; none when 0): the rate the law uses. */
static const double *filtered_rate(msk_central *law, double h)
{
    const int nv = law->skeleton->nv;
    if (law->T_omega <= 0.0) return law->omega;
    if (!law->filtered) {
        memcpy(law->omega_filtered, law->omega, nv * sizeof(double));
        law->filtered = 1;
    }
    const double a = 1.0 - exp(-h / law->T_omega);
    for (int j = 0; j < nv; j++) law->omega_filtered[j] += a * (law->omega[j] - law->omega_filtered[j]);
    return law->omega_filtered;
}

/* Eq. 13: tau_d = H (omega_dot_d + D (omega_d - omega) + P dq) + C(omega) omega + tau_G. */
static void cfc_torque(const msk_central *law, const double *omega, const scratch *s)
{
    const int nv = law->skeleton->nv;
    for (int j = 0; j < nv; j++) s->u[j] = law->omega_dot_d[j] + law->D * (law->omega_d[j] - omega[j]) + law->P * s->dq[j];
    msk_coriolis(law->skeleton, law->H, law->dH, omega, s->C);
    mat_vec(nv, nv, law->H, s->u, s->tau);
    mat_vec(nv, nv, s->C, omega, s->b);
    for (int j = 0; j < nv; j++) s->tau[j] = s->tau[j] + s->b[j] + law->tau_G[j];
}

int msk_cfc_step(msk_central *law, double h)
{
    scratch s = scratch_of(law);
    const double *omega = filtered_rate(law, h);
    model_at(law, law->alpha, &s);
    msk_pose_error(law->skeleton, law->alpha, law->alpha_d, s.dq);
    cfc_torque(law, omega, &s);
    return msk_distribute(law, s.tau, law->f_d);
}

/* Eq. 16: the generalised error r = omega - omega_d - Lambda1 dq (and dq). */
static void dsc_errors(const msk_central *law, const scratch *s)
{
    msk_pose_error(law->skeleton, law->alpha, law->alpha_d, s->dq);
    for (int j = 0; j < law->skeleton->nv; j++) s->r[j] = law->omega[j] - law->omega_d[j] - law->Lambda1 * s->dq[j];
}

/* Eq. 15: H (omega_dot_d + Lambda1 (omega_d - omega)) + C(omega) (omega_d + Lambda1 dq) + tau_G - K_d H r. */
static void dsc_torque(const msk_central *law, const scratch *s)
{
    const int nv = law->skeleton->nv;
    double *Hu = s->tau, *Cb = s->rate;
    for (int j = 0; j < nv; j++) {
        s->u[j] = law->omega_dot_d[j] + law->Lambda1 * (law->omega_d[j] - law->omega[j]);
        s->b[j] = law->omega_d[j] + law->Lambda1 * s->dq[j];
    }
    msk_coriolis(law->skeleton, law->H, law->dH, law->omega, s->C);
    mat_vec(nv, nv, law->H, s->u, Hu);
    mat_vec(nv, nv, s->C, s->b, Cb);
    mat_vec(nv, nv, law->H, s->r, s->u); /* H r */
    for (int j = 0; j < nv; j++) s->tau[j] = Hu[j] + Cb[j] + law->tau_G[j] - law->K_d * s->u[j];
}

/* Eq. 59: phi2_ffw = L r - K l_dot with l_dot = L omega, K per muscle. */
static void dsc_feedforward(const msk_central *law, const scratch *s)
{
    const int nv = law->skeleton->nv, m = law->skeleton->m;
    for (int i = 0; i < m; i++) {
        double Lr = 0.0, l_dot = 0.0;
        for (int j = 0; j < nv; j++) {
            Lr += law->L[i * nv + j] * s->r[j];
            l_dot += law->L[i * nv + j] * law->omega[j];
        }
        law->phi2_ffw[i] = Lr - law->K[i] * l_dot;
    }
}

int msk_dsc_step(msk_central *law, double h)
{
    (void)h;
    scratch s = scratch_of(law);
    dsc_errors(law, &s);
    model_at(law, law->alpha, &s);
    dsc_torque(law, &s);
    if (msk_distribute(law, s.tau, law->phi1)) return 1;
    dsc_feedforward(law, &s);
    return 0;
}

/* Eq. 47: Gaussian activations exp(-((x - c_k) / sigma_k)^2) of one input. */
static void rbf(int n, const double *centres, const double *widths, double x, double *phi)
{
    for (int k = 0; k < n; k++) {
        double d = (x - centres[k]) / widths[k];
        phi[k] = exp(-d * d);
    }
}

/* Eq. 48: the estimates Theta_i^T Phi_i of `rows` networks of n neurons each. */
static void estimate(int rows, int n, const double *theta, const double *phi, double *out)
{
    for (int i = 0; i < rows; i++) {
        double s = 0.0;
        for (int k = 0; k < n; k++) s += theta[i * n + k] * phi[i * n + k];
        out[i] = s;
    }
}

/* Eqs. 50, 51: Theta_dot = -Gamma Phi r_i - Sigma Theta by explicit Euler over h, learning only outside
 * the dead zone (learn 0 or 1), each weight then clipped to +-bound. */
static void adapt(int rows, int n, double *theta, const double *phi, const double *error, double learn, double gamma, double sigma, double bound, double h)
{
    for (int i = 0; i < rows; i++)
        for (int k = 0; k < n; k++) {
            double *w = &theta[i * n + k];
            *w += h * (-learn * gamma * phi[i * n + k] * error[i] - sigma * *w);
            *w = fmin(fmax(*w, -bound), bound);
        }
}

int msk_adsc_step(msk_central *law, double h)
{
    const int nv = law->skeleton->nv, m = law->skeleton->m;
    scratch s = scratch_of(law);
    dsc_errors(law, &s);
    model_at(law, law->alpha, &s);
    if (law->held_jf) memcpy(s.phi_jf, law->held_jf, nv * law->n_jf * sizeof(double));
    else
        for (int j = 0; j < nv; j++) rbf(law->n_jf, law->c_jf, law->w_jf, law->omega[j], s.phi_jf + j * law->n_jf);
    for (int i = 0; i < m; i++) rbf(law->n_mf, law->c_mf, law->w_mf, law->f[i], s.phi_mf + i * law->n_mf);
    estimate(nv, law->n_jf, law->theta_jf, s.phi_jf, law->tau_F_hat);
    estimate(m, law->n_mf, law->theta_mf, s.phi_mf, law->f_F_hat);
    /* eq. 46: the joint friction estimate joins the torque, the tendon friction estimate the forces */
    dsc_torque(law, &s);
    for (int j = 0; j < nv; j++) s.tau[j] += law->tau_F_hat[j];
    if (msk_distribute(law, s.tau, law->phi1)) return 1;
    for (int i = 0; i < m; i++) law->phi1[i] = law->disabled[i] ? 0.0 : law->phi1[i] + law->f_F_hat[i];
    dsc_feedforward(law, &s);
    /* r_MF = -L r; the dead zone (Peterson and Narendra): inside it the error is noise, and adapting
     * to it makes the weights drift */
    double *r_mf = s.r_mf, norm = 0.0;
    for (int i = 0; i < m; i++) {
        double Lr = 0.0;
        for (int j = 0; j < nv; j++) Lr += law->L[i * nv + j] * s.r[j];
        r_mf[i] = -Lr;
    }
    for (int j = 0; j < nv; j++) norm += s.r[j] * s.r[j];
    double learn = sqrt(norm) > law->r_dead ? 1.0 : 0.0;
    adapt(nv, law->n_jf, law->theta_jf, s.phi_jf, s.r, learn, law->Gamma_JF, law->Sigma, law->Theta_max_JF, h);
    adapt(m, law->n_mf, law->theta_mf, s.phi_mf, r_mf, learn, law->Gamma_MF, law->Sigma, law->Theta_max_MF, h);
    return 0;
}

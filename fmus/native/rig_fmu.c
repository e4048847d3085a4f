/* What the native FMUs that carry a rig share (see rig_fmu.h). */
#include "rig_fmu.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Eigen-decomposition of a symmetric 3 x 3 matrix by cyclic Jacobi: values, and vectors as columns. */
static void symmetric_eigen3(const double A[9], double values[3], double V[9])
{
    double a[9];
    memcpy(a, A, sizeof a);
    for (int i = 0; i < 9; i++) V[i] = (i % 4 == 0) ? 1.0 : 0.0;
    for (int sweep = 0; sweep < 50; sweep++) {
        double off = a[1] * a[1] + a[2] * a[2] + a[5] * a[5];
        if (off == 0.0) break;
        for (int p = 0; p < 2; p++) {
            for (int q = p + 1; q < 3; q++) {
                double apq = a[3 * p + q];
                if (apq == 0.0) continue;
                double theta = (a[3 * q + q] - a[3 * p + p]) / (2.0 * apq);
                double t = (theta >= 0.0 ? 1.0 : -1.0) / (fabs(theta) + sqrt(theta * theta + 1.0));
                double cs = 1.0 / sqrt(t * t + 1.0), sn = t * cs;
                for (int k = 0; k < 3; k++) {
                    double kp = a[3 * k + p], kq = a[3 * k + q];
                    a[3 * k + p] = cs * kp - sn * kq;
                    a[3 * k + q] = sn * kp + cs * kq;
                }
                for (int k = 0; k < 3; k++) {
                    double pk = a[3 * p + k], qk = a[3 * q + k];
                    a[3 * p + k] = cs * pk - sn * qk;
                    a[3 * q + k] = sn * pk + cs * qk;
                }
                for (int k = 0; k < 3; k++) {
                    double kp = V[3 * k + p], kq = V[3 * k + q];
                    V[3 * k + p] = cs * kp - sn * kq;
                    V[3 * k + q] = sn * kp + cs * kq;
                }
            }
        }
    }
    for (int i = 0; i < 3; i++) values[i] = a[4 * i];
}

/* A body's mass, centre of mass and inertia about its frame's origin onto the model (plant.Rig.modified). */
static int set_body(const msk_host *host, mjModel *m, int body, const char *name, double mass, const double com[3], const double H[9])
{
    for (int j = 0; j < 3; j++)
        for (int k = 0; k < 3; k++)
            if (!(fabs(H[3 * j + k] - H[3 * k + j]) <= 1e-15 + 1e-12 * fabs(H[3 * k + j]))) {
                msk_log(host, MSK_ERROR, "H of body '%s' must be symmetric, got H[%d,%d] = %.17g and H[%d,%d] = %.17g", name, j + 1, k + 1, H[3 * j + k], k + 1, j + 1, H[3 * k + j]);
                return 1;
            }
    double cc = com[0] * com[0] + com[1] * com[1] + com[2] * com[2], central[9], values[3], quat[4] = {1.0, 0.0, 0.0, 0.0};
    int diagonal = 1;
    for (int j = 0; j < 3; j++)
        for (int k = 0; k < 3; k++) {
            double steiner = mass * ((j == k ? cc : 0.0) - com[j] * com[k]); /* m (|c|^2 I - c c^T) */
            central[3 * j + k] = H[3 * j + k] - steiner;
            if (j != k && central[3 * j + k] != 0.0) diagonal = 0;
        }
    if (diagonal) {
        for (int i = 0; i < 3; i++) values[i] = central[4 * i];
    } else {
        double V[9];
        symmetric_eigen3(central, values, V);
        double det = V[0] * (V[4] * V[8] - V[5] * V[7]) - V[1] * (V[3] * V[8] - V[5] * V[6]) + V[2] * (V[3] * V[7] - V[4] * V[6]);
        if (det < 0.0)
            for (int k = 0; k < 3; k++) V[3 * k] = -V[3 * k];
        mju_mat2Quat(quat, V);
    }
    if (!(values[0] > 0.0 && values[1] > 0.0 && values[2] > 0.0)) {
        msk_log(host, MSK_ERROR, "the inertia of body '%s' about its centre of mass must be positive definite, got eigenvalues %.6g, %.6g, %.6g kg.m2", name, values[0], values[1], values[2]);
        return 1;
    }
    m->body_mass[body] = mass;
    for (int k = 0; k < 3; k++) {
        m->body_ipos[3 * body + k] = com[k];
        m->body_inertia[3 * body + k] = values[k];
    }
    for (int k = 0; k < 4; k++) m->body_iquat[4 * body + k] = quat[k];
    return 0;
}

int msk_apply_rig(const msk_host *host, const mjModel *pristine, mjModel *m, mjData *data, const msk_variable *table, int nvars, const double *values, int nm, int nv, double raw[][nm], double friction[][nv])
{
    mj_copyModel(m, pristine);
    const int nbody = m->nbody, nsite = m->nsite;
    double *mass = calloc(nbody, sizeof(double)), *com = calloc(3 * nbody, sizeof(double)), *H = calloc(9 * nbody, sizeof(double));
    double *site = calloc(3 * nsite, sizeof(double));
    int *touched = calloc(nbody, sizeof(int)), *placed = calloc(nsite, sizeof(int));
    const char **placer = calloc(nsite, sizeof(char *));
    int failed = 0;
    for (int k = 0; k < nvars && !failed; k++) {
        const msk_variable *v = &table[k];
        double x = values[k];
        if (v->checked && !msk_in_range(v, x)) {
            msk_log(host, MSK_ERROR, "%s must be %s, got %.17g", v->label, v->allowed, x);
            failed = 1;
            break;
        }
        switch (v->role) {
        case MSK_ROLE_MUSCLE_PARAMETER:
            for (int i = 0; i < nm; i++)
                if (v->b < 0 || v->b == i) raw[v->a][i] = x;
            break;
        case MSK_ROLE_FRICTION_PARAMETER:
            for (int j = 0; j < nv; j++)
                if (v->b < 0 || v->b == j) friction[v->a][j] = x;
            break;
        case MSK_ROLE_GRAVITY:
            m->opt.gravity[0] = 0.0, m->opt.gravity[1] = 0.0, m->opt.gravity[2] = -x;
            break;
        case MSK_ROLE_MASS:
            mass[v->a] = x, touched[v->a] = 1;
            break;
        case MSK_ROLE_COM:
            com[3 * v->a + v->b] = x, touched[v->a] = 1;
            break;
        case MSK_ROLE_INERTIA:
            H[9 * v->a + v->b] = x, touched[v->a] = 1;
            break;
        case MSK_ROLE_SITE: {
            double *p = &site[3 * v->a];
            if (placed[v->a] == 0 || placer[v->a] == v->label) {
                p[v->b] = x, placed[v->a] = 1, placer[v->a] = v->label;
            } else if (p[v->b] != x) { /* a second parameter placing a site shared by two muscles */
                msk_log(host, MSK_ERROR, "%s and %s both place site '%s' (shared by two muscles) but differ: axis %d is %.17g and %.17g", placer[v->a], v->label, mj_id2name(m, mjOBJ_SITE, v->a), v->b + 1, p[v->b], x);
                failed = 1;
            }
            break;
        }
        default:
            break;
        }
    }
    for (int b = 0; b < nbody && !failed; b++)
        if (touched[b]) failed = set_body(host, m, b, mj_id2name(m, mjOBJ_BODY, b), mass[b], &com[3 * b], &H[9 * b]);
    int ends = mj_name2id(m, mjOBJ_NUMERIC, "msk_tendon_offset_sites"); /* sites whose place the tendons' constant lengths assume */
    for (int k = 0; ends >= 0 && k < m->numeric_size[ends] && !failed; k++) {
        int s = (int)m->numeric_data[m->numeric_adr[ends] + k];
        if (s >= 0 && s < nsite && placed[s] && (site[3 * s] != pristine->site_pos[3 * s] || site[3 * s + 1] != pristine->site_pos[3 * s + 1] || site[3 * s + 2] != pristine->site_pos[3 * s + 2])) {
            msk_log(host, MSK_ERROR, "%s: site '%s' ends a stretch of a tendon path fixed to one body, whose constant length the physics model carries: it stays where the rig file puts it (%.17g, %.17g, %.17g), got (%.17g, %.17g, %.17g)",
                    placer[s], mj_id2name(m, mjOBJ_SITE, s), pristine->site_pos[3 * s], pristine->site_pos[3 * s + 1], pristine->site_pos[3 * s + 2], site[3 * s], site[3 * s + 1], site[3 * s + 2]);
            failed = 1;
        }
    }
    for (int s = 0; s < nsite && !failed; s++)
        if (placed[s])
            for (int k = 0; k < 3; k++) m->site_pos[3 * s + k] = site[3 * s + k];
    free(mass), free(com), free(H), free(site), free(touched), free(placed), free(placer);
    if (!failed) mj_setConst(m, data);
    return failed;
}

mjModel *msk_load_rig_model(const msk_host *host, const char *resources, const char *file)
{
    char *path = msk_resource_path(resources, file);
    mjModel *model = mj_loadModel(path, NULL);
    if (!model) msk_log(host, MSK_ERROR, "cannot load the rig's MuJoCo model %s", path);
    free(path);
    return model;
}

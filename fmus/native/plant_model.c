/* The native Plant FMU's model: the plant's compiled kernel (msk_plant.c) under the model layer
 * (msk_fmu.h), in FMI 2.0 or FMI 3.0 Co-Simulation (msk_fmi2.c, msk_fmi3.c); no Python.
 *
 * What the Python Plant FMU (fmus/plant_fmu.py over plant.Plant) does at initialisation is done
 * here in C: the rig's parameters applied to its MuJoCo model (masses, centres of mass, inertias,
 * sites, gravity; mj_setConst), each checked against its allowed range; the pose normalised; the
 * pretension of eq. 14 (msk_least_norm_forces) and the spring rest lengths; the RK4 stability rate
 * and the automatic substep rule; the tendon failure and the sensors (msk_sensors.c). Then every
 * step is the kernel's msk_plant_step, the same code the library runs.
 *
 * Status codes: an error for a bad parameter (at the end of initialisation) or a bad call, a
 * discard for a refused step (non-finite voltage, unstable step size, diverged state), each
 * with one log message naming the variable, the value and what is allowed.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "msk_plant.h"
#include "msk_sensors.h"
#include "plant_fmu.h"
#include "rig_fmu.h"
#include "plant_layout.h"

/* the rig's skeleton: its independent joints and its couplings (fmus/native.py, plant.compiled.coupling_tables) */
static const int JOINT_TABLE[] = MSK_JOINT_TABLE, MJ_JOINTS[] = MSK_MJ_JOINTS, COUPLE[] = MSK_COUPLE;
static const double COEF[] = MSK_COEF;

#define RK4_STABILITY_LIMIT 2.78
#define DEFAULT_STEP 1e-3
#define DH_STEP 1e-6
#define N_STATE (MSK_NQ + MSK_NV + 2 * MSK_NM)

/* What an FMU state holds: everything that changes after instantiation. */
typedef struct {
    int mode, ready, stale;
    double now;
    double values[MSK_NVARS];
    double x[N_STATE], time, active[MSK_NM], stats[3], v_prev[MSK_NM];
    int substeps;
    double checked_step;
    msk_pcg64 rng;
    int stuck;
    double stuck_value;
} snapshot;

typedef struct {
    msk_instance base; /* first: the model layer (msk_fmu.c) works on it */
    mjModel *pristine, *model;
    mjData *data;
    snapshot s;
    /* derived at initialisation */
    int joints[3 * (MSK_NQ + 1)], njoint;
    double full[MSK_COUPLED_SCRATCH]; /* the kernel's scratch of a rig with coupled joints */
    double mus[MSK_MUSCLE_ROWS * MSK_NM], fr[MSK_FRICTION_ROWS * MSK_NV], l_rest[MSK_NM];
    double f[MSK_NM], l[MSK_NM], L[MSK_NM * MSK_NV], torque[MSK_NV], acc[MSK_NV], work[6 * N_STATE], x_next[N_STATE], posed[MSK_NQ + 1];
    double measured[MSK_NQ + MSK_NV + 2 * MSK_NM], draw[2 * MSK_NV + 2 * MSK_NM], voltage_noise;
    msk_plant plant;
    msk_sensors sensors;
    int substeps_parameter, fail_muscle, snap; /* snap: the muscle whose tendon snaps (1-based), 0 none */
    double rate, fail_time;
    const double *sources[MSK_NVARS]; /* where each output's value comes from */
    int inputs[MSK_NM];
    double v[MSK_NM];
} instance;

/* -- initialisation: the rig's parameters, checked, on its MuJoCo model ------------------------- */

/* The parameters onto a fresh copy of the rig's model (rig_fmu.c); 0 or 1 (logged). */
static int apply_rig(instance *c, double raw[MSK_MUSCLE_FIELDS][MSK_NM], double friction[MSK_FRICTION_FIELDS][MSK_NV])
{
    return msk_apply_rig(&c->base.host, c->pristine, c->model, c->data, MSK_VARIABLES, MSK_NVARS, c->s.values, MSK_NM, MSK_NV, raw, friction);
}

static int substeps_for(const instance *c, double h) { return (int)floor(h * c->rate / RK4_STABILITY_LIMIT) + 1; }

/* Initialise from the variables' values: the plant at rest at alpha0. 0, or 1 (logged). */
static int initialise(instance *c)
{
    double raw[MSK_MUSCLE_FIELDS][MSK_NM], friction[MSK_FRICTION_FIELDS][MSK_NV];
    if (apply_rig(c, raw, friction)) return 1;
    mjModel *m = c->model;
    msk_plant *p = &c->plant;
    *p = (msk_plant){m, c->data, MSK_NQ, MSK_NV, MSK_NM, c->njoint, c->joints, c->mus, c->fr, c->l_rest, c->s.active, c->f, c->l, c->L, c->torque, c->acc, c->work, c->x_next, c->s.v_prev, c->s.stats,
                     MSK_NCOUPLE, MJ_JOINTS, COUPLE, COEF, c->full, NULL, msk_length_offset(m), c->posed};
    c->posed[0] = 0.0; /* the model's parameters are new: nothing computed on it yet */
    /* integer parameters */
    int tendon = (int)msk_role_value(&c->base, MSK_ROLE_TENDON_FRICTION, 0), mode = (int)msk_role_value(&c->base, MSK_ROLE_FAIL_MODE, 0);
    double seed = msk_role_value(&c->base, MSK_ROLE_NOISE_SEED, 0);
    c->substeps_parameter = (int)msk_role_value(&c->base, MSK_ROLE_SUBSTEPS, 0);
    c->fail_muscle = (int)msk_role_value(&c->base, MSK_ROLE_FAIL_MUSCLE, 0);
    c->fail_time = msk_role_value(&c->base, MSK_ROLE_FAIL_TIME, 0);
    if (tendon != 1 && tendon != 2) return msk_log(&c->base.host, MSK_ERROR, "tendon_friction must be 1 (loss) or 2 (coulomb), got %d", tendon), 1;
    if (mode != 1 && mode != 2) return msk_log(&c->base.host, MSK_ERROR, "fail_mode must be 1 (snap) or 2 (stuck sensor), got %d", mode), 1;
    if (c->substeps_parameter < 0) return msk_log(&c->base.host, MSK_ERROR, "substeps must be an integer >= 0 (0: automatic), got %d", c->substeps_parameter), 1;
    if (c->fail_muscle < 0 || c->fail_muscle > MSK_NM) return msk_log(&c->base.host, MSK_ERROR, "fail_muscle must be in [0, %d], got %d", MSK_NM, c->fail_muscle), 1;
    if (seed < 0) return msk_log(&c->base.host, MSK_ERROR, "noise_seed must be an integer >= 0, got %.0f", seed), 1;
    /* the pose, ball quaternions normalised (plant.check_pose) */
    double *x = c->s.x;
    memset(x, 0, sizeof c->s.x);
    for (int k = 0; k < MSK_NQ; k++) x[k] = msk_role_value(&c->base, MSK_ROLE_ALPHA0, k);
    for (int r = 0; r < c->njoint; r++) {
        int a = c->joints[3 * r + 1];
        if (c->joints[3 * r] == MSK_BALL) {
            double n = sqrt(x[a] * x[a] + x[a + 1] * x[a + 1] + x[a + 2] * x[a + 2] + x[a + 3] * x[a + 3]);
            if (!isfinite(n) || fabs(n - 1.0) > 1e-6)
                return msk_log(&c->base.host, MSK_ERROR, "alpha0 of joint '%s' must be a unit quaternion (norm 1 within 1e-6), got norm %.6g", mj_id2name(m, mjOBJ_JOINT, r), n), 1;
            for (int k = 0; k < 4; k++) x[a + k] /= n;
        } else if (!isfinite(x[a])) {
            return msk_log(&c->base.host, MSK_ERROR, "alpha0 of joint '%s' must be finite, got %.17g", mj_id2name(m, mjOBJ_JOINT, r), x[a]), 1;
        }
    }
    /* the pretension of eq. 14 at alpha0: -L^T ((1 - mu_c) f_0) = tau_G under the loss reading, -L^T f_0 = tau_G under the coulomb one */
    double H[MSK_NV * MSK_NV], dH[MSK_NV * MSK_NV * MSK_NV], tau_G[MSK_NV], scratch[MSK_NQ], Hs[MSK_NV * MSK_NV];
    double transmission[MSK_NM], lo[MSK_NM], f0[MSK_NM], work[MSK_LEAST_NORM_WORK(MSK_NM, MSK_NV)];
    msk_model_terms(p, x, DH_STEP, H, dH, tau_G, c->l, c->L, scratch, Hs);
    for (int i = 0; i < MSK_NM; i++) {
        transmission[i] = tendon == 1 ? 1.0 - raw[MSK_F_MU_C][i] : 1.0;
        lo[i] = transmission[i] * raw[MSK_F_F_MIN][i];
    }
    if (msk_least_norm_forces(MSK_NM, MSK_NV, c->L, tau_G, lo, NULL, NULL, f0, work)) {
        char torques[512] = "";
        for (int j = 0; j < MSK_NV; j++) snprintf(torques + strlen(torques), sizeof torques - strlen(torques), "%s%.4g", j ? ", " : "", tau_G[j]);
        return msk_log(&c->base.host, MSK_ERROR, "the muscles cannot hold the pose alpha0: it needs the joint torques [%s] N m against gravity, and no muscle forces >= f_min produce them", torques), 1;
    }
    for (int i = 0; i < MSK_NM; i++) f0[i] /= transmission[i];
    /* the kernel's tables (plant.Plant) */
    double l_dot_eps = msk_role_value(&c->base, MSK_ROLE_L_DOT_EPS, 0);
    for (int i = 0; i < MSK_NM; i++) {
        double N = raw[MSK_F_N][i], J_T = N * N * raw[MSK_F_J_M][i], eta = raw[MSK_F_ETA_G][i], c_M = raw[MSK_F_C_M][i], R_A = raw[MSK_F_R_A][i];
        double *col[MSK_MUSCLE_ROWS];
        for (int row = 0; row < MSK_MUSCLE_ROWS; row++) col[row] = &c->mus[row * MSK_NM + i];
        *col[MSK_K] = raw[MSK_F_K][i], *col[MSK_K_NL] = raw[MSK_F_K_NL][i], *col[MSK_R_S] = raw[MSK_F_R_S][i], *col[MSK_MU_C] = raw[MSK_F_MU_C][i];
        *col[MSK_MOTOR_DAMPING] = N * N * eta * (c_M * c_M) / (R_A * J_T);
        *col[MSK_R_S_OVER_JT] = raw[MSK_F_R_S][i] / J_T;
        *col[MSK_G2] = N * eta * c_M / (R_A * J_T);
        *col[MSK_V_MAX] = raw[MSK_F_V_MAX][i], *col[MSK_TENDON_MODE] = tendon, *col[MSK_L_DOT_EPS] = l_dot_eps;
    }
    for (int j = 0; j < MSK_NV; j++) {
        c->fr[MSK_TAU_S * MSK_NV + j] = friction[MSK_F_TAU_S][j], c->fr[MSK_TAU_C * MSK_NV + j] = friction[MSK_F_TAU_C][j];
        c->fr[MSK_OMEGA_S * MSK_NV + j] = friction[MSK_F_OMEGA_S][j], c->fr[MSK_DELTA_S * MSK_NV + j] = friction[MSK_F_DELTA_S][j];
        c->fr[MSK_MU_V * MSK_NV + j] = friction[MSK_F_MU_V][j], c->fr[MSK_OMEGA_EPS * MSK_NV + j] = friction[MSK_F_OMEGA_EPS][j];
    }
    /* the RK4 rate: lambda_max(H^-1 B), B = diag(tau_s / omega_eps + mu_v) (+ mu_c f_0 L^T L / l_dot_eps, coulomb) */
    double B[MSK_NV * MSK_NV], eig_work[3 * MSK_NV * MSK_NV];
    int any = 0;
    memset(B, 0, sizeof B);
    for (int j = 0; j < MSK_NV; j++) B[j * MSK_NV + j] = friction[MSK_F_TAU_S][j] / friction[MSK_F_OMEGA_EPS][j] + friction[MSK_F_MU_V][j];
    if (tendon == 2)
        for (int i = 0; i < MSK_NM; i++) {
            double w = raw[MSK_F_MU_C][i] * f0[i] / l_dot_eps;
            for (int a = 0; a < MSK_NV; a++)
                for (int b = 0; b < MSK_NV; b++) B[a * MSK_NV + b] += c->L[i * MSK_NV + a] * w * c->L[i * MSK_NV + b];
        }
    for (int k = 0; k < MSK_NV * MSK_NV; k++) any |= B[k] != 0.0;
    c->rate = any ? msk_largest_generalized_eigenvalue(MSK_NV, H, B, eig_work) : 0.0;
    c->s.substeps = c->substeps_parameter ? c->substeps_parameter : (substeps_for(c, DEFAULT_STEP) > 2 ? substeps_for(c, DEFAULT_STEP) : 2);
    c->s.checked_step = NAN;
    /* spring rest lengths: the pretension's extension below each muscle's length at alpha0 */
    for (int i = 0; i < MSK_NM; i++) c->s.active[i] = 1.0, c->l_rest[i] = 0.0;
    msk_muscle_state(p, x);
    for (int i = 0; i < MSK_NM; i++) {
        double K = raw[MSK_F_K][i], K_nl = raw[MSK_F_K_NL][i];
        double extension = K_nl == 0.0 ? f0[i] / K : (sqrt(K * K + 4.0 * K_nl * f0[i]) - K) / (2.0 * K_nl);
        c->l_rest[i] = c->l[i] - extension;
        if (!(c->l_rest[i] > 0.0)) return msk_log(&c->base.host, MSK_ERROR, "the pretension stretches muscle %d beyond its length (rest length %.6g m <= 0)", i + 1, c->l_rest[i]), 1;
    }
    msk_muscle_state(p, x);
    c->s.time = 0.0;
    memset(c->s.stats, 0, sizeof c->s.stats);
    /* the sensors */
    c->sensors = (msk_sensors){MSK_NQ, MSK_NV, MSK_NM, c->njoint, c->joints, msk_role_value(&c->base, MSK_ROLE_NOISE, 0), msk_role_value(&c->base, MSK_ROLE_NOISE, 1), msk_role_value(&c->base, MSK_ROLE_NOISE, 2), msk_role_value(&c->base, MSK_ROLE_NOISE, 3),
                               mode == 2 ? c->fail_muscle : 0, c->fail_time, {0, 0}, 0, 0.0, c->draw};
    msk_pcg64_seed(&c->sensors.rng, (uint64_t)seed);
    c->s.rng = c->sensors.rng, c->s.stuck = 0, c->s.stuck_value = 0.0;
    c->snap = mode == 1 ? c->fail_muscle : 0;
    return 0;
}

/* Outputs from the state: the true values, the measurements, the voltage statistics. */
static void publish(instance *c)
{
    double *alpha_m = c->measured, *omega_m = alpha_m + MSK_NQ, *f_m = omega_m + MSK_NV, *theta_dot_m = f_m + MSK_NM;
    const double *x = c->s.x;
    c->sensors.rng = c->s.rng, c->sensors.stuck = c->s.stuck, c->sensors.stuck_value = c->s.stuck_value;
    msk_measure(&c->sensors, c->s.time, x, x + MSK_NQ, c->f, x + MSK_NQ + MSK_NV + MSK_NM, alpha_m, omega_m, f_m, theta_dot_m);
    c->s.rng = c->sensors.rng, c->s.stuck = c->sensors.stuck, c->s.stuck_value = c->sensors.stuck_value;
    c->voltage_noise = c->s.stats[1] > 0.0 ? sqrt(c->s.stats[0] / c->s.stats[1]) : 0.0;
    for (int k = 0; k < MSK_NVARS; k++)
        if (c->sources[k]) c->s.values[k] = *c->sources[k];
}

static void bind_outputs(instance *c)
{
    double *x = c->s.x, *measured = c->measured;
    double *origin[] = {x, x + MSK_NQ, c->f, x + MSK_NQ + MSK_NV + MSK_NM, x + MSK_NQ + MSK_NV, c->l, measured, measured + MSK_NQ, measured + MSK_NQ + MSK_NV, measured + MSK_NQ + MSK_NV + MSK_NM, &c->voltage_noise};
    for (int k = 0; k < MSK_NVARS; k++) {
        const msk_variable *v = &MSK_VARIABLES[k];
        c->sources[k] = v->role == MSK_ROLE_OUTPUT ? origin[v->a] + v->b : NULL;
        if (v->role == MSK_ROLE_VOLTAGE) c->inputs[v->a] = k;
    }
}

/* Initialise and publish; on failure log and return 1. */
int msk_model_start(msk_instance *base)
{
    instance *c = (instance *)base;
    if (initialise(c)) return 1;
    publish(c);
    c->s.ready = 1;
    c->s.stale = 0;
    return 0;
}

/* -- the model's life ---------------------------------------------------------------------------- */

msk_instance *msk_model_instantiate(const msk_host *host, const char *token, const char *resources)
{
    if (msk_refuse_token(host, token, MSK_TOKEN)) return NULL;
    mjModel *model = msk_load_rig_model(host, resources, MSK_RIG_MODEL);
    if (!model) return NULL;
    instance *c = calloc(1, sizeof(instance));
    msk_instance_setup(&c->base, host, MSK_TOKEN, MSK_VARIABLES, MSK_NVARS, &c->s, sizeof c->s, &c->s.mode, &c->s.stale, &c->s.now, c->s.values);
    c->base.time = &c->s.time;
    c->pristine = model;
    c->model = mj_copyModel(NULL, model);
    c->data = mj_makeData(model);
    memcpy(c->joints, JOINT_TABLE, sizeof JOINT_TABLE);
    c->njoint = MSK_NJOINT;
    bind_outputs(c);
    return &c->base;
}

void msk_model_free(msk_instance *base)
{
    instance *c = (instance *)base;
    mj_deleteData(c->data);
    mj_deleteModel(c->model);
    mj_deleteModel(c->pristine);
}

/* -- stepping ------------------------------------------------------------------------------------- */

static msk_status refuse(instance *c, double t, const char *format, ...)
{
    char message[900];
    va_list args;
    va_start(args, format);
    vsnprintf(message, sizeof message, format, args);
    va_end(args);
    msk_log(&c->base.host, MSK_DISCARD, "%s: step at t = %g s refused: %s", c->base.host.name, t, message);
    c->s.mode = MSK_FAILED;
    return MSK_DISCARD;
}

msk_status msk_model_step(msk_instance *base, double t, double h)
{
    instance *c = (instance *)base;
    if (msk_refuse_nonfinite_inputs(&c->base, t, "voltage input")) return MSK_DISCARD;
    for (int i = 0; i < MSK_NM; i++) c->v[i] = c->s.values[c->inputs[i]];
    if (!(isfinite(h) && h > 0.0)) return refuse(c, t, "step size must be > 0 s, got %g", h);
    if (h != c->s.checked_step) { /* the RK4 stability rule (plant.Plant.check_step) */
        int needed = substeps_for(c, h);
        if (!c->substeps_parameter) c->s.substeps = needed > 2 ? needed : 2;
        if (c->s.substeps < needed)
            return refuse(c, t, "step %g s with substeps = %d is unstable for RK4 under the joint friction (dt lambda_max(H^-1 B) = %.3g, must be < 2.78); use substeps >= %d or a larger omega_eps", h, c->s.substeps, h / c->s.substeps * c->rate, needed);
        c->s.checked_step = h;
    }
    if (c->snap > 0 && c->s.active[c->snap - 1] != 0.0 && c->s.time >= c->fail_time - 1e-12) c->s.active[c->snap - 1] = 0.0;
    int status = msk_plant_step(&c->plant, c->s.x, c->v, h, c->s.substeps);
    if (status == 2) return refuse(c, t, "the plant state became non-finite at t = %g s (diverged)", c->s.time + h);
    c->s.time += h;
    publish(c);
    return MSK_OK;
}

/* -- FMU state ---------------------------------------------------------------------------------- */

msk_status msk_model_restore(msk_instance *base, const void *state)
{
    instance *c = (instance *)base;
    const snapshot *s = state;
    int initialised = s->ready && (s->mode == MSK_STEPPING || s->mode == MSK_TERMINATED || s->mode == MSK_FAILED);
    if (initialised) { /* the parameters of the saved state, then its dynamic state exactly */
        memcpy(c->s.values, s->values, sizeof s->values);
        if (msk_model_start(&c->base)) return MSK_ERROR;
    }
    c->s = *s;
    if (initialised) msk_muscle_state(&c->plant, c->s.x); /* the forces and lengths of the restored state */
    return MSK_OK;
}

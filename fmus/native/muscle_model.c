/* The native muscle-level FMUs' model (ForceControl, CFCMuscles, DSCMuscle, DSCMuscles): the compiled
 * muscle laws (controllers/native/msk_muscle.c), the code the library's ForceController and DSCMuscle
 * run, under the model layer (msk_fmu.h), in FMI 2.0 or FMI 3.0 Co-Simulation; no Python.
 *
 * As the Python FMUs (fmus/muscle_slave.py): the drive of the muscle(s) from the rig's parameters,
 * each checked against its allowed range; the gains tunable, re-read and checked at every step;
 * the outputs after initialisation are one step of a copy of the law from the initial inputs.
 * An error for a bad parameter or call, a discard for a refused step, each with one message.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "msk_muscle.h"
#include "muscle_fmu.h"
#include "muscle_layout.h"

#if MSK_LAW == MSK_LAW_FORCE
#define N_GAINS 3
#define N_SIGNALS 2
#define N_STATE (2 * MSK_SLOTS)
#else
#define N_GAINS 4
#define N_SIGNALS 4
#define N_STATE (2 * MSK_SLOTS)
#endif

typedef struct {
    int mode, ready, stale;
    double now;
    double values[MSK_NVARS];
    double law[N_STATE]; /* force: integral, filtered; DSC: s1, s2 */
    int started;         /* DSC: whether the filters have started */
} snapshot;

typedef struct {
    msk_instance base; /* first: the model layer (msk_fmu.c) works on it */
    snapshot s;
    double drive[5 * MSK_SLOTS]; /* force: feed-forward, v_max per slot; DSC: g1, g2, damping, r_s / J_T, v_max per slot */
    double gains[N_GAINS];
    double signals[N_SIGNALS][MSK_SLOTS];
    int signal_vr[N_SIGNALS][MSK_SLOTS], voltage_vr[MSK_SLOTS];
} instance;

/* The gains from the variables, each checked; 0, or 1 (logged with `status`). */
static int read_gains(instance *c, msk_status status) { return msk_read_checked(&c->base, MSK_ROLE_GAIN, c->gains, status); }

/* One step of the law from the current signals, on the state `law`, `started`. */
static void law_step(instance *c, double *law, int *started, double h, double *v)
{
#if MSK_LAW == MSK_LAW_FORCE
    (void)started;
    msk_force_law pi = {MSK_SLOTS, c->drive, c->drive + MSK_SLOTS, c->gains[0], c->gains[1], c->gains[2], law, law + MSK_SLOTS, c->signals[0], c->signals[1], v};
    msk_force_step(&pi, h);
#else
    msk_dsc_law dsc = {MSK_SLOTS, c->drive, c->gains[2], c->gains[3], c->gains[0], c->gains[1], law, law + MSK_SLOTS, *started, c->signals[0], c->signals[1], c->signals[2], c->signals[3], v};
    msk_dsc_muscle_step(&dsc, h);
    *started = dsc.started;
#endif
}

static void read_signals(instance *c)
{
    for (int a = 0; a < N_SIGNALS; a++)
        for (int i = 0; i < MSK_SLOTS; i++) c->signals[a][i] = c->s.values[c->signal_vr[a][i]];
}

static void publish(instance *c, const double *v)
{
    for (int i = 0; i < MSK_SLOTS; i++) c->s.values[c->voltage_vr[i]] = v[i];
}

/* Initialise from the variables' values and publish the first outputs; 0, or 1 (logged). */
int msk_model_start(msk_instance *base)
{
    instance *c = (instance *)base;
    int failed = 0, muscle = 0;
    double raw[MSK_DRIVE_FIELDS][MSK_RIG_MUSCLES];
    for (int k = 0; k < MSK_NVARS && !failed; k++) {
        const msk_variable *v = &MSK_VARIABLES[k];
        double x = c->s.values[k];
        if (v->role == MSK_ROLE_DRIVE) {
            if (!msk_in_range(v, x)) failed = (msk_log(&c->base.host, MSK_ERROR, "%s must be %s, got %.17g", v->label, v->allowed, x), 1);
            for (int j = 0; j < MSK_RIG_MUSCLES; j++)
                if (v->b < 0 || v->b == j) raw[v->a][j] = x;
        } else if (v->role == MSK_ROLE_MUSCLE) {
            muscle = (int)x;
            if (muscle < 1 || muscle > MSK_RIG_MUSCLES) failed = (msk_log(&c->base.host, MSK_ERROR, "muscle must be an integer in [1, %d], got %d", MSK_RIG_MUSCLES, muscle), 1);
        }
    }
    if (!failed) failed = read_gains(c, MSK_ERROR);
    if (!failed) {
        for (int i = 0; i < MSK_SLOTS; i++) {
            int j = MSK_PER_MUSCLE ? muscle - 1 : i;
            double K = raw[MSK_D_K][j], r_s = raw[MSK_D_R_S][j], N = raw[MSK_D_N][j], eta = raw[MSK_D_ETA_G][j], R_A = raw[MSK_D_R_A][j], c_M = raw[MSK_D_C_M][j];
            double J_T = N * N * raw[MSK_D_J_M][j], v_max = raw[MSK_D_V_MAX][j];
#if MSK_LAW == MSK_LAW_FORCE
            (void)K, (void)J_T;
            c->drive[i] = R_A * r_s / (N * eta * c_M); /* the holding voltage per newton */
            c->drive[MSK_SLOTS + i] = v_max;
#else
            double *d = c->drive + 5 * i;
            d[0] = K * r_s, d[1] = N * eta * c_M / (R_A * J_T), d[2] = N * N * eta * (c_M * c_M) / (R_A * J_T), d[3] = r_s / J_T, d[4] = v_max;
#endif
        }
        for (int i = 0; i < MSK_SLOTS; i++) {
#if MSK_LAW == MSK_LAW_FORCE
            c->s.law[i] = 0.0, c->s.law[MSK_SLOTS + i] = NAN;
#else
            c->s.law[i] = 0.0, c->s.law[MSK_SLOTS + i] = 0.0;
#endif
        }
        c->s.started = 0;
        /* the first outputs: one step of a copy of the law from the initial inputs */
        double law[N_STATE], v[MSK_SLOTS];
        int started = 0;
        memcpy(law, c->s.law, sizeof law);
        read_signals(c);
        law_step(c, law, &started, MSK_STEP, v);
        publish(c, v);
        c->s.ready = 1;
        c->s.stale = 0;
    }
    return failed;
}

/* -- the model's life ---------------------------------------------------------------------------- */

msk_instance *msk_model_instantiate(const msk_host *host, const char *token, const char *resources)
{
    (void)resources;
    if (msk_refuse_token(host, token, MSK_TOKEN)) return NULL;
    instance *c = calloc(1, sizeof(instance));
    msk_instance_setup(&c->base, host, MSK_TOKEN, MSK_VARIABLES, MSK_NVARS, &c->s, sizeof c->s, &c->s.mode, &c->s.stale, &c->s.now, c->s.values);
    for (int k = 0; k < MSK_NVARS; k++) {
        const msk_variable *v = &MSK_VARIABLES[k];
        if (v->role == MSK_ROLE_SIGNAL && v->a >= 0) c->signal_vr[v->a][v->b] = k;
        if (v->role == MSK_ROLE_VOLTAGE) c->voltage_vr[v->b] = k;
    }
    return &c->base;
}

void msk_model_free(msk_instance *c) { (void)c; }

msk_status msk_model_step(msk_instance *base, double t, double h)
{
    instance *c = (instance *)base;
    if (msk_refuse_nonfinite_inputs(&c->base, t, "input")) return MSK_DISCARD;
    if (read_gains(c, MSK_DISCARD)) {
        c->s.mode = MSK_FAILED;
        return MSK_DISCARD;
    }
    double v[MSK_SLOTS];
    read_signals(c);
    law_step(c, c->s.law, &c->s.started, h, v);
    publish(c, v);
    return MSK_OK;
}

/* -- FMU state ---------------------------------------------------------------------------------- */

msk_status msk_model_restore(msk_instance *base, const void *state)
{
    const snapshot *s = state; /* its parameters (the drive) first, then the state exactly */
    return msk_restore_state(base, s, s->ready, s->values);
}

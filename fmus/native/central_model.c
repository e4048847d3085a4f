/* The native central controller FMUs' model (CFC, DSC, AdaptiveDSC): the compiled central laws
 * (controllers/native/msk_central.c), the code the library's CFCCentral, DSCCentral and
 * AdaptiveDSCCentral run, under the model layer (msk_fmu.h), in FMI 2.0 or FMI 3.0 Co-Simulation; no Python.
 *
 * As the Python FMUs (fmus/cfc_fmu.py, dsc_fmu.py, adaptivedsc_fmu.py): the controller's model of the
 * rig is the rig's MuJoCo model with the FMU's rig parameters applied (rig_fmu.c, each checked against
 * its allowed range; a mismatch is a change of these parameters); the gains tunable, re-read and
 * checked at every step; a known muscle failure excludes that muscle from fail_time on; the outputs
 * after initialisation are one step of a copy of the law from the initial inputs.
 * An error for a bad parameter or call, a discard for a refused step, each with one message.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "central_fmu.h"
#include "msk_central.h"
#include "msk_plant.h"
#include "rig_fmu.h"
#include "central_layout.h"

/* the rig's skeleton: its independent joints and its couplings (fmus/native.py, plant.compiled.coupling_tables) */
static const int JOINT_TABLE[] = MSK_JOINT_TABLE, MJ_JOINTS[] = MSK_MJ_JOINTS, COUPLE[] = MSK_COUPLE;
static const double COEF[] = MSK_COEF;

#if MSK_LAW == MSK_LAW_ADSC
#define NJF MSK_NJF
#define NMF MSK_NMF
#else
#define NJF 0
#define NMF 0
#endif
/* arrays of at least one element */
#define AT_LEAST_ONE(n) ((n) > 0 ? (n) : 1)

/* What an FMU state holds: everything that changes after instantiation. */
typedef struct {
    int mode, ready, stale;
    double now;
    double values[MSK_NVARS];
    double omega_filtered[MSK_NV], theta_jf[AT_LEAST_ONE(MSK_NV * NJF)], theta_mf[AT_LEAST_ONE(MSK_NM * NMF)];
    unsigned char disabled[MSK_NM], active_set[MSK_NM]; /* active_set: eq. 14's at the last step, the next one's warm start */
    int filtered, fallbacks;
} snapshot;

typedef struct {
    msk_instance base; /* first: the model layer (msk_fmu.c) works on it */
    mjModel *pristine, *model, *mass_model; /* mass_model: the model's copy for the mass matrices (msk_mass_model) */
    mjData *data;
    snapshot s;
    int joints[3 * (MSK_NQ + 1)], njoint;
    double full[MSK_COUPLED_SCRATCH]; /* the kernel's scratch of a rig with coupled joints */
    msk_plant skeleton;
    msk_central law;
    double K[MSK_NM], f_min[MSK_NM], gains[MSK_GAINS];
    double alpha[MSK_NQ], omega[MSK_NV], f[MSK_NM], alpha_d[MSK_NQ], omega_d[MSK_NV], omega_dot_d[MSK_NV];
    double f_d[MSK_NM], phi1[MSK_NM], phi2_ffw[MSK_NM], tau_F_hat[MSK_NV], f_F_hat[MSK_NM];
    double H[MSK_NV * MSK_NV], dH[MSK_NV * MSK_NV * MSK_NV], tau_G[MSK_NV], l[MSK_NM], L[MSK_NM * MSK_NV];
    double *work;
    double *targets[MSK_NVARS];       /* where each input's value goes */
    const double *sources[MSK_NVARS]; /* where each output's value comes from */
    int fail_muscle;
    double fail_time;
} instance;

/* -- gains, state and the law -------------------------------------------------------------------- */

/* The gains from the variables, each checked, into the law; 0, or 1 (logged with `status`). */
static int read_gains(instance *c, msk_status status)
{
    if (msk_read_checked(&c->base, MSK_ROLE_GAIN, c->gains, status)) return 1;
    msk_central *law = &c->law;
    const double *g = c->gains;
    law->P = g[MSK_G_P], law->D = g[MSK_G_D], law->T_omega = g[MSK_G_T_OMEGA], law->Lambda1 = g[MSK_G_LAMBDA1], law->K_d = g[MSK_G_K_D];
    law->Gamma_JF = g[MSK_G_GAMMA_JF], law->Gamma_MF = g[MSK_G_GAMMA_MF], law->Sigma = g[MSK_G_SIGMA];
    law->Theta_max_JF = g[MSK_G_THETA_MAX_JF], law->Theta_max_MF = g[MSK_G_THETA_MAX_MF], law->r_dead = g[MSK_G_R_DEAD];
    return 0;
}

/* One step of the law at the current inputs, on the state `s`: 0, or 1 (the model or the torque is not finite). */
static int law_step(instance *c, snapshot *s, double h)
{
    msk_central *law = &c->law;
    for (int k = 0; k < MSK_NVARS; k++)
        if (c->targets[k]) *c->targets[k] = c->s.values[k];
    law->omega_filtered = s->omega_filtered, law->theta_jf = s->theta_jf, law->theta_mf = s->theta_mf, law->disabled = s->disabled, law->active_set = s->active_set;
    law->filtered = s->filtered, law->fallbacks = s->fallbacks;
#if MSK_LAW == MSK_LAW_CFC
    int failed = msk_cfc_step(law, h);
#elif MSK_LAW == MSK_LAW_DSC
    int failed = msk_dsc_step(law, h);
#else
    int failed = msk_adsc_step(law, h);
#endif
    s->filtered = law->filtered, s->fallbacks = law->fallbacks;
    return failed;
}

static void publish(instance *c, const snapshot *s)
{
    for (int k = 0; k < MSK_NVARS; k++) {
        if (c->sources[k]) c->s.values[k] = *c->sources[k];
        else if (MSK_VARIABLES[k].role == MSK_ROLE_FALLBACKS) c->s.values[k] = s->fallbacks;
    }
}

/* Initialise from the variables' values and publish the first outputs; 0, or 1 (logged). */
int msk_model_start(msk_instance *base)
{
    instance *c = (instance *)base;
    static const double network[4][AT_LEAST_ONE(NJF > NMF ? NJF : NMF)] = MSK_NETWORKS;
    double raw[MSK_MUSCLE_FIELDS][MSK_NM], friction[MSK_FRICTION_FIELDS][MSK_NV];
    memset(raw, 0, sizeof raw);
    int failed = msk_apply_rig(&c->base.host, c->pristine, c->model, c->data, MSK_VARIABLES, MSK_NVARS, c->s.values, MSK_NM, MSK_NV, raw, friction);
    if (!failed) {
        c->fail_muscle = (int)msk_role_value(&c->base, MSK_ROLE_FAIL_MUSCLE, 0), c->fail_time = msk_role_value(&c->base, MSK_ROLE_FAIL_TIME, 0);
        if (c->fail_muscle < 0 || c->fail_muscle > MSK_NM) failed = (msk_log(&c->base.host, MSK_ERROR, "fail_muscle must be an integer in [0, %d] (0: none), got %d", MSK_NM, c->fail_muscle), 1);
    }
    if (!failed) failed = read_gains(c, MSK_ERROR);
    if (!failed) {
        for (int i = 0; i < MSK_NM; i++) c->K[i] = raw[MSK_F_K][i], c->f_min[i] = raw[MSK_F_F_MIN][i];
        c->mass_model = mj_copyModel(c->mass_model, c->model); /* NULL (out of memory): the model's own kinematics */
        if (c->mass_model) msk_mass_model(c->mass_model);
        c->skeleton = (msk_plant){.model = c->model, .data = c->data, .nq = MSK_NQ, .nv = MSK_NV, .m = MSK_NM, .njoint = c->njoint, .joints = c->joints, /* the skeleton's fields only */
                                  .ncouple = MSK_NCOUPLE, .mj_joints = MJ_JOINTS, .couple = COUPLE, .coef = COEF, .full = c->full, .mass_model = c->mass_model,
                                  .length_offset = msk_length_offset(c->model)};
        msk_central *law = &c->law;
        law->skeleton = &c->skeleton, law->K = c->K, law->f_min = c->f_min, law->dh_step = MSK_DH_STEP;
        law->n_jf = NJF, law->n_mf = NMF, law->c_jf = network[0], law->w_jf = network[1], law->c_mf = network[2], law->w_mf = network[3];
        law->alpha = c->alpha, law->omega = c->omega, law->f = c->f, law->alpha_d = c->alpha_d, law->omega_d = c->omega_d, law->omega_dot_d = c->omega_dot_d;
        law->f_d = c->f_d, law->phi1 = c->phi1, law->phi2_ffw = c->phi2_ffw, law->tau_F_hat = c->tau_F_hat, law->f_F_hat = c->f_F_hat;
        law->H = c->H, law->dH = c->dH, law->tau_G = c->tau_G, law->l = c->l, law->L = c->L, law->work = c->work;
        memset(c->s.omega_filtered, 0, sizeof c->s.omega_filtered), memset(c->s.theta_jf, 0, sizeof c->s.theta_jf), memset(c->s.theta_mf, 0, sizeof c->s.theta_mf);
        memset(c->s.disabled, 0, sizeof c->s.disabled), memset(c->s.active_set, 0, sizeof c->s.active_set); /* a cold start: a run repeats exactly */
        c->s.filtered = 0, c->s.fallbacks = 0;
        /* the first outputs: one step of a copy of the law from the initial inputs */
        snapshot copy = c->s;
        if (law_step(c, &copy, MSK_STEP)) failed = (msk_log(&c->base.host, MSK_ERROR, "force distribution got a non-finite muscle Jacobian or torque at the initial inputs"), 1);
        else publish(c, &copy);
    }
    if (!failed) c->s.ready = 1, c->s.stale = 0;
    return failed;
}

/* -- the model's life ---------------------------------------------------------------------------- */

static void bind(instance *c)
{
    double *inputs[MSK_INPUTS] = {c->alpha, c->omega, c->f, c->alpha_d, c->omega_d, c->omega_dot_d};
    const double *outputs[MSK_OUTPUTS] = {c->f_d, c->phi1, c->phi2_ffw, c->tau_F_hat, c->f_F_hat};
    for (int k = 0; k < MSK_NVARS; k++) {
        const msk_variable *v = &MSK_VARIABLES[k];
        c->targets[k] = v->role == MSK_ROLE_INPUT ? inputs[v->a] + v->b : NULL;
        c->sources[k] = v->role == MSK_ROLE_OUTPUT ? outputs[v->a] + v->b : NULL;
    }
}

msk_instance *msk_model_instantiate(const msk_host *host, const char *token, const char *resources)
{
    if (msk_refuse_token(host, token, MSK_TOKEN)) return NULL;
    mjModel *model = msk_load_rig_model(host, resources, MSK_RIG_MODEL);
    if (!model) return NULL;
    instance *c = calloc(1, sizeof(instance));
    msk_instance_setup(&c->base, host, MSK_TOKEN, MSK_VARIABLES, MSK_NVARS, &c->s, sizeof c->s, &c->s.mode, &c->s.stale, &c->s.now, c->s.values);
    c->pristine = model;
    c->model = mj_copyModel(NULL, model);
    c->data = mj_makeData(model);
    memcpy(c->joints, JOINT_TABLE, sizeof JOINT_TABLE);
    c->njoint = MSK_NJOINT;
    c->work = calloc(msk_central_work_size(MSK_NQ, MSK_NV, MSK_NM, NJF, NMF), sizeof(double));
    bind(c);
    return &c->base;
}

void msk_model_free(msk_instance *base)
{
    instance *c = (instance *)base;
    mj_deleteData(c->data);
    if (c->mass_model) mj_deleteModel(c->mass_model);
    mj_deleteModel(c->model);
    mj_deleteModel(c->pristine);
    free(c->work);
}

msk_status msk_model_step(msk_instance *base, double t, double h)
{
    instance *c = (instance *)base;
    if (msk_refuse_nonfinite_inputs(&c->base, t, "input")) return MSK_DISCARD;
    int refused = read_gains(c, MSK_DISCARD);
    if (!refused) {
        /* a muscle known to fail gets no force from fail_time on */
        if (c->fail_muscle > 0 && t >= c->fail_time - 1e-12) c->s.disabled[c->fail_muscle - 1] = 1;
        if (law_step(c, &c->s, h)) {
            msk_log(&c->base.host, MSK_DISCARD, "%s: step at t = %g s refused: force distribution got a non-finite muscle Jacobian or torque", c->base.host.name, t);
            refused = 1;
        }
    }
    if (refused) {
        c->s.mode = MSK_FAILED;
        return MSK_DISCARD;
    }
    publish(c, &c->s);
    return MSK_OK;
}

/* -- FMU state ---------------------------------------------------------------------------------- */

msk_status msk_model_restore(msk_instance *base, const void *state)
{
    const snapshot *s = state; /* its parameters (the model) first, then the state exactly */
    return msk_restore_state(base, s, s->ready, s->values);
}

/* The native Reference FMU's model: the compiled trajectories (controllers/native/msk_trajectory.c)
 * under the model layer (msk_fmu.h), in FMI 2.0 or FMI 3.0 Co-Simulation; no Python.
 *
 * As the Python Reference FMU (fmus/reference_fmu.py): every joint along the paper's profile from the
 * rig's home pose, its peak and axis per joint and its period parameters, or the table the FMU was
 * built with (its piecewise polynomials, fitted by the library at build time, in the generated
 * reference_layout.h); the trajectory checked against the joints' ranges at its sample times at
 * initialisation. The drives' limits along it (a bounded statics problem on the rig's inverse
 * dynamics) are checked when the FMU is built, for its start values, and by this project's master
 * before every run; see docs/fmus.md. An error for a bad parameter or a trajectory that leaves the
 * workspace, with one message.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "msk_trajectory.h"
#include "reference_fmu.h"
#include "reference_layout.h"

#define RAD_TO_DEG (180.0 / 3.14159265358979323846)
#define TOLERANCE 1e-9 /* rad: rounding at the bounds (controllers.workspace) */

typedef struct {
    int mode, ready, stale;
    double now;
    double values[MSK_NVARS];
} snapshot;

typedef struct {
    msk_instance base; /* first: the model layer (msk_fmu.c) works on it */
    snapshot s;
    msk_joint_motion joints[MSK_NJOINT];
    msk_trajectory trajectory;
    double start_time;
    double alpha[MSK_NQ], omega[MSK_NV], omega_dot[MSK_NV];
    const double *sources[MSK_NVARS];
} instance;

static const msk_joint_motion JOINTS[MSK_NJOINT] = MSK_JOINTS;
static const char *const JOINT_NAMES[MSK_NJOINT] = MSK_JOINT_NAMES;
static const msk_joint_range RANGES[MSK_NJOINT] = MSK_RANGES;
static const double HOME[MSK_NQ] = MSK_HOME;
#if MSK_ROWS > 0
static const double TIMES[MSK_ROWS] = MSK_TIMES;
#endif

static void publish(instance *c, double t)
{
    msk_trajectory_at(&c->trajectory, t, c->alpha, c->omega, c->omega_dot);
    for (int k = 0; k < MSK_NVARS; k++)
        if (c->sources[k]) c->s.values[k] = *c->sources[k];
}

/* Which joint of the pose leaves its range (controllers.workspace.workspace_violation): 0, or 1 with `problem` written. */
static int outside(const double *alpha, char *problem, size_t size)
{
    for (int r = 0; r < MSK_NJOINT; r++) {
        const msk_joint_motion *j = &JOINTS[r];
        const msk_joint_range *range = &RANGES[r];
        if (!range->limited) continue;
        if (j->kind == MSK_TRAJECTORY_HINGE) {
            double q = alpha[j->qpos];
            if (!(range->low - TOLERANCE <= q && q <= range->high + TOLERANCE))
                return snprintf(problem, size, "joint '%s' at %.4g deg is outside its range [%.4g, %.4g] deg", JOINT_NAMES[r], q * RAD_TO_DEG, range->low * RAD_TO_DEG, range->high * RAD_TO_DEG), 1;
        } else {
            double angle = msk_ball_rotation(alpha + j->qpos);
            if (angle > range->high + TOLERANCE)
                return snprintf(problem, size, "ball joint '%s' turns %.4g deg from its zero pose, beyond its range of %.4g deg", JOINT_NAMES[r], angle * RAD_TO_DEG, range->high * RAD_TO_DEG), 1;
        }
    }
    return 0;
}

/* The trajectory inside the workspace at its sample times (the profile: 41 over its period; a table: every row and midpoint). */
static int check_workspace(instance *c)
{
    char problem[400];
#if MSK_ROWS > 0
    const int samples = 2 * MSK_ROWS - 1;
#else
    const int samples = 41;
#endif
    for (int k = 0; k < samples; k++) {
#if MSK_ROWS > 0
        double t = k % 2 == 0 ? TIMES[k / 2] : 0.5 * (TIMES[k / 2] + TIMES[k / 2 + 1]);
#else
        double t = k == samples - 1 ? c->trajectory.duration : k * (c->trajectory.duration / (samples - 1));
#endif
        msk_trajectory_at(&c->trajectory, t, c->alpha, c->omega, c->omega_dot);
        if (outside(c->alpha, problem, sizeof problem)) return msk_log(&c->base.host, MSK_ERROR, "the trajectory leaves the workspace at t = %.3f s: %s; give a smaller amplitude or another home pose", t, problem), 1;
    }
    return 0;
}

/* Initialise from the variables' values and publish the first outputs; 0, or 1 (logged). */
int msk_model_start(msk_instance *base)
{
    instance *c = (instance *)base;
    int failed = 0;
    memcpy(c->joints, JOINTS, sizeof JOINTS);
    for (int k = 0; k < MSK_NVARS && !failed; k++) {
        const msk_variable *v = &MSK_VARIABLES[k];
        double x = c->s.values[k];
        if (v->checked && !msk_in_range(v, x)) failed = (msk_log(&c->base.host, MSK_ERROR, "%s must be %s, got %.17g", v->label, v->allowed, x), 1);
        else if (v->role == MSK_ROLE_AXIS) c->joints[v->a].axis_deg = x;
        else if (v->role == MSK_ROLE_AMPLITUDE) c->joints[v->a].peak_deg = x;
        else if (v->role == MSK_ROLE_DURATION) c->trajectory.duration = x;
    }
    c->trajectory.njoint = MSK_NJOINT, c->trajectory.nq = MSK_NQ, c->trajectory.nv = MSK_NV, c->trajectory.joints = c->joints, c->trajectory.home = HOME;
#if MSK_ROWS > 0
    c->trajectory.n = MSK_ROWS, c->trajectory.times = TIMES;
#else
    c->trajectory.n = 0, c->trajectory.times = NULL;
#endif
    if (!failed) failed = check_workspace(c);
    if (!failed) {
        publish(c, c->start_time);
        c->s.ready = 1, c->s.stale = 0;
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
    c->base.start_time = &c->start_time;
    double *outputs[3] = {c->alpha, c->omega, c->omega_dot};
    for (int k = 0; k < MSK_NVARS; k++) c->sources[k] = MSK_VARIABLES[k].role == MSK_ROLE_OUTPUT ? outputs[MSK_VARIABLES[k].a] + MSK_VARIABLES[k].b : NULL;
    return &c->base;
}

void msk_model_free(msk_instance *c) { (void)c; }

msk_status msk_model_step(msk_instance *base, double t, double h)
{
    publish((instance *)base, t + h);
    return MSK_OK;
}

msk_status msk_model_restore(msk_instance *base, const void *state)
{
    const snapshot *s = state; /* its parameters (the trajectory) first, then the state exactly */
    return msk_restore_state(base, s, s->ready, s->values);
}

/* What the native FMUs that carry a rig's MuJoCo model share (the Plant, and the central controllers
 * whose model of the rig it is): the rig's parameters in their variable tables, and how they are
 * applied to the model, each checked against its allowed range.
 *
 * A table's rig parameters take the first roles; each FMU's header (plant_fmu.h, central_fmu.h)
 * numbers its own roles from MSK_RIG_ROLES on.
 */
#ifndef RIG_FMU_H
#define RIG_FMU_H

#include <mujoco/mujoco.h>

#include "msk_fmu.h"

enum msk_rig_role {
    MSK_ROLE_MUSCLE_PARAMETER,   /* a: field (MSK_MUSCLE_FIELDS order), b: muscle (-1: every muscle) */
    MSK_ROLE_FRICTION_PARAMETER, /* a: field (MSK_FRICTION_FIELDS order), b: degree of freedom (-1: every one) */
    MSK_ROLE_GRAVITY,            /* g (m/s2) along -z */
    MSK_ROLE_MASS,               /* a: MuJoCo body id */
    MSK_ROLE_COM,                /* a: body id, b: axis */
    MSK_ROLE_INERTIA,            /* a: body id, b: 3 j + k (about the body frame's origin, body axes) */
    MSK_ROLE_SITE,               /* a: MuJoCo site id, b: axis */
    MSK_RIG_ROLES
};

/* muscle parameter fields, in this order (plant.MUSCLE_FIELDS) */
enum { MSK_F_K, MSK_F_K_NL, MSK_F_R_S, MSK_F_N, MSK_F_ETA_G, MSK_F_R_A, MSK_F_C_M, MSK_F_J_M, MSK_F_V_MAX, MSK_F_F_MIN, MSK_F_MU_C, MSK_MUSCLE_FIELDS };
/* joint friction fields, in this order (plant.JOINT_FRICTION_FIELDS) */
enum { MSK_F_TAU_S, MSK_F_TAU_C, MSK_F_MU_V, MSK_F_OMEGA_S, MSK_F_DELTA_S, MSK_F_OMEGA_EPS, MSK_FRICTION_FIELDS };

/* The table's parameters (`values`) onto `model`, first made a copy of `pristine`: every checked
 * parameter within its range, the bodies' masses, centres of mass and inertias (plant.Rig.modified),
 * the sites, gravity; mj_setConst. The muscle and joint-friction parameters the table declares go
 * into raw[field][muscle] and friction[field][dof] (the others are left as they were). 0, or 1 after
 * logging why (an error). */
int msk_apply_rig(const msk_host *host, const mjModel *pristine, mjModel *model, mjData *data, const msk_variable *table, int nvars, const double *values, int nm, int nv, double raw[][nm], double friction[][nv]);

/* The rig's compiled MuJoCo model `file` in the FMU's resources folder, or NULL after logging why (an error). */
mjModel *msk_load_rig_model(const msk_host *host, const char *resources, const char *file);

#endif

/* The native Plant FMU's variable table: what each value reference means (the role of its row). */
#ifndef PLANT_FMU_H
#define PLANT_FMU_H

#include "rig_fmu.h"

/* what a variable sets or reports, after the rig's parameters (rig_fmu.h) */
enum msk_role {
    MSK_ROLE_ALPHA0 = MSK_RIG_ROLES, /* a: pose entry */
    MSK_ROLE_SUBSTEPS,
    MSK_ROLE_NOISE,              /* a: 0 force, 1 omega, 2 orientation, 3 spindle */
    MSK_ROLE_NOISE_SEED,
    MSK_ROLE_FAIL_MUSCLE,
    MSK_ROLE_FAIL_TIME,
    MSK_ROLE_FAIL_MODE,
    MSK_ROLE_TENDON_FRICTION,
    MSK_ROLE_L_DOT_EPS,
    MSK_ROLE_VOLTAGE,            /* input, a: muscle */
    MSK_ROLE_OUTPUT              /* a: enum msk_output, b: index */
};

enum msk_output { MSK_OUT_ALPHA, MSK_OUT_OMEGA, MSK_OUT_F, MSK_OUT_THETA_DOT, MSK_OUT_THETA, MSK_OUT_L, MSK_OUT_ALPHA_M, MSK_OUT_OMEGA_M, MSK_OUT_F_M, MSK_OUT_THETA_DOT_M, MSK_OUT_VOLTAGE_NOISE };

#endif

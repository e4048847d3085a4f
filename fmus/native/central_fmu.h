/* The native central controller FMUs' variable table (CFC, DSC, AdaptiveDSC): what each value
 * reference means (the role of its row). central_layout.h defines MSK_LAW (MSK_LAW_CFC,
 * MSK_LAW_DSC, MSK_LAW_ADSC), MSK_RIG_MODEL, MSK_NQ, MSK_NV, MSK_NM, the networks' sizes and
 * neurons (MSK_NJF, MSK_NMF, MSK_JOINT_CENTRES, ...), MSK_STEP, MSK_DH_STEP and the table. */
#ifndef CENTRAL_FMU_H
#define CENTRAL_FMU_H

#include "rig_fmu.h"

#define MSK_LAW_CFC 1
#define MSK_LAW_DSC 2
#define MSK_LAW_ADSC 3

/* what a variable sets or reports, after the rig's parameters (rig_fmu.h) */
enum msk_central_role {
    MSK_ROLE_GAIN = MSK_RIG_ROLES, /* a: enum msk_gain */
    MSK_ROLE_FAIL_MUSCLE,
    MSK_ROLE_FAIL_TIME,
    MSK_ROLE_INPUT,                /* a: enum msk_central_input, b: index */
    MSK_ROLE_OUTPUT,               /* a: enum msk_central_output, b: index */
    MSK_ROLE_FALLBACKS             /* the Integer output qp_fallbacks */
};

/* the gains, in this order (the fields of msk_central, controllers.gain_sets) */
enum msk_gain { MSK_G_P, MSK_G_D, MSK_G_T_OMEGA, MSK_G_LAMBDA1, MSK_G_K_D, MSK_G_GAMMA_JF, MSK_G_GAMMA_MF, MSK_G_SIGMA, MSK_G_THETA_MAX_JF, MSK_G_THETA_MAX_MF, MSK_G_R_DEAD, MSK_GAINS };

enum msk_central_input { MSK_IN_ALPHA, MSK_IN_OMEGA, MSK_IN_F, MSK_IN_ALPHA_D, MSK_IN_OMEGA_D, MSK_IN_OMEGA_DOT_D, MSK_INPUTS };
enum msk_central_output { MSK_OUT_F_D, MSK_OUT_PHI1, MSK_OUT_PHI2_FFW, MSK_OUT_TAU_F_HAT, MSK_OUT_F_F_HAT, MSK_OUTPUTS };

#endif

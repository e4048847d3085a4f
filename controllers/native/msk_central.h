/* The central control laws, compiled: one implementation for the library
 * (controllers.cfc.CFCCentral, controllers.dsc.DSCCentral, controllers.adaptive.AdaptiveDSCCentral,
 * through ctypes) and the native CFC, DSC and AdaptiveDSC FMUs (fmus/native/central_model.c).
 *
 * The controller's model of the rig is a skeleton of the plant's kernel (msk_plant.h: its MuJoCo
 * model and data; the skeleton fields only), evaluated with the kernel's msk_model_terms; the force
 * distribution of eq. 14 is the kernel's msk_least_norm_forces, warm-started from the last step's active
 * set, with a relaxed bounded least-squares problem when no admissible forces make the torque. Equation numbers are the paper's; the model
 * document is docs/model.md.
 *
 * One record holds a law's model, gains, state, inputs and outputs (every array the caller's),
 * stepped by one call. For any rig: nq pose entries (ball quaternions, hinge angles), nv
 * velocities (ball body-frame rates, hinge rates), m muscles.
 */
#ifndef MSK_CENTRAL_H
#define MSK_CENTRAL_H

#include <stddef.h>

#include "msk_plant.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    /* the controller's model of the rig */
    const msk_plant *skeleton; /* model, data, nq, nv, m, njoint, joints */
    const double *K, *f_min;   /* m: the springs' stiffness (N/m) and the force bounds of eq. 14 (N) */
    double dh_step;            /* step (rad) of the central differences of H */
    /* gains */
    double P, D, T_omega;      /* CFC (eq. 13): 1/s2, 1/s; the rate filter's time constant (s, 0: none) */
    double Lambda1, K_d;       /* DSC (eqs. 15, 16): 1/s, 1/s */
    double Gamma_JF, Gamma_MF, Sigma, Theta_max_JF, Theta_max_MF, r_dead; /* adaptive (eqs. 46-51) */
    /* the RBF networks (eq. 47): n_jf neurons per degree of freedom, n_mf per muscle */
    int n_jf, n_mf;
    const double *c_jf, *w_jf, *c_mf, *w_mf; /* centres and widths */
    const double *held_jf;                   /* NULL, or the joint networks' activations (nv x n_jf) held whatever the rate:
                                              * the linearisation's, where the compensation switches with the rate's sign */
    /* state */
    double *omega_filtered;      /* nv: CFC's filtered rate */
    int filtered;                /* whether omega_filtered holds a value (it starts at the first measurement) */
    double *theta_jf, *theta_mf; /* nv x n_jf and m x n_mf weights */
    const unsigned char *disabled; /* m: 1 for a muscle known to have failed (no force, no torque) */
    int fallbacks;               /* steps that used the relaxed distribution */
    unsigned char *active_set;   /* m: eq. 14's active set at the last step (msk_least_norm_forces' places, MSK_OFF for a
                                  * disabled muscle), the next step's warm start; zeros (MSK_UNKNOWN) for a cold start */
    /* inputs */
    const double *alpha, *omega, *f, *alpha_d, *omega_d, *omega_dot_d;
    /* outputs: CFC f_d (m, N); DSC phi1 (m, N) and phi2_ffw (m, N/s); adaptive also tau_F_hat (nv, N m), f_F_hat (m, N) */
    double *f_d, *phi1, *phi2_ffw, *tau_F_hat, *f_F_hat;
    /* the model at the last pose: H (nv x nv), dH (nv x nv x nv), tau_G (nv), l (m), L (m x nv) */
    double *H, *dH, *tau_G, *l, *L;
    double *work; /* msk_central_work_size doubles */
} msk_central;

/* Doubles of scratch a law of this size needs. */
size_t msk_central_work_size(int nq, int nv, int m, int n_jf, int n_mf);

/* The pose error dq (nv): per ball joint vec(alpha^-1 (x) alpha_d) with the scalar part made
 * non-negative (body frame, docs/model.md section 3), per hinge q_d - q. */
void msk_pose_error(const msk_plant *skeleton, const double *alpha, const double *alpha_d, double *dq);

/* C(alpha, q_dot) (nv x nv) with H_dot - 2C skew-symmetric: the Christoffel symbols of H,
 * C_ij = 1/2 sum_k (dH_k[i,j] + dH_j[i,k] - dH_i[j,k]) q_dot_k, minus S(p_b) on each ball's block,
 * p_b its rows of H q_dot (plant.mjskeleton.christoffel_coriolis). */
void msk_coriolis(const msk_plant *skeleton, const double *H, const double *dH, const double *q_dot, double *C);

/* A disabled muscle's place in a law's active set. */
#define MSK_OFF 4

/* Eq. 14 for the muscles not disabled (disabled may be NULL): min |f|^2 s.t. -L^T f = tau, f >= f_min
 * (L: m x nv row-major); where no admissible forces make tau, the relaxed problem
 * min |L^T f + tau|^2 + eps |f|^2 s.t. f >= f_min, eps = 1e-6 max(|L|_F^2, 1e-12) (the closest torque
 * the muscles can make). Disabled muscles get 0 N. set (m, NULL: none) carries eq. 14's active set from
 * one call to the next: on entry the last call's, the warm start (none where a muscle was disabled or
 * enabled since, or the last call was relaxed), on return this call's (zeros after a relaxed one).
 * Returns 0 (eq. 14 solved), 1 (the relaxed problem's forces) or -1 (L or tau not finite; f and set
 * unchanged). work: msk_force_distribution_work_size. */
int msk_force_distribution(int m, int nv, const double *L, const double *tau, const double *f_min, const unsigned char *disabled, unsigned char *set, double *f, double *work);
size_t msk_force_distribution_work_size(int m, int nv);

/* msk_force_distribution on the law's model, warm-started from its active_set (and keeping this step's there),
 * the relaxed steps counted in fallbacks; for the muscles not disabled: min |f|^2 s.t. -L^T f = tau, f >= f_min; where no admissible
 * forces make tau, the relaxed problem min |L^T f + tau|^2 + eps |f|^2 s.t. f >= f_min (counted in
 * fallbacks). Disabled muscles get 0 N. Returns 0, or 1 when L or tau is not finite. */
int msk_distribute(msk_central *law, const double *tau, double *f);

/* One step of each central law at the inputs; h (s) is the central step. 0, or 1 when the model or
 * the torque is not finite (the outputs are then unchanged). */
int msk_cfc_step(msk_central *law, double h);  /* eq. 13, then eq. 14 */
int msk_dsc_step(msk_central *law, double h);  /* eqs. 16, 15, 14, 59 */
int msk_adsc_step(msk_central *law, double h); /* eqs. 16, 46-51 */

#ifdef __cplusplus
}
#endif

#endif

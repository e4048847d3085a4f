/* The musculoskeletal plant's compiled kernel: one implementation for the library (plant.Plant,
 * through ctypes) and the native Plant FMU (fmus/native).
 *
 * Skeleton terms from MuJoCo's C API; the muscle, motor, spindle and spring laws (eqs. 4, 5),
 * the joint friction (eq. 57), the tendon friction (eq. 58, both readings), RK4 with substeps,
 * the static pretension (eq. 14, a bounded least-norm problem) and the RK4 stability rate.
 * The model document is docs/model.md; equation numbers are the paper's.
 *
 * Every array is owned by the caller; the kernel allocates nothing.
 * State x = [qpos (nq), qvel (nv), theta (m), theta_dot (m)], length nq + nv + 2m.
 */
#ifndef MSK_PLANT_H
#define MSK_PLANT_H

#include <stddef.h>

#include <mujoco/mujoco.h>

#ifdef __cplusplus
extern "C" {
#endif

/* joint kinds: mjtJoint's codes */
#define MSK_BALL 1
#define MSK_HINGE 3

/* rows of mus (per muscle, row-major MSK_MUSCLE_ROWS x m); MSK_TENDON_MODE 1: the loss reading
 * of eq. 58, 2: the coulomb reading */
enum { MSK_K, MSK_K_NL, MSK_R_S, MSK_MU_C, MSK_MOTOR_DAMPING, MSK_R_S_OVER_JT, MSK_G2, MSK_V_MAX, MSK_TENDON_MODE, MSK_L_DOT_EPS, MSK_MUSCLE_ROWS };
/* rows of fr (per degree of freedom, row-major MSK_FRICTION_ROWS x nv) */
enum { MSK_TAU_S, MSK_TAU_C, MSK_OMEGA_S, MSK_DELTA_S, MSK_MU_V, MSK_OMEGA_EPS, MSK_FRICTION_ROWS };

/* One plant (or skeleton) on its own mjData. Pointers are the caller's arrays. */
typedef struct {
    const mjModel *model;
    mjData *data;
    int nq, nv, m, njoint;
    const int *joints;   /* njoint x 3: kind, qpos address, dof address */
    const double *mus;   /* MSK_MUSCLE_ROWS x m */
    const double *fr;    /* MSK_FRICTION_ROWS x nv */
    const double *l_rest; /* m: spring rest lengths (m) */
    double *active;      /* m: 1 intact tendon, 0 snapped */
    double *f, *l, *L;   /* m forces (N), m lengths (m), m x nv Jacobian (m/rad) */
    double *torque, *acc; /* nv scratch */
    double *work;        /* 6 x (nq + nv + 2m) scratch */
    double *x_next;      /* nq + nv + 2m scratch */
    double *v_prev;      /* m: previous applied voltages */
    double *stats;       /* 3: sum of squared voltage changes, count, has previous */
    /* Joint couplings (docs/model.md, "Coupled joints"): the state holds the independent joints only,
     * each coupled joint follows its source, q = q0 + sum_k a_k (s - s0)^k. ncouple 0: none, and
     * MuJoCo's vectors are the state's (the fields below unused, may be NULL). */
    int ncouple;
    const int *mj_joints; /* njoint x 2: the joint's qpos and dof address in MuJoCo's vectors */
    const int *couple;    /* ncouple x 4, a source before what it drives: the coupled joint's qpos and dof address, its
                           * source's qpos and dof address, in MuJoCo's vectors (source -1: fixed at q0 + a0) */
    const double *coef;   /* ncouple x 7: q0, s0, a0 ... a4 */
    double *full;         /* MSK_COUPLED_WORK(model->nv, nv, m) scratch */
    const mjModel *mass_model; /* NULL, or a copy of model made msk_mass_model: msk_model_terms' perturbed poses use it */
    /* m: the constant length (m) each tendon has beyond its path in the model, added to every length (a physics
     * model's numeric msk_tendon_length_offset, plant/physics.py: msk_length_offset gives it); NULL: none. */
    const double *length_offset;
    /* nq + 1 scratch, or NULL (no reuse): posed[0] 1 when the data's kinematics, tendons, l and L are those of the
     * pose posed[1:] (what the last msk_muscle_state left), 0 when anything else touched them. msk_muscle_state (and
     * so msk_derivative) at that pose computes the forces alone: after a step the outputs were computed at the new
     * state, where the next step's first RK4 stage starts. */
    double *posed;
} msk_plant;

/* The constant length beyond its path of each tendon of a physics model (its numeric msk_tendon_length_offset, of
 * ntendon entries), or NULL where the model has none. */
const double *msk_length_offset(const mjModel *m);

/* Turn a copy of a rig's model (mj_copyModel) into one whose kinematics computes the bodies' frames alone: no
 * geom's frame (each body's geom count 0), every site's its body's. mj_kinematics, mj_comPos and mj_makeM on it
 * give the mass matrix to the bit, without the frames that only the tendons' paths need. */
void msk_mass_model(mjModel *copy);

/* Scratch of a coupled rig (doubles): J and H J (nvf x nv each), H of MuJoCo's dofs, a bias, the reduced H (the m
 * muscles take none: their L is made from MuJoCo's sparse rows). */
#define MSK_COUPLED_WORK(nvf, nv, m) (2 * (nvf) * (nv) + (nvf) * (nvf) + (nvf) + (nv) * (nv))
size_t msk_coupled_work_size(int nvf, int nv, int m);

/* MuJoCo's qpos, qvel and qacc (and, coupled, J = dq_MuJoCo/dq in p->full) of the pose alpha and the rates
 * q_dot (NULL: at rest) of the independent joints: qacc is the coupled joints' acceleration at zero
 * independent acceleration, s'' q_dot^2 by the chain rule (0 without couplings). */
void msk_expand(const msk_plant *p, const double *alpha, const double *q_dot);

/* Lengths l, forces f and Jacobian L of state x (the pose part is enough). */
void msk_muscle_state(const msk_plant *p, const double *x);
/* State derivative dx of x under (already saturated) voltages v (eqs. 2, 3, 4, 43, 57, 58). */
void msk_derivative(const msk_plant *p, const double *x, const double *v, double *dx);
/* Advance x in place by h seconds with `substeps` RK4 steps, voltages saturated and held. */
void msk_rk4(const msk_plant *p, double *x, const double *v_in, double h, int substeps);
/* One communication step: 0 done, 1 a non-finite voltage (nothing changed), 2 the state became
 * non-finite (x unchanged, its outputs restored). Folds the voltage statistics. */
int msk_plant_step(const msk_plant *p, double *x, const double *v_in, double h, int substeps);

/* H (nv x nv), dH (nv x nv x nv, dH[k] = dH/dq_k by central differences of step eps, body axes for
 * a ball; on p's mass_model when it has one), tau_G (nv), l and L at `pose`. scratch: nq, Hs: nv x nv.
 * Uses p's skeleton fields only. */
void msk_model_terms(const msk_plant *p, const double *pose, double eps, double *H, double *dH, double *tau_G, double *l, double *L, double *scratch, double *Hs);

/* Where a force is in a solution of eq. 14 (its active set): free, held at its lower or at its upper bound;
 * MSK_UNKNOWN: no solution known. */
enum { MSK_UNKNOWN, MSK_FREE, MSK_AT_LO, MSK_AT_HI };

/* Eq. 14: min 1/2 |f|^2 s.t. -L^T f = tau, lo <= f <= hi (L: m x nv row-major; hi NULL: no upper bounds).
 * Cold, by Goldfarb and Idnani's dual active-set method (quadprog's); warm, when every entry of `set` (m)
 * places a force (the active set of an earlier solve, e.g. the last control step's), by the primal-dual
 * active-set method from it, one or two nv x nv solves where the problem changed little, with the cold
 * solve where it does not settle. set (NULL: none) returns the solution's active set, MSK_UNKNOWN where
 * there is none. Returns 0 and f, or 1 when no admissible f exists (or it was not found).
 * work: msk_least_norm_forces_work_size(m, nv) doubles. */
int msk_least_norm_forces(int m, int nv, const double *L, const double *tau, const double *lo, const double *hi, unsigned char *set, double *f, double *work);
/* Its scratch (doubles): Q and R (m x m each), five vectors of m, a constraint's normal (m); the warm
 * solve's L_F^T L_F (nv x nv) and multipliers (nv). */
#define MSK_LEAST_NORM_WORK(m, nv) (2 * (m) * (m) + 6 * (m) + (nv) * ((nv) + 1))
size_t msk_least_norm_forces_work_size(int m, int nv);

/* Cholesky factor (lower, in place) of the n x n symmetric matrix A; 1 if A is not positive definite. */
int msk_cholesky(int n, double *A);
/* Solve (R R^T) x = b in place with the lower factor R of msk_cholesky. */
void msk_cholesky_solve(int n, const double *R, double *b);

/* Largest eigenvalue (1/s) of H^-1 B for symmetric positive definite H and symmetric B (nv x nv);
 * work: 3 nv nv doubles. Returns -1 when H is not positive definite. */
double msk_largest_generalized_eigenvalue(int nv, const double *H, const double *B, double *work);

#ifdef __cplusplus
}
#endif

#endif

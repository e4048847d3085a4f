/* The reference trajectories, compiled for the native Reference FMU (fmus/native/reference_model.c):
 * the paper's profile for every joint of a rig (controllers.trajectory.RigTrajectory) and a user's
 * table (controllers.trajectory.TableTrajectory) from the piecewise polynomials the library fitted
 * when the FMU was built. The tests hold these samples equal to the library's.
 *
 * Poses have nq entries (ball quaternions scalar-first, hinge angles), rates nv (ball body-frame
 * angular velocity, hinge rates). Equation numbers are the paper's; docs/model.md section 2.
 */
#ifndef MSK_TRAJECTORY_H
#define MSK_TRAJECTORY_H

#define MSK_TRAJECTORY_BALL 1
#define MSK_TRAJECTORY_HINGE 3

typedef struct {
    int kind, qpos, dof;
    /* the profile: the signed peak angle (deg) and, for a ball, the axis azimuth in the parent's X-Y plane (deg) */
    double peak_deg, axis_deg;
    /* the table: the joint's piecewise cubic (hinge: 4 x (n - 1); ball: the rotation vector's, 4 x (n - 1) x 3,
     * highest power first, as scipy's PPoly) and, for a ball, the rows' orientations (n x 4, w x y z);
     * NULL when the table has no column for the joint (it stays at home) */
    const double *coefficients, *rotations;
} msk_joint_motion;

typedef struct {
    int njoint, nq, nv;
    const msk_joint_motion *joints;
    const double *home; /* nq: the rig's home pose as its file gives it */
    double duration;    /* the profile's period T (s) */
    int n;              /* the table's rows (0: the profile) */
    const double *times;
} msk_trajectory;

/* Desired pose alpha_d (nq), velocity omega_d (nv) and acceleration omega_dot_d (nv) at t (s). */
void msk_trajectory_at(const msk_trajectory *trajectory, double t, double *alpha, double *omega, double *omega_dot);

/* The rotation angle (rad, in [0, pi]) of a unit quaternion from the zero pose: 2 atan2(|vec q|, |q_w|). */
double msk_ball_rotation(const double *q);

#endif

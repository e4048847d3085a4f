/* The reference trajectories, compiled (see msk_trajectory.h). */
#include "msk_trajectory.h"

#include <math.h>
#include <string.h>

#define PI 3.14159265358979323846 /* math.pi */
#define DEG (PI / 180.0)        /* math.radians */

/* a (x) b, scalar-first (plant.quaternion.multiply) */
static void multiply(const double *a, const double *b, double *out)
{
    out[0] = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3];
    out[1] = a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2];
    out[2] = a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1];
    out[3] = a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0];
}

/* R (world <- body) of a quaternion, normalised first (plant.quaternion.to_matrix) */
static void to_matrix(const double *q, double R[9])
{
    double w = q[0], x = q[1], y = q[2], z = q[3], n = 2.0 / (w * w + x * x + y * y + z * z);
    R[0] = 1.0 - n * (y * y + z * z), R[1] = n * (x * y - w * z), R[2] = n * (x * z + w * y);
    R[3] = n * (x * y + w * z), R[4] = 1.0 - n * (x * x + z * z), R[5] = n * (y * z - w * x);
    R[6] = n * (x * z - w * y), R[7] = n * (y * z + w * x), R[8] = 1.0 - n * (x * x + y * y);
}

static void cross(const double *a, const double *b, double *out)
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

double msk_ball_rotation(const double *q) { return 2.0 * atan2(sqrt(q[1] * q[1] + q[2] * q[2] + q[3] * q[3]), fabs(q[0])); }

/* -- the paper's profile: phi(t) = A (1 - cos(2 pi t / T)) / 2 about a fixed axis --------------------- */

static void profile_angle(double peak_deg, double T, double t, double *phi, double *phi_dot, double *phi_ddot)
{
    double A = peak_deg * DEG, w = 2.0 * PI / T;
    *phi = A * (1.0 - cos(w * t)) / 2.0;
    *phi_dot = A * w * sin(w * t) / 2.0;
    *phi_ddot = A * w * w * cos(w * t) / 2.0;
}

/* A ball from home q_0 along exp(a phi / 2) (x) q_0, body rate R(q_0)^T a phi_dot; a hinge q_0 + phi. */
static void profile_at(const msk_trajectory *tr, double t, double *alpha, double *omega, double *omega_dot)
{
    for (int r = 0; r < tr->njoint; r++) {
        const msk_joint_motion *j = &tr->joints[r];
        double phi, phi_dot, phi_ddot;
        profile_angle(j->peak_deg, tr->duration, t, &phi, &phi_dot, &phi_ddot);
        if (j->kind == MSK_TRAJECTORY_BALL) {
            const double *h = tr->home + j->qpos;
            double norm = sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2] + h[3] * h[3]), q0[4], R[9];
            for (int k = 0; k < 4; k++) q0[k] = h[k] / norm;
            double az = j->axis_deg * DEG, a[3] = {cos(az), sin(az), 0.0}, body[3];
            to_matrix(q0, R);
            for (int i = 0; i < 3; i++) body[i] = R[i] * a[0] + R[3 + i] * a[1] + R[6 + i] * a[2];
            double turn[4] = {cos(phi / 2.0), sin(phi / 2.0) * a[0], sin(phi / 2.0) * a[1], sin(phi / 2.0) * a[2]};
            multiply(turn, q0, alpha + j->qpos);
            for (int i = 0; i < 3; i++) omega[j->dof + i] = body[i] * phi_dot, omega_dot[j->dof + i] = body[i] * phi_ddot;
        } else {
            alpha[j->qpos] = tr->home[j->qpos] + phi;
            omega[j->dof] = phi_dot, omega_dot[j->dof] = phi_ddot;
        }
    }
}

/* -- a table: scipy's piecewise polynomials and RotationSpline, evaluated as scipy does ------------- */

/* The interval of s in the breakpoints (scipy's find_interval: x_i <= s < x_i+1, the last one at the end). */
static int interval(const msk_trajectory *tr, double s)
{
    int lo = 0, hi = tr->n - 2;
    if (s >= tr->times[tr->n - 1]) return hi;
    while (lo < hi) {
        int mid = (lo + hi + 1) / 2;
        if (tr->times[mid] <= s) lo = mid;
        else hi = mid - 1;
    }
    return lo;
}

/* The dx-th derivative at offset s of the cubic c[0..3] (highest power first; stride between powers),
 * summed as scipy's evaluate_poly1 does. */
static double cubic(const double *c, int stride, double s, int dx)
{
    double res = 0.0, z = 1.0;
    for (int kp = 0; kp < 4; kp++) {
        if (kp < dx) continue;
        double prefactor = 1.0;
        for (int k = kp; k > kp - dx; k--) prefactor *= k;
        res = res + c[(3 - kp) * stride] * z * prefactor;
        if (kp < 3 && kp >= dx) z *= s;
    }
    return res;
}

/* omega = A^-1(rv) rv_dot: the angular rate of a rotation vector's derivative (scipy's _compute_angular_rate) */
static void angular_rate(const double *rv, const double *d, double *out)
{
    double n = sqrt(rv[0] * rv[0] + rv[1] * rv[1] + rv[2] * rv[2]), k1, k2;
    if (n > 1e-4) k1 = (1.0 - cos(n)) / (n * n), k2 = (n - sin(n)) / (n * n * n);
    else k1 = 0.5 - n * n / 24.0, k2 = 1.0 / 6.0 - n * n / 120.0;
    double c[3], cc[3];
    cross(rv, d, c);
    cross(rv, c, cc);
    for (int i = 0; i < 3; i++) out[i] = d[i] - k1 * c[i] + k2 * cc[i];
}

/* the angular acceleration's term quadratic in rv_dot (scipy's _angular_acceleration_nonlinear_term) */
static void nonlinear_term(const double *rv, const double *d, double *out)
{
    double n = sqrt(rv[0] * rv[0] + rv[1] * rv[1] + rv[2] * rv[2]), dp = rv[0] * d[0] + rv[1] * d[1] + rv[2] * d[2], k1, k2, k3;
    if (n > 1e-4) {
        k1 = (-n * sin(n) - 2.0 * (cos(n) - 1.0)) / pow(n, 4);
        k2 = (-2.0 * n + 3.0 * sin(n) - n * cos(n)) / pow(n, 5);
        k3 = (n - sin(n)) / pow(n, 3);
    } else {
        k1 = 1.0 / 12.0 - n * n / 180.0, k2 = -1.0 / 60.0 + n * n / 12604.0, k3 = 1.0 / 6.0 - n * n / 120.0;
    }
    double cp[3], ccp[3], dccp[3];
    cross(rv, d, cp);
    cross(rv, cp, ccp);
    cross(d, cp, dccp);
    for (int i = 0; i < 3; i++) out[i] = dp * (k1 * cp[i] + k2 * ccp[i]) + k3 * dccp[i];
}

/* A ball row's orientation times exp(rv): the quaternion (w x y z) of scipy's rotations[i] * from_rotvec(rv), normalised. */
static void ball_pose(const double *row, const double *rv, double *q)
{
    double angle = sqrt(rv[0] * rv[0] + rv[1] * rv[1] + rv[2] * rv[2]), scale;
    if (angle <= 1e-3) scale = 0.5 - angle * angle / 48.0 + angle * angle * angle * angle / 3840.0;
    else scale = sin(angle / 2.0) / angle;
    double turn[4] = {cos(angle / 2.0), scale * rv[0], scale * rv[1], scale * rv[2]}, out[4];
    multiply(row, turn, out);
    double norm = sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2] + out[3] * out[3]);
    for (int k = 0; k < 4; k++) q[k] = out[k] / norm;
}

/* Before the first row the first row's pose, after the last the last's, at rest; joints without columns at home. */
static void table_at(const msk_trajectory *tr, double t, double *alpha, double *omega, double *omega_dot)
{
    const int n = tr->n, inside = tr->times[0] <= t && t <= tr->times[n - 1];
    double s = fmin(fmax(t, tr->times[0]), tr->times[n - 1]);
    int i = interval(tr, s);
    double ds = s - tr->times[i];
    for (int r = 0; r < tr->njoint; r++) {
        const msk_joint_motion *j = &tr->joints[r];
        if (!j->coefficients) continue;
        if (j->kind == MSK_TRAJECTORY_HINGE) {
            const double *c = j->coefficients + i;
            alpha[j->qpos] = cubic(c, n - 1, ds, 0);
            if (inside) omega[j->dof] = cubic(c, n - 1, ds, 1), omega_dot[j->dof] = cubic(c, n - 1, ds, 2);
            continue;
        }
        double rv[3], d1[3], d2[3], R[9], rate[3], acc[3], extra[3];
        for (int k = 0; k < 3; k++) {
            const double *c = j->coefficients + 3 * i + k;
            rv[k] = cubic(c, 3 * (n - 1), ds, 0), d1[k] = cubic(c, 3 * (n - 1), ds, 1), d2[k] = cubic(c, 3 * (n - 1), ds, 2);
        }
        ball_pose(j->rotations + 4 * i, rv, alpha + j->qpos);
        if (!inside) continue;
        angular_rate(rv, d1, rate);
        angular_rate(rv, d2, acc);
        nonlinear_term(rv, d1, extra);
        for (int k = 0; k < 3; k++) acc[k] += extra[k];
        to_matrix(alpha + j->qpos, R); /* body-frame rates: R^T times the spline's */
        for (int k = 0; k < 3; k++) {
            omega[j->dof + k] = R[k] * rate[0] + R[3 + k] * rate[1] + R[6 + k] * rate[2];
            omega_dot[j->dof + k] = R[k] * acc[0] + R[3 + k] * acc[1] + R[6 + k] * acc[2];
        }
    }
}

void msk_trajectory_at(const msk_trajectory *tr, double t, double *alpha, double *omega, double *omega_dot)
{
    memcpy(alpha, tr->home, tr->nq * sizeof(double));
    memset(omega, 0, tr->nv * sizeof(double));
    memset(omega_dot, 0, tr->nv * sizeof(double));
    if (tr->n > 0) table_at(tr, t, alpha, omega, omega_dot);
    else profile_at(tr, t, alpha, omega, omega_dot);
}

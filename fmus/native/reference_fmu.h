/* The native Reference FMU's variable table: what each value reference means (the role of its row).
 * reference_layout.h defines MSK_NQ, MSK_NV, MSK_NJOINT, the joints' table (MSK_JOINTS: kind, pose
 * and dof addresses, and a table's polynomials), their names and ranges, the home pose, the table's
 * rows (MSK_ROWS, 0 for the profile; MSK_TIMES) and the variables. */
#ifndef REFERENCE_FMU_H
#define REFERENCE_FMU_H

#include "msk_fmu.h"

enum msk_reference_role {
    MSK_ROLE_AXIS,      /* a: joint */
    MSK_ROLE_AMPLITUDE, /* a: joint */
    MSK_ROLE_DURATION,
    MSK_ROLE_OUTPUT     /* a: 0 alpha_d, 1 omega_d, 2 omega_dot_d; b: index */
};

/* a joint's range: whether it has one, and its bounds (rad; a ball: 0 and its largest rotation) */
typedef struct {
    int limited;
    double low, high;
} msk_joint_range;

#endif

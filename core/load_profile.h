/* load_profile: prescribed head loads M_c(t) (the load cases of [B]), the head load kinds
 * "step" and "csv" of head_load.h, read from [load profile]:
 *   kind = step: initial_Nm until at_s, then final_Nm; back to initial_Nm at end_s when given
 *                (the 60 -> 80 kN m shock; the run restarts the integrator at each jump);
 *   kind = csv:  file with columns t_s and torque_Nm, times increasing, interpolated linearly,
 *                held before the first and after the last row.
 * Optional keys of both: heads (the loaded head DOFs; default: the machine's head, or the pick
 * load's) and stall_speed_rad_s (0.2; the torque fades out below it). The torque is the total
 * over the heads, shared equally.
 * Machine A's older [load step] head_torque_Nm, start_s, end_s is the step 0 -> head_torque_Nm
 * at start_s, back to 0 at end_s (cd_head_load_old_step).
 */
#ifndef CUTDRIVE_LOAD_PROFILE_H
#define CUTDRIVE_LOAD_PROFILE_H

#include <stddef.h>

#include "head_load.h"

typedef struct cd_load_profile {
    cd_head_load_traits named;      /* its heads, when it names them */
    double stall_speed_rad_s;
    double initial, final, at_s, end_s; /* step */
    size_t n;
    double *t, *torque; /* owned, csv */
} cd_load_profile;

extern const cd_head_load_kind cd_head_load_step, cd_head_load_series, cd_head_load_old_step;

/* The prescribed total torque at t (step or series as read). */
double cd_load_profile_torque(const cd_load_profile *lp, double t);

#endif

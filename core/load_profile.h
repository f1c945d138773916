/* load_profile: a prescribed head load torque M_c(t) (MODELS.md B, load cases of [B]), instead
 * of the pick-by-pick load. [load profile] kind = step: initial_Nm until at_s, then final_Nm
 * (the 60 -> 80 kN m shock; the run restarts the integrator at the step); kind = csv: file with
 * columns t_s and torque_Nm, times increasing, interpolated linearly, held before the first and
 * after the last row.
 */
#ifndef CUTDRIVE_LOAD_PROFILE_H
#define CUTDRIVE_LOAD_PROFILE_H

#include <stddef.h>

#include "params.h"

typedef struct cd_load_profile {
    int kind; /* 0 step, 1 csv */
    double initial, final, at_s;
    size_t n;
    double *t, *torque; /* owned, csv */
} cd_load_profile;

/* 0 loaded, 1 no [load profile] section, -1 error. */
int cd_load_profile_load(cd_load_profile *lp, cd_params *p, char *err, size_t errlen);
void cd_load_profile_free(cd_load_profile *lp);
double cd_load_profile_torque(const cd_load_profile *lp, double t);
/* The step time when the load jumps (INFINITY for csv profiles, which only kink). */
double cd_load_profile_jump_time(const cd_load_profile *lp);

#endif

/* wall_clock: seconds on the monotonic clock, for the wall-time figures and budgets (never for
 * results: runs are deterministic whatever the clock says). */
#ifndef CUTDRIVE_WALL_CLOCK_H
#define CUTDRIVE_WALL_CLOCK_H

#include <time.h>

static inline double cd_wall_clock_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

#endif

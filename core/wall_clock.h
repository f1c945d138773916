/* wall_clock: seconds on the monotonic clock, for the wall-time figures and budgets, and the
 * thread's CPU time (never for results: runs are deterministic whatever the clock says). */
#ifndef CUTDRIVE_WALL_CLOCK_H
#define CUTDRIVE_WALL_CLOCK_H

#include <time.h>

static inline double cd_wall_clock_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* CPU seconds of the calling thread (a case's own cost, whatever else loads the machine) */
static inline double cd_thread_cpu_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

#endif

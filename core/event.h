/* event: what the event handlers of a machine and of its head load return, and when two event
 * times are one. */
#ifndef CUTDRIVE_EVENT_H
#define CUTDRIVE_EVENT_H

#include <math.h>

/* Bit flags: the inputs jump or kink (the solver restarts), cutting started (the step limit of
 * the pick load applies). */
enum { CD_EVENT_RESTART = 1, CD_EVENT_CUT_STARTED = 2 };

/* Events closer than this are simultaneous (s). */
#define CD_EVENT_EPS_S 1e-12

/* The earlier of best and t_event, counting t_event only when it lies after t. */
static inline double cd_event_earliest(double best, double t_event, double t)
{
    return t_event > t + CD_EVENT_EPS_S && t_event < best ? t_event : best;
}

/* Is t_event at t? */
static inline int cd_event_at(double t_event, double t) { return fabs(t_event - t) <= CD_EVENT_EPS_S; }

#endif

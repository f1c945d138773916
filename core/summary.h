/* summary: the figures of a run's summary, in their one order (CD_SUMMARY_FIGURES, then the
 * machine's and the run's own in cd_summary.extra): what the JSON, cd_summary_get and the
 * statistics over replicates (replicates.c) all walk. */
#ifndef CUTDRIVE_SUMMARY_H
#define CUTDRIVE_SUMMARY_H

#include <stddef.h>

#include "cutdrive.h"

/* The figures of s (not the solver's counters) into keys[] (borrowed from the list or from s)
 * and values[], at most max (CD_REPLICATES_MAX_FIGURES holds every one); their count. */
size_t cd_summary_figures(const cd_summary *s, const char **keys, double *values, size_t max);

#endif

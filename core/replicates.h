/* replicates: the [uncertainty] rule of a case or a study file (cutdrive.h, cd_replicate_rule)
 * and the statistics of a point's replicates (replicates.c, statistics.c). */
#ifndef CUTDRIVE_REPLICATES_H
#define CUTDRIVE_REPLICATES_H

#include <stddef.h>

#include "cutdrive.h"
#include "params.h"

/* Reads [uncertainty] of p into r (replicates = 1 when p has no such section):
 *   replicates = N                 a fixed count, 1..CD_MAX_REPLICATES
 *   until = FIGURE                 or sequential, on this summary key (checked by the caller,
 *   relative_ci95 = X              who knows the case), until its ci95 <= X |mean| (X > 0),
 *   min_replicates = 5             first round (2..), the cap (64), and the further rounds'
 *   max_replicates = 64            size (default: min_replicates)
 *   batch = 5
 * 0, or -1 with err naming the file and line: both replicates and until, a sequential key
 * without until, min above max, a count out of range. */
int cd_replicate_rule_read(cd_params *p, cd_replicate_rule *r, char *err, size_t errlen);

#endif

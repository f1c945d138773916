/* replicate_runner: one design point over many rocks (cutdrive.h, "Replicates"). Replicate i is
 * the case loaded with cd_case_replicate_override(i) ([cutting] seed = base + i) and run on its
 * own: its own parameter set, solver and random stream, so a replicate's result is the same
 * whatever thread runs it. The replicates run on OpenMP threads round by round (the rule's
 * rounds, cd_replicates_next_round); the statistics are taken once every round is in, in
 * replicate order, so the numbers do not depend on the thread count either.
 */
#ifndef CUTDRIVE_REPLICATE_RUNNER_H
#define CUTDRIVE_REPLICATE_RUNNER_H

#include <stddef.h>

#include "cutdrive.h"

/* Runs the case at case_path with the overrides over[n_over] (borrowed) by rule on n_threads
 * threads (<= 0: OpenMP's default; 1 inside another parallel region). runs: the caller's array
 * of cd_replicate_rule_max(rule) summaries, filled in replicate order (their signal arrays NULL:
 * the replicates' cases are gone). *out: the statistics, the count, the first seed and the
 * point's status (the first failed replicate's, with its reason). 0, or -1 with err when the
 * base case does not load or has no rock-strength scatter to replicate (nothing ran). */
int cd_run_replicates(const char *case_path, int n_over, const char *const *over, const cd_replicate_rule *rule, int n_threads,
                      cd_summary *runs, cd_replicates *out, char *err, size_t errlen);

#endif

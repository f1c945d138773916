/* batch_jobs: what libcutdrive_batch's two handles (batch.c, optimisation.c) share: a run's
 * job from a case and its overrides, loaded to check it, and the rule and figures its runs
 * report. Internal to optim/. */
#ifndef CUTDRIVE_BATCH_JOBS_H
#define CUTDRIVE_BATCH_JOBS_H

#include <stddef.h>

#include "runner.h"

/* A copy of s (caller frees), NULL when memory ran out. */
char *cd_bj_copy_string(const char *s);
/* Copies overrides[n] into the job after its own, refusing what does not fit: 0 or -1 with err. */
int cd_bj_add_overrides(cd_job *job, int n, const char *const *overrides, char *err, size_t errlen);
/* Loads the job's case: NULL with the case's message in err. */
cd_case *cd_bj_load(const cd_job *job, char *err, size_t errlen);
/* Is key a figure that runs of case c report by rule (a statistic of replicates among them)?
 * 0, or -1 with err. */
int cd_bj_check_key(const cd_case *c, const cd_replicate_rule *rule, const char *key, char *err, size_t errlen);
/* The rule runs of case c follow: rule, or the case's own [uncertainty] where rule is zeroed
 * (replicates = 0, as the runner reads cd_job.rule). */
cd_replicate_rule cd_bj_effective_rule(const cd_case *c, const cd_replicate_rule *rule);
/* The rule of `replicates` (0: the case's own [uncertainty]): 0, or -1 with err. */
int cd_bj_make_rule(int replicates, cd_replicate_rule *rule, char *err, size_t errlen);
/* The base job of a case with its fixed overrides, loaded to check them (NULL with err). */
cd_case *cd_bj_load_base(const char *case_path, int n_fixed, const char *const *fixed, cd_job *job, char *err, size_t errlen);

#endif

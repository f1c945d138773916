/* batch_jobs: the jobs libcutdrive_batch's handles make and check (see batch_jobs.h). */
#include "batch_jobs.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

char *cd_bj_copy_string(const char *s)
{
    size_t n = strlen(s) + 1;
    char *c = malloc(n);
    if (c)
        memcpy(c, s, n);
    return c;
}

/* Copies overrides[n] into the job after its own, refusing what does not fit. */
int cd_bj_add_overrides(cd_job *job, int n, const char *const *overrides, char *err, size_t errlen)
{
    for (int i = 0; i < n; i++) {
        if (job->n_overrides >= CD_JOB_MAX_OVERRIDES) {
            snprintf(err, errlen, "more than %d overrides in one run", CD_JOB_MAX_OVERRIDES);
            return -1;
        }
        if (strlen(overrides[i]) >= sizeof job->overrides[0]) {
            snprintf(err, errlen, "override '%.60s...' is longer than %d characters", overrides[i], (int)sizeof job->overrides[0] - 1);
            return -1;
        }
        snprintf(job->overrides[job->n_overrides++], sizeof job->overrides[0], "%s", overrides[i]);
    }
    return 0;
}

/* Loads the job's case: NULL with the case's message in err. */
cd_case *cd_bj_load(const cd_job *job, char *err, size_t errlen)
{
    const char *over[CD_JOB_MAX_OVERRIDES];
    for (int i = 0; i < job->n_overrides; i++)
        over[i] = job->overrides[i];
    return cd_case_load(job->case_path, job->n_overrides, over, err, errlen);
}

/* Is key a figure that runs of case c report by rule (a statistic of replicates among them)? */
int cd_bj_check_key(const cd_case *c, const cd_replicate_rule *rule, const char *key, char *err, size_t errlen)
{
    int replicated = cd_replicate_rule_max(rule) > 1;
    if (strlen(key) >= 64 || !(replicated ? cd_case_has_replicate_key : cd_case_has_summary_key)(c, key)) {
        snprintf(err, errlen, "'%.100s' is not a summary figure of this case%s", key,
                 replicated                         ? " (over replicates: a figure, or a figure_statistic)"
                 : cd_case_has_replicate_key(c, key) ? " (a statistic of replicates: give replicates)"
                                                     : "");
        return -1;
    }
    return 0;
}

/* The rule runs of case c follow: rule, or the case's own [uncertainty] where rule is zeroed
 * (replicates = 0, as the runner reads cd_job.rule). */
cd_replicate_rule cd_bj_effective_rule(const cd_case *c, const cd_replicate_rule *rule)
{
    cd_replicate_rule r = *rule;
    if (r.replicates == 0)
        cd_case_replicate_rule(c, &r);
    return r;
}

/* The rule of `replicates` (0: the case's own [uncertainty]). */
int cd_bj_make_rule(int replicates, cd_replicate_rule *rule, char *err, size_t errlen)
{
    memset(rule, 0, sizeof *rule);
    if (replicates < 0 || replicates > CD_MAX_REPLICATES) {
        snprintf(err, errlen, "replicates %d: expected 0 (the case's own rule) .. %d", replicates, CD_MAX_REPLICATES);
        return -1;
    }
    if (replicates > 0)
        cd_replicate_rule_fixed(rule, replicates);
    return 0;
}

/* The base job of a case with its fixed overrides; loads it to check them. */
cd_case *cd_bj_load_base(const char *case_path, int n_fixed, const char *const *fixed, cd_job *job, char *err, size_t errlen)
{
    memset(job, 0, sizeof *job);
    job->case_path = case_path;
    if (cd_bj_add_overrides(job, n_fixed, fixed, err, errlen) != 0)
        return NULL;
    return cd_bj_load(job, err, errlen);
}

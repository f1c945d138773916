/* sweep_plan: what a sweep's study file makes — its cases, their jobs and the hash its journal
 * is keyed by — and the table of their results. `cutdrive sweep` runs the plan (or a shard of
 * it); `cutdrive merge` makes the same plan again from the study its shards name, so that the
 * merged table is written by the same code from the same inputs as an unsharded sweep's, byte
 * for byte, and the hash tells whether the shards were made from those inputs. */
#ifndef CUTDRIVE_SWEEP_PLAN_H
#define CUTDRIVE_SWEEP_PLAN_H

#include <stddef.h>

#include "runner.h"
#include "shard.h"
#include "study.h"

typedef struct cd_sweep_plan {
    cd_study s;
    int n;                      /* cases */
    double *points;             /* n x s.n_params, in point order (owned) */
    cd_job *jobs;               /* n (owned) */
    unsigned long long inputs;  /* the base case's cd_case_inputs_hash */
    unsigned long long hash;    /* the journal's key: cd_jobs_hash of every job */
} cd_sweep_plan;

/* Loads the study at path (case_path, when not NULL, replaces its [study] case; replicates > 0:
 * --replicates N, cd_study_resolve_rule), checks it
 * against the base case (its values' loads on `threads` threads, the sweep's) and makes every
 * case's job. 0, or -1 with a message (bad input: the study or the case refused); either way
 * cd_sweep_plan_free frees it. */
int cd_sweep_plan_load(cd_sweep_plan *p, const char *path, const char *case_path, int replicates, int threads, char *err,
                       size_t errlen);
void cd_sweep_plan_free(cd_sweep_plan *p);

/* DIR/sweep.csv and .md: one row per case of the shard (every case when shard->count is 0) in
 * point order, with results[case] (n of them, indexed by case). A shard's table says which
 * shard it is in a note under the first. 0, or -1 with a message. */
int cd_sweep_write_tables(const cd_sweep_plan *p, const cd_shard *shard, const cd_job_result *results, const char *dir, char *err,
                          size_t errlen);

#endif

/* batch: libcutdrive_batch's cd_batch (cutdrive_batch.h), a list of cd_job run by the case
 * runner's cd_run_jobs, as `cutdrive sweep` runs its cases. Nothing here computes a figure. */
#include "cutdrive_batch.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "batch_jobs.h"
#include "runner.h"

int cd_batch_max_overrides(void) { return CD_JOB_MAX_OVERRIDES; }
int cd_batch_max_keys(void) { return CD_JOB_MAX_VALUES; }

struct cd_batch {
    char *case_path;
    int n_fixed;
    char fixed[CD_JOB_MAX_OVERRIDES][160];
    int n_keys;
    char keys[CD_JOB_MAX_VALUES][64];
    const char *key_ptr[CD_JOB_MAX_VALUES];
    cd_replicate_rule rule;
    int n, cap;
    cd_job *jobs;
    cd_job_result *results;
    char (*rows)[1024]; /* the runs' status cells, made when they have run */
};

cd_batch *cd_batch_create(const char *case_path, int n_fixed, const char *const *fixed, int n_keys, const char *const *keys,
                          int replicates, char *err, size_t errlen)
{
    cd_batch *b = calloc(1, sizeof *b);
    cd_job base;
    cd_case *c = NULL;
    if (!b || !(b->case_path = cd_bj_copy_string(case_path))) {
        snprintf(err, errlen, "out of memory");
        goto fail;
    }
    if (n_keys < 1 || n_keys > CD_JOB_MAX_VALUES) {
        snprintf(err, errlen, "%d figures: expected 1 .. %d", n_keys, CD_JOB_MAX_VALUES);
        goto fail;
    }
    if (cd_bj_make_rule(replicates, &b->rule, err, errlen) != 0 || !(c = cd_bj_load_base(b->case_path, n_fixed, fixed, &base, err, errlen)))
        goto fail;
    for (int k = 0; k < n_keys; k++) {
        cd_replicate_rule rule = cd_bj_effective_rule(c, &b->rule);
        if (cd_bj_check_key(c, &rule, keys[k], err, errlen) != 0)
            goto fail;
        snprintf(b->keys[k], sizeof b->keys[k], "%s", keys[k]);
        b->key_ptr[k] = b->keys[k];
    }
    b->n_keys = n_keys;
    b->n_fixed = base.n_overrides;
    memcpy(b->fixed, base.overrides, sizeof b->fixed);
    cd_case_destroy(c);
    return b;
fail:
    cd_case_destroy(c);
    cd_batch_destroy(b);
    return NULL;
}

void cd_batch_destroy(cd_batch *b)
{
    if (!b)
        return;
    free(b->case_path);
    free(b->jobs);
    free(b->results);
    free(b->rows);
    free(b);
}

int cd_batch_add(cd_batch *b, int n, const char *const *overrides, int check, char *err, size_t errlen)
{
    cd_job job;
    if (b->n == b->cap) { /* the three arrays grow together; each one kept if a later one cannot */
        int cap = b->cap ? 2 * b->cap : 16;
        cd_job *jobs = realloc(b->jobs, (size_t)cap * sizeof *jobs);
        cd_job_result *res = NULL;
        char(*rows)[1024] = NULL;
        if (jobs)
            b->jobs = jobs;
        if (jobs && (res = realloc(b->results, (size_t)cap * sizeof *res)) != NULL)
            b->results = res;
        if (res && (rows = realloc(b->rows, (size_t)cap * sizeof *rows)) != NULL)
            b->rows = rows;
        if (!rows) {
            snprintf(err, errlen, "out of memory");
            return -1;
        }
        b->cap = cap;
    }
    memset(&job, 0, sizeof job);
    job.case_path = b->case_path;
    job.rule = b->rule;
    job.n_overrides = b->n_fixed;
    memcpy(job.overrides, b->fixed, sizeof job.overrides);
    if (cd_bj_add_overrides(&job, n, overrides, err, errlen) != 0)
        return -1;
    if (check) {
        cd_case *c = cd_bj_load(&job, err, errlen);
        if (!c)
            return -1;
        cd_case_destroy(c);
    }
    b->jobs[b->n] = job;
    memset(&b->results[b->n], 0, sizeof b->results[b->n]);
    b->rows[b->n][0] = '\0';
    return b->n++;
}

int cd_batch_n_runs(const cd_batch *b) { return b->n; }

int cd_batch_run(cd_batch *b, int n_threads)
{
    int failed = 0;
    cd_run_jobs(b->jobs, b->n, b->key_ptr, b->n_keys, n_threads, b->results, NULL, NULL, 0);
    for (int i = 0; i < b->n; i++) {
        failed += b->results[i].status != CD_OK;
        cd_job_status_cell(&b->results[i], b->rows[i], sizeof b->rows[i]);
    }
    return failed;
}

static const cd_job_result *result(const cd_batch *b, int i) { return i >= 0 && i < b->n ? &b->results[i] : NULL; }

int cd_batch_status(const cd_batch *b, int i)
{
    const cd_job_result *r = result(b, i);
    return r && r->done ? r->status : CD_ERR_INPUT;
}

const char *cd_batch_row(const cd_batch *b, int i)
{
    const cd_job_result *r = result(b, i);
    return r && r->done ? b->rows[i] : "not run";
}

const char *cd_batch_message(const cd_batch *b, int i)
{
    const cd_job_result *r = result(b, i);
    return r ? r->message : "";
}

double cd_batch_value(const cd_batch *b, int i, int k)
{
    const cd_job_result *r = result(b, i);
    return r && r->done && k >= 0 && k < r->n_values ? r->values[k] : NAN;
}

double cd_batch_wall_s(const cd_batch *b, int i)
{
    const cd_job_result *r = result(b, i);
    return r ? r->wall_s : NAN;
}

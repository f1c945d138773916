/* sweep_plan: a sweep's cases from its study file, and their table (see sweep_plan.h). */
#include "sweep_plan.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "journal.h"
#include "result_table.h"

#include <omp.h>

int cd_sweep_plan_load(cd_sweep_plan *p, const char *path, const char *case_path, int replicates, int threads, char *err,
                       size_t errlen)
{
    static const char *const modes[] = {"grid", "list", NULL};
    int list = 0;
    memset(p, 0, sizeof *p);
    if (cd_study_load(&p->s, path, 0, err, errlen) != 0)
        return -1;
    if (case_path)
        snprintf(p->s.case_path, sizeof p->s.case_path, "%s", case_path);
    p->s.check_threads = threads > 0 ? threads : omp_get_max_threads(); /* as cd_run_jobs deals them */
    if (cd_params_get_choice(p->s.p, "sweep", "mode", modes, &list, err, errlen) < 0 ||
        cd_params_check_unused(p->s.p, err, errlen) != 0 || (p->n = cd_study_points(&p->s, list, &p->points, err, errlen)) < 0 ||
        cd_study_resolve_rule(&p->s, replicates, err, errlen) != 0 || cd_study_check(&p->s, 0, &p->inputs, err, errlen) != 0)
        return -1;
    p->jobs = calloc((size_t)p->n, sizeof *p->jobs);
    if (!p->jobs) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    for (int c = 0; c < p->n; c++)
        if (cd_study_job(&p->s, p->points + (size_t)c * (size_t)p->s.n_params, &p->jobs[c]) != 0) {
            snprintf(err, errlen, "%.400s: case %d: an override does not fit", p->s.path, c);
            return -1;
        }
    p->hash = cd_jobs_hash(p->jobs, p->n, p->s.column_ptr, p->s.n_columns, p->inputs);
    return 0;
}

void cd_sweep_plan_free(cd_sweep_plan *p)
{
    free(p->points);
    free(p->jobs);
    p->points = NULL;
    p->jobs = NULL;
    cd_study_free(&p->s);
}

int cd_sweep_write_tables(const cd_sweep_plan *p, const cd_shard *shard, const cd_job_result *results, const char *dir, char *err,
                          size_t errlen)
{
    const cd_study *s = &p->s;
    const char *fixed[CD_JOB_MAX_OVERRIDES];
    cd_table t;
    int cols = 1 + s->n_params + 1 + s->n_columns, rc;
    if (cd_table_init(&t, cols) != 0) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    cd_table_head(&t, 0, "case");
    for (int i = 0; i < s->n_params; i++)
        cd_table_head(&t, 1 + i, s->params[i].key);
    cd_table_head(&t, 1 + s->n_params, "status");
    for (int k = 0; k < s->n_columns; k++)
        cd_table_head(&t, 2 + s->n_params + k, s->columns[k]);
    cd_table_note(&t, "cutdrive %s sweep, study %s, base case %s", cd_version(), s->path, s->case_path);
    if (cd_replicate_rule_max(&s->rule) > 1) {
        char words[256];
        cd_replicate_rule_describe(&s->rule, words, sizeof words);
        cd_table_note(&t, "every point over %s, replicate i with [cutting] seed = the case's + i: the same rocks at every point", words);
    }
    if (shard->count > 0)
        cd_table_note(&t, "shard %d/%d: the %d cases k with k mod %d = %d of the study's %d, inputs %016llx, build %s (cutdrive merge "
                      "joins the shards into the study's table)", shard->index, shard->count, cd_shard_size(shard, p->n), shard->count,
                      shard->index - 1, p->n, p->inputs, cd_build_id());
    for (int i = 0; i < s->n_fixed; i++) {
        cd_table_note(&t, "fixed: %s", s->fixed[i]);
        fixed[i] = s->fixed[i];
    }
    cd_table_case_provenance(&t, s->case_path, s->n_fixed, fixed);
    for (int c = 0; c < p->n; c++) {
        const cd_job_result *r = &results[c];
        char status[1024];
        int row;
        if (!cd_shard_has(shard, c))
            continue;
        if ((row = cd_table_add_row(&t)) < 0) {
            cd_table_free(&t);
            snprintf(err, errlen, "out of memory");
            return -1;
        }
        cd_table_set(&t, row, 0, "%d", c);
        for (int i = 0; i < s->n_params; i++)
            cd_table_set_number(&t, row, 1 + i, p->points[(size_t)c * (size_t)s->n_params + (size_t)i]);
        cd_job_status_cell(r, status, sizeof status);
        cd_table_set(&t, row, 1 + s->n_params, "%s", status);
        /* a failed run's figures are those of a run cut short (a trip, a budget): blank, never
         * a number a reader could take for the case's */
        for (int k = 0; k < s->n_columns; k++)
            cd_table_set_number(&t, row, 2 + s->n_params + k, cd_job_row_status(r) == CD_ROW_FAILED ? NAN : r->values[k]);
    }
    rc = cd_table_write(&t, dir, "sweep", s->path, err, errlen);
    cd_table_free(&t);
    return rc;
}

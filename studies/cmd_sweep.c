/* cmd_sweep: `cutdrive sweep STUDY.ini --out DIR [--threads N] [--fresh]` — every point of a grid
 * (or list) over case parameters is a case; the cases run in parallel; DIR/sweep.csv and
 * DIR/sweep.md hold one row per case (parameters, status, the study's metrics, the reason of a
 * failure); DIR/sweep.journal lets an interrupted sweep resume. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "commands.h"
#include "journal.h"
#include "result_table.h"
#include "runner.h"
#include "study.h"

/* The points: the grid's cartesian product (first parameter slowest), or the list's rows. */
static int build_points(const cd_study *s, int list, double **points, char *err, size_t errlen)
{
    long n = 1;
    if (s->n_params == 0) {
        snprintf(err, errlen, "%.400s: a sweep needs at least one [parameter NAME] section", s->path);
        return -1;
    }
    for (int i = 0; i < s->n_params; i++) {
        if (list && s->params[i].n_values != s->params[0].n_values) {
            snprintf(err, errlen, "%.400s: [sweep] mode = list needs as many values for '%s' (%d) as for '%s' (%d)", s->path,
                     s->params[i].name, s->params[i].n_values, s->params[0].name, s->params[0].n_values);
            return -1;
        }
        n = list ? s->params[0].n_values : n * s->params[i].n_values;
        if (n > 100000) {
            snprintf(err, errlen, "%.400s: more than 100000 cases", s->path);
            return -1;
        }
    }
    *points = malloc((size_t)(unsigned)n * (size_t)(unsigned)s->n_params * sizeof(double));
    if (!*points) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    for (long c = 0; c < n; c++) {
        long rest = c;
        for (int i = s->n_params - 1; i >= 0; i--) {
            int k = list ? (int)c : (int)(rest % s->params[i].n_values);
            rest /= list ? 1 : s->params[i].n_values;
            (*points)[c * s->n_params + i] = s->params[i].values[k];
        }
    }
    return (int)n;
}

typedef struct sweep_ctx {
    cd_journal *journal;
} sweep_ctx;

static void on_done(int index, const cd_job_result *r, void *ctx)
{
    cd_journal_append(((sweep_ctx *)ctx)->journal, index, r);
}

static int write_tables(const cd_study *s, const double *points, int n, const cd_job_result *res, const char *out,
                        char *err, size_t errlen)
{
    cd_table t;
    int cols = 1 + s->n_params + 1 + s->n_metrics + 1, rc;
    if (cd_table_init(&t, cols) != 0)
        return -1;
    cd_table_head(&t, 0, "case");
    for (int i = 0; i < s->n_params; i++)
        cd_table_head(&t, 1 + i, s->params[i].key);
    cd_table_head(&t, 1 + s->n_params, "status");
    for (int k = 0; k < s->n_metrics; k++)
        cd_table_head(&t, 2 + s->n_params + k, s->metrics[k]);
    cd_table_head(&t, cols - 1, "message");
    cd_table_note(&t, "cutdrive %s sweep, study %s, base case %s", cd_version(), s->path, s->case_path);
    for (int i = 0; i < s->n_fixed; i++)
        cd_table_note(&t, "fixed: %s", s->fixed[i]);
    {
        const char *fixed[CD_JOB_MAX_OVERRIDES];
        for (int i = 0; i < s->n_fixed; i++)
            fixed[i] = s->fixed[i];
        cd_table_case_provenance(&t, s->case_path, s->n_fixed, fixed);
    }
    for (int c = 0; c < n; c++) {
        int r = cd_table_add_row(&t);
        if (r < 0) {
            cd_table_free(&t);
            snprintf(err, errlen, "out of memory");
            return -1;
        }
        cd_table_set(&t, r, 0, "%d", c);
        for (int i = 0; i < s->n_params; i++)
            cd_table_set_number(&t, r, 1 + i, points[c * s->n_params + i]);
        cd_table_set(&t, r, 1 + s->n_params, "%s", res[c].done ? cd_status_str((cd_status)res[c].status) : "not run");
        for (int k = 0; k < s->n_metrics; k++)
            cd_table_set_number(&t, r, 2 + s->n_params + k, res[c].values[k]);
        cd_table_set(&t, r, cols - 1, "%s", res[c].message);
    }
    rc = cd_table_write(&t, out, "sweep", s->path, err, errlen);
    cd_table_free(&t);
    return rc;
}

int cd_cmd_sweep(int argc, char **argv)
{
    static const char *const modes[] = {"grid", "list", NULL};
    cd_study_args a = {0};
    cd_study s;
    char err[1024] = "";
    double *points = NULL;
    cd_job *jobs = NULL;
    cd_job_result *res = NULL;
    cd_journal journal = {NULL, 0};
    sweep_ctx ctx = {&journal};
    int n, list = 0, failed, restored = 0, status = 2;
    if (cd_study_args_parse(argc, argv, 1, 1, "sweep", "cutdrive sweep STUDY.ini --out DIR [--threads N] [--fresh] [--case CASE.ini]",
                            &a) != 0)
        return 2;
    if (cd_study_load(&s, a.study, 0, err, sizeof err) != 0) {
        fprintf(stderr, "cutdrive sweep: %s\n", err);
        return 2;
    }
    if (a.case_path)
        snprintf(s.case_path, sizeof s.case_path, "%s", a.case_path);
    if (cd_params_get_choice(s.p, "sweep", "mode", modes, &list, err, sizeof err) < 0 ||
        cd_params_check_unused(s.p, err, sizeof err) != 0 || (n = build_points(&s, list, &points, err, sizeof err)) < 0 ||
        cd_study_check(&s, points, err, sizeof err) != 0 || cd_make_dir(a.out, err, sizeof err) != 0)
        goto done;
    jobs = calloc((size_t)n, sizeof *jobs);
    res = calloc((size_t)n, sizeof *res);
    if (!jobs || !res) {
        snprintf(err, sizeof err, "out of memory");
        goto done;
    }
    for (int c = 0; c < n; c++)
        cd_study_job(&s, points + (size_t)c * (size_t)s.n_params, &jobs[c]);
    if (a.fresh && cd_runner_rank() == 0) { /* rank 0 owns the journal */
        char jp[4096];
        snprintf(jp, sizeof jp, "%s/sweep.journal", a.out);
        remove(jp);
    }
    /* the journal and the tables are rank 0's (under MPI the other ranks only run cases) */
    if (cd_runner_rank() == 0 && cd_journal_open(&journal, a.out, "sweep", cd_jobs_hash(jobs, n, s.metric_ptr, s.n_metrics), n,
                                                 s.n_metrics, res, &restored, err, sizeof err) != 0)
        goto done;
    cd_runner_share(res, n);
    if (restored)
        fprintf(stderr, "cutdrive sweep: resuming, %d of %d cases already done (%s/sweep.journal)\n", restored, n, a.out);
    cd_run_jobs(jobs, n, s.metric_ptr, s.n_metrics, a.threads, res, on_done, &ctx, isatty(2) && cd_runner_rank() == 0);
    cd_journal_close(&journal);
    failed = 0;
    for (int c = 0; c < n; c++)
        failed += res[c].status != 0;
    status = failed ? 1 : 0;
    if (cd_runner_rank() != 0)
        goto done;
    if (write_tables(&s, points, n, res, a.out, err, sizeof err) != 0) {
        status = 1;
        goto done;
    }
    printf("cutdrive sweep: %d cases, %d failed%s; %s/sweep.csv, %s/sweep.md\n", n, failed,
           cd_runner_size() > 1 ? " (MPI)" : "", a.out, a.out);
done:
    if (status == 2 && err[0])
        fprintf(stderr, "cutdrive sweep: %s\n", err);
    if (status == 2)
        cd_runner_abort(2); /* under mpirun: the other processes must not wait for this one */
    else if (status == 1 && err[0])
        fprintf(stderr, "cutdrive sweep: %s\n", err);
    cd_journal_close(&journal);
    free(points);
    free(jobs);
    free(res);
    cd_study_free(&s);
    return status;
}

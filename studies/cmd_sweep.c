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

typedef struct sweep_ctx {
    cd_journal *journal;
} sweep_ctx;

static void on_done(int index, const cd_job_result *r, void *ctx)
{
    cd_journal_append(((sweep_ctx *)ctx)->journal, index, r); /* a failure is kept in the journal, reported at close */
}

static int write_tables(const cd_study *s, const double *points, int n, const cd_job_result *res, const char *out, char *err,
                        size_t errlen)
{
    cd_table t;
    int cols = 1 + s->n_params + 1 + s->n_columns, rc;
    if (cd_table_init(&t, cols) != 0)
        return -1;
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
        char status[1024];
        if (r < 0) {
            cd_table_free(&t);
            snprintf(err, errlen, "out of memory");
            return -1;
        }
        cd_table_set(&t, r, 0, "%d", c);
        for (int i = 0; i < s->n_params; i++)
            cd_table_set_number(&t, r, 1 + i, points[c * s->n_params + i]);
        cd_job_status_cell(&res[c], status, sizeof status);
        cd_table_set(&t, r, 1 + s->n_params, "%s", status);
        /* a failed run's figures are those of a run cut short (a trip, a budget): blank, never
         * a number a reader could take for the case's */
        for (int k = 0; k < s->n_columns; k++)
            cd_table_set_number(&t, r, 2 + s->n_params + k, cd_job_row_status(&res[c]) == CD_ROW_FAILED ? NAN : res[c].values[k]);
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
    char err[1024] = "", note[512] = "";
    double *points = NULL;
    cd_job *jobs = NULL;
    cd_job_result *res = NULL;
    cd_journal journal;
    cd_journal_report jrep;
    sweep_ctx ctx = {&journal};
    unsigned long long inputs = 0;
    int n, list = 0, counts[4] = {0}, status = 2, rank0 = cd_runner_rank() == 0;
    memset(&journal, 0, sizeof journal);
    if (cd_study_args_parse(argc, argv, "sweep", 0, &a, &status) != 0)
        return status;
    if (cd_study_load(&s, a.study, 0, err, sizeof err) != 0) {
        fprintf(stderr, "cutdrive sweep: %s\n", err);
        return 2;
    }
    if (a.case_path)
        snprintf(s.case_path, sizeof s.case_path, "%s", a.case_path);
    if (cd_params_get_choice(s.p, "sweep", "mode", modes, &list, err, sizeof err) < 0 ||
        cd_params_check_unused(s.p, err, sizeof err) != 0 || (n = cd_study_points(&s, list, &points, err, sizeof err)) < 0 ||
        cd_study_resolve_rule(&s, a.replicates, err, sizeof err) != 0 || cd_study_check(&s, 0, &inputs, err, sizeof err) != 0)
        goto done;
    jobs = calloc((size_t)n, sizeof *jobs);
    res = calloc((size_t)n, sizeof *res);
    if (!jobs || !res) {
        snprintf(err, sizeof err, "out of memory");
        goto done;
    }
    for (int c = 0; c < n; c++)
        if (cd_study_job(&s, points + (size_t)c * (size_t)s.n_params, &jobs[c]) != 0) {
            snprintf(err, sizeof err, "%.400s: case %d: an override does not fit", s.path, c);
            goto done;
        }
    /* the output folder and the journal are rank 0's (under MPI the other ranks only run
     * cases); an output that cannot be written is a failed run (1), found before any case runs */
    status = 1;
    if (rank0 && (cd_make_dir(a.out, err, sizeof err) != 0 ||
                  cd_journal_open(&journal, a.out, "sweep", cd_jobs_hash(jobs, n, s.column_ptr, s.n_columns, inputs), n,
                                  s.n_columns, a.fresh, res, &jrep, err, sizeof err) != 0)) {
        cd_runner_abort(1);
        goto done;
    }
    status = 2;
    cd_runner_share(res, n);
    if (rank0) {
        cd_journal_report_line(&jrep, note, sizeof note);
        if (jrep.stale)
            fprintf(stderr, "cutdrive sweep: %s/sweep.journal holds results of other inputs (case, data files, study or program "
                            "version changed): set aside as sweep.journal.old, starting over\n", a.out);
        if (note[0])
            fprintf(stderr, "cutdrive sweep: %s\n", note);
        if (jrep.restored)
            fprintf(stderr, "cutdrive sweep: resuming, %d of %d cases already done (%s/sweep.journal)\n", jrep.restored, n, a.out);
    }
    cd_run_jobs(jobs, n, s.column_ptr, s.n_columns, a.threads, res, on_done, &ctx, isatty(2) && rank0);
    if (cd_runner_rank() != 0) {
        status = 0;
        goto done;
    }
    for (int c = 0; c < n; c++)
        counts[cd_job_row_status(&res[c])]++;
    status = counts[CD_ROW_OK] == n ? 0 : 3;
    if (cd_journal_close(&journal, err, sizeof err) != 0) {
        fprintf(stderr, "cutdrive sweep: %s\n", err);
        status = 1;
    }
    if (write_tables(&s, points, n, res, a.out, err, sizeof err) != 0) {
        status = 1; /* the message is printed once, below */
        goto done;
    }
    printf("cutdrive sweep: %d cases: %d ok, %d warning, %d failed%s; %s/sweep.csv, %s/sweep.md\n", n, counts[CD_ROW_OK],
           counts[CD_ROW_WARNING], counts[CD_ROW_FAILED], cd_runner_size() > 1 ? " (MPI)" : "", a.out, a.out);
    err[0] = '\0';
done:
    if (status == 2 && err[0])
        fprintf(stderr, "cutdrive sweep: %s\n", err);
    if (status == 2)
        cd_runner_abort(2); /* under mpirun: the other processes must not wait for this one */
    else if (status == 1 && err[0])
        fprintf(stderr, "cutdrive sweep: %s\n", err);
    cd_journal_close(&journal, err, sizeof err);
    free(points);
    free(jobs);
    free(res);
    cd_study_free(&s);
    return status;
}

/* cmd_sweep: `cutdrive sweep STUDY.ini --out DIR [--threads N] [--fresh] [--shard I/N]` — every
 * point of a grid (or list) over case parameters is a case; the cases run in parallel; DIR/sweep.csv
 * and DIR/sweep.md hold one row per case (parameters, status, the study's metrics, the reason of a
 * failure); DIR/sweep.journal lets an interrupted sweep resume. With --shard, only the shard's
 * cases run (shard.h): its table and journal are the shard's, for `cutdrive merge`. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "commands.h"
#include "journal.h"
#include "result_table.h"
#include "runner.h"
#include "shard.h"
#include "sweep_plan.h"

typedef struct sweep_ctx {
    cd_journal *journal;
    const cd_shard *shard; /* the run's job j is the study's case cd_shard_case(shard, j) */
} sweep_ctx;

static void on_done(int index, const cd_job_result *r, void *ctx)
{
    sweep_ctx *x = ctx;
    cd_journal_append(x->journal, cd_shard_case(x->shard, index), r); /* a failure is kept in the journal, reported at close */
}

/* Runs the shard's cases not yet done in res[] (indexed by case). A shard's cases are run from
 * arrays of their own, so that the threads and the MPI ranks deal out its cases evenly: dealt
 * from the whole study's, every rank's share of one shard could fall on one rank. */
static int run_cases(const cd_sweep_plan *p, const cd_shard *shard, int threads, cd_job_result *res, sweep_ctx *ctx)
{
    int m = cd_shard_size(shard, p->n);
    cd_job *jobs;
    cd_job_result *mine;
    if (shard->count == 0) {
        cd_run_jobs(p->jobs, p->n, p->s.column_ptr, p->s.n_columns, threads, res, on_done, ctx, isatty(2) && cd_runner_rank() == 0);
        return 0;
    }
    jobs = calloc((size_t)(m > 0 ? m : 1), sizeof *jobs);
    mine = calloc((size_t)(m > 0 ? m : 1), sizeof *mine);
    if (!jobs || !mine) {
        free(jobs), free(mine);
        return -1;
    }
    for (int j = 0; j < m; j++) {
        jobs[j] = p->jobs[cd_shard_case(shard, j)];
        mine[j] = res[cd_shard_case(shard, j)];
    }
    cd_run_jobs(jobs, m, p->s.column_ptr, p->s.n_columns, threads, mine, on_done, ctx, isatty(2) && cd_runner_rank() == 0);
    for (int j = 0; j < m; j++)
        res[cd_shard_case(shard, j)] = mine[j];
    free(jobs), free(mine);
    return 0;
}

/* The journal's tag of a shard (NULL without one): which shard of which study it holds. */
static int shard_tag(const cd_sweep_plan *p, const cd_shard *shard, char *tag, size_t len, char *err, size_t errlen)
{
    cd_shard_info info;
    if (shard->count == 0)
        return 0;
    memset(&info, 0, sizeof info);
    info.shard = *shard;
    info.inputs = p->inputs;
    snprintf(info.study, sizeof info.study, "%s", p->s.path);
    snprintf(info.case_path, sizeof info.case_path, "%s", p->s.case_path);
    if (cd_shard_tag_write(&info, tag, len) != 0) {
        snprintf(err, errlen, "%.400s: a shard's journal records the study's and base case's paths on one line: they may not hold a "
                              "tab or a line break", p->s.path);
        return -1;
    }
    return 0;
}

int cd_cmd_sweep(int argc, char **argv)
{
    cd_study_args a = {0};
    cd_sweep_plan plan;
    cd_shard shard = {0, 0};
    char err[1024] = "", note[512] = "", tag[CD_JOURNAL_MAX_TAG] = "", why[256];
    cd_job_result *res = NULL;
    cd_journal journal;
    cd_journal_report jrep;
    sweep_ctx ctx = {&journal, &shard};
    int n, m, counts[4] = {0}, status = 2, rank0 = cd_runner_rank() == 0;
    memset(&journal, 0, sizeof journal);
    memset(&plan, 0, sizeof plan);
    if (cd_study_args_parse(argc, argv, "sweep", 0, &a, &status) != 0)
        return status;
    if (a.shard && cd_shard_parse(a.shard, &shard, why, sizeof why) != 0) {
        fprintf(stderr, "cutdrive sweep: --shard %s\n", why);
        return 2;
    }
    if (cd_sweep_plan_load(&plan, a.study, a.case_path, a.replicates, a.threads, err, sizeof err) != 0 ||
        shard_tag(&plan, &shard, tag, sizeof tag, err, sizeof err) != 0)
        goto done;
    n = plan.n;
    m = cd_shard_size(&shard, n);
    res = calloc((size_t)n, sizeof *res);
    if (!res) {
        snprintf(err, sizeof err, "out of memory");
        goto done;
    }
    if (rank0 && n > 0)
        cd_print_job_notes("sweep", &plan.jobs[0]); /* keys the study or its case give by former names */
    /* the output folder and the journal are rank 0's (under MPI the other ranks only run
     * cases); an output that cannot be written is a failed run (1), found before any case runs */
    status = 1;
    if (rank0 && (cd_make_dir(a.out, err, sizeof err) != 0 ||
                  cd_journal_open(&journal, a.out, "sweep", plan.hash, shard.count ? tag : NULL, n, plan.s.n_columns, a.fresh, res,
                                  &jrep, err, sizeof err) != 0)) {
        cd_runner_abort(1);
        goto done;
    }
    status = 2;
    cd_runner_share(res, n);
    if (rank0) {
        cd_journal_report_line(&jrep, note, sizeof note);
        if (jrep.stale)
            fprintf(stderr, "cutdrive sweep: %s/sweep.journal holds results of other inputs (case, data files, study, program "
                            "version or shard changed): set aside as sweep.journal.old, starting over\n", a.out);
        if (note[0])
            fprintf(stderr, "cutdrive sweep: %s\n", note);
        if (jrep.restored)
            fprintf(stderr, "cutdrive sweep: resuming, %d of %d cases already done (%s/sweep.journal)\n", jrep.restored, m, a.out);
    }
    if (run_cases(&plan, &shard, a.threads, res, &ctx) != 0) {
        snprintf(err, sizeof err, "out of memory");
        goto done;
    }
    if (cd_runner_rank() != 0) {
        status = 0;
        goto done;
    }
    for (int c = 0; c < n; c++)
        if (cd_shard_has(&shard, c))
            counts[cd_job_row_status(&res[c])]++;
    status = counts[CD_ROW_OK] == m ? 0 : 3;
    if (cd_journal_close(&journal, err, sizeof err) != 0) {
        fprintf(stderr, "cutdrive sweep: %s\n", err);
        status = 1;
    }
    if (cd_sweep_write_tables(&plan, &shard, res, a.out, err, sizeof err) != 0) {
        status = 1; /* the message is printed once, below */
        goto done;
    }
    if (shard.count)
        snprintf(note, sizeof note, "shard %d/%d, %d of %d cases", shard.index, shard.count, m, n);
    else
        snprintf(note, sizeof note, "%d cases", n);
    printf("cutdrive sweep: %s: %d ok, %d warning, %d failed%s; %s/sweep.csv, %s/sweep.md\n", note, counts[CD_ROW_OK],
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
    free(res);
    cd_sweep_plan_free(&plan);
    return status;
}

/* runner: parallel case evaluation (see runner.h). */
#include "wall_clock.h"
#include "runner.h"
#include "replicate_runner.h"

#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#ifdef CUTDRIVE_HAVE_MPI
#include <mpi.h>
#endif

static double now_s(void) { return cd_wall_clock_s(); }

/* A job of more than one run: its replicates and their statistics. */
static void run_replicated(const cd_job *job, const char *const *over, const cd_replicate_rule *rule, const char *const *keys,
                           int n_threads, cd_job_result *r)
{
    cd_summary *runs = malloc((size_t)cd_replicate_rule_max(rule) * sizeof *runs);
    cd_replicates *rs = malloc(sizeof *rs);
    char err[512];
    if (!runs || !rs) {
        r->status = CD_ERR_MEMORY;
        snprintf(r->message, sizeof r->message, "out of memory");
    } else if (cd_run_replicates(job->case_path, job->n_overrides, over, rule, n_threads, runs, rs, err, sizeof err) != 0) {
        r->status = CD_ERR_INPUT;
        snprintf(r->message, sizeof r->message, "%s", err);
    } else {
        r->status = rs->status;
        snprintf(r->message, sizeof r->message, "%.*s", (int)sizeof r->message - 1, rs->message);
        snprintf(r->warning, sizeof r->warning, "%.*s", (int)sizeof r->warning - 1, rs->warning);
        for (int k = 0; k < r->n_values; k++)
            if (cd_replicates_get(rs, keys[k], &r->values[k]) != 0)
                r->values[k] = NAN;
    }
    free(runs);
    free(rs);
}

void cd_run_job(const cd_job *job, const char *const *keys, int n_keys, cd_job_result *r)
{
    cd_run_job_threads(job, keys, n_keys, 1, r);
}

void cd_run_job_threads(const cd_job *job, const char *const *keys, int n_keys, int n_threads, cd_job_result *r)
{
    const char *over[CD_JOB_MAX_OVERRIDES];
    char err[512];
    cd_case *c;
    cd_summary s;
    cd_replicate_rule rule = job->rule;
    double t0 = now_s(), cpu0 = cd_thread_cpu_s();
    memset(r, 0, sizeof *r);
    r->n_values = n_keys < CD_JOB_MAX_VALUES ? n_keys : CD_JOB_MAX_VALUES;
    for (int k = 0; k < r->n_values; k++)
        r->values[k] = NAN;
    for (int i = 0; i < job->n_overrides; i++)
        over[i] = job->overrides[i];
    c = cd_case_load(job->case_path, job->n_overrides, over, err, sizeof err);
    r->done = 1;
    if (!c) {
        r->status = CD_ERR_INPUT;
        snprintf(r->message, sizeof r->message, "%s", err);
        r->wall_s = now_s() - t0;
        r->cpu_s = cd_thread_cpu_s() - cpu0;
        return;
    }
    if (rule.replicates == 0)
        cd_case_replicate_rule(c, &rule);
    if (cd_replicate_rule_max(&rule) > 1) {
        cd_case_destroy(c); /* each replicate loads its own */
        run_replicated(job, over, &rule, keys, n_threads, r);
        r->wall_s = now_s() - t0;
        r->cpu_s = cd_thread_cpu_s() - cpu0;
        return;
    }
    r->status = cd_case_run(c, NULL, &s, err, sizeof err);
    if (r->status != CD_OK)
        snprintf(r->message, sizeof r->message, "%s", err);
    snprintf(r->warning, sizeof r->warning, "%s", s.warning);
    for (int k = 0; k < r->n_values; k++)
        if (cd_summary_get(&s, keys[k], &r->values[k]) != 0)
            r->values[k] = NAN;
    cd_case_destroy(c);
    r->wall_s = now_s() - t0;
    r->cpu_s = cd_thread_cpu_s() - cpu0;
}

const char *cd_row_status_str(cd_row_status s)
{
    switch (s) {
    case CD_ROW_OK: return "ok";
    case CD_ROW_WARNING: return "warning";
    case CD_ROW_INFEASIBLE: return "infeasible";
    case CD_ROW_FAILED: return "failed";
    }
    return "failed";
}

cd_row_status cd_job_row_status(const cd_job_result *r)
{
    if (!r->done || r->status != CD_OK)
        return CD_ROW_FAILED;
    return r->warning[0] ? CD_ROW_WARNING : CD_ROW_OK;
}

void cd_row_status_cell(cd_row_status s, const char *detail, char *buf, size_t len)
{
    if (s == CD_ROW_OK || !detail || !detail[0])
        snprintf(buf, len, "%s", cd_row_status_str(s));
    else
        snprintf(buf, len, "%s: %s", cd_row_status_str(s), detail);
}

void cd_job_status_cell(const cd_job_result *r, char *buf, size_t len)
{
    cd_row_status s = cd_job_row_status(r);
    char detail[700];
    if (!r->done)
        snprintf(detail, sizeof detail, "not run");
    else if (s == CD_ROW_FAILED)
        snprintf(detail, sizeof detail, "%s%s%s", cd_status_str((cd_status)r->status), r->message[0] ? ", " : "", r->message);
    else
        snprintf(detail, sizeof detail, "%s", r->warning);
    cd_row_status_cell(s, detail, buf, len);
}

int cd_runner_rank(void)
{
#ifdef CUTDRIVE_HAVE_MPI
    int on = 0, rank = 0;
    MPI_Initialized(&on);
    if (on)
        MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    return rank;
#else
    return 0;
#endif
}

int cd_runner_size(void)
{
#ifdef CUTDRIVE_HAVE_MPI
    int on = 0, size = 1;
    MPI_Initialized(&on);
    if (on)
        MPI_Comm_size(MPI_COMM_WORLD, &size);
    return size;
#else
    return 1;
#endif
}

void cd_runner_abort(int code)
{
#ifdef CUTDRIVE_HAVE_MPI
    if (cd_runner_size() > 1)
        MPI_Abort(MPI_COMM_WORLD, code);
#else
    (void)code;
#endif
}

void cd_runner_share(cd_job_result *results, int n)
{
#ifdef CUTDRIVE_HAVE_MPI
    if (cd_runner_size() > 1)
        MPI_Bcast(results, (int)((size_t)n * sizeof *results), MPI_BYTE, 0, MPI_COMM_WORLD);
#else
    (void)results, (void)n;
#endif
}

int cd_runner_share_int(int v)
{
#ifdef CUTDRIVE_HAVE_MPI
    if (cd_runner_size() > 1)
        MPI_Bcast(&v, 1, MPI_INT, 0, MPI_COMM_WORLD);
#endif
    return v;
}

void cd_run_tasks(int n, int n_threads, cd_task_fn task, void *ctx, void *results, size_t result_size, const char *progress)
{
    int rank = cd_runner_rank(), size = cd_runner_size(), mine = 0, done = 0;
    double t0 = now_s();
    char *out = results;
    if (n_threads <= 0)
        n_threads = omp_get_max_threads();
    for (int i = rank; i < n; i += size)
        mine++;
    /* no rounds, unlike cd_run_jobs: nothing is reported as it finishes, and a task (a whole
     * optimiser start) is long enough that one exchange at the end costs nothing */
#pragma omp parallel for schedule(dynamic, 1) num_threads(n_threads)
    for (int i = 0; i < n; i++) {
        if (i % size != rank)
            continue;
        task(i, out + (size_t)i * result_size, ctx);
#pragma omp critical(cd_runner_task_progress)
        if (progress && rank == 0) {
            done++;
            fprintf(stderr, "\r  %d / %d %s, %.0f s   %s", done, mine, progress, now_s() - t0, done == mine ? "\n" : "");
            fflush(stderr);
        }
    }
#ifdef CUTDRIVE_HAVE_MPI
    for (int i = 0; size > 1 && i < n; i++)
        MPI_Bcast(out + (size_t)i * result_size, (int)result_size, MPI_BYTE, i % size, MPI_COMM_WORLD);
#endif
}

/* Across MPI ranks, in rounds of size x n_threads jobs: each rank runs its jobs of the round
 * (i % size == rank) on its threads, then every result of the round travels from its owner to
 * every rank and rank 0 reports it, so the journal grows round by round as in one process. */
static int run_distributed(const cd_job *jobs, int n_jobs, const char *const *keys, int n_keys, int n_threads,
                           cd_job_result *results, cd_job_done_fn on_done, void *ctx)
{
#ifdef CUTDRIVE_HAVE_MPI
    int rank = cd_runner_rank(), size = cd_runner_size(), failed = 0, round = size * n_threads;
    char *was_done = calloc((size_t)n_jobs, 1);
    if (!was_done)
        return n_jobs;
    for (int i = 0; i < n_jobs; i++)
        was_done[i] = (char)results[i].done;
    for (int first = 0; first < n_jobs; first += round) {
        int last = first + round < n_jobs ? first + round : n_jobs;
#pragma omp parallel for schedule(dynamic, 1) num_threads(n_threads)
        for (int i = first; i < last; i++)
            if (!was_done[i] && i % size == rank)
                cd_run_job(&jobs[i], keys, n_keys, &results[i]);
        for (int i = first; i < last; i++) {
            if (was_done[i])
                continue;
            MPI_Bcast(&results[i], (int)sizeof results[i], MPI_BYTE, i % size, MPI_COMM_WORLD);
            failed += results[i].status != CD_OK;
            if (rank == 0 && on_done)
                on_done(i, &results[i], ctx);
        }
    }
    free(was_done);
    return failed;
#else
    (void)jobs, (void)n_jobs, (void)keys, (void)n_keys, (void)n_threads, (void)results, (void)on_done, (void)ctx;
    return 0;
#endif
}

int cd_run_jobs(const cd_job *jobs, int n_jobs, const char *const *keys, int n_keys, int n_threads,
                cd_job_result *results, cd_job_done_fn on_done, void *ctx, int progress)
{
    int failed = 0, finished = 0, todo = 0, replicated = 0, outer, inner;
    double t0 = now_s();
    for (int i = 0; i < n_jobs; i++) {
        todo += !results[i].done;
        replicated |= cd_replicate_rule_max(&jobs[i].rule) > 1;
    }
    if (n_threads <= 0)
        n_threads = omp_get_max_threads();
    if (cd_runner_size() > 1)
        return run_distributed(jobs, n_jobs, keys, n_keys, n_threads, results, on_done, ctx);
    /* the threads go to the jobs, or to the replicates of each job when the jobs are too few
     * to keep them busy; either way every result is the same */
    inner = replicated && todo < n_threads ? n_threads : 1;
    outer = inner > 1 ? 1 : n_threads;
#pragma omp parallel for schedule(dynamic, 1) num_threads(outer) reduction(+ : failed)
    for (int i = 0; i < n_jobs; i++) {
        if (results[i].done)
            continue;
        cd_run_job_threads(&jobs[i], keys, n_keys, inner, &results[i]);
        failed += results[i].status != CD_OK;
#pragma omp critical(cd_runner_report)
        {
            finished++;
            if (on_done)
                on_done(i, &results[i], ctx);
            if (progress) {
                double el = now_s() - t0;
                fprintf(stderr, "\r  %d / %d cases, %.0f s elapsed, ~%.0f s left   ", finished, todo, el,
                        el / finished * (todo - finished));
                if (finished == todo)
                    fprintf(stderr, "\n");
                fflush(stderr);
            }
        }
    }
    return failed;
}

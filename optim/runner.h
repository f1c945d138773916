/* runner: evaluates many cases (or other tasks: cd_run_tasks) in parallel on one machine (OpenMP),
 * optionally spread over MPI processes (built with -DCUTDRIVE_MPI=ON: the CUTDRIVE_HAVE_MPI parts
 * of runner.c). Every job
 * loads its own case (its own parameter set, solver, workspace and random stream, keyed by the case's seed), so a job's result is the same whatever
 * the thread count or the order in which jobs finish. A failed job is recorded with its status
 * and reason and does not stop the others.
 */
#ifndef CUTDRIVE_RUNNER_H
#define CUTDRIVE_RUNNER_H

#include <stddef.h>

#include "cutdrive.h"

#define CD_JOB_MAX_OVERRIDES 16
#define CD_JOB_MAX_VALUES 128 /* a replicated figure is 8 columns (CD_STATISTICS) */

typedef struct cd_job {
    const char *case_path;                    /* borrowed */
    int n_overrides;
    char overrides[CD_JOB_MAX_OVERRIDES][160]; /* "section.key=value" */
    /* how often to run it (cutdrive.h, replicates); replicates = 0: the case's own [uncertainty]
     * rule. With more than one run the values are of cd_replicates_get (replicate_runner.h). */
    cd_replicate_rule rule;
} cd_job;

/* What a job reports: its status and reason, and the requested summary figures. */
typedef struct cd_job_result {
    int done;        /* 1 once evaluated (or read back from a journal) */
    int status;      /* cd_status */
    char message[512];
    char warning[256]; /* the run's check that fired (cd_summary.warning), "" when none */
    int n_values;
    double values[CD_JOB_MAX_VALUES]; /* the figures of `keys`, NaN where absent */
    double wall_s;
    double cpu_s; /* CPU time of the thread that ran it (replicates on other threads not counted) */
} cd_job_result;

/* The status of a table row. Any run status but CD_OK is FAILED, whatever it is (the solver,
 * a budget, a drive tripped by its inverter, a status added later): never "ok". A run that
 * finished but whose checks fired (energy balance, stall) is WARNING. INFEASIBLE is an
 * optimiser's verdict on rows that ran ok but break a limit. */
typedef enum cd_row_status { CD_ROW_OK, CD_ROW_WARNING, CD_ROW_INFEASIBLE, CD_ROW_FAILED } cd_row_status;

const char *cd_row_status_str(cd_row_status s); /* "ok", "warning", "infeasible", "failed" */
cd_row_status cd_job_row_status(const cd_job_result *r);
/* A row cell: "ok", "failed: REASON" (cd_status_str and the message), "warning: CHECK" or
 * "infeasible: LIMITS" (detail given by the caller). */
void cd_row_status_cell(cd_row_status s, const char *detail, char *buf, size_t len);
/* The row of one job as a cell (not run, ok, failed with its reason, warning with its check). */
void cd_job_status_cell(const cd_job_result *r, char *buf, size_t len);

/* Called after each job, in completion order, one at a time (for streaming output). */
typedef void (*cd_job_done_fn)(int index, const cd_job_result *r, void *ctx);

/* Runs one job: load, run, pick the figures of keys[n_keys]; a replicated job runs its
 * replicates on one thread. */
void cd_run_job(const cd_job *job, const char *const *keys, int n_keys, cd_job_result *r);
/* The same, a replicated job's replicates on n_threads threads. */
void cd_run_job_threads(const cd_job *job, const char *const *keys, int n_keys, int n_threads, cd_job_result *r);
/* Runs the jobs not yet done (results[i].done == 0) on n_threads threads (0: OpenMP's default):
 * the jobs in parallel, or, when there are fewer jobs than threads and they are replicated, one
 * job after the other with its replicates in parallel. progress: print a progress line to
 * stderr (callers pass isatty(2)). Returns the number of failed jobs. */
int cd_run_jobs(const cd_job *jobs, int n_jobs, const char *const *keys, int n_keys, int n_threads,
                cd_job_result *results, cd_job_done_fn on_done, void *ctx, int progress);

/* MPI (built with -DCUTDRIVE_MPI=ON and run under mpirun): this process's rank and the number
 * of processes (0 and 1 otherwise). cd_run_jobs then gives job i to rank i % size (OpenMP threads
 * inside each), in rounds of size x threads jobs; after each round every result reaches every
 * rank and on_done runs on rank 0 only. */
int cd_runner_rank(void);
int cd_runner_size(void);
/* Under MPI with several processes: ends every process with this exit code (a process that
 * stops alone would leave the others waiting for it for ever). Otherwise returns. */
void cd_runner_abort(int code);
/* Copies rank 0's results to every rank (a resumed journal is read on rank 0). */
void cd_runner_share(cd_job_result *results, int n);
/* Rank 0's v, on every rank (what only rank 0 found out, e.g. that its output cannot be written). */
int cd_runner_share_int(int v);

/* Tasks of any kind (an optimiser's starts): task(i, result, ctx) computes task i into result,
 * result_size bytes of plain data (no pointers: it travels between processes as bytes). */
typedef void (*cd_task_fn)(int i, void *result, void *ctx);
/* Runs tasks 0..n-1 into results (n x result_size bytes) on n_threads threads each (0: OpenMP's
 * default) and, under MPI, task i on rank i % size; then every rank holds every result. A
 * task's result must not depend on where it ran. progress: the tasks' name for a progress line
 * on stderr ("optimiser starts"; rank 0 counts its own), or NULL for none. */
void cd_run_tasks(int n, int n_threads, cd_task_fn task, void *ctx, void *results, size_t result_size, const char *progress);

#endif

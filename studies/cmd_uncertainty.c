/* cmd_uncertainty: `cutdrive uncertainty STUDY.ini --out DIR [--threads N] [--case CASE.ini]` —
 * the study's figures under uncertain inputs: every input a distribution ([uncertain NAME]), the
 * runs a deterministic design over them (Sobol' points or a Latin hypercube, [sampling]), and with
 * sensitivity = on the Saltelli design, whose runs give each figure's Sobol' indices to each
 * input. The runs go through the case runner (runner.h: any thread count, MPI processes under
 * mpirun, the same tables); DIR/samples.csv/.md and DIR/uncertainty.csv/.md hold them
 * (uncertainty_tables.c). The study file: uncertainty_plan.h, docs/studies.md. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "commands.h"
#include "result_table.h"
#include "runner.h"
#include "uncertainty_plan.h"

/* The output folder, made and writable before anything runs: 0, or -1 with a message. */
static int output_folder(const char *dir, char *err, size_t errlen)
{
    if (cd_make_dir(dir, err, errlen) != 0)
        return -1;
    if (access(dir, W_OK) != 0) {
        snprintf(err, errlen, "%s: the output folder cannot be written", dir);
        return -1;
    }
    return 0;
}

int cd_cmd_uncertainty(int argc, char **argv)
{
    cd_study_args a;
    cd_uq_plan plan;
    cd_job_result *res = NULL;
    char err[1024] = "";
    int status = 2, counts[4] = {0}, rank0 = cd_runner_rank() == 0;
    memset(&plan, 0, sizeof plan);
    if (cd_study_args_parse(argc, argv, "uncertainty", 0, &a, &status) != 0)
        return status;
    if (cd_uq_plan_load(&plan, a.study, a.case_path, err, sizeof err) != 0)
        goto done;
    if (!(res = calloc((size_t)plan.n_runs, sizeof *res))) {
        snprintf(err, sizeof err, "out of memory");
        goto done;
    }
    if (rank0)
        cd_print_job_notes("uncertainty", &plan.jobs[0]); /* keys the study or its case give by former names */
    /* an output that cannot be written is a failed run (1), found before any case runs; under MPI
     * the folder and the tables are rank 0's, and every rank hears of its failure */
    if (cd_runner_share_int(rank0 && output_folder(a.out, err, sizeof err) != 0 ? 1 : 0) != 0) {
        status = 1;
        goto done;
    }
    cd_run_jobs(plan.jobs, plan.n_runs, plan.s.metric_ptr, plan.s.n_metrics, a.threads, res, NULL, NULL, isatty(2) && rank0);
    if (!rank0) {
        status = 0;
        goto done;
    }
    for (int r = 0; r < plan.n_runs; r++)
        counts[cd_job_row_status(&res[r])]++;
    if (cd_uq_write_tables(&plan, res, a.out, err, sizeof err) != 0) {
        status = 1;
        goto done;
    }
    status = counts[CD_ROW_OK] == plan.n_runs ? 0 : 3;
    printf("cutdrive uncertainty: %d runs (%s design, %d samples, %d inputs%s): %d ok, %d warning, %d failed%s; %s/samples.csv, "
           "%s/uncertainty.csv\n", plan.n_runs, plan.design == CD_UQ_SOBOL ? "Sobol'" : "Latin hypercube", plan.samples,
           plan.n_inputs, plan.sensitivity ? ", Saltelli for the Sobol' indices" : "", counts[CD_ROW_OK], counts[CD_ROW_WARNING],
           counts[CD_ROW_FAILED], cd_runner_size() > 1 ? " (MPI)" : "", a.out, a.out);
    err[0] = '\0';
done:
    if (err[0])
        fprintf(stderr, "cutdrive uncertainty: %s\n", err);
    if (status == 2)
        cd_runner_abort(2); /* under mpirun: the other processes must not wait for this one */
    free(res);
    cd_uq_plan_free(&plan);
    return status;
}

/* uncertainty_plan: what the study file of `cutdrive uncertainty` makes — its uncertain inputs,
 * the design that samples them and every run's job — checked against the base case before any
 * run (cmd_uncertainty.c runs it, uncertainty_tables.c writes its tables).
 *
 *   [study]                      case, set, metrics as for a sweep (study.h); no [parameter]
 *   [uncertain NAME]             one per uncertain input, in file order (1..8)
 *   key = rock.rc_MPa            any numeric key --set takes
 *   distribution = lognormal     normal | lognormal | uniform | triangular (sampling.h)
 *   mean = 55                    normal, lognormal: mean and sd, or cv = sd / |mean| for sd
 *   cv = 0.2
 *   min = 0.4                    uniform: min, max; triangular: min, mode, max
 *   max = 0.7
 *   [sampling]
 *   samples = 64                 N (2..65536): the design's samples
 *   design = sobol               sobol (N Sobol' points from the power of two >= N) | lhs (a Latin
 *                                hypercube from seed)
 *   sensitivity = on             off: N runs; on: the Saltelli design, N (k + 2) runs, and the
 *                                Sobol' indices of every figure to every input
 *   seed = 1                     the Latin hypercube's and the bootstrap's
 *   bootstrap = 1000             the bootstrap's replicates for the indices' intervals
 * Every key, check and table column: docs/studies.md, "uncertainty".
 */
#ifndef CUTDRIVE_UNCERTAINTY_PLAN_H
#define CUTDRIVE_UNCERTAINTY_PLAN_H

#include <stddef.h>
#include <stdint.h>

#include "runner.h"
#include "sampling.h"
#include "study.h"

#define CD_UQ_MAX_INPUTS 8      /* with [study] set's 6 overrides, a job's 16 */
#define CD_UQ_MAX_NAME 40       /* NAME heads the columns S1_NAME ... ST_NAME_hi (64 characters) */
#define CD_UQ_MAX_RUNS 100000   /* as a sweep's cases */
#define CD_UQ_DIGITS 9          /* the inputs' values are rounded to this many significant digits */

typedef struct cd_uq_input {
    char name[CD_UQ_MAX_NAME + 1]; /* NAME of [uncertain NAME] */
    char key[CD_STUDY_MAX_KEY];    /* as --set reads it */
    cd_dist dist;
    char text[256];                /* "lognormal: mean 55, cv 0.2 (sd 11)" */
} cd_uq_input;

typedef enum cd_uq_design { CD_UQ_SOBOL, CD_UQ_LHS } cd_uq_design;

typedef struct cd_uq_plan {
    cd_study s;
    int n_inputs;
    cd_uq_input inputs[CD_UQ_MAX_INPUTS];
    int samples;        /* N */
    cd_uq_design design;
    int sensitivity;    /* 1: the Saltelli design (sensitivity.h's run order) */
    int seed, bootstrap;
    int n_runs;         /* N, or N (k + 2) */
    double *x;          /* n_runs x n_inputs, the values each run sets (owned) */
    cd_job *jobs;       /* n_runs (owned) */
} cd_uq_plan;

/* Loads the study at path (case_path, when not NULL, replaces its [study] case), makes the
 * design and every run's job, and checks them against the base case: it loads with the study's
 * settings, the metrics are its summary keys, and it accepts each input at its distribution's
 * mean and at the smallest and largest value the design gives it. 0, or -1 with a message
 * naming the study's file, line and key; either way cd_uq_plan_free frees it. */
int cd_uq_plan_load(cd_uq_plan *p, const char *path, const char *case_path, char *err, size_t errlen);
void cd_uq_plan_free(cd_uq_plan *p);

/* The index of the first Sobol' point a design of samples points takes (the power of two at or
 * above it): points first .. first + samples - 1. */
uint32_t cd_uq_sobol_first(int samples);
/* Run r's matrix as the samples table names it: "A", "B" or "AB(NAME)" (A with NAME's column
 * from B); *sample its sample (0-based). */
void cd_uq_run_matrix(const cd_uq_plan *p, int r, int *sample, char *buf, size_t len);
/* Whether run r belongs to the sample the statistics describe: every run without sensitivity,
 * the runs of A and B with it (A_B^(i) mixes two samples' inputs). */
int cd_uq_run_described(const cd_uq_plan *p, int r);

/* DIR/samples.csv and .md (a row per run) and DIR/uncertainty.csv and .md (a row per figure)
 * from results[n_runs]. 0, or -1 with a message. */
int cd_uq_write_tables(const cd_uq_plan *p, const cd_job_result *results, const char *dir, char *err, size_t errlen);

#endif

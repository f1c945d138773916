/* study: the study files of `cutdrive sweep`, `cutdrive optimise` and `cutdrive uncertainty` (INI,
 * read by params.h; the uncertainty study's own sections: uncertainty_plan.h).
 *
 *   [study]
 *   case = ../data/r130/cutting.ini   ; the base case, relative to the study file
 *   metrics = key, key, ...            ; summary keys for the tables
 *   set = section.key=value; ...       ; fixed overrides of the base case (optional)
 *   [parameter NAME]                   ; one per varied parameter, in file order
 *   key = inverter.f_ref_Hz               ; any key --set takes
 *   values = 25, 30, 35                ; sweep: a list ...
 *   range = 10, 50, 9                  ; ... or start, stop, count
 *   min = 10                           ; optimise: bounds
 *   max = 100
 *   scale = linear | log               ; log: ranges and the optimiser work in log10
 *   [uncertainty]                      ; optional: every point over replicates (cutdrive.h),
 *   replicates = 20                    ; as a case's [uncertainty] takes it
 * The lists are text.h's: every item a plain number (no unit, hex or NaN), none left empty.
 * Every parameter is checked against the base case when the study loads: an unknown key, a value
 * the case refuses, reversed bounds or a key that `set` also sets are errors naming the study
 * file's line. The keys, defaults and checks of every section: docs/studies.md.
 */
#ifndef CUTDRIVE_STUDY_H
#define CUTDRIVE_STUDY_H

#include <stddef.h>

#include "cutdrive.h"
#include "params.h"
#include "runner.h"

#define CD_STUDY_MAX_PARAMS 8
#define CD_STUDY_MAX_VALUES 1024
#define CD_STUDY_MAX_METRICS 32
#define CD_STUDY_MAX_KEY 128 /* a varied key's length: its override "key=%.17g" must fit a job's 160 */

typedef struct cd_study_param {
    char name[64];
    char key[160];
    int n_values;
    double values[CD_STUDY_MAX_VALUES];
    double min, max;
    int log;
} cd_study_param;

typedef struct cd_study {
    cd_params *p;
    char path[1024], case_path[1024];
    int check_threads; /* threads for cd_study_check's loads of every value (0 or 1: one) */
    int n_fixed;
    char fixed[CD_JOB_MAX_OVERRIDES][160];
    int n_params;
    cd_study_param params[CD_STUDY_MAX_PARAMS];
    int n_metrics;
    char metrics[CD_STUDY_MAX_METRICS][64];
    const char *metric_ptr[CD_STUDY_MAX_METRICS];
    /* how often every point runs (cd_study_resolve_rule): --replicates, else the study file's
     * [uncertainty] (rule_given), else the base case's */
    cd_replicate_rule rule;
    int rule_given;
    /* the figures' columns (cd_study_check): the metrics; over replicates "replicates" (and
     * "ci95_reached" for a sequential rule), then each plain figure as its statistics */
    int n_columns;
    char columns[CD_JOB_MAX_VALUES][64];
    const char *column_ptr[CD_JOB_MAX_VALUES];
} cd_study;

/* The command line of sweep and optimise: [KIND] STUDY.ini --out DIR [--threads N] [--case CASE.ini]
 * [--fresh] [--shard I/N] (kind: optimise's sub-problem, NULL for sweep; --fresh and --shard are
 * sweep's, the shard's text read by shard.h). Their options are the command table's
 * (cli_options.h: CD_CLI_STUDY_OPTIONS). */
typedef struct cd_study_args {
    const char *kind, *study, *out, *case_path, *shard;
    int threads, fresh;
    int replicates; /* --replicates N; 0 when not given */
} cd_study_args;

/* Parses the arguments of command ("sweep", or "optimise" with with_kind: its first word is the
 * problem, checked by the caller). 0 to go on; or -1 with *status the exit status: 0 after
 * --help, 2 after a usage error (printed as "cutdrive COMMAND: ..." or the usage). */
int cd_study_args_parse(int argc, char **argv, const char *command, int with_kind, cd_study_args *a, int *status);

/* mode: 0 sweep (parameters need values or range), 1 optimise (parameters need min and max),
 * 2 uncertainty (no [parameter] sections: uncertainty_plan.h reads its own). */
int cd_study_load(cd_study *s, const char *path, int mode, char *err, size_t errlen);
void cd_study_free(cd_study *s);
/* A sweep's points (mode 0 study): the grid's cartesian product, first parameter slowest, or
 * with list the parameters' value lists side by side (as many values each). *points: n x
 * n_params values, the caller frees it. The count n (1..100000), or -1 with a message. */
int cd_study_points(const cd_study *s, int list, double **points, char *err, size_t errlen);
/* The job of the base case with the fixed overrides and parameter values x[n_params], run by
 * the study's rule. 0, or -1 when an override does not fit (never run a job cut short). */
int cd_study_job(const cd_study *s, const double *x, cd_job *job);
/* The index of the [study] set override that sets key (a normalised "section.key"), or -1. */
int cd_study_fixed_index(const cd_study *s, const char *key);
/* Reads [sec] key, the key a section varies: a key --set takes (section.key), shorter than
 * CD_STUDY_MAX_KEY, normalised into key (keylen >= CD_STUDY_MAX_KEY), and none of taken[0..n_taken-1]
 * (the keys of sections taken_sec[], read before it). 0, or -1 naming the study's line. */
int cd_study_read_key(const cd_study *s, const char *sec, const char *const *taken, const char *const *taken_sec, int n_taken,
                      char *key, size_t keylen, char *err, size_t errlen);
/* 0 when [study] set does not set key, which section sec varies; else -1 naming both lines (the
 * varied value would win and the set one be ignored). */
int cd_study_key_not_fixed(const cd_study *s, const char *key, const char *sec, char *err, size_t errlen);
/* Adds one more override to a job ("section.key=value"). 0, or -1 when it does not fit. */
int cd_job_add(cd_job *job, const char *key, double value);
/* Loads the job's case (and destroys it): 0 with the case's cd_case_inputs_hash in *inputs
 * (may be NULL), or -1 with the case's error in why. */
int cd_job_load_check(const cd_job *job, unsigned long long *inputs, char *why, size_t whylen);
/* The rule every point runs by: n_cli > 0 (--replicates N) a fixed count; else the study file's
 * [uncertainty]; else the base case's. A rule of more than one run needs a rock scatter in the
 * base case and an 'until' that is its summary key; no [parameter] or set may touch
 * [uncertainty] (the rule is one for the whole table). 0, or -1 with a message. */
int cd_study_resolve_rule(cd_study *s, int n_cli, char *err, size_t errlen);
/* Checks the study against the base case before anything runs: the case loads with the study's
 * settings, the metrics are its summary keys (over replicates also <figure>_<statistic>), and it
 * accepts every value of every parameter (mode 0, sweep) or both bounds (mode 1, optimise),
 * the values loaded on s->check_threads threads (the first refused in the study's order named).
 * Fills the columns. *inputs: the base case's cd_case_inputs_hash (the resume key's data part).
 * 0, or -1 naming the study's line. */
int cd_study_check(cd_study *s, int mode, unsigned long long *inputs, char *err, size_t errlen);

#endif

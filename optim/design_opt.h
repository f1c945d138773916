/* design_opt: constrained design optimisation over case parameters (MODELS.md O1-O3) with NLopt.
 *
 * A problem: a base case with fixed overrides, up to 4 decision parameters (each a --set key
 * with bounds, optionally log-scaled), an objective (a summary key, minimised or maximised) and
 * constraints (summary keys with upper or lower limits). The optimiser works in the unit box
 * (log10 where a parameter is log-scaled), constraints normalised by their limits. Every
 * evaluation is a fresh, deterministic run of the case (the case's seed fixes the rock: common
 * random numbers across evaluations), so a problem's answer does not depend on threads. A
 * run that is not ok (any failed status, or a run whose checks fired: cd_job_row_status) counts
 * as infeasible; a limit met to within 0.1 % of itself counts as met (COBYLA
 * ends on a constraint's boundary, a hair outside). Multistart: `starts` deterministic starting points (a
 * Halton sequence in the box; the box's centre first), the best feasible end point wins.
 */
#ifndef CUTDRIVE_DESIGN_OPT_H
#define CUTDRIVE_DESIGN_OPT_H

#include <stddef.h>

#include "runner.h"

#define CD_OPT_MAX_PARAMS 4
#define CD_OPT_MAX_CON 8
#define CD_OPT_MAX_KEYS 32

typedef struct cd_opt_param {
    char key[160];
    double min, max;
    int log;
} cd_opt_param;

typedef struct cd_opt_constraint {
    char key[64];
    double limit;
    int upper; /* 1: value <= limit, 0: value >= limit */
} cd_opt_constraint;

typedef enum { CD_OPT_COBYLA, CD_OPT_NELDERMEAD, CD_OPT_SBPLX, CD_OPT_BOBYQA } cd_opt_algorithm;

typedef struct cd_opt_problem {
    const char *case_path;
    int n_fixed;
    char fixed[CD_JOB_MAX_OVERRIDES - CD_OPT_MAX_PARAMS][160];
    int n_params;
    cd_opt_param params[CD_OPT_MAX_PARAMS];
    char objective[64];
    int maximise;
    int n_con;
    cd_opt_constraint con[CD_OPT_MAX_CON];
    int n_report;                        /* further summary keys to report at the optimum */
    char report[CD_OPT_MAX_KEYS][64];
    cd_opt_algorithm algorithm;
    double xtol;                         /* in the unit box */
    int max_evals;                       /* per start */
    int starts;
    /* every evaluation over these replicates (runner.h: replicates = 0, the case's own rule);
     * keys may then name statistics, a plain figure being its mean */
    cd_replicate_rule rule;
} cd_opt_problem;

typedef struct cd_opt_result {
    int feasible;       /* a feasible point was found */
    /* the row's status: OK when feasible; else INFEASIBLE (the runs went fine but broke a limit)
     * or, after the last evaluation, FAILED or WARNING (its reason in message) */
    cd_row_status row;
    double x[CD_OPT_MAX_PARAMS];
    double objective;
    double con_value[CD_OPT_MAX_CON];
    int con_active[CD_OPT_MAX_CON];  /* within 1 % of its limit (or violated) at the optimum */
    double report[CD_OPT_MAX_KEYS];
    int evals, nlopt_code;
    char message[512];
} cd_opt_result;

/* Defaults: COBYLA, xtol 1e-3, 40 evaluations per start, 3 starts. */
void cd_opt_problem_init(cd_opt_problem *pb, const char *case_path);
const char *cd_opt_algorithm_name(cd_opt_algorithm a);
/* NLopt's name of a result code (cd_opt_result.nlopt_code): "XTOL_REACHED", "MAXEVAL_REACHED", ...;
 * a static string. */
const char *cd_opt_result_name(int nlopt_code);
/* 0 ok (out->feasible tells whether a feasible point exists), -1 on a problem NLopt refuses. */
int cd_opt_solve(const cd_opt_problem *pb, cd_opt_result *out);
/* One start of the multistart (start 0 is the box's centre) and the merge of several: for
 * callers that run the starts in parallel. cd_opt_solve = every start, then the merge. */
int cd_opt_solve_start(const cd_opt_problem *pb, int start, cd_opt_result *out);
/* One start from the parameter values x0 (clamped to the bounds). */
int cd_opt_solve_at(const cd_opt_problem *pb, const double *x0, cd_opt_result *out);
void cd_opt_merge(const cd_opt_problem *pb, const cd_opt_result *parts, int n, cd_opt_result *out);
/* The limits that the constraint values v[n_con] break, as "key = value > limit; ..." (empty
 * when none). Returns the number broken. */
int cd_opt_broken_limits(const cd_opt_problem *p, const double *v, char *act, size_t len);
/* The problem's row as a table cell: ok, infeasible with the limits the last point broke,
 * failed or warning with the reason (a run status that is not ok is never shown as ok). */
void cd_opt_row_cell(const cd_opt_problem *p, const cd_opt_result *o, char *buf, size_t len);
/* Evaluates the problem's case at x (unscaled parameter values): the objective and constraint
 * figures, then the report keys, into r. */
void cd_opt_evaluate(const cd_opt_problem *pb, const double *x, cd_job_result *r);

#endif

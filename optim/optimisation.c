/* optimisation: libcutdrive_batch's cd_optimisation (cutdrive_batch.h), a cd_opt_problem of
 * design_opt.h whose multistart's starts cd_run_tasks runs and cd_opt_merge joins, as
 * `cutdrive optimise` solves its problems. Nothing here computes a figure. */
#include "cutdrive_batch.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "batch_jobs.h"
#include "design_opt.h"
#include "runner.h"

struct cd_optimisation {
    char *case_path;
    cd_opt_problem pb;
    int solved;
    cd_opt_result result;
    char row[1024];
};

/* The problem's base case and its fixed overrides as a job. */
static void problem_job(const cd_optimisation *o, cd_job *job)
{
    memset(job, 0, sizeof *job);
    job->case_path = o->pb.case_path;
    job->n_overrides = o->pb.n_fixed;
    for (int k = 0; k < o->pb.n_fixed; k++)
        memcpy(job->overrides[k], o->pb.fixed[k], sizeof job->overrides[k]);
}

/* A case of the problem with parameter i at v (the others at their lower bounds): accepted? */
static int check_bound(const cd_optimisation *o, int i, double v, char *err, size_t errlen)
{
    const cd_opt_problem *pb = &o->pb;
    cd_job job;
    cd_case *c;
    char why[512];
    problem_job(o, &job);
    for (int k = 0; k <= i; k++) {
        /* (add_parameter keeps a key short enough for its value; a cut override would check
         * another value) */
        int w = snprintf(job.overrides[job.n_overrides++], sizeof job.overrides[0], "%s=%.17g", pb->params[k].key,
                         k == i ? v : pb->params[k].min);
        if (w < 0 || (size_t)w >= sizeof job.overrides[0]) {
            snprintf(err, errlen, "parameter %.100s: the override does not fit", pb->params[k].key);
            return -1;
        }
    }
    c = cd_bj_load(&job, why, sizeof why);
    if (!c) {
        snprintf(err, errlen, "the case refuses %s = %.17g: %s", pb->params[i].key, v, why);
        return -1;
    }
    cd_case_destroy(c);
    return 0;
}

/* Loads the problem's base case: NULL with err. */
static cd_case *load_problem_case(const cd_optimisation *o, char *err, size_t errlen)
{
    cd_job job;
    problem_job(o, &job);
    return cd_bj_load(&job, err, errlen);
}

/* Is key a figure of the problem's case (runs of its rule)? */
static int check_problem_key(const cd_optimisation *o, const char *key, char *err, size_t errlen)
{
    cd_case *c = load_problem_case(o, err, errlen);
    int rc;
    if (!c)
        return -1;
    cd_replicate_rule rule = cd_bj_effective_rule(c, &o->pb.rule);
    rc = cd_bj_check_key(c, &rule, key, err, errlen);
    cd_case_destroy(c);
    return rc;
}

cd_optimisation *cd_optimisation_create(const char *case_path, int n_fixed, const char *const *fixed, const char *objective,
                                        int maximise, int replicates, char *err, size_t errlen)
{
    cd_optimisation *o = calloc(1, sizeof *o);
    cd_job base;
    cd_case *c = NULL;
    if (!o || !(o->case_path = cd_bj_copy_string(case_path))) {
        snprintf(err, errlen, "out of memory");
        goto fail;
    }
    cd_opt_problem_init(&o->pb, o->case_path);
    if (n_fixed > CD_JOB_MAX_OVERRIDES - CD_OPT_MAX_PARAMS) {
        snprintf(err, errlen, "more than %d fixed overrides", CD_JOB_MAX_OVERRIDES - CD_OPT_MAX_PARAMS);
        goto fail;
    }
    if (cd_bj_make_rule(replicates, &o->pb.rule, err, errlen) != 0 || !(c = cd_bj_load_base(o->case_path, n_fixed, fixed, &base, err, errlen)))
        goto fail;
    o->pb.n_fixed = base.n_overrides;
    memcpy(o->pb.fixed, base.overrides, sizeof o->pb.fixed);
    {
        cd_replicate_rule rule = cd_bj_effective_rule(c, &o->pb.rule);
        if (cd_bj_check_key(c, &rule, objective, err, errlen) != 0)
            goto fail;
    }
    snprintf(o->pb.objective, sizeof o->pb.objective, "%s", objective);
    o->pb.maximise = maximise != 0;
    cd_case_destroy(c);
    return o;
fail:
    cd_case_destroy(c);
    cd_optimisation_destroy(o);
    return NULL;
}

void cd_optimisation_destroy(cd_optimisation *o)
{
    if (!o)
        return;
    free(o->case_path);
    free(o);
}

int cd_optimisation_add_parameter(cd_optimisation *o, const char *key, double min, double max, int log, char *err, size_t errlen)
{
    cd_opt_param *p;
    if (o->pb.n_params >= CD_OPT_MAX_PARAMS) {
        snprintf(err, errlen, "more than %d parameters", CD_OPT_MAX_PARAMS);
        return -1;
    }
    if (strlen(key) + 26 >= sizeof o->pb.params[0].key || !strchr(key, '.')) {
        snprintf(err, errlen, "parameter '%.100s': expected a section.key that --set takes (under %d characters)", key,
                 (int)sizeof o->pb.params[0].key - 26);
        return -1;
    }
    if (!isfinite(min) || !isfinite(max) || !(min < max) || (log && !(min > 0))) {
        snprintf(err, errlen, "parameter %s: bounds %g .. %g: expected finite min < max%s", key, min, max, log ? ", min > 0 (log scale)" : "");
        return -1;
    }
    p = &o->pb.params[o->pb.n_params];
    snprintf(p->key, sizeof p->key, "%s", key);
    p->min = min, p->max = max, p->log = log != 0;
    o->pb.n_params++;
    if (check_bound(o, o->pb.n_params - 1, min, err, errlen) != 0 || check_bound(o, o->pb.n_params - 1, max, err, errlen) != 0) {
        o->pb.n_params--;
        return -1;
    }
    o->solved = 0;
    return 0;
}

int cd_optimisation_add_constraint(cd_optimisation *o, const char *key, double limit, int upper, char *err, size_t errlen)
{
    cd_opt_constraint *k;
    if (o->pb.n_con >= CD_OPT_MAX_CON) {
        snprintf(err, errlen, "more than %d constraints", CD_OPT_MAX_CON);
        return -1;
    }
    if (!isfinite(limit)) {
        snprintf(err, errlen, "constraint on %.100s: the limit is not a finite number", key);
        return -1;
    }
    if (check_problem_key(o, key, err, errlen) != 0)
        return -1;
    k = &o->pb.con[o->pb.n_con++];
    snprintf(k->key, sizeof k->key, "%s", key);
    k->limit = limit, k->upper = upper != 0;
    o->solved = 0;
    return 0;
}

int cd_optimisation_add_report(cd_optimisation *o, const char *key, char *err, size_t errlen)
{
    if (o->pb.n_report >= CD_OPT_MAX_KEYS || 1 + o->pb.n_con + o->pb.n_report >= CD_JOB_MAX_VALUES) {
        snprintf(err, errlen, "more than %d report figures", CD_OPT_MAX_KEYS);
        return -1;
    }
    if (check_problem_key(o, key, err, errlen) != 0)
        return -1;
    snprintf(o->pb.report[o->pb.n_report++], sizeof o->pb.report[0], "%s", key);
    o->solved = 0;
    return 0;
}

int cd_optimisation_configure(cd_optimisation *o, const char *algorithm, double xtol, int max_evals, int starts, char *err,
                              size_t errlen)
{
    static const cd_opt_algorithm algs[] = {CD_OPT_COBYLA, CD_OPT_NELDERMEAD, CD_OPT_SBPLX, CD_OPT_BOBYQA};
    if (algorithm) {
        size_t a = 0;
        while (a < sizeof algs / sizeof algs[0] && strcmp(cd_opt_algorithm_name(algs[a]), algorithm) != 0)
            a++;
        if (a == sizeof algs / sizeof algs[0]) {
            snprintf(err, errlen, "algorithm '%.60s': expected cobyla, neldermead, sbplx or bobyqa", algorithm);
            return -1;
        }
        o->pb.algorithm = algs[a];
    }
    if (max_evals > 0 && max_evals < 3) {
        snprintf(err, errlen, "max_evals %d: expected at least 3 evaluations per start", max_evals);
        return -1;
    }
    if (starts > 64) {
        snprintf(err, errlen, "starts %d: expected 1 .. 64", starts);
        return -1;
    }
    if (xtol > 0)
        o->pb.xtol = xtol;
    if (max_evals > 0)
        o->pb.max_evals = max_evals;
    if (starts > 0)
        o->pb.starts = starts;
    o->solved = 0;
    return 0;
}

/* One start of the multistart: cd_opt_solve_start's return beside its result. */
typedef struct start_result {
    int rc;
    cd_opt_result r;
} start_result;

static void start_task(int i, void *out, void *ctx)
{
    start_result *s = out;
    s->rc = cd_opt_solve_start(ctx, i, &s->r);
}

int cd_optimisation_solve(cd_optimisation *o, int n_threads, char *err, size_t errlen)
{
    start_result *parts;
    cd_opt_result *ends;
    int n = o->pb.starts;
    if (o->pb.n_params == 0) {
        snprintf(err, errlen, "no decision parameter (cd_optimisation_add_parameter)");
        return -1;
    }
    parts = calloc((size_t)n, sizeof *parts);
    ends = calloc((size_t)n, sizeof *ends);
    if (!parts || !ends) {
        free(parts), free(ends);
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    cd_run_tasks(n, n_threads, start_task, &o->pb, parts, sizeof *parts, NULL);
    for (int i = 0; i < n; i++) {
        if (parts[i].rc != 0) {
            snprintf(err, errlen, "%s", parts[i].r.message);
            free(parts), free(ends);
            return -1;
        }
        ends[i] = parts[i].r;
    }
    cd_opt_merge(&o->pb, ends, n, &o->result);
    free(parts), free(ends);
    cd_opt_row_cell(&o->pb, &o->result, o->row, sizeof o->row);
    o->solved = 1;
    return 0;
}

int cd_optimisation_feasible(const cd_optimisation *o) { return o->solved && o->result.feasible; }
const char *cd_optimisation_row(const cd_optimisation *o) { return o->solved ? o->row : "not run"; }

double cd_optimisation_x(const cd_optimisation *o, int i)
{
    return cd_optimisation_feasible(o) && i >= 0 && i < o->pb.n_params ? o->result.x[i] : NAN;
}

double cd_optimisation_objective(const cd_optimisation *o) { return o->solved ? o->result.objective : NAN; }

double cd_optimisation_constraint(const cd_optimisation *o, int i, int *active)
{
    int ok = o->solved && i >= 0 && i < o->pb.n_con;
    if (active)
        *active = ok ? o->result.con_active[i] : 0;
    return ok ? o->result.con_value[i] : NAN;
}

double cd_optimisation_report(const cd_optimisation *o, int i)
{
    return cd_optimisation_feasible(o) && i >= 0 && i < o->pb.n_report ? o->result.report[i] : NAN;
}

int cd_optimisation_evals(const cd_optimisation *o) { return o->solved ? o->result.evals : 0; }
const char *cd_optimisation_result(const cd_optimisation *o) { return o->solved ? cd_opt_result_name(o->result.nlopt_code) : "not run"; }

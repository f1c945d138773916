/* design_opt: NLopt-driven design optimisation over case parameters (see design_opt.h). */
#include "design_opt.h"

#include <math.h>
#include <nlopt.h>
#include <stdio.h>
#include <string.h>

void cd_opt_problem_init(cd_opt_problem *pb, const char *case_path)
{
    memset(pb, 0, sizeof *pb);
    pb->case_path = case_path;
    pb->algorithm = CD_OPT_COBYLA;
    pb->xtol = 1e-3;
    pb->max_evals = 40;
    pb->starts = 3;
}

const char *cd_opt_algorithm_name(cd_opt_algorithm a)
{
    static const char *const names[] = {"cobyla", "neldermead", "sbplx", "bobyqa"};
    return names[a];
}

const char *cd_opt_result_name(int nlopt_code)
{
    const char *name = nlopt_result_to_string((nlopt_result)nlopt_code);
    return name ? name : "unknown";
}

/* unit box <-> parameter values */
static double to_value(const cd_opt_param *p, double u)
{
    u = fmin(1.0, fmax(0.0, u));
    return p->log ? pow(10.0, log10(p->min) + u * (log10(p->max) - log10(p->min))) : p->min + u * (p->max - p->min);
}

/* keys of an evaluation: objective, constraints, report */
static int eval_keys(const cd_opt_problem *pb, const char **keys)
{
    int n = 0;
    keys[n++] = pb->objective;
    for (int i = 0; i < pb->n_con; i++)
        keys[n++] = pb->con[i].key;
    for (int i = 0; i < pb->n_report && n < CD_JOB_MAX_VALUES; i++)
        keys[n++] = pb->report[i];
    return n;
}

void cd_opt_evaluate(const cd_opt_problem *pb, const double *x, cd_job_result *r)
{
    cd_job job;
    const char *keys[CD_JOB_MAX_VALUES];
    int n_keys = eval_keys(pb, keys);
    memset(&job, 0, sizeof job);
    job.case_path = pb->case_path;
    job.rule = pb->rule;
    for (int i = 0; i < pb->n_fixed; i++)
        snprintf(job.overrides[job.n_overrides++], sizeof job.overrides[0], "%s", pb->fixed[i]);
    for (int i = 0; i < pb->n_params; i++) {
        int w = snprintf(job.overrides[job.n_overrides++], sizeof job.overrides[0], "%s=%.17g", pb->params[i].key, x[i]);
        if (w < 0 || (size_t)w >= sizeof job.overrides[0]) { /* never run another value than the table shows */
            memset(r, 0, sizeof *r);
            r->done = 1;
            r->status = CD_ERR_INPUT;
            r->n_values = n_keys;
            for (int k = 0; k < n_keys; k++)
                r->values[k] = NAN;
            snprintf(r->message, sizeof r->message, "override '%.60s...' longer than %zu characters", pb->params[i].key,
                     sizeof job.overrides[0] - 1);
            return;
        }
    }
    cd_run_job(&job, keys, n_keys, r);
}

/* The state of one solve: the best feasible point so far and the evaluation count. */
typedef struct solve_ctx {
    const cd_opt_problem *pb;
    double scale;             /* objective normalisation: |f| at the first good evaluation */
    int evals;
    int have_best;
    double best_f, best_x[CD_OPT_MAX_PARAMS];
    cd_job_result best;
    /* the last evaluation, shared by the objective and the constraints NLopt asks at one x */
    double last_u[CD_OPT_MAX_PARAMS];
    int have_last;
    cd_job_result last;
    int penalty;              /* algorithms without constraints: add them as a penalty */
} solve_ctx;

static double con_value(const cd_opt_constraint *c, double v)
{
    double s = fabs(c->limit) > 0.0 ? fabs(c->limit) : 1.0;
    return c->upper ? (v - c->limit) / s : (c->limit - v) / s;
}

static const cd_job_result *evaluate_at(solve_ctx *cx, const double *u)
{
    const cd_opt_problem *pb = cx->pb;
    double x[CD_OPT_MAX_PARAMS];
    int same = cx->have_last;
    for (int i = 0; i < pb->n_params; i++)
        same = same && cx->last_u[i] == u[i];
    if (same)
        return &cx->last;
    for (int i = 0; i < pb->n_params; i++) {
        x[i] = to_value(&pb->params[i], u[i]);
        cx->last_u[i] = u[i];
    }
    cd_opt_evaluate(pb, x, &cx->last);
    cx->have_last = 1;
    cx->evals++;
    {
        const cd_job_result *r = &cx->last;
        int ok = cd_job_row_status(r) == CD_ROW_OK && isfinite(r->values[0]), feasible = ok;
        for (int i = 0; ok && i < pb->n_con; i++)
            /* a limit met to 0.1 % of itself counts: COBYLA ends on the boundary, a hair outside */
            feasible = feasible && isfinite(r->values[1 + i]) && con_value(&pb->con[i], r->values[1 + i]) <= 1e-3;
        if (ok && cx->scale == 0.0)
            cx->scale = fabs(r->values[0]) > 0.0 ? fabs(r->values[0]) : 1.0;
        if (feasible) {
            double f = pb->maximise ? -r->values[0] : r->values[0];
            if (!cx->have_best || f < cx->best_f) {
                cx->have_best = 1;
                cx->best_f = f;
                memcpy(cx->best_x, x, sizeof x);
                cx->best = *r;
            }
        }
    }
    return &cx->last;
}

static double objective(unsigned n, const double *u, double *grad, void *data)
{
    solve_ctx *cx = data;
    const cd_job_result *r = evaluate_at(cx, u);
    const cd_opt_problem *pb = cx->pb;
    double f, s = cx->scale > 0.0 ? cx->scale : 1.0;
    (void)n, (void)grad;
    if (cd_job_row_status(r) != CD_ROW_OK || !isfinite(r->values[0]))
        return 1e3; /* a failed run: far worse than any real point (the objective is normalised) */
    f = (pb->maximise ? -r->values[0] : r->values[0]) / s;
    if (cx->penalty)
        for (int i = 0; i < pb->n_con; i++) {
            double c = isfinite(r->values[1 + i]) ? con_value(&pb->con[i], r->values[1 + i]) : 1.0;
            if (c > 0.0)
                f += 1e3 * c * c + 10.0 * c;
        }
    return f;
}

typedef struct con_data {
    solve_ctx *cx;
    int index;
} con_data;

static double constraint(unsigned n, const double *u, double *grad, void *data)
{
    con_data *cd = data;
    const cd_job_result *r = evaluate_at(cd->cx, u);
    (void)n, (void)grad;
    if (cd_job_row_status(r) != CD_ROW_OK || !isfinite(r->values[1 + cd->index]))
        return 1.0; /* infeasible */
    return con_value(&cd->cx->pb->con[cd->index], r->values[1 + cd->index]);
}

/* deterministic multistart points: the centre, then a Halton sequence (bases 2, 3, 5, 7) */
static double halton(int i, int base)
{
    double f = 1.0, r = 0.0;
    for (; i > 0; i /= base) {
        f /= base;
        r += f * (i % base);
    }
    return r;
}

static int solve_from(const cd_opt_problem *pb, const double *u0, cd_opt_result *out);

int cd_opt_solve_start(const cd_opt_problem *pb, int start, cd_opt_result *out)
{
    static const int bases[CD_OPT_MAX_PARAMS] = {2, 3, 5, 7};
    double u[CD_OPT_MAX_PARAMS];
    for (int i = 0; i < pb->n_params; i++)
        u[i] = start == 0 ? 0.5 : 0.05 + 0.9 * halton(start + 1, bases[i]); /* halton(1) is the centre */
    return solve_from(pb, u, out);
}

int cd_opt_solve_at(const cd_opt_problem *pb, const double *x0, cd_opt_result *out)
{
    double u[CD_OPT_MAX_PARAMS];
    for (int i = 0; i < pb->n_params; i++) {
        const cd_opt_param *p = &pb->params[i];
        double v = fmin(p->max, fmax(p->min, x0[i]));
        u[i] = p->log ? (log10(v) - log10(p->min)) / (log10(p->max) - log10(p->min)) : (v - p->min) / (p->max - p->min);
    }
    return solve_from(pb, u, out);
}

static int solve_from(const cd_opt_problem *pb, const double *u0, cd_opt_result *out)
{
    solve_ctx cx;
    con_data cds[CD_OPT_MAX_CON];
    nlopt_algorithm alg = pb->algorithm == CD_OPT_NELDERMEAD ? NLOPT_LN_NELDERMEAD
                        : pb->algorithm == CD_OPT_SBPLX      ? NLOPT_LN_SBPLX
                        : pb->algorithm == CD_OPT_BOBYQA     ? NLOPT_LN_BOBYQA
                                                             : NLOPT_LN_COBYLA;
    unsigned n = (unsigned)pb->n_params;
    double lb[CD_OPT_MAX_PARAMS], ub[CD_OPT_MAX_PARAMS], u[CD_OPT_MAX_PARAMS], step[CD_OPT_MAX_PARAMS], f;
    nlopt_opt opt;
    nlopt_result rc;
    memset(out, 0, sizeof *out);
    memset(&cx, 0, sizeof cx);
    cx.pb = pb;
    cx.penalty = alg != NLOPT_LN_COBYLA;
    opt = nlopt_create(alg, n);
    if (!opt) {
        snprintf(out->message, sizeof out->message, "NLopt could not create %s for %u parameters", cd_opt_algorithm_name(pb->algorithm), n);
        return -1;
    }
    for (unsigned i = 0; i < n; i++) {
        lb[i] = 0.0, ub[i] = 1.0;
        u[i] = u0[i];
        step[i] = 0.15; /* the first moves span ~15 % of each range */
    }
    nlopt_set_lower_bounds(opt, lb);
    nlopt_set_upper_bounds(opt, ub);
    nlopt_set_min_objective(opt, objective, &cx);
    if (!cx.penalty)
        for (int i = 0; i < pb->n_con; i++) {
            cds[i].cx = &cx, cds[i].index = i;
            nlopt_add_inequality_constraint(opt, constraint, &cds[i], 1e-6);
        }
    nlopt_set_xtol_abs1(opt, pb->xtol);
    nlopt_set_maxeval(opt, pb->max_evals);
    nlopt_set_initial_step(opt, step);
    rc = nlopt_optimize(opt, u, &f);
    nlopt_destroy(opt);
    out->nlopt_code = (int)rc;
    out->evals = cx.evals;
    if (rc == NLOPT_INVALID_ARGS) {
        snprintf(out->message, sizeof out->message, "NLopt refused the problem (invalid arguments)");
        return -1;
    }
    if (!cx.have_best) {
        cd_row_status last = cd_job_row_status(&cx.last);
        out->row = last == CD_ROW_OK ? CD_ROW_INFEASIBLE : last;
        if (last == CD_ROW_FAILED)
            snprintf(out->message, sizeof out->message, "no feasible point in %d evaluations; the last run failed: %s, %.300s", cx.evals,
                     cd_status_str((cd_status)cx.last.status), cx.last.message);
        else if (last == CD_ROW_WARNING)
            snprintf(out->message, sizeof out->message, "no feasible point in %d evaluations; the last run's check fired: %.300s",
                     cx.evals, cx.last.warning);
        else
            snprintf(out->message, sizeof out->message,
                     "no feasible point in %d evaluations: every run failed or broke a limit (see the constraint values)", cx.evals);
        for (int i = 0; i < pb->n_con; i++)
            out->con_value[i] = cx.last.values[1 + i];
        out->objective = cx.last.values[0];
        return 0;
    }
    out->feasible = 1;
    out->row = CD_ROW_OK;
    memcpy(out->x, cx.best_x, sizeof out->x);
    out->objective = cx.best.values[0];
    for (int i = 0; i < pb->n_con; i++) {
        out->con_value[i] = cx.best.values[1 + i];
        out->con_active[i] = con_value(&pb->con[i], out->con_value[i]) > -0.01;
    }
    for (int i = 0; i < pb->n_report; i++)
        out->report[i] = cx.best.values[1 + pb->n_con + i];
    return 0;
}

void cd_opt_merge(const cd_opt_problem *pb, const cd_opt_result *parts, int n, cd_opt_result *out)
{
    int best = -1, evals = 0;
    for (int s = 0; s < n; s++) {
        evals += parts[s].evals;
        if (parts[s].feasible &&
            (best < 0 || (pb->maximise ? parts[s].objective > parts[best].objective : parts[s].objective < parts[best].objective)))
            best = s;
    }
    *out = parts[best >= 0 ? best : 0];
    out->evals = evals;
}

int cd_opt_solve(const cd_opt_problem *pb, cd_opt_result *out)
{
    cd_opt_result parts[64];
    int n = pb->starts < 64 ? pb->starts : 64;
    for (int s = 0; s < n; s++)
        if (cd_opt_solve_start(pb, s, &parts[s]) != 0) {
            *out = parts[s];
            return -1;
        }
    cd_opt_merge(pb, parts, n, out);
    return 0;
}

int cd_opt_broken_limits(const cd_opt_problem *p, const double *v, char *act, size_t len)
{
    int n = 0;
    act[0] = '\0';
    for (int i = 0; i < p->n_con; i++) {
        size_t l = strlen(act);
        if (isnan(v[i]) || (p->con[i].upper ? v[i] > p->con[i].limit : v[i] < p->con[i].limit)) {
            snprintf(act + l, len - l, "%s%s = %.4g %s %g", l ? "; " : "", p->con[i].key, v[i], p->con[i].upper ? ">" : "<",
                     p->con[i].limit);
            n++;
        }
    }
    return n;
}

void cd_opt_row_cell(const cd_opt_problem *p, const cd_opt_result *o, char *buf, size_t len)
{
    char act[512] = "";
    if (o->row == CD_ROW_INFEASIBLE) {
        cd_opt_broken_limits(p, o->con_value, act, sizeof act);
        if (!act[0])
            snprintf(act, sizeof act, "%s", o->message);
    } else if (o->row != CD_ROW_OK)
        snprintf(act, sizeof act, "%s", o->message);
    cd_row_status_cell(o->row, act, buf, len);
}

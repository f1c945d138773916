/* case: the public API of cutdrive.h — a parameter set built into a machine, its run loop
 * (breakpoints, output grid, metrics, trace, the run's end) and the summary. The loop runs in
 * pieces (cd_case_begin, cd_case_advance, cd_case_finish; cd_case_run is the three), between
 * which a co-simulation reads the signals and sets the machine's inputs (cd_case_set_input). */
#include "wall_clock.h"
#include "cutdrive.h"

#include "cutdrive_build_id.h"

#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cd_math.h"
#include "case_view.h"
#include "numdiff.h"
#include "machine.h"
#include "metrics.h"
#include "params.h"
#include "replicates.h"
#include "run_end.h"
#include "solver.h"
#include "trace.h"

#ifndef CUTDRIVE_VERSION
#define CUTDRIVE_VERSION "unknown"
#endif

/* The run's output grid. A run that ends on equal work ends between two grid times: on a root
 * (revolutions) or at the time its volume is cut, with one more sample there. */
typedef struct run_plan {
    double t_cut, t_end;
    long n_samples;
    int final_sample; /* 1: one more sample at t_end, after the grid's last */
    int on_root;      /* 1: the run ends where the heads have turned end.revolutions */
} run_plan;


/* A run under way: what cd_case_run keeps between its output samples, kept in the case so that
 * the run can also be advanced piece by piece (cd_case_begin, cd_case_advance, cd_case_finish:
 * the stepping API of cutdrive.h, which cd_case_run is made of). */
typedef struct run_state {
    int begun;           /* cd_case_begin ran and cd_case_finish has not */
    run_plan pl;
    cd_ode ode;
    cd_solver *s;
    cd_trace *tr;
    double wall_t0, window_from, t_now, t_sample; /* t_sample: the latest output sample's time */
    double energy[16];
    long k;              /* the next output sample */
    int ended, ended_on_root;
    cd_status status;    /* CD_OK while the run may go on */
    char err[512];       /* why it stopped, when it failed */
    /* the signals over the output samples of the latest cd_case_advance (n_signals + 1: the
     * RMS current last) */
    double *step_sum, *step_min, *step_max;
    long step_n;
    int step_stats; /* 0 in cd_case_run's own advance: nobody asks for them, and they cost a
                       sixth of the sampling's instructions */
} run_state;

struct cd_case {
    cd_params *params;
    cd_machine machine;
    cd_solver_settings solver;
    double *atol;
    /* duration_s: the planned end (end.t_end: a revolutions run's cap) */
    double duration_s, sample_dt, startup_tol, ramp_steps, metrics_from;
    cd_run_end end;
    cd_replicate_rule rule; /* [uncertainty] */
    double balance_tol; /* [checks] energy_balance_tol: the largest accepted imbalance, a fraction */
    double stall_speed; /* [checks] stall_head_speed_rad_s: a cutting head slower than this has stalled, rad/s */
    double *signal_mean; /* per-signal means of the last run */
    double *y, *sig;     /* run workspaces: state and signals */
    cd_metrics metrics;
    run_state run;       /* the run under way (cd_case_begin .. cd_case_finish) */
    double *input_start; /* each co-simulation input's value as the case gives it */
};

static void run_release(cd_case *c, const char *failure, char *err, size_t errlen);

const char *cd_version(void) { return CUTDRIVE_VERSION; }

const char *cd_status_str(cd_status s)
{
    switch (s) {
    case CD_OK: return "ok";
    case CD_ERR_INPUT: return "bad input";
    case CD_ERR_SOLVER: return "solver failed";
    case CD_ERR_BUDGET: return "budget exceeded";
    case CD_ERR_MEMORY: return "out of memory";
    case CD_ERR_IO: return "output error";
    case CD_ERR_TRIPPED: return "tripped";
    }
    return "unknown status";
}

void cd_case_destroy(cd_case *c)
{
    if (!c)
        return;
    if (c->run.begun) {
        char ignored[64];
        run_release(c, "abandoned: the case was destroyed before its run ended", ignored, sizeof ignored);
    }
    free(c->run.step_sum);
    free(c->run.step_min);
    free(c->run.step_max);
    free(c->input_start);
    cd_machine_free(&c->machine);
    cd_params_destroy(c->params);
    cd_metrics_free(&c->metrics);
    free(c->atol);
    free(c->signal_mean);
    free(c->y);
    free(c->sig);
    free(c);
}

/* The start of the metrics window: [run] metrics_from_s, else the start of cutting when the run
 * cuts, else 0. */
static double metrics_start(const cd_case *c)
{
    double t_cut = c->machine.t_cut;
    return !isnan(c->metrics_from) ? c->metrics_from : t_cut < c->duration_s ? t_cut : 0.0;
}

static int load_run_settings(cd_case *c, char *err, size_t errlen)
{
    cd_params *p = c->params;
    c->sample_dt = 1e-4;
    c->startup_tol = 0.01;
    c->ramp_steps = 2.0;
    c->metrics_from = NAN; /* the start of cutting, or 0 */
    c->balance_tol = 0.01;
    c->stall_speed = 0.2; /* where the pick forces fade out (README: a stalling head is held) */
    if (cd_run_end_load(&c->end, p, &c->machine, err, errlen) != 0)
        return -1;
    c->duration_s = c->end.t_end;
    if (cd_params_get_double(p, "run", "sample_interval_s", CD_PARAM_POSITIVE, &c->sample_dt, err, errlen) < 0 ||
        cd_params_get_double(p, "run", "startup_speed_tolerance", CD_PARAM_POSITIVE, &c->startup_tol, err, errlen) < 0 ||
        cd_params_get_double(p, "solver", "steps_per_ramp", CD_PARAM_POSITIVE, &c->ramp_steps, err, errlen) < 0 ||
        cd_params_get_double(p, "run", "metrics_from_s", CD_PARAM_NONNEGATIVE, &c->metrics_from, err, errlen) < 0 ||
        cd_params_get_double(p, "checks", "energy_balance_tol", CD_PARAM_POSITIVE, &c->balance_tol, err, errlen) < 0 ||
        cd_params_get_double(p, "checks", "stall_head_speed_rad_s", CD_PARAM_NONNEGATIVE, &c->stall_speed, err, errlen) < 0)
        return -1;
    {
        /* A default step budget, far above any sound run (machine A's switching LC cut takes
         * ~1.5e5 steps per simulated second, the averaged one ~1e3): a case whose physics the
         * bounds let through but no step size resolves stops, deterministically, instead of
         * running for hours. [solver] step_budget = 0 removes it. */
        double given = NAN;
        if (cd_params_get_double(p, "solver", "step_budget", CD_PARAM_NONNEGATIVE, &given, err, errlen) == 1) {
            c->solver.step_budget = (long)fmax(2e6, 2e6 * c->duration_s);
            cd_params_log_default(p, "solver", "step_budget", (double)c->solver.step_budget);
        }
    }
    if (c->metrics_from >= c->duration_s) {
        cd_params_error(p, "run", "metrics_from_s", err, errlen, "metrics_from_s = %g s is not inside the run (duration %g s)",
                        c->metrics_from, c->duration_s);
        return -1;
    }
    if (c->solver.hmax > 0.0 && c->solver.hmin > c->solver.hmax) {
        cd_params_error(p, "solver", "hmin_s", err, errlen, "hmin_s = %g s is larger than hmax_s = %g s", c->solver.hmin, c->solver.hmax);
        return -1;
    }
    if (c->sample_dt > 0.01 || c->duration_s / c->sample_dt > 1e8) {
        cd_params_error(p, "run", "sample_interval_s", err, errlen,
                        "sample interval %g s does not fit the run (0 < dt <= 0.01 s, at most 1e8 samples)", c->sample_dt);
        return -1;
    }
    if (c->startup_tol >= 0.5) {
        cd_params_error(p, "run", "startup_speed_tolerance", err, errlen, "must be below 0.5 (a fraction of the set speed)");
        return -1;
    }
    if (isnan(c->metrics_from))
        cd_params_log_default(p, "run", "metrics_from_s", metrics_start(c));
    return 0;
}

/* Plausibility bounds: values the models accept as numbers but no roadheader meets. A case
 * outside them is refused (bad input naming the bound), not run into absurd physics that the
 * output grid cannot resolve (a 1e9-MPa rock: energy balance off by 373 %; a gear ratio of
 * 1e-12: 56 M steps). Sections by prefix ("mesh " is every gear mesh). */
static const struct plausible {
    const char *section_prefix, *key;
    double min, max;
    const char *why;
} plausible[] = {
    {"rock", "rc_MPa", 0.5, 400.0, "MPa: from soft coal to the strongest quartzite (roadheaders cut up to ~150)"},
    {"rock", "f", 0.05, 40.0, "Protodyakonov scale, Rc ~ 10 f MPa"},
    {"mesh ", "ratio", 1e-3, 1e3, "speed ratio of one gear mesh"},
    {"inertia ", "J_kg_m2", 1e-5, 1e5, "kg m^2: from a small pinion to a heavy cutting head"},
    {"inertia ", "c_ground_Nms_per_rad", 0.0, 1e4, "N m s/rad of bearing and churning loss to ground"},
    {"shaft ", "k_Nm_per_rad", 1.0, 1e12, "N m/rad: from the softest flexible coupling to a stiff gear shaft"},
    {"shaft ", "c_Nms_per_rad", 0.0, 1e8, "N m s/rad of a shaft or coupling damper"},
    {"mesh ", "k_Nm_per_rad", 1.0, 1e12, "N m/rad of a gear mesh referred to its driven wheel"},
    {"mesh ", "c_Nms_per_rad", 0.0, 1e8, "N m s/rad of a gear mesh"},
    {"coupler1", "k_Nm_per_rad", 1.0, 1e12, "N m/rad of machine B's EM coupler ([B] Table 4: 1e3 .. 1e6)"},
    {"coupler1", "c_Nms_per_rad", 0.0, 1e8, "N m s/rad of machine B's EM coupler ([B] Table 4: 0 .. 1e3)"},
    {"cutting", "slew_speed_m_s", 0.0, 1.0, "m/s of boom slewing (roadheaders: 0.01 .. 0.3)"},
    {"cutting", "web_m", 1e-3, 2.0, "m of web, at most about a head diameter"},
    {"cutting", "layer_height_m", 1e-3, 3.0, "m of cut layer, at most about a head length"},
    {"cutting", "strength_cv", 0.0, 2.0, "coefficient of variation of the rock strength"},
    {"cutting", "contact_strength_per_rc", 1.0, 200.0, "contact over compressive strength (20-40 usual)"},
    {"run", "duration_s", 0.0, 3600.0, "s: one run is a cutting cycle, a study runs many"},
    {"run", "max_duration_s", 0.0, 3600.0, "s: one run is a cutting cycle, a study runs many"},
    {"cutting", "revolutions", 0.01, 1e5, "head revolutions of one cut"},
    {"pump", "bulk_modulus_Pa", 1e8, 2.5e9, "Pa: oil with much air in soft hoses .. degassed oil in steel pipe"},
    {"hydraulic motor", "bulk_modulus_Pa", 1e8, 2.5e9, "Pa: oil with much air in soft hoses .. degassed oil in steel pipe"},
    {"pump", "line_volume_m3", 1e-5, 0.1, "m3 of oil between pump and valve"},
    {"hydraulic motor", "volume_m3", 1e-5, 0.1, "m3 of oil between valve and motor"},
    {"cutting", "volume_m3", 1e-6, 1e3, "m3 of rock of one cut"},
};

static int check_plausible(cd_params *p, char *err, size_t errlen)
{
    for (size_t i = 0; i < sizeof plausible / sizeof plausible[0]; i++) {
        const struct plausible *b = &plausible[i];
        const char *secs[256];
        size_t n = cd_params_sections_with_prefix(p, b->section_prefix, secs, 256);
        for (size_t k = 0; k < n && k < 256; k++) {
            double v;
            int rc;
            /* an exact section name for a prefix without a trailing space ("rock", not "rocks") */
            if (b->section_prefix[strlen(b->section_prefix) - 1] != ' ' && strcmp(secs[k], b->section_prefix) != 0)
                continue;
            if ((rc = cd_params_peek_double(p, secs[k], b->key, CD_PARAM_ANY, &v, err, errlen)) < 0)
                return -1;
            if (rc == 0 && !(v >= b->min && v <= b->max)) {
                cd_params_error(p, secs[k], b->key, err, errlen, "%g is outside the plausible range %g .. %g (%s)", v, b->min, b->max, b->why);
                return -1;
            }
        }
    }
    return 0;
}

/* What the case's rule needs of the case: a summary key to stop on, a rock scatter to vary. */
static int check_rule(cd_case *c, char *err, size_t errlen)
{
    char why[160];
    if (c->rule.until[0] && !cd_case_has_summary_key(c, c->rule.until)) {
        cd_params_error(c->params, "uncertainty", "until", err, errlen, "'%s' is not a summary key of this case", c->rule.until);
        return -1;
    }
    if (cd_replicate_rule_max(&c->rule) > 1 && cd_case_replicate_override(c, 0, why, sizeof why, NULL) != 0) {
        cd_params_error(c->params, "uncertainty", c->rule.until[0] ? "until" : "replicates", err, errlen, "%s", why);
        return -1;
    }
    return 0;
}

cd_case *cd_case_load(const char *path, int n_overrides, const char *const *overrides, char *err,
                      size_t errlen)
{
    cd_case *c = calloc(1, sizeof *c);
    if (errlen)
        err[0] = '\0';
    if (!c || !(c->params = cd_params_create())) {
        snprintf(err, errlen, "out of memory");
        free(c);
        return NULL;
    }
    cd_params_log_lookups(c->params); /* what the model reads: cutdrive params lists it */
    if (cd_params_load_file(c->params, path, err, errlen) != 0)
        goto fail;
    if (cd_params_sections_with_prefix(c->params, "", NULL, 0) == 0) {
        snprintf(err, errlen, "%s: no sections: the case file is empty or holds only comments", path);
        goto fail;
    }
    for (int i = 0; i < n_overrides; i++)
        if (cd_params_set_override(c->params, overrides[i], err, errlen) != 0)
            goto fail;
    if (check_plausible(c->params, err, errlen) != 0 || cd_machine_build(&c->machine, c->params, err, errlen) != 0)
        goto fail;
    cd_solver_defaults(&c->solver);
    if (cd_solver_settings_load(&c->solver, c->params, err, errlen) != 0 || load_run_settings(c, err, errlen) != 0)
        goto fail;
    c->atol = malloc((size_t)c->machine.n_states * sizeof(double));
    c->signal_mean = calloc((size_t)c->machine.n_signals, sizeof(double));
    c->y = malloc((size_t)c->machine.n_states * sizeof(double));
    c->sig = malloc((size_t)c->machine.n_signals * sizeof(double));
    {
        size_t n_step = (size_t)c->machine.n_signals + 1; /* + the RMS current */
        c->run.step_sum = malloc(n_step * sizeof(double));
        c->run.step_min = malloc(n_step * sizeof(double));
        c->run.step_max = malloc(n_step * sizeof(double));
        c->input_start = malloc(((size_t)cd_machine_n_inputs(&c->machine) + 1) * sizeof(double));
    }
    if (!c->atol || !c->signal_mean || !c->y || !c->sig || !c->run.step_sum || !c->run.step_min || !c->run.step_max ||
        !c->input_start) {
        snprintf(err, errlen, "out of memory");
        goto fail;
    }
    cd_machine_initial_state(&c->machine, c->y); /* cd_case_state before any run */
    for (int i = 0; i < cd_machine_n_inputs(&c->machine); i++)
        c->input_start[i] = cd_machine_get_input(&c->machine, i);
    if (cd_machine_atol(&c->machine, c->params, c->atol, err, errlen) != 0)
        goto fail;
    if (cd_replicate_rule_read(c->params, &c->rule, err, errlen) != 0 || check_rule(c, err, errlen) != 0)
        goto fail;
    if (cd_params_check_unused(c->params, err, errlen) != 0)
        goto fail;
    return c;
fail:
    cd_case_destroy(c);
    return NULL;
}

int cd_case_n_states(const cd_case *c) { return c->machine.n_states; }
const char *cd_case_state_name(const cd_case *c, int i)
{
    return i >= 0 && i < c->machine.n_states ? c->machine.state_name[i] : NULL;
}
const char *cd_case_state_unit(const cd_case *c, int i)
{
    return i >= 0 && i < c->machine.n_states ? c->machine.state_unit[i] : NULL;
}
void cd_case_initial_state(const cd_case *c, double *y) { cd_machine_initial_state(&c->machine, y); }
int cd_case_rhs(cd_case *c, double t, const double *y, double *ydot)
{
    return cd_machine_rhs(t, y, ydot, &c->machine);
}
void cd_case_start_cutting(cd_case *c, const double *y) { cd_machine_start_cutting(&c->machine, y); }

const cd_drivetrain *cd_case_drivetrain(const cd_case *c) { return c->machine.drivetrain; }
const double *cd_case_state(const cd_case *c) { return c->y; }
int cd_case_has_section(const cd_case *c, const char *section) { return cd_params_has_section(c->params, section); }
const cd_params *cd_case_params(const cd_case *c) { return c->params; }

int cd_case_heads(const cd_case *c, int *head_dof, int *pick_passes)
{
    for (int h = 0; h < c->machine.n_heads; h++)
        head_dof[h] = c->machine.head_dof[h], pick_passes[h] = c->machine.pick_passes[h];
    return c->machine.n_heads;
}

int cd_case_jacobian(cd_case *c, double t, const double *y, double *jac)
{
    int n = c->machine.n_states, rc;
    double *ydot = malloc((size_t)n * sizeof(double));
    if (!ydot)
        return -1;
    memset(jac, 0, (size_t)n * (size_t)n * sizeof(double));
    rc = cd_machine_rhs(t, y, ydot, &c->machine);
    if (rc == 0)
        rc = cd_machine_jac(t, y, ydot, jac, n, &c->machine);
    free(ydot);
    return rc;
}
/* the right-hand side and the signals at a fixed t, as numdiff differentiates them */
typedef struct at_time {
    cd_case *c;
    double t;
} at_time;

static int rhs_at(void *ctx, const double *y, double *ydot)
{
    const at_time *a = ctx;
    return cd_machine_rhs(a->t, y, ydot, &a->c->machine);
}

static int signals_at(void *ctx, const double *y, double *sig)
{
    const at_time *a = ctx;
    cd_case_signals(a->c, a->t, y, sig);
    return 0;
}

/* f of the case differentiated at a copy of y (numdiff moves its inputs) */
static int linearise(cd_case *c, double t, const double *y, cd_numdiff_fn f, int n_out, double *jac)
{
    int n = c->machine.n_states, rc;
    double *x = malloc((size_t)n * sizeof *x);
    at_time a = {c, t};
    if (!x)
        return -1;
    memcpy(x, y, (size_t)n * sizeof *x);
    rc = cd_numdiff_jacobian(f, &a, n, x, n_out, jac, n_out);
    free(x);
    return rc;
}

int cd_case_linearisation(cd_case *c, double t, const double *y, double *jac)
{
    return linearise(c, t, y, rhs_at, c->machine.n_states, jac);
}

int cd_case_signal_linearisation(cd_case *c, double t, const double *y, double *jac)
{
    return linearise(c, t, y, signals_at, c->machine.n_signals, jac);
}

int cd_case_n_signals(const cd_case *c) { return c->machine.n_signals; }
const char *cd_case_signal_name(const cd_case *c, int i)
{
    return i >= 0 && i < c->machine.n_signals ? c->machine.signal_name[i] : NULL;
}
const char *cd_case_signal_unit(const cd_case *c, int i)
{
    return i >= 0 && i < c->machine.n_signals ? c->machine.signal_unit[i] : NULL;
}
int cd_case_find_state(const cd_case *c, const char *name)
{
    for (int i = 0; name && i < c->machine.n_states; i++)
        if (strcmp(c->machine.state_name[i], name) == 0)
            return i;
    return -1;
}
int cd_case_find_signal(const cd_case *c, const char *name)
{
    /* the trace's rule, so that what the trace takes and what the library finds cannot differ */
    return cd_trace_find_signal(name, c->machine.n_signals, c->machine.signal_name, c->machine.signal_unit);
}
void cd_case_signals(cd_case *c, double t, const double *y, double *sig)
{
    cd_machine_signals(&c->machine, t, y, sig);
}

int cd_case_param_value(const cd_case *c, const char *key, double *value)
{
    char norm[256], err[256];
    const char *dot;
    if (cd_params_normalise_key(key, norm, sizeof norm) != 0 || !(dot = strrchr(norm, '.')))
        return 1;
    norm[dot - norm] = '\0';
    return cd_params_peek_double(c->params, norm, dot + 1, CD_PARAM_ANY, value, err, sizeof err); /* a study's read, not the model's */
}

const char *cd_case_notes(const cd_case *c) { return cd_params_notes(c->params); }

size_t cd_case_dump_params(const cd_case *c, char *buf, size_t buflen)
{
    return cd_params_dump(c->params, buf, buflen);
}

int cd_case_n_params(const cd_case *c)
{
    size_t n = cd_params_n_lookups(c->params);
    return cd_params_log_complete(c->params) && n <= (size_t)INT_MAX ? (int)n : -1;
}

int cd_case_param(const cd_case *c, int i, cd_param_use *out)
{
    cd_params_lookup l;
    if (i < 0 || cd_params_lookup_at(c->params, (size_t)i, &l) != 0)
        return -1;
    out->section = l.section;
    out->key = l.key;
    out->value = l.value;
    out->default_value = l.default_value;
    out->where = l.where;
    out->required = l.required;
    return 0;
}

unsigned long long cd_case_inputs_hash(const cd_case *c)
{
    unsigned long long h = (unsigned long long)cd_params_inputs_hash(c->params);
    /* the version stays 0.1.0 across commits: the build id (a hash of the sources) does not */
    for (const char *v = CUTDRIVE_VERSION "+" CUTDRIVE_BUILD_ID; *v; v++)
        h = (h ^ (unsigned char)*v) * 1099511628211ULL;
    return h;
}

void cd_case_solver_description(const cd_case *c, char *buf, size_t buflen)
{
    char method[64]; /* a one-step method has a table, not a varying order */
    if (c->solver.method == CD_METHOD_ESDIRK)
        snprintf(method, sizeof method, "esdirk %s", cd_esdirk_table_name(c->solver.esdirk_table));
    else
        snprintf(method, sizeof method, "%s max order %d", cd_method_name(c->solver.method), c->solver.max_order);
    snprintf(buf, buflen, "%s, rtol %g, %s linear solver, %s Jacobian, sample interval %g s", method, c->solver.rtol,
             cd_linsol_name(c->solver.linear_solver),
             c->solver.analytic_jacobian ? "analytic" : "difference-quotient", c->sample_dt);
}

int cd_case_has_summary_key(const cd_case *c, const char *key)
{
    cd_summary none;
    double v;
    memset(&none, 0, sizeof none);
    return cd_summary_get(&none, key, &v) == 0 || cd_machine_has_extra_key(&c->machine, key) || cd_run_end_has_key(&c->end, key);
}

void cd_case_replicate_rule(const cd_case *c, cd_replicate_rule *rule) { *rule = c->rule; }

int cd_case_replicate_override(const cd_case *c, int i, char *buf, size_t buflen, unsigned long long *seed0)
{
    double seed = c->machine.rock_seed;
    if (isnan(seed) || !(c->machine.t_cut < c->duration_s) || i < 0) { /* every replicate would be the same run */
        snprintf(buf, buflen, "the case has no rock-strength scatter to replicate (a pick load's [cutting] seed, cutting within "
                 "the run)");
        return -1;
    }
    if (seed0)
        *seed0 = (unsigned long long)seed;
    /* the key cutting_load.c reads the seed from; the case checks the sum as it checks any seed */
    snprintf(buf, buflen, "cutting.seed=%llu", (unsigned long long)seed + (unsigned long long)i);
    return 0;
}

void cd_case_drive_description(const cd_case *c, char *buf, size_t buflen)
{
    cd_machine_describe(&c->machine, buf, buflen);
}

static double now_s(void) { return cd_wall_clock_s(); }

static run_plan plan_run(const cd_case *c)
{
    run_plan pl;
    pl.t_end = c->duration_s;
    pl.t_cut = c->machine.t_cut;
    pl.n_samples = lround(floor(pl.t_end / c->sample_dt + 1e-9)) + 1;
    pl.final_sample = c->end.kind == CD_END_VOLUME && pl.t_end - (double)(pl.n_samples - 1) * c->sample_dt > 1e-9 * c->sample_dt;
    pl.on_root = c->end.kind == CD_END_REVOLUTIONS;
    return pl;
}

/* The root that ends a revolutions run (cd_ode.root). */
static int revolutions_root(double t, const double *y, double *g, void *user)
{
    const cd_case *c = user;
    (void)t;
    *g = cd_run_end_root(&c->end, &c->machine, y);
    return isfinite(*g) ? 0 : -1;
}

/* Once cutting runs, no step may be longer than a fraction of the shortest pick ramp. */
static void limit_step_for_cutting(cd_case *c, cd_solver *s, double t, const double *y)
{
    cd_machine *m = &c->machine;
    double w_head, ramp_time;
    cd_machine_signals(m, t, y, c->sig);
    w_head = c->sig[m->map.head_speed];
    if (w_head > 0.0 && isfinite(m->min_ramp_rad)) {
        ramp_time = m->min_ramp_rad / w_head;
        if (c->solver.hmax <= 0.0 || ramp_time / c->ramp_steps < c->solver.hmax)
            cd_solver_set_hmax(s, ramp_time / c->ramp_steps);
    }
}

#define SNAP_S 1e-12 /* an event this close to an output time is taken at it */

/* Advances the solver from *t to t_next. It stops exactly at every input event on the way
 * (ramp end, cut start, load step, switching edges), never stepping across one, and restarts
 * the integrator where the machine says the inputs jump or kink. 0 at t_next; 1 stopped
 * earlier at the run's end (the revolutions root: *t its time); -1 failed. */
static int advance_to(cd_case *c, cd_solver *s, const run_plan *pl, double *t, double t_next,
                      double *y, char *err, size_t errlen)
{
    cd_machine *m = &c->machine;
    while (*t < t_next) {
        double ev = cd_machine_next_event(m, *t), stop = ev <= t_next + SNAP_S ? ev : t_next;
        double tstop = fmin(ev, pl->t_end);
        int flags, rc;
        if (stop - *t > SNAP_S && (rc = cd_solver_advance(s, stop, tstop, y, err, errlen)) != 0) {
            if (rc < 0)
                return -1;
            *t = cd_solver_time(s);
            return 1;
        }
        *t = stop;
        if (stop != ev)
            continue;
        flags = cd_machine_event(m, stop, y);
        if ((flags & CD_EVENT_RESTART) && cd_solver_reinit(s, stop, y, err, errlen) != 0)
            return -1;
        if (flags & CD_EVENT_CUT_STARTED)
            limit_step_for_cutting(c, s, stop, y);
    }
    return 0;
}

/* The drivetrain's energy balance over the run: the work put in at the motor shaft (and by the
 * hydraulic motor of machine B) against the work taken out at the heads, the damping losses and
 * the changes of kinetic and spring energy. The flows are integrated exactly or on the output
 * grid, so a grid too coarse for the dynamics (an absurd load, a tiny gear ratio) shows here. */
static void check_energy_balance(const cd_case *c, cd_summary *out)
{
    double hm = 0.0, in, taken, scale, off;
    if (cd_summary_get(out, "energy_hm_J", &hm) != 0 || !isfinite(hm))
        hm = 0.0;
    in = out->energy_airgap_J + hm;
    /* machine A's motor friction and windage act on the rotor, inside the air gap's work */
    double friction = isfinite(out->energy_friction_J) ? out->energy_friction_J : 0.0;
    taken = friction + out->energy_heads_J + out->energy_damping_J + out->delta_kinetic_J + out->delta_spring_J;
    scale = fmax(fabs(in), fabs(friction) + fabs(out->energy_heads_J) + fabs(out->energy_damping_J) +
                               fabs(out->delta_kinetic_J) + fabs(out->delta_spring_J));
    if (!(scale > 0.0))
        return;
    off = (in - taken) / scale;
    if (!isfinite(off) || fabs(off) > c->balance_tol)
        snprintf(out->warning, sizeof out->warning,
                 "energy balance off by %.3g %% (shaft work %.6g J, taken out %.6g J; [checks] energy_balance_tol = %g): "
                 "a finer [run] sample_interval_s or a plausible case",
                 100.0 * off, in, taken, c->balance_tol);
}

/* A head that stalls while cutting is held by the load model, not reversed: the run finishes, but
 * its figures are those of a stalled drive, never an ok result. */
static void check_stall(const cd_case *c, const run_plan *pl, cd_summary *out)
{
    double v = out->mean_head_speed_rad_s; /* the mean: torsional ringing dips below zero in a healthy cut */
    if (out->warning[0] || !(pl->t_cut < pl->t_end))
        return;
    if (isfinite(v) && v < c->stall_speed)
        snprintf(out->warning, sizeof out->warning,
                 "stalled: the mean head speed while cutting is %.3g rad/s (below [checks] stall_head_speed_rad_s = %g)", v,
                 c->stall_speed);
}

static void fill_solver_stats(const cd_solver *s, cd_summary *out)
{
    cd_solver_stats st;
    cd_solver_get_stats(s, &st);
    out->steps = st.steps;
    out->rhs_evals = st.rhs_evals;
    out->lin_setups = st.lin_setups;
    out->jac_evals = st.jac_evals;
    out->nonlin_iters = st.nonlin_iters;
    out->nonlin_fails = st.nonlin_fails;
    out->err_test_fails = st.err_fails;
    out->solver_wall_s = st.wall_s;
}

/* ---- the run, in pieces: cd_case_run and the stepping API are the same code ---- */

#define RUN_NOT_BEGUN "no run under way (cd_case_begin starts one)"

/* Drops what a run holds (its solver, its trace: closed with `failure` as its last comment). */
static void run_release(cd_case *c, const char *failure, char *err, size_t errlen)
{
    run_state *r = &c->run;
    int rc = 0;
    if (r->tr)
        rc = cd_trace_close(r->tr, failure, err, errlen);
    r->tr = NULL;
    cd_solver_destroy(r->s);
    r->s = NULL;
    r->begun = 0;
    if (rc != 0 && r->status == CD_OK)
        r->status = CD_ERR_IO;
}

/* The machine's inputs back at the case's values: every run starts from the case as loaded. */
static void restore_inputs(cd_case *c)
{
    for (int i = 0; i < cd_machine_n_inputs(&c->machine); i++)
        if (cd_machine_get_input(&c->machine, i) != c->input_start[i])
            cd_machine_set_input(&c->machine, i, c->input_start[i], 0.0);
}

cd_status cd_case_begin(cd_case *c, const cd_run_options *opt, char *err, size_t errlen)
{
    static const cd_run_options no_options = {NULL, NULL, 1, NULL, 0};
    cd_machine *m = &c->machine;
    run_state *r = &c->run;
    double w_set;
    char ignored[64];
    if (r->begun) /* a run left unfinished: dropped */
        run_release(c, "abandoned: another run of the case began", ignored, sizeof ignored);
    if (!opt)
        opt = &no_options;
    if (errlen)
        err[0] = '\0';
    r->begun = 1;
    r->wall_t0 = now_s();
    r->pl = plan_run(c);
    r->ode = (cd_ode){m->n_states, cd_machine_rhs, cd_machine_jac, m->n_quad, cd_machine_quad, m, m->quad_jumps,
                      r->pl.on_root ? revolutions_root : NULL, c};
    r->t_now = r->t_sample = 0.0;
    memset(r->energy, 0, sizeof r->energy);
    r->k = 0;
    r->ended = r->ended_on_root = 0;
    r->status = CD_OK;
    r->err[0] = '\0';
    r->step_n = 0;
    r->window_from = metrics_start(c);
    w_set = m->w_startup * (1.0 - c->startup_tol);
    cd_metrics_free(&c->metrics);
    if (cd_metrics_init(&c->metrics, &m->map, m->n_signals, m->n_quad, c->sample_dt, r->window_from, r->pl.t_cut, w_set,
                        m->f_min_Hz, opt->probes, opt->n_probes) != 0) {
        snprintf(r->err, sizeof r->err, "out of memory");
        r->status = CD_ERR_MEMORY;
    } else if (opt->trace_path && !(r->tr = cd_trace_open(opt->trace_path, opt->trace_columns, opt->trace_every,
                                                          m->n_signals, m->signal_name, m->signal_unit, r->err,
                                                          sizeof r->err))) {
        r->status = CD_ERR_IO;
    } else {
        cd_machine_initial_state(m, c->y);
        cd_machine_begin_run(m, c->y);
        restore_inputs(c);
        if (!(r->s = cd_solver_create(&r->ode, &c->solver, c->atol, 0.0, c->y, r->err, sizeof r->err)))
            r->status = CD_ERR_SOLVER;
    }
    if (r->status != CD_OK)
        snprintf(err, errlen, "%s", r->err);
    return r->status;
}

/* The latest cd_case_advance's statistics (cd_case_step_statistics) take sample v[0..n-1] and
 * the RMS current. The first sample sets them, so the loop over the rest has no branch on the
 * count. A NaN propagates into min and max. */
static void add_step_sample(run_state *r, const double *v, int n, double rms)
{
    double *restrict sum = r->step_sum, *restrict mn = r->step_min, *restrict mx = r->step_max;
    if (r->step_n == 0) {
        memcpy(sum, v, (size_t)n * sizeof(double));
        memcpy(mn, v, (size_t)n * sizeof(double));
        memcpy(mx, v, (size_t)n * sizeof(double));
        sum[n] = mn[n] = mx[n] = rms;
    } else {
        for (int i = 0; i < n; i++) {
            double x = v[i];
            sum[i] += x;
            mn[i] = mn[i] <= x ? mn[i] : x;
            mx[i] = mx[i] >= x ? mx[i] : x;
        }
        sum[n] += rms;
        mn[n] = mn[n] <= rms ? mn[n] : rms;
        mx[n] = mx[n] >= rms ? mx[n] : rms;
    }
    r->step_n++;
}

/* Output sample k at t (the grid's, or the run's end between two grid times when last: it then
 * stands for its share of a grid interval): the metrics, the trace, the trip check. */
static void record_sample(cd_case *c, long k, double t, int last)
{
    cd_machine *m = &c->machine;
    run_state *r = &c->run;
    double w = last ? (t - (double)(k - 1) * c->sample_dt) / c->sample_dt : 1.0;
    int need_energy;
    cd_machine_signals(m, t, c->y, c->sig);
    /* the integrals where the metrics use them: the window's start (and the run's end,
     * fill_figures) */
    need_energy = cd_metrics_window_starts(&c->metrics, t);
    if (need_energy)
        cd_solver_get_quad(r->s, r->energy);
    cd_metrics_add_part(&c->metrics, t, w, c->sig, need_energy ? r->energy : NULL);
    if (r->step_stats)
        add_step_sample(r, c->sig, m->n_signals, c->metrics.rms_last);
    r->k = k + 1;
    if (r->tr && cd_trace_write(r->tr, t, c->sig, r->err, sizeof r->err) != 0) {
        r->status = CD_ERR_IO;
        return;
    }
    r->t_sample = t;
    if (cd_machine_check_trip(m, t, c->sig, r->err, sizeof r->err)) {
        r->status = CD_ERR_TRIPPED; /* the sample at the trip is the trace's last */
        return;
    }
    if (last)
        r->ended = 1;
}

/* The run's end on its grid's last sample: a revolutions run that gets there has not turned
 * its revolutions. */
static void end_on_grid(cd_case *c)
{
    run_state *r = &c->run;
    r->ended = 1;
    if (r->pl.on_root && !r->ended_on_root) {
        snprintf(r->err, sizeof r->err, "the heads turned %.6g of [cutting] revolutions = %g by [run] max_duration_s = %g s",
                 cd_machine_heads_turned(&c->machine, c->y) / CD_TWO_PI, c->end.revolutions, r->pl.t_end);
        r->status = CD_ERR_BUDGET;
    }
}

/* Integrates to t (an output time, or a communication point between two) and, when the run's
 * revolutions end on the way, takes its last sample there. */
static void integrate_to(cd_case *c, double t)
{
    run_state *r = &c->run;
    int rc;
    if (r->k > 0 && (rc = advance_to(c, r->s, &r->pl, &r->t_now, t, c->y, r->err, sizeof r->err)) != 0) {
        if (rc < 0)
            r->status = strstr(r->err, "budget") ? CD_ERR_BUDGET : CD_ERR_SOLVER;
        else {
            r->ended_on_root = 1; /* the heads have turned the run's revolutions */
            record_sample(c, r->k, r->t_now, 1);
        }
    }
}

/* cd_case_advance, with or without the step statistics */
static cd_status advance(cd_case *c, double t_target, int step_stats, char *err, size_t errlen)
{
    run_state *r = &c->run;
    if (errlen)
        err[0] = '\0';
    if (!r->begun) {
        snprintf(err, errlen, RUN_NOT_BEGUN);
        return CD_ERR_INPUT;
    }
    r->step_n = 0;
    r->step_stats = step_stats;
    if (isnan(t_target)) {
        snprintf(err, errlen, "cannot advance the run to t = NaN");
        return CD_ERR_INPUT;
    }
    while (r->status == CD_OK && !r->ended) {
        long k = r->k;
        double t = (double)k * c->sample_dt;
        if (k >= r->pl.n_samples) {
            if (!r->pl.final_sample) {
                end_on_grid(c);
                break;
            }
            t = r->pl.t_end; /* the volume is cut between two grid times */
        }
        if (t > t_target + SNAP_S)
            break;
        if (k == 0 && r->pl.t_cut <= 0.0)
            limit_step_for_cutting(c, r->s, t, c->y);
        integrate_to(c, t);
        if (r->status == CD_OK && !r->ended)
            record_sample(c, k, t, k >= r->pl.n_samples);
    }
    /* a communication point between two output samples: the state there, no sample */
    if (r->status == CD_OK && !r->ended && t_target > r->t_now + SNAP_S)
        integrate_to(c, fmin(t_target, r->pl.t_end));
    if (r->status != CD_OK)
        snprintf(err, errlen, "%s", r->err);
    return r->status;
}

/* The summary's figures from the metrics so far (cd_case_run's, at the end). */
static void fill_figures(cd_case *c, cd_summary *out)
{
    cd_machine *m = &c->machine;
    run_state *r = &c->run;
    out->t_end_s = r->t_sample;
    if (r->s) { /* the integrals where the run stands: its last sample, a trip or a failure */
        cd_solver_get_quad(r->s, r->energy);
        cd_metrics_set_energy(&c->metrics, cd_solver_time(r->s), r->energy);
    }
    if (c->metrics.sum) {
        cd_metrics_finish(&c->metrics, out);
        for (int i = 0; i < m->n_signals; i++)
            c->signal_mean[i] = c->metrics.n_window ? c->metrics.sum[i] / c->metrics.w_window : NAN;
        out->signal_mean = c->signal_mean;
        cd_machine_finish_summary(m, &c->metrics, out);
        cd_run_end_figures(&c->end, m, c->y, out);
        if (r->pl.t_cut < r->pl.t_end && m->cut_rate_m3_s > 0.0) {
            double rate = m->cut_rate_m3_s;
            out->specific_energy_kWh_m3 = out->mean_electrical_power_W / rate / 3.6e6;
            out->output_m3_h = rate * 3600.0;
        } else {
            out->specific_energy_kWh_m3 = NAN;
            out->output_m3_h = NAN;
        }
    }
    out->metrics_from_s = r->window_from;
}

void cd_case_summary_so_far(cd_case *c, cd_summary *out)
{
    memset(out, 0, sizeof *out);
    if (!c->run.begun) {
        out->status = CD_ERR_INPUT;
        snprintf(out->message, sizeof out->message, RUN_NOT_BEGUN);
        return;
    }
    if (c->run.s)
        fill_solver_stats(c->run.s, out);
    fill_figures(c, out);
    out->status = c->run.status;
    out->wall_s = now_s() - c->run.wall_t0;
}

cd_status cd_case_finish(cd_case *c, cd_summary *out, char *err, size_t errlen)
{
    run_state *r = &c->run;
    char close_err[256] = "";
    memset(out, 0, sizeof *out);
    if (errlen)
        err[0] = '\0';
    if (!r->begun) {
        snprintf(err, errlen, RUN_NOT_BEGUN);
        out->status = CD_ERR_INPUT;
        snprintf(out->message, sizeof out->message, "%s", err);
        return CD_ERR_INPUT;
    }
    if (r->s)
        fill_solver_stats(r->s, out);
    fill_figures(c, out);
    {
        cd_status before = r->status;
        /* a trace of a run stopped early says so (a co-simulation that ends before the case) */
        run_release(c, before != CD_OK ? r->err : r->ended ? NULL : "stopped before the run's end", close_err,
                    sizeof close_err);
        if (before == CD_OK && r->status != CD_OK)
            snprintf(r->err, sizeof r->err, "%s", close_err);
    }
    if (r->status == CD_OK && r->ended) { /* a run stopped early is no whole run to check */
        check_energy_balance(c, out);
        check_stall(c, &r->pl, out);
    }
    out->wall_s = now_s() - r->wall_t0;
    out->status = r->status;
    if (r->status != CD_OK) {
        snprintf(out->message, sizeof out->message, "%s", r->err);
        snprintf(err, errlen, "%s", r->err);
    }
    return r->status;
}

cd_status cd_case_run(cd_case *c, const cd_run_options *opt, cd_summary *out, char *err, size_t errlen)
{
    if (cd_case_begin(c, opt, err, errlen) == CD_OK)
        advance(c, INFINITY, 0, err, errlen);
    return cd_case_finish(c, out, err, errlen);
}

cd_status cd_case_advance(cd_case *c, double t_target, char *err, size_t errlen)
{
    return advance(c, t_target, 1, err, errlen);
}

double cd_case_time(const cd_case *c) { return c->run.t_now; }
double cd_case_end_time(const cd_case *c) { return c->duration_s; }
int cd_case_ended(const cd_case *c) { return c->run.ended || c->run.status != CD_OK; }

void cd_case_current_signals(cd_case *c, double *sig)
{
    cd_machine_signals(&c->machine, c->run.t_now, c->y, sig);
}

double cd_case_rms_current(const cd_case *c) { return c->run.k > 0 ? c->metrics.rms_last : NAN; }

long cd_case_step_statistics(const cd_case *c, double *mean, double *min, double *max)
{
    const run_state *r = &c->run;
    for (int i = 0; r->step_n > 0 && i <= c->machine.n_signals; i++) {
        mean[i] = r->step_sum[i] / (double)r->step_n;
        min[i] = r->step_min[i];
        max[i] = r->step_max[i];
    }
    return r->step_n;
}

/* ---- co-simulation inputs ---- */

int cd_case_n_inputs(const cd_case *c) { return cd_machine_n_inputs(&c->machine); }

const char *cd_case_input_name(const cd_case *c, int i)
{
    const cd_input_def *d = cd_machine_input(&c->machine, i);
    return d ? d->name : NULL;
}

const char *cd_case_input_unit(const cd_case *c, int i)
{
    const cd_input_def *d = cd_machine_input(&c->machine, i);
    return d ? d->unit : NULL;
}

const char *cd_case_input_description(const cd_case *c, int i)
{
    const cd_input_def *d = cd_machine_input(&c->machine, i);
    return d ? d->description : NULL;
}

int cd_case_input_range(const cd_case *c, int i, double *min, double *max)
{
    const cd_input_def *d = cd_machine_input(&c->machine, i);
    if (!d)
        return -1;
    *min = d->min;
    *max = d->max;
    return 0;
}

int cd_case_find_input(const cd_case *c, const char *name)
{
    for (int i = 0; name && i < cd_case_n_inputs(c); i++)
        if (strcmp(cd_case_input_name(c, i), name) == 0)
            return i;
    return -1;
}

double cd_case_input_value(const cd_case *c, int i)
{
    return cd_machine_input(&c->machine, i) ? cd_machine_get_input(&c->machine, i) : NAN;
}

double cd_case_input_start(const cd_case *c, int i)
{
    return cd_machine_input(&c->machine, i) ? c->input_start[i] : NAN;
}

cd_status cd_case_set_input(cd_case *c, int i, double value, char *err, size_t errlen)
{
    run_state *r = &c->run;
    const cd_input_def *d = cd_machine_input(&c->machine, i);
    int flags;
    if (errlen)
        err[0] = '\0';
    if (!d) {
        snprintf(err, errlen, "no input %d: the case has %d", i, cd_case_n_inputs(c));
        return CD_ERR_INPUT;
    }
    if (!(value >= d->min && value <= d->max)) {
        snprintf(err, errlen, "input %s = %g %s is outside its range %g .. %g", d->name, value, d->unit, d->min, d->max);
        return CD_ERR_INPUT;
    }
    if (!r->begun) {
        snprintf(err, errlen, "input %s is set during a run (after cd_case_begin; before it, its parameter is the "
                 "case's)", d->name);
        return CD_ERR_INPUT;
    }
    if (value == cd_machine_get_input(&c->machine, i))
        return CD_OK; /* unchanged: nothing jumps, the integrator goes on */
    if (r->status != CD_OK) {
        snprintf(err, errlen, "the run has failed: %s", r->err);
        return r->status;
    }
    flags = cd_machine_set_input(&c->machine, i, value, r->t_now);
    if (r->s && (flags & CD_EVENT_RESTART) && cd_solver_reinit(r->s, r->t_now, c->y, r->err, sizeof r->err) != 0) {
        r->status = CD_ERR_SOLVER;
        snprintf(err, errlen, "%s", r->err);
        return r->status;
    }
    return CD_OK;
}

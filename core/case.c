/* case: the public API of cutdrive.h around a loaded case — a parameter set checked for
 * plausibility and built into a machine, the run's settings, what the case tells of itself
 * (states, signals, parameters, solver, replicates) and its co-simulation inputs. The run loop is
 * case_stepping.c, the linearisations case_linearise.c, the bundle case_bundle.c; the struct
 * they share is case_internal.h. */
#include "cutdrive.h"

#include "cutdrive_build_id.h"

#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "case_internal.h"
#include "case_view.h"
#include "machine.h"
#include "params.h"
#include "replicates.h"
#include "run_end.h"
#include "solver.h"
#include "trace.h"

#ifndef CUTDRIVE_VERSION
#define CUTDRIVE_VERSION "unknown"
#endif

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
        cd_case_run_release(c, "abandoned: the case was destroyed before its run ended", ignored, sizeof ignored);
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
        cd_params_log_default(p, "run", "metrics_from_s", cd_case_metrics_start(c));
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
    {"run", "duration_s", 0.0, CD_RUN_LONGEST_S, "s: one run is a cutting cycle, a study runs many"},
    {"run", "max_duration_s", 0.0, CD_RUN_LONGEST_S, "s: one run is a cutting cycle, a study runs many"},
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

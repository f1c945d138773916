/* summary_table: text table of a run and the published-versus-simulated comparison. */
#include "summary_table.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "params.h"
#include "result_table.h"

/* The figures as the tables show them: the `shown` ones of cutdrive.h's one list, in its order. */
static const struct { const char *label, *key, *unit; double scale; const char *fmt; int shown; } figures[] = {
#define FIGURE_(key, label, unit, scale, fmt, shown) {label, #key, unit, scale, fmt, shown},
    CD_SUMMARY_FIGURES(FIGURE_)
#undef FIGURE_
};
#define N_FIGURES (sizeof figures / sizeof figures[0])

static double figure(const cd_summary *s, size_t i)
{
    double v = NAN;
    cd_summary_get(s, figures[i].key, &v);
    return v * figures[i].scale;
}

void cd_print_summary_table(FILE *f, const cd_case *c, const cd_summary *s)
{
    char solver[256], drive[256];
    cd_case_solver_description(c, solver, sizeof solver);
    cd_case_drive_description(c, drive, sizeof drive);
    fprintf(f, "cutdrive %s — run %s (t = 0 .. %.3f s, metrics from %.3f s)\n", cd_version(),
            cd_status_str((cd_status)s->status), s->t_end_s, s->metrics_from_s);
    fprintf(f, "  drive: %s\n", drive);
    if (s->status != CD_OK)
        fprintf(f, "  reason: %s\n", s->message);
    for (size_t i = 0; i < N_FIGURES; i++) {
        double v;
        if (!figures[i].shown)
            continue;
        v = figure(s, i);
        fprintf(f, "  %-34s ", figures[i].label);
        if (isfinite(v))
            fprintf(f, figures[i].fmt, v);
        else
            fprintf(f, "%10s", "n/a");
        /* a person reads speeds in rpm too (the tables and JSON keep SI) */
        if (strcmp(figures[i].unit, "rad/s") == 0 && isfinite(v))
            fprintf(f, " %s  (%.1f rpm)\n", figures[i].unit, v * 60.0 / (2.0 * 3.14159265358979323846));
        else
            fprintf(f, " %s\n", figures[i].unit);
    }
    for (int i = 0; i < s->n_extra; i++)
        fprintf(f, "  %-34s %10.5g\n", s->extra[i].key, s->extra[i].value);
    fprintf(f, "  solver: %s\n", solver);
    fprintf(f, "  steps %ld, RHS evaluations %ld, linear-solver setups %ld, Jacobians %ld, "
               "error-test failures %ld, samples %ld, wall %.1f ms (solver %.1f ms)\n",
            s->steps, s->rhs_evals, s->lin_setups, s->jac_evals, s->err_test_fails, s->samples,
            1e3 * s->wall_s, 1e3 * s->solver_wall_s);
}

/* The statistics as the tables show them, in cutdrive.h's one order. */
#define STAT_NAME_(name) #name,
static const char *const stat_names[] = {CD_STATISTICS(STAT_NAME_)};
#undef STAT_NAME_
#define N_STATS (sizeof stat_names / sizeof stat_names[0])

static double stat_of(const cd_stats *st, size_t k)
{
#define STAT_VALUE_(name) st->name,
    const double v[] = {CD_STATISTICS(STAT_VALUE_)};
#undef STAT_VALUE_
    return v[k];
}

/* The statistics of the figure called key, or NULL. */
static const cd_stats *stats_of(const cd_replicates *r, const char *key)
{
    for (int k = 0; k < r->n_figures; k++)
        if (strcmp(r->figure[k].key, key) == 0)
            return &r->figure[k].stats;
    return NULL;
}

/* The run's own figures beyond the fixed list (the machine's, the equal-work ones): in r after them. */
static int first_extra(const cd_replicates *r) { return r->n_figures < (int)N_FIGURES ? r->n_figures : (int)N_FIGURES; }

/* "20 replicates ok, seeds 1 .. 20" and, for a sequential rule, the rule and how it stopped. */
static void point_line(const cd_replicate_rule *rule, const cd_replicates *r, char *buf, size_t len)
{
    char words[256] = "";
    if (r->sequential)
        cd_replicate_rule_describe(rule, words, sizeof words);
    snprintf(buf, len, "%d replicates %s, seeds %llu .. %llu%s%s%s", r->n, cd_status_str((cd_status)r->status), r->seed0,
             r->seed0 + (unsigned long long)(r->n > 0 ? r->n - 1 : 0), r->sequential ? " (" : "", words,
             !r->sequential ? "" : r->ci95_reached ? ": interval reached)" : ": capped, interval not reached)");
}

void cd_print_replicates_table(FILE *f, const cd_case *c, const cd_replicate_rule *rule, const cd_replicates *r)
{
    char solver[256], drive[256], words[512];
    cd_case_solver_description(c, solver, sizeof solver);
    cd_case_drive_description(c, drive, sizeof drive);
    point_line(rule, r, words, sizeof words);
    fprintf(f, "cutdrive %s — %s\n", cd_version(), words);
    fprintf(f, "  drive: %s\n", drive);
    if (r->status != CD_OK)
        fprintf(f, "  reason: %s\n", r->message);
    if (r->warning[0])
        fprintf(f, "  warning: %s\n", r->warning);
    fprintf(f, "  %-34s", "");
    for (size_t k = 0; k < N_STATS; k++)
        fprintf(f, " %10s", stat_names[k]);
    fprintf(f, "\n");
    for (size_t i = 0; i < N_FIGURES; i++) {
        const cd_stats *st = stats_of(r, figures[i].key);
        if (!figures[i].shown || !st)
            continue;
        fprintf(f, "  %-34s", figures[i].label);
        for (size_t k = 0; k < N_STATS; k++) {
            double v = stat_of(st, k) * figures[i].scale;
            fputc(' ', f);
            if (isfinite(v))
                fprintf(f, figures[i].fmt, v);
            else
                fprintf(f, "%10s", "n/a");
        }
        fprintf(f, " %s\n", figures[i].unit);
    }
    for (int i = first_extra(r); i < r->n_figures; i++) {
        fprintf(f, "  %-34s", r->figure[i].key);
        for (size_t k = 0; k < N_STATS; k++)
            fprintf(f, " %10.5g", stat_of(&r->figure[i].stats, k));
        fprintf(f, "\n");
    }
    fprintf(f, "  solver: %s\n", solver);
    fprintf(f, "  steps %ld over the replicates, their run times %.1f ms in all\n", r->steps, 1e3 * r->wall_s);
}

/* The header every report table carries: program, case, drive, solver; the resolved parameters
 * (with where each came from) in the CSV. */
static void provenance(cd_table *t, const cd_case *c, const char *case_path)
{
    char line[512];
    cd_table_note(t, "cutdrive %s, case %s", cd_version(), case_path);
    cd_case_drive_description(c, line, sizeof line);
    cd_table_note(t, "drive: %s", line);
    cd_case_solver_description(c, line, sizeof line);
    cd_table_note(t, "solver: %s", line);
    cd_table_params(t, c, "resolved parameters:");
}

int cd_summary_report(const char *dir, const char *name, const cd_case *c, const char *case_path, const cd_summary *s,
                      char *err, size_t errlen)
{
    cd_table t;
    int rc;
    if (cd_table_init(&t, 3) != 0)
        return -1;
    cd_table_head(&t, 0, "figure");
    cd_table_head(&t, 1, "value");
    cd_table_head(&t, 2, "unit");
    provenance(&t, c, case_path);
    for (size_t i = 0; i < N_FIGURES; i++) {
        int r;
        if (!figures[i].shown)
            continue;
        r = cd_table_add_row(&t);
        cd_table_set(&t, r, 0, "%s", figures[i].label);
        cd_table_set_number(&t, r, 1, figure(s, i));
        cd_table_set(&t, r, 2, "%s", figures[i].unit);
    }
    for (int i = 0; i < s->n_extra; i++) {
        int r = cd_table_add_row(&t);
        cd_table_set(&t, r, 0, "%s", s->extra[i].key);
        cd_table_set_number(&t, r, 1, s->extra[i].value);
    }
    rc = cd_table_write(&t, dir, name, case_path, err, errlen);
    cd_table_free(&t);
    return rc;
}

int cd_replicates_report(const char *dir, const char *name, const cd_case *c, const char *case_path, const cd_replicate_rule *rule,
                         const cd_replicates *r, char *err, size_t errlen)
{
    cd_table t;
    char words[512];
    int rc;
    if (cd_table_init(&t, 2 + (int)N_STATS) != 0)
        return -1;
    cd_table_head(&t, 0, "figure");
    cd_table_head(&t, 1, "unit");
    for (size_t k = 0; k < N_STATS; k++)
        cd_table_head(&t, 2 + (int)k, stat_names[k]);
    point_line(rule, r, words, sizeof words);
    cd_table_note(&t, "%s", words);
    provenance(&t, c, case_path);
    for (size_t i = 0; i < N_FIGURES; i++) {
        const cd_stats *st = stats_of(r, figures[i].key);
        int row;
        if (!figures[i].shown || !st)
            continue;
        row = cd_table_add_row(&t);
        cd_table_set(&t, row, 0, "%s", figures[i].label);
        cd_table_set(&t, row, 1, "%s", figures[i].unit);
        for (size_t k = 0; k < N_STATS; k++)
            cd_table_set_number(&t, row, 2 + (int)k, stat_of(st, k) * figures[i].scale);
    }
    for (int i = first_extra(r); i < r->n_figures; i++) {
        int row = cd_table_add_row(&t);
        cd_table_set(&t, row, 0, "%s", r->figure[i].key);
        for (size_t k = 0; k < N_STATS; k++)
            cd_table_set_number(&t, row, 2 + (int)k, stat_of(&r->figure[i].stats, k));
    }
    rc = cd_table_write(&t, dir, name, case_path, err, errlen);
    cd_table_free(&t);
    return rc;
}

typedef struct target {
    char name[64], metric[64], description[160];
    double published, tol_rel, tol_abs;
    int at_least; /* the published figure is a lower bound ("above 2000 N m") */
    int probe; /* index into probes, or -1 for a summary metric */
} target;

struct cd_targets {
    target *t;
    int n;
    cd_probe *probes;
    int n_probes;
};

void cd_targets_free(cd_targets *t)
{
    if (!t)
        return;
    free(t->t);
    free(t->probes);
    free(t);
}

cd_probe *cd_targets_probes(cd_targets *t, int *n)
{
    *n = t->n_probes;
    return t->probes;
}

static int load_target(cd_params *p, const char *sec, const cd_case *c, target *tg, cd_probe *probes,
                       int *n_probes, char *err, size_t errlen)
{
    static const char *const stats[] = {"mean", "max", "min", "amplitude", "absmax", NULL};
    const char *metric = NULL, *signal = NULL, *desc = "";
    int stat = 0;
    snprintf(tg->name, sizeof tg->name, "%s", sec + strlen("target "));
    tg->tol_rel = 0.0;
    tg->tol_abs = 0.0;
    tg->at_least = 0;
    if (cd_params_get_double_req(p, sec, "published", CD_PARAM_ANY, &tg->published, err, errlen) != 0 ||
        cd_params_get_double(p, sec, "tolerance", CD_PARAM_NONNEGATIVE, &tg->tol_rel, err, errlen) < 0 ||
        cd_params_get_double(p, sec, "tolerance_abs", CD_PARAM_NONNEGATIVE, &tg->tol_abs, err, errlen) < 0 ||
        cd_params_get_string(p, sec, "description", &desc, err, errlen) < 0 ||
        cd_params_get_int(p, sec, "at_least", 0, 1, &tg->at_least, err, errlen) < 0)
        return -1;
    snprintf(tg->description, sizeof tg->description, "%s", desc);
    if (tg->tol_rel == 0.0 && tg->tol_abs == 0.0) {
        cd_params_error(p, sec, NULL, err, errlen, "a target needs 'tolerance' (relative) or 'tolerance_abs'");
        return -1;
    }
    if (cd_params_get_string(p, sec, "metric", &metric, err, errlen) < 0 ||
        cd_params_get_string(p, sec, "signal", &signal, err, errlen) < 0)
        return -1;
    if ((metric != NULL) == (signal != NULL)) {
        cd_params_error(p, sec, NULL, err, errlen, "give exactly one of 'metric' (a summary key) or 'signal'");
        return -1;
    }
    if (metric) {
        if (!cd_case_has_summary_key(c, metric)) {
            cd_params_error(p, sec, "metric", err, errlen, "'%s' is not a summary key", metric);
            return -1;
        }
        snprintf(tg->metric, sizeof tg->metric, "%s", metric);
        tg->probe = -1;
        return 0;
    }
    {
        cd_probe *pr = &probes[*n_probes];
        pr->signal = strcmp(signal, "rms_current") == 0 ? -1 : cd_case_find_signal(c, signal);
        if (pr->signal < 0 && strcmp(signal, "rms_current") != 0) {
            cd_params_error(p, sec, "signal", err, errlen, "'%s' is not a signal of this case", signal);
            return -1;
        }
        if (cd_params_get_choice(p, sec, "stat", stats, &stat, err, errlen) != 0 ||
            cd_params_get_double_req(p, sec, "from_s", CD_PARAM_NONNEGATIVE, &pr->t0, err, errlen) != 0 ||
            cd_params_get_double_req(p, sec, "to_s", CD_PARAM_NONNEGATIVE, &pr->t1, err, errlen) != 0) {
            if (!err[0])
                cd_params_error(p, sec, "stat", err, errlen, "missing 'stat'");
            return -1;
        }
        if (pr->t1 <= pr->t0) {
            cd_params_error(p, sec, "to_s", err, errlen, "the window must end after it starts");
            return -1;
        }
        pr->stat = (cd_stat)stat;
        snprintf(tg->metric, sizeof tg->metric, "%s %s %g-%gs", stats[stat], signal, pr->t0, pr->t1);
        tg->probe = (*n_probes)++;
    }
    return 0;
}

#define MAX_TARGETS 64

cd_targets *cd_targets_load(const char *path, const cd_case *c, char *err, size_t errlen)
{
    cd_params *p = cd_params_create();
    cd_targets *t = calloc(1, sizeof *t);
    const char *secs[MAX_TARGETS + 1];
    size_t n;
    if (!p || !t) {
        snprintf(err, errlen, "out of memory");
        goto fail;
    }
    if (cd_params_load_file(p, path, err, errlen) != 0)
        goto fail;
    n = cd_params_sections_with_prefix(p, "target ", secs, MAX_TARGETS + 1);
    if (n == 0) {
        snprintf(err, errlen, "%s: no [target NAME] sections", path);
        goto fail;
    }
    if (n > MAX_TARGETS) { /* (the 65th would be left unread and called an 'unknown key') */
        snprintf(err, errlen, "%s: more than %d [target NAME] sections", path, MAX_TARGETS);
        goto fail;
    }
    t->t = calloc(n, sizeof *t->t);
    t->probes = calloc(n, sizeof *t->probes);
    if (!t->t || !t->probes) {
        snprintf(err, errlen, "out of memory");
        goto fail;
    }
    for (size_t i = 0; i < n; i++)
        if (load_target(p, secs[i], c, &t->t[i], t->probes, &t->n_probes, err, errlen) != 0)
            goto fail;
    t->n = (int)n;
    if (cd_params_check_unused(p, err, errlen) != 0)
        goto fail;
    cd_params_destroy(p);
    return t;
fail:
    cd_params_destroy(p);
    cd_targets_free(t);
    return NULL;
}

/* One target's comparison: simulated value, difference and tolerance in per cent, verdict. */
static int compare_target(const cd_targets *t, int i, const cd_summary *s, double *sim, double *diff_pct, double *tol_pct)
{
    const target *tg = &t->t[i];
    double diff, tol;
    *sim = NAN;
    if (tg->probe >= 0)
        *sim = t->probes[tg->probe].value;
    else
        cd_summary_get(s, tg->metric, sim);
    diff = *sim - tg->published;
    tol = tg->tol_abs + tg->tol_rel * fabs(tg->published);
    *diff_pct = tg->published != 0.0 ? 100.0 * diff / fabs(tg->published) : NAN;
    *tol_pct = tg->published != 0.0 ? 100.0 * tol / fabs(tg->published) : NAN;
    return isfinite(*sim) && (tg->at_least ? diff >= -tol : fabs(diff) <= tol);
}

int cd_targets_print(FILE *f, const cd_targets *t, const cd_summary *s)
{
    int outside = 0;
    fprintf(f, "\npublished versus simulated\n");
    fprintf(f, "  %-24s %-36s %11s %11s %8s %8s  %s\n", "target", "measured as", "published", "simulated",
            "diff %", "tol %", "verdict");
    for (int i = 0; i < t->n; i++) {
        double sim, diff, tol;
        int ok = compare_target(t, i, s, &sim, &diff, &tol);
        outside += !ok;
        fprintf(f, "  %-24s %-36s %11.4g %11.4g %8.1f %8.1f  %s\n", t->t[i].name, t->t[i].metric, t->t[i].published, sim,
                diff, tol, ok ? "within" : "OUTSIDE");
    }
    return outside;
}

int cd_targets_report(const char *dir, const char *name, const cd_targets *t, const cd_case *c, const char *case_path,
                      const cd_summary *s, char *err, size_t errlen)
{
    static const char *const heads[] = {"target", "measured as", "published", "simulated", "difference (%)", "tolerance (%)", "verdict"};
    cd_table tb;
    int rc;
    if (cd_table_init(&tb, 7) != 0)
        return -1;
    for (int i = 0; i < 7; i++)
        cd_table_head(&tb, i, heads[i]);
    provenance(&tb, c, case_path);
    for (int i = 0; i < t->n; i++) {
        double sim, diff, tol;
        int ok = compare_target(t, i, s, &sim, &diff, &tol), r = cd_table_add_row(&tb);
        cd_table_set(&tb, r, 0, "%s", t->t[i].name);
        cd_table_set(&tb, r, 1, "%s", t->t[i].metric);
        cd_table_set_number(&tb, r, 2, t->t[i].published);
        cd_table_set_number(&tb, r, 3, sim);
        cd_table_set_number(&tb, r, 4, isfinite(diff) ? round(10.0 * diff) / 10.0 : NAN);
        cd_table_set_number(&tb, r, 5, isfinite(tol) ? round(10.0 * tol) / 10.0 : NAN);
        cd_table_set(&tb, r, 6, "%s", ok ? "within" : "OUTSIDE");
    }
    rc = cd_table_write(&tb, dir, name, "published versus simulated", err, errlen);
    cd_table_free(&tb);
    return rc;
}

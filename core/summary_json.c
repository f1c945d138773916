/* summary_json: a run's summary as one JSON object (cutdrive.h, cd_summary_write_json).
 * Non-finite values are written as null, never as nan; strings by cd_json_write_string (text.c). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cutdrive.h"
#include "summary.h"

static void num(FILE *f, const char *key, double v, int last)
{
    fputs("  ", f);
    cd_json_write_string(f, key); /* machine B's keys carry the drivetrain's group names */
    if (isfinite(v))
        fprintf(f, ": %.17g%s\n", v, last ? "" : ","); /* round-trips a double */
    else
        fprintf(f, ": null%s\n", last ? "" : ",");
}

typedef struct summary_field {
    const char *key;
    double v;
} summary_field;

#define FIELD_COUNT_(key, label, unit, scale, fmt, shown) +1
#define MAX_FIELDS (10 CD_SUMMARY_FIGURES(FIELD_COUNT_) + CD_SUMMARY_MAX_EXTRA) /* figures, solver, machine */

static size_t summary_fields(const cd_summary *s, summary_field *out)
{
#define FIELD_(key, label, unit, scale, fmt, shown) {#key, s->key},
    const summary_field fields[] = {
        CD_SUMMARY_FIGURES(FIELD_) /* cutdrive.h: the one list of the figures */
        {"steps", (double)s->steps}, {"rhs_evals", (double)s->rhs_evals}, {"lin_setups", (double)s->lin_setups},
        {"jac_evals", (double)s->jac_evals}, {"nonlin_iters", (double)s->nonlin_iters},
        {"nonlin_fails", (double)s->nonlin_fails}, {"err_test_fails", (double)s->err_test_fails},
        {"samples", (double)s->samples}, {"wall_s", s->wall_s}, {"solver_wall_s", s->solver_wall_s},
    };
#undef FIELD_
    size_t n = sizeof fields / sizeof fields[0];
    for (size_t i = 0; i < n; i++)
        out[i] = fields[i];
    for (int i = 0; i < s->n_extra && i < CD_SUMMARY_MAX_EXTRA; i++) { /* the machine's own figures */
        out[n].key = s->extra[i].key;
        out[n++].v = s->extra[i].value;
    }
    return n;
}

/* Figures renamed for the naming rule, read under their former names for this release. */
static const struct { const char *former, *now; } renamed_figures[] = {
    {"mean_head_load_Nm", "mean_head_load_torque_Nm"}, /* machine B's twin of the common figure */
};

static const char *current_figure_key(const char *key)
{
    for (size_t i = 0; i < sizeof renamed_figures / sizeof renamed_figures[0]; i++)
        if (strcmp(renamed_figures[i].former, key) == 0)
            return renamed_figures[i].now;
    return key;
}

size_t cd_summary_figures(const cd_summary *s, const char **keys, double *values, size_t max)
{
#define FIGURE_(key, label, unit, scale, fmt, shown) {#key, s->key},
    const summary_field fixed[] = {CD_SUMMARY_FIGURES(FIGURE_)};
#undef FIGURE_
    size_t n = 0;
    for (size_t i = 0; i < sizeof fixed / sizeof fixed[0] && n < max; i++, n++)
        keys[n] = fixed[i].key, values[n] = fixed[i].v;
    for (int i = 0; i < s->n_extra && i < CD_SUMMARY_MAX_EXTRA && n < max; i++, n++)
        keys[n] = s->extra[i].key, values[n] = s->extra[i].value;
    return n;
}

int cd_summary_get(const cd_summary *s, const char *key, double *value)
{
    summary_field fields[MAX_FIELDS];
    size_t n = summary_fields(s, fields);
    key = current_figure_key(key);
    for (size_t i = 0; i < n; i++)
        if (strcmp(fields[i].key, key) == 0) {
            *value = fields[i].v;
            return 0;
        }
    return -1;
}

/* The head both objects share: version, status, reason, check, solver, drive. */
static void head(FILE *f, const cd_case *c, int status, const char *message, const char *warning)
{
    char solver[256], drive[256];
    /* every string through cd_json_write_string, the program's own words too: one way */
    fprintf(f, "{\n  \"cutdrive_version\": ");
    cd_json_write_string(f, cd_version());
    fprintf(f, ",\n  \"status\": ");
    cd_json_write_string(f, cd_status_str((cd_status)status));
    fprintf(f, ",\n  \"message\": ");
    cd_json_write_string(f, message);
    fprintf(f, ",\n  \"warning\": ");
    cd_json_write_string(f, warning);
    cd_case_solver_description(c, solver, sizeof solver);
    fprintf(f, ",\n  \"solver\": ");
    cd_json_write_string(f, solver);
    cd_case_drive_description(c, drive, sizeof drive);
    fprintf(f, ",\n  \"drive\": ");
    cd_json_write_string(f, drive);
    fprintf(f, ",\n");
}

int cd_summary_write_json(const cd_case *c, const cd_summary *s, FILE *f)
{
    summary_field fields[MAX_FIELDS];
    size_t n_fields = summary_fields(s, fields);
    head(f, c, s->status, s->message, s->warning);
    for (size_t i = 0; i < n_fields; i++)
        num(f, fields[i].key, fields[i].v, 0);
    fprintf(f, "  \"signals\": {\n");
    for (int i = 0; i < cd_case_n_signals(c); i++) {
        double mean = s->signal_mean ? s->signal_mean[i] : NAN;
        double mn = s->signal_min ? s->signal_min[i] : NAN, mx = s->signal_max ? s->signal_max[i] : NAN;
        char name[128];
        snprintf(name, sizeof name, "%s_%s", cd_case_signal_name(c, i), cd_case_signal_unit(c, i));
        fprintf(f, "    ");
        cd_json_write_string(f, name); /* element names may hold quotes and backslashes */
        fprintf(f, ": {");
        if (isfinite(mean) && isfinite(mn) && isfinite(mx))
            fprintf(f, "\"mean\": %.17g, \"min\": %.17g, \"max\": %.17g, \"amplitude\": %.17g}", mean, mn, mx, mx - mn);
        else
            fprintf(f, "\"mean\": null, \"min\": null, \"max\": null, \"amplitude\": null}");
        fprintf(f, "%s\n", i + 1 < cd_case_n_signals(c) ? "," : "");
    }
    fprintf(f, "  }\n}\n");
    return ferror(f) ? -1 : 0;
}

int cd_replicates_write_json(const cd_case *c, const cd_replicate_rule *rule, const cd_replicates *r, FILE *f)
{
    char words[256];
    head(f, c, r->status, r->message, r->warning);
    cd_replicate_rule_describe(rule, words, sizeof words);
    fprintf(f, "  \"rule\": ");
    cd_json_write_string(f, words);
    fprintf(f, ",\n  \"replicates\": %d,\n  \"seed_first\": %llu,\n", r->n, r->seed0);
    num(f, "ci95_reached", r->sequential ? r->ci95_reached : NAN, 0);
    for (int k = 0; k < r->n_figures; k++) {
#define STAT_JSON_(name) \
    {                                                                                  \
        char key[96];                                                                  \
        snprintf(key, sizeof key, "%s_%s", r->figure[k].key, #name);                   \
        num(f, key, r->figure[k].stats.name, 0);                                       \
    }
        CD_STATISTICS(STAT_JSON_) /* cutdrive.h: the one list of the statistics */
#undef STAT_JSON_
    }
    num(f, "steps", (double)r->steps, 0);
    num(f, "wall_s", r->wall_s, 1);
    fprintf(f, "}\n");
    return ferror(f) ? -1 : 0;
}

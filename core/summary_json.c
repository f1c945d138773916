/* summary_json: a run's summary as one JSON object (cutdrive.h, cd_summary_write_json).
 * Non-finite values are written as null, never as nan; strings by cd_json_write_string (text.c). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cutdrive.h"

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

int cd_summary_write_json(const cd_case *c, const cd_summary *s, FILE *f)
{
    char solver[256], drive[256];
    summary_field fields[MAX_FIELDS];
    size_t n_fields = summary_fields(s, fields);
    /* every string through cd_json_write_string, the program's own words too: one way */
    fprintf(f, "{\n  \"cutdrive_version\": ");
    cd_json_write_string(f, cd_version());
    fprintf(f, ",\n  \"status\": ");
    cd_json_write_string(f, cd_status_str((cd_status)s->status));
    fprintf(f, ",\n  \"message\": ");
    cd_json_write_string(f, s->message);
    fprintf(f, ",\n  \"warning\": ");
    cd_json_write_string(f, s->warning);
    cd_case_solver_description(c, solver, sizeof solver);
    fprintf(f, ",\n  \"solver\": ");
    cd_json_write_string(f, solver);
    cd_case_drive_description(c, drive, sizeof drive);
    fprintf(f, ",\n  \"drive\": ");
    cd_json_write_string(f, drive);
    fprintf(f, ",\n");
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

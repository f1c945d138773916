/* uncertainty_tables: the tables of `cutdrive uncertainty` (uncertainty_plan.h): samples.csv/.md,
 * one row per run, and uncertainty.csv/.md, one row per figure with its statistics (describe.h)
 * and, with sensitivity, its Sobol' indices to every input (sensitivity.h). Statistics and indices
 * come from runs that ran ok only, and say how many; indices refuse when any run of the design
 * did not (an estimator over the runs left would mix samples and be wrong, not merely noisier). */
#include "uncertainty_plan.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "describe.h"
#include "result_table.h"
#include "sensitivity.h"

#define N_STATS 8 /* mean .. ci95: the uncertainty table's columns after 'runs' */
#define MAX_LISTED 6

/* The study, the design, the inputs and the base case, above both tables. */
static void head(cd_table *t, const cd_uq_plan *p)
{
    const cd_study *s = &p->s;
    const char *fixed[CD_JOB_MAX_OVERRIDES];
    int k = p->n_inputs, dims = p->sensitivity ? 2 * k : k;
    char saltelli[256] = "";
    cd_table_note(t, "cutdrive %s uncertainty, study %s, base case %s", cd_version(), s->path, s->case_path);
    if (p->sensitivity)
        snprintf(saltelli, sizeof saltelli, "; Saltelli design: A = dimensions 1-%d, B = %d-%d, AB(NAME) = A with NAME's column from "
                 "B: N (k + 2) = %d runs", k, k + 1, 2 * k, p->n_runs);
    if (p->design == CD_UQ_SOBOL)
        cd_table_note(t, "design: Sobol' points %u..%u in %d dimensions (direction numbers of Joe and Kuo 2008, new-joe-kuo-6.21201; "
                      "from the power of two at or above N)%s", (unsigned)cd_uq_sobol_first(p->samples),
                      (unsigned)cd_uq_sobol_first(p->samples) + (unsigned)p->samples - 1u, dims, saltelli);
    else
        cd_table_note(t, "design: Latin hypercube of %d points in %d dimensions, seed %d%s", p->samples, dims, p->seed, saltelli);
    for (int i = 0; i < k; i++)
        cd_table_note(t, "input %s: %s ~ %s; values to %d significant digits", p->inputs[i].name, p->inputs[i].key, p->inputs[i].text,
                      CD_UQ_DIGITS);
    for (int i = 0; i < s->n_fixed; i++) {
        cd_table_note(t, "fixed: %s", s->fixed[i]);
        fixed[i] = s->fixed[i];
    }
    cd_table_case_provenance(t, s->case_path, s->n_fixed, fixed);
}

static int write_samples(const cd_uq_plan *p, const cd_job_result *res, const char *dir, char *err, size_t errlen)
{
    const cd_study *s = &p->s;
    int k = p->n_inputs, rc;
    cd_table t;
    if (cd_table_init(&t, 3 + k + 1 + s->n_metrics) != 0) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    cd_table_head(&t, 0, "run");
    cd_table_head(&t, 1, "sample");
    cd_table_head(&t, 2, "matrix");
    for (int i = 0; i < k; i++)
        cd_table_head(&t, 3 + i, p->inputs[i].key);
    cd_table_head(&t, 3 + k, "status");
    for (int m = 0; m < s->n_metrics; m++)
        cd_table_head(&t, 4 + k + m, s->metrics[m]);
    head(&t, p);
    for (int r = 0; r < p->n_runs; r++) {
        char matrix[80], status[1024];
        int row = cd_table_add_row(&t), sample;
        if (row < 0) {
            cd_table_free(&t);
            snprintf(err, errlen, "out of memory");
            return -1;
        }
        cd_uq_run_matrix(p, r, &sample, matrix, sizeof matrix);
        cd_table_set(&t, row, 0, "%d", r);
        cd_table_set(&t, row, 1, "%d", sample);
        cd_table_set(&t, row, 2, "%s", matrix);
        for (int i = 0; i < k; i++) /* as the run's override gave it: --set KEY=CELL repeats the run */
            cd_table_set(&t, row, 3 + i, "%.*g", CD_UQ_DIGITS, p->x[(size_t)r * (size_t)k + (size_t)i]);
        cd_job_status_cell(&res[r], status, sizeof status);
        cd_table_set(&t, row, 3 + k, "%s", status);
        /* a failed run's figures are those of a run cut short: blank */
        for (int m = 0; m < s->n_metrics; m++)
            cd_table_set_number(&t, row, 4 + k + m, cd_job_row_status(&res[r]) == CD_ROW_FAILED ? NAN : res[r].values[m]);
    }
    rc = cd_table_write(&t, dir, "samples", s->path, err, errlen);
    cd_table_free(&t);
    return rc;
}

/* "runs 5, 17, 203" (the first MAX_LISTED of runs[0..n-1], then "...") */
static void list_runs(const int *runs, int n, char *buf, size_t len)
{
    size_t used = (size_t)snprintf(buf, len, "run%s", n == 1 ? "" : "s");
    for (int i = 0; i < n && i < MAX_LISTED && used < len; i++)
        used += (size_t)snprintf(buf + used, len - used, "%s %d", i ? "," : "", runs[i]);
    if (n > MAX_LISTED && used < len)
        snprintf(buf + used, len - used, ", ...");
}

/* Appends "; " and text to a note. */
static void add_note(char *note, size_t len, const char *text)
{
    size_t used = strlen(note);
    snprintf(note + used, len - used, "%s%s", used ? "; " : "", text);
}

typedef struct figure_runs {
    double *values; /* the described runs' values that ran ok and have one */
    int n_values, n_described;
    int *not_ok, n_not_ok;      /* described runs that did not run ok */
    int n_missing;              /* described runs ok but without a value (the figure does not apply) */
    int n_design_not_ok, n_design_missing;
    int *design_not_ok;         /* every run of the design that did not run ok (the indices' verdict) */
} figure_runs;

/* Figure m over the runs: what the statistics describe, and what the indices would need. */
static void collect(const cd_uq_plan *p, const cd_job_result *res, int m, figure_runs *f)
{
    f->n_values = f->n_described = f->n_not_ok = f->n_missing = f->n_design_not_ok = f->n_design_missing = 0;
    for (int r = 0; r < p->n_runs; r++) {
        int ok = cd_job_row_status(&res[r]) == CD_ROW_OK, has = ok && isfinite(res[r].values[m]);
        if (!ok)
            f->design_not_ok[f->n_design_not_ok++] = r;
        f->n_design_missing += ok && !has;
        if (!cd_uq_run_described(p, r))
            continue;
        f->n_described++;
        if (!ok)
            f->not_ok[f->n_not_ok++] = r;
        else if (!has)
            f->n_missing++;
        else
            f->values[f->n_values++] = res[r].values[m];
    }
}

/* The figure's Sobol' indices into its row (cells from col), or the reason there are none. */
static void indices(const cd_uq_plan *p, const cd_job_result *res, int m, const figure_runs *f, double *y, cd_table *t, int row,
                    int col, char *note, size_t len)
{
    cd_sobol_index idx[CD_UQ_MAX_INPUTS];
    const char *why = "";
    char text[700], runs[200];
    if (f->n_design_not_ok > 0) {
        list_runs(f->design_not_ok, f->n_design_not_ok, runs, sizeof runs);
        snprintf(text, sizeof text, "Sobol' indices refused: %d of the design's %d runs did not run ok (%s): indices over the runs "
                 "left would be wrong", f->n_design_not_ok, p->n_runs, runs);
        add_note(note, len, text);
        return;
    }
    if (f->n_design_missing > 0) {
        snprintf(text, sizeof text, "Sobol' indices refused: the figure has no value in %d of the design's runs", f->n_design_missing);
        add_note(note, len, text);
        return;
    }
    for (int r = 0; r < p->n_runs; r++)
        y[r] = res[r].values[m];
    /* the bootstrap's streams start at 2^32: apart from the Latin hypercube's (seed, dimension) */
    if (cd_sobol_indices(p->samples, p->n_inputs, y, p->bootstrap, (uint64_t)p->seed + ((uint64_t)1 << 32), idx, NULL, &why) != 0) {
        snprintf(text, sizeof text, "Sobol' indices: none: %s", why);
        add_note(note, len, text);
        return;
    }
    for (int i = 0; i < p->n_inputs; i++) {
        const double v[6] = {idx[i].s1, idx[i].s1_lo, idx[i].s1_hi, idx[i].st, idx[i].st_lo, idx[i].st_hi};
        for (int c = 0; c < 6; c++)
            cd_table_set_number(t, row, col + 6 * i + c, v[c]);
    }
}

/* One figure's row: its statistics, the runs they are over, its indices. */
static void figure_row(const cd_uq_plan *p, const cd_job_result *res, int m, figure_runs *f, double *y, cd_table *t, int row)
{
    cd_description d;
    char note[2048] = "", text[400], runs[200];
    collect(p, res, m, f);
    cd_table_set(t, row, 0, "%s", p->s.metrics[m]);
    cd_table_set(t, row, 1, "%d", f->n_values);
    if (cd_describe(f->values, f->n_values, &d) == 0) {
        const double v[N_STATS] = {d.mean, d.std, d.p5, d.p50, d.p95, d.min, d.max, d.ci95};
        for (int c = 0; c < N_STATS; c++)
            cd_table_set_number(t, row, 2 + c, v[c]);
    }
    if (f->n_not_ok > 0) {
        list_runs(f->not_ok, f->n_not_ok, runs, sizeof runs);
        snprintf(text, sizeof text, "statistics over %d of the %d runs: %d did not run ok (%s), left out", f->n_values, f->n_described,
                 f->n_not_ok, runs);
        add_note(note, sizeof note, text);
    }
    if (f->n_missing > 0) {
        snprintf(text, sizeof text, "%d runs give no value (the figure does not apply there)", f->n_missing);
        add_note(note, sizeof note, text);
    }
    if (p->sensitivity)
        indices(p, res, m, f, y, t, row, 2 + N_STATS, note, sizeof note);
    cd_table_set(t, row, t->n_cols - 1, "%s", note);
}

static int write_uncertainty(const cd_uq_plan *p, const cd_job_result *res, const char *dir, char *err, size_t errlen)
{
    static const char *const stats[N_STATS] = {"mean", "std", "p5", "p50", "p95", "min", "max", "ci95"};
    static const char *const index_cols[6] = {"S1_%s", "S1_%s_lo", "S1_%s_hi", "ST_%s", "ST_%s_lo", "ST_%s_hi"};
    const cd_study *s = &p->s;
    int k = p->n_inputs, cols = 2 + N_STATS + (p->sensitivity ? 6 * k : 0) + 1, rc = -1;
    figure_runs f;
    double *y = malloc((size_t)p->n_runs * sizeof *y);
    cd_table t;
    f.values = malloc((size_t)p->n_runs * sizeof *f.values);
    f.not_ok = malloc((size_t)p->n_runs * sizeof *f.not_ok);
    f.design_not_ok = malloc((size_t)p->n_runs * sizeof *f.design_not_ok);
    if (!y || !f.values || !f.not_ok || !f.design_not_ok || cd_table_init(&t, cols) != 0) {
        snprintf(err, errlen, "out of memory");
        free(y), free(f.values), free(f.not_ok), free(f.design_not_ok);
        return -1;
    }
    cd_table_head(&t, 0, "figure");
    cd_table_head(&t, 1, "runs");
    for (int c = 0; c < N_STATS; c++)
        cd_table_head(&t, 2 + c, stats[c]);
    for (int i = 0; p->sensitivity && i < k; i++)
        for (int c = 0; c < 6; c++) {
            char name[64];
            snprintf(name, sizeof name, index_cols[c], p->inputs[i].name);
            cd_table_head(&t, 2 + N_STATS + 6 * i + c, name);
        }
    cd_table_head(&t, cols - 1, "note");
    head(&t, p);
    cd_table_note(&t, "statistics over the %s (%d), those that ran ok: mean, std (n - 1), p5, p50, p95 (type 7), min, max, ci95 = "
                  "t(0.975, n - 1) std / sqrt(n), the half-width of the mean's 95 %% interval for independent draws (for this design an "
                  "upper estimate)", p->sensitivity ? "runs of A and B" : "runs", p->sensitivity ? 2 * p->samples : p->n_runs);
    if (p->sensitivity)
        cd_table_note(&t, "Sobol' indices: S1_NAME first order (Saltelli et al. 2010, Table 2 (b)), ST_NAME total effect (Jansen 1999), "
                      "on outputs centred on the mean of f(A) and f(B); _lo, _hi: %.0f %% percentile bootstrap interval over %d "
                      "resamples of the %d samples (seed %d)", 100.0 * CD_SOBOL_LEVEL, p->bootstrap, p->samples, p->seed);
    for (int m = 0; m < s->n_metrics; m++) {
        int row = cd_table_add_row(&t);
        if (row < 0) {
            snprintf(err, errlen, "out of memory");
            goto done;
        }
        figure_row(p, res, m, &f, y, &t, row);
    }
    rc = cd_table_write(&t, dir, "uncertainty", s->path, err, errlen);
done:
    cd_table_free(&t);
    free(y), free(f.values), free(f.not_ok), free(f.design_not_ok);
    return rc;
}

int cd_uq_write_tables(const cd_uq_plan *p, const cd_job_result *results, const char *dir, char *err, size_t errlen)
{
    if (write_samples(p, results, dir, err, errlen) != 0)
        return -1;
    return write_uncertainty(p, results, dir, err, errlen);
}

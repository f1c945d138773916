/* study: study-file reader shared by sweep and optimise (see study.h). */
#include "text.h"
#include "replicates.h"
#include "study.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int cd_job_add(cd_job *job, const char *key, double value)
{
    int w;
    if (job->n_overrides >= CD_JOB_MAX_OVERRIDES)
        return -1;
    w = snprintf(job->overrides[job->n_overrides], sizeof job->overrides[0], "%s=%.17g", key, value);
    if (w < 0 || (size_t)w >= sizeof job->overrides[0])
        return -1; /* a cut override would run another value than the table shows */
    job->n_overrides++;
    return 0;
}

int cd_study_job(const cd_study *s, const double *x, cd_job *job)
{
    memset(job, 0, sizeof *job);
    job->case_path = s->case_path;
    job->rule = s->rule;
    for (int i = 0; i < s->n_fixed; i++)
        snprintf(job->overrides[job->n_overrides++], sizeof job->overrides[0], "%s", s->fixed[i]);
    for (int i = 0; i < s->n_params; i++)
        if (cd_job_add(job, s->params[i].key, x[i]) != 0)
            return -1;
    return 0;
}

static int load_values(cd_study *s, cd_study_param *pp, const char *sec, char *err, size_t errlen)
{
    const char *text;
    cd_text_list_error e;
    if (cd_params_where(s->p, sec, "values")[0] != '?' && cd_params_where(s->p, sec, "range")[0] != '?') {
        /* (one of them would be left unread and refused as an 'unknown key') */
        cd_params_error(s->p, sec, "range", err, errlen, "give 'values' or 'range', not both");
        return -1;
    }
    if (cd_params_get_string(s->p, sec, "values", &text, err, errlen) == 0) {
        pp->n_values = cd_text_number_list(text, ",", pp->values, CD_STUDY_MAX_VALUES, &e);
        if (pp->n_values < 1) {
            cd_params_error(s->p, sec, "values", err, errlen, "%s; expected a comma-separated list of numbers (at most %d)", e.why,
                            CD_STUDY_MAX_VALUES);
            return -1;
        }
        return 0;
    }
    if (cd_params_get_string(s->p, sec, "range", &text, err, errlen) == 0) {
        double r[3];
        int n = cd_text_number_list(text, ",", r, 3, &e);
        if (n != 3 || r[2] < 1 || r[2] > CD_STUDY_MAX_VALUES || r[2] != floor(r[2]) || (pp->log && (r[0] <= 0 || r[1] <= 0))) {
            cd_params_error(s->p, sec, "range", err, errlen, "%s%sexpected 'start, stop, count' (count 1..%d; positive ends for scale = log)",
                            n < 0 ? e.why : "", n < 0 ? "; " : "", CD_STUDY_MAX_VALUES);
            return -1;
        }
        pp->n_values = (int)r[2];
        for (int i = 0; i < pp->n_values; i++) {
            double u = pp->n_values > 1 ? (double)i / (pp->n_values - 1) : 0.0;
            pp->values[i] = pp->log ? pow(10.0, log10(r[0]) + u * (log10(r[1]) - log10(r[0]))) : r[0] + u * (r[1] - r[0]);
        }
        return 0;
    }
    cd_params_error(s->p, sec, NULL, err, errlen, "a sweep parameter needs 'values' or 'range'");
    return -1;
}

static int load_bounds(cd_study *s, cd_study_param *pp, const char *sec, char *err, size_t errlen)
{
    if (cd_params_get_double_req(s->p, sec, "min", CD_PARAM_ANY, &pp->min, err, errlen) != 0 ||
        cd_params_get_double_req(s->p, sec, "max", CD_PARAM_ANY, &pp->max, err, errlen) != 0)
        return -1;
    if (!(pp->max > pp->min)) {
        cd_params_error(s->p, sec, "max", err, errlen, "bounds reversed or empty: min = %g, max = %g", pp->min, pp->max);
        return -1;
    }
    if (pp->log && pp->min <= 0.0) {
        cd_params_error(s->p, sec, "min", err, errlen, "scale = log needs positive bounds (min = %g)", pp->min);
        return -1;
    }
    return 0;
}

int cd_study_read_key(const cd_study *s, const char *sec, const char *const *taken, const char *const *taken_sec, int n_taken,
                      char *key, size_t keylen, char *err, size_t errlen)
{
    const char *raw;
    if (cd_params_get_string(s->p, sec, "key", &raw, err, errlen) != 0 || !strchr(raw, '.')) {
        cd_params_error(s->p, sec, "key", err, errlen, "needs 'key = section.key' (a key --set takes)");
        return -1;
    }
    if (strlen(raw) >= CD_STUDY_MAX_KEY) {
        cd_params_error(s->p, sec, "key", err, errlen, "longer than %d characters", CD_STUDY_MAX_KEY - 1);
        return -1;
    }
    /* compared and stored as --set reads it: "inverter. f_ref" is "inverter.f_ref_Hz" */
    if (keylen < CD_STUDY_MAX_KEY || cd_params_normalise_key(raw, key, keylen) != 0) {
        cd_params_error(s->p, sec, "key", err, errlen, "'%s': needs a section and a key around the '.', shorter "
                        "than %d characters", raw, CD_STUDY_MAX_KEY);
        return -1;
    }
    for (int k = 0; k < n_taken; k++)
        if (strcmp(taken[k], key) == 0) {
            char first[CD_ERR_LEN];
            snprintf(first, sizeof first, "%s", cd_params_where(s->p, taken_sec[k], "key"));
            cd_params_error(s->p, sec, "key", err, errlen, "'%s' is already varied by [%s] (%s): a key may be varied once", key,
                            taken_sec[k], first);
            return -1;
        }
    return 0;
}

static int load_params(cd_study *s, int mode, char *err, size_t errlen)
{
    static const char *const scales[] = {"linear", "log", NULL};
    const char *secs[CD_STUDY_MAX_PARAMS + 1];
    size_t n = cd_params_sections_with_prefix(s->p, "parameter ", secs, CD_STUDY_MAX_PARAMS + 1);
    if (n > CD_STUDY_MAX_PARAMS) {
        snprintf(err, errlen, "%s: more than %d [parameter] sections", s->path, CD_STUDY_MAX_PARAMS);
        return -1;
    }
    if (mode == 2 && n > 0) { /* (its values would be read as a sweep's, and then not be used) */
        cd_params_error(s->p, secs[0], NULL, err, errlen, "an uncertainty study takes [uncertain NAME] sections, not [parameter] "
                        "(those are a sweep's or an optimisation's)");
        return -1;
    }
    for (size_t i = 0; i < n; i++) {
        cd_study_param *pp = &s->params[s->n_params++];
        const char *taken[CD_STUDY_MAX_PARAMS];
        char key[CD_STUDY_MAX_KEY];
        memset(pp, 0, sizeof *pp);
        snprintf(pp->name, sizeof pp->name, "%s", secs[i] + strlen("parameter "));
        for (size_t k = 0; k < i; k++)
            taken[k] = s->params[k].key;
        if (cd_study_read_key(s, secs[i], taken, secs, (int)i, key, sizeof key, err, errlen) != 0)
            return -1;
        snprintf(pp->key, sizeof pp->key, "%s", key);
        if (cd_params_get_choice(s->p, secs[i], "scale", scales, &pp->log, err, errlen) < 0)
            return -1;
        if ((mode == 0 ? load_values(s, pp, secs[i], err, errlen) : load_bounds(s, pp, secs[i], err, errlen)) != 0)
            return -1;
    }
    return 0;
}

static int load_metrics(cd_study *s, char *err, size_t errlen)
{
    const char *text;
    if (cd_params_get_string(s->p, "study", "metrics", &text, err, errlen) != 0)
        return 0;
    while (*text) {
        size_t len;
        while (*text == ' ' || *text == ',')
            text++;
        len = strcspn(text, ", ");
        if (len == 0)
            break;
        if (s->n_metrics >= CD_STUDY_MAX_METRICS || len >= sizeof s->metrics[0]) {
            cd_params_error(s->p, "study", "metrics", err, errlen, "at most %d keys of < 64 characters", CD_STUDY_MAX_METRICS);
            return -1;
        }
        memcpy(s->metrics[s->n_metrics], text, len);
        s->metrics[s->n_metrics][len] = '\0';
        s->metric_ptr[s->n_metrics] = s->metrics[s->n_metrics];
        s->n_metrics++;
        text += len;
    }
    return 0;
}

static int load_fixed(cd_study *s, char *err, size_t errlen)
{
    const char *text;
    if (cd_params_get_string(s->p, "study", "set", &text, err, errlen) != 0)
        return 0;
    while (*text) {
        size_t len;
        while (*text == ' ' || *text == ';')
            text++;
        len = strcspn(text, ";");
        while (len > 0 && text[len - 1] == ' ')
            len--;
        if (len == 0)
            break;
        if (s->n_fixed >= CD_JOB_MAX_OVERRIDES - CD_STUDY_MAX_PARAMS - 2 || len >= sizeof s->fixed[0]) {
            cd_params_error(s->p, "study", "set", err, errlen, "too many or too long overrides (at most %d, each < %zu characters): '%.*s'",
                            CD_JOB_MAX_OVERRIDES - CD_STUDY_MAX_PARAMS - 2, sizeof s->fixed[0], (int)(len > 60 ? 60 : len), text);
            return -1;
        }
        memcpy(s->fixed[s->n_fixed], text, len);
        s->fixed[s->n_fixed++][len] = '\0';
        text += len;
    }
    return 0;
}

int cd_study_fixed_index(const cd_study *s, const char *key)
{
    for (int i = 0; i < s->n_fixed; i++) {
        char lhs[sizeof s->fixed[0]], norm[sizeof s->fixed[0]];
        const char *eq = strchr(s->fixed[i], '=');
        if (!eq)
            continue; /* the case refuses it when the study is checked */
        snprintf(lhs, sizeof lhs, "%.*s", (int)(eq - s->fixed[i]), s->fixed[i]);
        if (cd_params_normalise_key(lhs, norm, sizeof norm) == 0 && strcmp(norm, key) == 0)
            return i;
    }
    return -1;
}

int cd_study_key_not_fixed(const cd_study *s, const char *key, const char *sec, char *err, size_t errlen)
{
    int k = cd_study_fixed_index(s, key);
    if (k < 0)
        return 0;
    cd_params_error(s->p, "study", "set", err, errlen, "'%s' sets %s, which [%s] varies (%s): a key is set or varied, not both",
                    s->fixed[k], key, sec, cd_params_where(s->p, sec, "key"));
    return -1;
}

/* A key both set and varied: the varied value is applied last, so the set one would be ignored. */
static int check_fixed(cd_study *s, char *err, size_t errlen)
{
    for (int i = 0; i < s->n_params; i++) {
        char sec[80];
        snprintf(sec, sizeof sec, "parameter %s", s->params[i].name);
        if (cd_study_key_not_fixed(s, s->params[i].key, sec, err, errlen) != 0)
            return -1;
    }
    return 0;
}

/* The points: the grid's cartesian product (first parameter slowest), or the list's rows. */
int cd_study_points(const cd_study *s, int list, double **points, char *err, size_t errlen)
{
    long n = 1;
    if (s->n_params == 0) {
        snprintf(err, errlen, "%.400s: a sweep needs at least one [parameter NAME] section", s->path);
        return -1;
    }
    for (int i = 0; i < s->n_params; i++) {
        if (list && s->params[i].n_values != s->params[0].n_values) {
            snprintf(err, errlen, "%.400s: [sweep] mode = list needs as many values for '%s' (%d) as for '%s' (%d)", s->path,
                     s->params[i].name, s->params[i].n_values, s->params[0].name, s->params[0].n_values);
            return -1;
        }
        n = list ? s->params[0].n_values : n * s->params[i].n_values;
        if (n > 100000) {
            snprintf(err, errlen, "%.400s: more than 100000 cases", s->path);
            return -1;
        }
    }
    *points = malloc((size_t)(unsigned)n * (size_t)(unsigned)s->n_params * sizeof(double));
    if (!*points) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    for (long c = 0; c < n; c++) {
        long rest = c;
        for (int i = s->n_params - 1; i >= 0; i--) {
            int k = list ? (int)c : (int)(rest % s->params[i].n_values);
            rest /= list ? 1 : s->params[i].n_values;
            (*points)[c * s->n_params + i] = s->params[i].values[k];
        }
    }
    return (int)n;
}

int cd_study_load(cd_study *s, const char *path, int mode, char *err, size_t errlen)
{
    memset(s, 0, sizeof *s);
    snprintf(s->path, sizeof s->path, "%s", path);
    if (!(s->p = cd_params_create())) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    if (cd_params_load_file(s->p, path, err, errlen) != 0)
        goto fail;
    if (cd_params_get_path(s->p, "study", "case", s->case_path, sizeof s->case_path, err, errlen) != 0) {
        if (!err[0])
            snprintf(err, errlen, "%s: section [study] needs 'case' (the base case file)", path);
        goto fail;
    }
    if (load_fixed(s, err, errlen) != 0 || load_params(s, mode, err, errlen) != 0 || check_fixed(s, err, errlen) != 0 ||
        load_metrics(s, err, errlen) != 0 || cd_replicate_rule_read(s->p, &s->rule, err, errlen) != 0)
        goto fail;
    s->rule_given = cd_params_has_section(s->p, "uncertainty");
    return 0;
fail:
    cd_study_free(s);
    return -1;
}

void cd_study_free(cd_study *s)
{
    cd_params_destroy(s->p);
    s->p = NULL;
}

int cd_job_load_check(const cd_job *job, unsigned long long *inputs, char *why, size_t whylen)
{
    const char *over[CD_JOB_MAX_OVERRIDES];
    cd_case *c;
    for (int i = 0; i < job->n_overrides; i++)
        over[i] = job->overrides[i];
    c = cd_case_load(job->case_path, job->n_overrides, over, why, whylen);
    if (!c)
        return -1;
    if (inputs)
        *inputs = cd_case_inputs_hash(c);
    cd_case_destroy(c);
    return 0;
}

/* The study's parameter i at value v, the others at x: a case the base case accepts? */
static int check_value(const cd_study *s, const double *x, int i, double v, const char *key, char *err, size_t errlen)
{
    double y[CD_STUDY_MAX_PARAMS];
    char why[512];
    cd_job job;
    memcpy(y, x, (size_t)s->n_params * sizeof *y);
    y[i] = v;
    if (cd_study_job(s, y, &job) != 0 || cd_job_load_check(&job, NULL, why, sizeof why) != 0) {
        char sec[80];
        snprintf(sec, sizeof sec, "parameter %s", s->params[i].name);
        cd_params_error(s->p, sec, key, err, errlen, "the base case refuses %s = %.17g: %s", s->params[i].key, v, why);
        return -1;
    }
    return 0;
}

/* Every value but the first of every parameter (the first is the case cd_study_check loaded),
 * the others at x. The loads are a sweep's serial part before its cases run (a tenth of a short
 * sweep's CPU time, issue 20): they run on s->check_threads threads, and the first value refused
 * in the study's order is the one named, whatever the thread count. */
static int check_values(const cd_study *s, const double *x, char *err, size_t errlen)
{
    int n = 0, first = -1, *param, *value;
    char (*why)[512];
    for (int i = 0; i < s->n_params; i++)
        n += s->params[i].n_values > 1 ? s->params[i].n_values - 1 : 0;
    param = malloc((size_t)(n > 0 ? n : 1) * sizeof *param);
    value = malloc((size_t)(n > 0 ? n : 1) * sizeof *value);
    why = malloc((size_t)(n > 0 ? n : 1) * sizeof *why);
    if (!param || !value || !why) {
        free(param), free(value), free(why);
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    n = 0;
    for (int i = 0; i < s->n_params; i++)
        for (int k = 1; k < s->params[i].n_values; k++)
            param[n] = i, value[n++] = k;
#ifdef _OPENMP /* the fuzz targets build this file without OpenMP: one thread */
#pragma omp parallel for schedule(dynamic, 1) num_threads(s->check_threads > 1 ? s->check_threads : 1)
#endif
    for (int q = 0; q < n; q++) {
        double y[CD_STUDY_MAX_PARAMS];
        cd_job job;
        memcpy(y, x, (size_t)s->n_params * sizeof *y);
        y[param[q]] = s->params[param[q]].values[value[q]];
        if (cd_study_job(s, y, &job) != 0)
            snprintf(why[q], sizeof why[q], "an override does not fit (a key of over %d characters)", CD_STUDY_MAX_KEY);
        else if (cd_job_load_check(&job, NULL, why[q], sizeof why[q]) == 0)
            why[q][0] = '\0';
        else if (!why[q][0])
            snprintf(why[q], sizeof why[q], "refused");
    }
    for (int q = 0; q < n && first < 0; q++)
        if (why[q][0])
            first = q;
    if (first >= 0) {
        const cd_study_param *pp = &s->params[param[first]];
        char sec[80];
        snprintf(sec, sizeof sec, "parameter %s", pp->name);
        cd_params_error(s->p, sec, cd_params_where(s->p, sec, "values")[0] != '?' ? "values" : "range", err, errlen,
                        "the base case refuses %s = %.17g: %s", pp->key, pp->values[value[first]], why[first]);
    }
    free(param), free(value), free(why);
    return first >= 0 ? -1 : 0;
}

/* The base case with the study's fixed settings (the caller destroys it), or NULL with err. */
static cd_case *load_base(const cd_study *s, char *err, size_t errlen)
{
    const char *over[CD_JOB_MAX_OVERRIDES];
    char why[512];
    cd_case *c;
    for (int i = 0; i < s->n_fixed; i++)
        over[i] = s->fixed[i];
    c = cd_case_load(s->case_path, s->n_fixed, over, why, sizeof why);
    if (!c)
        snprintf(err, errlen, "%s: the base case refuses the study's settings: %s", s->path, why);
    return c;
}

int cd_study_resolve_rule(cd_study *s, int n_cli, char *err, size_t errlen)
{
    char seed[160];
    cd_case *c;
    int rc = -1;
    for (int i = 0; i < s->n_params; i++)
        if (strncmp(s->params[i].key, "uncertainty.", strlen("uncertainty.")) == 0) {
            char sec[80];
            snprintf(sec, sizeof sec, "parameter %s", s->params[i].name);
            cd_params_error(s->p, sec, "key", err, errlen, "'%s': the replicate rule is one for the whole table: the study's "
                            "[uncertainty] section or --replicates", s->params[i].key);
            return -1;
        }
    for (int i = 0; i < s->n_fixed; i++) {
        char lhs[sizeof s->fixed[0]], norm[sizeof s->fixed[0]];
        snprintf(lhs, sizeof lhs, "%.*s", (int)strcspn(s->fixed[i], "="), s->fixed[i]);
        if (cd_params_normalise_key(lhs, norm, sizeof norm) == 0 && strncmp(norm, "uncertainty.", strlen("uncertainty.")) == 0) {
            cd_params_error(s->p, "study", "set", err, errlen, "'%s': the replicate rule is the study's [uncertainty] section "
                            "or --replicates", s->fixed[i]);
            return -1;
        }
    }
    if (!(c = load_base(s, err, errlen)))
        return -1;
    if (n_cli > 0)
        cd_replicate_rule_fixed(&s->rule, n_cli);
    else if (!s->rule_given)
        cd_case_replicate_rule(c, &s->rule); /* checked when the case loaded */
    if (s->rule.until[0] && !cd_case_has_summary_key(c, s->rule.until))
        cd_params_error(s->p, "uncertainty", "until", err, errlen, "'%s' is not a summary key of this case", s->rule.until);
    else if (cd_replicate_rule_max(&s->rule) > 1 && cd_case_replicate_override(c, 0, seed, sizeof seed, NULL) != 0)
        snprintf(err, errlen, "%s: %s %s", s->path, n_cli > 0 ? "--replicates:" : "[uncertainty]:", seed);
    else
        rc = 0;
    cd_case_destroy(c);
    return rc;
}

/* The figures' columns: the metrics as they are, or over replicates the count and each plain
 * figure's statistics (cd_replicate_columns). */
static int make_columns(cd_study *s, const cd_case *c, char *err, size_t errlen)
{
    int replicated = cd_replicate_rule_max(&s->rule) > 1, n = 0;
    static const char *const counts[] = {"replicates", "ci95_reached"};
    for (int k = 0; replicated && k < (s->rule.until[0] ? 2 : 1); k++)
        snprintf(s->columns[n++], sizeof s->columns[0], "%s", counts[k]);
    for (int k = 0; k < s->n_metrics; k++) {
        int got = replicated ? cd_replicate_columns(c, s->metrics[k], s->columns + n, CD_JOB_MAX_VALUES - n) : 1;
        if (n + got > CD_JOB_MAX_VALUES) {
            snprintf(err, errlen, "%s: [study] metrics: over replicates a figure is %d columns (name a statistic to take one: "
                     "%s_p95): more than %d columns", s->path, got, s->metrics[k], CD_JOB_MAX_VALUES);
            return -1;
        }
        if (!replicated)
            snprintf(s->columns[n], sizeof s->columns[0], "%s", s->metrics[k]);
        n += got;
    }
    s->n_columns = n;
    for (int k = 0; k < n; k++)
        s->column_ptr[k] = s->columns[k];
    return 0;
}

int cd_study_check(cd_study *s, int mode, unsigned long long *inputs, char *err, size_t errlen)
{
    cd_job job;
    char why[512];
    cd_case *c;
    const char *over[CD_JOB_MAX_OVERRIDES];
    double x[CD_STUDY_MAX_PARAMS];
    for (int i = 0; i < s->n_params; i++)
        x[i] = mode == 0 ? s->params[i].values[0] : s->params[i].min;
    if (cd_study_job(s, x, &job) != 0) {
        snprintf(err, errlen, "%s: an override does not fit (a key of over %d characters)", s->path, CD_STUDY_MAX_KEY);
        return -1;
    }
    for (int i = 0; i < job.n_overrides; i++)
        over[i] = job.overrides[i];
    c = cd_case_load(job.case_path, job.n_overrides, over, why, sizeof why);
    if (!c) {
        snprintf(err, errlen, "%s: the base case refuses the study's settings: %s", s->path, why);
        return -1;
    }
    *inputs = cd_case_inputs_hash(c);
    for (int k = 0; k < s->n_metrics; k++)
        if (!(cd_replicate_rule_max(&s->rule) > 1 ? cd_case_has_replicate_key : cd_case_has_summary_key)(c, s->metrics[k])) {
            snprintf(err, errlen, "%s: [study] metrics: '%s' is not a summary key of this case%s", s->path, s->metrics[k],
                     cd_replicate_rule_max(&s->rule) > 1   ? " (over replicates: a figure, or a figure_statistic)"
                     : cd_case_has_replicate_key(c, s->metrics[k]) ? " (a statistic of replicates: give [uncertainty] or --replicates)"
                                                                     : "");
            cd_case_destroy(c);
            return -1;
        }
    if (make_columns(s, c, err, errlen) != 0) {
        cd_case_destroy(c);
        return -1;
    }
    cd_case_destroy(c);
    /* every value of every parameter, before anything runs: a value the case refuses is bad
     * input found now, not a failed row after the sweep */
    if (mode == 0)
        return check_values(s, x, err, errlen);
    for (int i = 0; i < s->n_params; i++)
        if (check_value(s, x, i, s->params[i].max, "max", err, errlen) != 0)
            return -1;
    return 0;
}

/* uncertainty_plan: an uncertainty study's inputs, design and jobs (see uncertainty_plan.h). */
#include "uncertainty_plan.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sensitivity.h"
#include "text.h"

/* The parameter "sd" may be given as cv = sd / |mean| instead (a data sheet's scatter). */
static int is_sd(const char *name) { return strcmp(name, "sd") == 0; }

/* A key of another kind's parameters in the section (a uniform's 'mode', a normal's 'min'): named
 * as such, rather than left to be called an unknown key. */
static int foreign_keys(const cd_params *p, const char *sec, const cd_dist_kind *kind, char *err, size_t errlen)
{
    int n;
    const cd_dist_kind *all = cd_dist_kinds(&n);
    char takes[128] = "";
    size_t used = 0;
    for (int j = 0; j < kind->n_par; j++)
        used += (size_t)snprintf(takes + used, sizeof takes - used, "%s%s%s", j ? ", " : "", kind->par_name[j],
                                 is_sd(kind->par_name[j]) ? " (or cv)" : "");
    for (int k = 0; k < n; k++)
        for (int j = 0; j < all[k].n_par; j++) {
            const char *key = all[k].par_name[j];
            int own = 0;
            for (int m = 0; m < kind->n_par; m++)
                own |= strcmp(kind->par_name[m], key) == 0;
            for (int alias = 0; alias < 1 + is_sd(key); alias++) {
                const char *spelt = alias ? "cv" : key;
                if (!own && cd_params_where(p, sec, spelt)[0] != '?') {
                    cd_params_error(p, sec, spelt, err, errlen, "is not a parameter of a %s distribution (it takes %s)", kind->name,
                                    takes);
                    return -1;
                }
            }
        }
    return 0;
}

/* The sd of [sec]: 'sd', or 'cv' times |mean|; *spelt says which the section gave. */
static int read_sd(cd_params *p, const char *sec, const cd_dist_kind *kind, double mean, double *sd, const char **spelt, char *err,
                   size_t errlen)
{
    double cv = NAN;
    int has_sd = cd_params_get_double(p, sec, "sd", CD_PARAM_POSITIVE, sd, err, errlen), has_cv = 1;
    if (has_sd < 0 || (has_cv = cd_params_get_double(p, sec, "cv", CD_PARAM_POSITIVE, &cv, err, errlen)) < 0)
        return -1;
    if (has_sd == 0 && has_cv == 0) {
        cd_params_error(p, sec, "cv", err, errlen, "give 'sd' or 'cv', not both");
        return -1;
    }
    if (has_sd != 0 && has_cv != 0) {
        cd_params_error(p, sec, NULL, err, errlen, "a %s distribution needs 'sd' or 'cv' (sd / |mean|)", kind->name);
        return -1;
    }
    *spelt = has_sd == 0 ? "sd" : "cv";
    if (has_cv == 0) {
        if (mean == 0.0) {
            cd_params_error(p, sec, "cv", err, errlen, "a cv needs a mean other than 0: give 'sd'");
            return -1;
        }
        *sd = cv * fabs(mean);
    }
    return 0;
}

/* [uncertain NAME] after its key: the distribution and its parameters, checked by its kind. */
static int load_distribution(cd_params *p, const char *sec, cd_uq_input *in, char *err, size_t errlen)
{
    int n_kinds, kind = -1, rc;
    const cd_dist_kind *kinds = cd_dist_kinds(&n_kinds), *k;
    const char *names[8], *spelt[CD_DIST_MAX_PAR];
    double par[CD_DIST_MAX_PAR];
    char why[256], list[128] = "";
    size_t used = 0;
    for (int i = 0; i < n_kinds && i < 7; i++) {
        names[i] = kinds[i].name;
        used += (size_t)snprintf(list + used, sizeof list - used, "%s%s", i ? ", " : "", kinds[i].name);
    }
    names[n_kinds < 7 ? n_kinds : 7] = NULL;
    if ((rc = cd_params_get_choice(p, sec, "distribution", names, &kind, err, errlen)) != 0) {
        if (rc > 0)
            cd_params_error(p, sec, NULL, err, errlen, "needs 'distribution' (%s)", list);
        return -1;
    }
    k = &kinds[kind];
    if (foreign_keys(p, sec, k, err, errlen) != 0)
        return -1;
    for (int j = 0; j < k->n_par; j++) {
        spelt[j] = k->par_name[j];
        par[j] = NAN;
        if (is_sd(k->par_name[j]) && j > 0 && strcmp(k->par_name[0], "mean") == 0) {
            if (read_sd(p, sec, k, par[0], &par[j], &spelt[j], err, errlen) != 0)
                return -1;
        } else if ((rc = cd_params_get_double(p, sec, k->par_name[j], CD_PARAM_ANY, &par[j], err, errlen)) != 0) {
            if (rc > 0)
                cd_params_error(p, sec, NULL, err, errlen, "a %s distribution needs '%s'", k->name, k->par_name[j]);
            return -1;
        }
    }
    if ((rc = cd_dist_init(&in->dist, k, par, why, sizeof why)) != 0) {
        cd_params_error(p, sec, spelt[rc - 1], err, errlen, "a %s distribution %s", k->name, why);
        return -1;
    }
    used = (size_t)snprintf(in->text, sizeof in->text, "%s:", k->name);
    for (int j = 0; j < k->n_par && used < sizeof in->text; j++)
        used += (size_t)snprintf(in->text + used, sizeof in->text - used, "%s %s %.9g", j ? "," : "", spelt[j],
                                 strcmp(spelt[j], "cv") == 0 ? par[j] / fabs(par[0]) : par[j]);
    if (used < sizeof in->text)
        snprintf(in->text + used, sizeof in->text - used, " (mean %.6g, sd %.6g)", cd_dist_mean(&in->dist), cd_dist_sd(&in->dist));
    return 0;
}

static int load_inputs(cd_uq_plan *p, char *err, size_t errlen)
{
    const char *secs[CD_UQ_MAX_INPUTS + 1], *taken[CD_UQ_MAX_INPUTS];
    size_t n = cd_params_sections_with_prefix(p->s.p, "uncertain ", secs, CD_UQ_MAX_INPUTS + 1);
    if (n == 0 || n > CD_UQ_MAX_INPUTS) {
        snprintf(err, errlen, "%.400s: an uncertainty study needs 1..%d [uncertain NAME] sections (it has %s%zu)", p->s.path,
                 CD_UQ_MAX_INPUTS, n > CD_UQ_MAX_INPUTS ? "more than " : "", n > CD_UQ_MAX_INPUTS ? (size_t)CD_UQ_MAX_INPUTS : n);
        return -1;
    }
    for (size_t i = 0; i < n; i++) {
        cd_uq_input *in = &p->inputs[i];
        const char *name = secs[i] + strlen("uncertain ");
        memset(in, 0, sizeof *in);
        if (strlen(name) > CD_UQ_MAX_NAME) {
            cd_params_error(p->s.p, secs[i], NULL, err, errlen, "a NAME of more than %d characters (it heads the uncertainty table's "
                            "columns S1_NAME ...)", CD_UQ_MAX_NAME);
            return -1;
        }
        snprintf(in->name, sizeof in->name, "%s", name);
        for (size_t k = 0; k < i; k++)
            taken[k] = p->inputs[k].key;
        if (cd_study_read_key(&p->s, secs[i], taken, secs, (int)i, in->key, sizeof in->key, err, errlen) != 0 ||
            cd_study_key_not_fixed(&p->s, in->key, secs[i], err, errlen) != 0 ||
            load_distribution(p->s.p, secs[i], in, err, errlen) != 0)
            return -1;
        p->n_inputs++;
    }
    return 0;
}

static int load_sampling(cd_uq_plan *p, char *err, size_t errlen)
{
    static const char *const designs[] = {"sobol", "lhs", NULL}, *const onoff[] = {"off", "on", NULL};
    int design = 0, rc;
    p->seed = 1;
    p->bootstrap = 1000;
    if ((rc = cd_params_get_int(p->s.p, "sampling", "samples", 2, 65536, &p->samples, err, errlen)) != 0) {
        if (rc > 0)
            snprintf(err, errlen, "%.400s: section [sampling] needs 'samples' (N, the design's samples, 2..65536)", p->s.path);
        return -1;
    }
    if (cd_params_get_choice(p->s.p, "sampling", "design", designs, &design, err, errlen) < 0 ||
        cd_params_get_choice(p->s.p, "sampling", "sensitivity", onoff, &p->sensitivity, err, errlen) < 0 ||
        cd_params_get_int(p->s.p, "sampling", "seed", 0, 2147483647, &p->seed, err, errlen) < 0 ||
        cd_params_get_int(p->s.p, "sampling", "bootstrap", 1, 100000, &p->bootstrap, err, errlen) < 0)
        return -1;
    p->design = (cd_uq_design)design;
    return 0;
}

/* v to CD_UQ_DIGITS significant digits: the value the samples table shows is the one that ran. */
static double rounded(double v)
{
    char text[40];
    snprintf(text, sizeof text, "%.*g", CD_UQ_DIGITS, v);
    return strtod(text, NULL);
}

/* The first Sobol' point the design takes: the power of two at or above N. From there N points
 * (a whole block of 2^m when N = 2^m) fill each input's N cells once, as the points from 0 do
 * (Owen 2020, "On dropping the first Sobol' point": drop a block, not a point), and neither the
 * origin (point 0: an input at minus infinity) nor point 1, all 1/2, whose A and B rows are the
 * same (a sample that adds nothing to any index) is among them. */
uint32_t cd_uq_sobol_first(int samples)
{
    uint32_t m = 1;
    while (m < (uint32_t)samples)
        m <<= 1;
    return m;
}

/* The design in the unit cube (Sobol' points from cd_uq_sobol_first, or a Latin hypercube), as
 * the Saltelli design when asked, then each column through its input's inverse CDF into p->x. */
static int make_design(cd_uq_plan *p, char *err, size_t errlen)
{
    int k = p->n_inputs, dims = p->sensitivity ? 2 * k : k, rc;
    long runs = p->sensitivity ? cd_saltelli_runs(p->samples, k, CD_UQ_MAX_RUNS) : p->samples;
    double *base, *u;
    if (runs < 0) {
        cd_params_error(p->s.p, "sampling", "samples", err, errlen, "N (k + 2) = %d x %d runs: more than %d", p->samples, k + 2,
                        CD_UQ_MAX_RUNS);
        return -1;
    }
    p->n_runs = (int)runs;
    base = malloc((size_t)p->samples * (size_t)dims * sizeof *base);
    u = malloc((size_t)p->n_runs * (size_t)k * sizeof *u);
    p->x = malloc((size_t)p->n_runs * (size_t)k * sizeof *p->x);
    if (!base || !u || !p->x) {
        free(base), free(u);
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    rc = p->design == CD_UQ_SOBOL ? cd_sobol_points(dims, cd_uq_sobol_first(p->samples), (uint32_t)p->samples, base)
                                  : cd_lhs_points(dims, p->samples, (uint64_t)p->seed, base);
    if (rc == 0 && p->sensitivity) {
        /* A: the first k dimensions, B: the next k (Saltelli 2002), as two separate matrices */
        double *a = malloc((size_t)p->samples * (size_t)k * sizeof *a), *b = malloc((size_t)p->samples * (size_t)k * sizeof *b);
        if (!a || !b)
            rc = -1;
        for (int j = 0; rc == 0 && j < p->samples; j++) {
            memcpy(a + (size_t)j * (size_t)k, base + (size_t)j * (size_t)dims, (size_t)k * sizeof *a);
            memcpy(b + (size_t)j * (size_t)k, base + (size_t)j * (size_t)dims + k, (size_t)k * sizeof *b);
        }
        if (rc == 0)
            cd_saltelli_design(p->samples, k, a, b, u);
        free(a), free(b);
    } else if (rc == 0)
        memcpy(u, base, (size_t)p->n_runs * (size_t)k * sizeof *u);
    for (size_t r = 0; rc == 0 && r < (size_t)p->n_runs; r++)
        for (int i = 0; i < k; i++)
            p->x[r * (size_t)k + (size_t)i] = rounded(cd_dist_quantile(&p->inputs[i].dist, u[r * (size_t)k + (size_t)i]));
    free(base), free(u);
    if (rc != 0)
        snprintf(err, errlen, "out of memory");
    return rc;
}

/* The job of run r's values x[n_inputs]: the base case, [study] set, the inputs. */
static int make_job(const cd_uq_plan *p, const double *x, cd_job *job)
{
    if (cd_study_job(&p->s, x, job) != 0)
        return -1;
    for (int i = 0; i < p->n_inputs; i++)
        if (cd_job_add(job, p->inputs[i].key, x[i]) != 0)
            return -1;
    return 0;
}

/* Input i at v, the others at run 0's values: a case the base case accepts? */
static int check_value(const cd_uq_plan *p, int i, double v, const char *what, const char *key, char *err, size_t errlen)
{
    double x[CD_UQ_MAX_INPUTS];
    char why[512], sec[80];
    cd_job job;
    memcpy(x, p->x, (size_t)p->n_inputs * sizeof *x);
    x[i] = v;
    if (make_job(p, x, &job) == 0 && cd_job_load_check(&job, NULL, why, sizeof why) == 0)
        return 0;
    snprintf(sec, sizeof sec, "uncertain %s", p->inputs[i].name);
    cd_params_error(p->s.p, sec, key, err, errlen, "the base case refuses %s = %.9g (%s): %s", p->inputs[i].key, v, what, why);
    return -1;
}

/* Each input at its mean (a key the case lacks or reads as no number is refused here), then at
 * its smallest and largest value in the design (a distribution whose tail leaves the case's
 * range: refused before anything runs, not failed runs after). */
static int check_inputs(const cd_uq_plan *p, char *err, size_t errlen)
{
    for (int i = 0; i < p->n_inputs; i++) {
        double lo = INFINITY, hi = -INFINITY;
        char what[96];
        for (int r = 0; r < p->n_runs; r++) {
            lo = fmin(lo, p->x[(size_t)r * (size_t)p->n_inputs + (size_t)i]);
            hi = fmax(hi, p->x[(size_t)r * (size_t)p->n_inputs + (size_t)i]);
        }
        if (check_value(p, i, rounded(cd_dist_mean(&p->inputs[i].dist)), "the distribution's mean", "key", err, errlen) != 0)
            return -1;
        snprintf(what, sizeof what, "the smallest of the design's %d values", p->n_runs);
        if (check_value(p, i, lo, what, "distribution", err, errlen) != 0)
            return -1;
        snprintf(what, sizeof what, "the largest of the design's %d values", p->n_runs);
        if (check_value(p, i, hi, what, "distribution", err, errlen) != 0)
            return -1;
    }
    return 0;
}

int cd_uq_plan_load(cd_uq_plan *p, const char *path, const char *case_path, char *err, size_t errlen)
{
    unsigned long long inputs;
    memset(p, 0, sizeof *p);
    if (cd_study_load(&p->s, path, 2, err, errlen) != 0)
        return -1;
    if (case_path)
        snprintf(p->s.case_path, sizeof p->s.case_path, "%s", case_path);
    if (load_inputs(p, err, errlen) != 0 || load_sampling(p, err, errlen) != 0 || cd_params_check_unused(p->s.p, err, errlen) != 0)
        return -1;
    if (p->s.n_metrics == 0) {
        snprintf(err, errlen, "%.400s: [study] metrics: an uncertainty study needs at least one summary key (the figures it describes)",
                 p->s.path);
        return -1;
    }
    if (cd_study_check(&p->s, 2, &inputs, err, errlen) != 0 || make_design(p, err, errlen) != 0 || check_inputs(p, err, errlen) != 0)
        return -1;
    if (!(p->jobs = calloc((size_t)p->n_runs, sizeof *p->jobs))) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    for (int r = 0; r < p->n_runs; r++)
        if (make_job(p, p->x + (size_t)r * (size_t)p->n_inputs, &p->jobs[r]) != 0) {
            snprintf(err, errlen, "%.400s: run %d: an override does not fit", p->s.path, r);
            return -1;
        }
    return 0;
}

void cd_uq_plan_free(cd_uq_plan *p)
{
    free(p->x), free(p->jobs);
    p->x = NULL, p->jobs = NULL;
    cd_study_free(&p->s);
}

void cd_uq_run_matrix(const cd_uq_plan *p, int r, int *sample, char *buf, size_t len)
{
    int m;
    if (!p->sensitivity) {
        *sample = r;
        snprintf(buf, len, "A");
        return;
    }
    m = cd_saltelli_matrix(r, p->n_inputs, sample);
    if (m == 0 || m == p->n_inputs + 1)
        snprintf(buf, len, "%s", m == 0 ? "A" : "B");
    else
        snprintf(buf, len, "AB(%s)", p->inputs[m - 1].name);
}

int cd_uq_run_described(const cd_uq_plan *p, int r)
{
    int m;
    if (!p->sensitivity)
        return 1;
    m = cd_saltelli_matrix(r, p->n_inputs, NULL);
    return m == 0 || m == p->n_inputs + 1;
}

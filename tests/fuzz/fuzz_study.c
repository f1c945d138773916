/* fuzz_study: libFuzzer target for the study loader and the sweep's grid builder
 * (studies/study.c: cd_study_load, cd_study_points, cd_study_job).
 *
 * The input is one study file, written to the scratch directory and loaded both as a sweep
 * (mode 0) and as an optimisation (mode 1). Invariants from study.h: a loaded study has at most
 * CD_STUDY_MAX_PARAMS parameters with distinct keys shorter than CD_STUDY_MAX_KEY; a sweep
 * parameter has 1..CD_STUDY_MAX_VALUES finite values, an optimisation parameter finite bounds
 * max > min (positive for scale = log). The grid has the product (or, as a list, the common
 * length) of the value counts, at most 100000 points, and point c's coordinates are the
 * parameters' values in odometer order (first parameter slowest); every point's job carries
 * the fixed overrides and one "key=value" per parameter that reads back as exactly that value.
 * The base case is never loaded (no simulation). An input with a '/' outside comments is rejected
 * (cd_fuzz_ini_has_path): the study's case path stays inside the scratch directory.
 */
#include "fuzz_common.h"
#include "study.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void check_job(const cd_study *s, const double *x)
{
    cd_job job;
    if (cd_study_job(s, x, &job) != 0)
        return; /* refused, never cut: nothing to check */
    CD_FUZZ_CHECK(job.n_overrides == s->n_fixed + s->n_params);
    for (int i = 0; i < s->n_params && i + s->n_fixed < job.n_overrides; i++) {
        const char *o = job.overrides[s->n_fixed + i];
        size_t kl = strlen(s->params[i].key);
        CD_FUZZ_CHECK(strncmp(o, s->params[i].key, kl) == 0 && o[kl] == '=');
        if (strncmp(o, s->params[i].key, kl) == 0 && o[kl] == '=')
            CD_FUZZ_CHECK(strtod(o + kl + 1, NULL) == x[i]);
    }
}

static void check_study(const cd_study *s, int mode)
{
    CD_FUZZ_CHECK(s->n_params >= 0 && s->n_params <= CD_STUDY_MAX_PARAMS);
    for (int i = 0; i < s->n_params; i++) {
        const cd_study_param *p = &s->params[i];
        CD_FUZZ_CHECK(strlen(p->key) < CD_STUDY_MAX_KEY && strchr(p->key, '.') != NULL);
        for (int k = 0; k < i; k++)
            CD_FUZZ_CHECK(strcmp(s->params[k].key, p->key) != 0);
        if (mode == 0) {
            CD_FUZZ_CHECK(p->n_values >= 1 && p->n_values <= CD_STUDY_MAX_VALUES);
            for (int k = 0; k < p->n_values && k < CD_STUDY_MAX_VALUES; k++)
                CD_FUZZ_CHECK(isfinite(p->values[k]));
        } else {
            CD_FUZZ_CHECK(isfinite(p->min) && isfinite(p->max) && p->max > p->min);
            CD_FUZZ_CHECK(!p->log || p->min > 0.0);
        }
    }
}

static void check_points(const cd_study *s, int list)
{
    char err[1024];
    double *points = NULL;
    long expect = s->n_params ? 1 : 0;
    int n = cd_study_points(s, list, &points, err, sizeof err);
    for (int i = 0; i < s->n_params; i++)
        expect = list ? s->params[0].n_values : expect * s->params[i].n_values;
    if (expect > 100000)
        expect = -1;
    if (n < 0) {
        CD_FUZZ_CHECK(err[0] != '\0');
        return;
    }
    CD_FUZZ_CHECK(n == expect && n >= 1 && n <= 100000);
    for (int c = 0; c < n; c++) {
        long rest = c;
        for (int i = s->n_params - 1; i >= 0; i--) {
            int k = list ? c : (int)(rest % s->params[i].n_values);
            rest /= list ? 1 : s->params[i].n_values;
            CD_FUZZ_CHECK(points[(size_t)c * (size_t)s->n_params + (size_t)i] == s->params[i].values[k]);
        }
        if (c < 4 || c == n - 1)
            check_job(s, points + (size_t)c * (size_t)s->n_params);
    }
    free(points);
}

int cd_fuzz_study(const uint8_t *data, size_t size)
{
    const char *dir = cd_fuzz_dir("study");
    char path[4200], err[1024];
    if (!dir || size > 65536 || cd_fuzz_ini_has_path(data, size) || cd_fuzz_write(dir, "s.ini", data, size) != 0)
        return 0;
    snprintf(path, sizeof path, "%s/s.ini", dir);
    for (int mode = 0; mode < 2; mode++) {
        cd_study s;
        err[0] = '\0';
        if (cd_study_load(&s, path, mode, err, sizeof err) != 0) {
            CD_FUZZ_CHECK(err[0] != '\0');
            continue;
        }
        check_study(&s, mode);
        if (mode == 0) {
            check_points(&s, 0);
            check_points(&s, 1);
        }
        cd_study_free(&s);
    }
    return 0;
}

#ifndef CD_FUZZ_REGRESS
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) { return cd_fuzz_study(data, size); }
#endif

/* fmu_variables: the variables of a case's FMU (see fmu_variables.h). */
#include "fmu_variables.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "param_catalogue.h"

/* The summary's figures (CD_SUMMARY_FIGURES): those of the whole run are the energies. */
#define FIGURE_ROW_(key, label, unit, scale, fmt, shown) {#key, label},
static const struct { const char *key, *label; } figures[] = {CD_SUMMARY_FIGURES(FIGURE_ROW_)};

static int is_energy_key(const char *key) { return strncmp(key, "energy_", 7) == 0 || strncmp(key, "delta_", 6) == 0; }

void fmu_unit_name(const char *unit, char *out, size_t outlen)
{
    size_t k = 0;
    for (; unit[k] && k + 1 < outlen; k++) /* the trace writes "/" as "_" in its column names */
        out[k] = unit[k] == '_' ? '/' : unit[k];
    out[k] = '\0';
}

static fmu_var *add(fmu_vars *vs, int cap, fmu_var_kind kind, int index, const char *name, const char *unit,
                    const char *description)
{
    fmu_var *v;
    if (vs->n >= cap)
        return NULL;
    v = &vs->v[vs->n];
    memset(v, 0, sizeof *v);
    v->kind = kind;
    v->vr = (unsigned)vs->n;
    v->index = index;
    v->replaces = -1;
    snprintf(v->name, sizeof v->name, "%s", name);
    fmu_unit_name(unit ? unit : "", v->unit, sizeof v->unit);
    snprintf(v->description, sizeof v->description, "%s", description ? description : "");
    vs->n++;
    return v;
}

/* A parameter's unit from the catalogue: "" for a plain number, a word, a name or a file. */
static const char *param_unit(const cd_param_doc *doc)
{
    static const char *const none[] = {"-", "word", "name", "file", "", NULL};
    if (!doc || !doc->unit)
        return "";
    for (int i = 0; none[i]; i++)
        if (strcmp(doc->unit, none[i]) == 0)
            return "";
    return doc->unit;
}

static int add_parameters(cd_case *c, fmu_vars *vs, int cap)
{
    int n = cd_case_n_params(c);
    for (int i = 0; i < n; i++) {
        cd_param_use u;
        char key[160];
        double value;
        const cd_param_doc *doc;
        fmu_var *v;
        if (cd_case_param(c, i, &u) != 0 || !u.value)
            continue; /* a key with no value to start from: the model derives it */
        snprintf(key, sizeof key, "%s.%s", u.section, u.key);
        doc = cd_param_doc_find(u.section, u.key);
        if (!(v = add(vs, cap, FMU_PARAMETER, i, key, NULL, doc ? doc->meaning : NULL)))
            return -1;
        snprintf(v->start_text, sizeof v->start_text, "%s", u.value);
        v->is_string = cd_case_param_value(c, key, &value) != 0;
        v->start = v->is_string ? NAN : value;
        if (!v->is_string)
            snprintf(v->unit, sizeof v->unit, "%s", param_unit(doc));
    }
    return 0;
}

static int add_inputs(cd_case *c, fmu_vars *vs, int cap, int n_params)
{
    for (int i = 0; i < cd_case_n_inputs(c); i++) {
        fmu_var *v = add(vs, cap, FMU_INPUT, i, cd_case_input_name(c, i), cd_case_input_unit(c, i),
                         cd_case_input_description(c, i));
        if (!v)
            return -1;
        v->start = cd_case_input_start(c, i);
        for (int p = 0; p < n_params; p++)
            if (strcmp(vs->v[p].name, v->name) == 0)
                v->replaces = (int)vs->v[p].vr;
    }
    return 0;
}

/* The energies that apply to the case: finite in the summary of a run's first sample. */
static int add_energies(cd_case *c, fmu_vars *vs, int cap, char *err, size_t errlen)
{
    cd_summary *s = malloc(sizeof *s);
    int rc = 0;
    if (!s) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    if (cd_case_begin(c, NULL, err, errlen) != CD_OK || cd_case_advance(c, 0.0, err, errlen) != CD_OK) {
        cd_case_finish(c, s, err, errlen);
        free(s);
        return -1;
    }
    cd_case_summary_so_far(c, s);
    for (size_t i = 0; rc == 0 && i < sizeof figures / sizeof figures[0]; i++) {
        double v;
        if (is_energy_key(figures[i].key) && cd_summary_get(s, figures[i].key, &v) == 0 && isfinite(v))
            rc = add(vs, cap, FMU_ENERGY, -1, figures[i].key, "J", figures[i].label) ? 0 : -1;
    }
    for (int i = 0; rc == 0 && i < s->n_extra; i++)
        if (is_energy_key(s->extra[i].key) && isfinite(s->extra[i].value))
            rc = add(vs, cap, FMU_ENERGY, -1, s->extra[i].key, "J", "the machine's own energy figure") ? 0 : -1;
    {
        char ignored[256];
        cd_case_finish(c, s, ignored, sizeof ignored);
    }
    free(s);
    return rc;
}

static int add_signals(cd_case *c, fmu_vars *vs, int cap)
{
    static const struct { fmu_var_kind kind; const char *suffix, *what; } stats[] = {
        {FMU_STEP_MEAN, "step_mean", "mean"}, {FMU_STEP_MIN, "step_min", "min"}, {FMU_STEP_MAX, "step_max", "max"}};
    int n = cd_case_n_signals(c);
    for (int i = 0; i <= n; i++) /* i = n: the RMS current */
        if (!add(vs, cap, FMU_SIGNAL, i, i < n ? cd_case_signal_name(c, i) : "rms_current",
                 i < n ? cd_case_signal_unit(c, i) : "A",
                 i < n ? "signal at the communication point" : "RMS phase current over the last electrical period"))
            return -1;
    for (int i = 0; i <= n; i++)
        for (int k = 0; k < 3; k++) {
            char name[160], what[120];
            const char *base = i < n ? cd_case_signal_name(c, i) : "rms_current";
            snprintf(name, sizeof name, "%s.%s", base, stats[k].suffix);
            snprintf(what, sizeof what, "%s of %s over the output samples of the last communication step", stats[k].what,
                     base);
            if (!add(vs, cap, stats[k].kind, i, name, i < n ? cd_case_signal_unit(c, i) : "A", what))
                return -1;
        }
    return 0;
}

int fmu_vars_build(cd_case *c, fmu_vars *out, char *err, size_t errlen)
{
    int n_params = cd_case_n_params(c), n_signals = cd_case_n_signals(c);
    int cap = (n_params > 0 ? n_params : 0) + cd_case_n_inputs(c) + 4 * (n_signals + 1) + CD_SUMMARY_N_FIGURES +
              CD_SUMMARY_MAX_EXTRA;
    memset(out, 0, sizeof *out);
    if (n_params < 0) {
        snprintf(err, errlen, "out of memory while the case recorded its parameters");
        return -1;
    }
    out->n_signals = n_signals;
    if (!(out->v = calloc((size_t)cap, sizeof *out->v))) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    if (add_parameters(c, out, cap) != 0 || add_inputs(c, out, cap, out->n) != 0 ||
        add_signals(c, out, cap) != 0) {
        snprintf(err, errlen, "out of memory");
        fmu_vars_free(out);
        return -1;
    }
    if (add_energies(c, out, cap, err, errlen) != 0) {
        fmu_vars_free(out);
        return -1;
    }
    return 0;
}

void fmu_vars_free(fmu_vars *vs)
{
    if (!vs)
        return;
    free(vs->v);
    memset(vs, 0, sizeof *vs);
}

const fmu_var *fmu_vars_at(const fmu_vars *vs, unsigned vr) { return vr < (unsigned)vs->n ? &vs->v[vr] : NULL; }

const fmu_var *fmu_vars_find(const fmu_vars *vs, fmu_var_kind kind, const char *name)
{
    for (int i = 0; i < vs->n; i++)
        if (vs->v[i].kind == kind && strcmp(vs->v[i].name, name) == 0)
            return &vs->v[i];
    return NULL;
}

static unsigned long long fnv(unsigned long long h, const void *data, size_t n)
{
    const unsigned char *b = data;
    for (size_t i = 0; i < n; i++)
        h = (h ^ b[i]) * 1099511628211ULL;
    return h;
}

static unsigned long long fnv_text(unsigned long long h, const char *s)
{
    return fnv(h, s ? s : "", s ? strlen(s) + 1 : 1);
}

void fmu_guid(const cd_case *c, const char *case_path, char *buf, size_t buflen)
{
    unsigned long long h = 14695981039346656037ULL, g;
    FILE *f = fopen(case_path, "rb");
    h = fnv_text(fnv_text(h, cd_version()), cd_build_id());
    for (int i = 0; i < cd_case_n_params(c); i++) {
        cd_param_use u;
        if (cd_case_param(c, i, &u) == 0)
            h = fnv_text(fnv_text(fnv_text(fnv_text(h, u.section), u.key), u.value), u.default_value);
    }
    if (f) {
        char chunk[8192];
        size_t n;
        while ((n = fread(chunk, 1, sizeof chunk, f)) > 0)
            h = fnv(h, chunk, n);
        fclose(f);
    }
    g = h * 0x9e3779b97f4a7c15ULL ^ (h >> 29);
    snprintf(buf, buflen, "{%08llx-%04llx-%04llx-%04llx-%012llx}", h >> 32, (h >> 16) & 0xffffULL, h & 0xffffULL,
             g >> 48, g & 0xffffffffffffULL);
}

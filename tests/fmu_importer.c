/* fmu_importer: the FMU test's importer (see fmu_importer.h). */
#include "fmu_importer.h"

#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <zip.h>

/* Makes the folders of a member's path under dir. */
static void make_parents(const char *dir, const char *member)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", dir, member);
    for (char *p = path + strlen(dir) + 1; *p; p++)
        if (*p == '/') {
            *p = '\0';
            mkdir(path, 0755);
            *p = '/';
        }
}

int fmu_unpack(const char *path, const char *dir, char *err, size_t errlen)
{
    int zerr = 0;
    zip_t *z = zip_open(path, ZIP_RDONLY, &zerr);
    zip_int64_t n;
    if (!z) {
        snprintf(err, errlen, "%s: not a zip archive (libzip error %d)", path, zerr);
        return -1;
    }
    n = zip_get_num_entries(z, 0);
    for (zip_int64_t i = 0; i < n; i++) {
        const char *name = zip_get_name(z, (zip_uint64_t)i, 0);
        char out[4096], chunk[65536];
        zip_file_t *zf;
        FILE *f;
        zip_int64_t got;
        if (!name || strstr(name, "..") || name[strlen(name) - 1] == '/')
            continue;
        make_parents(dir, name);
        snprintf(out, sizeof out, "%s/%s", dir, name);
        if (!(zf = zip_fopen_index(z, (zip_uint64_t)i, 0)) || !(f = fopen(out, "wb"))) {
            snprintf(err, errlen, "%s: cannot unpack %s", path, name);
            if (zf)
                zip_fclose(zf);
            zip_close(z);
            return -1;
        }
        while ((got = zip_fread(zf, chunk, sizeof chunk)) > 0)
            fwrite(chunk, 1, (size_t)got, f);
        fclose(f);
        zip_fclose(zf);
    }
    zip_close(z);
    return 0;
}

static void unescape(char *s)
{
    static const struct { const char *ent; char ch; } ents[] = {
        {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
    char *w = s;
    for (const char *r = s; *r;) {
        size_t k, n = sizeof ents / sizeof ents[0];
        for (k = 0; k < n; k++)
            if (strncmp(r, ents[k].ent, strlen(ents[k].ent)) == 0)
                break;
        if (k < n)
            *w++ = ents[k].ch, r += strlen(ents[k].ent);
        else
            *w++ = *r++;
    }
    *w = '\0';
}

void fmu_attr(const char *attrs, const char *name, char *out, size_t outlen)
{
    const char *p = attrs;
    out[0] = '\0';
    while (*p) { /* name="value" pairs, in order: no search inside a value */
        const char *eq, *q0, *q1;
        while (*p == ' ' || *p == '\n' || *p == '\t' || *p == '\r')
            p++;
        if (!(eq = strchr(p, '=')) || eq[1] != '"' || !(q1 = strchr(eq + 2, '"')))
            return;
        q0 = eq + 2;
        if ((size_t)(eq - p) == strlen(name) && strncmp(p, name, (size_t)(eq - p)) == 0) {
            size_t n = (size_t)(q1 - q0) < outlen ? (size_t)(q1 - q0) : outlen - 1;
            memcpy(out, q0, n);
            out[n] = '\0';
            unescape(out);
            return;
        }
        p = q1 + 1;
    }
}

/* The attribute text of the element starting at tag ("<Name ..."): into out, *end past it. */
static const char *element_attrs(const char *tag, char *out, size_t outlen)
{
    const char *a = tag + 1, *close;
    while (*a && *a != ' ' && *a != '>' && *a != '/' && *a != '\n')
        a++;
    close = strchr(a, '>');
    if (!close)
        return NULL;
    {
        size_t n = (size_t)(close - a);
        if (n > 0 && close[-1] == '/')
            n--;
        if (n >= outlen)
            n = outlen - 1;
        memcpy(out, a, n);
        out[n] = '\0';
    }
    return close + 1;
}

static int *read_unknowns(const char *xml, const char *section, int *count)
{
    char open[64], closing[64], attrs[256], idx[32];
    const char *p, *end;
    int *list = NULL, n = 0;
    snprintf(open, sizeof open, "<%s>", section);
    snprintf(closing, sizeof closing, "</%s>", section);
    *count = 0;
    if (!(p = strstr(xml, open)) || !(end = strstr(p, closing)))
        return NULL;
    while ((p = strstr(p, "<Unknown")) && p < end) {
        int *grown = realloc(list, (size_t)(n + 1) * sizeof *list);
        if (!grown)
            break;
        list = grown;
        p = element_attrs(p, attrs, sizeof attrs);
        fmu_attr(attrs, "index", idx, sizeof idx);
        list[n++] = atoi(idx);
    }
    *count = n;
    return list;
}

int fmu_model_read(const char *xml, fmu_model *m, char *err, size_t errlen)
{
    char attrs[8192];
    char value[300];
    const char *p;
    memset(m, 0, sizeof *m);
    if (!(p = strstr(xml, "<fmiModelDescription")) || !element_attrs(p, attrs, sizeof attrs)) {
        snprintf(err, errlen, "no fmiModelDescription element");
        return -1;
    }
    fmu_attr(attrs, "fmiVersion", m->fmi_version, sizeof m->fmi_version);
    fmu_attr(attrs, "guid", m->guid, sizeof m->guid);
    if ((p = strstr(xml, "<CoSimulation")) && element_attrs(p, m->cosim, sizeof m->cosim))
        fmu_attr(m->cosim, "modelIdentifier", m->model_id, sizeof m->model_id);
    if ((p = strstr(xml, "<DefaultExperiment")) && element_attrs(p, attrs, sizeof attrs)) {
        fmu_attr(attrs, "stopTime", value, sizeof value);
        m->stop_time = atof(value);
        fmu_attr(attrs, "stepSize", value, sizeof value);
        m->step_size = atof(value);
    }
    for (p = xml; (p = strstr(p, "<Unit ")); m->n_units++) {
        char (*grown)[40] = realloc(m->units, (size_t)(m->n_units + 1) * sizeof *m->units);
        if (!grown)
            return -1;
        m->units = grown;
        p = element_attrs(p, attrs, sizeof attrs);
        fmu_attr(attrs, "name", m->units[m->n_units], sizeof m->units[0]);
    }
    for (p = xml; (p = strstr(p, "<ScalarVariable")); m->n++) {
        fmu_scalar *s, *grown = realloc(m->v, (size_t)(m->n + 1) * sizeof *m->v);
        const char *child;
        if (!grown)
            return -1;
        m->v = grown;
        s = &m->v[m->n];
        memset(s, 0, sizeof *s);
        p = element_attrs(p, attrs, sizeof attrs);
        fmu_attr(attrs, "name", s->name, sizeof s->name);
        fmu_attr(attrs, "valueReference", value, sizeof value);
        s->vr = (unsigned)strtoul(value, NULL, 10);
        fmu_attr(attrs, "causality", s->causality, sizeof s->causality);
        fmu_attr(attrs, "variability", s->variability, sizeof s->variability);
        fmu_attr(attrs, "initial", s->initial, sizeof s->initial);
        s->has_initial = strstr(attrs, " initial=\"") != NULL;
        while (*p == ' ' || *p == '\n')
            p++;
        child = p;
        if (*child == '<') {
            const char *t = child + 1;
            size_t k = 0;
            while (*t && *t != ' ' && *t != '/' && k + 1 < sizeof s->type)
                s->type[k++] = *t++;
            s->type[k] = '\0';
            p = element_attrs(child, attrs, sizeof attrs);
            fmu_attr(attrs, "unit", s->unit, sizeof s->unit);
            s->has_unit = strstr(attrs, "unit=\"") != NULL;
            fmu_attr(attrs, "start", s->start, sizeof s->start);
            s->has_start = strstr(attrs, "start=\"") != NULL;
        }
    }
    m->outputs = read_unknowns(xml, "Outputs", &m->n_outputs);
    m->initial = read_unknowns(xml, "InitialUnknowns", &m->n_initial);
    return 0;
}

void fmu_model_free(fmu_model *m)
{
    free(m->v);
    free(m->units);
    free(m->outputs);
    free(m->initial);
    memset(m, 0, sizeof *m);
}

const fmu_scalar *fmu_model_find(const fmu_model *m, const char *name)
{
    for (int i = 0; i < m->n; i++)
        if (strcmp(m->v[i].name, name) == 0)
            return &m->v[i];
    return NULL;
}

int fmu_api_load(const char *path, fmu_api *api, char *err, size_t errlen)
{
    memset(api, 0, sizeof *api);
    if (!(api->dl = dlopen(path, RTLD_NOW | RTLD_LOCAL))) {
        snprintf(err, errlen, "dlopen %s: %s", path, dlerror());
        return -1;
    }
#define FIND(field, name)                                                                                                \
    do {                                                                                                                \
        *(void **)&api->field = dlsym(api->dl, name);                                                                   \
        if (!api->field) {                                                                                              \
            snprintf(err, errlen, "%s: no function %s", path, name);                                                    \
            return -1;                                                                                                  \
        }                                                                                                               \
    } while (0)
    FIND(instantiate, "fmi2Instantiate");
    FIND(free_instance, "fmi2FreeInstance");
    FIND(setup_experiment, "fmi2SetupExperiment");
    FIND(enter_init, "fmi2EnterInitializationMode");
    FIND(exit_init, "fmi2ExitInitializationMode");
    FIND(terminate, "fmi2Terminate");
    FIND(reset, "fmi2Reset");
    FIND(get_real, "fmi2GetReal");
    FIND(set_real, "fmi2SetReal");
    FIND(get_string, "fmi2GetString");
    FIND(set_string, "fmi2SetString");
    FIND(do_step, "fmi2DoStep");
    FIND(get_fmu_state, "fmi2GetFMUstate");
    FIND(get_boolean_status, "fmi2GetBooleanStatus");
    FIND(get_real_status, "fmi2GetRealStatus");
    FIND(get_version, "fmi2GetVersion");
    FIND(get_types_platform, "fmi2GetTypesPlatform");
#undef FIND
    return 0;
}

void fmu_api_close(fmu_api *api)
{
    if (api->dl)
        dlclose(api->dl);
    memset(api, 0, sizeof *api);
}

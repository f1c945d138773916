/* binding_support: the public functions a binding needs because it cannot compile against
 * cutdrive.h (python/cutdrive reads the library through ctypes): the summary's size, its
 * figures by position and its warning, and the parameter catalogue's word on a key. Each is a
 * view of what summary_json.c and param_catalogue.c already hold; no new data. */
#include <stddef.h>

#include "cutdrive.h"
#include "param_catalogue.h"
#include "summary.h"

size_t cd_summary_size(void) { return sizeof(cd_summary); }

int cd_summary_n_figures(const cd_summary *s)
{
    const char *keys[CD_REPLICATES_MAX_FIGURES];
    double values[CD_REPLICATES_MAX_FIGURES];
    return (int)cd_summary_figures(s, keys, values, CD_REPLICATES_MAX_FIGURES);
}

const char *cd_summary_figure(const cd_summary *s, int i, double *value)
{
    const char *keys[CD_REPLICATES_MAX_FIGURES];
    double values[CD_REPLICATES_MAX_FIGURES];
    int n = (int)cd_summary_figures(s, keys, values, CD_REPLICATES_MAX_FIGURES);
    if (i < 0 || i >= n)
        return NULL;
    if (value)
        *value = values[i];
    return keys[i];
}

const char *cd_summary_warning(const cd_summary *s) { return s->warning; }

int cd_param_describe(const char *section, const char *key, const char **unit, const char **meaning, const char **models)
{
    const cd_param_doc *d = cd_param_doc_find(section, key);
    if (!d)
        return -1;
    if (unit)
        *unit = d->unit;
    if (meaning)
        *meaning = d->meaning;
    if (models)
        *models = d->models;
    return 0;
}

/* case_bundle: a loaded case written into one folder that loads as the same case on its own:
 * its resolved parameter set as case.ini (every entry with where it came from, the files its
 * models read named by their base names) and those files beside it. What an FMU carries as its
 * resources (cutdrive export-fmu). */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "case_view.h"
#include "cutdrive.h"
#include "params.h"

static const char *base_name(const char *path)
{
    const char *slash = strrchr(path, '/');
    return slash ? slash + 1 : path;
}

/* Copies the file at from to dir/its base name. */
static int copy_into(const char *from, const char *dir, char *err, size_t errlen)
{
    char to[4096];
    char chunk[65536];
    size_t n;
    int rc = 0;
    FILE *in, *out;
    snprintf(to, sizeof to, "%s/%s", dir, base_name(from));
    if (!(in = fopen(from, "rb"))) {
        snprintf(err, errlen, "%s: cannot read: %s", from, strerror(errno));
        return -1;
    }
    if (!(out = fopen(to, "wb"))) {
        snprintf(err, errlen, "%s: cannot write: %s", to, strerror(errno));
        fclose(in);
        return -1;
    }
    while (rc == 0 && (n = fread(chunk, 1, sizeof chunk, in)) > 0)
        if (fwrite(chunk, 1, n, out) != n)
            rc = -1;
    if (ferror(in) || fclose(out) != 0)
        rc = -1;
    fclose(in);
    if (rc != 0)
        snprintf(err, errlen, "%s: cannot copy to %s", from, to);
    return rc;
}

int cd_case_write_bundle(const cd_case *c, const char *dir, char *err, size_t errlen)
{
    const cd_params *p = cd_case_params(c);
    size_t n = cd_params_n_tables(p), len = cd_params_dump_flat(p, NULL, 0);
    char path[4096], *text;
    FILE *f;
    int rc = 0;
    for (size_t i = 0; i < n; i++)
        for (size_t j = 0; j < i; j++)
            if (strcmp(base_name(cd_params_table(p, i)), base_name(cd_params_table(p, j))) == 0) {
                snprintf(err, errlen, "%s and %s have one base name: a bundle holds its files side by side",
                         cd_params_table(p, j), cd_params_table(p, i));
                return -1;
            }
    for (size_t i = 0; i < n; i++)
        if (strcmp(base_name(cd_params_table(p, i)), CD_BUNDLE_CASE) == 0) {
            snprintf(err, errlen, "%s: a table named %s would overwrite the bundle's case", cd_params_table(p, i),
                     CD_BUNDLE_CASE);
            return -1;
        }
    if (!(text = malloc(len + 1))) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    cd_params_dump_flat(p, text, len + 1);
    snprintf(path, sizeof path, "%s/%s", dir, CD_BUNDLE_CASE);
    if (!(f = fopen(path, "w"))) {
        snprintf(err, errlen, "%s: cannot write: %s", path, strerror(errno));
        free(text);
        return -1;
    }
    if (fprintf(f, "; the resolved parameter set of a cutdrive %s case (each entry: where it came from)\n\n%s",
                cd_version(), text) < 0)
        rc = -1;
    if (fclose(f) != 0 || rc != 0) {
        snprintf(err, errlen, "%s: cannot write", path);
        rc = -1;
    }
    free(text);
    for (size_t i = 0; rc == 0 && i < n; i++)
        rc = copy_into(cd_params_table(p, i), dir, err, errlen);
    return rc;
}

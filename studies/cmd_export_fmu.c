/* cmd_export_fmu: `cutdrive export-fmu CASE.ini --out NAME.fmu [--inputs ...] [--outputs ...]`
 * (issue 19) — a case packed as an FMI 2.0 co-simulation FMU: a zip archive (libzip) of
 * modelDescription.xml (studies/fmu_description.c), the slave library (fmu/fmu_slave.c, built
 * as cutdrive_fmu.so beside the program) as binaries/linux64/NAME.so, and the case as one
 * folder under resources/ (cd_case_write_bundle). The description is written from the case the
 * resources hold, loaded back: the variables and the GUID are those the slave will find. */
#include <dirent.h>
#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zip.h>

#include "cli.h"
#include "commands.h"
#include "cutdrive.h"
#include "fmu_description.h"
#include "fmu_variables.h"
#include "text.h"

#define MAX_OVERRIDES 256

typedef struct export_args {
    const char *case_path, *out, *inputs, *outputs;
    const char *overrides[MAX_OVERRIDES];
    int n_over;
} export_args;

static int parse(int argc, char **argv, export_args *a)
{
    cd_cli_parser p;
    const char *word;
    int o;
    cd_cli_begin(&p, "export-fmu", argc, argv);
    while ((o = cd_cli_next(&p, &word)) != CD_CLI_END) {
        if (o == CD_CLI_STOP)
            return p.status == 0 ? -1 : p.status;
        if (o == CD_CLI_WORD) {
            if (a->case_path) {
                fprintf(stderr, "cutdrive export-fmu: unexpected argument '%s' (one case; see cutdrive export-fmu --help)\n", word);
                return 2;
            }
            a->case_path = word;
            continue;
        }
        switch ((cd_export_fmu_option)o) {
        case CD_OPT_FMU_OUT: a->out = word; break;
        case CD_OPT_FMU_INPUTS: a->inputs = word; break;
        case CD_OPT_FMU_OUTPUTS: a->outputs = word; break;
        case CD_OPT_FMU_SET:
            if (a->n_over >= MAX_OVERRIDES) {
                fprintf(stderr, "cutdrive export-fmu: at most %d --set options\n", MAX_OVERRIDES);
                return 2;
            }
            a->overrides[a->n_over++] = word;
            break;
        }
    }
    if (!a->case_path) {
        fprintf(stderr, "cutdrive export-fmu: no case file given (see cutdrive export-fmu --help)\n");
        return 2;
    }
    if (!a->out) {
        fprintf(stderr, "cutdrive export-fmu: no --out NAME.fmu given\n");
        return 2;
    }
    return 0;
}

/* The modelIdentifier: NAME of NAME.fmu made a C identifier (the slave library's file name). */
static int model_identifier(const char *out, char *id, size_t idlen)
{
    const char *base = strrchr(out, '/') ? strrchr(out, '/') + 1 : out;
    size_t n = strlen(base), k = 0;
    if (n < 5 || strcmp(base + n - 4, ".fmu") != 0) {
        fprintf(stderr, "cutdrive export-fmu: --out '%s': the FMU's name ends in .fmu\n", out);
        return -1;
    }
    if (idlen < 2)
        return -1;
    if (base[0] >= '0' && base[0] <= '9')
        id[k++] = '_';
    for (size_t i = 0; i < n - 4 && k + 1 < idlen; i++) {
        char ch = base[i];
        id[k++] = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ? ch : '_';
    }
    id[k] = '\0';
    return 0;
}

#ifndef CUTDRIVE_FMU_FROM_BIN
#define CUTDRIVE_FMU_FROM_BIN "../lib/cutdrive"
#endif

/* The slave library built with this program: beside it (the build tree), or where the install
 * put it (LIBDIR/cutdrive, relative to BINDIR). */
static int find_slave_library(char *path, size_t pathlen)
{
    static const char *const where[] = {"%s/cutdrive_fmu.so", "%s/" CUTDRIVE_FMU_FROM_BIN "/cutdrive_fmu.so", NULL};
    char exe[PATH_MAX - 64]; /* room for the names appended to it */
    ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (n <= 0)
        return -1;
    exe[n] = '\0';
    if (strrchr(exe, '/'))
        *strrchr(exe, '/') = '\0';
    for (int i = 0; where[i]; i++) {
        struct stat st;
        snprintf(path, pathlen, where[i], exe);
        if (stat(path, &st) == 0 && S_ISREG(st.st_mode))
            return 0;
    }
    snprintf(path, pathlen, "%s/cutdrive_fmu.so", exe);
    return -1;
}

/* Marks in listed the variables the selection names (list: "a,b"; NULL: all of kinds; "":
 * none) and refuses a name that is none of them. */
static int select_names(const fmu_vars *vs, const char *list, int inputs, unsigned char *listed)
{
    char item[160];
    const char *s = list;
    for (int i = 0; !list && i < vs->n; i++)
        if ((vs->v[i].kind == FMU_INPUT) == inputs && vs->v[i].kind != FMU_PARAMETER)
            listed[i] = 1;
    while (list && list[0] && cd_text_list_next(&s, ",", item, sizeof item) == 1) {
        int found = 0;
        for (int i = 0; i < vs->n; i++) {
            const fmu_var *v = &vs->v[i];
            size_t n = strlen(item);
            int stat_of = v->kind >= FMU_STEP_MEAN && strncmp(v->name, item, n) == 0 && v->name[n] == '.';
            if (v->kind == FMU_PARAMETER || (v->kind == FMU_INPUT) != inputs)
                continue;
            if (strcmp(v->name, item) == 0 || (!inputs && stat_of))
                listed[i] = 1, found = 1;
        }
        if (!found) {
            fprintf(stderr, "cutdrive export-fmu: --%s: '%s' is not %s of this case; it has:", inputs ? "inputs" : "outputs",
                    item, inputs ? "an input" : "an output");
            for (int i = 0; i < vs->n; i++)
                if (vs->v[i].kind != FMU_PARAMETER && (vs->v[i].kind == FMU_INPUT) == inputs && vs->v[i].kind < FMU_STEP_MEAN)
                    fprintf(stderr, " %s", vs->v[i].name);
            fprintf(stderr, "\n");
            return -1;
        }
    }
    /* a parameter stays one unless its input is exposed */
    for (int i = 0; i < vs->n; i++)
        if (vs->v[i].kind == FMU_PARAMETER)
            listed[i] = 1;
    for (int i = 0; i < vs->n; i++)
        if (vs->v[i].kind == FMU_INPUT && listed[i] && vs->v[i].replaces >= 0)
            listed[vs->v[i].replaces] = 0;
    return 0;
}

/* Removes the staging folder's files and the folder. */
static void remove_stage(const char *dir)
{
    DIR *d = opendir(dir);
    struct dirent *e;
    char path[PATH_MAX + 300];
    while (d && (e = readdir(d)))
        if (strcmp(e->d_name, ".") != 0 && strcmp(e->d_name, "..") != 0) {
            snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
            remove(path);
        }
    if (d)
        closedir(d);
    rmdir(dir);
}

/* The archive: modelDescription.xml from memory, the library and every file of the staged
 * resources. Written as OUT.tmp and renamed over OUT when complete. */
static int write_archive(const char *out, const char *xml, size_t xml_len, const char *library, const char *model_id,
                         const char *stage)
{
    char tmp[PATH_MAX], name[PATH_MAX + 64], path[PATH_MAX + 300];
    int zerr = 0;
    zip_t *z;
    DIR *d;
    struct dirent *e;
    zip_source_t *src;
    snprintf(tmp, sizeof tmp, "%s.tmp", out);
    if (!(z = zip_open(tmp, ZIP_CREATE | ZIP_TRUNCATE, &zerr))) {
        fprintf(stderr, "cutdrive export-fmu: %s: cannot create the archive (libzip error %d)\n", tmp, zerr);
        return -1;
    }
    if (!(src = zip_source_buffer(z, xml, xml_len, 0)) || zip_file_add(z, "modelDescription.xml", src, ZIP_FL_ENC_UTF_8) < 0)
        goto fail;
    snprintf(name, sizeof name, "binaries/linux64/%s.so", model_id);
    if (!(src = zip_source_file(z, library, 0, -1)) || zip_file_add(z, name, src, ZIP_FL_ENC_UTF_8) < 0)
        goto fail;
    if (!(d = opendir(stage)))
        goto fail;
    while ((e = readdir(d)))
        if (e->d_name[0] != '.') {
            snprintf(path, sizeof path, "%s/%s", stage, e->d_name);
            snprintf(name, sizeof name, "resources/%s", e->d_name);
            if (!(src = zip_source_file(z, path, 0, -1)) || zip_file_add(z, name, src, ZIP_FL_ENC_UTF_8) < 0) {
                closedir(d);
                goto fail;
            }
        }
    closedir(d);
    if (zip_close(z) != 0) { /* the files are read here */
        fprintf(stderr, "cutdrive export-fmu: %s: %s\n", tmp, zip_strerror(z));
        zip_discard(z);
        remove(tmp);
        return -1;
    }
    if (rename(tmp, out) != 0) {
        fprintf(stderr, "cutdrive export-fmu: cannot rename %s to %s: %s\n", tmp, out, strerror(errno));
        remove(tmp);
        return -1;
    }
    return 0;
fail:
    fprintf(stderr, "cutdrive export-fmu: %s: %s\n", tmp, zip_strerror(z));
    zip_discard(z);
    remove(tmp);
    return -1;
}

/* The description of the staged case, with the selection; into *xml (malloc'd). */
static int describe(const export_args *a, cd_case *staged, const char *staged_case, const char *model_id, char **xml,
                    size_t *xml_len)
{
    fmu_vars vs;
    unsigned char *listed = NULL;
    char err[1024], guid[64], source[1200];
    FILE *f;
    int rc = 2;
    if (fmu_vars_build(staged, &vs, err, sizeof err) != 0) {
        fprintf(stderr, "cutdrive export-fmu: %s\n", err);
        return 1;
    }
    if (!(listed = calloc((size_t)vs.n + 1, 1)))
        goto done;
    if (select_names(&vs, a->inputs, 1, listed) != 0 || select_names(&vs, a->outputs, 0, listed) != 0)
        goto done;
    fmu_guid(staged, staged_case, guid, sizeof guid);
    snprintf(source, sizeof source, "cutdrive case %s", a->case_path);
    if (!(f = open_memstream(xml, xml_len))) {
        rc = 1;
        goto done;
    }
    rc = fmu_write_description(f, staged, &vs, listed, model_id, guid, source) != 0 ? 1 : 0;
    if (fclose(f) != 0)
        rc = 1;
    if (rc == 0) {
        int n = 0;
        for (int i = 0; i < vs.n; i++)
            n += listed[i];
        printf("%d variables (parameters, inputs, outputs), GUID %s\n", n, guid);
    }
done:
    free(listed);
    fmu_vars_free(&vs);
    return rc;
}

int cd_cmd_export_fmu(int argc, char **argv)
{
    export_args a;
    cd_case *c, *staged = NULL;
    char err[1024], model_id[128], library[PATH_MAX], stage[] = "/tmp/cutdrive-fmu-XXXXXX", staged_case[64];
    char *xml = NULL;
    size_t xml_len = 0;
    int rc;
    memset(&a, 0, sizeof a);
    if ((rc = parse(argc, argv, &a)) != 0)
        return rc < 0 ? 0 : rc;
    if (model_identifier(a.out, model_id, sizeof model_id) != 0)
        return 2;
    if (find_slave_library(library, sizeof library) != 0) {
        fprintf(stderr, "cutdrive export-fmu: the slave library %s is not there (it is built and installed with the "
                        "program)\n", library);
        return 1;
    }
    if (!(c = cd_case_load(a.case_path, a.n_over, a.overrides, err, sizeof err))) {
        fprintf(stderr, "cutdrive export-fmu: %s\n", err);
        return 2;
    }
    if (!mkdtemp(stage)) {
        fprintf(stderr, "cutdrive export-fmu: cannot make a staging folder: %s\n", strerror(errno));
        cd_case_destroy(c);
        return 1;
    }
    rc = cd_case_write_bundle(c, stage, err, sizeof err) != 0 ? 1 : 0;
    cd_case_destroy(c);
    if (rc != 0)
        fprintf(stderr, "cutdrive export-fmu: %s\n", err);
    snprintf(staged_case, sizeof staged_case, "%s/%s", stage, CD_BUNDLE_CASE);
    if (rc == 0 && !(staged = cd_case_load(staged_case, 0, NULL, err, sizeof err))) {
        /* the bundle must load as the case it came from: a failure here is the exporter's bug */
        fprintf(stderr, "cutdrive export-fmu: the packed case does not load: %s\n", err);
        rc = 1;
    }
    if (rc == 0)
        rc = describe(&a, staged, staged_case, model_id, &xml, &xml_len);
    if (rc == 0)
        rc = write_archive(a.out, xml, xml_len, library, model_id, stage) != 0 ? 1 : 0;
    if (rc == 0)
        printf("wrote %s (modelIdentifier %s)\n", a.out, model_id);
    cd_case_destroy(staged);
    free(xml);
    remove_stage(stage);
    return rc;
}

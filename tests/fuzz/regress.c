/* regress: replays the fuzz regression inputs (tests/fuzz/regressions/, or the directory given
 * as the first argument) through every fuzz target: the parameter loader (fuzz_params.c), the
 * CSV reader (fuzz_csv.c), the case loader (fuzz_case.c), the study loader and grid builder
 * (fuzz_study.c) and the journal (fuzz_journal.c), with the same invariants as under
 * libFuzzer. Built in the normal test suite (and so also under ASan/UBSan in build-asan).
 * Prints "N passed, M failed"; exit 0 only when nothing failed and at least one input ran.
 */
#include "fuzz_common.h"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int read_file(const char *path, uint8_t **data, size_t *size)
{
    FILE *f = fopen(path, "rb");
    uint8_t *buf = NULL;
    size_t n = 0, cap = 0, got;
    if (!f)
        return -1;
    do {
        if (cap - n < 4096) {
            uint8_t *nb = realloc(buf, cap ? cap * 2 : 8192);
            if (!nb) {
                free(buf);
                fclose(f);
                return -1;
            }
            buf = nb;
            cap = cap ? cap * 2 : 8192;
        }
        got = fread(buf + n, 1, cap - n, f);
        n += got;
    } while (got > 0);
    fclose(f);
    *data = buf;
    *size = n;
    return 0;
}

static int by_name(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

int main(int argc, char **argv)
{
    const char *dir = argc > 1 ? argv[1] : "tests/fuzz/regressions";
    DIR *d = opendir(dir);
    struct dirent *de;
    char **names = NULL;
    size_t n = 0, cap = 0, i;
    int passed = 0, failed = 0;

    if (!d) {
        fprintf(stderr, "regress: cannot open '%s'\n", dir);
        return 1;
    }
    while ((de = readdir(d)) != NULL) {
        if (de->d_name[0] == '.')
            continue;
        if (n == cap) {
            char **nn = realloc(names, (cap = cap ? cap * 2 : 64) * sizeof *names);
            if (!nn)
                return 1;
            names = nn;
        }
        names[n] = malloc(strlen(de->d_name) + 1);
        if (!names[n])
            return 1;
        strcpy(names[n++], de->d_name);
    }
    closedir(d);
    if (n)
        qsort(names, n, sizeof *names, by_name);

    for (i = 0; i < n; i++) {
        char path[4096];
        uint8_t *data = NULL;
        size_t size = 0;
        int before = cd_fuzz_failures;
        snprintf(path, sizeof path, "%s/%s", dir, names[i]);
        if (read_file(path, &data, &size) != 0) {
            fprintf(stderr, "%s: cannot read\n", path);
            failed++;
        } else {
            cd_fuzz_params(data, size);
            cd_fuzz_csv(data, size);
            cd_fuzz_case(data, size);
            cd_fuzz_study(data, size);
            cd_fuzz_journal(data, size);
            if (cd_fuzz_failures != before) {
                fprintf(stderr, "FAIL %s\n", names[i]);
                failed++;
            } else {
                passed++;
            }
        }
        free(data);
        free(names[i]);
    }
    free(names);
    printf("%d passed, %d failed\n", passed, failed);
    return failed == 0 && passed > 0 ? 0 : 1;
}

/* fuzz_common: shared helpers of the fuzz targets (tests/fuzz/fuzz_*.c) and of the regression
 * runner (tests/fuzz/regress.c).
 *
 * Each target is a plain function cd_fuzz_<name>(data, size); the libFuzzer entry point
 * LLVMFuzzerTestOneInput is defined in the target's file unless CD_FUZZ_REGRESS is defined (the
 * regression runner links all targets into one program). An invariant that does not hold is
 * reported with CD_FUZZ_CHECK: under libFuzzer it aborts (a crash the fuzzer records), in the
 * regression runner it counts a failure and the runner goes on with the next input.
 *
 * Files: every target works in its own scratch directory (cd_fuzz_dir), created once per process
 * under $TMPDIR (or /tmp) and removed at exit. Inputs can only reach files inside it: the targets
 * reject inputs that could name a path outside (see each target), so a run never reads devices
 * or files of the machine and stays deterministic.
 */
#ifndef CD_FUZZ_COMMON_H
#define CD_FUZZ_COMMON_H

#include <stddef.h>
#include <stdint.h>

int cd_fuzz_params(const uint8_t *data, size_t size);
int cd_fuzz_csv(const uint8_t *data, size_t size);
int cd_fuzz_case(const uint8_t *data, size_t size);
int cd_fuzz_study(const uint8_t *data, size_t size);
int cd_fuzz_journal(const uint8_t *data, size_t size);

/* Failed invariants so far (regression runner). */
extern int cd_fuzz_failures;
void cd_fuzz_fail(const char *file, int line, const char *what);
#define CD_FUZZ_CHECK(cond)                                                                        \
    do {                                                                                           \
        if (!(cond))                                                                               \
            cd_fuzz_fail(__FILE__, __LINE__, #cond);                                               \
    } while (0)

/* Scratch directory of one target ("params", "csv", "case"), created on first use; its path
 * (no trailing '/'), or NULL when it cannot be created (the target then skips file tests). */
const char *cd_fuzz_dir(const char *target);
/* Writes n bytes to dir/name (registered for removal at exit). 0 ok, -1 error. */
int cd_fuzz_write(const char *dir, const char *name, const void *data, size_t n);
/* Copies the file src to dir/name. 0 ok, -1 error. */
int cd_fuzz_copy(const char *src, const char *dir, const char *name);
/* malloc'ed NUL-terminated copy of the input (NULs inside stay: C-string users see a prefix). */
char *cd_fuzz_cstr(const uint8_t *data, size_t size);
/* 1 when some line of an INI input has a '/' before its comment (the first ';' or '#' at the
 * start of the line or after a blank): the part of a line where the loader could find a path,
 * in an include list or a file-name value, that leaves the scratch directory. */
int cd_fuzz_ini_has_path(const uint8_t *data, size_t size);
/* 1 when the input contains the byte string s. */
int cd_fuzz_contains(const uint8_t *data, size_t size, const char *s);

#endif

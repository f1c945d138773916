/* testkit: shared assertion helpers (see testkit.h). */
#include "testkit.h"

#include "cutdrive.h"

#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>

static int tk_passed, tk_failed;

void tk_check(int ok, const char *file, int line, const char *fmt, ...)
{
    va_list ap;
    if (ok) {
        tk_passed++;
        return;
    }
    tk_failed++;
    fprintf(stderr, "%s:%d: FAILED: ", file, line);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
}

void tk_close(double actual, double expected, double rel_tol, double abs_tol,
              const char *what, const char *file, int line)
{
    double tol = abs_tol + rel_tol * fabs(expected);
    int ok = isfinite(actual) && fabs(actual - expected) <= tol;
    tk_check(ok, file, line, "%s = %.9g, expected %.9g (tolerance %.3g)", what, actual, expected, tol);
    if (ok)
        printf("  ok  %-48s %.6g (expected %.6g)\n", what, actual, expected);
}

int tk_finish(void)
{
    printf("%d passed, %d failed\n", tk_passed, tk_failed);
    return tk_failed == 0 ? 0 : 1;
}

int tk_run(const char *cmd, char *buf, size_t buflen)
{
    FILE *p = popen(cmd, "r");
    size_t used = 0;
    int status;
    if (!p)
        return -1;
    if (buflen)
        buf[0] = '\0';
    while (buflen && used + 1 < buflen) {
        size_t got = fread(buf + used, 1, buflen - 1 - used, p);
        if (got == 0)
            break;
        used += got;
    }
    if (buflen)
        buf[used] = '\0';
    {   /* drain whatever did not fit so the child is not blocked on a full pipe */
        char sink[4096];
        while (fread(sink, 1, sizeof sink, p) > 0) {
        }
    }
    status = pclose(p);
    if (status == -1)
        return -1;
    status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    tk_check(status != TK_SANITIZER_EXIT && !(buflen && (strstr(buf, "ERROR: AddressSanitizer") || strstr(buf, "ERROR: LeakSanitizer") ||
                                                         strstr(buf, "runtime error:"))),
             __FILE__, __LINE__, "sanitizer report (exit %d) in: %s\n%s", status, cmd, buflen ? buf : "");
    return status;
}

cd_case *tk_load_case(const char *path, int n_overrides, const char *const *overrides)
{
    char err[1024];
    cd_case *c = cd_case_load(path, n_overrides, overrides, err, sizeof err);
    TK_CHECK(c != NULL, "load %s: %s", path, err);
    return c;
}

int tk_run_case(cd_case *c, const cd_run_options *opt, cd_summary *s)
{
    char err[1024];
    cd_status st = cd_case_run(c, opt, s, err, sizeof err);
    TK_CHECK(st == CD_OK, "run: %s", err);
    return st == CD_OK;
}

void tk_write_file(const char *dir, const char *name, const char *text)
{
    char path[1024];
    FILE *f;
    snprintf(path, sizeof path, "%s/%s", dir, name);
    f = fopen(path, "w");
    TK_CHECK(f != NULL, "write %s", path);
    if (f) {
        fputs(text, f);
        fclose(f);
    }
}

char *tk_read_file(const char *path)
{
    FILE *f = fopen(path, "r");
    char *buf;
    long n;
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    n = ftell(f);
    rewind(f);
    buf = n >= 0 ? calloc((size_t)n + 1, 1) : NULL;
    if (buf && fread(buf, 1, (size_t)n, f) != (size_t)n)
        buf[0] = '\0';
    fclose(f);
    return buf;
}

int tk_program_begin(const char *name, const char **bin, char *dir, size_t dirlen)
{
    if (!(*bin = getenv("CUTDRIVE_BIN"))) {
        fprintf(stderr, "CUTDRIVE_BIN is not set (run through ctest)\n");
        return -1;
    }
    snprintf(dir, dirlen, "/tmp/cutdrive_%s_XXXXXX", name);
    if (!mkdtemp(dir)) {
        fprintf(stderr, "%s: cannot make a folder for the test's files\n", dir);
        return -1;
    }
    return 0;
}

int tk_program_end(const char *dir)
{
    char cmd[1100], out[256];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    tk_run(cmd, out, sizeof out);
    return tk_finish();
}

/* test_reports: the report's regression — reduced studies (studies/report/regression.sh) give the
 * tables committed in tests/reference/, numbers to 0.2 % (builds and compilers differ in the last
 * digits), text exactly. A change that moves a published-versus-simulated figure fails here; if
 * the change is meant, regenerate the references:
 *   OUT=tests/reference CUTDRIVE=build/cutdrive bash studies/report/regression.sh */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "testkit.h"

static const char *const tables[] = {"startup_compare", "startup_summary", "hybrid_modes_compare", "hybrid_modes_summary"};

/* next non-comment line of f into buf; 0 at the end */
static int next_line(FILE *f, char *buf, size_t len)
{
    while (fgets(buf, (int)len, f))
        if (buf[0] != '#')
            return 1;
    return 0;
}

static int same_field(const char *a, const char *b)
{
    char *ea, *eb;
    double x = strtod(a, &ea), y = strtod(b, &eb);
    if (ea != a && eb != b && *ea == '\0' && *eb == '\0')
        return fabs(x - y) <= 2e-3 * fmax(fabs(x), fabs(y)) + 1e-9;
    return strcmp(a, b) == 0;
}

static void compare_table(const char *name, const char *dir)
{
    char ref_path[512], new_path[512], a[4096], b[4096];
    FILE *fr, *fn;
    int line = 0, bad = 0;
    snprintf(ref_path, sizeof ref_path, "tests/reference/%s.csv", name);
    snprintf(new_path, sizeof new_path, "%s/%s.csv", dir, name);
    fr = fopen(ref_path, "r");
    fn = fopen(new_path, "r");
    TK_CHECK(fr && fn, "%s and %s exist", ref_path, new_path);
    if (!fr || !fn) {
        if (fr)
            fclose(fr);
        if (fn)
            fclose(fn);
        return;
    }
    for (;;) {
        int ha = next_line(fr, a, sizeof a), hb = next_line(fn, b, sizeof b);
        char *sa, *sb, *ta, *tb;
        if (!ha || !hb) {
            TK_CHECK(ha == hb, "%s: as many rows as the reference", name);
            break;
        }
        line++;
        a[strcspn(a, "\r\n")] = b[strcspn(b, "\r\n")] = '\0';
        for (ta = strtok_r(a, ",", &sa), tb = strtok_r(b, ",", &sb); ta || tb;
             ta = strtok_r(NULL, ",", &sa), tb = strtok_r(NULL, ",", &sb))
            if (!ta || !tb || !same_field(ta, tb)) {
                if (bad++ < 5)
                    fprintf(stderr, "  %s row %d: reference '%s', now '%s'\n", name, line, ta ? ta : "(none)", tb ? tb : "(none)");
                break;
            }
    }
    TK_CHECK(bad == 0, "%s matches tests/reference (%d rows differ)", name, bad);
    fclose(fr);
    fclose(fn);
}

int main(void)
{
    const char *bin = getenv("CUTDRIVE_BIN"), *dir = "build_test_reports";
    char cmd[1024], out[4096];
    if (!bin) {
        fprintf(stderr, "CUTDRIVE_BIN is not set (run through ctest)\n");
        return 1;
    }
    snprintf(cmd, sizeof cmd, "rm -rf %s && CUTDRIVE=%s OUT=%s bash studies/report/regression.sh 2>&1", dir, bin, dir);
    TK_CHECK(tk_run(cmd, out, sizeof out) == 0, "the reduced studies run: %s", out);
    for (size_t i = 0; i < sizeof tables / sizeof tables[0]; i++)
        compare_table(tables[i], dir);
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    tk_run(cmd, out, sizeof out);
    return tk_finish();
}

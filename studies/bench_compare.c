/* bench_compare: this build against another one in the same run (see bench_compare.h). */
#include "bench_compare.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "result_table.h"

void cd_bench_from_summary(const cd_summary *s, const char *const *keys, size_t n_keys, cd_bench_run *out)
{
    out->wall_s = s->wall_s;
    out->t_end_s = s->t_end_s;
    out->steps = s->steps;
    for (size_t k = 0; k < n_keys && k < CD_BENCH_MAX_KEYS; k++)
        if (cd_summary_get(s, keys[k], &out->figure[k]) != 0)
            out->figure[k] = NAN;
}

/* A top-level number of a summary JSON by its key ("key": value); NaN for null or absent. The
 * summary's keys are unique and its figures come before the nested per-signal objects. */
static double json_number(const char *json, const char *key)
{
    char pat[96];
    const char *at;
    char *end;
    double v;
    snprintf(pat, sizeof pat, "\"%s\": ", key);
    if (!(at = strstr(json, pat)))
        return NAN;
    at += strlen(pat);
    v = strtod(at, &end);
    return end == at ? NAN : v;
}

/* A word for /bin/sh in single quotes (a quote inside becomes '\'') */
static void shell_quote(char *buf, size_t len, const char *s)
{
    size_t o = 0;
    if (len < 3) {
        if (len)
            buf[0] = '\0';
        return;
    }
    buf[o++] = '\'';
    for (; *s && o + 6 < len; s++) {
        if (*s == '\'') {
            memcpy(buf + o, "'\\''", 4);
            o += 4;
        } else
            buf[o++] = *s;
    }
    buf[o++] = '\'';
    buf[o] = '\0';
}

static char *read_all(FILE *f)
{
    size_t cap = 1 << 16, n = 0;
    char *buf = malloc(cap);
    while (buf) {
        size_t got = fread(buf + n, 1, cap - n - 1, f);
        n += got;
        if (got == 0)
            break;
        if (n + 1 >= cap) {
            char *grown = realloc(buf, cap * 2);
            if (!grown) {
                free(buf);
                return NULL;
            }
            buf = grown, cap *= 2;
        }
    }
    if (buf)
        buf[n] = '\0';
    return buf;
}

int cd_bench_baseline(const char *bin, const char *dir, const char *case_path, int repeat, const char *const *keys, size_t n_keys,
                      cd_bench_run *out, char *err, size_t errlen)
{
    char qbin[1100], qcase[1100], qdir[1100], cmd[3600];
    shell_quote(qbin, sizeof qbin, bin);
    shell_quote(qcase, sizeof qcase, case_path);
    shell_quote(qdir, sizeof qdir, dir ? dir : ".");
    snprintf(cmd, sizeof cmd, "cd %s && %s simulate %s --summary - --quiet 2>/dev/null", qdir, qbin, qcase);
    for (int r = 0; r < repeat; r++) {
        FILE *p = popen(cmd, "r");
        char *json;
        int rc;
        double wall;
        if (!p) {
            snprintf(err, errlen, "baseline %s: could not start it", bin);
            return -1;
        }
        json = read_all(p);
        rc = pclose(p);
        if (!json || rc != 0 || !isfinite(wall = json_number(json, "wall_s"))) {
            snprintf(err, errlen, "baseline %s: its run of %s in %s failed (exit status %d%s)", bin, case_path, dir ? dir : ".", rc,
                     json && !strstr(json, "\"wall_s\"") ? ", no wall_s in its summary" : "");
            free(json);
            return -1;
        }
        if (r == 0 || wall < out->wall_s) {
            out->wall_s = wall;
            out->t_end_s = json_number(json, "t_end_s");
            out->steps = lround(json_number(json, "steps"));
            for (size_t k = 0; k < n_keys && k < CD_BENCH_MAX_KEYS; k++)
                out->figure[k] = json_number(json, keys[k]);
        }
        free(json);
    }
    return 0;
}

static void add_row(cd_table *t, const char *what, const char *unit, double now, double base)
{
    int r = cd_table_add_row(t);
    if (r < 0)
        return;
    cd_table_set(t, r, 0, "%s", what);
    cd_table_set(t, r, 1, "%s", unit);
    cd_table_set_number(t, r, 2, now);
    cd_table_set_number(t, r, 3, base);
    cd_table_set_number(t, r, 4, base != 0.0 ? now / base : NAN);
    printf("  %-36s %-7s %14.6g %14.6g %9.4f\n", what, unit, now, base, base != 0.0 ? now / base : NAN);
}

int cd_bench_compare_report(const char *case_path, const char *baseline_bin, const cd_bench_run *now,
                            const cd_bench_run *base, const char *const *keys, size_t n_keys, int repeat,
                            const char *out_dir_name, char *err, size_t errlen)
{
    cd_table t;
    int rc = 0;
    if (cd_table_init(&t, 5) != 0) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    cd_table_head(&t, 0, "quantity");
    cd_table_head(&t, 1, "unit");
    cd_table_head(&t, 2, "this_build");
    cd_table_head(&t, 3, "baseline");
    cd_table_head(&t, 4, "ratio");
    cd_table_note(&t, "cutdrive %s bench %s beside the baseline build %s, measured in the same run", cd_version(),
                  case_path, baseline_bin);
    cd_table_note(&t, "wall times: the best of %d runs of each build, taken in turns, the run only (loading excluded), one thread", repeat);
    cd_table_note(&t, "ratio = this build / baseline: below 1 is faster for costs; figures should be 1 to 0.1 %%");
    printf("beside the baseline %s (same run; best of %d runs each, taken in turns)\n", baseline_bin, repeat);
    printf("  %-36s %-7s %14s %14s %9s\n", "quantity", "unit", "this build", "baseline", "ratio");
    add_row(&t, "wall per run", "ms", 1e3 * now->wall_s, 1e3 * base->wall_s);
    add_row(&t, "cost per simulated second", "ms/s", 1e3 * now->wall_s / now->t_end_s, 1e3 * base->wall_s / base->t_end_s);
    add_row(&t, "cost per step", "us", 1e6 * now->wall_s / (double)now->steps, 1e6 * base->wall_s / (double)base->steps);
    add_row(&t, "steps", "", (double)now->steps, (double)base->steps);
    for (size_t k = 0; k < n_keys && k < CD_BENCH_MAX_KEYS; k++)
        if (isfinite(now->figure[k]) || isfinite(base->figure[k]))
            add_row(&t, keys[k], "", now->figure[k], base->figure[k]);
    if (out_dir_name) {
        char dir[1024];
        const char *slash = strrchr(out_dir_name, '/');
        snprintf(dir, sizeof dir, "%.*s", slash ? (int)(slash - out_dir_name) : 1, slash ? out_dir_name : ".");
        rc = cd_make_dir(dir, err, errlen);
        if (rc == 0)
            rc = cd_table_write(&t, dir, slash ? slash + 1 : out_dir_name, "bench: this build beside the baseline", err, errlen);
    }
    cd_table_free(&t);
    return rc;
}

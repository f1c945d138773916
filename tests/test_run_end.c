/* test_run_end: what ends a run (core/case_stepping.c): [run] duration_s, or equal work since the cut
 * started, [cutting] revolutions (a root of the solver) or [cutting] volume_m3 (a computed end).
 *  - 50 Hz and 25 Hz cuts over the same revolutions: each ends where its heads have turned them,
 *    to rounding (the run's own figure) and to the trace (its head speed integrated
 *    independently); the slower head takes as much longer as it is slower;
 *  - a cut of a given volume ends at t_cut + V / rate, between two grid samples;
 *  - machine B ends on revolutions too;
 *  - the error paths: two ends, none, an end the case cannot reach, a cap that comes first. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cd_math.h"
#include "cutdrive.h"
#include "testkit.h"

static char dir[256];

static double figure(const cd_summary *s, const char *key)
{
    double v = NAN;
    TK_CHECK(cd_summary_get(s, key, &v) == 0, "the summary has %s", key);
    return v;
}

/* The head angle turned from t0 to the trace's end: its head speed by the trapezoid rule on the
 * trace's own times (the last one is the root's, off the grid). */
static double turned_in_trace(const char *path, double t0)
{
    char *text = tk_read_file(path), *line;
    double sum = 0.0, t_prev = NAN, w_prev = NAN;
    if (!text)
        return NAN;
    line = strchr(text, '\n'); /* the header: t_s,head_speed_rad_s */
    while (line && line[1]) {
        char *end;
        double t = strtod(line + 1, &end), w = strtod(end + 1, NULL);
        if (t >= t0 - 1e-12) {
            if (!isnan(t_prev))
                sum += 0.5 * (w + w_prev) * (t - t_prev);
            t_prev = t, w_prev = w;
        }
        line = strchr(line + 1, '\n');
    }
    free(text);
    return sum;
}

static void test_revolutions(void)
{
    static const char *const cases[] = {"data/r130/cutting.ini", "data/r130/cutting_25Hz.ini"};
    const double revs = 2.0, t_cut = 2.5;
    double cut_time[2] = {NAN, NAN}, speed[2] = {NAN, NAN};
    for (int i = 0; i < 2; i++) {
        const char *over[] = {"cutting.revolutions=2"};
        char trace[512];
        cd_run_options opt = {trace, "head_speed", 1, NULL, 0};
        cd_summary s;
        cd_case *c = tk_load_case(cases[i], 1, over);
        snprintf(trace, sizeof trace, "%s/revs_%d.csv", dir, i);
        if (!c || !tk_run_case(c, &opt, &s)) {
            cd_case_destroy(c);
            continue;
        }
        TK_CLOSE(figure(&s, "cut_revolutions"), revs, 1e-9, 0, "the heads turned the revolutions, to rounding");
        TK_CLOSE(turned_in_trace(trace, t_cut) / CD_TWO_PI, revs, 1e-5, 0, "... and by the trace's head speed");
        TK_CHECK(fabs(s.t_end_s / 5e-4 - round(s.t_end_s / 5e-4)) > 1e-6, "it ends between grid samples (t = %.9g s)", s.t_end_s);
        cut_time[i] = s.t_end_s - t_cut;
        speed[i] = figure(&s, "mean_head_speed_rad_s");
        TK_CLOSE(figure(&s, "cut_volume_m3"), s.output_m3_h / 3600.0 * cut_time[i], 1e-12, 0, "the volume cut in that time");
        cd_case_destroy(c);
    }
    TK_CHECK(cut_time[1] > 1.8 * cut_time[0], "25 Hz takes about twice as long over the same revolutions (%g s, %g s)",
             cut_time[1], cut_time[0]);
    /* mean speed x time = angle: the time ratio is the inverse speed ratio (both means over the cut) */
    TK_CLOSE(cut_time[1] / cut_time[0], speed[0] / speed[1], 1e-3, 0, "time ratio = inverse head-speed ratio");
}

static void test_volume(void)
{
    const char *over[] = {"cutting.volume_m3=0.002"};
    cd_summary s;
    cd_case *c = tk_load_case("data/r130/cutting.ini", 1, over);
    if (c && tk_run_case(c, NULL, &s)) {
        double rate = s.output_m3_h / 3600.0;
        TK_CLOSE(s.t_end_s, 2.5 + 0.002 / rate, 1e-14, 0, "the run ends when the volume is cut");
        TK_CLOSE(figure(&s, "cut_volume_m3"), 0.002, 1e-12, 0, "cut_volume_m3");
        TK_CHECK(s.samples == (long)floor(s.t_end_s / 5e-4) + 2, "the grid's samples and one at the end (%ld)", s.samples);
    }
    cd_case_destroy(c);
}

static void test_machine_b(void)
{
    const char *over[] = {"cutting.revolutions=0.5", "run.metrics_from_s=1"};
    cd_summary s;
    cd_case *c = tk_load_case("data/hybrid/steady.ini", 2, over);
    if (c && tk_run_case(c, NULL, &s))
        TK_CLOSE(figure(&s, "cut_revolutions"), 0.5, 1e-9, 0, "machine B's head turned half a revolution");
    cd_case_destroy(c);
}

static void expect_refused(const char *path, const char *const *over, int n, const char *message)
{
    char err[1024] = "";
    cd_case *c = cd_case_load(path, n, over, err, sizeof err);
    TK_CHECK(c == NULL && strstr(err, message), "%s %s: refused with '%s', got: %s", path, n ? over[n - 1] : "", message,
             c ? "(loaded)" : err);
    cd_case_destroy(c);
}

static void test_errors(void)
{
    char path[512], text[1024], cwd[512];
    static const char *const both[] = {"run.duration_s=3", "cutting.revolutions=2"};
    static const char *const two_work[] = {"cutting.volume_m3=0.01", "cutting.revolutions=2"};
    static const char *const no_cut[] = {"cutting.revolutions=2"};
    static const char *const no_slew[] = {"cutting.slew_speed_m_s=0", "cutting.volume_m3=0.01"};
    static const char *const too_much[] = {"cutting.volume_m3=10"};
    static const char *const zero[] = {"cutting.revolutions=0"};
    static const char *const cap_unused[] = {"run.max_duration_s=10"};
    static const char *const cap_early[] = {"cutting.revolutions=2", "run.max_duration_s=2"};
    expect_refused("data/r130/cutting.ini", both, 2, "exactly one of [run] duration_s, [cutting] revolutions and [cutting] volume_m3");
    expect_refused("data/r130/cutting.ini", two_work, 2, "[cutting] revolutions (--set)");
    expect_refused("data/r130/startup.ini", no_cut, 1, "after the run's longest time");
    expect_refused("data/r130/cutting.ini", no_slew, 2, "the case does not cut");
    expect_refused("data/r130/cutting.ini", too_much, 1, "more than 3600 s");
    expect_refused("data/r130/cutting.ini", zero, 1, "outside the plausible range");
    expect_refused("data/r130/cutting.ini", cap_unused, 1, "caps a run that ends on [cutting] revolutions");
    expect_refused("data/r130/cutting.ini", cap_early, 2, "after the run's longest time");
    if (!getcwd(cwd, sizeof cwd))
        return;
    /* two ends in the files, and none */
    snprintf(text, sizeof text, "include = %s/data/r130/cutting.ini\n[cutting]\nrevolutions = 3\n", cwd);
    tk_write_file(dir, "two_ends.ini", text);
    snprintf(path, sizeof path, "%s/two_ends.ini", dir);
    expect_refused(path, NULL, 0, "two_ends.ini:3): exactly one of");
    snprintf(text, sizeof text, "include = %s/data/r130/machine.ini\n[cutting]\nstart_s = 2.5\n", cwd);
    tk_write_file(dir, "no_end.ini", text);
    snprintf(path, sizeof path, "%s/no_end.ini", dir);
    expect_refused(path, NULL, 0, "'duration_s': required key is missing");
    expect_refused(path, NULL, 0, "(or end the run on [cutting] revolutions or [cutting] volume_m3)");
    /* a --set end replaces the files' (cutting.ini's duration_s) */
    {
        const char *over[] = {"cutting.revolutions=0.5"};
        cd_case *c = tk_load_case("data/r130/cutting.ini", 1, over);
        cd_case_destroy(c);
    }
    /* the cap comes first: a failed run, saying how far the heads got */
    {
        const char *over[] = {"cutting.revolutions=50", "run.max_duration_s=3"};
        char err[1024];
        cd_summary s;
        cd_case *c = tk_load_case("data/r130/cutting.ini", 2, over);
        if (c) {
            TK_CHECK(cd_case_run(c, NULL, &s, err, sizeof err) == CD_ERR_BUDGET && strstr(err, "of [cutting] revolutions = 50") &&
                         s.t_end_s == 3.0,
                     "capped: %s", err);
            cd_case_destroy(c);
        }
    }
}

int main(void)
{
    snprintf(dir, sizeof dir, "/tmp/cutdrive_run_end_XXXXXX");
    TK_CHECK(mkdtemp(dir) != NULL, "mkdtemp");
    test_revolutions();
    test_volume();
    test_machine_b();
    test_errors();
    return tk_finish();
}

/* test_replicates: one design point over many rocks (core/statistics.c, core/replicates.c,
 * optim/replicate_runner.c, the --replicates and [uncertainty] plumbing of the commands).
 *  - the statistics against a sample worked by hand (mean, std, type-7 percentiles, t-based CI)
 *    and Student's t quantiles from the tables;
 *  - a failed replicate fails the point, with its reason;
 *  - the sequential rule stops on its interval, or caps, in fixed rounds;
 *  - replicate i is the case with [cutting] seed + i, on any thread count (common random numbers:
 *    two sweep points meet the same rocks), byte-identical tables on 1 and 2 threads;
 *  - replicates = 1 is the plain run;
 *  - an optimiser's evaluation over replicates answers statistic keys (robust limits);
 *  - every error path of the rule (replicates = 0, a bad until, both keys, ...).
 * The runs are short: 0.3 s of cutting after the 2.5-s start-up. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cutdrive.h"
#include "design_opt.h"
#include "machine.h" /* cd_summary_add_extra: a machine's own figure in a made-up summary */
#include "replicate_runner.h"
#include "testkit.h"

#define CASE "data/r130/cutting.ini"
#define SHORT "run.duration_s=2.8"

static const char *bin;
static char dir[256];

/* ---- statistics by hand ---- */

static void test_statistics(void)
{
    /* x = 2 4 4 4 5 5 7 9: mean 5, sum of squares 32, s = sqrt(32/7); type 7 on the sorted sample:
     * p5 at h = 0.35 (2 + 0.35 x 2), p50 at h = 3.5 (4 + 0.5 x 1), p95 at h = 6.65 (7 + 0.65 x 2);
     * ci95 = t(0.975, 7) s / sqrt(8), t(0.975, 7) = 2.364624252 (tables) */
    const double x[] = {5, 9, 4, 2, 4, 7, 4, 5}, one = 3.25, same[] = {1.6165, 1.6165, 1.6165};
    const double s = sqrt(32.0 / 7.0);
    cd_stats st;
    TK_CHECK(cd_stats_compute(x, 8, &st) == 0, "statistics of 8 values");
    TK_CLOSE(st.mean, 5.0, 1e-15, 0, "mean");
    TK_CLOSE(st.std, s, 1e-14, 0, "sample std (n - 1)");
    TK_CLOSE(st.p5, 2.7, 1e-14, 0, "p5, type 7");
    TK_CLOSE(st.p50, 4.5, 1e-14, 0, "p50, type 7");
    TK_CLOSE(st.p95, 8.3, 1e-14, 0, "p95, type 7");
    TK_CHECK(st.min == 2.0 && st.max == 9.0, "min %g max %g", st.min, st.max);
    TK_CLOSE(st.ci95, 2.364624252 * s / sqrt(8.0), 1e-9, 0, "ci95 = t s / sqrt(n)");
    /* one value: no spread to speak of */
    TK_CHECK(cd_stats_compute(&one, 1, &st) == 0 && st.mean == one && st.p5 == one && st.p95 == one && isnan(st.std) && isnan(st.ci95),
             "one value: its percentiles, no std or ci95");
    /* equal values: exactly their value (the mean is taken about the first) */
    TK_CHECK(cd_stats_compute(same, 3, &st) == 0 && st.mean == 1.6165 && st.std == 0.0 && st.ci95 == 0.0, "equal values");
    {
        const double bad[] = {1.0, NAN};
        TK_CHECK(cd_stats_compute(bad, 2, &st) == -1 && isnan(st.mean) && isnan(st.p50), "a NaN in the sample: no statistics");
        TK_CHECK(cd_stats_compute(x, 0, &st) == -1, "an empty sample is refused");
    }
    /* Student's t, 0.975 quantiles from the tables */
    TK_CLOSE(cd_student_t975(1), 12.706204736, 1e-9, 0, "t(0.975, 1)");
    TK_CLOSE(cd_student_t975(2), 4.302652730, 1e-9, 0, "t(0.975, 2)");
    TK_CLOSE(cd_student_t975(4), 2.776445105, 1e-9, 0, "t(0.975, 4)");
    TK_CLOSE(cd_student_t975(19), 2.093024054, 1e-9, 0, "t(0.975, 19)");
    TK_CLOSE(cd_student_t975(30), 2.042272456, 1e-9, 0, "t(0.975, 30)");
    TK_CLOSE(cd_student_t975(999), 1.962341461, 1e-8, 0, "t(0.975, 999)");
    TK_CHECK(isnan(cd_student_t975(0)), "t with no degrees of freedom");
}

/* ---- the point's statistics from summaries, its keys, the rounds ---- */

static void fake_runs(cd_summary *runs, int n, const double *energy)
{
    memset(runs, 0, (size_t)n * sizeof *runs);
    for (int i = 0; i < n; i++) {
        runs[i].specific_energy_kWh_m3 = energy[i];
        runs[i].peak_motor_torque_Nm = 1000.0 + 10.0 * i;
        runs[i].startup_time_s = i == 1 ? NAN : 1.5; /* a figure one replicate lacks */
        cd_summary_add_extra(&runs[i], "frequency_shortfall_Hz", 0.25 * i);
    }
}

static void test_point(void)
{
    static cd_summary runs[8];
    static cd_replicates r;
    const double e[] = {20, 18, 22, 19, 21, 20, 20, 20};
    double v;
    fake_runs(runs, 5, e);
    cd_replicates_compute(runs, 5, 7, &r);
    TK_CHECK(r.status == CD_OK && r.n == 5 && r.seed0 == 7, "five replicates from seed 7");
    TK_CHECK(cd_replicates_get(&r, "specific_energy_kWh_m3_mean", &v) == 0 && v == 20.0, "energy mean %g", v);
    TK_CHECK(cd_replicates_get(&r, "specific_energy_kWh_m3", &v) == 0 && v == 20.0, "a plain figure is its mean");
    TK_CHECK(cd_replicates_get(&r, "specific_energy_kWh_m3_p95", &v) == 0, "p95 by key");
    TK_CLOSE(v, 21.8, 1e-14, 0, "p95 of 18 19 20 21 22 (h = 3.8)");
    TK_CHECK(cd_replicates_get(&r, "peak_motor_torque_Nm_max", &v) == 0 && v == 1040.0, "max by key");
    TK_CHECK(cd_replicates_get(&r, "min_motor_torque_Nm_min", &v) == 0, "a figure whose key starts with min_");
    TK_CHECK(cd_replicates_get(&r, "frequency_shortfall_Hz_ci95", &v) == 0 && v > 0.0, "the machine's own figures too");
    TK_CHECK(cd_replicates_get(&r, "startup_time_s_mean", &v) == 0 && isnan(v), "a figure one replicate lacks has none");
    TK_CHECK(cd_replicates_get(&r, "replicates", &v) == 0 && v == 5.0, "the count by key");
    TK_CHECK(cd_replicates_get(&r, "ci95_reached", &v) == 0 && isnan(v), "no interval rule: ci95_reached is NaN");
    TK_CHECK(cd_replicates_get(&r, "specific_energy_kWh_m3_p96", &v) == -1 && cd_replicates_get(&r, "nosuch_mean", &v) == -1,
             "unknown keys are refused");

    /* a failed replicate fails the point, with its reason and seed; nothing is averaged */
    runs[2].status = CD_ERR_TRIPPED;
    snprintf(runs[2].message, sizeof runs[2].message, "tripped at t = 3 s");
    snprintf(runs[3].warning, sizeof runs[3].warning, "stalled");
    cd_replicates_compute(runs, 5, 7, &r);
    TK_CHECK(r.status == CD_ERR_TRIPPED && strstr(r.message, "replicate 3 of 5 (seed 9)") && strstr(r.message, "tripped at t = 3 s"),
             "the failed replicate named: %s", r.message);
    TK_CHECK(strstr(r.warning, "replicate 4 of 5 (seed 10): stalled") != NULL, "the warned replicate named: %s", r.warning);
    TK_CHECK(cd_replicates_get(&r, "specific_energy_kWh_m3_mean", &v) == 0 && isnan(v), "a failed point has no statistics");

    /* the rounds of a sequential rule: 3, then 2 by 2, up to 7 */
    {
        cd_replicate_rule rule;
        int reached;
        memset(&rule, 0, sizeof rule);
        snprintf(rule.until, sizeof rule.until, "specific_energy_kWh_m3");
        rule.relative_ci95 = 0.01, rule.min_replicates = 3, rule.max_replicates = 7, rule.batch = 2;
        TK_CHECK(cd_replicates_next_round(&rule, runs, 0, &reached) == 3 && !reached, "the first round: min_replicates");
        fake_runs(runs, 8, e); /* 20 18 22: ci95 = 4.97, far above 1 % */
        TK_CHECK(cd_replicates_next_round(&rule, runs, 3, &reached) == 2 && !reached, "wide: one more round of batch");
        TK_CHECK(cd_replicates_next_round(&rule, runs, 5, &reached) == 2 && !reached, "still wide");
        TK_CHECK(cd_replicates_next_round(&rule, runs, 7, &reached) == 0 && !reached, "capped at max_replicates, not reached");
        rule.relative_ci95 = 0.2; /* ci95 of 20 18 22 19 21 = 1.96 <= 4 */
        TK_CHECK(cd_replicates_next_round(&rule, runs, 5, &reached) == 0 && reached, "narrow enough: stops, reached");
        rule.max_replicates = 6, rule.relative_ci95 = 0.01;
        TK_CHECK(cd_replicates_next_round(&rule, runs, 5, &reached) == 1, "the last round is cut to the cap");
        runs[1].status = CD_ERR_SOLVER;
        TK_CHECK(cd_replicates_next_round(&rule, runs, 3, &reached) == 0 && !reached, "a failed replicate stops the point");
        cd_replicate_rule_fixed(&rule, 4);
        TK_CHECK(cd_replicates_next_round(&rule, runs, 0, &reached) == 4 && cd_replicates_next_round(&rule, runs, 4, &reached) == 0,
                 "a fixed count is one round");
    }
}

/* ---- the runner: the seeds, the threads ---- */

static void test_runner(void)
{
    static cd_summary runs[6], plain;
    static cd_replicates r1, r2;
    const char *over[] = {SHORT};
    cd_replicate_rule rule;
    char err[512];
    cd_replicate_rule_fixed(&rule, 4);
    TK_CHECK(cd_run_replicates(CASE, 1, over, &rule, 1, runs, &r1, err, sizeof err) == 0, "4 replicates on 1 thread: %s", err);
    TK_CHECK(cd_run_replicates(CASE, 1, over, &rule, 2, runs, &r2, err, sizeof err) == 0, "on 2 threads: %s", err);
    TK_CHECK(r1.status == CD_OK && r1.n == 4 && r1.seed0 == 1, "4 ok replicates from the case's seed 1");
    r1.wall_s = r2.wall_s = 0.0;
    TK_CHECK(memcmp(&r1, &r2, sizeof r1) == 0, "the statistics are the same bits on 1 and 2 threads");
    /* replicate i is the plain run with [cutting] seed = 1 + i */
    for (int i = 0; i < 4; i += 3) {
        char seed[64];
        const char *o[] = {SHORT, seed};
        cd_case *c;
        snprintf(seed, sizeof seed, "cutting.seed=%d", 1 + i);
        c = tk_load_case(CASE, 2, o);
        if (c && tk_run_case(c, NULL, &plain))
            TK_CHECK(plain.specific_energy_kWh_m3 == runs[i].specific_energy_kWh_m3 && plain.peak_motor_torque_Nm == runs[i].peak_motor_torque_Nm,
                     "replicate %d is the run with seed %d", i, 1 + i);
        cd_case_destroy(c);
    }
    TK_CHECK(runs[0].specific_energy_kWh_m3 != runs[1].specific_energy_kWh_m3, "different seeds, different rocks");
    /* a --set of the seed moves the base: replicate i is then that seed + i */
    {
        const char *o[] = {SHORT, "cutting.seed=40"};
        TK_CHECK(cd_run_replicates(CASE, 2, o, &rule, 2, runs, &r2, err, sizeof err) == 0 && r2.seed0 == 40, "base seed 40");
    }
    /* sequential on the real case: a wide target stops at the first round, a narrow one caps */
    memset(&rule, 0, sizeof rule);
    snprintf(rule.until, sizeof rule.until, "specific_energy_kWh_m3");
    rule.min_replicates = 3, rule.max_replicates = 6, rule.batch = 2, rule.relative_ci95 = 0.5;
    TK_CHECK(cd_run_replicates(CASE, 1, over, &rule, 2, runs, &r1, err, sizeof err) == 0 && r1.n == 3 && r1.sequential &&
                 r1.ci95_reached,
             "a 50 %% target: 3 replicates, reached (n %d)", r1.n);
    rule.relative_ci95 = 1e-6;
    TK_CHECK(cd_run_replicates(CASE, 1, over, &rule, 2, runs, &r1, err, sizeof err) == 0 && r1.n == 6 && !r1.ci95_reached,
             "a 1e-6 target: capped at 6 (n %d)", r1.n);
    /* nothing to replicate: the start-up case cuts no rock */
    {
        const char *o[] = {"run.duration_s=0.1"};
        cd_replicate_rule_fixed(&rule, 3);
        TK_CHECK(cd_run_replicates("data/r130/startup.ini", 1, o, &rule, 1, runs, &r1, err, sizeof err) == -1 &&
                     strstr(err, "no rock-strength scatter"),
                 "the start-up case: %s", err);
    }
}

/* An optimiser's evaluation over replicates: its keys are the point's statistics. */
static void test_evaluation(void)
{
    static cd_summary runs[3];
    static cd_replicates r;
    const char *over[] = {SHORT, "inverter.f_ref_Hz=45"};
    double x = 45.0, v = NAN;
    char err[512];
    cd_job_result res;
    cd_opt_problem pb;
    cd_opt_problem_init(&pb, CASE);
    snprintf(pb.fixed[pb.n_fixed++], sizeof pb.fixed[0], SHORT);
    snprintf(pb.params[0].key, sizeof pb.params[0].key, "inverter.f_ref_Hz");
    pb.params[0].min = 30, pb.params[0].max = 60, pb.n_params = 1;
    snprintf(pb.objective, sizeof pb.objective, "specific_energy_kWh_m3");
    snprintf(pb.con[0].key, sizeof pb.con[0].key, "peak_motor_torque_Nm_p95");
    pb.con[0].limit = 3000, pb.con[0].upper = 1, pb.n_con = 1;
    cd_replicate_rule_fixed(&pb.rule, 3);
    cd_opt_evaluate(&pb, &x, &res);
    TK_CHECK(cd_run_replicates(CASE, 2, over, &pb.rule, 1, runs, &r, err, sizeof err) == 0, "the point's replicates: %s", err);
    TK_CHECK(res.status == CD_OK && cd_replicates_get(&r, "specific_energy_kWh_m3_mean", &v) == 0 && res.values[0] == v,
             "the objective (a plain figure) is the mean over the replicates: %g, %g", res.values[0], v);
    TK_CHECK(cd_replicates_get(&r, "peak_motor_torque_Nm_p95", &v) == 0 && res.values[1] == v, "a robust limit: the p95 %g, %g",
             res.values[1], v);
}

/* ---- the rule read from a case ---- */

/* The case with SHORT and the overrides of sets (NULL-ended) is refused with message. */
static void expect_refused(const char *what, const char *const *sets, const char *message)
{
    const char *over[8] = {SHORT};
    char err[1024] = "";
    int n = 1;
    cd_case *c;
    while (n < 8 && sets[n - 1])
        over[n] = sets[n - 1], n++;
    c = cd_case_load(CASE, n, over, err, sizeof err);
    TK_CHECK(c == NULL && strstr(err, message), "%s: refused with '%s', got: %s", what, message, c ? "(loaded)" : err);
    cd_case_destroy(c);
}

static void test_rule(void)
{
    const char *over[] = {SHORT, "uncertainty.until=peak_motor_torque_Nm", "uncertainty.relative_ci95=0.05"};
    cd_replicate_rule rule;
    cd_case *c = tk_load_case(CASE, 3, over);
    if (c) {
        cd_case_replicate_rule(c, &rule);
        TK_CHECK(strcmp(rule.until, "peak_motor_torque_Nm") == 0 && rule.relative_ci95 == 0.05 && rule.min_replicates == 5 &&
                     rule.max_replicates == 64 && rule.batch == 5 && cd_replicate_rule_max(&rule) == 64,
                 "sequential defaults: 5 .. 64 in rounds of 5");
        cd_case_destroy(c);
    }
    c = tk_load_case(CASE, 1, over);
    if (c) {
        cd_case_replicate_rule(c, &rule);
        TK_CHECK(cd_replicate_rule_max(&rule) == 1, "no [uncertainty]: one run");
        cd_case_destroy(c);
    }
    {
        static const char *const zero[] = {"uncertainty.replicates=0", NULL}, *many[] = {"uncertainty.replicates=1001", NULL};
        static const char *const bad_until[] = {"uncertainty.until=specific_energy", "uncertainty.relative_ci95=0.1", NULL};
        static const char *const both[] = {"uncertainty.replicates=5", "uncertainty.until=peak_motor_torque_Nm", NULL};
        static const char *const no_target[] = {"uncertainty.until=peak_motor_torque_Nm", NULL};
        static const char *const no_until[] = {"uncertainty.relative_ci95=0.1", NULL};
        static const char *const min_max[] = {"uncertainty.until=peak_motor_torque_Nm", "uncertainty.relative_ci95=0.1",
                                              "uncertainty.min_replicates=70", NULL};
        static const char *const negative[] = {"uncertainty.until=peak_motor_torque_Nm", "uncertainty.relative_ci95=-1", NULL};
        static const char *const typo[] = {"uncertainty.replicate=5", NULL};
        static const char *const no_cut[] = {"run.duration_s=2", "uncertainty.replicates=3", NULL};
        expect_refused("replicates = 0", zero, "'replicates'");
        expect_refused("replicates = 1001", many, "'replicates'");
        expect_refused("a bad until", bad_until, "'specific_energy' is not a summary key of this case");
        expect_refused("both", both, "not both");
        expect_refused("until without relative_ci95", no_target, "'relative_ci95': required key is missing");
        expect_refused("relative_ci95 without until", no_until, "needs 'until = FIGURE'");
        expect_refused("min above max", min_max, "70 is more than max_replicates = 64");
        expect_refused("a negative target", negative, "'relative_ci95'");
        expect_refused("a typo", typo, "unknown key");
        expect_refused("a run that ends before the cut", no_cut, "no rock-strength scatter");
    }
}

/* ---- the commands ---- */

static int sh(const char *cmd, char *out, size_t len)
{
    char full[8192];
    snprintf(full, sizeof full, "cd %s && { %s; } 2>&1", dir, cmd);
    return tk_run(full, out, len);
}

/* The rows of DIR/NAME (its '# ' lines left out), or NULL. */
static char *table_body(const char *name)
{
    char path[512], *text, *body, *w;
    snprintf(path, sizeof path, "%s/%s", dir, name);
    if (!(text = tk_read_file(path)))
        return NULL;
    body = w = calloc(strlen(text) + 1, 1);
    for (char *line = text; body && *line;) {
        char *nl = strchr(line, '\n');
        size_t len = nl ? (size_t)(nl - line) + 1 : strlen(line);
        if (line[0] != '#')
            memcpy(w, line, len), w += len;
        line += len;
    }
    free(text);
    return body;
}

/* The value of CSV column col in the line starting with first (a row of a table), or NaN. */
static double cell(const char *table, const char *first, const char *col)
{
    const char *row = strstr(table, first), *head = table;
    int k = 0, want = -1;
    size_t len = strlen(col);
    for (const char *p = head; *p && *p != '\n'; k++) {
        size_t n = strcspn(p, ",\n");
        if (n == len && strncmp(p, col, len) == 0)
            want = k;
        p += n + (p[n] == ',');
    }
    if (!row || want < 0)
        return NAN;
    for (k = 0; k < want; k++)
        row = strchr(row, ',') + 1;
    return strtod(row, NULL);
}

static double json_number(const char *json, const char *key)
{
    char quoted[128];
    const char *p;
    snprintf(quoted, sizeof quoted, "\"%s\": ", key);
    p = json ? strstr(json, quoted) : NULL;
    return p ? strtod(p + strlen(quoted), NULL) : NAN;
}

static void test_commands(void)
{
    static char out[65536];
    char cmd[4096], cwd[1024], *a, *b;
    int rc;
    if (!getcwd(cwd, sizeof cwd))
        return;
    /* a sweep of two rocks: each point over the same 3 seeds, whatever the thread count; the
     * one-point sweep runs its replicates in parallel instead of its points */
    snprintf(cmd, sizeof cmd,
             "[study]\ncase = %s/" CASE "\nset = " SHORT "\nmetrics = specific_energy_kWh_m3, peak_motor_torque_Nm_p95\n"
             "[parameter rock]\nkey = rock.rc_MPa\nvalues = 50, 60\n[uncertainty]\nreplicates = 3\n", cwd);
    tk_write_file(dir, "two.ini", cmd);
    snprintf(cmd, sizeof cmd, "[study]\ncase = %s/" CASE "\nset = " SHORT "\nmetrics = specific_energy_kWh_m3\n"
             "[parameter rock]\nkey = rock.rc_MPa\nvalues = 50\n", cwd);
    tk_write_file(dir, "one.ini", cmd);
    for (int t = 1; t <= 2; t++) {
        snprintf(cmd, sizeof cmd, "%s sweep two.ini --out two_%d --threads %d && %s sweep one.ini --out one_%d --threads %d --replicates 3",
                 bin, t, t, bin, t, t);
        rc = sh(cmd, out, sizeof out);
        TK_CHECK(rc == 0, "replicated sweeps on %d threads: exit %d\n%s", t, rc, out);
    }
    {
        char p1[512], p2[512], *f1, *f2;
        snprintf(p1, sizeof p1, "%s/two_1/sweep.csv", dir);
        snprintf(p2, sizeof p2, "%s/two_2/sweep.csv", dir);
        f1 = tk_read_file(p1), f2 = tk_read_file(p2);
        TK_CHECK(f1 && f2 && strcmp(f1, f2) == 0, "two points: the same bytes on 1 and 2 threads, head included");
        free(f1), free(f2);
    }
    a = table_body("two_1/sweep.csv"), b = table_body("two_2/sweep.csv");
    {
        const char *head = "case,rock.rc_MPa,status,replicates,specific_energy_kWh_m3_mean,specific_energy_kWh_m3_std,"
                           "specific_energy_kWh_m3_p5,specific_energy_kWh_m3_p50,specific_energy_kWh_m3_p95,specific_energy_kWh_m3_min,"
                           "specific_energy_kWh_m3_max,specific_energy_kWh_m3_ci95,peak_motor_torque_Nm_p95\n";
        TK_CHECK(a && strncmp(a, head, strlen(head)) == 0, "the columns: replicates, a figure's statistics, a named statistic:\n%s",
                 a ? a : "");
    }
    TK_CHECK(a && cell(a, "0,50,", "replicates") == 3.0, "the count column");
    free(b);
    b = table_body("one_1/sweep.csv");
    {
        char *b2 = table_body("one_2/sweep.csv");
        TK_CHECK(b && b2 && strcmp(b, b2) == 0, "one point, its replicates on 2 threads: the same table");
        free(b2);
    }
    /* common random numbers: both points ran seeds 1..3, as simulate --replicates 3 does */
    for (int p = 0; p < 2; p++) {
        double mean_sweep = a ? cell(a, p ? "1,60," : "0,50,", "specific_energy_kWh_m3_mean") : NAN;
        char *json;
        snprintf(cmd, sizeof cmd, "%s simulate %s/" CASE " --set " SHORT " --set rock.rc_MPa=%d --replicates 3 --threads 2 --quiet "
                 "--summary rep.json", bin, cwd, p ? 60 : 50);
        rc = sh(cmd, out, sizeof out);
        snprintf(cmd, sizeof cmd, "%s/rep.json", dir);
        json = tk_read_file(cmd);
        TK_CHECK(rc == 0 && json && json_number(json, "seed_first") == 1.0 && json_number(json, "replicates") == 3.0,
                 "simulate --replicates 3: exit %d\n%s", rc, out);
        TK_CLOSE(mean_sweep, json_number(json, "specific_energy_kWh_m3_mean"), 1e-5, 0, "a sweep point over seeds 1..3");
        if (p == 0)
            TK_CLOSE(b ? cell(b, "0,50,", "specific_energy_kWh_m3_mean") : NAN, json_number(json, "specific_energy_kWh_m3_mean"), 1e-5,
                     0, "--replicates on a sweep");
        free(json);
    }
    free(a), free(b);

    /* replicates = 1 is the plain run: the same JSON */
    snprintf(cmd, sizeof cmd, "%s simulate %s/" CASE " --set " SHORT " --quiet --summary - | grep -v wall_s > plain.json && "
             "%s simulate %s/" CASE " --set " SHORT " --replicates 1 --quiet --summary - | grep -v wall_s > one.json && cmp plain.json one.json",
             bin, cwd, bin, cwd);
    rc = sh(cmd, out, sizeof out);
    TK_CHECK(rc == 0, "--replicates 1 writes the plain run's summary: %s", out);

    /* sequential in a sweep: the count and whether the interval was reached */
    snprintf(cmd, sizeof cmd, "[study]\ncase = %s/" CASE "\nset = " SHORT "\nmetrics = specific_energy_kWh_m3_ci95\n"
             "[parameter rock]\nkey = rock.rc_MPa\nvalues = 50\n[uncertainty]\nuntil = specific_energy_kWh_m3\nrelative_ci95 = 0.5\n"
             "min_replicates = 3\nmax_replicates = 4\n", cwd);
    tk_write_file(dir, "seq.ini", cmd);
    snprintf(cmd, sizeof cmd, "%s sweep seq.ini --out seq --threads 2", bin);
    rc = sh(cmd, out, sizeof out);
    a = table_body("seq/sweep.csv");
    TK_CHECK(rc == 0 && a && strstr(a, "case,rock.rc_MPa,status,replicates,ci95_reached,specific_energy_kWh_m3_ci95\n") &&
                 cell(a, "0,50,", "replicates") == 3.0 && cell(a, "0,50,", "ci95_reached") == 1.0,
             "a sequential sweep says how many runs the point took:\n%s", a ? a : out);
    free(a);

    /* usage and study errors: exit 2, before anything runs */
    {
        static const struct { const char *args, *message; } bad[] = {
            {"simulate %s/" CASE " --replicates 0", "--replicates needs 1..1000"},
            {"simulate %s/" CASE " --replicates 3 --trace t.csv", "--trace takes one run"},
            {"simulate %s/data/r130/startup.ini --replicates 3", "no rock-strength scatter"},
            {"simulate %s/" CASE " --set uncertainty.until=nosuch --set uncertainty.relative_ci95=0.1", "'nosuch' is not a summary key"},
            {"sweep one.ini --out bad --replicates 0%.0s", "--replicates needs 1..1000"}, /* (%.0s: no folder to name) */
        };
        for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
            char args[512];
            snprintf(args, sizeof args, bad[i].args, cwd);
            snprintf(cmd, sizeof cmd, "%s %s", bin, args);
            rc = sh(cmd, out, sizeof out);
            TK_CHECK(rc == 2 && strstr(out, bad[i].message), "%s: exit 2 with '%s', got %d: %s", args, bad[i].message, rc, out);
        }
    }
    snprintf(cmd, sizeof cmd, "[study]\ncase = %s/" CASE "\nmetrics = specific_energy_kWh_m3_p95\n[parameter rock]\nkey = rock.rc_MPa\n"
             "values = 50\n", cwd);
    tk_write_file(dir, "stat_alone.ini", cmd);
    snprintf(cmd, sizeof cmd, "[study]\ncase = %s/" CASE "\n[parameter n]\nkey = uncertainty.replicates\nvalues = 2, 3\n", cwd);
    tk_write_file(dir, "vary_rule.ini", cmd);
    snprintf(cmd, sizeof cmd, "[study]\ncase = %s/" CASE "\n[parameter rock]\nkey = rock.rc_MPa\nvalues = 50\n[uncertainty]\n"
             "until = nosuch\nrelative_ci95 = 0.1\n", cwd);
    tk_write_file(dir, "bad_until.ini", cmd);
    {
        static const struct { const char *study, *message; } bad[] = {
            {"stat_alone.ini", "a statistic of replicates"},
            {"vary_rule.ini", "the replicate rule is one for the whole table"},
            {"bad_until.ini", "'nosuch' is not a summary key"},
        };
        for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
            snprintf(cmd, sizeof cmd, "%s sweep %s --out bad", bin, bad[i].study);
            rc = sh(cmd, out, sizeof out);
            TK_CHECK(rc == 2 && strstr(out, bad[i].message), "%s: exit 2 with '%s', got %d: %s", bad[i].study, bad[i].message, rc, out);
        }
    }
}

/* O2 over replicates: the shipped robust example minimises a P95 over common rocks (machine B). */
static void test_robust_o2(void)
{
    char cmd[2048], out[8192], cwd[1024], *table;
    TK_CHECK(getcwd(cwd, sizeof cwd) != NULL, "getcwd");
    snprintf(cmd, sizeof cmd, "%s optimise coupling %s/studies/examples/optimise_coupling_robust.ini --out o2r --threads 2", bin, cwd);
    TK_CHECK(sh(cmd, out, sizeof out) == 0 && strstr(out, "peak_mesh_force_stage2_sp_N_p95 = "),
             "the robust O2 example runs and reports its P95 objective: %s", out);
    table = table_body("o2r/coupling.csv");
    TK_CHECK(table && strstr(table, "peak_mesh_force_stage2_sp_N_p95"), "its table names the statistic: %.300s", table ? table : "(none)");
    free(table);
}

int main(void)
{
    bin = getenv("CUTDRIVE_BIN");
    if (!bin) {
        fprintf(stderr, "CUTDRIVE_BIN is not set (run through ctest)\n");
        return 1;
    }
    snprintf(dir, sizeof dir, "/tmp/cutdrive_replicates_XXXXXX");
    TK_CHECK(mkdtemp(dir) != NULL, "mkdtemp");
    test_statistics();
    test_point();
    test_rule();
    test_runner();
    test_evaluation();
    test_commands();
    test_robust_o2();
    return tk_finish();
}

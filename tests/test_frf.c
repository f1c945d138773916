/* test_frf: the forced response of a linearised machine (core/frf.h, cutdrive modes --frf;
 * issue 17, item 4) — a damped oscillator against its closed form; the R-130 at its steady
 * state: the static limit (the motor carries the head torque through the gear ratio) and the
 * response of the nonlinear machine to a sinusoidal head torque (a csv load profile), which the
 * linearised response must predict in gain and phase; the command's error paths. */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "case_view.h"
#include "csv.h"
#include "cutdrive.h"
#include "frf.h"
#include "testkit.h"

#define TWO_PI 6.28318530717958647692
#define STEADY_LOAD_NM 2e4

static const char *bin;
static char dir[256];

/* J x'' + c x' + k x = u; output the spring torque k x: H = k / (k - J w^2 + j c w) */
static void test_oscillator(void)
{
    const double j = 2.0, k = 8e4, c = 40.0; /* w_n = 200 rad/s, zeta = 0.05 */
    const double jac[4] = {0.0, -k / j, 1.0, -c / j}; /* column-major [[0, 1], [-k/J, -c/J]] */
    const double b[2] = {0.0, 1.0 / j}, row[2] = {k, 0.0};
    double f[4] = {1.0, 200.0 / TWO_PI, 50.0, 300.0}, bad = 0.0;
    double complex h[4];
    char err[256];
    TK_CHECK(cd_frf(jac, 2, 2, b, row, 1, f, 4, h, err, sizeof err) == 0, "frf of the oscillator: %s", err);
    for (int i = 0; i < 4; i++) {
        double w = TWO_PI * f[i];
        double complex exact = k / (k - j * w * w + I * c * w);
        tk_close(cabs(h[i]), cabs(exact), 1e-12, 0.0, "oscillator gain", __FILE__, __LINE__);
        tk_close(carg(h[i]), carg(exact), 0.0, 1e-12, "oscillator phase", __FILE__, __LINE__);
    }
    /* at w_n the gain is 1 / (2 zeta) and the phase -90 degrees */
    tk_close(cabs(h[1]), 10.0, 1e-12, 0.0, "resonant gain 1/(2 zeta)", __FILE__, __LINE__);
    TK_CHECK(cd_frf(jac, 2, 2, b, row, 1, &bad, 1, h, err, sizeof err) != 0 && strstr(err, "> 0"),
             "0 Hz is refused: %s", err);
}

/* gain and phase (rad) of column name of frf.csv at row i (its frequency into *f) */
static int frf_at(const cd_csv *t, const char *name, size_t i, double *f, double *gain, double *phase)
{
    char g[96], p[96];
    int cg, cp;
    snprintf(g, sizeof g, "%s_gain_Nm_per_Nm", name);
    snprintf(p, sizeof p, "%s_phase_deg", name);
    if ((cg = cd_csv_column(t, g)) < 0 || (cp = cd_csv_column(t, p)) < 0 || i >= t->n_rows)
        return -1;
    *f = cd_csv_at(t, i, (size_t)cd_csv_column(t, "frequency_Hz"));
    *gain = cd_csv_at(t, i, (size_t)cg);
    *phase = cd_csv_at(t, i, (size_t)cp) * TWO_PI / 360.0;
    return 0;
}

/* The load-side ratio of the R-130's heads, n = w_motor / w_head, from its drivetrain */
static double head_ratio(void)
{
    cd_case *c = tk_load_case("data/r130/cutting.ini", 0, NULL);
    int heads[4], passes[4];
    double n = NAN;
    if (c && cd_case_heads(c, heads, passes) > 0)
        n = fabs(cd_case_drivetrain(c)->ratio[heads[0]]);
    cd_case_destroy(c);
    return n;
}

static void test_static_limit(void)
{
    char cmd[1024], out[8192], path[512], err[512];
    cd_csv t;
    double f, gain, phase, n = head_ratio();
    snprintf(cmd, sizeof cmd, "%s modes data/r130/cutting.ini --out %s/static --steady %g --frf 0.05,5,3", bin, dir,
             STEADY_LOAD_NM);
    TK_CHECK(tk_run(cmd, out, sizeof out) == 0, "modes --steady --frf exits 0: %.400s", out);
    snprintf(path, sizeof path, "%s/static/frf.csv", dir);
    if (cd_csv_read(path, &t, err, sizeof err) != 0) {
        TK_CHECK(0, "frf.csv: %s", err);
        return;
    }
    /* slowly, the motor's shaft carries the head torque referred through the gears, and each of
     * the two heads' shafts half of it */
    TK_CHECK(frf_at(&t, "motor_torque", 0, &f, &gain, &phase) == 0, "frf.csv has motor_torque's gain and phase");
    tk_close(gain, 1.0 / n, 0.01, 0.0, "static gain of the motor shaft torque: 1/n", __FILE__, __LINE__);
    TK_CHECK(fabs(phase) < 0.02, "in phase at 0.05 Hz (%g deg)", phase * 360.0 / TWO_PI);
    TK_CHECK(frf_at(&t, "torque_6G1", 0, &f, &gain, &phase) == 0, "frf.csv has the head shaft 6G1");
    tk_close(gain, 0.5, 0.01, 0.0, "static gain of one head's shaft: half the heads' torque", __FILE__, __LINE__);
    TK_CHECK(cd_csv_column(&t, "force_stage1_sp1_gain_N_per_Nm") < 0 && cd_csv_column(&t, "head_load_torque_gain_Nm_per_Nm") < 0,
             "machine A's outputs: its own signals, the input not among them");
    cd_csv_free(&t);
}

/* The nonlinear machine under 2e4 + A sin(2 pi f (t - T0)) N m on its heads: the motor shaft
 * torque's sinusoid at f, fitted over whole periods at the end of the run, against the
 * linearised response at the same steady state. */
static void test_against_run(double f_Hz)
{
    const double amp = 1e3, t_on = 2.5, t_sine = 5.0, t_end = 8.0, t_fit = 6.0;
    char cmd[4096], out[8192], path[512], err[512], set[3][600];
    cd_csv t;
    double f, gain, phase, a = 0.0, b = 0.0, mean = 0.0;
    size_t count = 0;
    FILE *csv;
    int ct, cm;

    snprintf(cmd, sizeof cmd, "%s modes data/r130/cutting.ini --out %s/lin%g --steady %g --frf %g,%g,2", bin, dir, f_Hz,
             STEADY_LOAD_NM, f_Hz, 2 * f_Hz);
    TK_CHECK(tk_run(cmd, out, sizeof out) == 0, "modes --frf at %g Hz exits 0: %.400s", f_Hz, out);
    snprintf(path, sizeof path, "%s/lin%g/frf.csv", dir, f_Hz);
    if (cd_csv_read(path, &t, err, sizeof err) != 0 || frf_at(&t, "motor_torque", 0, &f, &gain, &phase) != 0) {
        TK_CHECK(0, "frf.csv at %g Hz: %s", f_Hz, err);
        return;
    }
    cd_csv_free(&t);
    TK_CHECK(f == f_Hz, "the grid starts at F0 exactly (%.17g)", f);

    /* the same load as --steady's (0 -> 2e4 at the start of cutting, t_on), then the sinusoid */
    snprintf(path, sizeof path, "%s/sine%g.csv", dir, f_Hz);
    csv = fopen(path, "w");
    TK_CHECK(csv != NULL, "write %s", path);
    if (!csv)
        return;
    fprintf(csv, "t_s,torque_Nm\n0,0\n%.17g,0\n", t_on);
    for (double s = t_on + 1e-4; s < t_sine; s += 0.05)
        fprintf(csv, "%.17g,%.17g\n", s, STEADY_LOAD_NM);
    for (int i = 0; i <= (int)((t_end - t_sine) * 2000.0); i++) {
        double s = t_sine + i / 2000.0;
        fprintf(csv, "%.17g,%.17g\n", s, STEADY_LOAD_NM + amp * sin(TWO_PI * f_Hz * (s - t_sine)));
    }
    fclose(csv);
    snprintf(set[0], sizeof set[0], "load profile.kind=csv");
    snprintf(set[1], sizeof set[1], "load profile.file=%s", path);
    snprintf(set[2], sizeof set[2], "run.duration_s=%g", t_end);
    snprintf(cmd, sizeof cmd, "%s simulate data/r130/cutting.ini --set cutting.start_s=1e9 --set '%s' --set '%s' --set '%s' "
             "--trace %s/sine%g_trace.csv --trace-columns motor_torque", bin, set[0], set[1], set[2], dir, f_Hz);
    TK_CHECK(tk_run(cmd, out, sizeof out) == 0, "the run under the sinusoid exits 0: %.400s", out);
    snprintf(path, sizeof path, "%s/sine%g_trace.csv", dir, f_Hz);
    if (cd_csv_read(path, &t, err, sizeof err) != 0 || (ct = cd_csv_column(&t, "t_s")) < 0 ||
        (cm = cd_csv_column(&t, "motor_torque_Nm")) < 0) {
        TK_CHECK(0, "the trace: %s", err);
        cd_csv_free(&t);
        return;
    }
    /* the mean, then the sine and cosine parts a, b over [t_fit, t_end): whole periods */
    for (size_t r = 0; r < t.n_rows; r++) {
        double s = cd_csv_at(&t, r, (size_t)ct);
        if (s >= t_fit && s < t_end - 1e-9)
            mean += cd_csv_at(&t, r, (size_t)cm), count++;
    }
    mean = count ? mean / count : 0.0;
    for (size_t r = 0; r < t.n_rows; r++) {
        double s = cd_csv_at(&t, r, (size_t)ct), y = cd_csv_at(&t, r, (size_t)cm) - mean, x = TWO_PI * f_Hz * (s - t_sine);
        if (s >= t_fit && s < t_end - 1e-9)
            a += y * sin(x), b += y * cos(x);
    }
    cd_csv_free(&t);
    TK_CHECK(count > 100, "the fit window holds samples (%zu)", count);
    if (count) {
        double g_run = 2.0 * hypot(a, b) / count / amp, p_run = atan2(b, a);
        tk_close(g_run, gain, 0.03, 0.0, "the run's gain at f against the linearised response", __FILE__, __LINE__);
        TK_CHECK(fabs(remainder(p_run - phase, TWO_PI)) < 3.0 * TWO_PI / 360.0,
                 "phase at %g Hz: run %.2f deg, linearised %.2f deg", f_Hz, p_run * 360.0 / TWO_PI, phase * 360.0 / TWO_PI);
        printf("at %g Hz: gain run %.5g, linearised %.5g; phase run %.2f deg, linearised %.2f deg\n", f_Hz, g_run, gain,
               p_run * 360.0 / TWO_PI, phase * 360.0 / TWO_PI);
    }
}

static void test_errors(void)
{
    static const struct { const char *args, *says; } bad[] = {
        {"data/r130/cutting.ini --frf 1,10,5", "--frf needs an operating point"},
        {"data/r130/cutting.ini --steady 1e4 --at-time 3", "give one"},
        {"data/r130/cutting.ini --steady -5", "--steady '-5'"},
        {"data/r130/cutting.ini --steady 1e4 --campbell 10,60,5", "takes neither"},
        {"data/r130/cutting.ini --steady 1e4 --frf 10,1,5", "0 < F0 < F1"},
        {"data/r130/cutting.ini --steady 1e4 --set run.duration_s=3", "too soon"},
        {"data/r130/cutting.ini --steady 1e4 --set run.duration_s=1.2 --set cutting.start_s=0", "has not settled"},
        {"data/r130/cutting.ini --steady 1e4 --set cutting.revolutions=3", "must end at a time"},
        {"data/hybrid/steady.ini --steady 6e4", "time-varying stiffness"},
        {"data/r130/cutting.ini --steady 1e6", "run to the operating point failed"},
    };
    char cmd[2048], out[8192];
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        int rc;
        snprintf(cmd, sizeof cmd, "%s modes %s --out %s/e 2>&1", bin, bad[i].args, dir);
        rc = tk_run(cmd, out, sizeof out);
        TK_CHECK(rc != 0 && strstr(out, bad[i].says), "modes %s: refused saying '%s' (got %d: %.300s)", bad[i].args,
                 bad[i].says, rc, out);
    }
}

int main(void)
{
    test_oscillator();
    if (tk_program_begin("frf", &bin, dir, sizeof dir) != 0)
        return 1;
    test_static_limit();
    test_against_run(7.0);
    test_against_run(25.0);
    test_errors();
    return tk_program_end(dir);
}

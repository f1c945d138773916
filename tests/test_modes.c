/* test_modes: the drivetrain's modal analysis (core/modes.h, issue 17) against closed forms —
 * a free-free 2-DOF chain, a geared 2-DOF pair, a 3-DOF chain of equal inertias (frequencies,
 * rigid-body mode, energy shares), the damping ratio of a damped pair through the linearised
 * path — and `cutdrive modes` on the R-130 case: its outputs, --at-time, --campbell and its
 * error paths. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "case_view.h"
#include "cutdrive.h"
#include "drivetrain.h"
#include "modes.h"
#include "params.h"
#include "testkit.h"

#define TWO_PI 6.28318530717958647692

static int load_dt(cd_drivetrain *dt, const char *text)
{
    char err[1024];
    cd_params *p = cd_params_create();
    int rc = cd_params_load_string(p, "test.ini", text, err, sizeof err);
    if (rc == 0)
        rc = cd_drivetrain_load(dt, p, err, sizeof err);
    cd_params_destroy(p);
    TK_CHECK(rc == 0, "drivetrain loads: %s", rc == 0 ? "" : err);
    return rc;
}

/* every mode's kinetic shares sum to 1, and its strain shares too unless it is the rigid one */
static void check_sums(const cd_modes *m, const char *what)
{
    for (int i = 0; i < m->n; i++) {
        double sk = 0.0, ss = 0.0;
        for (int k = 0; k < m->n_dof; k++)
            sk += m->kinetic[i * m->n_dof + k];
        for (int e = 0; e < m->n_elements; e++)
            ss += m->strain[i * m->n_elements + e];
        TK_CLOSE(sk, 1.0, 1e-12, 0, what);
        if (!m->mode[i].rigid)
            TK_CLOSE(ss, 1.0, 1e-12, 0, what);
        else
            TK_CHECK(isnan(ss), "%s: the rigid-body mode strains nothing (NaN shares)", what);
    }
}

static void test_two_dof(void)
{
    const double j1 = 2.0, j2 = 3.0, k = 6e4;
    cd_drivetrain dt;
    cd_modes m;
    char err[256];
    if (load_dt(&dt, "[drivetrain]\ninput = A\n[inertia A]\nJ_kg_m2 = 2\n[inertia B]\nJ_kg_m2 = 3\n"
                     "[shaft ab]\nbetween = A, B\nk_Nm_per_rad = 6e4\n") != 0)
        return;
    TK_CHECK(cd_modes_undamped(&dt, &m, err, sizeof err) == 0 && m.n == 2, "2-DOF: two modes (%s)", err);
    if (m.n == 2) {
        TK_CHECK(m.mode[0].rigid && !m.mode[1].rigid, "2-DOF: the first mode is the rigid-body one");
        TK_CLOSE(m.mode[0].frequency_Hz, 0.0, 0, 1e-9, "2-DOF rigid-body frequency");
        TK_CLOSE(m.mode[1].frequency_Hz, sqrt(k * (1 / j1 + 1 / j2)) / TWO_PI, 1e-12, 0, "2-DOF frequency");
        /* x_A / x_B = -J_B / J_A: A's share of the kinetic energy is J_B / (J_A + J_B) */
        TK_CLOSE(m.kinetic[2 + 0], j2 / (j1 + j2), 1e-12, 0, "2-DOF kinetic share of A");
        TK_CLOSE(m.kinetic[0], j1 / (j1 + j2), 1e-12, 0, "rigid-body kinetic share of A: J_A / sum J");
        check_sums(&m, "2-DOF shares");
    }
    cd_modes_free(&m);
    cd_drivetrain_free(&dt);
}

static void test_geared(void)
{
    /* a mesh A -> B with speed ratio u (deflection at B): w^2 = k / (u^2 J_A) + k / J_B */
    const double ja = 0.5, jb = 40.0, k = 2e6, u = 4.0;
    cd_drivetrain dt;
    cd_modes m;
    char err[256];
    if (load_dt(&dt, "[drivetrain]\ninput = A\n[inertia A]\nJ_kg_m2 = 0.5\n[inertia B]\nJ_kg_m2 = 40\n"
                     "[mesh ab]\nfrom = A\nto = B\nratio = 4\nk_Nm_per_rad = 2e6\n") != 0)
        return;
    TK_CHECK(cd_modes_undamped(&dt, &m, err, sizeof err) == 0 && m.n == 2, "geared: two modes (%s)", err);
    if (m.n == 2) {
        TK_CHECK(m.mode[0].rigid, "geared: the rigid-body mode found");
        TK_CLOSE(m.mode[1].frequency_Hz, sqrt(k / (u * u * ja) + k / jb) / TWO_PI, 1e-12, 0, "geared frequency");
        check_sums(&m, "geared shares");
    }
    cd_modes_free(&m);
    cd_drivetrain_free(&dt);
}

static void test_three_dof(void)
{
    /* J - k - J - k - J, free-free: w^2 = 0, k/J (shape 1, 0, -1), 3k/J (shape 1, -2, 1) */
    const double j = 1.5, k = 3e5;
    const double kin1[3] = {0.5, 0.0, 0.5}, kin2[3] = {1.0 / 6, 4.0 / 6, 1.0 / 6};
    cd_drivetrain dt;
    cd_modes m;
    char err[256];
    if (load_dt(&dt, "[drivetrain]\ninput = A\n[inertia A]\nJ_kg_m2 = 1.5\n[inertia B]\nJ_kg_m2 = 1.5\n"
                     "[inertia C]\nJ_kg_m2 = 1.5\n[shaft ab]\nbetween = A, B\nk_Nm_per_rad = 3e5\n"
                     "[shaft bc]\nbetween = B, C\nk_Nm_per_rad = 3e5\n") != 0)
        return;
    TK_CHECK(cd_modes_undamped(&dt, &m, err, sizeof err) == 0 && m.n == 3, "3-DOF: three modes (%s)", err);
    if (m.n == 3) {
        int rigid = 0;
        for (int i = 0; i < 3; i++)
            rigid += m.mode[i].rigid;
        TK_CHECK(rigid == 1 && m.mode[0].rigid, "3-DOF: one rigid-body mode, the first");
        TK_CLOSE(m.mode[1].frequency_Hz, sqrt(k / j) / TWO_PI, 1e-12, 0, "3-DOF first frequency");
        TK_CLOSE(m.mode[2].frequency_Hz, sqrt(3 * k / j) / TWO_PI, 1e-12, 0, "3-DOF second frequency");
        for (int d = 0; d < 3; d++) {
            TK_CLOSE(m.kinetic[3 + d], kin1[d], 1e-10, 1e-12, "3-DOF mode 1 kinetic share");
            TK_CLOSE(m.kinetic[6 + d], kin2[d], 1e-10, 1e-12, "3-DOF mode 2 kinetic share");
        }
        for (int e = 0; e < 2; e++) {
            TK_CLOSE(m.strain[2 + e], 0.5, 1e-10, 0, "3-DOF mode 1 strain share (both shafts alike)");
            TK_CLOSE(m.strain[4 + e], 0.5, 1e-10, 0, "3-DOF mode 2 strain share");
        }
        check_sums(&m, "3-DOF shares");
    }
    cd_modes_free(&m);
    cd_drivetrain_free(&dt);
}

static void test_damped_pair(void)
{
    /* J_A - (k, c) - J_B: mu d'' + c d' + k d = 0 with mu = J_A J_B / (J_A + J_B), so
     * zeta = c / (2 sqrt(k mu)) and w_d = w_n sqrt(1 - zeta^2), through the drivetrain's own
     * state Jacobian (twist coordinates) */
    const double ja = 2.0, jb = 3.0, k = 6e4, c = 40.0, mu = ja * jb / (ja + jb);
    const double wn = sqrt(k / mu), zeta = c / (2 * sqrt(k * mu));
    cd_drivetrain dt;
    cd_modes m;
    char err[256];
    double jac[16] = {0}, y[4] = {0};
    if (load_dt(&dt, "[drivetrain]\ninput = A\n[inertia A]\nJ_kg_m2 = 2\n[inertia B]\nJ_kg_m2 = 3\n"
                     "[shaft ab]\nbetween = A, B\nk_Nm_per_rad = 6e4\nc_Nms_per_rad = 40\n") != 0)
        return;
    cd_drivetrain_jacobian(&dt, y, jac, 4);
    TK_CHECK(cd_modes_linearised(&dt, jac, 4, 4, &m, err, sizeof err) == 0 && m.n == 1,
             "damped pair: one oscillatory mode (%s)", err);
    if (m.n == 1) {
        TK_CLOSE(m.mode[0].damping_ratio, zeta, 1e-10, 0, "damped pair: damping ratio");
        TK_CLOSE(m.mode[0].frequency_Hz, wn * sqrt(1 - zeta * zeta) / TWO_PI, 1e-10, 0, "damped pair: frequency");
        TK_CLOSE(m.kinetic[0], jb / (ja + jb), 1e-10, 0, "damped pair: kinetic share of A");
        TK_CLOSE(m.strain[0], 1.0, 1e-12, 0, "damped pair: the shaft holds all the strain");
    }
    cd_modes_free(&m);
    cd_drivetrain_free(&dt);
}

static void test_r130_referred(void)
{
    /* the R-130 network (MODELS.md A1) in physical coordinates and referred to the motor shaft
     * (cd_drivetrain_referred, the paper's form) has the same frequencies */
    cd_drivetrain phys, ref;
    cd_modes a, b;
    char err[1024];
    cd_params *p = cd_params_create();
    int ok = cd_params_load_file(p, "data/r130/drivetrain.ini", err, sizeof err) == 0 &&
             cd_drivetrain_load(&phys, p, err, sizeof err) == 0;
    cd_params_destroy(p);
    TK_CHECK(ok, "R-130 drivetrain loads: %s", ok ? "" : err);
    if (!ok)
        return;
    TK_CHECK(cd_drivetrain_referred(&phys, &ref, err, sizeof err) == 0, "referred network: %s", err);
    TK_CHECK(cd_modes_undamped(&phys, &a, err, sizeof err) == 0 && cd_modes_undamped(&ref, &b, err, sizeof err) == 0 &&
                 a.n == 15 && b.n == 15, "R-130: 15 modes each way");
    if (a.n == 15 && b.n == 15) {
        TK_CHECK(a.mode[0].rigid && b.mode[0].rigid, "R-130: the rigid-body mode first");
        for (int i = 1; i < 15; i++)
            TK_CLOSE(a.mode[i].frequency_Hz, b.mode[i].frequency_Hz, 1e-9, 0, "R-130 physical = referred frequency");
        check_sums(&a, "R-130 shares");
    }
    cd_modes_free(&a);
    cd_modes_free(&b);
    cd_drivetrain_free(&phys);
    cd_drivetrain_free(&ref);
}

static const char *bin;

static void test_command(void)
{
    char cmd[4096], out[16384], *text;
    const char *dir = "build/test_modes_out";
    double f[6];
    int n = 0;
    snprintf(cmd, sizeof cmd, "rm -rf %s && %s modes data/r130/cutting.ini --out %s", dir, bin, dir);
    TK_CHECK(tk_run(cmd, out, sizeof out) == 0, "modes on the R-130 exits 0: %.300s", out);
    TK_CHECK(strstr(out, "rigid-body") != NULL, "the rigid-body mode is named on standard output");
    text = tk_read_file("build/test_modes_out/modes.csv");
    TK_CHECK(text != NULL, "modes.csv written");
    if (text) {
        const char *head = strstr(text, "\nmode,frequency_Hz,damping_ratio,kinetic_share_M,");
        const char *row = head ? strchr(head + 1, '\n') : NULL;
        TK_CHECK(head != NULL, "modes.csv columns: mode, frequency_Hz, damping_ratio, kinetic_share_<DOF>...");
        TK_CHECK(strstr(text, ",strain_share_MK,") && strstr(text, ",strain_share_45b"),
                 "modes.csv has a strain share per element");
        TK_CHECK(strstr(text, "# cutdrive ") == text || strstr(text, "# cutdrive ") != NULL, "modes.csv carries its provenance");
        TK_CHECK(row && strncmp(row + 1, "rigid-body,0,", 13) == 0, "the first row is the rigid-body mode at 0 Hz");
        for (const char *r = row; r && n < 6; r = strchr(r + 1, '\n'))
            if (r[1] && sscanf(strchr(r + 1, ',') ? strchr(r + 1, ',') + 1 : "", "%lf", &f[n]) == 1)
                n++;
        TK_CHECK(n == 6 && f[1] > 5 && f[1] < f[2] && f[2] < f[3], "R-130 frequencies ascend (%g %g %g Hz)", f[1], f[2], f[3]);
        free(text);
    }
    text = tk_read_file("build/test_modes_out/modes.json");
    TK_CHECK(text && strstr(text, "\"analysis\": \"drivetrain\"") && strstr(text, "\"mode\": \"rigid-body\""),
             "modes.json written");
    free(text);
    text = tk_read_file("build/test_modes_out/modes.md");
    TK_CHECK(text && strstr(text, "| mode | frequency_Hz | damping_ratio |"), "modes.md written");
    free(text);

    /* machine B: its planetary meshes are line-of-action elements, strained in their own modes */
    snprintf(cmd, sizeof cmd, "%s modes data/hybrid/steady.ini --out %s/b", bin, dir);
    TK_CHECK(tk_run(cmd, out, sizeof out) == 0, "modes on machine B exits 0: %.300s", out);
    text = tk_read_file("build/test_modes_out/b/modes.csv");
    TK_CHECK(text && strstr(text, ",strain_share_stage1_sp1,") && strstr(text, "\nrigid-body,0,"),
             "machine B's modes.csv: a planetary mesh's strain share, the rigid-body mode");
    free(text);

    snprintf(cmd, sizeof cmd, "%s modes data/r130/cutting.ini --out %s/lin --at-time 0.5", bin, dir);
    TK_CHECK(tk_run(cmd, out, sizeof out) == 0, "modes --at-time 0.5 exits 0: %.300s", out);
    text = tk_read_file("build/test_modes_out/lin/modes.json");
    TK_CHECK(text && strstr(text, "\"analysis\": \"linearised\"") && strstr(text, "\"at_time_s\": 0.5"),
             "the linearised modes.json says so");
    free(text);

    snprintf(cmd, sizeof cmd, "%s modes data/r130/cutting.ini --out %s/camp --campbell 10,60,11", bin, dir);
    TK_CHECK(tk_run(cmd, out, sizeof out) == 0, "modes --campbell exits 0: %.300s", out);
    text = tk_read_file("build/test_modes_out/camp/campbell.csv");
    TK_CHECK(text && strstr(text, "\nf_ref_Hz,excitation,mode,frequency_Hz,speed_margin,head_speed_rad_s\n"), "campbell.csv columns");
    TK_CHECK(text && strstr(text, ",supply (synchronous),"), "the supply frequency crosses a mode in 10..60 Hz");
    free(text);
    text = tk_read_file("build/test_modes_out/camp/campbell_lines.csv");
    TK_CHECK(text && strstr(text, "\nf_ref_Hz,supply_synchronous_Hz,M_rotation_Hz,G1_rotation_Hz,G1_pick_passing_8_a_rev_Hz,"
                            "twice_the_rated_slip_frequency_Hz,mode_rigid_body_Hz,mode_1_Hz"),
             "campbell_lines.csv columns: the two heads turn alike (one line), 8 pick angles of G1 in the layer");
    free(text);
    /* 8 passes a head revolution at 2 pi f_ref / 2 / 16.8: mode 1 (20.36 Hz) near f_ref = 85.5 Hz */
    snprintf(cmd, sizeof cmd, "%s modes data/r130/cutting.ini --out %s/camp2 --campbell 60,100,5", bin, dir);
    TK_CHECK(tk_run(cmd, out, sizeof out) == 0, "modes --campbell 60,100,5 exits 0: %.300s", out);
    text = tk_read_file("build/test_modes_out/camp2/campbell.csv");
    {
        const char *hit = text ? strstr(text, ",G1 pick passing (8 a rev),1,") : NULL;
        double f_cross = NAN;
        while (hit && hit > text && hit[-1] != '\n')
            hit--;
        if (hit)
            f_cross = strtod(hit, NULL);
        TK_CHECK(hit && f_cross > 80 && f_cross < 90, "pick passing crosses mode 1 near f_ref = 85 Hz (%g)", f_cross);
    }
    free(text);
}

/* The modes of the linearised machine (cd_case_linearisation: central differences of the
 * right-hand side) against those of the solver's analytic Jacobian, at the state a run reaches at
 * T, where the analytic one leaves nothing out (no pick engaged, mean mesh stiffnesses): each
 * checks the other, machine B's Jacobian included. */
static void test_linearised_against_analytic(const char *case_path, const char *const *overrides, int n_over)
{
    cd_case *c = tk_load_case(case_path, n_over, overrides);
    cd_summary s;
    cd_modes exact, diff;
    int n, ok = 1;
    double *jac, *fd;
    char err[256] = "";
    if (!c || !tk_run_case(c, NULL, &s)) {
        cd_case_destroy(c);
        return;
    }
    n = cd_case_n_states(c);
    jac = calloc((size_t)n * (size_t)n, sizeof *jac), fd = calloc((size_t)n * (size_t)n, sizeof *fd);
    memset(&exact, 0, sizeof exact), memset(&diff, 0, sizeof diff);
    if (jac && fd && cd_case_jacobian(c, s.t_end_s, cd_case_state(c), jac) == 0 &&
        cd_case_linearisation(c, s.t_end_s, cd_case_state(c), fd) == 0) {
        TK_CHECK(cd_modes_linearised(cd_case_drivetrain(c), jac, n, n, &exact, err, sizeof err) == 0 &&
                     cd_modes_linearised(cd_case_drivetrain(c), fd, n, n, &diff, err, sizeof err) == 0,
                 "%s: both linearisations solve: %s", case_path, err);
        for (int m = 0; m < exact.n && m < diff.n; m++)
            ok &= fabs(exact.mode[m].frequency_Hz - diff.mode[m].frequency_Hz) <= 1e-4 * exact.mode[m].frequency_Hz &&
                  fabs(exact.mode[m].damping_ratio - diff.mode[m].damping_ratio) <= 1e-4;
        TK_CHECK(ok && exact.n == diff.n && exact.n >= 3,
                 "%s: the %d modes of the analytic Jacobian equal the linearisation's (%d)", case_path, exact.n, diff.n);
    } else
        TK_CHECK(0, "%s: the Jacobians at %g s", case_path, s.t_end_s);
    cd_modes_free(&exact), cd_modes_free(&diff);
    free(jac), free(fd);
    cd_case_destroy(c);
}

/* Machine B over its head speed: the EM's once-per-revolution line meets mode 1 where
 * n_head x speed / 2 pi equals the mode's frequency (the ratio from the drivetrain, the mode from
 * modes.csv), and its margin is that speed over the case's synchronous one, less 1. */
static void test_campbell_speed(void)
{
    char cmd[4096], out[16384], *text;
    const char *dir = "build/test_modes_out/speed";
    cd_case *c = tk_load_case("data/hybrid/steady.ini", 0, NULL);
    int heads[4], passes[4];
    double n_head = NAN, at = NAN, f = NAN, margin = NAN;
    if (c && cd_case_heads(c, heads, passes) > 0)
        n_head = fabs(cd_case_drivetrain(c)->ratio[heads[0]]);
    cd_case_destroy(c);
    snprintf(cmd, sizeof cmd, "%s modes data/hybrid/steady.ini --out %s --campbell-speed 1,8,71", bin, dir);
    TK_CHECK(tk_run(cmd, out, sizeof out) == 0, "modes --campbell-speed on machine B exits 0: %.300s", out);
    text = tk_read_file("build/test_modes_out/speed/campbell.csv");
    TK_CHECK(text && strstr(text, "\nhead_speed_rad_s,excitation,mode,frequency_Hz,speed_margin\n"),
             "campbell.csv over the head speed: its columns");
    if (text) {
        const char *hit = strstr(text, ",EM rotation,1,");
        while (hit && hit > text && hit[-1] != '\n')
            hit--;
        if (hit)
            sscanf(hit, "%lf,EM rotation,1,%lf,%lf", &at, &f, &margin);
        free(text);
    }
    tk_close(at * n_head / TWO_PI, f, 2e-5, 0.0, /* the table's 6 digits */ "EM rotation meets mode 1 where n x w / 2 pi = f_mode", __FILE__, __LINE__);
    /* the case's own head speed: synchronous at 50 Hz, 3 pole pairs */
    tk_close(margin, at / (TWO_PI * 50.0 / 3.0 / n_head) - 1.0, 2e-5, 1e-6, "speed margin from the synchronous speed",
             __FILE__, __LINE__);
}

/* Table 4's undamped coupler (group 1) on the hybrid at its steady f = 8 load: the HM's
 * displacement control feeds the head's mode on coupler 1; the shipped gain must leave it
 * damped (at gain 1 it grew, damping ratio -0.012, into a limit cycle while cutting). */
static void test_hybrid_coupler_mode_damped(void)
{
    char cmd[4096], out[16384], *text;
    double f = NAN, zeta = NAN;
    snprintf(cmd, sizeof cmd, "%s modes data/hybrid/steady.ini --out build/test_modes_out/g1 --steady 68787 "
             "--set mesh.model=mean --set coupler1.c_Nms_per_rad=0", bin);
    TK_CHECK(tk_run(cmd, out, sizeof out) == 0, "modes --steady of the hybrid with an undamped coupler: %.300s", out);
    text = tk_read_file("build/test_modes_out/g1/modes.csv");
    if (text) {
        const char *row = strstr(text, "\n1,");
        if (row)
            sscanf(row + 3, "%lf,%lf", &f, &zeta);
        free(text);
    }
    TK_CHECK(f > 10 && f < 20 && zeta > 0.01, "the hybrid's coupler-1 mode (%g Hz) is damped: zeta %g > 0.01", f, zeta);
}

static void test_errors(void)
{
    static const struct { const char *args, *says; int status; } bad[] = {
        {"data/r130/cutting.ini", "no --out", 2},
        {"--out build/test_modes_out/e", "no case file", 2},
        {"data/r130/cutting.ini --out build/test_modes_out/e --at-time abc", "--at-time 'abc'", 2},
        {"data/r130/cutting.ini --out build/test_modes_out/e --at-time -1", "--at-time '-1'", 2},
        {"data/r130/cutting.ini --out build/test_modes_out/e --at-time 4000", "--at-time 4000: the run to that instant", 2},
        {"data/r130/cutting.ini --out build/test_modes_out/e --at-time 1 --drivetrain-only", "takes neither", 2},
        {"data/r130/cutting.ini --out build/test_modes_out/e --campbell 60,10,5", "0 < F0 < F1", 2},
        {"data/r130/cutting.ini --out build/test_modes_out/e --campbell 10,60", "three numbers", 2},
        {"data/hybrid/steady.ini --out build/test_modes_out/e --campbell 10,60,5", "--campbell-speed W0,W1,N", 2},
        {"data/r130/cutting.ini --out build/test_modes_out/e --campbell 10,60,5 --campbell-speed 1,5,5", "give one", 2},
        {"data/r130/cutting.ini --out build/test_modes_out/e --campbell-speed 5,1,5", "0 < F0 < F1", 2},
        {"data/r130/cutting.ini --out build/test_modes_out/e --set 'inertia M.J_kg_m2=-1'", "J_kg_m2", 2},
        {"data/r130/cutting.ini --out build/test_modes_out/e --at-time 20 --set cutting.revolutions=0.5",
         "exactly one of [run] duration_s", 2},
        {"data/r130/cutting.ini --out build/test_modes_out/e --at-tim 1", "did you mean '--at-time'", 2},
    };
    char cmd[4096], out[8192];
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        int rc;
        snprintf(cmd, sizeof cmd, "%s modes %s 2>&1", bin, bad[i].args);
        rc = tk_run(cmd, out, sizeof out);
        TK_CHECK(rc == bad[i].status && strstr(out, bad[i].says), "modes %s: exit %d saying '%s' (got %d: %.300s)",
                 bad[i].args, bad[i].status, bad[i].says, rc, out);
    }
}

int main(void)
{
    test_two_dof();
    test_geared();
    test_three_dof();
    test_damped_pair();
    test_r130_referred();
    bin = getenv("CUTDRIVE_BIN");
    if (!bin) {
        fprintf(stderr, "CUTDRIVE_BIN is not set (run through ctest)\n");
        return 1;
    }
    {
        /* machine A idling before its cut begins; machine B under its prescribed 60 kN m, the
         * hybrid and the traditional drive */
        static const char *const a_idle[] = {"run.duration_s=2.2", "run.metrics_from_s=0"};
        static const char *const b_load[] = {"run.duration_s=1.5", "mesh.model=mean", "run.metrics_from_s=0", "drive.hm=off"};
        test_linearised_against_analytic("data/r130/cutting.ini", a_idle, 2);
        test_linearised_against_analytic("data/hybrid/shock.ini", b_load, 3);
        test_linearised_against_analytic("data/hybrid/shock.ini", b_load, 4);
    }
    test_command();
    test_campbell_speed();
    test_hybrid_coupler_mode_damped();
    test_errors();
    return tk_finish();
}

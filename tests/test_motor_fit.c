/* test_motor_fit: the steady-state double-cage circuit (core/motor_circuit, MODELS.md A2) and the
 * catalogue fit (optim/motor_fit, MODELS.md O4), with `cutdrive fit-motor` end to end.
 *
 * Oracles: the power balance of the circuit against its torque formula; a circuit whose two cages
 * are equal and whose magnetising branch is open, where breakdown torque and slip have the closed
 * single-cage form; the fit on a fixed subset of the public IEC set (tests/data/iec_subset.csv);
 * the same results whatever the number of threads; data no circuit can meet, each failure with
 * its certificate; parameters recovered from known saturable circuits once what the catalogue
 * cannot identify is given; the R-130 motor file reproducing its catalogue. Runs from the repository root; CUTDRIVE_BIN names the program.
 */
#define _POSIX_C_SOURCE 200809L /* getpid for unique temporary names */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "csv.h"
#include "motor_circuit.h"
#include "motor_fit.h"
#include "motor_dq.h"
#include "params.h"
#include "testkit.h"

#define TWO_PI 6.283185307179586476925286766559

/* Measured on tests/data/iec_subset.csv with the breakdown torque read as the largest torque
 * (asm_toolkit's calc_pqt.m, see motor_fit.h): the linear circuit alone 39.6 % within 1 %,
 * 31.8 % within 0.1 % (the rest have no linear circuit: the certificate of motor_fit.h, checked
 * below); with the saturable leakages where the linear circuit fails, 97.4 % and 83.4 %. The
 * floors leave room for last-bit differences between compilers, not for a worse method. */
#define SUBSET_SHARE_1PCT_MIN 0.955
#define SUBSET_SHARE_01PCT_MIN 0.80

static const cd_motor_circuit EXAMPLE = {.pole_pairs = 2, .rs = 0.036, .ls = 55e-6, .m = 11.4e-3, .rw1 = 0.0217,
                                         .lw1 = 674e-6, .rw2 = 0.63, .lw2 = 117e-6};

static void test_power_balance(void)
{
    const double u = 282.84, f = 50.0, w = TWO_PI * f;
    const double slips[] = {-0.02, 0.0, 0.004, 0.0125, 0.1, 0.5, 1.0};
    size_t k;
    for (k = 0; k < sizeof slips / sizeof slips[0]; k++) {
        const double s = slips[k];
        cd_motor_point pt;
        double complex_e_re, complex_e_im, im_re, im_im, t_formula, iw1sq, iw2sq;
        char what[96];
        cd_motor_circuit_eval(&EXAMPLE, u, f, s, &pt);
        /* air-gap voltage E = U - (Rs + j w Ls) Is */
        complex_e_re = u - (EXAMPLE.rs * pt.is_re - w * EXAMPLE.ls * pt.is_im);
        complex_e_im = -(EXAMPLE.rs * pt.is_im + w * EXAMPLE.ls * pt.is_re);
        /* magnetising current E / (j w M), then Kirchhoff at the air-gap node */
        im_re = complex_e_im / (w * EXAMPLE.m);
        im_im = -complex_e_re / (w * EXAMPLE.m);
        snprintf(what, sizeof what, "KCL re at s = %g", s);
        TK_CLOSE(pt.iw1_re + pt.iw2_re + im_re, pt.is_re, 1e-12, 1e-9, what);
        snprintf(what, sizeof what, "KCL im at s = %g", s);
        TK_CLOSE(pt.iw1_im + pt.iw2_im + im_im, pt.is_im, 1e-12, 1e-9, what);
        /* input = stator copper + air gap; rotor copper = s * air gap */
        snprintf(what, sizeof what, "power balance at s = %g", s);
        TK_CLOSE(pt.p_cu_stator + pt.p_airgap + pt.p_core, pt.p_in, 1e-12, 1e-6, what);
        snprintf(what, sizeof what, "rotor copper loss at s = %g", s);
        TK_CLOSE(pt.p_cu_rotor, s * pt.p_airgap, 1e-12, 1e-6, what);
        /* torque formula of MODELS.md A2: 3 p / w sum |Iw|^2 Rw / s (s != 0) */
        if (s != 0.0) {
            iw1sq = pt.iw1_re * pt.iw1_re + pt.iw1_im * pt.iw1_im;
            iw2sq = pt.iw2_re * pt.iw2_re + pt.iw2_im * pt.iw2_im;
            t_formula = 3.0 * EXAMPLE.pole_pairs / w * (iw1sq * EXAMPLE.rw1 + iw2sq * EXAMPLE.rw2) / s;
            snprintf(what, sizeof what, "torque formula at s = %g", s);
            TK_CLOSE(pt.torque, t_formula, 1e-12, 1e-9, what);
        } else {
            TK_CHECK(pt.torque == 0.0, "no torque at synchronous speed, got %g", pt.torque);
        }
        snprintf(what, sizeof what, "fast torque at s = %g", s);
        TK_CLOSE(cd_motor_circuit_torque(&EXAMPLE, u, f, s), pt.torque, 1e-12, 1e-9, what);
        snprintf(what, sizeof what, "|I| = U / |Z| at s = %g", s);
        TK_CLOSE(pt.i_stator, u / hypot(pt.z_re, pt.z_im), 1e-12, 0.0, what);
    }
}

/* Equal cages and an open magnetising branch make a single cage R/2, X/2 behind Rs + jXs:
 * T_max = 3 p U^2 / (2 w (Rs + sqrt(Rs^2 + X^2))), s_max = R' / sqrt(Rs^2 + X^2), X = Xs + X'. */
static void test_breakdown_oracle(void)
{
    const double u = 230.0, f = 50.0, w = TWO_PI * f;
    cd_motor_circuit c = {.pole_pairs = 3, .rs = 0.5, .ls = 4e-3, .m = 1e6, .rw1 = 0.8, .lw1 = 12e-3, .rw2 = 0.8, .lw2 = 12e-3};
    double rr = c.rw1 / 2, x = w * (c.ls + c.lw1 / 2), sb, tb, s_at;
    double t_exact = 3.0 * c.pole_pairs * u * u / (2.0 * w * (c.rs + hypot(c.rs, x)));
    TK_CHECK(cd_motor_circuit_breakdown(&c, u, f, 0.01, &sb, &tb) == 0, "breakdown search ran");
    /* w M = 3e8 ohm is not quite open: the Thevenin voltage is lower by ~ Xs / Xm = 4e-9 */
    TK_CLOSE(tb, t_exact, 1e-7, 0.0, "single-cage breakdown torque");
    TK_CLOSE(sb, rr / hypot(c.rs, x), 1e-6, 0.0, "single-cage breakdown slip");
    TK_CHECK(cd_motor_circuit_breakdown(&c, u, f, 1.5, &sb, &tb) != 0, "slip_from > 1 refused");
    /* rated slip from a torque on the stable branch, and back */
    TK_CHECK(cd_motor_circuit_slip_at_torque(&c, u, f, 0.5 * t_exact, sb, &s_at) == 0,
             "slip at half breakdown torque found");
    TK_CLOSE(cd_motor_circuit_torque(&c, u, f, s_at), 0.5 * t_exact, 1e-10, 0.0, "torque at that slip");
    TK_CHECK(cd_motor_circuit_slip_at_torque(&c, u, f, 2.0 * t_exact, sb, &s_at) != 0,
             "torque above breakdown refused");
    /* a monotonic curve: breakdown is the locked-rotor torque */
    c.rw1 = c.rw2 = 20.0;
    TK_CHECK(cd_motor_circuit_breakdown(&c, u, f, 0.01, &sb, &tb) == 0 && sb == 1.0,
             "rising curve: breakdown at standstill (slip %g)", sb);
    TK_CLOSE(tb, cd_motor_circuit_torque(&c, u, f, 1.0), 1e-12, 0.0, "rising curve: Tb = Tlr");
}

/* The scan's grid computed once (cd_motor_scan_grid, as the fit does per motor): its slips run
 * from slip_from itself to standstill, log-spaced; on it the scan finds the single-cage maximum
 * of test_breakdown_oracle, and a grid of the other kind (saturated or not) is refused. */
static void test_scan_grid(void)
{
    const double u = 230.0, f = 50.0, w = TWO_PI * f;
    cd_motor_circuit c = {.pole_pairs = 3, .rs = 0.5, .ls = 4e-3, .m = 1e6, .rw1 = 0.8, .lw1 = 12e-3, .rw2 = 0.8, .lw2 = 12e-3};
    double x = w * (c.ls + c.lw1 / 2), sb, tb, sb2, tb2;
    double t_exact = 3.0 * c.pole_pairs * u * u / (2.0 * w * (c.rs + hypot(c.rs, x)));
    cd_motor_scan_grid g, gs;
    TK_CHECK(cd_motor_scan_grid_init(&g, 0.01, 0) == 0 && cd_motor_scan_grid_init(&gs, 0.01, 1) == 0, "grids made");
    TK_CHECK(g.slip[0] == 0.01 && g.slip[g.n - 1] == 1.0 && gs.n < g.n, "grid from slip_from to 1 (%d, %d points)", g.n,
             gs.n);
    TK_CLOSE(g.slip[2] / g.slip[1], g.slip[1] / g.slip[0], 1e-12, 0.0, "grid log-spaced");
    TK_CHECK(cd_motor_scan_grid_init(&g, 1.0, 0) != 0 && cd_motor_scan_grid_init(&g, 0.0, 1) != 0,
             "slip_from outside (0, 1) refused");
    cd_motor_scan_grid_init(&g, 0.01, 0);
    TK_CHECK(cd_motor_circuit_max_torque_on(&c, u, f, &g, &sb, &tb) == 0, "scan on the grid ran");
    TK_CLOSE(tb, t_exact, 1e-7, 0.0, "grid scan: single-cage breakdown torque");
    TK_CHECK(cd_motor_circuit_max_torque(&c, u, f, 0.01, &sb2, &tb2) == 0 && sb2 == sb && tb2 == tb,
             "grid scan: the same bits as the scan from the slip");
    TK_CHECK(cd_motor_circuit_max_torque_on(&c, u, f, &gs, &sb, &tb) != 0, "saturated grid refused for a linear circuit");
    c.sat.ls_share = 0.5;
    c.sat.ls_knee_A = 10.0;
    TK_CHECK(cd_motor_circuit_max_torque_on(&c, u, f, &g, &sb, &tb) != 0, "linear grid refused for a saturated circuit");
    TK_CHECK(cd_motor_circuit_max_torque_on(&c, u, f, &gs, &sb, &tb) == 0 &&
                 cd_motor_circuit_max_torque(&c, u, f, 0.01, &sb2, &tb2) == 0 && sb2 == sb && tb2 == tb,
             "saturated circuit: the grid scan gives the same bits");
}

static void test_circuit_check(void)
{
    char err[256];
    cd_motor_circuit c = EXAMPLE;
    TK_CHECK(cd_motor_circuit_check(&c, err, sizeof err) == 0, "example circuit accepted");
    c.lw2 = -1e-6;
    TK_CHECK(cd_motor_circuit_check(&c, err, sizeof err) != 0 && strstr(err, "lw2"),
             "negative lw2 named: %s", err);
}

/* The subset in the batch: share within 1 %, physical circuits, thread-count independence. */
static void test_subset(void)
{
    cd_csv t;
    char err[512];
    cd_motor_catalogue *cat;
    cd_motor_fit_result *r1, *r2, *r3;
    cd_motor_fit_quality q;
    cd_motor_fit_options opt;
    size_t i, n, n_same = 0, n_phys = 0, n_ok = 0, n_sat = 0, n_cert_bad = 0;
    int col[6], k;
    const char *names[6] = {"FL_Slip", "FL_Eff", "FL_PF", "T_b / T_n", "T_LR / T_n", "I_LR / I_n"};

    if (cd_csv_read("tests/data/iec_subset.csv", &t, err, sizeof err) != 0) {
        TK_CHECK(0, "read subset: %s", err);
        return;
    }
    for (k = 0; k < 6; k++)
        col[k] = cd_csv_require_column(&t, names[k], err, sizeof err);
    n = t.n_rows;
    TK_CHECK(n >= 300, "subset has %zu motors", n);
    cat = calloc(n, sizeof *cat);
    r1 = calloc(n, sizeof *r1);
    r2 = calloc(n, sizeof *r2);
    r3 = calloc(n, sizeof *r3);
    if (!cat || !r1 || !r2 || !r3) {
        TK_CHECK(0, "out of memory");
        goto done;
    }
    for (i = 0; i < n; i++) {
        cat[i].slip = cd_csv_at(&t, i, (size_t)col[0]);
        cat[i].eff = cd_csv_at(&t, i, (size_t)col[1]);
        cat[i].pf = cd_csv_at(&t, i, (size_t)col[2]);
        cat[i].tb_ratio = cd_csv_at(&t, i, (size_t)col[3]);
        cat[i].tlr_ratio = cd_csv_at(&t, i, (size_t)col[4]);
        cat[i].ilr_ratio = cd_csv_at(&t, i, (size_t)col[5]);
    }
    cd_motor_fit_options_default(&opt);
    opt.diagnose = 0;
    TK_CHECK(cd_motor_fit_batch(cat, n, &opt, 2, r1) == 0, "batch on 2 threads");
    TK_CHECK(cd_motor_fit_batch(cat, n, &opt, 1, r2) == 0, "batch on 1 thread");
    TK_CHECK(cd_motor_fit_batch(cat, n, &opt, 3, r3) == 0, "batch on 3 threads");
    for (i = 0; i < n; i++) {
        const cd_motor_fit_result *a = &r1[i];
        /* everything but the wall time, bit for bit */
        int same = 1;
        const cd_motor_fit_result *others[2] = {&r2[i], &r3[i]};
        for (k = 0; k < 2; k++) {
            const cd_motor_fit_result *b = others[k];
            same = same && a->status == b->status && a->iterations == b->iterations && a->model == b->model &&
                   memcmp(&a->rs, &b->rs, 8 * sizeof(double)) == 0 &&
                   a->ls_sat_share == b->ls_sat_share && a->ls_sat_knee == b->ls_sat_knee &&
                   a->lw2_sat_share == b->lw2_sat_share && a->lw2_sat_knee == b->lw2_sat_knee &&
                   memcmp(a->resid, b->resid, sizeof a->resid) == 0 && a->certificate == b->certificate &&
                   a->cert_bound == b->cert_bound && a->active_bounds == b->active_bounds &&
                   a->ls_lr_ratio == b->ls_lr_ratio && a->lw2_lr_ratio == b->lw2_lr_ratio;
        }
        n_same += (size_t)same;
        /* every failure carries one certificate about its model, a fit none; a min-max certificate
         * names a level above the tolerance, the targets at it, and is the worst residual reported */
        n_cert_bad += (a->status < 0) != (a->certificate != CD_MOTOR_FIT_CERT_NONE);
        n_cert_bad += a->certificate == CD_MOTOR_FIT_CERT_MINIMAX &&
                      !(a->cert_bound > opt.tolerance && a->conflict != 0 && a->cert_bound == a->worst &&
                        a->worst <= a->refine_worst);
        n_cert_bad += a->certificate == CD_MOTOR_FIT_CERT_TB_FLOOR && !(a->model == CD_MOTOR_FIT_LINEAR &&
                                                                          a->cert_bound > opt.tolerance);
        /* the locked-rotor leakage ratios: 1 for a linear circuit, in (1 - share, 1] for a saturable one */
        n_cert_bad += !(a->model == CD_MOTOR_FIT_LINEAR ? a->ls_lr_ratio == 1.0 && a->lw2_lr_ratio == 1.0
                                                        : a->ls_lr_ratio > 1.0 - a->ls_sat_share && a->ls_lr_ratio <= 1.0 &&
                                                              a->lw2_lr_ratio > 1.0 - a->lw2_sat_share &&
                                                              a->lw2_lr_ratio <= 1.0) ||
                      a->implausible != (a->ls_lr_ratio < CD_MOTOR_FIT_LR_LEAKAGE_MIN ||
                                         a->lw2_lr_ratio < CD_MOTOR_FIT_LR_LEAKAGE_MIN);
        if (a->status == CD_MOTOR_FIT_OK) {
            n_ok++;
            n_phys += a->rs > 0 && a->xs > 0 && a->xm > 0 && a->rw1 > 0 && a->xw1 > 0 &&
                      a->rw2 > 0 && a->xw2 > 0 && a->gc >= 0 &&
                      a->rw2 / a->rw1 >= CD_MOTOR_FIT_MIN_CAGE_RATIO &&
                      a->xw1 / a->xw2 >= CD_MOTOR_FIT_MIN_CAGE_RATIO && a->worst <= 0.01 &&
                      /* saturable: shares in [0, 1), the stator's knee above the rated current */
                      (a->model == CD_MOTOR_FIT_LINEAR ||
                       (a->ls_sat_share >= 0 && a->ls_sat_share < 1 && a->lw2_sat_share >= 0 && a->lw2_sat_share < 1 &&
                        a->ls_sat_knee > 1.0 && a->lw2_sat_knee > 0.0));
            n_sat += a->model == CD_MOTOR_FIT_SATURABLE;
        }
    }
    /* The certificate agrees with the fit: a motor fitted within 0.1 % has a family member whose
     * maximum torque is its breakdown torque (within the tolerance, the grid's error); one
     * fitted within 1 % has a floor within 6 tolerances (the misfit spread over six targets moves
     * the floor by about five times as much); none fitted has an empty family. And the failures
     * are explained: nearly every motor not fitted has a certificate. */
    {
        size_t n_exact = 0, n_bad = 0, n_empty = 0, n_above = 0, n_unexplained = 0, n_sat_cert = 0;
        for (i = 0; i < n; i++) {
            double ratio;
            int fam = cd_motor_fit_tb_floor(&cat[i], &ratio);
            /* the certificate is the linear circuit's: it judges the linear fits */
            int ok = r1[i].status == CD_MOTOR_FIT_OK && r1[i].model == CD_MOTOR_FIT_LINEAR;
            n_sat_cert += r1[i].status == CD_MOTOR_FIT_OK && r1[i].model == CD_MOTOR_FIT_SATURABLE &&
                          fam == 1 && ratio <= 1.0 + opt.tolerance;
            n_empty += fam == 0;
            n_above += fam == 1 && ratio > 1.0 + opt.tolerance;
            if (ok && r1[i].worst <= 1e-3) {
                n_exact++;
                n_bad += !(fam == 1 && ratio <= 1.0 + opt.tolerance);
            }
            n_bad += ok && !(fam == 1 && ratio <= 1.0 + 6.0 * opt.tolerance);
            n_unexplained += r1[i].status != CD_MOTOR_FIT_OK && fam == 1 && ratio <= 1.0 + opt.tolerance;
        }
        /* the saturable fits are the motors the linear circuit cannot meet: nearly all of them
         * carry the linear certificate (a few sit within the scan's error of the floor) */
        TK_CHECK(n_sat_cert <= n_sat / 20 + 1, "saturable fits of motors without a linear certificate: %zu of %zu",
                 n_sat_cert, n_sat);
        printf("  subset certificate: %zu with no circuit for the five other targets, %zu with a tb "
               "floor above 1 + tol, %zu failures unexplained; %zu exact fits checked\n",
               n_empty, n_above, n_unexplained, n_exact);
        TK_CHECK(n_bad == 0, "certificate consistent with the fits: %zu disagreements", n_bad);
        TK_CHECK(n_unexplained <= n / 20, "failures without a certificate: %zu of %zu (at most 5 %%)",
                 n_unexplained, n);
    }
    TK_CHECK(n_same == n, "results independent of the thread count: %zu of %zu identical", n_same, n);
    TK_CHECK(n_cert_bad == 0, "certificates and locked-rotor leakages consistent: %zu motors not", n_cert_bad);
    TK_CHECK(n_phys == n_ok, "every accepted circuit positive, distinct and within 1 %%: %zu of %zu",
             n_phys, n_ok);
    printf("  subset: %zu of %zu fits needed the saturable leakages\n", n_sat, n_ok);
    TK_CHECK(cd_motor_fit_quality_of(r1, n, &q) == 0, "quality figures");
    printf("  subset: %.1f %% within 1 %%, %.1f %% within 0.1 %%, median worst %.3g %%, p95 %.3g %%\n",
           100 * q.share_within_1pct, 100 * q.share_within_01pct, 100 * q.median_worst,
           100 * q.p95_worst);
    TK_CHECK(q.share_within_1pct >= SUBSET_SHARE_1PCT_MIN, "share within 1 %% = %.4f, floor %.2f",
             q.share_within_1pct, SUBSET_SHARE_1PCT_MIN);
    TK_CHECK(q.share_within_01pct >= SUBSET_SHARE_01PCT_MIN, "share within 0.1 %% = %.4f, floor %.2f",
             q.share_within_01pct, SUBSET_SHARE_01PCT_MIN);
    {
        /* the cap of the saturable shares (opt.max_sat_share): every saturable fit keeps at least
         * 1 - cap of each leakage, fewer motors fit than under the shipped cap, and a cap outside
         * its range is bad input */
        cd_motor_fit_quality qc;
        size_t n_over = 0, n_sat_cap = 0;
        opt.max_sat_share = 0.5;
        TK_CHECK(cd_motor_fit_batch(cat, n, &opt, 2, r2) == 0, "batch with the shares capped at 0.5");
        for (i = 0; i < n; i++) {
            const cd_motor_fit_result *a = &r2[i];
            if (a->status != CD_MOTOR_FIT_OK || a->model != CD_MOTOR_FIT_SATURABLE)
                continue;
            n_sat_cap++;
            n_over += !(a->ls_sat_share <= 0.5 && a->lw2_sat_share <= 0.5 && a->ls_lr_ratio >= 0.5 && a->lw2_lr_ratio >= 0.5);
        }
        TK_CHECK(cd_motor_fit_quality_of(r2, n, &qc) == 0, "quality figures, capped");
        printf("  subset, shares capped at 0.5: %.1f %% within 1 %% (%zu saturable fits)\n", 100 * qc.share_within_1pct,
               n_sat_cap);
        TK_CHECK(n_sat_cap > 0 && n_over == 0, "capped at 0.5: %zu of %zu saturable fits above the cap", n_over, n_sat_cap);
        TK_CHECK(qc.share_within_1pct < q.share_within_1pct, "the cap costs coverage: %.4f against %.4f",
                 qc.share_within_1pct, q.share_within_1pct);
        {
            cd_motor_fit_ws *ws = cd_motor_fit_ws_create();
            opt.max_sat_share = 1.0;
            TK_CHECK(ws && cd_motor_fit(&cat[0], &opt, ws, &r3[0]) == CD_MOTOR_FIT_BAD_INPUT && strstr(r3[0].message, "share"),
                     "a cap of 1 is refused: %s", r3[0].message);
            cd_motor_fit_ws_destroy(ws);
        }
    }
done:
    free(cat);
    free(r1);
    free(r2);
    free(r3);
    cd_csv_free(&t);
}

/* A catalogue that a circuit meets exactly: the circuit's own values fed back. */
static void test_round_trip(void)
{
    cd_motor_circuit c = EXAMPLE;
    const double u = 282.84, f = 50.0;
    cd_motor_point rated, lr;
    cd_motor_catalogue cat;
    cd_motor_fit_result r;
    cd_motor_fit_ws *ws = cd_motor_fit_ws_create();
    double s, sb, tb, t_n;
    int t;
    cd_motor_circuit_breakdown(&c, u, f, 1e-3, &sb, &tb);
    cd_motor_circuit_slip_at_torque(&c, u, f, 851.0, sb, &s);
    cd_motor_circuit_eval(&c, u, f, s, &rated);
    cd_motor_circuit_eval(&c, u, f, 1.0, &lr);
    cd_motor_circuit_breakdown(&c, u, f, s, &sb, &tb);
    t_n = rated.torque;
    cat.slip = s;
    cat.eff = rated.efficiency;
    cat.pf = rated.power_factor;
    cat.tb_ratio = tb / t_n;
    cat.tlr_ratio = lr.torque / t_n;
    cat.ilr_ratio = lr.i_terminal / rated.i_terminal;
    cat.in_ratio = 0.0;
    {
        cd_motor_fit_options opt;
        cd_motor_fit_options_default(&opt);
        opt.core_loss_share = 0.0; /* the example has no core branch */
        cd_motor_fit(&cat, &opt, ws, &r);
    }
    TK_CHECK(r.status == CD_MOTOR_FIT_OK, "round trip: status %s (%s)", cd_motor_fit_status_str(r.status), r.message);
    TK_CHECK(r.worst < 1e-8, "round trip: worst residual %.3g", r.worst);
    for (t = 0; t < CD_MOTOR_FIT_IN; t++)
        TK_CHECK(r.active & (1u << t), "target %s active", cd_motor_fit_target_name(t));
    TK_CHECK(r.gc == 0.0, "core_loss_share 0 gives gc = 0");
    cd_motor_fit_ws_destroy(ws);
}

static void test_inconsistent(void)
{
    cd_motor_fit_ws *ws = cd_motor_fit_ws_create();
    cd_motor_fit_result r;
    /* efficiency above 1 - s: rotor copper loss alone forbids it */
    cd_motor_catalogue a = {0.05, 0.97, 0.85, 2.5, 2.0, 6.0, 0.0};
    /* a very low breakdown torque with a very high locked-rotor current */
    cd_motor_catalogue b = {0.02, 0.92, 0.85, 1.6, 1.2, 9.0, 0.0};
    /* out of range */
    cd_motor_catalogue c = {0.02, 1.2, 0.85, 2.5, 2.0, 6.0, 0.0};
    cd_motor_fit(&a, NULL, ws, &r);
    TK_CHECK(r.status == CD_MOTOR_FIT_INCONSISTENT && (r.conflict & (1u << CD_MOTOR_FIT_EFF)) &&
                 strstr(r.message, "eff"),
             "eff >= 1 - s: status %s, message: %s", cd_motor_fit_status_str(r.status), r.message);
    cd_motor_fit(&b, NULL, ws, &r);
    TK_CHECK(r.status == CD_MOTOR_FIT_INCONSISTENT, "Tb 1.6 with Ilr 9: status %s", cd_motor_fit_status_str(r.status));
    TK_CHECK(r.worst > 0.01 && (r.conflict & (1u << CD_MOTOR_FIT_ILR)) &&
                 strstr(r.message, "conflicting targets") && strstr(r.message, "ilr"),
             "Tb 1.6 with Ilr 9: the conflict names ilr: %s", r.message);
    {
        int t, named = 1;
        for (t = 0; t < CD_MOTOR_FIT_N_TARGETS; t++)
            if (r.conflict & (1u << t))
                named = named && strstr(r.message, cd_motor_fit_target_name(t)) != NULL;
        TK_CHECK(named, "every conflicting target is named in the message");
    }
    cd_motor_fit(&c, NULL, ws, &r);
    TK_CHECK(r.status == CD_MOTOR_FIT_BAD_INPUT && strstr(r.message, "efficiency"),
             "efficiency 1.2 refused: %s", r.message);
    cd_motor_fit_ws_destroy(ws);
}

/* The certificate on three motors of the public set (IEC_Test_Set.csv of susantoj/asm_toolkit,
 * file lines 2, 1901 and 3502): a small motor for which no circuit meets the rated point and the
 * locked rotor together; an 11 kW motor whose breakdown torque is some 17 % below the lowest any
 * circuit meeting its other targets has; a 30 kW motor that fits. The failures say so. */
static void test_certificate(void)
{
    const cd_motor_catalogue empty = {0.1, 0.505, 0.48, 1.683544304, 1.493670886, 2.090909091, 0.0};
    const cd_motor_catalogue above = {0.021, 0.907, 0.9, 3.407821229, 2.905027933, 9.902564103, 0.0};
    const cd_motor_catalogue fits = {0.025, 0.925, 0.83, 2.5, 1.8, 5.8, 0.0};
    cd_motor_fit_ws *ws = cd_motor_fit_ws_create();
    cd_motor_fit_options opt;
    cd_motor_fit_result r;
    double ratio;
    cd_motor_fit_options_default(&opt);
    opt.diagnose = 0;
    opt.saturation = 0; /* the linear circuit's certificate */
    TK_CHECK(cd_motor_fit_tb_floor(&empty, &ratio) == 0 && isinf(ratio), "0.4 kW motor: no family");
    cd_motor_fit(&empty, &opt, ws, &r);
    TK_CHECK(r.status == CD_MOTOR_FIT_INCONSISTENT && (r.conflict & (1u << CD_MOTOR_FIT_ILR)) &&
                 (r.conflict & (1u << CD_MOTOR_FIT_EFF)) && !(r.conflict & (1u << CD_MOTOR_FIT_TB)) &&
                 strstr(r.message, "whatever tb") && strstr(r.message, "conflicting targets: pn, eff, pf, tlr, ilr"),
             "0.4 kW motor: %s", r.message);
    TK_CHECK(cd_motor_fit_tb_floor(&above, &ratio) == 1 && ratio > 1.12 && ratio < 1.25,
             "11 kW motor: tb floor %.4g x catalogue", ratio);
    cd_motor_fit(&above, &opt, ws, &r);
    TK_CHECK(r.status == CD_MOTOR_FIT_INCONSISTENT && (r.conflict & (1u << CD_MOTOR_FIT_TB)) &&
                 (r.conflict & (1u << CD_MOTOR_FIT_EFF)) && r.tb_floor == ratio &&
                 strstr(r.message, "tb conflicts with eff") && strstr(r.message, "conflicting targets: eff, tb"),
             "11 kW motor: %s", r.message);
    TK_CHECK(cd_motor_fit_tb_floor(&fits, &ratio) == 1 && ratio <= 1.01, "30 kW motor: tb floor %.4g", ratio);
    cd_motor_fit(&fits, &opt, ws, &r);
    TK_CHECK(r.status == CD_MOTOR_FIT_OK && r.worst < 1e-3 && r.tb_floor == 0.0,
             "30 kW motor fits: worst %.3g %%", 100 * r.worst);
    /* with the saturable leakages the two motors the linear circuit cannot meet fit, and the one
     * that fits linearly stays linear */
    opt.saturation = 1;
    cd_motor_fit(&empty, &opt, ws, &r);
    TK_CHECK(r.status == CD_MOTOR_FIT_OK && r.model == CD_MOTOR_FIT_SATURABLE && r.worst <= 0.01,
             "0.4 kW motor, saturable: %s, worst %.3g %% (%s)", cd_motor_fit_status_str(r.status), 100 * r.worst, r.message);
    cd_motor_fit(&above, &opt, ws, &r);
    TK_CHECK(r.status == CD_MOTOR_FIT_OK && r.model == CD_MOTOR_FIT_SATURABLE && r.worst <= 0.01,
             "11 kW motor, saturable: %s, worst %.3g %% (%s)", cd_motor_fit_status_str(r.status), 100 * r.worst, r.message);
    cd_motor_fit(&fits, &opt, ws, &r);
    TK_CHECK(r.status == CD_MOTOR_FIT_OK && r.model == CD_MOTOR_FIT_LINEAR, "30 kW motor stays linear");
    cd_motor_fit_ws_destroy(ws);
}

/* Synthetic saturable motors: circuits with known saturation (the saturable fits of the two
 * certificate motors of test_certificate with their saturation moved: shares x 0.97 and 0.95,
 * knees x 1.1) give catalogues that no linear circuit meets (the certificate says so); the fit
 * meets them exactly with the saturable circuit and recovers what six catalogue figures
 * determine: Rs (the losses, split with the fitted gc) within 15 %, the stator saturation (share within 0.05, knee within
 * 15 %), every other parameter within a factor 2.5. Six figures cannot fix ten unknowns (a family
 * of four dimensions remains): the fit picks the member nearest its typical circuit. */
/* Two catalogues of the IEC set that only the saturable circuit meets (a small and a large motor):
 * the bases of the synthetic motors. */
static const cd_motor_catalogue SAT_BASE[2] = {{0.1, 0.505, 0.48, 1.683544304, 1.493670886, 2.090909091, 0.0},
                                               {0.021, 0.907, 0.9, 3.407821229, 2.905027933, 9.902564103, 0.0}};

/* A saturable circuit near the fit r0 (per unit): the shares a little lower, the knees higher;
 * move != 1 also moves each of the seven parameters by a different factor near it. */
static void saturable_near(const cd_motor_fit_result *r0, double move, cd_motor_circuit *c)
{
    const double d = move - 1.0;
    memset(c, 0, sizeof *c);
    c->pole_pairs = 1;
    c->rs = (1.0 + d) * r0->rs, c->ls = (1.0 - 1.4 * d) * r0->xs, c->m = (1.0 + 2.0 * d) * r0->xm;
    c->rw1 = (1.0 - 0.8 * d) * r0->rw1, c->lw1 = (1.0 + 1.4 * d) * r0->xw1, c->rw2 = (1.0 + 0.8 * d) * r0->rw2;
    c->lw2 = (1.0 - d) * r0->xw2, c->gc = r0->gc;
    c->sat.ls_share = 0.97 * r0->ls_sat_share;
    c->sat.ls_knee_A = 1.1 * r0->ls_sat_knee;
    c->sat.lw2_share = 0.95 * r0->lw2_sat_share;
    c->sat.lw2_knee_A = 1.1 * r0->lw2_sat_knee;
}

/* The catalogue (per unit, w = 1) of circuit c with rated slip s; *rated its rated point. */
static void catalogue_of(const cd_motor_circuit *c, double s, cd_motor_catalogue *cat, cd_motor_point *rated)
{
    const double pu_f = 1.0 / TWO_PI; /* w = 1: reactances are the inductances (motor_fit.c) */
    cd_motor_point lr;
    double sb, tb;
    cd_motor_circuit_eval(c, 1.0, pu_f, s, rated);
    cd_motor_circuit_eval(c, 1.0, pu_f, 1.0, &lr);
    cd_motor_circuit_max_torque(c, 1.0, pu_f, s, &sb, &tb);
    *cat = (cd_motor_catalogue){s, rated->efficiency, rated->power_factor, tb / rated->torque, lr.torque / rated->torque,
                                lr.i_terminal / rated->i_terminal, 0.0};
}

/* Synthetic motor m: the saturable fit of SAT_BASE[m] (gc a fixed 0.2 of the losses), moved by
 * saturable_near; its catalogue and rated point. opt: the defaults the base was fitted with.
 * Returns 1 when the base fitted saturable. */
static int synthetic_motor(cd_motor_fit_ws *ws, int m, double move, cd_motor_fit_options *opt, cd_motor_circuit *c,
                           cd_motor_catalogue *cat, cd_motor_point *rated)
{
    cd_motor_fit_result r0;
    cd_motor_fit_options_default(opt);
    opt->diagnose = 0;
    opt->core_loss_share = 0.2;
    cd_motor_fit(&SAT_BASE[m], opt, ws, &r0);
    saturable_near(&r0, move, c);
    catalogue_of(c, SAT_BASE[m].slip, cat, rated);
    return r0.status == CD_MOTOR_FIT_OK && r0.model == CD_MOTOR_FIT_SATURABLE;
}

static void test_synthetic_saturable(void)
{
    cd_motor_fit_ws *ws = cd_motor_fit_ws_create();
    for (int m = 0; m < 2; m++) {
        cd_motor_fit_options opt;
        cd_motor_fit_result r;
        cd_motor_circuit c;
        cd_motor_point rated;
        cd_motor_catalogue cat;
        double ratio;
        int fam;
        TK_CHECK(synthetic_motor(ws, m, 1.0, &opt, &c, &cat, &rated), "synthetic %d: a saturable base", m);
        TK_CLOSE(rated.i_terminal, 1.0, 1e-6, 0, "synthetic: the rated point draws 1 pu (below the knees)");
        fam = cd_motor_fit_tb_floor(&cat, &ratio);
        TK_CHECK(fam == 0 || ratio > 1.0 + opt.tolerance, "synthetic %d: no linear circuit meets it (family %d, floor %g)", m,
                 fam, ratio);
        opt.core_loss_share = -1.0; /* gc fitted, as for a catalogue of unknown losses */
        cd_motor_fit(&cat, &opt, ws, &r);
        printf("  synthetic %d: true Rs %.4g Xs %.4g Xw2 %.4g, Ls share %.3f knee %.3f, Lw2 share %.3f knee %.3f; fitted "
               "Rs %.4g Xs %.4g Xw2 %.4g, %.3f %.3f, %.3f %.3f\n", m, c.rs, c.ls, c.lw2, c.sat.ls_share, c.sat.ls_knee_A,
               c.sat.lw2_share, c.sat.lw2_knee_A, r.rs, r.xs, r.xw2, r.ls_sat_share, r.ls_sat_knee, r.lw2_sat_share, r.lw2_sat_knee);
        TK_CHECK(r.status == CD_MOTOR_FIT_OK && r.model == CD_MOTOR_FIT_SATURABLE && r.worst <= 1e-6,
                 "synthetic %d: fitted saturable, worst %.3g %%", m, 100 * r.worst);
        TK_CLOSE(r.rs, c.rs, 0.15, 0, "synthetic: Rs recovered");
        TK_CLOSE(r.ls_sat_share, c.sat.ls_share, 0, 0.05, "synthetic: stator saturable share recovered");
        TK_CLOSE(r.ls_sat_knee, c.sat.ls_knee_A, 0.15, 0, "synthetic: stator knee recovered (pu)");
        {
            const double fit[8] = {r.rs, r.xs, r.xm, r.rw1, r.xw1, r.rw2, r.xw2, r.lw2_sat_share};
            const double tru[8] = {c.rs, c.ls, c.m, c.rw1, c.lw1, c.rw2, c.lw2, c.sat.lw2_share};
            for (int k = 0; k < 8; k++)
                TK_CHECK(fit[k] > tru[k] / 2.5 && fit[k] < 2.5 * tru[k], "synthetic %d: parameter %d within a factor 2.5 "
                         "(%g vs %g)", m, k, fit[k], tru[k]);
        }
    }
    cd_motor_fit_ws_destroy(ws);
}

/* Recovery: what the catalogue identifies, recovered to tight tolerance. Six catalogue figures
 * leave the exact circuits a three-parameter family (gc, Xs, Xm; motor_fit.h), and a saturation
 * adds four unknowns more, so the test gives what the catalogue cannot fix, as a user would in
 * [fit] (core_loss_share for gc, the saturation's shares and knees, Xm from a no-load test), and
 * checks that the six remaining parameters (Rs, Xs, Rw1, Xw1, Rw2, Xw2) come back from the six
 * figures of known saturable circuits to 1e-6, and Xm, gc and the saturation unchanged. */
static void test_recovery(void)
{
    const double pu_f = 1.0 / TWO_PI;
    cd_motor_fit_ws *ws = cd_motor_fit_ws_create();
    for (int m = 0; m < 2; m++) {
        cd_motor_fit_options opt;
        cd_motor_fit_result r;
        cd_motor_circuit c;
        cd_motor_point rated;
        cd_motor_catalogue cat;
        /* a known circuit near the base, every parameter moved so that none is a start's */
        TK_CHECK(synthetic_motor(ws, m, 1.05, &opt, &c, &cat, &rated), "recovery %d: a saturable base", m);
        /* the per-unit base is the rated input: the circuit must draw 1 pu at its rated point */
        {
            /* rescale to the base of the catalogue: impedances times |I|, currents and knees over it,
             * the same motor drawing 1 pu (every ratio of the catalogue unchanged) */
            const double k = rated.i_terminal;
            c.rs *= k, c.ls *= k, c.m *= k, c.rw1 *= k, c.lw1 *= k, c.rw2 *= k, c.lw2 *= k, c.gc /= k;
            c.sat.ls_knee_A /= k, c.sat.lw2_knee_A /= k;
            cd_motor_circuit_eval(&c, 1.0, pu_f, SAT_BASE[m].slip, &rated);
            TK_CLOSE(rated.i_terminal, 1.0, 1e-12, 0, "recovery: rescaled to 1 pu");
        }
        /* what the catalogue cannot fix, given */
        opt.core_loss_share = c.gc / (cat.pf * (1.0 - cat.eff));
        opt.fixed_ls_share = c.sat.ls_share;
        opt.fixed_ls_knee = c.sat.ls_knee_A;
        opt.fixed_lw2_share = c.sat.lw2_share;
        opt.fixed_lw2_knee = c.sat.lw2_knee_A;
        opt.fixed_xm = c.m;
        cd_motor_fit(&cat, &opt, ws, &r);
        TK_CHECK(r.status == CD_MOTOR_FIT_OK && r.worst <= 1e-9, "recovery %d: exact fit, worst %.3g %%", m, 100 * r.worst);
        {
            const char *name[6] = {"Rs", "Xs", "Rw1", "Xw1", "Rw2", "Xw2"};
            const double fit[6] = {r.rs, r.xs, r.rw1, r.xw1, r.rw2, r.xw2};
            const double tru[6] = {c.rs, c.ls, c.rw1, c.lw1, c.rw2, c.lw2};
            for (int k = 0; k < 6; k++) {
                char what[64];
                snprintf(what, sizeof what, "recovery %d: %s", m, name[k]);
                TK_CLOSE(fit[k], tru[k], 1e-6, 0, what);
            }
        }
        TK_CHECK(r.xm == c.m && fabs(r.gc - c.gc) <= 1e-12 * c.gc && r.ls_sat_share == c.sat.ls_share &&
                     r.lw2_sat_knee == c.sat.lw2_knee_A,
                 "recovery %d: the given Xm, gc and saturation kept", m);
        printf("  recovery %d: Rs %.9g/%.9g Xs %.9g/%.9g Rw2 %.9g/%.9g Xw2 %.9g/%.9g (fitted/true)\n", m, r.rs, c.rs,
               r.xs, c.ls, r.rw2, c.rw2, r.xw2, c.lw2);
    }
    cd_motor_fit_ws_destroy(ws);
}

/* data/r130/motor.ini (generated by fit-motor) reproduces data/r130/motor_catalogue.ini. */
static void test_r130_file(void)
{
    cd_params *p = cd_params_create();
    cd_motor_params mp;
    cd_motor_circuit c;
    cd_motor_point rated, lr;
    char err[512];
    double u_pk, f, w_n, t_n, i_n, p_n, sb, tb, s;
    int ok;
    /* the motor with its loss laws, as machine A loads it (motor_dq.c) */
    ok = cd_params_load_file(p, "data/r130/motor.ini", err, sizeof err) == 0 &&
         cd_motor_load(&mp, p, err, sizeof err) == 0 &&
         cd_params_get_double_req(p, "motor rating", "rated_phase_voltage_peak_V", CD_PARAM_POSITIVE, &u_pk, err, sizeof err) == 0 &&
         cd_params_get_double_req(p, "motor rating", "rated_frequency_Hz", CD_PARAM_POSITIVE, &f, err, sizeof err) == 0 &&
         cd_params_get_double_req(p, "motor rating", "rated_speed_rad_s", CD_PARAM_POSITIVE, &w_n, err, sizeof err) == 0 &&
         cd_params_get_double_req(p, "motor rating", "rated_torque_Nm", CD_PARAM_POSITIVE, &t_n, err, sizeof err) == 0 &&
         cd_params_get_double_req(p, "motor rating", "rated_current_A", CD_PARAM_POSITIVE, &i_n, err, sizeof err) == 0 &&
         cd_params_get_double_req(p, "motor rating", "rated_power_W", CD_PARAM_POSITIVE, &p_n, err, sizeof err) == 0;
    cd_params_destroy(p);
    TK_CHECK(ok, "data/r130/motor.ini loads: %s", ok ? "" : err);
    if (!ok)
        return;
    c = mp.circuit;
    s = 1.0 - w_n * c.pole_pairs / (TWO_PI * f);
    cd_motor_circuit_eval(&c, u_pk / sqrt(2.0), f, s, &rated);
    cd_motor_circuit_eval(&c, u_pk / sqrt(2.0), f, 1.0, &lr);
    cd_motor_circuit_breakdown(&c, u_pk / sqrt(2.0), f, s, &sb, &tb);
    /* the catalogue (data/r130/motor_catalogue.ini) */
    TK_CLOSE(rated.shaft_torque, 851.0, 1e-3, 0.0, "R-130 rated torque, N m");
    TK_CLOSE(rated.p_core, 0.20 * (rated.p_in - rated.p_mech), 1e-3, 0.0, "R-130 iron loss: 20 % of the rated losses");
    TK_CLOSE(rated.p_friction, 0.10 * (rated.p_in - rated.p_mech), 1e-3, 0.0, "R-130 friction and windage: 10 %");
    TK_CLOSE(rated.p_mech, 132000.0, 1e-3, 0.0, "R-130 rated power, W");
    TK_CLOSE(rated.i_terminal, 188.0, 1e-3, 0.0, "R-130 rated current, A");
    TK_CLOSE(rated.efficiency, 0.96, 1e-3, 0.0, "R-130 rated efficiency");
    TK_CLOSE(rated.power_factor, 0.862, 1e-3, 0.0, "R-130 rated power factor");
    TK_CLOSE(tb - cd_motor_friction_torque(&c, TWO_PI * f * (1.0 - sb) / c.pole_pairs, NULL), 3.5 * 851.0, 1e-3, 0.0,
             "R-130 breakdown torque at the shaft, N m");
    TK_CLOSE(lr.torque, 2.7 * 851.0, 1e-3, 0.0, "R-130 locked-rotor torque, N m");
    TK_CLOSE(lr.i_terminal, 7.0 * 188.0, 1e-3, 0.0, "R-130 locked-rotor current, A");
    TK_CHECK(c.rw2 / c.rw1 >= CD_MOTOR_FIT_MIN_CAGE_RATIO && c.lw1 / c.lw2 >= CD_MOTOR_FIT_MIN_CAGE_RATIO,
             "R-130 cages distinct (inner cage 1, outer cage 2)");
}

/* `cutdrive fit-motor` end to end: the R-130 catalogue, an inconsistent file, a bad file. */
static void test_cli(void)
{
    const char *bin = getenv("CUTDRIVE_BIN");
    char cmd[2048], out[16384];
    const char *tmpdir = getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp";
    char ini_bad[512], ini_conf[512], json[512], block[512], curves[512];
    FILE *f;
    int rc;
    if (!bin) {
        printf("  CUTDRIVE_BIN not set: command-line checks skipped\n");
        return;
    }
    snprintf(json, sizeof json, "%s/test_motor_fit_%d.json", tmpdir, (int)getpid());
    snprintf(block, sizeof block, "%s/test_motor_fit_%d.ini", tmpdir, (int)getpid());
    snprintf(curves, sizeof curves, "%s/test_motor_fit_%d_curves.csv", tmpdir, (int)getpid());
    snprintf(cmd, sizeof cmd, "'%s' fit-motor data/r130/motor_catalogue.ini --out '%s' --json '%s' --curves '%s' 2>&1",
             bin, block, json, curves);
    rc = tk_run(cmd, out, sizeof out);
    TK_CHECK(rc == 0, "fit-motor R-130 exits 0 (got %d): %s", rc, out);
    TK_CHECK(strstr(out, "status: ok") != NULL, "fit-motor R-130 reports status ok");
    {
        /* the written block is the committed data/r130/motor.ini up to the timing-free lines */
        cd_params *p = cd_params_create();
        double rs = 0, rs_committed = 0;
        char err[512];
        int ok = cd_params_load_file(p, block, err, sizeof err) == 0 &&
                 cd_params_get_double_req(p, "motor", "rs_ohm", CD_PARAM_POSITIVE, &rs, err, sizeof err) == 0;
        cd_params_destroy(p);
        p = cd_params_create();
        ok = ok && cd_params_load_file(p, "data/r130/motor.ini", err, sizeof err) == 0 &&
             cd_params_get_double_req(p, "motor", "rs_ohm", CD_PARAM_POSITIVE, &rs_committed, err, sizeof err) == 0;
        cd_params_destroy(p);
        TK_CHECK(ok, "written INI block loads: %s", ok ? "" : err);
        TK_CLOSE(rs, rs_committed, 1e-6, 0.0, "data/r130/motor.ini is the current fit (rs)");
    }
    f = fopen(json, "r");
    if (f) {
        size_t got = fread(out, 1, sizeof out - 1, f);
        out[got] = '\0';
        fclose(f);
        TK_CHECK(strstr(out, "\"status\": \"ok\"") && strstr(out, "\"resid_pct\"") && strstr(out, "\"rs_ohm\""),
                 "JSON has status, residuals and parameters");
        /* the targets at the shaft, as the catalogue states them (the fit met the air gap's,
         * which friction and windage move: 0.96 would read 0.964) */
        TK_CHECK(strstr(out, "\"eff\": {\"catalogue\": 0.96,") && strstr(out, "\"pn\": {\"catalogue\": 132000,") &&
                     strstr(out, "\"tb\": {\"catalogue\": 2978.5,"),
                 "JSON reports the shaft catalogue: %.600s", strstr(out, "\"targets\"") ? strstr(out, "\"targets\"") : out);
    } else {
        TK_CHECK(0, "JSON written to %s", json);
    }
    /* --no-timings: two runs write the same bytes (the committed report relies on it) */
    {
        char a[8192] = "", b[8192] = "";
        snprintf(cmd, sizeof cmd, "'%s' fit-motor data/r130/motor_catalogue.ini --no-timings --json - 2>/dev/null", bin);
        tk_run(cmd, a, sizeof a);
        tk_run(cmd, b, sizeof b);
        TK_CHECK(a[0] && strcmp(a, b) == 0 && strstr(a, "\"seconds\": null"), "--no-timings: identical outputs, no wall time: %.200s", a);
    }
    f = fopen(curves, "r");
    TK_CHECK(f != NULL, "curves written to %s", curves);
    if (f) {
        cd_csv t;
        char err[512];
        fclose(f);
        TK_CHECK(cd_csv_read(curves, &t, err, sizeof err) == 0 && t.n_rows > 100 &&
                     cd_csv_column(&t, "torque_Nm") >= 0 && cd_csv_column(&t, "current_A") >= 0 &&
                     cd_csv_column(&t, "speed_rad_s") >= 0,
                 "curves CSV has speed, torque and current columns");
        cd_csv_free(&t);
    }
    remove(json);
    remove(block);
    remove(curves);

    /* inconsistent: Tb 1.6 Mn with 9 In */
    snprintf(ini_conf, sizeof ini_conf, "%s/test_motor_fit_%d_conflict.ini", tmpdir, (int)getpid());
    f = fopen(ini_conf, "w");
    if (f) {
        fprintf(f, "[motor catalogue]\npole_pairs = 2\nrated_power_W = 55000\nrated_frequency_Hz = 50\n"
                   "rated_line_voltage_V = 400\nrated_slip = 0.02\nefficiency = 0.92\npower_factor = 0.85\n"
                   "breakdown_torque_ratio = 1.6\nlocked_rotor_torque_ratio = 1.2\n"
                   "locked_rotor_current_ratio = 9\n");
        fclose(f);
    }
    snprintf(cmd, sizeof cmd, "'%s' fit-motor '%s' --out '%s' 2>&1", bin, ini_conf, block);
    rc = tk_run(cmd, out, sizeof out);
    TK_CHECK(rc == 1, "inconsistent catalogue exits 1 (got %d)", rc);
    TK_CHECK(strstr(out, "conflicting targets") && strstr(out, "ilr") && strstr(out, "best fit misses"),
             "inconsistent catalogue: message names the conflicting targets: %s", out);
    f = fopen(block, "r");
    TK_CHECK(f == NULL, "no INI block written for a failed fit");
    if (f)
        fclose(f);
    remove(ini_conf);
    remove(block);

    /* bad input: an unknown key, named with file and line */
    snprintf(ini_bad, sizeof ini_bad, "%s/test_motor_fit_%d_bad.ini", tmpdir, (int)getpid());
    f = fopen(ini_bad, "w");
    if (f) {
        fprintf(f, "[motor catalogue]\npole_pairs = 2\nrated_power_W = 55000\nrated_frequency_Hz = 50\n"
                   "rated_line_voltage_V = 400\nrated_slip = 0.02\nefficiency = 0.92\npower_factor = 0.85\n"
                   "breakdown_torque_ratio = 2.6\nlocked_rotor_torque_ratio = 2.2\n"
                   "locked_rotor_current_ratio = 6.5\nbreakdown_torque_ration = 2\n");
        fclose(f);
    }
    snprintf(cmd, sizeof cmd, "'%s' fit-motor '%s' 2>&1", bin, ini_bad);
    rc = tk_run(cmd, out, sizeof out);
    TK_CHECK(rc == 2 && strstr(out, ":12:") && strstr(out, "breakdown_torque_ration"),
             "unknown key: exit 2 naming line 12 and the key (got %d): %s", rc, out);
    /* loss shares that leave nothing for the copper, and one out of [0, 1] */
    {
        static const char *const shares[] = {"core_loss_share = 0.6\nfriction_share = 0.3\nstray_load_share = 0.2\n",
                                             "friction_share = 1.5\n", "max_sat_share = 2\n"};
        static const char *const named[] = {"core_loss_share", "friction_share", "max_sat_share"};
        for (int k = 0; k < 3; k++) {
            f = fopen(ini_bad, "w");
            if (f) {
                fprintf(f, "[motor catalogue]\npole_pairs = 2\nrated_power_W = 55000\nrated_frequency_Hz = 50\n"
                           "rated_line_voltage_V = 400\nrated_slip = 0.02\nefficiency = 0.92\npower_factor = 0.85\n"
                           "breakdown_torque_ratio = 2.6\nlocked_rotor_torque_ratio = 2.2\n"
                           "locked_rotor_current_ratio = 6.5\n[fit]\n%s", shares[k]);
                fclose(f);
            }
            snprintf(cmd, sizeof cmd, "'%s' fit-motor '%s' 2>&1", bin, ini_bad);
            rc = tk_run(cmd, out, sizeof out);
            TK_CHECK(rc == 2 && strstr(out, "[fit]") && strstr(out, named[k]),
                     "bad loss shares %d: exit 2 naming the key (got %d): %s", k, rc, out);
        }
    }
    remove(ini_bad);
    /* the cap of the saturable shares: out of its range, or with the linear circuit only */
    {
        static const char *const caps[] = {"--max-sat-share 1.5", "--max-sat-share 0.05", "--linear-only --max-sat-share 0.5"};
        for (int k = 0; k < 3; k++) {
            snprintf(cmd, sizeof cmd, "'%s' fit-motor --csv tests/data/iec_subset.csv --out /dev/null %s 2>&1", bin, caps[k]);
            rc = tk_run(cmd, out, sizeof out);
            TK_CHECK(rc == 2 && strstr(out, "--max-sat-share"), "%s: exit 2 naming the option (got %d): %s", caps[k], rc, out);
        }
    }

    /* batch: the subset, output rows in input order */
    snprintf(block, sizeof block, "%s/test_motor_fit_%d_batch.csv", tmpdir, (int)getpid());
    snprintf(cmd, sizeof cmd, "'%s' fit-motor --csv tests/data/iec_subset.csv --out '%s' --threads 2 2>&1", bin, block);
    rc = tk_run(cmd, out, sizeof out);
    /* the subset holds motors no double-cage circuit fits: finished, not every row ok */
    TK_CHECK(rc == 3 && strstr(out, "within 1 %"), "batch exits 3 and prints the quality report (got %d): %s", rc, out);
    {
        cd_csv t;
        char err[512];
        int ok = cd_csv_read(block, &t, err, sizeof err) == 0;
        TK_CHECK(ok, "batch output reads back: %s", ok ? "" : err);
        if (ok) {
            int mc = cd_csv_column(&t, "motor");
            TK_CHECK(t.n_rows == 308 && mc >= 0 && cd_csv_at(&t, 0, (size_t)mc) == 1.0 &&
                         cd_csv_at(&t, 307, (size_t)mc) == 308.0,
                     "308 rows in input order");
            TK_CHECK(cd_csv_column(&t, "rs_pu") >= 0 && cd_csv_column(&t, "lw2_pu") >= 0 &&
                         cd_csv_column(&t, "resid_ilr_pct") >= 0 && cd_csv_column(&t, "status") >= 0 &&
                         cd_csv_column(&t, "time_s") >= 0 && cd_csv_column(&t, "model") >= 0 &&
                         cd_csv_column(&t, "ls_sat_share") >= 0 && cd_csv_column(&t, "lw2_sat_knee_pu") >= 0,
                     "batch columns present");
            {
                /* a saturable row has its saturation, a linear one shares of 0 */
                int mo = cd_csv_column(&t, "model"), sh = cd_csv_column(&t, "ls_sat_share"), n_sat = 0, bad = 0;
                for (size_t i = 0; mo >= 0 && sh >= 0 && i < t.n_rows; i++) {
                    double model = cd_csv_at(&t, i, (size_t)mo), share = cd_csv_at(&t, i, (size_t)sh);
                    n_sat += model == 1.0;
                    bad += model == 1.0 ? !(share > 0.0 && share < 1.0) : share != 0.0;
                }
                TK_CHECK(n_sat > 100 && bad == 0, "batch: %d saturable rows, %d with a wrong saturation cell", n_sat, bad);
            }
            {
                /* the summary's counts of the circuits the fits within 1 % needed are the table's */
                int mo = cd_csv_column(&t, "model"), st = cd_csv_column(&t, "status"), wo = cd_csv_column(&t, "worst_pct"),
                    im = cd_csv_column(&t, "implausible");
                size_t lin = 0, sat = 0, flagged = 0, s_lin = 0, s_sat = 0, s_flagged = 0;
                const char *line = strstr(out, "\n  within 1 %: ");
                for (size_t i = 0; mo >= 0 && st >= 0 && wo >= 0 && im >= 0 && i < t.n_rows; i++) {
                    if (cd_csv_at(&t, i, (size_t)st) != 1.0 || !(cd_csv_at(&t, i, (size_t)wo) <= 1.0))
                        continue;
                    if (cd_csv_at(&t, i, (size_t)mo) == 1.0) {
                        sat++;
                        flagged += cd_csv_at(&t, i, (size_t)im) == 1.0;
                    } else {
                        lin++;
                    }
                }
                TK_CHECK(line && sscanf(line, "\n  within 1 %%: %zu on the linear circuit, %zu on saturable leakages, of which %zu",
                                        &s_lin, &s_sat, &s_flagged) == 3 &&
                             s_lin == lin && s_sat == sat && s_flagged == flagged && flagged > 0,
                         "summary: %zu linear, %zu saturable, %zu flagged within 1 %% as the table (%zu, %zu, %zu): %s", s_lin,
                         s_sat, s_flagged, lin, sat, flagged, line ? line : out);
            }
            cd_csv_free(&t);
        }
    }
    remove(block);
}

int main(void)
{
    test_power_balance();
    test_breakdown_oracle();
    test_scan_grid();
    test_circuit_check();
    test_round_trip();
    test_inconsistent();
    test_certificate();
    test_r130_file();
    test_synthetic_saturable();
    test_recovery();
    test_subset();
    test_cli();
    return tk_finish();
}

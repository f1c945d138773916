/* test_head_load: the head-load seam (head_load.h) — a prescribed torque shared over the heads
 * and faded out as a head stalls, the jumps of a step and its events, a series interpolated,
 * the older [load step] read as the same step, terms that add (picks and a profile), the start
 * of cutting, and the messages of a load that cannot be built. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cutdrive.h"
#include "event.h"
#include "head_load.h"
#include "params.h"
#include "testkit.h"

#define DIR "build_test_head_load"

/* A head load built from INI text; 0 when it was built (err holds the message otherwise). */
static int build(cd_head_load *hl, const char *text, const char *default_head, char *err, size_t errlen)
{
    cd_params *p = cd_params_create();
    int rc = -1;
    err[0] = '\0';
    if (p && cd_params_load_string(p, "test.ini", text, err, errlen) == 0)
        rc = cd_head_load_build(hl, p, default_head, err, errlen);
    cd_params_destroy(p);
    return rc;
}

static cd_head_motion turning(double w0, double w1)
{
    cd_head_motion hm;
    memset(&hm, 0, sizeof hm);
    hm.w[0] = hm.w_feed[0] = w0;
    hm.w[1] = hm.w_feed[1] = w1;
    return hm;
}

static void test_step(void)
{
    char err[512];
    cd_head_load hl;
    double tq[CD_MAX_HEADS], theta[CD_MAX_HEADS] = {0};
    cd_head_motion hm = turning(5.0, 5.0);
    if (build(&hl, "[load profile]\nkind = step\ninitial_Nm = 100\nfinal_Nm = 1000\nat_s = 1\nend_s = 2\nheads = A, B\n",
              NULL, err, sizeof err) != 0) {
        TK_CHECK(0, "a step profile builds: %s", err);
        return;
    }
    TK_CHECK(hl.n_heads == 2 && strcmp(hl.head_dof[1], "B") == 0, "the profile names its heads");
    TK_CHECK(hl.n_feed_states == 0 && isinf(hl.cut_start_s) && isnan(hl.cut_rate_m3_s) && isinf(hl.min_ramp_rad),
             "a prescribed load needs no feed states, cuts no rock, has no pick ramp");
    cd_head_load_torques(&hl, 0.5, &hm, tq, NULL);
    TK_CHECK(tq[0] == 50.0 && tq[1] == 50.0, "before at_s: initial_Nm shared over two heads (%g, %g)", tq[0], tq[1]);
    cd_head_load_torques(&hl, 1.5, &hm, tq, NULL);
    TK_CHECK(tq[0] == 500.0 && tq[1] == 500.0, "between at_s and end_s: final_Nm shared (%g, %g)", tq[0], tq[1]);
    cd_head_load_torques(&hl, 2.5, &hm, tq, NULL);
    TK_CHECK(tq[0] == 50.0, "after end_s: back to initial_Nm (%g)", tq[0]);
    hm = turning(0.1, 0.0);
    cd_head_load_torques(&hl, 1.5, &hm, tq, NULL);
    TK_CLOSE(tq[0], 250.0, 1e-12, 0, "a head at half the stall speed carries half its share (smoothstep)");
    TK_CHECK(tq[1] == 0.0, "a stalled head is not driven backwards (%g)", tq[1]);
    TK_CHECK(cd_head_load_prescribed(&hl, 1.5) == 1000.0 && cd_head_load_prescribed(&hl, 0.0) == 100.0,
             "the prescribed total at t");
    cd_head_load_begin_run(&hl, theta);
    TK_CHECK(cd_head_load_next_event(&hl, 0.0) == 1.0 && cd_head_load_next_event(&hl, 1.0) == 2.0 &&
             isinf(cd_head_load_next_event(&hl, 2.0)), "the step's events: at_s, then end_s, then none");
    TK_CHECK(cd_head_load_event(&hl, 1.0, theta) == CD_EVENT_RESTART && cd_head_load_event(&hl, 2.0, theta) == CD_EVENT_RESTART &&
             cd_head_load_event(&hl, 1.5, theta) == 0, "the solver restarts where the load jumps, nowhere else");
    cd_head_load_free(&hl);
}

/* machine A's older spelling is the same step, to the bit */
static void test_old_step(void)
{
    char err[512];
    cd_head_load a, b;
    int ok_a = build(&a, "[load step]\nhead_torque_Nm = 1000\nstart_s = 1\nend_s = 2\nheads = A, B\n", NULL, err, sizeof err) == 0;
    TK_CHECK(ok_a, "[load step] still reads: %s", err);
    int ok_b = build(&b, "[load profile]\nkind = step\ninitial_Nm = 0\nfinal_Nm = 1000\nat_s = 1\nend_s = 2\nheads = A, B\n",
                     NULL, err, sizeof err) == 0;
    if (ok_a && ok_b) {
        int same = 1;
        for (int i = 0; i < 40; i++) {
            double ta[CD_MAX_HEADS], tb[CD_MAX_HEADS], t = 0.1 * i;
            cd_head_motion hm = turning(0.01 * i, 9.0);
            cd_head_load_torques(&a, t, &hm, ta, NULL);
            cd_head_load_torques(&b, t, &hm, tb, NULL);
            same &= ta[0] == tb[0] && ta[1] == tb[1];
        }
        TK_CHECK(same, "[load step] head_torque_Nm, start_s, end_s == [load profile] step 0 -> head_torque_Nm");
        TK_CHECK(cd_head_load_next_event(&a, 0.0) == 1.0 && cd_head_load_next_event(&a, 1.0) == 2.0, "and the same events");
    }
    if (ok_a)
        cd_head_load_free(&a);
    if (ok_b)
        cd_head_load_free(&b);
}

static void test_series(void)
{
    char err[512];
    cd_head_load hl;
    double tq[CD_MAX_HEADS];
    cd_head_motion hm = turning(5.0, 5.0);
    tk_write_file(DIR, "ramp.csv", "t_s,torque_Nm\n1,1000\n3,5000\n");
    if (build(&hl, "[load profile]\nkind = csv\nfile = " DIR "/ramp.csv\n", "HEAD", err, sizeof err) != 0) {
        TK_CHECK(0, "a csv profile builds: %s", err);
        return;
    }
    TK_CHECK(hl.n_heads == 1 && strcmp(hl.head_dof[0], "HEAD") == 0 && strcmp(hl.heads_section, "drive") == 0,
             "a profile that names no heads loads the machine's head");
    cd_head_load_torques(&hl, 2.5, &hm, tq, NULL);
    TK_CLOSE(tq[0], 4000.0, 1e-12, 0, "linear between rows (N m)");
    cd_head_load_torques(&hl, 0.0, &hm, tq, NULL);
    TK_CHECK(tq[0] == 1000.0, "held before the first row (%g)", tq[0]);
    cd_head_load_torques(&hl, 9.0, &hm, tq, NULL);
    TK_CHECK(tq[0] == 5000.0, "held after the last row (%g)", tq[0]);
    TK_CHECK(isinf(cd_head_load_next_event(&hl, 0.0)), "a series only kinks: no restart");
    cd_head_load_free(&hl);
}

/* A one-pick lacing: the pick load and a profile add, and the pick load starts cutting. */
static const char *picks_text(const char *extra)
{
    static char text[2048];
    tk_write_file(DIR, "lacing.csv", "head,line_mm,radius_mm,angle_deg\n1,50,500,0\n");
    snprintf(text, sizeof text,
             "[cutting]\nheads = HEAD\nlacing = " DIR "/lacing.csv\ncontact_strength_per_rc = 20\ndull_area_mm2 = 20\n"
             "web_m = 0.1\nlayer_height_m = 0.2\nslew_speed_m_s = 0.05\nstart_s = 0.5\nstrength_cv = 0\n"
             "[rock]\nrc = 50\n%s", extra);
    return text;
}

static void test_terms_add(void)
{
    char err[512];
    cd_head_load picks, both;
    double tp[CD_MAX_HEADS], tb[CD_MAX_HEADS], theta0[CD_MAX_HEADS] = {0.0};
    int ep = 0, eb = 0;
    int ok_p = build(&picks, picks_text(""), "HEAD", err, sizeof err) == 0;
    TK_CHECK(ok_p, "a pick load builds: %s", err);
    int ok_b = build(&both, picks_text("[load profile]\nkind = step\ninitial_Nm = 0\nfinal_Nm = 3000\nat_s = 1\n"), "HEAD", err,
                     sizeof err) == 0;
    TK_CHECK(ok_b, "a pick load and a profile build together: %s", err);
    if (ok_p && ok_b) {
        char what[128];
        cd_head_motion hm = turning(3.0, 0.0);
        TK_CHECK(both.n_feed_states == 1 && both.feed_filter_s == picks.feed_filter_s, "the picks' feed state is kept");
        TK_CHECK(both.cut_start_s == 0.5 && both.cut_rate_m3_s == 0.1 * 0.2 * 0.05, "the picks' cut start and cut rate");
        cd_head_load_describe(&both, what, sizeof what);
        TK_CHECK(strcmp(what, "pick-by-pick load + prescribed load profile") == 0, "described as both: '%s'", what);
        cd_head_load_begin_run(&picks, theta0);
        cd_head_load_begin_run(&both, theta0);
        TK_CHECK(cd_head_load_next_event(&both, 0.0) == 0.5 && cd_head_load_next_event(&both, 0.5) == 1.0,
                 "events: the start of cutting, then the step");
        theta0[0] = -0.2; /* the pick enters its arc 0.2 rad later: its pass begins after the cut */
        TK_CHECK(cd_head_load_event(&picks, 0.5, theta0) == CD_EVENT_CUT_STARTED &&
                 cd_head_load_event(&both, 0.5, theta0) == CD_EVENT_CUT_STARTED, "cutting starts at start_s");
        TK_CHECK(both.cutting && both.theta_cut[0] == -0.2, "at the head angle of that moment");
        hm.theta[0] = 0.3; /* inside the contact arc acos(1 - 0.1 / 0.5) = 0.64 rad, past the entry ramp */
        cd_head_load_torques(&picks, 1.5, &hm, tp, &ep);
        cd_head_load_torques(&both, 1.5, &hm, tb, &eb);
        TK_CHECK(ep == 1 && eb == 1 && tp[0] > 0.0, "the pick cuts (%d engaged, %g N m)", ep, tp[0]);
        TK_CLOSE(tb[0] - tp[0], 3000.0, 1e-12, 0, "the profile adds its torque to the picks' (N m)");
        TK_CHECK(cd_head_load_prescribed(&both, 1.5) == 3000.0, "the picks prescribe nothing, the profile its torque");
    }
    if (ok_p)
        cd_head_load_free(&picks);
    if (ok_b)
        cd_head_load_free(&both);
}

static void test_refusals(void)
{
    static const struct { const char *text, *default_head, *expect; } bad[] = {
        {"[run]\nduration_s = 1\n", "HEAD", "no head load"},
        {"[load profile]\nkind = step\ninitial_Nm = 0\nfinal_Nm = 1\nat_s = 1\n", NULL, "heads"},
        {"[load profile]\nkind = ramp\n", "HEAD", "step, csv"},
        {"[load profile]\ninitial_Nm = 0\n", "HEAD", "kind"},
        {"[load profile]\nkind = csv\n", "HEAD", "file"},
        {"[load profile]\nkind = step\ninitial_Nm = 0\nfinal_Nm = 1\nat_s = 2\nend_s = 1\n", "HEAD", "end_s"},
        {"[load profile]\nkind = step\ninitial_Nm = 0\nfinal_Nm = 1\nat_s = 1\nstall_speed_rad_s = 0\n", "HEAD",
         "stall_speed_rad_s"},
        {"[load profile]\nkind = step\ninitial_Nm = 0\nfinal_Nm = 1\nat_s = 1\nheads = A, B, C, D, E\n", "HEAD", "at most 4"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        char err[512];
        cd_head_load hl;
        int rc = build(&hl, bad[i].text, bad[i].default_head, err, sizeof err);
        TK_CHECK(rc != 0 && strstr(err, bad[i].expect), "refused naming '%s': %s", bad[i].expect, err);
        if (rc == 0)
            cd_head_load_free(&hl);
    }
    {
        char err[512];
        cd_head_load hl;
        int rc = build(&hl, picks_text("[load profile]\nkind = step\ninitial_Nm = 0\nfinal_Nm = 1\nat_s = 1\nheads = OTHER\n"),
                       "HEAD", err, sizeof err);
        TK_CHECK(rc != 0 && strstr(err, "[load profile]") && strstr(err, "heads") && strstr(err, "[cutting]"),
                 "a profile on other heads than the picks' is refused: %s", err);
        if (rc == 0)
            cd_head_load_free(&hl);
    }
}

/* Through whole runs: the older spelling gives machine A the same run, and machine B takes a
 * shock on top of its pick load. */
static void test_machines(void)
{
    static const char *const old[] = {"speed control.mode=pid", "load step.head_torque_Nm=10000", "load step.start_s=3",
                                      "run.duration_s=6", "run.sample_interval_s=5e-4"};
    cd_summary a, b;
    cd_case *ca = tk_load_case("data/r130/speed_loop_step.ini", 0, NULL), *cb = tk_load_case("data/r130/startup.ini", 5, old);
    if (ca && cb && tk_run_case(ca, NULL, &a) && tk_run_case(cb, NULL, &b))
        TK_CHECK(a.mean_head_speed_rad_s == b.mean_head_speed_rad_s && a.peak_motor_torque_Nm == b.peak_motor_torque_Nm &&
                 a.mean_electrical_power_W == b.mean_electrical_power_W && a.steps == b.steps,
                 "machine A: [load step] and [load profile] kind = step give the same run, to the bit");
    cd_case_destroy(ca);
    cd_case_destroy(cb);
    {
        static const char *const plain[] = {"run.duration_s=3", "mesh.model=mean"};
        static const char *const shock[] = {"run.duration_s=3", "mesh.model=mean", "load profile.kind=step",
                                            "load profile.initial_Nm=0", "load profile.final_Nm=10000",
                                            "load profile.at_s=0"};
        ca = tk_load_case("data/hybrid/steady.ini", 2, plain);
        cb = tk_load_case("data/hybrid/steady.ini", 6, shock);
        if (ca && cb && tk_run_case(ca, NULL, &a) && tk_run_case(cb, NULL, &b)) {
            printf("  machine B: mean head load %.0f N m, with a 10 kN m profile on top %.0f N m\n", a.mean_head_load_torque_Nm,
                   b.mean_head_load_torque_Nm);
            /* the picks' share moves a little with the slower head: within 5 % of the 10 kN m */
            TK_CLOSE(b.mean_head_load_torque_Nm - a.mean_head_load_torque_Nm, 10000.0, 0.05, 0,
                     "machine B: a profile on top of the picks adds its torque (N m)");
        }
        cd_case_destroy(ca);
        cd_case_destroy(cb);
    }
}

int main(void)
{
    mkdir(DIR, 0755);
    test_step();
    test_old_step();
    test_series();
    test_terms_add();
    test_refusals();
    test_machines();
    return tk_finish();
}

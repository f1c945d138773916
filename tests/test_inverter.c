/* test_inverter: machine A's inverter and its control through the public API — the averaged and
 * switching (SVPWM) modes agree on cycle means, the switching traces show pulses and ripple,
 * the PID loop restores the head speed after a load step, the current limit lowers the
 * frequency and lets it recover, any f_ref in range runs (25 Hz, 60 Hz with field weakening),
 * and bad inverter or controller inputs are refused with the key named. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cutdrive.h"
#include "machine_a.h"
#include "testkit.h"

/* Runs path with overrides and the given probes; 1 when it ran. */
static int run_probed(const char *path, int n, const char *const *over, cd_probe *probes, int n_probes,
                      const char *trace, cd_summary *s)
{
    cd_case *c = tk_load_case(path, n, over);
    cd_run_options opt = {trace, trace ? "inverter_ua,ua,ia,current_amplitude" : NULL, 1, probes, n_probes};
    int ok = c && tk_run_case(c, &opt, s);
    cd_case_destroy(c);
    return ok;
}

static double relative_difference(double a, double b) { return fabs(a - b) / fabs(b); }

/* The two inverter modes over [A]'s 5-s reference cut: the same cycle means within 2 %; the
 * switching model's instantaneous power peaks are [A]'s (TARGETS.md: ~420 kW, +-20 %). */
static void test_modes_agree(void)
{
    cd_summary a, s;
    if (!run_probed("data/r130/cutting.ini", 0, NULL, NULL, 0, NULL, &a) ||
        !run_probed("data/r130/cutting_svpwm.ini", 0, NULL, NULL, 0, NULL, &s))
        return;
    printf("  averaged: torque %.2f N m, RMS current %.2f A, electrical power %.0f W; svpwm: %.2f, %.2f, %.0f\n",
           a.mean_motor_torque_Nm, a.mean_rms_current_A, a.mean_electrical_power_W, s.mean_motor_torque_Nm,
           s.mean_rms_current_A, s.mean_electrical_power_W);
    TK_CHECK(relative_difference(s.mean_motor_torque_Nm, a.mean_motor_torque_Nm) <= 0.02,
             "mean motor torque: svpwm %.2f vs averaged %.2f N m (<= 2 %%)", s.mean_motor_torque_Nm, a.mean_motor_torque_Nm);
    TK_CHECK(relative_difference(s.mean_rms_current_A, a.mean_rms_current_A) <= 0.02,
             "mean RMS current: svpwm %.2f vs averaged %.2f A (<= 2 %%)", s.mean_rms_current_A, a.mean_rms_current_A);
    TK_CHECK(relative_difference(s.mean_electrical_power_W, a.mean_electrical_power_W) <= 0.02,
             "mean electrical power: svpwm %.0f vs averaged %.0f W (<= 2 %%)", s.mean_electrical_power_W, a.mean_electrical_power_W);
    TK_CLOSE(s.peak_electrical_power_W, 420e3, 0.20, 0, "svpwm: peak instantaneous electrical power (W, TARGETS.md)");
    TK_CLOSE(s.efficiency, 0.954, 0, 0.021, "svpwm: motor efficiency (TARGETS.md, +-2 points)");
    /* the switching model carries the pulse losses: a little more power, never less */
    TK_CHECK(s.mean_electrical_power_W > a.mean_electrical_power_W, "PWM ripple adds losses");
    /* electrical energy: terminal = copper + air gap + stored, whatever the inverter */
    TK_CLOSE(s.energy_electrical_J, s.energy_copper_J + s.energy_core_J + s.energy_airgap_J + s.delta_magnetic_J, 5e-4, 0,
             "svpwm: electrical energy balance (J)");
    TK_CLOSE(s.energy_airgap_J, s.energy_friction_J + s.energy_heads_J + s.energy_damping_J + s.delta_kinetic_J +
             s.delta_spring_J, 2e-3, 0, "svpwm: mechanical energy balance (J)");
}

/* Idle at 50 Hz: the inverter's phase voltage only takes the five levels of a two-level
 * inverter on a star load, and the switching current ripples where the averaged one is flat. */
static void test_switching_waveforms(void)
{
    static const char *const svpwm[] = {"inverter.mode=svpwm", "run.duration_s=2.3"};
    static const char *const averaged[] = {"run.duration_s=2.3"};
    const char *path = "build_test_svpwm_trace.csv";
    cd_probe ps[1] = {{CD_SIG_CURRENT_AMPLITUDE, CD_STAT_AMPLITUDE, 2.1, 2.3, 0.0}};
    cd_probe pa[1] = {{CD_SIG_CURRENT_AMPLITUDE, CD_STAT_AMPLITUDE, 2.1, 2.3, 0.0}};
    cd_summary s, a;
    if (!run_probed("data/r130/startup.ini", 2, svpwm, ps, 1, path, &s) ||
        !run_probed("data/r130/startup.ini", 1, averaged, pa, 1, NULL, &a))
        return;
    printf("  idle current envelope ripple: svpwm %.2f A, averaged %.4f A\n", ps[0].value, pa[0].value);
    TK_CHECK(ps[0].value > 5.0 && pa[0].value < 0.5, "current ripple shows in the switching trace only");
    {
        FILE *f = fopen(path, "r");
        char line[512];
        long rows = 0, off_level = 0, smoothed = 0;
        double udc = 710.0;
        TK_CHECK(f != NULL, "trace written");
        if (!f)
            return;
        if (!fgets(line, sizeof line, f)) /* header */
            line[0] = '\0';
        while (fgets(line, sizeof line, f)) {
            double t, u_inv, u_motor, ia, amp;
            if (sscanf(line, "%lf,%lf,%lf,%lf,%lf", &t, &u_inv, &u_motor, &ia, &amp) != 5)
                continue;
            rows++;
            {
                double level = u_inv / (udc / 3.0); /* -2 .. 2 */
                if (fabs(level - lround(level)) > 1e-6 || fabs(level) > 2.0 + 1e-6) /* the trace's 9 digits */
                    off_level++;
            }
            if (fabs(u_motor - u_inv) > 1.0)
                smoothed++;
        }
        fclose(f);
        remove(path);
        TK_CHECK(rows > 20000 && off_level == 0, "inverter phase voltage in {0, +-Udc/3, +-2Udc/3} (%ld of %ld samples off)", off_level, rows);
        TK_CHECK(smoothed > rows / 2, "the output filter smooths the voltage the motor sees (%ld of %ld samples differ)", smoothed, rows);
    }
}

/* A head-load step at 3 s: the PID loop brings the head back to its set speed, the open loop
 * keeps the speed it lost to the motor's slip. */
static void test_speed_loop(void)
{
    static const char *const open_loop[] = {"speed control.mode=open_loop"};
    cd_probe pc[2] = {{CD_SIG_HEAD_SPEED, CD_STAT_MEAN, 2.5, 3.0, 0.0}, {CD_SIG_HEAD_SPEED, CD_STAT_MEAN, 5.5, 6.0, 0.0}};
    cd_probe po[2] = {{CD_SIG_HEAD_SPEED, CD_STAT_MEAN, 2.5, 3.0, 0.0}, {CD_SIG_HEAD_SPEED, CD_STAT_MEAN, 5.5, 6.0, 0.0}};
    cd_summary s;
    if (!run_probed("data/r130/speed_loop_step.ini", 0, NULL, pc, 2, NULL, &s) ||
        !run_probed("data/r130/speed_loop_step.ini", 1, open_loop, po, 2, NULL, &s))
        return;
    printf("  head speed before / 2.5 s after the step: pid %.4f / %.4f, open loop %.4f / %.4f rad/s\n", pc[0].value,
           pc[1].value, po[0].value, po[1].value);
    TK_CLOSE(pc[1].value, 9.24, 5e-4, 0, "closed loop: head speed back at its set value after the step (rad/s)");
    TK_CLOSE(pc[0].value, 9.24, 5e-4, 0, "closed loop: head speed at its set value before the step (rad/s)");
    TK_CHECK(po[0].value - po[1].value > 0.005 * po[0].value, "open loop: the step costs more than 0.5 %% of head speed");
}

/* A 25 kN m step that needs more correction than the loop's 0.3-Hz limit: with back-calculation
 * the integral does not wind up while saturated, so the head is back at its set speed soon
 * after the step ends; without it (tracking time 1000 s) the wound-up integral overshoots. */
static void test_anti_windup(void)
{
    static const char *const with_aw[] = {"speed control.output_max_Hz=0.3", "load profile.final_Nm=25000",
                                          "load profile.end_s=4.5"};
    static const char *const no_aw[] = {"speed control.output_max_Hz=0.3", "load profile.final_Nm=25000",
                                        "load profile.end_s=4.5", "speed control.tracking_s=1000"};
    cd_probe pw[2] = {{CD_SIG_HEAD_SPEED, CD_STAT_MEAN, 5.2, 5.6, 0.0}, {CD_SIG_PID_CORRECTION, CD_STAT_MAX, 3.5, 4.5, 0.0}};
    cd_probe pn[1] = {{CD_SIG_HEAD_SPEED, CD_STAT_MEAN, 5.2, 5.6, 0.0}};
    cd_summary s;
    if (!run_probed("data/r130/speed_loop_step.ini", 3, with_aw, pw, 2, NULL, &s) ||
        !run_probed("data/r130/speed_loop_step.ini", 4, no_aw, pn, 1, NULL, &s))
        return;
    printf("  after a saturating step: head speed %.4f rad/s with anti-windup, %.4f without (set 9.24)\n", pw[0].value, pn[0].value);
    TK_CLOSE(pw[1].value, 0.3, 0, 1e-9, "the loop saturates at output_max_Hz during the step (Hz)");
    TK_CHECK(fabs(pw[0].value - 9.24) < 0.012, "anti-windup: back near the set speed 0.7-1.1 s after the step");
    TK_CHECK(pn[0].value - pw[0].value > 0.015, "without anti-windup the wound-up integral overshoots");
}

/* 30 kN m of extra head load from 3 to 4.5 s takes the current over the 376-A limit: the
 * frequency falls while it lasts and climbs back to f_ref after it. */
static void test_current_limit(void)
{
    static const char *const on[] = {"speed control.mode=open_loop", "load profile.final_Nm=30000", "load profile.end_s=4.5"};
    static const char *const off[] = {"speed control.mode=open_loop", "load profile.final_Nm=30000", "load profile.end_s=4.5",
                                      "current limit.enabled=off"};
    cd_probe pl[3] = {{CD_SIG_FREQUENCY, CD_STAT_MIN, 3.0, 4.5, 0.0}, {CD_SIG_FREQUENCY, CD_STAT_MEAN, 5.5, 6.0, 0.0},
                      {CD_SIG_LIMIT_CURRENT, CD_STAT_MAX, 3.5, 4.5, 0.0}};
    cd_probe pn[2] = {{CD_SIG_FREQUENCY, CD_STAT_MIN, 3.0, 4.5, 0.0}, {CD_SIG_LIMIT_CURRENT, CD_STAT_MAX, 3.5, 4.5, 0.0}};
    cd_summary s, n;
    if (!run_probed("data/r130/speed_loop_step.ini", 3, on, pl, 3, NULL, &s) ||
        !run_probed("data/r130/speed_loop_step.ini", 4, off, pn, 2, NULL, &n))
        return;
    printf("  overload: limit on f_min %.2f Hz, current %.1f A, f after %.3f Hz; limit off f_min %.2f Hz, current %.1f A\n",
           pl[0].value, pl[2].value, pl[1].value, pn[0].value, pn[1].value);
    TK_CHECK(pn[1].value > 376.0 && pn[0].value == 50.0, "without the limit the overload runs at 50 Hz above 376 A");
    TK_CHECK(pl[0].value < 48.0, "with the limit the frequency falls under the overload (to %.2f Hz)", pl[0].value);
    /* (the head load here does not fall with speed, so a lower frequency does not relieve the
     * current: stall prevention trades speed, not current) */
    TK_CLOSE(pl[1].value, 50.0, 0, 1e-6, "the frequency recovers to f_ref after the overload (Hz)");
    TK_CHECK(s.mean_inverter_frequency_Hz < n.mean_inverter_frequency_Hz, "the summary's mean inverter frequency shows the reduction");
    TK_CHECK(pl[0].value > 0.6 * 50.0, "the drive carries the overload at reduced frequency, not run down (%.2f Hz)", pl[0].value);
}

/* A load no drive can carry: an 80 kN m head step (4.8 kN m at the motor, 1.6 times the
 * breakdown torque) stalls the drive; its stall protection trips it (MODELS.md A3). The run ends
 * with status tripped, the reason, and the summary up to the trip. */
static void test_trip(void)
{
    static const char *const over[] = {"load profile.final_Nm=80000", "load profile.end_s=6"};
    static const char *const off[] = {"load profile.final_Nm=80000", "load profile.end_s=6", "trip.enabled=off"};
    char err[1024];
    cd_summary s, n;
    cd_case *c = tk_load_case("data/r130/speed_loop_step.ini", 2, over);
    cd_status st;
    if (!c)
        return;
    st = cd_case_run(c, NULL, &s, err, sizeof err);
    printf("  80 kN m step: status %s, t_end %.3f s: %s\n", cd_status_str(st), s.t_end_s, err);
    TK_CHECK(st == CD_ERR_TRIPPED && s.status == CD_ERR_TRIPPED, "an unbearable load trips the drive (status %d)", (int)st);
    TK_CHECK(strstr(err, "tripped at t =") != NULL && strstr(s.message, "stall") != NULL, "the reason is given: %s", err);
    /* the step comes at 3 s, the drive needs a moment to stall, then 1 s of stall to trip */
    TK_CHECK(s.t_end_s > 4.0 && s.t_end_s < 5.0, "it trips 1 s after stalling, not at once and not never (t = %.3f s)", s.t_end_s);
    TK_CHECK(isfinite(s.mean_motor_torque_Nm), "the summary up to the trip is kept");
    cd_case_destroy(c);
    c = tk_load_case("data/r130/speed_loop_step.ini", 3, off);
    if (c) {
        /* the load fades out below the stall speed (0.2 rad/s): the head is held, not driven back */
        cd_probe last[2] = {{CD_SIG_HEAD_SPEED, CD_STAT_MAX, 5.0, 6.0, 0.0}, {CD_SIG_HEAD_SPEED, CD_STAT_MIN, 5.0, 6.0, 0.0}};
        cd_run_options opt = {NULL, NULL, 1, last, 2};
        if (tk_run_case(c, &opt, &n))
            TK_CHECK(last[0].value < 0.2 && last[1].value >= 0.0,
                     "without the trip the same load holds the head stalled, not turned backwards (%.3f .. %.3f rad/s)",
                     last[1].value, last[0].value);
    }
    cd_case_destroy(c);
}

/* A rock a little harder than the reference at half speed: the load rises as the speed falls,
 * and the limit must not run the frequency down to f_min (MODELS.md A3). It stops at its bound
 * (max_reduction 0.5 of f_ref), the head stalls there, and the trip names that reason (the head
 * below half its set speed, not "held at f_min"). */
static void test_limit_bound(void)
{
    static const char *const over[] = {"inverter.f_ref_Hz=25", "rock.rc_MPa=60"};
    cd_probe pf[1] = {{CD_SIG_FREQUENCY, CD_STAT_MIN, 2.5, 7.5, 0.0}};
    cd_run_options opt = {NULL, NULL, 1, pf, 1};
    char err[1024];
    cd_summary s;
    cd_case *c = tk_load_case("data/r130/cutting.ini", 2, over);
    cd_status st;
    if (!c)
        return;
    st = cd_case_run(c, &opt, &s, err, sizeof err);
    printf("  25 Hz, Rc 60 MPa: status %s, lowest frequency %.3f Hz: %s\n", cd_status_str(st), pf[0].value, err);
    TK_CHECK(pf[0].value >= 12.5 - 1e-6, "the limit stops at its bound, 12.5 Hz, not at f_min (%.4g Hz)", pf[0].value);
    TK_CHECK(st == CD_ERR_TRIPPED && strstr(err, "head turned below 0.5 of its set speed") && !strstr(err, "f_min"),
             "the trip names the stalled head, the condition that held: %s", err);
    cd_case_destroy(c);
}

/* Where each power is taken (MODELS.md A3): DC link, inverter output, motor terminals, shaft,
 * with the losses between them closing every balance, in both inverter modes and for each
 * output-filter kind. A start-up (0.6 s) has the largest transients. */
static void test_power_balance(void)
{
    static const char *const modes[] = {"averaged", "svpwm"};
    static const char *const filters[] = {"none", "first_order", "lc"};
    for (int mo = 0; mo < 2; mo++)
        for (int fi = 0; fi < 3; fi++) {
            char mode[64], filter[64], what[160];
            /* The switching mode's balances close to the quadratures' accuracy (5e-4, as in
             * test_modes_agree). With no filter or the LC filter its power integrands are pulse
             * trains: they are under absolute error control (cd_ode.quad_error_control; before,
             * the no-filter terminal energy came out 0.36 % high here and 3.5 % at rtol 1e-5). */
            double tol = mo == 0 ? 1e-4 : 5e-4;
            const char *over[] = {mode, filter, "run.duration_s=0.6", "solver.rtol=1e-7"};
            cd_summary s;
            cd_case *c;
            snprintf(mode, sizeof mode, "inverter.mode=%s", modes[mo]);
            snprintf(filter, sizeof filter, "output filter.kind=%s", filters[fi]);
            c = tk_load_case("data/r130/startup.ini", 4, over);
            if (!c || !tk_run_case(c, NULL, &s)) {
                cd_case_destroy(c);
                continue;
            }
            printf("  %s, %s: DC link %.1f J, inverter %.1f J, filter %.1f + %.1f J, terminals %.1f J = copper %.1f + "
                   "iron %.1f + magnetic %.1f + air gap %.1f; friction %.1f J\n", modes[mo], filters[fi],
                   s.energy_dc_link_J, s.energy_inverter_J, s.energy_filter_J, s.delta_filter_J, s.energy_electrical_J,
                   s.energy_copper_J, s.energy_core_J, s.delta_magnetic_J, s.energy_airgap_J, s.energy_friction_J);
            snprintf(what, sizeof what, "%s, %s: inverter output = terminals + filter losses + filter energy (J)", modes[mo], filters[fi]);
            TK_CLOSE(s.energy_inverter_J, s.energy_electrical_J + s.energy_filter_J + s.delta_filter_J, tol, 1e-3, what);
            snprintf(what, sizeof what, "%s, %s: terminals = copper + iron + magnetic + air gap (J)", modes[mo], filters[fi]);
            TK_CLOSE(s.energy_electrical_J, s.energy_copper_J + s.energy_core_J + s.delta_magnetic_J + s.energy_airgap_J, tol, 0, what);
            snprintf(what, sizeof what, "%s, %s: air gap = friction + damping + kinetic + spring + heads (J)", modes[mo], filters[fi]);
            TK_CLOSE(s.energy_airgap_J, s.energy_friction_J + s.energy_damping_J + s.delta_kinetic_J + s.delta_spring_J +
                     s.energy_heads_J, 2e-3, 0, what);
            if (mo == 1 && fi != 1) {
                snprintf(what, sizeof what, "svpwm, %s: DC link u_dc i_dc = inverter output (a lossless inverter, J)", filters[fi]);
                TK_CLOSE(s.energy_dc_link_J, s.energy_inverter_J, 1e-9, 1e-6, what);
            } else
                TK_CHECK(isnan(s.energy_dc_link_J), "%s, %s: no DC link figure where the model has no DC link", modes[mo], filters[fi]);
            if (fi == 1)
                TK_CHECK(s.energy_inverter_J == s.energy_electrical_J, "%s: the first-order smoother has no power of its own", modes[mo]);
            if (fi == 2)
                TK_CHECK(s.energy_filter_J > 0.0, "%s: the LC filter's resistors take power", modes[mo]);
            cd_case_destroy(c);
        }
}

/* The pulse-train power integrands at the default rtol: before they were under error control
 * the no-filter terminal energy came out 3.5 % above its parts here. */
static void test_power_balance_default_rtol(void)
{
    static const char *const over[] = {"inverter.mode=svpwm", "output filter.kind=none", "run.duration_s=0.6"};
    cd_summary s;
    cd_case *c = tk_load_case("data/r130/startup.ini", 3, over);
    if (c && tk_run_case(c, NULL, &s))
        TK_CLOSE(s.energy_electrical_J, s.energy_copper_J + s.energy_core_J + s.delta_magnetic_J + s.energy_airgap_J, 1e-3, 0,
                 "svpwm, no filter, rtol 1e-5: terminals = copper + iron + magnetic + air gap (J)");
    cd_case_destroy(c);
}

/* Any set frequency: start-up to 25 Hz is shorter and reaches half the head speed; 60 Hz runs
 * faster at the rated voltage (field weakening). */
static void test_set_frequencies(void)
{
    static const char *const f60[] = {"inverter.f_ref_Hz=60"};
    cd_probe p50[2] = {{CD_SIG_HEAD_SPEED, CD_STAT_MEAN, 2.2, 2.5, 0.0}, {CD_SIG_UA, CD_STAT_ABSMAX, 0.0, 2.5, 0.0}};
    cd_probe p25[2] = {{CD_SIG_HEAD_SPEED, CD_STAT_MEAN, 2.2, 2.5, 0.0}, {CD_SIG_FREQUENCY, CD_STAT_MEAN, 2.0, 2.5, 0.0}};
    cd_probe p60[2] = {{CD_SIG_HEAD_SPEED, CD_STAT_MEAN, 2.2, 2.5, 0.0}, {CD_SIG_UA, CD_STAT_ABSMAX, 0.0, 2.5, 0.0}};
    cd_summary s50, s25, s60;
    if (!run_probed("data/r130/startup.ini", 0, NULL, p50, 2, NULL, &s50) ||
        !run_probed("data/r130/startup_25Hz.ini", 0, NULL, p25, 2, NULL, &s25) ||
        !run_probed("data/r130/startup.ini", 1, f60, p60, 2, NULL, &s60))
        return;
    printf("  start-up time 50 Hz %.3f s, 25 Hz %.3f s; idle head speed 25/50/60 Hz: %.4f %.4f %.4f rad/s\n",
           s50.startup_time_s, s25.startup_time_s, p25[0].value, p50[0].value, p60[0].value);
    TK_CHECK(s25.startup_time_s < 0.5 * s50.startup_time_s, "start-up to 25 Hz is shorter (TARGETS.md, qualitative)");
    TK_CLOSE(p25[1].value, 25.0, 0, 1e-9, "25 Hz: the ramp ends at f_ref (Hz)");
    TK_CLOSE(p25[0].value, 0.5 * p50[0].value, 2e-3, 0, "25 Hz: half the idle head speed (rad/s)");
    TK_CLOSE(p60[0].value, 1.2 * p50[0].value, 3e-3, 0, "60 Hz: 1.2 times the idle head speed (rad/s)");
    TK_CLOSE(p60[1].value, p50[1].value, 1e-3, 0, "60 Hz: phase voltage held at the rated peak (field weakening, V)");
}

/* [A]'s reference rock at half the head speed (not a calibration case): the dynamic load rises
 * a lot and the specific energy falls (TARGETS.md, qualitative); with the drive's current
 * limit, under a load that rises as the speed falls, the frequency settles near f_ref instead
 * of running down, and the drive does not trip. */
static void test_cutting_25Hz(void)
{
    static const char *const no_limit[] = {"current limit.enabled=off"};
    cd_probe pw[1] = {{CD_SIG_HEAD_SPEED, CD_STAT_MEAN, 6.0, 7.5, 0.0}};
    cd_summary s50, s25, s25n;
    if (!run_probed("data/r130/cutting.ini", 0, NULL, NULL, 0, NULL, &s50) ||
        !run_probed("data/r130/cutting_25Hz.ini", 1, no_limit, NULL, 0, NULL, &s25n) ||
        !run_probed("data/r130/cutting_25Hz.ini", 0, NULL, pw, 1, NULL, &s25))
        return;
    printf("  25 Hz cut without limit: head %.3f rad/s, torque amplitude %.0f N m (50 Hz: %.0f), speed amplitude %.1f rad/s "
           "(50 Hz: %.1f), specific energy %.2f kWh/m3 (50 Hz: %.2f); with limit: mean frequency %.2f Hz\n",
           s25n.mean_head_speed_rad_s, s25n.amplitude_motor_torque_Nm, s50.amplitude_motor_torque_Nm,
           s25n.amplitude_rotor_speed_rad_s, s50.amplitude_rotor_speed_rad_s, s25n.specific_energy_kWh_m3,
           s50.specific_energy_kWh_m3, s25.mean_inverter_frequency_Hz);
    TK_CLOSE(s25n.mean_head_speed_rad_s, 0.5 * s50.mean_head_speed_rad_s, 0.05, 0, "25 Hz cut: about half the head speed (rad/s)");
    TK_CHECK(s25n.amplitude_motor_torque_Nm > 1.5 * s50.amplitude_motor_torque_Nm &&
                 s25n.amplitude_rotor_speed_rad_s > 2.0 * s50.amplitude_rotor_speed_rad_s,
             "25 Hz cut: the dynamic load rises a lot (TARGETS.md, qualitative)");
    TK_CHECK(s25.mean_inverter_frequency_Hz > 0.85 * 25.0, "25 Hz cut with the 376-A limit: the frequency settles near "
             "f_ref (mean %.2f Hz), not at f_min", s25.mean_inverter_frequency_Hz);
    TK_CHECK(pw[0].value > 0.8 * 0.5 * s50.mean_head_speed_rad_s, "25 Hz cut: the head keeps cutting to the end (%.3f rad/s)", pw[0].value);
    TK_CHECK(s25.specific_energy_kWh_m3 < s50.specific_energy_kWh_m3, "25 Hz cut: lower specific energy (%.2f vs %.2f kWh/m3)",
             s25.specific_energy_kWh_m3, s50.specific_energy_kWh_m3);
}

/* Inputs that make no sense are refused at load time, the key named. */
static void test_bad_inputs(void)
{
    static const struct { const char *set, *expect; } bad[] = {
        {"inverter.pwm_frequency_Hz=0", "pwm_frequency_Hz"},
        {"inverter.pwm_frequency_Hz=-2500", "pwm_frequency_Hz"},
        {"inverter.pwm_frequency_Hz=50000", "pwm_frequency_Hz"},
        {"inverter.u_dc_V=600", "DC link too low"},
        {"inverter.mode=pwm", "mode"},
        {"inverter.f_ref_Hz=150", "f_ref"},
        {"inverter.f_start_Hz=2", "f_start"},
        {"inverter.min_pulse_s=1e-4", "min_pulse_s"},
        {"output filter.kind=rc", "kind"},
        {"output filter.tau_s=0.5", "tau_s"},
        {"output filter.tau_s=-1e-4", "tau_s"},
        {"output filter.capacitance_F=1e-9", "capacitance_F"},
        {"speed control.kp_Hz_per_rad_s=-1", "kp_Hz_per_rad_s"},
        {"speed control.output_min_Hz=1", "output_min_Hz"},
        {"speed control.kp_Hz_per_rad_s=1e6", "kp_Hz_per_rad_s"},
        {"speed control.derivative_filter_s=0", "derivative_filter_s"},
        {"speed control.feedback=shaft", "feedback"},
        {"current limit.limit_A=20", "limit_A"},
        {"current limit.gain_Hz_s=0", "gain_Hz_s"},
        {"current limit.enabled=maybe", "enabled"},
        {"trip.speed_fraction=1", "speed_fraction"},
        {"current limit.max_reduction=1.5", "max_reduction"},
        {"trip.time_s=0", "time_s"},
        {"trip.enabled=sometimes", "enabled"},
        {"motor.gc_S=-1", "gc"},
        {"motor.core_hysteresis_share=1.5", "core_hysteresis_share"},
        {"motor.friction_torque_Nm=100", "friction_torque_Nm"},
        {"motor.windage_share=-0.1", "windage_share"},
        {"inertia M.J_kg_m2=1e-9", "plausible range"},
        {"shaft K1c.k_Nm_per_rad=1e15", "plausible range"},
        {"cutting.slew_speed_m_s=5", "plausible range"},
        {"cutting.strength_cv=10", "plausible range"},
        {"run.duration_s=1e5", "plausible range"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        char err[1024] = "";
        const char *over[2] = {bad[i].set, "output filter.kind=lc"};
        /* the capacitance check belongs to the LC filter */
        int n = strstr(bad[i].set, "capacitance") ? 2 : 1;
        cd_case *c = cd_case_load("data/r130/cutting.ini", n, over, err, sizeof err);
        TK_CHECK(c == NULL && strstr(err, bad[i].expect) != NULL, "--set %s refused naming '%s': %s", bad[i].set,
                 bad[i].expect, err);
        cd_case_destroy(c);
    }
    {
        static const char *const pid_zero[] = {"speed control.mode=pid", "speed control.kp_Hz_per_rad_s=0",
                                               "speed control.ki_Hz_per_rad=0"};
        char err[1024] = "";
        cd_case *c = cd_case_load("data/r130/cutting.ini", 3, pid_zero, err, sizeof err);
        TK_CHECK(c == NULL && strstr(err, "needs kp or ki"), "a PID with no gain is refused: %s", err);
        cd_case_destroy(c);
    }
    {
        static const char *const old_step[] = {"load step.head_torque_Nm=1", "load step.start_s=3", "load step.end_s=2"};
        static const char *const step[] = {"load profile.kind=step", "load profile.initial_Nm=0", "load profile.final_Nm=1",
                                           "load profile.at_s=3", "load profile.end_s=2"};
        char err[1024] = "";
        cd_case *c = cd_case_load("data/r130/cutting.ini", 3, old_step, err, sizeof err);
        TK_CHECK(c == NULL && strstr(err, "[load step]") && strstr(err, "end_s"),
                 "a [load step] ending before it starts is refused: %s", err);
        cd_case_destroy(c);
        err[0] = '\0';
        c = cd_case_load("data/r130/cutting.ini", 5, step, err, sizeof err);
        TK_CHECK(c == NULL && strstr(err, "[load profile]") && strstr(err, "end_s"),
                 "a load profile step ending before it starts is refused: %s", err);
        cd_case_destroy(c);
    }
}

int main(void)
{
    test_bad_inputs();
    test_set_frequencies();
    test_speed_loop();
    test_anti_windup();
    test_current_limit();
    test_cutting_25Hz();
    test_trip();
    test_limit_bound();
    test_power_balance();
    test_power_balance_default_rtol();
    test_switching_waveforms();
    test_modes_agree();
    return tk_finish();
}

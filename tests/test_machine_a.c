/* test_machine_a: machine A end to end through the public API (cutdrive.h) plus the model's
 * internals — Jacobian vs difference quotients, referred vs physical coordinates, energy
 * balance, pick kinematics, determinism, and the 50 Hz figures of TARGETS.md. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <omp.h>

#include "cutdrive.h"
#include "cutting_load.h"
#include "machine_a.h"
#include "params.h"
#include "testkit.h"

/* The analytic Jacobian against central differences, for one inverter / filter / control
 * configuration (overrides as for --set). */
static void test_jacobian(const char *what, int n_over, const char *const *over)
{
    char err[CD_ERR_LEN];
    cd_params *p = cd_params_create();
    cd_machine_a m;
    TK_CHECK(cd_params_load_file(p, "data/r130/cutting.ini", err, sizeof err) == 0, "%s", err);
    for (int i = 0; i < n_over; i++)
        TK_CHECK(cd_params_set_override(p, over[i], err, sizeof err) == 0, "%s", err);
    TK_CHECK(cd_machine_a_build(&m, p, err, sizeof err) == 0, "%s", err);
    {
        int n = m.n_states;
        double *y = calloc((size_t)n, sizeof(double)), *jac = calloc((size_t)n * (size_t)n, sizeof(double));
        double *fp = malloc((size_t)n * sizeof(double)), *fm = malloc((size_t)n * sizeof(double));
        int bad = 0;
        /* a state in motion, with twists and fluxes, before cutting (the load is left out of
         * the analytic Jacobian on purpose) */
        for (int i = 0; i < n; i++)
            y[i] = 1e-4 * (double)(i % 7 - 3);
        for (int k = 0; k < m.dt.n_dof; k++)
            y[m.dt.n_dof + k] = 150.0 / m.dt.ratio[k];
        for (int i = 0; i < 6; i++)
            y[m.off_motor + i] = 0.5 + 0.1 * i;
        y[m.off_angle] = 0.7; /* the voltage vector off the alpha axis */
        for (int i = m.off_angle + 1; i < n; i++)
            y[i] = 10.0 * (double)(i % 3 + 1); /* filter voltages/currents and control states */
        cd_machine_a_begin_run(&m, y); /* the switching mode's first period */
        cd_machine_a_jac(1.0, y, NULL, jac, n, &m);
        for (int j = 0; j < n; j++) {
            double h = 1e-7 * fmax(1.0, fabs(y[j])), keep = y[j];
            y[j] = keep + h;
            cd_machine_a_rhs(1.0, y, fp, &m);
            y[j] = keep - h;
            cd_machine_a_rhs(1.0, y, fm, &m);
            y[j] = keep;
            for (int i = 0; i < n; i++) {
                double fd = (fp[i] - fm[i]) / (2 * h), an = jac[(size_t)j * (size_t)n + (size_t)i];
                if (fabs(fd - an) > 1e-4 * fabs(an) + 1e-3 * (1.0 + fabs(an)) * 1e-2) {
                    if (bad++ < 5)
                        fprintf(stderr, "  J[%d][%d]: analytic %g, difference %g\n", i, j, an, fd);
                }
            }
        }
        TK_CHECK(bad == 0, "%s: analytic Jacobian of machine A equals difference quotients (%d entries differ)", what, bad);
        free(y);
        free(jac);
        free(fp);
        free(fm);
    }
    cd_machine_a_free(&m);
    cd_params_destroy(p);
}

/* The switching mode's input events are the modulator's edges: strictly increasing, one leg
 * switching at each, the carrier periods tiled exactly; the run stops at each of them. */
static void test_switching_events(void)
{
    char err[CD_ERR_LEN];
    cd_params *p = cd_params_create();
    cd_machine_a m;
    TK_CHECK(cd_params_load_file(p, "data/r130/cutting.ini", err, sizeof err) == 0, "%s", err);
    TK_CHECK(cd_params_set_override(p, "inverter.mode=svpwm", err, sizeof err) == 0, "%s", err);
    TK_CHECK(cd_machine_a_build(&m, p, err, sizeof err) == 0, "%s", err);
    {
        double *y = calloc((size_t)m.n_states, sizeof(double)), t = 0.0, tm = 1.0 / m.inv.f_pwm;
        int bad_order = 0, bad_leg = 0, period_ends = 0, edges = 0, last_state = 0;
        y[m.off_angle] = 0.4;
        cd_machine_a_begin_run(&m, y);
        last_state = m.pwm.plan.state[m.pwm.seg];
        while (t < 3.0 * tm - 1e-12) {
            double ev = cd_machine_a_next_event(&m, t);
            int state;
            if (!(ev > t))
                bad_order++;
            t = ev;
            cd_machine_a_event(&m, t, y);
            state = m.pwm.plan.state[m.pwm.seg];
            if (state != last_state) {
                int diff = state ^ last_state;
                edges++;
                if (diff != 1 && diff != 2 && diff != 4)
                    bad_leg++;
            }
            last_state = state;
            if (fabs(t / tm - floor(t / tm + 0.5)) < 1e-9)
                period_ends++;
        }
        TK_CHECK(bad_order == 0, "switching events strictly increase");
        TK_CHECK(bad_leg == 0 && edges == 18, "6 one-leg edges per carrier period over 3 periods (%d edges, %d bad)", edges, bad_leg);
        TK_CHECK(period_ends == 3 && fabs(t - 3.0 * tm) < 1e-15, "the carrier periods end exactly at k / f_pwm");
        free(y);
    }
    cd_machine_a_free(&m);
    cd_params_destroy(p);
}

static void test_kinematics(void)
{
    /* chip thickness of MODELS.md B5 scales as 1 / head speed and as 1 / picks per line */
    double h1 = cd_chip_thickness_mm(0.05, 1.47, 2, 0.7), h2 = cd_chip_thickness_mm(0.05, 2.94, 2, 0.7);
    TK_CLOSE(h1 / h2, 2.0, 1e-12, 0, "chip thickness ratio at half the head speed");
    TK_CLOSE(cd_chip_thickness_mm(0.05, 1.0, 1, 3.14159265358979323846 / 2), 50.0, 1e-12, 0, "h = 1000 v / (n m) at phi = 90 deg (mm)");
    TK_CLOSE(cd_chip_thickness_mm(0.05, 1.47, 4, 0.7) * 2, h1, 1e-12, 0, "four picks per line: half the chip");
}

static void test_strength_scatter(void)
{
    cd_cutting_load cl;
    double sum = 0, sum2 = 0;
    const int n = 200000;
    memset(&cl, 0, sizeof cl);
    cl.seed = 7;
    cl.strength_cv = 0.3;
    cl.strength_sigma = sqrt(log(1.0 + 0.09));
    for (int i = 0; i < n; i++) {
        double s = cd_strength_factor(&cl, i % 40, i / 40);
        sum += s;
        sum2 += s * s;
    }
    TK_CLOSE(sum / n, 1.0, 0.005, 0, "strength factor mean");
    TK_CLOSE(sqrt(sum2 / n - (sum / n) * (sum / n)), 0.3, 0.02, 0, "strength factor coefficient of variation");
    TK_CHECK(cd_strength_factor(&cl, 3, 11) == cd_strength_factor(&cl, 3, 11), "same pick and pass, same draw");
    cl.seed = 8;
    TK_CHECK(cd_strength_factor(&cl, 3, 11) != 0.0, "other seed gives a draw");
}

static void test_referred_vs_physical(void)
{
    const char *over_p[] = {"run.duration_s=3.5"};
    const char *over_r[] = {"run.duration_s=3.5", "drivetrain.coordinates=referred"};
    cd_case *a = tk_load_case("data/r130/cutting.ini", 1, over_p), *b = tk_load_case("data/r130/cutting.ini", 2, over_r);
    cd_summary sa, sb;
    if (a && b && tk_run_case(a, NULL, &sa) && tk_run_case(b, NULL, &sb)) {
        /* each form is integrated to rtol 1e-5: they agree to a few times that */
        TK_CLOSE(sb.mean_rotor_speed_rad_s, sa.mean_rotor_speed_rad_s, 3e-5, 0, "referred: mean rotor speed");
        TK_CLOSE(sb.mean_head_speed_rad_s, sa.mean_head_speed_rad_s, 3e-5, 0, "referred: mean head speed");
        TK_CLOSE(sb.mean_motor_torque_Nm, sa.mean_motor_torque_Nm, 2e-3, 0, "referred: mean motor torque");
        TK_CLOSE(sb.peak_motor_torque_Nm, sa.peak_motor_torque_Nm, 5e-3, 0, "referred: peak motor torque");
        TK_CLOSE(sb.amplitude_rotor_speed_rad_s, sa.amplitude_rotor_speed_rad_s, 5e-3, 0, "referred: rotor speed amplitude");
        TK_CLOSE(sb.mean_electrical_power_W, sa.mean_electrical_power_W, 1e-3, 0, "referred: mean electrical power");
    }
    cd_case_destroy(a);
    cd_case_destroy(b);
}

static void test_energy_balance(void)
{
    const char *over[] = {"run.duration_s=3.5", "run.sample_interval_s=2e-5", "solver.rtol=1e-7",
                          "solver.atol_twist_rad=1e-9", "solver.atol_flux_Wb=1e-8", "solver.atol_speed_rad_s=1e-8"};
    cd_case *c = tk_load_case("data/r130/cutting.ini", 6, over);
    cd_summary s;
    if (c && tk_run_case(c, NULL, &s)) {
        double el_out = s.energy_copper_J + s.energy_core_J + s.delta_magnetic_J + s.energy_airgap_J;
        double mech_out = s.energy_friction_J + s.energy_heads_J + s.energy_damping_J + s.delta_kinetic_J + s.delta_spring_J;
        printf("  electrical in %.1f J = copper %.1f + iron %.1f + magnetic %.1f + air gap %.1f\n", s.energy_electrical_J,
               s.energy_copper_J, s.energy_core_J, s.delta_magnetic_J, s.energy_airgap_J);
        printf("  air gap %.1f J = friction and windage %.1f + heads %.1f + damping %.1f + kinetic %.1f + spring %.1f\n",
               s.energy_airgap_J, s.energy_friction_J, s.energy_heads_J, s.energy_damping_J, s.delta_kinetic_J,
               s.delta_spring_J);
        TK_CHECK(s.energy_core_J > 0.0 && s.energy_friction_J > 0.0, "the motor's iron and friction losses are drawn");
        TK_CLOSE(el_out, s.energy_electrical_J, 1e-4, 0, "electrical energy balance (J)");
        TK_CLOSE(mech_out, s.energy_airgap_J, 1e-4, 0, "mechanical energy balance (J)");
        TK_CHECK(s.energy_heads_J > 0.5 * s.energy_airgap_J, "the heads take most of the work");
    }
    cd_case_destroy(c);
}

static void test_determinism(void)
{
    const char *over[] = {"run.duration_s=3.0"};
    cd_case *c = tk_load_case("data/r130/cutting.ini", 1, over);
    cd_summary s1, s2;
    if (c && tk_run_case(c, NULL, &s1) && tk_run_case(c, NULL, &s2)) {
        TK_CHECK(memcmp(&s1.mean_motor_torque_Nm, &s2.mean_motor_torque_Nm,
                        (size_t)((char *)&s1.energy_electrical_J - (char *)&s1.mean_motor_torque_Nm)) == 0,
                 "a case run twice gives bit-identical figures");
        TK_CHECK(s1.steps == s2.steps, "and the same steps");
    }
    cd_case_destroy(c);
}

/* Cases share nothing: the same case run on several threads at once gives bit-identical
 * figures to a serial run (each case owns its solver, workspaces and strength cache). */
static void test_thread_determinism(void)
{
    enum { N_CASES = 4 };
    const char *over[] = {"run.duration_s=3.0"};
    cd_summary serial, par[N_CASES];
    int ok[N_CASES];
    cd_case *c = tk_load_case("data/r130/cutting.ini", 1, over);
    if (!c || !tk_run_case(c, NULL, &serial)) {
        cd_case_destroy(c);
        return;
    }
    cd_case_destroy(c);
#pragma omp parallel for num_threads(2) schedule(static, 1)
    for (int i = 0; i < N_CASES; i++) {
        char err[512];
        cd_case *ci = cd_case_load("data/r130/cutting.ini", 1, over, err, sizeof err);
        ok[i] = ci && cd_case_run(ci, NULL, &par[i], err, sizeof err) == CD_OK;
        cd_case_destroy(ci);
    }
    for (int i = 0; i < N_CASES; i++)
        TK_CHECK(ok[i] && memcmp(&serial.mean_motor_torque_Nm, &par[i].mean_motor_torque_Nm,
                                 (size_t)((char *)&serial.signal_mean - (char *)&serial.mean_motor_torque_Nm)) == 0 &&
                     serial.steps == par[i].steps,
                 "case %d on 2 threads equals the serial run bit for bit", i);
}

/* TARGETS.md, machine A, 50 Hz: the published figures the calibrated data meet, with their
 * tolerances (+-10 % means, +-20 % peaks and amplitudes, +-0.1 s times, efficiency +-2 points,
 * specific energy +-5 %). Not met, and so reported by `cutdrive simulate --compare` rather than
 * asserted: the peak instantaneous electrical power (~317 vs 420 kW; our hypothesis, to be checked
 * with issue 5: [A]'s sum u i is taken on the switching inverter's PWM voltages, whose ripple
 * the averaged inverter does not have). */
static void test_targets(void)
{
    cd_case *c = tk_load_case("data/r130/cutting.ini", 0, NULL), *st = tk_load_case("data/r130/startup.ini", 0, NULL);
    cd_summary s, u;
    cd_probe probes[2] = {{CD_SIG_MOTOR_TORQUE, CD_STAT_MAX, 0.0, 0.3, 0.0}, {CD_SIG_MOTOR_TORQUE, CD_STAT_MEAN, 0.75, 0.85, 0.0}};
    cd_run_options opt = {NULL, NULL, 1, probes, 2};
    char err[1024];
    if (c && tk_run_case(c, NULL, &s)) {
        TK_CLOSE(s.mean_head_speed_rad_s, 9.24, 0.10, 0, "head speed (rad/s)");
        TK_CLOSE(s.mean_motor_torque_Nm, 468, 0.10, 0, "mean motor torque (N m)");
        TK_CLOSE(s.peak_motor_torque_Nm, 1635, 0.20, 0, "peak motor torque (N m)");
        TK_CHECK(s.amplitude_motor_torque_Nm > 2000 * 0.8, "torque amplitude above 2000 N m (-20 %%): %g", s.amplitude_motor_torque_Nm);
        TK_CLOSE(s.mean_rotor_speed_rad_s, 156, 0.10, 0, "mean rotor speed (rad/s)");
        TK_CLOSE(s.amplitude_rotor_speed_rad_s, 14, 0.20, 0, "rotor speed amplitude (rad/s)");
        TK_CLOSE(s.mean_rms_current_A, 145, 0.10, 0, "mean RMS current (A)");
        TK_CLOSE(s.peak_rms_current_A, 440, 0.20, 0, "peak RMS current (A)");
        TK_CLOSE(s.mean_electrical_power_W, 76.1e3, 0.10, 0, "mean electrical power (W)");
        TK_CLOSE(s.mean_mechanical_power_W, 73e3, 0.10, 0, "mean mechanical power (W)");
        TK_CLOSE(s.peak_mechanical_power_W, 250e3, 0.20, 0, "peak mechanical power (W)");
        TK_CLOSE(s.efficiency, 0.954, 0, 0.02, "motor efficiency");
        TK_CLOSE(s.specific_energy_kWh_m3, 20.0, 0.05, 0, "specific energy (kWh/m3)");
    }
    if (st) {
        TK_CHECK(cd_case_run(st, &opt, &u, err, sizeof err) == CD_OK, "start-up run: %s", err);
        TK_CLOSE(probes[0].value, 900, 0.20, 0, "start-up: torque peak after switch-on (N m)");
        TK_CLOSE(probes[1].value, 90, 0.10, 0, "start-up: shaft torque of the ramp at 0.8 s (N m)");
    }
    if (st) {
        TK_CLOSE(u.startup_time_s, 1.7, 0, 0.1, "start-up time (s)");
        TK_CLOSE(u.startup_peak_phase_current_A, 1200, 0.20, 0, "start-up: switch-on phase current peak (A)");
        /* no cutting: figures over the whole run; the ramp's mean frequency is known exactly */
        double tr = 40.0 / 24.5, T = 2.5;
        double f_mean = (10.0 * tr + 0.5 * 24.5 * tr * tr + 50.0 * (T - tr)) / T;
        TK_CLOSE(u.mean_inverter_frequency_Hz, f_mean, 1e-3, 0, "start-up: mean inverter frequency of the ramp (Hz)");
        TK_CHECK(isnan(u.specific_energy_kWh_m3), "no cutting, no specific energy");
    }
    cd_case_destroy(c);
    cd_case_destroy(st);
}

/* The summary JSON's numbers read back to the very doubles of the summary (%.17g). */
static void test_json_round_trip(void)
{
    static const char *const over[] = {"run.duration_s=2.6"};
    cd_case *c = tk_load_case("data/r130/cutting.ini", 1, over);
    cd_summary s;
    if (c && tk_run_case(c, NULL, &s)) {
        FILE *f = tmpfile();
        char text[65536];
        size_t n = 0;
        if (f && cd_summary_write_json(c, &s, f) == 0) {
            rewind(f);
            n = fread(text, 1, sizeof text - 1, f);
        }
        text[n] = '\0';
        {
            static const char *const keys[] = {"mean_motor_torque_Nm", "energy_electrical_J", "efficiency", "mean_copper_losses_W"};
            for (size_t k = 0; k < sizeof keys / sizeof keys[0]; k++) {
                char pat[96];
                const char *at;
                double want = NAN, got = NAN;
                snprintf(pat, sizeof pat, "\"%s\": ", keys[k]);
                at = strstr(text, pat);
                cd_summary_get(&s, keys[k], &want);
                if (at)
                    got = strtod(at + strlen(pat), NULL);
                TK_CHECK(at && got == want, "JSON %s reads back exactly: %.17g vs %.17g", keys[k], got, want);
            }
        }
        if (f)
            fclose(f);
    }
    cd_case_destroy(c);
}

int main(void)
{
    test_json_round_trip();
    test_switching_events();
    test_kinematics();
    test_strength_scatter();
    {
        static const char *const svpwm[] = {"inverter.mode=svpwm"};
        static const char *const svpwm_none[] = {"inverter.mode=svpwm", "output filter.kind=none"};
        static const char *const svpwm_lc[] = {"inverter.mode=svpwm", "output filter.kind=lc"};
        static const char *const averaged_lc[] = {"output filter.kind=lc"};
        static const char *const pid[] = {"speed control.mode=pid", "speed control.kd_Hz_s_per_rad=0.05"};
        static const char *const bare[] = {"current limit.enabled=off", "output filter.kind=none"};
        test_jacobian("averaged, first-order filter, current limit", 0, NULL);
        test_jacobian("svpwm, first-order filter", 1, svpwm);
        test_jacobian("svpwm, no filter", 2, svpwm_none);
        test_jacobian("svpwm, LC filter", 2, svpwm_lc);
        test_jacobian("averaged, LC filter", 1, averaged_lc);
        test_jacobian("PID speed loop", 2, pid);
        test_jacobian("no filter, no limit", 2, bare);
    }
    test_referred_vs_physical();
    test_energy_balance();
    test_determinism();
    test_thread_determinism();
    test_targets();
    return tk_finish();
}

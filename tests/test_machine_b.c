/* test_machine_b: the hybrid drive of [B] (MODELS.md B1-B6) through the public API and its
 * parts — planetary kinematics and mesh frequency out of the simulation, the B2 stiffness law,
 * the power balance, the hydraulics' consistency, the pump's cut-off, the working modes, the
 * published figures of TARGETS.md machine B, and bad input. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cd_math.h"
#include "cutdrive.h"
#include "drivetrain.h"
#include "hydraulics.h"
#include "testkit.h"

static int run_probed(const char *path, int n, const char *const *over, cd_probe *probes, int n_probes,
                      const char *trace, const char *columns, cd_summary *s)
{
    cd_case *c = tk_load_case(path, n, over);
    cd_run_options opt = {trace, columns, 1, probes, n_probes};
    int ok = c && tk_run_case(c, &opt, s);
    cd_case_destroy(c);
    return ok;
}

static int signal_of(const char *path, int n, const char *const *over, const char *name)
{
    cd_case *c = tk_load_case(path, n, over);
    int i = c ? cd_case_find_signal(c, name) : -1;
    TK_CHECK(i >= 0, "signal %s exists", name);
    cd_case_destroy(c);
    return i;
}

static double extra(const cd_summary *s, const char *key)
{
    double v = NAN;
    TK_CHECK(cd_summary_get(s, key, &v) == 0, "summary key %s", key);
    return v;
}

/* B2's law: the formula between the hand-overs, the table's mean, continuity at the jumps. */
static void test_tvms_law(void)
{
    cd_tvms tv = {.on = 1, .phase_dof = 0, .teeth = 99, .offset = 0, .eps = 1.839, .k1 = 2.436e9, .k2 = 1.392e9, .smoothing = 0.05};
    double k_mean = 2.268e9, mean = 0.0, worst_jump = 0.0;
    const int n = 100000;
    int off_two = 0, off_one = 0;
    cd_tvms_prepare(&tv);
    tv.kv = cd_tvms_kv_for_mean(&tv, k_mean);
    TK_CHECK(tv.kv > 0.3 && tv.kv < 0.7, "stage 2 ring-planet: kv = %.4f", tv.kv);
    for (int i = 0; i < n; i++) {
        double x = (i + 0.5) / n, k = cd_tvms_stiffness(&tv, x), d = tv.k1 - tv.k2;
        double single = tv.k2 + 4.0 / tv.eps * d * x - 4.0 / (tv.eps * tv.eps) * d * x * x;
        double x1 = x + 1.0, next = tv.k2 + 4.0 / tv.eps * d * x1 - 4.0 / (tv.eps * tv.eps) * d * x1 * x1;
        mean += k / n;
        if (x > 0.05 && x < tv.eps - 1.0 - 0.05 && fabs(k - tv.kv * (single + next)) > 1e-6 * k)
            off_two++;
        if (x > tv.eps - 1.0 + 0.05 && x < 0.95 && fabs(k - single) > 1e-6 * k)
            off_one++;
        if (i > 0)
            worst_jump = fmax(worst_jump, fabs(k - cd_tvms_stiffness(&tv, (i - 0.5) / n)));
    }
    TK_CHECK(off_two == 0, "two tooth pairs (0 <= x <= eps - 1): K = kv [k(x) + k(x+1)] (%d points off)", off_two);
    TK_CHECK(off_one == 0, "one pair (eps - 1 < x < 1): K = k(x) (%d points off)", off_one);
    TK_CLOSE(mean, k_mean, 2e-3, 0, "cycle mean of K is Table 3's k_g (N/m)");
    TK_CHECK(worst_jump < 1e-3 * k_mean, "smoothed hand-overs: no jump above 0.1 %% of k_g between 1e-5 cycles (%.3g N/m)", worst_jump);
    TK_CLOSE(cd_tvms_stiffness(&tv, 0.3), cd_tvms_stiffness(&tv, 7.3), 1e-12, 0, "periodic in the mesh phase");
}

/* Speeds and mesh frequency from the simulated motion (mean stiffness, steady load). */
static void test_kinematics(void)
{
    static const char *const over[] = {"run.duration_s=1.2", "load profile.at_s=10", "run.metrics_from_s=0.6"};
    const char *path = "data/hybrid/shock.ini";
    int s_em = signal_of(path, 3, over, "speed_EM"), s_c1 = signal_of(path, 3, over, "speed_C1"),
        s_c2 = signal_of(path, 3, over, "speed_C2");
    cd_summary s;
    cd_probe sp[3] = {{s_em, CD_STAT_MEAN, 0.6, 1.2, 0}, {s_c1, CD_STAT_MEAN, 0.6, 1.2, 0}, {s_c2, CD_STAT_MEAN, 0.6, 1.2, 0}};
    if (s_em < 0 || s_c1 < 0 || s_c2 < 0 || !run_probed(path, 3, over, sp, 3, NULL, NULL, &s))
        return;
    TK_CLOSE(sp[0].value / sp[1].value, 1.0 + 59.0 / 13.0, 1e-4, 0, "stage 1 ratio from the motion (5.538)");
    TK_CLOSE(sp[1].value / sp[2].value, 1.0 + 99.0 / 25.0, 1e-4, 0, "stage 2 ratio from the motion (4.960)");
    /* mesh frequency: the strongest line of the stage-2 sun-planet force's spectrum */
    {
        static const char *const tv[] = {"run.duration_s=1.6", "load profile.at_s=10", "mesh.model=tvms", "run.metrics_from_s=0.6"};
        const char *trace = "build_test_mesh_trace.csv";
        FILE *f;
        char line[256];
        double t, force, w_c2, *x = malloc(20000 * sizeof(double)), mean = 0.0, best = 0.0, f_best = 0.0, dt = 2e-4;
        long n = 0;
        cd_summary m;
        cd_probe pc[1] = {{s_c2, CD_STAT_MEAN, 0.6, 1.6, 0}};
        if (!x || !run_probed(path, 4, tv, pc, 1, trace, "force_stage2_sp1,speed_C2", &m)) {
            free(x);
            return;
        }
        f = fopen(trace, "r");
        TK_CHECK(f != NULL, "mesh trace written");
        while (f && fgets(line, sizeof line, f))
            if (sscanf(line, "%lf,%lf,%lf", &t, &force, &w_c2) == 3 && t >= 0.6 && n < 20000)
                x[n++] = force;
        if (f)
            fclose(f);
        remove(trace);
        for (long i = 0; i < n; i++)
            mean += x[i] / (double)n;
        for (double fr = 20.0; fr <= 400.0; fr += 0.25) { /* DFT magnitude, 0.25-Hz grid */
            double re = 0.0, im = 0.0;
            for (long i = 0; i < n; i++) {
                re += (x[i] - mean) * cos(CD_TWO_PI * fr * (double)i * dt);
                im += (x[i] - mean) * sin(CD_TWO_PI * fr * (double)i * dt);
            }
            if (hypot(re, im) > best)
                best = hypot(re, im), f_best = fr;
        }
        free(x);
        w_c2 = pc[0].value;
        printf("  stage 2 sun-planet force: strongest line %.2f Hz; w_c z_r / 2 pi = %.2f Hz\n", f_best, w_c2 * 99.0 / CD_TWO_PI);
        TK_CLOSE(f_best, w_c2 * 99.0 / CD_TWO_PI, 0.01, 0, "mesh frequency w_c z_r / 2 pi from the simulated force (Hz)");
    }
}

/* Energy: EM and HM shaft work = head work + damping + kinetic and spring energy gained. */
static void test_power_balance(void)
{
    static const char *const over[] = {"mesh.model=mean", "run.duration_s=3", "run.metrics_from_s=0.5"};
    cd_summary s;
    if (!run_probed("data/hybrid/shock.ini", 3, over, NULL, 0, NULL, NULL, &s))
        return;
    {
        double in = s.energy_airgap_J + extra(&s, "energy_hm_J");
        double out = s.energy_heads_J + s.energy_damping_J + s.delta_kinetic_J + s.delta_spring_J;
        printf("  EM %.0f J + HM %.0f J = heads %.0f + damping %.0f + kinetic %.0f + spring %.0f J\n", s.energy_airgap_J,
               extra(&s, "energy_hm_J"), s.energy_heads_J, s.energy_damping_J, s.delta_kinetic_J, s.delta_spring_J);
        TK_CLOSE(out, in, 2e-4, 0, "power balance of the drivetrain (J)");
        TK_CHECK(extra(&s, "energy_hm_J") > 0.0, "the HM works after the shock");
        TK_CHECK(s.energy_copper_J > 0.0 && s.energy_copper_J < 0.05 * s.energy_electrical_J, "EM losses a few %% of its input");
    }
}

/* The hydraulics at one state: torque = p_L D, flow = D w, the valve law, the leakage, the PI
 * displacement control's direction. */
static void test_hydraulic_relations(void)
{
    cd_hydraulics h;
    cd_params *p = cd_params_create();
    char err[512];
    double x[CD_HYDRAULICS_N_STATES] = {0, 0, 0.5, 20e6, 18e6, 0.6, 0.6}, dx[CD_HYDRAULICS_N_STATES];
    cd_hyd_out o;
    TK_CHECK(cd_params_load_file(p, "data/hybrid/machine.ini", err, sizeof err) == 0, "%s", err);
    TK_CHECK(cd_hydraulics_load(&h, p, 2184.0, err, sizeof err) == 0, "%s", err);
    cd_hydraulics_rhs(&h, x, 160.0, 2400.0, dx, &o);
    TK_CLOSE(o.hm_torque, 18e6 * 0.6 * 80e-6 / CD_TWO_PI, 1e-12, 0, "HM torque = p_L D_m (D_m = 0.6 x 80 cm^3/rev)");
    TK_CLOSE(o.hm_flow, 0.6 * 80e-6 / CD_TWO_PI * 160.0, 1e-12, 0, "HM flow = D_m w_m (m^3/s)");
    TK_CLOSE(o.q_pump, 0.5 * 125e-6 * 1480.0 / 60.0, 1e-12, 0, "pump flow = stroke x V_gmax x n (m^3/s)");
    TK_CHECK(h.leak_m > 0.0 && h.leak_p > 0.0, "the shipped data give both units a leakage");
    TK_CLOSE(dx[CD_HYD_PL], (o.q_load - o.hm_flow - h.leak_m * 18e6) * 4.0 * h.beta_m / h.v_m, 1e-12, 0,
             "HM chamber: (V_m / 4 beta_e) p_L' = Q_L - D w - C_m p_L");
    TK_CLOSE(dx[CD_HYD_PS], (o.q_pump - o.q_load - o.q_relief - h.leak_p * 20e6) * h.beta_p / h.v_t, 1e-12, 0,
             "pump line: (V_t / beta_p) p_s' = Q_p - Q_L - Q_relief - C_p p_s");
    TK_CHECK(dx[CD_HYD_EM] > 0.0 && dx[CD_HYD_EI] > 0.0, "EM above its rating: the HM swivels out, the integral grows");
    TK_CLOSE(dx[CD_HYD_EM], fmin(1.0 / h.t_stroke_m, (fmin(1.0, 0.6 + h.k_p * (2400.0 / 2184.0 - 1.0)) - 0.6) / h.t_servo), 1e-12, 0,
             "the servo follows the PI command e_i + k_p err (1/s)");
    cd_hydraulics_rhs(&h, x, 160.0, 2000.0, dx, &o);
    TK_CHECK(dx[CD_HYD_EM] < 0.0 && dx[CD_HYD_EI] < 0.0, "EM below its rating: the HM swivels back");
    x[CD_HYD_EI] = 0.0;
    cd_hydraulics_rhs(&h, x, 160.0, 2000.0, dx, &o);
    TK_CHECK(dx[CD_HYD_EI] == 0.0, "light load: the integral stays at 0 (no wind-up below the threshold)");
    cd_params_destroy(p);
}

/* Idle HM: the pump's cut-off holds 25 MPa with only the leakage's flow; under the shock the HM
 * runs at full displacement. */
static void test_pump_and_modes(void)
{
    const char *path = "data/hybrid/shock.ini";
    int ps = signal_of(path, 0, NULL, "pump_pressure"), ep = signal_of(path, 0, NULL, "pump_stroke"),
        mode = signal_of(path, 0, NULL, "working_mode"), hm = signal_of(path, 0, NULL, "hm_power"),
        emt = signal_of(path, 0, NULL, "em_torque"), pl = signal_of(path, 0, NULL, "hm_pressure");
    cd_probe pr[7] = {{ps, CD_STAT_MEAN, 1.0, 1.9, 0}, {ep, CD_STAT_MEAN, 1.0, 1.9, 0}, {mode, CD_STAT_MAX, 4.6, 5.0, 0},
                      {mode, CD_STAT_MIN, 2.01, 2.05, 0}, {hm, CD_STAT_MEAN, 4.6, 5.0, 0}, {emt, CD_STAT_MEAN, 4.6, 5.0, 0},
                      {pl, CD_STAT_MEAN, 1.0, 1.9, 0}};
    cd_hydraulics h;
    cd_params *p = cd_params_create();
    char err[512];
    cd_summary s;
    TK_CHECK(cd_params_load_file(p, "data/hybrid/machine.ini", err, sizeof err) == 0 &&
                 cd_hydraulics_load(&h, p, 2184.0, err, sizeof err) == 0, "%s", err);
    cd_params_destroy(p);
    if (!run_probed(path, 0, NULL, pr, 7, NULL, NULL, &s))
        return;
    printf("  before the shock: pump %.2f MPa at stroke %.4f; after: mode %g, HM %.1f kW, EM %.0f N m\n", pr[0].value / 1e6,
           pr[1].value, pr[2].value, pr[4].value / 1e3, pr[5].value);
    TK_CLOSE(pr[0].value, 25e6, 0.03, 0, "idle HM: the cut-off holds the circuit at 25 MPa (Pa)");
    TK_CLOSE(pr[1].value, (h.leak_p * pr[0].value + h.leak_m * pr[6].value) / (h.v_gmax * h.n_pump), 0.05, 0,
             "idle HM: the cut-off strokes the pump back to the leakage's flow");
    TK_CHECK(pr[3].value == 1.0, "just after the shock: normal mode, the HM follows the load");
    TK_CHECK(pr[2].value == 2.0, "80 kN m: heavy mode, the HM at full displacement");
    TK_CLOSE(pr[4].value, 318.3 * 1.0 * 160.0, 0.15, 0, "HM at full displacement near 25 MPa: ~50 kW (W)");
    TK_CHECK(pr[5].value > 2184.0, "heavy load: the EM carries the rest above its rating");
}

/* B4's working modes by steady head load: below the rated 60 kN m the EM alone (light), at it
 * the EM alone at its rated torque (the light/normal boundary, HM at D_min), above it the HM
 * holding the EM at its rating (normal), above the HM's reach (60 + 13.6 kN m) heavy. */
static void test_modes_by_load(void)
{
    static const struct { double load; int mode; const char *what; } cases[] = {
        {50e3, 0, "below rated: light, the EM alone"},
        {60e3, 0, "at rated: the light/normal boundary, HM at D_min, EM at its rated torque"},
        {66e3, 1, "above rated: normal, the HM follows the load, the EM at its rating"},
        {78e3, 2, "above the HM's reach: heavy, HM at D_max, the EM above its rating"},
    };
    const char *path = "data/hybrid/shock.ini";
    int mode = signal_of(path, 0, NULL, "working_mode"), disp = signal_of(path, 0, NULL, "hm_displacement"),
        emt = signal_of(path, 0, NULL, "em_torque"), hm = signal_of(path, 0, NULL, "hm_power");
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char a[64], b[64];
        const char *over[5] = {a, b, "run.duration_s=3", "mesh.model=mean", "run.metrics_from_s=0.5"};
        cd_probe pr[5] = {{mode, CD_STAT_MIN, 2.5, 3.0, 0}, {mode, CD_STAT_MAX, 2.5, 3.0, 0}, {disp, CD_STAT_MEAN, 2.5, 3.0, 0},
                          {emt, CD_STAT_MEAN, 2.5, 3.0, 0}, {hm, CD_STAT_MEAN, 2.5, 3.0, 0}};
        cd_summary s;
        snprintf(a, sizeof a, "load profile.initial_Nm=%g", cases[i].load);
        snprintf(b, sizeof b, "load profile.final_Nm=%g", cases[i].load);
        if (!run_probed(path, 5, over, pr, 5, NULL, NULL, &s))
            continue;
        printf("  %.0f kN m: mode %g..%g, displacement %.4f, EM %.1f N m, HM %.2f kW\n", cases[i].load / 1e3, pr[0].value,
               pr[1].value, pr[2].value, pr[3].value, pr[4].value / 1e3);
        TK_CHECK(pr[0].value == cases[i].mode && pr[1].value == cases[i].mode, "%.0f kN m, %s", cases[i].load / 1e3, cases[i].what);
        if (cases[i].mode == 0)
            TK_CHECK(pr[2].value < 1e-3 && fabs(pr[4].value) < 100.0, "%.0f kN m: HM at D_min, no HM power", cases[i].load / 1e3);
        if (cases[i].load == 60e3 || cases[i].mode == 1)
            TK_CHECK(fabs(pr[3].value / 2184.0 - 1.0) < 2e-3, "%.0f kN m: the EM at its rated torque (%.1f N m)", cases[i].load / 1e3,
                     pr[3].value);
        if (cases[i].mode == 0 && cases[i].load < 60e3)
            TK_CHECK(pr[3].value < 2184.0 * 0.95, "%.0f kN m: the EM below its rating", cases[i].load / 1e3);
        if (cases[i].mode == 2)
            TK_CHECK(pr[2].value > 0.999 && pr[3].value > 2184.0 * 1.02, "%.0f kN m: HM at D_max, the EM overloaded", cases[i].load / 1e3);
    }
}

/* B4's energy: the pump's hydraulic work = HM work + throttling + leakage + the oil's compression
 * energy gained, through [B]'s shock (the circuit pressurises from rest, idles, then drives) and
 * through the f = 8 cut (the HM following a fluctuating load in normal mode). */
static void test_hydraulic_energy(void)
{
    static const char *const shock[] = {"mesh.model=mean", "run.duration_s=3"};
    static const char *const cut[] = {"run.duration_s=3.5"};
    static const struct { const char *path; int n; const char *const *over; double end; } cases[] = {
        {"data/hybrid/shock.ini", 2, shock, 3.0}, {"data/hybrid/steady.ini", 1, cut, 3.5}};
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        int e = signal_of(cases[i].path, 0, NULL, "compression_energy");
        cd_probe pr[2] = {{e, CD_STAT_MEAN, 0.0, 0.0, 0}, {e, CD_STAT_MEAN, cases[i].end, cases[i].end, 0}};
        cd_summary s;
        double pump, hm, thr, leak, de;
        if (!run_probed(cases[i].path, cases[i].n, cases[i].over, pr, 2, NULL, NULL, &s))
            continue;
        pump = extra(&s, "energy_pump_J"), hm = extra(&s, "energy_hm_J"), thr = extra(&s, "energy_throttling_J"),
        leak = extra(&s, "energy_leakage_J"), de = pr[1].value - pr[0].value;
        printf("  %s: pump %.1f J = HM %.1f + throttling %.1f + leakage %.1f + compression %.1f J (off by %.2g)\n",
               cases[i].path, pump, hm, thr, leak, de, (hm + thr + leak + de - pump) / pump);
        TK_CHECK(hm > 0.0 && thr > 0.0 && leak > 0.0 && de > 0.0, "%s: every term of the balance is at work", cases[i].path);
        TK_CLOSE(hm + thr + leak + de, pump, 1e-4, 0, "hydraulic energy balance (J)");
    }
}

/* TARGETS.md machine B: the steady cuts at f = 7 and f = 8. */
static void test_targets(void)
{
    static const char *const f7[] = {"rock.f=7"};
    const char *path = "data/hybrid/steady.ini";
    int load = signal_of(path, 0, NULL, "head_load_torque"), hm = signal_of(path, 0, NULL, "hm_power"),
        em = signal_of(path, 0, NULL, "em_power"), total = signal_of(path, 0, NULL, "total_power");
    cd_probe p7[4] = {{load, CD_STAT_MIN, 2, 6, 0}, {load, CD_STAT_MAX, 2, 6, 0}, {hm, CD_STAT_MAX, 2, 6, 0}, {em, CD_STAT_AMPLITUDE, 2, 6, 0}};
    cd_probe p8[4] = {{load, CD_STAT_MIN, 2, 6, 0}, {load, CD_STAT_MAX, 2, 6, 0}, {total, CD_STAT_MAX, 2, 6, 0}, {hm, CD_STAT_AMPLITUDE, 2, 6, 0}};
    cd_summary s7, s8;
    if (!run_probed(path, 1, f7, p7, 4, NULL, NULL, &s7) || !run_probed(path, 0, NULL, p8, 4, NULL, NULL, &s8))
        return;
    printf("  f = 7: head load %.1f .. %.1f kN m, HM up to %.2f kW, EM power swing %.1f kW\n", p7[0].value / 1e3,
           p7[1].value / 1e3, p7[2].value / 1e3, p7[3].value / 1e3);
    printf("  f = 8: head load %.1f .. %.1f kN m, total power up to %.1f kW, HM swing %.1f kW\n", p8[0].value / 1e3,
           p8[1].value / 1e3, p8[2].value / 1e3, p8[3].value / 1e3);
    TK_CLOSE(p7[0].value, 59.2e3, 0.10, 0, "f = 7: head load low (N m)");
    TK_CLOSE(p7[1].value, 61.0e3, 0.10, 0, "f = 7: head load high (N m)");
    TK_CHECK(p7[2].value > 0.0 && p7[2].value < 5e3, "f = 7: the HM adds 0-5 kW above the rated load");
    TK_CLOSE(p8[0].value, 69.0e3, 0.10, 0, "f = 8: head load low (N m)");
    TK_CLOSE(p8[1].value, 71.2e3, 0.10, 0, "f = 8: head load high (N m)");
    TK_CLOSE(p8[2].value, 284e3, 0.20, 0, "f = 8: total cutting power at most (W)");
    TK_CHECK(p8[3].value > 5e3, "f = 8: the HM output follows the load");
}

/* The shock: hybrid against traditional (TARGETS.md, qualitative). */
static void test_shock(void)
{
    /* mean mesh stiffness isolates the shock's impact from the mesh-stiffness ripple (with the
     * time-varying law the ripple sets the peaks, and the two drives' peaks differ by < 0.5 %) */
    static const char *const hyb[] = {"mesh.model=mean"};
    static const char *const trad[] = {"mesh.model=mean", "drive.hm=off"};
    cd_summary h, t;
    if (!run_probed("data/hybrid/shock.ini", 1, hyb, NULL, 0, NULL, NULL, &h) ||
        !run_probed("data/hybrid/shock.ini", 2, trad, NULL, 0, NULL, NULL, &t))
        return;
    printf("  shock: EM peak torque %.0f (traditional %.0f) N m, min speed %.3f (%.3f) rad/s, stage 2 s-p peak %.0f (%.0f) N\n",
           extra(&h, "peak_em_torque_Nm"), extra(&t, "peak_em_torque_Nm"), extra(&h, "min_em_speed_rad_s"),
           extra(&t, "min_em_speed_rad_s"), extra(&h, "peak_mesh_force_stage2_sp_N"), extra(&t, "peak_mesh_force_stage2_sp_N"));
    TK_CHECK(extra(&h, "min_em_speed_rad_s") > extra(&t, "min_em_speed_rad_s"), "a smaller EM speed dip in the hybrid");
    TK_CHECK(extra(&h, "mean_em_torque_Nm") < extra(&t, "mean_em_torque_Nm"), "the hybrid lowers the EM torque");
    TK_CHECK(extra(&h, "peak_mesh_force_stage1_sp_N") < extra(&t, "peak_mesh_force_stage1_sp_N") &&
                 extra(&h, "peak_mesh_force_stage2_sp_N") < extra(&t, "peak_mesh_force_stage2_sp_N"),
             "the hybrid lowers the meshing-force impacts in both stages");
    TK_CHECK(extra(&t, "mean_hm_power_W") == 0.0, "the traditional drive has no HM power");
}

/* A prescribed load from a CSV time series, and the --set keys of a study. */
static void test_profiles_and_keys(void)
{
    const char *csv = "build_test_profile.csv";
    FILE *f = fopen(csv, "w");
    char file_key[128];
    const char *over[4];
    int load = signal_of("data/hybrid/shock.ini", 0, NULL, "head_load_torque");
    cd_probe pr[2] = {{load, CD_STAT_MEAN, 1.45, 1.55, 0}, {load, CD_STAT_MEAN, 2.9, 3.0, 0}};
    cd_summary s, soft, stiff;
    TK_CHECK(f != NULL, "profile file written");
    if (!f)
        return;
    fprintf(f, "# a ramp from 50 to 70 kN m between 1 and 2 s\nt_s,torque_Nm\n0,50000\n1,50000\n2,70000\n");
    fclose(f);
    snprintf(file_key, sizeof file_key, "load profile.file=%s", csv);
    over[0] = "load profile.kind=csv", over[1] = file_key, over[2] = "run.duration_s=3", over[3] = "mesh.model=mean";
    /* the step keys of shock.ini do not belong to a csv profile: the case drops them */
    {
        char err[1024];
        cd_case *c = cd_case_load("data/hybrid/shock.ini", 4, over, err, sizeof err);
        TK_CHECK(c == NULL && strstr(err, "initial_Nm"), "a csv profile with step keys left over is refused: %s", err);
        cd_case_destroy(c);
    }
    {
        /* a case file of its own: the hybrid machine and the csv profile */
        FILE *cf = fopen("build_test_profile_case.ini", "w");
        TK_CHECK(cf != NULL, "case written");
        if (!cf) {
            remove(csv);
            return;
        }
        fprintf(cf, "include = data/hybrid/machine.ini\n[load profile]\nkind = csv\nfile = %s\n[run]\nduration_s = 3\n"
                    "sample_interval_s = 5e-4\nmetrics_from_s = 0.5\n[mesh]\nmodel = mean\n", csv);
        fclose(cf);
    }
    if (run_probed("build_test_profile_case.ini", 0, NULL, pr, 2, NULL, NULL, &s)) {
        TK_CLOSE(pr[0].value, 60000.0, 2e-3, 0, "csv profile: linear between rows (N m at 1.5 s)");
        TK_CLOSE(pr[1].value, 70000.0, 1e-9, 0, "csv profile: held after the last row (N m)");
    }
    remove("build_test_profile_case.ini");
    remove(csv);
    {
        static const char *const k_soft[] = {"mesh.model=mean", "coupler1.k_Nm_per_rad=1e3", "coupler1.c_Nms_per_rad=1e2"};
        static const char *const k_stiff[] = {"mesh.model=mean", "coupler1.k_Nm_per_rad=1e6", "coupler1.c_Nms_per_rad=1e2"};
        if (run_probed("data/hybrid/shock.ini", 3, k_soft, NULL, 0, NULL, NULL, &soft) &&
            run_probed("data/hybrid/shock.ini", 3, k_stiff, NULL, 0, NULL, NULL, &stiff))
            TK_CHECK(fabs(extra(&soft, "peak_mesh_force_stage1_sp_N") - extra(&stiff, "peak_mesh_force_stage1_sp_N")) > 1.0,
                     "--set coupler1.k_Nm_per_rad reaches the EM coupler (Table 4 groups 3 and 6 differ)");
    }
}

static void test_bad_inputs(void)
{
    static const struct { const char *set, *expect; } bad[] = {
        {"drive.hm=maybe", "hm"},
        {"mesh.model=exact", "model"},
        {"planetary stage1.z_ring=60", "z_ring"},
        {"inertia C1.J_kg_m2=-1", "J"},
        {"electric motor.rated_torque_Nm=9000", "breakdown"},
        {"pump.relief_Pa=20e6", "relief_Pa"},
        {"planetary stage2.sp_eps=2.5", "sp_eps"},
        {"coupler1.k_Nm_per_rad=0", "k"},
        {"load profile.kind=ramp", "kind"},
        {"hydraulic motor.bulk_modulus_Pa=1e11", "plausible range"},
        {"hydraulic motor.leakage_m3_per_s_Pa=-1e-12", "leakage_m3_per_s_Pa"},
        {"displacement control.servo_time_constant_s=0.5", "servo_time_constant_s"},
        {"displacement control.proportional_gain=-1", "proportional_gain"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        char err[1024] = "";
        const char *over[1] = {bad[i].set};
        cd_case *c = cd_case_load("data/hybrid/shock.ini", 1, over, err, sizeof err);
        TK_CHECK(c == NULL && strstr(err, bad[i].expect) != NULL, "--set %s refused naming '%s': %s", bad[i].set, bad[i].expect, err);
        cd_case_destroy(c);
    }
    {
        static const char *const both[] = {"rock.rc_MPa=70"};
        char err[1024] = "";
        cd_case *c = cd_case_load("data/hybrid/steady.ini", 1, both, err, sizeof err);
        TK_CHECK(c == NULL && strstr(err, "not both"), "rock given as rc and f is refused: %s", err);
        cd_case_destroy(c);
    }
}

int main(void)
{
    test_tvms_law();
    test_bad_inputs();
    test_profiles_and_keys();
    test_hydraulic_relations();
    test_kinematics();
    test_power_balance();
    test_pump_and_modes();
    test_modes_by_load();
    test_hydraulic_energy();
    test_shock();
    test_targets();
    return tk_finish();
}

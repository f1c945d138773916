/* test_accuracy: the summary figures of machine A's cut against a converged reference (BDF at
 * rtol 1e-8, atols 1e-3 of the shipped ones, the same output grid), on a shortened case (1 s of
 * cutting after the 2.5 s start-up). Issue 20 item 2.
 *
 * The shipped method, esdirk (ARKStep's ESDIRK547L2SA2_7_4_5, core/solver_ark.c), meets 0.1 % on
 * every figure of the summary and on the head shafts' torque extremes (measured, December 2026:
 * 0.03 % at worst here, the head shafts 0.013 %; on the full cut every figure 0.05 %, the
 * head-shaft torque minimum 0.12 %).
 * delta_spring_J is the one figure held to a scale other than its own: it is the difference of the
 * spring energy at the window's two ends (1.5 J, against a mean of 99 J that swings to 470 J), so
 * its relative error is the state's at one instant magnified 65 times. It is held to 0.01 % of the
 * mean spring energy, and to 0.5 % of itself.
 *
 * method = bdf (CVODE, order 3), 0.62 times esdirk's instructions, is held to the bounds it meets,
 * so that a change that makes it worse fails here: the means, the energies and the efficiency
 * within 0.1 %, the motor's peaks within 0.2 %. Its error on the 30-35 Hz head-against-head mode
 * (damping ratio 0.002) is large: that mode hardly decays, so it keeps the amplitude and phase
 * error of every step, and the figures the mode carries, the heads' spring energy, the damping
 * losses and the head shafts' torques, add it up (on the full cut the spring energy 17 %, the
 * head-shaft torque minimum 20 %; 51 % on the 25-Hz cut). The reference is no esdirk run: BDF at
 * rtol 1e-8 with tight atols agrees with esdirk at rtol 1e-9 and hmax 2e-5 s within 2.4e-4 on every
 * figure (with the shipped atols it does not: the twists' atol, not rtol, sets its error).
 *
 * Machine B's shock with the time-varying mesh stiffness is held to 1 % (machine_b_shock). */
#include "testkit.h"
#include "cutdrive.h"

#include <math.h>
#include <string.h>

static const char *const shortened = "run.duration_s=3.5"; /* the shipped settings: esdirk */
static const char *const bdf[] = {"run.duration_s=3.5", "solver.method=bdf"};
static const char *const reference[] = {"run.duration_s=3.5", "solver.method=bdf", "solver.rtol=1e-8",
                                        "solver.atol_twist_rad=1e-11", "solver.atol_speed_rad_s=1e-8",
                                        "solver.atol_flux_Wb=1e-8"};
static const char *const head_shafts[] = {"torque_6G1", "torque_6G2"};

/* the figure's relative error, or -1 where the reference has none */
static double rel_error(const cd_summary *s, const cd_summary *ref, const char *key)
{
    double a, b;
    if (cd_summary_get(s, key, &a) != 0 || cd_summary_get(ref, key, &b) != 0 || !isfinite(b) || b == 0.0)
        return -1.0;
    return fabs(a - b) / fabs(b);
}

/* The worst relative error of the head shafts' torque extremes (minimum, maximum, their span)
 * against the reference's, each over the reference's span: the minimum crosses zero elsewhere. */
static double head_shaft_error(const cd_case *c, const cd_summary *s, const cd_summary *ref)
{
    double worst = 0.0;
    for (size_t i = 0; i < sizeof head_shafts / sizeof head_shafts[0]; i++) {
        int k = cd_case_find_signal(c, head_shafts[i]);
        double span, e;
        TK_CHECK(k >= 0, "machine A has a %s signal", head_shafts[i]);
        if (k < 0)
            return INFINITY;
        span = ref->signal_max[k] - ref->signal_min[k];
        e = fmax(fabs(s->signal_min[k] - ref->signal_min[k]) / fabs(ref->signal_min[k]),
                 fabs(s->signal_max[k] - ref->signal_max[k]) / fabs(ref->signal_max[k]));
        e = fmax(e, fabs((s->signal_max[k] - s->signal_min[k]) - span) / span);
        worst = fmax(worst, isfinite(e) ? e : INFINITY);
    }
    return worst;
}

/* Every figure of the shipped esdirk run es within 0.1 % of the reference (delta_spring_J: see the
 * header), and the head shafts' torque extremes. */
static void check_esdirk(const cd_case *e_case, const cd_summary *es, const cd_summary *ref)
{
    int spring = cd_case_find_signal(e_case, "spring_energy"), checked = 0;
    double spring_mean = spring >= 0 ? ref->signal_mean[spring] : NAN;
    char solver[256];
    cd_case_solver_description(e_case, solver, sizeof solver);
    TK_CHECK(es->steps > 0 && strncmp(solver, "esdirk ESDIRK547L2SA2_7_4_5,", 28) == 0,
             "the shipped cut runs esdirk on ARKStep's default table: %s", solver);
    for (int i = 0; i < cd_summary_n_figures(ref); i++) {
        double b, a;
        const char *key = cd_summary_figure(ref, i, &b);
        if (!isfinite(b) || b == 0.0)
            continue;
        TK_CHECK(cd_summary_get(es, key, &a) == 0 && isfinite(a), "esdirk has %s", key);
        if (strcmp(key, "delta_spring_J") == 0) {
            TK_CHECK(fabs(a - b) <= 1e-4 * spring_mean && fabs(a - b) <= 5e-3 * fabs(b),
                     "esdirk %s within 0.01 %% of the mean spring energy (%g J) and 0.5 %% of itself: %g J against %g J",
                     key, spring_mean, a, b);
        } else {
            TK_CHECK(fabs(a - b) <= 1e-3 * fabs(b), "esdirk %s within 0.1 %% of the reference: %.3g %%", key,
                     100.0 * fabs(a - b) / fabs(b));
        }
        checked++;
    }
    TK_CHECK(checked >= 35, "esdirk: %d figures compared", checked); /* 39 on machine A */
    TK_CHECK(spring >= 0 && fabs(es->signal_mean[spring] / spring_mean - 1.0) <= 1e-3,
             "esdirk mean spring energy within 0.1 %% of the reference: %g J against %g J",
             spring >= 0 ? es->signal_mean[spring] : NAN, spring_mean);
    double e = head_shaft_error(e_case, es, ref);
    TK_CHECK(e <= 1e-3, "esdirk head-shaft torque extremes within 0.1 %% of the reference: %.3g %%", 100.0 * e);
}

/* Machine B's shock with the time-varying mesh stiffness (issue 20 item 3: its shipped settings,
 * Adams at rtol 5e-5, hold every figure to 1 %), cut to 0.6 s after the shock. Measured: the
 * worst figure, the damping energy, 0.21 %; the meshing-force figures within 0.1 %. At rtol
 * 3e-4 the damping energy is 13 % off and the meshing-force amplitudes 4-6 %. */
static void machine_b_shock(void)
{
    static const char *const keys[] = {"mean_em_torque_Nm", "peak_em_torque_Nm", "min_em_speed_rad_s", "mean_hm_power_W",
                                       "peak_total_power_W", "peak_mesh_force_stage1_sp_N", "peak_mesh_force_stage1_rp_N",
                                       "peak_mesh_force_stage2_sp_N", "peak_mesh_force_stage2_rp_N",
                                       "amplitude_mesh_force_stage1_sp_N", "amplitude_mesh_force_stage1_rp_N",
                                       "amplitude_mesh_force_stage2_sp_N", "amplitude_mesh_force_stage2_rp_N",
                                       "mean_electrical_power_W", "efficiency", "energy_electrical_J", "energy_hm_J",
                                       "energy_pump_J", "energy_heads_J", "energy_damping_J"};
    static const char *const shortened_b[] = {"run.duration_s=2.6", "mesh.model=tvms"};
    static const char *const reference_b[] = {"run.duration_s=2.6", "mesh.model=tvms", "solver.rtol=1e-8",
                                              "solver.atol_twist_rad=1e-12", "solver.atol_speed_rad_s=1e-8",
                                              "solver.atol_pressure_Pa=1e-2"};
    cd_case *c = tk_load_case("data/hybrid/shock.ini", 2, shortened_b);
    cd_case *r = tk_load_case("data/hybrid/shock.ini", 6, reference_b);
    cd_summary s, ref;
    if (c && r && tk_run_case(c, NULL, &s) && tk_run_case(r, NULL, &ref))
        for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++) {
            double e = rel_error(&s, &ref, keys[i]);
            TK_CHECK(e >= 0.0 && e <= 1e-2, "machine B, time-varying stiffness: %s within 1 %% of the reference: %.3g %%",
                     keys[i], 100.0 * e);
        }
    cd_case_destroy(c);
    cd_case_destroy(r);
}

int main(void)
{
    static const char *const means[] = {"mean_motor_torque_Nm", "mean_rotor_speed_rad_s", "mean_head_speed_rad_s",
                                        "mean_rms_current_A", "mean_electrical_power_W", "mean_mechanical_power_W",
                                        "mean_head_load_torque_Nm", "efficiency", "specific_energy_kWh_m3",
                                        "mean_copper_losses_W", "mean_core_losses_W", "mean_friction_losses_W",
                                        "energy_electrical_J", "energy_copper_J", "energy_airgap_J", "energy_heads_J",
                                        "energy_core_J", "energy_friction_J", "startup_time_s"};
    static const char *const peaks[] = {"peak_motor_torque_Nm", "min_motor_torque_Nm", "amplitude_motor_torque_Nm",
                                        "amplitude_rotor_speed_rad_s", "peak_rms_current_A", "peak_phase_current_A",
                                        "peak_electrical_power_W", "peak_mechanical_power_W",
                                        "startup_peak_motor_torque_Nm", "startup_peak_phase_current_A"};
    cd_case *k = tk_load_case("data/r130/cutting.ini", 1, &shortened);
    cd_case *r = tk_load_case("data/r130/cutting.ini", 6, reference);
    cd_case *c = tk_load_case("data/r130/cutting.ini", 2, bdf);
    cd_summary s, ref, sk;
    if (!c || !r || !k || !tk_run_case(c, NULL, &s) || !tk_run_case(r, NULL, &ref) || !tk_run_case(k, NULL, &sk)) {
        cd_case_destroy(c), cd_case_destroy(r), cd_case_destroy(k);
        return tk_finish();
    }
    check_esdirk(k, &sk, &ref);
    /* method = bdf: what it meets (see the header) */
    for (size_t i = 0; i < sizeof means / sizeof means[0]; i++) {
        double e = rel_error(&s, &ref, means[i]);
        TK_CHECK(e >= 0.0 && e <= 1e-3, "bdf %s within 0.1 %% of the rtol-1e-8 reference: %.3g %%", means[i], 100.0 * e);
    }
    for (size_t i = 0; i < sizeof peaks / sizeof peaks[0]; i++) {
        double e = rel_error(&s, &ref, peaks[i]);
        TK_CHECK(e >= 0.0 && e <= 2e-3, "bdf %s within 0.2 %% of the reference: %.3g %%", peaks[i], 100.0 * e);
    }
    {
        /* the head-against-head mode's figures (see the header): measured 0.28 %, 5.4 % and 10.5 % */
        int spring = cd_case_find_signal(c, "spring_energy");
        double e = rel_error(&s, &ref, "energy_damping_J"), es;
        TK_CHECK(e >= 0.0 && e <= 5e-3, "bdf energy_damping_J within 0.5 %% of the reference: %.3g %%", 100.0 * e);
        TK_CHECK(spring >= 0, "machine A has a spring_energy signal");
        if (spring >= 0) {
            es = fabs(s.signal_mean[spring] / ref.signal_mean[spring] - 1.0);
            TK_CHECK(es <= 0.08, "bdf mean spring energy within 8 %% of the reference: %.3g %% (%g J against %g J)",
                     100.0 * es, s.signal_mean[spring], ref.signal_mean[spring]);
        }
        e = head_shaft_error(c, &s, &ref);
        TK_CHECK(e <= 0.15, "bdf head-shaft torque extremes within 15 %% of the reference: %.3g %%", 100.0 * e);
    }
    cd_case_destroy(c);
    cd_case_destroy(r);
    cd_case_destroy(k);
    machine_b_shock();
    return tk_finish();
}

/* cmd_bench: `cutdrive bench CASE.ini` — times a case on one thread with its own settings and
 * with alternatives, and measures the metric error against a tight-tolerance reference run.
 * Prints figures only; it never fails on a slow machine. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "text.h"
#include "bench_compare.h"
#include "cli.h"
#include "commands.h"
#include "cutdrive.h"

static const char *const metric_keys[] = {
    "mean_motor_torque_Nm", "peak_motor_torque_Nm", "amplitude_motor_torque_Nm", "mean_rotor_speed_rad_s",
    "amplitude_rotor_speed_rad_s", "mean_head_speed_rad_s", "mean_rms_current_A", "peak_rms_current_A",
    "peak_phase_current_A", "mean_electrical_power_W", "mean_mechanical_power_W", "efficiency",
    "specific_energy_kWh_m3", "startup_time_s",
    /* machine B */
    "mean_em_torque_Nm", "peak_em_torque_Nm", "min_em_speed_rad_s", "mean_hm_power_W", "peak_total_power_W",
    "peak_mesh_force_stage1_sp_N", "peak_mesh_force_stage2_sp_N", "amplitude_mesh_force_stage2_rp_N",
};
#define N_METRICS (sizeof metric_keys / sizeof metric_keys[0])

/* Best wall time of `repeat` runs of the case with the given overrides. */
static int time_case(const char *path, int n_over, const char *const *over, int repeat, cd_summary *best,
                     char *err, size_t errlen)
{
    cd_case *c = cd_case_load(path, n_over, over, err, errlen);
    if (!c)
        return -1;
    for (int r = 0; r < repeat; r++) {
        cd_summary s;
        if (cd_case_run(c, NULL, &s, err, errlen) != CD_OK) {
            cd_case_destroy(c);
            return -1;
        }
        if (r == 0 || s.wall_s < best->wall_s)
            *best = s;
    }
    cd_case_destroy(c);
    return 0;
}

static double worst_error(const cd_summary *s, const cd_summary *ref, const char **worst_key)
{
    double worst = 0.0;
    *worst_key = "-";
    for (size_t i = 0; i < N_METRICS; i++) {
        double a, b, e;
        if (cd_summary_get(s, metric_keys[i], &a) != 0 || cd_summary_get(ref, metric_keys[i], &b) != 0 ||
            !isfinite(a) || !isfinite(b) || b == 0.0)
            continue;
        e = fabs(a - b) / fabs(b);
        if (e > worst) {
            worst = e;
            *worst_key = metric_keys[i];
        }
    }
    return worst;
}

static void report(const char *label, const cd_summary *s, const cd_summary *ref, double base_wall)
{
    const char *key;
    double e = worst_error(s, ref, &key);
    printf("  %-34s %8.1f ms %6.2fx %9.2f %6.2f %7ld %7ld %6ld   %.3f %% (%s)\n", label, 1e3 * s->wall_s,
           s->wall_s / base_wall, 1e3 * s->wall_s / s->t_end_s, 1e6 * s->wall_s / (double)s->steps, s->steps,
           s->rhs_evals, s->lin_setups, 100.0 * e, key);
}

/* The switching inverter: its cost per simulated second and its ratio to the averaged model
 * (same case, same run of this program), per output filter, and how far its cycle means are
 * from the averaged model's. */
static void bench_switching(const char *path, int repeat, const cd_summary *averaged)
{
    /* on BDF, as the shipped switching cases (data/r130/cutting_svpwm.ini): the carrier's edges
     * end the steps, which keeps its error small at half esdirk's time */
    static const struct { const char *label; const char *over[3]; int n; } variants[] = {
        {"svpwm, first-order filter (default)", {"inverter.mode=svpwm", "solver.method=bdf"}, 2},
        {"svpwm, no output filter", {"inverter.mode=svpwm", "output filter.kind=none", "solver.method=bdf"}, 3},
        {"svpwm, LC filter", {"inverter.mode=svpwm", "output filter.kind=lc", "solver.method=bdf"}, 3},
    };
    static const char *const agree_keys[] = {"mean_motor_torque_Nm", "mean_rms_current_A", "mean_electrical_power_W"};
    char err[1024];
    double sim_s = averaged->t_end_s;
    printf("switching inverter (%s, %.2f s simulated; best of %d runs, one thread)\n", path, sim_s, repeat);
    printf("  %-36s %9s %12s %9s %8s   %s\n", "variant", "wall", "per sim. s", "vs avg.", "steps",
           "cycle means vs averaged: torque, RMS current, el. power");
    printf("  %-36s %7.1f ms %9.2f ms %8.2fx %8ld\n", "averaged (default settings)", 1e3 * averaged->wall_s,
           1e3 * averaged->wall_s / sim_s, 1.0, averaged->steps);
    for (size_t v = 0; v < sizeof variants / sizeof variants[0]; v++) {
        cd_summary s;
        if (time_case(path, variants[v].n, variants[v].over, repeat, &s, err, sizeof err) != 0) {
            printf("  %-36s failed: %s\n", variants[v].label, err);
            continue;
        }
        printf("  %-36s %7.0f ms %9.1f ms %8.1fx %8ld  ", variants[v].label, 1e3 * s.wall_s, 1e3 * s.wall_s / sim_s,
               s.wall_s / averaged->wall_s, s.steps);
        for (size_t k = 0; k < sizeof agree_keys / sizeof agree_keys[0]; k++) {
            double a, b;
            cd_summary_get(&s, agree_keys[k], &a);
            cd_summary_get(averaged, agree_keys[k], &b);
            printf(" %+6.2f %%", 100.0 * (a - b) / b);
        }
        printf("\n");
        if (v == 0)
            printf("  %-36s %7.2f s (target: at most 5 s on one core)\n", "  -> 5 s of cutting would take", 5.0 * s.wall_s / sim_s);
    }
}

int cd_cmd_bench(int argc, char **argv)
{
    const char *path = NULL, *word, *baseline = NULL, *baseline_dir = NULL, *out = NULL;
    int baseline_only = 0;
    int repeat = 5, o;
    cd_cli_parser p;
    char err[1024];
    cd_summary base, ref, alt;
    static const char *const reference_a[] = {"solver.rtol=1e-8", "solver.atol_twist_rad=1e-11", "solver.atol_speed_rad_s=1e-8",
                                              "solver.atol_flux_Wb=1e-8", "solver.steps_per_ramp=8",
                                              "run.sample_interval_s=1e-4"};
    static const char *const reference_b[] = {"solver.rtol=1e-8", "solver.atol_twist_rad=1e-12", "solver.atol_speed_rad_s=1e-8",
                                              "solver.atol_pressure_Pa=1e-2"};
    const char *const *reference;
    int n_reference, hybrid;
    static const struct { const char *label; const char *over[3]; int n; } variants[] = {
        {"BDF, SUNDIALS' own dense LU (-O0 lib)", {"solver.method=bdf", "solver.linear_solver=sundials_dense"}, 2},
        {"difference-quotient Jacobian", {"solver.jacobian=difference"}, 1},
        {"BDF, max order 2", {"solver.method=bdf", "solver.max_order=2"}, 2},
        {"BDF, max order 3", {"solver.method=bdf", "solver.max_order=3"}, 2},
        {"BDF, max order 5", {"solver.method=bdf", "solver.max_order=5"}, 2},
        {"ESDIRK order 5 (ARKStep)", {"solver.method=esdirk"}, 1},
        {"rtol 1e-4", {"solver.rtol=1e-4"}, 1},
        {"rtol 1e-6", {"solver.rtol=1e-6"}, 1},
        /* fewer Newton-matrix set-ups (issue 20): 10 % fewer instructions on machine A's cut under
         * BDF, but never its default: the 25 Hz cut stalls with it, the speed-loop step takes 4x
         * the steps */
        {"BDF, 250-step set-ups, Newton 0.05",
         {"solver.method=bdf", "solver.setup_every_steps=250", "solver.newton_tolerance=0.05"},
         3},
    };
    cd_cli_begin(&p, "bench", argc, argv);
    while ((o = cd_cli_next(&p, &word)) != CD_CLI_END) {
        if (o == CD_CLI_STOP)
            return p.status;
        if (o == CD_CLI_WORD) {
            if (path) {
                fprintf(stderr, "cutdrive bench: unexpected argument '%s'\n", word);
                return 2;
            }
            path = word;
            continue;
        }
        switch ((cd_bench_option)o) {
        case CD_OPT_BENCH_REPEAT:
            if (cd_text_int(word, 1, 1000, &repeat) != 0) {
                fprintf(stderr, "cutdrive bench: --repeat needs 1..1000\n");
                return 2;
            }
            break;
        case CD_OPT_BENCH_BASELINE:
            baseline = word;
            break;
        case CD_OPT_BENCH_BASELINE_DIR:
            baseline_dir = word;
            break;
        case CD_OPT_BENCH_BASELINE_ONLY:
            baseline_only = 1;
            break;
        case CD_OPT_BENCH_OUT:
            out = word;
            break;
        }
    }
    if ((out || baseline_dir || baseline_only) && !baseline) {
        fprintf(stderr, "cutdrive bench: --out, --baseline-dir and --baseline-only need --baseline\n");
        return 2;
    }
    if (!path) {
        fprintf(stderr, "cutdrive bench: no case file given\n");
        return 2;
    }
    {
        cd_case *probe = cd_case_load(path, 0, NULL, err, sizeof err);
        char drive[256] = "";
        if (!probe) {
            fprintf(stderr, "cutdrive bench: %s\n", err);
            return 2;
        }
        cd_print_case_notes("bench", probe);
        cd_case_drive_description(probe, drive, sizeof drive);
        hybrid = strncmp(drive, "machine B", 9) == 0;
        cd_case_destroy(probe);
    }
    reference = hybrid ? reference_b : reference_a;
    n_reference = hybrid ? (int)(sizeof reference_b / sizeof reference_b[0]) : (int)(sizeof reference_a / sizeof reference_a[0]);
    if (time_case(path, 0, NULL, repeat, &base, err, sizeof err) != 0 ||
        (!baseline_only && time_case(path, n_reference, reference, 1, &ref, err, sizeof err) != 0)) {
        fprintf(stderr, "cutdrive bench: %s\n", err);
        return 2;
    }
    if (baseline_only) {
        ref = base; /* no reference run: the error column says 0 */
        printf("bench %s (best of %d runs, one thread; the case's own settings beside the baseline only)\n", path, repeat);
    } else
        printf("bench %s (best of %d runs, one thread; reference: rtol 1e-8, 1e-4 s grid, %.0f ms, %ld steps)\n", path,
               repeat, 1e3 * ref.wall_s, ref.steps);
    printf("  %-34s %11s %7s %9s %6s %7s %7s %6s   %s\n", "variant", "wall", "ratio", "ms/sim-s", "us/stp", "steps",
           "RHS", "LS-set", "worst A5 metric error vs reference");
    report("default settings", &base, &ref, base.wall_s);
    if (baseline) {
        /* the two builds' runs alternate, so that a load that drifts on a shared machine meets both alike */
        cd_bench_run now, old, one;
        int failed = 0;
        for (int r = 0; r < repeat && !failed; r++) {
            cd_summary s1;
            if (time_case(path, 0, NULL, 1, &s1, err, sizeof err) != 0) {
                fprintf(stderr, "cutdrive bench: %s\n", err);
                return 2;
            }
            cd_bench_from_summary(&s1, metric_keys, N_METRICS, &one);
            if (r == 0 || one.wall_s < now.wall_s)
                now = one;
            failed = cd_bench_baseline(baseline, baseline_dir, path, 1, metric_keys, N_METRICS, &one, err, sizeof err) != 0;
            if (!failed && (r == 0 || one.wall_s < old.wall_s))
                old = one;
        }
        if (failed)
            printf("  %s\n", err); /* figures only: a baseline that does not run is a line saying so */
        else if (cd_bench_compare_report(path, baseline, &now, &old, metric_keys, N_METRICS, repeat, out, err, sizeof err) != 0) {
            fprintf(stderr, "cutdrive bench: %s\n", err);
            return 2;
        }
        if (baseline_only)
            return 0;
    }
    for (size_t v = 0; v < sizeof variants / sizeof variants[0]; v++) {
        if (time_case(path, variants[v].n, variants[v].over, repeat, &alt, err, sizeof err) != 0) {
            printf("  %-34s failed: %s\n", variants[v].label, err);
            continue;
        }
        report(variants[v].label, &alt, &ref, base.wall_s);
    }
    if (hybrid) {
        static const struct { const char *label; const char *over[1]; } b_variants[] = {
            {"mean mesh stiffness", {"mesh.model=mean"}},
            {"traditional drive (no HM)", {"drive.hm=off"}},
        };
        for (size_t v = 0; v < sizeof b_variants / sizeof b_variants[0]; v++) {
            if (time_case(path, 1, b_variants[v].over, repeat, &alt, err, sizeof err) != 0) {
                printf("  %-34s failed: %s\n", b_variants[v].label, err);
                continue;
            }
            report(b_variants[v].label, &alt, &ref, base.wall_s);
        }
        printf("  %-34s %8.2f s per 5 s simulated (target: at most 1 s on one core)\n", "-> default settings",
               5.0 * base.wall_s / base.t_end_s);
        return 0;
    }
    bench_switching(path, repeat < 3 ? repeat : 3, &base);
    return 0;
}

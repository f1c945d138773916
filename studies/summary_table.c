/* summary_table: text table of a run and the published-versus-simulated comparison. */
#include "summary_table.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "params.h"

static void row(FILE *f, const char *label, double v, const char *unit, double scale, const char *fmt)
{
    if (isfinite(v)) {
        fprintf(f, "  %-34s ", label);
        fprintf(f, fmt, v * scale);
        fprintf(f, " %s\n", unit);
    } else {
        fprintf(f, "  %-34s %10s %s\n", label, "n/a", unit);
    }
}

void cd_print_summary_table(FILE *f, const cd_case *c, const cd_summary *s)
{
    char solver[256], drive[256];
    cd_case_solver_description(c, solver, sizeof solver);
    cd_case_drive_description(c, drive, sizeof drive);
    fprintf(f, "cutdrive %s — run %s (t = 0 .. %.3f s, metrics from %.3f s)\n", cd_version(),
            cd_status_str((cd_status)s->status), s->t_end_s, s->metrics_from_s);
    fprintf(f, "  drive: %s\n", drive);
    if (s->status != CD_OK)
        fprintf(f, "  reason: %s\n", s->message);
    row(f, "mean motor shaft torque", s->mean_motor_torque_Nm, "N m", 1, "%10.1f");
    row(f, "peak motor shaft torque", s->peak_motor_torque_Nm, "N m", 1, "%10.1f");
    row(f, "min motor shaft torque", s->min_motor_torque_Nm, "N m", 1, "%10.1f");
    row(f, "torque amplitude (max - min)", s->amplitude_motor_torque_Nm, "N m", 1, "%10.1f");
    row(f, "mean rotor speed", s->mean_rotor_speed_rad_s, "rad/s", 1, "%10.2f");
    row(f, "rotor speed amplitude", s->amplitude_rotor_speed_rad_s, "rad/s", 1, "%10.2f");
    row(f, "mean head speed", s->mean_head_speed_rad_s, "rad/s", 1, "%10.3f");
    row(f, "mean RMS phase current", s->mean_rms_current_A, "A", 1, "%10.1f");
    row(f, "peak RMS phase current", s->peak_rms_current_A, "A", 1, "%10.1f");
    row(f, "peak phase current", s->peak_phase_current_A, "A", 1, "%10.1f");
    row(f, "mean electrical power", s->mean_electrical_power_W, "kW", 1e-3, "%10.2f");
    row(f, "peak electrical power", s->peak_electrical_power_W, "kW", 1e-3, "%10.1f");
    row(f, "mean mechanical power", s->mean_mechanical_power_W, "kW", 1e-3, "%10.2f");
    row(f, "peak mechanical power", s->peak_mechanical_power_W, "kW", 1e-3, "%10.1f");
    row(f, "mean inverter frequency", s->mean_inverter_frequency_Hz, "Hz", 1, "%10.2f");
    row(f, "motor efficiency", s->efficiency, "%", 100, "%10.2f");
    row(f, "specific energy of cutting", s->specific_energy_kWh_m3, "kWh/m3", 1, "%10.2f");
    row(f, "output", s->output_m3_h, "m3/h", 1, "%10.2f");
    row(f, "start-up time (set speed reached)", s->startup_time_s, "s", 1, "%10.3f");
    row(f, "start-up peak motor torque", s->startup_peak_motor_torque_Nm, "N m", 1, "%10.1f");
    row(f, "start-up peak phase current", s->startup_peak_phase_current_A, "A", 1, "%10.1f");
    fprintf(f, "  solver: %s\n", solver);
    fprintf(f, "  steps %ld, RHS evaluations %ld, linear-solver setups %ld, Jacobians %ld, "
               "error-test failures %ld, samples %ld, wall %.1f ms (solver %.1f ms)\n",
            s->steps, s->rhs_evals, s->lin_setups, s->jac_evals, s->err_test_fails, s->samples,
            1e3 * s->wall_s, 1e3 * s->solver_wall_s);
}

typedef struct target {
    char name[64], metric[64], description[160];
    double published, tol_rel, tol_abs;
    int at_least; /* the published figure is a lower bound ("above 2000 N m") */
    int probe; /* index into probes, or -1 for a summary metric */
} target;

struct cd_targets {
    target *t;
    int n;
    cd_probe *probes;
    int n_probes;
};

void cd_targets_free(cd_targets *t)
{
    if (!t)
        return;
    free(t->t);
    free(t->probes);
    free(t);
}

cd_probe *cd_targets_probes(cd_targets *t, int *n)
{
    *n = t->n_probes;
    return t->probes;
}

static int load_target(cd_params *p, const char *sec, const cd_case *c, target *tg, cd_probe *probes,
                       int *n_probes, char *err, size_t errlen)
{
    static const char *const stats[] = {"mean", "max", "min", "amplitude", "absmax", NULL};
    const char *metric = NULL, *signal = NULL, *desc = "";
    int stat = 0;
    snprintf(tg->name, sizeof tg->name, "%s", sec + strlen("target "));
    tg->tol_rel = 0.0;
    tg->tol_abs = 0.0;
    tg->at_least = 0;
    if (cd_params_get_double_req(p, sec, "published", CD_PARAM_ANY, &tg->published, err, errlen) != 0 ||
        cd_params_get_double(p, sec, "tolerance", CD_PARAM_NONNEGATIVE, &tg->tol_rel, err, errlen) < 0 ||
        cd_params_get_double(p, sec, "tolerance_abs", CD_PARAM_NONNEGATIVE, &tg->tol_abs, err, errlen) < 0 ||
        cd_params_get_string(p, sec, "description", &desc, err, errlen) < 0 ||
        cd_params_get_int(p, sec, "at_least", 0, 1, &tg->at_least, err, errlen) < 0)
        return -1;
    snprintf(tg->description, sizeof tg->description, "%s", desc);
    if (tg->tol_rel == 0.0 && tg->tol_abs == 0.0) {
        cd_params_error(p, sec, NULL, err, errlen, "a target needs 'tolerance' (relative) or 'tolerance_abs'");
        return -1;
    }
    if (cd_params_get_string(p, sec, "metric", &metric, err, errlen) < 0 ||
        cd_params_get_string(p, sec, "signal", &signal, err, errlen) < 0)
        return -1;
    if ((metric != NULL) == (signal != NULL)) {
        cd_params_error(p, sec, NULL, err, errlen, "give exactly one of 'metric' (a summary key) or 'signal'");
        return -1;
    }
    if (metric) {
        if (!cd_case_has_summary_key(c, metric)) {
            cd_params_error(p, sec, "metric", err, errlen, "'%s' is not a summary key", metric);
            return -1;
        }
        snprintf(tg->metric, sizeof tg->metric, "%s", metric);
        tg->probe = -1;
        return 0;
    }
    {
        cd_probe *pr = &probes[*n_probes];
        pr->signal = strcmp(signal, "rms_current") == 0 ? -1 : cd_case_find_signal(c, signal);
        if (pr->signal < 0 && strcmp(signal, "rms_current") != 0) {
            cd_params_error(p, sec, "signal", err, errlen, "'%s' is not a signal of this case", signal);
            return -1;
        }
        if (cd_params_get_choice(p, sec, "stat", stats, &stat, err, errlen) != 0 ||
            cd_params_get_double_req(p, sec, "from_s", CD_PARAM_NONNEGATIVE, &pr->t0, err, errlen) != 0 ||
            cd_params_get_double_req(p, sec, "to_s", CD_PARAM_NONNEGATIVE, &pr->t1, err, errlen) != 0) {
            if (!err[0])
                cd_params_error(p, sec, "stat", err, errlen, "missing 'stat'");
            return -1;
        }
        if (pr->t1 <= pr->t0) {
            cd_params_error(p, sec, "to_s", err, errlen, "the window must end after it starts");
            return -1;
        }
        pr->stat = (cd_stat)stat;
        snprintf(tg->metric, sizeof tg->metric, "%s %s %g-%gs", stats[stat], signal, pr->t0, pr->t1);
        tg->probe = (*n_probes)++;
    }
    return 0;
}

#define MAX_TARGETS 64

cd_targets *cd_targets_load(const char *path, const cd_case *c, char *err, size_t errlen)
{
    cd_params *p = cd_params_create();
    cd_targets *t = calloc(1, sizeof *t);
    const char *secs[MAX_TARGETS];
    size_t n;
    if (!p || !t) {
        snprintf(err, errlen, "out of memory");
        goto fail;
    }
    if (cd_params_load_file(p, path, err, errlen) != 0)
        goto fail;
    n = cd_params_sections_with_prefix(p, "target ", secs, MAX_TARGETS);
    if (n == 0) {
        snprintf(err, errlen, "%s: no [target NAME] sections", path);
        goto fail;
    }
    t->t = calloc(n, sizeof *t->t);
    t->probes = calloc(n, sizeof *t->probes);
    if (!t->t || !t->probes) {
        snprintf(err, errlen, "out of memory");
        goto fail;
    }
    for (size_t i = 0; i < n; i++)
        if (load_target(p, secs[i], c, &t->t[i], t->probes, &t->n_probes, err, errlen) != 0)
            goto fail;
    t->n = (int)n;
    if (cd_params_check_unused(p, err, errlen) != 0)
        goto fail;
    cd_params_destroy(p);
    return t;
fail:
    cd_params_destroy(p);
    cd_targets_free(t);
    return NULL;
}

int cd_targets_print(FILE *f, const cd_targets *t, const cd_summary *s)
{
    int outside = 0;
    fprintf(f, "\npublished versus simulated\n");
    fprintf(f, "  %-24s %-36s %11s %11s %8s %8s  %s\n", "target", "measured as", "published", "simulated",
            "diff %", "tol %", "verdict");
    for (int i = 0; i < t->n; i++) {
        const target *tg = &t->t[i];
        double sim = NAN, diff, tol;
        int ok;
        if (tg->probe >= 0)
            sim = t->probes[tg->probe].value;
        else
            cd_summary_get(s, tg->metric, &sim);
        diff = sim - tg->published;
        tol = tg->tol_abs + tg->tol_rel * fabs(tg->published);
        ok = isfinite(sim) && (tg->at_least ? diff >= -tol : fabs(diff) <= tol);
        outside += !ok;
        fprintf(f, "  %-24s %-36s %11.4g %11.4g %8.1f %8.1f  %s\n", tg->name, tg->metric, tg->published, sim,
                tg->published != 0.0 ? 100.0 * diff / fabs(tg->published) : NAN,
                tg->published != 0.0 ? 100.0 * tol / fabs(tg->published) : NAN, ok ? "within" : "OUTSIDE");
    }
    return outside;
}

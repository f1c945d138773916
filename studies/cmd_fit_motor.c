/* cmd_fit_motor: `cutdrive fit-motor` — double-cage circuit parameters from catalogue data
 * (MODELS.md O4, the circuit of A2; the fit is optim/motor_fit.c). Its usage, options and exit
 * statuses are its row of the command table (cli_commands.c, cli_options.h).
 *
 * One motor: section [motor catalogue] of MOTOR.ini (SI catalogue data, every key documented in
 * data/r130/motor_catalogue.ini) and optional [fit]. Prints the targets, the circuit's values and
 * residuals, the parameters and the INI block that A2's loader reads; --out writes that block,
 * --json the same as JSON, --curves the torque-speed and current-speed characteristic.
 * Batch: a per-unit table in the format of iec_test_set.csv (columns FL_Slip, FL_Eff, FL_PF,
 * "T_b / T_n", "T_LR / T_n", "I_LR / I_n"; others ignored), fitted in parallel; one output row
 * per input motor in input order, then the quality report.
 */
#include <errno.h>
#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "text.h"
#include "atomic_file.h"
#include "cli.h"
#include "commands.h"
#include "csv.h"
#include "cutdrive.h"
#include "motor_circuit.h"
#include "motor_fit.h"
#include "params.h"

#define TWO_PI 6.283185307179586476925286766559
#define SECTION "motor catalogue"
#define CURVE_POINTS 1001

/* Catalogue data of one motor in SI, as read from MOTOR.ini. */
typedef struct si_catalogue {
    int pole_pairs;
    double power_W, freq_Hz, u_rms_V, slip, speed_rad_s, torque_Nm;
    double eff, pf, tb_ratio, tlr_ratio, ilr_ratio;
    double current_A;   /* catalogue rated current, 0 = not given */
    double i_base_A;    /* Pn / (3 U eff pf) */
    /* losses where they are (MODELS.md A2): shares of the total rated losses, and the laws'
     * shapes; stray_share is stated only (the stray-load loss stays in Rs) */
    double core_share, friction_share, stray_share, hysteresis_share, windage_share;
} si_catalogue;

/* A2's defaults for a motor of this size: iron 15-25 %, friction and windage 5-15 %, stray
 * 10-15 % (IEC 60034-2-1) of the total losses; hysteresis 0.6-0.8 of the iron loss at 50 Hz. */
#define DEFAULT_CORE_SHARE 0.20
#define DEFAULT_FRICTION_SHARE 0.10
#define DEFAULT_STRAY_SHARE 0.12
#define DEFAULT_HYSTERESIS_SHARE 0.7
#define DEFAULT_WINDAGE_SHARE 0.5

/* --no-timings: the outputs leave out every wall time, so that a rerun writes the same bytes
 * (the committed report); set once from the command line before anything is written. */
static int report_timings = 1;

/* ---- reading MOTOR.ini ------------------------------------------------------------------- */

/* Exactly one of the keys may be present; *which gets its index, *v its value. */
static int one_of(cd_params *p, const char *const *keys, int n, unsigned flags, int *which,
                  double *v, char *err, size_t errlen)
{
    int k, found = -1;
    for (k = 0; k < n; k++) {
        double x;
        int rc = cd_params_get_double(p, SECTION, keys[k], flags, &x, err, errlen);
        if (rc < 0)
            return -1;
        if (rc == 0) {
            if (found >= 0) {
                cd_params_error(p, SECTION, keys[k], err, errlen,
                                "give only one of '%s' and '%s'", keys[found], keys[k]);
                return -1;
            }
            found = k;
            *v = x;
        }
    }
    if (found < 0) {
        size_t used = (size_t)snprintf(err, errlen, "%s: section [%s]: give one of",
                                       cd_params_where(p, SECTION, NULL), SECTION);
        for (k = 0; k < n && used < errlen; k++)
            used += (size_t)snprintf(err + used, errlen - used, " '%s'", keys[k]);
        return -1;
    }
    *which = found;
    return 0;
}

static int load_catalogue(const char *path, si_catalogue *c, cd_motor_fit_options *opt,
                          char *err, size_t errlen)
{
    static const char *const speed_keys[] = {"rated_speed_rad_s", "rated_speed_rpm", "rated_slip",
                                             "rated_torque_Nm"};
    static const char *const volt_keys[] = {"rated_phase_voltage_peak_V", "rated_line_voltage_V"};
    cd_params *p = cd_params_create();
    double v, w_sync, tol_pct;
    int which, rc = -1;

    memset(c, 0, sizeof *c);
    if (!p) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    if (cd_params_load_file(p, path, err, errlen) != 0)
        goto done;
    if (!cd_params_has_section(p, SECTION)) {
        snprintf(err, errlen, "%s: no section [%s]", path, SECTION);
        goto done;
    }
    if (cd_params_get_int(p, SECTION, "pole_pairs", 1, 64, &c->pole_pairs, err, errlen) != 0) {
        if (cd_params_where(p, SECTION, "pole_pairs")[0] == '?') /* absent, not malformed */
            snprintf(err, errlen, "%s: section [%s]: key 'pole_pairs' missing",
                     cd_params_where(p, SECTION, NULL), SECTION);
        goto done;
    }
    if (cd_params_get_double_req(p, SECTION, "rated_power_W", CD_PARAM_POSITIVE, &c->power_W, err, errlen) ||
        cd_params_get_double_req(p, SECTION, "rated_frequency_Hz", CD_PARAM_POSITIVE, &c->freq_Hz, err, errlen) ||
        cd_params_get_double_req(p, SECTION, "efficiency", CD_PARAM_POSITIVE, &c->eff, err, errlen) ||
        cd_params_get_double_req(p, SECTION, "power_factor", CD_PARAM_POSITIVE, &c->pf, err, errlen) ||
        cd_params_get_double_req(p, SECTION, "breakdown_torque_ratio", CD_PARAM_POSITIVE, &c->tb_ratio, err, errlen) ||
        cd_params_get_double_req(p, SECTION, "locked_rotor_torque_ratio", CD_PARAM_POSITIVE, &c->tlr_ratio, err, errlen) ||
        cd_params_get_double_req(p, SECTION, "locked_rotor_current_ratio", CD_PARAM_POSITIVE, &c->ilr_ratio, err, errlen))
        goto done;
    if (cd_params_get_double(p, SECTION, "rated_current_A", CD_PARAM_POSITIVE, &c->current_A, err, errlen) < 0)
        goto done;
    if (one_of(p, volt_keys, 2, CD_PARAM_POSITIVE, &which, &v, err, errlen) != 0)
        goto done;
    c->u_rms_V = which == 0 ? v / sqrt(2.0) : v / sqrt(3.0);
    if (one_of(p, speed_keys, 4, CD_PARAM_POSITIVE, &which, &v, err, errlen) != 0)
        goto done;
    w_sync = TWO_PI * c->freq_Hz / c->pole_pairs;
    switch (which) {
    case 0:
        c->speed_rad_s = v;
        break;
    case 1:
        c->speed_rad_s = v * TWO_PI / 60.0;
        break;
    case 2:
        c->speed_rad_s = w_sync * (1.0 - v);
        break;
    default:
        c->speed_rad_s = c->power_W / v;
        break;
    }
    c->slip = 1.0 - c->speed_rad_s / w_sync;
    if (!(c->slip > 0.0 && c->slip < 1.0)) {
        cd_params_error(p, SECTION, speed_keys[which], err, errlen,
                        "gives rated speed %.6g rad/s, slip %.6g: must be below the synchronous "
                        "speed %.6g rad/s and above 0", c->speed_rad_s, c->slip, w_sync);
        goto done;
    }
    c->torque_Nm = c->power_W / c->speed_rad_s;
    if (c->eff >= 1.0 || c->pf > 1.0) {
        const char *key = c->eff >= 1.0 ? "efficiency" : "power_factor";
        cd_params_error(p, SECTION, key, err, errlen, "must be below 1 (a fraction, not %%)");
        goto done;
    }
    c->i_base_A = c->power_W / (3.0 * c->u_rms_V * c->eff * c->pf);

    cd_motor_fit_options_default(opt);
    c->core_share = DEFAULT_CORE_SHARE;
    c->friction_share = DEFAULT_FRICTION_SHARE;
    c->stray_share = DEFAULT_STRAY_SHARE;
    c->hysteresis_share = DEFAULT_HYSTERESIS_SHARE;
    c->windage_share = DEFAULT_WINDAGE_SHARE;
    if (cd_params_has_section(p, "fit")) {
        if (cd_params_get_double(p, "fit", "core_loss_share", CD_PARAM_UNIT_INTERVAL, &c->core_share, err, errlen) < 0 ||
            cd_params_get_double(p, "fit", "friction_share", CD_PARAM_UNIT_INTERVAL, &c->friction_share, err, errlen) < 0 ||
            cd_params_get_double(p, "fit", "stray_load_share", CD_PARAM_UNIT_INTERVAL, &c->stray_share, err, errlen) < 0 ||
            cd_params_get_double(p, "fit", "core_hysteresis_share", CD_PARAM_UNIT_INTERVAL, &c->hysteresis_share, err, errlen) < 0 ||
            cd_params_get_double(p, "fit", "windage_share", CD_PARAM_UNIT_INTERVAL, &c->windage_share, err, errlen) < 0)
            goto done;
        if (c->core_share + c->friction_share + c->stray_share >= 1.0) {
            cd_params_error(p, "fit", "core_loss_share", err, errlen,
                            "core_loss_share + friction_share + stray_load_share = %g: the shares of the rated "
                            "losses must leave some for the stator and rotor copper (sum below 1)",
                            c->core_share + c->friction_share + c->stray_share);
            goto done;
        }
        /* a saturation given, the seven parameters fitted around it (motor_fit.h) */
        if (cd_params_get_double(p, "fit", "ls_sat_share", CD_PARAM_UNIT_INTERVAL, &opt->fixed_ls_share, err, errlen) < 0 ||
            cd_params_get_double(p, "fit", "ls_sat_knee_ratio", CD_PARAM_POSITIVE, &opt->fixed_ls_knee, err, errlen) < 0 ||
            cd_params_get_double(p, "fit", "lw2_sat_share", CD_PARAM_UNIT_INTERVAL, &opt->fixed_lw2_share, err, errlen) < 0 ||
            cd_params_get_double(p, "fit", "lw2_sat_knee_ratio", CD_PARAM_POSITIVE, &opt->fixed_lw2_knee, err, errlen) < 0)
            goto done;
        if ((opt->fixed_ls_share > 0.0 && !(opt->fixed_ls_knee > 1.0)) || opt->fixed_ls_share >= 1.0) {
            cd_params_error(p, "fit", "ls_sat_knee_ratio", err, errlen, "with ls_sat_share in (0, 1) the knee must be "
                            "given and above the rated current (ratio > 1)");
            goto done;
        }
        if ((opt->fixed_lw2_share > 0.0 && !(opt->fixed_lw2_knee > 0.0)) || opt->fixed_lw2_share >= 1.0) {
            cd_params_error(p, "fit", "lw2_sat_knee_ratio", err, errlen, "with lw2_sat_share in (0, 1) the knee must be given");
            goto done;
        }
        {
            /* Xm given in H, the fit's per unit: reactance at f_rated over Z_b */
            double m_h = 0.0;
            if (cd_params_get_double(p, "fit", "m_H", CD_PARAM_POSITIVE, &m_h, err, errlen) < 0)
                goto done;
            opt->fixed_xm = m_h * TWO_PI * c->freq_Hz / (c->u_rms_V / c->i_base_A);
        }
        rc = cd_params_get_double(p, "fit", "max_sat_share", CD_PARAM_POSITIVE, &opt->max_sat_share, err, errlen);
        if (rc < 0)
            goto done;
        if (rc == 0 && !(opt->max_sat_share >= CD_MOTOR_FIT_MIN_SAT_SHARE && opt->max_sat_share <= CD_MOTOR_FIT_MAX_SAT_SHARE)) {
            cd_params_error(p, "fit", "max_sat_share", err, errlen, "%g is outside [%g, %g]", opt->max_sat_share,
                            CD_MOTOR_FIT_MIN_SAT_SHARE, CD_MOTOR_FIT_MAX_SAT_SHARE);
            rc = -1;
            goto done;
        }
        rc = cd_params_get_double(p, "fit", "tolerance_pct", CD_PARAM_POSITIVE, &tol_pct, err, errlen);
        if (rc < 0)
            goto done;
        if (rc == 0)
            opt->tolerance = tol_pct / 100.0;
        rc = -1;
    }
    opt->core_loss_share = c->core_share;
    opt->friction_share = c->friction_share;
    if (cd_params_check_unused(p, err, errlen) != 0)
        goto done;
    rc = 0;
done:
    cd_params_destroy(p);
    return rc;
}

static void to_pu(const si_catalogue *c, cd_motor_catalogue *pu)
{
    pu->slip = c->slip;
    pu->eff = c->eff;
    pu->pf = c->pf;
    pu->tb_ratio = c->tb_ratio;
    pu->tlr_ratio = c->tlr_ratio;
    pu->ilr_ratio = c->ilr_ratio;
    pu->in_ratio = c->current_A > 0.0 ? c->current_A / c->i_base_A : 0.0;
}

/* ---- reporting one motor ----------------------------------------------------------------- */

/* SI value and unit of target t from a per-unit value. */
static double target_si(const si_catalogue *c, int t, double pu, const char **unit)
{
    const double s_base = 3.0 * c->u_rms_V * c->i_base_A;
    const double t_base = s_base * c->pole_pairs / (TWO_PI * c->freq_Hz);
    switch (t) {
    case CD_MOTOR_FIT_PN:
        *unit = "W";
        return pu * s_base;
    case CD_MOTOR_FIT_TB:
    case CD_MOTOR_FIT_TLR:
        *unit = "N m";
        return pu * t_base;
    case CD_MOTOR_FIT_ILR:
    case CD_MOTOR_FIT_IN:
        *unit = "A";
        return pu * c->i_base_A;
    default:
        *unit = "";
        return pu;
    }
}

static void residual_line(const cd_motor_fit_result *r, char *buf, size_t len)
{
    size_t used = 0;
    int t;
    buf[0] = '\0';
    for (t = 0; t < CD_MOTOR_FIT_N_TARGETS && used < len; t++) {
        if (!(r->active & (1u << t)))
            continue;
        used += (size_t)snprintf(buf + used, len - used, "%s%s %+.2e %%", used ? ", " : "",
                                 cd_motor_fit_target_name(t), 100.0 * r->resid[t]);
    }
}

static void print_report(FILE *f, const char *path, const si_catalogue *c,
                         const cd_motor_fit_result *r, const cd_motor_circuit *mc)
{
    int t;
    fprintf(f, "cutdrive %s fit-motor %s\n", cd_version(), path);
    fprintf(f, "status: %s (%d iterations, %d starting circuits", cd_motor_fit_status_str(r->status), r->iterations,
            r->starts);
    if (report_timings)
        fprintf(f, ", %.3f s", r->seconds);
    fprintf(f, ")\n");
    if (r->message[0])
        fprintf(f, "  %s\n", r->message);
    fprintf(f, "per-unit base: U %.6g V RMS phase, I %.6g A, Z %.6g ohm, f %.6g Hz\n", c->u_rms_V,
            c->i_base_A, c->u_rms_V / c->i_base_A, c->freq_Hz);
    fprintf(f, "\n%-26s %-4s %14s %14s %-4s %12s\n", "target", "", "catalogue", "circuit", "unit",
            "residual %");
    for (t = 0; t < CD_MOTOR_FIT_N_TARGETS; t++) {
        const char *unit;
        double cat, val;
        if (!(r->active & (1u << t)))
            continue;
        cat = target_si(c, t, r->target[t], &unit);
        val = target_si(c, t, r->value[t], &unit);
        fprintf(f, "%-26s %-4s %14.6g %14.6g %-4s %+12.3e%s\n", cd_motor_fit_target_desc(t),
                cd_motor_fit_target_name(t), cat, val, unit, 100.0 * r->resid[t],
                (r->conflict & (1u << t)) ? "  <- conflict" : "");
    }
    fprintf(f, "breakdown slip %.5g (%.5g rad/s)\n", r->breakdown_slip,
            TWO_PI * c->freq_Hz * (1.0 - r->breakdown_slip) / c->pole_pairs);
    fprintf(f, "\n%-6s %14s %14s %-4s\n", "param", "per unit", "SI", "unit");
    fprintf(f, "%-6s %14.6g %14.6g %s\n", "rs", r->rs, mc->rs, "ohm");
    fprintf(f, "%-6s %14.6g %14.6g %s\n", "ls", r->xs, mc->ls, "H");
    fprintf(f, "%-6s %14.6g %14.6g %s\n", "m", r->xm, mc->m, "H");
    fprintf(f, "%-6s %14.6g %14.6g %s\n", "rw1", r->rw1, mc->rw1, "ohm");
    fprintf(f, "%-6s %14.6g %14.6g %s\n", "lw1", r->xw1, mc->lw1, "H");
    fprintf(f, "%-6s %14.6g %14.6g %s\n", "rw2", r->rw2, mc->rw2, "ohm");
    fprintf(f, "%-6s %14.6g %14.6g %s\n", "lw2", r->xw2, mc->lw2, "H");
    fprintf(f, "%-6s %14.6g %14.6g %s  (core-loss conductance at the terminals, iron)\n", "gc", r->gc,
            mc->gc, "S");
    fprintf(f, "model: %s", cd_motor_fit_model_str(r->model));
    if (r->model == CD_MOTOR_FIT_SATURABLE)
        fprintf(f, " (%s): Ls share %.4g above %.4g pu = %.5g A, Lw2 share "
                   "%.4g above %.4g pu = %.5g A (motor_saturation.h)",
                r->sat_given ? "the saturation given in [fit]" : "the linear circuit cannot meet the catalogue",
                r->ls_sat_share, r->ls_sat_knee, mc->sat.ls_knee_A,
                r->lw2_sat_share, r->lw2_sat_knee, mc->sat.lw2_knee_A);
    fprintf(f, "\n");
}

/* Where the fitted motor's rated losses sit (MODELS.md A2), as comment lines. */
static void write_loss_notes(FILE *f, const si_catalogue *c, const cd_motor_circuit *mc)
{
    cd_motor_point pt;
    double loss;
    cd_motor_circuit_eval(mc, c->u_rms_V, c->freq_Hz, c->slip, &pt);
    loss = pt.p_in - pt.p_mech;
    fprintf(f, "; losses where they are (MODELS.md A2), at the rated point of this circuit: %.6g W in all\n", loss);
    fprintf(f, ";   stator copper %.5g W (%.1f %%), of which stray-load loss (in Rs, shares %.2f) %.5g W\n",
            pt.p_cu_stator, 100.0 * pt.p_cu_stator / loss, c->stray_share, c->stray_share * loss);
    fprintf(f, ";   rotor copper %.5g W (%.1f %%); iron %.5g W (%.1f %%, core_loss_share %.2f);\n",
            pt.p_cu_rotor, 100.0 * pt.p_cu_rotor / loss, pt.p_core, 100.0 * pt.p_core / loss, c->core_share);
    fprintf(f, ";   friction and windage %.5g W (%.1f %%, friction_share %.2f)\n", pt.p_friction,
            100.0 * pt.p_friction / loss, c->friction_share);
    fprintf(f, ";   shaft output %.6g W, efficiency %.6g (catalogue %.6g W, %.6g)\n", pt.p_mech, pt.efficiency,
            c->power_W, c->eff);
}

/* The INI block of A2's loader ([motor] and [motor rating]). */
static void write_ini(FILE *f, const char *path, const si_catalogue *c,
                      const cd_motor_fit_result *r, const cd_motor_circuit *mc)
{
    char res[512];
    residual_line(r, res, sizeof res);
    fprintf(f, "; generated by: cutdrive fit-motor %s  (residuals: %s)\n", path, res);
    fprintf(f, "; cutdrive %s, status %s, %d iterations, %d starting circuits; MODELS.md A2/O4.\n",
            cd_version(), cd_motor_fit_status_str(r->status), r->iterations, r->starts);
    fprintf(f, "; cage 1 = inner cage (low resistance, high leakage), cage 2 = outer cage.\n");
    fprintf(f, "; per-unit base: U %.6g V RMS phase, I %.6g A, Z %.6g ohm.\n", c->u_rms_V,
            c->i_base_A, c->u_rms_V / c->i_base_A);
    write_loss_notes(f, c, mc);
    fprintf(f, "[motor]\n");
    fprintf(f, "pole_pairs = %d\n", mc->pole_pairs);
    fprintf(f, "rs_ohm = %.9g    ; ohm, stator resistance\n", mc->rs);
    fprintf(f, "ls_H = %.9g    ; H, stator leakage inductance\n", mc->ls);
    fprintf(f, "m_H = %.9g    ; H, mutual inductance\n", mc->m);
    fprintf(f, "rw1_ohm = %.9g    ; ohm, cage 1 resistance\n", mc->rw1);
    fprintf(f, "lw1_H = %.9g    ; H, cage 1 leakage inductance\n", mc->lw1);
    fprintf(f, "rw2_ohm = %.9g    ; ohm, cage 2 resistance\n", mc->rw2);
    fprintf(f, "lw2_H = %.9g    ; H, cage 2 leakage inductance\n", mc->lw2);
    fprintf(f, "gc_S = %.9g    ; S per phase, core-loss conductance at the terminals at %g Hz (iron)\n", mc->gc,
            c->freq_Hz);
    fprintf(f, "core_hysteresis_share = %.6g    ; hysteresis part of the iron loss at %g Hz\n",
            mc->core_hysteresis_share, c->freq_Hz);
    fprintf(f, "friction_torque_Nm = %.9g    ; N m, friction and windage at the rated speed\n",
            mc->friction_torque_Nm);
    fprintf(f, "windage_share = %.6g    ; part of it growing with speed squared (windage)\n", mc->windage_share);
    if (r->model == CD_MOTOR_FIT_SATURABLE) {
        fprintf(f, "; saturable leakages (motor_saturation.h): %s\n",
                r->sat_given ? "given in [fit], the seven parameters fitted around them"
                             : "the linear double cage cannot meet this catalogue");
        fprintf(f, "ls_sat_share = %.9g    ; saturable share of the stator leakage\n", mc->sat.ls_share);
        fprintf(f, "ls_sat_knee_A = %.9g    ; A RMS, stator current where it starts (%.4g x rated)\n", mc->sat.ls_knee_A,
                r->ls_sat_knee);
        fprintf(f, "lw2_sat_share = %.9g    ; saturable share of the outer cage's leakage\n", mc->sat.lw2_share);
        fprintf(f, "lw2_sat_knee_A = %.9g    ; A RMS, outer-cage current where it starts (%.4g x rated)\n",
                mc->sat.lw2_knee_A, r->lw2_sat_knee);
    }
    fprintf(f, "\n[motor rating]\n");
    fprintf(f, "rated_power_W = %.9g\n", c->power_W);
    fprintf(f, "rated_torque_Nm = %.9g    ; N m\n", c->torque_Nm);
    fprintf(f, "rated_speed_rad_s = %.9g    ; rad/s (slip %.6g)\n", c->speed_rad_s, c->slip);
    fprintf(f, "rated_current_A = %.9g    ; A RMS%s\n", c->current_A > 0.0 ? c->current_A : c->i_base_A,
            c->current_A > 0.0 ? "" : " (Pn / (3 U eff pf))");
    fprintf(f, "rated_phase_voltage_peak_V = %.9g    ; V\n", c->u_rms_V * sqrt(2.0));
    fprintf(f, "rated_frequency_Hz = %.9g\n", c->freq_Hz);
    fprintf(f, "breakdown_torque_Nm = %.9g    ; N m (catalogue; circuit %.9g)\n",
            c->tb_ratio * c->torque_Nm,
            r->value[CD_MOTOR_FIT_TB] * 3.0 * c->u_rms_V * c->i_base_A * c->pole_pairs /
                (TWO_PI * c->freq_Hz));
}

/* JSON numbers cannot be inf or nan. */
static void json_number(FILE *f, double v)
{
    if (isfinite(v))
        fprintf(f, "%.12g", v);
    else
        fprintf(f, "null");
}

static void write_json(FILE *f, const char *path, const si_catalogue *c,
                       const cd_motor_fit_result *r, const cd_motor_circuit *mc)
{
    const char *names[8] = {"rs_ohm", "ls_H", "m_H", "rw1_ohm", "lw1_H", "rw2_ohm", "lw2_H", "gc_S"};
    const char *pu_names[8] = {"rs", "ls", "m", "rw1", "lw1", "rw2", "lw2", "gc"};
    const double si[8] = {mc->rs, mc->ls, mc->m, mc->rw1, mc->lw1, mc->rw2, mc->lw2, mc->gc};
    const double pu[8] = {r->rs, r->xs, r->xm, r->rw1, r->xw1, r->rw2, r->xw2, r->gc};
    char program[64];
    int k, first = 1;
    /* every string through cd_json_write_string, the program's own names too: one way */
    snprintf(program, sizeof program, "cutdrive %s", cd_version());
    fprintf(f, "{\n  \"program\": ");
    cd_json_write_string(f, program);
    fprintf(f, ",\n  \"command\": \"fit-motor\",\n  \"input\": ");
    cd_json_write_string(f, path);
    fprintf(f, ",\n  \"status\": ");
    cd_json_write_string(f, cd_motor_fit_status_str(r->status));
    fprintf(f, ",\n  \"iterations\": %d,\n  \"starts\": %d,\n  \"seconds\": ", r->iterations, r->starts);
    json_number(f, report_timings ? r->seconds : NAN);
    fprintf(f, ",\n  \"message\": ");
    cd_json_write_string(f, r->message);
    fprintf(f, ",\n  \"model\": ");
    cd_json_write_string(f, cd_motor_fit_model_str(r->model));
    fprintf(f, ",\n  \"saturation\": {\"ls_sat_share\": ");
    json_number(f, mc->sat.ls_share);
    fprintf(f, ", \"ls_sat_knee_A\": ");
    json_number(f, mc->sat.ls_knee_A);
    fprintf(f, ", \"lw2_sat_share\": ");
    json_number(f, mc->sat.lw2_share);
    fprintf(f, ", \"lw2_sat_knee_A\": ");
    json_number(f, mc->sat.lw2_knee_A);
    fprintf(f, "}");
    fprintf(f, ",\n  \"pole_pairs\": %d,\n  \"parameters\": {", mc->pole_pairs);
    for (k = 0; k < 8; k++) {
        fputs(k ? ", " : "", f);
        cd_json_write_string(f, names[k]);
        fputs(": ", f);
        json_number(f, si[k]);
    }
    fprintf(f, "},\n  \"parameters_pu\": {");
    for (k = 0; k < 8; k++) {
        fputs(k ? ", " : "", f);
        cd_json_write_string(f, pu_names[k]);
        fputs(": ", f);
        json_number(f, pu[k]);
    }
    fprintf(f, "},\n  \"base\": {\"u_rms_V\": ");
    json_number(f, c->u_rms_V);
    fprintf(f, ", \"i_A\": ");
    json_number(f, c->i_base_A);
    fprintf(f, ", \"z_ohm\": ");
    json_number(f, c->u_rms_V / c->i_base_A);
    fprintf(f, ", \"f_Hz\": ");
    json_number(f, c->freq_Hz);
    fprintf(f, "},\n");
    fprintf(f, "  \"breakdown_slip\": ");
    json_number(f, r->breakdown_slip);
    fprintf(f, ",\n  \"worst_resid_pct\": ");
    json_number(f, 100.0 * r->worst);
    fprintf(f, ",\n  \"targets\": {\n");
    for (k = 0; k < CD_MOTOR_FIT_N_TARGETS; k++) {
        const char *unit;
        double cat, val;
        if (!(r->active & (1u << k)))
            continue;
        cat = target_si(c, k, r->target[k], &unit);
        val = target_si(c, k, r->value[k], &unit);
        fputs(first ? "    " : ",\n    ", f);
        cd_json_write_string(f, cd_motor_fit_target_name(k));
        fputs(": {\"catalogue\": ", f);
        json_number(f, cat);
        fprintf(f, ", \"circuit\": ");
        json_number(f, val);
        fprintf(f, ", \"unit\": ");
        cd_json_write_string(f, unit);
        fprintf(f, ", \"resid_pct\": ");
        json_number(f, 100.0 * r->resid[k]);
        fprintf(f, ", \"conflict\": %s}", (r->conflict & (1u << k)) ? "true" : "false");
        first = 0;
    }
    fprintf(f, "\n  }\n}\n");
}

static void write_curves(FILE *f, const char *path, const si_catalogue *c,
                         const cd_motor_circuit *mc)
{
    int k;
    fprintf(f, "# torque-speed and current-speed characteristic of the circuit fitted by\n"
               "# cutdrive %s fit-motor %s, at rated phase voltage %.6g V RMS and %.6g Hz\n",
            cd_version(), path, c->u_rms_V, c->freq_Hz);
    fprintf(f, "speed_rad_s,speed_rpm,slip,torque_Nm,current_A,power_factor,efficiency\n");
    for (k = 0; k < CURVE_POINTS; k++) {
        double s = 1.0 - (double)k / (CURVE_POINTS - 1);
        cd_motor_point pt;
        cd_motor_circuit_eval(mc, c->u_rms_V, c->freq_Hz, s, &pt);
        fprintf(f, "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", pt.speed, pt.speed * 60.0 / TWO_PI, s,
                pt.torque, pt.i_terminal, pt.power_factor, pt.efficiency);
    }
}

typedef void (*writer_fn)(FILE *, const char *, const si_catalogue *, const cd_motor_fit_result *,
                          const cd_motor_circuit *);

/* Writes atomically through core/atomic_file ("-" is stdout). */
static int write_file(const char *out, writer_fn fn, const char *path, const si_catalogue *c,
                      const cd_motor_fit_result *r, const cd_motor_circuit *mc)
{
    cd_atomic_file af;
    char err[512];
    if (cd_atomic_open(&af, out, err, sizeof err) != 0) {
        fprintf(stderr, "cutdrive fit-motor: %s\n", err);
        return -1;
    }
    fn(af.f, path, c, r, mc);
    if (cd_atomic_commit(&af, err, sizeof err) != 0) {
        fprintf(stderr, "cutdrive fit-motor: %s\n", err);
        return -1;
    }
    return 0;
}

static void curves_writer(FILE *f, const char *path, const si_catalogue *c,
                          const cd_motor_fit_result *r, const cd_motor_circuit *mc)
{
    (void)r;
    write_curves(f, path, c, mc);
}

static int fit_one(const char *path, const char *out_ini, const char *out_json,
                   const char *out_curves, double tol_cli, double max_share_cli, int quiet)
{
    si_catalogue c;
    cd_motor_catalogue pu;
    cd_motor_fit_options opt;
    cd_motor_fit_result r;
    cd_motor_circuit mc;
    cd_motor_fit_ws *ws;
    char err[1024];
    int rc;

    if (load_catalogue(path, &c, &opt, err, sizeof err) != 0) {
        fprintf(stderr, "cutdrive fit-motor: %s\n", err);
        return 2;
    }
    if (tol_cli > 0.0)
        opt.tolerance = tol_cli;
    if (max_share_cli > 0.0)
        opt.max_sat_share = max_share_cli;
    to_pu(&c, &pu);
    ws = cd_motor_fit_ws_create();
    if (!ws) {
        fprintf(stderr, "cutdrive fit-motor: out of memory\n");
        return 1;
    }
    cd_motor_fit(&pu, &opt, ws, &r);
    cd_motor_fit_ws_destroy(ws);
    if (r.status == CD_MOTOR_FIT_BAD_INPUT) {
        fprintf(stderr, "cutdrive fit-motor: %s: %s\n", path, r.message);
        return 2;
    }
    cd_motor_fit_to_si(&r, c.u_rms_V, c.i_base_A, c.freq_Hz, c.pole_pairs, &mc);
    mc.core_hysteresis_share = c.hysteresis_share;
    mc.friction_ref_speed_rad_s = c.speed_rad_s;
    mc.windage_share = c.windage_share;
    rc = r.status > 0 ? 0 : 1;
    if (!quiet) {
        print_report(stdout, path, &c, &r, &mc);
        printf("\n");
        if (rc == 0)
            write_ini(stdout, path, &c, &r, &mc);
        else
            printf("no INI block: the circuit above is the best fit, not a motor to simulate\n");
    }
    if (rc != 0) {
        fprintf(stderr, "cutdrive fit-motor: %s: %s: %s\n", path, cd_motor_fit_status_str(r.status),
                r.message);
        /* never write a circuit that misses its data where a data file would pick it up */
        if (out_ini)
            fprintf(stderr, "cutdrive fit-motor: %s not written\n", out_ini);
        out_ini = NULL;
        out_curves = NULL;
    }
    if (out_ini && write_file(out_ini, write_ini, path, &c, &r, &mc) != 0)
        rc = 1;
    if (out_json && write_file(out_json, write_json, path, &c, &r, &mc) != 0)
        rc = 1;
    if (out_curves && write_file(out_curves, curves_writer, path, &c, &r, &mc) != 0)
        rc = 1;
    return rc;
}

/* ---- batch ------------------------------------------------------------------------------- */

static int read_table(const char *path, cd_motor_catalogue **cats, size_t *n, char *err,
                      size_t errlen)
{
    static const char *const cols[6] = {"FL_Slip", "FL_Eff", "FL_PF", "T_b / T_n", "T_LR / T_n",
                                        "I_LR / I_n"};
    cd_csv t;
    int idx[6], k;
    size_t i;
    if (cd_csv_read(path, &t, err, errlen) != 0)
        return -1;
    for (k = 0; k < 6; k++) {
        idx[k] = cd_csv_require_column(&t, cols[k], err, errlen);
        if (idx[k] < 0) {
            cd_csv_free(&t);
            return -1;
        }
    }
    *cats = calloc(t.n_rows ? t.n_rows : 1, sizeof **cats);
    if (!*cats) {
        snprintf(err, errlen, "out of memory");
        cd_csv_free(&t);
        return -1;
    }
    for (i = 0; i < t.n_rows; i++) {
        cd_motor_catalogue *c = &(*cats)[i];
        c->slip = cd_csv_at(&t, i, (size_t)idx[0]);
        c->eff = cd_csv_at(&t, i, (size_t)idx[1]);
        c->pf = cd_csv_at(&t, i, (size_t)idx[2]);
        c->tb_ratio = cd_csv_at(&t, i, (size_t)idx[3]);
        c->tlr_ratio = cd_csv_at(&t, i, (size_t)idx[4]);
        c->ilr_ratio = cd_csv_at(&t, i, (size_t)idx[5]);
        c->in_ratio = 0.0;
    }
    *n = t.n_rows;
    cd_csv_free(&t);
    return 0;
}

/* ",v" in fmt, or "," alone where there is no number (not fitted, not finite). */
static void csv_number(FILE *f, const char *fmt, double v, int present)
{
    fputc(',', f);
    if (present && isfinite(v))
        fprintf(f, fmt, v);
}

static int write_table(FILE *f, const char *path, const cd_motor_fit_options *opt, int threads,
                       const cd_motor_fit_result *res, size_t n)
{
    size_t i;
    int t;
    fprintf(f, "# cutdrive %s fit-motor --csv %s; tolerance %.3g %%, core_loss_share %s%.3g, "
               "%d threads%s",
            cd_version(), path, 100.0 * opt->tolerance, opt->core_loss_share < 0 ? "fitted, prior " : "",
            opt->core_loss_share < 0 ? CD_MOTOR_FIT_CORE_PRIOR : opt->core_loss_share, threads,
            opt->saturation ? "" : ", linear circuit only");
    if (opt->saturation && opt->max_sat_share != CD_MOTOR_FIT_MAX_SAT_SHARE)
        fprintf(f, ", saturable shares at most %g", opt->max_sat_share); /* the default's header is unchanged */
    fputc('\n', f);
    fprintf(f, "# per unit of U_rated (phase) and I_rated = Pn / (3 U eff pf); reactances at f_rated\n"
               "# status: 1 ok, -1 bad-input, -2 inconsistent, -3 cages-not-distinct; model: 0 linear, 1 saturable "
               "(the leakage saturation columns, motor_saturation.h: shares and knees 0 for 0);"
               " time_s: wall time of the motor's fit (blank with --no-timings)\n"
               "# certificate (why a motor does not fit, motor_fit.h): 0 none (fits), 1 linear-no-family, 2 linear-tb-floor, "
               "3 minimax, 4 losses; cert_bound_pct: tb floor - 1 (2) or the min-max's worst residual (3); lin_floor_pct: "
               "the linear tb floor - 1 of a failure (the worst residual of the linear floor circuit, a bound any min-max "
               "must reach; -1: no linear family); every figure 0 where it does not apply, -1 for a min-max without a "
               "distinct-cage end point; "
               "refine_worst_pct / minimax_worst_pct: the worst residual before / from the multi-start min-max (failures); "
               "active_bounds: bits 1 ls_share at cap, 2 ls_knee at rated current, 4 lw2_share at cap, 8 lw2_knee at floor, "
               "16 Rw2/Rw1 and 32 Xw1/Xw2 at 1.1; ls_lr_ratio, lw2_lr_ratio: leakage at the locked-rotor current over "
               "unsaturated; implausible: 1 when one is below %.2g (motor_fit.h)\n", CD_MOTOR_FIT_LR_LEAKAGE_MIN);
    fprintf(f, "motor,rs_pu,ls_pu,m_pu,rw1_pu,lw1_pu,rw2_pu,lw2_pu,gc_pu");
    for (t = 0; t < CD_MOTOR_FIT_IN; t++)
        fprintf(f, ",resid_%s_pct", cd_motor_fit_target_name(t));
    fprintf(f, ",worst_pct,iterations,status,model,ls_sat_share,ls_sat_knee_pu,lw2_sat_share,lw2_sat_knee_pu,"
               "certificate,cert_bound_pct,lin_floor_pct,refine_worst_pct,minimax_worst_pct,active_bounds,ls_lr_ratio,lw2_lr_ratio,"
               "implausible,starts,time_s\n");
    for (i = 0; i < n; i++) {
        const cd_motor_fit_result *r = &res[i];
        /* a motor refused as bad input has no circuit and no residuals: blank cells, never the
         * zeros of a perfect fit */
        int fitted = r->status != CD_MOTOR_FIT_BAD_INPUT;
        const double pu[8] = {r->rs, r->xs, r->xm, r->rw1, r->xw1, r->rw2, r->xw2, r->gc};
        fprintf(f, "%zu", i + 1);
        for (t = 0; t < 8; t++)
            csv_number(f, "%.9g", pu[t], fitted);
        for (t = 0; t < CD_MOTOR_FIT_IN; t++)
            csv_number(f, "%.6e", 100.0 * r->resid[t], fitted);
        csv_number(f, "%.6e", 100.0 * r->worst, fitted);
        fprintf(f, ",%d,%d,%d", r->iterations, r->status, r->model);
        {
            const double sat[4] = {r->ls_sat_share, r->ls_sat_knee, r->lw2_sat_share, r->lw2_sat_knee};
            /* a linear circuit: shares 0 (no saturation), knees 0 */
            for (t = 0; t < 4; t++)
                csv_number(f, "%.9g", r->model == CD_MOTOR_FIT_SATURABLE ? sat[t] : 0.0, fitted);
        }
        fprintf(f, ",%d", r->certificate);
        /* 0 where a figure does not apply (the table reader takes numbers only) */
        csv_number(f, "%.6e", 100.0 * r->cert_bound, fitted);
        csv_number(f, "%.6e", r->status != CD_MOTOR_FIT_INCONSISTENT ? 0.0 : isfinite(r->tb_floor) ? 100.0 * (r->tb_floor - 1.0) : -1.0,
                   fitted);
        csv_number(f, "%.6e", 100.0 * r->refine_worst, fitted);
        csv_number(f, "%.6e", isfinite(r->minimax_worst) ? 100.0 * r->minimax_worst : -1.0, fitted);
        fprintf(f, ",%u", r->active_bounds);
        csv_number(f, "%.6g", r->ls_lr_ratio, fitted);
        csv_number(f, "%.6g", r->lw2_lr_ratio, fitted);
        fprintf(f, ",%d,%d,", r->implausible, r->starts);
        if (report_timings)
            fprintf(f, "%.6f", r->seconds);
        fputc('\n', f);
    }
    return ferror(f) ? -1 : 0;
}

/* Which targets the best fits of the failed motors miss, and in which direction: the
 * signature of why they fail. */
static void print_misses(FILE *f, const cd_motor_fit_result *res, size_t n, double tol)
{
    size_t count[CD_MOTOR_FIT_N_TARGETS][2] = {{0}}, best, i;
    int t, s, k, bt = 0, bs = 0;
    for (i = 0; i < n; i++) {
        if (res[i].status != CD_MOTOR_FIT_INCONSISTENT)
            continue;
        for (t = 0; t < CD_MOTOR_FIT_N_TARGETS; t++)
            if ((res[i].active & (1u << t)) && fabs(res[i].resid[t]) > tol)
                count[t][res[i].resid[t] > 0.0]++;
    }
    fprintf(f, "  best fits of the inconsistent motors miss by more than %.3g %%:", 100.0 * tol);
    for (k = 0; k < 2 * CD_MOTOR_FIT_N_TARGETS; k++) {
        best = 0;
        for (t = 0; t < CD_MOTOR_FIT_N_TARGETS; t++)
            for (s = 0; s < 2; s++)
                if (count[t][s] > best) {
                    best = count[t][s];
                    bt = t;
                    bs = s;
                }
        if (best == 0)
            break;
        fprintf(f, "%s %s %s %zu", k ? "," : "", cd_motor_fit_target_name(bt), bs ? "high" : "low",
                best);
        count[bt][bs] = 0;
    }
    fprintf(f, "\n");
}

/* Which circuit the motors within the tolerance needed, and how many of the saturable fits rest
 * on a leakage that keeps less than CD_MOTOR_FIT_LR_LEAKAGE_MIN of its value at the locked-rotor
 * current: the coverage a reader may trust depends on that limit, so the summary says it. */
static void print_models(FILE *f, const cd_motor_fit_result *res, size_t n, double tol)
{
    size_t linear = 0, saturable = 0, flagged = 0;
    for (size_t i = 0; i < n; i++) {
        if (res[i].status != CD_MOTOR_FIT_OK || !(res[i].worst <= tol))
            continue;
        if (res[i].model == CD_MOTOR_FIT_SATURABLE) {
            saturable++;
            flagged += res[i].implausible != 0;
        } else {
            linear++;
        }
    }
    if (!n)
        return;
    fprintf(f, "  within %.3g %%: %zu on the linear circuit, %zu on saturable leakages, of which %zu keep less than %.2g\n"
               "    of a leakage at the locked-rotor current (column implausible): %.2f %% of motors within %.3g %% without them\n",
            100.0 * tol, linear, saturable, flagged, CD_MOTOR_FIT_LR_LEAKAGE_MIN,
            100.0 * (double)(linear + saturable - flagged) / (double)n, 100.0 * tol);
}

static void print_quality(FILE *f, const char *path, const cd_motor_fit_result *res, size_t n,
                          int threads, double wall, const cd_motor_fit_options *opt)
{
    cd_motor_fit_quality q;
    size_t i, n_status[4] = {0, 0, 0, 0}, n_conf[CD_MOTOR_FIT_N_TARGETS] = {0};
    int t;
    if (cd_motor_fit_quality_of(res, n, &q) != 0) {
        fprintf(stderr, "cutdrive fit-motor: out of memory\n");
        return;
    }
    for (i = 0; i < n; i++) {
        int s = res[i].status;
        n_status[s > 0 ? 0 : (s >= -3 ? -s : 0)]++;
        for (t = 0; t < CD_MOTOR_FIT_N_TARGETS; t++)
            if (res[i].conflict & (1u << t))
                n_conf[t]++;
    }
    fprintf(f, "fit-motor quality on %s: %zu motors, %d threads", path, n, threads);
    if (report_timings)
        fprintf(f, ", %.2f s wall (%.2f ms per motor per thread, slowest %.1f ms)", wall,
                n ? 1e3 * q.total_seconds / (double)n : 0.0, 1e3 * q.max_seconds);
    fprintf(f, "\n");
    fprintf(f, "  every target within 1 %%:   %6.2f %% of motors\n", 100.0 * q.share_within_1pct);
    fprintf(f, "  every target within 0.1 %%: %6.2f %% of motors\n", 100.0 * q.share_within_01pct);
    fprintf(f, "  worst-target |residual|: median %.3g %%, 95th percentile %.3g %%\n",
            100.0 * q.median_worst, 100.0 * q.p95_worst);
    print_models(f, res, n, opt->tolerance);
    fprintf(f, "  status (tolerance %.3g %%): ok %zu, inconsistent %zu, cages-not-distinct %zu, "
               "bad-input %zu\n",
            100.0 * opt->tolerance, n_status[0], n_status[2], n_status[3], n_status[1]);
    if (n_status[2]) {
        print_misses(f, res, n, opt->tolerance);
        fprintf(f, "  targets named in conflicts%s:", opt->diagnose ? "" : " (without --diagnose: the algebraic "
                                                                         "checks and the exact-family certificate)");
        for (t = 0; t < CD_MOTOR_FIT_N_TARGETS; t++)
            if (n_conf[t])
                fprintf(f, " %s %zu", cd_motor_fit_target_name(t), n_conf[t]);
        fprintf(f, "\n");
    }
}

static int fit_table(const char *path, const char *out, int threads, double tol_cli, double max_share_cli,
                     double core_share, int have_core_share, int diagnose, int linear_only)
{
    cd_motor_catalogue *cats = NULL;
    cd_motor_fit_result *res = NULL;
    cd_motor_fit_options opt;
    size_t n = 0;
    char err[1024];
    double t0, wall;
    int rc = 0;
    FILE *report = (out && strcmp(out, "-") == 0) ? stderr : stdout;

    if (read_table(path, &cats, &n, err, sizeof err) != 0) {
        fprintf(stderr, "cutdrive fit-motor: %s\n", err);
        return 2;
    }
    cd_motor_fit_options_default(&opt);
    if (tol_cli > 0.0)
        opt.tolerance = tol_cli;
    if (max_share_cli > 0.0)
        opt.max_sat_share = max_share_cli;
    if (have_core_share)
        opt.core_loss_share = core_share;
    opt.diagnose = diagnose;
    opt.saturation = !linear_only;
    if (threads <= 0)
        threads = omp_get_max_threads();
    res = calloc(n ? n : 1, sizeof *res);
    if (!res) {
        fprintf(stderr, "cutdrive fit-motor: out of memory\n");
        free(cats);
        return 1;
    }
    t0 = omp_get_wtime();
    if (cd_motor_fit_batch(cats, n, &opt, threads, res) != 0) {
        fprintf(stderr, "cutdrive fit-motor: out of memory\n");
        rc = 1;
    }
    wall = omp_get_wtime() - t0;
    if (rc == 0 && out) {
        cd_atomic_file af;
        char werr[512];
        if (cd_atomic_open(&af, out, werr, sizeof werr) != 0) {
            fprintf(stderr, "cutdrive fit-motor: %s\n", werr);
            rc = 1;
        } else if (write_table(af.f, path, &opt, threads, res, n) != 0) {
            cd_atomic_abort(&af);
            fprintf(stderr, "cutdrive fit-motor: %s: cannot write\n", out);
            rc = 1;
        } else if (cd_atomic_commit(&af, werr, sizeof werr) != 0) {
            fprintf(stderr, "cutdrive fit-motor: %s\n", werr);
            rc = 1;
        }
    }
    if (rc == 0) {
        print_quality(report, path, res, n, threads, wall, &opt);
        /* finished, but not every motor fits: the table says which (README: exit 3) */
        for (size_t i = 0; i < n && rc == 0; i++)
            if (res[i].status < 0)
                rc = 3;
    }
    free(res);
    free(cats);
    return rc;
}

/* ---- arguments --------------------------------------------------------------------------- */

static int parse_number(const char *s, double *out) { return cd_text_double(s, out); }

int cd_cmd_fit_motor(int argc, char **argv)
{
    const char *ini = NULL, *table = NULL, *out = NULL, *json = NULL, *curves = NULL;
    double tol = 0.0, max_share = 0.0, core_share = -1.0, v;
    const char *a;
    int threads = 0, quiet = 0, diagnose = 0, have_core = 0, linear_only = 0, o;
    cd_cli_parser p;

    cd_cli_begin(&p, "fit-motor", argc, argv);
    while ((o = cd_cli_next(&p, &a)) != CD_CLI_END) {
        if (o == CD_CLI_STOP)
            return p.status;
        if (o == CD_CLI_WORD) {
            if (ini) {
                fprintf(stderr, "cutdrive fit-motor: more than one motor file: %s\n", a);
                return 2;
            }
            ini = a;
            continue;
        }
        switch ((cd_fit_motor_option)o) {
        case CD_OPT_FIT_MOTOR_CSV:
            table = a;
            break;
        case CD_OPT_FIT_MOTOR_OUT:
            out = a;
            break;
        case CD_OPT_FIT_MOTOR_JSON:
            json = a;
            break;
        case CD_OPT_FIT_MOTOR_CURVES:
            curves = a;
            break;
        case CD_OPT_FIT_MOTOR_TOL:
            if (parse_number(a, &v) != 0 || v <= 0.0 || v >= 100.0) {
                fprintf(stderr, "cutdrive fit-motor: --tol needs a percentage in (0, 100), got '%s'\n", a);
                return 2;
            }
            tol = v / 100.0;
            break;
        case CD_OPT_FIT_MOTOR_THREADS:
            if (parse_number(a, &v) != 0 || v < 1.0 || v > 4096.0 || v != floor(v)) {
                fprintf(stderr, "cutdrive fit-motor: --threads needs a positive integer, got '%s'\n", a);
                return 2;
            }
            threads = (int)v;
            break;
        case CD_OPT_FIT_MOTOR_CORE_LOSS_SHARE:
            if (parse_number(a, &v) != 0 || v < 0.0 || v >= 1.0) {
                fprintf(stderr, "cutdrive fit-motor: --core-loss-share needs a number in [0, 1), got '%s'\n", a);
                return 2;
            }
            core_share = v;
            have_core = 1;
            break;
        case CD_OPT_FIT_MOTOR_MAX_SAT_SHARE:
            if (parse_number(a, &v) != 0 || !(v >= CD_MOTOR_FIT_MIN_SAT_SHARE && v <= CD_MOTOR_FIT_MAX_SAT_SHARE)) {
                fprintf(stderr, "cutdrive fit-motor: --max-sat-share needs a number in [%g, %g], got '%s'\n",
                        CD_MOTOR_FIT_MIN_SAT_SHARE, CD_MOTOR_FIT_MAX_SAT_SHARE, a);
                return 2;
            }
            max_share = v;
            break;
        case CD_OPT_FIT_MOTOR_DIAGNOSE:
            diagnose = 1;
            break;
        case CD_OPT_FIT_MOTOR_LINEAR_ONLY:
            linear_only = 1;
            break;
        case CD_OPT_FIT_MOTOR_QUIET:
            quiet = 1;
            break;
        case CD_OPT_FIT_MOTOR_NO_TIMINGS:
            report_timings = 0;
            break;
        }
    }
    if ((ini != NULL) == (table != NULL)) {
        fprintf(stderr, "cutdrive fit-motor: give either MOTOR.ini or --csv TABLE\n");
        cd_cli_print_usage(stderr, p.cmd);
        return 2;
    }
    if (linear_only && max_share > 0.0) {
        fprintf(stderr, "cutdrive fit-motor: --max-sat-share caps the saturable leakages, which --linear-only leaves out\n");
        return 2;
    }
    if (table) {
        if (json || curves) {
            fprintf(stderr, "cutdrive fit-motor: --json and --curves are for one motor, not --csv\n");
            return 2;
        }
        return fit_table(table, out, threads, tol, max_share, core_share, have_core, diagnose, linear_only);
    }
    if (have_core || threads || diagnose || linear_only) {
        fprintf(stderr, "cutdrive fit-motor: --core-loss-share, --threads, --diagnose and --linear-only are for "
                        "--csv; set [fit] core_loss_share in the motor file\n");
        return 2;
    }
    return fit_one(ini, out, json, curves, tol, max_share, quiet);
}

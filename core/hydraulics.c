/* hydraulics: pump, valve, hydraulic motor and displacement control of machine B (see
 * hydraulics.h). */
#include "hydraulics.h"

#include <math.h>
#include <stdio.h>

#include "cd_math.h"

int cd_hydraulics_load(cd_hydraulics *h, cd_params *p, double em_rated_torque, char *err, size_t errlen)
{
    double disp_max_cm3 = 80.0, pump_cm3 = 125.0, pump_rpm = 1480.0, valve_hz = 160.0, zeta = 0.7, dp_valve = 1e6;
    double q_design;
    h->power_set = 70e3;   /* the walking unit's ~70 kW (MODELS.md machine B) */
    h->p_cut = 25e6;       /* circuit pressure of Table 1 */
    h->dp_cut = 0.5e6;
    h->p_relief = 26e6;
    h->e_min = 0.0; /* V_gmin = 0: the cut-off strokes the pump back to no flow */
    h->t_stroke_p = 0.15;  /* stroke times of 0.1-0.2 s (MODELS.md B4) */
    h->leak_p = 0.0;       /* [B]: no leakage */
    h->m_v = 0.05;
    h->f_0 = 500.0;
    h->v_t = 2e-3;
    h->v_m = 1e-3;
    h->beta_p = 1.4e9;
    h->leak_m = 0.0;
    h->t_control = 0.5;
    h->k_p = 0.0;          /* integral action only unless the data add a proportional part */
    h->t_servo = 0.02;
    h->threshold = 1.0;
    h->t_stroke_m = 0.15;
    if (cd_params_get_double(p, "pump", "displacement_cm3", CD_PARAM_POSITIVE, &pump_cm3, err, errlen) < 0 ||
        cd_params_get_double(p, "pump", "speed_rpm", CD_PARAM_POSITIVE, &pump_rpm, err, errlen) < 0 ||
        cd_params_get_double(p, "pump", "power_W", CD_PARAM_POSITIVE, &h->power_set, err, errlen) < 0 ||
        cd_params_get_double(p, "pump", "cutoff_Pa", CD_PARAM_POSITIVE, &h->p_cut, err, errlen) < 0 ||
        cd_params_get_double(p, "pump", "cutoff_band_Pa", CD_PARAM_POSITIVE, &h->dp_cut, err, errlen) < 0 ||
        cd_params_get_double(p, "pump", "relief_Pa", CD_PARAM_POSITIVE, &h->p_relief, err, errlen) < 0 ||
        cd_params_get_double(p, "pump", "min_stroke", CD_PARAM_UNIT_INTERVAL, &h->e_min, err, errlen) < 0 ||
        cd_params_get_double(p, "pump", "stroke_time_s", CD_PARAM_POSITIVE, &h->t_stroke_p, err, errlen) < 0 ||
        cd_params_get_double(p, "pump", "valve_frequency_Hz", CD_PARAM_POSITIVE, &valve_hz, err, errlen) < 0 ||
        cd_params_get_double(p, "pump", "valve_damping_ratio", CD_PARAM_POSITIVE, &zeta, err, errlen) < 0 ||
        cd_params_get_double(p, "pump", "line_volume_m3", CD_PARAM_POSITIVE, &h->v_t, err, errlen) < 0 ||
        cd_params_get_double(p, "pump", "bulk_modulus_Pa", CD_PARAM_POSITIVE, &h->beta_p, err, errlen) < 0 ||
        cd_params_get_double(p, "pump", "leakage_m3_per_s_Pa", CD_PARAM_NONNEGATIVE, &h->leak_p, err, errlen) < 0)
        return -1;
    h->beta_m = h->beta_p; /* one oil on both sides unless the motor's lines say otherwise */
    if (cd_params_get_double(p, "hydraulic motor", "displacement_cm3", CD_PARAM_POSITIVE, &disp_max_cm3, err, errlen) < 0 ||
        cd_params_get_double(p, "hydraulic motor", "volume_m3", CD_PARAM_POSITIVE, &h->v_m, err, errlen) < 0 ||
        cd_params_get_double(p, "hydraulic motor", "bulk_modulus_Pa", CD_PARAM_POSITIVE, &h->beta_m, err, errlen) < 0 ||
        cd_params_get_double(p, "hydraulic motor", "leakage_m3_per_s_Pa", CD_PARAM_NONNEGATIVE, &h->leak_m, err, errlen) < 0 ||
        cd_params_get_double(p, "hydraulic motor", "valve_drop_Pa", CD_PARAM_POSITIVE, &dp_valve, err, errlen) < 0 ||
        cd_params_get_double(p, "displacement control", "time_constant_s", CD_PARAM_POSITIVE, &h->t_control, err, errlen) < 0 ||
        cd_params_get_double(p, "displacement control", "proportional_gain", CD_PARAM_NONNEGATIVE, &h->k_p, err, errlen) < 0 ||
        cd_params_get_double(p, "displacement control", "torque_threshold", CD_PARAM_POSITIVE, &h->threshold, err, errlen) < 0 ||
        cd_params_get_double(p, "displacement control", "servo_time_constant_s", CD_PARAM_POSITIVE, &h->t_servo, err, errlen) < 0 ||
        cd_params_get_double(p, "displacement control", "stroke_time_s", CD_PARAM_POSITIVE, &h->t_stroke_m, err, errlen) < 0)
        return -1;
    if (h->p_relief <= h->p_cut || h->dp_cut >= h->p_cut) {
        cd_params_error(p, "pump", "relief_Pa", err, errlen, "the relief valve (%g Pa) must open above the cut-off (%g Pa, band %g Pa)",
                        h->p_relief, h->p_cut, h->dp_cut);
        return -1;
    }
    if (h->threshold < 0.3 || h->threshold > 2.0) {
        cd_params_error(p, "displacement control", "torque_threshold", err, errlen,
                        "%g of the EM's rated torque is outside 0.3 .. 2", h->threshold);
        return -1;
    }
    if (h->t_servo > h->t_stroke_m) {
        cd_params_error(p, "displacement control", "servo_time_constant_s", err, errlen,
                        "the servo's small-signal time constant (%g s) must be below its stroke time (%g s)", h->t_servo, h->t_stroke_m);
        return -1;
    }
    if (h->e_min >= 1.0) {
        cd_params_error(p, "pump", "min_stroke", err, errlen, "min_stroke must be below 1 (full stroke)");
        return -1;
    }
    h->v_gmax = pump_cm3 * 1e-6;
    h->n_pump = pump_rpm / 60.0;
    h->d_max = disp_max_cm3 * 1e-6 / CD_TWO_PI;
    /* spool: natural frequency valve_hz, damping zeta; the lever gain balances the spring
     * preload exactly at the set power, p_s e_p V_gmax n_p = power_set */
    h->k_v = h->m_v * pow(CD_TWO_PI * valve_hz, 2);
    h->c_v = 2.0 * zeta * sqrt(h->k_v * h->m_v);
    h->gain = h->f_0 * h->v_gmax * h->n_pump / h->power_set;
    h->x_sat = 0.05 * h->f_0 / h->k_v; /* 5 % over the set power strokes the pump at full rate */
    /* the valve passes the pump's full flow with dp_valve across it */
    q_design = h->v_gmax * h->n_pump;
    h->k_q = q_design / sqrt(dp_valve);
    h->k_relief = q_design / h->dp_cut; /* the relief valve takes the full flow within one band */
    h->p_max = h->p_relief;
    h->em_rated_torque = em_rated_torque;
    return 0;
}

void cd_hydraulics_initial_state(const cd_hydraulics *h, double *x)
{
    (void)h;
    for (int i = 0; i < CD_HYDRAULICS_N_STATES; i++)
        x[i] = 0.0;
    x[CD_HYD_EP] = 1.0;
}

/* signed square root, smoothed over +-1 bar so the valve law has a finite slope at zero */
static double orifice(double dp) { return dp / sqrt(sqrt(dp * dp + 1e10)); }

/* make-up flow into a line at pressure p below the tank's (0): the full pump flow per band */
static double makeup(const cd_hydraulics *h, double p) { return p < 0.0 ? -h->k_relief * p : 0.0; }

void cd_hydraulics_outputs(const cd_hydraulics *h, const double *x, double w_m, cd_hyd_out *out)
{
    double ps = x[CD_HYD_PS], pl = x[CD_HYD_PL], em = fmin(1.0, fmax(0.0, x[CD_HYD_EM]));
    out->q_pump = fmin(1.0, fmax(h->e_min, x[CD_HYD_EP])) * h->v_gmax * h->n_pump;
    out->q_load = h->k_q * orifice(ps - pl);
    out->q_relief = h->k_relief * h->dp_cut * cd_smoothstep((ps - h->p_relief) / h->dp_cut + 0.5) +
                    (ps > h->p_relief + 0.5 * h->dp_cut ? h->k_relief * (ps - h->p_relief - 0.5 * h->dp_cut) : 0.0);
    out->q_leak_pump = h->leak_p * ps;
    out->q_leak_motor = h->leak_m * pl;
    out->q_makeup_pump = makeup(h, ps);
    out->q_makeup_motor = makeup(h, pl);
    out->displacement = em * h->d_max;
    out->hm_flow = out->displacement * w_m;
    out->hm_torque = pl * out->displacement;
    out->pump_power = ps * out->q_pump;
    out->throttling_power = (ps - pl) * out->q_load + ps * out->q_relief - ps * out->q_makeup_pump - pl * out->q_makeup_motor;
    out->leakage_power = ps * out->q_leak_pump + pl * out->q_leak_motor;
}

double cd_hydraulics_compression_energy(const cd_hydraulics *h, const double *x)
{
    double ps = x[CD_HYD_PS], pl = x[CD_HYD_PL];
    return 0.5 * h->v_t / h->beta_p * ps * ps + 0.125 * h->v_m / h->beta_m * pl * pl;
}

static double clamp(double v, double lo, double hi) { return fmax(lo, fmin(hi, v)); }

void cd_hydraulics_rhs(const cd_hydraulics *h, const double *x, double w_m, double em_torque, double *dx, cd_hyd_out *out)
{
    double ep = x[CD_HYD_EP], rate, cut, err, cmd;
    cd_hyd_out o;
    cd_hydraulics_outputs(h, x, w_m, &o);
    if (out)
        *out = o;
    /* power valve: the lever force grows with pressure and with the swash plate's stroke */
    dx[CD_HYD_XV] = x[CD_HYD_VV];
    dx[CD_HYD_VV] = (h->gain * fmax(x[CD_HYD_PS], 0.0) * fmax(ep, 0.0) - h->f_0 - h->k_v * x[CD_HYD_XV] -
                     h->c_v * x[CD_HYD_VV]) / h->m_v;
    /* swash plate: the servo follows the spool (rate-limited); above the cut-off pressure the
     * cut-off valve takes over and strokes the pump back */
    rate = -clamp(x[CD_HYD_XV] / h->x_sat, -1.0, 1.0) / h->t_stroke_p;
    cut = cd_smoothstep((x[CD_HYD_PS] - h->p_cut) / h->dp_cut + 0.5);
    rate = (1.0 - cut) * rate - cut / h->t_stroke_p;
    if ((ep >= 1.0 && rate > 0.0) || (ep <= h->e_min && rate < 0.0))
        rate = 0.0;
    dx[CD_HYD_EP] = rate;
    /* anti-cavitation (make-up) check valves: a line below tank pressure draws oil from the tank,
     * so a motor asking more flow than the pump gives idles instead of pulling a vacuum */
    dx[CD_HYD_PS] = (o.q_pump - o.q_load - o.q_relief - o.q_leak_pump + o.q_makeup_pump) * h->beta_p / h->v_t;
    dx[CD_HYD_PL] = (o.q_load - o.hm_flow - o.q_leak_motor + o.q_makeup_motor) * 4.0 * h->beta_m / h->v_m;
    /* displacement control: PI on the EM's torque against its rating; the integral is held in
     * [0, 1] (no wind-up below the threshold or at full displacement) */
    err = em_torque / (h->threshold * h->em_rated_torque) - 1.0;
    rate = err / h->t_control;
    if ((x[CD_HYD_EI] >= 1.0 && rate > 0.0) || (x[CD_HYD_EI] <= 0.0 && rate < 0.0))
        rate = 0.0;
    dx[CD_HYD_EI] = rate;
    cmd = clamp(clamp(x[CD_HYD_EI], 0.0, 1.0) + h->k_p * err, 0.0, 1.0);
    /* the swash plate's servo: first order on small signals, its stroke rate at most end to end in
     * t_stroke_m */
    dx[CD_HYD_EM] = clamp((cmd - x[CD_HYD_EM]) / h->t_servo, -1.0 / h->t_stroke_m, 1.0 / h->t_stroke_m);
}

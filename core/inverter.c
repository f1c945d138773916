/* inverter: U/f law, ramp and modulation settings of the inverter (MODELS.md A3). See inverter.h. */
#include "inverter.h"

#include <math.h>
#include <stdio.h>

#include "cd_math.h"

const char *cd_inverter_mode_name(cd_inverter_mode m) { return m == CD_INVERTER_SVPWM ? "svpwm" : "averaged"; }

static int check_ranges(cd_inverter *inv, cd_params *p, char *err, size_t errlen)
{
    if (inv->f_max > 4.0 * inv->f_rated || inv->f_min >= inv->f_max) {
        cd_params_error(p, "inverter", "f_max_Hz", err, errlen,
                        "the output range [%g, %g] Hz must be increasing and end below four times the rated "
                        "frequency (%g Hz)", inv->f_min, inv->f_max, inv->f_rated);
        return -1;
    }
    if (inv->f_ref < inv->f_min || inv->f_ref > inv->f_max) {
        cd_params_error(p, "inverter", "f_ref_Hz", err, errlen,
                        "f_ref_Hz = %g Hz is outside the inverter's range [f_min_Hz, f_max_Hz] = [%g, %g] Hz",
                        inv->f_ref, inv->f_min, inv->f_max);
        return -1;
    }
    if (inv->f_start < inv->f_min) {
        cd_params_error(p, "inverter", "f_start_Hz", err, errlen,
                        "f_start_Hz = %g Hz is below the inverter's lowest output frequency f_min_Hz = %g Hz",
                        inv->f_start, inv->f_min);
        return -1;
    }
    if (inv->u_boost >= inv->u_rated) {
        cd_params_error(p, "inverter", "u_boost_V", err, errlen, "the voltage boost must be below u_rated_V");
        return -1;
    }
    /* a switching inverter's reference is sampled once per period: keep >= 20 periods per
     * electrical cycle at the top frequency, and stay within what IGBTs of this size switch */
    if (inv->f_pwm > 20000.0 || inv->f_pwm < 20.0 * inv->f_max) {
        cd_params_error(p, "inverter", "pwm_frequency_Hz", err, errlen,
                        "pwm_frequency_Hz = %g Hz is outside %g .. 20000 Hz (at least 20 carrier periods per "
                        "electrical period at f_max_Hz = %g Hz; above 20 kHz no IGBT inverter of this power "
                        "switches)", inv->f_pwm, 20.0 * inv->f_max, inv->f_max);
        return -1;
    }
    if (inv->u_rated > inv->u_dc / sqrt(3.0) * (1.0 + 1e-9)) {
        cd_params_error(p, "inverter", "u_dc_V", err, errlen,
                        "DC link too low: u_dc_V = %g V gives at most %.1f V phase peak in linear space-vector "
                        "modulation (u_dc / sqrt 3), the U/f law asks for up to %g V", inv->u_dc,
                        inv->u_dc / sqrt(3.0), inv->u_rated);
        return -1;
    }
    if (inv->min_pulse * inv->f_pwm > 0.05) {
        cd_params_error(p, "inverter", "min_pulse_s", err, errlen,
                        "min_pulse_s = %g s is over 5 %% of the carrier period: the modulator would distort the "
                        "voltage", inv->min_pulse);
        return -1;
    }
    return 0;
}

int cd_inverter_load(cd_inverter *inv, cd_params *p, double motor_u_rated, double motor_f_rated,
                     char *err, size_t errlen)
{
    static const char *const modes[] = {"averaged", "svpwm", NULL};
    int mode = CD_INVERTER_AVERAGED;
    inv->f_start = 10.0;
    inv->ramp_rate = 25.0;
    inv->f_rated = motor_f_rated;
    inv->u_rated = motor_u_rated;
    inv->u_boost = 0.0;
    inv->f_min = 5.0;
    inv->f_max = 2.0 * motor_f_rated;
    inv->f_pwm = 2500.0;     /* a 132-kW IGBT drive: 2-4 kHz */
    inv->min_pulse = 1e-9;   /* ideal switches: only rounding-size pulses are dropped */
    if (cd_params_get_choice(p, "inverter", "mode", modes, &mode, err, errlen) < 0 ||
        cd_params_get_double_req(p, "inverter", "f_ref_Hz", CD_PARAM_POSITIVE, &inv->f_ref, err, errlen) != 0 ||
        cd_params_get_double(p, "inverter", "f_start_Hz", CD_PARAM_POSITIVE, &inv->f_start, err, errlen) < 0 ||
        cd_params_get_double(p, "inverter", "ramp_rate_Hz_s", CD_PARAM_POSITIVE, &inv->ramp_rate, err, errlen) < 0 ||
        cd_params_get_double(p, "inverter", "f_rated_Hz", CD_PARAM_POSITIVE, &inv->f_rated, err, errlen) < 0 ||
        cd_params_get_double(p, "inverter", "u_rated_V", CD_PARAM_POSITIVE, &inv->u_rated, err, errlen) < 0 ||
        cd_params_get_double(p, "inverter", "u_boost_V", CD_PARAM_NONNEGATIVE, &inv->u_boost, err, errlen) < 0 ||
        cd_params_get_double(p, "inverter", "f_min_Hz", CD_PARAM_POSITIVE, &inv->f_min, err, errlen) < 0 ||
        cd_params_get_double(p, "inverter", "f_max_Hz", CD_PARAM_POSITIVE, &inv->f_max, err, errlen) < 0 ||
        cd_params_get_double(p, "inverter", "pwm_frequency_Hz", CD_PARAM_POSITIVE, &inv->f_pwm, err, errlen) < 0 ||
        cd_params_get_double(p, "inverter", "min_pulse_s", CD_PARAM_NONNEGATIVE, &inv->min_pulse, err, errlen) < 0)
        return -1;
    /* default DC link: 5 % above what the rated voltage needs in linear modulation */
    inv->u_dc = 1.05 * sqrt(3.0) * inv->u_rated;
    if (cd_params_get_double(p, "inverter", "u_dc_V", CD_PARAM_POSITIVE, &inv->u_dc, err, errlen) < 0)
        return -1;
    inv->mode = (cd_inverter_mode)mode;
    if (check_ranges(inv, p, err, errlen) != 0)
        return -1;
    if (inv->f_start > inv->f_ref)
        inv->f_start = inv->f_ref;
    inv->t_ramp_end = (inv->f_ref - inv->f_start) / inv->ramp_rate;
    inv->t_ramp_start = 0.0;
    inv->ramp_sign = 1.0;
    inv->f_ref_case = inv->f_ref;
    return 0;
}

double cd_inverter_ramp_frequency(const cd_inverter *inv, double t)
{
    if (t >= inv->t_ramp_end)
        return inv->f_ref;
    /* with a run's own ramp (start 0, rising) this is f_start + ramp_rate t to the bit */
    return inv->f_start + inv->ramp_sign * inv->ramp_rate * (t > inv->t_ramp_start ? t - inv->t_ramp_start : 0.0);
}

void cd_inverter_retarget(cd_inverter *inv, double t, double f_ref)
{
    double f_now = cd_inverter_ramp_frequency(inv, t);
    inv->f_start = f_now;
    inv->t_ramp_start = t;
    inv->ramp_sign = f_ref >= f_now ? 1.0 : -1.0;
    inv->f_ref = f_ref;
    inv->t_ramp_end = t + fabs(f_ref - f_now) / inv->ramp_rate;
}

double cd_inverter_voltage(const cd_inverter *inv, double f_hz)
{
    if (f_hz >= inv->f_rated)
        return inv->u_rated;
    return inv->u_boost + (inv->u_rated - inv->u_boost) * f_hz / inv->f_rated;
}

/* drive_control: PID speed loop and current limit of the inverter (see drive_control.h). */
#include "drive_control.h"

#include <math.h>
#include <stdio.h>

static int load_pid(cd_drive_control *c, cd_params *p, double f_ref, double f_rated,
                    double head_speed_default_at_rated, char *err, size_t errlen)
{
    static const char *const sec = "speed control";
    static const char *const modes[] = {"open_loop", "pid", NULL};
    static const char *const feedbacks[] = {"head", "motor", NULL};
    double w_rated = head_speed_default_at_rated;
    int mode = 0, feedback = 1;
    c->kp = 5.0;           /* Hz per rad/s: a 1 % (0.09 rad/s) head-speed error asks 0.46 Hz */
    c->ki = 25.0;          /* integral time kp / ki = 0.2 s, slower than the drivetrain modes */
    c->kd = 0.0;
    c->t_derivative = 0.02;
    c->out_min = -5.0;
    c->out_max = 5.0;
    c->t_track = -1.0;
    if (cd_params_get_choice(p, sec, "mode", modes, &mode, err, errlen) < 0 ||
        cd_params_get_choice(p, sec, "feedback", feedbacks, &feedback, err, errlen) < 0 ||
        cd_params_get_double(p, sec, "kp_Hz_per_rad_s", CD_PARAM_NONNEGATIVE, &c->kp, err, errlen) < 0 ||
        cd_params_get_double(p, sec, "ki_Hz_per_rad", CD_PARAM_NONNEGATIVE, &c->ki, err, errlen) < 0 ||
        cd_params_get_double(p, sec, "kd_Hz_s_per_rad", CD_PARAM_NONNEGATIVE, &c->kd, err, errlen) < 0 ||
        cd_params_get_double(p, sec, "derivative_filter_s", CD_PARAM_POSITIVE, &c->t_derivative, err, errlen) < 0 ||
        cd_params_get_double(p, sec, "output_min_Hz", CD_PARAM_ANY, &c->out_min, err, errlen) < 0 ||
        cd_params_get_double(p, sec, "output_max_Hz", CD_PARAM_ANY, &c->out_max, err, errlen) < 0 ||
        cd_params_get_double(p, sec, "tracking_s", CD_PARAM_POSITIVE, &c->t_track, err, errlen) < 0 ||
        cd_params_get_double(p, sec, "head_speed_at_rated_frequency_rad_s", CD_PARAM_POSITIVE, &w_rated, err, errlen) < 0)
        return -1;
    c->pid_on = mode == 1;
    c->motor_feedback = feedback == 1;
    c->head_speed_set = w_rated * f_ref / f_rated;
    if (!(c->out_min < 0.0 && c->out_max > 0.0)) {
        cd_params_error(p, sec, c->out_min < 0.0 ? "output_max_Hz" : "output_min_Hz", err, errlen,
                        "the PID output range [%g, %g] Hz must contain 0 (the correction is added to f_ref)",
                        c->out_min, c->out_max);
        return -1;
    }
    if (c->out_max - c->out_min > 4.0 * f_rated) {
        cd_params_error(p, sec, "output_max_Hz", err, errlen,
                        "the PID output range [%g, %g] Hz is wider than four times the rated frequency", c->out_min, c->out_max);
        return -1;
    }
    if (c->pid_on && c->kp == 0.0 && c->ki == 0.0) {
        cd_params_error(p, sec, "kp_Hz_per_rad_s", err, errlen, "mode = pid needs kp or ki above zero (both are 0)");
        return -1;
    }
    if (c->kp > 1e3 || c->ki > 1e5 || c->kd > 1e2) {
        cd_params_error(p, sec, c->kp > 1e3 ? "kp_Hz_per_rad_s" : c->ki > 1e5 ? "ki_Hz_per_rad" : "kd_Hz_s_per_rad", err, errlen,
                        "gain beyond any stable speed loop (kp <= 1e3, ki <= 1e5, kd <= 1e2): check the units "
                        "(Hz of inverter frequency per rad/s of head speed)");
        return -1;
    }
    if (c->t_track < 0.0) {
        c->t_track = c->ki > 0.0 && c->kp > 0.0 ? c->kp / c->ki : 0.1; /* the integral time */
        cd_params_log_default(p, sec, "tracking_s", c->t_track);
    }
    return 0;
}

static int load_limit(cd_drive_control *c, cd_params *p, double rated_current, double ramp_rate,
                      char *err, size_t errlen)
{
    static const char *const sec = "current limit";
    static const char *const onoff[] = {"off", "on", NULL};
    int on = 1;
    c->i_limit = 2.0 * rated_current; /* a heavy-duty drive's short-time current */
    c->gain = 100.0;                  /* 10 % over the limit: 10 Hz/s */
    c->t_filter = 0.1;                /* five 50-Hz periods: switch-on transients and single pick impacts pass */
    c->recovery = ramp_rate;
    c->max_reduction = 0.5; /* a stall prevention that trades at most half the speed */
    if (cd_params_get_choice(p, sec, "enabled", onoff, &on, err, errlen) < 0 ||
        cd_params_get_double(p, sec, "max_reduction", CD_PARAM_POSITIVE, &c->max_reduction, err, errlen) < 0 ||
        cd_params_get_double(p, sec, "limit_A", CD_PARAM_POSITIVE, &c->i_limit, err, errlen) < 0 ||
        cd_params_get_double(p, sec, "gain_Hz_s", CD_PARAM_POSITIVE, &c->gain, err, errlen) < 0 ||
        cd_params_get_double(p, sec, "filter_s", CD_PARAM_POSITIVE, &c->t_filter, err, errlen) < 0 ||
        cd_params_get_double(p, sec, "recovery_Hz_s", CD_PARAM_POSITIVE, &c->recovery, err, errlen) < 0)
        return -1;
    c->limit_on = on;
    if (c->max_reduction > 1.0) {
        cd_params_error(p, sec, "max_reduction", err, errlen, "max_reduction = %g: a fraction of the frequency, at most 1",
                        c->max_reduction);
        return -1;
    }
    if (c->limit_on && c->i_limit < 0.5 * rated_current) {
        cd_params_error(p, sec, "limit_A", err, errlen,
                        "limit_A = %g A is below half the motor's rated current (%g A): the drive could not carry its "
                        "own magnetising current under load", c->i_limit, rated_current);
        return -1;
    }
    if (c->limit_on && (c->gain > 1e5 || c->t_filter > 1.0)) {
        cd_params_error(p, sec, c->gain > 1e5 ? "gain_Hz_s" : "filter_s", err, errlen,
                        "the current limit would not act within a cutting cycle (gain_Hz_s <= 1e5, filter_s <= 1 s)");
        return -1;
    }
    return 0;
}

static int load_trip(cd_drive_control *c, cd_params *p, char *err, size_t errlen)
{
    static const char *const sec = "trip";
    static const char *const onoff[] = {"off", "on", NULL};
    int on = 1;
    /* A mining drive's stall protection: a head held by the rock must not take the stall torque
     * for long (gear, picks, motor heating), and an operator reacts within seconds. */
    c->trip_time_s = 1.0;
    c->trip_speed_fraction = 0.5;
    if (cd_params_get_choice(p, sec, "enabled", onoff, &on, err, errlen) < 0 ||
        cd_params_get_double(p, sec, "time_s", CD_PARAM_POSITIVE, &c->trip_time_s, err, errlen) < 0 ||
        cd_params_get_double(p, sec, "speed_fraction", CD_PARAM_UNIT_INTERVAL, &c->trip_speed_fraction, err, errlen) < 0)
        return -1;
    c->trip_on = on;
    if (c->trip_speed_fraction >= 1.0) {
        cd_params_error(p, sec, "speed_fraction", err, errlen,
                        "speed_fraction = %g would count every run below its set speed as stalled (must be < 1)",
                        c->trip_speed_fraction);
        return -1;
    }
    return 0;
}

int cd_drive_control_load(cd_drive_control *c, cd_params *p, double f_ref, double f_rated,
                          double head_speed_default_at_rated, double rated_current, double ramp_rate,
                          char *err, size_t errlen)
{
    if (load_pid(c, p, f_ref, f_rated, head_speed_default_at_rated, err, errlen) != 0 ||
        load_limit(c, p, rated_current, ramp_rate, err, errlen) != 0 || load_trip(c, p, err, errlen) != 0)
        return -1;
    c->n_states = 0;
    c->off_pid = c->off_limit = -1;
    if (c->pid_on) {
        c->off_pid = c->n_states;
        c->n_states += 2;
    }
    if (c->limit_on) {
        c->off_limit = c->n_states;
        c->n_states += 2;
    }
    return 0;
}

static double pid_unsaturated(const cd_drive_control *c, const double *x, double e)
{
    const double *xp = x + c->off_pid;
    return c->kp * e + c->ki * xp[0] + c->kd * (e - xp[1]) / c->t_derivative;
}

double cd_drive_control_pid(const cd_drive_control *c, const double *x, double e)
{
    if (!c->pid_on)
        return 0.0;
    return fmin(c->out_max, fmax(c->out_min, pid_unsaturated(c, x, e)));
}

double cd_drive_control_reduction(const cd_drive_control *c, const double *x, double f_unlimited)
{
    return c->limit_on ? fmin(fmax(0.0, x[c->off_limit + 1]), c->max_reduction * fmax(f_unlimited, 0.0)) : 0.0;
}

double cd_drive_control_headroom(const cd_drive_control *c, double f_unlimited, double f_min)
{
    return fmin(f_unlimited - f_min, c->max_reduction * f_unlimited);
}

void cd_drive_control_rhs(const cd_drive_control *c, const double *x, double e, double i_rms,
                          double headroom, double *dx)
{
    if (c->pid_on) {
        const double *xp = x + c->off_pid;
        double u = pid_unsaturated(c, x, e), us = fmin(c->out_max, fmax(c->out_min, u));
        dx[c->off_pid] = e + (c->ki > 0.0 ? (us - u) / (c->ki * c->t_track) : -xp[0] / c->t_track);
        dx[c->off_pid + 1] = (e - xp[1]) / c->t_derivative;
    }
    if (c->limit_on) {
        const double *xl = x + c->off_limit;
        double rate = fmax(c->gain * (xl[0] - c->i_limit) / c->i_limit, -c->recovery);
        if ((xl[1] <= 0.0 && rate < 0.0) || (xl[1] >= headroom && rate > 0.0))
            rate = 0.0; /* the reduction stays within [0, headroom] */
        dx[c->off_limit] = (i_rms - xl[0]) / c->t_filter;
        dx[c->off_limit + 1] = rate;
    }
}

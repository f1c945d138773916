/* drive_control: what the inverter's control adds to the U/f ramp (MODELS.md A3).
 *
 * Output frequency f = clamp(f_ramp(t) + df_pid - df_limit, f_min, f_max), where
 *  - df_pid is the PID speed controller's correction ([speed control] mode = pid; open loop,
 *    df_pid = 0, is the default). Error e = w_set(t) - w_head, with w_set following the ramp:
 *    w_set(t) = head_speed_set * f_ramp(t) / f_ref. feedback = motor (default) measures the
 *    motor's speed scaled by the gear ratio, as a drive's encoder does: collocated with the
 *    torque the loop sets, so the drivetrain's torsional modes do not enter the loop;
 *    feedback = head measures the heads' mean speed. df = kp e + ki x_i + kd (e - x_d) / t_d,
 *    saturated to [output_min_Hz, output_max_Hz]; x_d' = (e - x_d) / t_d is the filtered error
 *    (derivative on a first-order lag), x_i' = e + (df_sat - df) / (ki t_track) is the integral
 *    with back-calculation anti-windup: while the output is saturated the integral is pulled
 *    back instead of winding up.
 *  - df_limit is the current limit's frequency reduction ([current limit]; stall prevention as
 *    real drives do it): the RMS current i = |i_s| / sqrt2, filtered over filter_s, above
 *    limit_A lowers the frequency at gain_Hz_s per per-unit overcurrent; below it the reduction
 *    recovers at the same law, never faster than recovery_Hz_s. df_limit stays in
 *    [0, min(f_unlimited - f_min, max_reduction f_unlimited)]: under a load that rises as the
 *    speed falls (a cutting head: thicker chips, and less breakdown torque at low frequency)
 *    lowering the frequency raises the current, and an unbounded limit would run the drive down
 *    to f_min (MODELS.md A3). At its bound it holds; a drive that still stalls trips.
 * States: [x_i, x_d] when the PID is on, then [i_filtered, df_limit] when the limit is on.
 *  - [trip]: the stall protection's settings (the check itself is the machine's, on its
 *    signals: machine_a.h, cd_machine_a_check_trip).
 */
#ifndef CUTDRIVE_DRIVE_CONTROL_H
#define CUTDRIVE_DRIVE_CONTROL_H

#include <stddef.h>

#include "params.h"

typedef struct cd_drive_control {
    int pid_on;
    int motor_feedback;        /* 1: the loop measures the motor speed (scaled to the head), 0: the head's */
    double kp, ki, kd;         /* Hz per rad/s of head speed (ki per rad, kd per rad/s^2) */
    double t_derivative;       /* s */
    double out_min, out_max;   /* Hz */
    double t_track;            /* s */
    double head_speed_set;     /* rad/s at f_ref */
    int limit_on;
    double i_limit;            /* A RMS */
    double gain;               /* Hz/s per per-unit overcurrent */
    double t_filter;           /* s */
    double recovery;           /* Hz/s */
    double max_reduction;      /* the most the limit takes off, as a fraction of the unlimited frequency */
    int trip_on;               /* [trip] enabled: stall protection */
    double trip_time_s;        /* s stalled before the drive trips */
    double trip_speed_fraction; /* stalled below this fraction of the set head speed */
    int n_states, off_pid, off_limit; /* offsets inside the control block, -1 when absent */
} cd_drive_control;

/* Reads [speed control], [current limit] and [trip]. head_speed_default: w_set at f_ref when
 * head_speed_at_rated_frequency_rad_s is absent; rated_current: motor rating (A RMS) for
 * the default limit; ramp_rate: the inverter's ramp (default recovery). */
int cd_drive_control_load(cd_drive_control *c, cd_params *p, double f_ref, double f_rated,
                          double head_speed_default_at_rated, double rated_current, double ramp_rate,
                          char *err, size_t errlen);
/* The PID's saturated correction (Hz) for error e at control states x. */
double cd_drive_control_pid(const cd_drive_control *c, const double *x, double e);
/* The current limit's frequency reduction (Hz, >= 0) at unlimited frequency f_unlimited: at
 * most max_reduction of it. */
double cd_drive_control_reduction(const cd_drive_control *c, const double *x, double f_unlimited);
/* How far the reduction may go (Hz) at unlimited frequency f_unlimited: to f_min, and at most
 * max_reduction of f_unlimited. */
double cd_drive_control_headroom(const cd_drive_control *c, double f_unlimited, double f_min);
/* Derivatives of the control states: e speed error (rad/s), i_rms motor current (A),
 * headroom = f_unlimited - f_min (Hz). */
void cd_drive_control_rhs(const cd_drive_control *c, const double *x, double e, double i_rms,
                          double headroom, double *dx);

#endif

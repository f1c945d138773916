/* inverter: the voltage-source inverter with scalar U/f control (MODELS.md A3).
 *
 * [inverter] mode = averaged | svpwm chooses how the voltage is made:
 *  - averaged: the reference vector is applied continuously (what makes optimisation fast);
 *  - svpwm: a two-level inverter on a DC link of u_dc_V switches the eight states of svpwm.h;
 *    the reference is sampled once per carrier period (pwm_frequency_Hz) and the run
 *    integrates between the switching edges.
 * Both see the same U/f law: the frequency ramp starts at f_start and rises at ramp_rate_Hz_s
 * to f_ref (or starts at f_ref when that is lower); the voltage amplitude follows U/f = const
 * (plus an optional low-frequency boost) up to the rated frequency and stays at the rated
 * voltage above it (field weakening). The control (drive_control.h) may move the realised
 * frequency away from the ramp, within [f_min_Hz, f_max_Hz].
 */
#ifndef CUTDRIVE_INVERTER_H
#define CUTDRIVE_INVERTER_H

#include <stddef.h>

#include "params.h"

typedef enum { CD_INVERTER_AVERAGED, CD_INVERTER_SVPWM } cd_inverter_mode;

typedef struct cd_inverter {
    cd_inverter_mode mode;
    double f_ref;      /* Hz, set output frequency */
    double f_start;    /* Hz, frequency at switch-on */
    double ramp_rate;  /* Hz/s */
    double f_min, f_max; /* Hz, range of the realised output frequency */
    double f_rated;    /* Hz, end of the constant-U/f range */
    double u_rated;    /* V, phase-voltage peak at f_rated */
    double u_boost;    /* V, low-frequency voltage boost added at 0 Hz, fading to 0 at f_rated */
    double u_dc;       /* V, DC-link voltage */
    double f_pwm;      /* Hz, carrier (modulation) frequency */
    double min_pulse;  /* s, shortest pulse the modulator emits */
    double t_ramp_end; /* s, derived */
    /* the ramp under way: from f_start at t_ramp_start, rising (+1) or falling (-1); a run
     * starts at 0 rising; a new reference set during a run (cd_inverter_retarget) starts another */
    double t_ramp_start, ramp_sign;
    double f_ref_case; /* Hz, the case's f_ref: the speed loop's set speed is for it */
} cd_inverter;

/* Reads [inverter]; u_rated and f_rated default to the motor rating passed in. */
int cd_inverter_load(cd_inverter *inv, cd_params *p, double motor_u_rated, double motor_f_rated,
                     char *err, size_t errlen);
const char *cd_inverter_mode_name(cd_inverter_mode m);
double cd_inverter_ramp_frequency(const cd_inverter *inv, double t); /* Hz, the U/f ramp */
/* A new set frequency f_ref at time t (a co-simulation's input): the ramp runs from where it is
 * at t to f_ref at ramp_rate_Hz_s, up or down. */
void cd_inverter_retarget(cd_inverter *inv, double t, double f_ref);
double cd_inverter_voltage(const cd_inverter *inv, double f_hz);     /* V, phase peak */

#endif

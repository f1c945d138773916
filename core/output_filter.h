/* output_filter: the inverter's output filter (MODELS.md A3), smoothing the voltage the motor
 * sees. Three kinds, chosen in [output filter] kind:
 *   none         the motor sees the inverter voltage;
 *   first_order  an inertial element, tau u_m' = u_inv - u_m (the form of [A]'s model);
 *   lc           series inductor L (resistance r_l) and shunt capacitor C with a series damping
 *                resistor r_c: L i_L' = u_inv - u_m - r_l i_L,  C u_C' = i_L - i_s,
 *                u_m = u_C + r_c (i_L - i_s).
 * States live in the motor's rotating frame (speed w): [u_md, u_mq] for first_order,
 * [i_Ld, i_Lq, u_Cd, u_Cq] for lc. In the switching mode the first-order filter needs no states:
 * its input is constant between switching edges, so its output is an exact exponential
 * (cd_output_filter_step), which the motor model reads as a known input.
 */
#ifndef CUTDRIVE_OUTPUT_FILTER_H
#define CUTDRIVE_OUTPUT_FILTER_H

#include <stddef.h>

#include "params.h"

typedef enum { CD_FILTER_NONE, CD_FILTER_FIRST_ORDER, CD_FILTER_LC } cd_filter_kind;

typedef struct cd_output_filter {
    cd_filter_kind kind;
    double tau_s;              /* first_order */
    double l_H, r_l, c_F, r_c; /* lc */
} cd_output_filter;

/* Reads [output filter]; pwm_hz > 0 checks the filter against the carrier (the corner must lie
 * below it, or the filter would not smooth anything). */
int cd_output_filter_load(cd_output_filter *f, cd_params *p, double pwm_hz, char *err, size_t errlen);
const char *cd_filter_kind_name(cd_filter_kind k);
/* States the filter adds to the ODE (the switching first-order filter adds none). */
int cd_output_filter_n_states(const cd_output_filter *f, int switching);

/* Filter derivatives in the frame rotating at w (rad/s): inverter voltage u_inv[2], motor
 * current i_s[2]; x[] the filter states, dx[] their derivatives; u_m[2] the motor voltage. */
void cd_output_filter_rhs(const cd_output_filter *f, const double *x, const double *u_inv,
                          const double *i_s, double w, double *dx, double *u_m);
/* Motor voltage from the filter states alone (lc: needs i_s for the damping resistor). */
void cd_output_filter_voltage(const cd_output_filter *f, const double *x, const double *i_s, double *u_m);
/* First-order filter output after dt with constant input v (any fixed frame): exact. */
void cd_output_filter_step(const cd_output_filter *f, const double *u0, const double *v, double dt, double *u);

#endif

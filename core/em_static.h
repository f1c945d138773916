/* em_static: machine B's electric motor by its static characteristic (MODELS.md B3):
 *   Me = m1 p U1^2 (R2'/s) / (2 pi f1 [(R1 + R2'/s)^2 + (X1 + X2')^2]),   s = 1 - p w / (2 pi f1)
 * (the Kloss form of the equivalent circuit without the magnetising branch). Section
 * [electric motor]: phases (3), pole_pairs, f_Hz, u_phase_V (the data say which reading of
 * [B]'s 1140 V they take), r1, r2, x1, x2 (ohm).
 */
#ifndef CUTDRIVE_EM_STATIC_H
#define CUTDRIVE_EM_STATIC_H

#include <stddef.h>

#include "params.h"

typedef struct cd_em_static {
    int phases, pole_pairs;
    double f_hz, u_phase, r1, r2, x1, x2;
    double w_sync;          /* rad/s */
    double rated_torque_Nm; /* [electric motor] rated_torque_Nm, for the displacement control */
} cd_em_static;

int cd_em_static_load(cd_em_static *em, cd_params *p, char *err, size_t errlen);
/* Torque (N m), stator current (A RMS) and electrical input power (W) at rotor speed w
 * (rad/s); dtorque_dw may be NULL. */
double cd_em_static_torque(const cd_em_static *em, double w, double *dtorque_dw);
double cd_em_static_current(const cd_em_static *em, double w);
double cd_em_static_input_power(const cd_em_static *em, double w);
/* Breakdown torque m1 p U1^2 / (4 pi f1 (X1 + X2')) (B3, with R1 neglected). */
double cd_em_static_breakdown(const cd_em_static *em);

#endif

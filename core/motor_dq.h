/* motor_dq: double-squirrel-cage induction motor, dq model in a frame rotating at w_k
 * (MODELS.md A2). Six flux-linkage states [Psi_sd, Psi_sq, Psi_w1d, Psi_w1q, Psi_w2d, Psi_w2q];
 * currents follow from the flux-linkage matrix [[M+Ls, M, M], [M, M+Lw1, M], [M, M, M+Lw2]]
 * per axis. Amplitude-invariant transform: dq quantities are phase peak values, so
 * Me = 3/2 p (Psi_sd i_sq - Psi_sq i_sd) and the terminal power is 3/2 (u_d i_d + u_q i_q).
 *
 * Losses where they are (MODELS.md A2), the elements of the steady-state circuit
 * (motor_circuit.h), so that the two agree in steady state:
 *   - iron: a core-loss current i_fe = g(f) u1 drawn at the terminals beside the winding
 *     current, f the frame (supply) frequency. u1 = Rs i_s + j w_k Psi_s is the terminal voltage
 *     the stator flux implies: equal to the terminal voltage in steady state (the circuit's
 *     3 g U^2), and free of the PWM carrier's ripple, which the flux integrates (a conductance on
 *     the switched voltage would charge the carrier's harmonics the fundamental's hysteresis
 *     loss). The core-loss power is what the shunt draws, 3/2 u . i_fe.
 *   - friction and windage: a torque on the rotor (cd_motor_friction_torque), applied by the
 *     machine that owns the rotor's motion.
 *   - stray-load loss: in Rs, said in the motor's data file.
 *
 * Saturation (optional; motor_saturation.h, keys in cd_motor_load): the leakage fluxes
 * psi_k - psi_m = L_k(|i_k|) i_k and the magnetising current i_m = psi_m / M(|psi_m|) with chord
 * inductances along the vectors, so that in steady state (constant magnitudes) the model is the
 * circuit's chord-value fixed point (motor_circuit.h). The fluxes stay the states; the currents
 * come from a 2-D Newton iteration on psi_m (motor_dq.c). The torque keeps its form,
 * 3/2 p psi_s x i_s (the leakage flux is parallel to its current), the Jacobian uses the
 * incremental inductances, the magnetic energy the laws' co-energies. Off, every function is
 * the linear model's, operation for operation.
 */
#ifndef CUTDRIVE_MOTOR_DQ_H
#define CUTDRIVE_MOTOR_DQ_H

#include <stddef.h>

#include "motor_circuit.h"
#include "params.h"

#define CD_MOTOR_N_STATES 6

typedef struct cd_motor_params {
    /* the motor's parameters, as its steady-state circuit has them: pole pairs, the seven
     * circuit parameters (ohm, H) and the loss laws (gc, core_ref_Hz = the rated frequency,
     * core_hysteresis_share, friction_torque_Nm, windage_share) */
    cd_motor_circuit circuit;
    double l_inv[3][3];                   /* inverse flux-linkage matrix, 1/H (from the circuit) */
    int saturates;                        /* circuit.sat has a law on (cd_motor_saturation_on) */
    /* rating (for limits and reports) */
    double rated_power_W, rated_torque_Nm, rated_speed_rad_s, rated_current_A;
    double rated_phase_voltage_peak_V, rated_frequency_Hz, breakdown_torque_Nm;
} cd_motor_params;

/* What the motor does at one instant (derived from state and inputs). */
typedef struct cd_motor_out {
    double i_sd, i_sq;      /* stator winding current, A (peak, dq frame) */
    double i_td, i_tq;      /* terminal current = winding + core-loss current, A (peak) */
    double torque;          /* electromagnetic torque Me, N m */
    double power;           /* terminal electrical power 3/2 u . i_t, W */
    double core_losses;     /* power the core-loss shunt draws, 3/2 u . i_fe, W */
} cd_motor_out;

/* Reads sections [motor] and [motor rating]: the seven circuit parameters, and optionally the
 * losses (gc S per phase, core_hysteresis_share, friction_torque_Nm at the rated speed,
 * windage_share; none by default) and the saturation (ls_sat_share with ls_sat_knee_A, likewise
 * lw1_, lw2_; m_sat_coeff with m_sat_knee_Wb; none by default). 0 or -1 with a message naming
 * file and line. */
int cd_motor_load(cd_motor_params *mp, cd_params *p, char *err, size_t errlen);

/* Flux derivatives for stator voltage (u_d, u_q) in the frame rotating at w_frame (electrical
 * rad/s) with the rotor at w_rotor (mechanical rad/s). psi and dpsi have 6 entries. */
void cd_motor_rhs(const cd_motor_params *mp, const double *psi, double u_d, double u_q,
                  double w_frame, double w_rotor, double *dpsi, cd_motor_out *out);
/* Jacobian pieces: d(dpsi)/d(psi) into jpsi (6x6, column-major, leading dimension ld),
 * d(dpsi)/d(w_rotor) into dw[6], and dMe/dpsi into dtorque[6]. */
void cd_motor_jacobian(const cd_motor_params *mp, const double *psi, double w_frame,
                       double w_rotor, double *jpsi, int ld, double *dw, double *dtorque);
/* Stator winding current (i_sd, i_sq), A, at state psi: the first row of L^-1 per axis. */
void cd_motor_stator_current(const cd_motor_params *mp, const double *psi, double *i_s);
/* d i_s / d psi: di[axis][j] for the six fluxes j (the incremental inverse inductances). */
void cd_motor_stator_current_gradient(const cd_motor_params *mp, const double *psi, double di[2][6]);
/* Terminal current (winding + core-loss shunt), A, at state psi in the frame at w_frame
 * (electrical rad/s); i_s is the winding current at psi. */
void cd_motor_terminal_current(const cd_motor_params *mp, const double *psi, const double *i_s,
                               double w_frame, double *i_t);
/* Friction and windage torque on the rotor at mechanical speed w_rotor, N m (its derivative
 * into *dtorque_dw when not NULL). */
double cd_motor_friction(const cd_motor_params *mp, double w_rotor, double *dtorque_dw);
/* Resistive (copper) losses at state psi, W. */
double cd_motor_copper_losses(const cd_motor_params *mp, const double *psi);
/* Magnetic energy stored in the winding inductances, J (3/2 factor of the amplitude-invariant
 * frame: 3/4 sum over axes of psi^T L^-1 psi). */
double cd_motor_magnetic_energy(const cd_motor_params *mp, const double *psi);

#endif

/* hydraulics: machine B's hydraulic circuit (MODELS.md B4) — the walking unit's constant-power
 * variable pump with pressure cut-off, a 4-way valve, the variable hydraulic motor (HM), and the
 * displacement control that makes the three working modes. Assumptions of [B]: ideal zero-lap
 * spool, orifice area linear in the spool opening, valve friction neglected. Departure: [B]
 * assumes no leakage; the data give each unit a laminar leakage (volumetric efficiency of an
 * axial piston unit, 0 reproduces [B]).
 *
 * States (7): [x_v, v_v, e_p, p_s, p_L, e_m, e_i]
 *   power valve spool  m_v x_v'' = F_a - F_0 - K_v x_v - c_v x_v'   (c_v: the flow forces' damping,
 *                      without which B4's spool would ring for ever)
 *   lever              F_a l_a = p_s A_0 l_b,  l_b = l_b0 e_p: the arm follows the swash plate,
 *                      so the spool balances at p_s e_p = const, i.e. constant power
 *   swash plate        e_p' = -(x_v / x_sat) / t_stroke (servo, rate-limited), e_p in [e_min, 1];
 *                      the cut-off valve overrides it above p_cut, taking e_p to e_min; at rest
 *                      the springs hold e_p = 1 (V_gmax)
 *   pump flow          Q_p = e_p V_gmax n_p            (B4: Q_p = -K_Q n x_p, x_p = l sin th_p)
 *   pump pressure      (V_t / beta_p) p_s' = Q_p - Q_L - Q_relief - C_p p_s
 *   4-way valve        Q_L = K_q x_m sqrt(p_s - p_L)   (the orifice law B4 linearises; x_m = 1)
 *   HM continuity      (V_m / 4 beta_e) p_L' = Q_L - D_m w_m - C_m p_L + Q_makeup,  D_m = e_m D_max
 *   make-up valves     a line below tank pressure draws oil from the tank (anti-cavitation
 *                      check valves, standard on motor circuits; B4 leaves them out): a motor
 *                      that asks more flow than the pump gives idles instead of pulling a vacuum
 *   HM torque          T_m = p_L D_m on the HM's DOF (its inertia, damping and stiffness are
 *                      the drivetrain's)
 *   displacement       a PI law on the EM's torque against thr x its rating (thr = torque_threshold):
 *   control              err = M_e / (thr M_rated) - 1
 *                        e_i' = err / t_control            (integral part, e_i held in [0, 1])
 *                        e_cmd = clamp(e_i + k_p err, 0, 1) (k_p = proportional_gain)
 *                        e_m' = (e_cmd - e_m) / t_servo, rate-limited to 1 / t_stroke_m
 *                      Light load (err < 0) drives e_i and e_cmd to 0: EM alone. Normal load: the
 *                      integral holds the EM at thr x its rating, the HM following the load.
 *                      Heavy load saturates e_cmd at 1. The proportional part moves the HM at
 *                      once on a load step instead of after the integral has built up.
 *
 * Energy (exact for these equations): the pump's hydraulic work p_s Q_p = the HM's work p_L D_m w_m
 * + throttling (valve (p_s - p_L) Q_L, relief p_s Q_relief, make-up -p Q_makeup) + leakage
 * (C_p p_s^2 + C_m p_L^2) + d/dt of the compression energy V_t p_s^2 / 2 beta_p + V_m p_L^2 / 8 beta_e.
 */
#ifndef CUTDRIVE_HYDRAULICS_H
#define CUTDRIVE_HYDRAULICS_H

#include <stddef.h>

#include "params.h"

#define CD_HYDRAULICS_N_STATES 7

enum { CD_HYD_XV, CD_HYD_VV, CD_HYD_EP, CD_HYD_PS, CD_HYD_PL, CD_HYD_EM, CD_HYD_EI };

typedef struct cd_hydraulics {
    /* pump */
    double v_gmax, n_pump, power_set, p_cut, dp_cut, p_relief, k_relief, e_min, t_stroke_p, leak_p;
    /* power valve */
    double m_v, k_v, c_v, f_0, x_sat, gain; /* gain = A_0 l_b0 / l_a */
    /* lines, valve, motor */
    double v_t, beta_p, v_m, beta_m, k_q, d_max, p_max, leak_m;
    /* displacement control */
    double t_control, k_p, t_servo, t_stroke_m, em_rated_torque, threshold; /* threshold: of the rated torque */
} cd_hydraulics;

/* What the circuit does at one instant. */
typedef struct cd_hyd_out {
    double q_pump, q_load, q_relief;   /* m^3/s */
    double q_leak_pump, q_leak_motor;  /* m^3/s, the units' leakage */
    double q_makeup_pump, q_makeup_motor; /* m^3/s drawn from the tank by the check valves */
    double hm_torque, hm_flow;         /* N m; m^3/s through the HM */
    double displacement;               /* m^3/rad */
    double pump_power;                 /* W, hydraulic: p_s Q_p */
    double throttling_power;           /* W, in the valve, the relief and the make-up valves */
    double leakage_power;              /* W, in the pump's and the motor's leakage */
} cd_hyd_out;

/* Reads [pump], [hydraulic motor] and [displacement control]; em_rated_torque from the EM. */
int cd_hydraulics_load(cd_hydraulics *h, cd_params *p, double em_rated_torque, char *err, size_t errlen);
/* State at rest: springs hold the pump at full stroke, no pressure, HM at zero displacement. */
void cd_hydraulics_initial_state(const cd_hydraulics *h, double *x);
/* Derivatives for HM speed w_m (rad/s) and EM torque em_torque (N m). */
void cd_hydraulics_rhs(const cd_hydraulics *h, const double *x, double w_m, double em_torque, double *dx, cd_hyd_out *out);
/* Pressure and flow balance at state x (out only). */
void cd_hydraulics_outputs(const cd_hydraulics *h, const double *x, double w_m, cd_hyd_out *out);
/* Energy stored in the oil's compression at state x, J. */
double cd_hydraulics_compression_energy(const cd_hydraulics *h, const double *x);

#endif

/* motor_circuit: steady state of the double-squirrel-cage induction motor from its per-phase
 * T-equivalent circuit (MODELS.md A2 in sinusoidal steady state; the circuit fitted in O4).
 *
 * At electrical angular frequency w = 2 pi f and slip s, per phase:
 *   Z = Rs + j w Ls + ( j w M || (Rw1/s + j w Lw1) || (Rw2/s + j w Lw2) )
 * with RMS phasors and the phase voltage on the real axis. Torque
 *   Me = 3 p / w * sum_k |I_wk|^2 Rw_k / s
 * equals the steady state of A2's dq model, Me = 3/2 p (Psi_sd i_sq - Psi_sq i_sd), whose
 * amplitude-invariant dq quantities are phase peak values (peak = sqrt(2) * RMS).
 *
 * Losses where they are (MODELS.md A2, "Losses where they are"); the dq model (motor_dq.h)
 * has the same three elements, so the two agree in steady state:
 *   - iron: a core-loss conductance g(f) across the stator terminals (the "simpler" placement
 *     of A2, and the asm_toolkit / Pedra shunt "Rc" that the fit of O4 uses). It adds a current
 *     g U in phase with the voltage and the loss 3 g U^2; it does not change the torque. With
 *     core_ref_Hz > 0 the conductance follows A2's iron-loss law at constant flux,
 *       g(f) = gc [a f_n / f + (1 - a)],  so  P_fe = 3 g U^2 ~ Psi^2 [a f/f_n + (1 - a)(f/f_n)^2]
 *     (a = core_hysteresis_share, f_n = core_ref_Hz, U ~ f Psi); core_ref_Hz = 0 keeps g = gc at
 *     every frequency (the fit's per-unit circuits, evaluated at one frequency only).
 *   - friction and windage: a torque on the rotor, T_fw(w) = T_fw,n [(1 - b) w/w_n +
 *     b (w/w_n)|w/w_n|] (b = windage_share, w_n = friction_ref_speed_rad_s), taken off the shaft:
 *     p_mech = p_airgap (1 - s) - T_fw w. Zero at standstill, so it never moves the locked rotor.
 *   - stray-load loss: a current-squared loss, left in Rs (said in each motor's data file).
 * With gc = 0 and friction_torque_Nm = 0 the circuit is exactly A2's seven-parameter one.
 *
 * Saturation (optional, off by default; the laws in motor_saturation.h): Ls, Lw1, Lw2 fall with
 * their own RMS currents and M with the RMS magnetising flux |E| / w. In sinusoidal steady state
 * every current and flux of the dq model has a constant magnitude, so the dq model's steady
 * state is this circuit with each inductance at its chord value for those magnitudes: the
 * circuit solves that fixed point (cd_motor_circuit_saturated) and evaluates the linear circuit
 * of the chord values. Where every magnitude of the unsaturated solution is below its knee, that
 * solution is the saturated one, exactly (the laws are linear there).
 *
 * Slip may be 0 (no cage current) or negative (generating); s = 1 is locked rotor. Written
 * with Yw = s / (Rw + j s w Lw) so that no 1/s appears. SI units throughout. No allocation,
 * no global state: every function is safe to call from many threads.
 */
#ifndef CUTDRIVE_MOTOR_CIRCUIT_H
#define CUTDRIVE_MOTOR_CIRCUIT_H

#include <stddef.h>

#include "motor_saturation.h"

/* The seven parameters of A2 plus pole pairs and the optional core-loss conductance. */
typedef struct cd_motor_circuit {
    int pole_pairs;
    double rs;  /* stator resistance, ohm */
    double ls;  /* stator leakage inductance, H */
    double m;   /* mutual (magnetising) inductance, H */
    double rw1; /* cage 1 (inner, low resistance, high leakage) resistance, ohm */
    double lw1; /* cage 1 leakage inductance, H */
    double rw2; /* cage 2 (outer, high resistance, low leakage) resistance, ohm */
    double lw2; /* cage 2 leakage inductance, H */
    double gc;  /* core-loss conductance across the terminals at core_ref_Hz, S per phase; 0 = none */
    double core_ref_Hz;           /* f_n of the iron-loss law; 0 = gc at every frequency */
    double core_hysteresis_share; /* a: hysteresis part of the iron loss at f_n, [0, 1] */
    double friction_torque_Nm;    /* T_fw,n: friction and windage torque at w_n, N m; 0 = none */
    double friction_ref_speed_rad_s; /* w_n of the friction law, rad/s (> 0 when T_fw,n > 0) */
    double windage_share;         /* b: part of T_fw,n growing with speed squared, [0, 1] */
    /* saturation (motor_saturation.h): ls, lw1, lw2 and m above are the unsaturated values;
     * all zero (the default) = the linear circuit, evaluated exactly as without this member */
    cd_motor_saturation sat;
} cd_motor_circuit;

/* The loss laws shared by the circuit and the dq model (see above). g(f) in S per phase for
 * f in Hz (|f| below 1e-3 f_n is taken at 1e-3 f_n: no division by zero at standstill). */
double cd_motor_core_conductance(const cd_motor_circuit *c, double f_hz);
/* T_fw(w) in N m at mechanical rotor speed w (rad/s), odd in w; *dtorque_dw (may be NULL)
 * gets its derivative, N m s/rad. */
double cd_motor_friction_torque(const cd_motor_circuit *c, double w, double *dtorque_dw);

/* One operating point. Currents are RMS phasors (real, imaginary parts) relative to the
 * phase voltage on the real axis; powers are three-phase totals. */
typedef struct cd_motor_point {
    double slip;
    double z_re, z_im;        /* input impedance of the seven-parameter circuit, ohm */
    double is_re, is_im;      /* stator winding current, A (excludes the gc branch) */
    double it_re, it_im;      /* terminal current = stator current + gc branch, A */
    double iw1_re, iw1_im;    /* cage 1 current, A */
    double iw2_re, iw2_im;    /* cage 2 current, A */
    double i_terminal;        /* |terminal current|, A RMS */
    double i_stator;          /* |stator current|, A RMS */
    double torque;            /* electromagnetic torque, N m */
    double speed;             /* rotor speed, mechanical rad/s: w (1 - s) / p */
    double p_in;              /* electrical input power, W (3 Re(U conj(I_terminal))) */
    double q_in;              /* reactive input power, var (> 0 when drawing lagging current) */
    double p_airgap;          /* air-gap power, W = torque * w / p */
    double p_mech;            /* shaft power, W = p_airgap (1 - s) - friction and windage */
    double p_cu_stator;       /* 3 Rs |Is|^2, W */
    double p_cu_rotor;        /* 3 sum Rw |Iw|^2, W = s p_airgap */
    double p_core;            /* 3 g(f) U^2, W */
    double p_friction;        /* friction and windage, T_fw x speed, W */
    double shaft_torque;      /* torque - T_fw, N m */
    double power_factor;      /* p_in / |S|; 0 when no current */
    double efficiency;        /* p_mech / p_in when both are positive (motoring), else 0 */
    double ls, lw1, lw2, m;   /* the inductances at this point, H (chord values; = the circuit's
                                 own when it does not saturate) */
} cd_motor_point;

/* 0 when every parameter is finite, rs..lw2 > 0, gc >= 0, the loss laws' shares in [0, 1] and
 * their references >= 0 (> 0 where used), pole_pairs >= 1; otherwise -1 with a message naming
 * the first bad parameter. c borrowed. */
int cd_motor_circuit_check(const cd_motor_circuit *c, char *err, size_t errlen);

/* The linear circuit with the chord inductances of the saturated one at (u_rms, f_hz, slip)
 * (see above): *lin = *c with ls, lw1, lw2, m replaced and no saturation. A circuit without
 * saturation is copied as it is. Returns 0, or -1 when the fixed point was not found to
 * 1e-12 (lin then holds the last iterate). c and lin borrowed; lin may not alias c. */
int cd_motor_circuit_saturated(const cd_motor_circuit *c, double u_rms, double f_hz, double slip,
                               cd_motor_circuit *lin);

/* Warm starts for a saturated circuit evaluated at many nearby points (a slip search, the
 * columns of a difference Jacobian): the last fixed point, its slip and Jacobian, and the fixed
 * point before it (a new slip starts on the line through the two, in ln s). Zero it before the
 * first use (valid = 0: start from the unsaturated solution); one hint per sequence. */
typedef struct cd_motor_sat_hint {
    double tol; /* > 0: the fixed point's tolerance (|residual| in knee units); 0: 1e-14 */
    int valid, prev_valid;
    double slip, slip_prev;
    double z[4], z_prev[4], jac[4][4];
} cd_motor_sat_hint;
/* cd_motor_circuit_eval and cd_motor_circuit_torque started from *hint (updated): the same
 * point to the fixed point's tolerance (hint->tol, 0 = 1e-14 of the knees). hint borrowed. */
void cd_motor_circuit_eval_warm(const cd_motor_circuit *c, double u_rms, double f_hz, double slip,
                                cd_motor_sat_hint *hint, cd_motor_point *out);
double cd_motor_circuit_torque_warm(const cd_motor_circuit *c, double u_rms, double f_hz, double slip,
                                    cd_motor_sat_hint *hint);

/* Full operating point at phase voltage u_rms (V RMS), supply frequency f_hz (> 0) and slip.
 * c and out borrowed; out fully written. */
void cd_motor_circuit_eval(const cd_motor_circuit *c, double u_rms, double f_hz, double slip,
                           cd_motor_point *out);

/* Electromagnetic torque only (the fast path used in searches), N m. */
double cd_motor_circuit_torque(const cd_motor_circuit *c, double u_rms, double f_hz, double slip);

/* Breakdown (pull-out) torque in the IEC 60034-1 sense: the largest torque the motor develops
 * without an abrupt drop in speed, i.e. the first local maximum of torque(slip) met when the
 * slip grows from slip_from (> 0, normally the rated slip) towards 1. When the torque rises all
 * the way to s = 1 the maximum is the locked-rotor torque (*slip_b = 1). A log-spaced scan
 * brackets the maximum and Brent's method refines it (|d ln s| < 1e-8). Returns 0, or -1 when
 * slip_from is not in (0, 1). slip_b, torque_b may be NULL. */
int cd_motor_circuit_breakdown(const cd_motor_circuit *c, double u_rms, double f_hz,
                               double slip_from, double *slip_b, double *torque_b);

/* The largest torque over slips [slip_from, 1] (0 < slip_from < 1): the "maximum torque" of
 * catalogues and the breakdown torque of susantoj/asm_toolkit (calc_pqt.m takes the largest
 * torque of a slip scan up to standstill). It equals the IEC first maximum above for a curve with
 * one hump, and exceeds it when the torque rises again after a dip. Same scan and refinement (a saturated
 * circuit: 24 scan points, their fixed points to 1e-6, compared with each other only; the
 * refinement solves to 1e-14).
 * Returns 0, or -1 when slip_from is not in (0, 1). slip_max, torque_max may be NULL. */
int cd_motor_circuit_max_torque(const cd_motor_circuit *c, double u_rms, double f_hz,
                                double slip_from, double *slip_max, double *torque_max);

/* The log-spaced slips of cd_motor_circuit_max_torque's scan from slip_from, for a linear or a
 * saturated circuit (they differ in the number of points), computed once for a caller that
 * scans many circuits from the same slip (the catalogue fit: one exp per point saved per scan). */
#define CD_MOTOR_SCAN_POINTS_MAX 48
typedef struct cd_motor_scan_grid {
    int n;          /* points */
    double u0, du;  /* ln slip_from and the step in ln s */
    double slip[CD_MOTOR_SCAN_POINTS_MAX];
} cd_motor_scan_grid;

/* Fills g for circuits with (saturated != 0) or without saturation. Returns 0, or -1 when
 * slip_from is not in (0, 1). */
int cd_motor_scan_grid_init(cd_motor_scan_grid *g, double slip_from, int saturated);

/* cd_motor_circuit_max_torque on the grid g (borrowed), to the bit: g must be the grid for c's
 * kind (saturated or not); returns -1 when it is not. */
int cd_motor_circuit_max_torque_on(const cd_motor_circuit *c, double u_rms, double f_hz,
                                   const cd_motor_scan_grid *g, double *slip_max, double *torque_max);

/* The same maximum searched only inside [slip_lo, slip_hi] (0 < lo < hi <= 1): for callers that
 * already know where it is (finite-difference Jacobians). Returns 0, or -1 on a bad bracket. */
int cd_motor_circuit_torque_max_in(const cd_motor_circuit *c, double u_rms, double f_hz,
                                   double slip_lo, double slip_hi, double *slip_b,
                                   double *torque_b);

/* Slip in (0, slip_max] at which the torque equals torque_nm on the stable (rising) branch from
 * s = 0, by bisection refined with the secant rule; slip_max is normally the breakdown slip.
 * Returns 0, or -1 when the torque is not reached on that branch. */
int cd_motor_circuit_slip_at_torque(const cd_motor_circuit *c, double u_rms, double f_hz,
                                    double torque_nm, double slip_max, double *slip);

#endif

/* motor_saturation: the saturation laws of the double-cage motor (MODELS.md A2), shared by the
 * steady-state circuit (motor_circuit.c) and the dq model (motor_dq.c) so that the two agree.
 *
 * Leakage (stator Ls, cage leakages Lw1, Lw2), a function of the winding's own current.
 * At high current the tooth tips and the bridges over the slot openings saturate and the part of
 * the leakage flux that crosses them stops growing; the slot body and the end windings do not
 * saturate. With x = |i| / i_knee and k the saturable share of the unsaturated leakage L_u,
 *   L(i) / L_u = (1 - k) + k N(x),   N(x) = 1 (x <= 1),
 *   N(x) = (2 / pi) [asin(1/x) + (1/x) sqrt(1 - 1/x^2)]   (x > 1),
 * N being the fundamental of a sinusoidal flux clipped at the knee (the describing function of
 * a limiter, Gelb and Vander Velde, "Multiple-input describing functions", 1968): the tooth-tip
 * argument behind the leakage saturation factor of Agarwal and Alger ("Saturation factors for
 * leakage reactance of induction motors", AIEE Trans. PAS 79 (III), 1961) that Boldea and Nasar
 * ("The Induction Machine Handbook", CRC 2002, leakage saturation) use. Saturating all three
 * reactances of the double cage, leakages with their currents and M with the flux, is the model
 * Pedra, Candela and Barrera fitted to 96 motors of 11-90 kW ("Saturation model for squirrel-cage
 * induction motors", Electric Power Systems Research 79, 2009). Properties (tested): exactly
 * linear below the knee; L falls
 * monotonically above it, continuously with its first derivative, to (1 - k) L_u; the leakage
 * flux L(i) i keeps rising (incremental inductance >= (1 - k) L_u > 0), so the current is a
 * single-valued function of the flux.
 *
 * Main flux: M a function of the magnetising flux linkage psi_m, with y = |psi_m| / psi_knee,
 *   M(psi_m) = M_u / (1 + c (y - 1)^2)   (y > 1),   M_u below the knee,
 * i.e. the magnetising current psi_m / M grows as psi_m [1 + c (y - 1)^2]: linear below the knee,
 * continuous with its slope at it, monotone (the magnetising curve i_m(psi_m) rises with a
 * rising slope). Two parameters, the knee and c, as fitted to the L_m(U) curve of the no-load
 * test of IEC 60034-28 (its method 1 measures L_m against the flux).
 *
 * Units: the laws take dimensionless ratios; the circuit gives knees as RMS quantities
 * (cd_motor_circuit: the *_knee_A RMS phase currents, m_knee_Wb an RMS flux linkage E / w),
 * the dq model, whose quantities are peaks, multiplies them by sqrt(2).
 * Every function is pure and re-entrant.
 */
#ifndef CUTDRIVE_MOTOR_SATURATION_H
#define CUTDRIVE_MOTOR_SATURATION_H

/* The saturation of one motor; all zero = the linear motor of A2. */
typedef struct cd_motor_saturation {
    double ls_share, ls_knee_A;   /* stator leakage: saturable share k in [0, 1), knee A RMS */
    double lw1_share, lw1_knee_A; /* cage 1 (inner) leakage, likewise */
    double lw2_share, lw2_knee_A; /* cage 2 (outer) leakage, likewise */
    double m_knee_Wb;             /* main flux: knee, RMS flux linkage (E / w), Wb */
    double m_coeff;               /* main flux: c >= 0 of the law above; 0 = linear */
} cd_motor_saturation;

/* 1 when the leakages are linear (every share 0). Inline: the circuit asks at every point. */
static inline int cd_motor_saturation_leakage_off(const cd_motor_saturation *s)
{
    return !(s->ls_share > 0.0) && !(s->lw1_share > 0.0) && !(s->lw2_share > 0.0);
}
/* 1 when any law is on (a share > 0 or c > 0). */
static inline int cd_motor_saturation_on(const cd_motor_saturation *s)
{
    return !cd_motor_saturation_leakage_off(s) || s->m_coeff > 0.0;
}

/* Leakage law, x = |i| / i_knee >= 0, k the saturable share: */
double cd_sat_leak_ratio(double k, double x);    /* L / L_u */
double cd_sat_leak_slope(double k, double x);    /* d(L i)/di / L_u, incremental over unsaturated */
double cd_sat_leak_coenergy(double k, double x); /* int_0^x (L/L_u)(x') x' dx' (co-energy / (L_u i_knee^2)) */
/* Inverse: the x >= 0 with x L(x)/L_u = y (y >= 0, the leakage flux over L_u i_knee). */
double cd_sat_leak_current(double k, double y);

/* Main-flux law, y = |psi_m| / psi_knee >= 0, c the coefficient: */
double cd_sat_main_ratio(double c, double y);    /* M / M_u */
double cd_sat_main_slope(double c, double y);    /* M_u d i_m / d psi_m: incremental reluctance over unsaturated */
double cd_sat_main_energy(double c, double y);   /* int_0^y (M_u/M)(y') y' dy' (energy / (psi_knee^2 / M_u)) */

#endif

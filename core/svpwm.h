/* svpwm: space-vector pulse-width modulation of a two-level voltage-source inverter
 * (MODELS.md A3). Pure functions: no model state.
 *
 * Switching states are 3-bit leg patterns (bit 2 = leg a, bit 1 = leg b, bit 0 = leg c; 1 =
 * upper switch on): V0 = 000, V1 = 100, V2 = 110, V3 = 010, V4 = 011, V5 = 001, V6 = 101,
 * V7 = 111. Phase voltages are those of a star-connected load with an isolated neutral,
 * va = Udc (Sa - (Sa + Sb + Sc) / 3). The space vector uses the amplitude-invariant Clarke
 * transform, v_alpha = 2/3 (va - vb/2 - vc/2), v_beta = (1/sqrt 3)(vb - vc) (MODELS.md prints the
 * unscaled form; the 2/3 makes the vector's length the phase-voltage peak, as in the motor
 * model), so an active vector has length 2/3 Udc.
 *
 * One modulation period Tm: the reference vector (length U = phase peak, angle theta) is
 * sampled once; sector s = 1..6 holds it between V_s and V_(s+1); the dwell times are
 *   T1 = sqrt3 Tm U / Udc sin(pi/3 - a),  T2 = sqrt3 Tm U / Udc sin(a),  T0 = Tm - T1 - T2
 * (a = angle inside the sector), and the symmetric sequence (centre-aligned carrier)
 *   V0 T0/4 | Va T/2 | Vb T/2 | V7 T0/2 | Vb T/2 | Va T/2 | V0 T0/4
 * with Va, Vb ordered so that each transition switches one leg only (V_s first in odd
 * sectors, V_(s+1) first in even ones). Linear range: U <= Udc / sqrt 3.
 */
#ifndef CUTDRIVE_SVPWM_H
#define CUTDRIVE_SVPWM_H

#define CD_SVPWM_MAX_SEGMENTS 7

typedef struct cd_svpwm_period {
    int sector;              /* 1..6 */
    double t1, t2, t0;       /* s, dwell times of V_s, V_(s+1) and the zero vectors */
    int n_segments;          /* segments of non-zero length, in time order */
    int state[CD_SVPWM_MAX_SEGMENTS];       /* switching state of each segment, 0..7 */
    double duration[CD_SVPWM_MAX_SEGMENTS]; /* s, summing to Tm */
} cd_svpwm_period;

/* Sector of a vector at angle theta (rad, any value): 1..6. */
int cd_svpwm_sector(double theta);
/* The period for a reference of length u (phase peak, V) at angle theta (rad), DC link udc (V),
 * period tm (s). A segment shorter than min_segment_s (a minimum pulse width) is dropped and its
 * time given to the next segment, so the period keeps its length. Returns 0, or -1 when u is outside the linear range. */
int cd_svpwm_plan(double u, double theta, double udc, double tm, double min_segment_s,
                  cd_svpwm_period *out);
/* Phase voltages (V) of switching state s at DC link udc. */
void cd_svpwm_phase_voltages(int s, double udc, double *va, double *vb, double *vc);
/* Space vector (V) of switching state s. */
void cd_svpwm_vector(int s, double udc, double *v_alpha, double *v_beta);

#endif

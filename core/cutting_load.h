/* cutting_load: pick-by-pick load of the cutting heads (MODELS.md A4 and B5).
 *
 * Each pick of the lacing cuts while its angle phi inside the contact arc lies in
 * [0, acos(1 - z / r)] (z web, r pick radius) and its cutting line lies inside the cut layer.
 * Its force is Z = p_k s [k_T k_g k_y (0.25 + 0.018 S h) + 0.1 S_d] (N; p_k MPa, mm) with chip
 * thickness h = 1000 v / (n m) sin(phi) (mm), and the head torque is M_c = sum Z r.
 *
 * Two modelling choices, both documented in data/:
 * - The pick force rises and falls over small entry/exit angles (C1 smoothstep): a real chip
 *   breaks out over a few degrees, and a smooth load lets the stiff integrator follow it
 *   without restarts; the solver's maximum step is tied to the shortest ramp, so no ramp can
 *   be stepped over.
 * - The feed per pick uses the head speed low-pass filtered over feed_filter_s, since the chip
 *   a pick takes was left by the previous pick on its line, not by the instantaneous speed
 *   (the instantaneous speed would feed back as unphysical negative damping).
 * - The chip is capped at max_chip_mm, the reach of a pick out of its holder: a head slowed
 *   to a near stall under a boom that keeps slewing would otherwise meet an unbounded chip.
 *   Below stall_speed_rad_s the forces fade out (C1): a stalled head is held by the rock, the
 *   rock does not drive it backwards.
 * The rock strength of each pass of each pick is scattered by a log-normal factor drawn from
 * a counter-based generator keyed by (seed, pick, pass): reproducible whatever the order in
 * which the solver evaluates the load.
 * It is the head load kind "picks" (cd_head_load_picks, head_load.h), read from [cutting].
 */
#ifndef CUTDRIVE_CUTTING_LOAD_H
#define CUTDRIVE_CUTTING_LOAD_H

#include <stddef.h>
#include <stdint.h>

#include "head_load.h"
#include "params.h"

typedef struct cd_pick {
    int head;         /* index into the head list */
    double radius;    /* m */
    double line_mm;   /* axial position of the cutting line, mm */
    double angle;     /* rad, angular position on the head */
    double spacing;   /* S_i, mm, to the neighbouring cutting line */
    int per_line;     /* m, picks on this cutting line of this head */
    double arc;       /* rad, contact arc acos(1 - z / r) */
    double ramp_in, ramp_out; /* rad */
    int in_layer;     /* cutting line inside the cut layer */
} cd_pick;

typedef struct cd_cutting_load {
    int n_picks;
    cd_pick *picks;
    int n_heads;
    char head_dof[CD_MAX_HEADS][CD_HEAD_NAME_LEN];
    double contact_strength_MPa; /* p_k */
    double rc_MPa;
    double contact_strength_per_rc;
    double k_type, k_geometry, k_angle, dull_area_mm2;
    double web_m, layer_height_m, layer_start_mm, slew_speed_m_s;
    double start_s;        /* cutting starts */
    double feed_filter_s;  /* time constant of the head speed seen by the feed */
    double max_chip_mm;    /* a pick cannot cut deeper than it reaches out of its holder */
    double stall_speed_rad_s; /* below this head speed the pick forces fade out (stall) */
    double strength_cv;    /* coefficient of variation of the per-pass strength */
    double strength_sigma; /* log-normal sigma from strength_cv */
    uint64_t seed;
    double min_ramp_rad;   /* shortest entry/exit ramp among cutting picks */
    /* Per-pick cache of the last pass's strength factor: the draw changes once per pass, the
     * load is evaluated thousands of times per pass. A pure cache (the same value as a fresh
     * draw), so results do not depend on evaluation order. Owned; one case per thread. */
    int64_t *cached_pass;
    double *cached_factor;
    /* The picks whose line is inside the cut layer, in lacing order (the others never cut):
     * the load's loop visits only these. Owned. */
    int n_layer;
    int *layer_pick;
} cd_cutting_load;

/* The head load kind "picks" (head_load.h): a cd_cutting_load read from [cutting] and [rock]. */
extern const cd_head_load_kind cd_head_load_picks;

/* Reads [cutting], [rock] and the lacing CSV (columns head, line_mm, radius_mm, angle_deg). */
int cd_cutting_load_load(cd_cutting_load *cl, cd_params *p, char *err, size_t errlen);
void cd_cutting_load_free(cd_cutting_load *cl);

/* Chip thickness of MODELS.md B5, mm: v in m/s, n in rev/s, m picks per line, phi rad. */
double cd_chip_thickness_mm(double v, double n_rev_s, int m, double phi);
/* Force on one pick, N, for chip thickness h_mm and strength factor s. */
double cd_pick_force(const cd_cutting_load *cl, const cd_pick *pk, double h_mm, double s);
/* Strength factor of pass `pass` of pick `pick` (log-normal, mean 1). */
double cd_strength_factor(const cd_cutting_load *cl, int pick, int64_t pass);

/* Head load torques M_c (N m, opposing rotation) for head angles theta[] (rad, unwrapped),
 * head speeds w[] and feed speeds w_feed[] (rad/s) and the head angles at which cutting began theta_cut[]
 * (a pass only cuts when it enters the arc after that). engaged (may be NULL) receives the
 * number of cutting picks. */
void cd_cutting_load_torques(const cd_cutting_load *cl, const double *theta, const double *w,
                             const double *w_feed, const double *theta_cut, double *torque, int *engaged);

#endif

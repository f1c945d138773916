/* head_load: the load torque on the cutting heads, one seam for every machine (MODELS.md A4,
 * B5, and the prescribed loads of [B]).
 *
 * A case's head load is the sum of its terms; each term is one kind of load, a table of
 * operations (cd_head_load_kind) registered in head_load.c:
 *   picks   [cutting] + [rock]: pick by pick (cutting_load.c)
 *   step    [load profile] kind = step: initial_Nm until at_s, then final_Nm, and back to
 *           initial_Nm at end_s when given (load_profile.c)
 *   csv     [load profile] kind = csv: a torque series, columns t_s and torque_Nm, linear
 *           between rows (load_profile.c)
 * Machine A's older [load step] head_torque_Nm, start_s, end_s still reads, as the step
 * 0 -> head_torque_Nm at start_s (back to 0 at end_s). A pick load and a profile add: a shock on
 * top of cutting is [cutting] plus a [load profile].
 *
 * A prescribed torque is the total over the heads, shared equally. Like the pick forces it
 * fades out (C1) as a head stalls below stall_speed_rad_s: a cutting load resists motion, it
 * does not drive a stalled head backwards.
 *
 * The machine gives the heads' motion and asks for their torques, for the times the load jumps
 * (the solver restarts there) and for the start of cutting; it integrates one feed-speed state
 * per head when the load needs them (n_feed_states). It never asks which kinds it holds.
 */
#ifndef CUTDRIVE_HEAD_LOAD_H
#define CUTDRIVE_HEAD_LOAD_H

#include <stddef.h>

#include "coupling_input.h"
#include "params.h"

#define CD_MAX_HEADS 4
#define CD_HEAD_NAME_LEN 32
#define CD_HEAD_LOAD_MAX_TERMS 4

/* The heads' motion at one evaluation, physical coordinates. */
typedef struct cd_head_motion {
    double theta[CD_MAX_HEADS];  /* head angles, rad, unwrapped */
    double w[CD_MAX_HEADS];      /* head speeds, rad/s */
    double w_feed[CD_MAX_HEADS]; /* head speeds seen by the feed (the feed-speed states), rad/s */
    const double *theta_cut;     /* head angles when cutting began, NaN before (borrowed) */
} cd_head_motion;

/* What a term tells the whole load about itself (cd_head_load_kind.traits). */
typedef struct cd_head_load_traits {
    int n_heads;                                 /* heads it names (0: it loads the machine's) */
    char head_dof[CD_MAX_HEADS][CD_HEAD_NAME_LEN];
    const char *heads_section;                   /* where it named them, for messages */
    double feed_filter_s;  /* > 0: it needs a feed-speed state per head, with this time constant */
    double cut_start_s;    /* it cuts rock from this time (INFINITY: it does not) */
    double cut_rate_m3_s;  /* rock volume cut per second (NaN: none) */
    double min_ramp_rad;   /* shortest rise of its torque in head angle (INFINITY: none) */
    double rock_seed;      /* the seed of its rock-strength scatter (NaN: it has none): replicates vary it */
    /* per head (in head_dof's order): the pick entries into the rock per revolution, the
     * distinct angles of the picks in the cut layer (0: no picks), an excitation order of the
     * Campbell diagram */
    int pick_passes[CD_MAX_HEADS];
} cd_head_load_traits;

/* One kind of head load. data is the term's own struct (allocated by read, owned by the term). */
typedef struct cd_head_load_kind {
    const char *name;        /* as [load profile] kind names it */
    const char *description; /* for the machine's one-line description */
    /* reads the kind from section (0, or -1 with err naming the file, section and key) */
    int (*read)(cd_params *p, const char *section, void **data, char *err, size_t errlen);
    void (*free)(void *data);
    void (*traits)(const void *data, cd_head_load_traits *tr);
    /* adds its torque on each of the n_heads heads (N m, opposing rotation) and its engaged
     * picks; called from the right-hand side, so no allocation */
    void (*add_torques)(const void *data, double t, int n_heads, const cd_head_motion *hm, double *torque,
                        int *engaged);
    /* the total torque it prescribes at t on heads that turn: the operating point a run may
     * start from (NULL: none, as for the picks, whose load follows the motion) */
    double (*prescribed)(const void *data, double t);
    /* the times at which its torque jumps, up to max of them; the count (NULL: it never jumps) */
    int (*jump_times)(const void *data, double *times, int max);
    /* the quantities of the term a co-simulation may set during a run (coupling_input.h):
     * n_inputs of them (0: none), read and set by index (set: a value inside the input's range) */
    int n_inputs;
    const cd_input_def *inputs;
    double (*get_input)(const void *data, int i);
    void (*set_input)(void *data, int i, double value);
} cd_head_load_kind;

typedef struct cd_head_load {
    int n_terms;
    const cd_head_load_kind *kind[CD_HEAD_LOAD_MAX_TERMS];
    void *data[CD_HEAD_LOAD_MAX_TERMS];
    int n_heads;                                 /* the loaded heads, in order */
    char head_dof[CD_MAX_HEADS][CD_HEAD_NAME_LEN];
    const char *heads_section;                   /* the section that named them */
    int n_feed_states;                           /* 0 or n_heads */
    double feed_filter_s;
    double cut_start_s, cut_rate_m3_s, min_ramp_rad;
    double rock_seed;                            /* NaN: no term scatters the rock */
    int pick_passes[CD_MAX_HEADS];               /* the terms' pick_passes, summed per head */
    /* a torque a co-simulation adds (input head.torque_Nm): the total over the heads, N m
     * opposing rotation, shared equally; 0 unless set. No stall fade: a coupled model that
     * loads the head owns its own stall behaviour. */
    double coupled_torque_Nm;
    /* run state (cd_head_load_begin_run) */
    int cutting;
    double theta_cut[CD_MAX_HEADS];
} cd_head_load;

/* Reads the terms present in p. default_head names the head DOF of a machine with one head
 * (borrowed; NULL: the load must name its heads). 0, or -1 with err; on error nothing is held. */
int cd_head_load_build(cd_head_load *hl, cd_params *p, const char *default_head, char *err, size_t errlen);
void cd_head_load_free(cd_head_load *hl);

/* The head torques (N m, opposing rotation, one per head) for the motion (hm->theta_cut is set
 * here) at t, and the engaged picks (engaged may be NULL). */
void cd_head_load_torques(const cd_head_load *hl, double t, cd_head_motion *hm, double *torque, int *engaged);
/* The total prescribed torque at t on turning heads (a run's starting operating point). */
double cd_head_load_prescribed(const cd_head_load *hl, double t);

/* Run state: theta are the head angles at the start of the run (cutting begins at once when
 * it starts at t <= 0). */
void cd_head_load_begin_run(cd_head_load *hl, const double *theta);
/* Cutting starts at head angles theta (a run that begins mid-cut). */
void cd_head_load_start_cutting(cd_head_load *hl, const double *theta);
/* The heads' mean angle turned since cutting started at head angles theta (rad; 0 before the
 * cut): what a run that ends on [cutting] revolutions counts. */
double cd_head_load_turned(const cd_head_load *hl, const double *theta);
/* The first load event after t (INFINITY: none). */
double cd_head_load_next_event(const cd_head_load *hl, double t);
/* At t: CD_EVENT_RESTART when the load jumps, CD_EVENT_CUT_STARTED (and the cut recorded at
 * head angles theta) when cutting starts. */
int cd_head_load_event(cd_head_load *hl, double t, const double *theta);

/* The load's co-simulation inputs: head.torque_Nm (coupled_torque_Nm), then each term's. */
int cd_head_load_n_inputs(const cd_head_load *hl);
const cd_input_def *cd_head_load_input(const cd_head_load *hl, int i); /* NULL out of range */
double cd_head_load_get_input(const cd_head_load *hl, int i);
/* Sets input i (its range checked by the caller): CD_EVENT_RESTART, the load jumps. */
int cd_head_load_set_input(cd_head_load *hl, int i, double value);

/* "pick-by-pick load", "prescribed load profile", or the terms joined by " + ". */
void cd_head_load_describe(const cd_head_load *hl, char *buf, size_t buflen);

/* For the kinds: reads a head DOF list (names separated by commas or spaces) from key of
 * section into tr (tr->heads_section = section). 0 read, 1 no such key, -1 error. */
int cd_head_load_read_heads(cd_params *p, const char *section, const char *key, cd_head_load_traits *tr,
                            char *err, size_t errlen);
/* For the kinds: a prescribed total torque shared over the heads, faded out as each stalls. */
void cd_head_load_share(double total, double stall_speed_rad_s, int n_heads, const cd_head_motion *hm, double *torque);

#endif

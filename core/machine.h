/* machine: the one interface the run loop (case_stepping.c) and the metrics see, over the machines of
 * MODELS.md. A machine is a table of operations (cd_machine_ops) registered under its
 * [machine] kind in machine.c: inverter (machine A, the R-130's inverter-fed drive; the
 * default; machine_a_ops.c) | hybrid (machine B, the electro-hydraulic hybrid drive;
 * machine_b_ops.c). Nothing here branches on the kind: a third machine adds its own files and
 * one line of the registry.
 */
#ifndef CUTDRIVE_MACHINE_H
#define CUTDRIVE_MACHINE_H

#include <stddef.h>

#include "coupling_input.h"
#include "cutdrive.h"
#include "event.h"
#include "head_load.h"
#include "params.h"

struct cd_metrics;

/* Where the run's metrics find their signals (-1: the machine has no such signal) and which
 * quadrature is the electrical input. */
typedef struct cd_metric_map {
    int frequency, motor_torque, rotor_speed, head_speed, head_load, ia, ib, ic;
    int electrical_power, mechanical_power, kinetic, spring, magnetic, filter_energy;
    int smooth_power[2];   /* power signals integrated on the output grid (-1 unused) */
    int quad_electrical;   /* index of the electrical input among the exact integrals */
} cd_metric_map;

typedef struct cd_machine cd_machine;

/* The operations of one kind of machine. impl is the machine's own struct (ops->size bytes,
 * zeroed, owned by the cd_machine). Callbacks follow cd_ode's return rule (0 ok, < 0 fatal). */
typedef struct cd_machine_ops {
    const char *kind;   /* its [machine] kind */
    size_t size;        /* sizeof its struct */
    int (*build)(void *impl, cd_params *p, char *err, size_t errlen);
    /* fills the run loop's view of it (cd_machine's fields below ops and impl) */
    void (*publish)(void *impl, cd_machine *view);
    void (*free)(void *impl);
    void (*initial_state)(const void *impl, double *y);
    int (*atol)(const void *impl, cd_params *p, double *atol, char *err, size_t errlen);
    int (*rhs)(double t, const double *y, double *ydot, void *impl);
    int (*jac)(double t, const double *y, const double *ydot, double *jac, int ld, void *impl);
    int (*quad)(double t, const double *y, double *q, void *impl);
    void (*begin_run)(void *impl, const double *y0);
    double (*next_event)(const void *impl, double t);
    int (*event)(void *impl, double t, const double *y);           /* CD_EVENT_* */
    void (*signals)(void *impl, double t, const double *y, double *sig);
    /* stall protection on each output sample's signals: 1 = tripped (reason in why); NULL: none */
    int (*check_trip)(void *impl, double t, const double *sig, char *why, size_t whylen);
    void (*start_cutting)(void *impl, const double *y);
    /* the heads' mean angle turned since cutting started, rad (0 before): the run's end when it
     * ends on [cutting] revolutions (a root of the solver, so it is called inside steps) */
    double (*heads_turned)(const void *impl, const double *y);
    void (*describe)(const void *impl, char *buf, size_t buflen);
    int (*has_extra_key)(const void *impl, const char *key);
    /* the summary's energy fields and the machine's own figures (cd_summary_add_extra) */
    void (*finish_summary)(const void *impl, const struct cd_metrics *mt, cd_summary *s);
    /* the inputs a co-simulation may set during a run (coupling_input.h): their count, each
     * one's definition and value, and set (a value inside the definition's range, at run time
     * t): CD_EVENT_RESTART when the right-hand side jumps or kinks there */
    int (*n_inputs)(const void *impl);
    const cd_input_def *(*input)(const void *impl, int i);
    double (*get_input)(const void *impl, int i);
    int (*set_input)(void *impl, int i, double value, double t);
} cd_machine_ops;

extern const cd_machine_ops cd_machine_a_ops, cd_machine_b_ops;

struct cd_machine {
    const cd_machine_ops *ops;
    void *impl;
    /* the view the run loop and the metrics read (published by the machine) */
    int n_states, n_signals, n_quad;
    char (*state_name)[48];
    const char **state_unit;
    char (*signal_name)[48];
    const char **signal_unit;
    cd_metric_map map;
    double t_cut;          /* cutting starts (INFINITY: never) */
    double f_min_Hz;       /* lowest electrical frequency (sizes the RMS window) */
    double w_startup;      /* rotor speed that counts as "set speed reached", before tolerance */
    double cut_rate_m3_s;  /* rock volume cut per second (NaN: no cutting) */
    double min_ramp_rad;   /* shortest pick ramp (INFINITY: no pick load) */
    double rock_seed;      /* the seed of the rock-strength scatter (NaN: none): replicates vary it */
    int quad_jumps;        /* the exact integrals' integrands jump between steps (cd_ode) */
    /* the machine's drivetrain, whose block (drivetrain.h's layout) is states 0 .. 2 n_dof - 1:
     * what the modal analysis reads (modes.h); borrowed from impl */
    const struct cd_drivetrain *drivetrain;
    /* its loaded heads: their DOFs in the drivetrain and their pick passes per revolution
     * (cd_head_load_traits.pick_passes; 0: no picks) */
    int n_heads, head_dof[CD_MAX_HEADS], pick_passes[CD_MAX_HEADS];
};

int cd_machine_build(cd_machine *m, cd_params *p, char *err, size_t errlen);
void cd_machine_free(cd_machine *m);
void cd_machine_initial_state(const cd_machine *m, double *y);
int cd_machine_atol(const cd_machine *m, cd_params *p, double *atol, char *err, size_t errlen);
/* cd_ode callbacks; self is the cd_machine */
int cd_machine_rhs(double t, const double *y, double *ydot, void *self);
int cd_machine_jac(double t, const double *y, const double *ydot, double *jac, int ld, void *self);
int cd_machine_quad(double t, const double *y, double *q, void *self);
void cd_machine_begin_run(cd_machine *m, const double *y0);
double cd_machine_next_event(const cd_machine *m, double t);
/* CD_EVENT_RESTART | CD_EVENT_CUT_STARTED */
int cd_machine_event(cd_machine *m, double t, const double *y);
void cd_machine_signals(cd_machine *m, double t, const double *y, double *sig);
/* Stall protection, once per output sample with that sample's signals: 1 when the drive trips
 * at t (the reason in why), else 0. */
int cd_machine_check_trip(cd_machine *m, double t, const double *sig, char *why, size_t whylen);
/* The heads' mean angle turned since cutting started, rad (0 before the cut). */
double cd_machine_heads_turned(const cd_machine *m, const double *y);
/* Marks cutting started at y (for cd_case_start_cutting). */
void cd_machine_start_cutting(cd_machine *m, const double *y);
/* One line naming the drive's configuration. */
void cd_machine_describe(const cd_machine *m, char *buf, size_t buflen);
/* 1 when key is one of the machine's own summary figures (cd_summary.extra). */
int cd_machine_has_extra_key(const cd_machine *m, const char *key);
/* The summary's energy fields from the exact integrals and the grid integrals of the metrics,
 * and the machine's own figures into s->extra. */
void cd_machine_finish_summary(const cd_machine *m, const struct cd_metrics *mt, cd_summary *s);

/* The machine's co-simulation inputs (cd_machine_ops.n_inputs ...): 0 when it has none. */
int cd_machine_n_inputs(const cd_machine *m);
const cd_input_def *cd_machine_input(const cd_machine *m, int i); /* NULL out of range */
double cd_machine_get_input(const cd_machine *m, int i);
/* Sets input i at run time t (the value inside its range): CD_EVENT_* flags. */
int cd_machine_set_input(cd_machine *m, int i, double value, double t);

/* For the machines' finish_summary: appends a machine figure to s->extra. 0, or -1 when the
 * summary already holds CD_SUMMARY_MAX_EXTRA of them (the caller's machine lists too many).
 * A machine lists at most CD_SUMMARY_MACHINE_EXTRA: the rest is the run's own (case_stepping.c). */
int cd_summary_add_extra(cd_summary *s, const char *key, double v);

#endif

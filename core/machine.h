/* machine: the one interface the run loop (case.c) and the metrics see, over the two machines
 * of MODELS.md: [machine] kind = inverter (machine A, the R-130's inverter-fed drive; the
 * default) | hybrid (machine B, the electro-hydraulic hybrid drive).
 */
#ifndef CUTDRIVE_MACHINE_H
#define CUTDRIVE_MACHINE_H

#include <stddef.h>

#include "cutdrive.h"
#include "machine_a.h"
#include "machine_b.h"
#include "params.h"

typedef enum { CD_MACHINE_A, CD_MACHINE_B } cd_machine_kind;

/* Where the run's metrics find their signals (-1: the machine has no such signal) and which
 * quadrature is the electrical input. */
typedef struct cd_metric_map {
    int frequency, motor_torque, rotor_speed, head_speed, head_load, ia, ib, ic;
    int electrical_power, mechanical_power, kinetic, spring, magnetic, filter_energy;
    int smooth_power[2];   /* power signals integrated on the output grid (-1 unused) */
    int quad_electrical;   /* index of the electrical input among the exact integrals */
} cd_metric_map;

typedef struct cd_machine {
    cd_machine_kind kind;
    cd_machine_a a;
    cd_machine_b b;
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
    int quad_jumps;        /* the exact integrals' integrands jump between steps (cd_ode) */
} cd_machine;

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
/* Marks cutting started at y (for cd_case_start_cutting). */
void cd_machine_start_cutting(cd_machine *m, const double *y);
/* One line naming the drive's configuration. */
void cd_machine_describe(const cd_machine *m, char *buf, size_t buflen);
/* 1 when key is one of the machine's own summary figures (cd_summary.extra). */
int cd_machine_has_extra_key(const cd_machine *m, const char *key);
/* Energy fields of the summary from the exact integrals q (n_quad) and the trapezoidal
 * integrals of map.smooth_power; machine-specific keys into s->extra. */
struct cd_metrics;
void cd_machine_finish_summary(const cd_machine *m, const struct cd_metrics *mt, cd_summary *s);

#endif

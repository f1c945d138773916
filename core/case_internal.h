/* case_internal: the case's own struct (struct cd_case, the run under way in it) and what the
 * files that make up the case share: case.c (loading, the case's accessors, its co-simulation
 * inputs), case_stepping.c (the run loop: cd_case_begin, cd_case_advance, cd_case_finish),
 * case_linearise.c (its Jacobian and linearisations).
 * Included by those files only: the studies (and case_bundle.c) read a case through cutdrive.h
 * and case_view.h, never its fields (as Lua's lstate.h beside lua.h). */
#ifndef CUTDRIVE_CASE_INTERNAL_H
#define CUTDRIVE_CASE_INTERNAL_H

#include <math.h>
#include <stddef.h>

#include "cutdrive.h"
#include "machine.h"
#include "metrics.h"
#include "params.h"
#include "run_end.h"
#include "solver.h"
#include "trace.h"

/* The run's output grid. A run that ends on equal work ends between two grid times: on a root
 * (revolutions) or at the time its volume is cut, with one more sample there. */
typedef struct run_plan {
    double t_cut, t_end;
    long n_samples;
    int final_sample; /* 1: one more sample at t_end, after the grid's last */
    int on_root;      /* 1: the run ends where the heads have turned end.revolutions */
} run_plan;

/* A run under way: what cd_case_run keeps between its output samples, kept in the case so that
 * the run can also be advanced piece by piece (cd_case_begin, cd_case_advance, cd_case_finish:
 * the stepping API of cutdrive.h, which cd_case_run is made of). */
typedef struct run_state {
    int begun;           /* cd_case_begin ran and cd_case_finish has not */
    run_plan pl;
    cd_ode ode;
    cd_solver *s;
    cd_trace *tr;
    double wall_t0, window_from, t_now, t_sample; /* t_sample: the latest output sample's time */
    double energy[16];
    long k;              /* the next output sample */
    int ended, ended_on_root;
    cd_status status;    /* CD_OK while the run may go on */
    char err[512];       /* why it stopped, when it failed */
    /* the signals over the output samples of the latest cd_case_advance (n_signals + 1: the
     * RMS current last) */
    double *step_sum, *step_min, *step_max;
    long step_n;
    int step_stats; /* 0 in cd_case_run's own advance: nobody asks for them, and they cost a
                       sixth of the sampling's instructions */
} run_state;

struct cd_case {
    cd_params *params;
    cd_machine machine;
    cd_solver_settings solver;
    double *atol;
    /* duration_s: the planned end (end.t_end: a revolutions run's cap) */
    double duration_s, sample_dt, startup_tol, ramp_steps, metrics_from;
    cd_run_end end;
    cd_replicate_rule rule; /* [uncertainty] */
    double balance_tol; /* [checks] energy_balance_tol: the largest accepted imbalance, a fraction */
    double stall_speed; /* [checks] stall_head_speed_rad_s: a cutting head slower than this has stalled, rad/s */
    double *signal_mean; /* per-signal means of the last run */
    double *y, *sig;     /* run workspaces: state and signals */
    cd_metrics metrics;
    run_state run;       /* the run under way (cd_case_begin .. cd_case_finish) */
    double *input_start; /* each co-simulation input's value as the case gives it */
};

/* The start of the metrics window: [run] metrics_from_s, else the start of cutting when the run
 * cuts, else 0. */
static inline double cd_case_metrics_start(const cd_case *c)
{
    double t_cut = c->machine.t_cut;
    return !isnan(c->metrics_from) ? c->metrics_from : t_cut < c->duration_s ? t_cut : 0.0;
}

/* Drops what the run under way holds (its solver, its trace: closed with `failure` as its last
 * comment, NULL for none) and marks it not begun; a failure to close the trace sets the run's
 * status to CD_ERR_IO with its reason in err (case_stepping.c). */
void cd_case_run_release(cd_case *c, const char *failure, char *err, size_t errlen);

#endif

/* solver: the CVODE driver. One adapter maps N_Vector to double *, so models never see
 * SUNDIALS types. Each solver owns its SUNContext, CVODE memory, vectors and linear solver
 * (thread-safe when each task has its own solver).
 *
 * Model callback return rule (as CVRhsFn): 0 ok, > 0 recoverable (CVODE retries with a smaller
 * step), < 0 fatal.
 */
#ifndef CUTDRIVE_SOLVER_H
#define CUTDRIVE_SOLVER_H

#include <stddef.h>

#include "params.h"

typedef struct cd_ode {
    int n;
    int (*rhs)(double t, const double *y, double *ydot, void *user);
    /* Dense Jacobian d(ydot)/dy, column-major with leading dimension ld, zeroed on entry.
     * NULL: CVODE's difference quotients. */
    int (*jac)(double t, const double *y, const double *ydot, double *jac, int ld, void *user);
    /* Optional quadratures q' = quad(t, y) (n_quad of them, from 0 at t0): integrals such as
     * energies, integrated with the steps of y but outside the Newton system. n_quad = 0 for
     * none. */
    int n_quad;
    int (*quad)(double t, const double *y, double *qdot, void *user);
    void *user; /* borrowed */
    /* 1: the quadratures join the error test with an absolute tolerance per step
     * ([solver] atol_energy_J) and no relative one. For integrands that the states' steps do
     * not resolve (a switching inverter's pulse-train power with no smoothing filter): a
     * relative tolerance is relative to the integral so far, which lets each step's error
     * grow with it (the no-filter PWM start-up's terminal energy came out 3.5 % high at rtol
     * 1e-5). 0: outside the error test (smooth integrands: the steps of y suffice). */
    int quad_error_control;
    /* Optional: the integration stops where g = root(t, y) first rises through zero (CVODE's
     * root finding on its interpolant, so the time is found to rounding, not to a step). NULL:
     * none. root_user is passed to it (borrowed). For an end that depends on the state (the
     * heads' revolutions), not on time. */
    int (*root)(double t, const double *y, double *g, void *root_user);
    void *root_user;
} cd_ode;

/* bdf, adams: CVODE's multistep methods; esdirk: an L-stable singly diagonally implicit
 * Runge-Kutta method of ARKODE's ARKStep (solver_ark.h), the table chosen by esdirk_table. */
typedef enum { CD_METHOD_BDF, CD_METHOD_ADAMS, CD_METHOD_ESDIRK } cd_method;
/* sparse: LU on the Newton matrix's pattern (sparse_lu.h); dense: the project's dense LU
 * (fast_kernels.h); sundials_dense, band: SUNDIALS' own (Debian's library: -O0). */
typedef enum { CD_LINSOL_FAST_DENSE, CD_LINSOL_SUNDIALS_DENSE, CD_LINSOL_SUNDIALS_BAND, CD_LINSOL_SPARSE } cd_linsol;

typedef struct cd_solver_settings {
    cd_method method;
    int max_order;         /* bdf and adams */
    int esdirk_table;      /* esdirk: the index of its table in cd_esdirk_table_name */
    double rtol;
    double atol_energy;    /* J per step, for quadratures under error control (cd_ode) */
    cd_linsol linear_solver;
    int analytic_jacobian; /* use cd_ode.jac when given */
    long max_steps;        /* per output interval, CVODE's mxstep */
    long step_budget;      /* total internal steps allowed for a run (0: unlimited) */
    double nonlin_coef;    /* Newton's convergence test as a share of the error test (0: CVODE's 0.1) */
    double wall_budget_s;  /* wall time allowed for a run (0: unlimited) */
    double hmax;           /* s, 0: none */
    double hmin;           /* s, 0: CVODE's default */
    int band_width;        /* half-bandwidth for the band solver */
    int setup_every;       /* most steps between Newton matrix set-ups (0: CVODE's 20) */
} cd_solver_settings;

typedef struct cd_solver_stats {
    long steps, rhs_evals, lin_setups, jac_evals, nonlin_iters, nonlin_fails, err_fails, reinits;
    int last_order;
    double last_step, wall_s;
} cd_solver_stats;

typedef struct cd_solver cd_solver;

/* Defaults, then [solver] keys: method = bdf|adams|esdirk, max_order, esdirk_table, rtol, atol_energy_J, linear_solver =
 * sparse|dense|sundials_dense|band, jacobian = analytic|difference, max_steps, step_budget,
 * wall_budget_s, hmax_s, hmin_s, band_width, setup_every_steps, newton_tolerance. */
void cd_solver_defaults(cd_solver_settings *s);
int cd_solver_settings_load(cd_solver_settings *s, cd_params *p, char *err, size_t errlen);
const char *cd_method_name(cd_method m);
/* ARKODE's name of esdirk table i without its ARKODE_ prefix (ESDIRK547L2SA2_7_4_5), NULL past
 * the last. */
const char *cd_esdirk_table_name(int i);
const char *cd_linsol_name(cd_linsol l);

/* atol[n] per-state absolute tolerances (copied). */
cd_solver *cd_solver_create(const cd_ode *ode, const cd_solver_settings *set, const double *atol,
                            double t0, const double *y0, char *err, size_t errlen);
void cd_solver_destroy(cd_solver *s); /* NULL is a no-op */
/* Integrates to tout (never past tstop when tstop is finite) and writes y(tout).
 * 0 ok; 1 stopped earlier at the root of cd_ode.root (y is y there, cd_solver_time its time);
 * < 0 failure with the reason in err. */
int cd_solver_advance(cd_solver *s, double tout, double tstop, double *y, char *err, size_t errlen);
/* The time the last cd_solver_advance reached. */
double cd_solver_time(const cd_solver *s);
/* Restarts at (t, y): for a known kink of the inputs. */
int cd_solver_reinit(cd_solver *s, double t, const double *y, char *err, size_t errlen);
int cd_solver_set_hmax(cd_solver *s, double hmax);
/* The quadratures at the time the last cd_solver_advance returned (q[n_quad]); 0 before any step. */
void cd_solver_get_quad(cd_solver *s, double *q);
void cd_solver_get_stats(const cd_solver *s, cd_solver_stats *st);

#endif

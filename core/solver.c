/* solver: CVODE driver (see solver.h). The only file of the core that sees SUNDIALS types. */
#include "wall_clock.h"
#include "solver.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <cvodes/cvodes.h> /* CVODE plus quadratures (the run integrates its energy flows) */
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_band.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "fast_kernels.h"
#include "solver_ark.h"
#include "sparse_lu.h"

struct cd_solver {
    cd_ark *ark; /* method = esdirk: ARKStep runs it (solver_ark.c) and the CVODE fields stay unused */
    cd_ode ode;
    cd_solver_settings set;
    SUNContext ctx;
    void *cvode;
    N_Vector y, atol, q;
    int q_fresh; /* no step since the quadratures (re)started: s->q holds their values */
    SUNMatrix A;
    SUNLinearSolver LS;
    double *jac_work; /* dense n x n buffer for the band solver's Jacobian */
    long reinits;
    double wall_s, t_reached;
    cd_solver_stats before_reinit; /* CVodeReInit zeroes CVODE's counters: keep the sum here */
    char msg[256]; /* last CVODE error message */
};

static double now_s(void) { return cd_wall_clock_s(); }

void cd_solver_defaults(cd_solver_settings *s)
{
    memset(s, 0, sizeof *s);
    s->method = CD_METHOD_BDF;
    s->max_order = 3; /* measured on machine A: see data/r130/machine.ini */
    s->esdirk_table = 0;
    s->rtol = 1e-5;
    s->atol_energy = 1e-3; /* measured: no-filter PWM start-up balance 2e-4 (1e-2 J: 9e-3) */
    s->linear_solver = CD_LINSOL_SPARSE; /* issue 20: a fifth of dense LU's instructions */
    s->analytic_jacobian = 1;
    s->max_steps = 20000;
    s->band_width = 0;
}

const char *cd_method_name(cd_method m)
{
    return m == CD_METHOD_ADAMS ? "adams" : m == CD_METHOD_ESDIRK ? "esdirk" : "bdf";
}

/* ARKODE 5.4's L-stable diagonally implicit tables of order 3 to 5 (arkode_butcher_dirk.h) */
static const char *const esdirk_tables[] = {
    "ESDIRK547L2SA2_7_4_5", "ESDIRK547L2SA_7_4_5", "ARK548L2SA_DIRK_8_4_5", "ARK548L2SAb_DIRK_8_4_5",
    "KVAERNO_7_4_5", "ESDIRK436L2SA_6_3_4", "ESDIRK43I6L2SA_6_3_4", "QESDIRK436L2SA_6_3_4", "ESDIRK437L2SA_7_3_4",
    "ARK436L2SA_DIRK_6_3_4", "ARK437L2SA_DIRK_7_3_4", "SDIRK_5_3_4", "KVAERNO_5_3_4", "ESDIRK324L2SA_4_2_3",
    "ESDIRK325L2SA_5_2_3", "ESDIRK32I5L2SA_5_2_3", "ARK324L2SA_DIRK_4_2_3", NULL};

const char *cd_esdirk_table_name(int i)
{
    return i >= 0 && i < (int)(sizeof esdirk_tables / sizeof esdirk_tables[0]) ? esdirk_tables[i] : NULL;
}

const char *cd_linsol_name(cd_linsol l)
{
    switch (l) {
    case CD_LINSOL_FAST_DENSE: return "dense";
    case CD_LINSOL_SUNDIALS_DENSE: return "sundials_dense";
    case CD_LINSOL_SUNDIALS_BAND: return "band";
    case CD_LINSOL_SPARSE: return "sparse";
    }
    return "?";
}

/* A step count: a whole number in [lo, 1e12] (larger is no budget at all and would overflow). */
static int check_count(cd_params *p, const char *key, double v, double lo, char *err, size_t errlen)
{
    if (v != floor(v) || v < lo || v > 1e12) {
        cd_params_error(p, "solver", key, err, errlen, "must be a whole number in %g .. 1e12, got %g", lo, v);
        return -1;
    }
    return 0;
}

int cd_solver_settings_load(cd_solver_settings *s, cd_params *p, char *err, size_t errlen)
{
    static const char *const methods[] = {"bdf", "adams", "esdirk", NULL}; /* cd_method's order */
    static const char *const linsols[] = {"dense", "sundials_dense", "band", "sparse", NULL}; /* cd_linsol's order */
    static const char *const jacs[] = {"difference", "analytic", NULL};
    int idx = (int)s->method, rc; /* each choice's default is the setting in force */
    double v;
    if ((rc = cd_params_get_choice(p, "solver", "method", methods, &idx, err, errlen)) < 0)
        return -1;
    if (rc == 0)
        s->method = (cd_method)idx;
    if (s->method == CD_METHOD_ADAMS && s->max_order > 12)
        s->max_order = 12;
    if (cd_params_get_int(p, "solver", "max_order", 1, s->method == CD_METHOD_BDF ? 5 : 12, &s->max_order, err, errlen) < 0)
        return -1;
    idx = s->esdirk_table;
    if (cd_params_get_choice(p, "solver", "esdirk_table", esdirk_tables, &idx, err, errlen) < 0)
        return -1;
    s->esdirk_table = idx;
    if ((rc = cd_params_get_double(p, "solver", "rtol", CD_PARAM_POSITIVE, &s->rtol, err, errlen)) < 0)
        return -1;
    if (rc == 0 && (s->rtol < 1e-12 || s->rtol > 1e-1)) {
        cd_params_error(p, "solver", "rtol", err, errlen, "rtol = %g is outside the sensible range 1e-12 .. 1e-1", s->rtol);
        return -1;
    }
    if (cd_params_get_double(p, "solver", "atol_energy_J", CD_PARAM_POSITIVE, &s->atol_energy, err, errlen) < 0)
        return -1;
    idx = (int)s->linear_solver;
    if ((rc = cd_params_get_choice(p, "solver", "linear_solver", linsols, &idx, err, errlen)) < 0)
        return -1;
    if (rc == 0)
        s->linear_solver = (cd_linsol)idx;
    if (s->method == CD_METHOD_ESDIRK && s->linear_solver != CD_LINSOL_SPARSE && s->linear_solver != CD_LINSOL_FAST_DENSE) {
        cd_params_error(p, "solver", "linear_solver", err, errlen, "method = esdirk takes sparse or dense, not %s",
                        cd_linsol_name(s->linear_solver));
        return -1;
    }
    idx = s->analytic_jacobian;
    if ((rc = cd_params_get_choice(p, "solver", "jacobian", jacs, &idx, err, errlen)) < 0)
        return -1;
    if (rc == 0)
        s->analytic_jacobian = idx;
    v = (double)s->max_steps;
    if (cd_params_get_double(p, "solver", "max_steps", CD_PARAM_POSITIVE, &v, err, errlen) < 0 ||
        check_count(p, "max_steps", v, 1.0, err, errlen) != 0)
        return -1;
    s->max_steps = (long)v;
    v = (double)s->step_budget;
    if (cd_params_get_double(p, "solver", "step_budget", CD_PARAM_NONNEGATIVE, &v, err, errlen) < 0 ||
        check_count(p, "step_budget", v, 0.0, err, errlen) != 0)
        return -1;
    s->step_budget = (long)v;
    if ((rc = cd_params_get_double(p, "solver", "newton_tolerance", CD_PARAM_POSITIVE, &s->nonlin_coef, err, errlen)) < 0)
        return -1;
    if (rc == 0 && s->nonlin_coef >= 1.0) {
        cd_params_error(p, "solver", "newton_tolerance", err, errlen,
                        "must be below 1 (a share of the local error test), got %g", s->nonlin_coef);
        return -1;
    }
    if (cd_params_get_double(p, "solver", "wall_budget_s", CD_PARAM_NONNEGATIVE, &s->wall_budget_s, err, errlen) < 0 ||
        cd_params_get_double(p, "solver", "hmax_s", CD_PARAM_NONNEGATIVE, &s->hmax, err, errlen) < 0 ||
        cd_params_get_double(p, "solver", "hmin_s", CD_PARAM_NONNEGATIVE, &s->hmin, err, errlen) < 0 ||
        cd_params_get_int(p, "solver", "band_width", 0, 1000, &s->band_width, err, errlen) < 0 ||
        cd_params_get_int(p, "solver", "setup_every_steps", 0, 100000, &s->setup_every, err, errlen) < 0)
        return -1;
    return 0;
}

static int rhs_adapter(realtype t, N_Vector y, N_Vector ydot, void *user)
{
    cd_solver *s = user;
    return s->ode.rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot), s->ode.user);
}

static int quad_adapter(realtype t, N_Vector y, N_Vector qdot, void *user)
{
    cd_solver *s = user;
    return s->ode.quad(t, N_VGetArrayPointer(y), N_VGetArrayPointer(qdot), s->ode.user);
}

static int root_adapter(realtype t, N_Vector y, realtype *g, void *user)
{
    cd_solver *s = user;
    return s->ode.root(t, N_VGetArrayPointer(y), g, s->ode.root_user);
}

static int jac_adapter(realtype t, N_Vector y, N_Vector fy, SUNMatrix J, void *user, N_Vector t1,
                       N_Vector t2, N_Vector t3)
{
    cd_solver *s = user;
    int n = s->ode.n, rc;
    if (s->set.linear_solver == CD_LINSOL_SPARSE)
        cd_sparse_lu_jacobian_changed(s->LS);
    if (s->set.linear_solver != CD_LINSOL_SUNDIALS_BAND) {
        double *a = SUNDenseMatrix_Data(J);
        memset(a, 0, (size_t)n * (size_t)n * sizeof(double));
        return s->ode.jac(t, N_VGetArrayPointer(y), N_VGetArrayPointer(fy), a, n, s->ode.user);
    }
    memset(s->jac_work, 0, (size_t)n * (size_t)n * sizeof(double));
    rc = s->ode.jac(t, N_VGetArrayPointer(y), N_VGetArrayPointer(fy), s->jac_work, n, s->ode.user);
    if (rc != 0)
        return rc;
    SUNMatZero(J);
    for (int j = 0; j < n; j++) {
        int lo = j - s->set.band_width < 0 ? 0 : j - s->set.band_width;
        int hi = j + s->set.band_width >= n ? n - 1 : j + s->set.band_width;
        for (int i = lo; i <= hi; i++)
            SM_ELEMENT_B(J, i, j) = s->jac_work[(size_t)j * (size_t)n + (size_t)i];
    }
    return 0;
}

static void err_handler(int code, const char *module, const char *function, char *msg, void *user)
{
    cd_solver *s = user;
    (void)module;
    if (code < 0) /* warnings (code > 0) are not failures */
        snprintf(s->msg, sizeof s->msg, "%s: %s", function, msg);
}

void cd_solver_destroy(cd_solver *s)
{
    if (!s)
        return;
    cd_ark_destroy(s->ark);
    if (s->cvode)
        CVodeFree(&s->cvode);
    if (s->LS)
        SUNLinSolFree(s->LS);
    if (s->A)
        SUNMatDestroy(s->A);
    if (s->y)
        N_VDestroy(s->y);
    if (s->atol)
        N_VDestroy(s->atol);
    if (s->q)
        N_VDestroy(s->q);
    if (s->ctx)
        SUNContext_Free(&s->ctx);
    free(s->jac_work);
    free(s);
}

static int setup_linear_solver(cd_solver *s, char *err, size_t errlen)
{
    sunindextype n = s->ode.n;
    switch (s->set.linear_solver) {
    case CD_LINSOL_FAST_DENSE:
        s->A = cd_fast_dense_matrix(n, s->ctx);
        s->LS = s->A ? cd_fast_dense_lu(s->y, s->A, s->ctx) : NULL;
        break;
    case CD_LINSOL_SPARSE:
        s->A = cd_fast_dense_matrix(n, s->ctx);
        s->LS = s->A ? cd_sparse_lu(s->y, s->A, s->ctx) : NULL;
        break;
    case CD_LINSOL_SUNDIALS_DENSE:
        s->A = SUNDenseMatrix(n, n, s->ctx);
        s->LS = s->A ? SUNLinSol_Dense(s->y, s->A, s->ctx) : NULL;
        break;
    case CD_LINSOL_SUNDIALS_BAND:
        if (s->set.band_width <= 0 || s->set.band_width >= n) {
            snprintf(err, errlen, "[solver] band_width must be in 1..%ld for linear_solver = band", (long)n - 1);
            return -1;
        }
        s->A = SUNBandMatrix(n, s->set.band_width, s->set.band_width, s->ctx);
        s->LS = s->A ? SUNLinSol_Band(s->y, s->A, s->ctx) : NULL;
        s->jac_work = malloc((size_t)n * (size_t)n * sizeof(double));
        if (!s->jac_work)
            s->LS = NULL;
        break;
    }
    if (!s->A || !s->LS) {
        snprintf(err, errlen, "could not create the %s linear solver", cd_linsol_name(s->set.linear_solver));
        return -1;
    }
    if (CVodeSetLinearSolver(s->cvode, s->LS, s->A) != CV_SUCCESS) {
        snprintf(err, errlen, "CVodeSetLinearSolver failed: %s", s->msg);
        return -1;
    }
    if (s->set.analytic_jacobian && s->ode.jac && CVodeSetJacFn(s->cvode, jac_adapter) != CV_SUCCESS) {
        snprintf(err, errlen, "CVodeSetJacFn failed: %s", s->msg);
        return -1;
    }
    if (s->set.linear_solver == CD_LINSOL_SPARSE) /* jac_adapter sees every evaluation; CVODE's quotients are not seen */
        cd_sparse_lu_track_jacobian(s->LS, s->set.analytic_jacobian && s->ode.jac);
    return 0;
}

/* The project-compiled vector kernels go with the project's linear solvers; SUNDIALS' own
 * solvers run on SUNDIALS' own kernels (the bench's comparison). */
static int fast_kernels(const cd_solver_settings *set)
{
    return set->linear_solver == CD_LINSOL_FAST_DENSE || set->linear_solver == CD_LINSOL_SPARSE;
}

cd_solver *cd_solver_create(const cd_ode *ode, const cd_solver_settings *set, const double *atol,
                            double t0, const double *y0, char *err, size_t errlen)
{
    cd_solver *s = calloc(1, sizeof *s);
    int n = ode->n;
    if (!s) {
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    s->ode = *ode;
    s->set = *set;
    s->t_reached = t0;
    if (set->method == CD_METHOD_ESDIRK) {
        if (!(s->ark = cd_ark_create(ode, set, atol, t0, y0, err, errlen)))
            goto fail;
        return s;
    }
    if (SUNContext_Create(NULL, &s->ctx) != 0) {
        snprintf(err, errlen, "SUNContext_Create failed");
        goto fail;
    }
    s->y = N_VNew_Serial(n, s->ctx);
    s->atol = N_VNew_Serial(n, s->ctx);
    if (!s->y || !s->atol) {
        snprintf(err, errlen, "out of memory");
        goto fail;
    }
    if (fast_kernels(set)) {
        cd_fast_nvector_install(s->y);
        cd_fast_nvector_install(s->atol);
    }
    memcpy(N_VGetArrayPointer(s->y), y0, (size_t)n * sizeof(double));
    memcpy(N_VGetArrayPointer(s->atol), atol, (size_t)n * sizeof(double));
    s->cvode = CVodeCreate(set->method == CD_METHOD_ADAMS ? CV_ADAMS : CV_BDF, s->ctx);
    if (!s->cvode) {
        snprintf(err, errlen, "CVodeCreate failed");
        goto fail;
    }
    CVodeSetErrHandlerFn(s->cvode, err_handler, s);
    if (CVodeInit(s->cvode, rhs_adapter, t0, s->y) != CV_SUCCESS ||
        CVodeSVtolerances(s->cvode, set->rtol, s->atol) != CV_SUCCESS ||
        CVodeSetUserData(s->cvode, s) != CV_SUCCESS ||
        CVodeSetMaxOrd(s->cvode, set->max_order) != CV_SUCCESS ||
        CVodeSetMaxNumSteps(s->cvode, set->max_steps) != CV_SUCCESS ||
        (set->hmax > 0.0 && CVodeSetMaxStep(s->cvode, set->hmax) != CV_SUCCESS) ||
        (set->hmin > 0.0 && CVodeSetMinStep(s->cvode, set->hmin) != CV_SUCCESS)) {
        snprintf(err, errlen, "CVODE set-up failed: %s", s->msg);
        goto fail;
    }
    if (setup_linear_solver(s, err, errlen) != 0)
        goto fail;
    if (set->setup_every > 0 && CVodeSetLSetupFrequency(s->cvode, set->setup_every) != CV_SUCCESS) {
        snprintf(err, errlen, "CVodeSetLSetupFrequency failed: %s", s->msg);
        goto fail;
    }
    /* an older Newton matrix converges more slowly: a tighter test keeps the corrector's error */
    if (set->nonlin_coef > 0.0 && CVodeSetNonlinConvCoef(s->cvode, set->nonlin_coef) != CV_SUCCESS) {
        snprintf(err, errlen, "CVodeSetNonlinConvCoef failed: %s", s->msg);
        goto fail;
    }
    if (ode->root) {
        int rising = 1; /* the first upward crossing: a head that rings back across it does not end twice */
        if (CVodeRootInit(s->cvode, 1, root_adapter) != CV_SUCCESS || CVodeSetRootDirection(s->cvode, &rising) != CV_SUCCESS) {
            snprintf(err, errlen, "CVodeRootInit failed: %s", s->msg);
            goto fail;
        }
    }
    s->t_reached = t0;
    if (ode->n_quad > 0) {
        s->q = N_VNew_Serial(ode->n_quad, s->ctx);
        if (!s->q) {
            snprintf(err, errlen, "out of memory");
            goto fail;
        }
        if (fast_kernels(set)) /* CVODES clones its quadrature vectors from q: their ops too */
            cd_fast_nvector_install(s->q);
        N_VConst(0.0, s->q);
        s->q_fresh = 1;
        if (CVodeQuadInit(s->cvode, quad_adapter, s->q) != CV_SUCCESS ||
            (ode->quad_error_control && (CVodeSetQuadErrCon(s->cvode, SUNTRUE) != CV_SUCCESS ||
                                         CVodeQuadSStolerances(s->cvode, 0.0, set->atol_energy) != CV_SUCCESS))) {
            snprintf(err, errlen, "CVodeQuadInit failed: %s", s->msg);
            goto fail;
        }
    }
    return s;
fail:
    cd_solver_destroy(s);
    return NULL;
}

int cd_solver_set_hmax(cd_solver *s, double hmax)
{
    s->set.hmax = hmax;
    if (s->ark)
        return cd_ark_set_hmax(s->ark, hmax);
    return CVodeSetMaxStep(s->cvode, hmax) == CV_SUCCESS ? 0 : -1;
}

static void cvode_counters(const cd_solver *s, cd_solver_stats *st);

int cd_solver_reinit(cd_solver *s, double t, const double *y, char *err, size_t errlen)
{
    cd_solver_stats now;
    if (s->ark) {
        s->reinits++;
        return cd_ark_reinit(s->ark, t, y, err, errlen);
    }
    cvode_counters(s, &now);
    s->before_reinit.steps += now.steps;
    s->before_reinit.rhs_evals += now.rhs_evals;
    s->before_reinit.lin_setups += now.lin_setups;
    s->before_reinit.jac_evals += now.jac_evals;
    s->before_reinit.nonlin_iters += now.nonlin_iters;
    s->before_reinit.nonlin_fails += now.nonlin_fails;
    s->before_reinit.err_fails += now.err_fails;
    memcpy(N_VGetArrayPointer(s->y), y, (size_t)s->ode.n * sizeof(double));
    if (s->q && !s->q_fresh) {
        double t_q;
        CVodeGetQuad(s->cvode, &t_q, s->q); /* the integrals so far carry over */
    }
    s->q_fresh = 1;
    if (CVodeReInit(s->cvode, t, s->y) != CV_SUCCESS || (s->q && CVodeQuadReInit(s->cvode, s->q) != CV_SUCCESS)) {
        snprintf(err, errlen, "CVodeReInit failed at t = %g s: %s", t, s->msg);
        return -1;
    }
    s->reinits++;
    return 0;
}

/* [solver] step_budget and wall_budget_s after an advance that reached t: 0 within, -1 over. */
static int check_budgets(const cd_solver *s, double t, char *err, size_t errlen)
{
    if (s->set.step_budget > 0) { /* at every output sample: the one counter, not all of them */
        long steps = 0;
        if (s->ark)
            steps = cd_ark_steps(s->ark);
        else {
            CVodeGetNumSteps(s->cvode, &steps);
            steps += s->before_reinit.steps;
        }
        if (steps > s->set.step_budget) {
            snprintf(err, errlen, "step budget exceeded at t = %.6g s (%ld steps > [solver] step_budget = %ld)", t, steps,
                     s->set.step_budget);
            return -1;
        }
    }
    if (s->set.wall_budget_s > 0.0 && s->wall_s > s->set.wall_budget_s) {
        snprintf(err, errlen, "wall-time budget exceeded at t = %.6g s (%.3g s > [solver] wall_budget_s = %g)", t,
                 s->wall_s, s->set.wall_budget_s);
        return -1;
    }
    return 0;
}

int cd_solver_advance(cd_solver *s, double tout, double tstop, double *y, char *err, size_t errlen)
{
    double t_reached = 0.0, t0 = now_s();
    int flag;
    /* SUNDIALS 6.4 has no CVodeClearStopTime; a stop time is consumed once reached */
    if (s->ark) {
        flag = cd_ark_advance(s->ark, tout, tstop, y, &t_reached, err, errlen);
        s->wall_s += now_s() - t0;
        s->t_reached = t_reached;
        return flag < 0 ? flag : check_budgets(s, t_reached, err, errlen) < 0 ? -1 : flag;
    }
    if (isfinite(tstop))
        CVodeSetStopTime(s->cvode, tstop);
    flag = CVode(s->cvode, tout, s->y, &t_reached, CV_NORMAL);
    s->wall_s += now_s() - t0;
    s->t_reached = t_reached;
    if (flag < 0) {
        const char *why = flag == CV_RHSFUNC_FAIL || flag == CV_FIRST_RHSFUNC_ERR || flag == CV_REPTD_RHSFUNC_ERR
                              ? " (the model's derivative was not finite: check the parameters for absurd values)"
                          : flag == CV_TOO_MUCH_WORK ? " (raise [solver] max_steps, or loosen rtol)"
                          : flag == CV_ERR_FAILURE || flag == CV_CONV_FAILURE ? " (check [solver] hmin_s and the tolerances)"
                                                                              : "";
        char *name = CVodeGetReturnFlagName(flag); /* malloc'd by SUNDIALS: ours to free */
        snprintf(err, errlen, "CVODE failed near t = %.6g s (%s): %s%s", t_reached, name ? name : "?",
                 s->msg[0] ? s->msg : "no message", why);
        free(name);
        return -1;
    }
    memcpy(y, N_VGetArrayPointer(s->y), (size_t)s->ode.n * sizeof(double));
    s->q_fresh = 0;
    if (check_budgets(s, t_reached, err, errlen) < 0)
        return -1;
    return flag == CV_ROOT_RETURN ? 1 : 0;
}

double cd_solver_time(const cd_solver *s) { return s->t_reached; }

void cd_solver_get_quad(cd_solver *s, double *q)
{
    double t_q;
    if (s->ark) {
        cd_ark_get_quad(s->ark, q);
        return;
    }
    if (!s->q)
        return;
    /* right after a (re)start CVODES has no step to interpolate in (its step size is 0): the
     * integrals are the values it started from, kept in s->q */
    if (!s->q_fresh && CVodeGetQuad(s->cvode, &t_q, s->q) != CV_SUCCESS)
        N_VConst(0.0, s->q);
    memcpy(q, N_VGetArrayPointer(s->q), (size_t)s->ode.n_quad * sizeof(double));
}

static void cvode_counters(const cd_solver *s, cd_solver_stats *st)
{
    memset(st, 0, sizeof *st);
    CVodeGetNumSteps(s->cvode, &st->steps);
    CVodeGetNumRhsEvals(s->cvode, &st->rhs_evals);
    CVodeGetNumLinSolvSetups(s->cvode, &st->lin_setups);
    CVodeGetNumJacEvals(s->cvode, &st->jac_evals);
    CVodeGetNumNonlinSolvIters(s->cvode, &st->nonlin_iters);
    CVodeGetNumNonlinSolvConvFails(s->cvode, &st->nonlin_fails);
    CVodeGetNumErrTestFails(s->cvode, &st->err_fails);
    CVodeGetLastOrder(s->cvode, &st->last_order);
    CVodeGetLastStep(s->cvode, &st->last_step);
    {
        long fe_ls = 0;
        CVodeGetNumLinRhsEvals(s->cvode, &fe_ls);
        st->rhs_evals += fe_ls;
    }
}

void cd_solver_get_stats(const cd_solver *s, cd_solver_stats *st)
{
    if (s->ark)
        cd_ark_get_stats(s->ark, st);
    else
        cvode_counters(s, st);
    st->steps += s->before_reinit.steps;
    st->rhs_evals += s->before_reinit.rhs_evals;
    st->lin_setups += s->before_reinit.lin_setups;
    st->jac_evals += s->before_reinit.jac_evals;
    st->nonlin_iters += s->before_reinit.nonlin_iters;
    st->nonlin_fails += s->before_reinit.nonlin_fails;
    st->err_fails += s->before_reinit.err_fails;
    st->reinits = s->reinits;
    st->wall_s = s->wall_s;
}

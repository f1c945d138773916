/* solver_ark: ARKStep's ESDIRK driver (see solver_ark.h). With solver.c, the only file of the
 * core that sees SUNDIALS types. */
#include "solver_ark.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <arkode/arkode_arkstep.h>
#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "fast_kernels.h"
#include "sparse_lu.h"

struct cd_ark {
    cd_ode ode;
    cd_solver_settings set;
    int n_all; /* states plus appended quadratures */
    SUNContext ctx;
    void *ark;
    N_Vector y; /* the last point reached (the integrals at n .. n_all - 1) */
    double *atol;
    SUNMatrix A;
    SUNLinearSolver LS;
    char msg[256]; /* last ARKODE error message */
};

/* y' = f(y) and the integrands q' = quad(y) below it. */
static int rhs_adapter(realtype t, N_Vector y, N_Vector ydot, void *user)
{
    cd_ark *a = user;
    double *yv = N_VGetArrayPointer(y), *dv = N_VGetArrayPointer(ydot);
    int rc = a->ode.rhs(t, yv, dv, a->ode.user);
    if (rc == 0 && a->ode.n_quad > 0)
        rc = a->ode.quad(t, yv, dv + a->ode.n, a->ode.user);
    return rc;
}

/* The states' Jacobian in the top left; the integrals' rows stay zero (the Newton matrix's rows
 * for them are the identity: see solver_ark.h). */
static int jac_adapter(realtype t, N_Vector y, N_Vector fy, SUNMatrix J, void *user, N_Vector t1, N_Vector t2,
                       N_Vector t3)
{
    cd_ark *a = user;
    double *m = SUNDenseMatrix_Data(J);
    (void)t1, (void)t2, (void)t3;
    if (a->set.linear_solver == CD_LINSOL_SPARSE)
        cd_sparse_lu_jacobian_changed(a->LS);
    memset(m, 0, (size_t)a->n_all * (size_t)a->n_all * sizeof(double));
    return a->ode.jac(t, N_VGetArrayPointer(y), N_VGetArrayPointer(fy), m, a->n_all, a->ode.user);
}

static int root_adapter(realtype t, N_Vector y, realtype *g, void *user)
{
    cd_ark *a = user;
    return a->ode.root(t, N_VGetArrayPointer(y), g, a->ode.root_user);
}

/* CVODE's weights for the states (rtol |y| + atol); for the integrals atol_energy_J alone when
 * they are under error control, else none (a zero weight leaves them out of every norm). */
static int error_weights(N_Vector y, N_Vector ewt, void *user)
{
    cd_ark *a = user;
    const double *yv = N_VGetArrayPointer(y);
    double *w = N_VGetArrayPointer(ewt);
    for (int i = 0; i < a->ode.n; i++)
        w[i] = 1.0 / (a->set.rtol * fabs(yv[i]) + a->atol[i]);
    for (int i = a->ode.n; i < a->n_all; i++)
        w[i] = a->ode.quad_error_control ? 1.0 / a->set.atol_energy : 0.0;
    return 0;
}

static void err_handler(int code, const char *module, const char *function, char *msg, void *user)
{
    cd_ark *a = user;
    (void)module;
    if (code < 0)
        snprintf(a->msg, sizeof a->msg, "%s: %s", function, msg);
}

void cd_ark_destroy(cd_ark *a)
{
    if (!a)
        return;
    if (a->ark)
        ARKStepFree(&a->ark);
    if (a->LS)
        SUNLinSolFree(a->LS);
    if (a->A)
        SUNMatDestroy(a->A);
    if (a->y)
        N_VDestroy(a->y);
    if (a->ctx)
        SUNContext_Free(&a->ctx);
    free(a->atol);
    free(a);
}

/* The project's LU (sparse or dense) on the dense matrix the Jacobian callback fills. */
static int setup_linear_solver(cd_ark *a, char *err, size_t errlen)
{
    a->A = cd_fast_dense_matrix(a->n_all, a->ctx);
    if (a->A)
        a->LS = a->set.linear_solver == CD_LINSOL_SPARSE ? cd_sparse_lu(a->y, a->A, a->ctx)
                                                         : cd_fast_dense_lu(a->y, a->A, a->ctx);
    if (!a->A || !a->LS) {
        snprintf(err, errlen, "could not create the %s linear solver", cd_linsol_name(a->set.linear_solver));
        return -1;
    }
    if (ARKStepSetLinearSolver(a->ark, a->LS, a->A) != ARKLS_SUCCESS ||
        (a->set.analytic_jacobian && a->ode.jac && ARKStepSetJacFn(a->ark, jac_adapter) != ARKLS_SUCCESS)) {
        snprintf(err, errlen, "ARKStep's linear solver set-up failed: %s", a->msg);
        return -1;
    }
    if (a->set.linear_solver == CD_LINSOL_SPARSE)
        cd_sparse_lu_track_jacobian(a->LS, a->set.analytic_jacobian && a->ode.jac);
    return 0;
}

cd_ark *cd_ark_create(const cd_ode *ode, const cd_solver_settings *set, const double *atol, double t0,
                      const double *y0, char *err, size_t errlen)
{
    cd_ark *a = calloc(1, sizeof *a);
    char table[64];
    if (!a) {
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    a->ode = *ode;
    a->set = *set;
    a->n_all = ode->n + ode->n_quad;
    if (set->linear_solver != CD_LINSOL_SPARSE && set->linear_solver != CD_LINSOL_FAST_DENSE) {
        snprintf(err, errlen, "[solver] method = esdirk takes linear_solver = sparse or dense, not %s",
                 cd_linsol_name(set->linear_solver));
        goto fail;
    }
    if (SUNContext_Create(NULL, &a->ctx) != 0) {
        snprintf(err, errlen, "SUNContext_Create failed");
        goto fail;
    }
    a->y = N_VNew_Serial(a->n_all, a->ctx);
    a->atol = malloc((size_t)ode->n * sizeof(double));
    if (!a->y || !a->atol) {
        snprintf(err, errlen, "out of memory");
        goto fail;
    }
    cd_fast_nvector_install(a->y);
    memcpy(a->atol, atol, (size_t)ode->n * sizeof(double));
    memcpy(N_VGetArrayPointer(a->y), y0, (size_t)ode->n * sizeof(double));
    memset(N_VGetArrayPointer(a->y) + ode->n, 0, (size_t)ode->n_quad * sizeof(double));
    a->ark = ARKStepCreate(NULL, rhs_adapter, t0, a->y, a->ctx);
    if (!a->ark) {
        snprintf(err, errlen, "ARKStepCreate failed");
        goto fail;
    }
    ARKStepSetErrHandlerFn(a->ark, err_handler, a);
    snprintf(table, sizeof table, "ARKODE_%s", cd_esdirk_table_name(set->esdirk_table));
    if (ARKStepSetUserData(a->ark, a) != ARK_SUCCESS || ARKStepWFtolerances(a->ark, error_weights) != ARK_SUCCESS ||
        ARKStepSetTableName(a->ark, table, "ARKODE_ERK_NONE") != ARK_SUCCESS ||
        ARKStepSetMaxNumSteps(a->ark, set->max_steps) != ARK_SUCCESS ||
        (set->hmax > 0.0 && ARKStepSetMaxStep(a->ark, set->hmax) != ARK_SUCCESS) ||
        (set->hmin > 0.0 && ARKStepSetMinStep(a->ark, set->hmin) != ARK_SUCCESS)) {
        snprintf(err, errlen, "ARKStep set-up failed: %s", a->msg);
        goto fail;
    }
    if (setup_linear_solver(a, err, errlen) != 0)
        goto fail;
    /* Measured on machine A's cut (7.5 s, against rtol 1e-8; issue 20 item 2):
     *  - Hermite interpolation of degree 3 for the output samples: the default degree 5 costs two
     *    more right-hand sides per step (38k of 61k evaluations) and moves no figure by 1e-4;
     *  - the variable-order predictor of the stages: 1.2 Newton iterations per stage instead of
     *    2.1 (the trivial predictor);
     *  - Newton to 0.05 of the error test instead of ARKODE's 0.1: the iteration's error is not
     *    in the error estimate, and the head-against-head mode keeps it as it keeps the
     *    truncation error (at 0.1 the spring-energy figures scattered by 0.1-0.7 % with rtol). */
    if (ARKStepSetInterpolantDegree(a->ark, 3) != ARK_SUCCESS || ARKStepSetPredictorMethod(a->ark, 2) != ARK_SUCCESS ||
        ARKStepSetNonlinConvCoef(a->ark, 0.05) != ARK_SUCCESS) {
        snprintf(err, errlen, "ARKStep set-up failed: %s", a->msg);
        goto fail;
    }
    if (ode->root) {
        int rising = 1; /* as solver.c: the first upward crossing */
        if (ARKStepRootInit(a->ark, 1, root_adapter) != ARK_SUCCESS ||
            ARKStepSetRootDirection(a->ark, &rising) != ARK_SUCCESS) {
            snprintf(err, errlen, "ARKStepRootInit failed: %s", a->msg);
            goto fail;
        }
    }
    return a;
fail:
    cd_ark_destroy(a);
    return NULL;
}

int cd_ark_set_hmax(cd_ark *a, double hmax)
{
    a->set.hmax = hmax;
    return ARKStepSetMaxStep(a->ark, hmax) == ARK_SUCCESS ? 0 : -1;
}

int cd_ark_reinit(cd_ark *a, double t, const double *y, char *err, size_t errlen)
{
    memcpy(N_VGetArrayPointer(a->y), y, (size_t)a->ode.n * sizeof(double)); /* the integrals stay */
    if (ARKStepReset(a->ark, t, a->y) != ARK_SUCCESS) {
        snprintf(err, errlen, "ARKStepReset failed at t = %g s: %s", t, a->msg);
        return -1;
    }
    return 0;
}

int cd_ark_advance(cd_ark *a, double tout, double tstop, double *y, double *t_reached, char *err, size_t errlen)
{
    int flag;
    *t_reached = 0.0;
    if (isfinite(tstop))
        ARKStepSetStopTime(a->ark, tstop);
    flag = ARKStepEvolve(a->ark, tout, a->y, t_reached, ARK_NORMAL);
    if (flag < 0) {
        const char *why = flag == ARK_RHSFUNC_FAIL || flag == ARK_FIRST_RHSFUNC_ERR || flag == ARK_REPTD_RHSFUNC_ERR
                              ? " (the model's derivative was not finite: check the parameters for absurd values)"
                          : flag == ARK_TOO_MUCH_WORK ? " (raise [solver] max_steps, or loosen rtol)"
                          : flag == ARK_ERR_FAILURE || flag == ARK_CONV_FAILURE
                              ? " (check [solver] hmin_s and the tolerances)"
                              : "";
        char *name = ARKStepGetReturnFlagName(flag); /* malloc'd by SUNDIALS: ours to free */
        /* ARKODE reports some failures (an error test failing at hmin on the first step) by their
         * flag alone: the flag's name and the hint then say it */
        snprintf(err, errlen, "ARKStep failed near t = %.6g s (%s)%s%s%s", *t_reached, name ? name : "?",
                 a->msg[0] ? ": " : "", a->msg, why);
        free(name);
        return -1;
    }
    memcpy(y, N_VGetArrayPointer(a->y), (size_t)a->ode.n * sizeof(double));
    return flag == ARK_ROOT_RETURN ? 1 : 0;
}

void cd_ark_get_quad(const cd_ark *a, double *q)
{
    memcpy(q, N_VGetArrayPointer(a->y) + a->ode.n, (size_t)a->ode.n_quad * sizeof(double));
}

long cd_ark_steps(const cd_ark *a)
{
    long steps = 0;
    ARKStepGetNumSteps(a->ark, &steps);
    return steps;
}

void cd_ark_get_stats(const cd_ark *a, cd_solver_stats *st)
{
    long nfe = 0, nfi = 0, fe_ls = 0;
    memset(st, 0, sizeof *st);
    ARKStepGetNumSteps(a->ark, &st->steps);
    ARKStepGetNumRhsEvals(a->ark, &nfe, &nfi);
    ARKStepGetNumLinRhsEvals(a->ark, &fe_ls);
    st->rhs_evals = nfe + nfi + fe_ls;
    ARKStepGetNumLinSolvSetups(a->ark, &st->lin_setups);
    ARKStepGetNumJacEvals(a->ark, &st->jac_evals);
    ARKStepGetNumNonlinSolvIters(a->ark, &st->nonlin_iters);
    ARKStepGetNumNonlinSolvConvFails(a->ark, &st->nonlin_fails);
    ARKStepGetNumErrTestFails(a->ark, &st->err_fails);
    ARKStepGetLastStep(a->ark, &st->last_step);
    st->last_order = 0; /* a one-step method has no varying order */
}

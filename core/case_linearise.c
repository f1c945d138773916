/* case_linearise: a case's machine linearised at (t, y): its analytic Jacobian as the solver
 * sees it (cd_case_jacobian, cutdrive.h), and the true d(ydot)/dy and d(signal)/dy by central
 * differences (cd_case_linearisation, cd_case_signal_linearisation, case_view.h; numdiff.h), for
 * the modal and frequency-response analyses. */
#include <stdlib.h>
#include <string.h>

#include "case_internal.h"
#include "case_view.h"
#include "numdiff.h"

int cd_case_jacobian(cd_case *c, double t, const double *y, double *jac)
{
    int n = c->machine.n_states, rc;
    double *ydot = malloc((size_t)n * sizeof(double));
    if (!ydot)
        return -1;
    memset(jac, 0, (size_t)n * (size_t)n * sizeof(double));
    rc = cd_machine_rhs(t, y, ydot, &c->machine);
    if (rc == 0)
        rc = cd_machine_jac(t, y, ydot, jac, n, &c->machine);
    free(ydot);
    return rc;
}
/* the right-hand side and the signals at a fixed t, as numdiff differentiates them */
typedef struct at_time {
    cd_case *c;
    double t;
} at_time;

static int rhs_at(void *ctx, const double *y, double *ydot)
{
    const at_time *a = ctx;
    return cd_machine_rhs(a->t, y, ydot, &a->c->machine);
}

static int signals_at(void *ctx, const double *y, double *sig)
{
    const at_time *a = ctx;
    cd_case_signals(a->c, a->t, y, sig);
    return 0;
}

/* f of the case differentiated at a copy of y (numdiff moves its inputs) */
static int linearise(cd_case *c, double t, const double *y, cd_numdiff_fn f, int n_out, double *jac)
{
    int n = c->machine.n_states, rc;
    double *x = malloc((size_t)n * sizeof *x);
    at_time a = {c, t};
    if (!x)
        return -1;
    memcpy(x, y, (size_t)n * sizeof *x);
    rc = cd_numdiff_jacobian(f, &a, n, x, n_out, jac, n_out);
    free(x);
    return rc;
}

int cd_case_linearisation(cd_case *c, double t, const double *y, double *jac)
{
    return linearise(c, t, y, rhs_at, c->machine.n_states, jac);
}

int cd_case_signal_linearisation(cd_case *c, double t, const double *y, double *jac)
{
    return linearise(c, t, y, signals_at, c->machine.n_signals, jac);
}

/* test_solver_ark: the ESDIRK driver ([solver] method = esdirk, core/solver_ark.c) through
 * solver.h, on a system with a closed-form answer: machine A's head-against-head mode as a
 * damped oscillator (33 Hz, damping ratio 0.002) whose dissipated energy is a quadrature, beside a
 * stiff state that relaxes onto cos t (rate 1e5 1/s: an explicit method or an A-stable one
 * without damping at infinity would ring). Then the driver's stop times, root, restart, error
 * control of the quadratures, difference-quotient Jacobian, and its refusal of a band solver. */
#include "solver.h"
#include "testkit.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define W (2.0 * 3.14159265358979323846 * 33.0)
#define ZETA 0.002
#define STIFF 1e5

typedef struct {
    double t_max; /* the latest time the right-hand side saw */
} probe;

/* x' = v, v' = -w^2 x - 2 zeta w v, z' = -STIFF (z - cos t) */
static int rhs(double t, const double *y, double *ydot, void *user)
{
    probe *p = user;
    if (t > p->t_max)
        p->t_max = t;
    ydot[0] = y[1];
    ydot[1] = -W * W * y[0] - 2.0 * ZETA * W * y[1];
    ydot[2] = -STIFF * (y[2] - cos(t));
    return 0;
}

static int jac(double t, const double *y, const double *ydot, double *j, int ld, void *user)
{
    (void)t, (void)y, (void)ydot, (void)user;
    j[0 * ld + 1] = -W * W;             /* d v' / d x */
    j[1 * ld + 0] = 1.0;                /* d x' / d v */
    j[1 * ld + 1] = -2.0 * ZETA * W;    /* d v' / d v */
    j[2 * ld + 2] = -STIFF;             /* d z' / d z */
    return 0;
}

/* the damping's power: its integral is the energy the oscillator lost */
static int quad(double t, const double *y, double *qdot, void *user)
{
    (void)t, (void)user;
    qdot[0] = 2.0 * ZETA * W * y[1] * y[1];
    return 0;
}

static int root_at(double t, const double *y, double *g, void *user)
{
    (void)y;
    *g = t - *(const double *)user;
    return 0;
}

/* x(t), v(t) from x(0) = 1, v(0) = 0 */
static void exact(double t, double *x, double *v)
{
    double wd = W * sqrt(1.0 - ZETA * ZETA), e = exp(-ZETA * W * t), b = ZETA * W / wd;
    *x = e * (cos(wd * t) + b * sin(wd * t));
    *v = e * (-wd * sin(wd * t) + b * wd * cos(wd * t)) - ZETA * W * *x;
}

static double energy(double x, double v) { return 0.5 * v * v + 0.5 * W * W * x * x; }

/* z(t) after the fast transient: cos t lagging by 1/STIFF */
static double exact_z(double t) { return (STIFF * STIFF * cos(t) + STIFF * sin(t)) / (STIFF * STIFF + 1.0); }

static cd_ode make_ode(probe *p)
{
    cd_ode ode;
    memset(&ode, 0, sizeof ode);
    ode.n = 3;
    ode.rhs = rhs;
    ode.jac = jac;
    ode.n_quad = 1;
    ode.quad = quad;
    ode.user = p;
    return ode;
}

static void settings(cd_solver_settings *set, cd_method method)
{
    cd_solver_defaults(set);
    set->method = method;
    set->max_steps = 100000;
}

static const double atol[3] = {1e-9, 1e-7, 1e-9};
static const double y0[3] = {1.0, 0.0, 1.0};

/* Runs to t_end on a 0.5-ms output grid (as machine A's runs sample); the relative error of the
 * oscillator's energy at t_end, or -1 when the run failed. */
static double energy_error(const cd_ode *ode, const cd_solver_settings *set, double t_end, double *y, double *q,
                           cd_solver_stats *st)
{
    char err[256] = "";
    cd_solver *s = cd_solver_create(ode, set, atol, 0.0, y0, err, sizeof err);
    double x, v;
    int rc = 0;
    TK_CHECK(s != NULL, "%s solver created: %s", cd_method_name(set->method), err);
    if (!s)
        return -1.0;
    for (long k = 1; k <= lround(t_end / 5e-4) && rc == 0; k++)
        rc = cd_solver_advance(s, 5e-4 * (double)k, t_end, y, err, sizeof err);
    TK_CHECK(rc == 0, "%s ran to %g s: %s", cd_method_name(set->method), t_end, err);
    cd_solver_get_quad(s, q);
    cd_solver_get_stats(s, st);
    cd_solver_destroy(s);
    exact(t_end, &x, &v);
    return rc == 0 ? fabs(energy(y[0], y[1]) / energy(x, v) - 1.0) : -1.0;
}

static void test_accuracy_against_bdf(void)
{
    probe p = {0.0};
    cd_ode ode = make_ode(&p);
    cd_solver_settings set;
    cd_solver_stats st, st_bdf;
    double y[3], q[1], x, v, e_ark, e_bdf, lost;
    settings(&set, CD_METHOD_ESDIRK);
    e_ark = energy_error(&ode, &set, 1.0, y, q, &st);
    exact(1.0, &x, &v);
    lost = energy(1.0, 0.0) - energy(x, v);
    printf("esdirk: %ld steps, energy error %.3g, dissipated %.8g J (exact %.8g J)\n", st.steps, e_ark, q[0], lost);
    TK_CHECK(e_ark >= 0.0 && e_ark < 1e-3, "esdirk keeps the 33-Hz mode's energy after 33 periods: %.3g", e_ark);
    TK_CLOSE(q[0], lost, 1e-3, 0.0, "the damping's energy as an appended quadrature");
    TK_CLOSE(y[2], exact_z(1.0), 1e-6, 0.0, "the stiff state on its slow manifold");
    TK_CHECK(st.steps > 0 && st.steps < 3000, "esdirk: a stiff rate of 1e5 1/s does not set the step (%ld steps)",
             st.steps);
    settings(&set, CD_METHOD_BDF);
    e_bdf = energy_error(&ode, &set, 1.0, y, q, &st_bdf);
    printf("bdf order 3: %ld steps, energy error %.3g\n", st_bdf.steps, e_bdf);
    /* the reason for the method (solver_ark.h): BDF order 3 damps the mode by its steps
     * (measured: 2.8e-2 in 3,252 steps against 3.8e-4 in 675) */
    TK_CHECK(e_bdf > 10.0 * e_ark, "bdf order 3 loses more of the mode's energy at the same tolerances: %.3g, %.3g", e_bdf,
             e_ark);
}

static void test_stop_root_restart(void)
{
    probe p = {0.0};
    cd_ode ode = make_ode(&p);
    cd_solver_settings set;
    cd_solver_stats st;
    char err[256] = "";
    double y[3], q[1], q_mid[1], x, v, t_root = 0.3123;
    cd_solver *s;
    settings(&set, CD_METHOD_ESDIRK);
    s = cd_solver_create(&ode, &set, atol, 0.0, y0, err, sizeof err);
    TK_CHECK(s != NULL, "created: %s", err);
    if (!s)
        return;
    /* a stop time is never stepped across, not even by a stage */
    TK_CHECK(cd_solver_advance(s, 0.25, 0.25, y, err, sizeof err) == 0, "to the stop time: %s", err);
    TK_CHECK(p.t_max <= 0.25 + 1e-12, "no stage past the stop time: %.15g", p.t_max);
    TK_CHECK(cd_solver_time(s) == 0.25, "at the stop time: %.15g", cd_solver_time(s));
    /* a restart where an input kinks: the integrals carry over */
    cd_solver_get_quad(s, q_mid);
    TK_CHECK(cd_solver_reinit(s, 0.25, y, err, sizeof err) == 0, "restart: %s", err);
    cd_solver_get_quad(s, q);
    TK_CHECK(q[0] == q_mid[0] && q[0] > 0.0, "the integral stays over the restart: %g, %g", q[0], q_mid[0]);
    cd_solver_destroy(s);

    ode.root = root_at;
    ode.root_user = &t_root;
    s = cd_solver_create(&ode, &set, atol, 0.0, y0, err, sizeof err);
    TK_CHECK(s != NULL, "created with a root: %s", err);
    if (!s)
        return;
    TK_CHECK(cd_solver_advance(s, 1.0, INFINITY, y, err, sizeof err) == 1, "stopped at the root: %s", err);
    TK_CLOSE(cd_solver_time(s), t_root, 0.0, 1e-9, "the root's time");
    exact(cd_solver_time(s), &x, &v);
    /* rtol 1e-5 drifts the phase by about 5e-4 rad in 10 periods */
    TK_CLOSE(y[0], x, 0.0, 2e-3, "the state at the root (interpolated)");
    cd_solver_get_stats(s, &st);
    TK_CHECK(st.steps > 0 && st.rhs_evals > st.steps && st.nonlin_iters > 0 && st.lin_setups > 0,
             "counters: %ld steps, %ld RHS, %ld Newton, %ld set-ups", st.steps, st.rhs_evals, st.nonlin_iters,
             st.lin_setups);
    cd_solver_destroy(s);
}

static void test_variants_and_errors(void)
{
    probe p = {0.0};
    cd_ode ode = make_ode(&p);
    cd_solver_settings set;
    cd_solver_stats st;
    char err[256] = "";
    double y[3], q[1], x, v, lost, e;
    exact(1.0, &x, &v);
    lost = energy(1.0, 0.0) - energy(x, v);
    settings(&set, CD_METHOD_ESDIRK);
    ode.quad_error_control = 1; /* the integral in the error test, 1e-3 J per step */
    e = energy_error(&ode, &set, 1.0, y, q, &st);
    TK_CHECK(e >= 0.0 && e < 1e-3, "with the quadrature under error control: %.3g", e);
    TK_CLOSE(q[0], lost, 1e-3, 0.0, "the error-controlled quadrature");
    ode.quad_error_control = 0;
    ode.jac = NULL; /* ARKODE's difference quotients on the dense matrix */
    e = energy_error(&ode, &set, 1.0, y, q, &st);
    TK_CHECK(e >= 0.0 && e < 1e-3, "with difference-quotient Jacobians: %.3g", e);
    ode.jac = jac;
    for (int i = 0; cd_esdirk_table_name(i); i++) { /* every table the key offers runs */
        set.esdirk_table = i;
        e = energy_error(&ode, &set, 0.1, y, q, &st);
        TK_CHECK(e >= 0.0 && e < 1e-2, "table %s: energy error %.3g after 0.1 s", cd_esdirk_table_name(i), e);
    }
    settings(&set, CD_METHOD_ESDIRK);
    set.linear_solver = CD_LINSOL_SUNDIALS_BAND;
    set.band_width = 1;
    TK_CHECK(cd_solver_create(&ode, &set, atol, 0.0, y0, err, sizeof err) == NULL && strstr(err, "band"),
             "esdirk refuses the band solver: %s", err);
    TK_CHECK(strcmp(cd_method_name(CD_METHOD_ESDIRK), "esdirk") == 0 && cd_esdirk_table_name(-1) == NULL,
             "names");
}

int main(void)
{
    test_accuracy_against_bdf();
    test_stop_root_restart();
    test_variants_and_errors();
    return tk_finish();
}

/* motor_fit: double-cage circuit from catalogue data (MODELS.md O4; circuit of A2). The method,
 * the per-unit base and the loss convention are described in motor_fit.h.
 *
 * Inside the fit the circuit is evaluated in per unit through core/motor_circuit.c with
 * U = 1, w = 1 (f = 1/2pi) and p = 1: reactances then stand in for inductances, and the
 * three-phase powers and torque that module returns are 3x their per-unit values.
 */
#include "motor_fit.h"

#include <complex.h>
#include <math.h>
#include <nlopt.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PU_F (1.0 / 6.283185307179586476925286766559) /* f giving w = 1 */
#define NLIN 8                     /* linear unknowns: 7 circuit parameters + gc */
#define NSAT 4                     /* saturation unknowns: share and knee of Ls and of Lw2 */
#define MAXP (NLIN + NSAT)
#define MAXM (CD_MOTOR_FIT_N_TARGETS + 2 + MAXP)
#define W_DISTINCT 1.0             /* saturable fit: weight of the distinct-cages rows */
#define DISTINCT_THETA -2.302585092994046 /* ln(0.1): a ratio of 1.1 */
#define THETA_MIN -30.0            /* log bounds keep every trial circuit finite */
#define THETA_MAX 12.0
#define FD_STEP 1e-6               /* forward-difference step in log parameters */
#define SAT_COLUMN_TOL 1e-13       /* a Jacobian column's saturated points: the base point's (1e-14)
                                    * would only refine the difference below 1e-5 of itself */
#define W_PRIOR 1e-2               /* Tikhonov weight of phase 1 (picks the family member) */
#define W_PRIOR_FINE 1e-6          /* phase 2: the same pull, almost switched off */
#define GN_ITER 12                 /* minimum-norm Gauss-Newton polish steps */
#define MINIMAX_EVALS 150          /* SLSQP iterations of the minimax refinement */
#define SAT_MINIMAX_RESTARTS 4     /* minimax restarts while the worst residual falls */
#define MINIMAX_EVALS_SAT 600      /* the same for the saturable circuit (four more unknowns) */
#define ROTOR_KNEE_MIN 0.2         /* pu: closed rotor slots' bridges saturate below the rated current */
#define SAT_SECOND_CHANCE 2.0       /* saturable fit: a best missing by less than this many tolerances refines the runner-up too */
#define SAT_GOOD_ENOUGH 0.1         /* saturable fit: a start within this share of the tolerance ends the search */
#define SAT_CHAIN_FAR 3.0           /* saturable minimax: restarts only while within this many tolerances */
/* the shipped cap of a leakage's saturable share (some, the end windings', never saturates);
 * the starts below are placed relative to it, so that another cap (opt.max_sat_share) moves
 * them along */
#define SAT_SHARE_MAX CD_MOTOR_FIT_MAX_SAT_SHARE
#define CERT_EVALS 300              /* SLSQP iterations per pass of the certificate's min-max */
#define CERT_PASSES 3               /* passes per start while the worst residual falls by 2 % */
#define CERT_LIFT_SHARE 0.05        /* a linear start lifted into the saturable family: small shares */
#define CERT_LIFT_KNEE 3.0          /* ... with knees at 3 pu (the stator knee above the breakdown current) */
#define CERT_AT_MAX 0.99            /* a target is at the min-max level when |r| >= this x the worst */

/* Typical-circuit knobs of one starting point. */
typedef struct start_knobs {
    double xs_share;  /* Xs / (leakage seen at standstill) */
    double x2_scale;  /* multiplies the standstill estimate of Xw2 */
    double r2_scale;  /* multiplies the standstill estimate of Rw2 */
    double xm_scale;  /* multiplies 1 / Q */
} start_knobs;

/* Deterministic start list: the first is the middle of the road; the others move the share of
 * the stator in the leakage and the outer cage, which decide the shape of the torque curve (a
 * saddle when the locked-rotor torque exceeds the breakdown torque, a plain hump otherwise). */
static const start_knobs START[] = {
    {0.50, 1.0, 1.0, 1.0},
    {0.30, 1.0, 1.0, 1.0},
    {0.70, 1.0, 1.0, 1.0},
    {0.50, 0.5, 1.5, 1.1},
    {0.50, 1.5, 0.7, 0.9},
    {0.20, 0.7, 1.0, 1.0},
    {0.80, 0.5, 1.0, 1.0},
    {0.40, 1.0, 2.5, 1.2},
};
#define N_START ((int)(sizeof START / sizeof START[0]))

struct cd_motor_fit_ws {
    double jac[MAXM * MAXP];
    double a[MAXP * MAXP];
    double jtj[MAXP * MAXP]; /* levmar: J'J of the current Jacobian, undamped */
    double g[MAXP];
    double r[MAXM], r_try[MAXM];
};

/* The catalogue values of one theta (circuit_values without a slip hint), and what they hold for:
 * the same bits of theta, targets and family. */
typedef struct point_memo {
    int valid;
    unsigned mask;
    int np, sat;
    double th[MAXP], val[CD_MOTOR_FIT_N_TARGETS], sb;
} point_memo;

typedef struct problem {
    double slip;
    double target[CD_MOTOR_FIT_N_TARGETS];
    unsigned mask;          /* targets in the residual vector */
    int np;                 /* unknowns: n_lin, + 2 when sat */
    int n_lin;              /* 8 with gc fitted, 7 with gc fixed */
    int sat;                /* 1: the leakages saturate (theta[n_lin .. n_lin + 3]) */
    /* saturable fit, Jacobian columns: the base point's fixed points at the breakdown slip and
     * at standstill, from which every column's perturbed circuit starts (cd_motor_sat_hint) */
    cd_motor_sat_hint hint_tb, hint_lr;
    double minimax_skip_above; /* > 0: fit_best skips the minimax for a worse worst residual */
    int sat_fixed;             /* 1: the saturation fixed_sat is given (opt.fixed_*), not fitted */
    cd_motor_saturation fixed_sat;
    cd_motor_scan_grid grid_lin, grid_sat; /* the breakdown-torque scan's slips from the rated slip */
    double gc_fixed;        /* pu, when np == 7 */
    double xm_fixed;        /* pu, > 0: Xm given (opt.fixed_xm) */
    double share_max;       /* cap of the saturable shares (opt.max_sat_share) */
    double gc_ref;          /* pu, scale of gc (the non-rotor-copper losses) */
    double prior[MAXP];
    double w_prior;
    int n_eval;
    /* the catalogue values at two points (values_at): the last one evaluated, and the point an
     * optimiser stands on (memo_keep), whose values the next stage (a start's next phase, its
     * polish, its judgement) would otherwise recompute with a full breakdown-torque search each */
    point_memo last, memo;
} problem;

static const char *const TARGET_NAME[CD_MOTOR_FIT_N_TARGETS] = {
    "pn", "eff", "pf", "tb", "tlr", "ilr", "in"};
static const char *const TARGET_DESC[CD_MOTOR_FIT_N_TARGETS] = {
    "rated output power", "rated efficiency", "rated power factor", "breakdown torque",
    "locked-rotor torque", "locked-rotor current", "rated current"};

const char *cd_motor_fit_target_name(int t)
{
    return (t >= 0 && t < CD_MOTOR_FIT_N_TARGETS) ? TARGET_NAME[t] : "?";
}

const char *cd_motor_fit_target_desc(int t)
{
    return (t >= 0 && t < CD_MOTOR_FIT_N_TARGETS) ? TARGET_DESC[t] : "?";
}

const char *cd_motor_fit_status_str(int status)
{
    switch (status) {
    case CD_MOTOR_FIT_OK:
        return "ok";
    case CD_MOTOR_FIT_BAD_INPUT:
        return "bad-input";
    case CD_MOTOR_FIT_INCONSISTENT:
        return "inconsistent";
    case CD_MOTOR_FIT_NOT_DISTINCT:
        return "cages-not-distinct";
    default:
        return "unknown";
    }
}

const char *cd_motor_fit_certificate_str(int cert)
{
    static const char *const name[] = {"none", "linear-no-family", "linear-tb-floor", "minimax", "losses"};
    return (cert >= 0 && cert <= CD_MOTOR_FIT_CERT_LOSSES) ? name[cert] : "?";
}

const char *cd_motor_fit_bound_name(int k)
{
    static const char *const name[CD_MOTOR_FIT_N_BOUNDS] = {"ls_share", "ls_knee", "lw2_share", "lw2_knee",
                                                           "rw_ratio", "xw_ratio"};
    return (k >= 0 && k < CD_MOTOR_FIT_N_BOUNDS) ? name[k] : "?";
}

const char *cd_motor_fit_model_str(int model)
{
    return model == CD_MOTOR_FIT_SATURABLE ? "saturable" : "linear";
}

void cd_motor_fit_options_default(cd_motor_fit_options *opt)
{
    opt->core_loss_share = -1.0;
    opt->friction_share = 0.0;
    opt->tolerance = 0.01;
    opt->max_iterations = 200;
    opt->diagnose = 1;
    opt->saturation = 1;
    opt->fixed_ls_share = opt->fixed_ls_knee = opt->fixed_lw2_share = opt->fixed_lw2_knee = 0.0;
    opt->fixed_xm = 0.0;
    opt->max_sat_share = CD_MOTOR_FIT_MAX_SAT_SHARE;
}

cd_motor_fit_ws *cd_motor_fit_ws_create(void)
{
    return calloc(1, sizeof(cd_motor_fit_ws));
}

void cd_motor_fit_ws_destroy(cd_motor_fit_ws *ws)
{
    free(ws);
}

/* ---- parameters <-> circuit -------------------------------------------------------------- */

static double clampd(double x, double lo, double hi)
{
    return x < lo ? lo : (x > hi ? hi : x);
}

/* Index k of theta is a saturable share (the logistic's exp(-q), not exp(q)). */
static int is_share(const problem *pb, int k)
{
    return pb->sat && !pb->sat_fixed && (k == pb->n_lin || k == pb->n_lin + 2);
}

/* The exponential of theta[k] (clamped) that theta_to_circuit builds the circuit from. */
static double theta_exp(const problem *pb, const double *th, int k)
{
    double t = clampd(th[k], THETA_MIN, THETA_MAX);
    if (k == 2 && pb->xm_fixed > 0.0)
        return 0.0; /* Xm given: theta[2] is inert */
    return exp(is_share(pb, k) ? -t : t);
}

/* The circuit from the exponentials of theta (theta_exp): split from theta_to_circuit so that a
 * Jacobian column, which moves one parameter, recomputes one exponential, not all of them. */
static void exps_to_circuit(const problem *pb, const double *e, cd_motor_circuit *c)
{
    memset(c, 0, sizeof *c); /* no iron-loss law, no friction: the per-unit circuit at f_n */
    c->pole_pairs = 1;
    c->rs = e[0];
    c->ls = e[1];
    c->m = pb->xm_fixed > 0.0 ? pb->xm_fixed : e[2];
    c->rw1 = e[3];
    c->rw2 = c->rw1 * (1.0 + e[4]);
    c->lw2 = e[5];
    c->lw1 = c->lw2 * (1.0 + e[6]);
    c->gc = pb->n_lin == NLIN ? pb->gc_ref * e[7] : pb->gc_fixed;
    if (pb->sat_fixed) {
        c->sat = pb->fixed_sat;
    } else if (pb->sat) {
        /* a law for the stator and one for the outer cage (motor_fit.h, "Saturation") */
        const double *q = e + pb->n_lin;
        c->sat.ls_share = pb->share_max / (1.0 + q[0]);
        c->sat.ls_knee_A = 1.0 + q[1];
        c->sat.lw2_share = pb->share_max / (1.0 + q[2]);
        c->sat.lw2_knee_A = ROTOR_KNEE_MIN + q[3];
    }
}

static void theta_to_circuit(const problem *pb, const double *th, cd_motor_circuit *c)
{
    double e[MAXP];
    for (int k = 0; k < pb->np; k++)
        e[k] = theta_exp(pb, th, k);
    exps_to_circuit(pb, e, c);
}

static void circuit_to_theta(const problem *pb, const cd_motor_circuit *c, double *th)
{
    th[0] = log(c->rs);
    th[1] = log(c->ls);
    th[2] = log(c->m);
    th[3] = log(c->rw1);
    th[4] = log(c->rw2 / c->rw1 - 1.0);
    th[5] = log(c->lw2);
    th[6] = log(c->lw1 / c->lw2 - 1.0);
    if (pb->n_lin == NLIN)
        th[7] = log(c->gc / pb->gc_ref);
    if (pb->sat) {
        double s1 = c->sat.ls_share / pb->share_max, s2 = c->sat.lw2_share / pb->share_max;
        th[pb->n_lin] = log(s1 / (1.0 - s1));
        th[pb->n_lin + 1] = log(c->sat.ls_knee_A - 1.0);
        th[pb->n_lin + 2] = log(s2 / (1.0 - s2));
        th[pb->n_lin + 3] = log(c->sat.lw2_knee_A - ROTOR_KNEE_MIN);
    }
}

/* ---- the circuit's catalogue quantities -------------------------------------------------- */

/* Values of all targets for circuit c (pu). sb_hint > 0: search the breakdown torque only near
 * that slip (Jacobian columns); otherwise scan from the rated slip. Returns the breakdown slip. */
static double circuit_values(const problem *pb, const cd_motor_circuit *c, double sb_hint,
                             double *val)
{
    cd_motor_point pt;
    double sb = 1.0, tb = 0.0;
    cd_motor_circuit_eval(c, 1.0, PU_F, pb->slip, &pt);
    val[CD_MOTOR_FIT_PN] = pt.p_mech / 3.0;
    val[CD_MOTOR_FIT_EFF] = pt.efficiency;
    val[CD_MOTOR_FIT_PF] = pt.power_factor;
    val[CD_MOTOR_FIT_IN] = pt.i_terminal;
    if (sb_hint > 0.0 && pb->sat) {
        /* Jacobian columns of the saturable fit: d T_max / d theta = d T(s_b) / d theta at the
         * maximum's own slip (envelope theorem, dT/ds = 0 there or s_b = 1 on the bound), one
         * saturated point instead of a search, started from the base point's */
        cd_motor_sat_hint h_tb = pb->hint_tb, h_lr = pb->hint_lr;
        h_tb.tol = h_lr.tol = SAT_COLUMN_TOL;
        sb = sb_hint;
        tb = cd_motor_circuit_torque_warm(c, 1.0, PU_F, sb, &h_tb);
        val[CD_MOTOR_FIT_TB] = tb / 3.0;
        cd_motor_circuit_eval_warm(c, 1.0, PU_F, 1.0, &h_lr, &pt);
        val[CD_MOTOR_FIT_TLR] = pt.torque / 3.0;
        val[CD_MOTOR_FIT_ILR] = pt.i_terminal;
        return sb;
    } else if (sb_hint > 0.0) {
        double lo = fmax(pb->slip, sb_hint * 0.78), hi = fmin(1.0, sb_hint * 1.28);
        if (lo >= hi)
            lo = hi * 0.78;
        cd_motor_circuit_torque_max_in(c, 1.0, PU_F, lo, hi, &sb, &tb);
    } else {
        cd_motor_circuit_max_torque_on(c, 1.0, PU_F, cd_motor_saturation_on(&c->sat) ? &pb->grid_sat : &pb->grid_lin,
                                       &sb, &tb);
    }
    val[CD_MOTOR_FIT_TB] = tb / 3.0;
    cd_motor_circuit_eval(c, 1.0, PU_F, 1.0, &pt);
    val[CD_MOTOR_FIT_TLR] = pt.torque / 3.0;
    val[CD_MOTOR_FIT_ILR] = pt.i_terminal;
    return sb;
}

/* Residual vector: active targets, then the prior pull. Returns its length; r[] non-finite
 * entries are replaced by a large value so a wild trial step is simply rejected. */
static int rows_of(const problem *pb, const double *th, const double *val, double *r)
{
    int t, k, m = 0;
    for (t = 0; t < CD_MOTOR_FIT_N_TARGETS; t++) {
        if (!(pb->mask & (1u << t)))
            continue;
        r[m] = (val[t] - pb->target[t]) / pb->target[t];
        if (!isfinite(r[m]))
            r[m] = 1e6;
        m++;
    }
    if (pb->sat) {
        /* keep the cages apart (Rw2/Rw1, Xw1/Xw2 >= 1.1): saturation can otherwise meet the
         * catalogue with two equal cages, which identify nothing */
        r[m++] = W_DISTINCT * fmax(0.0, DISTINCT_THETA - th[4]);
        r[m++] = W_DISTINCT * fmax(0.0, DISTINCT_THETA - th[6]);
    }
    for (k = 0; k < pb->np; k++)
        r[m++] = pb->w_prior * (th[k] - pb->prior[k]);
    return m;
}

/* The residuals of circuit c, theta th, with the breakdown slip hint sb_hint (circuit_values). */
static int residuals_of(problem *pb, const double *th, const cd_motor_circuit *c, double sb_hint, double *r,
                        double *sb_out)
{
    double val[CD_MOTOR_FIT_N_TARGETS], sb = circuit_values(pb, c, sb_hint, val);
    pb->n_eval++;
    if (sb_out)
        *sb_out = sb;
    return rows_of(pb, th, val, r);
}

static int memo_holds(const problem *pb, const point_memo *p, const double *th)
{
    return p->valid && p->mask == pb->mask && p->np == pb->np && p->sat == pb->sat &&
           memcmp(p->th, th, sizeof(double) * (size_t)pb->np) == 0;
}

/* circuit_values at theta th (no slip hint): from the memo when it holds th, else evaluated and
 * kept as the last point. Returns the breakdown slip. */
static double values_at(problem *pb, const double *th, double *val)
{
    cd_motor_circuit c;
    if (memo_holds(pb, &pb->memo, th)) {
        pb->last = pb->memo;
        memcpy(val, pb->memo.val, sizeof pb->memo.val);
        return pb->memo.sb;
    }
    theta_to_circuit(pb, th, &c);
    pb->last.sb = circuit_values(pb, &c, 0.0, pb->last.val);
    pb->last.valid = 1;
    pb->last.mask = pb->mask;
    pb->last.np = pb->np;
    pb->last.sat = pb->sat;
    memcpy(pb->last.th, th, sizeof(double) * (size_t)pb->np);
    memcpy(val, pb->last.val, sizeof pb->last.val);
    return pb->last.sb;
}

/* The point last evaluated by values_at is the one the optimiser now stands on. */
static void memo_keep(problem *pb)
{
    pb->memo = pb->last;
}

/* The residuals at theta th without a slip hint (values_at). */
static int residuals(problem *pb, const double *th, double *r, double *sb_out)
{
    double val[CD_MOTOR_FIT_N_TARGETS], sb = values_at(pb, th, val);
    pb->n_eval++;
    if (sb_out)
        *sb_out = sb;
    return rows_of(pb, th, val, r);
}

static double sumsq(const double *r, int m)
{
    double s = 0.0;
    int i;
    for (i = 0; i < m; i++)
        s += r[i] * r[i];
    return s;
}

/* Jacobian by forward differences; column-major jac[i + m*k]. */
static void jacobian(problem *pb, const double *th, const double *r0, int m, double sb,
                     double *jac)
{
    double tp[MAXP], rp[MAXM], e[MAXP];
    int k, i;
    for (k = 0; k < pb->np; k++)
        e[k] = theta_exp(pb, th, k);
    if (pb->sat) {
        cd_motor_circuit c;
        cd_motor_point pt;
        exps_to_circuit(pb, e, &c);
        memset(&pb->hint_tb, 0, sizeof pb->hint_tb);
        memset(&pb->hint_lr, 0, sizeof pb->hint_lr);
        cd_motor_circuit_torque_warm(&c, 1.0, PU_F, sb, &pb->hint_tb);
        cd_motor_circuit_eval_warm(&c, 1.0, PU_F, 1.0, &pb->hint_lr, &pt);
    }
    memcpy(tp, th, sizeof(double) * (size_t)pb->np);
    for (k = 0; k < pb->np; k++) {
        double h = FD_STEP, e_k = e[k];
        cd_motor_circuit c;
        tp[k] = th[k] + h;
        e[k] = theta_exp(pb, tp, k); /* the column's circuit: one exponential moves */
        exps_to_circuit(pb, e, &c);
        residuals_of(pb, tp, &c, sb, rp, NULL);
        for (i = 0; i < m; i++)
            jac[i + m * k] = (rp[i] - r0[i]) / h;
        tp[k] = th[k];
        e[k] = e_k;
    }
}

/* Solves the symmetric positive definite n x n system a x = b by Cholesky (a overwritten).
 * Returns -1 when a is not positive definite. */
static int chol_solve(double *a, int n, double *b)
{
    int i, j, k;
    for (j = 0; j < n; j++) {
        double d = a[j + n * j];
        for (k = 0; k < j; k++)
            d -= a[j + n * k] * a[j + n * k];
        if (!(d > 0.0))
            return -1;
        d = sqrt(d);
        a[j + n * j] = d;
        for (i = j + 1; i < n; i++) {
            double s = a[i + n * j];
            for (k = 0; k < j; k++)
                s -= a[i + n * k] * a[j + n * k];
            a[i + n * j] = s / d;
        }
    }
    for (i = 0; i < n; i++) {
        double s = b[i];
        for (k = 0; k < i; k++)
            s -= a[i + n * k] * b[k];
        b[i] = s / a[i + n * i];
    }
    for (i = n - 1; i >= 0; i--) {
        double s = b[i];
        for (k = i + 1; k < n; k++)
            s -= a[k + n * i] * b[k];
        b[i] = s / a[i + n * i];
    }
    return 0;
}

/* Levenberg-Marquardt with Marquardt's diagonal scaling and Nielsen's damping update
 * (Madsen, Nielsen, Tingleff, "Methods for non-linear least squares problems", 2004, 3.2).
 * Returns iterations taken; th updated in place. */
static int levmar(problem *pb, cd_motor_fit_ws *ws, double *th, int max_it)
{
    const int n = pb->np;
    double mu = 1e-3, nu = 2.0, sb, cost, step[MAXP], tt[MAXP], gmax = 0.0;
    int m, it, i, j, k, slow = 0, have_jac = 0;

    m = residuals(pb, th, ws->r, &sb);
    memo_keep(pb);
    cost = sumsq(ws->r, m);
    for (it = 0; it < max_it; it++) {
        double pred, cost_try, sb_try, smax = 0.0;
        if (cost < 1e-26)
            break;
        /* after a rejected step th is unchanged, and so are its Jacobian, gradient and J'J (the
         * same bits: the columns are a function of th alone); only the damping changes */
        if (!have_jac) {
            jacobian(pb, th, ws->r, m, sb, ws->jac);
            gmax = 0.0;
            for (j = 0; j < n; j++) {
                double s = 0.0;
                for (i = 0; i < m; i++)
                    s += ws->jac[i + m * j] * ws->r[i];
                ws->g[j] = s;
                if (fabs(s) > gmax)
                    gmax = fabs(s);
            }
            for (j = 0; j < n; j++) {
                for (k = 0; k <= j; k++) {
                    double s = 0.0;
                    for (i = 0; i < m; i++)
                        s += ws->jac[i + m * j] * ws->jac[i + m * k];
                    ws->jtj[j + n * k] = ws->jtj[k + n * j] = s;
                }
            }
            have_jac = 1;
        }
        if (gmax < 1e-18)
            break;
        for (;;) {
            memcpy(ws->a, ws->jtj, sizeof(double) * (size_t)(n * n)); /* chol_solve overwrites a */
            for (j = 0; j < n; j++) {
                ws->a[j + n * j] += mu * fmax(ws->a[j + n * j], 1e-12);
                step[j] = -ws->g[j];
            }
            if (chol_solve(ws->a, n, step) == 0)
                break;
            mu *= 10.0; /* not positive definite: more damping */
            if (mu > 1e20)
                return it;
        }
        smax = 0.0;
        for (j = 0; j < n; j++) {
            tt[j] = clampd(th[j] + step[j], THETA_MIN, THETA_MAX);
            if (fabs(step[j]) > smax)
                smax = fabs(step[j]);
        }
        residuals(pb, tt, ws->r_try, &sb_try);
        cost_try = sumsq(ws->r_try, m);
        /* predicted decrease of the quadratic model: -step.(2 g) - step.J'J.step */
        pred = 0.0;
        for (i = 0; i < m; i++) {
            double js = 0.0;
            for (j = 0; j < n; j++)
                js += ws->jac[i + m * j] * step[j];
            pred -= js * js + 2.0 * js * ws->r[i];
        }
        if (cost_try < cost && pred > 0.0) {
            double rho = (cost - cost_try) / pred, f = 2.0 * rho - 1.0;
            double rel = (cost - cost_try) / cost;
            memcpy(th, tt, sizeof(double) * (size_t)n);
            memcpy(ws->r, ws->r_try, sizeof(double) * (size_t)m);
            cost = cost_try;
            sb = sb_try;
            have_jac = 0;
            memo_keep(pb);
            mu *= fmax(1.0 / 3.0, 1.0 - f * f * f);
            nu = 2.0;
            if (smax < 1e-12 || rel < 1e-14)
                break;
            /* stagnation far from a fit: the data have no exact circuit near here */
            slow = rel < 1e-4 ? slow + 1 : 0;
            if (slow >= 8)
                break;
        } else {
            mu *= nu;
            nu *= 2.0;
            if (mu > 1e16)
                break;
        }
    }
    return it;
}

/* Minimum-norm Gauss-Newton on the targets alone (the prior switched off): from a point near
 * the family of exact circuits, it lands on the family with the smallest move. Steps that do
 * not reduce the target residual are halved, then abandoned. Returns iterations taken. */
static int gauss_newton_polish(problem *pb, cd_motor_fit_ws *ws, double *th)
{
    const int n = pb->np;
    double w_keep = pb->w_prior, sb, cost, tt[MAXP], y[MAXM];
    int m, it, i, j, k;

    pb->w_prior = 0.0;
    m = residuals(pb, th, ws->r, &sb) - n; /* the zero prior rows are not used */
    memo_keep(pb);
    cost = sumsq(ws->r, m);
    for (it = 0; it < GN_ITER && cost > 1e-28; it++) {
        double lam, cost_try = 0.0, sb_try = sb;
        jacobian(pb, th, ws->r, m + n, sb, ws->jac);
        /* (J J') y = r, step = -J' y, with a tiny ridge for near-dependent targets */
        for (i = 0; i < m; i++) {
            for (k = 0; k <= i; k++) {
                double s = 0.0;
                for (j = 0; j < n; j++)
                    s += ws->jac[i + (m + n) * j] * ws->jac[k + (m + n) * j];
                ws->a[i + m * k] = ws->a[k + m * i] = s;
            }
            ws->a[i + m * i] *= 1.0 + 1e-12;
            y[i] = ws->r[i];
        }
        if (chol_solve(ws->a, m, y) != 0)
            break;
        for (lam = 1.0; lam > 1e-3; lam *= 0.5) {
            for (j = 0; j < n; j++) {
                double s = 0.0;
                for (i = 0; i < m; i++)
                    s += ws->jac[i + (m + n) * j] * y[i];
                tt[j] = clampd(th[j] - lam * s, THETA_MIN, THETA_MAX);
            }
            residuals(pb, tt, ws->r_try, &sb_try);
            cost_try = sumsq(ws->r_try, m);
            if (cost_try < cost)
                break;
        }
        if (!(cost_try < cost))
            break;
        memo_keep(pb);
        memcpy(th, tt, sizeof(double) * (size_t)n);
        memcpy(ws->r, ws->r_try, sizeof(double) * (size_t)m);
        cost = cost_try;
        sb = sb_try;
    }
    pb->w_prior = w_keep;
    return it;
}

/* ---- starting circuits ------------------------------------------------------------------- */

/* A typical double-cage circuit for the data (pu), shaped by knobs. The rated point fixes Rs
 * (losses), Xm (reactive power) and, with the outer cage, Rw1 (slip). At standstill the outer
 * cage carries the current: the locked-rotor torque and current give the rotor resistance
 * Tlr / Ilr^2 and, from |Z| = 1 / Ilr, the leakage Xs + Xw2. Near breakdown the inner cage
 * carries it: Tb ~ 1 / (2 (Rs + sqrt(Rs^2 + X^2))) gives X = Xs + Xw1. */
static void typical_circuit(const problem *pb, const start_knobs *kn, double core_share,
                            cd_motor_circuit *c)
{
    const double s = pb->slip;
    const double pf = pb->target[CD_MOTOR_FIT_PF], eff = pb->target[CD_MOTOR_FIT_EFF];
    const double pn = eff * pf, tn = pn / (1.0 - s);
    const double losses = pf - pn, rem = losses - s * tn; /* stator copper + core */
    const double q = sqrt(fmax(1.0 - pf * pf, 1e-4));
    const double tb = pb->target[CD_MOTOR_FIT_TB], tlr = pb->target[CD_MOTOR_FIT_TLR];
    const double ilr = pb->target[CD_MOTOR_FIT_ILR];
    double pc = core_share * rem, rs, half, x_b, x_lr, r_lr, z2, g1;
    memset(c, 0, sizeof *c);

    rs = fmax(rem - pc, 0.05 * rem);
    c->pole_pairs = 1;
    c->gc = pc;
    c->rs = rs;
    c->m = kn->xm_scale / q;
    half = 1.0 / (2.0 * tb) - rs;
    x_b = half > 1.05 * rs ? sqrt(half * half - rs * rs) : 0.3 * rs + 0.02;
    r_lr = tlr / (ilr * ilr);
    z2 = 1.0 / (ilr * ilr) - (rs + r_lr) * (rs + r_lr);
    x_lr = z2 > 0.0 ? sqrt(z2) : 0.2 / ilr;
    if (x_lr > 0.8 * x_b)
        x_lr = 0.8 * x_b; /* the cages must differ: standstill leakage below breakdown's */
    c->ls = kn->xs_share * x_lr;
    c->lw2 = fmax(kn->x2_scale * (x_lr - c->ls), 0.05 * x_lr);
    c->lw1 = fmax(x_b - c->ls, 2.0 * c->lw2);
    c->rw2 = kn->r2_scale * r_lr;
    /* rated slip: rotor conductance s (1/Rw1 + 1/Rw2) ~ Tn */
    g1 = tn / s - 1.0 / c->rw2;
    c->rw1 = g1 > 0.0 ? 1.0 / g1 : s / tn;
    if (c->rw1 > c->rw2 / 1.5)
        c->rw1 = c->rw2 / 1.5;
}

/* ---- one fit ----------------------------------------------------------------------------- */

/* Fits with targets pb->mask from every start in turn, keeping the best; stops at the first
 * start whose worst target residual is within tol with distinct cages. */
typedef struct best_fit {
    double th[MAXP];
    double worst;
    int distinct;
    int found;
} best_fit;

static double worst_of(problem *pb, const double *th, double *val, double *sb)
{
    double w = 0.0;
    int t;
    *sb = values_at(pb, th, val);
    for (t = 0; t < CD_MOTOR_FIT_N_TARGETS; t++) {
        double r;
        if (!(pb->mask & (1u << t)))
            continue;
        r = fabs((val[t] - pb->target[t]) / pb->target[t]);
        if (!(r <= w))
            w = r; /* NaN propagates as the worst */
    }
    return w;
}

static int cages_distinct(const problem *pb, const double *th)
{
    cd_motor_circuit c;
    theta_to_circuit(pb, th, &c);
    return c.rw2 / c.rw1 >= CD_MOTOR_FIT_MIN_CAGE_RATIO && c.lw1 / c.lw2 >= CD_MOTOR_FIT_MIN_CAGE_RATIO;
}

/* ---- minimax refinement (NLopt SLSQP) ------------------------------------------------------ */

/* Acceptance asks every |residual| <= tol, so where least squares leaves a misfit the right
 * last step minimises the largest residual: min t subject to -t <= r_k(theta) <= t, solved by
 * NLopt's SLSQP (Kraft 1988) with the finite-difference Jacobian. */
typedef struct minimax_data {
    problem *pb;
    cd_motor_fit_ws *ws;
    int m; /* active targets */
    /* the last point evaluated: SLSQP asks for the gradient at the point its line search has
     * just accepted, whose residuals (a full breakdown-torque search, as costly as the whole
     * Jacobian) are then taken from here */
    int have_last;
    double x_last[MAXP], r_last[MAXM], sb_last;
} minimax_data;

static double minimax_objective(unsigned n, const double *x, double *grad, void *data)
{
    (void)data;
    if (grad) {
        memset(grad, 0, sizeof(double) * n);
        grad[n - 1] = 1.0;
    }
    return x[n - 1];
}

static void minimax_constraints(unsigned n_con, double *result, unsigned n, const double *x,
                                double *grad, void *data)
{
    minimax_data *d = data;
    const int np = d->pb->np, m = d->m;
    double sb;
    int i, k;
    (void)n_con;
    if (d->have_last && memcmp(x, d->x_last, sizeof(double) * (size_t)np) == 0) {
        memcpy(d->ws->r, d->r_last, sizeof(double) * (size_t)(m + np));
        sb = d->sb_last;
        d->pb->n_eval++; /* an evaluation asked for: the iteration count stays that of SLSQP */
    } else {
        residuals(d->pb, x, d->ws->r, &sb); /* prior weight is 0: the m target rows, then zeros */
        memcpy(d->x_last, x, sizeof(double) * (size_t)np);
        memcpy(d->r_last, d->ws->r, sizeof(double) * (size_t)(m + np));
        d->sb_last = sb;
        d->have_last = 1;
    }
    if (grad)
        jacobian(d->pb, x, d->ws->r, m + np, sb, d->ws->jac);
    for (i = 0; i < m; i++) {
        result[2 * i] = d->ws->r[i] - x[np];
        result[2 * i + 1] = -d->ws->r[i] - x[np];
        if (grad) {
            for (k = 0; k < np; k++) {
                double jk = d->ws->jac[i + (m + np) * k];
                grad[(size_t)(2 * i) * n + (size_t)k] = jk;
                grad[(size_t)(2 * i + 1) * n + (size_t)k] = -jk;
            }
            grad[(size_t)(2 * i) * n + (size_t)np] = -1.0;
            grad[(size_t)(2 * i + 1) * n + (size_t)np] = -1.0;
        }
    }
}

/* Refines th in place when the minimax optimum beats it; returns the evaluations used. */
static int minimax_refine(problem *pb, cd_motor_fit_ws *ws, double *th, double worst, int max_evals,
                          int distinct_bounds)
{
    const int np = pb->np;
    minimax_data d;
    double x[MAXP + 1], lb[MAXP + 1], ub[MAXP + 1], tol_c[2 * CD_MOTOR_FIT_N_TARGETS], f, w_keep;
    double val[CD_MOTOR_FIT_N_TARGETS], sb;
    int m = 0, t, k, n0 = pb->n_eval;
    nlopt_opt opt;

    for (t = 0; t < CD_MOTOR_FIT_N_TARGETS; t++)
        if (pb->mask & (1u << t))
            m++;
    opt = nlopt_create(NLOPT_LD_SLSQP, (unsigned)(np + 1));
    if (!opt)
        return 0;
    w_keep = pb->w_prior;
    pb->w_prior = 0.0;
    d.pb = pb;
    d.ws = ws;
    d.m = m;
    d.have_last = 0;
    for (k = 0; k < np; k++) {
        x[k] = th[k];
        lb[k] = THETA_MIN;
        ub[k] = THETA_MAX;
    }
    if (distinct_bounds) {
        /* the cages stay distinct as bounds, not as the least-squares rows they are elsewhere */
        lb[4] = lb[6] = DISTINCT_THETA;
        x[4] = fmax(x[4], lb[4]);
        x[6] = fmax(x[6], lb[6]);
    }
    x[np] = worst;
    lb[np] = 0.0;
    ub[np] = HUGE_VAL;
    for (k = 0; k < 2 * m; k++)
        tol_c[k] = 1e-12;
    nlopt_set_lower_bounds(opt, lb);
    nlopt_set_upper_bounds(opt, ub);
    nlopt_set_min_objective(opt, minimax_objective, NULL);
    nlopt_add_inequality_mconstraint(opt, (unsigned)(2 * m), minimax_constraints, &d, tol_c);
    nlopt_set_xtol_rel(opt, 1e-9);
    nlopt_set_maxeval(opt, max_evals);
    nlopt_optimize(opt, x, &f); /* any outcome: x is judged below like every other candidate */
    nlopt_destroy(opt);
    pb->w_prior = w_keep;
    /* keep distinct cages where the start had them */
    if (worst_of(pb, x, val, &sb) < worst && (cages_distinct(pb, x) || !cages_distinct(pb, th)))
        memcpy(th, x, sizeof(double) * (size_t)np);
    return (pb->n_eval - n0) / (np + 1);
}

/* One start: Levenberg-Marquardt pulled towards th (the prior), again almost unpulled, the
 * minimum-norm polish; best keeps the better of it and what it held (distinct cages first,
 * then the smaller worst residual). Returns the start's worst residual, *distinct its cages. */
static double run_start(problem *pb, cd_motor_fit_ws *ws, double *th, int lm_it, best_fit *best, int *distinct,
                        int *iterations, int *starts)
{
    double val[CD_MOTOR_FIT_N_TARGETS], sb, w;
    memcpy(pb->prior, th, sizeof(double) * MAXP);
    pb->w_prior = W_PRIOR;
    *iterations += levmar(pb, ws, th, lm_it);
    pb->w_prior = W_PRIOR_FINE;
    *iterations += levmar(pb, ws, th, lm_it / 4);
    *iterations += gauss_newton_polish(pb, ws, th);
    (*starts)++;
    w = worst_of(pb, th, val, &sb);
    *distinct = cages_distinct(pb, th);
    if (!best->found || (*distinct && !best->distinct) || (*distinct == best->distinct && w < best->worst)) {
        memcpy(best->th, th, sizeof best->th);
        best->worst = w;
        best->distinct = *distinct;
        best->found = 1;
    }
    return w;
}

static void fit_all_starts(problem *pb, cd_motor_fit_ws *ws, double core_share, double tol,
                           double tol_accept, int max_it, best_fit *best, int *iterations,
                           int *starts)
{
    double prev_w = -1.0;
    int k, prev_distinct = -1;
    best->found = 0;
    best->worst = INFINITY;
    best->distinct = 0;
    for (k = 0; k < N_START; k++) {
        cd_motor_circuit c;
        double th[MAXP], w;
        int distinct;
        typical_circuit(pb, &START[k], core_share, &c);
        circuit_to_theta(pb, &c, th);
        w = run_start(pb, ws, th, max_it, best, &distinct, iterations, starts);
        if (best->distinct && best->worst <= tol)
            break;
        /* two starts in a row ending at the same clear misfit: that is the data's best, not a
         * local trap (the infeasible half of the IEC set would otherwise try every start) */
        if (k > 0 && w > 2.0 * tol_accept && distinct == prev_distinct &&
            fabs(w - prev_w) <= 1e-2 * w)
            break;
        prev_w = w;
        prev_distinct = distinct;
    }
}

/* All starts, then the minimax refinement of the best when it is not an exact fit. */
static void fit_best(problem *pb, cd_motor_fit_ws *ws, double core_share, double tol_accept,
                     int max_it, best_fit *best, int *iterations, int *starts)
{
    const double tol_exact = 1e-3 * tol_accept;
    fit_all_starts(pb, ws, core_share, tol_exact, tol_accept, max_it, best, iterations, starts);
    /* far misses skip the minimax when the saturable fit follows (it gains some 30 %, never 4x) */
    if (best->found && best->worst > tol_exact && !(pb->minimax_skip_above > 0.0 && best->worst > pb->minimax_skip_above)) {
        double val[CD_MOTOR_FIT_N_TARGETS], sb;
        *iterations += minimax_refine(pb, ws, best->th, best->worst, pb->sat ? MINIMAX_EVALS_SAT : MINIMAX_EVALS, pb->sat);
        best->worst = worst_of(pb, best->th, val, &sb);
        best->distinct = cages_distinct(pb, best->th);
    }
}

/* ---- the saturable circuit ---------------------------------------------------------------- */

/* Starting saturation of the leakages: share, knee (pu of the rated current). The knee between
 * the breakdown current (~2-4 pu) and the locked-rotor current (5-8 pu) lets the rated point and
 * the breakdown torque keep the unsaturated leakage while the locked rotor draws more current. */
static const double SAT_START[][2] = {{0.85, 1.3}, {0.5, 3.0}, {0.3, 2.0}, {0.7, 1.8}};
#define N_SAT_START ((int)(sizeof SAT_START / sizeof SAT_START[0]))
#ifndef SAT_LM_DIV
#define SAT_LM_DIV 4 /* the saturable fit's LM iterations: a quarter of the linear fit's */
#endif

/* The minimax refinement of a saturable fit. SLSQP stalls where the largest residual changes
 * hands (the breakdown torque moving between the hump and standstill): restarted from its own
 * end point while that gains. */
static void sat_minimax_chain(problem *pb, cd_motor_fit_ws *ws, best_fit *bf, double tol_accept, int *iterations)
{
    double val[CD_MOTOR_FIT_N_TARGETS], sb;
    for (int r = 0; r < SAT_MINIMAX_RESTARTS && bf->worst > tol_accept; r++) {
        double before = bf->worst;
        *iterations += minimax_refine(pb, ws, bf->th, bf->worst, MINIMAX_EVALS_SAT, 1);
        bf->worst = worst_of(pb, bf->th, val, &sb);
        bf->distinct = cages_distinct(pb, bf->th);
        if (!(bf->worst < 0.98 * before))
            break;
        /* still far after a pass: no restart will fit it; the certificate's min-max
         * (certify_minimax) then looks from other starts */
        if (bf->worst > SAT_CHAIN_FAR * tol_accept)
            break;
    }
}

/* The fit with saturable leakages (pb->sat = 1): from the linear fit's best circuit and from the
 * typical circuits, each with every starting saturation in turn, until one fits exactly or within
 * a tenth of the tolerance; then the minimax refinement of the best when it is not exact, and of
 * the runner-up too when the best still misses narrowly. */
static void fit_saturable(problem *pb, cd_motor_fit_ws *ws, double core_share, double tol_accept, int max_it,
                          const double *th_lin, best_fit *best, int *iterations, int *starts)
{
    best_fit second = {.worst = INFINITY}; /* the best distinct start in another basin */
    const double tol_exact = 1e-3 * tol_accept;
    double prev_w = -1.0;
    int b, k, prev_distinct = -1, done = 0;
    best->found = 0;
    best->worst = INFINITY;
    best->distinct = 0;
    for (b = 0; b < 3 && !done; b++) {
        double base[MAXP];
        if (b == 1) {
            memcpy(base, th_lin, sizeof(double) * (size_t)pb->n_lin);
        } else {
            cd_motor_circuit c;
            problem lin = *pb;
            lin.sat = 0;
            lin.np = lin.n_lin;
            typical_circuit(pb, &START[b / 2], core_share, &c);
            circuit_to_theta(&lin, &c, base);
        }
        for (k = 0; k < N_SAT_START; k++) {
            double th[MAXP] = {0}, w, share = SAT_START[k][0] / SAT_SHARE_MAX;
            int distinct;
            memcpy(th, base, sizeof(double) * (size_t)pb->n_lin);
            th[pb->n_lin] = th[pb->n_lin + 2] = log(share / (1.0 - share));
            th[pb->n_lin + 1] = log(SAT_START[k][1] - 1.0);
            th[pb->n_lin + 3] = log(SAT_START[k][1] - ROTOR_KNEE_MIN);
            best_fit held = *best;
            w = run_start(pb, ws, th, max_it / SAT_LM_DIV, best, &distinct, iterations, starts);
            /* the runner-up: the start that did not become (or stopped being) the best */
            if (memcmp(best->th, th, sizeof best->th) == 0) {
                if (held.found && held.distinct && held.worst < second.worst)
                    second = held;
            } else if (distinct && w < second.worst) {
                memcpy(second.th, th, sizeof second.th);
                second.worst = w;
                second.distinct = second.found = 1;
            }
            if (best->distinct && best->worst <= tol_exact) {
                done = 1;
                break;
            }
            /* well inside the tolerance: the remaining starts could only polish a residual that
             * is already a tenth of it (the rough saturable landscape gives them ~1e-3 each) */
            if (best->distinct && best->worst <= SAT_GOOD_ENOUGH * tol_accept) {
                done = 1;
                break;
            }
            if (prev_w >= 0.0 && w > 2.0 * tol_accept && distinct == prev_distinct && fabs(w - prev_w) <= 1e-2 * w) {
                done = 1;
                break;
            }
            prev_w = w;
            prev_distinct = distinct;
        }
    }
    if (best->found && best->worst > tol_exact) {
        sat_minimax_chain(pb, ws, best, tol_accept, iterations);
        /* a near miss: the runner-up's basin may hold a fit the best's does not */
        if (best->worst > tol_accept && best->worst <= SAT_SECOND_CHANCE * tol_accept && second.found) {
            sat_minimax_chain(pb, ws, &second, tol_accept, iterations);
            if (second.distinct && second.worst < best->worst)
                *best = second;
        }
    }
}

/* ---- the certificate's min-max ----------------------------------------------------------- */

/* The epigraph min-max of the certificate (motor_fit.h, MINIMAX): min t s.t. |r_i| <= t over the
 * family of pb (bounds: the parameters' log range, the cages distinct by 1.1), by SLSQP from each
 * start in turn, passes repeated while they gain 2 %. SLSQP stalls where the largest residual
 * changes hands (the breakdown torque moving between the hump and standstill), hence the passes
 * and the starts; refined0: the first start is a min-max end point already (evaluated only).
 * best: the smallest worst residual found with distinct cages. */
static void certify_minimax(const problem *pb_in, cd_motor_fit_ws *ws, double (*starts)[MAXP], int n_starts,
                            int refined0, best_fit *best, int *iterations)
{
    problem pbw = *pb_in, *pb = &pbw; /* the evaluation counter and hints are scratch */
    double val[CD_MOTOR_FIT_N_TARGETS], sb;
    best->found = 0;
    best->worst = INFINITY;
    best->distinct = 0;
    for (int k = 0; k < n_starts; k++) {
        best_fit bf;
        memcpy(bf.th, starts[k], sizeof bf.th);
        for (int j = 0; j < pb->np; j++)
            bf.th[j] = clampd(bf.th[j], THETA_MIN, THETA_MAX);
        bf.th[4] = fmax(bf.th[4], DISTINCT_THETA);
        bf.th[6] = fmax(bf.th[6], DISTINCT_THETA);
        bf.worst = worst_of(pb, bf.th, val, &sb);
        for (int pass = 0; pass < CERT_PASSES && !(k == 0 && refined0); pass++) {
            double before = bf.worst;
            *iterations += minimax_refine(pb, ws, bf.th, bf.worst, CERT_EVALS, 1);
            bf.worst = worst_of(pb, bf.th, val, &sb);
            if (!(bf.worst < 0.98 * before))
                break;
        }
        bf.distinct = cages_distinct(pb, bf.th);
        if (bf.distinct && bf.worst < best->worst) {
            *best = bf;
            best->found = 1;
        }
    }
}

/* The bounds of the family that the circuit th presses against (CD_MOTOR_FIT_BOUND_* bits). */
static unsigned active_bounds_of(const problem *pb, const double *th)
{
    cd_motor_circuit c;
    unsigned b = 0;
    theta_to_circuit(pb, th, &c);
    if (pb->sat) {
        b |= c.sat.ls_share >= pb->share_max - 5e-3 ? CD_MOTOR_FIT_BOUND_LS_SHARE : 0u;
        b |= c.sat.ls_knee_A <= 1.01 ? CD_MOTOR_FIT_BOUND_LS_KNEE : 0u;
        b |= c.sat.lw2_share >= pb->share_max - 5e-3 ? CD_MOTOR_FIT_BOUND_LW2_SHARE : 0u;
        b |= c.sat.lw2_knee_A <= 1.01 * ROTOR_KNEE_MIN ? CD_MOTOR_FIT_BOUND_LW2_KNEE : 0u;
    }
    b |= th[4] <= DISTINCT_THETA + 1e-3 ? CD_MOTOR_FIT_BOUND_RW : 0u;
    b |= th[6] <= DISTINCT_THETA + 1e-3 ? CD_MOTOR_FIT_BOUND_XW : 0u;
    return b;
}

/* A linear circuit's parameters as a start in pb's family: the saturable one gets small shares. */
static void lift_start(const problem *pb, const double *th_lin, double *th)
{
    memset(th, 0, sizeof(double) * MAXP);
    memcpy(th, th_lin, sizeof(double) * (size_t)pb->n_lin);
    if (pb->sat) {
        double share = CERT_LIFT_SHARE / pb->share_max; /* max_sat_share >= 0.1: below 1 */
        th[pb->n_lin] = th[pb->n_lin + 2] = log(share / (1.0 - share));
        th[pb->n_lin + 1] = log(CERT_LIFT_KNEE - 1.0);
        th[pb->n_lin + 3] = log(CERT_LIFT_KNEE - ROTOR_KNEE_MIN);
    }
}

static int check_catalogue(const cd_motor_catalogue *cat, char *msg, size_t len)
{
    struct {
        const char *name;
        double v, lo, hi;
    } chk[] = {
        {"rated slip", cat->slip, 0.0, 1.0},
        {"efficiency", cat->eff, 0.0, 1.0},
        {"power factor", cat->pf, 0.0, 1.0 + 1e-12},
        {"breakdown torque ratio", cat->tb_ratio, 1.0 - 1e-12, 1e3},
        {"locked-rotor torque ratio", cat->tlr_ratio, 0.0, 1e3},
        {"locked-rotor current ratio", cat->ilr_ratio, 0.0, 1e3},
    };
    size_t k;
    for (k = 0; k < sizeof chk / sizeof chk[0]; k++) {
        if (!isfinite(chk[k].v) || chk[k].v <= chk[k].lo || chk[k].v >= chk[k].hi) {
            snprintf(msg, len, "%s = %g is outside (%g, %g)", chk[k].name, chk[k].v, chk[k].lo,
                     chk[k].hi);
            return -1;
        }
    }
    if (!isfinite(cat->in_ratio) || cat->in_ratio < 0.0) {
        snprintf(msg, len, "rated current ratio = %g, must be > 0 (or 0 = not given)",
                 cat->in_ratio);
        return -1;
    }
    return 0;
}

static void fill_result(const problem *pb, const double *th, cd_motor_fit_result *res)
{
    cd_motor_circuit c;
    double val[CD_MOTOR_FIT_N_TARGETS], sb;
    int t;
    theta_to_circuit(pb, th, &c);
    res->rs = c.rs;
    res->xs = c.ls;
    res->xm = c.m;
    res->rw1 = c.rw1;
    res->xw1 = c.lw1;
    res->rw2 = c.rw2;
    res->xw2 = c.lw2;
    res->gc = c.gc;
    res->model = (pb->sat || pb->sat_fixed) ? CD_MOTOR_FIT_SATURABLE : CD_MOTOR_FIT_LINEAR;
    res->sat_given = pb->sat_fixed;
    res->ls_sat_share = c.sat.ls_share;
    res->ls_sat_knee = c.sat.ls_knee_A;
    res->lw2_sat_share = c.sat.lw2_share;
    res->lw2_sat_knee = c.sat.lw2_knee_A;
    sb = circuit_values(pb, &c, 0.0, val);
    res->breakdown_slip = sb;
    res->ls_lr_ratio = res->lw2_lr_ratio = 1.0;
    if (cd_motor_saturation_on(&c.sat)) {
        /* the chord leakages of the saturated locked-rotor point over the unsaturated ones */
        cd_motor_point lr;
        cd_motor_circuit_eval(&c, 1.0, PU_F, 1.0, &lr);
        res->ls_lr_ratio = lr.ls / c.ls;
        res->lw2_lr_ratio = lr.lw2 / c.lw2;
    }
    res->implausible = res->ls_lr_ratio < CD_MOTOR_FIT_LR_LEAKAGE_MIN || res->lw2_lr_ratio < CD_MOTOR_FIT_LR_LEAKAGE_MIN;
    res->worst = 0.0;
    for (t = 0; t < CD_MOTOR_FIT_N_TARGETS; t++) {
        res->target[t] = (pb->mask & (1u << t)) ? pb->target[t] : 0.0;
        res->value[t] = val[t];
        res->resid[t] = (pb->mask & (1u << t)) ? (val[t] - pb->target[t]) / pb->target[t] : 0.0;
        if ((pb->mask & (1u << t)) && !(fabs(res->resid[t]) <= res->worst))
            res->worst = fabs(res->resid[t]);
    }
}

/* ---- the five-target family and the breakdown-torque floor -------------------------------- */

/* Gaussian elimination with partial pivoting on a 4 x 4 system (row-major a, b overwritten by
 * the solution). Returns -1 when singular. */
static int solve4(double a[4][4], double b[4])
{
    int i, j, k;
    for (k = 0; k < 4; k++) {
        int p = k;
        for (i = k + 1; i < 4; i++)
            if (fabs(a[i][k]) > fabs(a[p][k]))
                p = i;
        if (!(fabs(a[p][k]) > 1e-300))
            return -1;
        if (p != k) {
            for (j = 0; j < 4; j++) {
                double t = a[k][j];
                a[k][j] = a[p][j];
                a[p][j] = t;
            }
            {
                double t = b[k];
                b[k] = b[p];
                b[p] = t;
            }
        }
        for (i = k + 1; i < 4; i++) {
            double f = a[i][k] / a[k][k];
            for (j = k; j < 4; j++)
                a[i][j] -= f * a[k][j];
            b[i] -= f * b[k];
        }
    }
    for (i = 3; i >= 0; i--) {
        double s = b[i];
        for (j = i + 1; j < 4; j++)
            s -= a[i][j] * b[j];
        b[i] = s / a[i][i];
    }
    return 0;
}

/* Rows of h(s) (P + j s S - s^2) = C + j s K for the unknowns (P, S, C, K). */
static void family_rows(double complex h, double s, double a[2][4], double b[2])
{
    const double hr = creal(h), hi = cimag(h);
    a[0][0] = hr;
    a[0][1] = -hi * s;
    a[0][2] = -1.0;
    a[0][3] = 0.0;
    b[0] = hr * s * s;
    a[1][0] = hi;
    a[1][1] = hr * s;
    a[1][2] = 0.0;
    a[1][3] = -s;
    b[1] = hi * s * s;
}

/* The circuit of the family at (gc, Xs, Xm) meeting pn, eff, pf, tlr, ilr exactly (see
 * motor_fit.h, "Where it fails"); 0 and c written when it exists with distinct cages. */
static int family_circuit(double s, double pf, double tn, double tlr, double ilr, double gc,
                          double fx, double fk, cd_motor_circuit *c)
{
    const double q = sqrt(fmax(1.0 - pf * pf, 0.0));
    double complex is_n = (pf - gc) - I * q, zn, zl, ypn, ypl, hn, hl;
    double rs, a_lr, b2, xs, k0max, k0, am[4][4], bv[4], r2[2][4], b2v[2];
    double p, sum, cc, kk, disc, sq, s1, s2, k1, k2;
    int i, j;
    rs = (creal(is_n) - tn) / (creal(is_n) * creal(is_n) + q * q);
    if (!(rs > 0.0))
        return -1;
    zn = 1.0 / is_n;
    a_lr = (tlr + rs * (ilr * ilr - gc * gc)) / (1.0 + 2.0 * rs * gc);
    b2 = ilr * ilr - (a_lr + gc) * (a_lr + gc);
    if (!(b2 > 0.0))
        return -1;
    zl = 1.0 / (a_lr - I * sqrt(b2));
    xs = fx * cimag(zl);
    if (!(creal(zl) - rs > 0.0) || !(xs > 0.0))
        return -1;
    ypn = 1.0 / (zn - rs - I * xs);
    ypl = 1.0 / (zl - rs - I * xs);
    k0max = fmin(-cimag(ypn), -cimag(ypl));
    if (!(k0max > 0.0))
        return -1;
    k0 = fk * k0max;
    hn = (ypn + I * k0) / s;
    hl = ypl + I * k0;
    family_rows(hn, s, r2, b2v);
    for (i = 0; i < 2; i++) {
        for (j = 0; j < 4; j++)
            am[i][j] = r2[i][j];
        bv[i] = b2v[i];
    }
    family_rows(hl, 1.0, r2, b2v);
    for (i = 0; i < 2; i++) {
        for (j = 0; j < 4; j++)
            am[2 + i][j] = r2[i][j];
        bv[2 + i] = b2v[i];
    }
    if (solve4(am, bv) != 0)
        return -1;
    p = bv[0];
    sum = bv[1];
    cc = bv[2];
    kk = bv[3];
    disc = sum * sum - 4.0 * p;
    if (!(p > 0.0 && sum > 0.0 && disc > 0.0 && kk > 0.0))
        return -1;
    sq = sqrt(disc);
    s1 = 0.5 * (sum - sq);
    s2 = 0.5 * (sum + sq);
    k1 = (cc - kk * s1) / (s2 - s1);
    k2 = kk - k1;
    if (!(k1 > 0.0 && k2 > 0.0 && s1 > 0.0))
        return -1;
    memset(c, 0, sizeof *c);
    c->pole_pairs = 1;
    c->rs = rs;
    c->ls = xs;
    c->m = 1.0 / k0;
    c->lw1 = 1.0 / k1;
    c->rw1 = s1 * c->lw1;
    c->lw2 = 1.0 / k2;
    c->rw2 = s2 * c->lw2;
    c->gc = gc;
    if (!(c->rw2 >= CD_MOTOR_FIT_MIN_CAGE_RATIO * c->rw1 &&
          c->lw1 >= CD_MOTOR_FIT_MIN_CAGE_RATIO * c->lw2))
        return -1;
    return 0;
}

#define FLOOR_GC 5   /* core-loss conductance: 0, 1/5, ... of its largest value */
#define FLOOR_GRID 20 /* stator leakage and magnetising susceptance, each */

/* The floor's scan; *floor_c (may be NULL) the family member at the floor. */
static int tb_floor_scan(const cd_motor_catalogue *cat, double *ratio, cd_motor_circuit *floor_c)
{
    const double s = cat->slip, pf = cat->pf, tn = cat->eff * cat->pf / (1.0 - cat->slip);
    const double tb = cat->tb_ratio * tn, tlr = cat->tlr_ratio * tn, ilr = cat->ilr_ratio;
    double best = INFINITY;
    int ig, ix, ik, found = 0;
    cd_motor_scan_grid grid; /* the family's circuits are linear */
    *ratio = INFINITY;
    if (!(s > 0.0 && s < 1.0 && pf > 0.0 && pf <= 1.0 && pf - tn > 0.0 && tb > 0.0 && tlr > 0.0 &&
          ilr > 0.0))
        return -1;
    cd_motor_scan_grid_init(&grid, s, 0);
    for (ig = 0; ig < FLOOR_GC; ig++) {
        const double gc = (pf - tn) * ig / FLOOR_GC;
        for (ix = 0; ix < FLOOR_GRID; ix++) {
            for (ik = 0; ik < FLOOR_GRID; ik++) {
                cd_motor_circuit c;
                double t_max;
                if (family_circuit(s, pf, tn, tlr, ilr, gc, (ix + 0.5) / FLOOR_GRID,
                                   (ik + 0.5) / FLOOR_GRID, &c) != 0)
                    continue;
                if (cd_motor_circuit_max_torque_on(&c, 1.0, PU_F, &grid, NULL, &t_max) != 0)
                    continue;
                found = 1;
                if (t_max / 3.0 < best) {
                    best = t_max / 3.0;
                    if (floor_c)
                        *floor_c = c;
                }
            }
        }
    }
    if (!found)
        return 0;
    *ratio = best / tb;
    return 1;
}

int cd_motor_fit_tb_floor(const cd_motor_catalogue *cat, double *ratio)
{
    return tb_floor_scan(cat, ratio, NULL);
}

/* Appends to res->message, never overflowing. */
static void msg_add(cd_motor_fit_result *res, const char *fmt, double a, double b)
{
    size_t used = strlen(res->message);
    if (used + 1 < sizeof res->message)
        snprintf(res->message + used, sizeof res->message - used, fmt, a, b);
}

static void msg_add_s(cd_motor_fit_result *res, const char *s)
{
    size_t used = strlen(res->message);
    if (used + 1 < sizeof res->message)
        snprintf(res->message + used, sizeof res->message - used, "%s", s);
}

/* Appends the names of the bits set in bits (name(k) for bit k < n), joined by ", "; "none"
 * for no bit. */
static void msg_add_names(cd_motor_fit_result *res, unsigned bits, int n, const char *(*name)(int))
{
    int first = 1;
    for (int k = 0; k < n; k++) {
        if (!(bits & (1u << k)))
            continue;
        msg_add_s(res, first ? "" : ", ");
        msg_add_s(res, name(k));
        first = 0;
    }
    if (first)
        msg_add_s(res, "none");
}

/* Appends "conflicting targets: a, b, ..." for the targets flagged in res->conflict. */
static void msg_add_conflicts(cd_motor_fit_result *res)
{
    msg_add_s(res, "conflicting targets: ");
    msg_add_names(res, res->conflict, CD_MOTOR_FIT_N_TARGETS, cd_motor_fit_target_name);
}

/* Appends the MINIMAX certificate: the level reached, the targets at it, the bounds pressed. */
static void msg_add_minimax(cd_motor_fit_result *res)
{
    msg_add(res, "the min-max (min t with every |residual| <= t) over this family from %.0f starts reaches "
                 "%.3g %% at best, targets at that level: ", (double)res->minimax_starts, 100.0 * res->worst);
    msg_add_names(res, res->conflict, CD_MOTOR_FIT_N_TARGETS, cd_motor_fit_target_name);
    msg_add_s(res, "; bounds active: ");
    msg_add_names(res, res->active_bounds, CD_MOTOR_FIT_N_BOUNDS, cd_motor_fit_bound_name);
    msg_add_s(res, "; ");
}

/* Leave-one-out refits: which targets make the others impossible to meet. */
static void diagnose(problem *pb, cd_motor_fit_ws *ws, double core_share, double tol, int max_it,
                     cd_motor_fit_result *res)
{
    const unsigned full = pb->mask;
    double best_rest = INFINITY;
    int t, n_conf = 0;
    res->conflict = 0; /* the leave-one-out names its own; the certificate's are in the message */
    for (t = 0; t < CD_MOTOR_FIT_N_TARGETS; t++) {
        best_fit bf;
        if (!(full & (1u << t)))
            continue;
        pb->mask = full & ~(1u << t);
        fit_best(pb, ws, core_share, tol, max_it, &bf, &res->iterations, &res->starts);
        if (bf.found && bf.worst <= tol && bf.distinct) {
            res->conflict |= 1u << t;
            n_conf++;
        }
        if (bf.worst < best_rest)
            best_rest = bf.worst;
    }
    pb->mask = full;
    if (n_conf == 0) {
        /* no single target to blame: name those the best fit misses */
        for (t = 0; t < CD_MOTOR_FIT_N_TARGETS; t++)
            if ((full & (1u << t)) && fabs(res->resid[t]) > tol)
                res->conflict |= 1u << t;
    }
    msg_add_conflicts(res);
    if (n_conf > 0)
        msg_add(res, " (leaving out any one of them lets the others fit within %.2g %%)",
                100.0 * tol, 0.0);
    else
        msg_add(res, " (no single target explains it: leaving one out still misses by %.3g %%)",
                100.0 * best_rest, 0.0);
}

/* The catalogue as the circuit must meet it when friction and windage take share fs of the
 * rated losses at the shaft (motor_fit.h, "Loss shares"): the air gap then delivers
 * Pn + P_fw, i.e. efficiency eff + fs (1 - eff) at the same input, and every torque is the
 * shaft torque plus T_fw, taken at the rated speed for the breakdown torque (T_fw changes by
 * the breakdown slip's fraction of itself, ~1e-4 of T_b) and zero at standstill. */
static void air_gap_catalogue(const cd_motor_catalogue *shaft, double fs, cd_motor_catalogue *air, double *x)
{
    *air = *shaft;
    *x = fs * (1.0 / shaft->eff - 1.0); /* P_fw / Pn = T_fw,n / T_n */
    air->eff = shaft->eff + fs * (1.0 - shaft->eff);
    air->tb_ratio = (shaft->tb_ratio + *x) / (1.0 + *x);
    air->tlr_ratio = shaft->tlr_ratio / (1.0 + *x);
}

/* The result's targets and values at the shaft, as the user's catalogue states them: the fit
 * met the air-gap catalogue (air_gap_catalogue), which differs by the friction and windage
 * x = P_fw / Pn. Power: minus P_fw; efficiency: minus P_fw over the circuit's input; breakdown
 * torque: minus T_fw, as a ratio to the shaft's rated torque; locked rotor: T_fw = 0 there. */
static void report_at_shaft(const cd_motor_catalogue *shaft, double x, cd_motor_fit_result *res)
{
    /* per unit: power and torque of the rated input's base; T_n at the shaft */
    double tn = shaft->eff * shaft->pf / (1.0 - shaft->slip), pfw = x * shaft->eff * shaft->pf, *v = res->value;
    double p_in = v[CD_MOTOR_FIT_EFF] > 0.0 ? v[CD_MOTOR_FIT_PN] / v[CD_MOTOR_FIT_EFF] : NAN;
    if (!(x > 0.0))
        return;
    v[CD_MOTOR_FIT_PN] -= pfw;
    v[CD_MOTOR_FIT_EFF] -= pfw / p_in;
    v[CD_MOTOR_FIT_TB] -= x * tn; /* T_fw at the rated speed (air_gap_catalogue) */
    res->target[CD_MOTOR_FIT_PN] = shaft->eff * shaft->pf;
    res->target[CD_MOTOR_FIT_EFF] = shaft->eff;
    res->target[CD_MOTOR_FIT_TB] = shaft->tb_ratio * tn;
    res->target[CD_MOTOR_FIT_TLR] = shaft->tlr_ratio * tn;
    res->worst = 0.0;
    for (int t = 0; t < CD_MOTOR_FIT_N_TARGETS; t++) {
        if (!(res->active & (1u << t)))
            continue;
        res->resid[t] = (v[t] - res->target[t]) / res->target[t];
        if (!(fabs(res->resid[t]) <= res->worst))
            res->worst = fabs(res->resid[t]);
    }
}

/* The rated losses cannot be split as asked (message already in res): eff conflicts with pn. */
static int losses_conflict(cd_motor_fit_result *res, double t0)
{
    res->status = CD_MOTOR_FIT_INCONSISTENT;
    res->certificate = CD_MOTOR_FIT_CERT_LOSSES;
    res->conflict = (1u << CD_MOTOR_FIT_EFF) | (1u << CD_MOTOR_FIT_PN);
    res->worst = INFINITY;
    res->seconds = omp_get_wtime() - t0;
    return res->status;
}

int cd_motor_fit(const cd_motor_catalogue *shaft_cat, const cd_motor_fit_options *opt_in,
                 cd_motor_fit_ws *ws, cd_motor_fit_result *res)
{
    cd_motor_fit_options opt;
    cd_motor_catalogue air;
    const cd_motor_catalogue *cat = &air;
    problem pb, ps;
    const problem *pm = &pb; /* the family of the model reported */
    best_fit best;
    cd_motor_circuit floor_c;
    double t0 = omp_get_wtime(), tn, core_share, rem, fw_ratio, floor_ratio = INFINITY, th_lin[MAXP];
    int t, fam;

    if (opt_in)
        opt = *opt_in;
    else
        cd_motor_fit_options_default(&opt);
    memset(res, 0, sizeof *res);
    memset(&pb, 0, sizeof pb);
    if (check_catalogue(shaft_cat, res->message, sizeof res->message) != 0) {
        res->status = CD_MOTOR_FIT_BAD_INPUT;
        res->seconds = omp_get_wtime() - t0;
        return res->status;
    }
    if (!(opt.friction_share >= 0.0 && opt.friction_share < 1.0 && opt.core_loss_share < 1.0 &&
          (opt.core_loss_share < 0.0 || opt.core_loss_share + opt.friction_share < 1.0))) {
        res->status = CD_MOTOR_FIT_BAD_INPUT;
        snprintf(res->message, sizeof res->message,
                 "loss shares core_loss_share = %g, friction_share = %g: each must be in [0, 1) and "
                 "together below 1 (core_loss_share < 0 = fitted)", opt.core_loss_share, opt.friction_share);
        res->seconds = omp_get_wtime() - t0;
        return res->status;
    }
    if (!(opt.fixed_ls_share >= 0.0 && opt.fixed_ls_share < 1.0 && opt.fixed_lw2_share >= 0.0 && opt.fixed_lw2_share < 1.0) ||
        (opt.fixed_ls_share > 0.0 && !(opt.fixed_ls_knee > 1.0)) || (opt.fixed_lw2_share > 0.0 && !(opt.fixed_lw2_knee > 0.0))) {
        res->status = CD_MOTOR_FIT_BAD_INPUT;
        snprintf(res->message, sizeof res->message,
                 "given saturation: shares %g, %g must be in [0, 1), the stator knee above the rated current (%g pu) "
                 "and the cage knee positive (%g pu)", opt.fixed_ls_share, opt.fixed_lw2_share, opt.fixed_ls_knee,
                 opt.fixed_lw2_knee);
        res->seconds = omp_get_wtime() - t0;
        return res->status;
    }
    if (!(opt.fixed_xm >= 0.0 && isfinite(opt.fixed_xm))) {
        res->status = CD_MOTOR_FIT_BAD_INPUT;
        snprintf(res->message, sizeof res->message, "given magnetising reactance %g pu: must be positive (0 = fitted)",
                 opt.fixed_xm);
        res->seconds = omp_get_wtime() - t0;
        return res->status;
    }
    pb.xm_fixed = opt.fixed_xm;
    if (!(opt.max_sat_share >= CD_MOTOR_FIT_MIN_SAT_SHARE && opt.max_sat_share <= CD_MOTOR_FIT_MAX_SAT_SHARE)) {
        res->status = CD_MOTOR_FIT_BAD_INPUT;
        snprintf(res->message, sizeof res->message, "cap of the saturable leakage share %g: must be in [%g, %g]",
                 opt.max_sat_share, CD_MOTOR_FIT_MIN_SAT_SHARE, CD_MOTOR_FIT_MAX_SAT_SHARE);
        res->seconds = omp_get_wtime() - t0;
        return res->status;
    }
    pb.share_max = opt.max_sat_share;
    air_gap_catalogue(shaft_cat, opt.friction_share, &air, &fw_ratio);
    pb.slip = cat->slip;
    cd_motor_scan_grid_init(&pb.grid_lin, pb.slip, 0); /* the slip is in (0, 1): check_catalogue */
    cd_motor_scan_grid_init(&pb.grid_sat, pb.slip, 1);
    tn = cat->eff * cat->pf / (1.0 - cat->slip);
    pb.target[CD_MOTOR_FIT_PN] = cat->eff * cat->pf;
    pb.target[CD_MOTOR_FIT_EFF] = cat->eff;
    pb.target[CD_MOTOR_FIT_PF] = cat->pf;
    pb.target[CD_MOTOR_FIT_TB] = cat->tb_ratio * tn;
    pb.target[CD_MOTOR_FIT_TLR] = cat->tlr_ratio * tn;
    pb.target[CD_MOTOR_FIT_ILR] = cat->ilr_ratio;
    pb.target[CD_MOTOR_FIT_IN] = cat->in_ratio;
    pb.mask = (1u << CD_MOTOR_FIT_IN) - 1u;
    if (cat->in_ratio > 0.0)
        pb.mask |= 1u << CD_MOTOR_FIT_IN;
    for (t = 0; t < CD_MOTOR_FIT_N_TARGETS; t++)
        res->target[t] = (pb.mask & (1u << t)) ? pb.target[t] : 0.0;
    res->active = pb.mask;

    /* Rotor copper loss is s times the air-gap power, so eff < 1 - s for any circuit. */
    rem = cat->pf * (1.0 - cat->eff / (1.0 - cat->slip)); /* stator copper + core, pu */
    if (!(rem > 0.0)) {
        snprintf(res->message, sizeof res->message,
                 "conflicting targets: eff, pn (efficiency %.4g with rated slip %.4g: the rotor "
                 "copper loss alone keeps any circuit below 1 - s = %.4g)",
                 cat->eff, cat->slip, 1.0 - cat->slip);
        return losses_conflict(res, t0);
    }
    pb.gc_ref = rem;
    res->friction_torque = fw_ratio * shaft_cat->eff * shaft_cat->pf / (1.0 - shaft_cat->slip); /* x T_n, pu */
    if (opt.core_loss_share < 0.0) {
        pb.np = pb.n_lin = NLIN;
        core_share = CD_MOTOR_FIT_CORE_PRIOR;
    } else {
        /* the share is of the total rated losses, pf (1 - eff) at the shaft */
        pb.np = pb.n_lin = NLIN - 1;
        pb.gc_fixed = opt.core_loss_share * shaft_cat->pf * (1.0 - shaft_cat->eff);
        core_share = pb.gc_fixed / rem; /* of the stator copper + core losses: the starts' split */
        if (core_share >= 1.0) {
            snprintf(res->message, sizeof res->message,
                     "core_loss_share = %g of the rated losses leaves nothing for the stator copper: the "
                     "rotor copper loss (slip %.4g) already takes %.3g of them",
                     opt.core_loss_share, cat->slip, 1.0 - rem / (shaft_cat->pf * (1.0 - shaft_cat->eff)));
            return losses_conflict(res, t0);
        }
    }

    /* aim at 1e-3 of the tolerance: a start that only meets the tolerance does not stop the
     * search, but is accepted below when no start does better */
    if (opt.fixed_ls_share > 0.0 || opt.fixed_lw2_share > 0.0) {
        /* the saturation is given: every circuit tried carries it */
        pb.sat_fixed = 1;
        pb.fixed_sat.ls_share = opt.fixed_ls_share;
        pb.fixed_sat.ls_knee_A = opt.fixed_ls_knee;
        pb.fixed_sat.lw2_share = opt.fixed_lw2_share;
        pb.fixed_sat.lw2_knee_A = opt.fixed_lw2_knee;
        opt.saturation = 0;
    }
    pb.minimax_skip_above = opt.saturation ? 4.0 * opt.tolerance : 0.0;
    fit_best(&pb, ws, core_share, opt.tolerance, opt.max_iterations, &best, &res->iterations,
             &res->starts);
    pb.minimax_skip_above = 0.0;
    fill_result(&pb, best.th, res);
    memcpy(th_lin, best.th, sizeof th_lin);
    ps = pb;
    if (!(res->worst <= opt.tolerance && best.distinct) && opt.saturation) {
        /* the linear circuit cannot meet the catalogue: saturable leakages (motor_fit.h) */
        best_fit bs;
        ps.sat = 1;
        ps.np = pb.n_lin + NSAT;
        fit_saturable(&ps, ws, core_share, opt.tolerance, opt.max_iterations, best.th, &bs, &res->iterations,
                      &res->starts);
        res->sat_worst = bs.found ? bs.worst : INFINITY;
        /* the saturable circuit when it fits, or when it misses by less (then reported as the
         * best fit, with the failure) */
        if (bs.found && (bs.distinct || !best.distinct) && bs.worst < res->worst) {
            fill_result(&ps, bs.th, res);
            best = bs;
            pm = &ps;
        }
    }
    fam = -1; /* the linear floor: scanned for the motors that miss only (a scan costs about a fit) */
    if (!(res->worst <= opt.tolerance && best.distinct)) {
        /* no fit yet: the certificate's min-max over the family of the model reported, from its
         * best fit, the linear best fit and the linear floor circuit (lifted into the saturable
         * family with small shares), and the best fit with more and with less saturation */
        double starts[5][MAXP];
        int n_st = 0;
        best_fit bm;
        fam = tb_floor_scan(cat, &floor_ratio, &floor_c);
        memcpy(starts[n_st++], best.th, sizeof starts[0]);
        if (pm->sat)
            lift_start(pm, th_lin, starts[n_st++]);
        if (fam == 1) {
            problem lin = *pm;
            double th_f[MAXP] = {0};
            lin.sat = 0;
            lin.np = lin.n_lin;
            circuit_to_theta(&lin, &floor_c, th_f); /* gc = 0 at the floor: clamped to the bound */
            lift_start(pm, th_f, starts[n_st++]);
        }
        if (pm->sat) {
            for (int d = -1; d <= 1; d += 2) {
                memcpy(starts[n_st], best.th, sizeof starts[0]);
                starts[n_st][pm->n_lin] += 1.5 * d;
                starts[n_st][pm->n_lin + 2] += 1.5 * d;
                n_st++;
            }
        }
        /* the saturable best fit comes out of the minimax chain already (fit_saturable) */
        certify_minimax(pm, ws, starts, n_st, pm->sat, &bm, &res->iterations);
        res->refine_worst = res->worst;
        res->minimax_worst = bm.found ? bm.worst : INFINITY;
        res->minimax_starts = n_st;
        if (bm.found && bm.distinct && (!best.distinct || bm.worst < res->worst)) {
            fill_result(pm, bm.th, res);
            best = bm;
        }
        res->active_bounds = active_bounds_of(pm, best.th);
    }
    if (res->worst <= opt.tolerance && best.distinct) {
        res->status = CD_MOTOR_FIT_OK;
        res->active_bounds = 0;
    } else if (res->worst <= opt.tolerance) {
        res->status = CD_MOTOR_FIT_NOT_DISTINCT;
        snprintf(res->message, sizeof res->message,
                 "the targets are met only with nearly equal cages (Rw2/Rw1 = %.4g, "
                 "Xw1/Xw2 = %.4g): a single cage would do, the double cage is not identifiable",
                 res->rw2 / res->rw1, res->xw1 / res->xw2);
    } else {
        res->status = CD_MOTOR_FIT_INCONSISTENT;
        res->tb_floor = fam == 1 ? floor_ratio : INFINITY;
        snprintf(res->message, sizeof res->message,
                 "no %s double-cage circuit meets every target within %.3g %%: best fit misses by "
                 "%.3g %%; ", cd_motor_fit_model_str(res->model), 100.0 * opt.tolerance, 100.0 * res->worst);
        if (res->model == CD_MOTOR_FIT_LINEAR && fam == 0) {
            res->certificate = CD_MOTOR_FIT_CERT_NO_FAMILY;
            res->conflict = (1u << CD_MOTOR_FIT_PN) | (1u << CD_MOTOR_FIT_EFF) |
                            (1u << CD_MOTOR_FIT_PF) | (1u << CD_MOTOR_FIT_TLR) |
                            (1u << CD_MOTOR_FIT_ILR);
            msg_add_s(res, "no circuit with positive parameters and distinct cages meets pn, eff, "
                           "pf, tlr and ilr together, whatever tb (the rated point and the locked "
                           "rotor conflict: the cages cannot give that locked-rotor current and "
                           "torque with that rated slip and power factor); ");
        } else if (res->model == CD_MOTOR_FIT_LINEAR && fam == 1 && floor_ratio > 1.0 + opt.tolerance) {
            res->certificate = CD_MOTOR_FIT_CERT_TB_FLOOR;
            res->cert_bound = floor_ratio - 1.0;
            res->conflict = (1u << CD_MOTOR_FIT_TB) | (1u << CD_MOTOR_FIT_EFF);
            msg_add(res, "tb conflicts with eff (and pn, pf, tlr, ilr): every circuit meeting those "
                         "exactly has a maximum torque of at least %.4g x the catalogue's, the "
                         "floor being reached with all non-rotor losses in Rs (the most the "
                         "efficiency allows); ",
                    floor_ratio, 0.0);
        } else {
            res->certificate = CD_MOTOR_FIT_CERT_MINIMAX;
            res->cert_bound = res->worst;
            res->conflict = 0;
            for (t = 0; t < CD_MOTOR_FIT_N_TARGETS; t++)
                if ((res->active & (1u << t)) && fabs(res->resid[t]) >= CERT_AT_MAX * res->worst)
                    res->conflict |= 1u << t;
            msg_add_minimax(res);
        }
        if (opt.diagnose) {
            unsigned cert = res->conflict;
            diagnose(&pb, ws, core_share, opt.tolerance, opt.max_iterations, res);
            res->conflict |= cert;
        } else if (res->conflict) {
            msg_add_conflicts(res);
        }
    }
    report_at_shaft(shaft_cat, fw_ratio, res);
    res->seconds = omp_get_wtime() - t0;
    return res->status;
}

/* ---- batch ------------------------------------------------------------------------------- */

int cd_motor_fit_batch(const cd_motor_catalogue *cat, size_t n, const cd_motor_fit_options *opt,
                       int n_threads, cd_motor_fit_result *res)
{
    int failed = 0;
    long long i, nn = (long long)n;
    if (n_threads <= 0)
        n_threads = omp_get_max_threads();
#pragma omp parallel num_threads(n_threads) reduction(| : failed)
    {
        cd_motor_fit_ws *ws = cd_motor_fit_ws_create();
        if (!ws)
            failed = 1;
        /* dynamic: fit times differ by two orders of magnitude between motors */
#pragma omp for schedule(dynamic, 4)
        for (i = 0; i < nn; i++) {
            if (ws)
                cd_motor_fit(&cat[i], opt, ws, &res[i]);
            else
                memset(&res[i], 0, sizeof res[i]);
        }
        cd_motor_fit_ws_destroy(ws);
    }
    return failed ? -1 : 0;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Linear interpolation between order statistics (the "R-7" quantile definition). */
static double quantile(const double *sorted, size_t n, double q)
{
    double h = q * (double)(n - 1);
    size_t lo = (size_t)floor(h);
    if (lo + 1 >= n)
        return sorted[n - 1];
    return sorted[lo] + (h - (double)lo) * (sorted[lo + 1] - sorted[lo]);
}

int cd_motor_fit_quality_of(const cd_motor_fit_result *res, size_t n, cd_motor_fit_quality *q)
{
    double *w;
    size_t i, in1 = 0, in01 = 0;
    memset(q, 0, sizeof *q);
    q->n = n;
    if (n == 0)
        return 0;
    w = malloc(n * sizeof *w);
    if (!w)
        return -1;
    for (i = 0; i < n; i++) {
        int usable = res[i].status == CD_MOTOR_FIT_OK;
        w[i] = res[i].status == CD_MOTOR_FIT_BAD_INPUT ? INFINITY : res[i].worst;
        if (isnan(w[i]))
            w[i] = INFINITY;
        if (res[i].status > 0)
            q->n_ok++;
        if (usable && w[i] <= 0.01)
            in1++;
        if (usable && w[i] <= 0.001)
            in01++;
        q->total_seconds += res[i].seconds;
        if (res[i].seconds > q->max_seconds)
            q->max_seconds = res[i].seconds;
    }
    qsort(w, n, sizeof *w, cmp_double);
    q->share_within_1pct = (double)in1 / (double)n;
    q->share_within_01pct = (double)in01 / (double)n;
    q->median_worst = quantile(w, n, 0.5);
    q->p95_worst = quantile(w, n, 0.95);
    free(w);
    return 0;
}

void cd_motor_fit_to_si(const cd_motor_fit_result *res, double u_rms, double i_base, double f_hz,
                        int pole_pairs, cd_motor_circuit *c)
{
    const double zb = u_rms / i_base, lb = zb / (6.283185307179586476925286766559 * f_hz);
    memset(c, 0, sizeof *c);
    c->pole_pairs = pole_pairs;
    c->rs = res->rs * zb;
    c->ls = res->xs * lb;
    c->m = res->xm * lb;
    c->rw1 = res->rw1 * zb;
    c->lw1 = res->xw1 * lb;
    c->rw2 = res->rw2 * zb;
    c->lw2 = res->xw2 * lb;
    c->gc = res->gc / zb;
    /* torque base 3 U_b I_b p / w_n; the speed references of the loss laws are the caller's */
    c->friction_torque_Nm = res->friction_torque * 3.0 * u_rms * i_base * pole_pairs /
                            (6.283185307179586476925286766559 * f_hz);
    c->core_ref_Hz = f_hz;
    if (res->model == CD_MOTOR_FIT_SATURABLE) {
        c->sat.ls_share = res->ls_sat_share;
        c->sat.ls_knee_A = res->ls_sat_knee * i_base;
        c->sat.lw2_share = res->lw2_sat_share;
        c->sat.lw2_knee_A = res->lw2_sat_knee * i_base;
    }
}

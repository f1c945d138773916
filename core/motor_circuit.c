/* motor_circuit: steady-state double-cage equivalent circuit (MODELS.md A2; see motor_circuit.h
 * for the equations and the loss convention). */
#include "motor_circuit.h"

#include "complex_div.h"

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#define TWO_PI 6.283185307179586476925286766559

/* Points of the log-spaced scan that brackets the breakdown torque. 48 points between the rated
 * slip (>= 0.003 in practice) and 1 are spaced by <= 13 % in slip: a torque hump narrower than
 * that would not be a physical double-cage characteristic. */
#define SCAN_POINTS 48
/* A saturated circuit's points cost a fixed-point solve each: 24 points, <= 30 % apart in slip,
 * still bracket a hump of the double cage's width (the refinement then gives the maximum). */
#define SCAN_POINTS_SAT 24
_Static_assert(SCAN_POINTS <= CD_MOTOR_SCAN_POINTS_MAX && SCAN_POINTS_SAT <= CD_MOTOR_SCAN_POINTS_MAX,
               "cd_motor_scan_grid holds every scan's points");
#define BRENT_TOL 1e-8   /* in ln(slip); torque error ~ 1e-16 relative at the maximum */
#define BRENT_MAX_IT 100

int cd_motor_circuit_check(const cd_motor_circuit *c, char *err, size_t errlen)
{
    const char *names[7] = {"rs", "ls", "m", "rw1", "lw1", "rw2", "lw2"};
    const double v[7] = {c->rs, c->ls, c->m, c->rw1, c->lw1, c->rw2, c->lw2};
    int k;
    if (c->pole_pairs < 1) {
        snprintf(err, errlen, "motor circuit: pole_pairs = %d, must be >= 1", c->pole_pairs);
        return -1;
    }
    for (k = 0; k < 7; k++) {
        if (!isfinite(v[k]) || v[k] <= 0.0) {
            snprintf(err, errlen, "motor circuit: %s = %g, must be finite and > 0", names[k], v[k]);
            return -1;
        }
    }
    if (!isfinite(c->gc) || c->gc < 0.0) {
        snprintf(err, errlen, "motor circuit: gc = %g, must be finite and >= 0", c->gc);
        return -1;
    }
    if (!(c->core_ref_Hz >= 0.0 && isfinite(c->core_ref_Hz)) ||
        !(c->core_hysteresis_share >= 0.0 && c->core_hysteresis_share <= 1.0)) {
        snprintf(err, errlen, "motor circuit: core_ref_Hz = %g, core_hysteresis_share = %g: must be "
                 ">= 0 and in [0, 1]", c->core_ref_Hz, c->core_hysteresis_share);
        return -1;
    }
    {
        const cd_motor_saturation *t = &c->sat;
        const char *nm[3] = {"ls", "lw1", "lw2"};
        const double share[3] = {t->ls_share, t->lw1_share, t->lw2_share};
        const double knee[3] = {t->ls_knee_A, t->lw1_knee_A, t->lw2_knee_A};
        for (k = 0; k < 3; k++)
            if (!(share[k] >= 0.0 && share[k] < 1.0) || (share[k] > 0.0 && !(knee[k] > 0.0 && isfinite(knee[k])))) {
                snprintf(err, errlen, "motor circuit: %s saturation share %g, knee %g A: the share must be in [0, 1) "
                         "and, when > 0, the knee finite and > 0", nm[k], share[k], knee[k]);
                return -1;
            }
        if (!(t->m_coeff >= 0.0 && isfinite(t->m_coeff)) || (t->m_coeff > 0.0 && !(t->m_knee_Wb > 0.0 && isfinite(t->m_knee_Wb)))) {
            snprintf(err, errlen, "motor circuit: main-flux saturation coefficient %g, knee %g Wb: the coefficient must "
                     "be finite and >= 0 and, when > 0, the knee finite and > 0", t->m_coeff, t->m_knee_Wb);
            return -1;
        }
    }
    if (!(c->friction_torque_Nm >= 0.0 && isfinite(c->friction_torque_Nm)) ||
        !(c->windage_share >= 0.0 && c->windage_share <= 1.0) ||
        (c->friction_torque_Nm > 0.0 && !(c->friction_ref_speed_rad_s > 0.0 && isfinite(c->friction_ref_speed_rad_s)))) {
        snprintf(err, errlen, "motor circuit: friction_torque_Nm = %g, windage_share = %g, reference speed "
                 "%g rad/s: must be >= 0, in [0, 1] and > 0", c->friction_torque_Nm, c->windage_share,
                 c->friction_ref_speed_rad_s);
        return -1;
    }
    return 0;
}

double cd_motor_core_conductance(const cd_motor_circuit *c, double f_hz)
{
    double a = c->core_hysteresis_share, f = fabs(f_hz);
    if (c->core_ref_Hz <= 0.0)
        return c->gc;
    /* hysteresis loss ~ f Psi^2 and eddy loss ~ f^2 Psi^2, with U ~ f Psi at the terminals */
    f = fmax(f, 1e-3 * c->core_ref_Hz);
    return c->gc * (a * c->core_ref_Hz / f + (1.0 - a));
}

double cd_motor_friction_torque(const cd_motor_circuit *c, double w, double *dtorque_dw)
{
    double b = c->windage_share, x;
    if (!(c->friction_torque_Nm > 0.0)) {
        if (dtorque_dw)
            *dtorque_dw = 0.0;
        return 0.0;
    }
    /* bearing friction ~ w (viscous, vanishing at rest), windage ~ w^2 */
    x = w / c->friction_ref_speed_rad_s;
    if (dtorque_dw)
        *dtorque_dw = c->friction_torque_Nm * ((1.0 - b) + 2.0 * b * fabs(x)) / c->friction_ref_speed_rad_s;
    return c->friction_torque_Nm * ((1.0 - b) * x + b * x * fabs(x));
}

/* Rotor-side admittance (magnetising branch and both cages in parallel) and the cage
 * admittances, per phase. */
/* 1 / (j x): Smith's division by a purely imaginary x > 0 is exactly (+0, -1 / x) (ratio 0, so
 * the real part is 0 / x and the imaginary -1 / x), hence the same bits as cd_cdiv without its
 * branches; it runs at every point of every torque-speed search. */
static double complex magnetising_admittance(double x)
{
    if (x > 0.0 && cd_cdiv_in_range(x))
        return cd_cmplx(0.0, -1.0 / x);
    return cd_cdiv(1.0, I * x);
}

static double complex rotor_admittance(const cd_motor_circuit *c, double w, double s,
                                       double complex *y1, double complex *y2)
{
    *y1 = cd_cdiv(s, c->rw1 + I * (s * w * c->lw1));
    *y2 = cd_cdiv(s, c->rw2 + I * (s * w * c->lw2));
    return magnetising_admittance(w * c->m) + *y1 + *y2;
}

/* ---- saturation: the chord-inductance fixed point ------------------------------------------
 * Unknowns z: the magnitudes that the active laws depend on (|Is|, |Iw1|, |Iw2| RMS, |E| / w).
 * Given z, the chord values make the circuit linear; its solution gives the magnitudes m(z), and
 * the saturated point is z = m(z). Newton on g(z) = m(z) - z with a difference Jacobian, from
 * the unsaturated solution, steps halved while |g| does not fall. */

#define SAT_MAX_LAWS 4
#define SAT_TOL 1e-14      /* |g| (knee units) of a saturated point */
#define SCAN_SAT_TOL 1e-6  /* the same at the points of a bracketing scan */

typedef struct sat_laws {
    int n;                   /* active laws */
    int which[SAT_MAX_LAWS]; /* 0 ls, 1 lw1, 2 lw2, 3 m */
} sat_laws;

/* always_inline where the compiler has it (complex_div.h): the saturated solve's helpers are
 * inlined into one copy per number of active laws, whose loops the compiler then unrolls */
#define CD_ALWAYS_INLINE CD_CDIV_INLINE

/* fmax(x, 0.0) to the bit (+0 for -0 and for NaN, as glibc's maxsd-based fmax gives), inline:
 * GCC calls libm's fmax, at every trial point of every saturated solve */
static inline double nonneg(double x)
{
    return x > 0.0 ? x : 0.0;
}

static void active_laws(const cd_motor_saturation *t, sat_laws *l)
{
    l->n = 0;
    if (t->ls_share > 0.0)
        l->which[l->n++] = 0;
    if (t->lw1_share > 0.0)
        l->which[l->n++] = 1;
    if (t->lw2_share > 0.0)
        l->which[l->n++] = 2;
    if (t->m_coeff > 0.0)
        l->which[l->n++] = 3;
}

/* The linear circuit c at (u_rms, w, s): magnitudes |Is|, |Iw1|, |Iw2|, |E| / w into mag[4].
 * Real arithmetic only (the inner loop of every saturated point): with Yk = s / (Rk + j s w Lk),
 * Yr = 1 / (j w M) + Y1 + Y2 and D = 1 + (Rs + j w Ls) Yr, |E| = U / |D|, |Is| = |E| |Yr|,
 * |Iwk| = |E| |Yk|. */
static void linear_magnitudes(const cd_motor_circuit *c, double u_rms, double w, double s, double mag[4])
{
    double x1 = s * w * c->lw1, x2 = s * w * c->lw2, d1 = c->rw1 * c->rw1 + x1 * x1, d2 = c->rw2 * c->rw2 + x2 * x2;
    double yr_re = s * c->rw1 / d1 + s * c->rw2 / d2;
    double yr_im = -1.0 / (w * c->m) - s * x1 / d1 - s * x2 / d2;
    double xs = w * c->ls, den_re = 1.0 + c->rs * yr_re - xs * yr_im, den_im = c->rs * yr_im + xs * yr_re;
    double e = u_rms / sqrt(den_re * den_re + den_im * den_im);
    mag[0] = e * sqrt(yr_re * yr_re + yr_im * yr_im);
    mag[1] = e * fabs(s) / sqrt(d1);
    mag[2] = e * fabs(s) / sqrt(d2);
    mag[3] = e / w;
}

/* Chord values of the unsaturated circuit c at magnitudes z (of the active laws) into lin. */
static CD_ALWAYS_INLINE void chord_circuit(const cd_motor_circuit *c, const sat_laws *l, int nl, const double *z,
                                           cd_motor_circuit *lin)
{
    const cd_motor_saturation *t = &c->sat;
    for (int k = 0; k < nl; k++) {
        double x = nonneg(z[k]);
        switch (l->which[k]) {
        case 0:
            lin->ls = c->ls * cd_sat_leak_ratio(t->ls_share, x / t->ls_knee_A);
            break;
        case 1:
            lin->lw1 = c->lw1 * cd_sat_leak_ratio(t->lw1_share, x / t->lw1_knee_A);
            break;
        case 2:
            lin->lw2 = c->lw2 * cd_sat_leak_ratio(t->lw2_share, x / t->lw2_knee_A);
            break;
        default:
            lin->m = c->m * cd_sat_main_ratio(t->m_coeff, x / t->m_knee_Wb);
            break;
        }
    }
}

/* g(z) = m(z) - z, scaled by the knees, for the nl = l->n active laws; returns |g|. */
static CD_ALWAYS_INLINE double sat_residual(const cd_motor_circuit *c, const sat_laws *l, int nl, double u_rms,
                                            double w, double s, const double *z, const double *knee,
                                            cd_motor_circuit *lin, double *g, double *mag)
{
    double n = 0.0;
    chord_circuit(c, l, nl, z, lin);
    linear_magnitudes(lin, u_rms, w, s, mag);
    for (int k = 0; k < nl; k++) {
        g[k] = (mag[l->which[k]] - z[k]) / knee[k];
        n += g[k] * g[k];
    }
    return sqrt(n);
}

/* Solves the n x n system a x = b (n <= 4, row-major a) by elimination with partial pivoting;
 * -1 when singular. Inlined for each n by solve_small. */
static CD_ALWAYS_INLINE int solve_n(double a[SAT_MAX_LAWS][SAT_MAX_LAWS], double *b, int n)
{
    for (int c = 0; c < n; c++) {
        int p = c;
        for (int r = c + 1; r < n; r++)
            if (fabs(a[r][c]) > fabs(a[p][c]))
                p = r;
        if (!(fabs(a[p][c]) > 1e-300))
            return -1;
        for (int k = 0; k < n; k++) {
            double t = a[c][k];
            a[c][k] = a[p][k];
            a[p][k] = t;
        }
        {
            double t = b[c];
            b[c] = b[p];
            b[p] = t;
        }
        for (int r = c + 1; r < n; r++) {
            double f = a[r][c] / a[c][c];
            for (int k = c; k < n; k++)
                a[r][k] -= f * a[c][k];
            b[r] -= f * b[c];
        }
    }
    for (int r = n - 1; r >= 0; r--) {
        for (int k = r + 1; k < n; k++)
            b[r] -= a[r][k] * b[k];
        b[r] /= a[r][r];
    }
    return 0;
}

/* solve_n with n a constant in each branch: the compiler unrolls the elimination of the two laws
 * of a fitted circuit (the same operations in the same order, so the same bits) */
static CD_ALWAYS_INLINE int solve_small(double a[SAT_MAX_LAWS][SAT_MAX_LAWS], double *b, int n)
{
    switch (n) {
    case 1:
        return solve_n(a, b, 1);
    case 2:
        return solve_n(a, b, 2);
    case 3:
        return solve_n(a, b, 3);
    default:
        return solve_n(a, b, n);
    }
}

typedef cd_motor_sat_hint sat_hint;

/* saturated_solve's iteration for the laws l, nl = l->n of them (*lin: c without its laws). */
static CD_ALWAYS_INLINE int saturated_solve_n(const cd_motor_circuit *c, double u_rms, double f_hz, double slip,
                                              cd_motor_circuit *lin, double *mag_out, sat_hint *hint, double tol,
                                              const sat_laws *lp, int nl)
{
    const cd_motor_saturation *t = &c->sat;
    const double w = TWO_PI * f_hz;
    double mag[4], mag_t[4], z[SAT_MAX_LAWS], knee[SAT_MAX_LAWS], g[SAT_MAX_LAWS], norm;
    double jac[SAT_MAX_LAWS][SAT_MAX_LAWS];
    int above = 0, fresh = 0, rc;
    for (int k = 0; k < nl; k++) {
        const double kn[4] = {t->ls_knee_A, t->lw1_knee_A, t->lw2_knee_A, t->m_knee_Wb};
        knee[k] = kn[lp->which[k]];
    }
    if (!(hint && hint->valid)) {
        /* cold: from the unsaturated solution, exact when it is below every knee (a warm start
         * goes straight to the iteration, which lands on that same solution there) */
        linear_magnitudes(c, u_rms, w, slip, mag);
        for (int k = 0; k < nl; k++) {
            z[k] = mag[lp->which[k]];
            above |= z[k] > knee[k];
        }
    }
    if (!above && !(hint && hint->valid)) {
        memcpy(mag_out, mag, sizeof mag);
        return 0; /* every law linear at the unsaturated solution: it is the saturated one */
    }
    if (hint && hint->valid) {
        memcpy(z, hint->z, sizeof z);
        memcpy(jac, hint->jac, sizeof jac);
        fresh = 1;
        if (hint->prev_valid && slip > 0.0 && hint->slip > 0.0 && hint->slip_prev > 0.0 &&
            hint->slip != hint->slip_prev) {
            /* along a sequence of slips (a scan): the line through the last two fixed points,
             * in ln s, where the new slip is not much further than they are apart */
            double r = log(slip / hint->slip) / log(hint->slip / hint->slip_prev);
            if (fabs(r) <= 1.5)
                for (int k = 0; k < nl; k++)
                    z[k] = nonneg(z[k] + r * (z[k] - hint->z_prev[k]));
        }
    }
    norm = sat_residual(c, lp, nl, u_rms, w, slip, z, knee, lin, g, mag);
    {
        /* Newton with a difference Jacobian (in knee units) at the start, then Broyden's update
         * of it ("good" Broyden: one residual per iteration); a step that does not lower |g| is
         * halved, and the Jacobian recomputed when halving was needed. */
        cd_motor_circuit tmp = *lin; /* every value the active laws do not touch */
        for (int it = 0; it < 60 && norm > tol; it++) {
            double a[SAT_MAX_LAWS][SAT_MAX_LAWS], step[SAT_MAX_LAWS], lam = 1.0, zt[SAT_MAX_LAWS], gt[SAT_MAX_LAWS], nt = norm;
            int h;
            if (!fresh) {
                for (int j = 0; j < nl; j++) {
                    double zp[SAT_MAX_LAWS], gp[SAT_MAX_LAWS], hh = 1e-7 * fmax(z[j], knee[j]);
                    memcpy(zp, z, sizeof zp);
                    zp[j] += hh;
                    sat_residual(c, lp, nl, u_rms, w, slip, zp, knee, &tmp, gp, mag_t);
                    for (int i = 0; i < nl; i++)
                        jac[i][j] = (gp[i] - g[i]) * knee[j] / hh;
                }
                fresh = 1;
            }
            memcpy(a, jac, sizeof a);
            for (int i = 0; i < nl; i++)
                step[i] = -g[i];
            if (solve_small(a, step, nl) != 0)
                return -1;
            for (h = 0; h < 40; h++, lam *= 0.5) {
                for (int k = 0; k < nl; k++)
                    zt[k] = nonneg(z[k] + lam * step[k] * knee[k]);
                nt = sat_residual(c, lp, nl, u_rms, w, slip, zt, knee, &tmp, gt, mag_t);
                if (nt < norm)
                    break;
            }
            if (h == 40)
                break;
            if (h > 0) {
                fresh = 0; /* the model was poor: a new difference Jacobian */
            } else {
                /* Broyden: J += (dg - J dz) dz' / dz'dz, dz in knee units */
                double dz[SAT_MAX_LAWS], dd = 0.0;
                for (int k = 0; k < nl; k++) {
                    dz[k] = (zt[k] - z[k]) / knee[k];
                    dd += dz[k] * dz[k];
                }
                for (int i = 0; dd > 0.0 && i < nl; i++) {
                    double r = gt[i] - g[i];
                    for (int k = 0; k < nl; k++)
                        r -= jac[i][k] * dz[k];
                    for (int k = 0; k < nl; k++)
                        jac[i][k] += r * dz[k] / dd;
                }
            }
            memcpy(z, zt, sizeof z);
            memcpy(g, gt, sizeof g);
            memcpy(mag, mag_t, sizeof mag);
            *lin = tmp;
            norm = nt;
        }
    }
    lin->sat = (cd_motor_saturation){0};
    rc = norm <= 100.0 * tol ? 0 : -1;
    if (hint) {
        hint->prev_valid = hint->valid && rc == 0 && fresh;
        hint->slip_prev = hint->slip;
        memcpy(hint->z_prev, hint->z, sizeof z);
        hint->valid = rc == 0 && fresh;
        hint->slip = slip;
        memcpy(hint->z, z, sizeof z);
        memcpy(hint->jac, jac, sizeof jac);
    }
    memcpy(mag_out, mag, sizeof mag);
    return rc;
}


/* cd_motor_circuit_saturated with a warm start (h may be NULL) and the final magnitudes of
 * linear_magnitudes into mag_out. */
static int saturated_solve(const cd_motor_circuit *c, double u_rms, double f_hz, double slip,
                           cd_motor_circuit *lin, double *mag_out, sat_hint *hint, double tol)
{
    sat_laws l;
    if (hint && hint->tol > 0.0)
        tol = hint->tol;
    *lin = *c;
    memset(&lin->sat, 0, sizeof lin->sat);
    if (!cd_motor_saturation_on(&c->sat)) {
        linear_magnitudes(c, u_rms, TWO_PI * f_hz, slip, mag_out);
        return 0;
    }
    active_laws(&c->sat, &l);
    switch (l.n) {
    case 1:
        return saturated_solve_n(c, u_rms, f_hz, slip, lin, mag_out, hint, tol, &l, 1);
    case 2: /* the fit's circuits: the stator and the outer cage */
        return saturated_solve_n(c, u_rms, f_hz, slip, lin, mag_out, hint, tol, &l, 2);
    default:
        return saturated_solve_n(c, u_rms, f_hz, slip, lin, mag_out, hint, tol, &l, l.n);
    }
}

int cd_motor_circuit_saturated(const cd_motor_circuit *c, double u_rms, double f_hz, double slip,
                               cd_motor_circuit *lin)
{
    double mag[4];
    return saturated_solve(c, u_rms, f_hz, slip, lin, mag, NULL, SAT_TOL);
}

static void eval_linear(const cd_motor_circuit *c, double u_rms, double f_hz, double slip,
                        cd_motor_point *out);

void cd_motor_circuit_eval_warm(const cd_motor_circuit *c, double u_rms, double f_hz, double slip,
                                cd_motor_sat_hint *hint, cd_motor_point *out)
{
    cd_motor_circuit lin;
    double mag[4];
    if (!cd_motor_saturation_on(&c->sat)) {
        eval_linear(c, u_rms, f_hz, slip, out);
        return;
    }
    saturated_solve(c, u_rms, f_hz, slip, &lin, mag, hint, SAT_TOL);
    eval_linear(&lin, u_rms, f_hz, slip, out);
}

/* Torque of a saturated circuit, 3 p / w sum |Iwk|^2 Rwk / s, from the fixed point's magnitudes
 * (the chord circuit's own torque to rounding). */
static double saturated_torque(const cd_motor_circuit *c, double u_rms, double f_hz, double slip, sat_hint *hint,
                               double tol)
{
    cd_motor_circuit lin;
    double mag[4], w = TWO_PI * f_hz;
    saturated_solve(c, u_rms, f_hz, slip, &lin, mag, hint, tol);
    if (slip == 0.0)
        return 0.0;
    return 3.0 * c->pole_pairs / w * (mag[1] * mag[1] * c->rw1 + mag[2] * mag[2] * c->rw2) / slip;
}

void cd_motor_circuit_eval(const cd_motor_circuit *c, double u_rms, double f_hz, double slip,
                           cd_motor_point *out)
{
    cd_motor_circuit lin;
    if (!cd_motor_saturation_on(&c->sat)) {
        eval_linear(c, u_rms, f_hz, slip, out);
        return;
    }
    cd_motor_circuit_saturated(c, u_rms, f_hz, slip, &lin);
    eval_linear(&lin, u_rms, f_hz, slip, out);
}

static void eval_linear(const cd_motor_circuit *c, double u_rms, double f_hz, double slip,
                        cd_motor_point *out)
{
    const double w = TWO_PI * f_hz;
    double complex y1, y2, yr, zs, z, is, e, iw1, iw2, it;
    double s_abs, g = cd_motor_core_conductance(c, f_hz), t_fw;

    yr = rotor_admittance(c, w, slip, &y1, &y2);
    zs = c->rs + I * (w * c->ls);
    z = zs + cd_cdiv(1.0, yr);
    is = cd_cdiv(u_rms, z);
    e = cd_cdiv(is, yr);           /* air-gap (magnetising) voltage */
    iw1 = e * y1;
    iw2 = e * y2;
    it = is + g * u_rms;

    out->slip = slip;
    out->z_re = creal(z);
    out->z_im = cimag(z);
    out->is_re = creal(is);
    out->is_im = cimag(is);
    out->it_re = creal(it);
    out->it_im = cimag(it);
    out->iw1_re = creal(iw1);
    out->iw1_im = cimag(iw1);
    out->iw2_re = creal(iw2);
    out->iw2_im = cimag(iw2);
    out->i_terminal = cabs(it);
    out->i_stator = cabs(is);
    /* Air-gap power per phase is Re(E conj(Iw)) summed over cages = sum |Iw|^2 Rw / s; taking
     * it from E and the cage admittances keeps it finite at s = 0. */
    out->p_airgap = 3.0 * creal(e * conj(iw1 + iw2));
    out->torque = out->p_airgap * c->pole_pairs / w;
    out->speed = w * (1.0 - slip) / c->pole_pairs;
    t_fw = cd_motor_friction_torque(c, out->speed, NULL);
    out->shaft_torque = out->torque - t_fw;
    out->p_friction = t_fw * out->speed;
    out->p_mech = out->p_airgap * (1.0 - slip) - out->p_friction;
    out->p_in = 3.0 * u_rms * creal(it);
    out->q_in = -3.0 * u_rms * cimag(it);
    out->p_cu_stator = 3.0 * c->rs * creal(is * conj(is));
    out->p_cu_rotor = 3.0 * (c->rw1 * creal(iw1 * conj(iw1)) + c->rw2 * creal(iw2 * conj(iw2)));
    out->p_core = 3.0 * g * u_rms * u_rms;
    s_abs = 3.0 * u_rms * out->i_terminal;
    out->power_factor = s_abs > 0.0 ? out->p_in / s_abs : 0.0;
    out->efficiency = (out->p_in > 0.0 && out->p_mech > 0.0) ? out->p_mech / out->p_in : 0.0;
    out->ls = c->ls;
    out->lw1 = c->lw1;
    out->lw2 = c->lw2;
    out->m = c->m;
}

double cd_motor_circuit_torque(const cd_motor_circuit *c_in, double u_rms, double f_hz, double slip)
{
    const double w = TWO_PI * f_hz;
    double complex y1, y2, yr, zs, e;
    double e2, x1, x2, t1, t2;
    const cd_motor_circuit *c = c_in;
    if (cd_motor_saturation_on(&c_in->sat))
        return saturated_torque(c_in, u_rms, f_hz, slip, NULL, SAT_TOL);

    yr = rotor_admittance(c, w, slip, &y1, &y2);
    zs = c->rs + I * (w * c->ls);
    e = cd_cdiv(u_rms, 1.0 + zs * yr);
    e2 = creal(e * conj(e));
    /* |Iw|^2 Rw / s = |E|^2 s Rw / (Rw^2 + (s w Lw)^2) */
    x1 = slip * w * c->lw1;
    x2 = slip * w * c->lw2;
    t1 = slip * c->rw1 / (c->rw1 * c->rw1 + x1 * x1);
    t2 = slip * c->rw2 / (c->rw2 * c->rw2 + x2 * x2);
    return 3.0 * c->pole_pairs / w * e2 * (t1 + t2);
}

double cd_motor_circuit_torque_warm(const cd_motor_circuit *c, double u_rms, double f_hz, double slip,
                                    cd_motor_sat_hint *hint)
{
    if (cd_motor_saturation_on(&c->sat)) {
        double tq = saturated_torque(c, u_rms, f_hz, slip, hint, SAT_TOL);
        return tq;
    }
    return cd_motor_circuit_torque(c, u_rms, f_hz, slip);
}

/* Torque in a search: the saturated points start from the previous one's solution. */
static double torque_h(const cd_motor_circuit *c, double u_rms, double f_hz, sat_hint *h, double slip)
{
    if (cd_motor_saturation_on(&c->sat))
        return saturated_torque(c, u_rms, f_hz, slip, h, SAT_TOL);
    return cd_motor_circuit_torque(c, u_rms, f_hz, slip);
}

/* The same at a point of the bracketing scan, whose torques are only compared with each other:
 * the fixed point to SCAN_SAT_TOL (the refinement, at SAT_TOL, gives the value). */
static double torque_scan(const cd_motor_circuit *c, double u_rms, double f_hz, sat_hint *h, double slip)
{
    if (cd_motor_saturation_on(&c->sat))
        return saturated_torque(c, u_rms, f_hz, slip, h, SCAN_SAT_TOL);
    return cd_motor_circuit_torque(c, u_rms, f_hz, slip);
}

/* Brent's minimisation of -torque(exp(u)) on [a, b]: parabolic steps with golden-section
 * fall-back (Brent 1973, "Algorithms for minimization without derivatives", ch. 5). */
static double brent_max(const cd_motor_circuit *c, double u_rms, double f_hz, sat_hint *h, double a, double b,
                        double *t_best)
{
    const double cgold = 0.3819660112501051;
    double x, w, v, fx, fw, fv, d = 0.0, e = 0.0;
    int it;
    x = w = v = a + cgold * (b - a);
    fx = fw = fv = -torque_h(c, u_rms, f_hz, h, exp(x));
    for (it = 0; it < BRENT_MAX_IT; it++) {
        double xm = 0.5 * (a + b);
        double tol1 = BRENT_TOL * 0.5, tol2 = 2.0 * tol1;
        double u, fu;
        if (fabs(x - xm) <= tol2 - 0.5 * (b - a))
            break;
        if (fabs(e) > tol1) {
            double r = (x - w) * (fx - fv);
            double q = (x - v) * (fx - fw);
            double p = (x - v) * q - (x - w) * r;
            double etemp = e;
            q = 2.0 * (q - r);
            if (q > 0.0)
                p = -p;
            q = fabs(q);
            e = d;
            if (fabs(p) >= fabs(0.5 * q * etemp) || p <= q * (a - x) || p >= q * (b - x)) {
                e = (x >= xm) ? a - x : b - x;
                d = cgold * e;
            } else {
                d = p / q;
                u = x + d;
                if (u - a < tol2 || b - u < tol2)
                    d = (xm - x >= 0.0) ? tol1 : -tol1;
            }
        } else {
            e = (x >= xm) ? a - x : b - x;
            d = cgold * e;
        }
        u = (fabs(d) >= tol1) ? x + d : x + ((d >= 0.0) ? tol1 : -tol1);
        fu = -torque_h(c, u_rms, f_hz, h, exp(u));
        if (fu <= fx) {
            if (u >= x)
                a = x;
            else
                b = x;
            v = w;
            fv = fw;
            w = x;
            fw = fx;
            x = u;
            fx = fu;
        } else {
            if (u < x)
                a = u;
            else
                b = u;
            if (fu <= fw || w == x) {
                v = w;
                fv = fw;
                w = u;
                fw = fu;
            } else if (fu <= fv || v == x || v == w) {
                v = u;
                fv = fu;
            }
        }
    }
    *t_best = -fx;
    return x;
}

/* Maximum in [lo, hi] (ln-slip bounds), also comparing the end points: Brent converges to an
 * interior point and a maximum sitting on a bound (s = 1) must not be missed. */
static void max_in_bracket(const cd_motor_circuit *c, double u_rms, double f_hz, sat_hint *h, double lo,
                           double hi, double *s_b, double *t_b)
{
    double t_in, x = brent_max(c, u_rms, f_hz, h, lo, hi, &t_in);
    double t_hi = torque_h(c, u_rms, f_hz, h, exp(hi));
    double t_lo = torque_h(c, u_rms, f_hz, h, exp(lo));
    *s_b = exp(x);
    *t_b = t_in;
    if (t_hi > *t_b) {
        *s_b = exp(hi);
        *t_b = t_hi;
    }
    if (t_lo > *t_b) {
        *s_b = exp(lo);
        *t_b = t_lo;
    }
}

int cd_motor_circuit_breakdown(const cd_motor_circuit *c, double u_rms, double f_hz,
                               double slip_from, double *slip_b, double *torque_b)
{
    sat_hint hint = {0}, *h = &hint; /* warm starts along the search (saturated circuits) */
    double u0, du, t_prev, t_cur, sb, tb;
    int k;
    if (!(slip_from > 0.0 && slip_from < 1.0))
        return -1;
    u0 = log(slip_from);
    du = -u0 / (SCAN_POINTS - 1);
    t_prev = torque_h(c, u_rms, f_hz, h, slip_from);
    for (k = 1; k < SCAN_POINTS; k++) {
        double u = (k == SCAN_POINTS - 1) ? 0.0 : u0 + k * du;
        t_cur = torque_h(c, u_rms, f_hz, h, exp(u));
        if (t_cur < t_prev) {
            /* first descent: the maximum lies between grid points k-2 and k */
            double lo = (k >= 2) ? u0 + (k - 2) * du : u0;
            max_in_bracket(c, u_rms, f_hz, h, lo, u, &sb, &tb);
            if (slip_b)
                *slip_b = sb;
            if (torque_b)
                *torque_b = tb;
            return 0;
        }
        t_prev = t_cur;
    }
    /* rising all the way: the largest torque is at standstill */
    if (slip_b)
        *slip_b = 1.0;
    if (torque_b)
        *torque_b = t_prev;
    return 0;
}

int cd_motor_scan_grid_init(cd_motor_scan_grid *g, double slip_from, int saturated)
{
    int k;
    if (!(slip_from > 0.0 && slip_from < 1.0))
        return -1;
    g->n = saturated ? SCAN_POINTS_SAT : SCAN_POINTS;
    g->u0 = log(slip_from);
    g->du = -g->u0 / (g->n - 1);
    g->slip[0] = slip_from; /* itself, not exp(ln slip_from) */
    for (k = 1; k < g->n; k++)
        g->slip[k] = exp(k == g->n - 1 ? 0.0 : g->u0 + k * g->du);
    return 0;
}

int cd_motor_circuit_max_torque_on(const cd_motor_circuit *c, double u_rms, double f_hz,
                                   const cd_motor_scan_grid *g, double *slip_max, double *torque_max)
{
    sat_hint hint = {0}, *h = &hint; /* warm starts along the search (saturated circuits) */
    const int np = g->n;
    double t_best, sb, tb;
    int k, k_best = 0;
    if (np != (cd_motor_saturation_on(&c->sat) ? SCAN_POINTS_SAT : SCAN_POINTS))
        return -1;
    t_best = torque_scan(c, u_rms, f_hz, h, g->slip[0]);
    for (k = 1; k < np; k++) {
        double t = torque_scan(c, u_rms, f_hz, h, g->slip[k]);
        if (t > t_best) {
            t_best = t;
            k_best = k;
        }
    }
    /* the largest grid torque lies within one grid step of the maximum */
    max_in_bracket(c, u_rms, f_hz, h, g->u0 + (k_best > 0 ? k_best - 1 : 0) * g->du,
                   k_best + 1 >= np - 1 ? 0.0 : g->u0 + (k_best + 1) * g->du, &sb, &tb);
    if (slip_max)
        *slip_max = sb;
    if (torque_max)
        *torque_max = tb;
    return 0;
}

int cd_motor_circuit_max_torque(const cd_motor_circuit *c, double u_rms, double f_hz,
                                double slip_from, double *slip_max, double *torque_max)
{
    cd_motor_scan_grid g;
    if (cd_motor_scan_grid_init(&g, slip_from, cd_motor_saturation_on(&c->sat)) != 0)
        return -1;
    return cd_motor_circuit_max_torque_on(c, u_rms, f_hz, &g, slip_max, torque_max);
}

int cd_motor_circuit_torque_max_in(const cd_motor_circuit *c, double u_rms, double f_hz,
                                   double slip_lo, double slip_hi, double *slip_b,
                                   double *torque_b)
{
    sat_hint hint = {0}, *h = &hint; /* warm starts along the search (saturated circuits) */
    double sb, tb;
    if (!(slip_lo > 0.0 && slip_lo < slip_hi && slip_hi <= 1.0))
        return -1;
    max_in_bracket(c, u_rms, f_hz, h, log(slip_lo), log(slip_hi), &sb, &tb);
    if (slip_b)
        *slip_b = sb;
    if (torque_b)
        *torque_b = tb;
    return 0;
}

int cd_motor_circuit_slip_at_torque(const cd_motor_circuit *c, double u_rms, double f_hz,
                                    double torque_nm, double slip_max, double *slip)
{
    sat_hint hint = {0}, *h = &hint; /* warm starts along the search (saturated circuits) */
    double lo = 0.0, hi = slip_max, f_lo = -torque_nm, f_hi;
    int it, side = 0;
    if (!(slip_max > 0.0))
        return -1;
    f_hi = torque_h(c, u_rms, f_hz, h, hi) - torque_nm;
    if (f_hi < 0.0 || torque_nm < 0.0)
        return -1;
    /* Illinois variant of regula falsi: keeps the bracket, and halving the function value of
     * an end point that stays twice in a row avoids the one-sided crawl of plain regula falsi. */
    for (it = 0; it < 200 && hi - lo > 1e-15 * slip_max; it++) {
        double s = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
        double fs;
        if (!(s > lo && s < hi))
            s = 0.5 * (lo + hi);
        fs = torque_h(c, u_rms, f_hz, h, s) - torque_nm;
        if (fs == 0.0) {
            lo = hi = s;
            break;
        }
        if (fs < 0.0) {
            lo = s;
            f_lo = fs;
            if (side == -1)
                f_hi *= 0.5;
            side = -1;
        } else {
            hi = s;
            f_hi = fs;
            if (side == 1)
                f_lo *= 0.5;
            side = 1;
        }
    }
    *slip = 0.5 * (lo + hi);
    return 0;
}

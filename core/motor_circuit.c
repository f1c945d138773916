/* motor_circuit: steady-state double-cage equivalent circuit (MODELS.md A2; see motor_circuit.h
 * for the equations and the loss convention). */
#include "motor_circuit.h"

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#define TWO_PI 6.283185307179586476925286766559

/* Points of the log-spaced scan that brackets the breakdown torque. 48 points between the rated
 * slip (>= 0.003 in practice) and 1 are spaced by <= 13 % in slip: a torque hump narrower than
 * that would not be a physical double-cage characteristic. */
#define SCAN_POINTS 48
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
static double complex rotor_admittance(const cd_motor_circuit *c, double w, double s,
                                       double complex *y1, double complex *y2)
{
    *y1 = s / (c->rw1 + I * (s * w * c->lw1));
    *y2 = s / (c->rw2 + I * (s * w * c->lw2));
    return 1.0 / (I * (w * c->m)) + *y1 + *y2;
}

/* ---- saturation: the chord-inductance fixed point ------------------------------------------ */

/* The saturated circuit at air-gap voltage e (real, V RMS): magnetising and cage currents from
 * e, stator current their sum; returns |U| = |E + (Rs + j w Ls(|Is|)) Is| and the chord values
 * into lin. Each cage's current magnitude a solves s e = a |Rw + j s w Lw(a)|, rising in a. */
typedef struct sat_point {
    double complex is, u;
} sat_point;

static double cage_current(double rw, double lw, double share, double knee, double w, double s,
                           double e)
{
    double lo, hi, a, x_u = fabs(s) * w * lw;
    int it;
    if (s == 0.0 || e == 0.0)
        return 0.0;
    lo = fabs(s) * e / hypot(rw, x_u); /* the unsaturated leakage: the least current */
    if (!(share > 0.0) || lo <= knee)
        return lo;
    hi = fabs(s) * e / hypot(rw, (1.0 - share) * x_u); /* the fully saturated leakage: the most */
    a = lo;
    for (it = 0; it < 100; it++) {
        double x = a / knee, xl = x_u * cd_sat_leak_ratio(share, x), h = hypot(rw, xl);
        double g = a * h - fabs(s) * e;
        /* d(a h)/da = (rw^2 + xl d(a xl)/da) / h, d(a xl)/da = x_u slope */
        double dg = (rw * rw + xl * x_u * cd_sat_leak_slope(share, x)) / h, next;
        if (g > 0.0)
            hi = a;
        else
            lo = a;
        next = a - g / dg;
        if (!(next > lo && next < hi))
            next = 0.5 * (lo + hi);
        if (fabs(next - a) <= 1e-15 * a || hi - lo <= 1e-15 * hi) {
            a = next;
            break;
        }
        a = next;
    }
    return a;
}

static double sat_voltage(const cd_motor_circuit *c, double w, double s, double e, cd_motor_circuit *lin,
                          sat_point *sp)
{
    const cd_motor_saturation *t = &c->sat;
    double complex im, i1, i2, is;
    double a1, a2, m = c->m, ls = c->ls;
    if (t->m_coeff > 0.0)
        m *= cd_sat_main_ratio(t->m_coeff, e / w / t->m_knee_Wb);
    im = e / (I * (w * m));
    a1 = cage_current(c->rw1, c->lw1, t->lw1_share, t->lw1_knee_A, w, s, e);
    a2 = cage_current(c->rw2, c->lw2, t->lw2_share, t->lw2_knee_A, w, s, e);
    lin->m = m;
    lin->lw1 = t->lw1_share > 0.0 ? c->lw1 * cd_sat_leak_ratio(t->lw1_share, a1 / t->lw1_knee_A) : c->lw1;
    lin->lw2 = t->lw2_share > 0.0 ? c->lw2 * cd_sat_leak_ratio(t->lw2_share, a2 / t->lw2_knee_A) : c->lw2;
    i1 = e * s / (c->rw1 + I * (s * w * lin->lw1));
    i2 = e * s / (c->rw2 + I * (s * w * lin->lw2));
    is = im + i1 + i2;
    if (t->ls_share > 0.0)
        ls *= cd_sat_leak_ratio(t->ls_share, cabs(is) / t->ls_knee_A);
    lin->ls = ls;
    sp->is = is;
    sp->u = e + (c->rs + I * (w * ls)) * is;
    return cabs(sp->u);
}

/* 1 when the solution of the unsaturated circuit at u_rms lies below every knee. */
static int below_knees(const cd_motor_circuit *c, double u_rms, double w, double s, double *e_lin)
{
    const cd_motor_saturation *t = &c->sat;
    double complex y1 = s / (c->rw1 + I * (s * w * c->lw1)), y2 = s / (c->rw2 + I * (s * w * c->lw2));
    double complex yr = 1.0 / (I * (w * c->m)) + y1 + y2;
    double complex e = u_rms / (1.0 + (c->rs + I * (w * c->ls)) * yr), is = e * yr;
    *e_lin = cabs(e);
    if (t->m_coeff > 0.0 && *e_lin / w > t->m_knee_Wb)
        return 0;
    if (t->ls_share > 0.0 && cabs(is) > t->ls_knee_A)
        return 0;
    if (t->lw1_share > 0.0 && cabs(e * y1) > t->lw1_knee_A)
        return 0;
    if (t->lw2_share > 0.0 && cabs(e * y2) > t->lw2_knee_A)
        return 0;
    return 1;
}

int cd_motor_circuit_saturated(const cd_motor_circuit *c, double u_rms, double f_hz, double slip,
                               cd_motor_circuit *lin)
{
    const double w = TWO_PI * f_hz;
    double e_lin, lo = 0.0, hi, f_lo = -u_rms, f_hi, e;
    sat_point sp;
    int it, side = 0;
    *lin = *c;
    memset(&lin->sat, 0, sizeof lin->sat);
    if (!cd_motor_saturation_on(&c->sat) || below_knees(c, u_rms, w, slip, &e_lin) || !(u_rms > 0.0))
        return 0;
    /* |U| rises with |E|: bracket the root above the unsaturated solution's |E|, then Illinois
     * regula falsi (as cd_motor_circuit_slip_at_torque) */
    hi = e_lin;
    f_hi = sat_voltage(c, w, slip, hi, lin, &sp) - u_rms;
    for (it = 0; f_hi < 0.0 && it < 60; it++) {
        lo = hi;
        f_lo = f_hi;
        hi *= 2.0;
        f_hi = sat_voltage(c, w, slip, hi, lin, &sp) - u_rms;
    }
    if (f_hi < 0.0)
        return -1;
    e = hi;
    for (it = 0; it < 200; it++) {
        double fe;
        e = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
        if (!(e > lo && e < hi))
            e = 0.5 * (lo + hi);
        fe = sat_voltage(c, w, slip, e, lin, &sp) - u_rms;
        if (fabs(fe) <= 1e-14 * u_rms || hi - lo <= 1e-15 * hi)
            return 0;
        if (fe < 0.0) {
            lo = e;
            f_lo = fe;
            if (side == -1)
                f_hi *= 0.5;
            side = -1;
        } else {
            hi = e;
            f_hi = fe;
            if (side == 1)
                f_lo *= 0.5;
            side = 1;
        }
    }
    return fabs(sat_voltage(c, w, slip, e, lin, &sp) - u_rms) <= 1e-12 * u_rms ? 0 : -1;
}

static void eval_linear(const cd_motor_circuit *c, double u_rms, double f_hz, double slip,
                        cd_motor_point *out);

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
    z = zs + 1.0 / yr;
    is = u_rms / z;
    e = is / yr;            /* air-gap (magnetising) voltage */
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
    cd_motor_circuit lin;
    const cd_motor_circuit *c = c_in;
    if (cd_motor_saturation_on(&c_in->sat)) {
        cd_motor_circuit_saturated(c_in, u_rms, f_hz, slip, &lin);
        c = &lin;
    }

    yr = rotor_admittance(c, w, slip, &y1, &y2);
    zs = c->rs + I * (w * c->ls);
    e = u_rms / (1.0 + zs * yr);
    e2 = creal(e * conj(e));
    /* |Iw|^2 Rw / s = |E|^2 s Rw / (Rw^2 + (s w Lw)^2) */
    x1 = slip * w * c->lw1;
    x2 = slip * w * c->lw2;
    t1 = slip * c->rw1 / (c->rw1 * c->rw1 + x1 * x1);
    t2 = slip * c->rw2 / (c->rw2 * c->rw2 + x2 * x2);
    return 3.0 * c->pole_pairs / w * e2 * (t1 + t2);
}

/* Brent's minimisation of -torque(exp(u)) on [a, b]: parabolic steps with golden-section
 * fall-back (Brent 1973, "Algorithms for minimization without derivatives", ch. 5). */
static double brent_max(const cd_motor_circuit *c, double u_rms, double f_hz, double a, double b,
                        double *t_best)
{
    const double cgold = 0.3819660112501051;
    double x, w, v, fx, fw, fv, d = 0.0, e = 0.0;
    int it;
    x = w = v = a + cgold * (b - a);
    fx = fw = fv = -cd_motor_circuit_torque(c, u_rms, f_hz, exp(x));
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
        fu = -cd_motor_circuit_torque(c, u_rms, f_hz, exp(u));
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
static void max_in_bracket(const cd_motor_circuit *c, double u_rms, double f_hz, double lo,
                           double hi, double *s_b, double *t_b)
{
    double t_in, x = brent_max(c, u_rms, f_hz, lo, hi, &t_in);
    double t_hi = cd_motor_circuit_torque(c, u_rms, f_hz, exp(hi));
    double t_lo = cd_motor_circuit_torque(c, u_rms, f_hz, exp(lo));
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
    double u0, du, t_prev, t_cur, sb, tb;
    int k;
    if (!(slip_from > 0.0 && slip_from < 1.0))
        return -1;
    u0 = log(slip_from);
    du = -u0 / (SCAN_POINTS - 1);
    t_prev = cd_motor_circuit_torque(c, u_rms, f_hz, slip_from);
    for (k = 1; k < SCAN_POINTS; k++) {
        double u = (k == SCAN_POINTS - 1) ? 0.0 : u0 + k * du;
        t_cur = cd_motor_circuit_torque(c, u_rms, f_hz, exp(u));
        if (t_cur < t_prev) {
            /* first descent: the maximum lies between grid points k-2 and k */
            double lo = (k >= 2) ? u0 + (k - 2) * du : u0;
            max_in_bracket(c, u_rms, f_hz, lo, u, &sb, &tb);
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

int cd_motor_circuit_max_torque(const cd_motor_circuit *c, double u_rms, double f_hz,
                                double slip_from, double *slip_max, double *torque_max)
{
    double u0, du, t_best, sb, tb;
    int k, k_best = 0;
    if (!(slip_from > 0.0 && slip_from < 1.0))
        return -1;
    u0 = log(slip_from);
    du = -u0 / (SCAN_POINTS - 1);
    t_best = cd_motor_circuit_torque(c, u_rms, f_hz, slip_from);
    for (k = 1; k < SCAN_POINTS; k++) {
        double u = (k == SCAN_POINTS - 1) ? 0.0 : u0 + k * du;
        double t = cd_motor_circuit_torque(c, u_rms, f_hz, exp(u));
        if (t > t_best) {
            t_best = t;
            k_best = k;
        }
    }
    /* the largest grid torque lies within one grid step of the maximum */
    max_in_bracket(c, u_rms, f_hz, u0 + (k_best > 0 ? k_best - 1 : 0) * du,
                   k_best + 1 >= SCAN_POINTS - 1 ? 0.0 : u0 + (k_best + 1) * du, &sb, &tb);
    if (slip_max)
        *slip_max = sb;
    if (torque_max)
        *torque_max = tb;
    return 0;
}

int cd_motor_circuit_torque_max_in(const cd_motor_circuit *c, double u_rms, double f_hz,
                                   double slip_lo, double slip_hi, double *slip_b,
                                   double *torque_b)
{
    double sb, tb;
    if (!(slip_lo > 0.0 && slip_lo < slip_hi && slip_hi <= 1.0))
        return -1;
    max_in_bracket(c, u_rms, f_hz, log(slip_lo), log(slip_hi), &sb, &tb);
    if (slip_b)
        *slip_b = sb;
    if (torque_b)
        *torque_b = tb;
    return 0;
}

int cd_motor_circuit_slip_at_torque(const cd_motor_circuit *c, double u_rms, double f_hz,
                                    double torque_nm, double slip_max, double *slip)
{
    double lo = 0.0, hi = slip_max, f_lo = -torque_nm, f_hi;
    int it, side = 0;
    if (!(slip_max > 0.0))
        return -1;
    f_hi = cd_motor_circuit_torque(c, u_rms, f_hz, hi) - torque_nm;
    if (f_hi < 0.0 || torque_nm < 0.0)
        return -1;
    /* Illinois variant of regula falsi: keeps the bracket, and halving the function value of
     * an end point that stays twice in a row avoids the one-sided crawl of plain regula falsi. */
    for (it = 0; it < 200 && hi - lo > 1e-15 * slip_max; it++) {
        double s = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
        double fs;
        if (!(s > lo && s < hi))
            s = 0.5 * (lo + hi);
        fs = cd_motor_circuit_torque(c, u_rms, f_hz, s) - torque_nm;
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

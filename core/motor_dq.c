/* motor_dq: double-cage induction motor, dq model (MODELS.md A2). See motor_dq.h. */
#include "motor_dq.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* The inverse flux-linkage matrix from the circuit's parameters. */
static int prepare(cd_motor_params *mp)
{
    /* L = M*ones + diag(Ls, Lw1, Lw2); invert the symmetric 3x3 by cofactors. */
    double a[3][3], det;
    double lk[3] = {mp->circuit.ls, mp->circuit.lw1, mp->circuit.lw2};
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            a[i][j] = mp->circuit.m + (i == j ? lk[i] : 0.0);
    det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
          a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
          a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    if (!(fabs(det) > 0.0) || !isfinite(det))
        return -1;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            int r0 = (j + 1) % 3, r1 = (j + 2) % 3, c0 = (i + 1) % 3, c1 = (i + 2) % 3;
            mp->l_inv[i][j] = (a[r0][c0] * a[r1][c1] - a[r0][c1] * a[r1][c0]) / det;
        }
    return 0;
}

/* The optional saturation keys (motor_saturation.h); none = the linear motor. A share needs its
 * knee, the main-flux coefficient its knee. */
static int load_saturation(cd_motor_circuit *c, cd_params *p, char *err, size_t errlen)
{
    cd_motor_saturation *t = &c->sat;
    struct { const char *share, *knee; double *s, *k; } leak[3] = {
        {"ls_sat_share", "ls_sat_knee_A", &t->ls_share, &t->ls_knee_A},
        {"lw1_sat_share", "lw1_sat_knee_A", &t->lw1_share, &t->lw1_knee_A},
        {"lw2_sat_share", "lw2_sat_knee_A", &t->lw2_share, &t->lw2_knee_A},
    };
    for (int k = 0; k < 3; k++) {
        int rc = cd_params_get_double(p, "motor", leak[k].share, CD_PARAM_UNIT_INTERVAL, leak[k].s, err, errlen);
        if (rc < 0)
            return -1;
        if (*leak[k].s >= 1.0) {
            cd_params_error(p, "motor", leak[k].share, err, errlen, "must be below 1: some leakage (slot body, end "
                            "windings) never saturates");
            return -1;
        }
        if (rc == 0 && *leak[k].s > 0.0 &&
            cd_params_get_double_req(p, "motor", leak[k].knee, CD_PARAM_POSITIVE, leak[k].k, err, errlen) != 0)
            return -1;
    }
    if (cd_params_get_double(p, "motor", "m_sat_coeff", CD_PARAM_NONNEGATIVE, &t->m_coeff, err, errlen) < 0)
        return -1;
    if (t->m_coeff > 0.0 &&
        cd_params_get_double_req(p, "motor", "m_sat_knee_Wb", CD_PARAM_POSITIVE, &t->m_knee_Wb, err, errlen) != 0)
        return -1;
    return 0;
}

int cd_motor_load(cd_motor_params *mp, cd_params *p, char *err, size_t errlen)
{
    struct { const char *key; double *dst; } circuit[] = {
        {"rs_ohm", &mp->circuit.rs}, {"ls_H", &mp->circuit.ls}, {"m_H", &mp->circuit.m}, {"rw1_ohm", &mp->circuit.rw1},
        {"lw1_H", &mp->circuit.lw1}, {"rw2_ohm", &mp->circuit.rw2}, {"lw2_H", &mp->circuit.lw2},
    };
    struct { const char *key; double *dst; } rating[] = {
        {"rated_power_W", &mp->rated_power_W}, {"rated_torque_Nm", &mp->rated_torque_Nm},
        {"rated_speed_rad_s", &mp->rated_speed_rad_s}, {"rated_current_A", &mp->rated_current_A},
        {"rated_phase_voltage_peak_V", &mp->rated_phase_voltage_peak_V},
        {"rated_frequency_Hz", &mp->rated_frequency_Hz}, {"breakdown_torque_Nm", &mp->breakdown_torque_Nm},
    };
    cd_motor_circuit *c = &mp->circuit;
    memset(mp, 0, sizeof *mp);
    c->core_hysteresis_share = 0.7; /* A2: 0.6-0.8 at 50 Hz */
    c->windage_share = 0.5;
    if (cd_params_get_int(p, "motor", "pole_pairs", 1, 50, &mp->circuit.pole_pairs, err, errlen) != 0) {
        if (!err[0])
            snprintf(err, errlen, "missing key 'pole_pairs' in section [motor]");
        return -1;
    }
    for (size_t i = 0; i < sizeof circuit / sizeof circuit[0]; i++)
        if (cd_params_get_double_req(p, "motor", circuit[i].key, CD_PARAM_POSITIVE, circuit[i].dst, err, errlen) != 0)
            return -1;
    for (size_t i = 0; i < sizeof rating / sizeof rating[0]; i++)
        if (cd_params_get_double_req(p, "motor rating", rating[i].key, CD_PARAM_POSITIVE, rating[i].dst, err, errlen) != 0)
            return -1;
    /* losses where they are (A2): absent keys leave the seven-parameter motor */
    if (cd_params_get_double(p, "motor", "gc_S", CD_PARAM_NONNEGATIVE, &c->gc, err, errlen) < 0 ||
        cd_params_get_double(p, "motor", "core_hysteresis_share", CD_PARAM_UNIT_INTERVAL, &c->core_hysteresis_share, err, errlen) < 0 ||
        cd_params_get_double(p, "motor", "friction_torque_Nm", CD_PARAM_NONNEGATIVE, &c->friction_torque_Nm, err, errlen) < 0 ||
        cd_params_get_double(p, "motor", "windage_share", CD_PARAM_UNIT_INTERVAL, &c->windage_share, err, errlen) < 0)
        return -1;
    if (load_saturation(c, p, err, errlen) != 0)
        return -1;
    c->core_ref_Hz = mp->rated_frequency_Hz;
    c->friction_ref_speed_rad_s = mp->rated_speed_rad_s;
    if (c->friction_torque_Nm > 0.05 * mp->rated_torque_Nm) {
        cd_params_error(p, "motor", "friction_torque_Nm", err, errlen,
                        "%g N m is above 5 %% of the rated torque (%g N m): friction and windage are a "
                        "few per cent of the losses, not of the output", c->friction_torque_Nm, mp->rated_torque_Nm);
        return -1;
    }
    mp->saturates = cd_motor_saturation_on(&c->sat);
    if (prepare(mp) != 0) {
        cd_params_error(p, "motor", "m_H", err, errlen, "the flux-linkage matrix is singular");
        return -1;
    }
    return 0;
}

/* Per-axis currents from flux linkages: i = L^-1 psi for the d (offset 0) or q (offset 1) axis. */
static void axis_currents_linear(const cd_motor_params *mp, const double *psi, int axis, double i[3])
{
    double x[3] = {psi[axis], psi[2 + axis], psi[4 + axis]};
    for (int r = 0; r < 3; r++)
        i[r] = mp->l_inv[r][0] * x[0] + mp->l_inv[r][1] * x[1] + mp->l_inv[r][2] * x[2];
}

/* ---- saturation (motor_saturation.h) ------------------------------------------------------
 * Peak quantities: a winding's leakage flux lambda_k = psi_k - psi_m = L_k(|i_k|) i_k and the
 * magnetising current i_m = i_s + i_w1 + i_w2 = psi_m / M(|psi_m|), isotropic (a chord
 * inductance along the vector). Given psi_m every current is explicit (the scalar inverse of
 * the leakage law), so the inversion psi -> i is a 2-D Newton iteration on psi_m for
 * R(psi_m) = sum_k i_k(psi_k - psi_m) - i_m(psi_m) = 0. R is minus the gradient of a strictly
 * convex co-energy, so its Jacobian is negative definite and Newton from the unsaturated
 * solution, with step halving on |R|, converges. */

typedef struct winding_law {
    double l_u, share, knee; /* unsaturated inductance H; share; knee, A peak (0: linear) */
} winding_law;

static void winding_laws(const cd_motor_params *mp, winding_law w[3])
{
    const cd_motor_circuit *c = &mp->circuit;
    const double r2 = 1.4142135623730950488;
    w[0] = (winding_law){c->ls, c->sat.ls_share, r2 * c->sat.ls_knee_A};
    w[1] = (winding_law){c->lw1, c->sat.lw1_share, r2 * c->sat.lw1_knee_A};
    w[2] = (winding_law){c->lw2, c->sat.lw2_share, r2 * c->sat.lw2_knee_A};
}

/* Current of one winding from its leakage flux lambda (2-vector); its chord and incremental
 * inductances into *l_chord, *l_incr. */
static void leak_current(const winding_law *w, const double *lambda, double *i, double *l_chord, double *l_incr)
{
    double mag = hypot(lambda[0], lambda[1]), x, ratio;
    if (!(w->share > 0.0) || mag <= w->l_u * w->knee) {
        i[0] = lambda[0] / w->l_u;
        i[1] = lambda[1] / w->l_u;
        *l_chord = *l_incr = w->l_u;
        return;
    }
    x = cd_sat_leak_current(w->share, mag / (w->l_u * w->knee));
    ratio = cd_sat_leak_ratio(w->share, x);
    *l_chord = w->l_u * ratio;
    *l_incr = w->l_u * cd_sat_leak_slope(w->share, x);
    i[0] = lambda[0] / *l_chord;
    i[1] = lambda[1] / *l_chord;
}

/* Magnetising current from psi_m; chord and incremental inductances. */
static void main_current(const cd_motor_params *mp, const double *psi_m, double *i, double *m_chord, double *m_incr)
{
    const cd_motor_saturation *t = &mp->circuit.sat;
    double knee = 1.4142135623730950488 * t->m_knee_Wb, y;
    y = t->m_coeff > 0.0 ? hypot(psi_m[0], psi_m[1]) / knee : 0.0;
    *m_chord = mp->circuit.m * cd_sat_main_ratio(t->m_coeff, y);
    *m_incr = mp->circuit.m / cd_sat_main_slope(t->m_coeff, y);
    i[0] = psi_m[0] / *m_chord;
    i[1] = psi_m[1] / *m_chord;
}

/* d i / d v for an isotropic law i = v / l_chord(|v|) with incremental l_incr along v: the
 * chord inductance across the vector, the incremental one along it. 2x2 row-major. */
static void isotropic_inverse(const double *v, double l_chord, double l_incr, double g[4])
{
    double mag = hypot(v[0], v[1]), n0 = 1.0, n1 = 0.0, a = 1.0 / l_chord, b = 1.0 / l_incr;
    if (mag > 0.0) {
        n0 = v[0] / mag;
        n1 = v[1] / mag;
    } else {
        b = a;
    }
    g[0] = a + (b - a) * n0 * n0;
    g[1] = g[2] = (b - a) * n0 * n1;
    g[3] = a + (b - a) * n1 * n1;
}

/* The saturated currents: i[k][axis] for k = stator, cage 1, cage 2; psi_m and, when gam is not
 * NULL, the 6x6 d i / d psi (row and column index 2 k + axis, row-major). Returns 0. */
typedef struct sat_state {
    double i[3][2], psi_m[2], l_chord[3], l_incr[3], m_chord, m_incr;
} sat_state;

static double residual(const cd_motor_params *mp, const winding_law *w, const double *psi, const double *psi_m,
                       sat_state *st, double *r)
{
    double im[2];
    r[0] = r[1] = 0.0;
    for (int k = 0; k < 3; k++) {
        double lambda[2] = {psi[2 * k] - psi_m[0], psi[2 * k + 1] - psi_m[1]};
        leak_current(&w[k], lambda, st->i[k], &st->l_chord[k], &st->l_incr[k]);
        r[0] += st->i[k][0];
        r[1] += st->i[k][1];
    }
    main_current(mp, psi_m, im, &st->m_chord, &st->m_incr);
    r[0] -= im[0];
    r[1] -= im[1];
    st->psi_m[0] = psi_m[0];
    st->psi_m[1] = psi_m[1];
    return hypot(r[0], r[1]);
}

static void saturated_currents(const cd_motor_params *mp, const double *psi, sat_state *st)
{
    winding_law w[3];
    double id[3], iq[3], pm[2], r[2], norm, scale;
    winding_laws(mp, w);
    /* start: the unsaturated solution */
    axis_currents_linear(mp, psi, 0, id);
    axis_currents_linear(mp, psi, 1, iq);
    pm[0] = mp->circuit.m * (id[0] + id[1] + id[2]);
    pm[1] = mp->circuit.m * (iq[0] + iq[1] + iq[2]);
    norm = residual(mp, w, psi, pm, st, r);
    scale = hypot(id[0], iq[0]) + hypot(id[1], iq[1]) + hypot(id[2], iq[2]) + 1e-300;
    for (int it = 0; it < 50 && norm > 1e-14 * scale; it++) {
        /* J = -(sum_k G_k + H_m): Newton step d = (sum G + H)^-1 r */
        double g[4], a[4] = {0, 0, 0, 0}, det, d[2], lam = 1.0;
        for (int k = 0; k < 3; k++) {
            double lambda[2] = {psi[2 * k] - pm[0], psi[2 * k + 1] - pm[1]};
            isotropic_inverse(lambda, st->l_chord[k], st->l_incr[k], g);
            for (int j = 0; j < 4; j++)
                a[j] += g[j];
        }
        isotropic_inverse(pm, st->m_chord, st->m_incr, g);
        for (int j = 0; j < 4; j++)
            a[j] += g[j];
        det = a[0] * a[3] - a[1] * a[2];
        d[0] = (a[3] * r[0] - a[1] * r[1]) / det;
        d[1] = (-a[2] * r[0] + a[0] * r[1]) / det;
        for (int h = 0; h < 30; h++, lam *= 0.5) {
            double trial[2] = {pm[0] + lam * d[0], pm[1] + lam * d[1]}, rt[2];
            sat_state s2;
            double n2 = residual(mp, w, psi, trial, &s2, rt);
            if (n2 < norm || h == 29) {
                *st = s2;
                pm[0] = trial[0];
                pm[1] = trial[1];
                r[0] = rt[0];
                r[1] = rt[1];
                norm = n2;
                break;
            }
        }
    }
}

/* 1 when the unsaturated currents lie below every knee: they are then the saturated ones. */
static int linear_region(const cd_motor_params *mp, const double *id, const double *iq)
{
    const cd_motor_saturation *t = &mp->circuit.sat;
    const double r2 = 1.4142135623730950488;
    const double share[3] = {t->ls_share, t->lw1_share, t->lw2_share};
    const double knee[3] = {t->ls_knee_A, t->lw1_knee_A, t->lw2_knee_A};
    for (int k = 0; k < 3; k++)
        if (share[k] > 0.0 && hypot(id[k], iq[k]) > r2 * knee[k])
            return 0;
    if (t->m_coeff > 0.0 &&
        mp->circuit.m * hypot(id[0] + id[1] + id[2], iq[0] + iq[1] + iq[2]) > r2 * t->m_knee_Wb)
        return 0;
    return 1;
}

/* Currents of both axes: id[k], iq[k] for k = stator, cage 1, cage 2. */
static void currents(const cd_motor_params *mp, const double *psi, double id[3], double iq[3])
{
    sat_state st;
    axis_currents_linear(mp, psi, 0, id);
    axis_currents_linear(mp, psi, 1, iq);
    if (!mp->saturates || linear_region(mp, id, iq))
        return;
    saturated_currents(mp, psi, &st);
    for (int k = 0; k < 3; k++) {
        id[k] = st.i[k][0];
        iq[k] = st.i[k][1];
    }
}

/* d i / d psi, 6x6 row-major, index 2 k + axis (k = stator, cage 1, cage 2): the inverse of the
 * incremental inductance matrix [[D_k delta_kj + D_m]] (D the 2x2 incremental inductances). */
static void current_jacobian(const cd_motor_params *mp, const double *psi, double gam[36])
{
    double id[3], iq[3], a[6][12];
    sat_state st;
    axis_currents_linear(mp, psi, 0, id);
    axis_currents_linear(mp, psi, 1, iq);
    if (!mp->saturates || linear_region(mp, id, iq)) {
        for (int r = 0; r < 6; r++)
            for (int c = 0; c < 6; c++)
                gam[6 * r + c] = (r % 2 == c % 2) ? mp->l_inv[r / 2][c / 2] : 0.0;
        return;
    }
    saturated_currents(mp, psi, &st);
    memset(a, 0, sizeof a);
    {
        double dm[4], gm[4], det;
        /* D = (d i / d v)^-1 of the isotropic law */
        isotropic_inverse(st.psi_m, st.m_chord, st.m_incr, gm);
        det = gm[0] * gm[3] - gm[1] * gm[2];
        dm[0] = gm[3] / det, dm[1] = -gm[1] / det, dm[2] = -gm[2] / det, dm[3] = gm[0] / det;
        for (int k = 0; k < 3; k++) {
            double gk[4], dk[4];
            isotropic_inverse(st.i[k], 1.0 / st.l_chord[k], 1.0 / st.l_incr[k], gk); /* i -> lambda */
            dk[0] = gk[0], dk[1] = gk[1], dk[2] = gk[2], dk[3] = gk[3];
            for (int j = 0; j < 3; j++)
                for (int r = 0; r < 2; r++)
                    for (int c = 0; c < 2; c++)
                        a[2 * k + r][2 * j + c] = dm[2 * r + c] + (j == k ? dk[2 * r + c] : 0.0);
        }
    }
    for (int r = 0; r < 6; r++)
        a[r][6 + r] = 1.0;
    /* Gauss-Jordan with partial pivoting (the matrix is symmetric positive definite) */
    for (int c = 0; c < 6; c++) {
        int piv = c;
        for (int r = c + 1; r < 6; r++)
            if (fabs(a[r][c]) > fabs(a[piv][c]))
                piv = r;
        for (int k = 0; k < 12; k++) {
            double t = a[c][k];
            a[c][k] = a[piv][k];
            a[piv][k] = t;
        }
        for (int r = 0; r < 6; r++) {
            double f;
            if (r == c)
                continue;
            f = a[r][c] / a[c][c];
            for (int k = 0; k < 12; k++)
                a[r][k] -= f * a[c][k];
        }
    }
    for (int r = 0; r < 6; r++)
        for (int c = 0; c < 6; c++)
            gam[6 * r + c] = a[r][6 + c] / a[r][r];
}


/* Core-loss current g(f) u1 with u1 = Rs i_s + j w_k Psi_s (motor_dq.h) */
static void core_current(const cd_motor_params *mp, const double *psi, const double *i_s,
                         double w_frame, double *i_fe)
{
    double g = cd_motor_core_conductance(&mp->circuit, w_frame / (2.0 * 3.14159265358979323846));
    i_fe[0] = g * (mp->circuit.rs * i_s[0] - w_frame * psi[1]);
    i_fe[1] = g * (mp->circuit.rs * i_s[1] + w_frame * psi[0]);
}

void cd_motor_terminal_current(const cd_motor_params *mp, const double *psi, const double *i_s,
                               double w_frame, double *i_t)
{
    double i_fe[2] = {0.0, 0.0};
    if (mp->circuit.gc > 0.0)
        core_current(mp, psi, i_s, w_frame, i_fe);
    i_t[0] = i_s[0] + i_fe[0];
    i_t[1] = i_s[1] + i_fe[1];
}

double cd_motor_friction(const cd_motor_params *mp, double w_rotor, double *dtorque_dw)
{
    return cd_motor_friction_torque(&mp->circuit, w_rotor, dtorque_dw);
}

void cd_motor_rhs(const cd_motor_params *mp, const double *psi, double u_d, double u_q,
                  double w_frame, double w_rotor, double *dpsi, cd_motor_out *out)
{
    double id[3], iq[3];
    double w_slip = w_frame - mp->circuit.pole_pairs * w_rotor;
    currents(mp, psi, id, iq);
    /* stator: u = Rs i + dPsi/dt + j w_k Psi */
    dpsi[0] = u_d - mp->circuit.rs * id[0] + w_frame * psi[1];
    dpsi[1] = u_q - mp->circuit.rs * iq[0] - w_frame * psi[0];
    /* cages: 0 = Rw i_w + dPsi_w/dt + j (w_k - p w_M) Psi_w */
    dpsi[2] = -mp->circuit.rw1 * id[1] + w_slip * psi[3];
    dpsi[3] = -mp->circuit.rw1 * iq[1] - w_slip * psi[2];
    dpsi[4] = -mp->circuit.rw2 * id[2] + w_slip * psi[5];
    dpsi[5] = -mp->circuit.rw2 * iq[2] - w_slip * psi[4];
    if (out) {
        double i_s[2] = {id[0], iq[0]}, i_t[2];
        cd_motor_terminal_current(mp, psi, i_s, w_frame, i_t);
        out->i_sd = id[0];
        out->i_sq = iq[0];
        out->i_td = i_t[0];
        out->i_tq = i_t[1];
        out->torque = 1.5 * mp->circuit.pole_pairs * (psi[0] * iq[0] - psi[1] * id[0]);
        out->power = 1.5 * (u_d * i_t[0] + u_q * i_t[1]);
        out->core_losses = 1.5 * (u_d * (i_t[0] - id[0]) + u_q * (i_t[1] - iq[0]));
    }
}

void cd_motor_jacobian(const cd_motor_params *mp, const double *psi, double w_frame,
                       double w_rotor, double *jpsi, int ld, double *dw, double *dtorque)
{
    const double r[3] = {mp->circuit.rs, mp->circuit.rw1, mp->circuit.rw2};
    double w_slip = w_frame - mp->circuit.pole_pairs * w_rotor;
    double id[3], iq[3], kp = 1.5 * mp->circuit.pole_pairs;
#define JP(row, col) jpsi[(size_t)(col) * (size_t)ld + (size_t)(row)]
    double gam[36];
    /* resistive coupling through the currents, same for both axes (linear) */
    if (!mp->saturates) {
        for (int a = 0; a < 3; a++)
            for (int b = 0; b < 3; b++) {
                JP(2 * a, 2 * b) = -r[a] * mp->l_inv[a][b];
                JP(2 * a + 1, 2 * b + 1) = -r[a] * mp->l_inv[a][b];
                JP(2 * a, 2 * b + 1) = 0.0;
                JP(2 * a + 1, 2 * b) = 0.0;
            }
    } else {
        current_jacobian(mp, psi, gam);
        for (int row = 0; row < 6; row++)
            for (int col = 0; col < 6; col++)
                JP(row, col) = -r[row / 2] * gam[6 * row + col];
    }
    /* rotation terms */
    JP(0, 1) += w_frame;
    JP(1, 0) -= w_frame;
    for (int a = 1; a < 3; a++) {
        JP(2 * a, 2 * a + 1) += w_slip;
        JP(2 * a + 1, 2 * a) -= w_slip;
    }
#undef JP
    dw[0] = dw[1] = 0.0;
    for (int a = 1; a < 3; a++) {
        dw[2 * a] = -mp->circuit.pole_pairs * psi[2 * a + 1];
        dw[2 * a + 1] = mp->circuit.pole_pairs * psi[2 * a];
    }
    currents(mp, psi, id, iq);
    /* Me = kp (psi_sd i_sq - psi_sq i_sd), i = L^-1 psi per axis (or d i / d psi saturated) */
    if (!mp->saturates) {
        for (int b = 0; b < 3; b++) {
            dtorque[2 * b] = kp * (-psi[1] * mp->l_inv[0][b]);
            dtorque[2 * b + 1] = kp * (psi[0] * mp->l_inv[0][b]);
        }
    } else {
        for (int col = 0; col < 6; col++)
            dtorque[col] = kp * (psi[0] * gam[6 * 1 + col] - psi[1] * gam[6 * 0 + col]);
    }
    dtorque[0] += kp * iq[0];
    dtorque[1] -= kp * id[0];
}

void cd_motor_stator_current(const cd_motor_params *mp, const double *psi, double *i_s)
{
    if (mp->saturates) {
        double id[3], iq[3];
        currents(mp, psi, id, iq);
        i_s[0] = id[0];
        i_s[1] = iq[0];
        return;
    }
    i_s[0] = mp->l_inv[0][0] * psi[0] + mp->l_inv[0][1] * psi[2] + mp->l_inv[0][2] * psi[4];
    i_s[1] = mp->l_inv[0][0] * psi[1] + mp->l_inv[0][1] * psi[3] + mp->l_inv[0][2] * psi[5];
}

double cd_motor_copper_losses(const cd_motor_params *mp, const double *psi)
{
    const double r[3] = {mp->circuit.rs, mp->circuit.rw1, mp->circuit.rw2};
    double id[3], iq[3], p = 0.0;
    currents(mp, psi, id, iq);
    for (int a = 0; a < 3; a++)
        p += r[a] * (id[a] * id[a] + iq[a] * iq[a]);
    return 1.5 * p;
}

double cd_motor_magnetic_energy(const cd_motor_params *mp, const double *psi)
{
    double id[3], iq[3], e = 0.0;
    if (mp->saturates) {
        /* 3/2 (sum_k int i_k . d lambda_k + int i_m . d psi_m): each law's flux times its current
         * less its co-energy (motor_saturation.h) */
        winding_law w[3];
        sat_state st;
        const cd_motor_saturation *t = &mp->circuit.sat;
        double knee_m = 1.4142135623730950488 * t->m_knee_Wb, pm;
        saturated_currents(mp, psi, &st);
        winding_laws(mp, w);
        for (int k = 0; k < 3; k++) {
            double ik = hypot(st.i[k][0], st.i[k][1]);
            if (w[k].share > 0.0)
                e += st.l_chord[k] * ik * ik -
                     w[k].l_u * w[k].knee * w[k].knee * cd_sat_leak_coenergy(w[k].share, ik / w[k].knee);
            else
                e += 0.5 * w[k].l_u * ik * ik;
        }
        pm = hypot(st.psi_m[0], st.psi_m[1]);
        if (t->m_coeff > 0.0)
            e += knee_m * knee_m / mp->circuit.m * cd_sat_main_energy(t->m_coeff, pm / knee_m);
        else
            e += 0.5 * pm * pm / mp->circuit.m;
        return 1.5 * e;
    }
    axis_currents_linear(mp, psi, 0, id);
    axis_currents_linear(mp, psi, 1, iq);
    for (int a = 0; a < 3; a++)
        e += psi[2 * a] * id[a] + psi[2 * a + 1] * iq[a];
    return 0.75 * e;
}

void cd_motor_stator_current_gradient(const cd_motor_params *mp, const double *psi, double di[2][6])
{
    double gam[36];
    if (!mp->saturates) {
        for (int j = 0; j < 6; j++)
            di[0][j] = di[1][j] = 0.0;
        for (int b = 0; b < 3; b++) {
            di[0][2 * b] = mp->l_inv[0][b];
            di[1][2 * b + 1] = mp->l_inv[0][b];
        }
        return;
    }
    current_jacobian(mp, psi, gam);
    for (int j = 0; j < 6; j++) {
        di[0][j] = gam[j];
        di[1][j] = gam[6 + j];
    }
}

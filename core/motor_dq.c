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
    c->core_ref_Hz = mp->rated_frequency_Hz;
    c->friction_ref_speed_rad_s = mp->rated_speed_rad_s;
    if (c->friction_torque_Nm > 0.05 * mp->rated_torque_Nm) {
        cd_params_error(p, "motor", "friction_torque_Nm", err, errlen,
                        "%g N m is above 5 %% of the rated torque (%g N m): friction and windage are a "
                        "few per cent of the losses, not of the output", c->friction_torque_Nm, mp->rated_torque_Nm);
        return -1;
    }
    if (prepare(mp) != 0) {
        cd_params_error(p, "motor", "m_H", err, errlen, "the flux-linkage matrix is singular");
        return -1;
    }
    return 0;
}

/* Per-axis currents from flux linkages: i = L^-1 psi for the d (offset 0) or q (offset 1) axis. */
static void axis_currents(const cd_motor_params *mp, const double *psi, int axis, double i[3])
{
    double x[3] = {psi[axis], psi[2 + axis], psi[4 + axis]};
    for (int r = 0; r < 3; r++)
        i[r] = mp->l_inv[r][0] * x[0] + mp->l_inv[r][1] * x[1] + mp->l_inv[r][2] * x[2];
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
    axis_currents(mp, psi, 0, id);
    axis_currents(mp, psi, 1, iq);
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
    /* resistive coupling through the currents, same for both axes */
    for (int a = 0; a < 3; a++)
        for (int b = 0; b < 3; b++) {
            JP(2 * a, 2 * b) = -r[a] * mp->l_inv[a][b];
            JP(2 * a + 1, 2 * b + 1) = -r[a] * mp->l_inv[a][b];
            JP(2 * a, 2 * b + 1) = 0.0;
            JP(2 * a + 1, 2 * b) = 0.0;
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
    axis_currents(mp, psi, 0, id);
    axis_currents(mp, psi, 1, iq);
    /* Me = kp (psi_sd i_sq - psi_sq i_sd), i = L^-1 psi per axis */
    for (int b = 0; b < 3; b++) {
        dtorque[2 * b] = kp * (-psi[1] * mp->l_inv[0][b]);
        dtorque[2 * b + 1] = kp * (psi[0] * mp->l_inv[0][b]);
    }
    dtorque[0] += kp * iq[0];
    dtorque[1] -= kp * id[0];
}

void cd_motor_stator_current(const cd_motor_params *mp, const double *psi, double *i_s)
{
    i_s[0] = mp->l_inv[0][0] * psi[0] + mp->l_inv[0][1] * psi[2] + mp->l_inv[0][2] * psi[4];
    i_s[1] = mp->l_inv[0][0] * psi[1] + mp->l_inv[0][1] * psi[3] + mp->l_inv[0][2] * psi[5];
}

double cd_motor_copper_losses(const cd_motor_params *mp, const double *psi)
{
    const double r[3] = {mp->circuit.rs, mp->circuit.rw1, mp->circuit.rw2};
    double id[3], iq[3], p = 0.0;
    axis_currents(mp, psi, 0, id);
    axis_currents(mp, psi, 1, iq);
    for (int a = 0; a < 3; a++)
        p += r[a] * (id[a] * id[a] + iq[a] * iq[a]);
    return 1.5 * p;
}

double cd_motor_magnetic_energy(const cd_motor_params *mp, const double *psi)
{
    double id[3], iq[3], e = 0.0;
    axis_currents(mp, psi, 0, id);
    axis_currents(mp, psi, 1, iq);
    for (int a = 0; a < 3; a++)
        e += psi[2 * a] * id[a] + psi[2 * a + 1] * iq[a];
    return 0.75 * e;
}

/* test_motor_dq: the double-cage dq model (MODELS.md A2) — its steady state at a fixed slip
 * equals the equivalent circuit's (core/motor_circuit) torque, terminal current, input power
 * and every loss (stator and rotor copper, iron, friction and windage) over the whole
 * torque-slip curve at 10, 25 and 50 Hz; the iron loss follows A2's law in frequency; the
 * analytic Jacobian equals difference quotients. With saturation (core/motor_saturation): the
 * laws' limits (linear below the knee, monotone, their derivatives and co-energies), and the
 * same agreement of the saturated dq model's steady state (found by Newton on its own
 * right-hand side) with the saturated circuit, its Jacobian and magnetic energy. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "motor_circuit.h"
#include "motor_dq.h"
#include "params.h"
#include "testkit.h"

/* Solves the 6x6 system a x = b by Gaussian elimination with partial pivoting. */
static void solve6(double a[6][6], double *b)
{
    for (int c = 0; c < 6; c++) {
        int piv = c;
        for (int r = c + 1; r < 6; r++)
            if (fabs(a[r][c]) > fabs(a[piv][c]))
                piv = r;
        for (int k = 0; k < 6; k++) {
            double t = a[c][k];
            a[c][k] = a[piv][k];
            a[piv][k] = t;
        }
        {
            double t = b[c];
            b[c] = b[piv];
            b[piv] = t;
        }
        for (int r = c + 1; r < 6; r++) {
            double f = a[r][c] / a[c][c];
            for (int k = c; k < 6; k++)
                a[r][k] -= f * a[c][k];
            b[r] -= f * b[c];
        }
    }
    for (int r = 5; r >= 0; r--) {
        for (int k = r + 1; k < 6; k++)
            b[r] -= a[r][k] * b[k];
        b[r] /= a[r][r];
    }
}

/* The dq equations are linear in the fluxes at fixed speeds: dpsi = A psi + B u. The steady
 * state solves A psi = -B u; A is read off the model's own right-hand side column by column. */
static void steady_state(const cd_motor_params *mp, double u, double w_frame, double w_rotor, double *psi)
{
    double a[6][6], zero[6] = {0}, f0[6], b[6];
    cd_motor_rhs(mp, zero, u, 0.0, w_frame, w_rotor, f0, NULL);
    for (int j = 0; j < 6; j++) {
        double e[6] = {0}, fj[6];
        e[j] = 1.0;
        cd_motor_rhs(mp, e, u, 0.0, w_frame, w_rotor, fj, NULL);
        for (int i = 0; i < 6; i++)
            a[i][j] = fj[i] - f0[i];
    }
    for (int i = 0; i < 6; i++)
        b[i] = -f0[i];
    solve6(a, b);
    memcpy(psi, b, sizeof b);
}

/* The laws: exactly linear below the knee; above it L/L_u falls monotonically to 1 - k, the
 * leakage flux keeps rising, the slope is continuous at the knee; inverse and co-energy agree
 * with the law; the main-flux law likewise. */
static void test_laws(void)
{
    const double k = 0.6, c = 1.5;
    double prev = 1.0, prev_flux = 0.0;
    TK_CHECK(cd_sat_leak_ratio(k, 0.0) == 1.0 && cd_sat_leak_ratio(k, 0.5) == 1.0 && cd_sat_leak_ratio(k, 1.0) == 1.0,
             "leakage law exactly linear up to the knee");
    TK_CHECK(cd_sat_leak_slope(k, 0.99) == 1.0 && cd_sat_leak_current(k, 0.7) == 0.7, "slope and inverse linear below the knee");
    TK_CHECK(cd_sat_main_ratio(c, 0.999) == 1.0 && cd_sat_main_slope(c, 1.0) == 1.0, "main-flux law linear up to the knee");
    TK_CLOSE(cd_sat_leak_slope(k, 1.0 + 1e-9), 1.0, 1e-3, 0, "leakage slope continuous at the knee");
    TK_CLOSE(cd_sat_main_slope(c, 1.0 + 1e-9), 1.0, 1e-6, 0, "main-flux slope continuous at the knee");
    TK_CLOSE(cd_sat_leak_ratio(k, 1e6), 1.0 - k, 1e-5, 0, "leakage falls to the unsaturable share");
    for (double x = 1.01; x < 50.0; x *= 1.1) {
        double r = cd_sat_leak_ratio(k, x), flux = x * r, h = 1e-6 * x;
        double fd = ((x + h) * cd_sat_leak_ratio(k, x + h) - (x - h) * cd_sat_leak_ratio(k, x - h)) / (2 * h);
        double ce = (cd_sat_leak_coenergy(k, x + h) - cd_sat_leak_coenergy(k, x - h)) / (2 * h);
        double y = x * 1.3, mr = cd_sat_main_ratio(c, y);
        double fm = ((y + h) / cd_sat_main_ratio(c, y + h) - (y - h) / cd_sat_main_ratio(c, y - h)) / (2 * h);
        double em = (cd_sat_main_energy(c, y + h) - cd_sat_main_energy(c, y - h)) / (2 * h);
        TK_CHECK(r < prev && flux > prev_flux, "leakage falls and its flux rises at x = %g (%g, %g)", x, r, flux);
        TK_CHECK(fabs(fd - cd_sat_leak_slope(k, x)) <= 1e-6, "leakage slope at x = %g: %g vs %g", x, cd_sat_leak_slope(k, x), fd);
        TK_CHECK(fabs(ce - flux) <= 1e-6 * flux, "leakage co-energy derivative at x = %g: %g vs %g", x, ce, flux);
        TK_CHECK(fabs(cd_sat_leak_current(k, flux) - x) <= 1e-12 * x, "leakage inverse at x = %g", x);
        TK_CHECK(mr < 1.0 && fabs(fm - cd_sat_main_slope(c, y)) <= 1e-6 * fm, "main-flux slope at y = %g", y);
        TK_CHECK(fabs(em - y / mr) <= 1e-6 * y / mr, "main-flux energy derivative at y = %g", y);
        prev = r;
        prev_flux = flux;
    }
}

/* Newton on the dq model's own right-hand side with its analytic Jacobian: the saturated steady
 * state at fixed speeds, started from the linear one. */
static int steady_state_newton(const cd_motor_params *mp, double u, double w_frame, double w_rotor, double *psi)
{
    for (int it = 0; it < 60; it++) {
        double f[6], jac[36], a[6][6], dw[6], dtq[6], b[6], n = 0.0;
        cd_motor_rhs(mp, psi, u, 0.0, w_frame, w_rotor, f, NULL);
        for (int i = 0; i < 6; i++)
            n += f[i] * f[i];
        if (sqrt(n) <= 1e-10 * u)
            return 0;
        cd_motor_jacobian(mp, psi, w_frame, w_rotor, jac, 6, dw, dtq);
        for (int i = 0; i < 6; i++) {
            for (int j = 0; j < 6; j++)
                a[i][j] = jac[j * 6 + i];
            b[i] = -f[i];
        }
        solve6(a, b);
        for (int i = 0; i < 6; i++)
            psi[i] += b[i];
    }
    return -1;
}

/* The R-130 motor with every law on, knees within its operating range: the saturated dq model's
 * steady state is the saturated circuit's. */
static void test_saturated_agreement(const cd_motor_params *lin)
{
    cd_motor_params mp = *lin;
    const double slips[] = {0.0126, 0.05, 0.2, 0.5, 1.0};
    const double freqs[] = {25.0, 50.0};
    double i_n = mp.rated_current_A, psi_n = mp.rated_phase_voltage_peak_V / sqrt(2.0) / (2.0 * 3.14159265358979323846 * 50.0);
    mp.circuit.sat = (cd_motor_saturation){.ls_share = 0.5, .ls_knee_A = 2.0 * i_n, .lw1_share = 0.3, .lw1_knee_A = 1.5 * i_n,
                                           .lw2_share = 0.6, .lw2_knee_A = 2.5 * i_n, .m_knee_Wb = 0.9 * psi_n, .m_coeff = 3.0};
    mp.saturates = 1;
    for (size_t fi = 0; fi < sizeof freqs / sizeof freqs[0]; fi++)
        for (size_t si = 0; si < sizeof slips / sizeof slips[0]; si++) {
            double f = freqs[fi], s = slips[si], w = 2.0 * 3.14159265358979323846 * f;
            double u_peak = mp.rated_phase_voltage_peak_V * f / 50.0, psi[6], dpsi[6];
            double w_rotor = w * (1.0 - s) / mp.circuit.pole_pairs;
            cd_motor_out out;
            cd_motor_point pt, pl;
            char what[128];
            steady_state(lin, u_peak, w, w_rotor, psi);
            TK_CHECK(steady_state_newton(&mp, u_peak, w, w_rotor, psi) == 0, "saturated steady state at %g Hz, slip %g", f, s);
            cd_motor_rhs(&mp, psi, u_peak, 0.0, w, w_rotor, dpsi, &out);
            cd_motor_circuit_eval(&mp.circuit, u_peak / sqrt(2.0), f, s, &pt);
            cd_motor_circuit_eval(&lin->circuit, u_peak / sqrt(2.0), f, s, &pl);
            snprintf(what, sizeof what, "saturated torque at %g Hz, slip %g (N m; linear %g)", f, s, pl.torque);
            TK_CLOSE(out.torque, pt.torque, 1e-8, 1e-8, what);
            snprintf(what, sizeof what, "saturated stator current at %g Hz, slip %g (A RMS; linear %g)", f, s, pl.i_stator);
            TK_CLOSE(hypot(out.i_sd, out.i_sq) / sqrt(2.0), pt.i_stator, 1e-8, 1e-8, what);
            snprintf(what, sizeof what, "saturated input power at %g Hz, slip %g (W)", f, s);
            TK_CLOSE(out.power, pt.p_in, 1e-8, 1e-6, what);
            snprintf(what, sizeof what, "saturated copper losses at %g Hz, slip %g (W)", f, s);
            TK_CLOSE(cd_motor_copper_losses(&mp, psi), pt.p_cu_stator + pt.p_cu_rotor, 1e-8, 1e-6, what);
            if (s == 1.0 && f == 50.0)
                TK_CHECK(pt.i_stator > 1.05 * pl.i_stator && pt.ls < mp.circuit.ls && pt.lw2 < mp.circuit.lw2,
                         "locked rotor: saturation raises the current (%g vs %g A) and lowers the leakages", pt.i_stator, pl.i_stator);
            if (s == 0.0126 && f == 50.0)
                TK_CHECK(pt.m < mp.circuit.m && pt.ls == mp.circuit.ls, "rated point: main flux above its knee (M %g < %g), "
                         "stator current below its knee", pt.m, mp.circuit.m);
        }
    /* Jacobian and magnetic energy at a saturated state: difference quotients of the rhs and of
     * W (dW/dpsi = 3/2 i) */
    {
        double psi[6] = {1.3, -0.3, 1.0, -0.1, 0.9, -0.2}, jac[36], dw[6], dtq[6], w = 314.0, wr = 150.0, u = 400.0;
        double id[2];
        cd_motor_jacobian(&mp, psi, w, wr, jac, 6, dw, dtq);
        cd_motor_stator_current(&mp, psi, id);
        TK_CHECK(hypot(id[0], id[1]) > 1.5 * sqrt(2.0) * mp.circuit.sat.ls_knee_A, "the test state is deep in saturation (%g A)",
                 hypot(id[0], id[1]));
        for (int j = 0; j < 6; j++) {
            double hp[6], hm[6], fp[6], fm[6], h = 1e-7, ip[2], im_[2];
            cd_motor_out op, om;
            memcpy(hp, psi, sizeof hp);
            memcpy(hm, psi, sizeof hm);
            hp[j] += h;
            hm[j] -= h;
            cd_motor_rhs(&mp, hp, u, 0, w, wr, fp, &op);
            cd_motor_rhs(&mp, hm, u, 0, w, wr, fm, &om);
            for (int i = 0; i < 6; i++) {
                double fd = (fp[i] - fm[i]) / (2 * h), an = jac[j * 6 + i];
                TK_CHECK(fabs(fd - an) <= 1e-5 * (fabs(an) + 1.0), "saturated d f%d / d psi%d: analytic %g, difference %g", i, j, an, fd);
            }
            TK_CHECK(fabs((op.torque - om.torque) / (2 * h) - dtq[j]) <= 1e-5 * (fabs(dtq[j]) + 1.0),
                     "saturated dMe/dpsi%d", j);
            {
                double de = (cd_motor_magnetic_energy(&mp, hp) - cd_motor_magnetic_energy(&mp, hm)) / (2 * h);
                double di[2][6];
                cd_motor_stator_current(&mp, hp, ip);
                cd_motor_stator_current(&mp, hm, im_);
                cd_motor_stator_current_gradient(&mp, psi, di);
                TK_CHECK(fabs((ip[0] - im_[0]) / (2 * h) - di[0][j]) <= 1e-5 * (fabs(di[0][j]) + 1.0) &&
                             fabs((ip[1] - im_[1]) / (2 * h) - di[1][j]) <= 1e-5 * (fabs(di[1][j]) + 1.0),
                         "saturated d i_s / d psi%d", j);
                if (j < 2)
                    TK_CHECK(fabs(de - 1.5 * (j == 0 ? id[0] : id[1])) <= 1e-5 * fabs(1.5 * hypot(id[0], id[1])),
                             "magnetic energy gradient d W / d psi_s%c = %g, 3/2 i_s = %g", j ? 'q' : 'd', de, 1.5 * id[j]);
            }
        }
    }
}

int main(void)
{
    char err[CD_ERR_LEN];
    cd_params *p = cd_params_create();
    cd_motor_params mp;
    cd_motor_circuit circ;
    const double slips[] = {0.002, 0.0126, 0.03, 0.08, 0.2, 0.5, 1.0};
    const double freqs[] = {10.0, 25.0, 50.0};
    TK_CHECK(cd_params_load_file(p, "data/r130/motor.ini", err, sizeof err) == 0, "load: %s", err);
    TK_CHECK(cd_motor_load(&mp, p, err, sizeof err) == 0, "motor: %s", err);
    circ = mp.circuit; /* the same motor and loss laws, as the data file gives them */
    TK_CHECK(circ.gc > 0.0 && circ.friction_torque_Nm > 0.0, "the R-130 motor has its iron and friction losses");
    TK_CHECK(cd_motor_circuit_check(&circ, err, sizeof err) == 0, "circuit: %s", err);
    for (size_t fi = 0; fi < sizeof freqs / sizeof freqs[0]; fi++)
        for (size_t si = 0; si < sizeof slips / sizeof slips[0]; si++) {
            double f = freqs[fi], s = slips[si], w = 2.0 * 3.14159265358979323846 * f;
            double u_peak = mp.rated_phase_voltage_peak_V * f / 50.0, psi[6], dpsi[6];
            double w_rotor = w * (1.0 - s) / mp.circuit.pole_pairs;
            cd_motor_out out;
            cd_motor_point pt;
            char what[96];
            steady_state(&mp, u_peak, w, w_rotor, psi);
            cd_motor_rhs(&mp, psi, u_peak, 0.0, w, w_rotor, dpsi, &out);
            cd_motor_circuit_eval(&circ, u_peak / sqrt(2.0), f, s, &pt);
            snprintf(what, sizeof what, "torque at %g Hz, slip %g (N m)", f, s);
            TK_CLOSE(out.torque, pt.torque, 1e-9, 1e-9, what);
            snprintf(what, sizeof what, "stator current at %g Hz, slip %g (A RMS)", f, s);
            TK_CLOSE(hypot(out.i_sd, out.i_sq) / sqrt(2.0), pt.i_stator, 1e-9, 1e-9, what);
            snprintf(what, sizeof what, "terminal current at %g Hz, slip %g (A RMS)", f, s);
            TK_CLOSE(hypot(out.i_td, out.i_tq) / sqrt(2.0), pt.i_terminal, 1e-9, 1e-9, what);
            snprintf(what, sizeof what, "input power at %g Hz, slip %g (W)", f, s);
            TK_CLOSE(out.power, pt.p_in, 1e-9, 1e-6, what);
            snprintf(what, sizeof what, "copper losses at %g Hz, slip %g (W)", f, s);
            TK_CLOSE(cd_motor_copper_losses(&mp, psi), pt.p_cu_stator + pt.p_cu_rotor, 1e-9, 1e-6, what);
            snprintf(what, sizeof what, "iron losses at %g Hz, slip %g (W)", f, s);
            TK_CLOSE(out.core_losses, pt.p_core, 1e-9, 1e-9, what);
            snprintf(what, sizeof what, "friction and windage at %g Hz, slip %g (W)", f, s);
            TK_CLOSE(cd_motor_friction(&mp, w_rotor, NULL) * w_rotor, pt.p_friction, 1e-12, 1e-12, what);
            snprintf(what, sizeof what, "power balance of the circuit at %g Hz, slip %g (W)", f, s);
            TK_CLOSE(pt.p_in, pt.p_cu_stator + pt.p_cu_rotor + pt.p_core + pt.p_friction + pt.p_mech, 1e-9, 1e-6, what);
            /* A2's law at constant flux (U/f constant): P_fe(f) / P_fe(50) = a f/50 + (1 - a) (f/50)^2 */
            if (f < 50.0) {
                double a = circ.core_hysteresis_share, x = f / 50.0;
                cd_motor_point p50;
                cd_motor_circuit_eval(&circ, mp.rated_phase_voltage_peak_V / sqrt(2.0), 50.0, s, &p50);
                snprintf(what, sizeof what, "iron loss law at %g Hz, slip %g", f, s);
                TK_CLOSE(pt.p_core / p50.p_core, a * x + (1.0 - a) * x * x, 1e-12, 0, what);
            }
        }
    /* friction and windage: odd in speed, zero at rest, T_fw,n at the rated speed */
    TK_CLOSE(cd_motor_friction(&mp, mp.rated_speed_rad_s, NULL), mp.circuit.friction_torque_Nm, 1e-12, 0,
             "friction torque at the rated speed (N m)");
    TK_CHECK(cd_motor_friction(&mp, 0.0, NULL) == 0.0, "no friction torque at rest");
    TK_CLOSE(cd_motor_friction(&mp, -50.0, NULL), -cd_motor_friction(&mp, 50.0, NULL), 1e-12, 0, "friction is odd in speed");
    /* rated point of the data file: rated torque near rated speed */
    {
        double w = 2.0 * 3.14159265358979323846 * 50.0, s = 1.0 - mp.rated_speed_rad_s * mp.circuit.pole_pairs / w;
        cd_motor_point pt;
        cd_motor_circuit_eval(&circ, mp.rated_phase_voltage_peak_V / sqrt(2.0), 50.0, s, &pt);
        TK_CLOSE(pt.shaft_torque, mp.rated_torque_Nm, 1e-3, 0, "circuit shaft torque at the rated speed vs rating (N m)");
        TK_CLOSE(pt.p_mech, mp.rated_power_W, 1e-3, 0, "circuit shaft power at the rated speed vs rating (W)");
    }
    /* analytic Jacobian against central differences */
    {
        double psi[6] = {0.9, -0.3, 0.85, -0.25, 0.8, -0.2}, jac[36], dw[6], dtq[6];
        double w = 250.0, wr = 120.0, u = 330.0;
        cd_motor_jacobian(&mp, psi, w, wr, jac, 6, dw, dtq);
        for (int j = 0; j < 7; j++) {
            double hp[6], hm[6], fp[6], fm[6], h = 1e-6;
            cd_motor_out op, om;
            memcpy(hp, psi, sizeof hp);
            memcpy(hm, psi, sizeof hm);
            if (j < 6) {
                hp[j] += h;
                hm[j] -= h;
                cd_motor_rhs(&mp, hp, u, 0, w, wr, fp, &op);
                cd_motor_rhs(&mp, hm, u, 0, w, wr, fm, &om);
            } else {
                cd_motor_rhs(&mp, psi, u, 0, w, wr + h, fp, &op);
                cd_motor_rhs(&mp, psi, u, 0, w, wr - h, fm, &om);
            }
            for (int i = 0; i < 6; i++) {
                double fd = (fp[i] - fm[i]) / (2 * h), an = j < 6 ? jac[j * 6 + i] : dw[i];
                TK_CHECK(fabs(fd - an) <= 1e-5 * (fabs(an) + 1.0), "d f%d / d x%d: analytic %g, difference %g", i, j, an, fd);
            }
            if (j < 6) {
                double fd = (op.torque - om.torque) / (2 * h);
                TK_CHECK(fabs(fd - dtq[j]) <= 1e-5 * (fabs(dtq[j]) + 1.0), "dMe/dpsi%d: %g vs %g", j, dtq[j], fd);
            }
        }
    }
    test_laws();
    test_saturated_agreement(&mp);
    cd_params_destroy(p);
    return tk_finish();
}

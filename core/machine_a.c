/* machine_a: the R-130 cutting drive (MODELS.md A1-A5) assembled from drivetrain, motor,
 * inverter, output filter, drive control and pick load. See machine_a.h. */
#include "machine_a.h"

#include "cd_math.h"
#include "event.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const struct { const char *name, *unit; } fixed_signals[CD_SIG_N_FIXED] = {
    {"inverter_frequency", "Hz"}, {"motor_torque", "Nm"}, {"electromagnetic_torque", "Nm"},
    {"rotor_speed", "rad_s"}, {"head_speed", "rad_s"}, {"head_load_torque", "Nm"},
    {"ua", "V"}, {"ub", "V"}, {"uc", "V"}, {"ia", "A"}, {"ib", "A"}, {"ic", "A"},
    {"current_amplitude", "A"}, {"electrical_power", "W"}, {"mechanical_power", "W"},
    {"airgap_power", "W"}, {"head_power", "W"}, {"copper_losses", "W"}, {"damping_power", "W"},
    {"kinetic_energy", "J"}, {"spring_energy", "J"}, {"magnetic_energy", "J"},
    {"engaged_picks", "1"}, {"inverter_ua", "V"}, {"inverter_ub", "V"}, {"inverter_uc", "V"},
    {"inverter_power", "W"}, {"head_speed_set", "rad_s"}, {"pid_correction", "Hz"},
    {"limit_reduction", "Hz"}, {"limit_current", "A"}, {"dc_link_power", "W"}, {"core_losses", "W"},
    {"friction_losses", "W"}, {"filter_losses", "W"}, {"filter_energy", "J"}, {"stall_time", "s"},
};

void cd_machine_a_free(cd_machine_a *m)
{
    if (!m)
        return;
    cd_drivetrain_free(&m->dt);
    cd_head_load_free(&m->load);
    free(m->state_name);
    free(m->state_unit);
    free(m->signal_name);
    free(m->signal_unit);
    free(m->delta);
    free(m->work);
    memset(m, 0, sizeof *m);
}

static void name_state(cd_machine_a *m, int i, const char *name, const char *unit)
{
    snprintf(m->state_name[i], 48, "%s", name);
    m->state_unit[i] = unit;
}

static int name_layout(cd_machine_a *m)
{
    static const char *const flux[6] = {"psi_sd", "psi_sq", "psi_w1d", "psi_w1q", "psi_w2d", "psi_w2q"};
    static const char *const first_order[2] = {"filter_ud", "filter_uq"};
    static const char *const lc[4] = {"filter_iLd", "filter_iLq", "filter_uCd", "filter_uCq"};
    int n = m->dt.n_dof;
    m->state_name = calloc((size_t)m->n_states, sizeof *m->state_name);
    m->state_unit = calloc((size_t)m->n_states, sizeof *m->state_unit);
    m->signal_name = calloc((size_t)m->n_signals, sizeof *m->signal_name);
    m->signal_unit = calloc((size_t)m->n_signals, sizeof *m->signal_unit);
    m->delta = calloc((size_t)(2 * (m->dt.n_elements > 0 ? m->dt.n_elements : 1)), sizeof(double));
    m->work = calloc((size_t)(3 * m->n_states), sizeof(double));
    if (!m->state_name || !m->state_unit || !m->signal_name || !m->signal_unit || !m->delta || !m->work)
        return -1;
    m->rate = m->delta + m->dt.n_elements;
    for (int k = 0; k < n; k++) {
        char name[48];
        snprintf(name, sizeof name, "%s_%s", k == m->dt.input_dof ? "angle" : "twist", m->dt.dof_name[k]);
        name_state(m, k, name, "rad");
        snprintf(name, sizeof name, "speed_%s", m->dt.dof_name[k]);
        name_state(m, n + k, name, "rad/s");
    }
    for (int i = 0; i < 6; i++)
        name_state(m, m->off_motor + i, flux[i], "Wb");
    for (int h = 0; h < m->load.n_feed_states; h++) {
        char name[48];
        snprintf(name, sizeof name, "feed_speed_%s", m->load.head_dof[h]);
        name_state(m, m->off_feed + h, name, "rad/s");
    }
    name_state(m, m->off_angle, "voltage_angle", "rad");
    for (int i = 0; m->off_filter >= 0 && i < cd_output_filter_n_states(&m->filter, m->switching); i++)
        name_state(m, m->off_filter + i, m->filter.kind == CD_FILTER_LC ? lc[i] : first_order[i],
                   m->filter.kind == CD_FILTER_LC && i < 2 ? "A" : "V");
    if (m->control.off_pid >= 0) {
        name_state(m, m->off_control + m->control.off_pid, "pid_integral", "rad");
        name_state(m, m->off_control + m->control.off_pid + 1, "pid_filtered_error", "rad/s");
    }
    if (m->control.off_limit >= 0) {
        name_state(m, m->off_control + m->control.off_limit, "limit_current", "A");
        name_state(m, m->off_control + m->control.off_limit + 1, "limit_reduction", "Hz");
    }
    for (int s = 0; s < CD_SIG_N_FIXED; s++) {
        snprintf(m->signal_name[s], 48, "%s", fixed_signals[s].name);
        m->signal_unit[s] = fixed_signals[s].unit;
    }
    for (int e = 0; e < m->dt.n_elements; e++) {
        snprintf(m->signal_name[CD_SIG_N_FIXED + e], 48, "torque_%s", m->dt.elements[e].name);
        m->signal_unit[CD_SIG_N_FIXED + e] = "Nm";
    }
    return 0;
}

/* Rigid-body head speed per input state speed (physical ratio n, or referred to_physical 1/n). */
static double head_per_input(const cd_machine_a *m)
{
    int in = m->dt.input_dof, k = m->head_dof[0];
    return (m->dt.to_physical[k] / m->dt.ratio[k]) / (m->dt.to_physical[in] / m->dt.ratio[in]) * m->dt.to_physical[in];
}

static int build_parts(cd_machine_a *m, cd_params *p, char *err, size_t errlen)
{
    static const char *const coordinates[] = {"physical", "referred", NULL};
    const char *shaft = NULL;
    int referred = 0;
    if (cd_drivetrain_load(&m->dt, p, err, errlen) != 0)
        return -1;
    if (cd_params_get_choice(p, "drivetrain", "coordinates", coordinates, &referred, err, errlen) < 0)
        return -1;
    if (referred == 1) {
        /* the paper's form: every DOF referred to the motor shaft (same motion, tested) */
        cd_drivetrain phys = m->dt;
        int rc = cd_drivetrain_referred(&phys, &m->dt, err, errlen);
        cd_drivetrain_free(&phys);
        if (rc != 0)
            return -1;
    }
    if (cd_motor_load(&m->motor, p, err, errlen) != 0 ||
        cd_inverter_load(&m->inv, p, m->motor.rated_phase_voltage_peak_V, m->motor.rated_frequency_Hz, err, errlen) != 0 ||
        cd_output_filter_load(&m->filter, p, m->inv.f_pwm, err, errlen) != 0 ||
        cd_head_load_build(&m->load, p, NULL, err, errlen) != 0)
        return -1;
    if (cd_params_get_string(p, "drivetrain", "motor_shaft_element", &shaft, err, errlen) != 0) {
        snprintf(err, errlen, "missing key 'motor_shaft_element' in section [drivetrain] (the element whose torque is the motor shaft torque)");
        return -1;
    }
    if ((m->shaft_element = cd_drivetrain_find_element(&m->dt, shaft)) < 0) {
        cd_params_error(p, "drivetrain", "motor_shaft_element", err, errlen, "no element named '%s'", shaft);
        return -1;
    }
    for (int h = 0; h < m->load.n_heads; h++) {
        if ((m->head_dof[h] = cd_drivetrain_find_dof(&m->dt, m->load.head_dof[h])) < 0) {
            cd_params_error(p, m->load.heads_section, "heads", err, errlen, "no drivetrain DOF named '%s'", m->load.head_dof[h]);
            return -1;
        }
    }
    m->head_per_rotor = head_per_input(m);
    /* default set head speed at f_rated: the head at the motor's rated speed */
    return cd_drive_control_load(&m->control, p, m->inv.f_ref, m->inv.f_rated,
                                 m->motor.rated_speed_rad_s * m->head_per_rotor / m->dt.to_physical[m->dt.input_dof],
                                 m->motor.rated_current_A, m->inv.ramp_rate, err, errlen);
}

int cd_machine_a_build(cd_machine_a *m, cd_params *p, char *err, size_t errlen)
{
    int n_filter;
    memset(m, 0, sizeof *m);
    if (build_parts(m, p, err, errlen) != 0)
        goto fail;
    m->inv_case = m->inv;
    m->f_ref_input = (cd_input_def){"inverter.f_ref_Hz", "Hz",
                                    "set output frequency of the inverter (the ramp runs to it; the set head speed follows)",
                                    m->inv.f_min, m->inv.f_max};
    m->switching = m->inv.mode == CD_INVERTER_SVPWM;
    m->analytic_filter = m->switching && m->filter.kind == CD_FILTER_FIRST_ORDER;
    /* with no filter the flux derivatives jump at an edge, with an LC filter the inductor
     * current's do; the exact first-order filter keeps the right-hand side continuous */
    m->restart_on_edge = m->switching && !m->analytic_filter;
    n_filter = cd_output_filter_n_states(&m->filter, m->switching);
    m->off_motor = cd_drivetrain_n_states(&m->dt);
    m->off_feed = m->off_motor + CD_MOTOR_N_STATES;
    m->off_angle = m->off_feed + m->load.n_feed_states;
    m->off_filter = n_filter > 0 ? m->off_angle + 1 : -1;
    m->off_control = m->off_angle + 1 + n_filter;
    m->n_states = m->off_control + m->control.n_states;
    m->n_signals = CD_SIG_N_FIXED + m->dt.n_elements;
    if (name_layout(m) != 0) {
        snprintf(err, errlen, "out of memory");
        goto fail;
    }
    return 0;
fail:
    cd_machine_a_free(m);
    return -1;
}

void cd_machine_a_initial_state(const cd_machine_a *m, double *y)
{
    memset(y, 0, (size_t)m->n_states * sizeof(double));
}

int cd_machine_a_atol(const cd_machine_a *m, cd_params *p, double *atol, char *err, size_t errlen)
{
    /* Defaults from the scale of each quantity: twists are micro-radians (a 1e-6 rad twist of a
     * 1e7 N m/rad gear mesh is 10 N m), speeds ~100 rad/s, fluxes ~1 Wb, filter voltages
     * ~400 V and currents ~200 A, the frequency reduction ~1 Hz. */
    double a_angle = 1e-4, a_twist = 1e-6, a_speed = 1e-5, a_flux = 1e-5, a_volt = 1e-2, a_amp = 1e-2;
    int n = m->dt.n_dof;
    if (cd_params_get_double(p, "solver", "atol_angle_rad", CD_PARAM_POSITIVE, &a_angle, err, errlen) < 0 ||
        cd_params_get_double(p, "solver", "atol_twist_rad", CD_PARAM_POSITIVE, &a_twist, err, errlen) < 0 ||
        cd_params_get_double(p, "solver", "atol_speed_rad_s", CD_PARAM_POSITIVE, &a_speed, err, errlen) < 0 ||
        cd_params_get_double(p, "solver", "atol_flux_Wb", CD_PARAM_POSITIVE, &a_flux, err, errlen) < 0 ||
        cd_params_get_double(p, "solver", "atol_voltage_V", CD_PARAM_POSITIVE, &a_volt, err, errlen) < 0 ||
        cd_params_get_double(p, "solver", "atol_current_A", CD_PARAM_POSITIVE, &a_amp, err, errlen) < 0)
        return -1;
    for (int k = 0; k < n; k++) {
        atol[k] = k == m->dt.input_dof ? a_angle : a_twist;
        atol[n + k] = a_speed;
    }
    for (int i = 0; i < CD_MOTOR_N_STATES; i++)
        atol[m->off_motor + i] = a_flux;
    for (int h = 0; h < m->load.n_feed_states; h++)
        atol[m->off_feed + h] = a_speed;
    atol[m->off_angle] = a_angle;
    for (int i = 0; m->off_filter >= 0 && i < cd_output_filter_n_states(&m->filter, m->switching); i++)
        atol[m->off_filter + i] = m->filter.kind == CD_FILTER_LC && i < 2 ? a_amp : a_volt;
    if (m->control.off_pid >= 0) {
        atol[m->off_control + m->control.off_pid] = a_angle;
        atol[m->off_control + m->control.off_pid + 1] = a_speed;
    }
    if (m->control.off_limit >= 0) {
        atol[m->off_control + m->control.off_limit] = a_amp;
        atol[m->off_control + m->control.off_limit + 1] = 1e-6; /* Hz */
    }
    return 0;
}

/* ---- one evaluation of the whole machine at (t, y) ---- */

/* Everything the right-hand side, the Jacobian and the signals need at one instant. */
typedef struct machine_point {
    double w_head, w_set, e, f_ramp, f_unlimited, f, u, w_frame; /* drive: speeds, frequency, voltage */
    double cos_th, sin_th;                                      /* frame angle */
    double u_inv[2], u_m[2], i_s[2], i_t[2], i_inv[2];          /* dq frame: inverter, motor winding,
                                                                   motor terminals, inverter output */
    double w_rotor, friction;                                   /* rad/s; N m */
    double head_torque[CD_MAX_HEADS];
    int engaged;
    cd_motor_out mo;
} machine_point;

/* Physical angle and speed of head h. */
static void head_motion(const cd_machine_a *m, const double *y, int h, double *theta, double *w)
{
    int k = m->head_dof[h];
    *theta = m->dt.to_physical[k] * cd_drivetrain_angle(&m->dt, y, k);
    *w = m->dt.to_physical[k] * cd_drivetrain_speed(&m->dt, y, k);
}

/* The head angles alone (events). */
static void head_angles(const cd_machine_a *m, const double *y, double *theta)
{
    double w;
    for (int h = 0; h < m->load.n_heads; h++)
        head_motion(m, y, h, &theta[h], &w);
}

static void head_loads(const cd_machine_a *m, double t, const double *y, double *torque, int *engaged)
{
    cd_head_motion hm;
    for (int h = 0; h < m->load.n_heads; h++) {
        head_motion(m, y, h, &hm.theta[h], &hm.w[h]);
        hm.w_feed[h] = m->load.n_feed_states > 0 ? y[m->off_feed + h] : hm.w[h];
    }
    cd_head_load_torques(&m->load, t, &hm, torque, engaged);
}

/* Realised frequency and voltage: the ramp, moved by the speed loop and the current limit. */
static void drive_frequency(const cd_machine_a *m, double t, const double *y, machine_point *pt)
{
    const double *xc = y + m->off_control;
    double w = 0.0, th, wh;
    for (int h = 0; h < m->load.n_heads; h++) {
        head_motion(m, y, h, &th, &wh);
        w += wh / m->load.n_heads;
    }
    pt->w_head = w;
    pt->f_ramp = cd_inverter_ramp_frequency(&m->inv, t);
    pt->w_set = m->control.head_speed_set * pt->f_ramp / m->inv.f_ref_case;
    /* the loop sees the head speed, or the motor's speed scaled by the gear ratio (what a
     * drive's encoder measures: collocated with the torque it sets) */
    pt->e = pt->w_set - (m->control.motor_feedback ? m->head_per_rotor * y[m->dt.n_dof + m->dt.input_dof] : w);
    pt->f_unlimited = pt->f_ramp + cd_drive_control_pid(&m->control, xc, pt->e);
    pt->f = fmin(m->inv.f_max, fmax(m->inv.f_min, pt->f_unlimited - cd_drive_control_reduction(&m->control, xc, pt->f_unlimited)));
    pt->u = cd_inverter_voltage(&m->inv, pt->f);
    pt->w_frame = CD_TWO_PI * pt->f;
}

/* (alpha, beta) -> frame of angle theta */
static void to_frame(const machine_point *pt, const double *ab, double *dq)
{
    dq[0] = pt->cos_th * ab[0] + pt->sin_th * ab[1];
    dq[1] = -pt->sin_th * ab[0] + pt->cos_th * ab[1];
}

/* with_load = 0 skips the pick loads (the Jacobian does not need them) */
static void evaluate(const cd_machine_a *m, double t, const double *y, double *ydot, machine_point *pt, int with_load)
{
    int n = m->dt.n_dof, in = m->dt.input_dof;
    double dpsi_unused[6], *dfilter = NULL, filter_unused[4];
    drive_frequency(m, t, y, pt);
    pt->cos_th = cos(y[m->off_angle]);
    pt->sin_th = sin(y[m->off_angle]);
    if (m->switching)
        to_frame(pt, m->pwm.v_ab, pt->u_inv);
    else
        pt->u_inv[0] = pt->u, pt->u_inv[1] = 0.0;
    cd_motor_stator_current(&m->motor, y + m->off_motor, pt->i_s);
    cd_motor_terminal_current(&m->motor, y + m->off_motor, pt->i_s, pt->w_frame, pt->i_t);
    pt->i_inv[0] = pt->i_t[0], pt->i_inv[1] = pt->i_t[1];
    pt->w_rotor = m->dt.to_physical[in] * y[n + in];
    pt->friction = cd_motor_friction(&m->motor, pt->w_rotor, NULL);
    if (m->off_filter >= 0) {
        dfilter = ydot ? ydot + m->off_filter : filter_unused;
        cd_output_filter_rhs(&m->filter, y + m->off_filter, pt->u_inv, pt->i_t, pt->w_frame, dfilter, pt->u_m);
        if (m->filter.kind == CD_FILTER_LC)
            pt->i_inv[0] = y[m->off_filter], pt->i_inv[1] = y[m->off_filter + 1];
    } else if (m->analytic_filter) {
        double uf_ab[2];
        cd_output_filter_step(&m->filter, m->pwm.uf0_ab, m->pwm.v_ab, t - m->pwm.seg_t0, uf_ab);
        to_frame(pt, uf_ab, pt->u_m);
    } else
        pt->u_m[0] = pt->u_inv[0], pt->u_m[1] = pt->u_inv[1];
    cd_motor_rhs(&m->motor, y + m->off_motor, pt->u_m[0], pt->u_m[1], pt->w_frame,
                 pt->w_rotor, ydot ? ydot + m->off_motor : dpsi_unused, &pt->mo);
    if (with_load)
        head_loads(m, t, y, pt->head_torque, &pt->engaged);
    if (!ydot)
        return;
    ydot[m->off_angle] = pt->w_frame;
    if (m->control.n_states > 0)
        cd_drive_control_rhs(&m->control, y + m->off_control, pt->e, hypot(pt->i_t[0], pt->i_t[1]) / sqrt(2.0),
                             cd_drive_control_headroom(&m->control, pt->f_unlimited, m->inv.f_min), ydot + m->off_control);
    {
        double q_ext[CD_DRIVETRAIN_MAX_DOF];
        memset(q_ext, 0, (size_t)n * sizeof(double));
        q_ext[in] = m->dt.to_physical[in] * (pt->mo.torque - pt->friction);
        for (int h = 0; h < m->load.n_heads; h++) {
            int k = m->head_dof[h];
            q_ext[k] -= m->dt.to_physical[k] * pt->head_torque[h];
        }
        for (int h = 0; h < m->load.n_feed_states; h++) {
            int k = m->head_dof[h];
            double w_head = m->dt.to_physical[k] * y[n + k];
            ydot[m->off_feed + h] = (w_head - y[m->off_feed + h]) / m->load.feed_filter_s;
        }
        cd_drivetrain_rhs(&m->dt, y, q_ext, ydot);
    }
}

int cd_machine_a_rhs(double t, const double *y, double *ydot, void *self)
{
    const cd_machine_a *m = self;
    machine_point pt;
    evaluate(m, t, y, ydot, &pt, 1);
    for (int i = 0; i < m->n_states; i++)
        if (!isfinite(ydot[i]))
            return -1; /* a non-finite derivative is never cured by a smaller step */
    return 0;
}

/* ---- Jacobian ---- */

#define JAC(r, c) jac[(size_t)(c) * (size_t)ld + (size_t)(r)]

/* d i_t[axis] / d psi_j (j over the six fluxes) for the terminal current of motor_dq.h:
 * i_t = (1 + g Rs) i_s(psi) + g w J psi_s, J psi = (-psi_q, psi_d). */
static void terminal_current_gradient(const cd_machine_a *m, const double *psi, const machine_point *pt, int axis,
                                      double *grad)
{
    const cd_motor_params *mp = &m->motor;
    double g = mp->circuit.gc > 0.0 ? cd_motor_core_conductance(&mp->circuit, pt->w_frame / CD_TWO_PI) : 0.0;
    double di[2][6];
    cd_motor_stator_current_gradient(mp, psi, di); /* L^-1's first row, or the saturated one */
    for (int j = 0; j < 6; j++)
        grad[j] = (1.0 + g * mp->circuit.rs) * di[axis][j];
    grad[1 - axis] += axis == 0 ? -g * pt->w_frame : g * pt->w_frame;
}

/* Output filter and frame-angle terms, and the motor's dependence on the filter. */
static void filter_jacobian(const cd_machine_a *m, const double *y, const machine_point *pt, double *jac, int ld)
{
    int om = m->off_motor, of = m->off_filter, th = m->off_angle;
    double w = pt->w_frame;
    if (m->switching) {
        /* d(u_dq)/d(theta) = (u_q, -u_d) for a vector fixed in the stationary frame */
        if (m->filter.kind == CD_FILTER_LC) {
            JAC(of, th) += pt->u_inv[1] / m->filter.l_H;
            JAC(of + 1, th) -= pt->u_inv[0] / m->filter.l_H;
        } else if (m->off_filter < 0) {
            JAC(om, th) += pt->u_m[1];
            JAC(om + 1, th) -= pt->u_m[0];
        }
    }
    if (of < 0)
        return;
    if (m->filter.kind == CD_FILTER_FIRST_ORDER) {
        for (int a = 0; a < 2; a++) {
            JAC(of + a, of + a) -= 1.0 / m->filter.tau_s;
            JAC(om + a, of + a) += 1.0; /* the stator flux integrates the motor voltage */
        }
        JAC(of, of + 1) += w;
        JAC(of + 1, of) -= w;
        return;
    }
    /* LC: u_m = u_C + r_c (i_L - i_s(psi)) */
    {
        const cd_output_filter *f = &m->filter;
        for (int a = 0; a < 2; a++) {
            int iL = of + a, uC = of + 2 + a;
            JAC(iL, iL) -= (f->r_l + f->r_c) / f->l_H;
            JAC(iL, uC) -= 1.0 / f->l_H;
            JAC(uC, iL) += 1.0 / f->c_F;
            double di[6];
            JAC(om + a, iL) += f->r_c;
            JAC(om + a, uC) += 1.0;
            terminal_current_gradient(m, y + m->off_motor, pt, a, di); /* the motor draws i_t from the capacitor */
            for (int j = 0; j < 6; j++) {
                JAC(iL, om + j) += f->r_c / f->l_H * di[j];
                JAC(uC, om + j) -= di[j] / f->c_F;
                JAC(om + a, om + j) -= f->r_c * di[j];
            }
        }
        JAC(of, of + 1) += w;
        JAC(of + 1, of) -= w;
        JAC(of + 2, of + 3) += w;
        JAC(of + 3, of + 2) -= w;
    }
}

/* One Jacobian column by forward differences of the whole right-hand side. */
static int difference_column(const cd_machine_a *m, double t, const double *y, const double *ydot,
                             int j, double *jac, int ld)
{
    double *yp = m->work, *fp = m->work + m->n_states, h = 1e-7 * fmax(fabs(y[j]), 1.0);
    memcpy(yp, y, (size_t)m->n_states * sizeof(double));
    yp[j] = y[j] + h;
    if (cd_machine_a_rhs(t, yp, fp, (void *)m) != 0)
        return 1;
    for (int i = 0; i < m->n_states; i++)
        JAC(i, j) = (fp[i] - ydot[i]) / h;
    return 0;
}

/* The control states set the frequency, which enters every rotating-frame term, through
 * saturations that make an analytic form fragile: their columns, and with the speed loop on
 * the head-speed columns (its proportional path), come from difference quotients. */
static int control_columns(const cd_machine_a *m, double t, const double *y, const double *ydot, double *jac, int ld)
{
    if (!ydot) { /* callers outside CVODE may not have f(t, y) at hand */
        double *f0 = m->work + 2 * m->n_states;
        if (cd_machine_a_rhs(t, y, f0, (void *)m) != 0)
            return 1;
        ydot = f0;
    }
    for (int j = m->off_control; j < m->off_control + m->control.n_states; j++)
        if (difference_column(m, t, y, ydot, j, jac, ld) != 0)
            return 1;
    if (m->control.pid_on && m->control.motor_feedback)
        return difference_column(m, t, y, ydot, m->dt.n_dof + m->dt.input_dof, jac, ld);
    for (int h = 0; m->control.pid_on && h < m->load.n_heads; h++)
        if (difference_column(m, t, y, ydot, m->dt.n_dof + m->head_dof[h], jac, ld) != 0)
            return 1;
    return 0;
}

int cd_machine_a_jac(double t, const double *y, const double *ydot, double *jac, int ld, void *self)
{
    const cd_machine_a *m = self;
    int n = m->dt.n_dof, in = m->dt.input_dof, om = m->off_motor;
    double dw[6], dtorque[6], s_in = m->dt.to_physical[in];
    machine_point pt;
    evaluate(m, t, y, NULL, &pt, 0);
    cd_drivetrain_jacobian(&m->dt, y, jac, ld);
    cd_motor_jacobian(&m->motor, y + om, pt.w_frame, s_in * y[n + in], jac + (size_t)om * (size_t)ld + (size_t)om, ld, dw, dtorque);
    for (int i = 0; i < 6; i++) {
        JAC(om + i, n + in) += dw[i] * s_in;                          /* fluxes vs rotor speed */
        JAC(n + in, om + i) += s_in * dtorque[i] / m->dt.inertia[in]; /* rotor acceleration vs fluxes */
    }
    {
        double dfw;
        cd_motor_friction(&m->motor, pt.w_rotor, &dfw);
        JAC(n + in, n + in) -= s_in * s_in * dfw / m->dt.inertia[in]; /* friction and windage */
    }
    /* The head load's dependence on angle and feed speed is left out: it is small beside the
     * drivetrain stiffness, and Newton only needs an approximate Jacobian. */
    for (int h = 0; h < m->load.n_feed_states; h++) {
        int k = m->head_dof[h], f = m->off_feed + h;
        JAC(f, n + k) += m->dt.to_physical[k] / m->load.feed_filter_s;
        JAC(f, f) -= 1.0 / m->load.feed_filter_s;
    }
    filter_jacobian(m, y, &pt, jac, ld);
    if (m->control.off_limit >= 0) {
        /* the limit's current filter: d|i_t| / d psi = (i_t / |i_t|) d i_t / d psi */
        int r = m->off_control + m->control.off_limit;
        double amp = hypot(pt.i_t[0], pt.i_t[1]), di[6];
        for (int a = 0; amp > 0.0 && a < 2; a++) {
            terminal_current_gradient(m, y + om, &pt, a, di);
            for (int j = 0; j < 6; j++)
                JAC(r, om + j) += pt.i_t[a] / amp * di[j] / (sqrt(2.0) * m->control.t_filter);
        }
    }
    return m->control.n_states > 0 ? control_columns(m, t, y, ydot, jac, ld) : 0;
}

#undef JAC

/* ---- events ---- */

static void pwm_plan_period(cd_machine_a *m, long period, const double *y)
{
    cd_pwm_state *pw = &m->pwm;
    double tm = 1.0 / m->inv.f_pwm, t0 = (double)period * tm, theta;
    machine_point pt;
    drive_frequency(m, t0, y, &pt);
    /* sample at the period start, aim at mid-period: the applied vector's mean then has the
     * reference's phase, not half a period's lag */
    theta = y[m->off_angle] + CD_PI * pt.f * tm;
    if (cd_svpwm_plan(fmin(pt.u, m->inv.u_dc / sqrt(3.0)), theta, m->inv.u_dc, tm, m->inv.min_pulse, &pw->plan) != 0)
        cd_svpwm_plan(0.0, theta, m->inv.u_dc, tm, m->inv.min_pulse, &pw->plan); /* u < 0 cannot occur */
    pw->period = period;
    pw->seg = 0;
    pw->seg_t0 = t0;
    pw->seg_t1 = pw->plan.n_segments == 1 ? (double)(period + 1) * tm : t0 + pw->plan.duration[0];
    cd_svpwm_vector(pw->plan.state[0], m->inv.u_dc, &pw->v_ab[0], &pw->v_ab[1]);
}

/* At the end of the current segment: the next one (or the next period). 1 when the switching
 * state changed. */
static int pwm_next_segment(cd_machine_a *m, const double *y)
{
    cd_pwm_state *pw = &m->pwm;
    int old_state = pw->plan.state[pw->seg];
    double t = pw->seg_t1, tm = 1.0 / m->inv.f_pwm;
    if (m->analytic_filter) {
        double u[2];
        cd_output_filter_step(&m->filter, pw->uf0_ab, pw->v_ab, pw->seg_t1 - pw->seg_t0, u);
        pw->uf0_ab[0] = u[0], pw->uf0_ab[1] = u[1];
    }
    if (pw->seg + 1 >= pw->plan.n_segments) {
        pwm_plan_period(m, pw->period + 1, y);
        return pw->plan.state[0] != old_state;
    }
    pw->seg++;
    pw->seg_t0 = t;
    pw->seg_t1 = pw->seg + 1 == pw->plan.n_segments ? (double)(pw->period + 1) * tm : t + pw->plan.duration[pw->seg];
    cd_svpwm_vector(pw->plan.state[pw->seg], m->inv.u_dc, &pw->v_ab[0], &pw->v_ab[1]);
    return pw->plan.state[pw->seg] != old_state;
}

void cd_machine_a_begin_run(cd_machine_a *m, const double *y0)
{
    double theta[CD_MAX_HEADS];
    m->slow_since = m->fmin_since = NAN;
    m->inv = m->inv_case;
    memset(&m->pwm, 0, sizeof m->pwm);
    if (m->switching)
        pwm_plan_period(m, 0, y0);
    head_angles(m, y0, theta);
    cd_head_load_begin_run(&m->load, theta);
}

double cd_machine_a_next_event(const cd_machine_a *m, double t)
{
    double best = INFINITY;
    best = cd_event_earliest(best, m->inv.t_ramp_end, t);
    best = cd_event_earliest(best, cd_head_load_next_event(&m->load, t), t);
    if (m->switching)
        best = cd_event_earliest(best, m->pwm.seg_t1, t);
    return best;
}

int cd_machine_a_event(cd_machine_a *m, double t, const double *y)
{
    int flags = 0;
    double theta[CD_MAX_HEADS];
    if (cd_event_at(m->inv.t_ramp_end, t))
        flags |= CD_EVENT_RESTART; /* the frequency ramp ends: the inputs kink */
    head_angles(m, y, theta);
    flags |= cd_head_load_event(&m->load, t, theta);
    if (m->switching && cd_event_at(m->pwm.seg_t1, t) && pwm_next_segment(m, y) && m->restart_on_edge)
        flags |= CD_EVENT_RESTART;
    return flags;
}

/* Since when a stall condition holds: *since is set when it begins and cleared when it ends;
 * returns how long it has held at t (0 when it does not). */
static double held_for(double *since, int holds, double t)
{
    if (!holds) {
        *since = NAN;
        return 0.0;
    }
    if (isnan(*since))
        *since = t;
    return t - *since;
}

int cd_machine_a_check_trip(cd_machine_a *m, double t, const double *sig, char *why, size_t whylen)
{
    const cd_drive_control *c = &m->control;
    int at_f_min = sig[CD_SIG_LIMIT_REDUCTION] > 0.0 && sig[CD_SIG_FREQUENCY] <= m->inv.f_min + 1e-6;
    int slow = sig[CD_SIG_HEAD_SPEED] < c->trip_speed_fraction * sig[CD_SIG_HEAD_SPEED_SET];
    /* each condition has its own timer, so the reason given is the one that held for time_s */
    double at_f_min_s = held_for(&m->fmin_since, c->trip_on && at_f_min, t);
    double slow_s = held_for(&m->slow_since, c->trip_on && slow, t);
    if (at_f_min_s >= c->trip_time_s - 1e-12) {
        snprintf(why, whylen, "tripped at t = %.4g s: the current limit held the inverter at f_min = %g Hz for %g s "
                 "(stall; [trip] time_s)", t, m->inv.f_min, at_f_min_s);
        return 1;
    }
    if (slow_s >= c->trip_time_s - 1e-12) {
        snprintf(why, whylen, "tripped at t = %.4g s: the head turned below %g of its set speed for %g s (now %.3g of "
                 "%.3g rad/s; stall; [trip] speed_fraction, time_s)", t, c->trip_speed_fraction, slow_s,
                 sig[CD_SIG_HEAD_SPEED], sig[CD_SIG_HEAD_SPEED_SET]);
        return 1;
    }
    return 0;
}

double cd_machine_a_heads_turned(const cd_machine_a *m, const double *y)
{
    double theta[CD_MAX_HEADS];
    head_angles(m, y, theta);
    return cd_head_load_turned(&m->load, theta);
}

void cd_machine_a_start_cutting(cd_machine_a *m, const double *y)
{
    double theta[CD_MAX_HEADS];
    head_angles(m, y, theta);
    cd_head_load_start_cutting(&m->load, theta);
}

/* ---- co-simulation inputs ---- */

int cd_machine_a_n_inputs(const cd_machine_a *m) { return 1 + cd_head_load_n_inputs(&m->load); }

const cd_input_def *cd_machine_a_input(const cd_machine_a *m, int i)
{
    return i == 0 ? &m->f_ref_input : cd_head_load_input(&m->load, i - 1);
}

double cd_machine_a_get_input(const cd_machine_a *m, int i)
{
    return i == 0 ? m->inv.f_ref : cd_head_load_get_input(&m->load, i - 1);
}

int cd_machine_a_set_input(cd_machine_a *m, int i, double value, double t)
{
    if (i != 0)
        return cd_head_load_set_input(&m->load, i - 1, value);
    cd_inverter_retarget(&m->inv, t, value);
    return CD_EVENT_RESTART; /* the ramp's slope changes at t */
}

/* ---- signals ---- */

/* dq vector in the frame at angle theta -> three phase values */
static void to_phases(const machine_point *pt, const double *dq, double *abc)
{
    double a = pt->cos_th * dq[0] - pt->sin_th * dq[1], b = pt->sin_th * dq[0] + pt->cos_th * dq[1];
    abc[0] = a;
    abc[1] = -0.5 * a + 0.5 * sqrt(3.0) * b;
    abc[2] = -0.5 * a - 0.5 * sqrt(3.0) * b;
}

/* DC-link power of the switching inverter: u_dc times the DC current, which is the sum of the
 * phase currents of the legs whose upper switch is on (the inverter itself is lossless). */
static double dc_link_power(const cd_machine_a *m, const machine_point *pt)
{
    int state = m->pwm.plan.state[m->pwm.seg];
    double i_abc[3];
    to_phases(pt, pt->i_inv, i_abc);
    return m->inv.u_dc * (((state >> 2) & 1) * i_abc[0] + ((state >> 1) & 1) * i_abc[1] + (state & 1) * i_abc[2]);
}

/* Where each power is taken (MODELS.md A3): DC link, inverter output, motor terminals, shaft.
 * An inertial (first-order) filter is a signal smoother with no power of its own: behind it the
 * inverter output and the DC link are the motor-terminal power. */
static void exact_powers(const cd_machine_a *m, const double *y, const machine_point *pt, double *p)
{
    const cd_output_filter *f = &m->filter;
    int smoother = f->kind == CD_FILTER_FIRST_ORDER;
    p[CD_POWER_ELECTRICAL] = pt->mo.power;
    p[CD_POWER_INVERTER] = smoother ? pt->mo.power : 1.5 * (pt->u_inv[0] * pt->i_inv[0] + pt->u_inv[1] * pt->i_inv[1]);
    p[CD_POWER_DC_LINK] = m->switching && !smoother ? dc_link_power(m, pt) : p[CD_POWER_INVERTER];
    p[CD_POWER_COPPER] = cd_motor_copper_losses(&m->motor, y + m->off_motor);
    p[CD_POWER_CORE] = pt->mo.core_losses;
    p[CD_POWER_FRICTION] = pt->friction * pt->w_rotor;
    p[CD_POWER_FILTER] = 0.0;
    if (f->kind == CD_FILTER_LC) {
        const double *x = y + m->off_filter;
        double dd = x[0] - pt->i_t[0], dq = x[1] - pt->i_t[1];
        p[CD_POWER_FILTER] = 1.5 * (f->r_l * (x[0] * x[0] + x[1] * x[1]) + f->r_c * (dd * dd + dq * dq));
    }
    p[CD_POWER_AIRGAP] = pt->mo.torque * pt->w_rotor;
}

/* Energy stored in the LC filter's inductor and capacitor, J (3/2 of the dq form). */
static double filter_energy(const cd_machine_a *m, const double *y)
{
    const double *x = y + m->off_filter;
    if (m->filter.kind != CD_FILTER_LC)
        return 0.0;
    return 0.75 * (m->filter.l_H * (x[0] * x[0] + x[1] * x[1]) + m->filter.c_F * (x[2] * x[2] + x[3] * x[3]));
}

/* Power flows at an evaluated point, and the spring energy. */
static void point_powers(cd_machine_a *m, const double *y, const machine_point *pt, double *p, double *spring)
{
    exact_powers(m, y, pt, p);
    p[CD_POWER_HEADS] = 0.0;
    for (int h = 0; h < m->load.n_heads; h++) {
        double th, w;
        head_motion(m, y, h, &th, &w);
        p[CD_POWER_HEADS] += pt->head_torque[h] * w;
    }
    /* element deflections once, for the element torques and the energy flows */
    cd_drivetrain_element_state(&m->dt, y, m->delta, m->rate);
    cd_drivetrain_energy_flows(&m->dt, y, m->delta, m->rate, spring, &p[CD_POWER_DAMPING]);
}

int cd_machine_a_exact_powers(double t, const double *y, double *p, void *self)
{
    const cd_machine_a *m = self;
    machine_point pt;
    evaluate(m, t, y, NULL, &pt, 0);
    exact_powers(m, y, &pt, p);
    return 0;
}

void cd_machine_a_signals(cd_machine_a *m, double t, const double *y, double *sig)
{
    int in = m->dt.input_dof;
    double w_rotor, load, p[CD_N_POWERS];
    machine_point pt;
    evaluate(m, t, y, NULL, &pt, 1);
    w_rotor = pt.w_rotor;
    point_powers(m, y, &pt, p, &sig[CD_SIG_SPRING_ENERGY]);
    sig[CD_SIG_FREQUENCY] = pt.f;
    cd_drivetrain_element_load(&m->dt, y, m->shaft_element, NULL, &load);
    /* element loads are in state coordinates; referred networks scale back to physical */
    sig[CD_SIG_MOTOR_TORQUE] = load / m->dt.to_physical[in];
    sig[CD_SIG_EM_TORQUE] = pt.mo.torque;
    sig[CD_SIG_ROTOR_SPEED] = w_rotor;
    sig[CD_SIG_HEAD_SPEED] = pt.w_head;
    sig[CD_SIG_HEAD_LOAD] = 0.0;
    for (int h = 0; h < m->load.n_heads; h++)
        sig[CD_SIG_HEAD_LOAD] += pt.head_torque[h];
    to_phases(&pt, pt.u_m, &sig[CD_SIG_UA]);
    to_phases(&pt, pt.i_t, &sig[CD_SIG_IA]);
    to_phases(&pt, pt.u_inv, &sig[CD_SIG_INV_UA]);
    sig[CD_SIG_CURRENT_AMPLITUDE] = hypot(pt.i_t[0], pt.i_t[1]);
    sig[CD_SIG_ELECTRICAL_POWER] = p[CD_POWER_ELECTRICAL];
    sig[CD_SIG_INVERTER_POWER] = p[CD_POWER_INVERTER];
    sig[CD_SIG_MECHANICAL_POWER] = sig[CD_SIG_MOTOR_TORQUE] * w_rotor;
    sig[CD_SIG_AIRGAP_POWER] = p[CD_POWER_AIRGAP];
    sig[CD_SIG_HEAD_POWER] = p[CD_POWER_HEADS];
    sig[CD_SIG_COPPER_LOSSES] = p[CD_POWER_COPPER];
    sig[CD_SIG_DAMPING_POWER] = p[CD_POWER_DAMPING];
    sig[CD_SIG_KINETIC_ENERGY] = cd_drivetrain_kinetic_energy(&m->dt, y);
    sig[CD_SIG_MAGNETIC_ENERGY] = cd_motor_magnetic_energy(&m->motor, y + m->off_motor);
    sig[CD_SIG_ENGAGED_PICKS] = pt.engaged;
    sig[CD_SIG_HEAD_SPEED_SET] = pt.w_set;
    sig[CD_SIG_PID_CORRECTION] = pt.f_unlimited - pt.f_ramp;
    sig[CD_SIG_LIMIT_REDUCTION] = cd_drive_control_reduction(&m->control, y + m->off_control, pt.f_unlimited);
    sig[CD_SIG_LIMIT_CURRENT] = m->control.off_limit >= 0 ? y[m->off_control + m->control.off_limit]
                                                          : sig[CD_SIG_CURRENT_AMPLITUDE] / sqrt(2.0);
    sig[CD_SIG_DC_LINK_POWER] = p[CD_POWER_DC_LINK];
    sig[CD_SIG_CORE_LOSSES] = p[CD_POWER_CORE];
    sig[CD_SIG_FRICTION_LOSSES] = p[CD_POWER_FRICTION];
    sig[CD_SIG_FILTER_LOSSES] = p[CD_POWER_FILTER];
    sig[CD_SIG_FILTER_ENERGY] = filter_energy(m, y);
    sig[CD_SIG_STALL_TIME] = fmax(isnan(m->slow_since) ? 0.0 : t - m->slow_since, isnan(m->fmin_since) ? 0.0 : t - m->fmin_since);
    for (int e = 0; e < m->dt.n_elements; e++) /* m->delta, m->rate: from point_powers; a planetary mesh's
                                                  * stiffness may vary with its phase, as in machine B */
        sig[CD_SIG_N_FIXED + e] = cd_drivetrain_element_stiffness(&m->dt, y, e) * m->delta[e] + m->dt.elements[e].c * m->rate[e];
}

/* machine_b: the hybrid cutting drive of [B] (MODELS.md B1-B6). See machine_b.h. */
#include "machine_b.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cd_math.h"
#include "event.h"

static const struct { const char *name, *unit; } fixed_signals[CD_B_N_FIXED] = {
    {"em_torque", "Nm"}, {"em_speed", "rad_s"}, {"em_power", "W"}, {"em_current", "A"}, {"em_input_power", "W"},
    {"hm_torque", "Nm"}, {"hm_speed", "rad_s"}, {"hm_power", "W"}, {"hm_pressure", "Pa"}, {"pump_pressure", "Pa"},
    {"pump_flow", "m3_s"}, {"hm_flow", "m3_s"}, {"pump_stroke", "1"}, {"hm_displacement", "1"}, {"working_mode", "1"},
    {"total_power", "W"}, {"motor_torque", "Nm"}, {"head_load_torque", "Nm"}, {"head_speed", "rad_s"},
    {"head_power", "W"}, {"damping_power", "W"}, {"kinetic_energy", "J"}, {"spring_energy", "J"},
    {"engaged_picks", "1"}, {"compression_energy", "J"},
};

void cd_machine_b_free(cd_machine_b *m)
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
    memset(m, 0, sizeof *m);
}

static int find_dof_key(cd_machine_b *m, cd_params *p, const char *key, const char *def, int *out, int may_lack,
                        char *err, size_t errlen)
{
    const char *name = def;
    if (cd_params_get_string(p, "drive", key, &name, err, errlen) < 0)
        return -1;
    *out = cd_drivetrain_find_dof(&m->dt, name);
    if (*out < 0 && !may_lack) {
        cd_params_error(p, "drive", key, err, errlen, "the drivetrain has no DOF '%s'", name);
        return -1;
    }
    return 0;
}

static int build_load(cd_machine_b *m, cd_params *p, char *err, size_t errlen)
{
    if (cd_head_load_build(&m->load, p, m->dt.dof_name[m->head_dof], err, errlen) != 0)
        return -1;
    if (m->load.n_heads != 1 || cd_drivetrain_find_dof(&m->dt, m->load.head_dof[0]) != m->head_dof) {
        cd_params_error(p, m->load.heads_section, "heads", err, errlen, "machine B cuts with one head, the [drive] head DOF");
        return -1;
    }
    return 0;
}

static int name_layout(cd_machine_b *m)
{
    static const char *const hyd[CD_HYDRAULICS_N_STATES] = {"valve_spool", "valve_spool_speed", "pump_stroke",
                                                            "pump_pressure", "hm_pressure", "hm_displacement",
                                                            "hm_control_integral"};
    static const char *const hyd_unit[CD_HYDRAULICS_N_STATES] = {"m", "m/s", "1", "Pa", "Pa", "1", "1"};
    int n = m->dt.n_dof;
    m->state_name = calloc((size_t)m->n_states, sizeof *m->state_name);
    m->state_unit = calloc((size_t)m->n_states, sizeof *m->state_unit);
    m->signal_name = calloc((size_t)m->n_signals, sizeof *m->signal_name);
    m->signal_unit = calloc((size_t)m->n_signals, sizeof *m->signal_unit);
    m->delta = calloc((size_t)(2 * m->dt.n_elements + 2), sizeof(double));
    if (!m->state_name || !m->state_unit || !m->signal_name || !m->signal_unit || !m->delta)
        return -1;
    m->rate = m->delta + m->dt.n_elements;
    for (int k = 0; k < n; k++) {
        snprintf(m->state_name[k], 48, "%s_%s", k == m->dt.input_dof ? "angle" : "twist", m->dt.dof_name[k]);
        m->state_unit[k] = "rad";
        snprintf(m->state_name[n + k], 48, "speed_%s", m->dt.dof_name[k]);
        m->state_unit[n + k] = "rad/s";
    }
    for (int i = 0; m->hybrid && i < CD_HYDRAULICS_N_STATES; i++) {
        snprintf(m->state_name[m->off_hyd + i], 48, "%s", hyd[i]);
        m->state_unit[m->off_hyd + i] = hyd_unit[i];
    }
    if (m->load.n_feed_states > 0) {
        snprintf(m->state_name[m->off_feed], 48, "feed_speed_%s", m->dt.dof_name[m->head_dof]);
        m->state_unit[m->off_feed] = "rad/s";
    }
    for (int s = 0; s < CD_B_N_FIXED; s++) {
        snprintf(m->signal_name[s], 48, "%s", fixed_signals[s].name);
        m->signal_unit[s] = fixed_signals[s].unit;
    }
    for (int e = 0; e < m->dt.n_elements; e++) {
        int linear = m->dt.elements[e].kind == CD_ELEMENT_LINEAR;
        snprintf(m->signal_name[CD_B_N_FIXED + e], 48, "%s_%s", linear ? "force" : "torque", m->dt.elements[e].name);
        m->signal_unit[CD_B_N_FIXED + e] = linear ? "N" : "Nm";
    }
    for (int k = 0; k < n; k++) {
        snprintf(m->signal_name[CD_B_N_FIXED + m->dt.n_elements + k], 48, "speed_%s", m->dt.dof_name[k]);
        m->signal_unit[CD_B_N_FIXED + m->dt.n_elements + k] = "rad_s";
    }
    return 0;
}

int cd_machine_b_build(cd_machine_b *m, cd_params *p, char *err, size_t errlen)
{
    static const char *const onoff[] = {"off", "on", NULL};
    const char *hm_name = "HM", *shaft = NULL;
    memset(m, 0, sizeof *m);
    m->hybrid = 1;
    if (cd_params_get_choice(p, "drive", "hm", onoff, &m->hybrid, err, errlen) < 0 ||
        cd_params_get_string(p, "drive", "hm_dof", &hm_name, err, errlen) < 0)
        goto fail;
    if (cd_drivetrain_load_without(&m->dt, p, m->hybrid ? NULL : hm_name, err, errlen) != 0)
        goto fail;
    if (find_dof_key(m, p, "em", "EM", &m->em_dof, 0, err, errlen) != 0 ||
        find_dof_key(m, p, "head", "HEAD", &m->head_dof, 0, err, errlen) != 0)
        goto fail;
    m->hm_dof = cd_drivetrain_find_dof(&m->dt, hm_name);
    if (m->hybrid && m->hm_dof < 0) {
        cd_params_error(p, "drive", "hm_dof", err, errlen, "the drivetrain has no DOF '%s' for the hydraulic motor", hm_name);
        goto fail;
    }
    if (m->em_dof != m->dt.input_dof) {
        cd_params_error(p, "drive", "em", err, errlen, "the electric motor must drive the drivetrain's input DOF");
        goto fail;
    }
    if (cd_em_static_load(&m->em, p, err, errlen) != 0)
        goto fail;
    if (m->hybrid) {
        if (cd_hydraulics_load(&m->hyd, p, m->em.rated_torque_Nm, err, errlen) != 0)
            goto fail;
    } else { /* the traditional drive has no hydraulics: their data are not an error */
        cd_params_mark_section_used(p, "pump");
        cd_params_mark_section_used(p, "hydraulic motor");
        cd_params_mark_section_used(p, "displacement control");
    }
    if (cd_params_get_string(p, "drivetrain", "motor_shaft_element", &shaft, err, errlen) != 0 ||
        (m->coupler_element = cd_drivetrain_find_element(&m->dt, shaft)) < 0) {
        cd_params_error(p, "drivetrain", "motor_shaft_element", err, errlen, "needs the name of the EM's coupler element");
        goto fail;
    }
    if (build_load(m, p, err, errlen) != 0)
        goto fail;
    m->off_hyd = cd_drivetrain_n_states(&m->dt);
    m->off_feed = m->off_hyd + (m->hybrid ? CD_HYDRAULICS_N_STATES : 0);
    m->n_states = m->off_feed + m->load.n_feed_states;
    m->n_signals = CD_B_N_FIXED + m->dt.n_elements + m->dt.n_dof;
    if (name_layout(m) != 0) {
        snprintf(err, errlen, "out of memory");
        goto fail;
    }
    return 0;
fail:
    cd_machine_b_free(m);
    return -1;
}

/* EM speed at which its torque carries `torque` (the stable branch, bisection); the
 * breakdown speed when it cannot. */
static double em_speed_for(const cd_em_static *em, double torque)
{
    double lo = em->w_sync * 0.5, hi = em->w_sync;
    if (cd_em_static_torque(em, lo, NULL) <= torque) {
        /* half the synchronous speed is past breakdown for this load (the torque there is
         * below it): bracket from the breakdown slip R2' / sqrt(R1^2 + (X1 + X2')^2) instead,
         * where the stable branch starts */
        double s_b = em->r2 / sqrt(em->r1 * em->r1 + (em->x1 + em->x2) * (em->x1 + em->x2));
        lo = em->w_sync * (1.0 - fmin(s_b, 0.5));
    }
    for (int i = 0; i < 100; i++) { /* Me falls from near breakdown to 0 between lo and hi */
        double mid = 0.5 * (lo + hi);
        if (cd_em_static_torque(em, mid, NULL) > torque)
            lo = mid;
        else
            hi = mid;
    }
    return 0.5 * (lo + hi);
}

void cd_machine_b_initial_state(const cd_machine_b *m, double *y)
{
    /* running at the operating point of the initial head load (the EM alone carries it), every
     * shaft and mesh at its static twist: a run starts steady instead of from a direct-on-line
     * start under full load */
    int n = m->dt.n_dof;
    double load = cd_head_load_prescribed(&m->load, 0.0);
    double n_head = m->dt.ratio[m->head_dof], w0 = em_speed_for(&m->em, load / n_head), q_ext[CD_DRIVETRAIN_MAX_DOF];
    memset(y, 0, (size_t)m->n_states * sizeof(double));
    for (int k = 0; k < n; k++)
        y[n + k] = w0 / m->dt.ratio[k];
    memset(q_ext, 0, (size_t)n * sizeof(double));
    q_ext[m->em_dof] = load / n_head;
    q_ext[m->head_dof] = -load;
    cd_drivetrain_static_twists(&m->dt, q_ext, y);
    y[m->dt.input_dof] = 0.0;
    if (m->hybrid)
        cd_hydraulics_initial_state(&m->hyd, y + m->off_hyd);
    if (m->load.n_feed_states > 0)
        y[m->off_feed] = w0 / n_head;
}

int cd_machine_b_atol(const cd_machine_b *m, cd_params *p, double *atol, char *err, size_t errlen)
{
    /* twists: a 1e-9 rad twist of a 1e9-N m/rad spline is 1 N m; pressures ~1e7 Pa */
    double a_angle = 1e-4, a_twist = 1e-9, a_speed = 1e-5, a_pressure = 10.0;
    int n = m->dt.n_dof;
    if (cd_params_get_double(p, "solver", "atol_angle_rad", CD_PARAM_POSITIVE, &a_angle, err, errlen) < 0 ||
        cd_params_get_double(p, "solver", "atol_twist_rad", CD_PARAM_POSITIVE, &a_twist, err, errlen) < 0 ||
        cd_params_get_double(p, "solver", "atol_speed_rad_s", CD_PARAM_POSITIVE, &a_speed, err, errlen) < 0 ||
        cd_params_get_double(p, "solver", "atol_pressure_Pa", CD_PARAM_POSITIVE, &a_pressure, err, errlen) < 0)
        return -1;
    for (int k = 0; k < n; k++) {
        atol[k] = k == m->dt.input_dof ? a_angle : a_twist;
        atol[n + k] = a_speed;
    }
    if (m->hybrid) {
        double *a = atol + m->off_hyd;
        a[CD_HYD_XV] = 1e-9;  /* m: the spool moves ~0.01 mm */
        a[CD_HYD_VV] = 1e-6;
        a[CD_HYD_EP] = 1e-6;
        a[CD_HYD_PS] = a_pressure;
        a[CD_HYD_PL] = a_pressure;
        a[CD_HYD_EM] = 1e-6;
        a[CD_HYD_EI] = 1e-6;
    }
    if (m->load.n_feed_states > 0)
        atol[m->off_feed] = a_speed;
    return 0;
}

/* ---- one evaluation ---- */

typedef struct point_b {
    double w_em, me, dme_dw, w_hm, w_head, head_load;
    int engaged;
    cd_hyd_out hyd;
} point_b;

static double speed(const cd_machine_b *m, const double *y, int k) { return y[m->dt.n_dof + k]; }

static void head_load(const cd_machine_b *m, double t, const double *y, point_b *pt)
{
    cd_head_motion hm;
    hm.theta[0] = cd_drivetrain_angle(&m->dt, y, m->head_dof);
    hm.w[0] = pt->w_head;
    hm.w_feed[0] = m->load.n_feed_states > 0 ? y[m->off_feed] : pt->w_head;
    cd_head_load_torques(&m->load, t, &hm, &pt->head_load, &pt->engaged);
}

/* with_load = 0 skips the head load (the Jacobian does not need the pick sum) */
static void evaluate(const cd_machine_b *m, double t, const double *y, double *ydot, point_b *pt, int with_load)
{
    int n = m->dt.n_dof;
    double q_ext[CD_DRIVETRAIN_MAX_DOF];
    pt->w_em = speed(m, y, m->em_dof);
    pt->w_head = speed(m, y, m->head_dof);
    pt->me = cd_em_static_torque(&m->em, pt->w_em, &pt->dme_dw);
    pt->w_hm = m->hybrid ? speed(m, y, m->hm_dof) : 0.0;
    memset(&pt->hyd, 0, sizeof pt->hyd);
    if (m->hybrid) {
        if (ydot)
            cd_hydraulics_rhs(&m->hyd, y + m->off_hyd, pt->w_hm, pt->me, ydot + m->off_hyd, &pt->hyd);
        else
            cd_hydraulics_outputs(&m->hyd, y + m->off_hyd, pt->w_hm, &pt->hyd);
    }
    pt->head_load = 0.0;
    pt->engaged = 0;
    if (with_load)
        head_load(m, t, y, pt);
    if (!ydot)
        return;
    memset(q_ext, 0, (size_t)n * sizeof(double));
    q_ext[m->em_dof] += pt->me;
    if (m->hybrid)
        q_ext[m->hm_dof] += pt->hyd.hm_torque;
    q_ext[m->head_dof] -= pt->head_load;
    cd_drivetrain_rhs(&m->dt, y, q_ext, ydot);
    if (m->load.n_feed_states > 0)
        ydot[m->off_feed] = (pt->w_head - y[m->off_feed]) / m->load.feed_filter_s;
}

int cd_machine_b_rhs(double t, const double *y, double *ydot, void *self)
{
    const cd_machine_b *m = self;
    point_b pt;
    evaluate(m, t, y, ydot, &pt, 1);
    for (int i = 0; i < m->n_states; i++)
        if (!isfinite(ydot[i]))
            return -1;
    return 0;
}

#define JAC(r, c) jac[(size_t)(c) * (size_t)ld + (size_t)(r)]

int cd_machine_b_jac(double t, const double *y, const double *ydot, double *jac, int ld, void *self)
{
    const cd_machine_b *m = self;
    int n = m->dt.n_dof;
    point_b pt;
    (void)ydot; /* the difference quotients below need only the hydraulics' own derivatives */
    evaluate(m, t, y, NULL, &pt, 0);
    cd_drivetrain_jacobian(&m->dt, y, jac, ld);
    JAC(n + m->em_dof, n + m->em_dof) += pt.dme_dw / m->dt.inertia[m->em_dof];
    if (m->load.n_feed_states > 0) {
        JAC(m->off_feed, n + m->head_dof) += 1.0 / m->load.feed_filter_s;
        JAC(m->off_feed, m->off_feed) -= 1.0 / m->load.feed_filter_s;
    }
    if (m->hybrid) {
        /* the hydraulic columns by difference quotients (saturations and the valve's square
         * root) of the hydraulics alone: the oil states reach the rest of the machine only
         * through the HM's torque on its own DOF (a whole right-hand side per column cost a
         * third of machine B's Jacobian under the time-varying mesh stiffness); the HM speed's
         * stiff path into its chamber pressure analytically */
        const double *x = y + m->off_hyd;
        double xp[CD_HYDRAULICS_N_STATES], d0[CD_HYDRAULICS_N_STATES], dp[CD_HYDRAULICS_N_STATES];
        cd_hyd_out o0, op;
        cd_hydraulics_rhs(&m->hyd, x, pt.w_hm, pt.me, d0, &o0);
        memcpy(xp, x, sizeof xp);
        for (int j = 0; j < CD_HYDRAULICS_N_STATES; j++) {
            double h = 1e-7 * fmax(fabs(x[j]), j == CD_HYD_PS || j == CD_HYD_PL ? 1e4 : 1e-3);
            xp[j] = x[j] + h;
            cd_hydraulics_rhs(&m->hyd, xp, pt.w_hm, pt.me, dp, &op);
            for (int i = 0; i < CD_HYDRAULICS_N_STATES; i++)
                JAC(m->off_hyd + i, m->off_hyd + j) = (dp[i] - d0[i]) / h;
            JAC(n + m->hm_dof, m->off_hyd + j) = (op.hm_torque - o0.hm_torque) / h / m->dt.inertia[m->hm_dof];
            xp[j] = x[j];
        }
        JAC(m->off_hyd + CD_HYD_PL, n + m->hm_dof) -= pt.hyd.displacement * 4.0 * m->hyd.beta_m / m->hyd.v_m;
        /* the displacement control's response to the EM's speed, through its torque */
        {
            double h = 1e-6 * fmax(fabs(pt.me), 1.0);
            cd_hydraulics_rhs(&m->hyd, x, pt.w_hm, pt.me + h, dp, NULL);
            for (int i = CD_HYD_EM; i <= CD_HYD_EI; i++)
                JAC(m->off_hyd + i, n + m->em_dof) += (dp[i] - d0[i]) / h * pt.dme_dw;
        }
    }
    return 0;
}

#undef JAC

/* The power flows at an evaluated point; with spring not NULL the element states (m->delta,
 * m->rate) and the spring energy come with them. */
static void point_powers(cd_machine_b *m, const double *y, const point_b *pt, double *p, double *spring)
{
    p[CD_B_Q_EM_INPUT] = cd_em_static_input_power(&m->em, pt->w_em);
    p[CD_B_Q_EM] = pt->me * pt->w_em;
    p[CD_B_Q_HM] = pt->hyd.hm_torque * pt->w_hm;
    p[CD_B_Q_HEADS] = pt->head_load * pt->w_head;
    p[CD_B_Q_PUMP] = pt->hyd.pump_power;
    p[CD_B_Q_THROTTLING] = pt->hyd.throttling_power;
    p[CD_B_Q_LEAKAGE] = pt->hyd.leakage_power;
    if (!spring) { /* the integrals: no element states needed */
        p[CD_B_Q_DAMPING] = cd_drivetrain_damping_power(&m->dt, y);
        return;
    }
    cd_drivetrain_element_state(&m->dt, y, m->delta, m->rate);
    cd_drivetrain_energy_flows(&m->dt, y, m->delta, m->rate, spring, &p[CD_B_Q_DAMPING]);
}

int cd_machine_b_exact_powers(double t, const double *y, double *p, void *self)
{
    cd_machine_b *m = self;
    point_b pt;
    evaluate(m, t, y, NULL, &pt, 1);
    point_powers(m, y, &pt, p, NULL); /* the integrals need no spring energy */
    return 0;
}

/* ---- events ---- */

void cd_machine_b_begin_run(cd_machine_b *m, const double *y0)
{
    double theta = cd_drivetrain_angle(&m->dt, y0, m->head_dof);
    cd_head_load_begin_run(&m->load, &theta);
}

double cd_machine_b_next_event(const cd_machine_b *m, double t) { return cd_head_load_next_event(&m->load, t); }

double cd_machine_b_heads_turned(const cd_machine_b *m, const double *y)
{
    double theta = cd_drivetrain_angle(&m->dt, y, m->head_dof);
    return cd_head_load_turned(&m->load, &theta);
}

void cd_machine_b_start_cutting(cd_machine_b *m, const double *y)
{
    double theta = cd_drivetrain_angle(&m->dt, y, m->head_dof);
    cd_head_load_start_cutting(&m->load, &theta);
}

int cd_machine_b_event(cd_machine_b *m, double t, const double *y)
{
    double theta = cd_drivetrain_angle(&m->dt, y, m->head_dof);
    return cd_head_load_event(&m->load, t, &theta);
}

/* ---- signals ---- */

void cd_machine_b_signals(cd_machine_b *m, double t, const double *y, double *sig)
{
    point_b pt;
    double load, em_min = 0.01, q[CD_B_N_QUAD];
    evaluate(m, t, y, NULL, &pt, 1);
    point_powers(m, y, &pt, q, &sig[CD_B_SPRING_ENERGY]);
    sig[CD_B_EM_TORQUE] = pt.me;
    sig[CD_B_EM_SPEED] = pt.w_em;
    sig[CD_B_EM_POWER] = q[CD_B_Q_EM];
    sig[CD_B_EM_CURRENT] = cd_em_static_current(&m->em, pt.w_em);
    sig[CD_B_EM_INPUT_POWER] = q[CD_B_Q_EM_INPUT];
    sig[CD_B_HM_TORQUE] = pt.hyd.hm_torque;
    sig[CD_B_HM_SPEED] = pt.w_hm;
    sig[CD_B_HM_POWER] = q[CD_B_Q_HM];
    sig[CD_B_HM_PRESSURE] = m->hybrid ? y[m->off_hyd + CD_HYD_PL] : 0.0;
    sig[CD_B_PUMP_PRESSURE] = m->hybrid ? y[m->off_hyd + CD_HYD_PS] : 0.0;
    sig[CD_B_PUMP_FLOW] = pt.hyd.q_pump;
    sig[CD_B_HM_FLOW] = pt.hyd.hm_flow;
    sig[CD_B_PUMP_STROKE] = m->hybrid ? y[m->off_hyd + CD_HYD_EP] : 0.0;
    sig[CD_B_HM_DISPLACEMENT] = m->hybrid ? fmin(1.0, fmax(0.0, y[m->off_hyd + CD_HYD_EM])) : 0.0;
    /* the three working modes: HM at minimum (light), following the load (normal), at maximum */
    sig[CD_B_MODE] = sig[CD_B_HM_DISPLACEMENT] <= em_min ? 0.0 : sig[CD_B_HM_DISPLACEMENT] >= 1.0 - em_min ? 2.0 : 1.0;
    sig[CD_B_TOTAL_POWER] = q[CD_B_Q_EM] + q[CD_B_Q_HM];
    cd_drivetrain_element_load(&m->dt, y, m->coupler_element, NULL, &load);
    sig[CD_B_COUPLER_TORQUE] = load;
    sig[CD_B_HEAD_LOAD] = pt.head_load;
    sig[CD_B_HEAD_SPEED] = pt.w_head;
    sig[CD_B_HEAD_POWER] = q[CD_B_Q_HEADS];
    sig[CD_B_DAMPING_POWER] = q[CD_B_Q_DAMPING];
    sig[CD_B_KINETIC_ENERGY] = cd_drivetrain_kinetic_energy(&m->dt, y);
    sig[CD_B_ENGAGED_PICKS] = pt.engaged;
    sig[CD_B_COMPRESSION_ENERGY] = m->hybrid ? cd_hydraulics_compression_energy(&m->hyd, y + m->off_hyd) : 0.0;
    for (int e = 0; e < m->dt.n_elements; e++) /* m->delta, m->rate: from point_powers */
        sig[CD_B_N_FIXED + e] = cd_drivetrain_element_stiffness(&m->dt, y, e) * m->delta[e] + m->dt.elements[e].c * m->rate[e];
    for (int k = 0; k < m->dt.n_dof; k++)
        sig[CD_B_N_FIXED + m->dt.n_elements + k] = speed(m, y, k);
}

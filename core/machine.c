/* machine: dispatch between machine A and machine B (see machine.h). */
#include "machine.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cd_math.h"
#include "metrics.h"

static void map_a(cd_machine *m)
{
    cd_machine_a *a = &m->a;
    cd_metric_map mp = {CD_SIG_FREQUENCY, CD_SIG_MOTOR_TORQUE, CD_SIG_ROTOR_SPEED, CD_SIG_HEAD_SPEED, CD_SIG_HEAD_LOAD,
                        CD_SIG_IA, CD_SIG_IB, CD_SIG_IC, CD_SIG_ELECTRICAL_POWER, CD_SIG_MECHANICAL_POWER,
                        CD_SIG_KINETIC_ENERGY, CD_SIG_SPRING_ENERGY, CD_SIG_MAGNETIC_ENERGY, CD_SIG_FILTER_ENERGY,
                        {CD_SIG_HEAD_POWER, CD_SIG_DAMPING_POWER}, CD_POWER_ELECTRICAL};
    m->map = mp;
    m->n_states = a->n_states, m->n_signals = a->n_signals, m->n_quad = CD_N_EXACT_POWERS;
    m->state_name = a->state_name, m->state_unit = a->state_unit;
    m->signal_name = a->signal_name, m->signal_unit = a->signal_unit;
    m->t_cut = a->load.start_s;
    m->f_min_Hz = a->inv.f_min;
    m->w_startup = CD_TWO_PI * a->inv.f_ref / a->motor.pole_pairs;
    m->cut_rate_m3_s = a->load.slew_speed_m_s > 0.0 ? a->load.layer_height_m * a->load.web_m * a->load.slew_speed_m_s : NAN;
    m->min_ramp_rad = a->load.min_ramp_rad;
    /* a switching inverter's pulse-train voltage reaches the power integrands unsmoothed
     * wherever the run restarts at its edges (no filter, LC); behind the exact first-order
     * filter the terminal power is continuous */
    m->quad_jumps = a->restart_on_edge;
}

static void map_b(cd_machine *m)
{
    cd_machine_b *b = &m->b;
    cd_metric_map mp = {-1, CD_B_COUPLER_TORQUE, CD_B_EM_SPEED, CD_B_HEAD_SPEED, CD_B_HEAD_LOAD, -1, -1, -1,
                        CD_B_EM_INPUT_POWER, CD_B_EM_POWER, CD_B_KINETIC_ENERGY, CD_B_SPRING_ENERGY, -1, -1,
                        {-1, -1}, CD_B_Q_EM_INPUT};
    m->map = mp;
    m->n_states = b->n_states, m->n_signals = b->n_signals, m->n_quad = CD_B_N_QUAD;
    m->state_name = b->state_name, m->state_unit = b->state_unit;
    m->signal_name = b->signal_name, m->signal_unit = b->signal_unit;
    m->t_cut = b->pick_load ? b->load.start_s : INFINITY;
    m->f_min_Hz = b->em.f_hz;
    m->w_startup = b->em.w_sync;
    m->cut_rate_m3_s = b->pick_load && b->load.slew_speed_m_s > 0.0
                           ? b->load.layer_height_m * b->load.web_m * b->load.slew_speed_m_s
                           : NAN;
    m->min_ramp_rad = b->pick_load ? b->load.min_ramp_rad : INFINITY;
}

int cd_machine_build(cd_machine *m, cd_params *p, char *err, size_t errlen)
{
    static const char *const kinds[] = {"inverter", "hybrid", NULL};
    int kind = CD_MACHINE_A;
    memset(m, 0, sizeof *m);
    if (cd_params_get_choice(p, "machine", "kind", kinds, &kind, err, errlen) < 0)
        return -1;
    m->kind = (cd_machine_kind)kind;
    if (m->kind == CD_MACHINE_A) {
        if (cd_machine_a_build(&m->a, p, err, errlen) != 0)
            return -1;
        map_a(m);
    } else {
        if (cd_machine_b_build(&m->b, p, err, errlen) != 0)
            return -1;
        map_b(m);
    }
    return 0;
}

void cd_machine_free(cd_machine *m)
{
    if (!m)
        return;
    if (m->kind == CD_MACHINE_A)
        cd_machine_a_free(&m->a);
    else
        cd_machine_b_free(&m->b);
    memset(m, 0, sizeof *m);
}

void cd_machine_initial_state(const cd_machine *m, double *y)
{
    if (m->kind == CD_MACHINE_A)
        cd_machine_a_initial_state(&m->a, y);
    else
        cd_machine_b_initial_state(&m->b, y);
}

int cd_machine_atol(const cd_machine *m, cd_params *p, double *atol, char *err, size_t errlen)
{
    return m->kind == CD_MACHINE_A ? cd_machine_a_atol(&m->a, p, atol, err, errlen) : cd_machine_b_atol(&m->b, p, atol, err, errlen);
}

int cd_machine_rhs(double t, const double *y, double *ydot, void *self)
{
    cd_machine *m = self;
    return m->kind == CD_MACHINE_A ? cd_machine_a_rhs(t, y, ydot, &m->a) : cd_machine_b_rhs(t, y, ydot, &m->b);
}

int cd_machine_jac(double t, const double *y, const double *ydot, double *jac, int ld, void *self)
{
    cd_machine *m = self;
    return m->kind == CD_MACHINE_A ? cd_machine_a_jac(t, y, ydot, jac, ld, &m->a) : cd_machine_b_jac(t, y, ydot, jac, ld, &m->b);
}

int cd_machine_quad(double t, const double *y, double *q, void *self)
{
    cd_machine *m = self;
    return m->kind == CD_MACHINE_A ? cd_machine_a_exact_powers(t, y, q, &m->a) : cd_machine_b_exact_powers(t, y, q, &m->b);
}

int cd_machine_check_trip(cd_machine *m, double t, const double *sig, char *why, size_t whylen)
{
    return m->kind == CD_MACHINE_A ? cd_machine_a_check_trip(&m->a, t, sig, why, whylen) : 0;
}

void cd_machine_begin_run(cd_machine *m, const double *y0)
{
    if (m->kind == CD_MACHINE_A)
        cd_machine_a_begin_run(&m->a, y0);
    else
        cd_machine_b_begin_run(&m->b, y0);
}

double cd_machine_next_event(const cd_machine *m, double t)
{
    return m->kind == CD_MACHINE_A ? cd_machine_a_next_event(&m->a, t) : cd_machine_b_next_event(&m->b, t);
}

int cd_machine_event(cd_machine *m, double t, const double *y)
{
    return m->kind == CD_MACHINE_A ? cd_machine_a_event(&m->a, t, y) : cd_machine_b_event(&m->b, t, y);
}

void cd_machine_signals(cd_machine *m, double t, const double *y, double *sig)
{
    if (m->kind == CD_MACHINE_A)
        cd_machine_a_signals(&m->a, t, y, sig);
    else
        cd_machine_b_signals(&m->b, t, y, sig);
}

void cd_machine_start_cutting(cd_machine *m, const double *y)
{
    if (m->kind == CD_MACHINE_A) {
        cd_machine_a_start_cutting(&m->a, y);
        return;
    }
    m->b.theta_cut = cd_drivetrain_angle(&m->b.dt, y, m->b.head_dof);
    m->b.cutting = 1;
}

static void describe_a(const cd_machine_a *m, char *buf, size_t buflen)
{
    char mode[96], filter[96], limit[96];
    if (m->switching)
        snprintf(mode, sizeof mode, "svpwm inverter, %g-Hz carrier on %g V DC", m->inv.f_pwm, m->inv.u_dc);
    else
        snprintf(mode, sizeof mode, "averaged inverter");
    if (m->filter.kind == CD_FILTER_FIRST_ORDER)
        snprintf(filter, sizeof filter, "first-order filter %g ms", 1e3 * m->filter.tau_s);
    else if (m->filter.kind == CD_FILTER_LC)
        snprintf(filter, sizeof filter, "LC filter %g mH / %g uF", 1e3 * m->filter.l_H, 1e6 * m->filter.c_F);
    else
        snprintf(filter, sizeof filter, "no output filter");
    if (m->control.limit_on)
        snprintf(limit, sizeof limit, "current limit %g A", m->control.i_limit);
    else
        snprintf(limit, sizeof limit, "no current limit");
    snprintf(buf, buflen, "machine A: %s, %s, U/f %s, f_ref %g Hz, %s", mode, filter,
             m->control.pid_on ? "with PID speed loop" : "open loop", m->inv.f_ref, limit);
}

void cd_machine_describe(const cd_machine *m, char *buf, size_t buflen)
{
    const cd_machine_b *b = &m->b;
    int tvms = 0;
    if (m->kind == CD_MACHINE_A) {
        describe_a(&m->a, buf, buflen);
        return;
    }
    for (int e = 0; e < b->dt.n_elements; e++)
        tvms |= b->dt.elements[e].tvms.on;
    snprintf(buf, buflen, "machine B: %s drive, %s mesh stiffness, coupler 1 k %g N m/rad c %g N m s/rad, %s",
             b->hybrid ? "hybrid (EM + HM)" : "traditional (EM only)", tvms ? "time-varying" : "mean",
             b->dt.elements[b->coupler_element].k, b->dt.elements[b->coupler_element].c,
             b->pick_load ? "pick-by-pick load" : "prescribed load profile");
}

static void add_extra(cd_summary *s, const char *key, double v)
{
    if (s->n_extra >= CD_SUMMARY_MAX_EXTRA)
        return;
    snprintf(s->extra[s->n_extra].key, sizeof s->extra[0].key, "%s", key);
    s->extra[s->n_extra].value = v;
    s->n_extra++;
}

static const char *const b_keys[] = {"mean_em_torque_Nm", "peak_em_torque_Nm", "min_em_speed_rad_s", "mean_em_power_W",
                                     "mean_hm_power_W", "peak_hm_power_W", "peak_total_power_W", "mean_head_load_Nm",
                                     "energy_hm_J", "peak_hm_speed_rad_s", NULL};

int cd_machine_has_extra_key(const cd_machine *m, const char *key)
{
    char name[64];
    if (m->kind == CD_MACHINE_A)
        return strcmp(key, "frequency_shortfall_Hz") == 0;
    for (int i = 0; b_keys[i]; i++)
        if (strcmp(b_keys[i], key) == 0)
            return 1;
    for (int e = 0; e < m->b.dt.n_elements; e++) {
        const char *g = m->b.dt.elements[e].group;
        if (!g[0])
            continue;
        snprintf(name, sizeof name, "peak_mesh_force_%.31s_N", g);
        if (strcmp(name, key) == 0)
            return 1;
        snprintf(name, sizeof name, "amplitude_mesh_force_%.31s_N", g);
        if (strcmp(name, key) == 0)
            return 1;
    }
    return 0;
}

/* Machine B's figures (issue list of MODELS.md B): from the per-signal statistics. */
static void extra_b(const cd_machine *m, const double *q, cd_summary *s)
{
    const cd_machine_b *b = &m->b;
    const double *mean = s->signal_mean, *mn = s->signal_min, *mx = s->signal_max;
    char groups[16][CD_NAME_LEN];
    int n_groups = 0;
    if (!mean || !mn || !mx)
        return;
    {
        const double v[] = {mean[CD_B_EM_TORQUE], mx[CD_B_EM_TORQUE], mn[CD_B_EM_SPEED], mean[CD_B_EM_POWER],
                            mean[CD_B_HM_POWER], mx[CD_B_HM_POWER], mx[CD_B_TOTAL_POWER], mean[CD_B_HEAD_LOAD],
                            q[CD_B_Q_HM], mx[CD_B_HM_SPEED]};
        for (int i = 0; b_keys[i]; i++) /* in b_keys' order */
            add_extra(s, b_keys[i], v[i]);
    }
    for (int e = 0; e < b->dt.n_elements; e++) {
        const char *g = b->dt.elements[e].group;
        int known = 0;
        for (int i = 0; i < n_groups; i++)
            known |= strcmp(groups[i], g) == 0;
        if (g[0] && !known && n_groups < 16)
            snprintf(groups[n_groups++], CD_NAME_LEN, "%s", g);
    }
    for (int i = 0; i < n_groups; i++) {
        double peak = -INFINITY, amp = -INFINITY;
        char key[64];
        for (int e = 0; e < b->dt.n_elements; e++) {
            int sg = CD_B_N_FIXED + e;
            if (strcmp(b->dt.elements[e].group, groups[i]) != 0)
                continue;
            peak = fmax(peak, fmax(fabs(mx[sg]), fabs(mn[sg])));
            amp = fmax(amp, mx[sg] - mn[sg]);
        }
        snprintf(key, sizeof key, "peak_mesh_force_%.31s_N", groups[i]);
        add_extra(s, key, peak);
        snprintf(key, sizeof key, "amplitude_mesh_force_%.31s_N", groups[i]);
        add_extra(s, key, amp);
    }
}

void cd_machine_finish_summary(const cd_machine *m, const struct cd_metrics *mt, cd_summary *s)
{
    const double *q = mt->quad, *smooth = mt->smooth;
    s->n_extra = 0;
    if (m->kind == CD_MACHINE_A) {
        const cd_machine_a *a = &m->a;
        int dc_link = a->switching && a->filter.kind != CD_FILTER_FIRST_ORDER;
        /* how far the current limit held the frequency below the set value, on average: the
         * "no stall" figure of the speed optimisation (0 when the limit never acted) */
        add_extra(s, "frequency_shortfall_Hz", a->inv.f_ref - s->mean_inverter_frequency_Hz);
        s->energy_electrical_J = q[CD_POWER_ELECTRICAL];
        s->energy_inverter_J = q[CD_POWER_INVERTER];
        s->energy_dc_link_J = dc_link ? q[CD_POWER_DC_LINK] : NAN;
        s->energy_copper_J = q[CD_POWER_COPPER];
        s->energy_core_J = q[CD_POWER_CORE];
        s->energy_friction_J = q[CD_POWER_FRICTION];
        s->energy_filter_J = q[CD_POWER_FILTER];
        s->energy_airgap_J = q[CD_POWER_AIRGAP];
        s->energy_heads_J = smooth[0];
        s->energy_damping_J = smooth[1];
        s->mean_dc_link_power_W = dc_link ? cd_metrics_window_mean(mt, CD_POWER_DC_LINK) : NAN;
        s->mean_inverter_power_W = cd_metrics_window_mean(mt, CD_POWER_INVERTER);
        s->mean_copper_losses_W = cd_metrics_window_mean(mt, CD_POWER_COPPER);
        s->mean_core_losses_W = cd_metrics_window_mean(mt, CD_POWER_CORE);
        s->mean_friction_losses_W = cd_metrics_window_mean(mt, CD_POWER_FRICTION);
        return;
    }
    s->energy_dc_link_J = s->energy_core_J = s->energy_friction_J = s->energy_filter_J = NAN;
    s->mean_dc_link_power_W = s->mean_inverter_power_W = NAN;
    s->mean_copper_losses_W = s->mean_core_losses_W = s->mean_friction_losses_W = NAN;
    /* machine B: the EM's input, its losses, its shaft work (in the air-gap slot), the heads */
    s->energy_electrical_J = q[CD_B_Q_EM_INPUT];
    s->energy_inverter_J = NAN;
    s->energy_copper_J = q[CD_B_Q_EM_INPUT] - q[CD_B_Q_EM];
    s->energy_airgap_J = q[CD_B_Q_EM];
    s->energy_heads_J = q[CD_B_Q_HEADS];
    s->energy_damping_J = q[CD_B_Q_DAMPING];
    s->delta_magnetic_J = NAN;
    extra_b(m, q, s);
}

/* machine_a_ops: machine A (the R-130's inverter-fed drive, machine_a.h) as a cd_machine_ops
 * table: its view for the run loop, its description, its summary figures. */
#include "machine.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cd_math.h"
#include "machine_a.h"
#include "metrics.h"

static int build(void *impl, cd_params *p, char *err, size_t errlen) { return cd_machine_a_build(impl, p, err, errlen); }
static void release(void *impl) { cd_machine_a_free(impl); }
static void initial_state(const void *impl, double *y) { cd_machine_a_initial_state(impl, y); }
static int atol_of(const void *impl, cd_params *p, double *atol, char *err, size_t errlen)
{
    return cd_machine_a_atol(impl, p, atol, err, errlen);
}
static void begin_run(void *impl, const double *y0) { cd_machine_a_begin_run(impl, y0); }
static double next_event(const void *impl, double t) { return cd_machine_a_next_event(impl, t); }
static int event(void *impl, double t, const double *y) { return cd_machine_a_event(impl, t, y); }
static void signals(void *impl, double t, const double *y, double *sig) { cd_machine_a_signals(impl, t, y, sig); }
static int check_trip(void *impl, double t, const double *sig, char *why, size_t whylen)
{
    return cd_machine_a_check_trip(impl, t, sig, why, whylen);
}
static void start_cutting(void *impl, const double *y) { cd_machine_a_start_cutting(impl, y); }
static double heads_turned(const void *impl, const double *y) { return cd_machine_a_heads_turned(impl, y); }

static int n_inputs(const void *impl) { return cd_machine_a_n_inputs(impl); }
static const cd_input_def *input(const void *impl, int i) { return cd_machine_a_input(impl, i); }
static double get_input(const void *impl, int i) { return cd_machine_a_get_input(impl, i); }
static int set_input(void *impl, int i, double value, double t) { return cd_machine_a_set_input(impl, i, value, t); }

static void publish(void *impl, cd_machine *m)
{
    cd_machine_a *a = impl;
    cd_metric_map mp = {CD_SIG_FREQUENCY, CD_SIG_MOTOR_TORQUE, CD_SIG_ROTOR_SPEED, CD_SIG_HEAD_SPEED, CD_SIG_HEAD_LOAD,
                        CD_SIG_IA, CD_SIG_IB, CD_SIG_IC, CD_SIG_ELECTRICAL_POWER, CD_SIG_MECHANICAL_POWER,
                        CD_SIG_KINETIC_ENERGY, CD_SIG_SPRING_ENERGY, CD_SIG_MAGNETIC_ENERGY, CD_SIG_FILTER_ENERGY,
                        {CD_SIG_HEAD_POWER, CD_SIG_DAMPING_POWER}, CD_POWER_ELECTRICAL};
    m->map = mp;
    m->n_states = a->n_states, m->n_signals = a->n_signals, m->n_quad = CD_N_EXACT_POWERS;
    m->state_name = a->state_name, m->state_unit = a->state_unit;
    m->signal_name = a->signal_name, m->signal_unit = a->signal_unit;
    m->t_cut = a->load.cut_start_s;
    m->f_min_Hz = a->inv.f_min;
    m->w_startup = CD_TWO_PI * a->inv.f_ref / a->motor.circuit.pole_pairs;
    m->cut_rate_m3_s = a->load.cut_rate_m3_s;
    m->min_ramp_rad = a->load.min_ramp_rad;
    m->rock_seed = a->load.rock_seed;
    /* a switching inverter's pulse-train voltage reaches the power integrands unsmoothed
     * wherever the run restarts at its edges (no filter, LC); behind the exact first-order
     * filter the terminal power is continuous */
    m->quad_jumps = a->restart_on_edge;
    m->drivetrain = &a->dt;
    m->n_heads = a->load.n_heads;
    for (int h = 0; h < a->load.n_heads; h++)
        m->head_dof[h] = a->head_dof[h], m->pick_passes[h] = a->load.pick_passes[h];
}

static void describe(const void *impl, char *buf, size_t buflen)
{
    const cd_machine_a *m = impl;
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

static int has_extra_key(const void *impl, const char *key)
{
    (void)impl;
    return strcmp(key, "frequency_shortfall_Hz") == 0;
}

static void finish_summary(const void *impl, const struct cd_metrics *mt, cd_summary *s)
{
    const cd_machine_a *a = impl;
    const double *q = mt->quad, *smooth = mt->smooth;
    int dc_link = a->switching && a->filter.kind != CD_FILTER_FIRST_ORDER;
    /* how far the current limit held the frequency below the set value, on average (0 when
     * the limit never acted) */
    cd_summary_add_extra(s, "frequency_shortfall_Hz", a->inv.f_ref - s->mean_inverter_frequency_Hz);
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
}

const cd_machine_ops cd_machine_a_ops = {
    .kind = "inverter",
    .size = sizeof(cd_machine_a),
    .build = build,
    .publish = publish,
    .free = release,
    .initial_state = initial_state,
    .atol = atol_of,
    .rhs = cd_machine_a_rhs,
    .jac = cd_machine_a_jac,
    .quad = cd_machine_a_exact_powers,
    .begin_run = begin_run,
    .next_event = next_event,
    .event = event,
    .signals = signals,
    .check_trip = check_trip,
    .start_cutting = start_cutting,
    .heads_turned = heads_turned,
    .describe = describe,
    .has_extra_key = has_extra_key,
    .finish_summary = finish_summary,
    .n_inputs = n_inputs,
    .input = input,
    .get_input = get_input,
    .set_input = set_input,
};

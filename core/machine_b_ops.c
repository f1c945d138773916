/* machine_b_ops: machine B (the electro-hydraulic hybrid drive, machine_b.h) as a
 * cd_machine_ops table: its view for the run loop, its description, its summary figures
 * (MODELS.md B: EM and HM figures, the peak and amplitude of each mesh group's force). */
#include "machine.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "machine_b.h"
#include "metrics.h"

#define MAX_GROUPS 16

/* Machine B's own figures: each a statistic of one signal over the metrics window, or the HM's
 * exactly integrated energy. (The head load's mean is the common mean_head_load_torque_Nm.) */
typedef enum { B_MEAN, B_MAX, B_MIN, B_ENERGY } b_stat;
static const struct {
    const char *key;
    int signal; /* the signal of a statistic, the quadrature of an energy */
    b_stat stat;
} b_figures[] = {
    {"mean_em_torque_Nm", CD_B_EM_TORQUE, B_MEAN},  {"peak_em_torque_Nm", CD_B_EM_TORQUE, B_MAX},
    {"min_em_speed_rad_s", CD_B_EM_SPEED, B_MIN},   {"mean_em_power_W", CD_B_EM_POWER, B_MEAN},
    {"mean_hm_power_W", CD_B_HM_POWER, B_MEAN},     {"peak_hm_power_W", CD_B_HM_POWER, B_MAX},
    {"peak_total_power_W", CD_B_TOTAL_POWER, B_MAX}, {"energy_hm_J", CD_B_Q_HM, B_ENERGY},
    {"peak_hm_speed_rad_s", CD_B_HM_SPEED, B_MAX},
    /* the hydraulic balance: pump work = HM work + throttling + leakage + compression energy gained */
    {"energy_pump_J", CD_B_Q_PUMP, B_ENERGY}, {"energy_throttling_J", CD_B_Q_THROTTLING, B_ENERGY},
    {"energy_leakage_J", CD_B_Q_LEAKAGE, B_ENERGY},
};
#define N_B_KEYS (sizeof b_figures / sizeof b_figures[0])

/* The distinct mesh groups of the drivetrain (a planetary stage's sun-planet meshes, ...), in
 * element order, into groups (at most max); returns how many there are, even beyond max. */
static int mesh_groups(const cd_machine_b *b, char (*groups)[CD_NAME_LEN], int max)
{
    int n = 0;
    for (int e = 0; e < b->dt.n_elements; e++) {
        const char *g = b->dt.elements[e].group;
        int known = 0;
        for (int i = 0; i < n && i < max; i++)
            known |= strcmp(groups[i], g) == 0;
        if (!g[0] || known)
            continue;
        if (n < max)
            snprintf(groups[n], CD_NAME_LEN, "%s", g);
        n++;
    }
    return n;
}

static int build(void *impl, cd_params *p, char *err, size_t errlen)
{
    char groups[MAX_GROUPS][CD_NAME_LEN];
    int n;
    if (cd_machine_b_build(impl, p, err, errlen) != 0)
        return -1;
    /* every figure is reported or the case is refused: none is dropped silently */
    n = mesh_groups(impl, groups, MAX_GROUPS);
    if (n > MAX_GROUPS || N_B_KEYS + 2 * (size_t)n > CD_SUMMARY_MACHINE_EXTRA) {
        snprintf(err, errlen, "machine B: %d mesh groups give %zu summary figures, more than the %d a summary holds "
                 "(at most %d groups)", n, N_B_KEYS + 2 * (size_t)n, CD_SUMMARY_MACHINE_EXTRA,
                 (int)((CD_SUMMARY_MACHINE_EXTRA - N_B_KEYS) / 2) < MAX_GROUPS ? (int)((CD_SUMMARY_MACHINE_EXTRA - N_B_KEYS) / 2) : MAX_GROUPS);
        cd_machine_b_free(impl);
        return -1;
    }
    return 0;
}
static void release(void *impl) { cd_machine_b_free(impl); }
static void initial_state(const void *impl, double *y) { cd_machine_b_initial_state(impl, y); }
static int atol_of(const void *impl, cd_params *p, double *atol, char *err, size_t errlen)
{
    return cd_machine_b_atol(impl, p, atol, err, errlen);
}
static void begin_run(void *impl, const double *y0) { cd_machine_b_begin_run(impl, y0); }
static double next_event(const void *impl, double t) { return cd_machine_b_next_event(impl, t); }
static int event(void *impl, double t, const double *y) { return cd_machine_b_event(impl, t, y); }
static void signals(void *impl, double t, const double *y, double *sig) { cd_machine_b_signals(impl, t, y, sig); }
static void start_cutting(void *impl, const double *y) { cd_machine_b_start_cutting(impl, y); }
static double heads_turned(const void *impl, const double *y) { return cd_machine_b_heads_turned(impl, y); }

/* The co-simulation inputs: the HM's command (its displacement control's EM torque threshold)
 * on the hybrid drive, then the head load's (head_load.h). */
static const cd_input_def hm_command = {
    "displacement control.torque_threshold", "1",
    "EM torque, as a fraction of its rating, that the HM's displacement control holds (the EM/HM split)", 0.3, 2.0};

static int n_inputs(const void *impl)
{
    const cd_machine_b *b = impl;
    return b->hybrid + cd_head_load_n_inputs(&b->load);
}

static const cd_input_def *input(const void *impl, int i)
{
    const cd_machine_b *b = impl;
    return i < b->hybrid ? &hm_command : cd_head_load_input(&b->load, i - b->hybrid);
}

static double get_input(const void *impl, int i)
{
    const cd_machine_b *b = impl;
    return i < b->hybrid ? b->hyd.threshold : cd_head_load_get_input(&b->load, i - b->hybrid);
}

static int set_input(void *impl, int i, double value, double t)
{
    cd_machine_b *b = impl;
    (void)t;
    if (i >= b->hybrid)
        return cd_head_load_set_input(&b->load, i - b->hybrid, value);
    b->hyd.threshold = value; /* the control law reads it at every evaluation */
    return CD_EVENT_RESTART;
}

static void publish(void *impl, cd_machine *m)
{
    cd_machine_b *b = impl;
    cd_metric_map mp = {-1, CD_B_COUPLER_TORQUE, CD_B_EM_SPEED, CD_B_HEAD_SPEED, CD_B_HEAD_LOAD, -1, -1, -1,
                        CD_B_EM_INPUT_POWER, CD_B_EM_POWER, CD_B_KINETIC_ENERGY, CD_B_SPRING_ENERGY, -1, -1,
                        {-1, -1}, CD_B_Q_EM_INPUT};
    m->map = mp;
    m->n_states = b->n_states, m->n_signals = b->n_signals, m->n_quad = CD_B_N_QUAD;
    m->state_name = b->state_name, m->state_unit = b->state_unit;
    m->signal_name = b->signal_name, m->signal_unit = b->signal_unit;
    m->t_cut = b->load.cut_start_s;
    m->f_min_Hz = b->em.f_hz;
    m->w_startup = b->em.w_sync;
    m->cut_rate_m3_s = b->load.cut_rate_m3_s;
    m->rock_seed = b->load.rock_seed;
    m->min_ramp_rad = b->load.min_ramp_rad;
    m->quad_jumps = 0;
    m->drivetrain = &b->dt;
    m->n_heads = 1;
    m->head_dof[0] = b->head_dof, m->pick_passes[0] = b->load.pick_passes[0];
}

static void describe(const void *impl, char *buf, size_t buflen)
{
    const cd_machine_b *b = impl;
    char load[128];
    int tvms = 0;
    for (int e = 0; e < b->dt.n_elements; e++)
        tvms |= b->dt.elements[e].tvms.on;
    cd_head_load_describe(&b->load, load, sizeof load);
    snprintf(buf, buflen, "machine B: %s drive, %s mesh stiffness, coupler 1 k %g N m/rad c %g N m s/rad, %s",
             b->hybrid ? "hybrid (EM + HM)" : "traditional (EM only)", tvms ? "time-varying" : "mean",
             b->dt.elements[b->coupler_element].k, b->dt.elements[b->coupler_element].c,
             load);
}

static int has_extra_key(const void *impl, const char *key)
{
    const cd_machine_b *b = impl;
    char name[64];
    for (size_t i = 0; i < N_B_KEYS; i++)
        if (strcmp(b_figures[i].key, key) == 0)
            return 1;
    for (int e = 0; e < b->dt.n_elements; e++) {
        const char *g = b->dt.elements[e].group;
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

/* Machine B's figures, from the per-signal statistics. */
static void extra_figures(const cd_machine_b *b, const double *q, cd_summary *s)
{
    const double *mean = s->signal_mean, *mn = s->signal_min, *mx = s->signal_max;
    char groups[MAX_GROUPS][CD_NAME_LEN];
    int n_groups = mesh_groups(b, groups, MAX_GROUPS); /* within the bounds: checked at build */
    if (!mean || !mn || !mx)
        return;
    for (size_t i = 0; i < N_B_KEYS; i++) {
        int k = b_figures[i].signal;
        b_stat st = b_figures[i].stat;
        cd_summary_add_extra(s, b_figures[i].key,
                             st == B_MEAN ? mean[k] : st == B_MAX ? mx[k] : st == B_MIN ? mn[k] : q[k]);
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
        cd_summary_add_extra(s, key, peak);
        snprintf(key, sizeof key, "amplitude_mesh_force_%.31s_N", groups[i]);
        cd_summary_add_extra(s, key, amp);
    }
}

static void finish_summary(const void *impl, const struct cd_metrics *mt, cd_summary *s)
{
    const double *q = mt->quad;
    s->energy_dc_link_J = s->energy_core_J = s->energy_friction_J = s->energy_filter_J = NAN;
    s->mean_dc_link_power_W = s->mean_inverter_power_W = NAN;
    s->mean_copper_losses_W = s->mean_core_losses_W = s->mean_friction_losses_W = NAN;
    /* the EM's input, its losses, its shaft work (in the air-gap slot), the heads */
    s->energy_electrical_J = q[CD_B_Q_EM_INPUT];
    s->energy_inverter_J = NAN;
    s->energy_copper_J = q[CD_B_Q_EM_INPUT] - q[CD_B_Q_EM];
    s->energy_airgap_J = q[CD_B_Q_EM];
    s->energy_heads_J = q[CD_B_Q_HEADS];
    s->energy_damping_J = q[CD_B_Q_DAMPING];
    s->delta_magnetic_J = NAN;
    extra_figures(impl, q, s);
}

const cd_machine_ops cd_machine_b_ops = {
    .kind = "hybrid",
    .size = sizeof(cd_machine_b),
    .build = build,
    .publish = publish,
    .free = release,
    .initial_state = initial_state,
    .atol = atol_of,
    .rhs = cd_machine_b_rhs,
    .jac = cd_machine_b_jac,
    .quad = cd_machine_b_exact_powers,
    .begin_run = begin_run,
    .next_event = next_event,
    .event = event,
    .signals = signals,
    .check_trip = NULL, /* the EM runs on the mains, no inverter to trip */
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

/* metrics: run figures of MODELS.md A5 (see metrics.h). */
#include "metrics.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "machine_a.h"

static const int energy_signal[3] = {CD_SIG_KINETIC_ENERGY, CD_SIG_SPRING_ENERGY, CD_SIG_MAGNETIC_ENERGY};

int cd_metrics_init(cd_metrics *m, int n_sig, double dt, double window_from, double t_cut,
                    double startup_speed, double f_min, cd_probe *probes, int n_probes)
{
    memset(m, 0, sizeof *m);
    m->n_sig = n_sig;
    m->dt = dt;
    m->window_from = window_from;
    m->t_cut = t_cut;
    m->startup_speed = startup_speed;
    m->startup_time = NAN;
    m->ring_len = (long)ceil(1.0 / (f_min * dt)) + 2;
    m->sum = calloc((size_t)n_sig, sizeof(double));
    m->min = malloc((size_t)n_sig * sizeof(double));
    m->max = malloc((size_t)n_sig * sizeof(double));
    m->ring = calloc((size_t)m->ring_len, sizeof(double));
    m->probes = probes;
    m->n_probes = n_probes;
    m->probe_acc = calloc((size_t)(2 * (n_probes > 0 ? n_probes : 1)), sizeof(double));
    if (!m->sum || !m->min || !m->max || !m->ring || !m->probe_acc) {
        cd_metrics_free(m);
        return -1;
    }
    for (int i = 0; i < n_sig; i++) {
        m->min[i] = INFINITY;
        m->max[i] = -INFINITY;
    }
    for (int i = 0; i < n_probes; i++)
        probes[i].value = NAN;
    return 0;
}

void cd_metrics_free(cd_metrics *m)
{
    if (!m)
        return;
    free(m->sum);
    free(m->min);
    free(m->max);
    free(m->ring);
    free(m->probe_acc);
    memset(m, 0, sizeof *m);
}

/* RMS phase current over the last electrical period ending at this sample. */
static double rms_current(cd_metrics *m, const double *sig)
{
    double msq = (sig[CD_SIG_IA] * sig[CD_SIG_IA] + sig[CD_SIG_IB] * sig[CD_SIG_IB] +
                  sig[CD_SIG_IC] * sig[CD_SIG_IC]) / 3.0;
    long n = lround(1.0 / (sig[CD_SIG_FREQUENCY] * m->dt)), have;
    double old;
    m->cum += msq;
    m->ring[m->k % m->ring_len] = m->cum;
    m->k++;
    if (n < 1)
        n = 1;
    if (n > m->ring_len - 1)
        n = m->ring_len - 1;
    have = m->k < n ? m->k : n;
    old = m->k > have ? m->ring[(m->k - 1 - have) % m->ring_len] : 0.0;
    return sqrt(fmax(0.0, (m->cum - old) / (double)have));
}

static void add_probe(cd_metrics *m, int i, double t, const double *sig, double rms)
{
    cd_probe *p = &m->probes[i];
    double v;
    if (t < p->t0 - 1e-12 || t > p->t1 + 1e-12)
        return;
    v = p->signal < 0 ? rms : sig[p->signal];
    switch (p->stat) {
    case CD_STAT_MEAN:
        m->probe_acc[2 * i] += v;
        m->probe_acc[2 * i + 1] += 1.0;
        p->value = m->probe_acc[2 * i] / m->probe_acc[2 * i + 1];
        break;
    case CD_STAT_MAX:
        p->value = isnan(p->value) || v > p->value ? v : p->value;
        break;
    case CD_STAT_MIN:
        p->value = isnan(p->value) || v < p->value ? v : p->value;
        break;
    case CD_STAT_ABSMAX:
        p->value = isnan(p->value) || fabs(v) > p->value ? fabs(v) : p->value;
        break;
    case CD_STAT_AMPLITUDE:
        /* keep min in the accumulator pair, max in value's companion */
        if (m->probe_acc[2 * i + 1] == 0.0) {
            m->probe_acc[2 * i] = v;     /* min */
            m->probe_acc[2 * i + 1] = v; /* max */
        }
        m->probe_acc[2 * i] = fmin(m->probe_acc[2 * i], v);
        m->probe_acc[2 * i + 1] = fmax(m->probe_acc[2 * i + 1], v);
        p->value = m->probe_acc[2 * i + 1] - m->probe_acc[2 * i];
        break;
    }
}

void cd_metrics_add(cd_metrics *m, double t, const double *sig, const double *energy)
{
    double rms = rms_current(m, sig);
    double phase = fmax(fabs(sig[CD_SIG_IA]), fmax(fabs(sig[CD_SIG_IB]), fabs(sig[CD_SIG_IC])));
    static const int smooth_power[CD_N_POWERS] = {[CD_POWER_HEADS] = CD_SIG_HEAD_POWER,
                                                  [CD_POWER_DAMPING] = CD_SIG_DAMPING_POWER};
    memcpy(m->energy, energy, CD_N_EXACT_POWERS * sizeof(double));
    for (int e = CD_N_EXACT_POWERS; e < CD_N_POWERS; e++) { /* trapezoidal on the output grid */
        double p = sig[smooth_power[e]];
        if (m->n_samples > 0)
            m->energy[e] += 0.5 * (m->prev[e] + p) * m->dt;
        m->prev[e] = p;
    }
    for (int e = 0; e < 3; e++) {
        if (m->n_samples == 0)
            m->first_energy[e] = sig[energy_signal[e]];
        m->last_energy[e] = sig[energy_signal[e]];
    }
    m->n_samples++;
    if (t < m->t_cut) {
        m->startup_peak_torque = fmax(m->startup_peak_torque, fabs(sig[CD_SIG_MOTOR_TORQUE]));
        m->startup_peak_phase = fmax(m->startup_peak_phase, phase);
        if (isnan(m->startup_time) && sig[CD_SIG_ROTOR_SPEED] >= m->startup_speed)
            m->startup_time = t;
    }
    for (int i = 0; i < m->n_probes; i++)
        add_probe(m, i, t, sig, rms);
    if (t < m->window_from - 1e-12)
        return;
    if (m->n_window == 0) {
        m->t_window_first = t;
        m->window_electrical_J = energy[CD_POWER_ELECTRICAL];
    }
    m->t_window_last = t;
    m->n_window++;
    for (int i = 0; i < m->n_sig; i++) {
        m->sum[i] += sig[i];
        if (sig[i] < m->min[i])
            m->min[i] = sig[i];
        if (sig[i] > m->max[i])
            m->max[i] = sig[i];
    }
    m->rms_sum += rms;
    m->rms_count++;
    if (rms > m->rms_max)
        m->rms_max = rms;
    if (phase > m->peak_phase)
        m->peak_phase = phase;
}

void cd_metrics_finish(const cd_metrics *m, cd_summary *s)
{
    double n = (double)m->n_window;
#define MEAN(sig) (m->n_window ? m->sum[sig] / n : NAN)
#define MAXV(sig) (m->n_window ? m->max[sig] : NAN)
#define MINV(sig) (m->n_window ? m->min[sig] : NAN)
    s->mean_motor_torque_Nm = MEAN(CD_SIG_MOTOR_TORQUE);
    s->peak_motor_torque_Nm = MAXV(CD_SIG_MOTOR_TORQUE);
    s->min_motor_torque_Nm = MINV(CD_SIG_MOTOR_TORQUE);
    s->amplitude_motor_torque_Nm = MAXV(CD_SIG_MOTOR_TORQUE) - MINV(CD_SIG_MOTOR_TORQUE);
    s->mean_rotor_speed_rad_s = MEAN(CD_SIG_ROTOR_SPEED);
    s->amplitude_rotor_speed_rad_s = MAXV(CD_SIG_ROTOR_SPEED) - MINV(CD_SIG_ROTOR_SPEED);
    s->mean_head_speed_rad_s = MEAN(CD_SIG_HEAD_SPEED);
    s->mean_rms_current_A = m->rms_count ? m->rms_sum / (double)m->rms_count : NAN;
    s->peak_rms_current_A = m->rms_count ? m->rms_max : NAN;
    s->peak_phase_current_A = m->n_window ? m->peak_phase : NAN;
    /* from the exact energy integral: in the switching mode the sampled power is a pulse train */
    s->mean_electrical_power_W = m->n_window > 1 ? (m->energy[CD_POWER_ELECTRICAL] - m->window_electrical_J) /
                                                       (m->t_window_last - m->t_window_first)
                                                 : MEAN(CD_SIG_ELECTRICAL_POWER);
    s->peak_electrical_power_W = MAXV(CD_SIG_ELECTRICAL_POWER);
    s->mean_mechanical_power_W = MEAN(CD_SIG_MECHANICAL_POWER);
    s->peak_mechanical_power_W = MAXV(CD_SIG_MECHANICAL_POWER);
    s->mean_head_load_torque_Nm = MEAN(CD_SIG_HEAD_LOAD);
    s->mean_inverter_frequency_Hz = MEAN(CD_SIG_FREQUENCY);
#undef MEAN
#undef MAXV
#undef MINV
    s->efficiency = s->mean_electrical_power_W > 0.0 ? s->mean_mechanical_power_W / s->mean_electrical_power_W : NAN;
    s->startup_time_s = m->startup_time;
    s->startup_peak_motor_torque_Nm = m->t_cut > 0.0 ? m->startup_peak_torque : NAN;
    s->startup_peak_phase_current_A = m->t_cut > 0.0 ? m->startup_peak_phase : NAN;
    s->energy_electrical_J = m->energy[CD_POWER_ELECTRICAL];
    s->energy_inverter_J = m->energy[CD_POWER_INVERTER];
    s->energy_copper_J = m->energy[CD_POWER_COPPER];
    s->energy_airgap_J = m->energy[CD_POWER_AIRGAP];
    s->energy_heads_J = m->energy[CD_POWER_HEADS];
    s->energy_damping_J = m->energy[CD_POWER_DAMPING];
    s->delta_kinetic_J = m->last_energy[0] - m->first_energy[0];
    s->delta_spring_J = m->last_energy[1] - m->first_energy[1];
    s->delta_magnetic_J = m->last_energy[2] - m->first_energy[2];
    s->signal_mean = m->sum; /* finished into means by the caller (case.c) */
    s->signal_min = m->min;
    s->signal_max = m->max;
    s->samples = m->n_samples;
}

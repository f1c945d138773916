/* metrics: run figures of MODELS.md A5 (see metrics.h). */
#include "metrics.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>


/* a signal of the map, or NaN where the machine has none */
static double at(const double *sig, int i) { return i >= 0 ? sig[i] : NAN; }

double cd_metrics_window_mean(const cd_metrics *m, int quad)
{
    if (m->n_window < 2 || quad < 0 || quad >= m->n_quad)
        return NAN;
    return (m->quad[quad] - m->window_quad[quad]) / (m->t_quad - m->t_window_first);
}

int cd_metrics_window_starts(const cd_metrics *m, double t)
{
    return m->n_window == 0 && !(t < m->window_from - 1e-12);
}

void cd_metrics_set_energy(cd_metrics *m, double t, const double *energy)
{
    memcpy(m->quad, energy, (size_t)m->n_quad * sizeof(double));
    m->t_quad = t;
}

int cd_metrics_init(cd_metrics *m, const cd_metric_map *map, int n_sig, int n_quad, double dt, double window_from,
                    double t_cut, double startup_speed, double f_min, cd_probe *probes, int n_probes)
{
    memset(m, 0, sizeof *m);
    m->map = *map;
    m->n_quad = n_quad;
    m->n_sig = n_sig;
    m->dt = dt;
    m->window_from = window_from;
    m->t_cut = t_cut;
    m->startup_speed = startup_speed;
    m->startup_time = NAN;
    m->f_min = f_min;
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
    const cd_metric_map *mp = &m->map;
    double msq, f;
    long n, have;
    if (mp->ia < 0)
        return NAN; /* no phase currents (machine B's static motor) */
    msq = (sig[mp->ia] * sig[mp->ia] + sig[mp->ib] * sig[mp->ib] + sig[mp->ic] * sig[mp->ic]) / 3.0;
    f = mp->frequency >= 0 ? sig[mp->frequency] : m->f_min;
    n = lround(1.0 / (f * m->dt));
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

static void add_probe(cd_metrics *m, int i, double t, double w, const double *sig, double rms)
{
    cd_probe *p = &m->probes[i];
    double v;
    if (t < p->t0 - 1e-12 || t > p->t1 + 1e-12)
        return;
    v = p->signal < 0 ? rms : sig[p->signal];
    switch (p->stat) {
    case CD_STAT_MEAN:
        m->probe_acc[2 * i] += w * v;
        m->probe_acc[2 * i + 1] += w;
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
    cd_metrics_add_part(m, t, 1.0, sig, energy); /* w = 1 multiplies exactly: a full sample's sums are unchanged */
}

void cd_metrics_add_part(cd_metrics *m, double t, double w, const double *sig, const double *energy)
{
    const cd_metric_map *mp = &m->map;
    const int energy_signal[4] = {mp->kinetic, mp->spring, mp->magnetic, mp->filter_energy};
    double rms = m->rms_last = rms_current(m, sig);
    double phase = mp->ia >= 0 ? fmax(fabs(sig[mp->ia]), fmax(fabs(sig[mp->ib]), fabs(sig[mp->ic]))) : NAN;
    if (energy)
        cd_metrics_set_energy(m, t, energy);
    for (int e = 0; e < 2; e++) { /* smooth flows: trapezoidal on the output grid */
        double p = mp->smooth_power[e] >= 0 ? sig[mp->smooth_power[e]] : 0.0;
        if (m->n_samples > 0)
            m->smooth[e] += 0.5 * (m->prev[e] + p) * (w * m->dt);
        m->prev[e] = p;
    }
    for (int e = 0; e < 4; e++) {
        if (m->n_samples == 0)
            m->first_energy[e] = at(sig, energy_signal[e]);
        m->last_energy[e] = at(sig, energy_signal[e]);
    }
    m->n_samples++;
    if (t < m->t_cut) {
        m->startup_peak_torque = fmax(m->startup_peak_torque, fabs(sig[mp->motor_torque]));
        m->startup_peak_phase = fmax(m->startup_peak_phase, phase);
        if (isnan(m->startup_time) && sig[mp->rotor_speed] >= m->startup_speed)
            m->startup_time = t;
    }
    for (int i = 0; i < m->n_probes; i++)
        add_probe(m, i, t, w, sig, rms);
    if (t < m->window_from - 1e-12)
        return;
    if (m->n_window == 0) {
        m->t_window_first = t;
        if (energy) /* the caller's duty (cd_metrics_window_starts); zeros keep a slip visible, not undefined */
            memcpy(m->window_quad, energy, (size_t)m->n_quad * sizeof(double));
    }
    m->t_window_last = t;
    m->n_window++;
    m->w_window += w;
    {
        /* every signal's statistics at every sample: local restrict pointers, so that the
         * stores do not make the compiler reload the arrays (a third of this function's cost) */
        double *restrict sum = m->sum, *restrict mn = m->min, *restrict mx = m->max;
        const double *restrict v = sig;
        for (int i = 0, n = m->n_sig; i < n; i++) {
            double x = v[i];
            sum[i] += w * x;
            mn[i] = x < mn[i] ? x : mn[i];
            mx[i] = x > mx[i] ? x : mx[i];
        }
    }
    if (!isnan(rms)) {
        m->rms_sum += w * rms;
        m->rms_weight += w;
        m->rms_count++;
        if (rms > m->rms_max)
            m->rms_max = rms;
        if (phase > m->peak_phase)
            m->peak_phase = phase;
    }
}

void cd_metrics_finish(const cd_metrics *m, cd_summary *s)
{
    const cd_metric_map *mp = &m->map;
    double n = m->w_window;
#define MEAN(sig) (m->n_window && (sig) >= 0 ? m->sum[sig] / n : NAN)
#define MAXV(sig) (m->n_window && (sig) >= 0 ? m->max[sig] : NAN)
#define MINV(sig) (m->n_window && (sig) >= 0 ? m->min[sig] : NAN)
    s->mean_motor_torque_Nm = MEAN(mp->motor_torque);
    s->peak_motor_torque_Nm = MAXV(mp->motor_torque);
    s->min_motor_torque_Nm = MINV(mp->motor_torque);
    s->amplitude_motor_torque_Nm = MAXV(mp->motor_torque) - MINV(mp->motor_torque);
    s->mean_rotor_speed_rad_s = MEAN(mp->rotor_speed);
    s->amplitude_rotor_speed_rad_s = MAXV(mp->rotor_speed) - MINV(mp->rotor_speed);
    s->mean_head_speed_rad_s = MEAN(mp->head_speed);
    s->mean_rms_current_A = m->rms_count ? m->rms_sum / m->rms_weight : NAN;
    s->peak_rms_current_A = m->rms_count ? m->rms_max : NAN;
    s->peak_phase_current_A = m->n_window && m->rms_count ? m->peak_phase : NAN;
    /* from the exact energy integral: in the switching mode the sampled power is a pulse train */
    s->mean_electrical_power_W = m->n_window > 1 ? cd_metrics_window_mean(m, mp->quad_electrical)
                                                 : MEAN(mp->electrical_power);
    s->peak_electrical_power_W = MAXV(mp->electrical_power);
    s->mean_mechanical_power_W = MEAN(mp->mechanical_power);
    s->peak_mechanical_power_W = MAXV(mp->mechanical_power);
    s->mean_head_load_torque_Nm = MEAN(mp->head_load);
    s->mean_inverter_frequency_Hz = MEAN(mp->frequency);
#undef MEAN
#undef MAXV
#undef MINV
    s->efficiency = s->mean_electrical_power_W > 0.0 ? s->mean_mechanical_power_W / s->mean_electrical_power_W : NAN;
    s->startup_time_s = m->startup_time;
    s->startup_peak_motor_torque_Nm = m->t_cut > 0.0 ? m->startup_peak_torque : NAN;
    s->startup_peak_phase_current_A = m->t_cut > 0.0 && mp->ia >= 0 ? m->startup_peak_phase : NAN;
    s->delta_kinetic_J = m->last_energy[0] - m->first_energy[0];
    s->delta_spring_J = m->last_energy[1] - m->first_energy[1];
    s->delta_magnetic_J = m->last_energy[2] - m->first_energy[2];
    s->delta_filter_J = mp->filter_energy >= 0 ? m->last_energy[3] - m->first_energy[3] : NAN;
    s->signal_mean = m->sum; /* finished into means by the caller (case_stepping.c) */
    s->signal_min = m->min;
    s->signal_max = m->max;
    s->samples = m->n_samples;
}

/* metrics: the per-run figures of MODELS.md A5, accumulated sample by sample on the run's
 * uniform output grid (so they do not depend on where the solver happened to step). */
#ifndef CUTDRIVE_METRICS_H
#define CUTDRIVE_METRICS_H

#include "cutdrive.h"
#include "machine.h"

typedef struct cd_metrics {
    cd_metric_map map;
    int n_sig, n_quad;
    double f_min;
    double dt, window_from, t_cut;
    double *sum, *min, *max; /* per signal over the metrics window */
    long n_window;
    double w_window; /* the window's samples, each weighted by the share of a grid interval it stands for */
    /* RMS current over one electrical period: cumulative mean-square ring */
    double *ring;
    long ring_len, k;
    double cum;
    double rms_sum, rms_max, rms_weight;
    double rms_last; /* the RMS current at the latest sample (NaN: none), what a co-simulation reads */
    long rms_count;
    double peak_phase, startup_peak_torque, startup_peak_phase;
    double startup_speed, startup_time;
    /* energy integrals: the run's exact quadratures (latest values), and the map's smooth
     * power flows integrated trapezoidally on the output grid */
    double quad[16], t_quad, smooth[2], prev[2]; /* quad: the integrals at t_quad (cd_metrics_set_energy) */
    double t_window_first, t_window_last, window_quad[16]; /* the quadratures at the window's start */
    double first_energy[4], last_energy[4]; /* kinetic, spring, magnetic, filter */
    long n_samples;
    cd_probe *probes;
    int n_probes;
    double *probe_acc; /* sum, count per probe */
} cd_metrics;

/* map: where the machine's signals are; n_quad: its exact integrals (at most 16);
 * window_from: start of the metrics window; t_cut: start of cutting (startup figures before);
 * startup_speed: rotor speed that counts as "set speed reached"; f_min: lowest inverter
 * frequency (sizes the RMS window). Returns 0 or -1 (out of memory). */
int cd_metrics_init(cd_metrics *m, const cd_metric_map *map, int n_sig, int n_quad, double dt, double window_from,
                    double t_cut, double startup_speed, double f_min, cd_probe *probes, int n_probes);
void cd_metrics_free(cd_metrics *m);
/* Mean over the metrics window of exact integral quad's power (NaN with < 2 window samples). */
double cd_metrics_window_mean(const cd_metrics *m, int quad);
/* sig: the signals at t; energy[n_quad]: the machine's exact integrals from 0 to t, or NULL
 * when the caller did not read them at t (reading the quadratures is an interpolation of its
 * own: issue 20 measured 6 % of a cut's instructions for reading them at every sample). The
 * metrics need them at the first sample of the window (cd_metrics_window_starts) and at the end
 * (cd_metrics_set_energy); the others are not used. */
void cd_metrics_add(cd_metrics *m, double t, const double *sig, const double *energy);
/* 1 when a sample at t is the first of the metrics window: its energy must be given. */
int cd_metrics_window_starts(const cd_metrics *m, double t);
/* The integrals at the run's end t (the last sample's time, or where a failed run stopped). */
void cd_metrics_set_energy(cd_metrics *m, double t, const double *energy);
/* The same for a sample that stands for w (0 < w <= 1) of a grid interval: the last sample of
 * a run that ends between two grid times (on a root, or on a computed end). It counts w in
 * the means and the smooth integrals, fully in the peaks. */
void cd_metrics_add_part(cd_metrics *m, double t, double w, const double *sig, const double *energy);
/* Fills the metric fields of s (not the solver fields). */
void cd_metrics_finish(const cd_metrics *m, cd_summary *s);

#endif

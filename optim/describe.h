/* describe: the statistics of a sample of one figure (the runs of an uncertainty study), with
 * no simulation in it. The definitions are the ones the replicates of issue 16 use (docs/studies.md):
 * mean, std (n - 1), percentiles by linear interpolation between order statistics (Hyndman and
 * Fan's type 7, R's and NumPy's default), extremes, and ci95, the half-width of the 95 % interval
 * of the mean, t(0.975, n - 1) std / sqrt(n). That is the interval of independent draws; over a
 * Latin hypercube the mean's variance is at most N / (N - 1) times theirs (Owen 1997) and over
 * Sobol' points usually smaller still, so for those designs it is an upper estimate of the error.
 * Sums run in index order: the same sample gives the same bits. */
#ifndef CUTDRIVE_DESCRIBE_H
#define CUTDRIVE_DESCRIBE_H

typedef struct cd_description {
    int n;
    double mean, std, p5, p50, p95, min, max, ci95; /* NaN where n is too small (std, ci95: n < 2) */
} cd_description;

/* The statistics of x[0..n-1], every value finite. 0, or -1 (n < 1, a value not finite, out of
 * memory: *d then all NaN). */
int cd_describe(const double *x, int n, cd_description *d);
/* The type-7 percentile p in [0, 1] of sorted[0..n-1] (ascending, n >= 1). */
double cd_percentile_sorted(const double *sorted, int n, double p);
/* Sorts x[0..n-1] ascending (NaN not allowed). */
void cd_sort_doubles(double *x, int n);
/* t(0.975, dof), Student's t, for dof >= 1 (NaN below). */
double cd_t975(int dof);

#endif

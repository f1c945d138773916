/* describe: statistics of a sample (describe.h). */
#include "describe.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846

/* t(0.975, dof): exact for 1 and 2 degrees of freedom (tan(0.475 pi); 0.95 sqrt(2 / 0.0975)),
 * beyond them the Cornish-Fisher expansion in 1/dof about z = 1.959964 to its fourth term
 * (Abramowitz and Stegun 26.7.5): 3.1787 for 3 (exact 3.1824), 2.5703 for 5 (2.5706); the
 * error falls as dof^-5. */
double cd_t975(int dof)
{
    const double z = 1.959963984540054, z2 = z * z, nu = (double)dof;
    double g1, g2, g3, g4;
    if (dof < 1)
        return NAN;
    if (dof == 1)
        return tan(0.475 * PI);
    if (dof == 2)
        return 0.95 * sqrt(2.0 / (4.0 * 0.975 * 0.025));
    g1 = z * (z2 + 1.0) / 4.0;
    g2 = z * ((5.0 * z2 + 16.0) * z2 + 3.0) / 96.0;
    g3 = z * (((3.0 * z2 + 19.0) * z2 + 17.0) * z2 - 15.0) / 384.0;
    g4 = z * ((((79.0 * z2 + 776.0) * z2 + 1482.0) * z2 - 1920.0) * z2 - 945.0) / 92160.0;
    return z + (g1 + (g2 + (g3 + g4 / nu) / nu) / nu) / nu;
}

static int ascending(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

void cd_sort_doubles(double *x, int n) { qsort(x, (size_t)n, sizeof *x, ascending); }

double cd_percentile_sorted(const double *sorted, int n, double p)
{
    double h = (double)(n - 1) * p;
    int lo = (int)floor(h);
    if (lo >= n - 1)
        return sorted[n - 1];
    if (lo < 0)
        return sorted[0];
    return sorted[lo] + (h - (double)lo) * (sorted[lo + 1] - sorted[lo]);
}

int cd_describe(const double *x, int n, cd_description *d)
{
    double *sorted, sum = 0.0, ss = 0.0;
    d->n = n;
    d->mean = d->std = d->p5 = d->p50 = d->p95 = d->min = d->max = d->ci95 = NAN;
    if (n < 1)
        return -1;
    for (int i = 0; i < n; i++)
        if (!isfinite(x[i]))
            return -1;
    if (!(sorted = malloc((size_t)n * sizeof *sorted)))
        return -1;
    for (int i = 0; i < n; i++)
        sum += x[i] - x[0];
    d->mean = x[0] + sum / n; /* about the first value: equal values give exactly that mean */
    for (int i = 0; i < n; i++) /* a second pass: no cancellation between large sums of squares */
        ss += (x[i] - d->mean) * (x[i] - d->mean);
    memcpy(sorted, x, (size_t)n * sizeof *x);
    cd_sort_doubles(sorted, n);
    d->p5 = cd_percentile_sorted(sorted, n, 0.05);
    d->p50 = cd_percentile_sorted(sorted, n, 0.50);
    d->p95 = cd_percentile_sorted(sorted, n, 0.95);
    d->min = sorted[0];
    d->max = sorted[n - 1];
    if (n > 1) {
        d->std = sqrt(ss / (n - 1));
        d->ci95 = cd_t975(n - 1) * d->std / sqrt((double)n);
    }
    free(sorted);
    return 0;
}

/* statistics: the statistics of a sample of replicates (cutdrive.h, CD_STATISTICS): mean,
 * standard deviation, type-7 percentiles, extremes and the Student-t confidence interval of the
 * mean. Pure arithmetic in a fixed order (index order for the sums, a sort for the order
 * statistics), so the same sample gives the same bits whatever ran it. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cd_math.h"
#include "cutdrive.h"

/* P(|T| < t) for Student's t with an integer number of degrees of freedom, by the finite series
 * of Abramowitz and Stegun 26.7.3 (odd dof) and 26.7.4 (even dof) in theta = atan(t / sqrt(dof)):
 * exact for integer dof, no incomplete beta function needed. */
static double t_central(double t, int dof)
{
    double theta = atan(t / sqrt((double)dof)), s = sin(theta), c2 = cos(theta) * cos(theta), term, sum;
    if (dof % 2 == 1) {
        if (dof == 1)
            return 2.0 * theta / CD_PI;
        term = cos(theta), sum = term; /* cos + (2/3) cos^3 + (2 4)/(3 5) cos^5 ... up to cos^(dof-2) */
        for (int k = 3; k <= dof - 2; k += 2) {
            term *= c2 * (double)(k - 1) / (double)k;
            sum += term;
        }
        return 2.0 / CD_PI * (theta + s * sum);
    }
    term = 1.0, sum = 1.0; /* 1 + (1/2) cos^2 + (1 3)/(2 4) cos^4 ... up to cos^(dof-2) */
    for (int k = 2; k <= dof - 2; k += 2) {
        term *= c2 * (double)(k - 1) / (double)k;
        sum += term;
    }
    return s * sum;
}

double cd_student_t975(int dof)
{
    double lo = 0.0, hi = 64.0; /* t(0.975, 1) = 12.7: inside */
    if (dof < 1)
        return NAN;
    /* P(|T| < t) = 0.95 by bisection: monotone in t, 200 halvings reach the last bit */
    for (int i = 0; i < 200 && hi - lo > 0.0; i++) {
        double mid = 0.5 * (lo + hi);
        if (mid == lo || mid == hi)
            break;
        if (t_central(mid, dof) < 0.95)
            lo = mid;
        else
            hi = mid;
    }
    return 0.5 * (lo + hi);
}

static int by_value(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Type 7: h = (n - 1) p on the sorted sample, linear between its neighbours. */
static double percentile(const double *sorted, int n, double p)
{
    double h = (double)(n - 1) * p;
    int lo = (int)floor(h);
    if (lo >= n - 1)
        return sorted[n - 1];
    return sorted[lo] + (h - (double)lo) * (sorted[lo + 1] - sorted[lo]);
}

int cd_stats_compute(const double *x, int n, cd_stats *out)
{
    double sorted[CD_MAX_REPLICATES], sum = 0.0, ss = 0.0;
    out->mean = out->std = out->p5 = out->p50 = out->p95 = out->min = out->max = out->ci95 = NAN;
    if (n < 1 || n > CD_MAX_REPLICATES)
        return -1;
    for (int i = 0; i < n; i++) {
        if (!isfinite(x[i]))
            return -1;
        sum += x[i] - x[0];
    }
    out->mean = x[0] + sum / n; /* about the first value: a sample of equal values has exactly that mean */
    for (int i = 0; i < n; i++) /* two passes: no cancellation between sums of squares */
        ss += (x[i] - out->mean) * (x[i] - out->mean);
    memcpy(sorted, x, (size_t)n * sizeof *x);
    qsort(sorted, (size_t)n, sizeof *sorted, by_value);
    out->p5 = percentile(sorted, n, 0.05);
    out->p50 = percentile(sorted, n, 0.50);
    out->p95 = percentile(sorted, n, 0.95);
    out->min = sorted[0];
    out->max = sorted[n - 1];
    if (n > 1) {
        out->std = sqrt(ss / (n - 1));
        out->ci95 = cd_student_t975(n - 1) * out->std / sqrt((double)n);
    }
    return 0;
}

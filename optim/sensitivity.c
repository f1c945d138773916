/* sensitivity: the Saltelli design and the Sobol' indices with bootstrap intervals
 * (sensitivity.h, which cites the estimators). */
#include "sensitivity.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "describe.h"
#include "sampling.h"

long cd_saltelli_runs(int n, int k, long max_runs)
{
    if (n < 1 || k < 1 || (long)n > max_runs / (k + 2))
        return -1;
    return (long)n * (k + 2);
}

int cd_saltelli_matrix(long r, int k, int *sample)
{
    if (sample)
        *sample = (int)(r / (k + 2));
    return (int)(r % (k + 2));
}

void cd_saltelli_design(int n, int k, const double *a, const double *b, double *x)
{
    for (int j = 0; j < n; j++)
        for (int m = 0; m < k + 2; m++) {
            double *row = x + ((size_t)j * (size_t)(k + 2) + (size_t)m) * (size_t)k;
            const double *aj = a + (size_t)j * (size_t)k, *bj = b + (size_t)j * (size_t)k;
            memcpy(row, m == k + 1 ? bj : aj, (size_t)k * sizeof *row);
            if (m >= 1 && m <= k)
                row[m - 1] = bj[m - 1]; /* A_B^(m): column m from B */
        }
}

/* The estimates over the samples pick[0..n-1] (NULL: every sample once), their outputs centred
 * on these samples' own mean of f(A) and f(B): s1[k], st[k]; returns V (0 when there is none),
 * *mean the mean. */
static double estimate(int n, int k, const double *y, const int *pick, double *s1, double *st, double *mean)
{
    const size_t w = (size_t)k + 2;
    double m = 0.0, v = 0.0;
    for (int t = 0; t < n; t++) {
        size_t j = (size_t)(pick ? pick[t] : t) * w;
        m += y[j] + y[j + w - 1];
    }
    m /= 2.0 * n;
    for (int t = 0; t < n; t++) {
        size_t j = (size_t)(pick ? pick[t] : t) * w;
        v += (y[j] - m) * (y[j] - m) + (y[j + w - 1] - m) * (y[j + w - 1] - m);
    }
    v /= 2.0 * n - 1.0;
    *mean = m;
    for (int i = 0; i < k; i++) {
        double first = 0.0, total = 0.0;
        for (int t = 0; t < n; t++) {
            size_t j = (size_t)(pick ? pick[t] : t) * w;
            double fa = y[j], fab = y[j + 1 + (size_t)i], fb = y[j + w - 1];
            first += (fb - m) * (fab - fa);   /* Saltelli et al. 2010, Table 2 (b) */
            total += (fa - fab) * (fa - fab); /* Jansen 1999, Table 2 (f) */
        }
        s1[i] = v > 0.0 ? first / n / v : NAN;
        st[i] = v > 0.0 ? total / (2.0 * n) / v : NAN;
    }
    return v;
}

/* The CD_SOBOL_LEVEL percentile interval of the finite values of rep[0..n-1] (sorted in place
 * after the finite ones are moved to the front). */
static void interval(double *rep, int n, double *lo, double *hi)
{
    int m = 0;
    for (int b = 0; b < n; b++)
        if (isfinite(rep[b]))
            rep[m++] = rep[b];
    *lo = *hi = NAN;
    if (m == 0)
        return;
    cd_sort_doubles(rep, m);
    *lo = cd_percentile_sorted(rep, m, 0.5 * (1.0 - CD_SOBOL_LEVEL));
    *hi = cd_percentile_sorted(rep, m, 0.5 * (1.0 + CD_SOBOL_LEVEL));
}

static void clear(cd_sobol_index *idx, int k)
{
    for (int i = 0; i < k; i++)
        idx[i].s1 = idx[i].s1_lo = idx[i].s1_hi = idx[i].st = idx[i].st_lo = idx[i].st_hi = NAN;
}

int cd_sobol_indices(int n, int k, const double *y, int n_boot, uint64_t seed, cd_sobol_index *idx, double *variance,
                     const char **why)
{
    double *s1 = NULL, *st = NULL, *rep = NULL, v, mean;
    int *pick = NULL, rc = -1;
    clear(idx, k);
    if (variance)
        *variance = NAN;
    if (n < 2 || k < 1 || n_boot < 1) {
        *why = "needs at least 2 samples, 1 input and 1 bootstrap replicate";
        return -1;
    }
    for (long r = 0; r < (long)n * (k + 2); r++)
        if (!isfinite(y[r])) {
            *why = "an output of the design is not finite";
            return -1;
        }
    s1 = malloc((size_t)k * sizeof *s1);
    st = malloc((size_t)k * sizeof *st);
    rep = malloc((size_t)n_boot * 2 * (size_t)k * sizeof *rep);
    pick = malloc((size_t)n * sizeof *pick);
    *why = "out of memory";
    if (!s1 || !st || !rep || !pick)
        goto done;
    v = estimate(n, k, y, NULL, s1, st, &mean);
    if (variance)
        *variance = v;
    /* a spread at rounding level is no spread: its indices would be noise over noise */
    if (!(v > 0.0) || sqrt(v) <= 1e-12 * fabs(mean)) {
        *why = "the output has no variance over the design (it does not depend on these inputs): every index would be 0 / 0";
        goto done;
    }
    for (int b = 0; b < n_boot; b++) {
        for (int t = 0; t < n; t++) {
            int j = (int)(cd_counter_uniform(seed, (uint64_t)b, (uint64_t)t) * n);
            pick[t] = j < n ? j : n - 1;
        }
        estimate(n, k, y, pick, s1, st, &mean); /* a replicate with no spread gives NaN: left out */
        for (int i = 0; i < k; i++) {
            rep[(size_t)i * (size_t)n_boot + (size_t)b] = s1[i];
            rep[((size_t)k + (size_t)i) * (size_t)n_boot + (size_t)b] = st[i];
        }
    }
    estimate(n, k, y, NULL, s1, st, &mean);
    for (int i = 0; i < k; i++) {
        idx[i].s1 = s1[i];
        idx[i].st = st[i];
        interval(rep + (size_t)i * (size_t)n_boot, n_boot, &idx[i].s1_lo, &idx[i].s1_hi);
        interval(rep + ((size_t)k + (size_t)i) * (size_t)n_boot, n_boot, &idx[i].st_lo, &idx[i].st_hi);
    }
    rc = 0;
done:
    free(s1), free(st), free(rep), free(pick);
    return rc;
}

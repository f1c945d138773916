/* distributions: the uncertain inputs' distributions (sampling.h), each a table of operations,
 * and the standard normal's inverse CDF that two of them share. A new kind is one table and one
 * line in kinds[]: the study reader and the documentation take their parameters' names from it.
 *
 * Log-normal is given by the mean and standard deviation of the input itself (what a data sheet
 * quotes), not of its logarithm: ln X ~ N(mu, s^2) with s^2 = ln(1 + (sd / mean)^2) and
 * mu = ln(mean) - s^2 / 2, so that E[X] = mean and sd[X] = sd exactly. */
#include "sampling.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define SQRT_2PI 2.50662827463100050242
#define SQRT_2 1.41421356237309504880

/* Acklam (2003), "An algorithm for computing the inverse normal cumulative distribution
 * function": relative error below 1.15e-9, then one Halley step on Phi(x) - u (Phi from erfc,
 * accurate in both tails) takes it to rounding. */
double cd_normal_quantile(double u)
{
    static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                               1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
    static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                               6.680131188771972e+01,  -1.328068155288572e+01};
    static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                               -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
    static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00, 3.754408661907416e+00};
    const double low = 0.02425;
    double x, e, r;
    if (!(u > 0.0 && u < 1.0))
        return u == 0.0 ? -INFINITY : u == 1.0 ? INFINITY : NAN;
    if (u < low || u > 1.0 - low) { /* the tails, in sqrt(-2 ln q) */
        double q = sqrt(-2.0 * log(u < low ? u : 1.0 - u));
        x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
            ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
        if (u > low)
            x = -x;
    } else {
        double q = u - 0.5, t = q * q;
        x = (((((a[0] * t + a[1]) * t + a[2]) * t + a[3]) * t + a[4]) * t + a[5]) * q /
            (((((b[0] * t + b[1]) * t + b[2]) * t + b[3]) * t + b[4]) * t + 1.0);
    }
    e = 0.5 * erfc(-x / SQRT_2) - u;
    r = e * SQRT_2PI * exp(0.5 * x * x);
    return x - r / (1.0 + 0.5 * x * r);
}

/* ---- normal: mean, sd */

static int normal_check(const double *p, char *why, size_t len)
{
    if (!(p[1] > 0.0)) {
        snprintf(why, len, "needs sd > 0 (sd = %g)", p[1]);
        return 2;
    }
    return 0;
}

static double normal_quantile(const double *p, double u) { return p[0] + p[1] * cd_normal_quantile(u); }
static double first_par(const double *p) { return p[0]; }
static double second_par(const double *p) { return p[1]; }

/* ---- lognormal: mean, sd of the input (not of its log) */

static int lognormal_check(const double *p, char *why, size_t len)
{
    if (!(p[0] > 0.0)) {
        snprintf(why, len, "needs mean > 0 (mean = %g): a log-normal input is positive", p[0]);
        return 1;
    }
    if (!(p[1] > 0.0)) {
        snprintf(why, len, "needs sd > 0 (sd = %g)", p[1]);
        return 2;
    }
    return 0;
}

static double lognormal_quantile(const double *p, double u)
{
    double cv = p[1] / p[0], s2 = log1p(cv * cv);
    return p[0] * exp(-0.5 * s2 + sqrt(s2) * cd_normal_quantile(u));
}

/* ---- uniform: min, max */

static int uniform_check(const double *p, char *why, size_t len)
{
    if (!(p[1] > p[0])) {
        snprintf(why, len, "needs max > min (min = %g, max = %g)", p[0], p[1]);
        return 2;
    }
    return 0;
}

static double uniform_quantile(const double *p, double u) { return p[0] + u * (p[1] - p[0]); }
static double uniform_mean(const double *p) { return 0.5 * (p[0] + p[1]); }
static double uniform_sd(const double *p) { return (p[1] - p[0]) / sqrt(12.0); }

/* ---- triangular: min, mode, max */

static int triangular_check(const double *p, char *why, size_t len)
{
    if (!(p[2] > p[0])) {
        snprintf(why, len, "needs max > min (min = %g, max = %g)", p[0], p[2]);
        return 3;
    }
    if (!(p[1] >= p[0] && p[1] <= p[2])) {
        snprintf(why, len, "needs min <= mode <= max (min = %g, mode = %g, max = %g)", p[0], p[1], p[2]);
        return 2;
    }
    return 0;
}

/* F(x) = (x - a)^2 / ((b - a)(c - a)) up to the mode c, 1 - (b - x)^2 / ((b - a)(b - c)) above */
static double triangular_quantile(const double *p, double u)
{
    double a = p[0], c = p[1], b = p[2], fc = (c - a) / (b - a);
    return u < fc ? a + sqrt(u * (b - a) * (c - a)) : b - sqrt((1.0 - u) * (b - a) * (b - c));
}

static double triangular_mean(const double *p) { return (p[0] + p[1] + p[2]) / 3.0; }

static double triangular_sd(const double *p)
{
    double a = p[0], c = p[1], b = p[2];
    return sqrt((a * a + b * b + c * c - a * b - a * c - b * c) / 18.0);
}

static const cd_dist_kind kinds[] = {
    {"normal", 2, {"mean", "sd", NULL}, normal_check, normal_quantile, first_par, second_par},
    {"lognormal", 2, {"mean", "sd", NULL}, lognormal_check, lognormal_quantile, first_par, second_par},
    {"uniform", 2, {"min", "max", NULL}, uniform_check, uniform_quantile, uniform_mean, uniform_sd},
    {"triangular", 3, {"min", "mode", "max"}, triangular_check, triangular_quantile, triangular_mean, triangular_sd},
};

const cd_dist_kind *cd_dist_kinds(int *n)
{
    *n = (int)(sizeof kinds / sizeof kinds[0]);
    return kinds;
}

const cd_dist_kind *cd_dist_kind_find(const char *name)
{
    for (size_t i = 0; i < sizeof kinds / sizeof kinds[0]; i++)
        if (strcmp(kinds[i].name, name) == 0)
            return &kinds[i];
    return NULL;
}

int cd_dist_init(cd_dist *d, const cd_dist_kind *kind, const double *par, char *why, size_t whylen)
{
    int bad;
    memset(d, 0, sizeof *d);
    for (int i = 0; i < kind->n_par; i++)
        if (!isfinite(par[i])) {
            snprintf(why, whylen, "%s is not finite", kind->par_name[i]);
            return i + 1;
        }
    if ((bad = kind->check(par, why, whylen)) != 0)
        return bad;
    d->kind = kind;
    memcpy(d->par, par, (size_t)kind->n_par * sizeof *par);
    return 0;
}

double cd_dist_quantile(const cd_dist *d, double u) { return d->kind->quantile(d->par, u); }
double cd_dist_mean(const cd_dist *d) { return d->kind->mean(d->par); }
double cd_dist_sd(const cd_dist *d) { return d->kind->sd(d->par); }

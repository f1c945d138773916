/* sampling: uncertain inputs and the designs that sample them, with no simulation in it.
 *
 * - Distributions of one input, each a table of operations (cd_dist_kind: its parameters' names,
 *   their check, the inverse CDF, the mean and the standard deviation): normal, log-normal,
 *   uniform, triangular. A sample of the input is the inverse CDF of a uniform number in (0, 1),
 *   so that a design in the unit cube becomes a design in the inputs.
 * - Points in the unit cube: the Sobol' sequence (Sobol' 1967; Gray-code order after Antonov and
 *   Saleev 1979; direction numbers of Joe and Kuo 2008, new-joe-kuo-6.21201, for the first 32
 *   dimensions), and Latin hypercubes (McKay, Beckman and Conover 1979) drawn from a counter-based
 *   generator, so that a design depends on its seed alone, never on a thread or an order.
 * Every function is pure: no global state, no printing; what it allocates it frees.
 */
#ifndef CUTDRIVE_SAMPLING_H
#define CUTDRIVE_SAMPLING_H

#include <stddef.h>
#include <stdint.h>

#define CD_DIST_MAX_PAR 3

/* One kind of distribution. par[] are its parameters in the order of par_name[] (e.g. "mean",
 * "sd"), in the input's own unit. */
typedef struct cd_dist_kind {
    const char *name;                       /* "lognormal" */
    int n_par;
    const char *par_name[CD_DIST_MAX_PAR];
    /* 0 when par[] makes a distribution of this kind, else 1 + the index of the parameter the
     * broken rule names, with why (e.g. "needs max > min": the index of max) */
    int (*check)(const double *par, char *why, size_t whylen);
    double (*quantile)(const double *par, double u); /* the inverse CDF at u in (0, 1) */
    double (*mean)(const double *par);
    double (*sd)(const double *par);
} cd_dist_kind;

/* A distribution: its kind (static) and its parameters (copied). */
typedef struct cd_dist {
    const cd_dist_kind *kind;
    double par[CD_DIST_MAX_PAR];
} cd_dist;

/* The kinds, in the order the documentation lists them (normal, lognormal, uniform,
 * triangular); *n their count. Static. */
const cd_dist_kind *cd_dist_kinds(int *n);
/* The kind called name, or NULL. */
const cd_dist_kind *cd_dist_kind_find(const char *name);
/* d = kind with par[kind->n_par] (copied) after kind's check: 0, or 1 + the index of the
 * parameter at fault (not finite, or named by the rule) with why. */
int cd_dist_init(cd_dist *d, const cd_dist_kind *kind, const double *par, char *why, size_t whylen);
double cd_dist_quantile(const cd_dist *d, double u);
double cd_dist_mean(const cd_dist *d);
double cd_dist_sd(const cd_dist *d);

/* The standard normal's inverse CDF at u in (0, 1) (Acklam's rational approximation, then one
 * Halley step on erfc: close to the last bit). */
double cd_normal_quantile(double u);

/* A uniform number in (0, 1) for (seed, stream, counter), with no state: the same triple gives
 * the same number whoever asks, in whatever order. */
double cd_counter_uniform(uint64_t seed, uint64_t stream, uint64_t counter);

#define CD_SOBOL_MAX_DIM 32

/* Points first .. first + n - 1 of the Sobol' sequence in dim dimensions, row-major into
 * u[n * dim] (k / 2^32, in [0, 1)). Point 0 is the origin; for i >= 1 no coordinate is 0 or 1, so
 * every inverse CDF is finite there. The first 2^m points of each dimension are the 2^m cells
 * k / 2^m, one each. 0, or -1 when dim is outside 1..CD_SOBOL_MAX_DIM or the indices pass 2^32 - 1. */
int cd_sobol_points(int dim, uint32_t first, uint32_t n, double *u);

/* n points of a Latin hypercube in dim dimensions, row-major into u[n * dim]: in each dimension
 * the n cells [c / n, (c + 1) / n) hold one point each, at a uniform place inside its cell; the
 * cells' order in each dimension is a random permutation (Fisher-Yates). Every draw is
 * cd_counter_uniform(seed, dimension, counter). 0, or -1 (n < 1, dim < 1, out of memory). */
int cd_lhs_points(int dim, int n, uint64_t seed, double *u);

#endif

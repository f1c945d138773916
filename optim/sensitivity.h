/* sensitivity: Sobol' indices of an output to k independent inputs, from the Saltelli design,
 * with bootstrap intervals; no simulation in it (tests/test_sensitivity.c checks it on the
 * Ishigami function and on linear models, whose indices are known).
 *
 * The design (Saltelli 2002; Saltelli et al. 2010, "Variance based sensitivity analysis of model
 * output. Design and estimator for the total sensitivity index", Comput. Phys. Commun. 181,
 * 259-270): two independent matrices A and B of n points each in the k inputs, and for each
 * input i the matrix A_B^(i), A with its column i taken from B: n (k + 2) runs. Run order:
 * sample j's runs together, A_j, A_B^(1)_j .. A_B^(k)_j, B_j (run r = j (k + 2) + m, m as
 * cd_saltelli_matrix numbers them), so that a table of runs reads sample by sample.
 *
 * The estimators, on outputs centred on the mean of f(A) and f(B) (which leaves them unbiased
 * and keeps a large mean from swamping the differences; SALib does the same), with V the
 * variance of f(A) and f(B) together (2n - 1 in the denominator):
 *   first order (Saltelli et al. 2010, Table 2 (b)):  V_i  = 1/n  sum_j f(B)_j (f(A_B^(i))_j - f(A)_j)
 *   total effect (Jansen 1999; Table 2 (f)):          V_Ti = 1/2n sum_j (f(A)_j - f(A_B^(i))_j)^2
 *   S_i = V_i / V, ST_i = V_Ti / V.
 * The intervals: the percentile bootstrap (Efron and Tibshirani 1993, 13.3) over the n samples,
 * each replicate drawing n samples with replacement (the k + 2 runs of a sample stay together),
 * every draw cd_counter_uniform(seed, replicate, draw): the same intervals whoever computes them.
 */
#ifndef CUTDRIVE_SENSITIVITY_H
#define CUTDRIVE_SENSITIVITY_H

#include <stddef.h>
#include <stdint.h>

#define CD_SOBOL_LEVEL 0.95 /* the intervals' coverage */

/* The runs of the design: n (k + 2), or -1 when it passes max_runs. */
long cd_saltelli_runs(int n, int k, long max_runs);
/* The matrix of run r: 0 for A, i in 1..k for A_B^(i), k + 1 for B; *sample its sample j. */
int cd_saltelli_matrix(long r, int k, int *sample);
/* The design's points from a and b (n x k each, row-major): x gets n (k + 2) rows of k. */
void cd_saltelli_design(int n, int k, const double *a, const double *b, double *x);

typedef struct cd_sobol_index {
    double s1, s1_lo, s1_hi; /* first-order index and its CD_SOBOL_LEVEL interval */
    double st, st_lo, st_hi; /* total-effect index and its interval */
} cd_sobol_index;

/* The indices of the output y (n (k + 2) values in run order, all finite) to each input, into
 * idx[k], with n_boot bootstrap replicates (>= 1) drawn from seed; *variance (may be NULL) the
 * output's variance V. 0, or -1 with why (static): a value not finite, no variance (the output
 * does not depend on the inputs: every index would be 0 / 0), n < 2, out of memory; idx is then
 * all NaN. */
int cd_sobol_indices(int n, int k, const double *y, int n_boot, uint64_t seed, cd_sobol_index *idx, double *variance,
                     const char **why);

#endif

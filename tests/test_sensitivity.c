/* test_sensitivity: the sampling and sensitivity library (optim/sampling.h, sensitivity.h,
 * describe.h) on answers known in closed form, with no simulation:
 *   - the Sobol' sequence's first points against Joe and Kuo's published ones, and the net
 *     property of every dimension's first 2^m points;
 *   - each distribution's inverse CDF against its CDF, and the moments of its samples;
 *   - Latin hypercubes: one point per cell in every dimension, the same for the same seed;
 *   - Sobol' indices of the Ishigami function (a = 7, b = 0.1; Ishigami and Homma 1990, the
 *     indices of Saltelli et al. 2010, section 4) and of linear models with independent inputs
 *     (S_i = ST_i = c_i^2 var_i / sum_j c_j^2 var_j), with their bootstrap intervals;
 *   - the statistics of a sample and Student's t against tables. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "describe.h"
#include "sampling.h"
#include "sensitivity.h"
#include "testkit.h"

#define PI 3.14159265358979323846

/* Joe and Kuo, the first 10 points in 3 dimensions as their sobol.cc prints them (also on
 * https://web.maths.unsw.edu.au/~fkuo/sobol/ and Rosetta Code's Sobol task). */
static void test_sobol_published(void)
{
    static const double want[10][3] = {{0, 0, 0},           {0.5, 0.5, 0.5},       {0.75, 0.25, 0.25},     {0.25, 0.75, 0.75},
                                       {0.375, 0.375, 0.625}, {0.875, 0.875, 0.125}, {0.625, 0.125, 0.875}, {0.125, 0.625, 0.375},
                                       {0.1875, 0.3125, 0.9375}, {0.6875, 0.8125, 0.4375}};
    double u[30], tail[3 * 4];
    int bad = 0;
    TK_CHECK(cd_sobol_points(3, 0, 10, u) == 0, "sobol: 10 points in 3 dimensions");
    for (int i = 0; i < 10; i++)
        for (int d = 0; d < 3; d++)
            bad += u[i * 3 + d] != want[i][d];
    TK_CHECK(bad == 0, "sobol: the first 10 points in 3 dimensions are Joe and Kuo's (%d coordinates differ)", bad);
    /* starting in the middle of the sequence gives the same points as running up to them */
    TK_CHECK(cd_sobol_points(3, 6, 4, tail) == 0 && memcmp(tail, u + 18, sizeof tail) == 0, "sobol: points 6..9 from index 6");
    TK_CHECK(cd_sobol_points(0, 0, 1, u) != 0 && cd_sobol_points(CD_SOBOL_MAX_DIM + 1, 0, 1, u) != 0 &&
                 cd_sobol_points(1, UINT32_MAX, 2, u) != 0,
             "sobol: dimensions outside 1..%d and indices past 2^32 - 1 are refused", CD_SOBOL_MAX_DIM);
}

/* Every dimension's first 2^m points fill the 2^m cells [c / 2^m, (c + 1) / 2^m) once each (the
 * sequence is a (0, m, 1)-net in each coordinate: true only if each direction-number row is
 * right), and pairs of dimensions are balanced on 2 x 2 quarters; no point after the first has a
 * coordinate at 0. */
static void test_sobol_nets(void)
{
    enum { M = 10, N = 1 << M };
    static double u[N * CD_SOBOL_MAX_DIM];
    int bad_cells = 0, zeros = 0, bad_quarters = 0;
    TK_CHECK(cd_sobol_points(CD_SOBOL_MAX_DIM, 0, N, u) == 0, "sobol: %d points in %d dimensions", N, CD_SOBOL_MAX_DIM);
    for (int d = 0; d < CD_SOBOL_MAX_DIM; d++) {
        static char seen[N];
        memset(seen, 0, sizeof seen);
        for (int i = 0; i < N; i++) {
            int c = (int)(u[i * CD_SOBOL_MAX_DIM + d] * N);
            bad_cells += seen[c]++ != 0;
            zeros += i > 0 && u[i * CD_SOBOL_MAX_DIM + d] == 0.0;
        }
        for (int e = d + 1; e < CD_SOBOL_MAX_DIM; e++) {
            int q[4] = {0};
            for (int i = 0; i < N; i++)
                q[2 * (u[i * CD_SOBOL_MAX_DIM + d] >= 0.5) + (u[i * CD_SOBOL_MAX_DIM + e] >= 0.5)]++;
            bad_quarters += q[0] != N / 4 || q[1] != N / 4 || q[2] != N / 4 || q[3] != N / 4;
        }
    }
    TK_CHECK(bad_cells == 0, "sobol: each dimension's first 2^%d points fill the 2^%d cells once (%d twice)", M, M, bad_cells);
    TK_CHECK(zeros == 0, "sobol: no coordinate of points 1.. is 0 (%d are)", zeros);
    TK_CHECK(bad_quarters == 0, "sobol: every pair of dimensions balanced on the quarters (%d pairs not)", bad_quarters);
}

/* The standard normal's inverse CDF against erfc, in the body and both tails. */
static void test_normal_quantile(void)
{
    static const double us[] = {1e-300, 1e-15, 1e-9, 1e-4, 0.02, 0.02425, 0.1, 0.3, 0.5, 0.7, 0.9, 0.975, 0.99, 1 - 1e-9, 1 - 1e-15};
    double worst = 0.0;
    for (size_t i = 0; i < sizeof us / sizeof us[0]; i++) {
        double x = cd_normal_quantile(us[i]), back = us[i] < 0.5 ? 0.5 * erfc(-x / sqrt(2.0)) : 1.0 - 0.5 * erfc(x / sqrt(2.0));
        double rel = us[i] < 0.5 ? fabs(back - us[i]) / us[i] : fabs(back - us[i]) / (1.0 - us[i]);
        if (rel > worst)
            worst = rel;
    }
    TK_CHECK(worst < 1e-9, "normal quantile: Phi(quantile(u)) = u to %.2g (relative to the tail probability)", worst);
    TK_CLOSE(cd_normal_quantile(0.975), 1.959963984540054, 1e-14, 0, "normal quantile 0.975");
    TK_CHECK(cd_normal_quantile(0.5) == 0.0 && isinf(cd_normal_quantile(0.0)) && isnan(cd_normal_quantile(1.5)),
             "normal quantile: 0 at 1/2, infinite at 0, NaN outside [0, 1]");
}

/* Each kind: samples at 2^14 Sobol' points have its mean and standard deviation; its quantile
 * rises with u; a bad parameter set is refused with the rule. */
static void test_distributions(void)
{
    static const struct { const char *kind; double par[3]; double mean, sd; } cases[] = {
        {"normal", {55, 11}, 55, 11},
        {"lognormal", {55, 11}, 55, 11},
        {"uniform", {0.4, 0.7}, 0.55, 0.3 / 3.4641016151377544},
        {"triangular", {0.03, 0.05, 0.08}, 0.16 / 3.0, 0.0},
    };
    enum { N = 1 << 14 };
    static double u[N];
    int n_kinds;
    cd_dist_kinds(&n_kinds);
    TK_CHECK(n_kinds == 4 && cd_dist_kind_find("lognormal") && !cd_dist_kind_find("gauss"), "four kinds, found by name");
    TK_CHECK(cd_sobol_points(1, 1, N, u) == 0, "sobol: 1-d points");
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        cd_dist d;
        char why[256], what[96];
        double sum = 0.0, ss = 0.0, mean, sd, want_sd = cases[c].sd, prev = -INFINITY;
        int rising = 1;
        const cd_dist_kind *k = cd_dist_kind_find(cases[c].kind);
        if (!k || cd_dist_init(&d, k, cases[c].par, why, sizeof why) != 0) {
            TK_CHECK(0, "%s: init: %s", cases[c].kind, k ? why : "unknown");
            continue;
        }
        if (want_sd == 0.0) { /* triangular: sqrt((a^2 + b^2 + c^2 - ab - ac - bc) / 18) */
            double a = cases[c].par[0], m = cases[c].par[1], b = cases[c].par[2];
            want_sd = sqrt((a * a + b * b + m * m - a * b - a * m - b * m) / 18.0);
        }
        TK_CLOSE(cd_dist_mean(&d), cases[c].mean, 1e-14, 0, cases[c].kind);
        TK_CLOSE(cd_dist_sd(&d), want_sd, 1e-14, 0, cases[c].kind);
        for (int i = 0; i < N; i++)
            sum += cd_dist_quantile(&d, u[i]);
        mean = sum / N;
        for (int i = 0; i < N; i++) {
            double x = cd_dist_quantile(&d, u[i]);
            ss += (x - mean) * (x - mean);
        }
        sd = sqrt(ss / (N - 1));
        for (int i = 1; i < 1000; i++) {
            double x = cd_dist_quantile(&d, i / 1000.0);
            rising = rising && x > prev;
            prev = x;
        }
        snprintf(what, sizeof what, "%s: mean of 2^14 samples", cases[c].kind);
        TK_CLOSE(mean, cases[c].mean, 0, 1e-3 * want_sd, what);
        snprintf(what, sizeof what, "%s: sd of 2^14 samples", cases[c].kind);
        TK_CLOSE(sd, want_sd, 2e-3, 0, what);
        TK_CHECK(rising, "%s: the quantile rises with u", cases[c].kind);
    }
    {
        /* each refusal names the parameter at fault (1-based): the study reader names its key */
        static const struct { const char *kind; double par[3]; int bad; const char *why; } bad[] = {
            {"normal", {55, 0}, 2, "needs sd > 0"},           {"lognormal", {-5, 1}, 1, "needs mean > 0"},
            {"lognormal", {5, -1}, 2, "needs sd > 0"},        {"uniform", {0.7, 0.4}, 2, "needs max > min"},
            {"uniform", {1, 1}, 2, "needs max > min"},        {"triangular", {0, 2, 1}, 2, "min <= mode <= max"},
            {"triangular", {1, 1, 1}, 3, "needs max > min"}, {"normal", {NAN, 1}, 1, "mean is not finite"},
        };
        for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
            cd_dist d;
            char why[256] = "";
            int rc = cd_dist_init(&d, cd_dist_kind_find(bad[i].kind), bad[i].par, why, sizeof why);
            TK_CHECK(rc == bad[i].bad && strstr(why, bad[i].why), "%s refused, parameter %d at fault (got %d): '%s' says '%s'",
                     bad[i].kind, bad[i].bad, rc, why, bad[i].why);
        }
    }
}

/* Latin hypercube: one point per cell in each dimension, inside (0, 1); the same for the same
 * seed, another for another; uniform moments. */
static void test_lhs(void)
{
    enum { N = 1000, D = 5 };
    static double u[N * D], v[N * D], w[N * D];
    int bad = 0, outside = 0;
    double sum = 0.0;
    TK_CHECK(cd_lhs_points(D, N, 7, u) == 0 && cd_lhs_points(D, N, 7, v) == 0 && cd_lhs_points(D, N, 8, w) == 0, "lhs: drawn");
    for (int d = 0; d < D; d++) {
        static char seen[N];
        memset(seen, 0, sizeof seen);
        for (int i = 0; i < N; i++) {
            double x = u[i * D + d];
            outside += !(x > 0.0 && x < 1.0);
            if (x > 0.0 && x < 1.0)
                bad += seen[(int)(x * N)]++ != 0;
            sum += x;
        }
    }
    TK_CHECK(bad == 0 && outside == 0, "lhs: every cell of every dimension holds one point (%d twice, %d outside (0, 1))", bad, outside);
    TK_CHECK(memcmp(u, v, sizeof u) == 0, "lhs: the same seed gives the same points");
    TK_CHECK(memcmp(u, w, sizeof u) != 0, "lhs: another seed gives other points");
    TK_CLOSE(sum / (N * D), 0.5, 0, 1e-3, "lhs: mean of the coordinates");
    TK_CHECK(cd_lhs_points(D, 0, 1, u) != 0, "lhs: n = 0 refused");
}

/* f(x) = sin x1 + a sin^2 x2 + b x3^4 sin x1 on U(-pi, pi)^3 */
static double ishigami(const double *x)
{
    const double a = 7.0, b = 0.1;
    return sin(x[0]) + a * sin(x[1]) * sin(x[1]) + b * pow(x[2], 4) * sin(x[0]);
}

/* The outputs of the Saltelli design on the base points: A = dimensions 0..k-1 of base, B =
 * dimensions k..2k-1, each mapped by map (the inputs from the unit cube). */
static double *design_outputs(int n, int k, const double *base, void (*map)(const double *u, double *x), double (*f)(const double *))
{
    double *a = malloc((size_t)n * k * sizeof *a), *b = malloc((size_t)n * k * sizeof *b);
    double *x = malloc((size_t)n * (k + 2) * k * sizeof *x), *y = malloc((size_t)n * (k + 2) * sizeof *y);
    if (!a || !b || !x || !y) {
        free(a), free(b), free(x), free(y);
        return NULL;
    }
    for (int j = 0; j < n; j++) {
        map(base + (size_t)j * 2 * k, a + (size_t)j * k);
        map(base + (size_t)j * 2 * k + k, b + (size_t)j * k);
    }
    cd_saltelli_design(n, k, a, b, x);
    for (long r = 0; r < (long)n * (k + 2); r++)
        y[r] = f(x + (size_t)r * k);
    free(a), free(b), free(x);
    return y;
}

static void ishigami_map(const double *u, double *x)
{
    for (int i = 0; i < 3; i++)
        x[i] = -PI + 2.0 * PI * u[i];
}

/* The analytic indices (Saltelli et al. 2010, section 4; Sobol' and Levitan 1999). */
static void ishigami_exact(double *s1, double *st)
{
    const double a = 7.0, b = 0.1, p4 = pow(PI, 4), p8 = p4 * p4;
    double v1 = 0.5 * (1.0 + b * p4 / 5.0) * (1.0 + b * p4 / 5.0), v2 = a * a / 8.0, v13 = 8.0 * b * b * p8 / 225.0;
    double v = v1 + v2 + v13;
    s1[0] = v1 / v, s1[1] = v2 / v, s1[2] = 0.0;
    st[0] = (v1 + v13) / v, st[1] = v2 / v, st[2] = v13 / v;
}

static void check_indices(const char *what, const cd_sobol_index *idx, const double *s1, const double *st, int k, double tol)
{
    for (int i = 0; i < k; i++) {
        char name[96];
        snprintf(name, sizeof name, "%s S%d", what, i + 1);
        TK_CLOSE(idx[i].s1, s1[i], 0, tol, name);
        snprintf(name, sizeof name, "%s ST%d", what, i + 1);
        TK_CLOSE(idx[i].st, st[i], 0, tol, name);
        TK_CHECK(idx[i].s1_lo <= idx[i].s1 && idx[i].s1 <= idx[i].s1_hi && idx[i].st_lo <= idx[i].st && idx[i].st <= idx[i].st_hi,
                 "%s input %d: the intervals hold the estimates (S1 %g in [%g, %g], ST %g in [%g, %g])", what, i + 1, idx[i].s1,
                 idx[i].s1_lo, idx[i].s1_hi, idx[i].st, idx[i].st_lo, idx[i].st_hi);
        TK_CHECK(idx[i].s1_lo - tol <= s1[i] && s1[i] <= idx[i].s1_hi + tol && idx[i].st_lo - tol <= st[i] && st[i] <= idx[i].st_hi + tol,
                 "%s input %d: the exact indices within the intervals (widened by %g)", what, i + 1, tol);
        printf("  %s input %d: S1 %.4f [%.4f, %.4f] (exact %.4f), ST %.4f [%.4f, %.4f] (exact %.4f)\n", what, i + 1, idx[i].s1,
               idx[i].s1_lo, idx[i].s1_hi, s1[i], idx[i].st, idx[i].st_lo, idx[i].st_hi, st[i]);
    }
}

/* Ishigami over Sobol' points (N = 2^14, 81920 evaluations) to 0.01, and over a Latin hypercube
 * of the same N to 0.03 (Monte Carlo error: about 1 / sqrt(N) times a few). */
static void test_ishigami(void)
{
    enum { N = 1 << 14, K = 3 };
    static double base[N * 2 * K];
    cd_sobol_index idx[K], again[K];
    double s1[K], st[K], v;
    const char *why = "";
    double *y;
    ishigami_exact(s1, st);
    TK_CLOSE(s1[0], 0.3139, 0, 1e-4, "Ishigami exact S1");
    TK_CLOSE(s1[1], 0.4424, 0, 1e-4, "Ishigami exact S2");
    TK_CLOSE(st[0], 0.5576, 0, 1e-4, "Ishigami exact ST1");
    TK_CLOSE(st[2], 0.2437, 0, 1e-4, "Ishigami exact ST3");
    /* points N .. 2N - 1, as cutdrive uncertainty takes them (a whole block of the sequence) */
    TK_CHECK(cd_sobol_points(2 * K, N, N, base) == 0, "sobol: the base points");
    y = design_outputs(N, K, base, ishigami_map, ishigami);
    TK_CHECK(y && cd_sobol_indices(N, K, y, 1000, 1, idx, &v, &why) == 0, "Ishigami (Sobol'): indices: %s", why);
    check_indices("Ishigami, Sobol' N = 2^14", idx, s1, st, K, 0.01);
    TK_CHECK(y && cd_sobol_indices(N, K, y, 1000, 1, again, NULL, &why) == 0 && memcmp(idx, again, sizeof idx) == 0,
             "Ishigami: the same seed gives the same indices and intervals, bit for bit");
    TK_CHECK(y && cd_sobol_indices(N, K, y, 1000, 2, again, NULL, &why) == 0 && again[0].s1 == idx[0].s1 && again[0].s1_lo != idx[0].s1_lo,
             "Ishigami: another bootstrap seed moves the intervals, not the estimates");
    free(y);
    TK_CHECK(cd_lhs_points(2 * K, N, 11, base) == 0, "lhs: the base points");
    y = design_outputs(N, K, base, ishigami_map, ishigami);
    TK_CHECK(y && cd_sobol_indices(N, K, y, 500, 1, idx, &v, &why) == 0, "Ishigami (LHS): indices: %s", why);
    check_indices("Ishigami, LHS N = 2^14", idx, s1, st, K, 0.03);
    free(y);
}

/* Y = 1 X1 + 2 X2 + 3 X3 + 0 X4, X_i standard normal (through the inverse CDF): S_i = ST_i =
 * c_i^2 / 14, on a mean of 1000 (which the estimator must not lose digits to). */
static const double lin_c[4] = {1, 2, 3, 0};

static double linear(const double *x) { return 1000.0 + lin_c[0] * x[0] + lin_c[1] * x[1] + lin_c[2] * x[2] + lin_c[3] * x[3]; }

static void normal_map(const double *u, double *x)
{
    for (int i = 0; i < 4; i++)
        x[i] = cd_normal_quantile(u[i]);
}

static void test_linear(void)
{
    enum { N = 1 << 12, K = 4 };
    static double base[N * 2 * K];
    cd_sobol_index idx[K];
    double s[K];
    const char *why = "";
    double *y;
    for (int i = 0; i < K; i++)
        s[i] = lin_c[i] * lin_c[i] / 14.0;
    TK_CHECK(cd_sobol_points(2 * K, N, N, base) == 0, "sobol: the base points");
    y = design_outputs(N, K, base, normal_map, linear);
    TK_CHECK(y && cd_sobol_indices(N, K, y, 500, 3, idx, NULL, &why) == 0, "linear: indices: %s", why);
    check_indices("linear, N = 2^12", idx, s, s, K, 0.01);
    free(y);
}

/* Outputs the indices refuse: a constant, a NaN; the design's layout. */
static void test_refusals_and_layout(void)
{
    enum { N = 8, K = 2 };
    double y[N * (K + 2)], a[N * K], b[N * K], x[N * (K + 2) * K];
    cd_sobol_index idx[K];
    const char *why = "";
    int sample = -1;
    for (int r = 0; r < N * (K + 2); r++)
        y[r] = 3.78;
    TK_CHECK(cd_sobol_indices(N, K, y, 10, 1, idx, NULL, &why) != 0 && strstr(why, "no variance") && isnan(idx[0].s1),
             "a constant output: refused (%s), indices NaN", why);
    y[5] = NAN;
    TK_CHECK(cd_sobol_indices(N, K, y, 10, 1, idx, NULL, &why) != 0 && strstr(why, "not finite"), "a NaN output: refused (%s)", why);
    for (int i = 0; i < N * K; i++)
        a[i] = i, b[i] = 100 + i;
    cd_saltelli_design(N, K, a, b, x);
    /* sample 3: A = (6, 7), A_B^(1) = (106, 7), A_B^(2) = (6, 107), B = (106, 107) */
    TK_CHECK(x[(3 * 4 + 0) * 2] == 6 && x[(3 * 4 + 0) * 2 + 1] == 7 && x[(3 * 4 + 1) * 2] == 106 && x[(3 * 4 + 1) * 2 + 1] == 7 &&
                 x[(3 * 4 + 2) * 2] == 6 && x[(3 * 4 + 2) * 2 + 1] == 107 && x[(3 * 4 + 3) * 2] == 106 && x[(3 * 4 + 3) * 2 + 1] == 107,
             "the design: A, A_B^(1), A_B^(2), B for each sample");
    TK_CHECK(cd_saltelli_matrix(13, K, &sample) == 1 && sample == 3, "run 13 is sample 3's A_B^(1)");
    TK_CHECK(cd_saltelli_runs(64, 3, 100000) == 320 && cd_saltelli_runs(50000, 3, 100000) == -1, "n (k + 2) runs, capped");
}

/* 1..10: mean 5.5, std 3.0277, p5 1.45, p50 5.5, p95 9.55, ci95 t(0.975, 9) std / sqrt(10);
 * Student's t against its table. */
static void test_describe(void)
{
    static const struct { int dof; double t; } table[] = {{1, 12.7062}, {2, 4.3027}, {3, 3.1824}, {5, 2.5706},
                                                         {10, 2.2281}, {30, 2.0423}, {100, 1.9840}};
    double x[10];
    cd_description d;
    for (int i = 0; i < 10; i++)
        x[i] = 10 - i;
    TK_CHECK(cd_describe(x, 10, &d) == 0 && d.n == 10, "describe 1..10");
    TK_CLOSE(d.mean, 5.5, 1e-15, 0, "mean of 1..10");
    TK_CLOSE(d.std, 3.0276503540974917, 1e-14, 0, "std of 1..10");
    TK_CLOSE(d.p5, 1.45, 1e-14, 0, "p5 of 1..10 (type 7)");
    TK_CLOSE(d.p50, 5.5, 1e-14, 0, "p50 of 1..10");
    TK_CLOSE(d.p95, 9.55, 1e-14, 0, "p95 of 1..10");
    TK_CHECK(d.min == 1 && d.max == 10, "min and max of 1..10");
    TK_CLOSE(d.ci95, 2.2621571627 * 3.0276503540974917 / sqrt(10.0), 1e-4, 0, "ci95 of 1..10");
    for (size_t i = 0; i < sizeof table / sizeof table[0]; i++) {
        char what[64];
        snprintf(what, sizeof what, "t(0.975, %d)", table[i].dof);
        TK_CLOSE(cd_t975(table[i].dof), table[i].t, 2e-3, 0, what);
    }
    TK_CHECK(cd_describe(x, 1, &d) == 0 && d.mean == 10 && isnan(d.std) && isnan(d.ci95), "one value: mean, no std or ci95");
    x[3] = NAN;
    TK_CHECK(cd_describe(x, 10, &d) != 0 && isnan(d.mean), "a NaN in the sample: refused");
}

int main(void)
{
    test_sobol_published();
    test_sobol_nets();
    test_normal_quantile();
    test_distributions();
    test_lhs();
    test_ishigami();
    test_linear();
    test_refusals_and_layout();
    test_describe();
    return tk_finish();
}

/* fast_kernels: SUNDIALS vector, matrix and dense LU kernels compiled with the project's flags
 * (see fast_kernels.h).
 *
 * Every operation reproduces SUNDIALS 6.4.1's serial / dense implementation operation for
 * operation: the same special cases (N_VLinearSum's a == b case computes a*(x+y), not a*x+b*y),
 * the same summation order (i = 0 upward, one accumulator) and the same LU elimination order as
 * SUNDlsMat_denseGETRF/GETRS. With the project's ISO C mode (no FP contraction) the results are
 * therefore bitwise those of SUNDIALS, which tests/test_fast_kernels.c checks.
 *
 * Vectorisation: gcc -O2 uses the "very cheap" vectoriser cost model, which never adds run-time
 * alias checks, so a plain z[i] = x[i] + y[i] loop over possibly aliasing pointers stays scalar.
 * The elementwise loops below therefore work in blocks of four elements whose loads all precede
 * their stores (CD_MAP1/CD_MAP2); gcc vectorises such a block without alias checks, and exact
 * aliasing (z == x or z == y, the only kind SUNDIALS vectors have) gives the same result as the
 * scalar loop. Reductions stay scalar: vectorising them would reorder the sums.
 *
 * Allocation happens only when objects are created (matrix, its clones, linear solver).
 */
#include "fast_kernels.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <sundials/sundials_math.h>
#include <sunmatrix/sunmatrix_dense.h>

typedef sunrealtype real;

#define ZERO   SUN_RCONST(0.0)
#define HALF   SUN_RCONST(0.5)
#define ONE    SUN_RCONST(1.0)
#define ONEPT5 SUN_RCONST(1.5)

/* ---------------------------------------------------------------------------------------------
 * Elementwise loop skeletons. OP is the name of a function-like macro; it may use variables of
 * the calling function (coefficients). x/y may equal z, but must not overlap it partially.
 * ------------------------------------------------------------------------------------------- */

#define CD_MAP1(n, xp, zp, OP)                                                                    \
    do {                                                                                          \
        const real *cdx_ = (xp);                                                                  \
        real *cdz_ = (zp);                                                                        \
        sunindextype cdn_ = (n), cdi_ = 0;                                                        \
        for (; cdi_ + 4 <= cdn_; cdi_ += 4) {                                                     \
            real cdx0_ = cdx_[cdi_], cdx1_ = cdx_[cdi_ + 1];                                      \
            real cdx2_ = cdx_[cdi_ + 2], cdx3_ = cdx_[cdi_ + 3];                                  \
            cdz_[cdi_] = OP(cdx0_);                                                               \
            cdz_[cdi_ + 1] = OP(cdx1_);                                                           \
            cdz_[cdi_ + 2] = OP(cdx2_);                                                           \
            cdz_[cdi_ + 3] = OP(cdx3_);                                                           \
        }                                                                                         \
        for (; cdi_ < cdn_; cdi_++)                                                               \
            cdz_[cdi_] = OP(cdx_[cdi_]);                                                          \
    } while (0)

#define CD_MAP2(n, xp, yp, zp, OP)                                                                \
    do {                                                                                          \
        const real *cdx_ = (xp), *cdy_ = (yp);                                                    \
        real *cdz_ = (zp);                                                                        \
        sunindextype cdn_ = (n), cdi_ = 0;                                                        \
        for (; cdi_ + 4 <= cdn_; cdi_ += 4) {                                                     \
            real cdx0_ = cdx_[cdi_], cdx1_ = cdx_[cdi_ + 1];                                      \
            real cdx2_ = cdx_[cdi_ + 2], cdx3_ = cdx_[cdi_ + 3];                                  \
            real cdy0_ = cdy_[cdi_], cdy1_ = cdy_[cdi_ + 1];                                      \
            real cdy2_ = cdy_[cdi_ + 2], cdy3_ = cdy_[cdi_ + 3];                                  \
            cdz_[cdi_] = OP(cdx0_, cdy0_);                                                        \
            cdz_[cdi_ + 1] = OP(cdx1_, cdy1_);                                                    \
            cdz_[cdi_ + 2] = OP(cdx2_, cdy2_);                                                    \
            cdz_[cdi_ + 3] = OP(cdx3_, cdy3_);                                                    \
        }                                                                                         \
        for (; cdi_ < cdn_; cdi_++)                                                               \
            cdz_[cdi_] = OP(cdx_[cdi_], cdy_[cdi_]);                                              \
    } while (0)

/* ---------------------------------------------------------------------------------------------
 * Pointer-level kernels (each is one of SUNDIALS' serial loops)
 * ------------------------------------------------------------------------------------------- */

#define OP_COPY(u)        (u)
#define OP_NEG(u)         (-(u))
#define OP_SCALE(u)       (c * (u))
#define OP_SUM(u, v)      ((u) + (v))
#define OP_DIFF(u, v)     ((u) - (v))
#define OP_LIN1(u, v)     ((c * (u)) + (v))
#define OP_LIN2(u, v)     ((c * (u)) - (v))
#define OP_SCSUM(u, v)    (c * ((u) + (v)))
#define OP_SCDIFF(u, v)   (c * ((u) - (v)))
#define OP_LIN(u, v)      ((a * (u)) + (b * (v)))
#define OP_AXPY_P1(u, v)  ((v) + (u))         /* y += x     */
#define OP_AXPY_M1(u, v)  ((v) - (u))         /* y -= x     */
#define OP_AXPY(u, v)     ((v) + (c * (u)))   /* y += c*x   */
#define OP_AXPBY(u, v)    ((c * (u)) + (v))   /* z = c*x + y (SUNDIALS writes a[i]*xd[j] + yd[j]) */

static void k_scale(sunindextype n, real c, const real *x, real *z)
{
    CD_MAP1(n, x, z, OP_SCALE);
}

/* y <- c*x + y as SUNDIALS' Vaxpy_Serial (special cases c = 1 and c = -1) */
static void k_axpy(sunindextype n, real c, const real *x, real *y)
{
    if (c == ONE)
        CD_MAP2(n, x, y, y, OP_AXPY_P1);
    else if (c == -ONE)
        CD_MAP2(n, x, y, y, OP_AXPY_M1);
    else
        CD_MAP2(n, x, y, y, OP_AXPY);
}

/* y <- y + c*x without special cases (the loops of the fused operations) */
static void k_addscaled(sunindextype n, real c, const real *x, real *y)
{
    CD_MAP2(n, x, y, y, OP_AXPY);
}

/* N_VLinearSum_Serial on data: z = a*x + b*y, with its case analysis; z_is_x / z_is_y say
 * whether the output vector is the input vector (SUNDIALS compares the N_Vector handles). */
static void k_linearsum(sunindextype n, real a, const real *x, real b, const real *y, real *z,
                        int z_is_x, int z_is_y)
{
    const real *v1, *v2;
    real c;
    int test;

    if (b == ONE && z_is_y) { /* y <- a*x + y */
        k_axpy(n, a, x, z);
        return;
    }
    if (a == ONE && z_is_x) { /* x <- b*y + x */
        k_axpy(n, b, y, z);
        return;
    }
    if (a == ONE && b == ONE) {
        CD_MAP2(n, x, y, z, OP_SUM);
        return;
    }
    if ((test = (a == ONE && b == -ONE)) || (a == -ONE && b == ONE)) {
        v1 = test ? y : x;
        v2 = test ? x : y;
        CD_MAP2(n, v2, v1, z, OP_DIFF);
        return;
    }
    if ((test = (a == ONE)) || (b == ONE)) {
        c = test ? b : a;
        v1 = test ? y : x;
        v2 = test ? x : y;
        CD_MAP2(n, v1, v2, z, OP_LIN1);
        return;
    }
    if ((test = (a == -ONE)) || (b == -ONE)) {
        c = test ? b : a;
        v1 = test ? y : x;
        v2 = test ? x : y;
        CD_MAP2(n, v1, v2, z, OP_LIN2);
        return;
    }
    if (a == b) {
        c = a;
        CD_MAP2(n, x, y, z, OP_SCSUM);
        return;
    }
    if (a == -b) {
        c = a;
        CD_MAP2(n, x, y, z, OP_SCDIFF);
        return;
    }
    CD_MAP2(n, x, y, z, OP_LIN);
}

/* sum_i (x_i w_i)^2 [over id_i > 0], summed from i = 0 upward */
static real k_wsqrsum(sunindextype n, const real *x, const real *w)
{
    real sum = ZERO;
    for (sunindextype i = 0; i < n; i++) {
        real p = x[i] * w[i];
        sum += p * p;
    }
    return sum;
}

static real k_wsqrsum_mask(sunindextype n, const real *x, const real *w, const real *id)
{
    real sum = ZERO;
    for (sunindextype i = 0; i < n; i++) {
        if (id[i] > ZERO) {
            real p = x[i] * w[i];
            sum += p * p;
        }
    }
    return sum;
}

static real k_dot(sunindextype n, const real *x, const real *y)
{
    real sum = ZERO;
    for (sunindextype i = 0; i < n; i++)
        sum += x[i] * y[i];
    return sum;
}

/* ---------------------------------------------------------------------------------------------
 * Standard vector operations
 * ------------------------------------------------------------------------------------------- */

static void fv_linearsum(real a, N_Vector x, real b, N_Vector y, N_Vector z)
{
    k_linearsum(NV_LENGTH_S(x), a, NV_DATA_S(x), b, NV_DATA_S(y), NV_DATA_S(z), z == x, z == y);
}

static void fv_const(real c, N_Vector z)
{
    real *zd = NV_DATA_S(z);
    sunindextype n = NV_LENGTH_S(z);
    for (sunindextype i = 0; i < n; i++)
        zd[i] = c;
}

static void fv_prod(N_Vector x, N_Vector y, N_Vector z)
{
#define OP_PROD(u, v) ((u) * (v))
    CD_MAP2(NV_LENGTH_S(x), NV_DATA_S(x), NV_DATA_S(y), NV_DATA_S(z), OP_PROD);
}

static void fv_div(N_Vector x, N_Vector y, N_Vector z)
{
#define OP_DIV(u, v) ((u) / (v))
    CD_MAP2(NV_LENGTH_S(x), NV_DATA_S(x), NV_DATA_S(y), NV_DATA_S(z), OP_DIV);
}

static void fv_scale(real c, N_Vector x, N_Vector z)
{
    /* N_VScale_Serial tests the handles (z == x); equal handles imply equal data */
    if (z == x)
        k_scale(NV_LENGTH_S(x), c, NV_DATA_S(x), NV_DATA_S(z));
    else if (c == ONE)
        CD_MAP1(NV_LENGTH_S(x), NV_DATA_S(x), NV_DATA_S(z), OP_COPY);
    else if (c == -ONE)
        CD_MAP1(NV_LENGTH_S(x), NV_DATA_S(x), NV_DATA_S(z), OP_NEG);
    else
        k_scale(NV_LENGTH_S(x), c, NV_DATA_S(x), NV_DATA_S(z));
}

static void fv_abs(N_Vector x, N_Vector z)
{
#define OP_ABS(u) SUNRabs(u)
    CD_MAP1(NV_LENGTH_S(x), NV_DATA_S(x), NV_DATA_S(z), OP_ABS);
}

static void fv_inv(N_Vector x, N_Vector z)
{
#define OP_INV(u) (ONE / (u))
    CD_MAP1(NV_LENGTH_S(x), NV_DATA_S(x), NV_DATA_S(z), OP_INV);
}

static void fv_addconst(N_Vector x, real b, N_Vector z)
{
#define OP_ADDC(u) ((u) + b)
    CD_MAP1(NV_LENGTH_S(x), NV_DATA_S(x), NV_DATA_S(z), OP_ADDC);
}

static real fv_dotprod(N_Vector x, N_Vector y)
{
    return k_dot(NV_LENGTH_S(x), NV_DATA_S(x), NV_DATA_S(y));
}

static real fv_maxnorm(N_Vector x)
{
    const real *xd = NV_DATA_S(x);
    sunindextype n = NV_LENGTH_S(x);
    real max = ZERO;
    for (sunindextype i = 0; i < n; i++) {
        real v = SUNRabs(xd[i]);
        if (v > max)
            max = v;
    }
    return max;
}

static real fv_wsqrsum(N_Vector x, N_Vector w)
{
    return k_wsqrsum(NV_LENGTH_S(x), NV_DATA_S(x), NV_DATA_S(w));
}

static real fv_wsqrsummask(N_Vector x, N_Vector w, N_Vector id)
{
    return k_wsqrsum_mask(NV_LENGTH_S(x), NV_DATA_S(x), NV_DATA_S(w), NV_DATA_S(id));
}

static real fv_wrmsnorm(N_Vector x, N_Vector w)
{
    real s = fv_wsqrsum(x, w) / NV_LENGTH_S(x);
    return SUNRsqrt(s);
}

static real fv_wrmsnormmask(N_Vector x, N_Vector w, N_Vector id)
{
    real s = fv_wsqrsummask(x, w, id) / NV_LENGTH_S(x);
    return SUNRsqrt(s);
}

static real fv_min(N_Vector x)
{
    const real *xd = NV_DATA_S(x);
    sunindextype n = NV_LENGTH_S(x);
    real min = xd[0];
    for (sunindextype i = 1; i < n; i++)
        if (xd[i] < min)
            min = xd[i];
    return min;
}

static real fv_wl2norm(N_Vector x, N_Vector w)
{
    real s = fv_wsqrsum(x, w);
    return SUNRsqrt(s);
}

static real fv_l1norm(N_Vector x)
{
    const real *xd = NV_DATA_S(x);
    sunindextype n = NV_LENGTH_S(x);
    real sum = ZERO;
    for (sunindextype i = 0; i < n; i++)
        sum += SUNRabs(xd[i]);
    return sum;
}

static void fv_compare(real c, N_Vector x, N_Vector z)
{
#define OP_CMP(u) ((SUNRabs(u) >= c) ? ONE : ZERO)
    CD_MAP1(NV_LENGTH_S(x), NV_DATA_S(x), NV_DATA_S(z), OP_CMP);
}

static sunbooleantype fv_invtest(N_Vector x, N_Vector z)
{
    const real *xd = NV_DATA_S(x);
    real *zd = NV_DATA_S(z);
    sunindextype n = NV_LENGTH_S(x);
    sunbooleantype no_zero = SUNTRUE;
    for (sunindextype i = 0; i < n; i++) {
        if (xd[i] == ZERO)
            no_zero = SUNFALSE;
        else
            zd[i] = ONE / xd[i];
    }
    return no_zero;
}

static sunbooleantype fv_constrmask(N_Vector c, N_Vector x, N_Vector m)
{
    const real *cd = NV_DATA_S(c), *xd = NV_DATA_S(x);
    real *md = NV_DATA_S(m);
    sunindextype n = NV_LENGTH_S(x);
    int violated = 0;
    for (sunindextype i = 0; i < n; i++) {
        real ci = cd[i], xc;
        md[i] = ZERO;
        if (ci == ZERO)
            continue;
        xc = xd[i] * ci;
        if ((SUNRabs(ci) > ONEPT5 && xc <= ZERO) || (SUNRabs(ci) > HALF && xc < ZERO)) {
            md[i] = ONE;
            violated = 1;
        }
    }
    return violated ? SUNFALSE : SUNTRUE;
}

static real fv_minquotient(N_Vector num, N_Vector denom)
{
    const real *nd = NV_DATA_S(num), *dd = NV_DATA_S(denom);
    sunindextype n = NV_LENGTH_S(num);
    int first = 1;
    real min = SUN_BIG_REAL;
    for (sunindextype i = 0; i < n; i++) {
        real q;
        if (dd[i] == ZERO)
            continue;
        q = nd[i] / dd[i];
        if (first) {
            min = q;
            first = 0;
        } else {
            min = SUNMIN(min, q);
        }
    }
    return min;
}

/* ---------------------------------------------------------------------------------------------
 * Fused vector operations
 * ------------------------------------------------------------------------------------------- */

/* z = sum_i c[i] X_i for nsum >= 3, where X_i = Xf[i] (flat array) or Xc[i][j] (column j of a
 * vector-array argument); SUNDIALS' i-outer loop order is kept, which matters only when z is
 * one of the X_i with i > 0. */
static void k_lincomb3(int nsum, const real *c, N_Vector *Xf, N_Vector **Xc, int j, N_Vector z)
{
    sunindextype n = NV_LENGTH_S(z);
    real *zd = NV_DATA_S(z);
    N_Vector x0 = Xf ? Xf[0] : Xc[0][j];

    if (x0 == z) {
        if (c[0] != ONE)
            k_scale(n, c[0], zd, zd);
    } else {
        k_scale(n, c[0], NV_DATA_S(x0), zd);
    }
    for (int i = 1; i < nsum; i++) {
        N_Vector xi = Xf ? Xf[i] : Xc[i][j]; /* (NV_DATA_S does not parenthesise its argument) */
        k_addscaled(n, c[i], NV_DATA_S(xi), zd);
    }
}

/* z = c0 x0 + c1 x1 + c2 x2 (+ c3 x3) in one pass, for z none of the x: the sums in k_lincomb3's
 * order (a scaled first term, then each further term added), so the result is bitwise the
 * same, with one store per element instead of one per term. CVodeGetDky's interpolation at
 * every output sample (BDF order 2 and 3) is this case. */
static void k_lincomb_fused(sunindextype n, const real *c, const real *restrict x0, const real *restrict x1,
                            const real *restrict x2, const real *restrict x3, real *restrict z)
{
    real c0 = c[0], c1 = c[1], c2 = c[2], c3 = x3 ? c[3] : ZERO;
    sunindextype i = 0;
#define LC3(k) (((c0 * x0[k]) + (c1 * x1[k])) + (c2 * x2[k]))
    if (x3) { /* blocks of four, as CD_MAP2, so that gcc -O2 vectorises them */
        for (; i + 4 <= n; i += 4) {
            real a0 = LC3(i) + (c3 * x3[i]), a1 = LC3(i + 1) + (c3 * x3[i + 1]);
            real a2 = LC3(i + 2) + (c3 * x3[i + 2]), a3 = LC3(i + 3) + (c3 * x3[i + 3]);
            z[i] = a0, z[i + 1] = a1, z[i + 2] = a2, z[i + 3] = a3;
        }
        for (; i < n; i++)
            z[i] = LC3(i) + (c3 * x3[i]);
    } else {
        for (; i + 4 <= n; i += 4) {
            real a0 = LC3(i), a1 = LC3(i + 1), a2 = LC3(i + 2), a3 = LC3(i + 3);
            z[i] = a0, z[i + 1] = a1, z[i + 2] = a2, z[i + 3] = a3;
        }
        for (; i < n; i++)
            z[i] = LC3(i);
    }
#undef LC3
}

static int fv_linearcombination(int nvec, real *c, N_Vector *X, N_Vector z)
{
    if (nvec < 1)
        return -1;
    if (nvec == 1) {
        fv_scale(c[0], X[0], z);
        return 0;
    }
    if (nvec == 2) {
        fv_linearsum(c[0], X[0], c[1], X[1], z);
        return 0;
    }
    if (nvec <= 4 && X[0] != z && X[1] != z && X[2] != z && (nvec == 3 || X[3] != z)) {
        k_lincomb_fused(NV_LENGTH_S(z), c, NV_DATA_S(X[0]), NV_DATA_S(X[1]), NV_DATA_S(X[2]),
                        nvec == 4 ? NV_DATA_S(X[3]) : NULL, NV_DATA_S(z));
        return 0;
    }
    k_lincomb3(nvec, c, X, NULL, 0, z);
    return 0;
}

static int fv_scaleaddmulti(int nvec, real *a, N_Vector x, N_Vector *Y, N_Vector *Z)
{
    sunindextype n = NV_LENGTH_S(x);
    const real *xd = NV_DATA_S(x);
    if (nvec < 1)
        return -1;
    if (nvec == 1) {
        fv_linearsum(a[0], x, ONE, Y[0], Z[0]);
        return 0;
    }
    for (int i = 0; i < nvec; i++) {
        real c = a[i];
        if (Y == Z)
            CD_MAP2(n, xd, NV_DATA_S(Y[i]), NV_DATA_S(Y[i]), OP_AXPY);
        else
            CD_MAP2(n, xd, NV_DATA_S(Y[i]), NV_DATA_S(Z[i]), OP_AXPBY);
    }
    return 0;
}

static int fv_dotprodmulti(int nvec, N_Vector x, N_Vector *Y, real *dotprods)
{
    sunindextype n = NV_LENGTH_S(x);
    const real *xd = NV_DATA_S(x);
    if (nvec < 1)
        return -1;
    for (int i = 0; i < nvec; i++)
        dotprods[i] = k_dot(n, xd, NV_DATA_S(Y[i]));
    return 0;
}

/* ---------------------------------------------------------------------------------------------
 * Vector array operations
 * ------------------------------------------------------------------------------------------- */

static int fv_linearsumvectorarray(int nvec, real a, N_Vector *X, real b, N_Vector *Y, N_Vector *Z)
{
    if (nvec < 1)
        return -1;
    if (nvec == 1) {
        fv_linearsum(a, X[0], b, Y[0], Z[0]);
        return 0;
    }
    /* SUNDIALS tests the arrays (Z == Y, Z == X) instead of the vectors; when only some vectors
     * coincide its other branches give the same values, so the per-vector case analysis of
     * N_VLinearSum_Serial, fed with the array tests, reproduces it exactly. */
    for (int i = 0; i < nvec; i++)
        k_linearsum(NV_LENGTH_S(Z[0]), a, NV_DATA_S(X[i]), b, NV_DATA_S(Y[i]), NV_DATA_S(Z[i]),
                    Z == X, Z == Y);
    return 0;
}

static int fv_scalevectorarray(int nvec, real *c, N_Vector *X, N_Vector *Z)
{
    if (nvec < 1)
        return -1;
    if (nvec == 1) {
        fv_scale(c[0], X[0], Z[0]);
        return 0;
    }
    for (int i = 0; i < nvec; i++)
        k_scale(NV_LENGTH_S(Z[0]), c[i], NV_DATA_S(X[i]), NV_DATA_S(Z[i]));
    return 0;
}

static int fv_constvectorarray(int nvec, real c, N_Vector *Z)
{
    if (nvec < 1)
        return -1;
    for (int i = 0; i < nvec; i++)
        fv_const(c, Z[i]);
    return 0;
}

static int fv_wrmsnormvectorarray(int nvec, N_Vector *X, N_Vector *W, real *nrm)
{
    sunindextype n;
    if (nvec < 1)
        return -1;
    n = NV_LENGTH_S(X[0]);
    for (int i = 0; i < nvec; i++) {
        real s = k_wsqrsum(n, NV_DATA_S(X[i]), NV_DATA_S(W[i])) / n;
        nrm[i] = SUNRsqrt(s);
    }
    return 0;
}

static int fv_wrmsnormmaskvectorarray(int nvec, N_Vector *X, N_Vector *W, N_Vector id, real *nrm)
{
    sunindextype n;
    if (nvec < 1)
        return -1;
    n = NV_LENGTH_S(X[0]);
    for (int i = 0; i < nvec; i++) {
        real s = k_wsqrsum_mask(n, NV_DATA_S(X[i]), NV_DATA_S(W[i]), NV_DATA_S(id)) / n;
        nrm[i] = SUNRsqrt(s);
    }
    return 0;
}

static int fv_scaleaddmultivectorarray(int nvec, int nsum, real *a, N_Vector *X, N_Vector **Y,
                                       N_Vector **Z)
{
    sunindextype n;
    if (nvec < 1 || nsum < 1)
        return -1;
    if (nvec == 1 && nsum == 1) {
        fv_linearsum(a[0], X[0], ONE, Y[0][0], Z[0][0]);
        return 0;
    }
    if (nvec > 1 && nsum == 1)
        return fv_linearsumvectorarray(nvec, a[0], X, ONE, Y[0], Z[0]);

    /* nvec == 1 (SUNDIALS calls N_VScaleAddMulti on freshly gathered, hence distinct, arrays:
     * Z = a*x + Y) or the general case (Y == Z: Y += a*x, else Z = a*x + Y) */
    n = NV_LENGTH_S(X[0]);
    for (int i = 0; i < nvec; i++) {
        const real *xd = NV_DATA_S(X[i]);
        for (int j = 0; j < nsum; j++) {
            real c = a[j];
            if (nvec > 1 && Y == Z)
                CD_MAP2(n, xd, NV_DATA_S(Y[j][i]), NV_DATA_S(Y[j][i]), OP_AXPY);
            else
                CD_MAP2(n, xd, NV_DATA_S(Y[j][i]), NV_DATA_S(Z[j][i]), OP_AXPBY);
        }
    }
    return 0;
}

static int fv_linearcombinationvectorarray(int nvec, int nsum, real *c, N_Vector **X, N_Vector *Z)
{
    if (nvec < 1 || nsum < 1)
        return -1;
    if (nvec == 1) {
        if (nsum == 1)
            fv_scale(c[0], X[0][0], Z[0]);
        else if (nsum == 2)
            fv_linearsum(c[0], X[0][0], c[1], X[1][0], Z[0]);
        else
            k_lincomb3(nsum, c, NULL, X, 0, Z[0]);
        return 0;
    }
    if (nsum == 1) { /* N_VScaleVectorArray with c[0] for every vector (nvec > 1) */
        for (int j = 0; j < nvec; j++)
            k_scale(NV_LENGTH_S(Z[0]), c[0], NV_DATA_S(X[0][j]), NV_DATA_S(Z[j]));
        return 0;
    }
    if (nsum == 2)
        return fv_linearsumvectorarray(nvec, c[0], X[0], c[1], X[1], Z);
    /* SUNDIALS tests X[0] == Z (the arrays); testing each X[0][j] == Z[j] instead gives the same
     * values (scaling in place or z = c0*x0 on the same data). */
    for (int j = 0; j < nvec; j++)
        k_lincomb3(nsum, c, NULL, X, j, Z[j]);
    return 0;
}

int cd_fast_nvector_install(N_Vector v)
{
    N_Vector_Ops ops;
    if (!v || !v->ops || !v->content || !v->ops->nvgetvectorid)
        return -1;
    if (N_VGetVectorID(v) != SUNDIALS_NVEC_SERIAL)
        return -1;
    ops = v->ops;

    ops->nvlinearsum = fv_linearsum;
    ops->nvconst = fv_const;
    ops->nvprod = fv_prod;
    ops->nvdiv = fv_div;
    ops->nvscale = fv_scale;
    ops->nvabs = fv_abs;
    ops->nvinv = fv_inv;
    ops->nvaddconst = fv_addconst;
    ops->nvdotprod = fv_dotprod;
    ops->nvmaxnorm = fv_maxnorm;
    ops->nvwrmsnorm = fv_wrmsnorm;
    ops->nvwrmsnormmask = fv_wrmsnormmask;
    ops->nvmin = fv_min;
    ops->nvwl2norm = fv_wl2norm;
    ops->nvl1norm = fv_l1norm;
    ops->nvcompare = fv_compare;
    ops->nvinvtest = fv_invtest;
    ops->nvconstrmask = fv_constrmask;
    ops->nvminquotient = fv_minquotient;

    ops->nvlinearcombination = fv_linearcombination;
    ops->nvscaleaddmulti = fv_scaleaddmulti;
    ops->nvdotprodmulti = fv_dotprodmulti;

    ops->nvlinearsumvectorarray = fv_linearsumvectorarray;
    ops->nvscalevectorarray = fv_scalevectorarray;
    ops->nvconstvectorarray = fv_constvectorarray;
    ops->nvwrmsnormvectorarray = fv_wrmsnormvectorarray;
    ops->nvwrmsnormmaskvectorarray = fv_wrmsnormmaskvectorarray;
    ops->nvscaleaddmultivectorarray = fv_scaleaddmultivectorarray;
    ops->nvlinearcombinationvectorarray = fv_linearcombinationvectorarray;

    /* local reductions (serial: the same as the global ones, as in nvector_serial) */
    ops->nvdotprodlocal = fv_dotprod;
    ops->nvmaxnormlocal = fv_maxnorm;
    ops->nvminlocal = fv_min;
    ops->nvl1normlocal = fv_l1norm;
    ops->nvinvtestlocal = fv_invtest;
    ops->nvconstrmasklocal = fv_constrmask;
    ops->nvminquotientlocal = fv_minquotient;
    ops->nvwsqrsumlocal = fv_wsqrsum;
    ops->nvwsqrsummasklocal = fv_wsqrsummask;
    ops->nvdotprodmultilocal = fv_dotprodmulti;
    return 0;
}

/* ---------------------------------------------------------------------------------------------
 * Dense matrix operations (content: SUNDIALS' dense layout, column-major, ldata = M*N)
 * ------------------------------------------------------------------------------------------- */

static int fm_same_shape(SUNMatrix A, SUNMatrix B)
{
    return SUNMatGetID(B) == SUNMATRIX_DENSE && SM_ROWS_D(A) == SM_ROWS_D(B) &&
           SM_COLUMNS_D(A) == SM_COLUMNS_D(B);
}

/* SUNMatClone_Dense builds the clone with SUNDenseMatrix, i.e. with SUNDIALS' own ops, so the
 * clone (CVLS's saved Jacobian) gets this matrix's ops table copied onto it. */
static SUNMatrix fm_clone(SUNMatrix A)
{
    SUNMatrix B = SUNMatClone_Dense(A);
    if (B && SUNMatCopyOps(A, B) != 0) {
        SUNMatDestroy(B);
        return NULL;
    }
    return B;
}

static int fm_zero(SUNMatrix A)
{
    real *d = SM_DATA_D(A);
    sunindextype n = SM_LDATA_D(A);
    for (sunindextype i = 0; i < n; i++)
        d[i] = ZERO;
    return SUNMAT_SUCCESS;
}

static int fm_copy(SUNMatrix A, SUNMatrix B)
{
    if (!fm_same_shape(A, B))
        return SUNMAT_ILL_INPUT;
    if (SM_DATA_D(B) != SM_DATA_D(A))
        memcpy(SM_DATA_D(B), SM_DATA_D(A),
               (size_t)SM_ROWS_D(A) * (size_t)SM_COLUMNS_D(A) * sizeof(real));
    return SUNMAT_SUCCESS;
}

/* A = c*A + B */
static int fm_scaleadd(real c, SUNMatrix A, SUNMatrix B)
{
    if (!fm_same_shape(A, B))
        return SUNMAT_ILL_INPUT;
    CD_MAP2(SM_ROWS_D(A) * SM_COLUMNS_D(A), SM_DATA_D(A), SM_DATA_D(B), SM_DATA_D(A), OP_LIN1);
    return SUNMAT_SUCCESS;
}

/* A = c*A + I (SUNDIALS: a_ij *= c, then a_jj += 1) */
static int fm_scaleaddi(real c, SUNMatrix A)
{
    sunindextype m = SM_ROWS_D(A), n = SM_COLUMNS_D(A);
    for (sunindextype j = 0; j < n; j++) {
        real *col = SM_COLUMN_D(A, j);
        k_scale(m, c, col, col);
        if (j < m)
            col[j] += ONE;
    }
    return SUNMAT_SUCCESS;
}

/* y = A x, accumulated column by column from j = 0 as SUNMatMatvec_Dense */
static int fm_matvec(SUNMatrix A, N_Vector x, N_Vector y)
{
    sunindextype m = SM_ROWS_D(A), n = SM_COLUMNS_D(A);
    real *xd, *yd;
    if (!x->ops->nvgetarraypointer || !y->ops->nvgetarraypointer ||
        N_VGetLength(x) != n || N_VGetLength(y) != m)
        return SUNMAT_ILL_INPUT;
    xd = N_VGetArrayPointer(x);
    yd = N_VGetArrayPointer(y);
    if (!xd || !yd || xd == yd)
        return SUNMAT_MEM_FAIL;
    for (sunindextype i = 0; i < m; i++)
        yd[i] = ZERO;
    for (sunindextype j = 0; j < n; j++) {
        real c = xd[j];
        CD_MAP2(m, SM_COLUMN_D(A, j), yd, yd, OP_AXPY);
    }
    return SUNMAT_SUCCESS;
}

static void fm_install(SUNMatrix A)
{
    A->ops->clone = fm_clone;
    A->ops->zero = fm_zero;
    A->ops->copy = fm_copy;
    A->ops->scaleadd = fm_scaleadd;
    A->ops->scaleaddi = fm_scaleaddi;
    A->ops->matvec = fm_matvec;
}

SUNMatrix cd_fast_dense_matrix(sunindextype n, SUNContext ctx)
{
    SUNMatrix A;
    if (n <= 0)
        return NULL;
    A = SUNDenseMatrix(n, n, ctx);
    if (A)
        fm_install(A);
    return A;
}

/* ---------------------------------------------------------------------------------------------
 * Dense LU linear solver
 * ------------------------------------------------------------------------------------------- */

typedef struct {
    sunindextype n;
    sunindextype last_flag;
    sunindextype pivots[]; /* n entries */
} FastLU;

#define LU(S) ((FastLU *)(S)->content)

/* LU factorisation with partial pivoting (rows), in place, right-looking and column-oriented:
 * SUNDlsMat_denseGETRF's algorithm and operation order. Returns 0, or k+1 when the pivot of
 * elimination step k is zero. */
sunindextype cd_fast_dense_getrf(real **a, sunindextype m, sunindextype n, sunindextype *p)
{
    for (sunindextype k = 0; k < n; k++) {
        real *col_k = a[k], amax, mult;
        sunindextype l = k;
        amax = SUNRabs(col_k[k]);
        for (sunindextype i = k + 1; i < m; i++) {
            real v = SUNRabs(col_k[i]);
            if (v > amax) {
                amax = v;
                l = i;
            }
        }
        p[k] = l;
        if (col_k[l] == ZERO)
            return k + 1;
        if (l != k) {
            for (sunindextype j = 0; j < n; j++) {
                real t = a[j][l];
                a[j][l] = a[j][k];
                a[j][k] = t;
            }
        }
        mult = ONE / col_k[k];
        k_scale(m - k - 1, mult, col_k + k + 1, col_k + k + 1);
        for (sunindextype j = k + 1; j < n; j++) {
            real *col_j = a[j];
            real c = col_j[k];
#define OP_ELIM_LU(u, v) ((v) - (c * (u))) /* col_j[i] -= a_kj * col_k[i] */
            if (c != ZERO)
                CD_MAP2(m - k - 1, col_k + k + 1, col_j + k + 1, col_j + k + 1, OP_ELIM_LU);
        }
    }
    return 0;
}

/* Solves with the factors from cd_fast_dense_getrf, in place in b (SUNDlsMat_denseGETRS's order) */
void cd_fast_dense_getrs(real **a, sunindextype n, const sunindextype *p, real *b)
{
    for (sunindextype k = 0; k < n; k++) {
        sunindextype pk = p[k];
        if (pk != k) {
            real t = b[k];
            b[k] = b[pk];
            b[pk] = t;
        }
    }
    for (sunindextype k = 0; k < n - 1; k++) {
        real c = b[k];
#define OP_ELIM_RHS(u, v) ((v) - ((u) * c)) /* b[i] -= col_k[i] * b[k] */
        CD_MAP2(n - k - 1, a[k] + k + 1, b + k + 1, b + k + 1, OP_ELIM_RHS);
    }
    for (sunindextype k = n - 1; k > 0; k--) {
        real c;
        b[k] /= a[k][k];
        c = b[k];
        CD_MAP2(k, a[k], b, b, OP_ELIM_RHS);
    }
    b[0] /= a[0][0];
}

SUNLinearSolver_Type cd_fast_direct_type(SUNLinearSolver S)
{
    (void)S;
    return SUNLINEARSOLVER_DIRECT;
}

SUNLinearSolver_ID cd_fast_custom_id(SUNLinearSolver S)
{
    (void)S;
    return SUNLINEARSOLVER_CUSTOM;
}

static int ls_initialize(SUNLinearSolver S)
{
    LU(S)->last_flag = SUNLS_SUCCESS;
    return SUNLS_SUCCESS;
}

static int ls_setup(SUNLinearSolver S, SUNMatrix A)
{
    FastLU *lu;
    if (!S || !A)
        return SUNLS_MEM_NULL;
    lu = LU(S);
    if (SUNMatGetID(A) != SUNMATRIX_DENSE || SM_ROWS_D(A) != lu->n || SM_COLUMNS_D(A) != lu->n) {
        lu->last_flag = SUNLS_ILL_INPUT;
        return SUNLS_ILL_INPUT;
    }
    lu->last_flag = cd_fast_dense_getrf(SM_COLS_D(A), lu->n, lu->n, lu->pivots);
    return lu->last_flag > 0 ? SUNLS_LUFACT_FAIL : SUNLS_SUCCESS;
}

/* x = A^{-1} b with the factors from setup; b is copied into x first (CVLS passes distinct
 * vectors, but x == b works too) */
static int ls_solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector b, real tol)
{
    FastLU *lu;
    real *xd, *bd;
    (void)tol;
    if (!S || !A || !x || !b)
        return SUNLS_MEM_NULL;
    lu = LU(S);
    xd = N_VGetArrayPointer(x);
    bd = N_VGetArrayPointer(b);
    if (!xd || !bd) {
        lu->last_flag = SUNLS_MEM_FAIL;
        return SUNLS_MEM_FAIL;
    }
    if (xd != bd)
        memcpy(xd, bd, (size_t)lu->n * sizeof(real));
    cd_fast_dense_getrs(SM_COLS_D(A), lu->n, lu->pivots, xd);
    lu->last_flag = SUNLS_SUCCESS;
    return SUNLS_SUCCESS;
}

static sunindextype ls_lastflag(SUNLinearSolver S) { return LU(S)->last_flag; }

static int ls_space(SUNLinearSolver S, long int *lenrw, long int *leniw)
{
    *lenrw = 0;
    *leniw = 2 + (long int)LU(S)->n;
    return SUNLS_SUCCESS;
}

static int ls_free(SUNLinearSolver S)
{
    if (!S)
        return SUNLS_SUCCESS;
    free(S->content);
    S->content = NULL;
    SUNLinSolFreeEmpty(S);
    return SUNLS_SUCCESS;
}

SUNLinearSolver cd_fast_dense_lu(N_Vector y, SUNMatrix A, SUNContext ctx)
{
    SUNLinearSolver S;
    FastLU *lu;
    sunindextype n;
    if (!y || !A || SUNMatGetID(A) != SUNMATRIX_DENSE)
        return NULL;
    n = SM_ROWS_D(A);
    if (n <= 0 || SM_COLUMNS_D(A) != n || !y->ops->nvgetarraypointer || N_VGetLength(y) != n)
        return NULL;
    S = SUNLinSolNewEmpty(ctx);
    if (!S)
        return NULL;
    lu = malloc(sizeof *lu + (size_t)n * sizeof lu->pivots[0]);
    if (!lu) {
        SUNLinSolFreeEmpty(S);
        return NULL;
    }
    lu->n = n;
    lu->last_flag = SUNLS_SUCCESS;
    for (sunindextype i = 0; i < n; i++)
        lu->pivots[i] = i;
    S->content = lu;
    S->ops->gettype = cd_fast_direct_type;
    S->ops->getid = cd_fast_custom_id;
    S->ops->initialize = ls_initialize;
    S->ops->setup = ls_setup;
    S->ops->solve = ls_solve;
    S->ops->lastflag = ls_lastflag;
    S->ops->space = ls_space;
    S->ops->free = ls_free;
    return S;
}

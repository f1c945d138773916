/* test_fast_kernels: the project-compiled SUNDIALS kernels (core/fast_kernels.c) against
 * SUNDIALS 6.4.1's own serial vector, dense matrix and dense linear solver, then CVODE runs
 * with both sets of kernels.
 *
 * fast_kernels reproduces SUNDIALS' operation order, so elementwise results, reductions, the LU
 * factors and whole CVODE runs are expected to be bitwise identical; reductions are allowed
 * MAX_ULPS units in the last place in case a compiler contracts a*b+c into an FMA. */
#include "fast_kernels.h"
#include "testkit.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#define MAX_ULPS 4
#define NVEC 24 /* vectors per test set */

/* ------------------------------------------------------------------------------------------ */
/* random numbers (splitmix64) */

typedef struct {
    uint64_t s;
} Rng;

static double rng_u(Rng *r) /* [0, 1) */
{
    uint64_t z = (r->s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return (double)(z >> 11) * 0x1.0p-53;
}

/* signed values spanning 1e-3 .. 1e3; with zeros != 0 about one in five is exactly 0 */
static double rng_val(Rng *r, int zeros)
{
    double u = rng_u(r);
    if (zeros && u < 0.2)
        return 0.0;
    return (rng_u(r) < 0.5 ? -1.0 : 1.0) * pow(10.0, 6.0 * rng_u(r) - 3.0);
}

/* ------------------------------------------------------------------------------------------ */
/* comparison helpers */

static int64_t ulp_distance(double a, double b)
{
    int64_t ia, ib;
    if (a == b)
        return 0;
    if (isnan(a) || isnan(b) || (a < 0) != (b < 0))
        return INT64_MAX;
    memcpy(&ia, &a, sizeof ia);
    memcpy(&ib, &b, sizeof ib);
    return ia > ib ? ia - ib : ib - ia;
}

static int same_bits(const double *a, const double *b, sunindextype n)
{
    return memcmp(a, b, (size_t)n * sizeof(double)) == 0;
}

/* ------------------------------------------------------------------------------------------ */
/* A test set: NVEC plain SUNDIALS serial vectors (r) and NVEC fast vectors (f) of length n,
 * filled with the same data. f[0] gets the fast ops, the others are its clones. */

typedef struct {
    sunindextype n;
    N_Vector r[NVEC], f[NVEC];
} Set;

static void set_init(Set *s, sunindextype n, SUNContext ctx)
{
    s->n = n;
    s->f[0] = N_VNew_Serial(n, ctx);
    TK_CHECK(cd_fast_nvector_install(s->f[0]) == 0, "install on a serial vector");
    for (int k = 0; k < NVEC; k++) {
        s->r[k] = N_VNew_Serial(n, ctx);
        if (k > 0)
            s->f[k] = (k % 2) ? N_VClone(s->f[0]) : N_VClone(s->f[k - 1]);
    }
}

static void set_free(Set *s)
{
    for (int k = 0; k < NVEC; k++) {
        N_VDestroy(s->r[k]);
        N_VDestroy(s->f[k]);
    }
}

static void set_fill(Set *s, Rng *rng, int zeros)
{
    for (int k = 0; k < NVEC; k++) {
        double *r = NV_DATA_S(s->r[k]), *f = NV_DATA_S(s->f[k]);
        for (sunindextype i = 0; i < s->n; i++)
            r[i] = f[i] = rng_val(rng, zeros);
    }
}

/* all vectors of the set agree bitwise */
static void set_check(const Set *s, const char *what, int variant)
{
    int bad = -1;
    for (int k = 0; k < NVEC && bad < 0; k++)
        if (!same_bits(NV_DATA_S(s->r[k]), NV_DATA_S(s->f[k]), s->n))
            bad = k;
    TK_CHECK(bad < 0, "%s (n=%ld, case %d): vector %d differs from SUNDIALS", what, (long)s->n,
             variant, bad);
}

static void check_real(double fast, double ref, const char *what, long n, int variant)
{
    int64_t d = ulp_distance(fast, ref);
    TK_CHECK(d <= MAX_ULPS, "%s (n=%ld, case %d): %.17g vs SUNDIALS %.17g", what, n, variant, fast,
             ref);
}

#define R(i) (s->r[(i)])
#define F(i) (s->f[(i)])

/* ------------------------------------------------------------------------------------------ */
/* standard vector operations */

static const double COEF[][2] = {{1, 1},    {1, -1},     {-1, 1},  {1, 2.5},   {2.5, 1},
                                 {-1, 2.5}, {2.5, -1},   {-1, -1}, {2.5, 2.5}, {2.5, -2.5},
                                 {2.5, 0.75}, {0, 2.5},  {2.5, 0}, {0, 0},     {-0.5, 3}};
#define NCOEF ((int)(sizeof COEF / sizeof COEF[0]))

/* (x, y, z) index patterns: distinct, z = x, z = y, all the same, x = y */
static const int ALIAS3[][3] = {{0, 1, 2}, {0, 1, 0}, {0, 1, 1}, {0, 0, 0}, {0, 0, 2}};
#define NALIAS3 ((int)(sizeof ALIAS3 / sizeof ALIAS3[0]))

static void test_standard_ops(Set *s, Rng *rng)
{
    long n = (long)s->n;
    static const double SC[] = {1, -1, 2.5, 0, -0.3};

    for (int c = 0; c < NCOEF; c++)
        for (int p = 0; p < NALIAS3; p++) {
            const int *ix = ALIAS3[p];
            set_fill(s, rng, 0);
            N_VLinearSum_Serial(COEF[c][0], R(ix[0]), COEF[c][1], R(ix[1]), R(ix[2]));
            N_VLinearSum(COEF[c][0], F(ix[0]), COEF[c][1], F(ix[1]), F(ix[2]));
            set_check(s, "N_VLinearSum", c * 10 + p);
        }

    for (int c = 0; c < 5; c++)
        for (int p = 0; p < 2; p++) {
            int z = p ? 0 : 1;
            set_fill(s, rng, 0);
            N_VScale_Serial(SC[c], R(0), R(z));
            N_VScale(SC[c], F(0), F(z));
            set_check(s, "N_VScale", c * 10 + p);
            N_VConst_Serial(SC[c], R(z));
            N_VConst(SC[c], F(z));
            set_check(s, "N_VConst", c);
            N_VAddConst_Serial(R(0), SC[c], R(z));
            N_VAddConst(F(0), SC[c], F(z));
            set_check(s, "N_VAddConst", c * 10 + p);
            set_fill(s, rng, 1);
            N_VCompare_Serial(fabs(SC[c]), R(0), R(z));
            N_VCompare(fabs(SC[c]), F(0), F(z));
            set_check(s, "N_VCompare", c * 10 + p);
        }

    for (int p = 0; p < NALIAS3; p++) {
        const int *ix = ALIAS3[p];
        set_fill(s, rng, 0);
        N_VProd_Serial(R(ix[0]), R(ix[1]), R(ix[2]));
        N_VProd(F(ix[0]), F(ix[1]), F(ix[2]));
        set_check(s, "N_VProd", p);
        N_VDiv_Serial(R(ix[0]), R(ix[1]), R(ix[2]));
        N_VDiv(F(ix[0]), F(ix[1]), F(ix[2]));
        set_check(s, "N_VDiv", p);
    }

    for (int p = 0; p < 2; p++) {
        int z = p ? 0 : 1;
        set_fill(s, rng, 0);
        N_VAbs_Serial(R(0), R(z));
        N_VAbs(F(0), F(z));
        set_check(s, "N_VAbs", p);
        N_VInv_Serial(R(0), R(z));
        N_VInv(F(0), F(z));
        set_check(s, "N_VInv", p);
        for (int zeros = 0; zeros < 2; zeros++) {
            booleantype tr, tf;
            set_fill(s, rng, zeros);
            tr = N_VInvTest_Serial(R(0), R(z));
            tf = N_VInvTest(F(0), F(z));
            set_check(s, "N_VInvTest", p * 10 + zeros);
            TK_CHECK(tr == tf, "N_VInvTest result (n=%ld, zeros %d)", n, zeros);
            tr = N_VInvTest_Serial(R(0), R(z));
            tf = N_VInvTestLocal(F(0), F(z));
            TK_CHECK(tr == tf, "N_VInvTestLocal result (n=%ld, zeros %d)", n, zeros);
        }
    }

    /* constraint mask: c_i in {0, +-1, +-2}, x with zeros */
    for (int rep = 0; rep < 4; rep++) {
        booleantype tr, tf;
        set_fill(s, rng, 1);
        for (sunindextype i = 0; i < s->n; i++) {
            static const double CV[] = {0, 1, -1, 2, -2};
            double v = CV[(int)(5 * rng_u(rng))];
            NV_Ith_S(R(0), i) = NV_Ith_S(F(0), i) = v;
            if (rep == 0) /* no violations */
                NV_Ith_S(R(1), i) = NV_Ith_S(F(1), i) = v == 0 ? -1.0 : v;
        }
        tr = N_VConstrMask_Serial(R(0), R(1), R(2));
        tf = N_VConstrMask(F(0), F(1), F(2));
        set_check(s, "N_VConstrMask", rep);
        TK_CHECK(tr == tf, "N_VConstrMask result (n=%ld, case %d)", n, rep);
        tf = N_VConstrMaskLocal(F(0), F(1), F(3));
        TK_CHECK(tr == tf && same_bits(NV_DATA_S(R(2)), NV_DATA_S(F(3)), s->n),
                 "N_VConstrMaskLocal (n=%ld, case %d)", n, rep);
    }

    /* reductions */
    for (int rep = 0; rep < 3; rep++) {
        int zeros = rep == 2;
        set_fill(s, rng, zeros);
        for (sunindextype i = 0; i < s->n; i++) /* mask vector with values in {-1, 0, 1} */
            NV_Ith_S(R(3), i) = NV_Ith_S(F(3), i) = floor(3 * rng_u(rng)) - 1;
        check_real(N_VDotProd(F(0), F(1)), N_VDotProd_Serial(R(0), R(1)), "N_VDotProd", n, rep);
        check_real(N_VDotProd(F(0), F(0)), N_VDotProd_Serial(R(0), R(0)), "N_VDotProd x.x", n, rep);
        check_real(N_VDotProdLocal(F(0), F(1)), N_VDotProd_Serial(R(0), R(1)), "N_VDotProdLocal", n,
                   rep);
        check_real(N_VMaxNorm(F(0)), N_VMaxNorm_Serial(R(0)), "N_VMaxNorm", n, rep);
        check_real(N_VMaxNormLocal(F(0)), N_VMaxNorm_Serial(R(0)), "N_VMaxNormLocal", n, rep);
        check_real(N_VWrmsNorm(F(0), F(1)), N_VWrmsNorm_Serial(R(0), R(1)), "N_VWrmsNorm", n, rep);
        check_real(N_VWrmsNormMask(F(0), F(1), F(3)), N_VWrmsNormMask_Serial(R(0), R(1), R(3)),
                   "N_VWrmsNormMask", n, rep);
        check_real(N_VWSqrSumLocal(F(0), F(1)), N_VWSqrSumLocal_Serial(R(0), R(1)),
                   "N_VWSqrSumLocal", n, rep);
        check_real(N_VWSqrSumMaskLocal(F(0), F(1), F(3)),
                   N_VWSqrSumMaskLocal_Serial(R(0), R(1), R(3)), "N_VWSqrSumMaskLocal", n, rep);
        check_real(N_VMin(F(0)), N_VMin_Serial(R(0)), "N_VMin", n, rep);
        check_real(N_VMinLocal(F(0)), N_VMin_Serial(R(0)), "N_VMinLocal", n, rep);
        check_real(N_VWL2Norm(F(0), F(1)), N_VWL2Norm_Serial(R(0), R(1)), "N_VWL2Norm", n, rep);
        check_real(N_VL1Norm(F(0)), N_VL1Norm_Serial(R(0)), "N_VL1Norm", n, rep);
        check_real(N_VL1NormLocal(F(0)), N_VL1Norm_Serial(R(0)), "N_VL1NormLocal", n, rep);
        check_real(N_VMinQuotient(F(0), F(1)), N_VMinQuotient_Serial(R(0), R(1)),
                   "N_VMinQuotient", n, rep);
        check_real(N_VMinQuotientLocal(F(0), F(1)), N_VMinQuotient_Serial(R(0), R(1)),
                   "N_VMinQuotientLocal", n, rep);
        N_VConst_Serial(0.0, R(4));
        N_VConst(0.0, F(4));
        check_real(N_VMinQuotient(F(0), F(4)), N_VMinQuotient_Serial(R(0), R(4)),
                   "N_VMinQuotient (zero denominator)", n, rep);
        N_VConst_Serial(0.0, R(3));
        N_VConst(0.0, F(3));
        check_real(N_VWrmsNormMask(F(0), F(1), F(3)), N_VWrmsNormMask_Serial(R(0), R(1), R(3)),
                   "N_VWrmsNormMask (empty mask)", n, rep);
        set_check(s, "reductions leave their arguments alone", rep);
    }
}

/* ------------------------------------------------------------------------------------------ */
/* fused operations */

static void gather(const Set *s, const int *idx, int cnt, N_Vector *vr, N_Vector *vf)
{
    for (int i = 0; i < cnt; i++) {
        vr[i] = s->r[idx[i]];
        vf[i] = s->f[idx[i]];
    }
}

static void test_fused_ops(Set *s, Rng *rng)
{
    long n = (long)s->n;
    static const int NV[] = {1, 2, 3, 5};
    N_Vector Xr[8], Xf[8], Yr[8], Yf[8], Zr[8], Zf[8];
    double c[8];

    /* N_VLinearCombination: z distinct, z = X[0] (c0 = 1 and c0 != 1), z = X[2]; 3 and 4
     * vectors with z distinct take the fused pass (CVodeGetDky's case) */
    static const int NV_LC[] = {1, 2, 3, 4, 5};
    for (int a = 0; a < 5; a++)
        for (int mode = 0; mode < 5; mode++) {
            int nv = NV_LC[a], idx[8] = {0, 1, 2, 3, 4, 5, 6, 7}, z;
            for (int i = 0; i < nv; i++)
                c[i] = (mode == 4) ? 2.5 : rng_val(rng, 0); /* mode 4: equal coefficients */
            if (mode == 2 || (a == 1 && mode == 3))
                c[0] = 1.0;
            if (a == 1 && mode == 3)
                c[1] = -1.0;
            z = (mode == 1 || mode == 2) ? 0 : (mode == 3 && nv >= 3) ? 2 : 10;
            set_fill(s, rng, 0);
            gather(s, idx, nv, Xr, Xf);
            TK_CHECK(N_VLinearCombination_Serial(nv, c, Xr, R(z)) ==
                         N_VLinearCombination(nv, c, Xf, F(z)),
                     "N_VLinearCombination return value");
            set_check(s, "N_VLinearCombination", nv * 10 + mode);
        }

    /* N_VScaleAddMulti: Z distinct, Z == Y (same array), Z[i] == Y[i] (other array), x = Y[0] */
    for (int a = 0; a < 4; a++)
        for (int mode = 0; mode < 4; mode++) {
            int nv = NV[a], yi[8], zi[8];
            N_Vector xr, xf;
            for (int i = 0; i < nv; i++) {
                c[i] = (i == 0 && mode == 1) ? 1.0 : rng_val(rng, 0);
                yi[i] = 1 + i;
                zi[i] = mode == 0 ? 10 + i : 1 + i;
            }
            if (mode == 3)
                yi[0] = zi[0] = 0;
            set_fill(s, rng, 0);
            gather(s, yi, nv, Yr, Yf);
            gather(s, zi, nv, Zr, Zf);
            xr = R(0);
            xf = F(0);
            if (mode == 1)
                TK_CHECK(N_VScaleAddMulti_Serial(nv, c, xr, Yr, Yr) ==
                             N_VScaleAddMulti(nv, c, xf, Yf, Yf),
                         "N_VScaleAddMulti return value");
            else
                TK_CHECK(N_VScaleAddMulti_Serial(nv, c, xr, Yr, Zr) ==
                             N_VScaleAddMulti(nv, c, xf, Yf, Zf),
                         "N_VScaleAddMulti return value");
            set_check(s, "N_VScaleAddMulti", nv * 10 + mode);
        }

    /* N_VDotProdMulti (also x among the Y) */
    for (int a = 0; a < 4; a++) {
        int nv = NV[a], idx[8] = {0, 1, 2, 3, 4, 5, 6, 7};
        double dr[8], df[8], dl[8];
        set_fill(s, rng, 0);
        gather(s, idx, nv, Yr, Yf);
        N_VDotProdMulti_Serial(nv, R(0), Yr, dr);
        N_VDotProdMulti(nv, F(0), Yf, df);
        N_VDotProdMultiLocal(nv, F(0), Yf, dl);
        for (int i = 0; i < nv; i++) {
            check_real(df[i], dr[i], "N_VDotProdMulti", n, nv * 10 + i);
            check_real(dl[i], dr[i], "N_VDotProdMultiLocal", n, nv * 10 + i);
        }
    }
}

/* ------------------------------------------------------------------------------------------ */
/* vector array operations */

static void test_vector_array_ops(Set *s, Rng *rng)
{
    long n = (long)s->n;
    N_Vector Xr[8], Xf[8], Yr[8], Yf[8], Zr[8], Zf[8];
    double c[8];

    for (int nv = 1; nv <= 3; nv += 2) {
        int xi[3] = {0, 1, 2}, yi[3] = {3, 4, 5}, zi[3] = {6, 7, 8};
        /* N_VLinearSumVectorArray: Z distinct, Z == X, Z == Y (arrays), Z[i] == Y[i] */
        for (int k = 0; k < NCOEF; k++)
            for (int mode = 0; mode < 4; mode++) {
                N_Vector *zr = Zr, *zf = Zf;
                set_fill(s, rng, 0);
                gather(s, xi, nv, Xr, Xf);
                gather(s, yi, nv, Yr, Yf);
                gather(s, mode == 3 ? yi : zi, nv, Zr, Zf);
                if (mode == 1) {
                    zr = Xr;
                    zf = Xf;
                } else if (mode == 2) {
                    zr = Yr;
                    zf = Yf;
                }
                N_VLinearSumVectorArray_Serial(nv, COEF[k][0], Xr, COEF[k][1], Yr, zr);
                N_VLinearSumVectorArray(nv, COEF[k][0], Xf, COEF[k][1], Yf, zf);
                set_check(s, "N_VLinearSumVectorArray", nv * 1000 + k * 10 + mode);
            }

        /* N_VScaleVectorArray: Z distinct, Z == X */
        for (int mode = 0; mode < 2; mode++) {
            c[0] = 1.0;
            c[1] = -1.0;
            c[2] = rng_val(rng, 0);
            if (nv == 1)
                c[0] = mode ? -1.0 : rng_val(rng, 0);
            set_fill(s, rng, 0);
            gather(s, xi, nv, Xr, Xf);
            gather(s, zi, nv, Zr, Zf);
            N_VScaleVectorArray_Serial(nv, c, Xr, mode ? Xr : Zr);
            N_VScaleVectorArray(nv, c, Xf, mode ? Xf : Zf);
            set_check(s, "N_VScaleVectorArray", nv * 10 + mode);
        }

        /* N_VConstVectorArray */
        set_fill(s, rng, 0);
        gather(s, zi, nv, Zr, Zf);
        N_VConstVectorArray_Serial(nv, -0.25, Zr);
        N_VConstVectorArray(nv, -0.25, Zf);
        set_check(s, "N_VConstVectorArray", nv);

        /* WRMS norms */
        {
            double nr[3], nf[3];
            set_fill(s, rng, 0);
            for (sunindextype i = 0; i < s->n; i++)
                NV_Ith_S(R(9), i) = NV_Ith_S(F(9), i) = floor(3 * rng_u(rng)) - 1;
            gather(s, xi, nv, Xr, Xf);
            gather(s, yi, nv, Yr, Yf);
            N_VWrmsNormVectorArray_Serial(nv, Xr, Yr, nr);
            N_VWrmsNormVectorArray(nv, Xf, Yf, nf);
            for (int i = 0; i < nv; i++)
                check_real(nf[i], nr[i], "N_VWrmsNormVectorArray", n, nv * 10 + i);
            N_VWrmsNormMaskVectorArray_Serial(nv, Xr, Yr, R(9), nr);
            N_VWrmsNormMaskVectorArray(nv, Xf, Yf, F(9), nf);
            for (int i = 0; i < nv; i++)
                check_real(nf[i], nr[i], "N_VWrmsNormMaskVectorArray", n, nv * 10 + i);
        }
    }

    /* N_VScaleAddMultiVectorArray(nvec, nsum, a, X, Y, Z): Y, Z are nsum arrays of nvec */
    for (int nv = 1; nv <= 2; nv++)
        for (int ns = 1; ns <= 3; ns++)
            for (int mode = 0; mode < 3; mode++) { /* Z distinct, Z == Y, Z[j][i] == Y[j][i] */
                N_Vector Yrr[3][2], Yff[3][2], Zrr[3][2], Zff[3][2];
                N_Vector *Ypr[3], *Ypf[3], *Zpr[3], *Zpf[3];
                int cnt = 0;
                set_fill(s, rng, 0);
                for (int j = 0; j < ns; j++) {
                    c[j] = (j == 0 && mode == 1) ? 1.0 : rng_val(rng, 0);
                    for (int i = 0; i < nv; i++) {
                        int y = 2 + cnt, z = mode == 0 ? 12 + cnt : y;
                        cnt++;
                        Yrr[j][i] = R(y);
                        Yff[j][i] = F(y);
                        Zrr[j][i] = R(z);
                        Zff[j][i] = F(z);
                    }
                    Ypr[j] = Yrr[j];
                    Ypf[j] = Yff[j];
                    Zpr[j] = Zrr[j];
                    Zpf[j] = Zff[j];
                }
                Xr[0] = R(0);
                Xr[1] = R(1);
                Xf[0] = F(0);
                Xf[1] = F(1);
                N_VScaleAddMultiVectorArray_Serial(nv, ns, c, Xr, Ypr, mode == 1 ? Ypr : Zpr);
                N_VScaleAddMultiVectorArray(nv, ns, c, Xf, Ypf, mode == 1 ? Ypf : Zpf);
                set_check(s, "N_VScaleAddMultiVectorArray", nv * 100 + ns * 10 + mode);
            }

    /* N_VLinearCombinationVectorArray(nvec, nsum, c, X, Z): X is nsum arrays of nvec */
    for (int nv = 1; nv <= 2; nv++)
        for (int ns = 1; ns <= 4; ns++)
            for (int mode = 0; mode < 4; mode++) {
                /* Z distinct; Z == X[0] with c0 = 1; Z == X[0] with c0 != 1; equal coefficients */
                N_Vector Xrr[4][2], Xff[4][2], *Xpr[4], *Xpf[4];
                int cnt = 0, inplace;
                set_fill(s, rng, 0);
                for (int i = 0; i < ns; i++) {
                    c[i] = mode == 3 ? -0.75 : rng_val(rng, 0);
                    for (int j = 0; j < nv; j++) {
                        Xrr[i][j] = R(cnt);
                        Xff[i][j] = F(cnt);
                        cnt++;
                    }
                    Xpr[i] = Xrr[i];
                    Xpf[i] = Xff[i];
                }
                if (mode == 1)
                    c[0] = 1.0;
                Zr[0] = R(20);
                Zr[1] = R(21);
                Zf[0] = F(20);
                Zf[1] = F(21);
                inplace = mode == 1 || mode == 2;
                N_VLinearCombinationVectorArray_Serial(nv, ns, c, Xpr, inplace ? Xpr[0] : Zr);
                N_VLinearCombinationVectorArray(nv, ns, c, Xpf, inplace ? Xpf[0] : Zf);
                set_check(s, "N_VLinearCombinationVectorArray", nv * 100 + ns * 10 + mode);
            }
}

/* ------------------------------------------------------------------------------------------ */

static N_Vector_ID custom_id(N_Vector v)
{
    (void)v;
    return SUNDIALS_NVEC_CUSTOM;
}

static void test_vectors(SUNContext ctx)
{
    static const sunindextype LEN[] = {1, 3, 4, 7, 36, 101};
    Rng rng = {12345};

    for (int l = 0; l < (int)(sizeof LEN / sizeof LEN[0]); l++) {
        Set s;
        set_init(&s, LEN[l], ctx);
        test_standard_ops(&s, &rng);
        test_fused_ops(&s, &rng);
        test_vector_array_ops(&s, &rng);
        set_free(&s);
    }

    /* installation, cloning and the ops left to SUNDIALS */
    {
        N_Vector v = N_VNew_Serial(5, ctx), w, e, bad;
        TK_CHECK(cd_fast_nvector_install(v) == 0, "install returns 0");
        TK_CHECK(v->ops->nvlinearsum != N_VLinearSum_Serial && v->ops->nvlinearsum != NULL,
                 "N_VLinearSum is replaced");
        TK_CHECK(v->ops->nvlinearcombination != NULL && v->ops->nvscaleaddmultivectorarray != NULL,
                 "fused and vector array operations are enabled");
        TK_CHECK(v->ops->nvclone == N_VClone_Serial && v->ops->nvdestroy == N_VDestroy_Serial &&
                     v->ops->nvspace == N_VSpace_Serial &&
                     v->ops->nvgetarraypointer == N_VGetArrayPointer_Serial,
                 "clone/destroy/space/getarraypointer stay SUNDIALS'");
        TK_CHECK(N_VGetVectorID(v) == SUNDIALS_NVEC_SERIAL, "vector ID stays serial");
        w = N_VClone(v);
        e = N_VCloneEmpty(v);
        TK_CHECK(memcmp(w->ops, v->ops, sizeof *v->ops) == 0, "N_VClone copies the fast ops");
        TK_CHECK(memcmp(e->ops, v->ops, sizeof *v->ops) == 0, "N_VCloneEmpty copies the fast ops");
        N_VDestroy(e);
        N_VDestroy(w);
        N_VDestroy(v);

        TK_CHECK(cd_fast_nvector_install(NULL) == -1, "install(NULL) fails");
        bad = N_VNewEmpty(ctx);
        TK_CHECK(cd_fast_nvector_install(bad) == -1, "install on an empty vector fails");
        bad->ops->nvgetvectorid = custom_id;
        TK_CHECK(cd_fast_nvector_install(bad) == -1, "install on a non-serial vector fails");
        TK_CHECK(bad->ops->nvlinearsum == NULL, "failed install leaves the ops alone");
        N_VFreeEmpty(bad);
    }
}

/* ------------------------------------------------------------------------------------------ */
/* dense matrix operations */

static void mat_fill(SUNMatrix A, SUNMatrix B, Rng *rng)
{
    sunindextype len = SM_LDATA_D(A);
    for (sunindextype i = 0; i < len; i++)
        SM_DATA_D(A)[i] = SM_DATA_D(B)[i] = rng_val(rng, 1);
}

static int mat_same(SUNMatrix A, SUNMatrix B)
{
    return SM_LDATA_D(A) == SM_LDATA_D(B) && same_bits(SM_DATA_D(A), SM_DATA_D(B), SM_LDATA_D(A));
}

static void test_matrices(SUNContext ctx)
{
    static const sunindextype DIM[] = {1, 2, 5, 36};
    Rng rng = {777};

    for (int d = 0; d < (int)(sizeof DIM / sizeof DIM[0]); d++) {
        sunindextype n = DIM[d];
        SUNMatrix F = cd_fast_dense_matrix(n, ctx), R = SUNDenseMatrix(n, n, ctx);
        SUNMatrix F2 = SUNMatClone(F), R2 = SUNMatClone(R), R3 = SUNDenseMatrix(n + 1, n, ctx);
        SUNMatrix plain = SUNDenseMatrix(n, n, ctx);
        N_Vector xr = N_VNew_Serial(n, ctx), yr = N_VNew_Serial(n, ctx), xf, yf, ys;
        long lr, ir, lf, iff;
        static const double C[] = {2.5, 1.0, 0.0, -1.0, -0.3};

        xf = N_VNew_Serial(n, ctx);
        cd_fast_nvector_install(xf);
        yf = N_VClone(xf);
        ys = N_VNew_Serial(n + 1, ctx);

        TK_CHECK(SUNMatGetID(F) == SUNMATRIX_DENSE, "fast matrix has the dense ID");
        TK_CHECK(F->ops->zero != SUNMatZero_Dense && F->ops->matvec != SUNMatMatvec_Dense,
                 "dense ops are replaced");
        TK_CHECK(F->ops->destroy == SUNMatDestroy_Dense && F->ops->space == SUNMatSpace_Dense,
                 "destroy/space stay SUNDIALS'");
        TK_CHECK(memcmp(F2->ops, F->ops, sizeof *F->ops) == 0, "SUNMatClone keeps the fast ops");
        TK_CHECK(SUNDenseMatrix_Rows(F2) == n && SUNDenseMatrix_Columns(F2) == n, "clone shape");
        if (d == 0) {
            SUNMatrix P = SUNMatClone_Dense(F);
            printf("  note: SUNMatClone_Dense %s the ops table of its argument\n",
                   P->ops->zero == F->ops->zero ? "copies" : "does not copy");
            SUNMatDestroy(P);
        }
        SUNMatSpace(F, &lf, &iff);
        SUNMatSpace(R, &lr, &ir);
        TK_CHECK(lf == lr && iff == ir, "SUNMatSpace");

        mat_fill(R, F, &rng);
        SUNMatZero(R);
        SUNMatZero(F);
        TK_CHECK(mat_same(R, F), "SUNMatZero (n=%ld)", (long)n);

        mat_fill(R, F, &rng);
        mat_fill(R2, F2, &rng);
        TK_CHECK(SUNMatCopy(R, R2) == SUNMatCopy(F, F2) && mat_same(R2, F2), "SUNMatCopy (n=%ld)",
                 (long)n);
        TK_CHECK(SUNMatCopy(F, plain) == 0 && mat_same(plain, F), "SUNMatCopy fast -> plain");
        TK_CHECK(SUNMatCopy(F, F) == 0 && mat_same(R, F), "SUNMatCopy onto itself");
        TK_CHECK(SUNMatCopy(F, R3) == SUNMatCopy(R, R3), "SUNMatCopy shape mismatch: same code");

        for (int k = 0; k < 5; k++) {
            mat_fill(R, F, &rng);
            mat_fill(R2, F2, &rng);
            TK_CHECK(SUNMatScaleAdd(C[k], R, R2) == SUNMatScaleAdd(C[k], F, F2) && mat_same(R, F),
                     "SUNMatScaleAdd (n=%ld, c=%g)", (long)n, C[k]);
            TK_CHECK(SUNMatScaleAdd(C[k], F, F) == SUNMatScaleAdd(C[k], R, R) && mat_same(R, F),
                     "SUNMatScaleAdd A = cA + A (n=%ld, c=%g)", (long)n, C[k]);
            mat_fill(R, F, &rng);
            TK_CHECK(SUNMatScaleAddI(C[k], R) == SUNMatScaleAddI(C[k], F) && mat_same(R, F),
                     "SUNMatScaleAddI (n=%ld, c=%g)", (long)n, C[k]);
        }
        TK_CHECK(SUNMatScaleAdd(1.0, F, R3) == SUNMatScaleAdd(1.0, R, R3),
                 "SUNMatScaleAdd shape mismatch: same code");

        for (int k = 0; k < 3; k++) {
            int rr, rf;
            mat_fill(R, F, &rng);
            for (sunindextype i = 0; i < n; i++)
                NV_Ith_S(xr, i) = NV_Ith_S(xf, i) = rng_val(&rng, k == 1);
            rr = SUNMatMatvec(R, xr, yr);
            rf = SUNMatMatvec(F, xf, yf);
            TK_CHECK(rr == 0 && rf == 0 && same_bits(NV_DATA_S(yr), NV_DATA_S(yf), n),
                     "SUNMatMatvec (n=%ld)", (long)n);
            rf = SUNMatMatvec(F, xr, yr); /* plain vectors work too */
            TK_CHECK(rf == 0 && same_bits(NV_DATA_S(yr), NV_DATA_S(yf), n),
                     "SUNMatMatvec with plain vectors");
        }
        TK_CHECK(SUNMatMatvec(F, xf, xf) == SUNMatMatvec(R, xr, xr),
                 "SUNMatMatvec with x == y: same code as SUNDIALS (%d)", SUNMatMatvec(R, xr, xr));
        TK_CHECK(SUNMatMatvec(F, xf, ys) == SUNMatMatvec(R, xr, ys),
                 "SUNMatMatvec with a wrong length: same code as SUNDIALS (%d)",
                 SUNMatMatvec(R, xr, ys));

        N_VDestroy(xr);
        N_VDestroy(yr);
        N_VDestroy(xf);
        N_VDestroy(yf);
        N_VDestroy(ys);
        SUNMatDestroy(F);
        SUNMatDestroy(R);
        SUNMatDestroy(F2);
        SUNMatDestroy(R2);
        SUNMatDestroy(R3);
        SUNMatDestroy(plain);
    }
    TK_CHECK(cd_fast_dense_matrix(0, ctx) == NULL, "cd_fast_dense_matrix(0) fails");
}

/* ------------------------------------------------------------------------------------------ */
/* dense LU */

enum { M_RANDOM, M_DOMINANT, M_PIVOT, M_ZERO_COLUMN, M_SINGULAR2 };

/* fills the column-major n x n array a */
static void lu_matrix(int kind, sunindextype n, double *a, Rng *rng)
{
    for (sunindextype j = 0; j < n; j++)
        for (sunindextype i = 0; i < n; i++) {
            double v = 2.0 * rng_u(rng) - 1.0;
            if (kind == M_DOMINANT && i == j)
                v += (double)n + 1.0;
            if (kind == M_PIVOT) /* reversed permutation plus small entries: every step pivots */
                v = (i + j == n - 1) ? 2.0 + rng_u(rng) : 0.01 * v;
            if (kind == M_PIVOT && n > 2 && i == 0 && j == 0)
                v = 0.0; /* a zero leading entry */
            if (kind == M_ZERO_COLUMN && j == n / 2)
                v = 0.0;
            a[j * n + i] = v;
        }
    if (kind == M_SINGULAR2) { /* [1 2; 2 4]: exactly zero second pivot after the row swap */
        a[0] = 1;
        a[1] = 2;
        a[2] = 2;
        a[3] = 4;
    }
}

static void test_lu_case(int kind, sunindextype n, SUNContext ctx, Rng *rng)
{
    SUNMatrix Af = cd_fast_dense_matrix(n, ctx), Ar = SUNDenseMatrix(n, n, ctx);
    SUNMatrix A0 = SUNDenseMatrix(n, n, ctx);
    N_Vector yf = N_VNew_Serial(n, ctx), xr = N_VNew_Serial(n, ctx), br = N_VNew_Serial(n, ctx);
    N_Vector xf, bf, xt = N_VNew_Serial(n, ctx);
    SUNLinearSolver Sf, Sr;
    int rf, rr;
    int singular = kind == M_ZERO_COLUMN || kind == M_SINGULAR2;

    cd_fast_nvector_install(yf);
    xf = N_VClone(yf);
    bf = N_VClone(yf);
    Sf = cd_fast_dense_lu(yf, Af, ctx);
    Sr = SUNLinSol_Dense(xr, Ar, ctx);
    TK_CHECK(Sf != NULL, "cd_fast_dense_lu creates a solver (n=%ld)", (long)n);
    TK_CHECK(SUNLinSolGetType(Sf) == SUNLINEARSOLVER_DIRECT &&
                 SUNLinSolGetID(Sf) == SUNLINEARSOLVER_CUSTOM,
             "solver type and ID");
    TK_CHECK(SUNLinSolInitialize(Sf) == 0 && SUNLinSolInitialize(Sr) == 0, "initialize");

    lu_matrix(kind, n, SM_DATA_D(A0), rng);
    SUNMatCopy(A0, Af);
    SUNMatCopy(A0, Ar);
    rf = SUNLinSolSetup(Sf, Af);
    rr = SUNLinSolSetup(Sr, Ar);
    if (singular) {
        TK_CHECK(rf == SUNLS_LUFACT_FAIL && rr == SUNLS_LUFACT_FAIL,
                 "singular matrix (kind %d, n=%ld): setup returns SUNLS_LUFACT_FAIL "
                 "(%d, SUNDIALS %d)",
                 kind, (long)n, rf, rr);
        TK_CHECK(SUNLinSolLastFlag(Sf) == SUNLinSolLastFlag(Sr) && SUNLinSolLastFlag(Sf) > 0,
                 "singular matrix: last flag %ld is SUNDIALS' %ld", (long)SUNLinSolLastFlag(Sf),
                 (long)SUNLinSolLastFlag(Sr));
    } else {
        double err = 0.0, scale = 0.0;
        TK_CHECK(rf == 0 && rr == 0, "setup succeeds (kind %d, n=%ld)", kind, (long)n);
        TK_CHECK(mat_same(Af, Ar), "LU factors bitwise equal to SUNDIALS' (kind %d, n=%ld)", kind,
                 (long)n);
        for (sunindextype i = 0; i < n; i++)
            NV_Ith_S(xt, i) = rng_val(rng, 0);
        SUNMatMatvec(A0, xt, br);
        N_VScale(1.0, br, bf);
        rf = SUNLinSolSolve(Sf, Af, xf, bf, 0.0);
        rr = SUNLinSolSolve(Sr, Ar, xr, br, 0.0);
        TK_CHECK(rf == 0 && rr == 0 && SUNLinSolLastFlag(Sf) == 0, "solve succeeds");
        TK_CHECK(same_bits(NV_DATA_S(xf), NV_DATA_S(xr), n),
                 "solution bitwise equal to SUNDIALS' (kind %d, n=%ld)", kind, (long)n);
        for (sunindextype i = 0; i < n; i++) {
            err = fmax(err, fabs(NV_Ith_S(xf, i) - NV_Ith_S(xt, i)));
            scale = fmax(scale, fabs(NV_Ith_S(xt, i)));
        }
        TK_CHECK(err <= 1e-9 * scale, "solution error %.3g (scale %.3g, kind %d, n=%ld)", err,
                 scale, kind, (long)n);
        /* x == b */
        rf = SUNLinSolSolve(Sf, Af, bf, bf, 0.0);
        TK_CHECK(rf == 0 && same_bits(NV_DATA_S(bf), NV_DATA_S(xr), n), "solve with x == b");
    }
    {
        long lr, ir, lf, iff;
        SUNLinSolSpace(Sf, &lf, &iff);
        SUNLinSolSpace(Sr, &lr, &ir);
        TK_CHECK(lf == lr && iff == ir, "SUNLinSolSpace");
    }
    TK_CHECK(SUNLinSolFree(Sf) == 0, "SUNLinSolFree");
    SUNLinSolFree(Sr);
    N_VDestroy(yf);
    N_VDestroy(xf);
    N_VDestroy(bf);
    N_VDestroy(xr);
    N_VDestroy(br);
    N_VDestroy(xt);
    SUNMatDestroy(Af);
    SUNMatDestroy(Ar);
    SUNMatDestroy(A0);
}

static void test_lu(SUNContext ctx)
{
    static const sunindextype DIM[] = {1, 2, 3, 5, 36, 60};
    Rng rng = {4242};
    for (int d = 0; d < (int)(sizeof DIM / sizeof DIM[0]); d++) {
        for (int rep = 0; rep < 3; rep++)
            test_lu_case(M_RANDOM, DIM[d], ctx, &rng);
        test_lu_case(M_DOMINANT, DIM[d], ctx, &rng);
        test_lu_case(M_PIVOT, DIM[d], ctx, &rng);
        if (DIM[d] > 1)
            test_lu_case(M_ZERO_COLUMN, DIM[d], ctx, &rng);
    }
    test_lu_case(M_SINGULAR2, 2, ctx, &rng);

    { /* creation checks */
        SUNMatrix A = cd_fast_dense_matrix(4, ctx), B = SUNDenseMatrix(4, 3, ctx);
        N_Vector y4 = N_VNew_Serial(4, ctx), y5 = N_VNew_Serial(5, ctx);
        TK_CHECK(cd_fast_dense_lu(y5, A, ctx) == NULL, "solver refuses a vector of wrong length");
        TK_CHECK(cd_fast_dense_lu(y4, B, ctx) == NULL, "solver refuses a non-square matrix");
        N_VDestroy(y4);
        N_VDestroy(y5);
        SUNMatDestroy(A);
        SUNMatDestroy(B);
    }
}

/* ------------------------------------------------------------------------------------------ */
/* CVODE with plain SUNDIALS kernels and with the fast ones */

#define LIN_N 12
#define MAX_OUT 4

typedef struct {
    double m[LIN_N * LIN_N]; /* column-major */
    double h[LIN_N * LIN_N]; /* Householder reflector H (symmetric, H = H^-1) */
    double lambda[LIN_N];
} Linear;

/* y' = M y with M = H diag(-lambda) H; y(t) = H diag(exp(-lambda t)) H y0 */
static int lin_rhs(realtype t, N_Vector y, N_Vector ydot, void *ud)
{
    const Linear *p = ud;
    const double *yd = NV_DATA_S(y);
    double *fd = NV_DATA_S(ydot);
    (void)t;
    for (int i = 0; i < LIN_N; i++) {
        double s = 0.0;
        for (int j = 0; j < LIN_N; j++)
            s += p->m[j * LIN_N + i] * yd[j];
        fd[i] = s;
    }
    return 0;
}

static void lin_setup(Linear *p)
{
    double v[LIN_N], vv = 0.0;
    for (int i = 0; i < LIN_N; i++) {
        v[i] = 1.0 + 0.5 * i;
        vv += v[i] * v[i];
        p->lambda[i] = pow(10.0, 4.0 * i / (LIN_N - 1)); /* 1 .. 1e4 */
    }
    for (int j = 0; j < LIN_N; j++)
        for (int i = 0; i < LIN_N; i++)
            p->h[j * LIN_N + i] = (i == j) - 2.0 * v[i] * v[j] / vv;
    for (int j = 0; j < LIN_N; j++)
        for (int i = 0; i < LIN_N; i++) {
            double s = 0.0;
            for (int k = 0; k < LIN_N; k++)
                s -= p->h[k * LIN_N + i] * p->lambda[k] * p->h[j * LIN_N + k];
            p->m[j * LIN_N + i] = s;
        }
}

static void lin_exact(const Linear *p, const double *y0, double t, double *y)
{
    double w[LIN_N];
    for (int k = 0; k < LIN_N; k++) {
        double s = 0.0;
        for (int j = 0; j < LIN_N; j++)
            s += p->h[j * LIN_N + k] * y0[j];
        w[k] = exp(-p->lambda[k] * t) * s;
    }
    for (int i = 0; i < LIN_N; i++) {
        double s = 0.0;
        for (int k = 0; k < LIN_N; k++)
            s += p->h[k * LIN_N + i] * w[k];
        y[i] = s;
    }
}

/* Robertson's chemical kinetics */
static int rob_rhs(realtype t, N_Vector y, N_Vector ydot, void *ud)
{
    const double *u = NV_DATA_S(y);
    double *f = NV_DATA_S(ydot);
    (void)t;
    (void)ud;
    f[0] = -0.04 * u[0] + 1.0e4 * u[1] * u[2];
    f[2] = 3.0e7 * u[1] * u[1];
    f[1] = -f[0] - f[2];
    return 0;
}

static int rob_jac(realtype t, N_Vector y, N_Vector fy, SUNMatrix J, void *ud, N_Vector t1,
                   N_Vector t2, N_Vector t3)
{
    const double *u = NV_DATA_S(y);
    (void)t, (void)fy, (void)ud, (void)t1, (void)t2, (void)t3;
    SM_ELEMENT_D(J, 0, 0) = -0.04;
    SM_ELEMENT_D(J, 0, 1) = 1.0e4 * u[2];
    SM_ELEMENT_D(J, 0, 2) = 1.0e4 * u[1];
    SM_ELEMENT_D(J, 1, 0) = 0.04;
    SM_ELEMENT_D(J, 1, 1) = -1.0e4 * u[2] - 6.0e7 * u[1];
    SM_ELEMENT_D(J, 1, 2) = -1.0e4 * u[1];
    SM_ELEMENT_D(J, 2, 0) = 0.0;
    SM_ELEMENT_D(J, 2, 1) = 6.0e7 * u[1];
    SM_ELEMENT_D(J, 2, 2) = 0.0;
    return 0;
}

typedef struct {
    int n, nout;
    CVRhsFn f;
    CVLsJacFn jac; /* NULL: CVODE's difference quotients */
    void *ud;
    const double *y0;
    double tout[MAX_OUT];
    double rtol;
    const double *atol; /* n entries */
} Problem;

typedef struct {
    int ok;
    long nst, nfe, nsetups, nje, nni, ncfn, netf;
    double y[MAX_OUT][LIN_N];
} Run;

static void run_cvode(const Problem *pb, int fast, SUNContext ctx, Run *out)
{
    N_Vector y = N_VNew_Serial(pb->n, ctx), atol;
    SUNMatrix A;
    SUNLinearSolver LS;
    void *mem = CVodeCreate(CV_BDF, ctx);
    int flag = 0;
    double t = 0.0;

    memset(out, 0, sizeof *out);
    if (fast)
        cd_fast_nvector_install(y);
    atol = N_VClone(y);
    for (int i = 0; i < pb->n; i++) {
        NV_Ith_S(y, i) = pb->y0[i];
        NV_Ith_S(atol, i) = pb->atol[i];
    }
    A = fast ? cd_fast_dense_matrix(pb->n, ctx) : SUNDenseMatrix(pb->n, pb->n, ctx);
    LS = fast ? cd_fast_dense_lu(y, A, ctx) : SUNLinSol_Dense(y, A, ctx);
    flag |= CVodeInit(mem, pb->f, 0.0, y);
    flag |= CVodeSVtolerances(mem, pb->rtol, atol);
    flag |= CVodeSetUserData(mem, pb->ud);
    flag |= CVodeSetLinearSolver(mem, LS, A);
    if (pb->jac)
        flag |= CVodeSetJacFn(mem, pb->jac);
    flag |= CVodeSetMaxNumSteps(mem, 100000);
    for (int k = 0; k < pb->nout && flag == 0; k++) {
        flag = CVode(mem, pb->tout[k], y, &t, CV_NORMAL);
        for (int i = 0; i < pb->n; i++)
            out->y[k][i] = NV_Ith_S(y, i);
    }
    out->ok = flag == 0;
    CVodeGetNumSteps(mem, &out->nst);
    CVodeGetNumRhsEvals(mem, &out->nfe);
    CVodeGetNumLinSolvSetups(mem, &out->nsetups);
    CVodeGetNumJacEvals(mem, &out->nje);
    CVodeGetNumNonlinSolvIters(mem, &out->nni);
    CVodeGetNumNonlinSolvConvFails(mem, &out->ncfn);
    CVodeGetNumErrTestFails(mem, &out->netf);
    CVodeFree(&mem);
    SUNLinSolFree(LS);
    SUNMatDestroy(A);
    N_VDestroy(atol);
    N_VDestroy(y);
}

static void compare_runs(const char *name, const Problem *pb, const Run *plain, const Run *fast)
{
    int same = 1;
    TK_CHECK(plain->ok && fast->ok, "%s: both CVODE runs succeed", name);
    const Run *both[2] = {plain, fast};
    for (int v = 0; v < 2; v++)
        printf("  %s: %s nst=%ld nfe=%ld nsetups=%ld nje=%ld nni=%ld ncfn=%ld netf=%ld\n", name,
               v ? "fast " : "plain", both[v]->nst, both[v]->nfe, both[v]->nsetups, both[v]->nje,
               both[v]->nni, both[v]->ncfn, both[v]->netf);
    TK_CHECK(plain->nst == fast->nst && plain->nfe == fast->nfe &&
                 plain->nsetups == fast->nsetups && plain->nje == fast->nje &&
                 plain->nni == fast->nni && plain->ncfn == fast->ncfn && plain->netf == fast->netf,
             "%s: identical CVODE statistics with fast kernels", name);
    for (int k = 0; k < pb->nout; k++)
        for (int i = 0; i < pb->n; i++) {
            if (plain->y[k][i] != fast->y[k][i])
                same = 0;
        }
    TK_CHECK(same, "%s: fast-kernel solution bitwise equal to the plain one", name);
}

static void test_cvode(SUNContext ctx)
{
    Linear lin;
    double y0[LIN_N], atol[LIN_N], ex[LIN_N];
    Run plain, fast;
    char what[64];

    lin_setup(&lin);
    for (int i = 0; i < LIN_N; i++) {
        y0[i] = 1.0 + 0.1 * i;
        atol[i] = 1e-12;
    }
    {
        Problem pb = {LIN_N, 4, lin_rhs, NULL, &lin, y0, {1e-3, 0.01, 0.1, 1.0}, 1e-8, atol};
        run_cvode(&pb, 0, ctx, &plain);
        run_cvode(&pb, 1, ctx, &fast);
        compare_runs("stiff linear (DQ Jacobian)", &pb, &plain, &fast);
        for (int k = 0; k < pb.nout; k++) {
            double err = 0.0, scale = 0.0;
            lin_exact(&lin, y0, pb.tout[k], ex);
            for (int i = 0; i < LIN_N; i++) {
                err = fmax(err, fabs(fast.y[k][i] - ex[i]));
                scale = fmax(scale, fabs(ex[i]));
            }
            snprintf(what, sizeof what, "linear: max error / max |y| at t=%g", pb.tout[k]);
            TK_CLOSE(err / scale, 0.0, 0.0, 1e-7, what);
        }
    }
    {
        /* reference at t = 0.4 and 40: CVODE with rtol = 1e-12 (agrees with rtol = 1e-10 to
         * 1e-9 relative) */
        static const double Y0[3] = {1.0, 0.0, 0.0}, ATOL[3] = {1e-8, 1e-14, 1e-6};
        static const double REF[2][3] = {{9.8517211386e-01, 3.3863953790e-05, 1.4794022185e-02},
                                         {7.1582706872e-01, 9.1855347647e-06, 2.8416374574e-01}};
        Problem pb = {3, 2, rob_rhs, rob_jac, NULL, Y0, {0.4, 40.0}, 1e-6, ATOL};
        run_cvode(&pb, 0, ctx, &plain);
        run_cvode(&pb, 1, ctx, &fast);
        compare_runs("Robertson (analytic Jacobian)", &pb, &plain, &fast);
        for (int k = 0; k < 2; k++)
            for (int i = 0; i < 3; i++) {
                snprintf(what, sizeof what, "Robertson y%d(t=%g)", i + 1, pb.tout[k]);
                TK_CLOSE(fast.y[k][i], REF[k][i], 2e-4, 0.0, what);
            }
    }
}

int main(void)
{
    SUNContext ctx;
    if (SUNContext_Create(NULL, &ctx) != 0) {
        fprintf(stderr, "SUNContext_Create failed\n");
        return 1;
    }
    test_vectors(ctx);
    test_matrices(ctx);
    test_lu(ctx);
    test_cvode(ctx);
    SUNContext_Free(&ctx);
    return tk_finish();
}

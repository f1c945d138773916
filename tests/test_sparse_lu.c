/* test_sparse_lu: the Newton matrix's pattern LU (core/sparse_lu.c) against dense LU with
 * partial pivoting (core/fast_kernels.c), on matrices shaped like M = I - gamma J of a
 * torsional chain with a branch and a motor block; then its pattern growth, its dense fallback
 * for a matrix that needs row exchanges, a singular matrix, and whole runs of both machines. */
#include "sparse_lu.h"
#include "fast_kernels.h"
#include "testkit.h"
#include "cutdrive.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunmatrix/sunmatrix_dense.h>

static uint64_t rng_state = 12345;
static double rng_u(void) /* [0, 1), splitmix64 */
{
    uint64_t z = (rng_state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return (double)(z >> 11) * 0x1.0p-53;
}

/* M = I - gamma J for a chain of nd inertias (twists and speeds) with a branch between dof 2
 * and dof nd-2, plus a 6-state block coupled to the first speed: the shapes of machine A. */
static void newton_matrix(double *m, int n, int nd, double gamma, double extra_coupling)
{
#define M(i, j) m[(size_t)(j) * (size_t)n + (size_t)(i)]
    memset(m, 0, (size_t)n * (size_t)n * sizeof(double));
    for (int i = 0; i < n; i++)
        M(i, i) = 1.0;
    for (int k = 0; k < nd; k++) {
        M(k, nd + k) -= gamma; /* twist' = speed */
        for (int d = -1; d <= 1; d += 2) {
            int l = k + d;
            if (l < 0 || l >= nd)
                continue;
            double kk = 1e6 * (1.0 + rng_u()), cc = 10.0 * (1.0 + rng_u()), jj = 0.05 + rng_u();
            M(nd + k, l) += gamma * kk / jj, M(nd + k, k) -= gamma * kk / jj;
            M(nd + k, nd + l) += gamma * cc / jj, M(nd + k, nd + k) -= gamma * cc / jj;
        }
    }
    M(nd + 2, nd - 2) += gamma * 3e5, M(nd + nd - 2, 2) += gamma * 3e5; /* the branch's loop */
    for (int a = 2 * nd; a < n; a++) {
        for (int b = 2 * nd; b < n; b++)
            M(a, b) -= gamma * (a == b ? -50.0 : 20.0 * (rng_u() - 0.5));
        M(a, nd) -= gamma * 3.0 * (rng_u() - 0.5);
        M(nd, a) -= gamma * 400.0 * (rng_u() - 0.5);
    }
    M(1, n - 1) += extra_coupling;
#undef M
}

/* solves M x = b with both solvers: the largest difference relative to the solution's size */
static double compare_solves(SUNContext ctx, const double *m, int n, SUNLinearSolver ls, SUNMatrix a, int *setup_rc)
{
    N_Vector x = N_VNew_Serial(n, ctx), b = N_VNew_Serial(n, ctx);
    double *dense = malloc((size_t)n * (size_t)n * sizeof(double)), **cols = malloc((size_t)n * sizeof(double *));
    double *ref = malloc((size_t)n * sizeof(double)), worst = 0.0, scale = 0.0;
    sunindextype *piv = malloc((size_t)n * sizeof(sunindextype));
    memcpy(SUNDenseMatrix_Data(a), m, (size_t)n * (size_t)n * sizeof(double));
    memcpy(dense, m, (size_t)n * (size_t)n * sizeof(double));
    for (int j = 0; j < n; j++)
        cols[j] = dense + (size_t)j * (size_t)n;
    for (int i = 0; i < n; i++)
        ref[i] = N_VGetArrayPointer(b)[i] = rng_u() - 0.5;
    *setup_rc = SUNLinSolSetup(ls, a);
    if (*setup_rc == 0 && cd_fast_dense_getrf(cols, n, n, piv) == 0) {
        cd_fast_dense_getrs(cols, n, piv, ref);
        SUNLinSolSolve(ls, a, x, b, 0.0);
        for (int i = 0; i < n; i++) {
            worst = fmax(worst, fabs(N_VGetArrayPointer(x)[i] - ref[i]));
            scale = fmax(scale, fabs(ref[i]));
        }
        worst /= scale;
    }
    N_VDestroy(x), N_VDestroy(b);
    free(dense), free(cols), free(ref), free(piv);
    return worst;
}

static void test_against_dense(SUNContext ctx)
{
    enum { ND = 15, N = 2 * ND + 6 };
    N_Vector y = N_VNew_Serial(N, ctx);
    SUNMatrix a = cd_fast_dense_matrix(N, ctx);
    SUNLinearSolver ls = cd_sparse_lu(y, a, ctx);
    double *m = malloc((size_t)N * N * sizeof(double));
    cd_sparse_lu_stats st;
    int rc;
    TK_CHECK(ls != NULL, "cd_sparse_lu on a dense %d x %d matrix", N, N);
    for (int trial = 0; trial < 40; trial++) { /* gamma from 1e-7 to 1e-1 s */
        double gamma = pow(10.0, -7.0 + 6.0 * rng_u()), e;
        newton_matrix(m, N, ND, gamma, 0.0);
        e = compare_solves(ctx, m, N, ls, a, &rc);
        TK_CHECK(rc == 0 && e < 1e-9, "gamma %.3g: set-up %d, solution off dense LU's by %.3g (relative)", gamma, rc, e);
    }
    cd_sparse_lu_get_stats(ls, &st);
    TK_CHECK(st.analyses == 1 && st.dense_fallbacks == 0 && st.setups == 40,
             "one analysis for one pattern, no fallback (analyses %ld, fallbacks %ld, set-ups %ld)", st.analyses,
             st.dense_fallbacks, st.setups);
    TK_CHECK(st.factor_nonzeros < N * N / 3, "the factors stay sparse: %ld of %d entries", st.factor_nonzeros, N * N);
    /* an entry outside the analysed pattern turns non-zero: analysed again, still exact */
    newton_matrix(m, N, ND, 1e-3, 0.25);
    {
        double e = compare_solves(ctx, m, N, ls, a, &rc);
        cd_sparse_lu_get_stats(ls, &st);
        TK_CHECK(rc == 0 && e < 1e-9 && st.analyses == 2, "a new entry: analyses %ld, error %.3g", st.analyses, e);
    }
    /* a zero diagonal (a matrix that needs row exchanges): the dense fallback solves it */
    newton_matrix(m, N, ND, 1e-3, 0.0);
    for (int i = 0; i < N; i++)
        m[(size_t)i * N + i] = 0.0;
    {
        double e = compare_solves(ctx, m, N, ls, a, &rc);
        cd_sparse_lu_get_stats(ls, &st);
        TK_CHECK(rc == 0 && e < 1e-9 && st.dense_fallbacks == 1, "zero diagonal: fallbacks %ld, error %.3g", st.dense_fallbacks, e);
    }
    /* a singular matrix: a recoverable failure, as dense LU's */
    memset(m, 0, (size_t)N * N * sizeof(double));
    memcpy(SUNDenseMatrix_Data(a), m, (size_t)N * N * sizeof(double));
    TK_CHECK(SUNLinSolSetup(ls, a) == SUNLS_LUFACT_FAIL, "a zero matrix is a recoverable set-up failure");
    SUNLinSolFree(ls);
    SUNMatDestroy(a);
    N_VDestroy(y);
    free(m);
}

/* Whole runs: the sparse solver's figures are the dense one's to rounding's effect on a
 * lightly damped train (machine A's start-up; machine B's shock, shortened). */
static void test_runs(void)
{
    static const struct { const char *path; const char *dur; } cases[] = {
        {"data/r130/startup.ini", "run.duration_s=1.0"},
        {"data/hybrid/shock.ini", "run.duration_s=2.5"},
    };
    static const char *const keys[] = {"mean_motor_torque_Nm", "peak_motor_torque_Nm", "mean_rotor_speed_rad_s",
                                       "mean_electrical_power_W", "energy_airgap_J", "energy_heads_J"};
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        const char *sparse[] = {cases[c].dur, "solver.linear_solver=sparse"}, *dense[] = {cases[c].dur, "solver.linear_solver=dense"};
        cd_case *a = tk_load_case(cases[c].path, 2, sparse), *b = tk_load_case(cases[c].path, 2, dense);
        cd_summary sa, sb;
        if (!a || !b || tk_run_case(a, NULL, &sa) != 1 || tk_run_case(b, NULL, &sb) != 1) {
            TK_CHECK(0, "%s: both runs", cases[c].path);
            cd_case_destroy(a), cd_case_destroy(b);
            continue;
        }
        for (size_t k = 0; k < sizeof keys / sizeof keys[0]; k++) {
            double va, vb;
            if (cd_summary_get(&sa, keys[k], &va) != 0 || cd_summary_get(&sb, keys[k], &vb) != 0 || !isfinite(vb) || vb == 0.0)
                continue;
            TK_CLOSE(va, vb, 1e-4, 0.0, keys[k]);
        }
        cd_case_destroy(a), cd_case_destroy(b);
    }
}

int main(void)
{
    SUNContext ctx;
    if (SUNContext_Create(NULL, &ctx) != 0)
        return 1;
    test_against_dense(ctx);
    SUNContext_Free(&ctx);
    test_runs();
    return tk_finish();
}

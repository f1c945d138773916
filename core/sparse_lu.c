/* sparse_lu: LU on the Newton matrix's pattern (see sparse_lu.h).
 *
 * Storage: the factors' entries only (L's by column, U's by row, the diagonal) in one array that
 * the analysis lays out; the analysis also compiles the elimination into a list of target
 * entries, so that a set-up (every few steps; nearly every step of the switching inverter) runs
 * a flat loop of multiply-subtracts and the solves (one per Newton iteration) walk the factors
 * as they are stored. Everything but the update program (allocated at an analysis, which is
 * rare) is allocated when the solver is created, so no ordinary set-up allocates.
 */
#include "sparse_lu.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <sunmatrix/sunmatrix_dense.h>

#include "fast_kernels.h"

/* a pivot smaller than this share of its column's largest entry is refused (dense fallback) */
#define PIVOT_SHARE 1e-10

typedef struct {
    int n;
    sunindextype last_flag;
    int dense_mode;          /* the last set-up fell back to dense LU */
    int tracking, jac_changed; /* cd_sparse_lu_track_jacobian: check the pattern only after a new J */
    unsigned char *pattern;  /* n*n, column-major in M's indices: entries the analysis covers */
    unsigned char *fill;     /* n*n work: the symbolic factors in elimination order */
    unsigned char *graph;    /* n*n work: the symmetric pattern the ordering eliminates */
    int *perm, *iperm;       /* perm[k]: M's index eliminated k-th; iperm its inverse */
    /* per step k: L's rows below k (l_idx[l_start[k] .. l_start[k+1]-1]), U's columns right of k */
    int *l_start, *l_idx, *u_start, *u_idx;
    int n_entries;           /* the pattern's entries: M's data index -> their factor entry */
    int *src, *dst, *pos;    /* dst: as an n*n index in elimination order; pos: that index -> val */
    /* the factors' values, L's (column by column, as l_idx), U's (row by row, as u_idx), then
     * the diagonal: l_val, u_val and diag point into val */
    double *val, *l_val, *u_val, *diag;
    /* the elimination compiled by the analysis: for step k, U's entry q and L's entry p, the
     * factor entry that L(p) * U(q) is subtracted from, in the order the steps run */
    int *upd;
    size_t upd_cap;
    int no_program;          /* the program could not be allocated: every set-up is dense */
    double *x;               /* n: the permuted right-hand side */
    double *dense;           /* n*n fallback copy of M, with column pointers and pivots */
    double **dense_cols;
    sunindextype *pivots;
    cd_sparse_lu_stats stats;
} SparseLU;

#define SLU(S) ((SparseLU *)(S)->content)

/* Minimum-degree order on the symmetric pattern (pattern | pattern^T): at each step the
 * uneliminated node with the fewest uneliminated neighbours (ties: the lowest index, so the
 * order is deterministic), whose neighbours then become a clique (its fill). O(n^3) over the
 * bytes of g, once per analysis. */
static void minimum_degree(SparseLU *lu, unsigned char *g)
{
    int n = lu->n;
    unsigned char *done = lu->fill; /* borrowed: the first n bytes, before the symbolic pass */
    memset(done, 0, (size_t)n);
    for (int k = 0; k < n; k++) {
        int best = -1, best_deg = n + 1;
        for (int v = 0; v < n; v++) {
            int deg = 0;
            if (done[v])
                continue;
            for (int u = 0; u < n; u++)
                deg += !done[u] && u != v && g[(size_t)v * (size_t)n + (size_t)u];
            if (deg < best_deg)
                best = v, best_deg = deg;
        }
        lu->perm[k] = best;
        done[best] = 1;
        for (int a = 0; a < n; a++) {
            if (done[a] || !g[(size_t)best * (size_t)n + (size_t)a])
                continue;
            for (int b = 0; b < n; b++)
                if (!done[b] && b != a && g[(size_t)best * (size_t)n + (size_t)b])
                    g[(size_t)a * (size_t)n + (size_t)b] = 1;
        }
    }
}

/* Where each factor entry lives in val, the scatter list into it, and the elimination's
 * update program (its size is the sum over the steps of |L_k| |U_k|: allocated here, at an
 * analysis, never in an ordinary set-up). */
static void compile_elimination(SparseLU *lu)
{
    int n = lu->n, nl = lu->l_start[n], nu = lu->u_start[n];
    size_t n_upd = 0, t = 0;
    lu->l_val = lu->val;
    lu->u_val = lu->val + nl;
    lu->diag = lu->val + nl + nu;
    for (int k = 0; k < n; k++) { /* (i, j) of the elimination order -> j * n + i -> val */
        for (int p = lu->l_start[k]; p < lu->l_start[k + 1]; p++)
            lu->pos[k * n + lu->l_idx[p]] = p;
        for (int q = lu->u_start[k]; q < lu->u_start[k + 1]; q++)
            lu->pos[lu->u_idx[q] * n + k] = nl + q;
        lu->pos[k * n + k] = nl + nu + k;
        n_upd += (size_t)(lu->l_start[k + 1] - lu->l_start[k]) * (size_t)(lu->u_start[k + 1] - lu->u_start[k]);
    }
    for (int e = 0; e < lu->n_entries; e++)
        lu->dst[e] = lu->pos[lu->dst[e]];
    if (n_upd > lu->upd_cap) {
        int *grown = realloc(lu->upd, (n_upd ? n_upd : 1) * sizeof(int));
        lu->no_program = !grown;
        if (!grown)
            return;
        lu->upd = grown, lu->upd_cap = n_upd;
    }
    lu->no_program = 0;
    for (int k = 0; k < n; k++)
        for (int q = lu->u_start[k]; q < lu->u_start[k + 1]; q++)
            for (int p = lu->l_start[k]; p < lu->l_start[k + 1]; p++)
                lu->upd[t++] = lu->pos[lu->u_idx[q] * n + lu->l_idx[p]];
}

/* The pattern's elimination order, its factors' fill-in and the scatter lists. */
static void analyse(SparseLU *lu)
{
    int n = lu->n, nl = 0, nu = 0;
    size_t nn = (size_t)n * (size_t)n;
    unsigned char *g = lu->graph;
    int *iperm = lu->iperm;
    memset(g, 0, nn);
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++)
            if (lu->pattern[(size_t)j * (size_t)n + (size_t)i] && i != j)
                g[(size_t)i * (size_t)n + (size_t)j] = g[(size_t)j * (size_t)n + (size_t)i] = 1;
    minimum_degree(lu, g);
    for (int k = 0; k < n; k++)
        iperm[lu->perm[k]] = k;
    /* the pattern in elimination order, then its symbolic elimination */
    memset(lu->fill, 0, nn);
    lu->n_entries = 0;
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++)
            if (lu->pattern[(size_t)j * (size_t)n + (size_t)i] || i == j) {
                size_t d = (size_t)iperm[j] * (size_t)n + (size_t)iperm[i];
                lu->fill[d] = 1;
                if (lu->pattern[(size_t)j * (size_t)n + (size_t)i]) {
                    lu->src[lu->n_entries] = j * n + i;
                    lu->dst[lu->n_entries++] = (int)d;
                }
            }
#define F(i, j) lu->fill[(size_t)(j) * (size_t)n + (size_t)(i)]
    for (int k = 0; k < n; k++)
        for (int i = k + 1; i < n; i++)
            if (F(i, k))
                for (int j = k + 1; j < n; j++)
                    if (F(k, j))
                        F(i, j) = 1;
    for (int k = 0; k < n; k++) {
        lu->l_start[k] = nl;
        lu->u_start[k] = nu;
        for (int i = k + 1; i < n; i++)
            if (F(i, k))
                lu->l_idx[nl++] = i;
        for (int j = k + 1; j < n; j++)
            if (F(k, j))
                lu->u_idx[nu++] = j;
    }
#undef F
    lu->l_start[n] = nl;
    lu->u_start[n] = nu;
    lu->stats.analyses++;
    lu->stats.factor_nonzeros = nl + nu + n;
    compile_elimination(lu);
}

/* 1 when M has a non-zero entry outside the analysed pattern (which is then widened to hold it) */
static int pattern_grew(SparseLU *lu, const double *m)
{
    size_t nn = (size_t)lu->n * (size_t)lu->n;
    int grew = 0;
    for (size_t e = 0; e < nn; e++)
        if (m[e] != 0.0 && !lu->pattern[e]) {
            lu->pattern[e] = 1;
            grew = 1;
        }
    return grew;
}

/* Diagonal-pivot elimination on the pattern, by the compiled program; 0, or -1 when a pivot is
 * refused (or there is no program). The same operations in the same order as the elimination on
 * a dense array restricted to the pattern, so the factors are those of that elimination. */
static int factor(SparseLU *lu, const double *m)
{
    int n = lu->n;
    double *restrict val = lu->val;
    const double *restrict mm = m;
    const int *restrict upd = lu->upd, *restrict src = lu->src, *restrict dst = lu->dst;
    const int *l_start = lu->l_start, *u_start = lu->u_start;
    double *l_val = lu->l_val, *u_val = lu->u_val, *diag = lu->diag;
    size_t t = 0;
    if (lu->no_program)
        return -1;
    memset(val, 0, (size_t)(l_start[n] + u_start[n] + n) * sizeof(double));
    for (int e = 0; e < lu->n_entries; e++)
        val[dst[e]] = mm[src[e]];
    for (int k = 0; k < n; k++) {
        double piv = diag[k], col_max = fabs(piv), inv;
        int l0 = l_start[k], l1 = l_start[k + 1];
        for (int p = l0; p < l1; p++) {
            double a = fabs(l_val[p]);
            col_max = a > col_max ? a : col_max; /* (a NaN entry shows in the pivot test below or in the solve) */
        }
        if (!(fabs(piv) > PIVOT_SHARE * col_max) || !isfinite(piv))
            return -1;
        inv = 1.0 / piv;
        for (int p = l0; p < l1; p++)
            l_val[p] *= inv;
        for (int q = u_start[k]; q < u_start[k + 1]; q++) {
            double c = u_val[q];
            if (c == 0.0) {
                t += (size_t)(l1 - l0);
                continue;
            }
            for (int p = l0; p < l1; p++)
                val[upd[t++]] -= l_val[p] * c;
        }
    }
    return 0;
}

static int ls_initialize(SUNLinearSolver S)
{
    SLU(S)->last_flag = SUNLS_SUCCESS;
    return SUNLS_SUCCESS;
}

static int ls_setup(SUNLinearSolver S, SUNMatrix A)
{
    SparseLU *lu;
    const double *m;
    if (!S || !A)
        return SUNLS_MEM_NULL;
    lu = SLU(S);
    if (SUNMatGetID(A) != SUNMATRIX_DENSE || SM_ROWS_D(A) != lu->n || SM_COLUMNS_D(A) != lu->n) {
        lu->last_flag = SUNLS_ILL_INPUT;
        return SUNLS_ILL_INPUT;
    }
    m = SM_DATA_D(A);
    lu->stats.setups++;
    if ((!lu->tracking || lu->jac_changed || lu->n_entries < 0) && (pattern_grew(lu, m) || lu->n_entries < 0))
        analyse(lu);
    lu->jac_changed = 0;
    lu->dense_mode = factor(lu, m) != 0;
    if (lu->dense_mode) {
        lu->stats.dense_fallbacks++;
        memcpy(lu->dense, m, (size_t)lu->n * (size_t)lu->n * sizeof(double));
        lu->last_flag = cd_fast_dense_getrf(lu->dense_cols, lu->n, lu->n, lu->pivots);
        return lu->last_flag > 0 ? SUNLS_LUFACT_FAIL : SUNLS_SUCCESS;
    }
    lu->last_flag = SUNLS_SUCCESS;
    return SUNLS_SUCCESS;
}

/* x = M^{-1} b: permute, L's forward substitution (unit diagonal), U's backward one, permute back */
static int ls_solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector b, sunrealtype tol)
{
    SparseLU *lu;
    double *xd, *bd;
    int n;
    (void)tol;
    if (!S || !A || !x || !b)
        return SUNLS_MEM_NULL;
    lu = SLU(S);
    n = lu->n;
    xd = N_VGetArrayPointer(x);
    bd = N_VGetArrayPointer(b);
    if (!xd || !bd) {
        lu->last_flag = SUNLS_MEM_FAIL;
        return SUNLS_MEM_FAIL;
    }
    if (lu->dense_mode) {
        if (xd != bd)
            memcpy(xd, bd, (size_t)n * sizeof(double));
        cd_fast_dense_getrs(lu->dense_cols, n, lu->pivots, xd);
        lu->last_flag = SUNLS_SUCCESS;
        return SUNLS_SUCCESS;
    }
    {
        /* locals: the stores into v cannot then make the compiler reload the factors' arrays */
        double *restrict v = lu->x;
        const double *restrict l_val = lu->l_val, *restrict u_val = lu->u_val, *restrict diag = lu->diag;
        const int *restrict l_idx = lu->l_idx, *restrict u_idx = lu->u_idx, *restrict perm = lu->perm;
        const int *restrict l_start = lu->l_start, *restrict u_start = lu->u_start;
        for (int k = 0; k < n; k++)
            v[k] = bd[perm[k]];
        for (int k = 0; k < n; k++) {
            double c = v[k];
            int p1 = l_start[k + 1];
            if (c != 0.0)
                for (int p = l_start[k]; p < p1; p++)
                    v[l_idx[p]] -= l_val[p] * c;
        }
        for (int k = n - 1; k >= 0; k--) {
            double sum = v[k];
            int p1 = u_start[k + 1];
            for (int p = u_start[k]; p < p1; p++)
                sum -= u_val[p] * v[u_idx[p]];
            v[k] = sum / diag[k];
        }
        for (int k = 0; k < n; k++)
            xd[perm[k]] = v[k];
    }
    lu->last_flag = SUNLS_SUCCESS;
    return SUNLS_SUCCESS;
}

static sunindextype ls_lastflag(SUNLinearSolver S) { return SLU(S)->last_flag; }

static int ls_space(SUNLinearSolver S, long int *lenrw, long int *leniw)
{
    long n = SLU(S)->n;
    *lenrw = 3 * n * n + 3 * n;
    *leniw = 5 * n * n + 3 * n;
    return SUNLS_SUCCESS;
}

static void slu_free(SparseLU *lu)
{
    if (!lu)
        return;
    free(lu->pattern);
    free(lu->fill);
    free(lu->graph);
    free(lu->perm);
    free(lu->iperm);
    free(lu->l_start);
    free(lu->l_idx);
    free(lu->u_start);
    free(lu->u_idx);
    free(lu->src);
    free(lu->dst);
    free(lu->pos);
    free(lu->val);
    free(lu->upd);
    free(lu->x);
    free(lu->dense);
    free(lu->dense_cols);
    free(lu->pivots);
    free(lu);
}

static int ls_free(SUNLinearSolver S)
{
    if (!S)
        return SUNLS_SUCCESS;
    slu_free(S->content);
    S->content = NULL;
    SUNLinSolFreeEmpty(S);
    return SUNLS_SUCCESS;
}

void cd_sparse_lu_get_stats(SUNLinearSolver S, cd_sparse_lu_stats *st) { *st = SLU(S)->stats; }

void cd_sparse_lu_track_jacobian(SUNLinearSolver S, int on)
{
    SLU(S)->tracking = on;
    SLU(S)->jac_changed = 1;
}

void cd_sparse_lu_jacobian_changed(SUNLinearSolver S) { SLU(S)->jac_changed = 1; }

SUNLinearSolver cd_sparse_lu(N_Vector y, SUNMatrix A, SUNContext ctx)
{
    SUNLinearSolver S;
    SparseLU *lu;
    size_t n, nn;
    if (!y || !A || SUNMatGetID(A) != SUNMATRIX_DENSE || SM_ROWS_D(A) <= 0 || SM_COLUMNS_D(A) != SM_ROWS_D(A) ||
        !y->ops->nvgetarraypointer || N_VGetLength(y) != SM_ROWS_D(A) || SM_ROWS_D(A) > 46340)
        return NULL;
    n = (size_t)SM_ROWS_D(A);
    nn = n * n;
    lu = calloc(1, sizeof *lu);
    if (!lu)
        return NULL;
    lu->n = (int)n;
    lu->n_entries = -1; /* nothing analysed yet */
    lu->pattern = calloc(nn, 1);
    lu->fill = calloc(nn, 1);
    lu->graph = calloc(nn, 1);
    lu->perm = malloc(n * sizeof(int));
    lu->iperm = malloc(n * sizeof(int));
    lu->l_start = malloc((n + 1) * sizeof(int));
    lu->u_start = malloc((n + 1) * sizeof(int));
    lu->l_idx = malloc(nn * sizeof(int));
    lu->u_idx = malloc(nn * sizeof(int));
    lu->src = malloc(nn * sizeof(int));
    lu->dst = malloc(nn * sizeof(int));
    lu->pos = malloc(nn * sizeof(int));
    lu->val = malloc((nn + n) * sizeof(double));
    lu->x = malloc(n * sizeof(double));
    lu->dense = malloc(nn * sizeof(double));
    lu->dense_cols = malloc(n * sizeof(double *));
    lu->pivots = malloc(n * sizeof(sunindextype));
    S = SUNLinSolNewEmpty(ctx);
    if (!S || !lu->pattern || !lu->fill || !lu->graph || !lu->perm || !lu->iperm || !lu->l_start || !lu->u_start || !lu->l_idx || !lu->u_idx ||
        !lu->src || !lu->dst || !lu->pos || !lu->val || !lu->x || !lu->dense ||
        !lu->dense_cols || !lu->pivots) {
        if (S)
            SUNLinSolFreeEmpty(S);
        slu_free(lu);
        return NULL;
    }
    for (size_t j = 0; j < n; j++)
        lu->dense_cols[j] = lu->dense + j * n;
    lu->last_flag = SUNLS_SUCCESS;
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

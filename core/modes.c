/* modes: the drivetrain's natural frequencies and mode shapes, undamped (dsygv on K and J) and
 * linearised (dgeev on a machine's state Jacobian), with the energy shares that say which DOF
 * moves and which element is strained (modes.h; MODELS.md A1, B1/B2). */
#include "modes.h"

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cd_math.h"

/* LAPACK's Fortran interface (liblapack-dev ships no C header we can count on) */
extern void dsygv_(const int *itype, const char *jobz, const char *uplo, const int *n, double *a, const int *lda,
                   double *b, const int *ldb, double *w, double *work, const int *lwork, int *info);
extern void dgeev_(const char *jobvl, const char *jobvr, const int *n, double *a, const int *lda, double *wr,
                   double *wi, double *vl, const int *ldvl, double *vr, const int *ldvr, double *work,
                   const int *lwork, int *info);

/* Below this fraction of the largest eigenvalue w^2 a mode is the rigid-body one: dsygv's
 * rounding leaves it at ~1e-16 of the largest, never exactly 0. */
#define RIGID_FRACTION 1e-9

void cd_modes_free(cd_modes *m)
{
    if (!m)
        return;
    free(m->mode);
    free(m->kinetic);
    free(m->strain);
    memset(m, 0, sizeof *m);
}

static int modes_alloc(cd_modes *m, int n, const cd_drivetrain *dt)
{
    memset(m, 0, sizeof *m);
    m->n = n, m->n_dof = dt->n_dof, m->n_elements = dt->n_elements;
    m->mode = calloc((size_t)(n > 0 ? n : 1), sizeof *m->mode);
    m->kinetic = calloc((size_t)(n > 0 ? n : 1) * (size_t)dt->n_dof, sizeof(double));
    m->strain = calloc((size_t)(n > 0 ? n : 1) * (size_t)(dt->n_elements > 0 ? dt->n_elements : 1), sizeof(double));
    if (!m->mode || !m->kinetic || !m->strain) {
        cd_modes_free(m);
        return -1;
    }
    return 0;
}

/* Normalises a share row to sum 1; a row with nothing in it (the rigid-body mode's strain)
 * becomes NaN: "no share" rather than a division by zero's noise. */
static void normalise(double *row, int n, double floor_abs)
{
    double sum = 0.0;
    for (int i = 0; i < n; i++)
        sum += row[i];
    for (int i = 0; i < n; i++)
        row[i] = sum > floor_abs ? row[i] / sum : NAN;
}

int cd_modes_undamped(const cd_drivetrain *dt, cd_modes *out, char *err, size_t errlen)
{
    int n = dt->n_dof, itype = 1, lwork = -1, info = 0, rc = -1;
    double *k = calloc((size_t)n * (size_t)n, sizeof(double)), *j = calloc((size_t)n * (size_t)n, sizeof(double));
    double *w = calloc((size_t)n, sizeof(double)), query = 0.0, *work = NULL, lmax;

    memset(out, 0, sizeof *out);
    if (!k || !j || !w || modes_alloc(out, n, dt) != 0) {
        snprintf(err, errlen, "modes: out of memory");
        goto done;
    }
    /* K = sum k a a^T in the DOFs' own (physical) angles, the input's terms included: the
     * twist coordinates would hide the rigid-body mode the analysis must show */
    for (int e = 0; e < dt->n_elements; e++) {
        const cd_element *el = &dt->elements[e];
        for (int a = 0; a < el->n_terms; a++)
            for (int b = 0; b < el->n_terms; b++)
                k[(size_t)el->dof[b] * (size_t)n + (size_t)el->dof[a]] += el->k * el->coef[a] * el->coef[b];
    }
    for (int i = 0; i < n; i++)
        j[(size_t)i * (size_t)n + (size_t)i] = dt->inertia[i];
    dsygv_(&itype, "V", "U", &n, k, &n, j, &n, w, &query, &lwork, &info);
    lwork = info == 0 && query >= 1.0 ? (int)query : 3 * n;
    if (!(work = malloc((size_t)lwork * sizeof(double)))) {
        snprintf(err, errlen, "modes: out of memory");
        goto done;
    }
    dsygv_(&itype, "V", "U", &n, k, &n, j, &n, w, work, &lwork, &info);
    if (info != 0) {
        snprintf(err, errlen, "modes: LAPACK dsygv failed (info %d: %s)", info,
                 info > n ? "an inertia is not positive" : "no convergence");
        goto done;
    }
    lmax = n > 0 ? fabs(w[n - 1]) : 0.0;
    /* k now holds the eigenvectors, J-normalised, column m for mode m */
    for (int m = 0; m < n; m++) {
        const double *x = k + (size_t)m * (size_t)n;
        cd_mode *md = &out->mode[m];
        double *kin = out->kinetic + (size_t)m * (size_t)n, *str = out->strain + (size_t)m * (size_t)dt->n_elements;
        double lam = w[m];
        md->rigid = fabs(lam) <= RIGID_FRACTION * lmax;
        if (md->rigid || lam < 0.0)
            lam = 0.0;
        md->lambda_im = sqrt(lam);
        md->frequency_Hz = md->lambda_im / CD_TWO_PI;
        for (int i = 0; i < n; i++)
            kin[i] = dt->inertia[i] * x[i] * x[i];
        for (int e = 0; e < dt->n_elements; e++) {
            const cd_element *el = &dt->elements[e];
            double d = 0.0;
            for (int t = 0; t < el->n_terms; t++)
                d += el->coef[t] * x[el->dof[t]];
            str[e] = el->k * d * d;
        }
        normalise(kin, n, 0.0);
        /* x^T K x = w^2 with x^T J x = 1: the rigid mode's strain is rounding only */
        normalise(str, dt->n_elements, md->rigid ? INFINITY : 0.0);
    }
    rc = 0;
done:
    if (rc != 0)
        cd_modes_free(out);
    free(k), free(j), free(w), free(work);
    return rc;
}

typedef struct pair {
    double re, im;
    int col; /* dgeev's column of the real part (the imaginary part is col + 1) */
} pair;

static int by_frequency(const void *a, const void *b)
{
    const pair *p = a, *q = b;
    return (p->im > q->im) - (p->im < q->im);
}

int cd_modes_linearised(const cd_drivetrain *dt, const double *jac, int n_states, int ld, cd_modes *out, char *err,
                        size_t errlen)
{
    int n = n_states, nd = dt->n_dof, lwork = -1, info = 0, one = 1, np = 0, rc = -1;
    double *a = malloc((size_t)n * (size_t)n * sizeof(double)), *wr = malloc((size_t)n * sizeof(double));
    double *wi = malloc((size_t)n * sizeof(double)), *vr = malloc((size_t)n * (size_t)n * sizeof(double));
    double query = 0.0, dummy = 0.0, *work = NULL;
    pair *pairs = malloc((size_t)n * sizeof(pair));

    memset(out, 0, sizeof *out);
    if (n < 2 * nd) {
        snprintf(err, errlen, "modes: the Jacobian (%d states) is smaller than the drivetrain's block (%d)", n, 2 * nd);
        goto done;
    }
    if (!a || !wr || !wi || !vr || !pairs) {
        snprintf(err, errlen, "modes: out of memory");
        goto done;
    }
    for (int c = 0; c < n; c++)
        for (int r = 0; r < n; r++) {
            double v = jac[(size_t)c * (size_t)ld + (size_t)r];
            if (!isfinite(v)) {
                snprintf(err, errlen, "modes: the Jacobian is not finite at state %d, column %d", r, c);
                goto done;
            }
            a[(size_t)c * (size_t)n + (size_t)r] = v;
        }
    dgeev_("N", "V", &n, a, &n, wr, wi, &dummy, &one, vr, &n, &query, &lwork, &info);
    lwork = info == 0 && query >= 1.0 ? (int)query : 4 * n;
    if (!(work = malloc((size_t)lwork * sizeof(double)))) {
        snprintf(err, errlen, "modes: out of memory");
        goto done;
    }
    dgeev_("N", "V", &n, a, &n, wr, wi, &dummy, &one, vr, &n, work, &lwork, &info);
    if (info != 0) {
        snprintf(err, errlen, "modes: LAPACK dgeev failed (info %d)", info);
        goto done;
    }
    /* dgeev stores a complex pair's eigenvector as columns j (real) and j+1 (imaginary), the
     * one with Im > 0 first */
    for (int c = 0; c < n; c++)
        if (wi[c] > 0.0) {
            pairs[np].re = wr[c], pairs[np].im = wi[c], pairs[np].col = c;
            np++;
            c++;
        }
    qsort(pairs, (size_t)np, sizeof *pairs, by_frequency);
    if (modes_alloc(out, np, dt) != 0) {
        snprintf(err, errlen, "modes: out of memory");
        goto done;
    }
    for (int m = 0; m < np; m++) {
        const double *vre = vr + (size_t)pairs[m].col * (size_t)n, *vim = vre + n;
        double *kin = out->kinetic + (size_t)m * (size_t)nd, *str = out->strain + (size_t)m * (size_t)dt->n_elements;
        cd_mode *md = &out->mode[m];
        double mag = hypot(pairs[m].re, pairs[m].im);
        md->lambda_re = pairs[m].re, md->lambda_im = pairs[m].im;
        md->frequency_Hz = pairs[m].im / CD_TWO_PI;
        md->damping_ratio = mag > 0.0 ? -pairs[m].re / mag : 0.0;
        for (int k = 0; k < nd; k++) /* speeds: states nd .. 2 nd - 1 */
            kin[k] = dt->inertia[k] * (vre[nd + k] * vre[nd + k] + vim[nd + k] * vim[nd + k]);
        for (int e = 0; e < dt->n_elements; e++) {
            const cd_element *el = &dt->elements[e];
            double complex d = 0.0;
            for (int t = 0; t < el->n_terms; t++) /* twists; the input angle's part cancels */
                if (el->dof[t] != dt->input_dof)
                    d += el->coef[t] * (vre[el->dof[t]] + I * vim[el->dof[t]]);
            str[e] = el->k * (creal(d) * creal(d) + cimag(d) * cimag(d));
        }
        normalise(kin, nd, 0.0);
        normalise(str, dt->n_elements, 0.0);
    }
    rc = 0;
done:
    if (rc != 0)
        cd_modes_free(out);
    free(a), free(wr), free(wi), free(vr), free(work), free(pairs);
    return rc;
}

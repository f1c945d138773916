/* frf: H(jw) = C (jw I - A)^-1 b by one complex LU solve per frequency (frf.h). */
#include "frf.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cd_math.h"

/* LAPACK's Fortran interface: the complex general solver */
extern void zgesv_(const int *n, const int *nrhs, double complex *a, const int *lda, int *ipiv, double complex *b,
                   const int *ldb, int *info);

int cd_frf(const double *jac, int n, int ld, const double *b, const double *c, int n_out, const double *freq_Hz,
           int n_freq, double complex *h, char *err, size_t errlen)
{
    double complex *m = malloc((size_t)n * (size_t)n * sizeof *m), *x = malloc((size_t)n * sizeof *x);
    int *ipiv = malloc((size_t)n * sizeof *ipiv), one = 1, info = 0, rc = -1;

    if (!m || !x || !ipiv) {
        snprintf(err, errlen, "frf: out of memory");
        goto done;
    }
    for (int i = 0; i < n_freq; i++) {
        double w = CD_TWO_PI * freq_Hz[i];
        if (!(w > 0.0) || !isfinite(w)) {
            snprintf(err, errlen, "frf: frequency %g Hz: the response needs a frequency > 0 (the rigid-body mode "
                                  "makes the static one singular)", freq_Hz[i]);
            goto done;
        }
        /* jw I - A, column-major as LAPACK reads it */
        for (int col = 0; col < n; col++)
            for (int row = 0; row < n; row++)
                m[(size_t)col * (size_t)n + (size_t)row] =
                    (row == col ? I * w : 0.0) - jac[(size_t)col * (size_t)ld + (size_t)row];
        for (int row = 0; row < n; row++)
            x[row] = b[row];
        zgesv_(&n, &one, m, &n, ipiv, x, &n, &info);
        if (info != 0) {
            snprintf(err, errlen, "frf: the system is singular at %g Hz (LAPACK zgesv info %d): an undamped mode "
                                  "lies exactly there", freq_Hz[i], info);
            goto done;
        }
        for (int o = 0; o < n_out; o++) {
            double complex y = 0.0;
            for (int k = 0; k < n; k++)
                y += c[(size_t)k * (size_t)n_out + (size_t)o] * x[k];
            h[(size_t)i * (size_t)n_out + (size_t)o] = y;
        }
    }
    rc = 0;
done:
    free(m), free(x), free(ipiv);
    return rc;
}

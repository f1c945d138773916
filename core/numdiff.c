/* numdiff: central-difference Jacobians (numdiff.h). */
#include "numdiff.h"

#include <math.h>
#include <stdlib.h>

int cd_numdiff_jacobian(cd_numdiff_fn f, void *ctx, int n_in, double *x, int n_out, double *jac, int ld)
{
    double *up = malloc((size_t)(n_out > 0 ? n_out : 1) * sizeof *up), *down = malloc((size_t)(n_out > 0 ? n_out : 1) * sizeof *down);
    int rc = up && down ? 0 : -1;
    for (int j = 0; j < n_in && rc == 0; j++) {
        double x0 = x[j], h = 1e-6 * fmax(fabs(x0), 1e-3);
        x[j] = x0 + h;
        rc = f(ctx, x, up);
        x[j] = x0 - h;
        if (rc == 0)
            rc = f(ctx, x, down);
        x[j] = x0;
        for (int i = 0; i < n_out && rc == 0; i++)
            jac[(size_t)j * (size_t)ld + (size_t)i] = (up[i] - down[i]) / (2.0 * h);
    }
    free(up), free(down);
    return rc ? -1 : 0;
}

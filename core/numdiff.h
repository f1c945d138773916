/* numdiff: a Jacobian by central differences, for the analyses that need a function's true
 * derivative (the linearised machine of cutdrive modes), not the one its solver is given: the
 * analytic Jacobians leave out, on purpose, terms Newton's iteration does without (the head
 * load's dependence on the heads' angles and feed, the mesh phase's on the carrier angle). */
#ifndef CUTDRIVE_NUMDIFF_H
#define CUTDRIVE_NUMDIFF_H

/* f(ctx, x, out): n_out values at the n_in inputs x; 0, or non-zero on failure. */
typedef int (*cd_numdiff_fn)(void *ctx, const double *x, double *out);

/* jac[j * ld + i] = d f_i / d x_j (column-major, ld >= n_out) by central differences with steps
 * 1e-6 max(|x_j|, 1e-3), each scaled to its own input (a twist of 1e-4 rad, a pressure of 1e7 Pa).
 * x is restored. 0, or -1 (memory, f failed). */
int cd_numdiff_jacobian(cd_numdiff_fn f, void *ctx, int n_in, double *x, int n_out, double *jac, int ld);

#endif

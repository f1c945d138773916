/* sparse_lu: a direct linear solver for CVODE's Newton matrix M = I - gamma J that works only
 * on the entries M can hold.
 *
 * The drivetrain couples each inertia to its neighbours only (a chain with two branches and a
 * loop, planetary stages), and the motor's fluxes to each other and to the rotor speed: of
 * machine A's 43 x 43 Newton matrix, 236 entries of the LU factors are non-zero. Dense LU spends
 * almost all of its time on zeros (issue 20: the triangular solves were 19 % of a cutting run's
 * instructions, the factorisations 7 %).
 *
 * The solver takes the dense SUNMatrix of cd_fast_dense_matrix (so the Jacobian callbacks,
 * CVODE's saved Jacobian and M = I - gamma J stay dense and simple) and:
 *  - analyses the pattern of M once: a minimum-degree elimination order on the symmetric
 *    pattern, the factors' fill-in and the elimination as a list of target entries; it analyses
 *    again, on the union, when an entry outside the pattern turns non-zero (a load whose
 *    derivative appears: the pattern is checked at each set-up, or only after a new Jacobian
 *    with cd_sparse_lu_track_jacobian);
 *  - factorises on the pattern's entries with diagonal pivots in that order (M = I - gamma J is
 *    close to the identity for the steps BDF takes, and the drivetrain's blocks stay positive
 *    definite under elimination), and falls back to dense LU with partial pivoting for a set-up
 *    whose pivot is zero, not finite or smaller than 1e-10 of its column;
 *  - solves with the compressed factors.
 * The results agree with dense LU's to rounding, not bitwise (a different elimination order).
 */
#ifndef CUTDRIVE_SPARSE_LU_H
#define CUTDRIVE_SPARSE_LU_H

#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nvector.h>

/* A linear solver for matrix A (from cd_fast_dense_matrix, n x n) and vectors like y. Caller
 * owns it (SUNLinSolFree). Set-up returns SUNLS_LUFACT_FAIL (> 0, recoverable) for a singular
 * matrix. NULL when out of memory or A is not a square dense matrix. */
SUNLinearSolver cd_sparse_lu(N_Vector y, SUNMatrix A, SUNContext ctx);

/* With tracking on, the set-ups check M's pattern only after cd_sparse_lu_jacobian_changed:
 * between two Jacobian evaluations M = I - gamma J has the same pattern whatever gamma, and the
 * check reads all n * n entries (a third of a set-up; the switching inverter sets up at nearly
 * every step). For a caller that sees every evaluation (the analytic Jacobian's callback);
 * without tracking (CVODE's difference quotients) every set-up checks. */
void cd_sparse_lu_track_jacobian(SUNLinearSolver S, int on);
void cd_sparse_lu_jacobian_changed(SUNLinearSolver S);

/* Counters of the solver's life (for tests and the bench): analyses of the pattern, set-ups
 * that fell back to dense LU, and the non-zeros of the current factors (L's and U's off the
 * diagonal, plus n). */
typedef struct cd_sparse_lu_stats {
    long analyses, dense_fallbacks, setups;
    long factor_nonzeros;
} cd_sparse_lu_stats;
void cd_sparse_lu_get_stats(SUNLinearSolver S, cd_sparse_lu_stats *st);

#endif

/* fast_kernels: SUNDIALS vector, matrix and dense LU kernels compiled with the project's flags.
 *
 * Debian's SUNDIALS 6.4.1 libraries are built without optimisation, so their N_Vector and dense
 * LU kernels would dominate the run time of small stiff systems. SUNDIALS dispatches every
 * vector/matrix operation through an ops table, so we keep its object layouts (serial N_Vector,
 * dense SUNMatrix content) and install -O2 implementations of the operations CVODE uses.
 */
#ifndef CUTDRIVE_FAST_KERNELS_H
#define CUTDRIVE_FAST_KERNELS_H

#include <nvector/nvector_serial.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

/* Replaces the operations of serial vector v (from N_VNew_Serial) by project-compiled ones,
 * including the fused and vector-array operations, which are enabled. Vectors cloned from v
 * inherit them. Returns 0, or -1 if v is not a serial vector. */
int cd_fast_nvector_install(N_Vector v);

/* A dense n x n SUNMatrix with SUNDIALS' dense content layout (column-major, SM_ELEMENT_D and
 * SUNDenseMatrix_Data work on it) and project-compiled ops. Caller owns it (SUNMatDestroy). */
SUNMatrix cd_fast_dense_matrix(sunindextype n, SUNContext ctx);

/* Direct linear solver: LU with partial pivoting of a matrix from cd_fast_dense_matrix.
 * Caller owns it (SUNLinSolFree). Setup returns SUNLS_LUFACT_FAIL (> 0, recoverable) for a
 * singular matrix. */
SUNLinearSolver cd_fast_dense_lu(N_Vector y, SUNMatrix A, SUNContext ctx);

/* The type and id ops of the project's direct solvers (this one and sparse_lu.h's). */
SUNLinearSolver_Type cd_fast_direct_type(SUNLinearSolver S);
SUNLinearSolver_ID cd_fast_custom_id(SUNLinearSolver S);

/* The LU kernels themselves, on column pointers a[j] of an m x n column-major matrix: the
 * factorisation with partial pivoting in place (0, or k+1 when step k's pivot is zero) and the
 * solve in place in b (n x n). SUNDlsMat_denseGETRF/GETRS's algorithm and operation order. */
sunindextype cd_fast_dense_getrf(sunrealtype **a, sunindextype m, sunindextype n, sunindextype *p);
void cd_fast_dense_getrs(sunrealtype **a, sunindextype n, const sunindextype *p, sunrealtype *b);

#endif

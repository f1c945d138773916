/* modes: torsional modal analysis of the drivetrain (MODELS.md A1, B1/B2; issue 17).
 *
 * Two views of the same network:
 *   - undamped: K x = w^2 J x with J the diagonal of inertias and K = sum k a a^T over the
 *     elements (their mean stiffness where the mesh stiffness varies), solved by LAPACK's
 *     symmetric-definite generalised eigensolver (dsygv). The network is one rigid-body
 *     mechanism, so one eigenvalue is zero: the rigid-body mode, named as such.
 *   - linearised: the eigenvalues of a machine's whole state Jacobian (LAPACK dgeev), so that
 *     the motor's and the hydraulics' own dynamics and every damper act on the modes; a complex
 *     pair lambda = -zeta w_n +- i w_d is one oscillatory mode.
 * For each mode, which DOF moves and which element is strained: the kinetic-energy share
 * J_k |v_k|^2 / sum of each inertia and the strain-energy share k_e |a_e . x|^2 / sum of each
 * element. Damping and the motor's electrical states do not enter the shares: they read the
 * eigenvector's drivetrain block only.
 */
#ifndef CUTDRIVE_MODES_H
#define CUTDRIVE_MODES_H

#include <stddef.h>

#include "drivetrain.h"

typedef struct cd_mode {
    double frequency_Hz;   /* undamped: w / 2 pi; linearised: |Im lambda| / 2 pi */
    double damping_ratio;  /* -Re lambda / |lambda| (0 undamped) */
    double lambda_re, lambda_im; /* 1/s: the eigenvalue (undamped: 0 and w) */
    int rigid;             /* the rigid-body mode (no element strained) */
} cd_mode;

/* A mode set: n modes, each with its shares. kinetic[m * n_dof + k] is inertia k's share of
 * mode m's kinetic energy, strain[m * n_elements + e] element e's share of its strain energy
 * (NaN for the rigid-body mode, which strains nothing). Each sums to 1 over its mode. */
typedef struct cd_modes {
    int n, n_dof, n_elements;
    cd_mode *mode;
    double *kinetic, *strain;
} cd_modes;

/* The undamped modes of dt, ascending in frequency (n = n_dof). 0, or -1 with a message
 * (memory, LAPACK failure). out is owned by the caller: cd_modes_free. */
int cd_modes_undamped(const cd_drivetrain *dt, cd_modes *out, char *err, size_t errlen);

/* The oscillatory modes of a state Jacobian jac (n_states x n_states, column-major, leading
 * dimension ld; borrowed, not changed) whose states 0 .. 2 n_dof - 1 are dt's block
 * (drivetrain.h's layout), ascending in frequency: one mode per complex pair (the one with
 * Im > 0). Real eigenvalues (decays, the rigid-body motion) are left out. 0, or -1 with a
 * message. */
int cd_modes_linearised(const cd_drivetrain *dt, const double *jac, int n_states, int ld, cd_modes *out, char *err,
                        size_t errlen);

void cd_modes_free(cd_modes *m); /* NULL and a zeroed set are no-ops */

#endif

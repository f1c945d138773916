/* case_view: what the program's analyses (not the library's users) read of a loaded case:
 * its machine's drivetrain, the state its last run ended in and the machine's Jacobian there.
 * Internal: not in cutdrive.h, so the shared library does not export it. */
#ifndef CUTDRIVE_CASE_VIEW_H
#define CUTDRIVE_CASE_VIEW_H

#include "cutdrive.h"
#include "drivetrain.h"
#include "params.h"

/* The case's drivetrain (borrowed, valid while the case lives); its block is states 0 ..
 * 2 n_dof - 1 (drivetrain.h). */
const cd_drivetrain *cd_case_drivetrain(const cd_case *c);
/* The loaded heads: their count, and into head_dof and pick_passes (CD_MAX_HEADS entries each)
 * their drivetrain DOFs and pick passes per revolution (0: no picks). */
int cd_case_heads(const cd_case *c, int *head_dof, int *pick_passes);
/* The state the last cd_case_run ended in (the initial state before any run); borrowed,
 * cd_case_n_states entries. */
const double *cd_case_state(const cd_case *c);
/* The case's parameter set (borrowed). */
const cd_params *cd_case_params(const cd_case *c);
/* The machine's analytic Jacobian d(ydot)/dy at (t, y) into jac (n x n, column-major, n =
 * cd_case_n_states; zeroed first). 0, or the callback's non-zero return. */
int cd_case_jacobian(cd_case *c, double t, const double *y, double *jac);

#endif

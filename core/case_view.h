/* case_view: what the program's analyses (not the library's users) read of a loaded case:
 * its machine's drivetrain and the state its last run ended in.
 * Internal: not in cutdrive.h, so the shared library does not export it. */
#ifndef CUTDRIVE_CASE_VIEW_H
#define CUTDRIVE_CASE_VIEW_H

#include "cutdrive.h"
#include "drivetrain.h"
#include "params.h"

/* The longest run a case may ask for ([run] duration_s and max_duration_s: one run is a cutting
 * cycle, a study runs many); analyses that set the run's end themselves check it first. */
#define CD_RUN_LONGEST_S 3600.0

/* The case's drivetrain (borrowed, valid while the case lives); its block is states 0 ..
 * 2 n_dof - 1 (drivetrain.h). */
const cd_drivetrain *cd_case_drivetrain(const cd_case *c);
/* The loaded heads: their count, and into head_dof and pick_passes (CD_MAX_HEADS entries each)
 * their drivetrain DOFs and pick passes per revolution (0: no picks). */
int cd_case_heads(const cd_case *c, int *head_dof, int *pick_passes);
/* 1 when the case's parameters hold [section], else 0 (a study's question, like cd_case_param_value). */
int cd_case_has_section(const cd_case *c, const char *section);
/* The state the last cd_case_run ended in (the initial state before any run); borrowed,
 * cd_case_n_states entries. */
const double *cd_case_state(const cd_case *c);
/* (The machine's Jacobian, cd_case_jacobian, is public: cutdrive.h.) */
/* The case's parameter set (borrowed). */
const cd_params *cd_case_params(const cd_case *c);

/* The machine's true linearisation d(ydot)/dy at (t, y) into jac (as cd_case_jacobian) by
 * central differences of its right-hand side (numdiff.h): with what the analytic Jacobian leaves
 * out for Newton's sake, the head load's stiffness and damping among them. 0, or -1. */
int cd_case_linearisation(cd_case *c, double t, const double *y, double *jac);
/* The same of its signals: jac[j * n_signals + s] = d signal_s / d y_j. 0, or -1. */
int cd_case_signal_linearisation(cd_case *c, double t, const double *y, double *jac);

#endif

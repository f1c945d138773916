/* modes_frf: the forced response of a case linearised at an operating point (cutdrive modes
 * --frf; issue 17, item 4): from the head torque to every element torque and mesh force and to
 * the motors' torques, magnitude and phase over a logarithmic frequency grid (core/frf.h).
 *
 * The input is an added load torque on the heads, their total, shared equally as a
 * [load profile] shares it; it enters the heads' speed equations only (drivetrain.h). The
 * outputs are the case's torque and force signals (unit N m or N) but the head load itself,
 * each linearised about the state by central differences of the signals
 * (cd_case_signal_linearisation), so that every signal is read as the machine computes it
 * (time-varying meshes at their instantaneous stiffness). */
#ifndef CUTDRIVE_MODES_FRF_H
#define CUTDRIVE_MODES_FRF_H

#include "frequency_range.h"

struct cd_case;
/* Writes DIR/frf.csv and .md for the case c linearised at (t, y) with Jacobian jac (n x n,
 * column-major, n = cd_case_n_states). notes: the table's provenance lines (n_notes of them).
 * 0, or 1 (memory, a singular system, an output) with the message printed. */
int cd_frf_write(struct cd_case *c, double t, const double *y, const double *jac, const cd_frequency_range *r,
                 const char *const *notes, int n_notes, const char *dir);

#endif

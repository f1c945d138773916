/* solver_ark: the ESDIRK driver behind solver.h (ARKODE's ARKStep, implicit part only), for
 * [solver] method = esdirk. solver.c owns the API and hands a run to this file when the method
 * is esdirk; nothing else includes it.
 *
 * Why a one-step method (issue 20 item 2): machine A's head-against-head mode (30-35 Hz, damping
 * ratio 0.002) keeps every step's amplitude error, and BDF order 3 damps an oscillation by a
 * term of (h w)^4 per step, which at the steps it takes is as large as the mode's own damping.
 * A method of even order p damps it by (h w)^(p+2) only; BDF4/5 are not stable at the stiff
 * modes' steps, an L-stable ESDIRK of order 4 or 5 is. A pick's kink ends a step and the next
 * one starts at full order and the same step size (no restart at order 1).
 *
 * ARKStep has no quadratures: cd_ode's quadratures are appended to the states, so they are
 * integrated with the stages' values. Their rows of the Newton matrix are the identity (the
 * integrands feed back into nothing, so Newton still converges on them one iteration after y),
 * and they join the error test only with quad_error_control (atol_energy_J, no relative part).
 */
#ifndef CUTDRIVE_SOLVER_ARK_H
#define CUTDRIVE_SOLVER_ARK_H

#include <stddef.h>

#include "solver.h"

typedef struct cd_ark cd_ark;

/* As cd_solver_create (ode, set and atol copied; set->method is CD_METHOD_ESDIRK). */
cd_ark *cd_ark_create(const cd_ode *ode, const cd_solver_settings *set, const double *atol, double t0,
                      const double *y0, char *err, size_t errlen);
void cd_ark_destroy(cd_ark *a); /* NULL is a no-op */
/* As cd_solver_advance; *t_reached is where it stopped. */
int cd_ark_advance(cd_ark *a, double tout, double tstop, double *y, double *t_reached, char *err, size_t errlen);
/* Continues from (t, y) with the integrals so far and the step size it had: a one-step method
 * needs no restart at a kink that a step ends on, only the state the event left. */
int cd_ark_reinit(cd_ark *a, double t, const double *y, char *err, size_t errlen);
int cd_ark_set_hmax(cd_ark *a, double hmax);
void cd_ark_get_quad(const cd_ark *a, double *q);
void cd_ark_get_stats(const cd_ark *a, cd_solver_stats *st); /* all but reinits and wall_s */
long cd_ark_steps(const cd_ark *a); /* the steps taken (the step budget's count) */

#endif

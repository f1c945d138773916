/* modes_campbell: the Campbell diagram of a case's drivetrain over a range of the inverter's
 * reference frequency (cutdrive modes --campbell; issue 17). The undamped modes do not depend
 * on f_ref; the excitations scale with it: the supply frequency f_ref itself, the motor's and
 * every head's rotation, each head's pick passing (cd_head_load_traits.pick_passes), and each
 * gear mesh whose data give its teeth (time-varying meshes: z x
 * the speed of the DOF that drives their phase). Speeds are the rigid-body ones at the motor's
 * synchronous speed 2 pi f_ref / pole_pairs (the slip, a few per cent, is left out). */
#ifndef CUTDRIVE_MODES_CAMPBELL_H
#define CUTDRIVE_MODES_CAMPBELL_H

#include <stddef.h>

#include "frequency_range.h"

struct cd_case;
/* The case's pole pairs, which turn f_ref into the motor's synchronous speed: 0, or -1 with
 * the reason in err (a case without [inverter] f_ref_Hz or [motor] pole_pairs: its speed does
 * not follow a reference frequency). Run before anything is written. */
int cd_campbell_pole_pairs(const struct cd_case *c, double *pole_pairs, char *err, size_t errlen);
/* Writes DIR/campbell.csv and .md (every crossing of a mode with an excitation inside the
 * range) and DIR/campbell_lines.csv and .md (the diagram's lines on the N grid points) for the
 * loaded case c (borrowed; case_path and the overrides for the provenance). 0, or 1 (memory,
 * an output) with the message printed. */
int cd_campbell_write(const struct cd_case *c, double pole_pairs, const char *case_path, int n_overrides,
                      const char *const *overrides, const cd_frequency_range *r, const char *dir);

#endif

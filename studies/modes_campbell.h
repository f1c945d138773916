/* modes_campbell: the Campbell diagram of a case's drivetrain (cutdrive modes --campbell and
 * --campbell-speed; issue 17) over a range of the inverter's reference frequency f_ref or of the
 * head speed. The undamped modes do not depend on the speed (mean mesh stiffnesses); the
 * excitations scale with it: the supply frequency (the motor's synchronous frequency at that
 * speed, as an inverter sets it), the motor's and every head's rotation, each head's pick
 * passing (cd_head_load_traits.pick_passes), each gear mesh whose data give its teeth (z x the
 * speed of the DOF that drives its phase), and twice the rated slip frequency where the data
 * give the rated point (a constant line: at constant torque an inverter-fed motor's slip
 * frequency does not change with f_ref). Speeds are the rigid-body ones at the motor's
 * synchronous speed (the slip, a few per cent, is left out). */
#ifndef CUTDRIVE_MODES_CAMPBELL_H
#define CUTDRIVE_MODES_CAMPBELL_H

#include <stddef.h>

#include "frequency_range.h"

struct cd_case;

/* The diagram's speed axis, read off the case before anything is written. */
typedef struct cd_campbell_axis {
    int head_speed;        /* 0: f_ref in Hz; 1: the (first) head's speed in rad/s */
    double input_rev_per_x; /* the motor's revolutions per second per unit of the axis */
    double pole_pairs;     /* the motor's (NaN: not in the data: no supply line) */
    double x_operating;    /* the case's own point on the axis (NaN: unknown), for the margins */
    double slip_Hz;        /* the rated slip frequency (NaN: no rated point in the data) */
} cd_campbell_axis;

/* The axis of c: f_ref (head_speed 0: a case with [inverter] f_ref_Hz and [motor] pole_pairs, an
 * inverter-fed machine's) or the head speed (1: any case with a loaded head). 0, or -1 with the
 * reason in err. */
int cd_campbell_axis_of(const struct cd_case *c, int head_speed, cd_campbell_axis *axis, char *err, size_t errlen);
/* Writes DIR/campbell.csv and .md (every crossing of a mode with an excitation inside the range,
 * with its speed margin from the case's own point) and DIR/campbell_lines.csv and .md (the
 * diagram's lines on the N grid points) for the loaded case c (borrowed; case_path and the
 * overrides for the provenance). 0, or 1 (memory, an output) with the message printed. */
int cd_campbell_write(const struct cd_case *c, const cd_campbell_axis *axis, const char *case_path, int n_overrides,
                      const char *const *overrides, const cd_frequency_range *r, const char *dir);

#endif

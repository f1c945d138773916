/* trace: time series of a run's signals to CSV, selectable and decimated. The file is written
 * under a temporary name and renamed when closed, so a reader never sees half a file; a run
 * that fails still closes its trace, ending it with a comment line that says why. */
#ifndef CUTDRIVE_TRACE_H
#define CUTDRIVE_TRACE_H

#include <stddef.h>

typedef struct cd_trace cd_trace;

/* The signal a trace column names: a signal's own name, or the name the trace's header gives it
 * (NAME_UNIT, e.g. head_speed_rad_s), so that a trace's header selects the same columns again.
 * A signal's own name wins over another's header name. Index or -1. names/units borrowed. */
int cd_trace_find_signal(const char *column, int n_sig, char (*names)[48], const char **units);

/* columns: comma-separated column names (cd_trace_find_signal) or NULL/"all"; every >= 1 keeps
 * every n-th sample.
 * names/units borrowed for the call. Returns NULL with a message (unknown column, I/O). */
cd_trace *cd_trace_open(const char *path, const char *columns, int every, int n_sig,
                        char (*names)[48], const char **units, char *err, size_t errlen);
int cd_trace_write(cd_trace *tr, double t, const double *sig, char *err, size_t errlen);
/* failure: NULL for a complete run, else the reason, written as a final comment.
 * Closes and renames into place; frees tr. */
int cd_trace_close(cd_trace *tr, const char *failure, char *err, size_t errlen);

#endif

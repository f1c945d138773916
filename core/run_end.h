/* run_end: what ends a run (case_stepping.c's loop). A time, [run] duration_s; or equal work since the
 * cut started, so that designs are compared over the same rock instead of the same seconds:
 * [cutting] revolutions of the heads (found during the run, a root of the solver) or
 * [cutting] volume_m3 of rock (cut rate x time cutting: a computed end). Exactly one of the
 * three ends the run. One given on the command line (--set, a study's settings or parameters)
 * replaces the files' (a shipped case's duration_s); two at the same level are an error.
 * The two work ends add the figures cut_revolutions and cut_volume_m3 to the summary. */
#ifndef CUTDRIVE_RUN_END_H
#define CUTDRIVE_RUN_END_H

#include <stddef.h>

#include "cutdrive.h"
#include "machine.h"
#include "params.h"

typedef enum { CD_END_DURATION, CD_END_REVOLUTIONS, CD_END_VOLUME } cd_run_end_kind;

typedef struct cd_run_end {
    cd_run_end_kind kind;
    double t_end;       /* s: the planned end (a revolutions run: its cap, [run] max_duration_s, 3600) */
    double revolutions; /* a revolutions run's target, counted from the start of the cut */
} cd_run_end;

/* Reads the end from p for machine m (its cut start and cut rate). 0, or -1 with err: two ends,
 * none, a work end on a case that does not cut, a volume past 3600 s, a cap before the cut. */
int cd_run_end_load(cd_run_end *e, cd_params *p, const cd_machine *m, char *err, size_t errlen);
/* The root of a revolutions run at state y: the heads' turn since the cut less the target, rad. */
double cd_run_end_root(const cd_run_end *e, const cd_machine *m, const double *y);
/* 1 when key is one of the figures this end adds. */
int cd_run_end_has_key(const cd_run_end *e, const char *key);
/* Adds those figures to s: the run ended at t_end_s in state y (a work end only). */
void cd_run_end_figures(const cd_run_end *e, const cd_machine *m, const double *y, cd_summary *s);

#endif

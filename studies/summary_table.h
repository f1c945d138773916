/* summary_table: the run summary as a text table for people, and the published-versus-simulated
 * comparison against a targets file (TARGETS.md figures written as data). */
#ifndef CUTDRIVE_SUMMARY_TABLE_H
#define CUTDRIVE_SUMMARY_TABLE_H

#include <stdio.h>

#include "cutdrive.h"

void cd_print_summary_table(FILE *f, const cd_case *c, const cd_summary *s);
/* The same for a point run over replicates: each figure's statistics (CD_STATISTICS), in the
 * figure's unit and format. */
void cd_print_replicates_table(FILE *f, const cd_case *c, const cd_replicate_rule *rule, const cd_replicates *r);

/* A targets file: sections [target NAME] with published, tolerance (relative, e.g. 0.1) or
 * tolerance_abs, and either metric = SUMMARY_KEY or signal = NAME, stat = mean|max|min|
 * amplitude|absmax, from_s, to_s. */
typedef struct cd_targets cd_targets;
cd_targets *cd_targets_load(const char *path, const cd_case *c, char *err, size_t errlen);
void cd_targets_free(cd_targets *t);
cd_probe *cd_targets_probes(cd_targets *t, int *n);
/* Prints published, simulated, difference and verdict; returns the number outside tolerance. */
int cd_targets_print(FILE *f, const cd_targets *t, const cd_summary *s);

/* Report tables (result_table.h: DIR/NAME.csv and .md, with the program version, the case, the
 * drive and the resolved parameters in the header): the A5 figures of a run, and the
 * published-versus-simulated comparison. 0 or -1 with a message. */
int cd_summary_report(const char *dir, const char *name, const cd_case *c, const char *case_path, const cd_summary *s,
                      char *err, size_t errlen);
/* The replicates' figures: one row per figure, a column per statistic. */
int cd_replicates_report(const char *dir, const char *name, const cd_case *c, const char *case_path, const cd_replicate_rule *rule,
                         const cd_replicates *r, char *err, size_t errlen);
int cd_targets_report(const char *dir, const char *name, const cd_targets *t, const cd_case *c, const char *case_path,
                      const cd_summary *s, char *err, size_t errlen);

#endif

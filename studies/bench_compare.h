/* bench_compare: a case's cost and figures measured with another cutdrive build in the same
 * run (`cutdrive bench --baseline BIN`), so that a speed-up is a ratio of two timings taken
 * side by side on the same loaded machine, never a comparison with a number from another day. */
#ifndef CUTDRIVE_BENCH_COMPARE_H
#define CUTDRIVE_BENCH_COMPARE_H

#include <stddef.h>

#include "cutdrive.h"

#define CD_BENCH_MAX_KEYS 32

/* What one build measured for a case: the best wall time of its runs (the run itself, as
 * cd_summary.wall_s: loading excluded), its steps and simulated time, and its figures by key
 * (NaN where the build does not report one). */
typedef struct cd_bench_run {
    double wall_s, t_end_s;
    long steps;
    double figure[CD_BENCH_MAX_KEYS];
} cd_bench_run;

/* From a summary of this build. */
void cd_bench_from_summary(const cd_summary *s, const char *const *keys, size_t n_keys, cd_bench_run *out);

/* Runs `BIN simulate CASE --summary - --quiet` repeat times in directory dir (the baseline's own
 * checkout, so that it reads its own data files: NULL is the current directory) and keeps the
 * best wall time; 0, or -1 with the reason (the program would not start, its run failed, no
 * wall_s in its output). */
int cd_bench_baseline(const char *bin, const char *dir, const char *case_path, int repeat, const char *const *keys, size_t n_keys,
                      cd_bench_run *out, char *err, size_t errlen);

/* Prints this build beside the baseline (cost per run, per simulated second, per step, steps,
 * then each figure with its relative difference) and, when out_dir_name is DIR/NAME, writes
 * the same as DIR/NAME.csv and .md. 0, or -1 when the table could not be written. */
int cd_bench_compare_report(const char *case_path, const char *baseline_bin, const cd_bench_run *now,
                            const cd_bench_run *base, const char *const *keys, size_t n_keys, int repeat,
                            const char *out_dir_name, char *err, size_t errlen);

#endif

/* cutdrive_batch.h: the public contract of libcutdrive_batch, many runs of a case at once for
 * programs that drive studies themselves (the Python module, python/cutdrive, through ctypes).
 *
 * Two opaque handles over the program's own machinery, so that a study run from another
 * language gets the numbers `cutdrive sweep` and `cutdrive optimise` get:
 *   cd_batch         a list of runs of one case (fixed overrides + each run's own), run by the
 *                    case runner (optim/runner.h, cd_run_jobs) on OpenMP threads;
 *   cd_optimisation  a design problem (optim/design_opt.h: parameters with bounds, an objective,
 *                    limits), its multistart's starts run in parallel (cd_run_tasks), merged
 *                    by cd_opt_merge.
 * Every run loads its own case (parameter set, solver, random stream keyed by the case's seed),
 * so a result does not depend on the thread count. The calling thread waits in cd_batch_run and
 * cd_optimisation_solve; it holds no lock of the caller's (a Python caller releases its GIL).
 * Different handles may be used from different threads at the same time; one handle is not
 * thread-safe.
 *
 * Return rule as in cutdrive.h: 0 (or an index) ok, -1 with a message in err (the case's own
 * message for a case that does not load: file, line, key). Strings are copied; results are
 * borrowed from the handle until it is destroyed. libcutdrive_batch.so exports exactly what this
 * header declares (tests/install_check.sh) and links libcutdrive.so for the core.
 */
#ifndef CUTDRIVE_BATCH_H
#define CUTDRIVE_BATCH_H

#include <stddef.h>

#include "cutdrive.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The most overrides of one run (fixed and its own together), and the most figures a run reports. */
CD_API int cd_batch_max_overrides(void);
CD_API int cd_batch_max_keys(void);

typedef struct cd_batch cd_batch;

/* A batch of runs of the case at case_path with the fixed overrides ("section.key=value") on
 * each, reporting the summary figures keys[n_keys] of each run. replicates: 0 runs each as its
 * case says ([uncertainty], one run without one), N >= 1 over N rocks (cutdrive.h, Replicates;
 * a key may then name a statistic, FIGURE_p95, and a plain figure is its mean). Loads the case
 * once to check the overrides and that every key is a figure of it. A new batch (caller owns
 * it: cd_batch_destroy) or NULL with the reason in err. */
CD_API cd_batch *cd_batch_create(const char *case_path, int n_fixed, const char *const *fixed, int n_keys,
                                 const char *const *keys, int replicates, char *err, size_t errlen);
CD_API void cd_batch_destroy(cd_batch *b); /* NULL is a no-op */
/* Adds a run with its own overrides[n] (after the fixed ones). check = 1 loads its case first,
 * so that a value the case refuses is bad input now (as `cutdrive sweep` checks every value
 * before anything runs), not a failed row later. Its index, or -1 with err. */
CD_API int cd_batch_add(cd_batch *b, int n, const char *const *overrides, int check, char *err, size_t errlen);
CD_API int cd_batch_n_runs(const cd_batch *b);
/* Runs every run not yet run on n_threads threads (<= 0: OpenMP's default). The number of runs
 * that failed (status other than CD_OK). */
CD_API int cd_batch_run(cd_batch *b, int n_threads);
/* Run i's results (0 <= i < cd_batch_n_runs, after cd_batch_run): its cd_status; its row as a
 * sweep table says it ("ok", "warning: CHECK", "failed: STATUS, REASON", "not run"); its failure
 * message ("" when none); figure k (of the keys' order), NaN where it does not apply. A failed
 * run's figures are those of a run cut short: tables leave them blank. */
CD_API int cd_batch_status(const cd_batch *b, int i);
CD_API const char *cd_batch_row(const cd_batch *b, int i);
CD_API const char *cd_batch_message(const cd_batch *b, int i);
CD_API double cd_batch_value(const cd_batch *b, int i, int k);
CD_API double cd_batch_wall_s(const cd_batch *b, int i);

typedef struct cd_optimisation cd_optimisation;

/* A design problem (design_opt.h) on the case at case_path with the fixed overrides:
 * minimise (maximise = 0) or maximise the summary figure objective. Checks that the case loads
 * and that objective is a figure of it (of replicates when replicates > 1). A new problem
 * (caller owns it: cd_optimisation_destroy) or NULL with err. */
CD_API cd_optimisation *cd_optimisation_create(const char *case_path, int n_fixed, const char *const *fixed,
                                               const char *objective, int maximise, int replicates, char *err,
                                               size_t errlen);
CD_API void cd_optimisation_destroy(cd_optimisation *o); /* NULL is a no-op */
/* A decision parameter: a --set key searched in [min, max] (log = 1: in log10 of it). The case
 * must accept both bounds. 0, or -1 with err. */
CD_API int cd_optimisation_add_parameter(cd_optimisation *o, const char *key, double min, double max, int log, char *err,
                                         size_t errlen);
/* A limit on a summary figure: value <= limit (upper = 1) or >= limit (upper = 0). */
CD_API int cd_optimisation_add_constraint(cd_optimisation *o, const char *key, double limit, int upper, char *err,
                                          size_t errlen);
/* A further figure to report at the optimum. */
CD_API int cd_optimisation_add_report(cd_optimisation *o, const char *key, char *err, size_t errlen);
/* The optimiser: algorithm "cobyla" (the default), "neldermead", "sbplx" or "bobyqa" (NULL
 * keeps it); xtol in the unit box (> 0), evaluations per start (>= 3), starts (1..64); a value
 * <= 0 keeps the default (1e-3, 40, 3). */
CD_API int cd_optimisation_configure(cd_optimisation *o, const char *algorithm, double xtol, int max_evals, int starts,
                                     char *err, size_t errlen);
/* Solves the problem: its starts in parallel on n_threads threads (<= 0: OpenMP's default),
 * the best feasible end point wins. 0 (cd_optimisation_feasible says whether a feasible point
 * exists), or -1 with err when NLopt refuses the problem (or no parameter was given). */
CD_API int cd_optimisation_solve(cd_optimisation *o, int n_threads, char *err, size_t errlen);
/* After cd_optimisation_solve: 1 when a feasible point was found; the row's cell ("ok",
 * "infeasible", "failed: REASON", "warning: CHECK"); parameter i's value at the end point;
 * the objective there; constraint i's figure there and whether it is active (within 1 % of its
 * limit, or violated); report figure i; the evaluations over every start; NLopt's result
 * ("XTOL_REACHED", ...). */
CD_API int cd_optimisation_feasible(const cd_optimisation *o);
CD_API const char *cd_optimisation_row(const cd_optimisation *o);
CD_API double cd_optimisation_x(const cd_optimisation *o, int i);
CD_API double cd_optimisation_objective(const cd_optimisation *o);
CD_API double cd_optimisation_constraint(const cd_optimisation *o, int i, int *active);
CD_API double cd_optimisation_report(const cd_optimisation *o, int i);
CD_API int cd_optimisation_evals(const cd_optimisation *o);
CD_API const char *cd_optimisation_result(const cd_optimisation *o);

#ifdef __cplusplus
}
#endif
#endif

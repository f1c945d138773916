/* replicate_runner: the replicates of one point, in parallel rounds (see replicate_runner.h). */
#include "replicate_runner.h"

#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define SEED_OVERRIDE_LEN 64

/* Replicate i: the case with its seed override last (it wins over any --set of the seed). */
static void run_one(const char *case_path, int n_over, const char **over, const char *seed, cd_summary *out)
{
    char err[512];
    cd_case *c;
    over[n_over] = seed;
    c = cd_case_load(case_path, n_over + 1, over, err, sizeof err);
    if (!c) {
        memset(out, 0, sizeof *out);
        out->status = CD_ERR_INPUT;
        snprintf(out->message, sizeof out->message, "%s", err);
        return;
    }
    cd_case_run(c, NULL, out, err, sizeof err);
    out->signal_mean = out->signal_min = out->signal_max = NULL; /* the case's arrays */
    cd_case_destroy(c);
}

int cd_run_replicates(const char *case_path, int n_over, const char *const *over, const cd_replicate_rule *rule, int n_threads,
                      cd_summary *runs, cd_replicates *out, char *err, size_t errlen)
{
    int cap = cd_replicate_rule_max(rule), n_done = 0, n_next, reached = 0, rc = -1;
    unsigned long long seed0 = 0;
    char (*seeds)[SEED_OVERRIDE_LEN] = calloc((size_t)(cap > 0 ? cap : 1), sizeof *seeds);
    cd_case *base = cd_case_load(case_path, n_over, over, err, errlen);
    memset(out, 0, sizeof *out);
    if (!base || !seeds) {
        if (!seeds)
            snprintf(err, errlen, "out of memory");
        goto done;
    }
    for (int i = 0; i < cap; i++)
        if (cd_case_replicate_override(base, i, seeds[i], sizeof seeds[i], &seed0) != 0) {
            snprintf(err, errlen, "%s: %s", case_path, seeds[i]);
            goto done;
        }
    if (n_threads <= 0)
        n_threads = omp_get_max_threads();
    /* fixed rounds: which replicates run depends on the results of the earlier rounds only */
    while ((n_next = cd_replicates_next_round(rule, runs, n_done, &reached)) > 0) {
        int first = n_done, last = n_done + n_next;
#pragma omp parallel num_threads(n_threads) if (n_threads > 1)
        {
            /* each thread its own override list: the seed goes in its last slot */
            const char **mine = malloc(((size_t)n_over + 1) * sizeof *mine);
#pragma omp for schedule(dynamic, 1)
            for (int i = first; i < last; i++) {
                if (!mine) {
                    memset(&runs[i], 0, sizeof runs[i]);
                    runs[i].status = CD_ERR_MEMORY;
                    snprintf(runs[i].message, sizeof runs[i].message, "out of memory");
                    continue;
                }
                if (n_over > 0)
                    memcpy(mine, over, (size_t)n_over * sizeof *mine);
                run_one(case_path, n_over, mine, seeds[i], &runs[i]);
            }
            free(mine);
        }
        n_done = last;
    }
    cd_replicates_compute(runs, n_done, seed0, out);
    out->sequential = rule->until[0] != '\0';
    out->ci95_reached = reached;
    rc = 0;
done:
    cd_case_destroy(base);
    free(seeds);
    return rc;
}

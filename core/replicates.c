/* replicates: the replicate rule, the statistics of a point's replicates and their keys
 * (cutdrive.h, replicates.h). Every figure of the summary gets every statistic: both lists are
 * X-macros (CD_SUMMARY_FIGURES via summary.h, CD_STATISTICS), so no figure or statistic is
 * named here. The runs themselves are the caller's (optim/replicate_runner.c runs them in
 * parallel): this file only sees their summaries. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "replicates.h"
#include "summary.h"

#define STAT_NAME_(name) #name,
static const char *const stat_names[] = {CD_STATISTICS(STAT_NAME_)};
#define N_STATS (sizeof stat_names / sizeof stat_names[0])

static double stat_value(const cd_stats *s, size_t k)
{
#define STAT_VALUE_(name) s->name,
    const double v[] = {CD_STATISTICS(STAT_VALUE_)};
#undef STAT_VALUE_
    return v[k];
}

void cd_replicate_rule_fixed(cd_replicate_rule *rule, int n)
{
    memset(rule, 0, sizeof *rule);
    rule->replicates = n;
}

int cd_replicate_rule_max(const cd_replicate_rule *rule)
{
    return rule->until[0] ? rule->max_replicates : rule->replicates;
}

void cd_replicate_rule_describe(const cd_replicate_rule *rule, char *buf, size_t buflen)
{
    if (!rule->until[0])
        snprintf(buf, buflen, "%d replicate%s", rule->replicates, rule->replicates == 1 ? "" : "s");
    else
        snprintf(buf, buflen, "replicates until the ci95 of %s is at most %g %% of its mean: %d to %d, in rounds of %d",
                 rule->until, 100.0 * rule->relative_ci95, rule->min_replicates, rule->max_replicates, rule->batch);
}

static int given(const cd_params *p, const char *key) { return cd_params_where(p, "uncertainty", key)[0] != '?'; }

int cd_replicate_rule_read(cd_params *p, cd_replicate_rule *r, char *err, size_t errlen)
{
    static const char *const sequential[] = {"relative_ci95", "min_replicates", "max_replicates", "batch"};
    const char *until = NULL;
    cd_replicate_rule_fixed(r, 1);
    if (!cd_params_has_section(p, "uncertainty"))
        return 0;
    if (!given(p, "until")) {
        for (size_t i = 0; i < sizeof sequential / sizeof sequential[0]; i++)
            if (given(p, sequential[i])) {
                cd_params_error(p, "uncertainty", sequential[i], err, errlen,
                                "belongs to a sequential rule: it needs 'until = FIGURE' (the summary key whose interval decides)");
                return -1;
            }
        return cd_params_get_int(p, "uncertainty", "replicates", 1, CD_MAX_REPLICATES, &r->replicates, err, errlen) < 0 ? -1 : 0;
    }
    if (given(p, "replicates")) {
        cd_params_error(p, "uncertainty", "until", err, errlen,
                        "give 'replicates' (a fixed count) or 'until' (replicate until an interval is narrow), not both");
        return -1;
    }
    if (cd_params_get_string(p, "uncertainty", "until", &until, err, errlen) != 0)
        return -1;
    if (!until[0] || strlen(until) >= sizeof r->until) {
        cd_params_error(p, "uncertainty", "until", err, errlen, "needs a summary key of fewer than %zu characters", sizeof r->until);
        return -1;
    }
    snprintf(r->until, sizeof r->until, "%s", until);
    r->relative_ci95 = NAN; /* required: no default */
    r->min_replicates = 5;
    r->max_replicates = 64;
    if (cd_params_get_double_req(p, "uncertainty", "relative_ci95", CD_PARAM_POSITIVE, &r->relative_ci95, err, errlen) != 0 ||
        cd_params_get_int(p, "uncertainty", "min_replicates", 2, CD_MAX_REPLICATES, &r->min_replicates, err, errlen) < 0 ||
        cd_params_get_int(p, "uncertainty", "max_replicates", 2, CD_MAX_REPLICATES, &r->max_replicates, err, errlen) < 0)
        return -1;
    if (r->min_replicates > r->max_replicates) {
        cd_params_error(p, "uncertainty", "min_replicates", err, errlen, "%d is more than max_replicates = %d", r->min_replicates,
                        r->max_replicates);
        return -1;
    }
    r->batch = r->min_replicates;
    return cd_params_get_int(p, "uncertainty", "batch", 1, CD_MAX_REPLICATES, &r->batch, err, errlen) < 0 ? -1 : 0;
}

/* "replicate I of N (seed S)", I from 1 (the i-th run, i from 0, has seed seed0 + i) */
static void which(char *buf, size_t len, int i, int n, unsigned long long seed0)
{
    snprintf(buf, len, "replicate %d of %d (seed %llu)", i + 1, n, seed0 + (unsigned long long)i); /* counted from 1 */
}

void cd_replicates_compute(const cd_summary *runs, int n, unsigned long long seed0, cd_replicates *out)
{
    const char *keys[CD_REPLICATES_MAX_FIGURES], *own[CD_REPLICATES_MAX_FIGURES];
    double values[CD_REPLICATES_MAX_FIGURES], *x = NULL;
    size_t n_fig;
    memset(out, 0, sizeof *out);
    out->n = n;
    out->seed0 = seed0;
    if (n < 1)
        return;
    for (int i = 0; i < n; i++) {
        char who[96];
        which(who, sizeof who, i, n, seed0);
        out->steps += runs[i].steps;
        out->wall_s += runs[i].wall_s;
        if (runs[i].status != CD_OK && out->status == CD_OK) {
            out->status = runs[i].status;
            snprintf(out->message, sizeof out->message, "%s: %s: %s", who, cd_status_str((cd_status)runs[i].status),
                     runs[i].message);
        }
        /* a prefixed warning longer than the field is cut at its end on purpose (the replicate's own
         * summary keeps it whole); testing snprintf's count says so to GCC's -Wformat-truncation */
        if (runs[i].warning[0] && !out->warning[0] &&
            snprintf(out->warning, sizeof out->warning, "%s: %s", who, runs[i].warning) >= (int)sizeof out->warning)
            out->warning[sizeof out->warning - 1] = '\0';
    }
    n_fig = cd_summary_figures(&runs[0], keys, values, CD_REPLICATES_MAX_FIGURES);
    out->n_figures = (int)n_fig;
    if (out->status == CD_OK)
        x = malloc(n_fig * (size_t)n * sizeof *x);
    for (int i = 0; x && i < n; i++) {
        size_t got = cd_summary_figures(&runs[i], own, values, CD_REPLICATES_MAX_FIGURES);
        for (size_t k = 0; k < n_fig; k++) /* the same case: the same figures in the same order */
            x[k * (size_t)n + (size_t)i] = k < got && strcmp(own[k], keys[k]) == 0 ? values[k] : NAN;
    }
    for (size_t k = 0; k < n_fig; k++) {
        snprintf(out->figure[k].key, sizeof out->figure[k].key, "%s", keys[k]);
        if (x)
            cd_stats_compute(x + k * (size_t)n, n, &out->figure[k].stats);
        else /* failed (or out of memory): never statistics of the runs that survived */
            cd_stats_compute(NULL, 0, &out->figure[k].stats);
    }
    free(x);
}

/* The figure whose key is key[0..len), or -1. */
static int find_figure(const cd_replicates *r, const char *key, size_t len)
{
    for (int k = 0; k < r->n_figures; k++)
        if (strlen(r->figure[k].key) == len && strncmp(r->figure[k].key, key, len) == 0)
            return k;
    return -1;
}

/* The statistic key ends with ("_p95"), its index, and the length of the figure before it; -1 for none. */
static int split_statistic(const char *key, size_t *base_len)
{
    size_t len = strlen(key);
    for (size_t k = 0; k < N_STATS; k++) {
        size_t sl = strlen(stat_names[k]);
        if (len > sl + 1 && key[len - sl - 1] == '_' && strcmp(key + len - sl, stat_names[k]) == 0) {
            *base_len = len - sl - 1;
            return (int)k;
        }
    }
    return -1;
}

int cd_replicates_get(const cd_replicates *r, const char *key, double *value)
{
    size_t base_len;
    int k, st;
    if (strcmp(key, "replicates") == 0) {
        *value = r->n;
        return 0;
    }
    if (strcmp(key, "ci95_reached") == 0) {
        *value = r->sequential ? r->ci95_reached : NAN;
        return 0;
    }
    if ((k = find_figure(r, key, strlen(key))) >= 0) { /* a plain figure: its mean */
        *value = r->figure[k].stats.mean;
        return 0;
    }
    if ((st = split_statistic(key, &base_len)) < 0 || (k = find_figure(r, key, base_len)) < 0)
        return -1;
    *value = stat_value(&r->figure[k].stats, (size_t)st);
    return 0;
}

int cd_replicates_next_round(const cd_replicate_rule *rule, const cd_summary *runs, int n_done, int *ci95_reached)
{
    int cap = cd_replicate_rule_max(rule);
    double x[CD_MAX_REPLICATES];
    cd_stats st;
    *ci95_reached = 0;
    if (n_done == 0)
        return rule->until[0] ? (rule->min_replicates < cap ? rule->min_replicates : cap) : rule->replicates;
    for (int i = 0; i < n_done; i++)
        if (runs[i].status != CD_OK)
            return 0; /* the point has failed: more runs would not change that */
    if (!rule->until[0])
        return 0;
    for (int i = 0; i < n_done && i < CD_MAX_REPLICATES; i++)
        if (cd_summary_get(&runs[i], rule->until, &x[i]) != 0)
            x[i] = NAN;
    if (cd_stats_compute(x, n_done, &st) == 0 && st.ci95 <= rule->relative_ci95 * fabs(st.mean)) {
        *ci95_reached = 1;
        return 0;
    }
    if (n_done >= cap)
        return 0;
    return rule->batch < cap - n_done ? rule->batch : cap - n_done;
}

int cd_case_has_replicate_key(const cd_case *c, const char *key)
{
    char base[64];
    size_t base_len;
    if (strcmp(key, "replicates") == 0 || strcmp(key, "ci95_reached") == 0 || cd_case_has_summary_key(c, key))
        return 1;
    if (split_statistic(key, &base_len) < 0 || base_len >= sizeof base)
        return 0;
    snprintf(base, sizeof base, "%.*s", (int)base_len, key);
    return cd_case_has_summary_key(c, base);
}

int cd_replicate_columns(const cd_case *c, const char *key, char (*out)[64], int max)
{
    if (!cd_case_has_summary_key(c, key)) {
        if (max > 0)
            snprintf(out[0], sizeof out[0], "%s", key);
        return 1;
    }
    for (size_t k = 0; k < N_STATS && (int)k < max; k++)
        snprintf(out[k], sizeof out[k], "%.*s_%s", (int)(sizeof out[k] - 6), key, stat_names[k]);
    return (int)N_STATS;
}

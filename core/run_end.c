/* run_end: what ends a run (see run_end.h). */
#include "run_end.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cd_math.h"

/* The keys that end a run, by cd_run_end_kind. */
static const struct {
    const char *section, *key;
} ends[] = {{"run", "duration_s"}, {"cutting", "revolutions"}, {"cutting", "volume_m3"}};
#define N_ENDS (sizeof ends / sizeof ends[0])

/* The figures a work end adds (cd_summary.extra). */
static const char *const work_keys[] = {"cut_revolutions", "cut_volume_m3"};

/* The longest run: plausible[] of case.c bounds duration_s and max_duration_s by it too. */
#define LONGEST_RUN_S 3600.0

/* "[S] K (WHERE)" of ends[i], for messages. */
static void end_where(const cd_params *p, size_t i, char *buf, size_t len)
{
    snprintf(buf, len, "[%s] %s (%s)", ends[i].section, ends[i].key, cd_params_where(p, ends[i].section, ends[i].key));
}

/* Which of ends[] ends the run: the one given, the command line's before the files'. The
 * replaced ones are marked used: they are not typos. */
static int choose(cd_run_end *e, cd_params *p, char *err, size_t errlen)
{
    int chosen[2] = {-1, -1}, second[2] = {-1, -1}; /* by level: 0 files, 1 --set */
    for (size_t i = 0; i < N_ENDS; i++) {
        const char *w = cd_params_where(p, ends[i].section, ends[i].key);
        int level = strcmp(w, "--set") == 0;
        if (w[0] == '?')
            continue;
        if (chosen[level] < 0)
            chosen[level] = (int)i;
        else if (second[level] < 0)
            second[level] = (int)i;
    }
    for (int level = 1; level >= 0; level--) {
        char a[600], b[600];
        if (chosen[level] < 0)
            continue;
        if (second[level] >= 0) {
            end_where(p, (size_t)chosen[level], a, sizeof a);
            end_where(p, (size_t)second[level], b, sizeof b);
            snprintf(err, errlen, "%s and %s: exactly one of [run] duration_s, [cutting] revolutions and [cutting] volume_m3 "
                     "ends the run", a, b);
            return -1;
        }
        for (size_t i = 0; i < N_ENDS; i++) {
            double v;
            if ((int)i != chosen[level] && cd_params_peek_double(p, ends[i].section, ends[i].key, CD_PARAM_ANY, &v, err, errlen) < 0)
                return -1;
        }
        e->kind = (cd_run_end_kind)chosen[level];
        return 0;
    }
    if (cd_params_get_double_req(p, "run", "duration_s", CD_PARAM_POSITIVE, &e->t_end, err, errlen) != 0) {
        size_t n = strlen(err);
        snprintf(err + n, errlen - n, " (or end the run on [cutting] revolutions or [cutting] volume_m3)");
    }
    return -1;
}

int cd_run_end_load(cd_run_end *e, cd_params *p, const cd_machine *m, char *err, size_t errlen)
{
    double volume = NAN;
    memset(e, 0, sizeof *e);
    if (choose(e, p, err, errlen) != 0)
        return -1;
    if (e->kind != CD_END_REVOLUTIONS && cd_params_where(p, "run", "max_duration_s")[0] != '?') {
        cd_params_error(p, "run", "max_duration_s", err, errlen, "caps a run that ends on [cutting] revolutions; this one ends on %s",
                        ends[e->kind].key);
        return -1;
    }
    if (e->kind == CD_END_DURATION)
        return cd_params_get_double(p, "run", "duration_s", CD_PARAM_POSITIVE, &e->t_end, err, errlen) < 0 ? -1 : 0;
    if (!isfinite(m->t_cut) || (e->kind == CD_END_VOLUME && !(m->cut_rate_m3_s > 0.0))) {
        cd_params_error(p, ends[e->kind].section, ends[e->kind].key, err, errlen,
                        "ends the run on the cut, but the case does not cut (no pick load with a slewing speed)");
        return -1;
    }
    if (e->kind == CD_END_VOLUME) {
        if (cd_params_get_double(p, "cutting", "volume_m3", CD_PARAM_POSITIVE, &volume, err, errlen) < 0)
            return -1;
        e->t_end = fmax(m->t_cut, 0.0) + volume / m->cut_rate_m3_s;
        if (e->t_end > LONGEST_RUN_S) {
            cd_params_error(p, "cutting", "volume_m3", err, errlen, "%g m3 at %g m3/h ends the run at %g s: more than %g s", volume,
                            3600.0 * m->cut_rate_m3_s, e->t_end, LONGEST_RUN_S);
            return -1;
        }
        return 0;
    }
    e->t_end = LONGEST_RUN_S; /* a stalled head must not turn for ever */
    if (cd_params_get_double(p, "cutting", "revolutions", CD_PARAM_POSITIVE, &e->revolutions, err, errlen) < 0 ||
        cd_params_get_double(p, "run", "max_duration_s", CD_PARAM_POSITIVE, &e->t_end, err, errlen) < 0)
        return -1;
    if (e->t_end <= m->t_cut) {
        cd_params_error(p, "cutting", "revolutions", err, errlen, "counts from the start of the cut (%g s), after the run's "
                        "longest time ([run] max_duration_s = %g s)", m->t_cut, e->t_end);
        return -1;
    }
    return 0;
}

double cd_run_end_root(const cd_run_end *e, const cd_machine *m, const double *y)
{
    return cd_machine_heads_turned(m, y) - CD_TWO_PI * e->revolutions;
}

int cd_run_end_has_key(const cd_run_end *e, const char *key)
{
    for (size_t i = 0; e->kind != CD_END_DURATION && i < sizeof work_keys / sizeof work_keys[0]; i++)
        if (strcmp(key, work_keys[i]) == 0)
            return 1;
    return 0;
}

void cd_run_end_figures(const cd_run_end *e, const cd_machine *m, const double *y, cd_summary *s)
{
    if (e->kind == CD_END_DURATION)
        return; /* a duration run's figures stay as they were */
    cd_summary_add_extra(s, work_keys[0], cd_machine_heads_turned(m, y) / CD_TWO_PI);
    cd_summary_add_extra(s, work_keys[1], m->cut_rate_m3_s * fmax(0.0, s->t_end_s - fmax(m->t_cut, 0.0)));
}

/* load_profile: prescribed head loads (see load_profile.h). */
#include "load_profile.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "csv.h"

static void profile_free(void *data)
{
    cd_load_profile *lp = data;
    if (!lp)
        return;
    free(lp->t);
    free(lp->torque);
    free(lp);
}

/* A profile with no rows yet and the keys both kinds share (heads, stall_speed_rad_s). */
static cd_load_profile *profile_new(cd_params *p, const char *section, char *err, size_t errlen)
{
    cd_load_profile *lp = calloc(1, sizeof *lp);
    if (!lp) {
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    lp->stall_speed_rad_s = 0.2;
    lp->at_s = lp->end_s = INFINITY;
    if (cd_head_load_read_heads(p, section, "heads", &lp->named, err, errlen) < 0 ||
        cd_params_get_double(p, section, "stall_speed_rad_s", CD_PARAM_POSITIVE, &lp->stall_speed_rad_s, err, errlen) < 0) {
        profile_free(lp);
        return NULL;
    }
    return lp;
}

static int check_end(const cd_load_profile *lp, cd_params *p, const char *section, const char *start_key, char *err,
                     size_t errlen)
{
    if (lp->end_s <= lp->at_s) {
        cd_params_error(p, section, "end_s", err, errlen, "end_s = %g s is not after %s = %g s", lp->end_s, start_key,
                        lp->at_s);
        return -1;
    }
    return 0;
}

/* A step from its keys: initial_key (NULL: 0 N m) until at_key, then final_key, and back at
 * end_s when given. */
static int read_step(cd_params *p, const char *section, const char *initial_key, const char *final_key,
                     const char *at_key, void **data, char *err, size_t errlen)
{
    cd_load_profile *lp = profile_new(p, section, err, errlen);
    if (!lp)
        return -1;
    if ((initial_key && cd_params_get_double_req(p, section, initial_key, CD_PARAM_ANY, &lp->initial, err, errlen) != 0) ||
        cd_params_get_double_req(p, section, final_key, CD_PARAM_ANY, &lp->final, err, errlen) != 0 ||
        cd_params_get_double_req(p, section, at_key, CD_PARAM_NONNEGATIVE, &lp->at_s, err, errlen) != 0 ||
        cd_params_get_double(p, section, "end_s", CD_PARAM_POSITIVE, &lp->end_s, err, errlen) < 0 ||
        check_end(lp, p, section, at_key, err, errlen) != 0) {
        profile_free(lp);
        return -1;
    }
    *data = lp;
    return 0;
}

static int step_read(cd_params *p, const char *section, void **data, char *err, size_t errlen)
{
    return read_step(p, section, "initial_Nm", "final_Nm", "at_s", data, err, errlen);
}

/* [load step] head_torque_Nm, start_s, end_s: the step 0 -> head_torque_Nm */
static int old_step_read(cd_params *p, const char *section, void **data, char *err, size_t errlen)
{
    return read_step(p, section, NULL, "head_torque_Nm", "start_s", data, err, errlen);
}

static int series_read(cd_params *p, const char *section, void **data, char *err, size_t errlen)
{
    char path[1024];
    cd_csv t;
    int ct, cm, rc = -1;
    cd_load_profile *lp = profile_new(p, section, err, errlen);
    if (!lp)
        return -1;
    if (cd_params_get_path(p, section, "file", path, sizeof path, err, errlen) != 0) {
        if (!err[0])
            cd_params_error(p, section, "file", err, errlen, "kind = csv needs 'file' (columns t_s, torque_Nm)");
        profile_free(lp);
        return -1;
    }
    if (cd_csv_read(path, &t, err, errlen) != 0) {
        profile_free(lp);
        return -1;
    }
    if ((ct = cd_csv_require_column(&t, "t_s", err, errlen)) < 0 || (cm = cd_csv_require_column(&t, "torque_Nm", err, errlen)) < 0)
        goto done;
    if (t.n_rows < 1) {
        snprintf(err, errlen, "%s: no rows", path);
        goto done;
    }
    lp->n = t.n_rows;
    lp->t = malloc(t.n_rows * sizeof(double));
    lp->torque = malloc(t.n_rows * sizeof(double));
    if (!lp->t || !lp->torque) {
        snprintf(err, errlen, "out of memory");
        goto done;
    }
    for (size_t i = 0; i < t.n_rows; i++) {
        lp->t[i] = cd_csv_at(&t, i, (size_t)ct);
        lp->torque[i] = cd_csv_at(&t, i, (size_t)cm);
        if (i > 0 && !(lp->t[i] > lp->t[i - 1])) {
            snprintf(err, errlen, "%s:%d: column 't_s': times must increase (%g after %g)", path, t.line_of_row[i], lp->t[i], lp->t[i - 1]);
            goto done;
        }
    }
    rc = 0;
done:
    cd_csv_free(&t);
    if (rc != 0)
        profile_free(lp);
    else
        *data = lp;
    return rc;
}

static double step_torque(const cd_load_profile *lp, double t)
{
    return t < lp->at_s || t >= lp->end_s ? lp->initial : lp->final;
}

static double series_torque(const cd_load_profile *lp, double t)
{
    size_t lo = 0, hi;
    if (t <= lp->t[0])
        return lp->torque[0];
    if (t >= lp->t[lp->n - 1])
        return lp->torque[lp->n - 1];
    hi = lp->n - 1;
    while (hi - lo > 1) { /* bisection: the row pair around t */
        size_t mid = (lo + hi) / 2;
        if (lp->t[mid] <= t)
            lo = mid;
        else
            hi = mid;
    }
    return lp->torque[lo] + (lp->torque[hi] - lp->torque[lo]) * (t - lp->t[lo]) / (lp->t[hi] - lp->t[lo]);
}

double cd_load_profile_torque(const cd_load_profile *lp, double t) { return lp->t ? series_torque(lp, t) : step_torque(lp, t); }

static void profile_traits(const void *data, cd_head_load_traits *tr)
{
    const cd_load_profile *lp = data;
    tr->n_heads = lp->named.n_heads;
    memcpy(tr->head_dof, lp->named.head_dof, sizeof tr->head_dof);
    tr->heads_section = lp->named.heads_section;
}

static void profile_add_torques(const void *data, double t, int n_heads, const cd_head_motion *hm, double *torque,
                                int *engaged)
{
    const cd_load_profile *lp = data;
    (void)engaged;
    cd_head_load_share(cd_load_profile_torque(lp, t), lp->stall_speed_rad_s, n_heads, hm, torque);
}

static double profile_prescribed(const void *data, double t) { return cd_load_profile_torque(data, t); }

static int step_jump_times(const void *data, double *times, int max)
{
    const cd_load_profile *lp = data;
    int n = 0;
    if (n < max && isfinite(lp->at_s))
        times[n++] = lp->at_s;
    if (n < max && isfinite(lp->end_s))
        times[n++] = lp->end_s;
    return n;
}

const cd_head_load_kind cd_head_load_step = {
    .name = "step",
    .description = "prescribed load profile",
    .read = step_read,
    .free = profile_free,
    .traits = profile_traits,
    .add_torques = profile_add_torques,
    .prescribed = profile_prescribed,
    .jump_times = step_jump_times,
};

const cd_head_load_kind cd_head_load_series = {
    .name = "csv",
    .description = "prescribed load profile",
    .read = series_read,
    .free = profile_free,
    .traits = profile_traits,
    .add_torques = profile_add_torques,
    .prescribed = profile_prescribed,
    .jump_times = NULL, /* a series only kinks at its rows */
};

const cd_head_load_kind cd_head_load_old_step = {
    .name = "load step",
    .description = "load step",
    .read = old_step_read,
    .free = profile_free,
    .traits = profile_traits,
    .add_torques = profile_add_torques,
    .prescribed = profile_prescribed,
    .jump_times = step_jump_times,
};

/* load_profile: prescribed head load (see load_profile.h). */
#include "load_profile.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "csv.h"

static int load_csv(cd_load_profile *lp, cd_params *p, char *err, size_t errlen)
{
    char path[1024];
    cd_csv t;
    int ct, cm;
    if (cd_params_get_path(p, "load profile", "file", path, sizeof path, err, errlen) != 0) {
        if (!err[0])
            cd_params_error(p, "load profile", "file", err, errlen, "kind = csv needs 'file' (columns t_s, torque_Nm)");
        return -1;
    }
    if (cd_csv_read(path, &t, err, errlen) != 0)
        return -1;
    if ((ct = cd_csv_require_column(&t, "t_s", err, errlen)) < 0 || (cm = cd_csv_require_column(&t, "torque_Nm", err, errlen)) < 0) {
        cd_csv_free(&t);
        return -1;
    }
    if (t.n_rows < 1) {
        snprintf(err, errlen, "%s: no rows", path);
        cd_csv_free(&t);
        return -1;
    }
    lp->n = t.n_rows;
    lp->t = malloc(t.n_rows * sizeof(double));
    lp->torque = malloc(t.n_rows * sizeof(double));
    if (!lp->t || !lp->torque) {
        snprintf(err, errlen, "out of memory");
        cd_csv_free(&t);
        return -1;
    }
    for (size_t i = 0; i < t.n_rows; i++) {
        lp->t[i] = cd_csv_at(&t, i, (size_t)ct);
        lp->torque[i] = cd_csv_at(&t, i, (size_t)cm);
        if (i > 0 && !(lp->t[i] > lp->t[i - 1])) {
            snprintf(err, errlen, "%s:%d: column 't_s': times must increase (%g after %g)", path, t.line_of_row[i], lp->t[i], lp->t[i - 1]);
            cd_csv_free(&t);
            return -1;
        }
    }
    cd_csv_free(&t);
    return 0;
}

int cd_load_profile_load(cd_load_profile *lp, cd_params *p, char *err, size_t errlen)
{
    static const char *const kinds[] = {"step", "csv", NULL};
    memset(lp, 0, sizeof *lp);
    lp->at_s = INFINITY;
    if (!cd_params_has_section(p, "load profile"))
        return 1;
    if (cd_params_get_choice(p, "load profile", "kind", kinds, &lp->kind, err, errlen) != 0) {
        if (!err[0])
            cd_params_error(p, "load profile", "kind", err, errlen, "missing key 'kind' (step | csv)");
        return -1;
    }
    if (lp->kind == 1) {
        if (load_csv(lp, p, err, errlen) != 0) {
            cd_load_profile_free(lp);
            return -1;
        }
        return 0;
    }
    if (cd_params_get_double_req(p, "load profile", "initial_Nm", CD_PARAM_ANY, &lp->initial, err, errlen) != 0 ||
        cd_params_get_double_req(p, "load profile", "final_Nm", CD_PARAM_ANY, &lp->final, err, errlen) != 0 ||
        cd_params_get_double_req(p, "load profile", "at_s", CD_PARAM_NONNEGATIVE, &lp->at_s, err, errlen) != 0)
        return -1;
    return 0;
}

void cd_load_profile_free(cd_load_profile *lp)
{
    free(lp->t);
    free(lp->torque);
    memset(lp, 0, sizeof *lp);
}

double cd_load_profile_torque(const cd_load_profile *lp, double t)
{
    size_t lo = 0, hi;
    if (lp->kind == 0)
        return t < lp->at_s ? lp->initial : lp->final;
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

double cd_load_profile_jump_time(const cd_load_profile *lp) { return lp->kind == 0 ? lp->at_s : INFINITY; }

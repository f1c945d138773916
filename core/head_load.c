/* head_load: the seam between a machine and the loads on its heads. See head_load.h. */
#include "head_load.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cd_math.h"
#include "cutting_load.h"
#include "event.h"
#include "load_profile.h"

/* Sections read by one kind each. */
static const struct {
    const char *section;
    const cd_head_load_kind *kind;
} fixed_sections[] = {
    {"cutting", &cd_head_load_picks},
    {"load step", &cd_head_load_old_step}, /* machine A's older spelling of a step */
};
/* The kinds [load profile] kind = ... chooses among, NULL-terminated. */
static const cd_head_load_kind *const profile_kinds[] = {&cd_head_load_step, &cd_head_load_series, NULL};

#define PROFILE_SECTION "load profile"

int cd_head_load_read_heads(cd_params *p, const char *section, const char *key, cd_head_load_traits *tr,
                            char *err, size_t errlen)
{
    const char *heads = NULL; /* no default: a profile's heads are the pick load's */
    char buf[256], *save = NULL;
    int rc = cd_params_get_string(p, section, key, &heads, err, errlen);
    if (rc != 0)
        return rc;
    snprintf(buf, sizeof buf, "%s", heads);
    tr->n_heads = 0;
    tr->heads_section = section;
    for (char *tok = strtok_r(buf, ", ", &save); tok; tok = strtok_r(NULL, ", ", &save)) {
        if (tr->n_heads >= CD_MAX_HEADS || strlen(tok) >= sizeof tr->head_dof[0]) {
            cd_params_error(p, section, key, err, errlen, "at most %d head DOF names of at most %d characters",
                            CD_MAX_HEADS, CD_HEAD_NAME_LEN - 1);
            return -1;
        }
        snprintf(tr->head_dof[tr->n_heads++], sizeof tr->head_dof[0], "%s", tok);
    }
    if (tr->n_heads == 0) {
        cd_params_error(p, section, key, err, errlen, "no head DOF named");
        return -1;
    }
    return 0;
}

void cd_head_load_share(double total, double stall_speed_rad_s, int n_heads, const cd_head_motion *hm, double *torque)
{
    double share = total / n_heads;
    for (int h = 0; h < n_heads; h++)
        torque[h] += cd_smoothstep(hm->w[h] / stall_speed_rad_s) * share;
}

void cd_head_load_free(cd_head_load *hl)
{
    if (!hl)
        return;
    for (int i = 0; i < hl->n_terms; i++)
        hl->kind[i]->free(hl->data[i]);
    memset(hl, 0, sizeof *hl);
}

static int add_term(cd_head_load *hl, const cd_head_load_kind *kind, cd_params *p, const char *section, char *err,
                    size_t errlen)
{
    void *data = NULL;
    if (kind->read(p, section, &data, err, errlen) != 0)
        return -1;
    hl->kind[hl->n_terms] = kind;
    hl->data[hl->n_terms] = data;
    hl->n_terms++;
    return 0;
}

static int read_terms(cd_head_load *hl, cd_params *p, char *err, size_t errlen)
{
    for (size_t i = 0; i < sizeof fixed_sections / sizeof fixed_sections[0]; i++)
        if (cd_params_has_section(p, fixed_sections[i].section) &&
            add_term(hl, fixed_sections[i].kind, p, fixed_sections[i].section, err, errlen) != 0)
            return -1;
    if (cd_params_has_section(p, PROFILE_SECTION)) {
        const char *names[sizeof profile_kinds / sizeof profile_kinds[0]];
        char list[128] = "";
        int k = -1; /* required: no default kind */
        for (int i = 0; profile_kinds[i]; i++) {
            names[i] = profile_kinds[i]->name;
            snprintf(list + strlen(list), sizeof list - strlen(list), "%s%s", i ? " | " : "", names[i]);
        }
        names[sizeof profile_kinds / sizeof profile_kinds[0] - 1] = NULL;
        if (cd_params_get_choice(p, PROFILE_SECTION, "kind", names, &k, err, errlen) != 0) {
            if (!err[0])
                cd_params_error(p, PROFILE_SECTION, "kind", err, errlen, "missing key 'kind' (%s)", list);
            return -1;
        }
        if (add_term(hl, profile_kinds[k], p, PROFILE_SECTION, err, errlen) != 0)
            return -1;
    }
    if (hl->n_terms == 0) {
        snprintf(err, errlen, "the case has no head load: a [cutting] section (pick by pick) or a [load profile]");
        return -1;
    }
    return 0;
}

/* The heads: those the terms name (all alike), else the machine's own head. */
static int merge_heads(cd_head_load *hl, const cd_head_load_traits *tr, cd_params *p, char *err, size_t errlen)
{
    if (tr->n_heads == 0)
        return 0;
    if (hl->n_heads == 0) {
        hl->n_heads = tr->n_heads;
        memcpy(hl->head_dof, tr->head_dof, sizeof hl->head_dof);
        hl->heads_section = tr->heads_section;
        return 0;
    }
    for (int h = 0; h < tr->n_heads; h++)
        if (tr->n_heads != hl->n_heads || strcmp(tr->head_dof[h], hl->head_dof[h]) != 0) {
            cd_params_error(p, tr->heads_section, "heads", err, errlen, "the loads name other heads than [%s] heads",
                            hl->heads_section);
            return -1;
        }
    return 0;
}

int cd_head_load_build(cd_head_load *hl, cd_params *p, const char *default_head, char *err, size_t errlen)
{
    memset(hl, 0, sizeof *hl);
    hl->cut_start_s = INFINITY;
    hl->cut_rate_m3_s = NAN;
    hl->min_ramp_rad = INFINITY;
    hl->rock_seed = NAN;
    if (read_terms(hl, p, err, errlen) != 0)
        goto fail;
    for (int i = 0; i < hl->n_terms; i++) {
        cd_head_load_traits tr = {0, {{0}}, NULL, 0.0, INFINITY, NAN, INFINITY, NAN, {0}};
        hl->kind[i]->traits(hl->data[i], &tr);
        if (merge_heads(hl, &tr, p, err, errlen) != 0)
            goto fail;
        if (tr.feed_filter_s > 0.0)
            hl->feed_filter_s = tr.feed_filter_s;
        hl->cut_start_s = fmin(hl->cut_start_s, tr.cut_start_s);
        if (!isnan(tr.cut_rate_m3_s))
            hl->cut_rate_m3_s = tr.cut_rate_m3_s;
        hl->min_ramp_rad = fmin(hl->min_ramp_rad, tr.min_ramp_rad);
        if (!isnan(tr.rock_seed))
            hl->rock_seed = tr.rock_seed;
        for (int h = 0; h < tr.n_heads; h++) /* merge_heads: the same heads in the same order */
            hl->pick_passes[h] += tr.pick_passes[h];
    }
    if (hl->n_heads == 0) {
        if (!default_head) {
            cd_params_error(p, PROFILE_SECTION, "heads", err, errlen,
                            "name the loaded heads (drivetrain DOFs, e.g. heads = head_1, head_2)");
            goto fail;
        }
        hl->n_heads = 1;
        snprintf(hl->head_dof[0], sizeof hl->head_dof[0], "%s", default_head);
        hl->heads_section = "drive";
    }
    hl->n_feed_states = hl->feed_filter_s > 0.0 ? hl->n_heads : 0;
    for (int h = 0; h < CD_MAX_HEADS; h++)
        hl->theta_cut[h] = NAN;
    return 0;
fail:
    cd_head_load_free(hl);
    return -1;
}

void cd_head_load_torques(const cd_head_load *hl, double t, cd_head_motion *hm, double *torque, int *engaged)
{
    int n_engaged = 0;
    hm->theta_cut = hl->theta_cut;
    for (int h = 0; h < hl->n_heads; h++)
        torque[h] = 0.0;
    for (int i = 0; i < hl->n_terms; i++)
        hl->kind[i]->add_torques(hl->data[i], t, hl->n_heads, hm, torque, &n_engaged);
    for (int h = 0; hl->coupled_torque_Nm != 0.0 && h < hl->n_heads; h++)
        torque[h] += hl->coupled_torque_Nm / hl->n_heads;
    if (engaged)
        *engaged = n_engaged;
}

double cd_head_load_prescribed(const cd_head_load *hl, double t)
{
    double total = 0.0;
    for (int i = 0; i < hl->n_terms; i++)
        if (hl->kind[i]->prescribed)
            total += hl->kind[i]->prescribed(hl->data[i], t);
    return total;
}

void cd_head_load_start_cutting(cd_head_load *hl, const double *theta)
{
    for (int h = 0; h < hl->n_heads; h++)
        hl->theta_cut[h] = theta[h];
    hl->cutting = 1;
}

void cd_head_load_begin_run(cd_head_load *hl, const double *theta)
{
    hl->cutting = 0;
    for (int h = 0; h < CD_MAX_HEADS; h++)
        hl->theta_cut[h] = NAN;
    if (hl->cut_start_s <= 0.0)
        cd_head_load_start_cutting(hl, theta);
}

double cd_head_load_turned(const cd_head_load *hl, const double *theta)
{
    double sum = 0.0;
    if (!hl->cutting || hl->n_heads == 0)
        return 0.0;
    /* the mean: geared heads differ only by their twist, which should not pick the end */
    for (int h = 0; h < hl->n_heads; h++)
        sum += theta[h] - hl->theta_cut[h];
    return sum / hl->n_heads;
}

#define MAX_JUMPS 8

/* The jump times of term i into jumps[MAX_JUMPS]; their count. */
static int jumps_of(const cd_head_load *hl, int i, double *jumps)
{
    return hl->kind[i]->jump_times ? hl->kind[i]->jump_times(hl->data[i], jumps, MAX_JUMPS) : 0;
}

double cd_head_load_next_event(const cd_head_load *hl, double t)
{
    double best = INFINITY, jumps[MAX_JUMPS];
    if (!hl->cutting)
        best = cd_event_earliest(best, hl->cut_start_s, t);
    for (int i = 0; i < hl->n_terms; i++) {
        int n = jumps_of(hl, i, jumps);
        for (int j = 0; j < n; j++)
            best = cd_event_earliest(best, jumps[j], t);
    }
    return best;
}

int cd_head_load_event(cd_head_load *hl, double t, const double *theta)
{
    int flags = 0;
    double jumps[MAX_JUMPS];
    for (int i = 0; i < hl->n_terms; i++) {
        int n = jumps_of(hl, i, jumps);
        for (int j = 0; j < n; j++)
            if (cd_event_at(jumps[j], t))
                flags |= CD_EVENT_RESTART; /* the load jumps */
    }
    if (!hl->cutting && cd_event_at(hl->cut_start_s, t)) {
        cd_head_load_start_cutting(hl, theta);
        flags |= CD_EVENT_CUT_STARTED;
    }
    return flags;
}

void cd_head_load_describe(const cd_head_load *hl, char *buf, size_t buflen)
{
    size_t used = 0;
    buf[0] = '\0';
    for (int i = 0; i < hl->n_terms && used < buflen; i++) {
        int w = snprintf(buf + used, buflen - used, "%s%s", i ? " + " : "", hl->kind[i]->description);
        used += w > 0 ? (size_t)w : 0;
    }
}

static const cd_input_def coupled_torque = {
    "head.torque_Nm", "Nm", "torque a coupled model adds on the heads (total, opposing rotation, shared equally)",
    -1e7, 1e7};

/* Input i of the load as (term, index in the term); term -1 is the coupled torque. */
static int locate_input(const cd_head_load *hl, int i, int *term)
{
    *term = -1;
    if (i == 0)
        return 0;
    i--;
    for (int k = 0; k < hl->n_terms; k++) {
        if (i < hl->kind[k]->n_inputs) {
            *term = k;
            return i;
        }
        i -= hl->kind[k]->n_inputs;
    }
    return -1;
}

int cd_head_load_n_inputs(const cd_head_load *hl)
{
    int n = 1;
    for (int k = 0; k < hl->n_terms; k++)
        n += hl->kind[k]->n_inputs;
    return n;
}

const cd_input_def *cd_head_load_input(const cd_head_load *hl, int i)
{
    int term, j = i >= 0 ? locate_input(hl, i, &term) : -1;
    return j < 0 ? NULL : term < 0 ? &coupled_torque : &hl->kind[term]->inputs[j];
}

double cd_head_load_get_input(const cd_head_load *hl, int i)
{
    int term, j = locate_input(hl, i, &term);
    return j < 0 ? NAN : term < 0 ? hl->coupled_torque_Nm : hl->kind[term]->get_input(hl->data[term], j);
}

int cd_head_load_set_input(cd_head_load *hl, int i, double value)
{
    int term, j = locate_input(hl, i, &term);
    if (j < 0)
        return 0;
    if (term < 0)
        hl->coupled_torque_Nm = value;
    else
        hl->kind[term]->set_input(hl->data[term], j, value);
    return CD_EVENT_RESTART;
}

/* cutting_load: pick-by-pick head load (MODELS.md A4, B5). See cutting_load.h. */
#include "cutting_load.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cd_math.h"
#include "csv.h"


/* Two cutting lines closer than this are one line (mm). */
#define SAME_LINE_MM 0.5

void cd_cutting_load_free(cd_cutting_load *cl)
{
    if (!cl)
        return;
    free(cl->picks);
    free(cl->cached_pass);
    free(cl->cached_factor);
    free(cl->layer_pick);
    memset(cl, 0, sizeof *cl);
}

double cd_chip_thickness_mm(double v, double n_rev_s, int m, double phi)
{
    return 1000.0 * v / (n_rev_s * (double)m) * sin(phi);
}

double cd_pick_force(const cd_cutting_load *cl, const cd_pick *pk, double h_mm, double s)
{
    return cl->contact_strength_MPa * s *
           (cl->k_type * cl->k_geometry * cl->k_angle * (0.25 + 0.018 * pk->spacing * h_mm) +
            0.1 * cl->dull_area_mm2);
}

/* splitmix64: a counter-based mix, so every (seed, pick, pass) has its own draw. */
static uint64_t mix64(uint64_t z)
{
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

static double uniform_open(uint64_t bits)
{
    return ((double)(bits >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

double cd_strength_factor(const cd_cutting_load *cl, int pick, int64_t pass)
{
    uint64_t key, a, b;
    double u1, u2, z;
    if (cl->strength_sigma == 0.0)
        return 1.0;
    key = mix64(cl->seed ^ mix64((uint64_t)pick * 0x100000001b3ULL ^ mix64((uint64_t)pass)));
    a = mix64(key);
    b = mix64(a);
    u1 = uniform_open(a);
    u2 = uniform_open(b);
    z = sqrt(-2.0 * log(u1)) * cos(CD_TWO_PI * u2);
    return exp(cl->strength_sigma * z - 0.5 * cl->strength_sigma * cl->strength_sigma);
}

/* (int64_t)floor(x) for |x| < 2^63, without the library call (once per pick per evaluation) */
static inline int64_t floor_to_int(double x)
{
    int64_t i = (int64_t)x; /* truncates toward zero: one too high for a negative non-integer */
    return (double)i > x ? i - 1 : i;
}

void cd_cutting_load_torques(const cd_cutting_load *cl, const double *theta, const double *w,
                             const double *w_feed, const double *theta_cut, double *torque, int *engaged)
{
    int n_engaged = 0;
    double feed_mm[CD_MAX_HEADS], moving[CD_MAX_HEADS];
    for (int h = 0; h < cl->n_heads; h++) {
        double n_rev = w_feed[h] / CD_TWO_PI;
        torque[h] = 0.0;
        /* picks cut only while the head turns into the rock: a stalled head is held, not
         * driven backwards (C1 fade over stall_speed) */
        moving[h] = cd_smoothstep(w[h] / cl->stall_speed_rad_s);
        /* feed per revolution and line, before dividing by m; a head that has (nearly)
         * stopped meets the rock with the whole reach of its picks, not an infinite chip */
        feed_mm[h] = n_rev * 1e5 > cl->slew_speed_m_s ? 1000.0 * cl->slew_speed_m_s / n_rev : 1e8;
    }
    for (int l = 0; l < cl->n_layer; l++) {
        int i = cl->layer_pick[l];
        const cd_pick *pk = &cl->picks[i];
        double pos, phi, weight, h_mm;
        int64_t pass;
        if (!isfinite(theta_cut[pk->head]))
            continue;
        pos = theta[pk->head] + pk->angle;
        pass = floor_to_int(pos / CD_TWO_PI);
        phi = pos - CD_TWO_PI * (double)pass;
        if (phi >= pk->arc)
            continue;
        /* the face this pass meets was only there if the pass began after cutting started */
        if (CD_TWO_PI * (double)pass - pk->angle < theta_cut[pk->head])
            continue;
        weight = moving[pk->head] * cd_smoothstep(phi / pk->ramp_in) * cd_smoothstep((pk->arc - phi) / pk->ramp_out);
        if (weight <= 0.0)
            continue;
        h_mm = fmin(feed_mm[pk->head] / (double)pk->per_line * sin(phi), cl->max_chip_mm);
        if (cl->cached_pass[i] != pass) {
            cl->cached_pass[i] = pass;
            cl->cached_factor[i] = cd_strength_factor(cl, i, pass);
        }
        torque[pk->head] += weight * cd_pick_force(cl, pk, h_mm, cl->cached_factor[i]) * pk->radius;
        n_engaged++;
    }
    if (engaged)
        *engaged = n_engaged;
}

/* Counts picks per cutting line and the spacing to the nearest neighbouring line of the head. */
static void derive_line_geometry(cd_cutting_load *cl)
{
    for (int i = 0; i < cl->n_picks; i++) {
        cd_pick *pk = &cl->picks[i];
        double nearest = INFINITY;
        pk->per_line = 0;
        for (int j = 0; j < cl->n_picks; j++) {
            const cd_pick *q = &cl->picks[j];
            double d;
            if (q->head != pk->head)
                continue;
            d = fabs(q->line_mm - pk->line_mm);
            if (d < SAME_LINE_MM)
                pk->per_line++;
            else if (d < nearest)
                nearest = d;
        }
        pk->spacing = isfinite(nearest) ? nearest : 0.0;
    }
}

static int read_lacing(cd_cutting_load *cl, cd_params *p, char *err, size_t errlen)
{
    char path[1024];
    cd_csv t;
    int c_head, c_line, c_rad, c_ang, rc = -1;
    if (cd_params_get_path(p, "cutting", "lacing", path, sizeof path, err, errlen) != 0) {
        if (!err[0])
            snprintf(err, errlen, "missing key 'lacing' in section [cutting] (the head-lacing CSV file)");
        return -1;
    }
    if (cd_csv_read(path, &t, err, errlen) != 0)
        return -1;
    if ((c_head = cd_csv_require_column(&t, "head", err, errlen)) < 0 ||
        (c_line = cd_csv_require_column(&t, "line_mm", err, errlen)) < 0 ||
        (c_rad = cd_csv_require_column(&t, "radius_mm", err, errlen)) < 0 ||
        (c_ang = cd_csv_require_column(&t, "angle_deg", err, errlen)) < 0)
        goto done;
    if (t.n_rows == 0) {
        snprintf(err, errlen, "%s: the lacing has no picks", path);
        goto done;
    }
    cl->picks = calloc(t.n_rows, sizeof *cl->picks);
    if (!cl->picks) {
        snprintf(err, errlen, "out of memory");
        goto done;
    }
    cl->n_picks = (int)t.n_rows;
    for (size_t r = 0; r < t.n_rows; r++) {
        cd_pick *pk = &cl->picks[r];
        double head = cd_csv_at(&t, r, (size_t)c_head);
        pk->radius = 1e-3 * cd_csv_at(&t, r, (size_t)c_rad);
        pk->line_mm = cd_csv_at(&t, r, (size_t)c_line);
        pk->angle = CD_DEG * cd_csv_at(&t, r, (size_t)c_ang);
        if (head != floor(head) || head < 1 || head > cl->n_heads) {
            snprintf(err, errlen, "%s:%d: column 'head': %g is not a head number 1..%d of [cutting] heads",
                     path, t.line_of_row[r], head, cl->n_heads);
            goto done;
        }
        pk->head = (int)head - 1;
        if (!(pk->radius > 0.0)) {
            snprintf(err, errlen, "%s:%d: column 'radius_mm': must be positive", path, t.line_of_row[r]);
            goto done;
        }
    }
    rc = 0;
done:
    cd_csv_free(&t);
    return rc;
}

static int read_heads(cd_cutting_load *cl, cd_params *p, char *err, size_t errlen)
{
    cd_head_load_traits named;
    int rc = cd_head_load_read_heads(p, "cutting", "heads", &named, err, errlen);
    if (rc > 0)
        snprintf(err, errlen, "missing key 'heads' in section [cutting] (drivetrain DOFs of the heads)");
    if (rc != 0)
        return -1;
    cl->n_heads = named.n_heads;
    memcpy(cl->head_dof, named.head_dof, sizeof cl->head_dof);
    return 0;
}

/* [rock] gives the mean compressive strength rc (MPa) or Protodyakonov's hardness f, with
 * MODELS.md A4's f = Rc / 10 — one of the two. */
static int read_rock(cd_cutting_load *cl, cd_params *p, char *err, size_t errlen)
{
    double f = NAN;
    int has_rc, has_f;
    cl->rc_MPa = NAN;
    if ((has_rc = cd_params_get_double(p, "rock", "rc_MPa", CD_PARAM_POSITIVE, &cl->rc_MPa, err, errlen)) < 0 ||
        (has_f = cd_params_get_double(p, "rock", "f", CD_PARAM_POSITIVE, &f, err, errlen)) < 0)
        return -1;
    if (has_rc == 0 && has_f == 0) {
        cd_params_error(p, "rock", "f", err, errlen, "give the rock's strength once: rc (MPa) or f (Protodyakonov), not both");
        return -1;
    }
    if (has_rc != 0 && has_f != 0) {
        snprintf(err, errlen, "section [rock]: missing key 'rc' (compressive strength, MPa) or 'f' (Protodyakonov hardness)");
        return -1;
    }
    if (has_f == 0)
        cl->rc_MPa = 10.0 * f;
    return 0;
}

int cd_cutting_load_load(cd_cutting_load *cl, cd_params *p, char *err, size_t errlen)
{
    double seed = 1.0, ramp_in_deg = 3.0, ramp_out_deg = 5.0;
    memset(cl, 0, sizeof *cl);
    cl->k_type = cl->k_geometry = cl->k_angle = 1.0;
    cl->feed_filter_s = 0.2;
    cl->max_chip_mm = 80.0;
    cl->stall_speed_rad_s = 0.2;
    if (read_heads(cl, p, err, errlen) != 0 || read_rock(cl, p, err, errlen) != 0 ||
        cd_params_get_double_req(p, "cutting", "contact_strength_per_rc", CD_PARAM_POSITIVE, &cl->contact_strength_per_rc, err, errlen) != 0 ||
        cd_params_get_double(p, "cutting", "k_type", CD_PARAM_POSITIVE, &cl->k_type, err, errlen) < 0 ||
        cd_params_get_double(p, "cutting", "k_geometry", CD_PARAM_POSITIVE, &cl->k_geometry, err, errlen) < 0 ||
        cd_params_get_double(p, "cutting", "k_angle", CD_PARAM_POSITIVE, &cl->k_angle, err, errlen) < 0 ||
        cd_params_get_double_req(p, "cutting", "dull_area_mm2", CD_PARAM_NONNEGATIVE, &cl->dull_area_mm2, err, errlen) != 0 ||
        cd_params_get_double_req(p, "cutting", "web_m", CD_PARAM_POSITIVE, &cl->web_m, err, errlen) != 0 ||
        cd_params_get_double_req(p, "cutting", "layer_height_m", CD_PARAM_POSITIVE, &cl->layer_height_m, err, errlen) != 0 ||
        cd_params_get_double(p, "cutting", "layer_start_mm", CD_PARAM_ANY, &cl->layer_start_mm, err, errlen) < 0 ||
        cd_params_get_double_req(p, "cutting", "slew_speed_m_s", CD_PARAM_NONNEGATIVE, &cl->slew_speed_m_s, err, errlen) != 0 ||
        cd_params_get_double_req(p, "cutting", "start_s", CD_PARAM_NONNEGATIVE, &cl->start_s, err, errlen) != 0 ||
        cd_params_get_double(p, "cutting", "feed_filter_s", CD_PARAM_POSITIVE, &cl->feed_filter_s, err, errlen) < 0 ||
        cd_params_get_double(p, "cutting", "max_chip_mm", CD_PARAM_POSITIVE, &cl->max_chip_mm, err, errlen) < 0 ||
        cd_params_get_double(p, "cutting", "stall_speed_rad_s", CD_PARAM_POSITIVE, &cl->stall_speed_rad_s, err, errlen) < 0 ||
        cd_params_get_double(p, "cutting", "strength_cv", CD_PARAM_NONNEGATIVE, &cl->strength_cv, err, errlen) < 0 ||
        cd_params_get_double(p, "cutting", "seed", CD_PARAM_NONNEGATIVE, &seed, err, errlen) < 0 ||
        cd_params_get_double(p, "cutting", "entry_ramp_deg", CD_PARAM_POSITIVE, &ramp_in_deg, err, errlen) < 0 ||
        cd_params_get_double(p, "cutting", "exit_ramp_deg", CD_PARAM_POSITIVE, &ramp_out_deg, err, errlen) < 0)
        return -1;
    if (seed != floor(seed) || seed > 9.0e15) {
        cd_params_error(p, "cutting", "seed", err, errlen, "the seed must be a non-negative integer");
        return -1;
    }
    if (cl->strength_cv > 1.0) {
        cd_params_error(p, "cutting", "strength_cv", err, errlen, "a coefficient of variation above 1 is not a rock");
        return -1;
    }
    cl->seed = (uint64_t)seed;
    cl->strength_sigma = sqrt(log(1.0 + cl->strength_cv * cl->strength_cv));
    cl->contact_strength_MPa = cl->contact_strength_per_rc * cl->rc_MPa;
    if (read_lacing(cl, p, err, errlen) != 0) {
        cd_cutting_load_free(cl);
        return -1;
    }
    derive_line_geometry(cl);
    cl->cached_pass = malloc((size_t)cl->n_picks * sizeof *cl->cached_pass);
    cl->cached_factor = malloc((size_t)cl->n_picks * sizeof *cl->cached_factor);
    cl->layer_pick = malloc((size_t)(cl->n_picks > 0 ? cl->n_picks : 1) * sizeof *cl->layer_pick);
    if (!cl->cached_pass || !cl->cached_factor || !cl->layer_pick) {
        snprintf(err, errlen, "out of memory");
        cd_cutting_load_free(cl);
        return -1;
    }
    for (int i = 0; i < cl->n_picks; i++)
        cl->cached_pass[i] = INT64_MIN; /* no pass drawn yet */
    cl->min_ramp_rad = INFINITY;
    for (int i = 0; i < cl->n_picks; i++) {
        cd_pick *pk = &cl->picks[i];
        double x = 1.0 - cl->web_m / pk->radius, scale;
        pk->arc = x <= -1.0 ? CD_PI : acos(x);
        pk->in_layer = pk->line_mm >= cl->layer_start_mm - 1e-9 &&
                       pk->line_mm <= cl->layer_start_mm + 1000.0 * cl->layer_height_m + 1e-9;
        pk->ramp_in = CD_DEG * ramp_in_deg;
        pk->ramp_out = CD_DEG * ramp_out_deg;
        scale = (pk->ramp_in + pk->ramp_out) / pk->arc;
        if (scale > 1.0) { /* a very shallow arc: share it between the ramps */
            pk->ramp_in /= scale;
            pk->ramp_out /= scale;
        }
        if (pk->in_layer) {
            cl->layer_pick[cl->n_layer++] = i;
            if (pk->ramp_in < cl->min_ramp_rad)
                cl->min_ramp_rad = pk->ramp_in;
            if (pk->ramp_out < cl->min_ramp_rad)
                cl->min_ramp_rad = pk->ramp_out;
        }
    }
    return 0;
}

/* ---- the head load kind "picks" ---- */

static int picks_read(cd_params *p, const char *section, void **data, char *err, size_t errlen)
{
    cd_cutting_load *cl = malloc(sizeof *cl);
    (void)section; /* [cutting] and [rock] */
    if (!cl) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    if (cd_cutting_load_load(cl, p, err, errlen) != 0) {
        free(cl);
        return -1;
    }
    *data = cl;
    return 0;
}

static void picks_free(void *data)
{
    cd_cutting_load_free(data);
    free(data);
}

static void picks_traits(const void *data, cd_head_load_traits *tr)
{
    const cd_cutting_load *cl = data;
    tr->n_heads = cl->n_heads;
    memcpy(tr->head_dof, cl->head_dof, sizeof tr->head_dof);
    tr->heads_section = "cutting";
    tr->feed_filter_s = cl->feed_filter_s;
    tr->cut_start_s = cl->start_s;
    tr->cut_rate_m3_s = cl->slew_speed_m_s > 0.0 ? cl->layer_height_m * cl->web_m * cl->slew_speed_m_s : NAN;
    tr->min_ramp_rad = cl->min_ramp_rad;
    tr->rock_seed = (double)cl->seed; /* a whole number below 9e15: exact in a double */
    /* picks at one angle enter together: one pass of the excitation */
    for (int i = 0; i < cl->n_picks; i++) {
        const cd_pick *pk = &cl->picks[i];
        int seen = 0;
        if (!pk->in_layer || pk->head < 0 || pk->head >= CD_MAX_HEADS)
            continue;
        for (int j = 0; j < i && !seen; j++) {
            double d = remainder(cl->picks[j].angle - pk->angle, CD_TWO_PI);
            seen = cl->picks[j].in_layer && cl->picks[j].head == pk->head && fabs(d) < 1e-9;
        }
        tr->pick_passes[pk->head] += !seen;
    }
}

static void picks_add_torques(const void *data, double t, int n_heads, const cd_head_motion *hm, double *torque,
                              int *engaged)
{
    double own[CD_MAX_HEADS];
    int n = 0;
    (void)t;
    cd_cutting_load_torques(data, hm->theta, hm->w, hm->w_feed, hm->theta_cut, own, &n);
    for (int h = 0; h < n_heads; h++)
        torque[h] += own[h];
    *engaged += n;
}

/* The rock and the boom's slewing, as a coupled model of the whole roadheader sets them: the
 * bounds are the case's plausibility bounds (case.c). */
static const cd_input_def picks_inputs[] = {
    {"rock.rc_MPa", "MPa", "mean compressive strength of the rock being cut", 0.5, 400.0},
    {"cutting.slew_speed_m_s", "m/s", "slewing speed of the boom (the feed of the picks)", 0.0, 1.0},
};

static double picks_get_input(const void *data, int i)
{
    const cd_cutting_load *cl = data;
    return i == 0 ? cl->rc_MPa : cl->slew_speed_m_s;
}

static void picks_set_input(void *data, int i, double value)
{
    cd_cutting_load *cl = data;
    if (i == 0) {
        cl->rc_MPa = value;
        cl->contact_strength_MPa = cl->contact_strength_per_rc * value; /* as cd_cutting_load_load derives it */
    } else
        cl->slew_speed_m_s = value;
}

const cd_head_load_kind cd_head_load_picks = {
    .name = "picks",
    .description = "pick-by-pick load",
    .read = picks_read,
    .free = picks_free,
    .traits = picks_traits,
    .add_torques = picks_add_torques,
    .prescribed = NULL, /* the pick forces follow the motion: nothing is prescribed */
    .jump_times = NULL, /* and nothing jumps */
    .n_inputs = 2,
    .inputs = picks_inputs,
    .get_input = picks_get_input,
    .set_input = picks_set_input,
};

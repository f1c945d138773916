/* modes_campbell: the Campbell diagram of the drivetrain (modes_campbell.h): its undamped modes
 * against the excitation orders over a range of f_ref or of the head speed, and the crossings
 * inside the range. */
#include "modes_campbell.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "case_view.h"
#include "cd_math.h"
#include "cutdrive.h"
#include "head_load.h"
#include "modes.h"
#include "result_table.h"

#define MAX_EXCITATIONS 64

/* An excitation at per_input x (the motor's revolutions per second) + fixed_Hz. */
typedef struct excitation {
    char name[64];
    double per_input; /* Hz per motor revolution per second: an order of the motor's rotation */
    double fixed_Hz;  /* a line that does not move with the speed */
} excitation;

static void add(excitation *x, int *n, double per_input, double fixed_Hz, const char *fmt, const char *name)
{
    if (*n >= MAX_EXCITATIONS || !(per_input > 0.0 || fixed_Hz > 0.0))
        return;
    snprintf(x[*n].name, sizeof x[*n].name, fmt, name);
    x[*n].per_input = per_input, x[*n].fixed_Hz = fixed_Hz;
    (*n)++;
}

/* 1 when an earlier excitation has the same order (heads that turn alike: one line) */
static int repeats(const excitation *x, int n, double per_input)
{
    for (int i = 0; i < n; i++)
        if (fabs(x[i].per_input - per_input) <= 1e-12 * per_input)
            return 1;
    return 0;
}

/* The excitation orders of dt: the supply, the input (motor) rotation, each head's rotation and
 * pick passing, each distinct toothed mesh (a stage's planets share their teeth and phase DOF:
 * one line), twice the rated slip frequency. */
static int excitations(const cd_drivetrain *dt, const cd_campbell_axis *axis, const int *heads, const int *passes,
                       int n_heads, excitation *x)
{
    int n = 0;
    char name[64];
    if (isfinite(axis->pole_pairs))
        add(x, &n, axis->pole_pairs, 0.0, "%ssupply (synchronous)", "");
    add(x, &n, 1.0, 0.0, "%s rotation", dt->dof_name[dt->input_dof]);
    for (int h = 0; h < n_heads; h++) {
        double rev = 1.0 / fabs(dt->ratio[heads[h]]);
        if (!repeats(x, n, rev))
            add(x, &n, rev, 0.0, "%s rotation", dt->dof_name[heads[h]]);
        snprintf(name, sizeof name, "%.24s pick passing (%d a rev)", dt->dof_name[heads[h]], passes[h]);
        if (passes[h] > 0 && !repeats(x, n, passes[h] * rev))
            add(x, &n, passes[h] * rev, 0.0, "%s", name);
    }
    for (int e = 0; e < dt->n_elements; e++) {
        const cd_tvms *tv = &dt->elements[e].tvms;
        int seen = 0;
        if (!tv->on || !(tv->teeth > 0.0))
            continue;
        for (int p = 0; p < e; p++)
            seen |= dt->elements[p].tvms.on && dt->elements[p].tvms.teeth == tv->teeth &&
                    dt->elements[p].tvms.phase_dof == tv->phase_dof;
        if (seen)
            continue;
        snprintf(name, sizeof name, "%.20s mesh (z %g)", dt->elements[e].group[0] ? dt->elements[e].group : dt->elements[e].name,
                 tv->teeth);
        add(x, &n, tv->teeth / fabs(dt->ratio[tv->phase_dof]), 0.0, "%s", name);
    }
    if (isfinite(axis->slip_Hz))
        add(x, &n, 0.0, 2.0 * axis->slip_Hz, "%stwice the rated slip frequency", "");
    return n;
}

/* value of the first of keys the case gives (NaN: none) */
static double first_value(const cd_case *c, const char *const *keys)
{
    double v;
    for (; *keys; keys++)
        if (cd_case_param_value(c, *keys, &v) == 0)
            return v;
    return NAN;
}

int cd_campbell_axis_of(const cd_case *c, int head_speed, cd_campbell_axis *axis, char *err, size_t errlen)
{
    static const char *const pole_keys[] = {"motor.pole_pairs", "electric motor.pole_pairs", NULL};
    static const char *const supply_keys[] = {"inverter.f_ref_Hz", "electric motor.f_Hz", NULL};
    static const char *const rated_f[] = {"motor rating.rated_frequency_Hz", NULL};
    static const char *const rated_w[] = {"motor rating.rated_speed_rad_s", NULL};
    int heads[CD_MAX_HEADS], passes[CD_MAX_HEADS];
    double n_head, f_supply = first_value(c, supply_keys), f_r = first_value(c, rated_f), w_r = first_value(c, rated_w);
    double f_ref;

    memset(axis, 0, sizeof *axis);
    axis->head_speed = head_speed;
    axis->pole_pairs = first_value(c, pole_keys);
    if (!(axis->pole_pairs >= 1.0))
        axis->pole_pairs = NAN;
    if (cd_case_heads(c, heads, passes) < 1) {
        snprintf(err, errlen, "the case has no loaded head, so no head speed to draw the diagram over");
        return -1;
    }
    n_head = fabs(cd_case_drivetrain(c)->ratio[heads[0]]);
    if (!head_speed) {
        if (cd_case_param_value(c, "inverter.f_ref_Hz", &f_ref) != 0 || !isfinite(axis->pole_pairs)) {
            snprintf(err, errlen, "the case gives no [inverter] f_ref_Hz and [motor] pole_pairs (an inverter-fed "
                                  "machine's): its speed does not follow a reference frequency; draw the diagram over "
                                  "the head speed with --campbell-speed W0,W1,N");
            return -1;
        }
        axis->input_rev_per_x = 1.0 / axis->pole_pairs;
    } else
        axis->input_rev_per_x = n_head / CD_TWO_PI;
    /* the case's own point: its supply frequency at the synchronous speed */
    axis->x_operating = head_speed ? CD_TWO_PI * f_supply / axis->pole_pairs / n_head : f_supply;
    axis->slip_Hz = f_r - axis->pole_pairs * w_r / CD_TWO_PI;
    if (!(axis->slip_Hz > 0.0))
        axis->slip_Hz = NAN;
    return 0;
}

/* a table head from an excitation's name: "G1 pick passing (8 a rev)" -> G1_pick_passing_8_a_rev_Hz */
static void line_head(char *h, size_t len, const char *name)
{
    snprintf(h, len, "%.50s_Hz", name);
    for (char *s = h; *s; s++)
        if (*s == ' ' || *s == '(' || *s == ')')
            *s = '_';
    for (char *s = strstr(h, "__"); s; s = strstr(h, "__")) /* "(40 a rev)_" leaves doubles */
        memmove(s, s + 1, strlen(s));
}

int cd_campbell_write(const cd_case *c, const cd_campbell_axis *axis, const char *case_path, int n_overrides,
                      const char *const *overrides, const cd_frequency_range *r, const char *dir)
{
    const char *axis_name = axis->head_speed ? "head_speed_rad_s" : "f_ref_Hz";
    char err[1024], title[1200];
    const cd_drivetrain *dt;
    excitation x[MAX_EXCITATIONS];
    int heads[CD_MAX_HEADS], passes[CD_MAX_HEADS], n_heads, nx, rc = 1, cols;
    double head_per_x;
    cd_modes m;
    cd_table cross, lines;

    memset(&m, 0, sizeof m);
    memset(&cross, 0, sizeof cross);
    memset(&lines, 0, sizeof lines);
    dt = cd_case_drivetrain(c);
    if (cd_modes_undamped(dt, &m, err, sizeof err) != 0) {
        fprintf(stderr, "cutdrive modes: %s\n", err);
        goto done;
    }
    n_heads = cd_case_heads(c, heads, passes);
    nx = excitations(dt, axis, heads, passes, n_heads, x);
    head_per_x = CD_TWO_PI * axis->input_rev_per_x / fabs(dt->ratio[heads[0]]); /* head rad/s per unit x */
    cols = axis->head_speed ? 5 : 6;
    if (cd_table_init(&cross, cols) != 0 || cd_table_init(&lines, 1 + nx + m.n) != 0) {
        fprintf(stderr, "cutdrive modes: out of memory\n");
        goto done;
    }
    {
        static const char *const head[] = {"excitation", "mode", "frequency_Hz", "speed_margin", "head_speed_rad_s"};
        cd_table_head(&cross, 0, axis_name);
        for (int k = 0; k < cols - 1; k++)
            cd_table_head(&cross, 1 + k, head[k]);
    }
    cd_table_head(&lines, 0, axis_name);
    for (int i = 0; i < nx; i++) {
        char h[64];
        line_head(h, sizeof h, x[i].name);
        cd_table_head(&lines, 1 + i, h);
    }
    for (int k = 0, number = 0; k < m.n; k++) {
        char h[64];
        if (m.mode[k].rigid)
            snprintf(h, sizeof h, "mode_rigid_body_Hz");
        else
            snprintf(h, sizeof h, "mode_%d_Hz", ++number);
        cd_table_head(&lines, 1 + nx + k, h);
    }
    /* every crossing: an order per_input x input_rev_per_x x X meets mode f_m at X = f_m / ...;
     * a fixed line crosses no mode (it meets one only by coincidence, at every speed) */
    for (int k = 0, number = 0; k < m.n; k++) {
        if (m.mode[k].rigid)
            continue;
        number++;
        for (int i = 0; i < nx; i++) {
            double at = x[i].per_input > 0.0 ? m.mode[k].frequency_Hz / (x[i].per_input * axis->input_rev_per_x) : NAN;
            int row;
            if (!(at >= r->f0_Hz && at <= r->f1_Hz))
                continue;
            if ((row = cd_table_add_row(&cross)) < 0)
                goto oom;
            cd_table_set_number(&cross, row, 0, at);
            cd_table_set(&cross, row, 1, "%s", x[i].name);
            cd_table_set(&cross, row, 2, "%d", number);
            cd_table_set_number(&cross, row, 3, m.mode[k].frequency_Hz);
            cd_table_set_number(&cross, row, 4, at / axis->x_operating - 1.0);
            if (!axis->head_speed)
                cd_table_set_number(&cross, row, 5, head_per_x * at);
        }
    }
    for (int g = 0; g < r->n; g++) {
        double at = cd_frequency_range_point(r, g, 0);
        int row = cd_table_add_row(&lines);
        if (row < 0)
            goto oom;
        cd_table_set_number(&lines, row, 0, at);
        for (int i = 0; i < nx; i++)
            cd_table_set_number(&lines, row, 1 + i, x[i].per_input * axis->input_rev_per_x * at + x[i].fixed_Hz);
        for (int k = 0; k < m.n; k++)
            cd_table_set_number(&lines, row, 1 + nx + k, m.mode[k].frequency_Hz);
    }
    for (cd_table *t = &cross; t; t = t == &cross ? &lines : NULL) {
        cd_table_note(t, "cutdrive %s modes %s --campbell%s %g,%g,%d", cd_version(), case_path,
                      axis->head_speed ? "-speed" : "", r->f0_Hz, r->f1_Hz, r->n);
        cd_table_note(t, "modes: undamped drivetrain (LAPACK dsygv, mean mesh stiffnesses), independent of the speed; "
                         "excitations at the rigid-body speeds of the motor's synchronous speed (slip left out); the "
                         "supply line is the synchronous frequency at that speed, as an inverter sets it");
        cd_table_note(t, "speed_margin: the crossing's speed over the case's own (%s = %g), less 1 (blank: the data give "
                         "no supply frequency)", axis_name, axis->x_operating);
        cd_table_note(t, "pick passing: the distinct angles of a head's picks in the cut layer per revolution; meshes "
                         "without teeth in the data (the R-130's fixed-axis stages) give no mesh line; twice the rated "
                         "slip frequency (a fixed line, where the data give the rated point) crosses no mode");
        for (int i = 0; i < n_overrides; i++)
            cd_table_note(t, "--set %s", overrides[i]);
        cd_table_params(t, c, "resolved parameters:");
    }
    snprintf(title, sizeof title, "Campbell diagram of %s: crossings", case_path);
    if (cd_table_write(&cross, dir, "campbell", title, err, sizeof err) != 0)
        goto io;
    snprintf(title, sizeof title, "Campbell diagram of %s: lines", case_path);
    if (cd_table_write(&lines, dir, "campbell_lines", title, err, sizeof err) != 0)
        goto io;
    printf("campbell: %d crossings of %d modes with %d excitations in %s %g..%g (%s/campbell.csv)\n", cross.n_rows,
           m.n - 1, nx, axis_name, r->f0_Hz, r->f1_Hz, dir);
    rc = 0;
    goto done;
io:
    fprintf(stderr, "cutdrive modes: %s\n", err);
    goto done;
oom:
    fprintf(stderr, "cutdrive modes: out of memory\n");
done:
    cd_table_free(&cross);
    cd_table_free(&lines);
    cd_modes_free(&m);
    return rc;
}

/* modes_campbell: the Campbell diagram of the drivetrain (modes_campbell.h): its undamped modes
 * against the excitation orders over a range of f_ref, and the crossings inside the range. */
#include "modes_campbell.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "case_view.h"
#include "head_load.h"
#include "cd_math.h"
#include "cutdrive.h"
#include "modes.h"
#include "result_table.h"
#include "text.h"

#define MAX_EXCITATIONS 64

/* An excitation whose frequency is per_f_ref x f_ref. */
typedef struct excitation {
    char name[64];
    double per_f_ref; /* Hz per Hz */
} excitation;

static void add(excitation *x, int *n, double per_f_ref, const char *fmt, const char *name)
{
    if (*n >= MAX_EXCITATIONS || !(per_f_ref > 0.0))
        return;
    snprintf(x[*n].name, sizeof x[*n].name, fmt, name);
    x[*n].per_f_ref = per_f_ref;
    (*n)++;
}

/* 1 when an earlier excitation has the same order (heads that turn alike: one line) */
static int repeats(const excitation *x, int n, double per_f_ref)
{
    for (int i = 0; i < n; i++)
        if (fabs(x[i].per_f_ref - per_f_ref) <= 1e-12 * per_f_ref)
            return 1;
    return 0;
}

/* The excitation orders of dt driven at w_input = 2 pi f_ref / pole_pairs: the supply, the
 * input (motor) rotation, each head's rotation and pick passing, and each distinct toothed mesh
 * (a stage's planets share their teeth and phase DOF: one line). */
static int excitations(const cd_drivetrain *dt, double pole_pairs, const int *heads, const int *passes, int n_heads,
                       excitation *x)
{
    int n = 0;
    double input_rev = 1.0 / pole_pairs; /* input revolutions per second per Hz of f_ref */
    char name[64];
    add(x, &n, 1.0, "%ssupply f_ref", "");
    add(x, &n, input_rev, "%s rotation", dt->dof_name[dt->input_dof]);
    for (int h = 0; h < n_heads; h++) {
        double rev = input_rev / fabs(dt->ratio[heads[h]]);
        if (!repeats(x, n, rev))
            add(x, &n, rev, "%s rotation", dt->dof_name[heads[h]]);
        snprintf(name, sizeof name, "%.24s pick passing (%d a rev)", dt->dof_name[heads[h]], passes[h]);
        if (passes[h] > 0 && !repeats(x, n, passes[h] * rev))
            add(x, &n, passes[h] * rev, "%s", name);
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
        add(x, &n, tv->teeth * input_rev / fabs(dt->ratio[tv->phase_dof]), "%s", name);
    }
    return n;
}

int cd_campbell_pole_pairs(const cd_case *c, double *pole_pairs, char *err, size_t errlen)
{
    double f_ref;
    if (cd_case_param_value(c, "inverter.f_ref_Hz", &f_ref) != 0 || cd_case_param_value(c, "motor.pole_pairs", pole_pairs) != 0 ||
        !(*pole_pairs >= 1.0)) {
        snprintf(err, errlen, "the case gives no [inverter] f_ref_Hz and [motor] pole_pairs (an inverter-fed machine's): "
                              "its speed does not follow a reference frequency");
        return -1;
    }
    return 0;
}

int cd_campbell_write(const cd_case *c, double pole_pairs, const char *case_path, int n_overrides,
                      const char *const *overrides, const cd_frequency_range *r, const char *dir)
{
    char err[1024], title[1200];
    const cd_drivetrain *dt;
    excitation x[MAX_EXCITATIONS];
    int heads[CD_MAX_HEADS], passes[CD_MAX_HEADS], n_heads, nx, rc = 1;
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
    nx = excitations(dt, pole_pairs, heads, passes, n_heads, x);
    if (cd_table_init(&cross, 5) != 0 || cd_table_init(&lines, 1 + nx + m.n) != 0) {
        fprintf(stderr, "cutdrive modes: out of memory\n");
        goto done;
    }
    {
        static const char *const head[] = {"f_ref_Hz", "excitation", "mode", "frequency_Hz", "head_speed_rad_s"};
        for (int k = 0; k < 5; k++)
            cd_table_head(&cross, k, head[k]);
    }
    cd_table_head(&lines, 0, "f_ref_Hz");
    for (int i = 0; i < nx; i++) {
        char h[64];
        snprintf(h, sizeof h, "%.50s_Hz", x[i].name);
        for (char *s = h; *s; s++)
            if (*s == ' ' || *s == '(' || *s == ')')
                *s = '_';
        for (char *s = strstr(h, "__"); s; s = strstr(h, "__")) /* "(40 a rev)_" leaves doubles */
            memmove(s, s + 1, strlen(s));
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
    /* every crossing: an excitation per_f_ref x f_ref meets mode f_m at f_ref = f_m / per_f_ref */
    for (int k = 0, number = 0; k < m.n; k++) {
        if (m.mode[k].rigid)
            continue;
        number++;
        for (int i = 0; i < nx; i++) {
            double f = m.mode[k].frequency_Hz / x[i].per_f_ref;
            int row;
            if (f < r->f0_Hz || f > r->f1_Hz)
                continue;
            if ((row = cd_table_add_row(&cross)) < 0)
                goto oom;
            cd_table_set_number(&cross, row, 0, f);
            cd_table_set(&cross, row, 1, "%s", x[i].name);
            cd_table_set(&cross, row, 2, "%d", number);
            cd_table_set_number(&cross, row, 3, m.mode[k].frequency_Hz);
            cd_table_set_number(&cross, row, 4, n_heads ? CD_TWO_PI * f / pole_pairs / fabs(dt->ratio[heads[0]]) : NAN);
        }
    }
    for (int g = 0; g < r->n; g++) {
        double f = cd_frequency_range_point(r, g, 0);
        int row = cd_table_add_row(&lines);
        if (row < 0)
            goto oom;
        cd_table_set_number(&lines, row, 0, f);
        for (int i = 0; i < nx; i++)
            cd_table_set_number(&lines, row, 1 + i, x[i].per_f_ref * f);
        for (int k = 0; k < m.n; k++)
            cd_table_set_number(&lines, row, 1 + nx + k, m.mode[k].frequency_Hz);
    }
    for (cd_table *t = &cross; t; t = t == &cross ? &lines : NULL) {
        cd_table_note(t, "cutdrive %s modes %s --campbell %g,%g,%d", cd_version(), case_path, r->f0_Hz, r->f1_Hz, r->n);
        cd_table_note(t, "modes: undamped drivetrain (LAPACK dsygv, mean mesh stiffnesses), independent of f_ref; "
                         "excitations at the rigid-body speeds of the synchronous motor speed 2 pi f_ref / %g (slip left out)",
                      pole_pairs);
        cd_table_note(t, "pick passing: the distinct angles of a head's picks in the cut layer per revolution; meshes "
                         "without teeth in the data (the R-130's fixed-axis stages) give no mesh line");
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
    printf("campbell: %d crossings of %d modes with %d excitations in %g..%g Hz (%s/campbell.csv)\n", cross.n_rows,
           m.n - 1, nx, r->f0_Hz, r->f1_Hz, dir);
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

/* cmd_modes: `cutdrive modes CASE.ini --out DIR [--drivetrain-only | --at-time T | --steady LOAD_Nm]`
 * — the torsional modes of a case's drivetrain (core/modes.h; issue 17): undamped from its
 * inertias and stiffnesses, or linearised from the whole machine's Jacobian at an operating
 * point: the state its run reaches at time T, or its steady state under a constant head torque.
 * DIR/modes.csv and .md (one row a mode, with the energy shares by inertia and element) and
 * DIR/modes.json; with --campbell also DIR/campbell*.csv (modes_campbell.c), with --frf the
 * frequency response DIR/frf.csv (modes_frf.c). */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "atomic_file.h"
#include "case_view.h"
#include "cli.h"
#include "commands.h"
#include "cutdrive.h"
#include "head_load.h"
#include "modes.h"
#include "modes_campbell.h"
#include "modes_frf.h"
#include "result_table.h"
#include "text.h"

#define MAX_OVERRIDES 256

/* --steady's load: the picks off, a constant load profile (steady_overrides) */
#define STEADY_OVERRIDES 5

typedef struct modes_args {
    const char *case_path, *out, *at_time_word, *steady_word, *campbell_word, *campbell_speed_word, *frf_word;
    /* + run.duration_s and metrics_from_s for --at-time, or --steady's load */
    const char *overrides[MAX_OVERRIDES + STEADY_OVERRIDES];
    int n_over, n_user, drivetrain_only, campbell_over_speed; /* n_user: the --set ones */
    double at_time, steady_load_Nm, steady_on_s; /* steady_on_s: when --steady's load is on */
    char added[STEADY_OVERRIDES][80];
} modes_args;

/* Appends an override the command itself adds (printf-formatted; the slots are sized for them). */
static void add_override(modes_args *a, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void add_override(modes_args *a, const char *fmt, ...)
{
    int slot = a->n_over - a->n_user;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(a->added[slot], sizeof a->added[slot], fmt, ap);
    va_end(ap);
    a->overrides[a->n_over++] = a->added[slot];
}

/* 0, CD_CLI_STOP's status, or 2 with the message printed */
static int parse(int argc, char **argv, modes_args *a)
{
    cd_cli_parser p;
    const char *word;
    int o;
    cd_cli_begin(&p, "modes", argc, argv);
    while ((o = cd_cli_next(&p, &word)) != CD_CLI_END) {
        if (o == CD_CLI_STOP)
            return p.status == 0 ? -1 : p.status;
        if (o == CD_CLI_WORD) {
            if (a->case_path) {
                fprintf(stderr, "cutdrive modes: unexpected argument '%s' (one case; see cutdrive modes --help)\n", word);
                return 2;
            }
            a->case_path = word;
            continue;
        }
        switch ((cd_modes_option)o) {
        case CD_OPT_MODES_SET:
            if (a->n_over >= MAX_OVERRIDES) {
                fprintf(stderr, "cutdrive modes: at most %d --set options\n", MAX_OVERRIDES);
                return 2;
            }
            a->overrides[a->n_over++] = word;
            break;
        case CD_OPT_MODES_OUT: a->out = word; break;
        case CD_OPT_MODES_DRIVETRAIN_ONLY: a->drivetrain_only = 1; break;
        case CD_OPT_MODES_AT_TIME: a->at_time_word = word; break;
        case CD_OPT_MODES_STEADY: a->steady_word = word; break;
        case CD_OPT_MODES_FRF: a->frf_word = word; break;
        case CD_OPT_MODES_CAMPBELL: a->campbell_word = word; break;
        case CD_OPT_MODES_CAMPBELL_SPEED: a->campbell_speed_word = word; break;
        }
    }
    if (!a->case_path) {
        fprintf(stderr, "cutdrive modes: no case file given (see cutdrive modes --help)\n");
        return 2;
    }
    if (!a->out) {
        fprintf(stderr, "cutdrive modes: no --out DIR given (the folder for modes.csv, .md and .json)\n");
        return 2;
    }
    if (a->campbell_word && a->campbell_speed_word) {
        fprintf(stderr, "cutdrive modes: --campbell and --campbell-speed are two axes of one diagram: give one\n");
        return 2;
    }
    if (a->campbell_speed_word)
        a->campbell_word = a->campbell_speed_word, a->campbell_over_speed = 1;
    if (a->at_time_word && a->steady_word) {
        fprintf(stderr, "cutdrive modes: --at-time and --steady are two operating points: give one\n");
        return 2;
    }
    if ((a->at_time_word || a->steady_word) && (a->drivetrain_only || a->campbell_word)) {
        fprintf(stderr, "cutdrive modes: --%s is the linearised machine; it takes neither --drivetrain-only nor "
                        "a Campbell diagram\n", a->at_time_word ? "at-time" : "steady");
        return 2;
    }
    if (a->frf_word && !a->at_time_word && !a->steady_word) {
        fprintf(stderr, "cutdrive modes: --frf needs an operating point to linearise at: --at-time T or --steady "
                        "LOAD_Nm\n");
        return 2;
    }
    a->n_user = a->n_over;
    if (a->steady_word && (cd_text_double(a->steady_word, &a->steady_load_Nm) != 0 || !(a->steady_load_Nm >= 0.0) ||
                           !isfinite(a->steady_load_Nm))) {
        fprintf(stderr, "cutdrive modes: --steady '%s': a total head torque in N m >= 0\n", a->steady_word);
        return 2;
    }
    if (a->at_time_word) {
        if (cd_text_double(a->at_time_word, &a->at_time) != 0 || !(a->at_time > 0.0)) {
            fprintf(stderr, "cutdrive modes: --at-time '%s': a time in seconds > 0\n", a->at_time_word);
            return 2;
        }
        if (a->at_time > CD_RUN_LONGEST_S) {
            fprintf(stderr, "cutdrive modes: --at-time %g: the run to that instant would be longer than a run may be "
                            "([run] duration_s at most %g s)\n", a->at_time, CD_RUN_LONGEST_S);
            return 2;
        }
        /* the run ends at T: the state there is the one linearised; the run's figures are not
         * wanted, and a metrics window past T would refuse the case */
        add_override(a, "run.duration_s=%.17g", a->at_time);
        add_override(a, "run.metrics_from_s=0");
    }
    return 0;
}

/* --steady's load, from what the case holds (probed with the user's overrides): its picks off
 * ([cutting] start_s past any run), and a constant load: a [load profile] of its own held at
 * LOAD throughout (the machines start from the operating point it prescribes), or a new step
 * profile 0 -> LOAD at the case's start of cutting (after its start-up). 0, or 2 with the
 * message printed. */
static int steady_overrides(modes_args *a)
{
    char err[1024], why[512];
    double cut_start = 0.0;
    cd_case *probe = cd_case_load(a->case_path, a->n_user, a->overrides, err, sizeof err);
    int has_profile, has_cutting, csv_profile;
    if (!probe) {
        fprintf(stderr, "cutdrive: %s\n", err); /* as simulate says it */
        return 2;
    }
    has_profile = cd_case_has_section(probe, "load profile");
    has_cutting = cd_case_param_value(probe, "cutting.start_s", &cut_start) == 0;
    csv_profile = has_profile && cd_case_param_value(probe, "load profile.initial_Nm", &(double){0}) != 0;
    /* what leaves the case without a steady state to take, said once below */
    why[0] = '\0';
    for (int e = 0; e < cd_case_drivetrain(probe)->n_elements && !why[0]; e++)
        if (cd_case_drivetrain(probe)->elements[e].tvms.on)
            snprintf(why, sizeof why, "mesh %s has a time-varying stiffness, so the drive has a periodic state, never a "
                     "steady one; --set mesh.model=mean, or linearise at an instant with --at-time T",
                     cd_case_drivetrain(probe)->elements[e].name);
    if (!why[0] && (cd_case_param_value(probe, "run.duration_s", &(double){0}) != 0 ||
                    cd_case_param_value(probe, "cutting.revolutions", &(double){0}) == 0 ||
                    cd_case_param_value(probe, "cutting.volume_m3", &(double){0}) == 0))
        snprintf(why, sizeof why, "the run must end at a time ([run] duration_s), not on [cutting] revolutions or "
                 "volume_m3: with the picks off it would never cut");
    if (!why[0] && (cd_case_has_section(probe, "load step") || csv_profile))
        snprintf(why, sizeof why, "the case's %s is not a constant load; --steady replaces only a [load profile] kind = "
                 "step (or none)", cd_case_has_section(probe, "load step") ? "[load step]" : "[load profile] series");
    if (why[0]) {
        fprintf(stderr, "cutdrive modes: --steady: %s: %s\n", a->case_path, why);
        cd_case_destroy(probe);
        return 2;
    }
    cd_case_destroy(probe);
    if (has_cutting)
        add_override(a, "cutting.start_s=1e9"); /* never within the run, as start-up cases say it */
    add_override(a, "load profile.kind=step");
    add_override(a, "load profile.initial_Nm=%.17g", has_profile ? a->steady_load_Nm : 0.0);
    add_override(a, "load profile.final_Nm=%.17g", a->steady_load_Nm);
    a->steady_on_s = !has_profile && has_cutting ? cut_start : 0.0;
    if (!has_profile)
        add_override(a, "load profile.at_s=%.17g", a->steady_on_s);
    return 0;
}

/* The modes as a table: mode, frequency_Hz, damping_ratio, then kinetic_share_DOF and
 * strain_share_ELEMENT (blank where a mode strains nothing). */
static int fill_table(cd_table *t, const cd_modes *m, const cd_drivetrain *dt)
{
    int cols = 3 + dt->n_dof + dt->n_elements;
    char head[64];
    if (cd_table_init(t, cols) != 0)
        return -1;
    cd_table_head(t, 0, "mode");
    cd_table_head(t, 1, "frequency_Hz");
    cd_table_head(t, 2, "damping_ratio");
    for (int k = 0; k < dt->n_dof; k++) {
        snprintf(head, sizeof head, "kinetic_share_%s", dt->dof_name[k]);
        cd_table_head(t, 3 + k, head);
    }
    for (int e = 0; e < dt->n_elements; e++) {
        snprintf(head, sizeof head, "strain_share_%s", dt->elements[e].name);
        cd_table_head(t, 3 + dt->n_dof + e, head);
    }
    for (int i = 0, number = 0; i < m->n; i++) {
        int r = cd_table_add_row(t);
        if (r < 0)
            return -1;
        if (m->mode[i].rigid)
            cd_table_set(t, r, 0, "rigid-body");
        else
            cd_table_set(t, r, 0, "%d", ++number);
        cd_table_set_number(t, r, 1, m->mode[i].frequency_Hz);
        cd_table_set_number(t, r, 2, m->mode[i].damping_ratio);
        for (int k = 0; k < dt->n_dof; k++)
            cd_table_set_number(t, r, 3 + k, m->kinetic[(size_t)i * (size_t)dt->n_dof + (size_t)k]);
        for (int e = 0; e < dt->n_elements; e++)
            cd_table_set_number(t, r, 3 + dt->n_dof + e, m->strain[(size_t)i * (size_t)dt->n_elements + (size_t)e]);
    }
    return 0;
}

static void json_number(FILE *f, double v)
{
    if (isfinite(v))
        fprintf(f, "%.17g", v);
    else
        fputs("null", f);
}

static void json_shares(FILE *f, const char *key, const double *v, int n, const char *names, size_t stride)
{
    fprintf(f, ", ");
    cd_json_write_string(f, key);
    fputs(": {", f);
    for (int i = 0; i < n; i++) {
        fputs(i ? ", " : "", f);
        cd_json_write_string(f, names + (size_t)i * stride);
        fputs(": ", f);
        json_number(f, v[i]);
    }
    fputc('}', f);
}

static int write_json(const char *dir, const modes_args *a, const cd_modes *m, const cd_drivetrain *dt, char *err,
                      size_t errlen)
{
    char path[4096];
    cd_atomic_file af;
    FILE *f;
    snprintf(path, sizeof path, "%s/modes.json", dir);
    if (cd_atomic_open(&af, path, err, errlen) != 0)
        return -1;
    f = af.f;
    fprintf(f, "{\"program\": \"cutdrive %s\", \"case\": ", cd_version());
    cd_json_write_string(f, a->case_path);
    fprintf(f, ", \"analysis\": \"%s\", \"at_time_s\": ", a->at_time_word || a->steady_word ? "linearised" : "drivetrain");
    json_number(f, a->at_time_word || a->steady_word ? a->at_time : NAN);
    fputs(", \"steady_load_Nm\": ", f);
    json_number(f, a->steady_word ? a->steady_load_Nm : NAN);
    fputs(", \"modes\": [", f);
    for (int i = 0, number = 0; i < m->n; i++) {
        const cd_mode *md = &m->mode[i];
        fprintf(f, "%s\n  {\"mode\": ", i ? "," : "");
        if (md->rigid)
            fputs("\"rigid-body\"", f);
        else
            fprintf(f, "%d", ++number);
        fputs(", \"frequency_Hz\": ", f);
        json_number(f, md->frequency_Hz);
        fputs(", \"damping_ratio\": ", f);
        json_number(f, md->damping_ratio);
        fputs(", \"eigenvalue_re_per_s\": ", f);
        json_number(f, md->lambda_re);
        fputs(", \"eigenvalue_im_per_s\": ", f);
        json_number(f, md->lambda_im);
        json_shares(f, "kinetic_share", m->kinetic + (size_t)i * (size_t)dt->n_dof, dt->n_dof, dt->dof_name[0],
                    sizeof dt->dof_name[0]);
        json_shares(f, "strain_share", m->strain + (size_t)i * (size_t)dt->n_elements, dt->n_elements,
                    dt->elements[0].name, sizeof dt->elements[0]);
        fputc('}', f);
    }
    fputs("\n]}\n", f);
    if (ferror(f)) {
        cd_atomic_abort(&af);
        snprintf(err, errlen, "cannot write %.900s", path);
        return -1;
    }
    return cd_atomic_commit(&af, err, errlen);
}

/* One line a mode on standard output: its frequency and what moves and strains most. */
static void print_modes(const cd_modes *m, const cd_drivetrain *dt)
{
    printf("%-10s %12s %10s  %-12s %s\n", "mode", "f_Hz", "zeta", "moves most", "strains most");
    for (int i = 0, number = 0; i < m->n; i++) {
        const double *kin = m->kinetic + (size_t)i * (size_t)dt->n_dof, *str = m->strain + (size_t)i * (size_t)dt->n_elements;
        int kb = 0, eb = -1;
        char label[16];
        for (int k = 1; k < dt->n_dof; k++)
            if (kin[k] > kin[kb])
                kb = k;
        for (int e = 0; e < dt->n_elements; e++)
            if (isfinite(str[e]) && (eb < 0 || str[e] > str[eb]))
                eb = e;
        if (m->mode[i].rigid)
            snprintf(label, sizeof label, "rigid-body");
        else
            snprintf(label, sizeof label, "%d", ++number);
        printf("%-10s %12.4f %10.4f  %-12s %s\n", label, m->mode[i].frequency_Hz, m->mode[i].damping_ratio,
               dt->dof_name[kb], eb >= 0 ? dt->elements[eb].name : "-");
    }
}

/* --steady's test of a steady state: the drive's speeds (the heads' and the motor's) averaged
 * over the run's last two half-seconds, whose difference is the drift. Means, not the state at
 * the end: the gears' and the pump's small fast ringing (a 1e-4 jitter) does not move the
 * operating point, a drive still settling or stalling does. */
#define STEADY_WINDOW_S 0.5
/* The most the speeds may still drift, relative to themselves per second, to count as steady:
 * a 1 %/s drift moves the operating point, and with it the modes, by far less than their own
 * spacing. */
#define STEADY_RATE_PER_S 1e-2
#define STEADY_SPEEDS 3

static const char *const steady_speed_signals[STEADY_SPEEDS] = {"head_speed", "rotor_speed", "em_speed"};

/* Probes for the speeds the case has over [T - 2w, T - w] and [T - w, T]: their count. */
static int steady_probes(const cd_case *c, double t_end, cd_probe *probe)
{
    int n = 0;
    for (int i = 0; i < STEADY_SPEEDS; i++) {
        int sig = cd_case_find_signal(c, steady_speed_signals[i]);
        if (sig < 0)
            continue;
        for (int w = 0; w < 2; w++) {
            cd_probe *p = &probe[n++];
            p->signal = sig, p->stat = CD_STAT_MEAN;
            p->t0 = t_end - (2 - w) * STEADY_WINDOW_S, p->t1 = t_end - (1 - w) * STEADY_WINDOW_S;
        }
    }
    return n;
}

/* The largest drift of the probed speeds, relative, per second (INFINITY: a window held no
 * sample, the run is too short to tell). */
static double drift_of(const cd_probe *probe, int n)
{
    double worst = n > 0 ? 0.0 : INFINITY;
    for (int i = 0; i + 1 < n; i += 2) {
        double early = probe[i].value, late = probe[i + 1].value;
        if (!isfinite(early) || !isfinite(late) || late == 0.0)
            return INFINITY;
        worst = fmax(worst, fabs(late - early) / STEADY_WINDOW_S / fabs(late));
    }
    return worst;
}

/* Runs the case to its operating point and takes its Jacobian there (jac, n x n): at
 * a->at_time, or (--steady) at the end of the run, which must have settled. a->at_time is set
 * to the time linearised at. 0, 1 (the run failed, a Jacobian not finite), 2 (the run ended
 * before T, or has not settled) with the message printed. */
static int operating_point(cd_case *c, modes_args *a, double *jac)
{
    char err[1024];
    cd_summary s;
    cd_probe probe[2 * STEADY_SPEEDS];
    cd_run_options opt = {.trace_every = 1, .probes = probe};
    double t_end = NAN, drift;
    cd_status st;
    if (a->steady_word && cd_case_param_value(c, "run.duration_s", &t_end) == 0 &&
        t_end - 2 * STEADY_WINDOW_S < a->steady_on_s) {
        fprintf(stderr, "cutdrive modes: --steady %g: %s's run ends %g s after the load comes on (at %g s): too soon "
                        "to tell a steady state (its last %g s must follow the load); lengthen run.duration_s\n",
                a->steady_load_Nm, a->case_path, t_end - a->steady_on_s, a->steady_on_s, 2 * STEADY_WINDOW_S);
        return 2;
    }
    if (a->steady_word && isfinite(t_end))
        opt.n_probes = steady_probes(c, t_end, probe);
    st = cd_case_run(c, &opt, &s, err, sizeof err);
    if (st != CD_OK) {
        fprintf(stderr, "cutdrive modes: the run to the operating point failed: %s\n", err[0] ? err : cd_status_str(st));
        return 1;
    }
    if (a->at_time_word && fabs(s.t_end_s - a->at_time) > 1e-9 * fmax(1.0, a->at_time)) {
        fprintf(stderr, "cutdrive modes: --at-time %g: the case's run ends at %g s, before it (its [cutting] "
                        "revolutions or volume_m3)\n", a->at_time, s.t_end_s);
        return 2;
    }
    a->at_time = s.t_end_s;
    if (a->steady_word && !((drift = drift_of(probe, opt.n_probes)) <= STEADY_RATE_PER_S)) {
        fprintf(stderr, "cutdrive modes: --steady %g: %s has not settled at the end of its run (t = %g s): the motor's "
                        "or a head's mean speed over its last %g s moved by %.3g of itself per second (at most %g counts "
                        "as steady); lengthen "
                        "run.duration_s, or check that the drive can carry the load\n",
                a->steady_load_Nm, a->case_path, a->at_time, 2 * STEADY_WINDOW_S, drift, STEADY_RATE_PER_S);
        return 2;
    }
    if (cd_case_linearisation(c, a->at_time, cd_case_state(c), jac) != 0) {
        fprintf(stderr, "cutdrive modes: the machine cannot be linearised at %g s (out of memory, or its right-hand "
                        "side failed there)\n", a->at_time);
        return 1;
    }
    return 0;
}

/* The modes at the operating point, and with --frf its frequency response. 0, or 1/2 with the
 * message printed. */
static int linearised(cd_case *c, modes_args *a, cd_modes *m, const char *const *notes, int n_notes)
{
    int n = cd_case_n_states(c), rc;
    double *jac = malloc((size_t)n * (size_t)n * sizeof(double));
    char err[1024];
    cd_frequency_range range;
    if (!jac) {
        fprintf(stderr, "cutdrive modes: out of memory\n");
        return 1;
    }
    if ((rc = operating_point(c, a, jac)) == 0 && cd_modes_linearised(cd_case_drivetrain(c), jac, n, n, m, err, sizeof err) != 0) {
        fprintf(stderr, "cutdrive modes: %s\n", err);
        rc = 1;
    }
    if (rc == 0 && a->frf_word) {
        cd_frequency_range_parse(a->frf_word, &range, err, sizeof err); /* checked before the run */
        rc = cd_frf_write(c, a->at_time, cd_case_state(c), jac, &range, notes, n_notes, a->out);
    }
    free(jac);
    return rc;
}

/* The provenance lines every table of the command carries: the program, the case, the drive,
 * the analysis and the overrides. */
static int provenance(const modes_args *a, const cd_case *c, char (*line)[1400], int max)
{
    char desc[512];
    int n = 0;
    cd_case_drive_description(c, desc, sizeof desc);
    snprintf(line[n++], sizeof line[0], "cutdrive %s modes %s: %s", cd_version(), a->case_path, desc);
    if (a->steady_word)
        snprintf(line[n++], sizeof line[0], "operating point: the steady state under a constant total head torque of %g "
                                            "N m (the picks off), at the end of the run", a->steady_load_Nm);
    for (int i = 0; i < a->n_user && n < max; i++)
        snprintf(line[n++], sizeof line[0], "--set %s", a->overrides[i]);
    return n;
}

int cd_cmd_modes(int argc, char **argv)
{
    modes_args a;
    cd_case *c = NULL;
    cd_modes m;
    cd_table t;
    const cd_drivetrain *dt;
    char err[1024], title[1200], (*lines)[1400] = NULL;
    const char *notes[MAX_OVERRIDES + 2];
    int rc, n_notes;
    cd_campbell_axis axis;
    cd_frequency_range range;

    memset(&a, 0, sizeof a);
    memset(&m, 0, sizeof m);
    memset(&t, 0, sizeof t);
    if ((rc = parse(argc, argv, &a)) != 0)
        return rc < 0 ? 0 : rc;
    if (a.campbell_word && cd_frequency_range_parse(a.campbell_word, &range, err, sizeof err) != 0) {
        fprintf(stderr, "cutdrive modes: --campbell%s '%s': %s\n", a.campbell_over_speed ? "-speed" : "", a.campbell_word, err);
        return 2;
    }
    if (a.frf_word && cd_frequency_range_parse(a.frf_word, &range, err, sizeof err) != 0) {
        fprintf(stderr, "cutdrive modes: --frf '%s': %s\n", a.frf_word, err);
        return 2;
    }
    if (a.steady_word && (rc = steady_overrides(&a)) != 0)
        return rc;
    c = cd_case_load(a.case_path, a.n_over, a.overrides, err, sizeof err);
    if (!c) {
        fprintf(stderr, "cutdrive: %s\n", err); /* as simulate says it */
        return 2;
    }
    cd_print_case_notes("modes", c);
    if (a.campbell_word && cd_campbell_axis_of(c, a.campbell_over_speed, &axis, err, sizeof err) != 0) {
        fprintf(stderr, "cutdrive modes: --campbell%s: %s: %s\n", a.campbell_over_speed ? "-speed" : "", a.case_path, err);
        cd_case_destroy(c);
        return 2;
    }
    dt = cd_case_drivetrain(c);
    if (!(lines = malloc((MAX_OVERRIDES + 2) * sizeof *lines))) {
        fprintf(stderr, "cutdrive modes: out of memory\n");
        rc = 1;
        goto done;
    }
    n_notes = provenance(&a, c, lines, MAX_OVERRIDES + 2);
    for (int i = 0; i < n_notes; i++)
        notes[i] = lines[i];
    if (cd_make_dir(a.out, err, sizeof err) != 0) {
        fprintf(stderr, "cutdrive modes: %s\n", err);
        rc = 1;
        goto done;
    }
    if (a.at_time_word || a.steady_word)
        rc = linearised(c, &a, &m, notes, n_notes);
    else if (cd_modes_undamped(dt, &m, err, sizeof err) != 0) {
        fprintf(stderr, "cutdrive modes: %s\n", err);
        rc = 1;
    }
    if (rc != 0)
        goto done;
    if (fill_table(&t, &m, dt) != 0) {
        fprintf(stderr, "cutdrive modes: out of memory\n");
        rc = 1;
        goto done;
    }
    cd_table_note(&t, "%s", notes[0]);
    if (a.at_time_word || a.steady_word)
        cd_table_note(&t, "linearised machine: the eigenvalues of its linearisation at the run's state at t = %g s "
                          "(central differences of the right-hand side, head load included; LAPACK dgeev), one row "
                          "per complex pair; shares from the eigenvector's drivetrain part",
                      a.at_time);
    else
        cd_table_note(&t, "drivetrain only: undamped K x = w^2 J x (LAPACK dsygv), mean mesh stiffnesses; damping_ratio 0");
    cd_table_note(&t, "kinetic_share_DOF: the inertia's share of the mode's kinetic energy; strain_share_ELEMENT: the "
                      "element's share of its strain energy (blank: the rigid-body mode strains nothing)");
    for (int i = 1; i < n_notes; i++)
        cd_table_note(&t, "%s", notes[i]);
    cd_table_params(&t, c, "resolved parameters:");
    snprintf(title, sizeof title, "Torsional modes of %s", a.case_path);
    if (cd_table_write(&t, a.out, "modes", title, err, sizeof err) != 0 ||
        write_json(a.out, &a, &m, dt, err, sizeof err) != 0) {
        fprintf(stderr, "cutdrive modes: %s\n", err);
        rc = 1;
        goto done;
    }
    print_modes(&m, dt);
    if (a.campbell_word)
        rc = cd_campbell_write(c, &axis, a.case_path, a.n_user, a.overrides, &range, a.out);
done:
    free(lines);
    cd_table_free(&t);
    cd_modes_free(&m);
    cd_case_destroy(c);
    return rc;
}

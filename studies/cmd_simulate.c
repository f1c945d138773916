/* cmd_simulate: `cutdrive simulate CASE.ini ...` — one run, its summary table and JSON, an
 * optional trace and an optional published-versus-simulated comparison. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "text.h"
#include "atomic_file.h"
#include "cli.h"
#include "commands.h"
#include "cutdrive.h"
#include "result_table.h"
#include "signal_cleanup.h"
#include "summary_table.h"

#define MAX_OVERRIDES 256

/* Writes the JSON summary to path ("-" is stdout) atomically: an interrupted run leaves either
 * the old summary or the new one. */
static int write_summary(const char *path, const cd_case *c, const cd_summary *s)
{
    cd_atomic_file af;
    char err[512];
    if (cd_atomic_open(&af, path, err, sizeof err) != 0) {
        fprintf(stderr, "cutdrive: %s\n", err);
        return -1;
    }
    cd_summary_write_json(c, s, af.f);
    if (cd_atomic_commit(&af, err, sizeof err) != 0) {
        fprintf(stderr, "cutdrive: %s\n", err);
        return -1;
    }
    return 0;
}

/* --report DIR/NAME: DIR/NAME_summary.csv/.md and, with --compare, DIR/NAME_compare.csv/.md */
static int write_report(const char *report, const cd_case *c, const char *case_path, const cd_targets *targets,
                        const cd_summary *s)
{
    char dir[2048], name[512], err[1024];
    const char *slash = strrchr(report, '/');
    snprintf(dir, sizeof dir, "%.*s", slash ? (int)(slash - report) : 1, slash ? report : ".");
    snprintf(name, sizeof name, "%s_summary", slash ? slash + 1 : report);
    if (cd_make_dir(dir, err, sizeof err) != 0 || cd_summary_report(dir, name, c, case_path, s, err, sizeof err) != 0) {
        fprintf(stderr, "cutdrive: %s\n", err);
        return -1;
    }
    snprintf(name, sizeof name, "%s_compare", slash ? slash + 1 : report);
    if (targets && cd_targets_report(dir, name, targets, c, case_path, s, err, sizeof err) != 0) {
        fprintf(stderr, "cutdrive: %s\n", err);
        return -1;
    }
    return 0;
}

/* "did you mean 'X'? " for a misspelt column: the nearest signal name or trace header name
 * (empty when none is near). */
static void nearest_signal(const cd_case *c, const char *column, char *hint, size_t len)
{
    int n = cd_case_n_signals(c);
    char (*heads)[128] = calloc((size_t)n + 1, sizeof *heads);
    cd_cli_suggest s;
    cd_cli_suggest_begin(&s, column);
    for (int i = 0; i < n; i++) {
        cd_cli_suggest_try(&s, cd_case_signal_name(c, i));
        if (heads) {
            snprintf(heads[i], sizeof heads[i], "%s_%s", cd_case_signal_name(c, i), cd_case_signal_unit(c, i));
            cd_cli_suggest_try(&s, heads[i]);
        }
    }
    hint[0] = '\0';
    if (cd_cli_suggest_best(&s))
        snprintf(hint, len, "did you mean '%s'? ", cd_cli_suggest_best(&s));
    free(heads);
}

/* --trace-columns names signals of the case (cd_case_find_signal: a name or a trace header's
 * name): checked before the run (bad input, exit 2). */
static int check_columns(const cd_case *c, const char *columns)
{
    char buf[4096], *save = NULL, hint[256];
    if (strcmp(columns, "all") == 0)
        return 0;
    snprintf(buf, sizeof buf, "%s", columns);
    for (char *tok = strtok_r(buf, ", ", &save); tok; tok = strtok_r(NULL, ", ", &save))
        if (cd_case_find_signal(c, tok) < 0) {
            nearest_signal(c, tok, hint, sizeof hint);
            fprintf(stderr, "cutdrive simulate: --trace-columns: '%s' is not a signal of this case (%sthe names: cutdrive simulate "
                            "CASE --list-signals)\n", tok, hint);
            return -1;
        }
    return 0;
}

static int parse_int(const char *s, int *out) { return cd_text_int(s, 1, 1000000, out); }

int cd_cmd_simulate(int argc, char **argv)
{
    const char *case_path = NULL, *summary = NULL, *compare = NULL, *report = NULL;
    const char *overrides[MAX_OVERRIDES];
    const char *v;
    int n_over = 0, quiet = 0, list = 0, rc = 0, n_probes = 0, o;
    cd_run_options opt = {NULL, NULL, 1, NULL, 0};
    cd_targets *targets = NULL;
    cd_case *c;
    cd_summary s;
    char err[1024];
    FILE *table;
    cd_cli_parser p;

    cd_cli_begin(&p, "simulate", argc, argv);
    while ((o = cd_cli_next(&p, &v)) != CD_CLI_END) {
        if (o == CD_CLI_STOP)
            return p.status;
        if (o == CD_CLI_WORD) { /* "-": the case from standard input */
            if (case_path) {
                fprintf(stderr, "cutdrive simulate: unexpected argument '%s' (one case a run; see cutdrive simulate --help)\n", v);
                return 2;
            }
            case_path = v;
            continue;
        }
        switch ((cd_simulate_option)o) {
        case CD_OPT_SIMULATE_SET:
            if (n_over >= MAX_OVERRIDES) {
                fprintf(stderr, "cutdrive simulate: at most %d --set options\n", MAX_OVERRIDES);
                return 2;
            }
            overrides[n_over++] = v;
            break;
        case CD_OPT_SIMULATE_SUMMARY:
            summary = v;
            break;
        case CD_OPT_SIMULATE_TRACE:
            opt.trace_path = v;
            break;
        case CD_OPT_SIMULATE_TRACE_COLUMNS:
            opt.trace_columns = v;
            break;
        case CD_OPT_SIMULATE_TRACE_EVERY:
            if (parse_int(v, &opt.trace_every) != 0) {
                fprintf(stderr, "cutdrive simulate: --trace-every needs a positive integer, got '%s'\n", v);
                return 2;
            }
            break;
        case CD_OPT_SIMULATE_COMPARE:
            compare = v;
            break;
        case CD_OPT_SIMULATE_REPORT:
            report = v;
            break;
        case CD_OPT_SIMULATE_LIST_SIGNALS:
            list = 1;
            break;
        case CD_OPT_SIMULATE_QUIET:
            quiet = 1;
            break;
        }
    }
    if (!case_path) {
        fprintf(stderr, "cutdrive simulate: no case file given\n");
        return 2;
    }
    c = cd_case_load(case_path, n_over, overrides, err, sizeof err);
    if (!c) {
        fprintf(stderr, "cutdrive: %s\n", err);
        return 2;
    }
    cd_print_case_notes("simulate", c);
    if (list) {
        for (int i = 0; i < cd_case_n_signals(c); i++)
            printf("%s [%s]\n", cd_case_signal_name(c, i), cd_case_signal_unit(c, i));
        cd_case_destroy(c);
        return 0;
    }
    if (opt.trace_columns && check_columns(c, opt.trace_columns) != 0) {
        cd_case_destroy(c);
        return 2;
    }
    if (compare) {
        targets = cd_targets_load(compare, c, err, sizeof err);
        if (!targets) {
            fprintf(stderr, "cutdrive: %s\n", err);
            cd_case_destroy(c);
            return 2;
        }
        opt.probes = cd_targets_probes(targets, &n_probes);
        opt.n_probes = n_probes;
    }
    cd_cleanup_on_signal(opt.trace_path);
    cd_cleanup_on_signal(summary);
    if (cd_case_run(c, &opt, &s, err, sizeof err) != CD_OK) {
        fprintf(stderr, "cutdrive: %s: run failed: %s\n", case_path, err);
        rc = 1;
    } else if (s.warning[0]) {
        fprintf(stderr, "cutdrive: %s: warning: %s\n", case_path, s.warning);
        rc = 3; /* finished, but its figures fail a check */
    }
    /* the table goes to stderr when stdout carries the JSON */
    table = summary && strcmp(summary, "-") == 0 ? stderr : stdout;
    if (!quiet)
        cd_print_summary_table(table, c, &s);
    if (targets && !quiet)
        cd_targets_print(table, targets, &s);
    if (summary && write_summary(summary, c, &s) != 0)
        rc = 1;
    if (report && write_report(report, c, case_path, targets, &s) != 0)
        rc = 1;
    cd_targets_free(targets);
    cd_case_destroy(c);
    return rc;
}

/* cmd_simulate: `cutdrive simulate CASE.ini ...` — one run, its summary table and JSON, an
 * optional trace and an optional published-versus-simulated comparison; or, with replicates
 * (--replicates N, the case's [uncertainty]), the case over N rocks and its statistics. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "text.h"
#include "atomic_file.h"
#include "cli.h"
#include "commands.h"
#include "cutdrive.h"
#include "replicate_runner.h"
#include "result_table.h"
#include "signal_cleanup.h"
#include "summary_table.h"

#define MAX_OVERRIDES 256

/* Writes the JSON summary to path ("-" is stdout) atomically: an interrupted run leaves either
 * the old summary or the new one. The run's (s), or the replicates' (r, by rule) when r. */
static int write_summary(const char *path, const cd_case *c, const cd_summary *s, const cd_replicate_rule *rule,
                         const cd_replicates *r)
{
    cd_atomic_file af;
    char err[512];
    if (cd_atomic_open(&af, path, err, sizeof err) != 0) {
        fprintf(stderr, "cutdrive: %s\n", err);
        return -1;
    }
    if (r)
        cd_replicates_write_json(c, rule, r, af.f);
    else
        cd_summary_write_json(c, s, af.f);
    if (cd_atomic_commit(&af, err, sizeof err) != 0) {
        fprintf(stderr, "cutdrive: %s\n", err);
        return -1;
    }
    return 0;
}

/* --report DIR/NAME: DIR/NAME_summary.csv/.md and, with --compare, DIR/NAME_compare.csv/.md */
static int write_report(const char *report, const cd_case *c, const char *case_path, const cd_targets *targets,
                        const cd_summary *s, const cd_replicate_rule *rule, const cd_replicates *r)
{
    char dir[2048], name[512], err[1024];
    const char *slash = strrchr(report, '/');
    snprintf(dir, sizeof dir, "%.*s", slash ? (int)(slash - report) : 1, slash ? report : ".");
    snprintf(name, sizeof name, "%s_summary", slash ? slash + 1 : report);
    if (cd_make_dir(dir, err, sizeof err) != 0 ||
        (r ? cd_replicates_report(dir, name, c, case_path, rule, r, err, sizeof err)
           : cd_summary_report(dir, name, c, case_path, s, err, sizeof err)) != 0) {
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

/* What simulate writes besides the run: the summary file, the report, the table. */
typedef struct outputs {
    const char *summary, *report;
    int quiet;
} outputs;

/* The case over the replicates of rule (its table, JSON, report): the exit status. Each
 * replicate loads the case again, so the case must come from a file. */
static int simulate_replicates(const char *case_path, int n_over, const char **overrides, const cd_case *c,
                               const cd_replicate_rule *rule, int threads, const outputs *out)
{
    cd_summary *runs = malloc((size_t)cd_replicate_rule_max(rule) * sizeof *runs);
    cd_replicates *r = malloc(sizeof *r);
    char err[1024];
    int rc = 0;
    if (!runs || !r) {
        fprintf(stderr, "cutdrive: out of memory\n");
        rc = 1;
    } else if (cd_run_replicates(case_path, n_over, overrides, rule, threads, runs, r, err, sizeof err) != 0) {
        fprintf(stderr, "cutdrive: %s\n", err);
        rc = 2;
    } else {
        if (r->status != CD_OK) {
            fprintf(stderr, "cutdrive: %s: run failed: %s\n", case_path, r->message);
            rc = 1;
        } else if (r->warning[0]) {
            fprintf(stderr, "cutdrive: %s: warning: %s\n", case_path, r->warning);
            rc = 3;
        }
        if (!out->quiet)
            cd_print_replicates_table(out->summary && strcmp(out->summary, "-") == 0 ? stderr : stdout, c, rule, r);
        if (out->summary && write_summary(out->summary, c, NULL, rule, r) != 0)
            rc = 1;
        if (out->report && write_report(out->report, c, case_path, NULL, NULL, rule, r) != 0)
            rc = 1;
    }
    free(runs);
    free(r);
    return rc;
}

int cd_cmd_simulate(int argc, char **argv)
{
    const char *case_path = NULL, *summary = NULL, *compare = NULL, *report = NULL;
    const char *overrides[MAX_OVERRIDES];
    const char *v;
    int n_over = 0, quiet = 0, list = 0, rc = 0, n_probes = 0, o, replicates = 0, threads = 0;
    cd_replicate_rule rule;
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
        case CD_OPT_SIMULATE_REPLICATES:
            if (cd_text_int(v, 1, CD_MAX_REPLICATES, &replicates) != 0) {
                fprintf(stderr, "cutdrive simulate: --replicates needs 1..%d, got '%s'\n", CD_MAX_REPLICATES, v);
                return 2;
            }
            break;
        case CD_OPT_SIMULATE_THREADS:
            if (cd_text_int(v, 1, 1024, &threads) != 0) {
                fprintf(stderr, "cutdrive simulate: --threads needs 1..1024, got '%s'\n", v);
                return 2;
            }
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
    cd_case_replicate_rule(c, &rule);
    if (replicates > 0)
        cd_replicate_rule_fixed(&rule, replicates);
    if (cd_replicate_rule_max(&rule) > 1) {
        outputs out = {summary, report, quiet};
        char seed[160];
        const char *refused = opt.trace_path ? "--trace" : compare ? "--compare" : strcmp(case_path, "-") == 0 ? "a case from standard input" : NULL;
        if (!refused && cd_case_replicate_override(c, 0, seed, sizeof seed, NULL) != 0) {
            fprintf(stderr, "cutdrive simulate: %s: --replicates %d: %s\n", case_path, cd_replicate_rule_max(&rule), seed);
            rc = 2;
        } else if (refused) {
            /* a trace or a comparison is one run's; each replicate reads the case file again */
            fprintf(stderr, "cutdrive simulate: %s takes one run, not %d replicates (--replicates 1, or the case without "
                            "[uncertainty])\n", refused, cd_replicate_rule_max(&rule));
            rc = 2;
        } else {
            cd_cleanup_on_signal(summary);
            rc = simulate_replicates(case_path, n_over, overrides, c, &rule, threads, &out);
        }
        cd_case_destroy(c);
        return rc;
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
    if (summary && write_summary(summary, c, &s, NULL, NULL) != 0)
        rc = 1;
    if (report && write_report(report, c, case_path, targets, &s, NULL, NULL) != 0)
        rc = 1;
    cd_targets_free(targets);
    cd_case_destroy(c);
    return rc;
}

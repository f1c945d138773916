/* cli_args: reading a command's arguments against its row of the command table (cli.h), and
 * the nearest valid word for a misspelt one. */
#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

/* ---- suggestions */

#define MAX_WORD 64

/* Edit distance with adjacent transpositions (optimal string alignment), ignoring case: a
 * swapped pair of letters is one slip of the fingers, not two. Words of MAX_WORD characters or
 * more are never near anything. */
static size_t distance(const char *a, const char *b)
{
    size_t la = strlen(a), lb = strlen(b), row[3][MAX_WORD + 1];
    if (la >= MAX_WORD || lb >= MAX_WORD)
        return (size_t)-1;
    for (size_t j = 0; j <= lb; j++)
        row[0][j] = j;
    for (size_t i = 1; i <= la; i++) { /* rows i, i - 1 and i - 2 of the table, in turn */
        size_t *cur = row[i % 3], *prev = row[(i + 2) % 3], *prev2 = row[(i + 1) % 3];
        cur[0] = i;
        for (size_t j = 1; j <= lb; j++) {
            int ca = tolower((unsigned char)a[i - 1]), cb = tolower((unsigned char)b[j - 1]);
            size_t d = prev[j - 1] + (ca != cb);
            if (prev[j] + 1 < d)
                d = prev[j] + 1;
            if (cur[j - 1] + 1 < d)
                d = cur[j - 1] + 1;
            if (i > 1 && j > 1 && ca == tolower((unsigned char)b[j - 2]) && tolower((unsigned char)a[i - 2]) == cb &&
                prev2[j - 2] + 1 < d)
                d = prev2[j - 2] + 1;
            cur[j] = d;
        }
    }
    return row[la % 3][lb];
}

void cd_cli_suggest_begin(cd_cli_suggest *s, const char *word)
{
    s->word = word;
    s->best = NULL;
    s->best_distance = (size_t)-1;
}

void cd_cli_suggest_try(cd_cli_suggest *s, const char *candidate)
{
    size_t d = distance(s->word, candidate), len = strlen(candidate) - strspn(candidate, "-");
    /* close enough to be what was meant: a third of the candidate's letters (its dashes not
     * counted) wrong, at least one; a suggestion further off would only mislead */
    size_t limit = len / 3 > 1 ? len / 3 : 1;
    if (d <= limit && d < s->best_distance) {
        s->best = candidate;
        s->best_distance = d;
    }
}

const char *cd_cli_suggest_best(const cd_cli_suggest *s) { return s->best; }

/* ---- parsing */

void cd_cli_begin(cd_cli_parser *p, const char *name, int argc, char **argv)
{
    memset(p, 0, sizeof *p);
    p->cmd = cd_cli_command_find(name);
    if (!p->cmd) {
        fprintf(stderr, "cutdrive: internal error: no command '%s' in the command table\n", name);
        abort();
    }
    p->argc = argc;
    p->argv = argv;
    p->i = 1;
}

static int stop(cd_cli_parser *p, int status)
{
    p->status = status;
    return CD_CLI_STOP;
}

static int unknown_option(cd_cli_parser *p, const char *a)
{
    const cd_cli_option *opt = p->cmd->options;
    const char *eq = strchr(a, '='), *best;
    cd_cli_suggest s;
    /* --summary=x: the option is right, its value goes in the next argument */
    for (int k = 0; eq && opt[k].name; k++)
        if (opt[k].arg && strlen(opt[k].name) == (size_t)(eq - a) && strncmp(opt[k].name, a, (size_t)(eq - a)) == 0) {
            fprintf(stderr, "cutdrive %s: unknown option '%s' (the value is the next argument: '%s %s')\n", p->cmd->name, a,
                    opt[k].name, eq + 1);
            return stop(p, 2);
        }
    cd_cli_suggest_begin(&s, a);
    for (int k = 0; opt[k].name; k++)
        cd_cli_suggest_try(&s, opt[k].name);
    cd_cli_suggest_try(&s, "--help");
    best = cd_cli_suggest_best(&s);
    if (best)
        fprintf(stderr, "cutdrive %s: unknown option '%s' (did you mean '%s'?)\n", p->cmd->name, a, best);
    else
        fprintf(stderr, "cutdrive %s: unknown option '%s' (the options: cutdrive %s --help)\n", p->cmd->name, a, p->cmd->name);
    return stop(p, 2);
}

/* At the end: an option that does nothing without another is a usage error, not ignored. */
static int check_needs(cd_cli_parser *p)
{
    const cd_cli_option *opt = p->cmd->options;
    for (int k = 0; opt[k].name; k++) {
        int need = -1;
        if (!p->seen[k] || !opt[k].needs)
            continue;
        for (int j = 0; opt[j].name; j++)
            if (strcmp(opt[j].name, opt[k].needs) == 0)
                need = j;
        if (need >= 0 && !p->seen[need]) {
            fprintf(stderr, "cutdrive %s: %s needs %s%s%s: without it, it would do nothing\n", p->cmd->name, opt[k].name,
                    opt[need].name, opt[need].arg ? " " : "", opt[need].arg ? opt[need].arg : "");
            return stop(p, 2);
        }
    }
    return CD_CLI_END;
}

int cd_cli_next(cd_cli_parser *p, const char **value)
{
    const cd_cli_option *opt = p->cmd->options;
    const char *a;
    *value = NULL;
    if (p->i >= p->argc)
        return check_needs(p);
    a = p->argv[p->i++];
    if (a[0] != '-' || a[1] == '\0') { /* "-" alone: standard input */
        *value = a;
        return CD_CLI_WORD;
    }
    if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
        cd_cli_print_help(stdout, p->cmd);
        return stop(p, 0);
    }
    for (int k = 0; opt[k].name; k++) {
        if (strcmp(a, opt[k].name) != 0)
            continue;
        if (opt[k].arg) {
            if (p->i >= p->argc) {
                fprintf(stderr, "cutdrive %s: option '%s' needs a value: %s %s\n", p->cmd->name, a, a, opt[k].arg);
                return stop(p, 2);
            }
            *value = p->argv[p->i++]; /* whatever it looks like: "--summary -" is standard output */
        }
        if (k < CD_CLI_MAX_OPTIONS) /* (the table's check keeps every command below it) */
            p->seen[k] = 1;
        return opt[k].id;
    }
    return unknown_option(p, a);
}

int cd_cli_unknown_command(const char *name)
{
    int n;
    const cd_cli_command *c = cd_cli_commands(&n);
    cd_cli_suggest s;
    cd_cli_suggest_begin(&s, name);
    for (int i = 0; i < n; i++) {
        cd_cli_suggest_try(&s, c[i].name);
        for (int a = 0; a < 2; a++)
            if (c[i].aliases[a])
                cd_cli_suggest_try(&s, c[i].aliases[a]);
    }
    if (cd_cli_suggest_best(&s))
        fprintf(stderr, "cutdrive: unknown command '%s' (did you mean '%s'?)\n", name, cd_cli_suggest_best(&s));
    else
        fprintf(stderr, "cutdrive: unknown command '%s' (the commands: cutdrive help)\n", name);
    return 2;
}

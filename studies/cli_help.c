/* cli_help: the help a user reads on the terminal — `cutdrive COMMAND --help`, `cutdrive help
 * [COMMAND]` and the overview — printed from the command table (cli.h), and the help command. */
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "commands.h"
#include "cutdrive.h"

#define WIDTH 79

/* Prints text from column col on (the caller has printed that much of the line), folded at
 * WIDTH, continuation lines indented by indent. In a synopsis (keep_groups) a [bracketed group]
 * is never split across lines. */
static void fold(FILE *f, const char *text, int col, int indent, int keep_groups)
{
    const char *s = text;
    while (*s) {
        const char *e = s;
        int depth = 0, len;
        while (*e && (*e != ' ' || (keep_groups && depth > 0))) {
            depth += (*e == '[') - (*e == ']');
            e++;
        }
        len = (int)(e - s);
        if (col > indent && col + 1 + len > WIDTH) {
            fprintf(f, "\n%*s", indent, "");
            col = indent;
        } else if (col > indent || s != text) {
            fputc(' ', f);
            col++;
        }
        fprintf(f, "%.*s", len, s);
        col += len;
        s = e;
        while (*s == ' ')
            s++;
    }
    fputc('\n', f);
}

void cd_cli_print_usage(FILE *f, const cd_cli_command *cmd)
{
    for (int l = 0; l < CD_CLI_MAX_LINES && cmd->usage[l]; l++) {
        /* "usage: cutdrive simulate " — continuation lines start under the first argument */
        int name = (int)strcspn(cmd->usage[l], " ");
        int col = fprintf(f, "%s cutdrive %.*s ", l == 0 ? "usage:" : "      ", name, cmd->usage[l]);
        fold(f, cmd->usage[l] + name + (cmd->usage[l][name] == ' '), col, col, 1);
    }
}

void cd_cli_print_help(FILE *f, const cd_cli_command *cmd)
{
    cd_cli_print_usage(f, cmd);
    fputc('\n', f);
    fold(f, cmd->description, 0, 0, 0);
    if (!cmd->run)
        fprintf(f, "(Not built in this version.)\n");
    fprintf(f, "\noptions:\n");
    for (int k = 0; cmd->options[k].name; k++) {
        const cd_cli_option *o = &cmd->options[k];
        fprintf(f, "  %s%s%s\n      ", o->name, o->arg ? " " : "", o->arg ? o->arg : "");
        if (o->needs) {
            char text[1024];
            snprintf(text, sizeof text, "%s Needs %s.", o->help, o->needs);
            fold(f, text, 6, 6, 0);
        } else
            fold(f, o->help, 6, 6, 0);
    }
    fprintf(f, "  -h, --help\n      Prints this help.\n\nexit status:\n");
    for (int e = 0; cmd->exits[e].meaning; e++) {
        fprintf(f, "  %d  ", cmd->exits[e].status);
        fold(f, cmd->exits[e].meaning, 5, 5, 0);
    }
    fprintf(f, "\nexample%s:\n", cmd->example[1] ? "s" : "");
    for (int l = 0; l < CD_CLI_MAX_LINES && cmd->example[l]; l++)
        fprintf(f, "  cutdrive %s\n", cmd->example[l]);
}

void cd_cli_print_overview(FILE *f)
{
    int n;
    const cd_cli_command *c = cd_cli_commands(&n);
    fprintf(f, "cutdrive %s: %s\n\nusage: cutdrive COMMAND [ARGUMENTS] [OPTIONS]\n\ncommands:\n", cd_version(), cd_cli_program_summary);
    for (int i = 0; i < n; i++) {
        int col = fprintf(f, "  %-10s ", c[i].name);
        fold(f, c[i].summary, col, col, 0);
    }
    fputc('\n', f);
    fold(f, "cutdrive COMMAND --help (or cutdrive help COMMAND) shows a command's usage, options, exit statuses and "
            "examples; man cutdrive shows them all.", 0, 0, 0);
    fprintf(f, "\nexit status:\n");
    for (int e = 0; cd_cli_program_exits[e].meaning; e++) {
        fprintf(f, "  %d  ", cd_cli_program_exits[e].status);
        fold(f, cd_cli_program_exits[e].meaning, 5, 5, 0);
    }
}

int cd_cmd_help(int argc, char **argv)
{
    cd_cli_parser p;
    const char *v, *topic = NULL;
    int o, man = 0, bash = 0;
    cd_cli_begin(&p, "help", argc, argv);
    while ((o = cd_cli_next(&p, &v)) != CD_CLI_END) {
        if (o == CD_CLI_STOP)
            return p.status;
        if (o == CD_CLI_WORD) {
            if (topic) {
                fprintf(stderr, "cutdrive help: one command at a time ('%s' and '%s')\n", topic, v);
                return 2;
            }
            topic = v;
            continue;
        }
        switch ((cd_help_option)o) {
        case CD_OPT_HELP_MAN:
            man = 1;
            break;
        case CD_OPT_HELP_BASH_COMPLETION:
            bash = 1;
            break;
        }
    }
    if ((topic != NULL) + man + bash > 1) {
        fprintf(stderr, "cutdrive help: give a command, --man or --bash-completion, one of them\n");
        return 2;
    }
    if (man || bash) {
        /* the build writes cutdrive.1 and the completion this way: a write error must fail it */
        if ((man ? cd_cli_write_man(stdout) : cd_cli_write_bash_completion(stdout)) != 0)
            return 2;
        if (fflush(stdout) != 0 || ferror(stdout)) {
            fprintf(stderr, "cutdrive help: cannot write to standard output\n");
            return 1;
        }
        return 0;
    }
    if (topic) {
        const cd_cli_command *cmd = cd_cli_command_find(topic);
        if (!cmd)
            return cd_cli_unknown_command(topic);
        cd_cli_print_help(stdout, cmd);
        return 0;
    }
    cd_cli_print_overview(stdout);
    return 0;
}

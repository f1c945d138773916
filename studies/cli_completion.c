/* cli_completion: the bash completion of cutdrive, written from the command table (cli.h): the
 * command names, each command's options, the files, folders and words its arguments take, and
 * the signal names after --trace-columns (asked of the program itself: `cutdrive simulate CASE
 * --list-signals`). The build runs `cutdrive help --bash-completion` and installs the script as
 * share/bash-completion/completions/cutdrive. */
#include <stdio.h>

#include "cli.h"

/* The part that does not depend on the table. Words are rebuilt from COMP_WORDS because bash
 * splits "--set rock.rc_MPa=50" at the '=' (COMP_WORDBREAKS), which would count "=" and "50" as
 * arguments. */
static const char helpers[] =
    "# words[] and cword: COMP_WORDS and COMP_CWORD with \"KEY\" \"=\" \"VALUE\" joined again\n"
    "_cutdrive_words() {\n"
    "    local i\n"
    "    words=() cword=0\n"
    "    for ((i = 0; i < ${#COMP_WORDS[@]}; i++)); do\n"
    "        if ((i > 1)) && [[ ${COMP_WORDS[i]} == = || ${COMP_WORDS[i-1]} == = ]]; then\n"
    "            words[${#words[@]}-1]+=${COMP_WORDS[i]}\n"
    "        else\n"
    "            words+=(\"${COMP_WORDS[i]}\")\n"
    "        fi\n"
    "        ((i == COMP_CWORD)) && cword=$((${#words[@]} - 1))\n"
    "    done\n"
    "}\n"
    "\n"
    "# a word as the program would get it: quotes removed, ~ expanded\n"
    "_cutdrive_dequote() {\n"
    "    local w=${1//\\\"/}\n"
    "    w=${w//\\'/}\n"
    "    [[ $w == \\~/* ]] && w=$HOME/${w#\\~/}\n"
    "    printf '%s' \"$w\"\n"
    "}\n"
    "\n"
    "# files matching the glob $2 (any file when empty) and folders\n"
    "_cutdrive_files() {\n"
    "    compopt -o filenames 2>/dev/null\n"
    "    if [[ -n $2 ]]; then\n"
    "        mapfile -t COMPREPLY < <(compgen -f -X \"!$2\" -- \"$1\"; compgen -d -- \"$1\")\n"
    "    else\n"
    "        mapfile -t COMPREPLY < <(compgen -f -- \"$1\")\n"
    "    fi\n"
    "}\n"
    "\n"
    "_cutdrive_dirs() {\n"
    "    compopt -o filenames 2>/dev/null\n"
    "    mapfile -t COMPREPLY < <(compgen -d -- \"$1\")\n"
    "}\n"
    "\n"
    "_cutdrive_list() {\n"
    "    mapfile -t COMPREPLY < <(compgen -W \"$2\" -- \"$1\")\n"
    "}\n"
    "\n"
    "# the signals of the case on the command line (its first argument, with its --set overrides),\n"
    "# as `cutdrive simulate CASE --list-signals` names them; after a comma, the list's next one.\n"
    "# $2: the options that take a value (their values are not the case)\n"
    "_cutdrive_signals() {\n"
    "    local cur=$1 takes=$2 i w file='' sets=() prefix='' line names=()\n"
    "    for ((i = 2; i < ${#words[@]}; i++)); do\n"
    "        ((i == cword)) && continue\n"
    "        w=${words[i]}\n"
    "        if [[ $w == --set ]]; then\n"
    "            sets+=(--set \"$(_cutdrive_dequote \"${words[i+1]}\")\")\n"
    "            i=$((i + 1))\n"
    "        elif [[ \" $takes \" == *\" $w \"* ]]; then\n"
    "            i=$((i + 1))\n"
    "        elif [[ -z $file && $w != -* ]]; then\n"
    "            file=$(_cutdrive_dequote \"$w\")\n"
    "        fi\n"
    "    done\n"
    "    [[ -n $file ]] || return 0\n"
    "    if [[ $cur == *,* ]]; then\n"
    "        prefix=${cur%,*},\n"
    "        cur=${cur##*,}\n"
    "    fi\n"
    "    while IFS= read -r line; do\n"
    "        names+=(\"${line% \\[*}\")\n"
    "    done < <(\"$(_cutdrive_dequote \"${words[0]}\")\" simulate \"$file\" \"${sets[@]}\" --list-signals 2>/dev/null)\n"
    "    local IFS=$'\\n'\n"
    "    mapfile -t COMPREPLY < <(compgen -P \"$prefix\" -W \"${names[*]}\" -- \"$cur\")\n"
    "    compopt -o nospace 2>/dev/null # the next one follows a comma\n"
    "}\n";

/* The shell command that completes an argument of this kind ("$cur" the word so far). */
static void action(FILE *f, cd_cli_complete complete, const char *words)
{
    switch (complete) {
    case CD_CLI_NOTHING:
        fputs(":", f);
        break;
    case CD_CLI_FILE:
        fprintf(f, "_cutdrive_files \"$cur\" \"%s\"", words ? words : "");
        break;
    case CD_CLI_DIR:
    case CD_CLI_DIRS:
        fputs("_cutdrive_dirs \"$cur\"", f);
        break;
    case CD_CLI_WORDS:
        fprintf(f, "_cutdrive_list \"$cur\" \"%s\"", words);
        break;
    case CD_CLI_SIGNALS:
        fputs("_cutdrive_signals \"$cur\" \"$takes\"", f);
        break;
    case CD_CLI_COMMANDS:
        fputs("_cutdrive_list \"$cur\" \"$_cutdrive_commands\"", f);
        break;
    }
}

/* "name|alias" as a case pattern, each with suffix (":N", the N-th argument; ":*", it and every
 * one after) */
static void pattern(FILE *f, const cd_cli_command *c, const char *suffix)
{
    fprintf(f, "%s%s", c->name, suffix);
    for (int a = 0; a < 2; a++)
        if (c->aliases[a] && c->aliases[a][0] != '-')
            fprintf(f, "|%s%s", c->aliases[a], suffix);
}

/* The command's arm: its options, those that take a value, and what each value completes to. */
static void options_arm(FILE *f, const cd_cli_command *c)
{
    const cd_cli_option *o = c->options;
    fputs("    ", f);
    pattern(f, c, "");
    fputs(")\n        opts='", f);
    for (int k = 0; o[k].name; k++)
        fprintf(f, "%s ", o[k].name);
    fputs("--help' takes='", f);
    for (int k = 0, first = 1; o[k].name; k++)
        if (o[k].arg) {
            fprintf(f, "%s%s", first ? "" : " ", o[k].name);
            first = 0;
        }
    fputs("'\n        case $prev in\n", f);
    for (int k = 0; o[k].name; k++)
        if (o[k].arg) {
            fprintf(f, "        %s) ", o[k].name);
            action(f, o[k].complete, o[k].words);
            fputs("; return ;;\n", f);
        }
    fputs("        esac\n        ;;\n", f);
}

static void arguments_arm(FILE *f, const cd_cli_command *c)
{
    for (int a = 0; a < CD_CLI_MAX_LINES && c->args[a].complete != CD_CLI_NOTHING; a++) {
        char suffix[16];
        /* a repeated last argument: this one and every one after it (the arms before come first) */
        if (c->args[a].complete == CD_CLI_DIRS)
            snprintf(suffix, sizeof suffix, ":*");
        else
            snprintf(suffix, sizeof suffix, ":%d", a);
        fputs("    ", f);
        pattern(f, c, suffix);
        fputs(") ", f);
        action(f, c->args[a].complete, c->args[a].words);
        fputs(" ;;\n", f);
    }
}

int cd_cli_write_bash_completion(FILE *f)
{
    int n;
    const cd_cli_command *c = cd_cli_commands(&n);
    if (cd_cli_table_check(stderr) != 0)
        return -1;
    fputs("# bash completion for cutdrive, generated by `cutdrive help --bash-completion` from the\n"
          "# program's command table (studies/cli_commands.c): do not edit.\n\n", f);
    fputs("_cutdrive_commands='", f);
    for (int i = 0; i < n; i++)
        fprintf(f, "%s%s", i ? " " : "", c[i].name);
    fputs("'\n\n", f);
    fputs(helpers, f);
    fputs("\n_cutdrive() {\n"
          "    local words cword cur prev opts='' takes='' i w n=0\n"
          "    _cutdrive_words\n"
          "    cur=${words[cword]} prev=${words[cword-1]}\n"
          "    COMPREPLY=()\n"
          "    if ((cword == 1)); then\n"
          "        _cutdrive_list \"$cur\" \"$_cutdrive_commands --help --version\"\n"
          "        return 0\n"
          "    fi\n"
          "    case ${words[1]} in\n",
          f);
    for (int i = 0; i < n; i++)
        if (c[i].run)
            options_arm(f, &c[i]);
    fputs("    *) return 0 ;;\n"
          "    esac\n"
          "    if [[ $cur == -?* ]]; then\n"
          "        _cutdrive_list \"$cur\" \"$opts\"\n"
          "        return 0\n"
          "    fi\n"
          "    # which argument this is: the words before it that are neither options nor their values\n"
          "    for ((i = 2; i < cword; i++)); do\n"
          "        w=${words[i]}\n"
          "        if [[ \" $takes \" == *\" $w \"* ]]; then\n"
          "            i=$((i + 1))\n"
          "        elif [[ $w != -?* ]]; then\n"
          "            n=$((n + 1))\n"
          "        fi\n"
          "    done\n"
          "    case ${words[1]}:$n in\n",
          f);
    for (int i = 0; i < n; i++)
        if (c[i].run)
            arguments_arm(f, &c[i]);
    fputs("    esac\n"
          "    return 0\n"
          "}\n"
          "complete -F _cutdrive cutdrive\n",
          f);
    return 0;
}

/* cli: the cutdrive program's command line, defined once.
 *
 * One table (cli_commands.c) holds every command: its usage lines, a paragraph saying what it
 * does, its options (cli_options.h), its exit statuses and an example. Everything a user reads
 * about the command line is generated from it:
 *   - the parsers: cd_cli_next (cli_args.c) accepts exactly the command's options and names the
 *     nearest one for a misspelt option; each command switches on its option enum, so a
 *     documented option that a command does not handle is a compiler warning (-Wswitch);
 *   - `cutdrive COMMAND --help`, `cutdrive help [COMMAND]` (cli_help.c);
 *   - the man page, `cutdrive help --man` (cli_man.c; the build writes cutdrive.1);
 *   - the bash completion, `cutdrive help --bash-completion` (cli_completion.c).
 * A new command adds a row to commands[] in cli_commands.c (its options in cli_options.h) and
 * its handler in commands.h; a row with a NULL handler is documented but not built (main.c says
 * so, exit 2).
 */
#ifndef CUTDRIVE_CLI_H
#define CUTDRIVE_CLI_H

#include <stddef.h>
#include <stdio.h>

/* What an argument completes to (the bash completion) */
typedef enum cd_cli_complete {
    CD_CLI_NOTHING,  /* a number, a key=value: nothing to offer */
    CD_CLI_FILE,     /* a file name; `words`: a glob it should match ("*.ini"), or NULL for any */
    CD_CLI_DIR,      /* a folder name */
    CD_CLI_DIRS,     /* folder names, as many as given: only as the last positional argument */
    CD_CLI_WORDS,    /* one of `words` (separated by spaces) */
    CD_CLI_SIGNALS,  /* a comma-separated list of the signals of the case on the command line */
    CD_CLI_COMMANDS  /* a command name */
} cd_cli_complete;

#include "cli_options.h"

typedef struct cd_cli_option {
    int id;                   /* the command's option enum (cli_options.h) */
    const char *name;         /* "--summary" */
    const char *arg;          /* the value's name in the help ("FILE|-"); NULL for a flag */
    const char *needs;        /* an option without which this one does nothing (a usage error), or NULL */
    cd_cli_complete complete; /* what the value completes to */
    const char *words;        /* CD_CLI_FILE's glob or CD_CLI_WORDS' words */
    const char *help;         /* what it does, in sentences */
} cd_cli_option;

/* A positional argument, in command-line order (for the completion; its name is in the usage) */
typedef struct cd_cli_arg {
    cd_cli_complete complete;
    const char *words;
} cd_cli_arg;

typedef struct cd_cli_exit {
    int status;
    const char *meaning; /* NULL ends the list */
} cd_cli_exit;

#define CD_CLI_MAX_LINES 4

typedef struct cd_cli_command {
    const char *name;
    const char *aliases[2];                /* other names it answers to ("optimize", "--version") */
    int (*run)(int argc, char **argv);     /* argv[0] is the command's name */
    const char *summary;                   /* one line, for the overview */
    const char *usage[CD_CLI_MAX_LINES];   /* the synopsis, each line after "cutdrive " */
    const char *description;               /* one paragraph */
    cd_cli_arg args[CD_CLI_MAX_LINES];     /* the positional arguments (CD_CLI_NOTHING ends them) */
    const cd_cli_option *options;          /* ended by a row whose name is NULL; --help is implied */
    cd_cli_exit exits[6];
    const char *example[CD_CLI_MAX_LINES]; /* command lines, each after "cutdrive " */
} cd_cli_command;

/* ---- the table (cli_commands.c) */

/* The program's one-line description and its exit statuses, shared by every command. */
extern const char cd_cli_program_summary[];
extern const char cd_cli_program_description[];
extern const cd_cli_exit cd_cli_program_exits[];
/* The commands in the order the overview lists them; the count in *n. Static. */
const cd_cli_command *cd_cli_commands(int *n);
/* The command called name (or one of its aliases), or NULL. */
const cd_cli_command *cd_cli_command_find(const char *name);
/* The table's own consistency: every option a usage line names is an option of its command, no
 * option twice, every `needs` an option, all text ASCII (the man page is troff). 0, or -1 with
 * each problem printed to err. The generators run it: a table that drifted fails the build. */
int cd_cli_table_check(FILE *err);

/* ---- suggestions (cli_args.c): the nearest of a set of words, by edit distance */

typedef struct cd_cli_suggest {
    const char *word, *best;
    size_t best_distance;
} cd_cli_suggest;

void cd_cli_suggest_begin(cd_cli_suggest *s, const char *word);
void cd_cli_suggest_try(cd_cli_suggest *s, const char *candidate); /* candidate borrowed until the end */
/* The nearest candidate if it is close enough to be what was meant, else NULL. */
const char *cd_cli_suggest_best(const cd_cli_suggest *s);

/* ---- parsing a command's arguments (cli_args.c) */

#define CD_CLI_MAX_OPTIONS 32

typedef struct cd_cli_parser {
    const cd_cli_command *cmd;
    int argc, i;
    char **argv;
    int status;                      /* after CD_CLI_STOP: the exit status */
    char seen[CD_CLI_MAX_OPTIONS];   /* by row of cmd->options */
} cd_cli_parser;

enum {
    CD_CLI_END = -1,  /* every argument read, and the options' `needs` met */
    CD_CLI_WORD = -2, /* a positional argument (a word not starting with '-', or "-" alone) */
    CD_CLI_STOP = -3  /* done: --help was printed (status 0) or a usage error (status 2) */
};

/* Starts on argv[1..argc-1] of the command called name (argv[0] is its name). A name the table
 * does not have is a programming error: it aborts. */
void cd_cli_begin(cd_cli_parser *p, const char *name, int argc, char **argv);
/* The next argument: an option's id (>= 0; *value its value, NULL for a flag), CD_CLI_WORD
 * (*value the word), CD_CLI_END or CD_CLI_STOP. Prints its own messages: "cutdrive CMD: unknown
 * option '--sumary' (did you mean '--summary'?)", an option without its value, an option used
 * without the one it needs. *value points into argv. */
int cd_cli_next(cd_cli_parser *p, const char **value);
/* Prints "usage: cutdrive ..." (the command's usage lines) to f. */
void cd_cli_print_usage(FILE *f, const cd_cli_command *cmd);
/* Reads the arguments of a command that is not built (its handler is NULL): --help and the
 * options still work; then says so. The exit status. */
/* "cutdrive: unknown command 'X' (did you mean 'Y'?)" on stderr; returns 2. */
int cd_cli_unknown_command(const char *name);

/* ---- what a user reads */

/* `cutdrive COMMAND --help` (cli_help.c) and the overview of every command. */
void cd_cli_print_help(FILE *f, const cd_cli_command *cmd);
void cd_cli_print_overview(FILE *f);
/* The man page (troff, man macros) and the bash completion script. 0, or -1 when the table
 * fails its check (printed to stderr). */
int cd_cli_write_man(FILE *f);
int cd_cli_write_bash_completion(FILE *f);

#endif

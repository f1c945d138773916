/* commands: the sub-commands of the cutdrive program. Each takes the arguments after its name
 * (argv[0] is the sub-command name) and returns the process exit status. Their names, options
 * and help are in the command table (cli_commands.c), which main.c dispatches through. */
#ifndef CUTDRIVE_COMMANDS_H
#define CUTDRIVE_COMMANDS_H

int cd_cmd_simulate(int argc, char **argv);
int cd_cmd_bench(int argc, char **argv);
int cd_cmd_fit_motor(int argc, char **argv);
int cd_cmd_sweep(int argc, char **argv);
int cd_cmd_merge(int argc, char **argv);
int cd_cmd_optimise(int argc, char **argv);
int cd_cmd_uncertainty(int argc, char **argv);
int cd_cmd_params(int argc, char **argv);
int cd_cmd_modes(int argc, char **argv);
int cd_cmd_export_fmu(int argc, char **argv);
int cd_cmd_init(int argc, char **argv);
int cd_cmd_version(int argc, char **argv);
int cd_cmd_help(int argc, char **argv); /* cli_help.c */

struct cd_case;
/* Prints what loading c noted (keys given by their former names), one "cutdrive COMMAND: note:"
 * line each, on standard error (case_notes.c). */
void cd_print_case_notes(const char *command, const struct cd_case *c);
/* The same for the case of a study's job (its case file and overrides). */
struct cd_job;
void cd_print_job_notes(const char *command, const struct cd_job *job);

#endif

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
int cd_cmd_params(int argc, char **argv);
int cd_cmd_init(int argc, char **argv);
int cd_cmd_version(int argc, char **argv);
int cd_cmd_help(int argc, char **argv); /* cli_help.c */

#endif

/* cutdrive: the command-line program. Dispatches to the commands of the command table
 * (cli_commands.c), which also gives their help, the man page and the bash completion. */
#include <stdio.h>

#include "cli.h"

#ifdef CUTDRIVE_HAVE_MPI
#include <mpi.h>
#endif

static int dispatch(int argc, char **argv);

int main(int argc, char **argv)
{
#ifdef CUTDRIVE_HAVE_MPI
    /* under mpirun, sweeps and optimisations spread their work over the processes (optim/runner.h) */
    int rc;
    MPI_Init(&argc, &argv);
    rc = dispatch(argc, argv);
    MPI_Finalize();
    return rc;
#else
    return dispatch(argc, argv);
#endif
}

static int dispatch(int argc, char **argv)
{
    const cd_cli_command *cmd;
    if (argc < 2) {
        cd_cli_print_overview(stderr);
        return 2;
    }
    cmd = cd_cli_command_find(argv[1]);
    if (!cmd)
        return cd_cli_unknown_command(argv[1]);
    return cmd->run(argc - 1, argv + 1);
}

/* cutdrive: the command-line program. Dispatches to the sub-commands of commands.h. */
#include <stdio.h>
#include <string.h>

#include "commands.h"
#include "cutdrive.h"

#ifdef CUTDRIVE_HAVE_MPI
#include <mpi.h>
#endif

static void usage(FILE *f)
{
    fprintf(f,
            "cutdrive %s — batch simulation of roadheader cutting-head drives\n"
            "\n"
            "usage:\n"
            "  cutdrive simulate CASE.ini [--set section.key=value]... [--summary FILE|-]\n"
            "                    [--trace FILE] [--trace-columns a,b,...] [--trace-every N]\n"
            "                    [--compare TARGETS.ini] [--list-signals] [--quiet]\n"
            "  cutdrive bench CASE.ini [--repeat N]\n"
            "  cutdrive fit-motor MOTOR.ini | --csv FILE --out FILE\n"
            "  cutdrive sweep STUDY.ini --out DIR [--threads N] [--fresh] [--case CASE.ini]\n"
            "  cutdrive optimise speed|coupling|hybrid STUDY.ini --out DIR [--threads N] [--case CASE.ini]\n"
            "  cutdrive version\n"
            "\n"
            "Exit status: 0 ok; 1 the run failed (solver, budget, a drive trip, an output or journal that\n"
            "cannot be written); 2 bad input or usage; 3 finished, but some cases failed, some problems\n"
            "have no feasible point, or a run's checks fired (the tables show each row's status).\n",
            cd_version());
}

static int dispatch(int argc, char **argv);

int main(int argc, char **argv)
{
#ifdef CUTDRIVE_HAVE_MPI
    /* under mpirun, sweeps spread their cases over the processes (optim/runner.h) */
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
    if (argc < 2) {
        usage(stderr);
        return 2;
    }
    if (strcmp(argv[1], "simulate") == 0)
        return cd_cmd_simulate(argc - 1, argv + 1);
    if (strcmp(argv[1], "bench") == 0)
        return cd_cmd_bench(argc - 1, argv + 1);
    if (strcmp(argv[1], "fit-motor") == 0)
        return cd_cmd_fit_motor(argc - 1, argv + 1);
    if (strcmp(argv[1], "sweep") == 0)
        return cd_cmd_sweep(argc - 1, argv + 1);
    if (strcmp(argv[1], "optimise") == 0 || strcmp(argv[1], "optimize") == 0)
        return cd_cmd_optimise(argc - 1, argv + 1);
    if (strcmp(argv[1], "params") == 0)
        return cd_cmd_params(argc - 1, argv + 1);
    if (strcmp(argv[1], "init") == 0)
        return cd_cmd_init(argc - 1, argv + 1);
    if (strcmp(argv[1], "version") == 0 || strcmp(argv[1], "--version") == 0) {
        printf("cutdrive %s (build %s)\n", cd_version(), cd_build_id());
        return 0;
    }
    if (strcmp(argv[1], "help") == 0 || strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0) {
        usage(stdout);
        return 0;
    }
    fprintf(stderr, "cutdrive: unknown command '%s'\n\n", argv[1]);
    usage(stderr);
    return 2;
}

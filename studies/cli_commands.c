/* cli_commands: the table of the cutdrive program's commands (cli.h) — the one place their
 * usage, description, options, exit statuses and examples are written. The parsers, --help,
 * the man page and the bash completion are all generated from it. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "commands.h"

#define CD_CLI_ROW(id, name, arg, needs, complete, words, help) {CD_OPT_##id, name, arg, needs, complete, words, help},
#define CD_CLI_LAST_ROW {-1, NULL, NULL, NULL, CD_CLI_NOTHING, NULL, NULL}

static const cd_cli_option simulate_options[] = {CD_CLI_SIMULATE_OPTIONS(CD_CLI_ROW) CD_CLI_LAST_ROW};
static const cd_cli_option bench_options[] = {CD_CLI_BENCH_OPTIONS(CD_CLI_ROW) CD_CLI_LAST_ROW};
static const cd_cli_option fit_motor_options[] = {CD_CLI_FIT_MOTOR_OPTIONS(CD_CLI_ROW) CD_CLI_LAST_ROW};
static const cd_cli_option sweep_options[] = {
    CD_CLI_STUDY_OPTIONS(CD_CLI_ROW) CD_CLI_REPLICATE_OPTIONS(CD_CLI_ROW) CD_CLI_SWEEP_ONLY_OPTIONS(CD_CLI_ROW) CD_CLI_LAST_ROW};
static const cd_cli_option optimise_options[] = {CD_CLI_STUDY_OPTIONS(CD_CLI_ROW) CD_CLI_REPLICATE_OPTIONS(CD_CLI_ROW) CD_CLI_LAST_ROW};
static const cd_cli_option uncertainty_options[] = {CD_CLI_STUDY_OPTIONS(CD_CLI_ROW) CD_CLI_LAST_ROW};
static const cd_cli_option merge_options[] = {CD_CLI_MERGE_OPTIONS(CD_CLI_ROW) CD_CLI_LAST_ROW};
static const cd_cli_option help_options[] = {CD_CLI_HELP_OPTIONS(CD_CLI_ROW) CD_CLI_LAST_ROW};
static const cd_cli_option init_options[] = {CD_CLI_INIT_OPTIONS(CD_CLI_ROW) CD_CLI_LAST_ROW};
static const cd_cli_option params_options[] = {CD_CLI_PARAMS_OPTIONS(CD_CLI_ROW) CD_CLI_LAST_ROW};
static const cd_cli_option modes_options[] = {CD_CLI_MODES_OPTIONS(CD_CLI_ROW) CD_CLI_LAST_ROW};
static const cd_cli_option export_fmu_options[] = {CD_CLI_EXPORT_FMU_OPTIONS(CD_CLI_ROW) CD_CLI_LAST_ROW};
static const cd_cli_option no_options[] = {CD_CLI_LAST_ROW};

const char cd_cli_program_summary[] = "batch simulation of roadheader cutting-head drives";

const char cd_cli_program_description[] =
    "cutdrive simulates the cutting-head drives of boom-type roadheaders for design studies: machine A, an "
    "inverter-fed induction-motor drive (the R-130's), and machine B, an electro-hydraulic hybrid drive. A case is "
    "a set of INI parameter files, every number with its unit; a run integrates the drivetrain, the motor, the "
    "inverter and the cutting load with SUNDIALS (ARKODE or CVODES) and reports the figures of MODELS.md A5. Sweeps and design "
    "optimisations (NLopt) run many cases in parallel, each case on its own, so that a table does not depend on "
    "the number of threads.";

const cd_cli_exit cd_cli_program_exits[] = {
    {0, "ok: every run finished and passed its checks"},
    {1, "a run failed (the solver, a step or wall-time budget, a drive tripped by its inverter), or an output, "
        "table or journal cannot be written"},
    {2, "bad input or usage: a file, line, key or value refused, before anything runs"},
    {3, "finished, but not every row is ok: some cases failed, some problems have no feasible point, or a run's "
        "checks fired (the tables show each row's status)"},
    {-1, NULL},
};

static const cd_cli_command commands[] = {
    {
        "simulate", {NULL, NULL}, cd_cmd_simulate,
        "runs one case: its summary table, JSON figures, trace, comparison",
        {"simulate CASE.ini [--set SECTION.KEY=VALUE]... [--summary FILE|-] [--trace FILE] "
         "[--trace-columns NAME,...] [--trace-every N] [--compare TARGETS.ini] [--report DIR/NAME] "
         "[--list-signals] [--quiet]",
         "simulate CASE.ini --replicates N [--threads N] [--set SECTION.KEY=VALUE]... [--summary FILE|-] "
         "[--report DIR/NAME] [--quiet]"},
        "Loads the case (its INI files, their includes and the --set overrides), refuses implausible values, "
        "runs it and prints the table of its figures (MODELS.md A5). CASE.ini - reads the case from standard "
        "input. Outputs are written under a temporary name and renamed when complete: an interrupted run leaves "
        "the old files and no .tmp behind. With --replicates N (or the case's [uncertainty] section) the case runs "
        "over N seeds of its rock scatter in parallel, and the table and the JSON give each figure's statistics.",
        {{CD_CLI_FILE, "*.ini"}},
        simulate_options,
        {{0, "the run finished and passed its checks"},
         {1, "the run failed: the solver, a step or wall-time budget, a drive tripped by its inverter, or an "
             "output that cannot be written (the summary still records the status and the reason)"},
         {2, "bad input or usage: a file, line, key or value refused, before the run"},
         {3, "finished, but a check fired (the energy balance, a stalled head): the summary's warning"},
         {-1, NULL}},
        {"simulate data/r130/cutting.ini --set rock.rc_MPa=70 --summary -",
         "simulate data/r130/startup.ini --trace t.csv --trace-columns ia,ua"},
    },
    {
        "bench", {NULL, NULL}, cd_cmd_bench,
        "times a case with its solver settings and their alternatives",
        {"bench CASE.ini [--repeat N]",
         "bench CASE.ini --baseline BIN [--baseline-dir DIR] [--baseline-only] [--out DIR/NAME] [--repeat N]"},
        "Times the case on one thread with its own settings and with alternatives (the linear solver, the "
        "Jacobian, the integrator and BDF's order, the tolerances; machine A also the switching inverter with each output filter, "
        "machine B the mean mesh stiffness and the drive without its hydraulic motor), each with its worst error "
        "in the A5 figures against a reference run at tight tolerance, and its cost per simulated second and per "
        "step. With --baseline it times another build on the same case in the same run and prints the ratios. "
        "It prints figures only: it never fails on a slow machine.",
        {{CD_CLI_FILE, "*.ini"}},
        bench_options,
        {{0, "the figures are printed (a variant that fails is a line saying so)"},
         {2, "bad input or usage, or the case's own run or its reference run failed"},
         {-1, NULL}},
        {"bench data/r130/cutting.ini --repeat 3",
         "bench data/r130/cutting.ini --baseline old/cutdrive"},
    },
    {
        "fit-motor", {NULL, NULL}, cd_cmd_fit_motor,
        "fits a motor's double-cage circuit to its catalogue data",
        {"fit-motor MOTOR.ini [--out FILE.ini] [--json FILE|-] [--curves FILE.csv] [--tol PCT] [--quiet] "
         "[--max-sat-share K] [--no-timings]",
         "fit-motor --csv TABLE.csv [--out FILE.csv|-] [--threads N] [--tol PCT] [--core-loss-share X] "
         "[--max-sat-share K] [--diagnose] [--linear-only] [--no-timings]"},
        "Fits the seven double-cage parameters (Rs, Ls, M, Rw1, Lw1, Rw2, Lw2; MODELS.md A2, O4) to the rated "
        "power, efficiency and power factor, the breakdown and locked-rotor torque and the locked-rotor current "
        "(and the rated current where given) of section [motor catalogue] of MOTOR.ini (every key is documented "
        "in data/r130/motor_catalogue.ini). Where the linear circuit cannot meet them it fits saturable stator "
        "and outer-cage leakages too (their share and knee; [fit] ls_sat_share and the like give a saturation "
        "instead) and says which model the motor needed. It prints every target's residual and the INI block "
        "machine A reads; when no circuit matches the data, it names the conflicting targets.",
        {{CD_CLI_FILE, "*.ini"}},
        fit_motor_options,
        {{0, "fitted: every target within the tolerance (with --csv: every motor)"},
         {1, "no circuit matches the data (the message names the conflicting targets), or an output cannot be "
             "written"},
         {2, "bad input or usage"},
         {3, "with --csv: the table is written, but some motors did not fit or were refused (their status "
             "column)"},
         {-1, NULL}},
        {"fit-motor data/r130/motor_catalogue.ini --out motor.ini", "fit-motor --csv motors.csv --out fits.csv --threads 2"},
    },
    {
        "sweep", {NULL, NULL}, cd_cmd_sweep,
        "runs a grid or a list of cases in parallel, a table row each",
        {"sweep STUDY.ini --out DIR [--threads N] [--fresh] [--case CASE.ini] [--shard I/N] [--replicates N]"},
        "Every point of the study's grid (or list) over case parameters is a case. The cases run in parallel "
        "(and over MPI processes under mpirun, when built with MPI); DIR/sweep.csv and DIR/sweep.md get one row "
        "per case: its parameters, its status and the study's figures. Every value is checked against the base "
        "case before anything runs. DIR/sweep.journal keeps every finished case, so that an interrupted sweep "
        "resumes where it stopped, unless anything it was made from has changed. With --shard I/N it runs only "
        "shard I's cases, for one task of a batch system's job array: its folder's table and journal say which "
        "shard of which study they hold, and cutdrive merge joins the shards. The study file's format is in "
        "studies/study.h.",
        {{CD_CLI_FILE, "*.ini"}},
        sweep_options,
        {{0, "every case (of the shard) ran ok"},
         {1, "an output or the journal cannot be written (found before any case runs where it can be)"},
         {2, "bad input or usage: the study or its base case refused, a --shard that is not I/N"},
         {3, "finished, but some cases failed or warned (their status column says which and why)"},
         {-1, NULL}},
        {"sweep my_sweep.ini --out results/sweep --threads 2",
         "sweep my_sweep.ini --out results/sweep_2 --shard 2/8"},
    },
    {
        "merge", {NULL, NULL}, cd_cmd_merge,
        "joins the shards of a sweep (--shard I/N) into the study's table",
        {"merge --out DIR SHARD_DIR... [--replicates N]"},
        "Reads the journals of the N shards of one sweep (cutdrive sweep STUDY --out SHARD_DIR --shard I/N, I = 1 "
        "to N, in any order) and writes DIR/sweep.csv and DIR/sweep.md, byte for byte the tables one unsharded "
        "sweep of the study writes, and its journal. The shards must be of the same study and base case, made "
        "from the same inputs by this build, and together hold every case once: a shard missing, given twice, "
        "unfinished or of another study is refused, naming it. The study is loaded again from the path the "
        "shards recorded (run merge from the folder the sweep ran in) and must still be what they were made "
        "from. Failed and warned rows keep their status and reason.",
        {{CD_CLI_DIRS, NULL}},
        merge_options,
        {{0, "every case ran ok"},
         {1, "DIR, a table or its journal cannot be written"},
         {2, "bad usage, or the shards do not make up one study: a shard missing, duplicated, unfinished, still "
             "running, of another study, inputs or build, or the study changed since"},
         {3, "merged, but some cases failed or warned (their status column says which and why)"},
         {-1, NULL}},
        {"merge --out results/sweep results/sweep_1 results/sweep_2"},
    },
    {
        "optimise", {"optimize", NULL}, cd_cmd_optimise,
        "solves a design problem with NLopt (speed, coupling, hybrid)",
        {"optimise speed|coupling|hybrid STUDY.ini --out DIR [--threads N] [--case CASE.ini] [--replicates N]"},
        "Solves the design problems of MODELS.md O1-O3 over a study file: speed, the head-speed schedule (one "
        "problem per rock strength); coupling, coupler 1's stiffness and damping under the shock; hybrid, the "
        "hydraulic motor's displacement and control. The objective and the limits are summary keys of the base "
        "case. NLopt (COBYLA by default) runs from several deterministic starts in parallel; the tables go into "
        "DIR (.csv and .md). Under mpirun (when built with MPI) the starts of every problem are spread over the "
        "processes and the first writes the tables: the same tables as one process. The study file's sections "
        "are described in studies/study.h and studies/cmd_optimise.c.",
        {{CD_CLI_WORDS, "speed coupling hybrid"}, {CD_CLI_FILE, "*.ini"}},
        optimise_options,
        {{0, "every problem has an optimum"},
         {1, "an output cannot be written"},
         {2, "bad input or usage"},
         {3, "finished, but some problems have no feasible point (their status names the broken limits)"},
         {-1, NULL}},
        {"optimise speed studies/speed_schedule.ini --out speed --threads 2"},
    },
    {
        "uncertainty", {NULL, NULL}, cd_cmd_uncertainty,
        "the study's figures under uncertain inputs, and their Sobol' indices",
        {"uncertainty STUDY.ini --out DIR [--threads N] [--case CASE.ini]"},
        "Gives each uncertain input of the study a distribution ([uncertain NAME]: normal, lognormal, uniform or "
        "triangular on any numeric key) and runs the base case over a deterministic design of them ([sampling]: "
        "Sobol' points or a Latin hypercube of N samples). DIR/samples.csv and .md get one row per run (its "
        "inputs, its status, the study's figures), DIR/uncertainty.csv and .md one row per figure: mean, std, p5, "
        "p50, p95, min, max and ci95 of the mean, over the runs that ran ok. With sensitivity = on the runs are "
        "the Saltelli design, N (k + 2) runs for k inputs, and every figure also gets its first-order and total "
        "Sobol' index to each input with bootstrap 95 % intervals; they are refused, saying why, when a run of "
        "the design failed. The runs go in parallel (and over MPI processes under mpirun); the tables do not "
        "depend on the thread count. Every key is in docs/studies.md.",
        {{CD_CLI_FILE, "*.ini"}},
        uncertainty_options,
        {{0, "every run ran ok"},
         {1, "the output folder or a table cannot be written (the folder is checked before any run)"},
         {2, "bad input or usage: the study or its base case refused, before anything runs"},
         {3, "finished, but some runs failed or warned: the samples' status column says which and why, the "
             "statistics say how many runs they are over, and Sobol' indices are refused"},
         {-1, NULL}},
        {"uncertainty studies/examples/uncertainty_rock.ini --out results/uq"},
    },
    {
        "modes", {NULL, NULL}, cd_cmd_modes,
        "the drivetrain's torsional modes and the Campbell diagram",
        {"modes CASE.ini --out DIR [--set SECTION.KEY=VALUE]... [--drivetrain-only] [--campbell F0,F1,N | "
         "--campbell-speed W0,W1,N]",
         "modes CASE.ini --out DIR --at-time T [--set SECTION.KEY=VALUE]... [--frf F0,F1,N]",
         "modes CASE.ini --out DIR --steady LOAD_Nm [--set SECTION.KEY=VALUE]... [--frf F0,F1,N]"},
        "Loads the case as simulate does and writes its drivetrain's torsional modes: by default (--drivetrain-only) "
        "the undamped natural frequencies and mode shapes from its inertias and stiffnesses (LAPACK dsygv; the "
        "rigid-body mode at 0 Hz named as such); with --at-time T the oscillatory modes of the whole machine "
        "linearised at the state its run reaches at T (LAPACK dgeev on its linearisation, the head load included), with their damping "
        "ratios; with --steady LOAD_Nm the same at the steady state under a constant head torque. With either, "
        "--frf adds the frequency response from the head torque to each element torque, mesh force and motor "
        "torque (gain and phase). DIR/modes.csv, .md and .json hold one row a mode: its frequency, its damping ratio, the share of "
        "its kinetic energy in each inertia (which DOF moves) and of its strain energy in each element (which "
        "shaft or mesh is strained). A line a mode on standard output names the inertia and the element with the "
        "largest share.",
        {{CD_CLI_FILE, "*.ini"}},
        modes_options,
        {{0, "the modes are written"},
         {1, "the run to T failed, LAPACK failed, or an output cannot be written"},
         {2, "bad input or usage: the case refused, no --out, a bad --at-time, --steady, --frf or --campbell, "
             "the run ends before T, or it has not settled under --steady"},
         {-1, NULL}},
        {"modes data/r130/cutting.ini --out modes",
         "modes data/r130/cutting.ini --out campbell --campbell 10,60,51",
         "modes data/r130/cutting.ini --out frf --steady 2e4 --frf 1,1e3,200",
         "modes data/hybrid/steady.ini --out b --campbell-speed 1,8,71"},
    },
    {
        "export-fmu", {NULL, NULL}, cd_cmd_export_fmu,
        "packs a case as an FMI 2.0 co-simulation FMU (Simulink, OpenModelica)",
        {"export-fmu CASE.ini --out NAME.fmu [--set SECTION.KEY=VALUE]... [--inputs NAME,...] "
         "[--outputs NAME,...]"},
        "Loads the case as simulate does and writes NAME.fmu, an FMI 2.0 co-simulation FMU: modelDescription.xml "
        "(every resolved parameter, fixed until initialization ends; the inputs; the outputs with their units), "
        "the slave library as binaries/linux64/NAME.so, and the case's resolved parameter set with the files its "
        "models read under resources/. The slave integrates with the case's own solver settings and output grid, "
        "handles the case's events inside each communication step and holds the inputs over it; its steps may "
        "vary. Each output signal also comes as its mean, min and max over the case's output samples of the last "
        "step, so a caller's step does not decide the peaks it sees. The libraries it links (SUNDIALS, LAPACK) are "
        "the system's: the FMU runs where cutdrive runs.",
        {{CD_CLI_FILE, "*.ini"}},
        export_fmu_options,
        {{0, "the FMU is written"},
         {1, "the FMU or its parts cannot be written, or the slave library is not where the build or the install "
             "put it"},
         {2, "bad input or usage: the case refused, no --out, an unknown input or output name"},
         {-1, NULL}},
        {"export-fmu data/r130/cutting.ini --out r130_cutting.fmu",
         "export-fmu data/hybrid/shock.ini --out b.fmu --inputs head.torque_Nm"},
    },
    {
        "init", {NULL, NULL}, cd_cmd_init,
        "writes a complete, commented starting point for a new machine",
        {"init machine-a|machine-b DIR [--force]"},
        "Writes every file a case of that machine needs into DIR: machine-a, an inverter-fed induction-motor "
        "drive (the R-130 of [A]: machine.ini, drivetrain.ini, motor.ini, motor_catalogue.ini, lacing.csv, "
        "startup.ini, cutting.ini and the report's other cases); machine-b, the electro-hydraulic hybrid drive of [B] (machine.ini, "
        "drivetrain.ini, lacing.csv, steady.ini, shock.ini). Every key is commented with its unit, its meaning "
        "and its place in MODELS.md; the values are the shipped machine's, the cases run as written. The "
        "papers' published figures (targets files) are not written: a machine of your own has none. Existing "
        "files are kept unless --force.",
        {{CD_CLI_WORDS, "machine-a machine-b"}, {CD_CLI_DIR, NULL}},
        init_options,
        {{0, "the files are written"},
         {1, "a file cannot be written"},
         {2, "bad usage, an unknown machine, a DIR that cannot be made, or DIR already holds the files (without --force)"},
         {-1, NULL}},
        {"init machine-a my_machine"},
    },
    {
        "params", {NULL, NULL}, cd_cmd_params,
        "lists every parameter a case resolved, defaults included",
        {"params CASE.ini [--set SECTION.KEY=VALUE]... [--format text|csv|md]", "params --catalogue [--format text|csv|md]"},
        "Loads the case as simulate does (its includes and the --set overrides) and lists every parameter its "
        "model read, in the order it read them, without running it: value, unit, the model's default, where the "
        "value came from (FILE:LINE, --set or default) and its meaning.",
        {{CD_CLI_FILE, "*.ini"}},
        params_options,
        {{0, "the parameters are listed"}, {2, "bad input or usage"}, {-1, NULL}},
        {"params data/r130/cutting.ini --set inverter.f_ref_Hz=25 --format md"},
    },
    {
        "version", {"--version", NULL}, cd_cmd_version,
        "prints the program's version and build id",
        {"version"},
        "Prints the version and the build id: a hash of the sources the program was built from, so that two "
        "builds with the same id compute the same numbers.",
        {{CD_CLI_NOTHING, NULL}},
        no_options,
        {{0, "printed"}, {2, "bad usage"}, {-1, NULL}},
        {"version"},
    },
    {
        "help", {"--help", "-h"}, cd_cmd_help,
        "shows a command's help, the manual page or the bash completion",
        {"help [COMMAND]", "help --man", "help --bash-completion"},
        "Without a command, lists the commands; with one, prints its help, as COMMAND --help does. --man and "
        "--bash-completion write the manual page and the completion script that the build installs, both "
        "generated from the same table as this help.",
        {{CD_CLI_COMMANDS, NULL}},
        help_options,
        {{0, "printed"}, {2, "an unknown command or option"}, {-1, NULL}},
        {"help simulate", "help --bash-completion > cutdrive.bash && . ./cutdrive.bash"},
    },
};

const cd_cli_command *cd_cli_commands(int *n)
{
    *n = (int)(sizeof commands / sizeof commands[0]);
    return commands;
}

const cd_cli_command *cd_cli_command_find(const char *name)
{
    for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++) {
        const cd_cli_command *c = &commands[i];
        if (strcmp(c->name, name) == 0 || (c->aliases[0] && strcmp(c->aliases[0], name) == 0) ||
            (c->aliases[1] && strcmp(c->aliases[1], name) == 0))
            return c;
    }
    return NULL;
}

/* ---- the table's own check */

static int ascii(const char *s)
{
    for (; s && *s; s++)
        if ((unsigned char)*s > 126 || ((unsigned char)*s < 32))
            return 0;
    return 1;
}

static int find_option(const cd_cli_command *c, const char *name, size_t len)
{
    for (int k = 0; c->options[k].name; k++)
        if (strlen(c->options[k].name) == len && strncmp(c->options[k].name, name, len) == 0)
            return k;
    return -1;
}

/* Every "--word" of the usage lines an option, and every option in a usage line. */
static int check_usage(FILE *err, const cd_cli_command *c)
{
    int bad = 0, used[CD_CLI_MAX_OPTIONS] = {0};
    for (int l = 0; l < CD_CLI_MAX_LINES && c->usage[l]; l++)
        for (const char *s = strstr(c->usage[l], "--"); s; s = strstr(s + 2, "--")) {
            size_t len = 2 + strspn(s + 2, "abcdefghijklmnopqrstuvwxyz0123456789-");
            int k = find_option(c, s, len);
            if (k < 0) {
                fprintf(err, "cutdrive %s: the usage names '%.*s', which is not one of its options\n", c->name, (int)len, s);
                bad = 1;
            } else
                used[k] = 1;
            s += len - 2;
        }
    for (int k = 0; c->options[k].name; k++)
        if (!used[k]) {
            fprintf(err, "cutdrive %s: option %s is in no usage line\n", c->name, c->options[k].name);
            bad = 1;
        }
    return bad;
}

int cd_cli_table_check(FILE *err)
{
    int bad = 0;
    for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++) {
        const cd_cli_command *c = &commands[i];
        int n = 0, text = ascii(c->summary) && ascii(c->description);
        for (int l = 0; l < CD_CLI_MAX_LINES; l++) {
            text = text && ascii(c->usage[l]) && ascii(c->example[l]);
            if (c->example[l] && strlen(c->example[l]) > 68) { /* "  cutdrive " and it: one terminal line */
                fprintf(err, "cutdrive %s: example longer than 68 characters: %s\n", c->name, c->example[l]);
                bad = 1;
            }
        }
        for (int e = 0; c->exits[e].meaning; e++)
            text = text && ascii(c->exits[e].meaning);
        for (; c->options[n].name; n++) {
            const cd_cli_option *o = &c->options[n];
            text = text && ascii(o->help) && ascii(o->arg);
            if (find_option(c, o->name, strlen(o->name)) != n || strcmp(o->name, "--help") == 0) {
                fprintf(err, "cutdrive %s: option %s twice (or --help, which every command has)\n", c->name, o->name);
                bad = 1;
            }
            if (o->needs && find_option(c, o->needs, strlen(o->needs)) < 0) {
                fprintf(err, "cutdrive %s: %s needs %s, which is not one of its options\n", c->name, o->name, o->needs);
                bad = 1;
            }
        }
        if (n >= CD_CLI_MAX_OPTIONS) {
            fprintf(err, "cutdrive %s: more than %d options\n", c->name, CD_CLI_MAX_OPTIONS - 1);
            bad = 1;
        }
        if (!text) { /* the man page is troff, which takes ASCII */
            fprintf(err, "cutdrive %s: its help holds a character that is not printable ASCII\n", c->name);
            bad = 1;
        }
        bad |= check_usage(err, c);
    }
    if (bad)
        fprintf(err, "cutdrive: the command table (studies/cli_commands.c) is inconsistent\n");
    return bad ? -1 : 0;
}

/* cli_options: every command's options, defined once (included by cli.h).
 *
 * X(ID, NAME, ARG, NEEDS, COMPLETE, WORDS, HELP): NAME the option, ARG the name of its value
 * (NULL: a flag), NEEDS an option without which it does nothing (NULL: none), COMPLETE and WORDS
 * what its value completes to (cli.h), HELP what it does. Each list gives the command's option
 * enum (CD_OPT_ID, which its parser switches on) and its rows of the table (cli_commands.c).
 * Every command also takes -h/--help (cli_args.c), which is not listed here.
 */
#ifndef CUTDRIVE_CLI_OPTIONS_H
#define CUTDRIVE_CLI_OPTIONS_H

#define CD_CLI_SIMULATE_OPTIONS(X) \
    X(SIMULATE_SET, "--set", "SECTION.KEY=VALUE", NULL, CD_CLI_NOTHING, NULL, \
      "Overrides one parameter of the case for this run; repeat it for more (at most 256). Quote a section name " \
      "that has a space: --set \"shaft K1c.k_Nm_per_rad=2e4\".") \
    X(SIMULATE_SUMMARY, "--summary", "FILE|-", NULL, CD_CLI_FILE, "*.json", \
      "Writes the run's figures (MODELS.md A5) as JSON, null where a figure does not apply; - is standard output, " \
      "and the table then goes to standard error. A failed run still writes its status and reason.") \
    X(SIMULATE_TRACE, "--trace", "FILE", NULL, CD_CLI_FILE, "*.csv", \
      "Writes the time series of the signals as CSV (header t_s,NAME_UNIT,...), up to the failure when the run " \
      "fails.") \
    X(SIMULATE_TRACE_COLUMNS, "--trace-columns", "NAME,...", "--trace", CD_CLI_SIGNALS, NULL, \
      "Puts only these signals into the trace, in this order: their names (--list-signals) or the trace's own " \
      "header names (head_speed_rad_s); all is every signal.") \
    X(SIMULATE_TRACE_EVERY, "--trace-every", "N", "--trace", CD_CLI_NOTHING, NULL, \
      "Writes every N-th output sample into the trace (default 1).") \
    X(SIMULATE_COMPARE, "--compare", "TARGETS.ini", NULL, CD_CLI_FILE, "*.ini", \
      "Prints the published figures of a targets file beside the simulated ones, with the difference and the " \
      "tolerance.") \
    X(SIMULATE_REPORT, "--report", "DIR/NAME", NULL, CD_CLI_FILE, NULL, \
      "Writes DIR/NAME_summary.csv and .md (with --compare also DIR/NAME_compare.csv and .md), each headed by the " \
      "program version and the resolved parameters.") \
    X(SIMULATE_LIST_SIGNALS, "--list-signals", NULL, NULL, CD_CLI_NOTHING, NULL, \
      "Lists the case's signals, one NAME [UNIT] a line, and exits without running.") \
    X(SIMULATE_REPLICATES, "--replicates", "N", NULL, CD_CLI_NOTHING, NULL, \
      "Runs the case over N seeds of its rock scatter, 1..1000 ([cutting] seed + 0 .. N-1; replaces the case's " \
      "[uncertainty] rule): every figure then has its mean, std, p5, p50, p95, min, max and ci95 (not with --trace or " \
      "--compare).") \
    X(SIMULATE_THREADS, "--threads", "N", NULL, CD_CLI_NOTHING, NULL, \
      "Runs the replicates on N threads, 1..1024 (default: every core); the figures do not depend on it.") \
    X(SIMULATE_QUIET, "--quiet", NULL, NULL, CD_CLI_NOTHING, NULL, "Leaves out the summary table.")

#define CD_CLI_BENCH_OPTIONS(X) \
    X(BENCH_REPEAT, "--repeat", "N", NULL, CD_CLI_NOTHING, NULL, \
      "Takes the best of N runs of each variant (1..1000, default 5; the switching inverter's at most 3).") \
    X(BENCH_BASELINE, "--baseline", "BIN", NULL, CD_CLI_FILE, NULL, \
      "Also times the case with another cutdrive program (an older build) in the same run, and prints its " \
      "cost per run, per simulated second and per step and its figures beside this build's, with their ratios.") \
    X(BENCH_BASELINE_DIR, "--baseline-dir", "DIR", NULL, CD_CLI_DIR, NULL, \
      "Runs the baseline in DIR, its own checkout, so that it reads its own data files (default: here).") \
    X(BENCH_BASELINE_ONLY, "--baseline-only", NULL, NULL, CD_CLI_NOTHING, NULL, \
      "Times only the case's own settings beside the baseline: no reference run, no alternatives (for cases whose " \
      "reference would take long, such as the switching inverter's).") \
    X(BENCH_OUT, "--out", "DIR/NAME", NULL, CD_CLI_FILE, NULL, \
      "With --baseline: writes that comparison as DIR/NAME.csv and .md (the report links them).")

#define CD_CLI_FIT_MOTOR_OPTIONS(X) \
    X(FIT_MOTOR_CSV, "--csv", "TABLE.csv", NULL, CD_CLI_FILE, "*.csv", \
      "Fits every motor of a per-unit table instead of one motor file, in parallel: the columns of " \
      "iec_test_set.csv (FL_Slip, FL_Eff, FL_PF, T_b / T_n, T_LR / T_n, I_LR / I_n; others are ignored).") \
    X(FIT_MOTOR_OUT, "--out", "FILE", NULL, CD_CLI_FILE, NULL, \
      "One motor: writes the INI block machine A reads, only for a circuit that fits. With --csv: writes the " \
      "table of fits, one row per motor in input order (- is standard output).") \
    X(FIT_MOTOR_JSON, "--json", "FILE|-", NULL, CD_CLI_FILE, "*.json", "One motor: writes the fit as JSON.") \
    X(FIT_MOTOR_CURVES, "--curves", "FILE.csv", NULL, CD_CLI_FILE, "*.csv", \
      "One motor: writes the torque-speed and current-speed characteristic of the fitted circuit.") \
    X(FIT_MOTOR_TOL, "--tol", "PCT", NULL, CD_CLI_NOTHING, NULL, \
      "Accepts a fit whose every target is within PCT per cent (0 < PCT < 100; default 1, or [fit] " \
      "tolerance_pct of the motor file).") \
    X(FIT_MOTOR_THREADS, "--threads", "N", NULL, CD_CLI_NOTHING, NULL, "With --csv: fits on N threads (default: every core).") \
    X(FIT_MOTOR_CORE_LOSS_SHARE, "--core-loss-share", "X", NULL, CD_CLI_NOTHING, NULL, \
      "With --csv: fixes the iron losses' share of the rated losses at X (0 <= X < 1) instead of fitting it. One motor: " \
      "[fit] core_loss_share in the motor file.") \
    X(FIT_MOTOR_MAX_SAT_SHARE, "--max-sat-share", "K", NULL, CD_CLI_NOTHING, NULL, \
      "Caps a fitted leakage's saturable share at K (0.1 <= K <= 0.99, default 0.99), so that the leakage keeps at " \
      "least 1 - K of its unsaturated value (one motor: also [fit] max_sat_share). The IEC set's coverage rests on " \
      "it: see the README.") \
    X(FIT_MOTOR_DIAGNOSE, "--diagnose", NULL, NULL, CD_CLI_NOTHING, NULL, \
      "With --csv: refits each motor that does not fit with each target left out in turn, to name the conflicting targets " \
      "(slower).") \
    X(FIT_MOTOR_LINEAR_ONLY, "--linear-only", NULL, NULL, CD_CLI_NOTHING, NULL, \
      "With --csv: the linear circuit only, no saturable leakages (the linear certificates and their min-max).") \
    X(FIT_MOTOR_QUIET, "--quiet", NULL, NULL, CD_CLI_NOTHING, NULL, "One motor: prints no report, only the files asked for.") \
    X(FIT_MOTOR_NO_TIMINGS, "--no-timings", NULL, NULL, CD_CLI_NOTHING, NULL, \
      "Leaves every wall time out of the outputs, so that a rerun writes the same bytes.")

/* sweep's, optimise's and uncertainty's options (study.h's cd_study_args); --fresh and --shard are
 * sweep's only */
#define CD_CLI_STUDY_OPTIONS(X) \
    X(STUDY_OUT, "--out", "DIR", NULL, CD_CLI_DIR, NULL, "The folder for the tables (created if missing).") \
    X(STUDY_THREADS, "--threads", "N", NULL, CD_CLI_NOTHING, NULL, "Runs on N threads, 1..1024 (default: every core).") \
    X(STUDY_CASE, "--case", "CASE.ini", NULL, CD_CLI_FILE, "*.ini", \
      "Runs the study on this base case instead of the study file's (another machine's data).")
/* sweep's and optimise's: an uncertainty study's runs are its samples */
#define CD_CLI_REPLICATE_OPTIONS(X) \
    X(STUDY_REPLICATES, "--replicates", "N", NULL, CD_CLI_NOTHING, NULL, \
      "Runs every point over the same N seeds of the rock scatter, 1..1000 (replaces any [uncertainty] rule); each " \
      "figure becomes its statistics (FIGURE_mean ... FIGURE_ci95).")
#define CD_CLI_SWEEP_ONLY_OPTIONS(X) \
    X(STUDY_FRESH, "--fresh", NULL, NULL, CD_CLI_NOTHING, NULL, \
      "Starts over: ignores the journal of an interrupted sweep in DIR instead of resuming from it.") \
    X(STUDY_SHARD, "--shard", "I/N", NULL, CD_CLI_NOTHING, NULL, \
      "Runs shard I of N (1 <= I <= N): the cases k with k mod N = I - 1, for one task of a job array. DIR gets " \
      "the shard's table and journal; cutdrive merge joins the N shards' folders into the study's table.")

#define CD_CLI_MERGE_OPTIONS(X) \
    X(MERGE_OUT, "--out", "DIR", NULL, CD_CLI_DIR, NULL, \
      "The folder for the study's table (created if missing): sweep.csv, sweep.md and sweep.journal, as an unsharded " \
      "sweep leaves them. It may not be one of the shards' folders.") \
    X(MERGE_REPLICATES, "--replicates", "N", NULL, CD_CLI_NOTHING, NULL, \
      "The --replicates N the shards' sweeps ran with (the merge makes the same plan; another count is other inputs).")

#define CD_CLI_HELP_OPTIONS(X) \
    X(HELP_MAN, "--man", NULL, NULL, CD_CLI_NOTHING, NULL, "Writes the manual page (troff) to standard output.") \
    X(HELP_BASH_COMPLETION, "--bash-completion", NULL, NULL, CD_CLI_NOTHING, NULL, \
      "Writes the bash completion script to standard output (source it, or install it as " \
      "share/bash-completion/completions/cutdrive).")

/* init and params: their entries are here, their handlers come with their own branches */
#define CD_CLI_INIT_OPTIONS(X) \
    X(INIT_FORCE, "--force", NULL, NULL, CD_CLI_NOTHING, NULL, "Overwrites files that DIR already holds.")

#define CD_CLI_PARAMS_OPTIONS(X) \
    X(PARAMS_SET, "--set", "SECTION.KEY=VALUE", NULL, CD_CLI_NOTHING, NULL, \
      "Overrides one parameter, as simulate does; repeat it for more.") \
    X(PARAMS_FORMAT, "--format", "text|csv|md", NULL, CD_CLI_WORDS, "text csv md", \
      "The listing's format (default text).") \
    X(PARAMS_CATALOGUE, "--catalogue", NULL, NULL, CD_CLI_NOTHING, NULL, \
      "Lists every key the models know instead of a case's (docs/parameters.md is its --format md).")

#define CD_CLI_MODES_OPTIONS(X) \
    X(MODES_SET, "--set", "SECTION.KEY=VALUE", NULL, CD_CLI_NOTHING, NULL, \
      "Overrides one parameter, as simulate does; repeat it for more.") \
    X(MODES_OUT, "--out", "DIR", NULL, CD_CLI_DIR, NULL, \
      "The folder for modes.csv, modes.md and modes.json (and campbell.csv, frf.csv and their .md; created if missing).") \
    X(MODES_DRIVETRAIN_ONLY, "--drivetrain-only", NULL, NULL, CD_CLI_NOTHING, NULL, \
      "The undamped modes of the drivetrain alone, from its inertias and (mean) stiffnesses (the default).") \
    X(MODES_AT_TIME, "--at-time", "T", NULL, CD_CLI_NOTHING, NULL, \
      "Runs the case to T seconds and takes the modes of the whole machine linearised there (motor, control, " \
      "hydraulics and dampers included): each complex pair's frequency and damping ratio.") \
    X(MODES_STEADY, "--steady", "LOAD_Nm", NULL, CD_CLI_NOTHING, NULL, \
      "Linearises the machine at its steady state under a constant total head torque of LOAD_Nm instead: the " \
      "picks off, the load on from the case's start of cutting (or throughout, for a [load profile]), the " \
      "run to the case's end, refused if it has not settled there.") \
    X(MODES_FRF, "--frf", "F0,F1,N", NULL, CD_CLI_NOTHING, NULL, \
      "With --at-time or --steady, also the frequency response from the head torque to every element torque, " \
      "mesh force and motor torque on N log-spaced frequencies F0..F1 Hz: DIR/frf.csv and .md.") \
    X(MODES_CAMPBELL, "--campbell", "F0,F1,N", NULL, CD_CLI_NOTHING, NULL, \
      "Also the Campbell diagram over N reference frequencies F0..F1 Hz ([inverter] f_ref_Hz): every crossing of " \
      "a drivetrain mode with an excitation order (supply, motor and head rotation, pick passing, gear meshes, " \
      "twice the rated slip frequency).") \
    X(MODES_CAMPBELL_SPEED, "--campbell-speed", "W0,W1,N", NULL, CD_CLI_NOTHING, NULL, \
      "The Campbell diagram over N head speeds W0..W1 rad/s instead: for any machine, machine B's too (the supply " \
      "line then reads the motor's synchronous frequency at that speed, as an inverter would set it).")

#define CD_CLI_EXPORT_FMU_OPTIONS(X) \
    X(FMU_OUT, "--out", "NAME.fmu", NULL, CD_CLI_FILE, "*.fmu", \
      "The FMU to write (a zip archive; NAME, made a C identifier, is its modelIdentifier).") \
    X(FMU_SET, "--set", "SECTION.KEY=VALUE", NULL, CD_CLI_NOTHING, NULL, \
      "Overrides one parameter, as simulate does, before the case is packed; repeat it for more.") \
    X(FMU_INPUTS, "--inputs", "NAME,...", NULL, CD_CLI_NOTHING, NULL, \
      "The inputs the FMU exposes (default: all the case has: inverter.f_ref_Hz or the HM's command, " \
      "head.torque_Nm, rock.rc_MPa, cutting.slew_speed_m_s; \"\" for none); an input left out stays a parameter.") \
    X(FMU_OUTPUTS, "--outputs", "NAME,...", NULL, CD_CLI_NOTHING, NULL, \
      "The outputs it exposes (default: all): signal names (each with its .step_mean, .step_min and .step_max), " \
      "rms_current, and the energies (energy_electrical_J ...).")

#define CD_CLI_ENUM(id, name, arg, needs, complete, words, help) CD_OPT_##id,

typedef enum cd_simulate_option { CD_CLI_SIMULATE_OPTIONS(CD_CLI_ENUM) } cd_simulate_option;
typedef enum cd_bench_option { CD_CLI_BENCH_OPTIONS(CD_CLI_ENUM) } cd_bench_option;
typedef enum cd_fit_motor_option { CD_CLI_FIT_MOTOR_OPTIONS(CD_CLI_ENUM) } cd_fit_motor_option;
typedef enum cd_study_option {
    CD_CLI_STUDY_OPTIONS(CD_CLI_ENUM) CD_CLI_REPLICATE_OPTIONS(CD_CLI_ENUM) CD_CLI_SWEEP_ONLY_OPTIONS(CD_CLI_ENUM)
} cd_study_option;
typedef enum cd_merge_option { CD_CLI_MERGE_OPTIONS(CD_CLI_ENUM) } cd_merge_option;
typedef enum cd_help_option { CD_CLI_HELP_OPTIONS(CD_CLI_ENUM) } cd_help_option;
typedef enum cd_init_option { CD_CLI_INIT_OPTIONS(CD_CLI_ENUM) } cd_init_option;
typedef enum cd_modes_option { CD_CLI_MODES_OPTIONS(CD_CLI_ENUM) } cd_modes_option;
typedef enum cd_params_option { CD_CLI_PARAMS_OPTIONS(CD_CLI_ENUM) } cd_params_option;
typedef enum cd_export_fmu_option { CD_CLI_EXPORT_FMU_OPTIONS(CD_CLI_ENUM) } cd_export_fmu_option;

#endif

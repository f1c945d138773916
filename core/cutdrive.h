/* cutdrive.h: the public contract of the cutdrive core library (libcutdrive).
 *
 * A case is a parameter set (INI files + overrides) built into a model: load it, read its state
 * layout, evaluate its right-hand side, or run it and read the summary. Everything else in
 * core/ is internal. Each case owns all its memory and solver objects: different cases may be
 * run from different threads at the same time; one case is not thread-safe.
 *
 * Return rule: functions returning cd_status give CD_OK (0) or a negative status with a message
 * in err (file, line and key for input errors). Nothing here prints.
 */
#ifndef CUTDRIVE_H
#define CUTDRIVE_H

#include <stddef.h>
#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The library's surface: only what this header declares is exported from libcutdrive.so (the
 * core is compiled with hidden visibility; CMakeLists.txt). */
#if defined(__GNUC__)
#define CD_API __attribute__((visibility("default")))
#else
#define CD_API
#endif

typedef enum cd_status {
    CD_OK = 0,
    CD_ERR_INPUT = -1,   /* bad parameter file, key, value or data file */
    CD_ERR_SOLVER = -2,  /* the integrator failed (convergence, error test, non-finite RHS) */
    CD_ERR_BUDGET = -3,  /* the case's step or wall-time budget ran out */
    CD_ERR_MEMORY = -4,
    CD_ERR_IO = -5,      /* an output file could not be written */
    CD_ERR_TRIPPED = -6  /* the drive stalled and its inverter tripped (machine A, MODELS.md A3) */
} cd_status;

CD_API const char *cd_status_str(cd_status s); /* static string */
CD_API const char *cd_version(void);
/* Hash of the sources this library was built from (16 hex digits): builds that may compute
 * different numbers have different ids. Static string. */
CD_API const char *cd_build_id(void);

typedef struct cd_case cd_case;

/* Loads the case file at path and applies overrides ("section.key=value", copied).
 * Returns a new case (caller owns it: cd_case_destroy) or NULL with a message in err. */
CD_API cd_case *cd_case_load(const char *path, int n_overrides, const char *const *overrides, char *err,
                      size_t errlen);
CD_API void cd_case_destroy(cd_case *c); /* NULL is a no-op */

/* State layout: names and units are borrowed strings valid while the case lives. */
CD_API int cd_case_n_states(const cd_case *c);
CD_API const char *cd_case_state_name(const cd_case *c, int i);
CD_API const char *cd_case_state_unit(const cd_case *c, int i);
CD_API void cd_case_initial_state(const cd_case *c, double *y);
/* Index of the state called name (cd_case_state_name), or -1. */
CD_API int cd_case_find_state(const cd_case *c, const char *name);
/* dy/dt at (t, y) for the model exactly as cd_case_run integrates it; 0 ok, < 0 non-finite.
 * Cutting is active only after cd_case_start_cutting (cd_case_run calls it at [cutting] start_s). */
CD_API int cd_case_rhs(cd_case *c, double t, const double *y, double *ydot);
CD_API void cd_case_start_cutting(cd_case *c, const double *y);

/* Output signals (motor torque, speeds, phase quantities, powers, element torques...). */
CD_API int cd_case_n_signals(const cd_case *c);
CD_API const char *cd_case_signal_name(const cd_case *c, int i);
CD_API const char *cd_case_signal_unit(const cd_case *c, int i);
/* Index of the signal called name, or named by its trace header (NAME_UNIT: head_speed_rad_s);
 * -1 when no signal is. */
CD_API int cd_case_find_signal(const cd_case *c, const char *name);
CD_API void cd_case_signals(cd_case *c, double t, const double *y, double *sig);

/* Windowed statistics of a signal, evaluated during a run. */
typedef enum { CD_STAT_MEAN, CD_STAT_MAX, CD_STAT_MIN, CD_STAT_AMPLITUDE, CD_STAT_ABSMAX } cd_stat;
typedef struct cd_probe {
    int signal;     /* index from cd_case_find_signal; -1 for the RMS current */
    cd_stat stat;
    double t0, t1;  /* s */
    double value;   /* result (NaN when the window holds no sample) */
} cd_probe;

typedef struct cd_run_options {
    const char *trace_path;    /* CSV time series, or NULL */
    const char *trace_columns; /* comma-separated signal names, NULL for all */
    int trace_every;           /* write every n-th sample (>= 1) */
    cd_probe *probes;          /* borrowed, filled in by the run */
    int n_probes;
} cd_run_options;

/* What a run reports (MODELS.md A5). NaN marks "not applicable" (JSON null). Means, peaks
 * and amplitudes (max - min) are taken over the metrics window: the cutting interval when the
 * run cuts, else the whole run; start-up figures over the time before cutting starts. */
#define CD_SUMMARY_MAX_EXTRA 34
/* of which a machine's own figures take at most this many; the others are the run's (the
 * figures of a run that ends on revolutions or volume: cut_revolutions, cut_volume_m3) */
#define CD_SUMMARY_MACHINE_EXTRA 32

/* The summary's figures, defined once: X(key, label, unit, scale, format, shown). The struct's
 * fields, the JSON's keys, cd_summary_get and the text table (studies/summary_table.c: `shown`
 * ones, value x scale in unit with format) are all generated from this list. Means, peaks and
 * amplitudes are over the metrics window; the energies over the whole run (exact integrals:
 * electrical at the motor terminals, inverter at its output, DC link of a switching inverter
 * only); NaN where a figure does not apply. */
#define CD_SUMMARY_FIGURES(X) \
    X(t_end_s, "end of the run", "s", 1, "%10.3f", 0) \
    X(metrics_from_s, "start of the metrics window", "s", 1, "%10.3f", 0) \
    X(mean_motor_torque_Nm, "mean motor shaft torque", "N m", 1, "%10.1f", 1) \
    X(peak_motor_torque_Nm, "peak motor shaft torque", "N m", 1, "%10.1f", 1) \
    X(min_motor_torque_Nm, "min motor shaft torque", "N m", 1, "%10.1f", 1) \
    X(amplitude_motor_torque_Nm, "torque amplitude (max - min)", "N m", 1, "%10.1f", 1) \
    X(mean_rotor_speed_rad_s, "mean rotor speed", "rad/s", 1, "%10.2f", 1) \
    X(amplitude_rotor_speed_rad_s, "rotor speed amplitude", "rad/s", 1, "%10.2f", 1) \
    X(mean_head_speed_rad_s, "mean head speed", "rad/s", 1, "%10.3f", 1) \
    X(mean_rms_current_A, "mean RMS phase current", "A", 1, "%10.1f", 1) \
    X(peak_rms_current_A, "peak RMS phase current", "A", 1, "%10.1f", 1) \
    X(peak_phase_current_A, "peak phase current", "A", 1, "%10.1f", 1) \
    X(mean_electrical_power_W, "mean electrical power", "kW", 1e-3, "%10.2f", 1) \
    X(peak_electrical_power_W, "peak electrical power", "kW", 1e-3, "%10.1f", 1) \
    X(mean_mechanical_power_W, "mean mechanical power", "kW", 1e-3, "%10.2f", 1) \
    X(peak_mechanical_power_W, "peak mechanical power", "kW", 1e-3, "%10.1f", 1) \
    X(mean_head_load_torque_Nm, "mean head load torque", "N m", 1, "%10.1f", 0) \
    X(mean_inverter_frequency_Hz, "mean inverter frequency", "Hz", 1, "%10.2f", 1) \
    X(efficiency, "motor efficiency", "%", 100, "%10.2f", 1) \
    X(specific_energy_kWh_m3, "specific energy of cutting", "kWh/m3", 1, "%10.2f", 1) \
    X(output_m3_h, "output", "m3/h", 1, "%10.2f", 1) \
    X(startup_time_s, "start-up time (set speed reached)", "s", 1, "%10.3f", 1) \
    X(startup_peak_motor_torque_Nm, "start-up peak motor torque", "N m", 1, "%10.1f", 1) \
    X(startup_peak_phase_current_A, "start-up peak phase current", "A", 1, "%10.1f", 1) \
    X(mean_dc_link_power_W, "mean DC-link power", "kW", 1e-3, "%10.2f", 0) \
    X(mean_inverter_power_W, "mean inverter output power", "kW", 1e-3, "%10.2f", 0) \
    X(mean_copper_losses_W, "mean motor copper losses", "kW", 1e-3, "%10.3f", 0) \
    X(mean_core_losses_W, "mean motor iron losses", "kW", 1e-3, "%10.3f", 0) \
    X(mean_friction_losses_W, "mean motor friction and windage", "kW", 1e-3, "%10.3f", 0) \
    X(energy_electrical_J, "electrical energy (motor terminals)", "J", 1, "%10.5g", 0) \
    X(energy_inverter_J, "inverter output energy", "J", 1, "%10.5g", 0) \
    X(energy_copper_J, "copper losses", "J", 1, "%10.5g", 0) \
    X(energy_airgap_J, "air-gap work", "J", 1, "%10.5g", 0) \
    X(energy_heads_J, "work on the heads", "J", 1, "%10.5g", 0) \
    X(energy_damping_J, "drivetrain damping losses", "J", 1, "%10.5g", 0) \
    X(delta_kinetic_J, "change of kinetic energy", "J", 1, "%10.5g", 0) \
    X(delta_spring_J, "change of spring energy", "J", 1, "%10.5g", 0) \
    X(delta_magnetic_J, "change of magnetic energy", "J", 1, "%10.5g", 0) \
    X(energy_dc_link_J, "DC-link energy", "J", 1, "%10.5g", 0) \
    X(energy_core_J, "iron losses", "J", 1, "%10.5g", 0) \
    X(energy_friction_J, "friction and windage losses", "J", 1, "%10.5g", 0) \
    X(energy_filter_J, "output filter losses", "J", 1, "%10.5g", 0) \
    X(delta_filter_J, "change of filter energy", "J", 1, "%10.5g", 0)

#define CD_SUMMARY_FIELD_(key, label, unit, scale, fmt, shown) double key;
#define CD_SUMMARY_COUNT_(key, label, unit, scale, fmt, shown) +1
#define CD_SUMMARY_N_FIGURES (0 CD_SUMMARY_FIGURES(CD_SUMMARY_COUNT_))

typedef struct cd_summary {
    CD_SUMMARY_FIGURES(CD_SUMMARY_FIELD_)
    /* per-signal statistics over the metrics window; arrays of cd_case_n_signals() owned by
     * the case, valid until its next run */
    const double *signal_mean, *signal_min, *signal_max;
    /* machine-specific figures (machine B: mean_em_torque_Nm, peak_mesh_force_<mesh>_N, ...),
     * read with cd_summary_get like the fixed ones */
    int n_extra;
    struct { char key[64]; double value; } extra[CD_SUMMARY_MAX_EXTRA];
    /* solver */
    long steps, rhs_evals, lin_setups, jac_evals, nonlin_iters, err_test_fails, nonlin_fails, samples;
    double wall_s, solver_wall_s;
    int status; /* cd_status of the run */
    char message[512]; /* why it failed, when it did */
    /* a run that finished but whose figures fail a check (the energy balance of the drivetrain
     * off by more than [checks] energy_balance_tol, or a cutting head stalled: its mean speed
     * below [checks] stall_head_speed_rad_s, 0.2): which check and by how much; "" when none.
     * Tables show such a run as "warning", never "ok". */
    char warning[256];
} cd_summary;

/* Runs the case from rest to its end: [run] duration_s, or (equal work) [cutting] revolutions
 * of the heads or [cutting] volume_m3 of rock since the cut started; those two end between
 * grid samples, exactly (a root of the solver, a computed time), and add the figures
 * cut_revolutions and cut_volume_m3 (t_end_s says how long the run was). On failure the
 * summary still holds what was measured up to the failure and the trace file has every sample
 * up to it. */
CD_API cd_status cd_case_run(cd_case *c, const cd_run_options *opt, cd_summary *out, char *err, size_t errlen);

/* ---- Stepping: one run advanced piece by piece (co-simulation: the FMU of `cutdrive export-fmu`) ----
 *
 * cd_case_run is cd_case_begin, cd_case_advance to the end and cd_case_finish: a run advanced in
 * pieces takes the same output samples, metrics and trace as one run whole, and where no input
 * changes it integrates exactly as cd_case_run does (a communication point between two output
 * samples is a time the state is read at, not a stop of the integrator). One run per case at a
 * time; cd_case_begin drops a run left unfinished. */
CD_API cd_status cd_case_begin(cd_case *c, const cd_run_options *opt, char *err, size_t errlen);
/* Advances the run to t (or to its end when that comes first; INFINITY: to the end), taking
 * every output sample up to t and handling every event on the way (ramp ends, the start of
 * cutting, load jumps, switching edges). CD_OK, or the status of the failure that ended the run
 * (a trip, the solver, a budget), its reason in err. */
CD_API cd_status cd_case_advance(cd_case *c, double t, char *err, size_t errlen);
CD_API double cd_case_time(const cd_case *c);     /* s, where the run has got to */
CD_API double cd_case_end_time(const cd_case *c); /* s, the planned end ([run] duration_s, or the cap) */
/* 1 when the run is over: it reached its end or failed. */
CD_API int cd_case_ended(const cd_case *c);
/* The signals at the run's current time into sig (cd_case_n_signals entries). */
CD_API void cd_case_current_signals(cd_case *c, double *sig);
/* The RMS phase current over the electrical period ending at the latest output sample, A (the
 * summary's RMS current; NaN before the first sample, or for a machine without phase currents). */
CD_API double cd_case_rms_current(const cd_case *c);
/* Over the output samples the latest cd_case_advance took: each signal's mean, min and max
 * (cd_case_n_signals + 1 entries each: the RMS current last). Their count (0: none, the arrays
 * untouched; also after cd_case_run, whose summary has the run's statistics). */
CD_API long cd_case_step_statistics(const cd_case *c, double *mean, double *min, double *max);
/* The summary of the run so far (its figures over the samples taken; the energies at the
 * latest sample), without ending it. */
CD_API void cd_case_summary_so_far(cd_case *c, cd_summary *out);
/* Ends the run and gives its summary, as cd_case_run does (its checks included, when it reached its
 * end). The trace of a run stopped before its end says so in its last line. */
CD_API cd_status cd_case_finish(cd_case *c, cd_summary *out, char *err, size_t errlen);

/* Inputs a co-simulation may set during a run (after cd_case_begin): machine A the set frequency
 * inverter.f_ref_Hz, machine B the HM's command `displacement control.torque_threshold`; both a
 * torque added on the heads, head.torque_Nm, and with a pick load the rock strength rock.rc_MPa
 * and the slewing speed cutting.slew_speed_m_s. An input named by a parameter's --set key starts
 * at that parameter's value (every run starts there: cd_case_begin restores it); a new value holds
 * until the next, the integrator restarting where it jumps. Strings borrowed from the case. */
CD_API int cd_case_n_inputs(const cd_case *c);
CD_API const char *cd_case_input_name(const cd_case *c, int i);
CD_API const char *cd_case_input_unit(const cd_case *c, int i);
CD_API const char *cd_case_input_description(const cd_case *c, int i);
CD_API int cd_case_input_range(const cd_case *c, int i, double *min, double *max); /* 0, -1 no such input */
CD_API int cd_case_find_input(const cd_case *c, const char *name);                 /* -1: none */
CD_API double cd_case_input_value(const cd_case *c, int i); /* its value now */
CD_API double cd_case_input_start(const cd_case *c, int i); /* the case's */
/* CD_OK, or CD_ERR_INPUT naming the input and its range (a value outside it, no run under way). */
CD_API cd_status cd_case_set_input(cd_case *c, int i, double value, char *err, size_t errlen);

/* Writes the case into the folder dir (which must exist) so that it loads there on its own as
 * the same case: dir/case.ini (CD_BUNDLE_CASE) holds its resolved parameter set, every entry
 * with where it came from (the --set overrides included), and the files its models read (a
 * lacing, a load table) are copied beside it. 0, or -1 with the reason in err. */
#define CD_BUNDLE_CASE "case.ini"
CD_API int cd_case_write_bundle(const cd_case *c, const char *dir, char *err, size_t errlen);

/* Writes the summary as one JSON object (keys as the struct fields, plus the solver settings
 * and per-signal statistics). */
CD_API int cd_summary_write_json(const cd_case *c, const cd_summary *s, FILE *f);
/* Writes s as a JSON string literal (quotes and escapes included). */
CD_API void cd_json_write_string(FILE *f, const char *s);
/* A summary figure by its JSON key (e.g. "mean_motor_torque_Nm"): 0, or -1 for an unknown key. */
CD_API int cd_summary_get(const cd_summary *s, const char *key, double *value);
/* 1 when a run of case c reports key (the fixed keys, and the machine's own figures). */
CD_API int cd_case_has_summary_key(const cd_case *c, const char *key);
/* A number of the case's own data by its --set key ("motor rating.rated_current_A"), as its
 * files or --set give it: 0 and *value; 1 when the case does not give that key; -1 when its
 * value is not a number. For studies that take a limit or a figure from the machine. */
CD_API int cd_case_param_value(const cd_case *c, const char *key, double *value);
/* What loading the case noted without refusing it: one line per key given by its former name
 * (renamed for the naming rule; read for this release), "" when none. Borrowed. */
CD_API const char *cd_case_notes(const cd_case *c);
/* The resolved parameter set with provenance, as INI text; snprintf semantics. */
CD_API size_t cd_case_dump_params(const cd_case *c, char *buf, size_t buflen);
/* The parameters the case resolved: every key its model read while it was built, in the order
 * it first read them, from a file, from --set, or missing and given the model's default (what
 * `cutdrive params` lists). Strings borrowed from the case. */
typedef struct cd_param_use {
    const char *section, *key;
    const char *value;         /* as written; a missing key: its default, NULL when it has none */
    const char *default_value; /* the model's default; NULL when it has none (the key is required,
                                  or the model derives the value from other keys) */
    const char *where;         /* "FILE:LINE", "--set", or "default" for a key no file gives */
    int required;              /* the case is refused without it */
} cd_param_use;
/* The number of parameters the case resolved, or -1 when memory ran out while it recorded them. */
CD_API int cd_case_n_params(const cd_case *c);
/* Parameter i (0 <= i < cd_case_n_params) into *out: 0, or -1 when i is out of range. */
CD_API int cd_case_param(const cd_case *c, int i, cd_param_use *out);
/* A 64-bit hash of everything the case was built from: the program version and build id, the resolved
 * parameter set and the bytes of every file it read (case, includes, lacing and load tables).
 * A result journalled under one hash is stale under another. */
CD_API unsigned long long cd_case_inputs_hash(const cd_case *c);
/* Inverter, filter and control in one line ("svpwm 2500 Hz on 710 V DC, first_order filter, ..."). */
CD_API void cd_case_drive_description(const cd_case *c, char *buf, size_t buflen);
/* Solver settings in one line ("bdf order 5, rtol 1e-05, dense, analytic Jacobian"). */
CD_API void cd_case_solver_description(const cd_case *c, char *buf, size_t buflen);

/* ---- Replicates: one design point over many rocks (MODELS.md A4's strength scatter) ----
 *
 * Replicate i of a case is the case run with its rock-strength seed ([cutting] seed) at
 * base + i, base the case's own seed: every design point of a study meets the same N rocks
 * (common random numbers), and replicate 0 is the case itself. The rule is a fixed count or
 * sequential: a first round of min_replicates, then rounds of batch, until the 95 % confidence
 * interval of the figure `until` is at most relative_ci95 of its mean, or max_replicates ran.
 * The rounds have fixed sizes, so the count a point takes does not depend on threads.
 * Each figure of the summary (CD_SUMMARY_FIGURES and the machine's own) then has the
 * statistics of CD_STATISTICS, keyed <figure>_<statistic> (specific_energy_kWh_m3_p95):
 *   mean   the sample mean
 *   std    the sample standard deviation (n - 1 in the denominator)
 *   p5, p50, p95  percentiles by linear interpolation between order statistics (Hyndman and
 *          Fan's type 7, R's and NumPy's default): x(h) with h = (n - 1) p on the sorted sample
 *   min, max
 *   ci95   the half-width of the 95 % confidence interval of the mean, t(0.975, n - 1) std / sqrt(n)
 *          (Student's t)
 * A figure that is not finite in some replicate (it does not apply there) has no statistics
 * (NaN, JSON null). A point with a failed replicate is failed, with that replicate's reason: it
 * is never averaged over the runs that survived. */
#define CD_MAX_REPLICATES 1000

#define CD_STATISTICS(X) X(mean) X(std) X(p5) X(p50) X(p95) X(min) X(max) X(ci95)
#define CD_STATS_FIELD_(name) double name;
typedef struct cd_stats {
    CD_STATISTICS(CD_STATS_FIELD_)
} cd_stats;

/* The statistics of x[0..n-1] (1 <= n <= CD_MAX_REPLICATES; with n = 1 std and ci95 are NaN).
 * 0, or -1 when n is out of range or a value is not finite (every field NaN). */
CD_API int cd_stats_compute(const double *x, int n, cd_stats *out);
/* t(0.975, dof), the quantile of Student's t with dof >= 1 degrees of freedom (to rounding). */
CD_API double cd_student_t975(int dof);

typedef struct cd_replicate_rule {
    int replicates;        /* a fixed count, 1..CD_MAX_REPLICATES (1: one run, no statistics) */
    char until[64];        /* sequential: the summary key whose interval decides; "" for a fixed count */
    double relative_ci95;  /* stop when its ci95 <= relative_ci95 x |mean| */
    int min_replicates;    /* the first round, >= 2 */
    int max_replicates;    /* the cap */
    int batch;             /* the replicates of each further round */
} cd_replicate_rule;

/* The rule of the case's [uncertainty] section (replicates = 1 without one). */
CD_API void cd_case_replicate_rule(const cd_case *c, cd_replicate_rule *rule);
/* Makes rule a fixed count of n (its other fields cleared). */
CD_API void cd_replicate_rule_fixed(cd_replicate_rule *rule, int n);
/* The most runs the rule may take (1: a single run, today's outputs). */
CD_API int cd_replicate_rule_max(const cd_replicate_rule *rule);
/* The rule in words ("20 replicates", "until the ci95 of K <= 2 % of its mean, 5..64 in rounds of 5"). */
CD_API void cd_replicate_rule_describe(const cd_replicate_rule *rule, char *buf, size_t buflen);
/* The override that makes a case its replicate i ("cutting.seed=<base + i>", written to buf):
 * 0, or -1 with the reason in buf when the case has no rock-strength scatter to replicate (no
 * pick load, or none that cuts within the run). *seed0 (may be NULL): the base. */
CD_API int cd_case_replicate_override(const cd_case *c, int i, char *buf, size_t buflen, unsigned long long *seed0);

#define CD_REPLICATES_MAX_FIGURES (CD_SUMMARY_N_FIGURES + CD_SUMMARY_MAX_EXTRA)

/* The statistics of a point's replicates. */
typedef struct cd_replicates {
    int n;                         /* the replicates run */
    unsigned long long seed0;      /* replicate i ran with seed seed0 + i */
    int status;                    /* CD_OK, or the cd_status of the first replicate that failed */
    char message[640];             /* its reason: "replicate I (seed S): ..." */
    char warning[320];             /* the first replicate's check that fired, likewise ("" none) */
    int sequential;                /* the rule was sequential ... */
    int ci95_reached;              /* ... and stopped on its interval (0: capped at max_replicates) */
    int n_figures;
    struct {
        char key[64];
        cd_stats stats;
    } figure[CD_REPLICATES_MAX_FIGURES];
    long steps;                    /* the solver's steps of all replicates */
    double wall_s;                 /* their run times added */
} cd_replicates;

/* The statistics of runs[0..n-1], replicate i having run with seed seed0 + i (the figures are
 * those of runs[0]: the same case whatever its seed). A failed replicate makes every
 * statistic NaN. */
CD_API void cd_replicates_compute(const cd_summary *runs, int n, unsigned long long seed0, cd_replicates *out);
/* A figure of the point by key: "<figure>_<statistic>", "replicates" (the count), "ci95_reached"
 * (1/0; NaN unless sequential), or a plain figure key (its mean: what an objective of a
 * replicated optimisation means by it). 0, or -1 for an unknown key. */
CD_API int cd_replicates_get(const cd_replicates *r, const char *key, double *value);
/* How many replicates the rule runs next after the n_done of runs (0: stop; *ci95_reached set
 * when a sequential rule stopped on its interval). The first call has n_done = 0. */
CD_API int cd_replicates_next_round(const cd_replicate_rule *rule, const cd_summary *runs, int n_done, int *ci95_reached);
/* 1 when key names a figure of replicates of case c: "<figure>_<statistic>" or a plain figure
 * of the case (cd_case_has_summary_key), "replicates", "ci95_reached". */
CD_API int cd_case_has_replicate_key(const cd_case *c, const char *key);
/* The columns a table shows for key over replicates: a plain figure of case c expands into its
 * statistics (key_mean ... key_ci95), anything else is itself. Writes up to max keys into out;
 * returns their count (more than max: nothing written past max). */
CD_API int cd_replicate_columns(const cd_case *c, const char *key, char (*out)[64], int max);
/* Writes the point as one JSON object: the rule, the count, the first seed, the status, and
 * every figure's statistics as <figure>_<statistic>. */
CD_API int cd_replicates_write_json(const cd_case *c, const cd_replicate_rule *rule, const cd_replicates *r, FILE *f);

/* ---- For bindings (python/cutdrive) and other programs that do not compile against this
 * header: what they cannot read from its structs and macros. */

/* The machine's analytic Jacobian d(ydot)/dy at (t, y) into jac (n x n, column-major: jac[i + n j]
 * = d ydot_i / d y_j, n = cd_case_n_states; zeroed first), the one the solver uses: the head
 * load's dependence on the heads' angles and the feed is left out (MODELS.md A4), as in every
 * solver step. 0, or non-zero when the model cannot evaluate it there (-1 also: out of memory). */
CD_API int cd_case_jacobian(cd_case *c, double t, const double *y, double *jac);
/* sizeof(cd_summary): a binding allocates a summary of this many bytes for cd_case_run. */
CD_API size_t cd_summary_size(void);
/* The summary's figures in their order: CD_SUMMARY_FIGURES', then the machine's own (the keys
 * of cd_summary_get and of the JSON; solver counters are not figures). */
CD_API int cd_summary_n_figures(const cd_summary *s);
/* Figure i (0 <= i < cd_summary_n_figures): its key (borrowed from s or static), its value
 * into *value (NaN where it does not apply); NULL when i is out of range. */
CD_API const char *cd_summary_figure(const cd_summary *s, int i, double *value);
/* The run's check that fired (cd_summary.warning), "" when none. Borrowed from s. */
CD_API const char *cd_summary_warning(const cd_summary *s);
/* What the parameter catalogue says of key in section (the unit, a one-line meaning, the
 * MODELS.md places; a section "PREFIX NAME" matches the catalogue's "PREFIX *"): 0 and the three
 * static strings (any pointer may be NULL), or -1 when the catalogue has no such key. */
CD_API int cd_param_describe(const char *section, const char *key, const char **unit, const char **meaning,
                             const char **models);

#ifdef __cplusplus
}
#endif
#endif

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
#define CD_SUMMARY_MAX_EXTRA 32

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

/* Runs the case from rest to [run] duration_s. On failure the summary still holds what was
 * measured up to the failure and the trace file has every sample up to it. */
CD_API cd_status cd_case_run(cd_case *c, const cd_run_options *opt, cd_summary *out, char *err, size_t errlen);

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

#ifdef __cplusplus
}
#endif
#endif

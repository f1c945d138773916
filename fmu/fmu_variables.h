/* fmu_variables: the variables of a case's FMU, defined once for the exporter that writes them
 * into modelDescription.xml (studies/cmd_export_fmu.c) and for the slave that serves them
 * (fmu_slave.c): both build this list from the same case (the FMU's resources/case.ini), so
 * the value references agree by construction.
 *
 * The list, in value-reference order:
 *   parameters  every parameter the case resolved, by its --set key ("inverter.f_ref_Hz",
 *               "shaft K1c.k_Nm_per_rad"): Real when its value is a number, else String;
 *               fixed (set before the run starts: instantiated and initialization mode)
 *   inputs      the case's co-simulation inputs (cd_case_n_inputs): Real, continuous, held over
 *               each communication step. An input named by a parameter's key has that
 *               parameter's value as its start; a model description lists either the input
 *               (when the export selects it) or the parameter, never both
 *   outputs     every signal of the case at the communication point (cd_case_signal_name);
 *               rms_current, the RMS phase current over the last electrical period; the run's
 *               energies so far (the summary's energy_* and delta_* figures that apply to the
 *               case); and for each signal and the RMS current its mean, min and max over the
 *               case's output samples inside the last communication step (NAME.step_mean,
 *               .step_min, .step_max): what the summary's means and peaks are taken from, at
 *               the case's own output grid however long the communication step
 */
#ifndef CUTDRIVE_FMU_VARIABLES_H
#define CUTDRIVE_FMU_VARIABLES_H

#include <stddef.h>

#include "cutdrive.h"

typedef enum {
    FMU_PARAMETER,
    FMU_INPUT,
    FMU_SIGNAL,      /* index: the signal; n_signals: the RMS current */
    FMU_ENERGY,      /* name: the summary key */
    FMU_STEP_MEAN,   /* index as FMU_SIGNAL */
    FMU_STEP_MIN,
    FMU_STEP_MAX
} fmu_var_kind;

typedef struct fmu_var {
    fmu_var_kind kind;
    unsigned vr;
    int is_string;        /* a parameter whose value is not a number */
    int index;            /* the signal, input or parameter it stands for */
    int replaces;         /* an input: the vr of the parameter of the same key, or -1 */
    char name[160];
    char unit[32];        /* "" none */
    char description[240];
    double start;         /* parameters and inputs */
    char start_text[256]; /* parameters: the value as written */
} fmu_var;

typedef struct fmu_vars {
    int n, n_signals;
    fmu_var *v;
} fmu_vars;

/* The variables of the loaded case c (which must have no run under way: the energies that apply
 * are found by starting a run and taking its first sample). 0, or -1 with the reason in err. */
int fmu_vars_build(cd_case *c, fmu_vars *out, char *err, size_t errlen);
void fmu_vars_free(fmu_vars *vs);
/* The variable of that vr (NULL: none). */
const fmu_var *fmu_vars_at(const fmu_vars *vs, unsigned vr);
/* The variable of that kind and name (NULL: none). */
const fmu_var *fmu_vars_find(const fmu_vars *vs, fmu_var_kind kind, const char *name);
/* A signal's unit as the model description names it ("rad/s" for the trace's "rad_s", "m3/s"). */
void fmu_unit_name(const char *unit, char *out, size_t outlen);

/* The FMU's GUID for case c loaded from case_path (the packed case.ini): a hash of the build
 * (cd_build_id), of every parameter the case resolved and of the bytes of case_path, so that a
 * slave refuses a model description written for another case or another build. Not of the
 * file's path: the exporter's staging copy and the importer's unpacked one are the same FMU. */
void fmu_guid(const cd_case *c, const char *case_path, char *buf, size_t buflen);

#endif

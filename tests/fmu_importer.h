/* fmu_importer: what the FMU test needs of an FMI 2.0 importer — the archive unpacked (libzip),
 * modelDescription.xml read (the attributes of its elements; no validating parser: the test
 * checks the standard's rules itself) and the slave's functions found by dlopen/dlsym. */
#ifndef CUTDRIVE_FMU_IMPORTER_H
#define CUTDRIVE_FMU_IMPORTER_H

#include <stddef.h>

#include "fmi2_api.h"

typedef struct fmu_scalar {
    char name[160], causality[16], variability[16], initial[16], type[16], unit[40], start[300];
    unsigned vr;
    int has_initial, has_start, has_unit;
} fmu_scalar;

typedef struct fmu_model {
    char fmi_version[16], guid[80], model_id[80];
    char cosim[2048];          /* the CoSimulation element's attributes, as written */
    double stop_time, step_size;
    int n;
    fmu_scalar *v;
    int n_units;
    char (*units)[40];
    int n_outputs, *outputs;   /* ModelStructure/Outputs: 1-based indices into v */
    int n_initial, *initial;   /* ModelStructure/InitialUnknowns */
} fmu_model;

/* Unpacks the FMU at path into dir (which exists). 0, or -1 with err. */
int fmu_unpack(const char *path, const char *dir, char *err, size_t errlen);
/* Reads model description text. 0, or -1 with err; fmu_model_free frees. */
int fmu_model_read(const char *xml, fmu_model *m, char *err, size_t errlen);
void fmu_model_free(fmu_model *m);
const fmu_scalar *fmu_model_find(const fmu_model *m, const char *name); /* NULL: none */
/* The value of attribute name in the attribute text attrs ("" when absent), into out. */
void fmu_attr(const char *attrs, const char *name, char *out, size_t outlen);

/* The slave's functions, by the standard's names. */
typedef struct fmu_api {
    void *dl;
    fmi2Component (*instantiate)(fmi2String, fmi2Type, fmi2String, fmi2String, const fmi2CallbackFunctions *, fmi2Boolean,
                                 fmi2Boolean);
    void (*free_instance)(fmi2Component);
    fmi2Status (*setup_experiment)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real);
    fmi2Status (*enter_init)(fmi2Component);
    fmi2Status (*exit_init)(fmi2Component);
    fmi2Status (*terminate)(fmi2Component);
    fmi2Status (*reset)(fmi2Component);
    fmi2Status (*get_real)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Real *);
    fmi2Status (*set_real)(fmi2Component, const fmi2ValueReference *, size_t, const fmi2Real *);
    fmi2Status (*get_string)(fmi2Component, const fmi2ValueReference *, size_t, fmi2String *);
    fmi2Status (*set_string)(fmi2Component, const fmi2ValueReference *, size_t, const fmi2String *);
    fmi2Status (*do_step)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);
    fmi2Status (*get_fmu_state)(fmi2Component, fmi2FMUstate *);
    fmi2Status (*get_boolean_status)(fmi2Component, const fmi2StatusKind, fmi2Boolean *);
    fmi2Status (*get_real_status)(fmi2Component, const fmi2StatusKind, fmi2Real *);
    const char *(*get_version)(void);
    const char *(*get_types_platform)(void);
} fmu_api;

/* dlopens the slave library at path and finds every function above. 0, or -1 with err. */
int fmu_api_load(const char *path, fmu_api *api, char *err, size_t errlen);
void fmu_api_close(fmu_api *api);

#endif

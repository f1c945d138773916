/* fmu_slave: cutdrive as an FMI 2.0 co-simulation slave (fmi2_api.h) — the shared library an
 * FMU written by `cutdrive export-fmu` carries under binaries/linux64/. An instance is one case
 * of the FMU's resources (resources/case.ini, written by cd_case_write_bundle) run through the
 * core's stepping API (cd_case_begin, cd_case_advance, cd_case_finish: the code cd_case_run is
 * made of), with its own solver settings, events and output grid.
 *
 * The standard's state machine, as this slave keeps it:
 *   instantiated --fmi2EnterInitializationMode--> initialization mode
 *     --fmi2ExitInitializationMode (the case loaded with the parameters set, its run begun)-->
 *   step complete --fmi2DoStep--> step complete | step failed (fmi2Discard: the run ended inside
 *     the step, at the case's end or by a trip) | error (fmi2Error: the solver failed)
 *   step complete, step failed --fmi2Terminate--> terminated;  any --fmi2Reset--> instantiated.
 * A call the current state does not allow is refused (fmi2Error, a message through the logger,
 * the state unchanged). Parameters are fixed: set before initialization ends. Inputs may be set
 * in any of the first three states; a new value holds over the steps that follow. Every error
 * goes to the importer's logger with the library's message; nothing here aborts or prints.
 * Instances share nothing: several may run at once, in different threads.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cutdrive.h"
#include "fmi2_api.h"
#include "fmu_variables.h"

typedef enum { ST_INSTANTIATED, ST_INIT, ST_STEP_COMPLETE, ST_STEP_FAILED, ST_TERMINATED, ST_ERROR } slave_state;

static const char *const state_names[] = {"instantiated", "initialization mode", "step complete", "step failed",
                                          "terminated", "error"};

#define IN(s) (1u << (s))
#define ANY_STATE (IN(ST_INSTANTIATED) | IN(ST_INIT) | IN(ST_STEP_COMPLETE) | IN(ST_STEP_FAILED) | IN(ST_TERMINATED) | IN(ST_ERROR))
#define READABLE (IN(ST_INIT) | IN(ST_STEP_COMPLETE) | IN(ST_STEP_FAILED) | IN(ST_TERMINATED) | IN(ST_ERROR))
#define STEPPING (IN(ST_STEP_COMPLETE) | IN(ST_STEP_FAILED))

typedef struct slave {
    char name[128];
    fmi2CallbackLogger logger;
    fmi2ComponentEnvironment env;
    int logging;
    slave_state state;
    char case_path[4096];
    cd_case *c;
    fmu_vars vars;         /* of the resources' case: the value references */
    double *value;         /* per vr: a parameter's or input's value, an output's latest */
    char (*text)[256];     /* per vr: a String parameter's value */
    unsigned char *changed; /* per vr: a parameter set away from its start; an input to apply */
    int reload;            /* the case must be loaded again with the parameters set */
    int *signal_of;        /* per signal of vars (n_signals + 1): its index in the case loaded now */
    int *input_of;         /* per input var (by vr): its index in the case loaded now, -1 */
    double *sig, *mean, *min, *max;
    cd_summary *summary;
    int stop_defined;
    double stop_time;
    double t;              /* the communication point reached */
    int terminated;        /* the run is over (fmi2Terminated) */
    char message[640];
} slave;

/* ---- logging ---- */

static void say(slave *s, fmi2Status status, const char *category, const char *fmt, ...)
{
    char msg[1024];
    va_list ap;
    if (!s->logger || (status == fmi2OK && !s->logging))
        return;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    s->logger(s->env, s->name, status, category, "%s", msg); /* the message is data, never a format */
}

static fmi2Status fail(slave *s, const char *fmt, ...)
{
    char msg[1024];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    say(s, fmi2Error, "logStatusError", "%s", msg);
    return fmi2Error;
}

/* The call is allowed in the current state, or refused with a message naming both. */
static int allowed(slave *s, unsigned states, const char *function)
{
    if (states & IN(s->state))
        return 1;
    fail(s, "%s is not allowed in state '%s' (FMI 2.0 co-simulation state machine)", function, state_names[s->state]);
    return 0;
}

/* ---- the case ---- */

static void release_arrays(slave *s)
{
    free(s->value);
    free(s->text);
    free(s->changed);
    free(s->signal_of);
    free(s->input_of);
    free(s->sig);
    free(s->mean);
    free(s->min);
    free(s->max);
    free(s->summary);
    s->value = NULL, s->text = NULL, s->changed = NULL, s->signal_of = NULL, s->input_of = NULL;
    s->sig = s->mean = s->min = s->max = NULL, s->summary = NULL;
}

/* The values every variable starts from (the resources' case). */
static void start_values(slave *s)
{
    for (int i = 0; i < s->vars.n; i++) {
        const fmu_var *v = &s->vars.v[i];
        s->value[i] = v->kind == FMU_PARAMETER || v->kind == FMU_INPUT ? v->start : NAN;
        snprintf(s->text[i], sizeof s->text[i], "%s", v->start_text);
        s->changed[i] = 0;
    }
    s->reload = 0;
    s->t = 0.0;
    s->terminated = 0;
}

/* Where each signal and input of the resources' case is in the case loaded now (by name: the
 * parameters set may change what the case holds, a drivetrain element, an input); the RMS
 * current is the last entry of the signal arrays. */
static int map_case(slave *s)
{
    int n = s->vars.n_signals, now = cd_case_n_signals(s->c);
    size_t room = ((size_t)now + 1) * sizeof(double);
    free(s->sig), free(s->mean), free(s->min), free(s->max);
    s->sig = malloc(room), s->mean = malloc(room), s->min = malloc(room), s->max = malloc(room);
    if (!s->sig || !s->mean || !s->min || !s->max)
        return fail(s, "out of memory"), -1;
    for (int i = 0; i < s->vars.n; i++) {
        const fmu_var *v = &s->vars.v[i];
        if (v->kind == FMU_SIGNAL) {
            s->signal_of[v->index] = v->index == n ? now : cd_case_find_signal(s->c, v->name);
            if (s->signal_of[v->index] < 0)
                return fail(s, "output %s: the case as its parameters are set has no such signal", v->name), -1;
        }
        if (v->kind == FMU_INPUT)
            s->input_of[i] = cd_case_find_input(s->c, v->name);
    }
    return 0;
}

/* Loads the resources' case with the parameters set away from their starts (as --set would),
 * and the stop time as its duration when the importer gives one. */
static int load_case(slave *s)
{
    int n_over = 0, rc;
    char **over = calloc((size_t)s->vars.n + 1, sizeof *over), err[1024], duration[64];
    const fmu_var *dur = fmu_vars_find(&s->vars, FMU_PARAMETER, "run.duration_s");
    if (!over)
        return fail(s, "out of memory"), -1;
    for (int i = 0; i < s->vars.n; i++) {
        const fmu_var *v = &s->vars.v[i];
        if (v->kind != FMU_PARAMETER || !s->changed[i])
            continue;
        if (!(over[n_over] = malloc(strlen(v->name) + 300)))
            break;
        if (v->is_string)
            sprintf(over[n_over], "%s=%s", v->name, s->text[i]);
        else
            sprintf(over[n_over], "%s=%.17g", v->name, s->value[i]);
        n_over++;
    }
    if (s->stop_defined && dur && !s->changed[dur->vr] && s->stop_time != dur->start) {
        snprintf(duration, sizeof duration, "run.duration_s=%.17g", s->stop_time);
        over[n_over++] = duration;
        say(s, fmi2OK, "logAll", "the run lasts to the stop time, %g s ([run] duration_s; the case's: %g s)", s->stop_time,
            dur->start);
    }
    cd_case_destroy(s->c);
    s->c = cd_case_load(s->case_path, n_over, (const char *const *)over, err, sizeof err);
    for (int i = 0; i < n_over; i++)
        if (over[i] != duration)
            free(over[i]);
    free(over);
    if (!s->c)
        return fail(s, "%s", err), -1;
    rc = map_case(s);
    s->reload = 0;
    return rc;
}

/* The outputs from the case's run as it stands (at t, with the statistics of the last step). */
static void refresh_outputs(slave *s, int run_begun)
{
    int now = cd_case_n_signals(s->c);
    long count = 0;
    if (run_begun) {
        cd_case_current_signals(s->c, s->sig);
        s->sig[now] = cd_case_rms_current(s->c);
        count = cd_case_step_statistics(s->c, s->mean, s->min, s->max);
        cd_case_summary_so_far(s->c, s->summary);
    } else { /* initialization mode: the case's initial state, no run yet */
        double *y = malloc(((size_t)cd_case_n_states(s->c) + 1) * sizeof *y);
        for (int k = 0; k < now; k++)
            s->sig[k] = NAN;
        if (y) {
            cd_case_initial_state(s->c, y);
            cd_case_signals(s->c, 0.0, y, s->sig);
        }
        free(y);
        s->sig[now] = NAN;
    }
    for (int i = 0; i < s->vars.n; i++) {
        const fmu_var *v = &s->vars.v[i];
        int k = v->kind >= FMU_SIGNAL && v->kind != FMU_ENERGY ? s->signal_of[v->index] : -1;
        switch (v->kind) {
        case FMU_SIGNAL: s->value[i] = s->sig[k]; break;
        case FMU_STEP_MEAN: s->value[i] = count ? s->mean[k] : s->sig[k]; break;
        case FMU_STEP_MIN: s->value[i] = count ? s->min[k] : s->sig[k]; break;
        case FMU_STEP_MAX: s->value[i] = count ? s->max[k] : s->sig[k]; break;
        case FMU_ENERGY:
            if (!run_begun)
                s->value[i] = 0.0; /* nothing has flowed yet */
            else if (cd_summary_get(s->summary, v->name, &s->value[i]) != 0)
                s->value[i] = NAN;
            break;
        default: break;
        }
    }
}

/* The inputs set since the last step, applied at the run's current time. */
static int apply_inputs(slave *s)
{
    char err[640];
    for (int i = 0; i < s->vars.n; i++) {
        if (s->vars.v[i].kind != FMU_INPUT || !s->changed[i])
            continue;
        s->changed[i] = 0;
        if (s->input_of[i] < 0)
            return fail(s, "input %s: the case as its parameters are set has no such input", s->vars.v[i].name), -1;
        if (cd_case_set_input(s->c, s->input_of[i], s->value[i], err, sizeof err) != CD_OK)
            return fail(s, "%s", err), -1;
    }
    return 0;
}

/* ---- instantiation ---- */

/* The folder of a resource location URI (file:///dir, file:/dir, file://localhost/dir, with
 * %XX escapes), or a plain path. 0, or -1 when it names no local folder. */
static int resource_folder(const char *uri, char *out, size_t outlen)
{
    const char *p = uri;
    size_t n = 0;
    if (strncmp(p, "file://localhost/", 17) == 0)
        p += 16;
    else if (strncmp(p, "file:///", 8) == 0)
        p += 7;
    else if (strncmp(p, "file:/", 6) == 0)
        p += 5;
    else if (strncmp(p, "file:", 5) == 0 || strstr(p, "://"))
        return -1; /* another host, another scheme */
    for (; *p && n + 1 < outlen; p++) {
        unsigned hex;
        if (*p == '%' && p[1] && p[2] && sscanf(p + 1, "%2x", &hex) == 1)
            out[n++] = (char)hex, p += 2;
        else
            out[n++] = *p;
    }
    out[n] = '\0';
    while (n > 1 && out[n - 1] == '/')
        out[--n] = '\0';
    return *p ? -1 : 0;
}

static int allocate_arrays(slave *s)
{
    size_t n = (size_t)s->vars.n + 1, sig = (size_t)s->vars.n_signals + 1;
    s->value = calloc(n, sizeof *s->value);
    s->text = calloc(n, sizeof *s->text);
    s->changed = calloc(n, 1);
    s->signal_of = calloc(sig, sizeof *s->signal_of);
    s->input_of = calloc(n, sizeof *s->input_of);
    s->summary = calloc(1, sizeof *s->summary);
    return s->value && s->text && s->changed && s->signal_of && s->input_of && s->summary ? 0 : -1;
}

static void destroy(slave *s)
{
    cd_case_destroy(s->c);
    fmu_vars_free(&s->vars);
    release_arrays(s);
    free(s);
}

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID, fmi2String fmuResourceLocation,
                              const fmi2CallbackFunctions *functions, fmi2Boolean visible, fmi2Boolean loggingOn)
{
    slave *s;
    char folder[4096 - 16], err[1024], guid[64]; /* room for /case.ini in case_path */
    (void)visible;
    if (!functions)
        return NULL; /* the standard requires them: without a logger nothing can be said */
    /* the core allocates with malloc, so the slave does too: canNotUseMemoryManagementFunctions */
    if (!(s = calloc(1, sizeof *s)))
        return NULL;
    snprintf(s->name, sizeof s->name, "%s", instanceName ? instanceName : "cutdrive");
    s->logger = functions->logger;
    s->env = functions->componentEnvironment;
    s->logging = loggingOn;
    s->state = ST_INSTANTIATED;
    if (fmuType != fmi2CoSimulation) {
        fail(s, "this FMU is for co-simulation only (fmi2CoSimulation), not model exchange");
        goto refuse;
    }
    if (!fmuResourceLocation || resource_folder(fmuResourceLocation, folder, sizeof folder) != 0) {
        fail(s, "resource location '%s' is not a local folder (file:///...)", fmuResourceLocation ? fmuResourceLocation : "(null)");
        goto refuse;
    }
    snprintf(s->case_path, sizeof s->case_path, "%s/%s", folder, CD_BUNDLE_CASE);
    if (!(s->c = cd_case_load(s->case_path, 0, NULL, err, sizeof err))) {
        fail(s, "%s", err);
        goto refuse;
    }
    fmu_guid(s->c, s->case_path, guid, sizeof guid);
    if (!fmuGUID || strcmp(fmuGUID, guid) != 0) {
        fail(s, "GUID %s is not this FMU's (%s): the model description and the binary or resources are of different "
                "cases or builds", fmuGUID ? fmuGUID : "(null)", guid);
        goto refuse;
    }
    if (fmu_vars_build(s->c, &s->vars, err, sizeof err) != 0) {
        fail(s, "%s", err);
        goto refuse;
    }
    if (allocate_arrays(s) != 0 || map_case(s) != 0) {
        fail(s, "out of memory");
        goto refuse;
    }
    start_values(s);
    say(s, fmi2OK, "logAll", "instantiated from %s (%d variables)", s->case_path, s->vars.n);
    return s;
refuse:
    destroy(s);
    return NULL;
}

void fmi2FreeInstance(fmi2Component c)
{
    if (c)
        destroy(c);
}

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories, const fmi2String categories[])
{
    slave *s = c;
    (void)nCategories, (void)categories; /* the categories of the model description: all or none */
    if (!s)
        return fmi2Error;
    s->logging = loggingOn;
    return fmi2OK;
}

/* ---- initialization ---- */

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance, fmi2Real startTime,
                               fmi2Boolean stopTimeDefined, fmi2Real stopTime)
{
    slave *s = c;
    if (!s || !allowed(s, IN(ST_INSTANTIATED), "fmi2SetupExperiment"))
        return fmi2Error;
    if (startTime != 0.0)
        return fail(s, "start time %g s: a cutdrive run starts from rest at t = 0", startTime);
    if (stopTimeDefined && !(stopTime > 0.0 && stopTime <= 3600.0))
        return fail(s, "stop time %g s is outside 0 .. 3600 s (one run is one cutting cycle)", stopTime);
    if (toleranceDefined)
        say(s, fmi2OK, "logAll", "tolerance %g ignored: the case's [solver] settings hold (rtol and the atol_* keys are "
                                 "parameters)", tolerance);
    s->stop_defined = stopTimeDefined;
    s->stop_time = stopTime;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c)
{
    slave *s = c;
    if (!s || !allowed(s, IN(ST_INSTANTIATED), "fmi2EnterInitializationMode"))
        return fmi2Error;
    s->state = ST_INIT;
    return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c)
{
    slave *s = c;
    char err[1024];
    if (!s || !allowed(s, IN(ST_INIT), "fmi2ExitInitializationMode"))
        return fmi2Error;
    if ((s->reload || s->stop_defined) && load_case(s) != 0)
        return fmi2Error; /* the parameters as set are refused: the importer may set others */
    if (cd_case_begin(s->c, NULL, err, sizeof err) != CD_OK) {
        s->state = ST_ERROR;
        return fail(s, "%s", err);
    }
    if (apply_inputs(s) != 0) {
        s->state = ST_ERROR;
        return fmi2Error;
    }
    s->t = 0.0;
    refresh_outputs(s, 1);
    s->state = ST_STEP_COMPLETE;
    return fmi2OK;
}

/* ---- stepping ---- */

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint, fmi2Real communicationStepSize,
                      fmi2Boolean noSetFMUStatePriorToCurrentPoint)
{
    slave *s = c;
    double target, end;
    char err[1024];
    cd_status st;
    (void)noSetFMUStatePriorToCurrentPoint; /* no saved states: nothing to release */
    if (!s || !allowed(s, IN(ST_STEP_COMPLETE), "fmi2DoStep"))
        return fmi2Error;
    if (!(communicationStepSize > 0.0) || !isfinite(communicationStepSize))
        return fail(s, "fmi2DoStep: communication step %g s is not positive", communicationStepSize);
    if (fabs(currentCommunicationPoint - s->t) > 1e-9 * fmax(1.0, fabs(s->t)))
        return fail(s, "fmi2DoStep from t = %.17g s, but the slave is at t = %.17g s (no steps back: no saved states)",
                    currentCommunicationPoint, s->t);
    if (apply_inputs(s) != 0)
        return fmi2Error;
    target = currentCommunicationPoint + communicationStepSize;
    end = cd_case_end_time(s->c);
    st = cd_case_advance(s->c, target, err, sizeof err);
    s->t = cd_case_time(s->c);
    refresh_outputs(s, 1);
    if (st == CD_ERR_TRIPPED) { /* the drive stopped itself: the run is over, its outputs so far stand */
        s->terminated = 1;
        s->state = ST_STEP_FAILED;
        say(s, fmi2Discard, "logStatusWarning", "%s", err);
        return fmi2Discard;
    }
    if (st != CD_OK) {
        s->state = ST_ERROR;
        return fail(s, "%s", err);
    }
    if (cd_case_ended(s->c)) {
        s->terminated = 1;
        if (s->t < target - 1e-9 * fmax(1.0, target)) {
            s->state = ST_STEP_FAILED;
            say(s, fmi2Discard, "logStatusWarning", "the run ended at t = %.9g s, inside the step to %.9g s (its planned "
                                                    "end: %g s; [run] duration_s is a parameter)", s->t, target, end);
            return fmi2Discard;
        }
    }
    return fmi2OK;
}

fmi2Status fmi2CancelStep(fmi2Component c)
{
    slave *s = c;
    return s ? fail(s, "fmi2CancelStep: steps are never asynchronous here (canRunAsynchronuously = false)") : fmi2Error;
}

fmi2Status fmi2Terminate(fmi2Component c)
{
    slave *s = c;
    char err[1024];
    if (!s || !allowed(s, STEPPING, "fmi2Terminate"))
        return fmi2Error;
    cd_case_finish(s->c, s->summary, err, sizeof err);
    say(s, fmi2OK, "logAll", "terminated at t = %g s: mean motor torque %.1f N m, mean electrical power %.2f kW%s%s", s->t,
        s->summary->mean_motor_torque_Nm, 1e-3 * s->summary->mean_electrical_power_W, s->summary->warning[0] ? "; " : "",
        s->summary->warning);
    s->state = ST_TERMINATED;
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component c)
{
    slave *s = c;
    if (!s || !allowed(s, ANY_STATE, "fmi2Reset"))
        return fmi2Error;
    start_values(s);
    s->stop_defined = 0;
    if (load_case(s) != 0) {
        s->state = ST_ERROR;
        return fmi2Error;
    }
    s->state = ST_INSTANTIATED;
    return fmi2OK;
}

/* ---- variables ---- */

/* The variable of vr, of the type asked for (is_string), or NULL with a message. */
static const fmu_var *variable(slave *s, fmi2ValueReference vr, int is_string, const char *function)
{
    const fmu_var *v = fmu_vars_at(&s->vars, vr);
    if (!v)
        fail(s, "%s: no variable has value reference %u", function, vr);
    else if (v->is_string != is_string)
        fail(s, "%s: variable %s (value reference %u) is a %s", function, v->name, vr, v->is_string ? "String" : "Real");
    return v && v->is_string == is_string ? v : NULL;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[])
{
    slave *s = c;
    int outputs_fresh = s && s->state != ST_INIT;
    if (!s || !allowed(s, READABLE, "fmi2GetReal"))
        return fmi2Error;
    for (size_t i = 0; i < nvr; i++) {
        const fmu_var *v = variable(s, vr[i], 0, "fmi2GetReal");
        if (!v)
            return fmi2Error;
        if (!outputs_fresh && v->kind != FMU_PARAMETER && v->kind != FMU_INPUT) {
            /* initialization mode: the outputs of the case as its parameters are set now */
            if (s->reload && load_case(s) != 0)
                return fmi2Error;
            refresh_outputs(s, 0);
            outputs_fresh = 1;
        }
        value[i] = s->value[v->vr];
    }
    return fmi2OK;
}

fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2String value[])
{
    slave *s = c;
    if (!s || !allowed(s, READABLE, "fmi2GetString"))
        return fmi2Error;
    for (size_t i = 0; i < nvr; i++) {
        const fmu_var *v = variable(s, vr[i], 1, "fmi2GetString");
        if (!v)
            return fmi2Error;
        value[i] = s->text[v->vr]; /* valid until the value is set again or the instance is freed */
    }
    return fmi2OK;
}

/* Whether variable v may be set now: parameters before the run, inputs until it ends. */
static int settable(slave *s, const fmu_var *v, const char *function)
{
    if (v->kind == FMU_INPUT)
        return 1;
    if (v->kind != FMU_PARAMETER) {
        fail(s, "%s: %s is an output: it cannot be set", function, v->name);
        return 0;
    }
    if (s->state != ST_INSTANTIATED && s->state != ST_INIT) {
        fail(s, "%s: parameter %s is fixed once initialization has ended (variability fixed)", function, v->name);
        return 0;
    }
    return 1;
}

#define SETTABLE_STATES (IN(ST_INSTANTIATED) | IN(ST_INIT) | IN(ST_STEP_COMPLETE))

/* The variable of vr when function may set it now, else NULL with a message. */
static const fmu_var *to_set(slave *s, fmi2ValueReference vr, int is_string, const char *function)
{
    const fmu_var *v = variable(s, vr, is_string, function);
    return v && settable(s, v, function) ? v : NULL;
}

static void set_parameter(slave *s, const fmu_var *p, double value)
{
    s->value[p->vr] = value;
    s->changed[p->vr] = value != p->start;
    s->reload = 1;
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[])
{
    slave *s = c;
    if (!s || !allowed(s, SETTABLE_STATES, "fmi2SetReal"))
        return fmi2Error;
    for (size_t i = 0; i < nvr; i++) {
        const fmu_var *v = to_set(s, vr[i], 0, "fmi2SetReal");
        double lo, hi;
        if (!v)
            return fmi2Error;
        if (!isfinite(value[i]))
            return fail(s, "fmi2SetReal: %s = %g is not a finite number", v->name, value[i]);
        if (v->kind == FMU_PARAMETER) {
            set_parameter(s, v, value[i]);
            continue;
        }
        if (cd_case_input_range(s->c, s->input_of[v->vr], &lo, &hi) == 0 && !(value[i] >= lo && value[i] <= hi))
            return fail(s, "fmi2SetReal: input %s = %g %s is outside its range %g .. %g", v->name, value[i], v->unit, lo, hi);
        s->value[v->vr] = value[i];
        s->changed[v->vr] = 1;
        /* before the run starts, an input that is a parameter's key is that parameter: the run
         * then starts from it exactly as `cutdrive simulate --set` would */
        if (v->replaces >= 0 && s->state != ST_STEP_COMPLETE)
            set_parameter(s, &s->vars.v[v->replaces], value[i]);
    }
    return fmi2OK;
}

fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2String value[])
{
    slave *s = c;
    if (!s || !allowed(s, SETTABLE_STATES, "fmi2SetString"))
        return fmi2Error;
    for (size_t i = 0; i < nvr; i++) {
        const fmu_var *v = to_set(s, vr[i], 1, "fmi2SetString");
        if (!v)
            return fmi2Error;
        if (!value[i] || strlen(value[i]) >= sizeof s->text[0])
            return fail(s, "fmi2SetString: %s: no value, or one longer than %zu characters", v->name, sizeof s->text[0] - 1);
        snprintf(s->text[v->vr], sizeof s->text[0], "%s", value[i]);
        s->changed[v->vr] = strcmp(value[i], v->start_text) != 0;
        s->reload = 1;
    }
    return fmi2OK;
}

/* No Integer or Boolean variables: an empty request is answered, any other refused. */
static fmi2Status no_such_type(fmi2Component c, size_t nvr, const char *function)
{
    slave *s = c;
    if (!s)
        return fmi2Error;
    return nvr == 0 ? fmi2OK : fail(s, "%s: the FMU has no variables of that type", function);
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Integer value[])
{
    (void)vr, (void)value;
    return no_such_type(c, nvr, "fmi2GetInteger");
}
fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Boolean value[])
{
    (void)vr, (void)value;
    return no_such_type(c, nvr, "fmi2GetBoolean");
}
fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Integer value[])
{
    (void)vr, (void)value;
    return no_such_type(c, nvr, "fmi2SetInteger");
}
fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Boolean value[])
{
    (void)vr, (void)value;
    return no_such_type(c, nvr, "fmi2SetBoolean");
}

/* ---- what the model description declares unsupported ---- */

/* A saved state would have to hold the integrator's whole history (CVODES' Nordsieck array, step
 * and order, or ARKStep's step-size history), the metrics' rings and the trace: not honestly
 * restorable through the core's API, so the model description says canGetAndSetFMUstate = false
 * and these refuse. */
static fmi2Status unsupported(fmi2Component c, const char *function, const char *why)
{
    slave *s = c;
    return s ? fail(s, "%s is not supported: %s", function, why) : fmi2Error;
}

#define NO_STATES "the model description declares canGetAndSetFMUstate = false"
fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *state)
{
    (void)state;
    return unsupported(c, "fmi2GetFMUstate", NO_STATES);
}
fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate state)
{
    (void)state;
    return unsupported(c, "fmi2SetFMUstate", NO_STATES);
}
fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *state)
{
    (void)state;
    return unsupported(c, "fmi2FreeFMUstate", NO_STATES);
}
fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate state, size_t *size)
{
    (void)state, (void)size;
    return unsupported(c, "fmi2SerializedFMUstateSize", "canSerializeFMUstate = false");
}
fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate state, fmi2Byte serialized[], size_t size)
{
    (void)state, (void)serialized, (void)size;
    return unsupported(c, "fmi2SerializeFMUstate", "canSerializeFMUstate = false");
}
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serialized[], size_t size, fmi2FMUstate *state)
{
    (void)serialized, (void)size, (void)state;
    return unsupported(c, "fmi2DeSerializeFMUstate", "canSerializeFMUstate = false");
}
fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference vUnknown_ref[], size_t nUnknown,
                                        const fmi2ValueReference vKnown_ref[], size_t nKnown, const fmi2Real dvKnown[],
                                        fmi2Real dvUnknown[])
{
    (void)vUnknown_ref, (void)nUnknown, (void)vKnown_ref, (void)nKnown, (void)dvKnown, (void)dvUnknown;
    return unsupported(c, "fmi2GetDirectionalDerivative", "providesDirectionalDerivative = false");
}
fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Integer order[],
                                       const fmi2Real value[])
{
    (void)vr, (void)nvr, (void)order, (void)value;
    return unsupported(c, "fmi2SetRealInputDerivatives", "canInterpolateInputs = false: inputs are held over a step");
}
fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Integer order[],
                                        fmi2Real value[])
{
    (void)vr, (void)nvr, (void)order, (void)value;
    return unsupported(c, "fmi2GetRealOutputDerivatives", "maxOutputDerivativeOrder = 0");
}

/* ---- status ---- */

/* A status query through function, which answers the kind `answers` only (-1: none, since steps
 * are synchronous and no step is ever pending): the slave when it may answer, else NULL. */
static slave *status_asked(fmi2Component c, fmi2StatusKind kind, int answers, const char *function, const char *what)
{
    slave *s = c;
    if (!s || !allowed(s, STEPPING | IN(ST_TERMINATED), function))
        return NULL;
    if ((int)kind != answers) {
        fail(s, "%s: %s", function, what);
        return NULL;
    }
    return s;
}

#define NOT_PENDING "no step is ever pending: steps are synchronous (canRunAsynchronuously = false)"
fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind kind, fmi2Status *value)
{
    (void)value;
    return status_asked(c, kind, -1, "fmi2GetStatus", NOT_PENDING), fmi2Error;
}

fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind kind, fmi2Real *value)
{
    slave *s = status_asked(c, kind, fmi2LastSuccessfulTime, "fmi2GetRealStatus", "its kind is fmi2LastSuccessfulTime");
    return s ? (*value = s->t, fmi2OK) : fmi2Error;
}

fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind kind, fmi2Integer *value)
{
    (void)value;
    return status_asked(c, kind, -1, "fmi2GetIntegerStatus", "there is no Integer status"), fmi2Error;
}

fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind kind, fmi2Boolean *value)
{
    slave *s = status_asked(c, kind, fmi2Terminated, "fmi2GetBooleanStatus", "its kind is fmi2Terminated");
    return s ? (*value = s->terminated ? fmi2True : fmi2False, fmi2OK) : fmi2Error;
}

fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind kind, fmi2String *value)
{
    (void)value;
    return status_asked(c, kind, -1, "fmi2GetStringStatus", NOT_PENDING), fmi2Error;
}

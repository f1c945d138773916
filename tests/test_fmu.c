/* test_fmu: the FMU of `cutdrive export-fmu` driven by an importer written here (issue 19):
 * the archive unpacked, modelDescription.xml checked against the FMI 2.0 rules (unique value
 * references, legal causality/variability/initial combinations, units declared and used, the
 * model structure), the slave dlopened and taken through the standard's calling sequence with
 * a 1-ms and a 10-ms communication step, its summary figures (computed here from its outputs)
 * against the library's own run of the case within 0.5 %; the state machine's illegal calls
 * refused; errors through the logger; the inputs acting; two instances in two threads alike. */
#include <math.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cutdrive.h"
#include "fmu_importer.h"
#include "testkit.h"

#define CASE "data/r130/cutting.ini"

typedef struct fmu_log {
    char last[1024];
    int errors, warnings;
} fmu_log;

static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status, fmi2String category,
                   fmi2String message, ...)
{
    fmu_log *log = env;
    va_list ap;
    (void)instance, (void)category;
    va_start(ap, message);
    vsnprintf(log->last, sizeof log->last, message, ap);
    va_end(ap);
    log->errors += status == fmi2Error || status == fmi2Fatal;
    log->warnings += status == fmi2Warning || status == fmi2Discard;
}

typedef struct fmu_under_test {
    fmu_api api;
    fmu_model model;
    char uri[4200];
} fmu_under_test;

static unsigned vr_of(const fmu_model *m, const char *name)
{
    const fmu_scalar *s = fmu_model_find(m, name);
    TK_CHECK(s != NULL, "the model description has a variable %s", name);
    return s ? s->vr : 0;
}

/* ---- the model description against the standard's rules ---- */

static int legal_combination(const fmu_scalar *s)
{
    const char *c = s->causality, *v = s->variability, *i = s->initial;
    if (strcmp(c, "parameter") == 0)
        return (strcmp(v, "fixed") == 0 || strcmp(v, "tunable") == 0) && strcmp(i, "exact") == 0 && s->has_start;
    if (strcmp(c, "input") == 0) /* no initial, a start */
        return (strcmp(v, "discrete") == 0 || strcmp(v, "continuous") == 0) && !s->has_initial && s->has_start;
    if (strcmp(c, "output") == 0) { /* calculated: no start; exact or approx: a start */
        if (strcmp(v, "discrete") != 0 && strcmp(v, "continuous") != 0)
            return 0;
        if (!s->has_initial || strcmp(i, "calculated") == 0)
            return !s->has_start;
        return (strcmp(i, "exact") == 0 || strcmp(i, "approx") == 0) && s->has_start;
    }
    return 0;
}

static void check_description(const fmu_model *m, int n_signals)
{
    int n_out = 0, n_in = 0, n_par = 0, units_used = 0;
    TK_CHECK(strcmp(m->fmi_version, "2.0") == 0, "fmiVersion 2.0 (%s)", m->fmi_version);
    TK_CHECK(m->guid[0] == '{' && strlen(m->guid) == 38, "a GUID in braces (%s)", m->guid);
    TK_CHECK(m->model_id[0] != '\0', "a modelIdentifier");
    TK_CHECK(strstr(m->cosim, "canHandleVariableCommunicationStepSize=\"true\"") != NULL, "variable steps declared");
    TK_CHECK(strstr(m->cosim, "canGetAndSetFMUstate=\"false\"") != NULL, "no saved states declared");
    for (int i = 0; i < m->n; i++) {
        const fmu_scalar *s = &m->v[i];
        TK_CHECK(legal_combination(s), "%s: causality %s, variability %s, initial '%s', start %s: a legal combination",
                 s->name, s->causality, s->variability, s->initial, s->has_start ? "given" : "none");
        TK_CHECK(strcmp(s->type, "Real") == 0 || strcmp(s->type, "String") == 0, "%s: type %s", s->name, s->type);
        for (int j = 0; j < i; j++) {
            if (strcmp(m->v[j].type, s->type) == 0 && m->v[j].vr == s->vr)
                TK_CHECK(0, "value reference %u of %s is also %s's", s->vr, s->name, m->v[j].name);
            if (strcmp(m->v[j].name, s->name) == 0)
                TK_CHECK(0, "two variables are named %s", s->name);
        }
        if (s->has_unit) {
            int declared = 0;
            for (int u = 0; u < m->n_units && !declared; u++)
                declared = strcmp(m->units[u], s->unit) == 0;
            TK_CHECK(declared, "%s: unit '%s' is declared in UnitDefinitions", s->name, s->unit);
            units_used++;
        }
        n_out += strcmp(s->causality, "output") == 0;
        n_in += strcmp(s->causality, "input") == 0;
        n_par += strcmp(s->causality, "parameter") == 0;
    }
    for (int u = 0; u < m->n_units; u++) {
        int used = 0;
        for (int i = 0; i < m->n && !used; i++)
            used = m->v[i].has_unit && strcmp(m->v[i].unit, m->units[u]) == 0;
        TK_CHECK(used, "unit %s is declared and used", m->units[u]);
    }
    TK_CHECK(n_out == m->n_outputs, "ModelStructure lists every output (%d of %d)", m->n_outputs, n_out);
    TK_CHECK(n_out == m->n_initial, "InitialUnknowns lists every calculated output (%d of %d)", m->n_initial, n_out);
    for (int k = 0; k < m->n_outputs; k++) {
        int i = m->outputs[k] - 1;
        TK_CHECK(i >= 0 && i < m->n && strcmp(m->v[i].causality, "output") == 0, "Outputs entry %d is an output",
                 m->outputs[k]);
        if (k > 0)
            TK_CHECK(m->outputs[k] > m->outputs[k - 1], "Outputs in ascending order");
    }
    /* what the issue asks for: every parameter, the coupling inputs, the drive's outputs */
    TK_CHECK(n_par > 100 && n_in == 4, "%d parameters, %d inputs", n_par, n_in);
    TK_CHECK(n_out >= 4 * (n_signals + 1), "%d outputs for %d signals (value, step mean, min, max)", n_out, n_signals);
    TK_CHECK(units_used > 0, "units used");
    {
        static const char *const required[] = {"inverter.f_ref_Hz", "head.torque_Nm", "rock.rc_MPa", "cutting.slew_speed_m_s",
            "motor_torque", "rotor_speed", "head_speed", "rms_current", "electrical_power", "mechanical_power",
            "energy_electrical_J", "energy_heads_J", "torque_MK", "motor_torque.step_max", "shaft K1c.k_Nm_per_rad",
            "solver.rtol", "inverter.mode", NULL};
        for (int i = 0; required[i]; i++)
            TK_CHECK(fmu_model_find(m, required[i]) != NULL, "the FMU has %s", required[i]);
        TK_CHECK(strcmp(fmu_model_find(m, "inverter.mode")->type, "String") == 0, "a word parameter is a String");
    }
}

/* ---- a run through the calling sequence ---- */

typedef struct fmu_run {
    double h;                 /* communication step, s */
    double h_alt;             /* > 0: the steps alternate between h and h_alt (variable steps) */
    const char *set_name;     /* a variable set before initialization ends (NULL: none) */
    double set_value;
    const char *input_name;   /* an input stepped during the run (NULL: none) */
    double input_at, input_value;
    /* results, from the outputs */
    double mean_torque, peak_torque, min_torque, mean_rms, peak_rms, energy_el, mean_p_el, mean_p_mech, mean_head_speed;
    double head_load_before, head_load_after, frequency_end;
    int ok;
    fmu_log log;
} fmu_run;

static void drive(const fmu_under_test *f, fmu_run *r)
{
    const fmu_api *api = &f->api;
    const fmu_model *m = &f->model;
    fmi2CallbackFunctions cb = {logger, calloc, free, NULL, &r->log};
    fmi2Component c;
    enum { TORQUE_MEAN, TORQUE_MAX, TORQUE_MIN, RMS_MEAN, RMS_MAX, ENERGY, PMECH_MEAN, HEAD_MEAN, LOAD_MEAN, FREQ, N_OUT };
    const char *names[N_OUT] = {"motor_torque.step_mean", "motor_torque.step_max", "motor_torque.step_min",
                                "rms_current.step_mean", "rms_current.step_max", "energy_electrical_J",
                                "mechanical_power.step_mean", "head_speed.step_mean", "head_load_torque.step_mean",
                                "inverter_frequency"};
    fmi2ValueReference vr[N_OUT];
    double out[N_OUT], t_cut = atof(fmu_model_find(m, "cutting.start_s")->start), stop = m->stop_time;
    double w = 0.0, e_cut = NAN, before_w = 0.0, after_w = 0.0;
    double t = 0.0;
    memset(&r->log, 0, sizeof r->log);
    c = api->instantiate("cutdrive", fmi2CoSimulation, m->guid, f->uri, &cb, fmi2False, fmi2False);
    r->ok = 0;
    r->peak_torque = r->peak_rms = -INFINITY;
    r->min_torque = INFINITY;
    r->mean_torque = r->mean_rms = r->mean_p_mech = r->mean_head_speed = r->head_load_before = r->head_load_after = 0.0;
    TK_CHECK(c != NULL, "fmi2Instantiate (%s)", r->log.last);
    if (!c)
        return;
    for (int i = 0; i < N_OUT; i++)
        vr[i] = vr_of(m, names[i]);
    TK_CHECK(api->setup_experiment(c, fmi2False, 0.0, 0.0, fmi2True, stop) == fmi2OK, "fmi2SetupExperiment");
    TK_CHECK(api->enter_init(c) == fmi2OK, "fmi2EnterInitializationMode");
    if (r->set_name) {
        fmi2ValueReference v = vr_of(m, r->set_name);
        TK_CHECK(api->set_real(c, &v, 1, &r->set_value) == fmi2OK, "set %s before the run (%s)", r->set_name, r->log.last);
    }
    TK_CHECK(api->exit_init(c) == fmi2OK, "fmi2ExitInitializationMode (%s)", r->log.last);
    for (long k = 0; t < stop - 1e-12; k++) {
        double h = fmin(r->h_alt > 0.0 && k % 2 ? r->h_alt : r->h, stop - t);
        if (r->input_name && fabs(t - r->input_at) < 0.5 * h) {
            fmi2ValueReference v = vr_of(m, r->input_name);
            TK_CHECK(api->set_real(c, &v, 1, &r->input_value) == fmi2OK, "set input %s (%s)", r->input_name, r->log.last);
        }
        if (api->do_step(c, t, h, fmi2True) != fmi2OK) {
            TK_CHECK(0, "fmi2DoStep at t = %g s (%s)", t, r->log.last);
            api->free_instance(c);
            return;
        }
        api->get_real(c, vr, N_OUT, out);
        if (isnan(e_cut) && t + h >= t_cut - 1e-9)
            e_cut = out[ENERGY]; /* the energy at the start of the metrics window */
        if (t >= t_cut - 1e-9) { /* the steps of the metrics window: weighted by their length */
            w += h;
            r->mean_torque += out[TORQUE_MEAN] * h;
            r->mean_rms += out[RMS_MEAN] * h;
            r->mean_p_mech += out[PMECH_MEAN] * h;
            r->mean_head_speed += out[HEAD_MEAN] * h;
            r->peak_torque = fmax(r->peak_torque, out[TORQUE_MAX]);
            r->min_torque = fmin(r->min_torque, out[TORQUE_MIN]);
            r->peak_rms = fmax(r->peak_rms, out[RMS_MAX]);
        }
        if (r->input_name && t + h > r->input_at - 1.0 && t + h <= r->input_at)
            r->head_load_before += out[LOAD_MEAN] * h, before_w += h;
        if (r->input_name && t >= r->input_at + 0.5 && t < r->input_at + 1.5)
            r->head_load_after += out[LOAD_MEAN] * h, after_w += h;
        t += h; /* as the slave adds it: its time and ours stay equal */
    }
    r->mean_torque /= w, r->mean_rms /= w, r->mean_p_mech /= w, r->mean_head_speed /= w;
    r->head_load_before /= before_w > 0 ? before_w : 1, r->head_load_after /= after_w > 0 ? after_w : 1;
    r->energy_el = out[ENERGY];
    r->mean_p_el = (out[ENERGY] - e_cut) / (stop - t_cut);
    r->frequency_end = out[FREQ];
    {
        fmi2Boolean done = fmi2False;
        double last = 0.0;
        TK_CHECK(api->get_boolean_status(c, fmi2Terminated, &done) == fmi2OK && done, "the run is over at its stop time");
        TK_CHECK(api->get_real_status(c, fmi2LastSuccessfulTime, &last) == fmi2OK && fabs(last - stop) < 1e-9,
                 "last successful time %g s", last);
    }
    TK_CHECK(api->terminate(c) == fmi2OK, "fmi2Terminate");
    api->free_instance(c);
    r->ok = 1;
}

static void check_against(const fmu_run *r, const cd_summary *ref, double tol, const char *what)
{
    char label[160];
#define AGAINST(field, value)                                                                                             \
    snprintf(label, sizeof label, "%s: %s", what, #field);                                                               \
    TK_CLOSE(value, ref->field, tol, 0.0, label)
    AGAINST(mean_motor_torque_Nm, r->mean_torque);
    AGAINST(peak_motor_torque_Nm, r->peak_torque);
    AGAINST(min_motor_torque_Nm, r->min_torque);
    AGAINST(mean_rms_current_A, r->mean_rms);
    AGAINST(peak_rms_current_A, r->peak_rms);
    AGAINST(energy_electrical_J, r->energy_el);
    AGAINST(mean_electrical_power_W, r->mean_p_el);
    AGAINST(mean_mechanical_power_W, r->mean_p_mech);
    AGAINST(mean_head_speed_rad_s, r->mean_head_speed);
#undef AGAINST
}

/* ---- the state machine and the errors ---- */

static void check_state_machine(const fmu_under_test *f)
{
    const fmu_api *api = &f->api;
    const fmu_model *m = &f->model;
    fmu_log log = {{0}, 0, 0};
    fmi2CallbackFunctions cb = {logger, calloc, free, NULL, &log};
    fmi2Component c;
    fmi2FMUstate state = NULL;
    fmi2ValueReference out = vr_of(m, "motor_torque"), par = vr_of(m, "cutting.web_m"), in = vr_of(m, "head.torque_Nm");
    double v = 1.0, big = 5e7;
    int errors;

    TK_CHECK(strcmp(api->get_version(), "2.0") == 0 && strcmp(api->get_types_platform(), "default") == 0,
             "fmi2GetVersion 2.0, types platform default");
    TK_CHECK(!api->instantiate("x", fmi2CoSimulation, "{00000000-0000-0000-0000-000000000000}", f->uri, &cb, 0, 0) &&
                 strstr(log.last, "GUID"), "a foreign GUID is refused (%s)", log.last);
    TK_CHECK(!api->instantiate("x", fmi2ModelExchange, m->guid, f->uri, &cb, 0, 0) && strstr(log.last, "co-simulation"),
             "model exchange is refused (%s)", log.last);
    TK_CHECK(!api->instantiate("x", fmi2CoSimulation, m->guid, "http://example.org/resources", &cb, 0, 0),
             "a remote resource location is refused (%s)", log.last);

    c = api->instantiate("sm", fmi2CoSimulation, m->guid, f->uri, &cb, fmi2False, fmi2False);
    TK_CHECK(c != NULL, "fmi2Instantiate (%s)", log.last);
    if (!c)
        return;
    errors = log.errors;
    TK_CHECK(api->do_step(c, 0.0, 1e-3, fmi2True) == fmi2Error, "fmi2DoStep before initialization is refused");
    TK_CHECK(api->exit_init(c) == fmi2Error, "fmi2ExitInitializationMode before entering it is refused");
    TK_CHECK(api->terminate(c) == fmi2Error, "fmi2Terminate before initialization is refused");
    TK_CHECK(api->get_real(c, &out, 1, &v) == fmi2Error, "fmi2GetReal while instantiated is refused");
    TK_CHECK(log.errors == errors + 4 && strstr(log.last, "not allowed in state"), "each refusal is logged (%s)", log.last);
    TK_CHECK(api->set_real(c, &out, 1, &v) == fmi2Error && strstr(log.last, "output"), "an output cannot be set");
    {
        fmi2ValueReference none = 999999;
        TK_CHECK(api->set_real(c, &none, 1, &v) == fmi2Error && strstr(log.last, "999999"), "an unknown value reference");
        TK_CHECK(api->do_step(NULL, 0.0, 1e-3, fmi2True) == fmi2Error && api->get_real(NULL, &out, 1, &v) == fmi2Error,
                 "no instance: refused, no crash");
    }
    TK_CHECK(api->set_real(c, &in, 1, &big) == fmi2Error && strstr(log.last, "range"), "an input outside its range (%s)",
             log.last);
    TK_CHECK(api->setup_experiment(c, fmi2False, 0.0, 1.0, fmi2False, 0.0) == fmi2Error, "a start time other than 0");
    TK_CHECK(api->setup_experiment(c, fmi2False, 0.0, 0.0, fmi2True, 0.2) == fmi2OK, "fmi2SetupExperiment");
    TK_CHECK(api->enter_init(c) == fmi2OK, "fmi2EnterInitializationMode");
    TK_CHECK(api->setup_experiment(c, fmi2False, 0.0, 0.0, fmi2True, 0.2) == fmi2Error,
             "fmi2SetupExperiment in initialization mode is refused");
    TK_CHECK(api->enter_init(c) == fmi2Error, "entering initialization mode twice is refused");
    TK_CHECK(api->get_real(c, &out, 1, &v) == fmi2OK && v == 0.0, "outputs in initialization mode: the state at rest (%g)", v);
    /* a parameter the case refuses: the library's message reaches the logger, the call fails */
    v = 50.0;
    TK_CHECK(api->set_real(c, &par, 1, &v) == fmi2OK, "a parameter is set in initialization mode");
    TK_CHECK(api->exit_init(c) == fmi2Error && strstr(log.last, "web_m") && strstr(log.last, "plausible"),
             "an implausible parameter: the library's message (%s)", log.last);
    v = 0.14;
    TK_CHECK(api->set_real(c, &par, 1, &v) == fmi2OK && api->exit_init(c) == fmi2OK, "set right, initialization ends (%s)",
             log.last);
    TK_CHECK(api->set_real(c, &par, 1, &v) == fmi2Error && strstr(log.last, "fixed"), "a parameter is fixed once the run "
             "began (%s)", log.last);
    TK_CHECK(api->get_fmu_state(c, &state) == fmi2Error && strstr(log.last, "canGetAndSetFMUstate"),
             "fmi2GetFMUstate is declared unsupported and refused");
    TK_CHECK(api->do_step(c, 0.5, 1e-3, fmi2True) == fmi2Error && strstr(log.last, "slave is at"),
             "a step from another time is refused (%s)", log.last);
    for (int k = 0; k < 20; k++)
        TK_CHECK(api->do_step(c, k * 1e-2, 1e-2, fmi2True) == fmi2OK, "step %d", k);
    TK_CHECK(api->do_step(c, 0.2, 1e-2, fmi2True) == fmi2Discard && strstr(log.last, "ended"),
             "a step past the run's end is discarded (%s)", log.last);
    TK_CHECK(api->do_step(c, 0.2, 1e-2, fmi2True) == fmi2Error, "no step after a discarded one");
    TK_CHECK(api->terminate(c) == fmi2OK, "fmi2Terminate");
    TK_CHECK(api->terminate(c) == fmi2Error, "terminating twice is refused");
    TK_CHECK(api->get_real(c, &out, 1, &v) == fmi2OK && isfinite(v), "outputs after termination");
    TK_CHECK(api->reset(c) == fmi2OK && api->enter_init(c) == fmi2OK, "fmi2Reset, then a new initialization");
    {   /* a word parameter: a String, read and set as one */
        fmi2ValueReference mode = vr_of(m, "inverter.mode");
        fmi2String word = NULL, bad = "pulse", good = "averaged";
        TK_CHECK(api->get_string(c, &mode, 1, &word) == fmi2OK && word && strcmp(word, "averaged") == 0,
                 "fmi2GetString inverter.mode (%s)", word ? word : "(null)");
        TK_CHECK(api->get_real(c, &mode, 1, &v) == fmi2Error && strstr(log.last, "String"), "a String is not read as a Real");
        TK_CHECK(api->set_string(c, &mode, 1, &bad) == fmi2OK && api->exit_init(c) == fmi2Error && strstr(log.last, "mode"),
                 "a word the case does not know: the library's message (%s)", log.last);
        TK_CHECK(api->set_string(c, &mode, 1, &good) == fmi2OK && api->exit_init(c) == fmi2OK, "set right, the run begins");
    }
    api->free_instance(c);
}

/* ---- two instances at once ---- */

typedef struct thread_job {
    const fmu_under_test *f;
    fmu_run run;
} thread_job;

static void *thread_main(void *arg)
{
    thread_job *j = arg;
    drive(j->f, &j->run);
    return NULL;
}

static void check_threads(const fmu_under_test *f)
{
    thread_job jobs[2];
    pthread_t th[2];
    for (int i = 0; i < 2; i++) {
        memset(&jobs[i], 0, sizeof jobs[i]);
        jobs[i].f = f;
        jobs[i].run.h = 1e-2;
        TK_CHECK(pthread_create(&th[i], NULL, thread_main, &jobs[i]) == 0, "thread %d", i);
    }
    for (int i = 0; i < 2; i++)
        pthread_join(th[i], NULL);
    TK_CHECK(jobs[0].run.ok && jobs[1].run.ok, "two instances ran in two threads");
    TK_CHECK(jobs[0].run.mean_torque == jobs[1].run.mean_torque && jobs[0].run.peak_torque == jobs[1].run.peak_torque &&
                 jobs[0].run.energy_el == jobs[1].run.energy_el && jobs[0].run.mean_rms == jobs[1].run.mean_rms,
             "two instances in two threads give identical results (%.17g, %.17g)", jobs[0].run.mean_torque,
             jobs[1].run.mean_torque);
}

/* Machine B's FMU: the HM's command among the inputs, the mesh forces among the outputs, and a
 * load step inside a 10-ms communication step (at 2.005 s) taken where it happens: the FMU's
 * figures are the library's run of the same case. */
static void check_hybrid(const char *bin, const char *dir)
{
    static const char *const set[] = {"load profile.at_s=2.005", "run.duration_s=3"};
    char cmd[1600], out[4096], err[1024], unpacked[700], path[1400], *xml;
    fmu_under_test f;
    fmu_log log = {{0}, 0, 0};
    fmi2CallbackFunctions cb = {logger, calloc, free, NULL, &log};
    cd_summary ref;
    cd_case *c = tk_load_case("data/hybrid/shock.ini", 2, set);
    double peak_em = -INFINITY, head = 0.0, w = 0.0, t = 0.0, h = 1e-2, v[4], hm_ref = NAN;
    fmi2ValueReference vr[4];
    fmi2Component s;
    if (!c || !tk_run_case(c, NULL, &ref))
        return;
    cd_case_destroy(c);
    snprintf(cmd, sizeof cmd, "%s export-fmu data/hybrid/shock.ini --set '%s' --set %s --out %s/hybrid_shock.fmu", bin,
             set[0], set[1], dir);
    TK_CHECK(tk_run(cmd, out, sizeof out) == 0, "export-fmu of machine B: %s", out);
    snprintf(unpacked, sizeof unpacked, "%s/hybrid", dir);
    snprintf(cmd, sizeof cmd, "mkdir -p %s", unpacked);
    tk_run(cmd, out, sizeof out);
    snprintf(path, sizeof path, "%s/hybrid_shock.fmu", dir);
    memset(&f, 0, sizeof f);
    if (fmu_unpack(path, unpacked, err, sizeof err) != 0) {
        TK_CHECK(0, "unpack: %s", err);
        return;
    }
    snprintf(path, sizeof path, "%s/modelDescription.xml", unpacked);
    if (!(xml = tk_read_file(path)) || fmu_model_read(xml, &f.model, err, sizeof err) != 0) {
        TK_CHECK(0, "machine B's model description: %s", err);
        free(xml);
        return;
    }
    free(xml);
    TK_CHECK(fmu_model_find(&f.model, "displacement control.torque_threshold") != NULL, "machine B's HM command is an input");
    TK_CHECK(fmu_model_find(&f.model, "force_stage2_sp1.step_max") != NULL, "machine B's mesh forces are outputs");
    snprintf(path, sizeof path, "%s/binaries/linux64/%s.so", unpacked, f.model.model_id);
    snprintf(f.uri, sizeof f.uri, "file://%s/resources", unpacked);
    if (fmu_api_load(path, &f.api, err, sizeof err) != 0) {
        TK_CHECK(0, "machine B's slave: %s", err);
        fmu_model_free(&f.model);
        return;
    }
    vr[0] = vr_of(&f.model, "em_torque.step_max");
    vr[1] = vr_of(&f.model, "head_speed.step_mean");
    vr[2] = vr_of(&f.model, "energy_hm_J");
    vr[3] = vr_of(&f.model, "head_load_torque");
    s = f.api.instantiate("b", fmi2CoSimulation, f.model.guid, f.uri, &cb, fmi2False, fmi2False);
    TK_CHECK(s && f.api.setup_experiment(s, fmi2False, 0, 0, fmi2True, 3.0) == fmi2OK && f.api.enter_init(s) == fmi2OK &&
                 f.api.exit_init(s) == fmi2OK, "machine B's slave initialised (%s)", log.last);
    while (s && t < 3.0 - 1e-12) {
        if (f.api.do_step(s, t, h, fmi2True) != fmi2OK) {
            TK_CHECK(0, "machine B: fmi2DoStep at %g s (%s)", t, log.last);
            break;
        }
        f.api.get_real(s, vr, 4, v);
        if (t >= ref.metrics_from_s - 1e-9) {
            peak_em = fmax(peak_em, v[0]);
            head += v[1] * h, w += h;
        }
        if (fabs(t + h - 2.0) < 1e-9)
            TK_CHECK(fabs(v[3] - 60000.0) < 3000.0, "before the step the head carries 60 kN m (%g)", v[3]);
        if (fabs(t + h - 2.01) < 1e-9)
            TK_CHECK(fabs(v[3] - 80000.0) < 3000.0, "the step at 2.005 s is taken inside the step (%g)", v[3]);
        t += h;
    }
    cd_summary_get(&ref, "peak_em_torque_Nm", &hm_ref);
    TK_CLOSE(peak_em, hm_ref, 0.005, 0.0, "machine B: peak_em_torque_Nm");
    TK_CLOSE(head / w, ref.mean_head_speed_rad_s, 0.005, 0.0, "machine B: mean_head_speed_rad_s");
    cd_summary_get(&ref, "energy_hm_J", &hm_ref);
    TK_CLOSE(v[2], hm_ref, 0.005, 0.0, "machine B: energy_hm_J");
    if (s) {
        f.api.terminate(s);
        f.api.free_instance(s);
    }
    fmu_api_close(&f.api);
    fmu_model_free(&f.model);
}

/* export-fmu's usage: what it refuses, and a selection of inputs and outputs. */
static void check_usage(const char *bin, const char *dir)
{
    char cmd[1400], out[4096], path[800], unpacked[700], err[512], *xml;
    fmu_model m;
    snprintf(cmd, sizeof cmd, "%s export-fmu %s 2>&1", bin, CASE);
    TK_CHECK(tk_run(cmd, out, sizeof out) == 2 && strstr(out, "--out"), "no --out: exit 2 (%s)", out);
    snprintf(cmd, sizeof cmd, "%s export-fmu %s --out %s/a.zip 2>&1", bin, CASE, dir);
    TK_CHECK(tk_run(cmd, out, sizeof out) == 2 && strstr(out, ".fmu"), "an --out not NAME.fmu: exit 2 (%s)", out);
    snprintf(cmd, sizeof cmd, "%s export-fmu %s --out %s/a.fmu --inputs rock.rc_MPa,boom.angle_deg 2>&1", bin, CASE, dir);
    TK_CHECK(tk_run(cmd, out, sizeof out) == 2 && strstr(out, "boom.angle_deg") && strstr(out, "head.torque_Nm"),
             "an unknown input: exit 2, naming it and the case's inputs (%s)", out);
    snprintf(cmd, sizeof cmd, "%s export-fmu %s --out %s/a.fmu --outputs motor_torque,no_such_signal 2>&1", bin, CASE, dir);
    TK_CHECK(tk_run(cmd, out, sizeof out) == 2 && strstr(out, "no_such_signal"), "an unknown output: exit 2 (%s)", out);
    snprintf(cmd, sizeof cmd, "%s export-fmu %s --out %s/a.fmu --set rock.rc_MPa=1e9 2>&1", bin, CASE, dir);
    TK_CHECK(tk_run(cmd, out, sizeof out) == 2 && strstr(out, "rc_MPa"), "an implausible case: exit 2 (%s)", out);
    snprintf(cmd, sizeof cmd, "%s export-fmu %s --out %s/sel.fmu --inputs '' --outputs motor_torque,energy_electrical_J",
             bin, CASE, dir);
    TK_CHECK(tk_run(cmd, out, sizeof out) == 0, "a selection: %s", out);
    snprintf(unpacked, sizeof unpacked, "%s/sel", dir);
    snprintf(cmd, sizeof cmd, "mkdir -p %s", unpacked);
    tk_run(cmd, out, sizeof out);
    snprintf(path, sizeof path, "%s/sel.fmu", dir);
    if (fmu_unpack(path, unpacked, err, sizeof err) != 0) {
        TK_CHECK(0, "unpack: %s", err);
        return;
    }
    snprintf(path, sizeof path, "%s/modelDescription.xml", unpacked);
    if (!(xml = tk_read_file(path)) || fmu_model_read(xml, &m, err, sizeof err) != 0) {
        free(xml);
        TK_CHECK(0, "the selection's model description: %s", err);
        return;
    }
    free(xml);
    TK_CHECK(fmu_model_find(&m, "motor_torque.step_max") && fmu_model_find(&m, "energy_electrical_J") &&
                 !fmu_model_find(&m, "rotor_speed") && !fmu_model_find(&m, "head.torque_Nm"),
             "only the outputs selected, no inputs");
    TK_CHECK(fmu_model_find(&m, "rock.rc_MPa") && strcmp(fmu_model_find(&m, "rock.rc_MPa")->causality, "parameter") == 0,
             "an input left out stays a parameter");
    TK_CHECK(m.n_outputs == 5, "5 outputs: motor_torque with its statistics, the energy (%d)", m.n_outputs);
    fmu_model_free(&m);
}

/* The library's run, the reference here, is what `cutdrive simulate` reports. */
static void check_simulate_agrees(const char *bin, const char *dir, const cd_summary *ref)
{
    static const char *const keys[] = {"mean_motor_torque_Nm", "peak_motor_torque_Nm", "mean_rms_current_A",
                                       "energy_electrical_J", NULL};
    char cmd[1200], out[4096], path[600], *json;
    snprintf(path, sizeof path, "%s/simulate.json", dir);
    snprintf(cmd, sizeof cmd, "%s simulate %s --summary %s --quiet", bin, CASE, path);
    TK_CHECK(tk_run(cmd, out, sizeof out) == 0, "cutdrive simulate: %s", out);
    if (!(json = tk_read_file(path)))
        return;
    for (int i = 0; keys[i]; i++) {
        char pattern[96];
        const char *at;
        double v, expected;
        snprintf(pattern, sizeof pattern, "\"%s\": ", keys[i]);
        at = strstr(json, pattern);
        cd_summary_get(ref, keys[i], &expected);
        TK_CHECK(at && (v = strtod(at + strlen(pattern), NULL), v == expected), "cutdrive simulate's %s is the "
                 "reference's", keys[i]);
    }
    free(json);
}

int main(void)
{
    const char *bin;
    char dir[512], cmd[1024], out[4096], err[1024], path[2200];
    fmu_under_test f;
    cd_case *c;
    cd_summary ref, ref70;
    char *xml;
    if (tk_program_begin("test_fmu", &bin, dir, sizeof dir) != 0)
        return 1;
    snprintf(cmd, sizeof cmd, "%s export-fmu %s --out %s/r130_cutting.fmu", bin, CASE, dir);
    TK_CHECK(tk_run(cmd, out, sizeof out) == 0, "export-fmu: %s", out);
    snprintf(path, sizeof path, "%s/r130_cutting.fmu", dir);
    snprintf(cmd, sizeof cmd, "%s/unpacked", dir);
    {
        char mk[1100];
        snprintf(mk, sizeof mk, "mkdir -p %s", cmd);
        tk_run(mk, out, sizeof out);
    }
    TK_CHECK(fmu_unpack(path, cmd, err, sizeof err) == 0, "unpack: %s", err);
    snprintf(path, sizeof path, "%s/modelDescription.xml", cmd);
    xml = tk_read_file(path);
    memset(&f, 0, sizeof f);
    if (!xml || fmu_model_read(xml, &f.model, err, sizeof err) != 0) {
        TK_CHECK(0, "model description read: %s", err);
        return tk_program_end(dir);
    }
    free(xml);
    {   /* well-formed XML, where xmllint is (libxml2-utils): the rules themselves are checked below */
        char lint[2400];
        snprintf(lint, sizeof lint, "command -v xmllint >/dev/null || exit 0; xmllint --noout %s 2>&1", path);
        TK_CHECK(tk_run(lint, out, sizeof out) == 0, "modelDescription.xml is well-formed: %s", out);
    }
    c = tk_load_case(CASE, 0, NULL);
    if (!c || !tk_run_case(c, NULL, &ref))
        return tk_program_end(dir);
    check_simulate_agrees(bin, dir, &ref);
    check_usage(bin, dir);
    check_description(&f.model, cd_case_n_signals(c));
    cd_case_destroy(c);
    snprintf(path, sizeof path, "%s/binaries/linux64/%s.so", cmd, f.model.model_id);
    TK_CHECK(fmu_api_load(path, &f.api, err, sizeof err) == 0, "the slave library: %s", err);
    snprintf(f.uri, sizeof f.uri, "file://%s%s/resources", dir[0] == '/' ? "" : "/", cmd);
    if (f.api.dl) {
        fmu_run r1 = {.h = 1e-3}, r10 = {.h = 1e-2}, rvar = {.h = 7e-4, .h_alt = 1.3e-3};
        fmu_run rc70 = {.h = 1e-2, .set_name = "rock.rc_MPa", .set_value = 70.0};
        fmu_run shock = {.h = 1e-2, .input_name = "head.torque_Nm", .input_at = 4.0, .input_value = 2000.0};
        fmu_run calm = {.h = 1e-2, .input_name = "head.torque_Nm", .input_at = 4.0, .input_value = 0.0};
        fmu_run slower = {.h = 1e-2, .input_name = "inverter.f_ref_Hz", .input_at = 4.0, .input_value = 40.0};
        const char *over70[] = {"rock.rc_MPa=70"};
        check_state_machine(&f);
        drive(&f, &r1);
        drive(&f, &r10);
        if (r1.ok)
            check_against(&r1, &ref, 0.005, "1-ms steps");
        if (r10.ok)
            check_against(&r10, &ref, 0.005, "10-ms steps");
        /* steps of 0.7 and 1.3 ms: communication points between the case's output samples */
        drive(&f, &rvar);
        if (rvar.ok)
            check_against(&rvar, &ref, 0.005, "variable steps");
        /* an input that is a parameter's key, set before the run: the case as --set makes it */
        c = tk_load_case(CASE, 1, over70);
        if (c && tk_run_case(c, NULL, &ref70)) {
            drive(&f, &rc70);
            if (rc70.ok)
                check_against(&rc70, &ref70, 0.005, "rock.rc_MPa = 70 set before the run");
            TK_CHECK(ref70.mean_motor_torque_Nm > 1.1 * ref.mean_motor_torque_Nm, "a stronger rock loads the drive more");
        }
        cd_case_destroy(c);
        /* inputs during the run: 2 kN m more on the heads from t = 4 s; 40 Hz set from t = 4 s */
        drive(&f, &shock);
        drive(&f, &calm);
        if (shock.ok && calm.ok) {
            TK_CLOSE(shock.head_load_before, calm.head_load_before, 1e-12, 1e-9, "before the input changes, the runs agree");
            TK_CLOSE(shock.head_load_after - calm.head_load_after, 2000.0, 0.1, 0.0, "head load rises by the coupled torque");
            TK_CHECK(calm.mean_torque == r10.mean_torque, "an input set to its value changes nothing (%.17g, %.17g)",
                     calm.mean_torque, r10.mean_torque);
        }
        drive(&f, &slower);
        if (slower.ok)
            TK_CLOSE(slower.frequency_end, 40.0, 0.01, 0.0, "the inverter ramps to the new set frequency");
        check_threads(&f);
        check_hybrid(bin, dir);
        fmu_api_close(&f.api);
    }
    fmu_model_free(&f.model);
    return tk_program_end(dir);
}

/* fmu_description: modelDescription.xml of a case's FMU (see fmu_description.h).
 *
 * The standard's rules this follows (FMI 2.0, section 2.2): value references unique per type;
 * parameters causality "parameter", variability "fixed", initial "exact" with a start value;
 * inputs causality "input", variability "continuous", a start value and no initial; outputs
 * causality "output", variability "continuous" (the step statistics "discrete": they change
 * only at communication points), initial "calculated" and no start; every unit a variable
 * names is declared in UnitDefinitions; ModelStructure lists every output under Outputs and
 * under InitialUnknowns, by its 1-based position in ModelVariables (no dependencies given:
 * each may depend on every input and state).
 */
#include "fmu_description.h"

#include <stdlib.h>
#include <string.h>

/* The SI base-unit exponents of the units the case's variables use; a unit not listed is
 * declared without them (a tool then compares it by name). */
static const struct {
    const char *name;
    int kg, m, s, A, rad;
    double factor;
} base_units[] = {
    {"Nm", 1, 2, -2, 0, 0, 1}, {"N m", 1, 2, -2, 0, 0, 1}, {"N", 1, 1, -2, 0, 0, 1}, {"rad/s", 0, 0, -1, 0, 1, 1},
    {"rad", 0, 0, 0, 0, 1, 1}, {"V", 1, 2, -3, -1, 0, 1}, {"A", 0, 0, 0, 1, 0, 1}, {"W", 1, 2, -3, 0, 0, 1},
    {"J", 1, 2, -2, 0, 0, 1}, {"Hz", 0, 0, -1, 0, 0, 1}, {"s", 0, 0, 1, 0, 0, 1}, {"MPa", 1, -1, -2, 0, 0, 1e6},
    {"Pa", 1, -1, -2, 0, 0, 1}, {"m/s", 0, 1, -1, 0, 0, 1}, {"m", 0, 1, 0, 0, 0, 1}, {"mm", 0, 1, 0, 0, 0, 1e-3},
    {"Wb", 1, 2, -2, -1, 0, 1}, {"kg m^2", 1, 2, 0, 0, 0, 1}, {"N m/rad", 1, 2, -2, 0, -1, 1},
    {"N m s/rad", 1, 2, -1, 0, -1, 1}, {"Ohm", 1, 2, -3, -2, 0, 1}, {"H", 1, 2, -2, -2, 0, 1},
    {"F", -1, -2, 4, 2, 0, 1}, {"kg", 1, 0, 0, 0, 0, 1}, {"m^3/rad", 0, 3, 0, 0, -1, 1}, {"m^3", 0, 3, 0, 0, 0, 1},
    {"ohm", 1, 2, -3, -2, 0, 1}, {"S", -1, -2, 3, 2, 0, 1}, {"Hz/s", 0, 0, -2, 0, 0, 1}, {"mm^2", 0, 2, 0, 0, 0, 1e-6},
    {"deg", 0, 0, 0, 0, 1, 0.017453292519943295}, {"Hz/rad", 0, 0, -1, 0, -1, 1}, {"Hz/(rad/s)", 0, 0, 0, 0, -1, 1},
    {"rad/s^2", 0, 0, -2, 0, 1, 1}, {"kW", 1, 2, -3, 0, 0, 1e3}, {"kg/m^3", 1, -3, 0, 0, 0, 1},
    {"N s/m", 1, 0, -1, 0, 0, 1}, {"N/m", 1, 0, -2, 0, 0, 1}, {"cm^3", 0, 3, 0, 0, 0, 1e-6},
    {"rpm", 0, 0, -1, 0, 1, 0.10471975511965977}, {"m3/s", 0, 3, -1, 0, 0, 1}, {"m^3/s", 0, 3, -1, 0, 0, 1},
    {"bar", 1, -1, -2, 0, 0, 1e5}, {"m3", 0, 3, 0, 0, 0, 1},
};

static void xml_text(FILE *f, const char *s)
{
    for (; *s; s++)
        switch (*s) {
        case '&': fputs("&amp;", f); break;
        case '<': fputs("&lt;", f); break;
        case '>': fputs("&gt;", f); break;
        case '"': fputs("&quot;", f); break;
        case '\'': fputs("&apos;", f); break;
        default:
            if ((unsigned char)*s >= 0x20 || *s == '\t')
                fputc(*s, f);
        }
}

/* The shortest decimal that reads back as v (0.05, not 0.050000000000000003). */
static void write_number(FILE *f, double v)
{
    char buf[40];
    for (int digits = 15; digits <= 17; digits++) {
        snprintf(buf, sizeof buf, "%.*g", digits, v);
        if (strtod(buf, NULL) == v)
            break;
    }
    fputs(buf, f);
}

static int is_output(const fmu_var *v) { return v->kind != FMU_PARAMETER && v->kind != FMU_INPUT; }

static void write_units(FILE *f, const fmu_vars *vs, const unsigned char *listed)
{
    int any = 0;
    for (int i = 0; i < vs->n; i++) {
        const char *u = vs->v[i].unit;
        int seen = 0;
        if (!listed[i] || !u[0])
            continue;
        for (int j = 0; j < i && !seen; j++)
            seen = listed[j] && strcmp(vs->v[j].unit, u) == 0;
        if (seen)
            continue;
        if (!any)
            fputs("  <UnitDefinitions>\n", f), any = 1;
        fputs("    <Unit name=\"", f);
        xml_text(f, u);
        fputs("\">", f);
        for (size_t k = 0; k < sizeof base_units / sizeof base_units[0]; k++) {
            if (strcmp(base_units[k].name, u) != 0)
                continue;
            fputs("<BaseUnit", f);
            if (base_units[k].kg) fprintf(f, " kg=\"%d\"", base_units[k].kg);
            if (base_units[k].m) fprintf(f, " m=\"%d\"", base_units[k].m);
            if (base_units[k].s) fprintf(f, " s=\"%d\"", base_units[k].s);
            if (base_units[k].A) fprintf(f, " A=\"%d\"", base_units[k].A);
            if (base_units[k].rad) fprintf(f, " rad=\"%d\"", base_units[k].rad);
            if (base_units[k].factor != 1.0) {
                fputs(" factor=\"", f);
                write_number(f, base_units[k].factor);
                fputc('"', f);
            }
            fputs("/>", f);
        }
        fputs("</Unit>\n", f);
    }
    if (any)
        fputs("  </UnitDefinitions>\n", f);
}

static void write_variable(FILE *f, const fmu_var *v)
{
    static const char *const causality[] = {"parameter", "input", "output", "output", "output", "output", "output"};
    const char *variability = v->kind == FMU_PARAMETER ? "fixed"
                              : v->kind >= FMU_STEP_MEAN ? "discrete" : "continuous";
    fputs("    <ScalarVariable name=\"", f);
    xml_text(f, v->name);
    fprintf(f, "\" valueReference=\"%u\"", v->vr);
    if (v->description[0]) {
        fputs(" description=\"", f);
        xml_text(f, v->description);
        fputc('"', f);
    }
    fprintf(f, " causality=\"%s\" variability=\"%s\"", causality[v->kind], variability);
    if (v->kind == FMU_PARAMETER)
        fputs(" initial=\"exact\"", f);
    else if (is_output(v))
        fputs(" initial=\"calculated\"", f);
    fputs(">\n      ", f);
    if (v->is_string) {
        fputs("<String start=\"", f);
        xml_text(f, v->start_text);
        fputs("\"/>", f);
    } else {
        fputs("<Real", f);
        if (v->unit[0]) {
            fputs(" unit=\"", f);
            xml_text(f, v->unit);
            fputc('"', f);
        }
        if (!is_output(v)) {
            fputs(" start=\"", f);
            write_number(f, v->start);
            fputc('"', f);
        }
        fputs("/>", f);
    }
    fputs("\n    </ScalarVariable>\n", f);
}

int fmu_write_description(FILE *f, cd_case *c, const fmu_vars *vs, const unsigned char *listed, const char *model_id,
                          const char *guid, const char *source)
{
    const fmu_var *dt = fmu_vars_find(vs, FMU_PARAMETER, "run.sample_interval_s");
    char drive[512];
    int position = 0, *index = calloc((size_t)vs->n + 1, sizeof *index);
    if (!index)
        return -1;
    cd_case_drive_description(c, drive, sizeof drive);
    fputs("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n", f);
    fprintf(f, "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"%s\" guid=\"%s\"\n  description=\"", model_id, guid);
    xml_text(f, source);
    fputs(": ", f);
    xml_text(f, drive);
    fprintf(f, "\"\n  version=\"%s\" generationTool=\"cutdrive %s (build %s)\" variableNamingConvention=\"flat\" "
               "numberOfEventIndicators=\"0\">\n", cd_version(), cd_version(), cd_build_id());
    /* the slave's abilities: variable steps, inputs held (no interpolation), no saved states,
     * synchronous steps, the core's own memory (malloc: the callbacks' allocator is not used
     * for it), any number of instances */
    fprintf(f, "  <CoSimulation modelIdentifier=\"%s\" needsExecutionTool=\"false\" "
               "canHandleVariableCommunicationStepSize=\"true\" canInterpolateInputs=\"false\" "
               "maxOutputDerivativeOrder=\"0\" canRunAsynchronuously=\"false\" canBeInstantiatedOnlyOncePerProcess=\"false\" "
               "canNotUseMemoryManagementFunctions=\"true\" canGetAndSetFMUstate=\"false\" canSerializeFMUstate=\"false\" "
               "providesDirectionalDerivative=\"false\"/>\n", model_id);
    write_units(f, vs, listed);
    fputs("  <LogCategories>\n"
          "    <Category name=\"logStatusError\" description=\"errors: the library's messages (a refused value, a failed run)\"/>\n"
          "    <Category name=\"logStatusWarning\" description=\"a run that ended inside a step (its end, a trip)\"/>\n"
          "    <Category name=\"logAll\" description=\"what the slave does (with logging on)\"/>\n"
          "  </LogCategories>\n", f);
    /* a communication step of two output samples: the step statistics then hold whole samples */
    fputs("  <DefaultExperiment startTime=\"0\" stopTime=\"", f);
    write_number(f, cd_case_end_time(c));
    fputs("\" stepSize=\"", f);
    write_number(f, dt ? 2.0 * dt->start : 1e-3);
    fputs("\"/>\n", f);
    fputs("  <ModelVariables>\n", f);
    for (int i = 0; i < vs->n; i++)
        if (listed[i]) {
            write_variable(f, &vs->v[i]);
            index[i] = ++position;
        }
    fputs("  </ModelVariables>\n  <ModelStructure>\n    <Outputs>\n", f);
    for (int i = 0; i < vs->n; i++)
        if (listed[i] && is_output(&vs->v[i]))
            fprintf(f, "      <Unknown index=\"%d\"/>\n", index[i]);
    fputs("    </Outputs>\n    <InitialUnknowns>\n", f);
    for (int i = 0; i < vs->n; i++)
        if (listed[i] && is_output(&vs->v[i]))
            fprintf(f, "      <Unknown index=\"%d\"/>\n", index[i]);
    fputs("    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n", f);
    free(index);
    return ferror(f) ? -1 : 0;
}

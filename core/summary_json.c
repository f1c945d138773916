/* summary_json: a run's summary as one JSON object (cutdrive.h, cd_summary_write_json).
 * Non-finite values are written as null, never as nan. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cutdrive.h"

static void num(FILE *f, const char *key, double v, int last)
{
    fputs("  ", f);
    cd_json_write_string(f, key); /* machine B's keys carry the drivetrain's group names */
    if (isfinite(v))
        fprintf(f, ": %.10g%s\n", v, last ? "" : ",");
    else
        fprintf(f, ": null%s\n", last ? "" : ",");
}

void cd_json_write_string(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; s++) {
        if (*s == '"' || *s == '\\')
            fprintf(f, "\\%c", *s);
        else if ((unsigned char)*s < 0x20)
            fprintf(f, "\\u%04x", (unsigned)(unsigned char)*s);
        else
            fputc(*s, f);
    }
    fputc('"', f);
}

typedef struct summary_field {
    const char *key;
    double v;
} summary_field;

#define MAX_FIELDS (64 + CD_SUMMARY_MAX_EXTRA)

static size_t summary_fields(const cd_summary *s, summary_field *out)
{
    const summary_field fields[] = {
        {"t_end_s", s->t_end_s}, {"metrics_from_s", s->metrics_from_s},
        {"mean_motor_torque_Nm", s->mean_motor_torque_Nm}, {"peak_motor_torque_Nm", s->peak_motor_torque_Nm},
        {"min_motor_torque_Nm", s->min_motor_torque_Nm}, {"amplitude_motor_torque_Nm", s->amplitude_motor_torque_Nm},
        {"mean_rotor_speed_rad_s", s->mean_rotor_speed_rad_s}, {"amplitude_rotor_speed_rad_s", s->amplitude_rotor_speed_rad_s},
        {"mean_head_speed_rad_s", s->mean_head_speed_rad_s}, {"mean_rms_current_A", s->mean_rms_current_A},
        {"peak_rms_current_A", s->peak_rms_current_A}, {"peak_phase_current_A", s->peak_phase_current_A},
        {"mean_electrical_power_W", s->mean_electrical_power_W}, {"peak_electrical_power_W", s->peak_electrical_power_W},
        {"mean_mechanical_power_W", s->mean_mechanical_power_W}, {"peak_mechanical_power_W", s->peak_mechanical_power_W},
        {"mean_head_load_torque_Nm", s->mean_head_load_torque_Nm}, {"mean_inverter_frequency_Hz", s->mean_inverter_frequency_Hz},
        {"efficiency", s->efficiency}, {"specific_energy_kWh_m3", s->specific_energy_kWh_m3}, {"output_m3_h", s->output_m3_h},
        {"startup_time_s", s->startup_time_s}, {"startup_peak_motor_torque_Nm", s->startup_peak_motor_torque_Nm},
        {"startup_peak_phase_current_A", s->startup_peak_phase_current_A},
        {"mean_dc_link_power_W", s->mean_dc_link_power_W}, {"mean_inverter_power_W", s->mean_inverter_power_W},
        {"mean_copper_losses_W", s->mean_copper_losses_W}, {"mean_core_losses_W", s->mean_core_losses_W},
        {"mean_friction_losses_W", s->mean_friction_losses_W},
        {"energy_electrical_J", s->energy_electrical_J}, {"energy_inverter_J", s->energy_inverter_J},
        {"energy_copper_J", s->energy_copper_J},
        {"energy_airgap_J", s->energy_airgap_J}, {"energy_heads_J", s->energy_heads_J},
        {"energy_damping_J", s->energy_damping_J}, {"delta_kinetic_J", s->delta_kinetic_J},
        {"delta_spring_J", s->delta_spring_J}, {"delta_magnetic_J", s->delta_magnetic_J},
        {"energy_dc_link_J", s->energy_dc_link_J}, {"energy_core_J", s->energy_core_J},
        {"energy_friction_J", s->energy_friction_J}, {"energy_filter_J", s->energy_filter_J},
        {"delta_filter_J", s->delta_filter_J},
        {"steps", (double)s->steps}, {"rhs_evals", (double)s->rhs_evals}, {"lin_setups", (double)s->lin_setups},
        {"jac_evals", (double)s->jac_evals}, {"nonlin_iters", (double)s->nonlin_iters},
        {"nonlin_fails", (double)s->nonlin_fails}, {"err_test_fails", (double)s->err_test_fails},
        {"samples", (double)s->samples}, {"wall_s", s->wall_s}, {"solver_wall_s", s->solver_wall_s},
    };
    size_t n = sizeof fields / sizeof fields[0];
    for (size_t i = 0; i < n; i++)
        out[i] = fields[i];
    for (int i = 0; i < s->n_extra && i < CD_SUMMARY_MAX_EXTRA; i++) { /* the machine's own figures */
        out[n].key = s->extra[i].key;
        out[n++].v = s->extra[i].value;
    }
    return n;
}

int cd_summary_get(const cd_summary *s, const char *key, double *value)
{
    summary_field fields[MAX_FIELDS];
    size_t n = summary_fields(s, fields);
    for (size_t i = 0; i < n; i++)
        if (strcmp(fields[i].key, key) == 0) {
            *value = fields[i].v;
            return 0;
        }
    return -1;
}

int cd_summary_write_json(const cd_case *c, const cd_summary *s, FILE *f)
{
    char solver[256], drive[256];
    summary_field fields[MAX_FIELDS];
    size_t n_fields = summary_fields(s, fields);
    fprintf(f, "{\n  \"cutdrive_version\": \"%s\",\n  \"status\": \"%s\",\n  \"message\": ", cd_version(),
            cd_status_str((cd_status)s->status));
    cd_json_write_string(f, s->message);
    fprintf(f, ",\n  \"warning\": ");
    cd_json_write_string(f, s->warning);
    cd_case_solver_description(c, solver, sizeof solver);
    fprintf(f, ",\n  \"solver\": ");
    cd_json_write_string(f, solver);
    cd_case_drive_description(c, drive, sizeof drive);
    fprintf(f, ",\n  \"drive\": ");
    cd_json_write_string(f, drive);
    fprintf(f, ",\n");
    for (size_t i = 0; i < n_fields; i++)
        num(f, fields[i].key, fields[i].v, 0);
    fprintf(f, "  \"signals\": {\n");
    for (int i = 0; i < cd_case_n_signals(c); i++) {
        double mean = s->signal_mean ? s->signal_mean[i] : NAN;
        double mn = s->signal_min ? s->signal_min[i] : NAN, mx = s->signal_max ? s->signal_max[i] : NAN;
        char name[128];
        snprintf(name, sizeof name, "%s_%s", cd_case_signal_name(c, i), cd_case_signal_unit(c, i));
        fprintf(f, "    ");
        cd_json_write_string(f, name); /* element names may hold quotes and backslashes */
        fprintf(f, ": {");
        if (isfinite(mean) && isfinite(mn) && isfinite(mx))
            fprintf(f, "\"mean\": %.10g, \"min\": %.10g, \"max\": %.10g, \"amplitude\": %.10g}", mean, mn, mx, mx - mn);
        else
            fprintf(f, "\"mean\": null, \"min\": null, \"max\": null, \"amplitude\": null}");
        fprintf(f, "%s\n", i + 1 < cd_case_n_signals(c) ? "," : "");
    }
    fprintf(f, "  }\n}\n");
    return ferror(f) ? -1 : 0;
}

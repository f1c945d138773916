/* machine_b: the electro-hydraulic hybrid cutting drive of [B] (MODELS.md B1-B6): an electric
 * motor by its static characteristic (em_static.h) and a hydraulic motor fed by the walking
 * unit's pump (hydraulics.h) drive sun 1 through coupler 1 and the 1.55 coupling gear; two
 * planetary stages (planetary.h) drive the head, loaded through head_load.h: pick by pick, a
 * prescribed profile, or both. [drive] hm = off gives the "traditional" drive: the same
 * machine with the HM, its coupling gear pinion and its hydraulics left out.
 *
 * Sections: [drive] hm = on|off, em = DOF, hm_dof = DOF, head = DOF; [electric motor]; [pump],
 * [hydraulic motor], [displacement control]; [cutting] + [rock] and/or [load profile]; the
 * drivetrain's sections.
 * State vector: [drivetrain (2 n_dof) | hydraulics (7, hybrid only) | feed speed (pick load only)].
 * Signals: the fixed ones below, then the load in every drivetrain element (force_<mesh> N,
 * torque_<shaft> N m), then every DOF's speed (speed_<DOF>).
 */
#ifndef CUTDRIVE_MACHINE_B_H
#define CUTDRIVE_MACHINE_B_H

#include "drivetrain.h"
#include "em_static.h"
#include "head_load.h"
#include "hydraulics.h"
#include "machine.h"
#include "params.h"

typedef enum {
    CD_B_EM_TORQUE, CD_B_EM_SPEED, CD_B_EM_POWER, CD_B_EM_CURRENT, CD_B_EM_INPUT_POWER,
    CD_B_HM_TORQUE, CD_B_HM_SPEED, CD_B_HM_POWER, CD_B_HM_PRESSURE, CD_B_PUMP_PRESSURE,
    CD_B_PUMP_FLOW, CD_B_HM_FLOW, CD_B_PUMP_STROKE, CD_B_HM_DISPLACEMENT, CD_B_MODE,
    CD_B_TOTAL_POWER, CD_B_COUPLER_TORQUE, CD_B_HEAD_LOAD, CD_B_HEAD_SPEED, CD_B_HEAD_POWER,
    CD_B_DAMPING_POWER, CD_B_KINETIC_ENERGY, CD_B_SPRING_ENERGY, CD_B_ENGAGED_PICKS, CD_B_COMPRESSION_ENERGY,
    CD_B_N_FIXED
} cd_signal_b;

/* exactly integrated power flows of machine B; the hydraulic ones (pump, throttling, leakage)
 * close the circuit's balance with the HM's work and the oil's compression energy (hydraulics.h) */
enum { CD_B_Q_EM_INPUT, CD_B_Q_EM, CD_B_Q_HM, CD_B_Q_HEADS, CD_B_Q_DAMPING, CD_B_Q_PUMP, CD_B_Q_THROTTLING,
       CD_B_Q_LEAKAGE, CD_B_N_QUAD };

typedef struct cd_machine_b {
    cd_drivetrain dt;
    cd_em_static em;
    cd_hydraulics hyd;
    cd_head_load load;  /* the load on the head: picks, or a profile, or both */
    int hybrid;
    int em_dof, hm_dof, head_dof, coupler_element;
    int n_states, off_hyd, off_feed, n_signals;
    char (*state_name)[48];
    const char **state_unit;
    char (*signal_name)[48];
    const char **signal_unit;
    double *delta, *rate;
} cd_machine_b;

int cd_machine_b_build(cd_machine_b *m, cd_params *p, char *err, size_t errlen);
void cd_machine_b_free(cd_machine_b *m);
void cd_machine_b_initial_state(const cd_machine_b *m, double *y);
int cd_machine_b_atol(const cd_machine_b *m, cd_params *p, double *atol, char *err, size_t errlen);
int cd_machine_b_rhs(double t, const double *y, double *ydot, void *self);
int cd_machine_b_jac(double t, const double *y, const double *ydot, double *jac, int ld, void *self);
int cd_machine_b_exact_powers(double t, const double *y, double *p, void *self);
void cd_machine_b_begin_run(cd_machine_b *m, const double *y0);
double cd_machine_b_next_event(const cd_machine_b *m, double t);
int cd_machine_b_event(cd_machine_b *m, double t, const double *y);
/* Marks the start of cutting at state y (records the head angle). */
void cd_machine_b_start_cutting(cd_machine_b *m, const double *y);
/* The head's angle turned since cutting started, rad (0 before the cut). */
double cd_machine_b_heads_turned(const cd_machine_b *m, const double *y);
void cd_machine_b_signals(cd_machine_b *m, double t, const double *y, double *sig);

#endif

/* machine_a: the R-130 inverter-fed cutting drive assembled from its parts (MODELS.md A1-A5):
 * drivetrain network, double-cage motor on the input DOF, inverter (averaged or switching
 * SVPWM) with its output filter and control, and its head load (head_load.h: pick by pick, plus
 * any prescribed profile or step).
 * Owns the state layout, the right-hand side, its Jacobian, the input events and the signals.
 *
 * State vector: [drivetrain (2 n_dof) | motor fluxes (6) | feed speeds of the heads (pick load) |
 *                voltage-vector angle | output filter (0, 2 or 4) | control (0, 2 or 4)].
 * The motor runs in the frame of the inverter's reference voltage vector (angle theta, a state,
 * theta' = 2 pi f): in the averaged mode its voltage is (U, 0) there; in the switching mode the
 * inverter's space vector is turned into that frame, so the fluxes stay slowly varying.
 *
 * Input events (cd_machine_a_next_event / cd_machine_a_event): the end of the frequency ramp,
 * the head load's (start of cutting, the jumps of a step), and in the switching mode every switching edge and
 * carrier period start. The run integrates up to each one exactly and never steps across it.
 */
#ifndef CUTDRIVE_MACHINE_A_H
#define CUTDRIVE_MACHINE_A_H

#include "drive_control.h"
#include "drivetrain.h"
#include "head_load.h"
#include "inverter.h"
#include "machine.h"
#include "motor_dq.h"
#include "output_filter.h"
#include "params.h"
#include "svpwm.h"

/* Output signals, in this order; then one torque per drivetrain element. */
typedef enum {
    CD_SIG_FREQUENCY,        /* realised inverter output frequency, Hz */
    CD_SIG_MOTOR_TORQUE,     /* torque in the motor shaft element (MK), N m */
    CD_SIG_EM_TORQUE,        /* electromagnetic torque Me, N m */
    CD_SIG_ROTOR_SPEED,      /* rad/s */
    CD_SIG_HEAD_SPEED,       /* mean of the heads, rad/s */
    CD_SIG_HEAD_LOAD,        /* sum of the head load torques, N m */
    CD_SIG_UA, CD_SIG_UB, CD_SIG_UC, /* phase voltages at the motor terminals, V */
    CD_SIG_IA, CD_SIG_IB, CD_SIG_IC, /* phase currents at the motor terminals, A */
    CD_SIG_CURRENT_AMPLITUDE, /* terminal current space-vector magnitude = phase current envelope, A */
    CD_SIG_ELECTRICAL_POWER, /* sum u i at the motor terminals, W */
    CD_SIG_MECHANICAL_POWER, /* shaft power: motor shaft torque x rotor speed, W */
    CD_SIG_AIRGAP_POWER,     /* Me x rotor speed, W */
    CD_SIG_HEAD_POWER,       /* work rate on the heads, W */
    CD_SIG_COPPER_LOSSES,    /* W */
    CD_SIG_DAMPING_POWER,    /* drivetrain dampers and bearing losses, W */
    CD_SIG_KINETIC_ENERGY,   /* J */
    CD_SIG_SPRING_ENERGY,    /* J */
    CD_SIG_MAGNETIC_ENERGY,  /* J */
    CD_SIG_ENGAGED_PICKS,
    CD_SIG_INV_UA, CD_SIG_INV_UB, CD_SIG_INV_UC, /* inverter output phase voltages (before the filter), V */
    CD_SIG_INVERTER_POWER,   /* sum u i at the inverter output (the terminal power behind a
                                first-order filter, which has no power of its own), W */
    CD_SIG_HEAD_SPEED_SET,   /* the speed loop's set value, rad/s */
    CD_SIG_PID_CORRECTION,   /* Hz added by the speed loop */
    CD_SIG_LIMIT_REDUCTION,  /* Hz taken off by the current limit */
    CD_SIG_LIMIT_CURRENT,    /* filtered RMS current the limit watches (unfiltered |i|/sqrt2 when off), A */
    CD_SIG_DC_LINK_POWER,    /* u_dc i_dc of the switching inverter (the inverter power otherwise), W */
    CD_SIG_CORE_LOSSES,      /* iron losses (the core-loss shunt), W */
    CD_SIG_FRICTION_LOSSES,  /* motor friction and windage, W */
    CD_SIG_FILTER_LOSSES,    /* LC filter resistances, W */
    CD_SIG_FILTER_ENERGY,    /* energy stored in the LC filter, J */
    CD_SIG_STALL_TIME,       /* how long the drive has been stalled (the trip's timer), s */
    CD_SIG_N_FIXED
} cd_signal_id;

/* Power flows of the energy bookkeeping. The electrical ones, CD_N_EXACT_POWERS of them, are
 * integrated exactly during a run (cd_machine_a_exact_powers is the solver's quadrature): in the
 * switching mode they carry the carrier's ripple, which no output grid can sample. The
 * mechanical ones are smooth (the rotor's inertia filters the ripple) and are integrated on the
 * output grid. */
enum {
    CD_POWER_ELECTRICAL, /* motor terminals, sum u i */
    CD_POWER_INVERTER,   /* inverter output */
    CD_POWER_DC_LINK,    /* DC link u_dc i_dc (switching mode; the inverter output otherwise) */
    CD_POWER_COPPER,     /* motor resistive losses (stator, both cages; stray load in Rs) */
    CD_POWER_CORE,       /* motor iron losses */
    CD_POWER_FRICTION,   /* motor friction and windage */
    CD_POWER_FILTER,     /* LC filter resistive losses */
    CD_POWER_AIRGAP,     /* Me x rotor speed */
    CD_N_EXACT_POWERS,
    CD_POWER_HEADS = CD_N_EXACT_POWERS, CD_POWER_DAMPING,
    CD_N_POWERS
};

/* Switching-mode state of the modulator during a run. */
typedef struct cd_pwm_state {
    long period;            /* current carrier period */
    cd_svpwm_period plan;   /* its switching sequence */
    int seg;                /* current segment of plan */
    double seg_t0, seg_t1;  /* s, segment start and end */
    double v_ab[2];         /* inverter space vector of the segment, V */
    double uf0_ab[2];       /* first-order filter output at seg_t0 (stationary frame), V */
} cd_pwm_state;

typedef struct cd_machine_a {
    cd_drivetrain dt;
    cd_motor_params motor;
    cd_inverter inv;
    cd_inverter inv_case;         /* the inverter as the case gives it: each run starts from it
                                     (a co-simulation's new reference retargets inv's ramp) */
    cd_input_def f_ref_input;     /* the set frequency as an input, within [f_min, f_max] */
    cd_output_filter filter;
    cd_drive_control control;
    cd_head_load load;            /* the loads on the heads: picks, steps, profiles */
    int shaft_element;            /* element whose torque is "motor shaft torque" */
    int head_dof[CD_MAX_HEADS];
    int n_states, off_motor, off_feed, off_angle, off_filter, off_control, n_signals;
    double head_per_rotor;        /* rigid-body head speed per input speed state */
    int switching;                /* inv.mode == svpwm */
    int analytic_filter;          /* switching first-order filter: exact exponential, no states */
    int restart_on_edge;          /* the right-hand side jumps at a switching edge */
    cd_pwm_state pwm;
    double slow_since, fmin_since; /* s, since when the head is below its trip speed, and the
                                      limit holds f_min; NaN while not */
    char (*state_name)[48];
    const char **state_unit;
    char (*signal_name)[48];
    const char **signal_unit;
    double *delta, *rate; /* workspace: element deflections and rates (signals) */
    double *work;         /* workspace: 3 n_states (difference-quotient columns) */
} cd_machine_a;

int cd_machine_a_build(cd_machine_a *m, cd_params *p, char *err, size_t errlen);
void cd_machine_a_free(cd_machine_a *m);
void cd_machine_a_initial_state(const cd_machine_a *m, double *y);
/* Absolute tolerances per state from [solver] atol_* keys (angle, twist, speed, flux, ...). */
int cd_machine_a_atol(const cd_machine_a *m, cd_params *p, double *atol, char *err, size_t errlen);
int cd_machine_a_rhs(double t, const double *y, double *ydot, void *self);
int cd_machine_a_jac(double t, const double *y, const double *ydot, double *jac, int ld, void *self);

/* The exactly integrated power flows p[CD_N_EXACT_POWERS] at (t, y), W (cd_ode.quad). */
int cd_machine_a_exact_powers(double t, const double *y, double *p, void *self);

/* Run bookkeeping: begin_run at t = 0 with the initial state; next_event gives the next input
 * event after t (INFINITY when none); event handles every event at t (within 1e-12 s) and
 * returns CD_EVENT_* flags. */
void cd_machine_a_begin_run(cd_machine_a *m, const double *y0);
double cd_machine_a_next_event(const cd_machine_a *m, double t);
int cd_machine_a_event(cd_machine_a *m, double t, const double *y);
/* The inverter's stall protection (MODELS.md A3), on each output sample's signals sig: the
 * drive is stalled while the current limit holds the frequency at f_min, or while the head
 * turns below [trip] speed_fraction of its set speed; stalled for [trip] time_s it trips.
 * Returns 1 with the reason in why when it trips at t. */
int cd_machine_a_check_trip(cd_machine_a *m, double t, const double *sig, char *why, size_t whylen);
/* Marks the start of cutting at state y (records the head angles). */
void cd_machine_a_start_cutting(cd_machine_a *m, const double *y);
/* The heads' mean angle turned since cutting started, rad (0 before the cut). */
double cd_machine_a_heads_turned(const cd_machine_a *m, const double *y);
/* The co-simulation inputs: inverter.f_ref_Hz, then the head load's (head_load.h). */
int cd_machine_a_n_inputs(const cd_machine_a *m);
const cd_input_def *cd_machine_a_input(const cd_machine_a *m, int i);
double cd_machine_a_get_input(const cd_machine_a *m, int i);
int cd_machine_a_set_input(cd_machine_a *m, int i, double value, double t);
/* All signals at (t, y) into sig[n_signals]. */
void cd_machine_a_signals(cd_machine_a *m, double t, const double *y, double *sig);

#endif

/* coupling_input: a quantity another program may set while a run is under way (co-simulation:
 * the FMU of `cutdrive export-fmu`, fmu/). A machine and its head load list theirs (machine.h,
 * head_load.h); the case numbers them (cd_case_n_inputs in cutdrive.h). An input that carries a
 * parameter's --set key (rock.rc_MPa) starts at that parameter's value; one that no parameter
 * carries (head.torque_Nm) starts at 0. A new value holds from the moment it is set until the
 * next: the run restarts its integrator there, as at any other jump of the inputs.
 */
#ifndef CUTDRIVE_COUPLING_INPUT_H
#define CUTDRIVE_COUPLING_INPUT_H

typedef struct cd_input_def {
    const char *name;        /* "rock.rc_MPa": a parameter's --set key, or its own name */
    const char *unit;        /* as the trace writes units: "MPa", "m/s", "Nm", "Hz" */
    const char *description; /* one line, for the model description */
    double min, max;         /* the values it takes; others are refused */
} cd_input_def;

#endif

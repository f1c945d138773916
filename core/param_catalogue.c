/* param_catalogue: the meaning of every parameter key (see param_catalogue.h). Read the reader
 * beside each group (named in its comment) when a line here seems wrong: the code is the
 * definition, this table its one-line summary. */
#include "param_catalogue.h"

#include <string.h>

static const cd_param_doc catalogue[] = {
    /* machine.c */
    {"machine", "kind", "word", "the machine: inverter (machine A, an inverter-fed induction motor) | hybrid (machine B, electric + hydraulic motor)", "A, B"},

    /* drivetrain_load.c, machine_a.c, machine_b.c */
    {"drivetrain", "input", "name", "the DOF the motor drives (an [inertia NAME])", "A1, B1"},
    {"drivetrain", "motor_shaft_element", "name", "the element whose torque is the motor shaft torque (machine B: the EM's coupler)", "A5, B1"},
    {"drivetrain", "coordinates", "word", "physical (every DOF its own angle) | referred (every DOF referred to the motor shaft, as [A] writes it)", "A1"},
    {"inertia *", "J_kg_m2", "kg m^2", "moment of inertia of the DOF NAME", "A1, B1"},
    {"inertia *", "c_ground_Nms_per_rad", "N m s/rad", "viscous loss of the DOF to the housing (bearings, churning)", "A1"},
    {"shaft *", "between", "name", "the two DOFs the shaft or coupling joins, 'A, B'", "A1, B1"},
    {"shaft *", "params", "name", "a section holding this element's k and c instead (machine B: coupler1)", "B6"},
    {"shaft *", "k_Nm_per_rad", "N m/rad", "torsional stiffness", "A1, B1"},
    {"shaft *", "c_Nms_per_rad", "N m s/rad", "torsional damping", "A1, B1"},
    {"mesh *", "from", "name", "the driving wheel's DOF", "A1"},
    {"mesh *", "to", "name", "the driven wheel's DOF", "A1"},
    {"mesh *", "ratio", "-", "speed ratio w_from / w_to (the ratios around a closed loop multiply to one)", "A1"},
    {"mesh *", "params", "name", "a section holding this mesh's k and c instead", ""},
    {"mesh *", "k_Nm_per_rad", "N m/rad", "mesh stiffness referred to the driven wheel", "A1"},
    {"mesh *", "c_Nms_per_rad", "N m s/rad", "mesh damping referred to the driven wheel", "A1"},
    {"linear *", "terms", "name", "the deflection as DOF:coefficient, ... (delta = sum a_k phi_k)", "A1"},
    {"linear *", "params", "name", "a section holding this element's k and c instead", ""},
    {"linear *", "k", "N/m or N m/rad", "stiffness, in the unit the coefficients give (m: N/m, 1: N m/rad)", "A1"},
    {"linear *", "c", "N s/m or N m s/rad", "damping, in the unit the coefficients give", "A1"},
    {"coupler1", "k_Nm_per_rad", "N m/rad", "stiffness of machine B's EM coupler (the shaft with params = coupler1)", "B6"},
    {"coupler1", "c_Nms_per_rad", "N m s/rad", "damping of machine B's EM coupler", "B6"},

    /* planetary.c */
    {"mesh", "model", "word", "every planetary mesh: mean (the mean stiffness) | tvms (the time-varying law)", "B2"},
    {"planetary *", "sun", "name", "the sun's DOF (the stage's input)", "B2"},
    {"planetary *", "carrier", "name", "the carrier's DOF (the stage's output)", "B2"},
    {"planetary *", "ring", "name", "the ring's DOF; absent: the ring is fixed", "B2"},
    {"planetary *", "planets", "-", "number of planets, 1..8 (one DOF each)", "B2, B6"},
    {"planetary *", "z_sun", "-", "teeth of the sun", "B6"},
    {"planetary *", "z_planet", "-", "teeth of a planet", "B6"},
    {"planetary *", "z_ring", "-", "teeth of the ring (z_sun + 2 z_planet); stage ratio 1 + z_ring / z_sun", "B1, B6"},
    {"planetary *", "module_mm", "mm", "gear module", "B6"},
    {"planetary *", "pressure_angle_deg", "deg", "pressure angle (base radius = pitch radius x cos)", "B6"},
    {"planetary *", "planet_J_kg_m2", "kg m^2", "a planet's moment of inertia about its own axis", "B2"},
    {"planetary *", "planet_mass_kg", "kg", "a planet's mass (its orbit adds n m r_c^2 to the carrier)", "B2"},
    {"planetary *", "stiffness", "word", "mean | tvms for this stage's meshes (default: [mesh] model)", "B2"},
    {"planetary *", "sp_stiffness", "word", "mean | tvms for the sun-planet meshes (default: the stage's)", "B2"},
    {"planetary *", "rp_stiffness", "word", "mean | tvms for the ring-planet meshes (default: the stage's)", "B2"},
    {"planetary *", "sp_k_N_per_m", "N/m", "mean sun-planet mesh stiffness along the line of action", "B2, B6"},
    {"planetary *", "sp_eps", "-", "sun-planet contact ratio eps_alpha, in (1, 2) (time-varying law)", "B2, B6"},
    {"planetary *", "sp_k1_N_per_m", "N/m", "sun-planet two-pair stiffness k1 (time-varying law)", "B2, B6"},
    {"planetary *", "sp_k2_N_per_m", "N/m", "sun-planet single-pair stiffness k2 (time-varying law)", "B2, B6"},
    {"planetary *", "sp_c_Ns_per_m", "N s/m", "sun-planet mesh damping as given (absent: from sp_damping_ratio)", "B2, B6"},
    {"planetary *", "sp_damping_ratio", "-", "sun-planet mesh damping ratio xi_g of B2's formula", "B2"},
    {"planetary *", "rp_k_N_per_m", "N/m", "mean ring-planet mesh stiffness along the line of action", "B2, B6"},
    {"planetary *", "rp_eps", "-", "ring-planet contact ratio eps_alpha, in (1, 2) (time-varying law)", "B2, B6"},
    {"planetary *", "rp_k1_N_per_m", "N/m", "ring-planet two-pair stiffness k1 (time-varying law)", "B2, B6"},
    {"planetary *", "rp_k2_N_per_m", "N/m", "ring-planet single-pair stiffness k2 (time-varying law)", "B2, B6"},
    {"planetary *", "rp_c_Ns_per_m", "N s/m", "ring-planet mesh damping as given (absent: from rp_damping_ratio)", "B2"},
    {"planetary *", "rp_damping_ratio", "-", "ring-planet mesh damping ratio xi_g of B2's formula", "B2"},
    {"planetary *", "tvms_smoothing", "-", "a tooth pair's hand-over spread over this fraction of a mesh cycle", "B2"},
    {"planetary *", "rp_phase", "mesh cycles", "phase of the ring-planet meshes against the sun-planet meshes", "B2"},

    /* motor_dq.c */
    {"motor", "pole_pairs", "-", "pole pairs p (electrical angle = p x mechanical angle)", "A2"},
    {"motor", "rs_ohm", "ohm", "stator resistance Rs (carries the stray-load loss)", "A2"},
    {"motor", "ls_H", "H", "stator leakage inductance Ls", "A2"},
    {"motor", "m_H", "H", "mutual (magnetising) inductance M", "A2"},
    {"motor", "rw1_ohm", "ohm", "resistance Rw1 of cage 1 (inner: low resistance, high leakage)", "A2"},
    {"motor", "lw1_H", "H", "leakage inductance Lw1 of cage 1", "A2"},
    {"motor", "rw2_ohm", "ohm", "resistance Rw2 of cage 2 (outer)", "A2"},
    {"motor", "lw2_H", "H", "leakage inductance Lw2 of cage 2", "A2"},
    {"motor", "gc_S", "S", "core-loss conductance per phase at the terminals at the rated frequency (iron)", "A2"},
    {"motor", "core_hysteresis_share", "-", "hysteresis part a of the iron loss at the rated frequency (the rest is eddy current)", "A2"},
    {"motor", "friction_torque_Nm", "N m", "friction and windage torque on the rotor at the rated speed", "A2"},
    {"motor", "windage_share", "-", "part of the friction torque that grows with the speed squared (windage)", "A2"},
    {"motor", "ls_sat_share", "-", "saturable share k of the stator leakage (tooth tips): Ls falls towards (1 - k) Ls above its knee; 0 = linear (motor_saturation.h)", "A2"},
    {"motor", "ls_sat_knee_A", "A", "RMS stator current above which the stator leakage saturates (needed with ls_sat_share > 0)", "A2"},
    {"motor", "lw1_sat_share", "-", "saturable share of cage 1's leakage, as ls_sat_share", "A2"},
    {"motor", "lw1_sat_knee_A", "A", "RMS cage-1 current (referred to the stator) above which its leakage saturates", "A2"},
    {"motor", "lw2_sat_share", "-", "saturable share of cage 2's leakage (the outer cage's slot bridges), as ls_sat_share", "A2"},
    {"motor", "lw2_sat_knee_A", "A", "RMS cage-2 current (referred to the stator) above which its leakage saturates", "A2"},
    {"motor", "m_sat_coeff", "-", "main-flux saturation c: M = M_u / (1 + c (psi/psi_knee - 1)^2) above the knee; 0 = linear", "A2"},
    {"motor", "m_sat_knee_Wb", "Wb", "RMS magnetising flux linkage |E| / w above which M saturates (needed with m_sat_coeff > 0)", "A2"},
    {"motor rating", "rated_power_W", "W", "rated shaft power Pn", "A2"},
    {"motor rating", "rated_torque_Nm", "N m", "rated torque Mn", "A2"},
    {"motor rating", "rated_speed_rad_s", "rad/s", "rated rotor speed", "A2"},
    {"motor rating", "rated_current_A", "A", "rated RMS phase current (the current limit's default is twice it)", "A2, A3"},
    {"motor rating", "rated_phase_voltage_peak_V", "V", "rated phase-voltage peak (the U/f law's default top)", "A2, A3"},
    {"motor rating", "rated_frequency_Hz", "Hz", "rated frequency fn", "A2"},
    {"motor rating", "breakdown_torque_Nm", "N m", "breakdown torque MK", "A2"},

    /* inverter.c */
    {"inverter", "mode", "word", "averaged (the reference vector applied continuously: fast) | svpwm (switching space-vector PWM)", "A3"},
    {"inverter", "f_ref_Hz", "Hz", "set output frequency, f_ref = fn w_Gref / w_Gn", "A3"},
    {"inverter", "f_start_Hz", "Hz", "switch-on frequency the start-up ramp begins at", "A3"},
    {"inverter", "ramp_rate_Hz_s", "Hz/s", "rate of the frequency ramp from f_start to f_ref", "A3"},
    {"inverter", "f_rated_Hz", "Hz", "frequency of the U/f law's rated point (default: the motor's)", "A3"},
    {"inverter", "u_rated_V", "V", "phase-voltage peak at f_rated and above (default: the motor's)", "A3"},
    {"inverter", "u_boost_V", "V", "phase-voltage peak of the U/f law at 0 Hz (low-speed boost)", "A3"},
    {"inverter", "f_min_Hz", "Hz", "lowest output frequency (the current limit's floor)", "A3"},
    {"inverter", "f_max_Hz", "Hz", "highest output frequency", "A3"},
    {"inverter", "pwm_frequency_Hz", "Hz", "carrier frequency of the switching inverter", "A3"},
    {"inverter", "min_pulse_s", "s", "shortest switching pulse the modulator emits", "A3"},
    {"inverter", "u_dc_V", "V", "DC-link voltage (linear SVPWM reaches u_dc / sqrt 3 phase peak)", "A3"},

    /* output_filter.c */
    {"output filter", "kind", "word", "none | first_order (an inertial smoother with no power of its own) | lc", "A3"},
    {"output filter", "tau_s", "s", "time constant of the first-order filter", "A3"},
    {"output filter", "inductance_H", "H", "series inductance of the LC filter, per phase", "A3"},
    {"output filter", "inductor_resistance_ohm", "ohm", "resistance of the LC filter's inductor", "A3"},
    {"output filter", "capacitance_F", "F", "shunt capacitance of the LC filter, per phase", "A3"},
    {"output filter", "damping_resistance_ohm", "ohm", "damping resistor in series with the LC filter's capacitor", "A3"},

    /* drive_control.c */
    {"speed control", "mode", "word", "open_loop | pid (a PID on the head speed trims the frequency under load)", "A3"},
    {"speed control", "feedback", "word", "motor (the encoder's speed scaled by the gear ratio) | head (the head's own speed)", "A3"},
    {"speed control", "kp_Hz_per_rad_s", "Hz/(rad/s)", "proportional gain: Hz of frequency per rad/s of head-speed error", "A3"},
    {"speed control", "ki_Hz_per_rad", "Hz/rad", "integral gain", "A3"},
    {"speed control", "kd_Hz_s_per_rad", "Hz s/rad", "derivative gain", "A3"},
    {"speed control", "derivative_filter_s", "s", "time constant of the derivative's first-order lag", "A3"},
    {"speed control", "output_min_Hz", "Hz", "most the loop may take off f_ref (a negative number)", "A3"},
    {"speed control", "output_max_Hz", "Hz", "most the loop may add to f_ref", "A3"},
    {"speed control", "tracking_s", "s", "anti-windup tracking time (default: the integral time kp / ki)", "A3"},
    {"speed control", "head_speed_at_rated_frequency_rad_s", "rad/s", "head speed w_Gn at the rated frequency: the set speed is w_Gn f_ref / f_rated", "A3"},
    {"current limit", "enabled", "word", "on | off: stall prevention lowers the frequency while the current is over its limit", "A3"},
    {"current limit", "limit_A", "A", "RMS current limit (default: twice the rated current)", "A3"},
    {"current limit", "gain_Hz_s", "Hz/s", "frequency reduction rate per unit of relative overcurrent", "A3"},
    {"current limit", "max_reduction", "-", "largest share of the frequency the limit may take off", "A3"},
    {"current limit", "filter_s", "s", "averaging time of the current the limit watches", "A3"},
    {"current limit", "recovery_Hz_s", "Hz/s", "rate at which the frequency is given back (default: the ramp rate)", "A3"},
    {"trip", "enabled", "word", "on | off: a stalled drive trips and the run ends with status tripped", "A3"},
    {"trip", "time_s", "s", "how long a stall condition must hold before the drive trips", "A3"},
    {"trip", "speed_fraction", "-", "a head below this fraction of its set speed counts as stalled", "A3"},

    /* cutting_load.c */
    {"cutting", "heads", "name", "the heads' DOFs, in the order of the lacing's head column", "A4, B5"},
    {"cutting", "lacing", "file", "the head lacing, CSV: head, line_mm, radius_mm, angle_deg per pick", "A4"},
    {"cutting", "contact_strength_per_rc", "-", "contact strength p_k over compressive strength Rc (the calibrated relation)", "A4, B5"},
    {"cutting", "k_type", "-", "pick type coefficient k_T", "B5"},
    {"cutting", "k_geometry", "-", "pick geometry coefficient k_g", "B5"},
    {"cutting", "k_angle", "-", "pick angle coefficient k_y", "B5"},
    {"cutting", "dull_area_mm2", "mm^2", "projected wear (dull) area S_d of a pick", "B5"},
    {"cutting", "web_m", "m", "web z: how deep the head is sumped into the face", "A4"},
    {"cutting", "layer_height_m", "m", "height h of the cut layer along the head's axis", "A4"},
    {"cutting", "layer_start_mm", "mm", "cutting line where the layer begins, from the head's outer face", "A4"},
    {"cutting", "slew_speed_m_s", "m/s", "boom slewing speed v_OW (sets the chip thickness)", "A4, B5"},
    {"cutting", "start_s", "s", "time cutting starts", "A4"},
    {"cutting", "feed_filter_s", "s", "averaging time of the head speed that sets the chip thickness", "A4"},
    {"cutting", "max_chip_mm", "mm", "thickest chip a pick can take (its reach out of the holder)", "A4"},
    {"cutting", "stall_speed_rad_s", "rad/s", "head speed below which the pick forces fade out (a stalled head is held)", "A4"},
    {"cutting", "strength_cv", "-", "pass-to-pass coefficient of variation of the rock strength (log-normal)", "A4"},
    {"cutting", "seed", "-", "seed of the rock-strength scatter (a whole number)", "A4"},
    {"cutting", "entry_ramp_deg", "deg", "angle over which a pick's force builds up as it bites in", "A4"},
    {"cutting", "exit_ramp_deg", "deg", "angle over which a pick's force falls as the chip breaks out", "A4"},
    {"rock", "rc_MPa", "MPa", "mean compressive strength Rc (give rc or f)", "A4"},
    {"rock", "f", "-", "Protodyakonov hardness f, Rc = 10 f MPa (give rc or f)", "A4, B6"},

    /* load_profile.c */
    {"load profile", "kind", "word", "step | csv: a prescribed head torque, added to any pick load", "B6"},
    {"load profile", "initial_Nm", "N m", "step: total head torque before at_s", "B6"},
    {"load profile", "final_Nm", "N m", "step: total head torque from at_s", "B6"},
    {"load profile", "at_s", "s", "step: time of the step", "B6"},
    {"load profile", "end_s", "s", "step: time the torque returns to initial_Nm (default: never)", ""},
    {"load profile", "file", "file", "csv: the torque history, columns t_s, torque_Nm", ""},
    {"load profile", "heads", "name", "the heads it acts on (default: the pick load's, else the machine's head)", ""},
    {"load profile", "stall_speed_rad_s", "rad/s", "head speed below which the prescribed torque fades out", ""},
    {"load step", "head_torque_Nm", "N m", "the older [load step]: total head torque from start_s (a step from 0)", ""},
    {"load step", "start_s", "s", "time of the step", ""},
    {"load step", "end_s", "s", "time the torque returns to 0 (default: never)", ""},
    {"load step", "heads", "name", "the heads it acts on (default: the pick load's)", ""},
    {"load step", "stall_speed_rad_s", "rad/s", "head speed below which the prescribed torque fades out", ""},

    /* case.c */
    {"run", "duration_s", "s", "simulated time, from rest (one of duration_s, [cutting] revolutions, [cutting] volume_m3 ends the run)", "A5"},
    {"cutting", "revolutions", "rev", "ends the run when the heads have turned this much since the cut started (equal work)", "A5"},
    {"cutting", "volume_m3", "m^3", "ends the run when the cut (cut rate x time cutting) reaches this volume (equal work)", "A5"},
    {"run", "max_duration_s", "s", "a run that ends on revolutions fails if they are not turned by then (default 3600)", "A5"},
    {"run", "sample_interval_s", "s", "output grid of the metrics and the trace", "A5"},
    {"run", "startup_speed_tolerance", "-", "start-up ends when the head is within this fraction of its set speed", "A5"},
    {"run", "metrics_from_s", "s", "start of the window of means, peaks and amplitudes (default: the start of cutting, or 0)", "A5"},
    {"checks", "energy_balance_tol", "-", "largest accepted energy imbalance of the drivetrain, a fraction (else a warning)", ""},
    {"checks", "stall_head_speed_rad_s", "rad/s", "a cutting head whose mean speed is below this has stalled (a warning)", ""},

    /* replicates.c: a case's (or a study's) runs over many rocks */
    {"uncertainty", "replicates", "-", "runs over seeds [cutting] seed + 0 .. N-1, each figure then its statistics (default 1)", "A4"},
    {"uncertainty", "until", "name", "sequential instead: replicate until the ci95 of this summary key is narrow enough", "A4"},
    {"uncertainty", "relative_ci95", "-", "with until: stop once the ci95 half-width is at most this fraction of the mean", "A4"},
    {"uncertainty", "min_replicates", "-", "with until: the first round of replicates (default 5)", "A4"},
    {"uncertainty", "max_replicates", "-", "with until: the most replicates (default 64)", "A4"},
    {"uncertainty", "batch", "-", "with until: the replicates of each further round (default min_replicates)", "A4"},

    /* solver.c, case.c, machine_a.c, machine_b.c */
    {"solver", "method", "word", "bdf | adams (CVODE's multistep methods) | esdirk (an L-stable diagonally implicit Runge-Kutta method of ARKODE, esdirk_table)", ""},
    {"solver", "max_order", "-", "highest order of bdf or adams", ""},
    {"solver", "esdirk_table", "word", "ARKODE's table for esdirk, its name without ARKODE_ (default ESDIRK547L2SA2_7_4_5, order 5 with an order-4 error estimate; any L-stable DIRK table of ARKODE 5.4 of order 3 to 5)", ""},
    {"solver", "rtol", "-", "relative tolerance", ""},
    {"solver", "atol_energy_J", "J", "absolute tolerance of the energy integrals where they are pulse trains", ""},
    {"solver", "linear_solver", "word", "sparse (LU on the Newton matrix's pattern, default) | dense (the project's dense LU) | sundials_dense | band", ""},
    {"solver", "jacobian", "word", "analytic | difference (difference quotients)", ""},
    {"solver", "max_steps", "-", "most solver steps between two output samples", ""},
    {"solver", "step_budget", "-", "most solver steps in the run, 0: none (default: 2e6 per simulated second, at least 2e6)", ""},
    {"solver", "wall_budget_s", "s", "most wall time of the run, 0: none", ""},
    {"solver", "newton_tolerance", "-", "Newton's convergence test as a share of the local error test, below 1 (bdf and adams; default: CVODE's 0.1)", ""},
    {"solver", "hmax_s", "s", "largest step, 0: none", ""},
    {"solver", "hmin_s", "s", "smallest step, 0: none", ""},
    {"solver", "band_width", "-", "half bandwidth of the band linear solver", ""},
    {"solver", "setup_every_steps", "-", "most steps between two set-ups of the Newton matrix (I - gamma J and its LU), 0: CVODE's 20", ""},
    {"solver", "steps_per_ramp", "-", "the step while cutting is at most the shortest pick-force ramp over this", "A4"},
    {"solver", "atol_angle_rad", "rad", "absolute tolerance of the input angle", ""},
    {"solver", "atol_twist_rad", "rad", "absolute tolerance of the twists", ""},
    {"solver", "atol_speed_rad_s", "rad/s", "absolute tolerance of the speeds", ""},
    {"solver", "atol_flux_Wb", "Wb", "absolute tolerance of the motor fluxes (machine A)", "A2"},
    {"solver", "atol_voltage_V", "V", "absolute tolerance of the output filter's voltages (machine A)", "A3"},
    {"solver", "atol_current_A", "A", "absolute tolerance of the output filter's currents (machine A)", "A3"},
    {"solver", "atol_pressure_Pa", "Pa", "absolute tolerance of the hydraulic pressures (machine B)", "B4"},

    /* machine_b.c */
    {"drive", "hm", "word", "on (the hybrid drive: EM and HM) | off (the traditional drive: no HM, no hydraulics)", "B1"},
    {"drive", "em", "name", "the electric motor's DOF (the drivetrain's input)", "B1"},
    {"drive", "hm_dof", "name", "the hydraulic motor's DOF", "B1"},
    {"drive", "head", "name", "the cutting head's DOF", "B1"},

    /* em_static.c */
    {"electric motor", "phases", "-", "phases m1", "B3"},
    {"electric motor", "pole_pairs", "-", "pole pairs p", "B3"},
    {"electric motor", "f_Hz", "Hz", "supply frequency f1", "B3"},
    {"electric motor", "u_phase_V", "V", "RMS phase voltage U1", "B3"},
    {"electric motor", "r1_ohm", "ohm", "stator resistance R1", "B3"},
    {"electric motor", "r2_ohm", "ohm", "rotor resistance R2' referred to the stator", "B3"},
    {"electric motor", "x1_ohm", "ohm", "stator leakage reactance X1", "B3"},
    {"electric motor", "x2_ohm", "ohm", "rotor leakage reactance X2' referred to the stator", "B3"},
    {"electric motor", "rated_torque_Nm", "N m", "rated torque (the displacement control holds the EM there under normal load)", "B3, B4"},

    /* hydraulics.c */
    {"pump", "power_W", "W", "set power of the constant-power control", "B4"},
    {"pump", "displacement_cm3", "cm^3", "largest displacement V_gmax per revolution", "B4"},
    {"pump", "speed_rpm", "rpm", "drive speed of the pump", "B4"},
    {"pump", "cutoff_Pa", "Pa", "pressure cut-off setting", "B4"},
    {"pump", "cutoff_band_Pa", "Pa", "pressure band over which the cut-off strokes the pump back", "B4"},
    {"pump", "relief_Pa", "Pa", "relief valve setting (above the cut-off)", "B4"},
    {"pump", "min_stroke", "-", "smallest stroke, V_gmin / V_gmax", "B4"},
    {"pump", "stroke_time_s", "s", "swash plate stroke time, end to end", "B4"},
    {"pump", "valve_frequency_Hz", "Hz", "natural frequency of the power valve's spool", "B4"},
    {"pump", "valve_damping_ratio", "-", "damping ratio of the power valve's spool", "B4"},
    {"pump", "line_volume_m3", "m^3", "oil volume V_t between pump and valve", "B4"},
    {"pump", "bulk_modulus_Pa", "Pa", "effective bulk modulus beta_p of the oil in the pump's lines (oil, air, hose walls)", "B4"},
    {"pump", "leakage_m3_per_s_Pa", "m^3/(s Pa)", "the pump's laminar leakage per Pa of its pressure (0: [B]'s no leakage)", "B4"},
    {"hydraulic motor", "displacement_cm3", "cm^3", "largest displacement D_max per revolution", "B4, B6"},
    {"hydraulic motor", "volume_m3", "m^3", "oil volume V_m between valve and hydraulic motor, both lines", "B4"},
    {"hydraulic motor", "bulk_modulus_Pa", "Pa", "effective bulk modulus beta_e of the oil in the motor's lines (default: the pump's)", "B4"},
    {"hydraulic motor", "leakage_m3_per_s_Pa", "m^3/(s Pa)", "the HM's cross-port leakage per Pa of its load pressure (0: [B]'s no leakage)", "B4"},
    {"hydraulic motor", "valve_drop_Pa", "Pa", "pressure drop at which the 4-way valve passes the pump's full flow", "B4"},
    {"displacement control", "torque_threshold", "-", "EM torque, a fraction of its rated torque, above which the HM takes load", "B4"},
    {"displacement control", "time_constant_s", "s", "integral time of the displacement control on the EM torque", "B4"},
    {"displacement control", "proportional_gain", "-", "displacement (fraction of D_max) per unit EM overload, the PI law's proportional part", "B4"},
    {"displacement control", "servo_time_constant_s", "s", "small-signal time constant of the HM swash plate's servo", "B4"},
    {"displacement control", "stroke_time_s", "s", "the HM's swash plate stroke time, end to end", "B4"},

    /* cutdrive fit-motor (studies/cmd_fit_motor.c): the catalogue a motor circuit is fitted to */
    {"motor catalogue", "pole_pairs", "-", "pole pairs", "A2, O4"},
    {"motor catalogue", "rated_power_W", "W", "rated shaft power", "O4"},
    {"motor catalogue", "rated_frequency_Hz", "Hz", "rated frequency", "O4"},
    {"motor catalogue", "rated_phase_voltage_peak_V", "V", "rated phase-voltage peak (or rated_line_voltage_V)", "O4"},
    {"motor catalogue", "rated_line_voltage_V", "V", "rated RMS line voltage (or rated_phase_voltage_peak_V)", "O4"},
    {"motor catalogue", "rated_torque_Nm", "N m", "rated torque (one of it, rated_speed_rad_s, rated_speed_rpm, rated_slip)", "O4"},
    {"motor catalogue", "rated_speed_rad_s", "rad/s", "rated speed (or rated_torque_Nm, rated_speed_rpm, rated_slip)", "O4"},
    {"motor catalogue", "rated_speed_rpm", "rpm", "rated speed (or rated_torque_Nm, rated_speed_rad_s, rated_slip)", "O4"},
    {"motor catalogue", "rated_slip", "-", "rated slip (or rated_torque_Nm, rated_speed_rad_s, rated_speed_rpm)", "O4"},
    {"motor catalogue", "efficiency", "-", "rated efficiency", "O4"},
    {"motor catalogue", "power_factor", "-", "rated power factor", "O4"},
    {"motor catalogue", "rated_current_A", "A", "rated RMS current (a target when given)", "O4"},
    {"motor catalogue", "breakdown_torque_ratio", "-", "breakdown torque over rated torque", "O4"},
    {"motor catalogue", "locked_rotor_torque_ratio", "-", "locked-rotor torque over rated torque", "O4"},
    {"motor catalogue", "locked_rotor_current_ratio", "-", "locked-rotor current over rated current", "O4"},
    {"fit", "core_loss_share", "-", "iron share of the rated losses (the core-loss conductance gc)", "A2, O4"},
    {"fit", "friction_share", "-", "friction and windage share of the rated losses (a torque on the rotor)", "A2, O4"},
    {"fit", "stray_load_share", "-", "stray-load share of the rated losses (a current-squared loss, left in Rs)", "A2, O4"},
    {"fit", "core_hysteresis_share", "-", "hysteresis part of the iron loss at the rated frequency", "A2"},
    {"fit", "windage_share", "-", "part of the friction torque that grows with the speed squared", "A2"},
    {"fit", "tolerance_pct", "%", "largest residual any target may keep, or the fit fails", "O4"},
    {"fit", "ls_sat_share", "-", "a stator-leakage saturation given, not fitted: its saturable share (the seven parameters fitted around it)", "A2, O4"},
    {"fit", "ls_sat_knee_ratio", "-", "its knee over the rated current (> 1)", "A2, O4"},
    {"fit", "lw2_sat_share", "-", "an outer-cage leakage saturation given: its saturable share", "A2, O4"},
    {"fit", "lw2_sat_knee_ratio", "-", "its knee over the rated current", "A2, O4"},
    {"fit", "max_sat_share", "-", "cap of a fitted leakage's saturable share k (0.1 .. 0.99, default 0.99): the leakage keeps at least 1 - k of its unsaturated value; lower is the more conservative physics, and fewer motors fit", "A2, O4"},
    {"fit", "m_H", "H", "magnetising inductance given (a no-load test), not fitted: with core_loss_share and any saturation given the six catalogue figures fix the other six parameters", "A2, O4"},
};

#define N_DOCS (sizeof catalogue / sizeof catalogue[0])

/* "PREFIX *" matches "PREFIX NAME" (a non-empty NAME); any other pattern only itself. */
static int section_matches(const char *pattern, const char *section, int *exact)
{
    size_t n = strlen(pattern);
    *exact = strcmp(pattern, section) == 0;
    if (*exact)
        return 1;
    return n >= 2 && strcmp(pattern + n - 2, " *") == 0 && strncmp(pattern, section, n - 1) == 0 && section[n - 1] != '\0';
}

const cd_param_doc *cd_param_doc_find(const char *section, const char *key)
{
    const cd_param_doc *by_pattern = NULL;
    if (!section || !key)
        return NULL;
    for (size_t i = 0; i < N_DOCS; i++) {
        int exact;
        if (strcmp(catalogue[i].key, key) != 0 || !section_matches(catalogue[i].section, section, &exact))
            continue;
        if (exact)
            return &catalogue[i];
        if (!by_pattern)
            by_pattern = &catalogue[i];
    }
    return by_pattern;
}

const cd_param_doc *cd_param_catalogue(size_t *n)
{
    *n = N_DOCS;
    return catalogue;
}

/* The naming rule's renames (README, "Renamed keys"): a unit in every name that has one. A
 * linear element's k and c keep their names: their unit is the one its terms give. */
static const cd_param_rename renames[] = {
    {"inverter", "f_ref_Hz", "f_ref"},            {"inverter", "f_start_Hz", "f_start"},
    {"inverter", "f_rated_Hz", "f_rated"},        {"inverter", "u_rated_V", "u_rated"},
    {"inverter", "u_boost_V", "u_boost"},         {"rock", "rc_MPa", "rc"},
    {"motor", "rs_ohm", "rs"},                    {"motor", "ls_H", "ls"},
    {"motor", "m_H", "m"},                        {"motor", "rw1_ohm", "rw1"},
    {"motor", "lw1_H", "lw1"},                    {"motor", "rw2_ohm", "rw2"},
    {"motor", "lw2_H", "lw2"},                    {"motor", "gc_S", "gc"},
    {"electric motor", "r1_ohm", "r1"},           {"electric motor", "r2_ohm", "r2"},
    {"electric motor", "x1_ohm", "x1"},           {"electric motor", "x2_ohm", "x2"},
    {"inertia *", "J_kg_m2", "J"},                {"inertia *", "c_ground_Nms_per_rad", "c_ground"},
    {"shaft *", "k_Nm_per_rad", "k"},             {"shaft *", "c_Nms_per_rad", "c"},
    {"mesh *", "k_Nm_per_rad", "k"},              {"mesh *", "c_Nms_per_rad", "c"},
    {"coupler1", "k_Nm_per_rad", "k"},            {"coupler1", "c_Nms_per_rad", "c"},
    {"planetary *", "planet_J_kg_m2", "planet_J"},
    {"planetary *", "sp_k_N_per_m", "sp_k"},      {"planetary *", "sp_k1_N_per_m", "sp_k1"},
    {"planetary *", "sp_k2_N_per_m", "sp_k2"},    {"planetary *", "sp_c_Ns_per_m", "sp_c"},
    {"planetary *", "rp_k_N_per_m", "rp_k"},      {"planetary *", "rp_k1_N_per_m", "rp_k1"},
    {"planetary *", "rp_k2_N_per_m", "rp_k2"},    {"planetary *", "rp_c_Ns_per_m", "rp_c"},
    {"solver", "atol_angle_rad", "atol_angle"},   {"solver", "atol_twist_rad", "atol_twist"},
    {"solver", "atol_speed_rad_s", "atol_speed"}, {"solver", "atol_flux_Wb", "atol_flux"},
    {"solver", "atol_voltage_V", "atol_voltage"}, {"solver", "atol_current_A", "atol_current"},
    {"solver", "atol_pressure_Pa", "atol_pressure"},
};

const char *cd_param_former_key(const char *key)
{
    for (size_t i = 0; key && i < sizeof renames / sizeof renames[0]; i++)
        if (strcmp(renames[i].key, key) == 0)
            return renames[i].former;
    return NULL;
}

const char *cd_param_renamed_key(const char *section, const char *former)
{
    for (size_t i = 0; section && former && i < sizeof renames / sizeof renames[0]; i++)
        if (strcmp(renames[i].former, former) == 0 && section_matches(renames[i].section, section, &(int){0}))
            return renames[i].key;
    return NULL;
}

const cd_param_rename *cd_param_renames(size_t *n)
{
    *n = sizeof renames / sizeof renames[0];
    return renames;
}

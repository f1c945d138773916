#!/usr/bin/env bash
# startup: idle start-up of machine A at f_ref 50 and 25 Hz ([A] Fig. 10-11): shaft torque and
# rotor speed, phase currents and voltages over time, published versus simulated.
. "$(dirname "$0")/common.sh"
cols=motor_torque,rotor_speed,ia,ib,ic,ua,ub,uc,inverter_frequency
step "50 Hz and 25 Hz start-ups"
# published versus simulated only for a machine whose data has its published figures
compare=(); [ -f "$DATA_A/targets_startup.ini" ] && compare=(--compare "$DATA_A/targets_startup.ini")
"$CUTDRIVE" simulate $DATA_A/startup.ini "${compare[@]}" --report "$OUT/startup_50Hz" \
  --trace "$OUT/trace_50Hz.csv" --trace-columns "$cols" --quiet &
"$CUTDRIVE" simulate $DATA_A/startup_25Hz.ini --report "$OUT/startup_25Hz" --trace "$OUT/trace_25Hz.csv" \
  --trace-columns "$cols" --quiet &
wait
step plots
plot "$OUT/torque_speed.png" <<'GP'
set multiplot layout 2,1 title "Machine A, idle start-up (U/f ramp from {{A/startup:inverter:f_start_Hz}} Hz)"
set ylabel "motor shaft torque (N m)"
set xrange [0:2.5]
published = ""
#?A/targets_startup $published << EOD
#?A/targets_startup 0.02,{{A/targets_startup:torque peak}}
#?A/targets_startup 0.8,{{A/targets_startup:ramp torque}}
#?A/targets_startup EOD
#?A/targets_startup published = ', $published using 1:2 with points pt 7 ps 1.5 title "[A]: peak ~{{A/targets_startup:torque peak}}, ~{{A/targets_startup:ramp torque}} at 0.8 s"'
plot "OUT/trace_50Hz.csv" using "t_s":"motor_torque_Nm" with lines title "f_ref {{A/startup:inverter:f_ref_Hz}} Hz", "OUT/trace_25Hz.csv" using "t_s":"motor_torque_Nm" with lines title "f_ref {{A/startup_25Hz:inverter:f_ref_Hz}} Hz" @published
set ylabel "rotor speed (rad/s)"
set xlabel "time (s)"
published = ""
#?A/targets_startup set arrow 1 from {{A/targets_startup:set speed reached}}, graph 0 to {{A/targets_startup:set speed reached}}, graph 1 nohead dt 2 lc "black"
#?A/targets_startup published = ', NaN with lines dt 2 lc "black" title "[A]: set speed at ~{{A/targets_startup:set speed reached}} s"'
plot "OUT/trace_50Hz.csv" using "t_s":"rotor_speed_rad_s" with lines title "f_ref {{A/startup:inverter:f_ref_Hz}} Hz", "OUT/trace_25Hz.csv" using "t_s":"rotor_speed_rad_s" with lines title "f_ref {{A/startup_25Hz:inverter:f_ref_Hz}} Hz" @published
unset multiplot
GP
plot "$OUT/currents.png" <<'GP'
set title "Machine A, start-up to {{A/startup:inverter:f_ref_Hz}} Hz: phase currents"
#?A/targets_startup set title "Machine A, start-up to {{A/startup:inverter:f_ref_Hz}} Hz: phase currents ([A]: peaks up to ~{{A/targets_startup:current peak}} A at switch-on, ~{{A/targets_startup:current at 0.6 s}} A by 0.6 s)"
set xlabel "time (s)"; set ylabel "phase current (A)"; set xrange [0:0.8]
published = ""
#?A/targets_startup published = ', {{A/targets_startup:current peak}} with lines dt 2 lc "black" title "[A] peak", -{{A/targets_startup:current peak}} with lines dt 2 lc "black" notitle'
plot "OUT/trace_50Hz.csv" using "t_s":"ia_A" with lines title "i_a", "" using "t_s":"ib_A" with lines title "i_b", "" using "t_s":"ic_A" with lines title "i_c" @published
GP
plot "$OUT/voltages.png" <<'GP'
set title "Machine A, start-up to {{A/startup:inverter:f_ref_Hz}} Hz: phase voltages (U/f constant)"
#?A/targets_startup set title "Machine A, start-up to {{A/startup:inverter:f_ref_Hz}} Hz: phase voltages ([A]: peaks from ~{{A/targets_startup:voltage at start}} V to ~{{A/targets_startup:voltage at end}} V, U/f constant)"
set xlabel "time (s)"; set ylabel "phase voltage (V)"; set xrange [0:2.5]
published = ""
#?A/targets_startup published = ', {{A/targets_startup:voltage at end}} with lines dt 2 lc "black" title "[A] {{A/targets_startup:voltage at end}} V", {{A/targets_startup:voltage at start}} with lines dt 3 lc "black" title "[A] {{A/targets_startup:voltage at start}} V at switch-on"'
plot "OUT/trace_50Hz.csv" using "t_s":"ua_V" with lines title "u_a", "" using "t_s":"ub_V" with lines title "u_b", "" using "t_s":"uc_V" with lines title "u_c" @published
GP

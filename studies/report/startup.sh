#!/usr/bin/env bash
# startup: idle start-up of machine A at f_ref 50 and 25 Hz ([A] Fig. 10-11): shaft torque and
# rotor speed, phase currents and voltages over time, published versus simulated.
. "$(dirname "$0")/common.sh"
cols=motor_torque,rotor_speed,ia,ib,ic,ua,ub,uc,inverter_frequency
step "50 Hz and 25 Hz start-ups"
"$CUTDRIVE" simulate $DATA_A/startup.ini --compare $DATA_A/targets_startup.ini --report "$OUT/startup_50Hz" \
  --trace "$OUT/trace_50Hz.csv" --trace-columns "$cols" --quiet &
"$CUTDRIVE" simulate $DATA_A/startup_25Hz.ini --report "$OUT/startup_25Hz" --trace "$OUT/trace_25Hz.csv" \
  --trace-columns "$cols" --quiet &
wait
step plots
plot "$OUT/torque_speed.png" <<'GP'
set multiplot layout 2,1 title "Machine A, idle start-up (U/f ramp from 10 Hz)"
set ylabel "motor shaft torque (N m)"
set xrange [0:2.5]
plot "OUT/trace_50Hz.csv" using 1:2 with lines title "f_ref 50 Hz", "OUT/trace_25Hz.csv" using 1:2 with lines title "f_ref 25 Hz", \
     "-" using 1:2 with points pt 7 ps 1.5 title "[A]: peak ~900, ~90 at 0.8 s"
0.02,900
0.8,90
e
set ylabel "rotor speed (rad/s)"
set xlabel "time (s)"
plot "OUT/trace_50Hz.csv" using 1:3 with lines title "f_ref 50 Hz", "OUT/trace_25Hz.csv" using 1:3 with lines title "f_ref 25 Hz", \
     "-" using 1:2 with points pt 7 ps 1.5 title "[A]: set speed at ~1.7 s"
1.7,155
e
unset multiplot
GP
plot "$OUT/currents.png" <<'GP'
set title "Machine A, start-up to 50 Hz: phase currents ([A]: peaks up to ~1200 A at switch-on, ~125 A by 0.6 s)"
set xlabel "time (s)"; set ylabel "phase current (A)"; set xrange [0:0.8]
plot "OUT/trace_50Hz.csv" using 1:4 with lines title "i_a", "" using 1:5 with lines title "i_b", "" using 1:6 with lines title "i_c", \
     1200 with lines dt 2 lc "black" title "[A] peak", -1200 with lines dt 2 lc "black" notitle
GP
plot "$OUT/voltages.png" <<'GP'
set title "Machine A, start-up to 50 Hz: phase voltages ([A]: peaks from ~80 V to ~400 V, U/f constant)"
set xlabel "time (s)"; set ylabel "phase voltage (V)"; set xrange [0:2.5]
plot "OUT/trace_50Hz.csv" using 1:7 with lines title "u_a", "" using 1:8 with lines title "u_b", "" using 1:9 with lines title "u_c", \
     400 with lines dt 2 lc "black" title "[A] 400 V", 80 with lines dt 3 lc "black" title "[A] 80 V at switch-on"
GP

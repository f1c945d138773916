#!/usr/bin/env bash
# cutting: [A]'s reference cut at f_ref 50 and 25 Hz ([A] Fig. 12-13): torque and speed, RMS
# current, electrical and mechanical power over time, the A5 summary of both, and published
# versus simulated (50 Hz). Both run the shipped drive (376-A current limit, stall trip); the
# half-speed table (half_speed.py) sets them side by side with the motor's steady state at each
# cut's mean head load.
. "$(dirname "$0")/common.sh"
cols=motor_torque,rotor_speed,head_speed,current_amplitude,electrical_power,mechanical_power
step "cuts at 50 and 25 Hz"
"$CUTDRIVE" simulate $DATA_A/cutting.ini --compare $DATA_A/targets_cutting.ini --report "$OUT/cutting_50Hz" \
  --trace "$OUT/trace_50Hz.csv" --trace-columns "$cols" --summary "$OUT/cut_50Hz.json" --quiet &
"$CUTDRIVE" simulate $DATA_A/cutting_25Hz.ini --report "$OUT/cutting_25Hz" \
  --trace "$OUT/trace_25Hz.csv" --trace-columns "$cols" --summary "$OUT/cut_25Hz.json" --quiet &
"$CUTDRIVE" simulate $DATA_A/cutting_svpwm.ini --compare $DATA_A/targets_cutting.ini --report "$OUT/cutting_50Hz_svpwm" --quiet &
wait
step "half-speed table: the motor in steady state at each cut's mean head load"
for f in 50 25; do
  load=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['mean_head_load_torque_Nm'])" "$OUT/cut_${f}Hz.json")
  "$CUTDRIVE" simulate $DATA_A/startup.ini --set inverter.f_ref=$f \
    --set "load step.head_torque_Nm=$load" --set "load step.start_s=2.5" --set run.duration_s=6 --set run.metrics_from_s=5 \
    --summary "$OUT/steady_${f}Hz.json" --quiet
done
python3 "$(dirname "$0")/half_speed.py" "$OUT"
rm -f "$OUT"/cut_*Hz.json "$OUT"/steady_*Hz.json
step plots
plot "$OUT/torque_speed.png" <<'GP'
set multiplot layout 2,1 title "Machine A, cutting Rc 55 MPa (h 0.15 m, z 0.14 m, v_OW 0.05 m/s) from 2.5 s"
set ylabel "motor shaft torque (N m)"; set xrange [2.5:7.5]
plot "OUT/trace_25Hz.csv" using 1:2 with lines lc rgb "#d95f02" title "f_ref 25 Hz", "OUT/trace_50Hz.csv" using 1:2 with lines lc rgb "#1b9e77" title "f_ref 50 Hz", \
     468 with lines dt 2 lc "black" title "[A] mean 468 (50 Hz)", 1635 with lines dt 3 lc "black" title "[A] peak 1635 (50 Hz)"
set ylabel "rotor speed (rad/s)"; set xlabel "time (s)"
plot "OUT/trace_25Hz.csv" using 1:3 with lines lc rgb "#d95f02" title "f_ref 25 Hz", "OUT/trace_50Hz.csv" using 1:3 with lines lc rgb "#1b9e77" title "f_ref 50 Hz", \
     156 with lines dt 2 lc "black" title "[A] mean 156 (50 Hz)"
unset multiplot
GP
plot "$OUT/current.png" <<'GP'
set title "Machine A, cutting: phase current envelope |i_s| / sqrt 2 (the RMS of a sinusoidal set)"
set xlabel "time (s)"; set ylabel "current (A RMS)"; set xrange [2.5:7.5]
plot "OUT/trace_25Hz.csv" using 1:($5/sqrt(2)) with lines lc rgb "#d95f02" title "f_ref 25 Hz", "OUT/trace_50Hz.csv" using 1:($5/sqrt(2)) with lines lc rgb "#1b9e77" title "f_ref 50 Hz", \
     145 with lines dt 2 lc "black" title "[A] mean RMS 145 (50 Hz)", 440 with lines dt 3 lc "black" title "[A] RMS peaks 440 (50 Hz)"
GP
plot "$OUT/power.png" <<'GP'
set title "Machine A, cutting at 50 Hz: electrical (sum u i) and mechanical power"
set xlabel "time (s)"; set ylabel "power (kW)"; set xrange [4:5]
plot "OUT/trace_50Hz.csv" using 1:($6/1e3) with lines title "electrical", "" using 1:($7/1e3) with lines title "mechanical", \
     76.1 with lines dt 2 lc "black" title "[A] mean electrical 76.1", 73 with lines dt 3 lc "black" title "[A] mean mechanical 73"
GP

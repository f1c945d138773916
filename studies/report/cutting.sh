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
plot "OUT/trace_25Hz.csv" using "t_s":"motor_torque_Nm" with lines lc rgb "#d95f02" title "f_ref 25 Hz", "OUT/trace_50Hz.csv" using "t_s":"motor_torque_Nm" with lines lc rgb "#1b9e77" title "f_ref 50 Hz", \
     {{A/targets_cutting:mean torque}} with lines dt 2 lc "black" title "[A] mean {{A/targets_cutting:mean torque}} (50 Hz)", {{A/targets_cutting:peak torque}} with lines dt 3 lc "black" title "[A] peak {{A/targets_cutting:peak torque}} (50 Hz)"
set ylabel "rotor speed (rad/s)"; set xlabel "time (s)"
plot "OUT/trace_25Hz.csv" using "t_s":"rotor_speed_rad_s" with lines lc rgb "#d95f02" title "f_ref 25 Hz", "OUT/trace_50Hz.csv" using "t_s":"rotor_speed_rad_s" with lines lc rgb "#1b9e77" title "f_ref 50 Hz", \
     {{A/targets_cutting:rotor speed}} with lines dt 2 lc "black" title "[A] mean {{A/targets_cutting:rotor speed}} (50 Hz)"
unset multiplot
GP
plot "$OUT/current.png" <<'GP'
set title "Machine A, cutting: phase current envelope |i_s| / sqrt 2 (the RMS of a sinusoidal set)"
set xlabel "time (s)"; set ylabel "current (A RMS)"; set xrange [2.5:7.5]
plot "OUT/trace_25Hz.csv" using "t_s":(column("current_amplitude_A")/sqrt(2)) with lines lc rgb "#d95f02" title "f_ref 25 Hz", "OUT/trace_50Hz.csv" using "t_s":(column("current_amplitude_A")/sqrt(2)) with lines lc rgb "#1b9e77" title "f_ref 50 Hz", \
     {{A/targets_cutting:mean RMS current}} with lines dt 2 lc "black" title "[A] mean RMS {{A/targets_cutting:mean RMS current}} (50 Hz)", {{A/targets_cutting:peak RMS current}} with lines dt 3 lc "black" title "[A] RMS peaks {{A/targets_cutting:peak RMS current}} (50 Hz)"
GP
plot "$OUT/power.png" <<'GP'
set title "Machine A, cutting at 50 Hz: electrical (sum u i) and mechanical power"
set xlabel "time (s)"; set ylabel "power (kW)"; set xrange [4:5]
plot "OUT/trace_50Hz.csv" using "t_s":(column("electrical_power_W")/1e3) with lines title "electrical", "" using "t_s":(column("mechanical_power_W")/1e3) with lines title "mechanical", \
     {{A/targets_cutting:electrical power}}/1e3 with lines dt 2 lc "black" title "[A] mean electrical {{A/targets_cutting:electrical power}} W", {{A/targets_cutting:mechanical power}}/1e3 with lines dt 3 lc "black" title "[A] mean mechanical {{A/targets_cutting:mechanical power}} W"
GP

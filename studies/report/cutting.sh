#!/usr/bin/env bash
# cutting: [A]'s reference cut at f_ref 50 and 25 Hz ([A] Fig. 12-13): torque and speed, RMS
# current, electrical and mechanical power over time, the A5 summary of both, and published
# versus simulated (50 Hz) where the machine's data has its targets file. Both run the shipped
# drive (current limit and stall trip as the data set them); the
# half-speed table (half_speed.py) sets them side by side with the motor's steady state at each
# cut's mean head load.
. "$(dirname "$0")/common.sh"
cols=motor_torque,rotor_speed,head_speed,current_amplitude,electrical_power,mechanical_power
step "cuts at 50 and 25 Hz"
# published versus simulated only for a machine whose data has its published figures
compare=(); [ -f "$DATA_A/targets_cutting.ini" ] && compare=(--compare "$DATA_A/targets_cutting.ini")
"$CUTDRIVE" simulate $DATA_A/cutting.ini "${compare[@]}" --report "$OUT/cutting_50Hz" \
  --trace "$OUT/trace_50Hz.csv" --trace-columns "$cols" --summary "$OUT/cut_50Hz.json" --quiet &
"$CUTDRIVE" simulate $DATA_A/cutting_25Hz.ini --report "$OUT/cutting_25Hz" \
  --trace "$OUT/trace_25Hz.csv" --trace-columns "$cols" --summary "$OUT/cut_25Hz.json" --quiet &
"$CUTDRIVE" simulate $DATA_A/cutting_svpwm.ini "${compare[@]}" --report "$OUT/cutting_50Hz_svpwm" --quiet &
wait
step "half-speed table: the motor in steady state at each cut's mean head load"
f_ref=$(data_value '{{A/cutting:inverter:f_ref_Hz}}')
f_slow=$(data_value '{{A/cutting_25Hz:inverter:f_ref_Hz}}')
for run in ref:50Hz:$f_ref slow:25Hz:$f_slow; do
  IFS=: read -r name cut f <<< "$run"
  load=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['mean_head_load_torque_Nm'])" "$OUT/cut_$cut.json")
  cp "$OUT/cut_$cut.json" "$OUT/cut_$name.json"
  "$CUTDRIVE" simulate $DATA_A/startup.ini --set inverter.f_ref_Hz=$f --set "load profile.kind=step" \
    --set "load profile.initial_Nm=0" --set "load profile.final_Nm=$load" --set "load profile.at_s=2.5" \
    --set run.duration_s=6 --set run.metrics_from_s=5 \
    --summary "$OUT/steady_$name.json" --quiet
done
python3 "$(dirname "$0")/half_speed.py" "$OUT" "$f_ref" "$f_slow"
rm -f "$OUT"/cut_*.json "$OUT"/steady_*.json
step plots
plot "$OUT/torque_speed.png" <<'GP'
set multiplot layout 2,1 title "Machine A, cutting Rc {{A/cutting:rock:rc_MPa}} MPa (h {{A/cutting:cutting:layer_height_m}} m, z {{A/cutting:cutting:web_m}} m, v_OW {{A/cutting:cutting:slew_speed_m_s}} m/s) from {{A/cutting:cutting:start_s}} s"
set ylabel "motor shaft torque (N m)"; set xrange [{{A/cutting:cutting:start_s}}:{{A/cutting:run:duration_s}}]
published = ""
#?A/targets_cutting published = ', {{A/targets_cutting:mean torque}} with lines dt 2 lc "black" title "[A] mean {{A/targets_cutting:mean torque}} (50 Hz)", {{A/targets_cutting:peak torque}} with lines dt 3 lc "black" title "[A] peak {{A/targets_cutting:peak torque}} (50 Hz)"'
plot "OUT/trace_25Hz.csv" using "t_s":"motor_torque_Nm" with lines lc rgb "#d95f02" title "f_ref {{A/cutting_25Hz:inverter:f_ref_Hz}} Hz", "OUT/trace_50Hz.csv" using "t_s":"motor_torque_Nm" with lines lc rgb "#1b9e77" title "f_ref {{A/cutting:inverter:f_ref_Hz}} Hz" @published
set ylabel "rotor speed (rad/s)"; set xlabel "time (s)"
#?A/targets_cutting published = ', {{A/targets_cutting:rotor speed}} with lines dt 2 lc "black" title "[A] mean {{A/targets_cutting:rotor speed}} (50 Hz)"'
plot "OUT/trace_25Hz.csv" using "t_s":"rotor_speed_rad_s" with lines lc rgb "#d95f02" title "f_ref {{A/cutting_25Hz:inverter:f_ref_Hz}} Hz", "OUT/trace_50Hz.csv" using "t_s":"rotor_speed_rad_s" with lines lc rgb "#1b9e77" title "f_ref {{A/cutting:inverter:f_ref_Hz}} Hz" @published
unset multiplot
GP
plot "$OUT/current.png" <<'GP'
set title "Machine A, cutting: phase current envelope |i_s| / sqrt 2 (the RMS of a sinusoidal set)"
set xlabel "time (s)"; set ylabel "current (A RMS)"; set xrange [{{A/cutting:cutting:start_s}}:{{A/cutting:run:duration_s}}]
published = ', {{A/motor:motor rating:rated_current_A}} with lines dt 4 lc "gray30" title "rated {{A/motor:motor rating:rated_current_A}} A"'
#?A/targets_cutting published = published . ', {{A/targets_cutting:mean RMS current}} with lines dt 2 lc "black" title "[A] mean RMS {{A/targets_cutting:mean RMS current}} (50 Hz)", {{A/targets_cutting:peak RMS current}} with lines dt 3 lc "black" title "[A] RMS peaks {{A/targets_cutting:peak RMS current}} (50 Hz)"'
plot "OUT/trace_25Hz.csv" using "t_s":(column("current_amplitude_A")/sqrt(2)) with lines lc rgb "#d95f02" title "f_ref {{A/cutting_25Hz:inverter:f_ref_Hz}} Hz", "OUT/trace_50Hz.csv" using "t_s":(column("current_amplitude_A")/sqrt(2)) with lines lc rgb "#1b9e77" title "f_ref {{A/cutting:inverter:f_ref_Hz}} Hz" @published
GP
plot "$OUT/power.png" <<'GP'
set title "Machine A, cutting at {{A/cutting:inverter:f_ref_Hz}} Hz: electrical (sum u i) and mechanical power"
set xlabel "time (s)"; set ylabel "power (kW)"; set xrange [{{A/cutting:cutting:start_s}}+1.5:{{A/cutting:cutting:start_s}}+2.5]
published = ""
#?A/targets_cutting published = ', {{A/targets_cutting:electrical power}}/1e3 with lines dt 2 lc "black" title "[A] mean electrical {{A/targets_cutting:electrical power}} W", {{A/targets_cutting:mechanical power}}/1e3 with lines dt 3 lc "black" title "[A] mean mechanical {{A/targets_cutting:mechanical power}} W"'
plot "OUT/trace_50Hz.csv" using "t_s":(column("electrical_power_W")/1e3) with lines title "electrical", "" using "t_s":(column("mechanical_power_W")/1e3) with lines title "mechanical" @published
GP

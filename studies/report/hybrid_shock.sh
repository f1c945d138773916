#!/usr/bin/env bash
# hybrid_shock: the 60 -> 80 kN m shock at 2 s ([B] Fig. 13-15), hybrid versus traditional and
# mean versus time-varying mesh stiffness: EM torque before, at its peak and after the shock, each
# stage's mesh-force peak and rise; where the cushioning comes from (control, oil, working point);
# head-torque-to-EM-torque step responses with and without the HM; the findings in words.
. "$(dirname "$0")/common.sh"
cols=em_speed,em_torque,hm_torque,hm_power,hm_displacement,head_load_torque,force_stage1_sp1,force_stage1_rp1,force_stage2_sp1,force_stage2_rp1
run() { # run NAME CASE [--set ...]: a run's summary table (--report) and its full trace
  local name=$1 case=$2; shift 2
  "$CUTDRIVE" simulate "$case" "$@" --report "$OUT/$name" --trace "$OUT/trace_$name.csv" --trace-columns "$cols" --quiet
}
step "shock: hybrid / traditional x mean / time-varying stiffness"
for hm in on off; do
  for mesh in mean tvms; do
    run "hm_${hm}_${mesh}" $DATA_B/shock.ini --set drive.hm=$hm --set mesh.model=$mesh &
  done
  wait
done
# where the cushioning comes from: one change each to the shipped hybrid (mean stiffness). The
# oil variants span the data's physical ranges and the incompressible limit the plausibility
# bounds allow; they are experiments, not data.
step "shock: variants of the hybrid"
printf '# name\tlabel\n' > "$OUT/variants.txt"
variant() { # variant NAME LABEL [--set ...]: listed now (the list's order is the calls'), run in the background
  local name=$1 label=$2; shift 2
  printf '%s\t%s\n' "$name" "$label" >> "$OUT/variants.txt"
  "$CUTDRIVE" simulate $DATA_B/shock.ini --set mesh.model=mean "$@" --summary "$OUT/$name.json" \
    --trace "$OUT/trace_$name.csv" --trace-columns "$cols" --quiet &
}
variant var_old_law "integral law of the old data (k_p = 0, T_i = 0.1 s; the servo of today)" \
  --set "displacement control.proportional_gain=0" --set "displacement control.time_constant_s=0.1"
variant var_slow_stroke "HM stroke time 0.2 s (B4's upper end)" --set "displacement control.stroke_time_s=0.2"
wait
variant var_stiff_oil "incompressible limit (V 1e-5 m3, beta 2.5 GPa, both sides)" --set pump.line_volume_m3=1e-5 \
  --set "hydraulic motor.volume_m3=1e-5" --set pump.bulk_modulus_Pa=2.5e9 --set "hydraulic motor.bulk_modulus_Pa=2.5e9"
variant var_soft_oil "soft oil path (V_m 8 L, V_t 4 L, beta 0.5 GPa)" --set pump.line_volume_m3=4e-3 \
  --set "hydraulic motor.volume_m3=8e-3" --set pump.bulk_modulus_Pa=0.5e9 --set "hydraulic motor.bulk_modulus_Pa=0.5e9"
wait
variant var_no_leak "no leakage ([B]'s assumption)" --set pump.leakage_m3_per_s_Pa=0 --set "hydraulic motor.leakage_m3_per_s_Pa=0"
variant var_threshold "threshold 0.9 (the HM sharing before the shock)" --set "displacement control.torque_threshold=0.9"
wait
# step responses: a 2 kN m head-torque step at 2 s, from the light/normal boundary (60 kN m) and
# from inside normal load (66 kN m, the HM carrying part of the load through the oil)
step "step responses"
printf '# name\tlabel\n' > "$OUT/steps.txt"
steprun() { # steprun NAME LABEL FROM_Nm [--set ...]: listed now, run in the background
  local name=$1 label=$2 from=$3; shift 3
  printf '%s\t%s\n' "$name" "$label" >> "$OUT/steps.txt"
  "$CUTDRIVE" simulate $DATA_B/shock.ini --set mesh.model=mean --set "load profile.initial_Nm=$from" \
    --set "load profile.final_Nm=$((from + 2000))" --set run.duration_s=3 "$@" --summary "$OUT/$name.json" \
    --trace "$OUT/trace_$name.csv" --trace-columns "$cols" --quiet &
}
steprun step_off_60 "traditional, 60 -> 62 kN m" 60000 --set drive.hm=off
steprun step_on_60 "hybrid, 60 -> 62 kN m (from the light/normal boundary)" 60000
wait
steprun step_off_66 "traditional, 66 -> 68 kN m" 66000 --set drive.hm=off
steprun step_on_66 "hybrid, 66 -> 68 kN m (normal load)" 66000
wait
steprun step_on_66_stiff "hybrid, 66 -> 68 kN m, incompressible limit" 66000 --set pump.line_volume_m3=1e-5 \
  --set "hydraulic motor.volume_m3=1e-5" --set pump.bulk_modulus_Pa=2.5e9 --set "hydraulic motor.bulk_modulus_Pa=2.5e9"
steprun step_on_66_soft "hybrid, 66 -> 68 kN m, soft oil path" 66000 --set pump.line_volume_m3=4e-3 \
  --set "hydraulic motor.volume_m3=8e-3" --set pump.bulk_modulus_Pa=0.5e9 --set "hydraulic motor.bulk_modulus_Pa=0.5e9"
wait
step "figures"
python3 "$(dirname "$0")/shock_figures.py" "$OUT" "$("$CUTDRIVE" version | cut -d' ' -f1-2), case $DATA_B/shock.ini (studies/report/hybrid_shock.sh)"
rm -f "$OUT"/var_*.json "$OUT"/step_*.json "$OUT"/variants.txt "$OUT"/steps.txt
step plots
plot "$OUT/em.png" <<'GP'
set multiplot layout 2,1 title "Machine B, 60 -> 80 kN m shock at 2 s (time-varying mesh stiffness)"
set ylabel "EM speed (rad/s)"; set xrange [1.8:4]
plot "OUT/trace_hm_on_tvms.csv" using "t_s":"em_speed_rad_s" with lines title "hybrid", "OUT/trace_hm_off_tvms.csv" using "t_s":"em_speed_rad_s" with lines title "traditional"
set ylabel "EM torque (N m)"; set xlabel "time (s)"
plot "OUT/trace_hm_on_tvms.csv" using "t_s":"em_torque_Nm" with lines title "hybrid", "OUT/trace_hm_off_tvms.csv" using "t_s":"em_torque_Nm" with lines title "traditional", \
     "OUT/trace_hm_on_tvms.csv" using "t_s":"hm_torque_Nm" with lines title "HM torque (hybrid)", \
     {{B/machine:electric motor:rated_torque_Nm}} with lines dt 2 lc "black" title "EM rated torque"
unset multiplot
GP
plot "$OUT/mesh_forces.png" <<'GP'
set multiplot layout 2,1 title "Machine B, shock: sun-planet meshing force of planet 1"
set ylabel "stage 1 (kN)"; set xrange [1.9:2.4]
plot "OUT/trace_hm_on_tvms.csv" using "t_s":(column("force_stage1_sp1_N")/1e3) with lines title "hybrid, time-varying", "OUT/trace_hm_off_tvms.csv" using "t_s":(column("force_stage1_sp1_N")/1e3) with lines title "traditional, time-varying", \
     "OUT/trace_hm_on_mean.csv" using "t_s":(column("force_stage1_sp1_N")/1e3) with lines lw 2 title "hybrid, mean stiffness", "OUT/trace_hm_off_mean.csv" using "t_s":(column("force_stage1_sp1_N")/1e3) with lines lw 2 dt 2 title "traditional, mean stiffness"
set ylabel "stage 2 (kN)"; set xlabel "time (s)"
plot "OUT/trace_hm_on_tvms.csv" using "t_s":(column("force_stage2_sp1_N")/1e3) with lines title "hybrid, time-varying", "OUT/trace_hm_off_tvms.csv" using "t_s":(column("force_stage2_sp1_N")/1e3) with lines title "traditional, time-varying", \
     "OUT/trace_hm_on_mean.csv" using "t_s":(column("force_stage2_sp1_N")/1e3) with lines lw 2 title "hybrid, mean stiffness", "OUT/trace_hm_off_mean.csv" using "t_s":(column("force_stage2_sp1_N")/1e3) with lines lw 2 dt 2 title "traditional, mean stiffness"
unset multiplot
GP
plot "$OUT/step_response.png" <<'GP'
set title "Machine B: EM torque after a 2 kN m head-torque step (1 = the EM carries all of it)"
set xlabel "time after the step (s)"; set ylabel "EM torque increment / (step x gear gain)"; set xrange [-0.02:1]
set datafile separator whitespace
plot "OUT/step_step_off_60.dat" using 1:2 with lines lw 2 title "traditional, from 60 kN m", \
     "OUT/step_step_on_60.dat" using 1:2 with lines lw 2 title "hybrid, from 60 kN m (light/normal boundary)", \
     "OUT/step_step_off_66.dat" using 1:2 with lines dt 2 title "traditional, from 66 kN m", \
     "OUT/step_step_on_66.dat" using 1:2 with lines title "hybrid, from 66 kN m (normal load)", \
     "OUT/step_step_on_66_stiff.dat" using 1:2 with lines dt 3 title "hybrid, 66 kN m, incompressible limit", \
     "OUT/step_step_on_66_soft.dat" using 1:2 with lines dt 4 title "hybrid, 66 kN m, soft oil path"
GP

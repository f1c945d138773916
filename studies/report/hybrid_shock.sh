#!/usr/bin/env bash
# hybrid_shock: the 60 -> 80 kN m shock at 2 s ([B] Fig. 13-15), hybrid versus traditional and
# mean versus time-varying mesh stiffness: EM speed and torque, meshing forces of both stages.
. "$(dirname "$0")/common.sh"
cols=em_speed,em_torque,hm_power,force_stage1_sp1,force_stage2_sp1
step "shock: hybrid / traditional x mean / time-varying stiffness"
for hm in on off; do
  for mesh in mean tvms; do
    "$CUTDRIVE" simulate $DATA_B/shock.ini --set drive.hm=$hm --set mesh.model=$mesh --report "$OUT/hm_${hm}_${mesh}" \
      --trace "$OUT/trace_hm_${hm}_${mesh}.csv" --trace-columns "$cols" --trace-every 2 --quiet &
  done
  wait
done
step plots
plot "$OUT/em.png" <<'GP'
set multiplot layout 2,1 title "Machine B, 60 -> 80 kN m shock at 2 s (time-varying mesh stiffness)"
set ylabel "EM speed (rad/s)"; set xrange [1.8:4]
plot "OUT/trace_hm_on_tvms.csv" using "t_s":"em_speed_rad_s" with lines title "hybrid", "OUT/trace_hm_off_tvms.csv" using "t_s":"em_speed_rad_s" with lines title "traditional"
set ylabel "EM torque (N m)"; set xlabel "time (s)"
plot "OUT/trace_hm_on_tvms.csv" using "t_s":"em_torque_Nm" with lines title "hybrid", "OUT/trace_hm_off_tvms.csv" using "t_s":"em_torque_Nm" with lines title "traditional", \
     2184 with lines dt 2 lc "black" title "EM rated torque"
unset multiplot
GP
plot "$OUT/mesh_forces.png" <<'GP'
set multiplot layout 2,1 title "Machine B, shock: sun-planet meshing force of planet 1"
set ylabel "stage 1 (kN)"; set xrange [1.9:2.4]
plot "OUT/trace_hm_on_tvms.csv" using "t_s":(column("force_stage1_sp1_N")/1e3) with lines title "hybrid, time-varying", "OUT/trace_hm_off_tvms.csv" using "t_s":(column("force_stage1_sp1_N")/1e3) with lines title "traditional, time-varying", \
     "OUT/trace_hm_on_mean.csv" using "t_s":(column("force_stage1_sp1_N")/1e3) with lines lw 2 title "hybrid, mean stiffness"
set ylabel "stage 2 (kN)"; set xlabel "time (s)"
plot "OUT/trace_hm_on_tvms.csv" using "t_s":(column("force_stage2_sp1_N")/1e3) with lines title "hybrid, time-varying", "OUT/trace_hm_off_tvms.csv" using "t_s":(column("force_stage2_sp1_N")/1e3) with lines title "traditional, time-varying", \
     "OUT/trace_hm_on_mean.csv" using "t_s":(column("force_stage2_sp1_N")/1e3) with lines lw 2 title "hybrid, mean stiffness"
unset multiplot
GP

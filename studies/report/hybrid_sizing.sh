#!/usr/bin/env bash
# hybrid_sizing: O3, the HM's displacement and its control against the EM's load under the shock.
. "$(dirname "$0")/common.sh"
step "O3 optimisation"
"$CUTDRIVE" optimise hybrid studies/hybrid_motor.ini --out "$OUT" --case "$DATA_B/shock.ini" >/dev/null
cat > "$OUT/displacement.ini" <<INI
[study]
case = $(realpath --relative-to="$OUT" "$DATA_B")/shock.ini
set = mesh.model=mean
metrics = mean_em_torque_Nm, peak_em_torque_Nm, peak_hm_power_W, mean_hm_power_W
[parameter displacement]
key = hydraulic motor.displacement_cm3
range = 20, 160, 15
INI
step "sweep over the HM displacement"
"$CUTDRIVE" sweep "$OUT/displacement.ini" --out "$OUT/displacement" --fresh >/dev/null
python3 "$(dirname "$0")/columns.py" "$OUT/displacement/sweep.csv" \
  "hydraulic motor.displacement_cm3,mean_em_torque_Nm,peak_em_torque_Nm,peak_hm_power_W" > "$OUT/displacement.dat"
plot "$OUT/displacement.png" <<'GP'
set title "Machine B, shock: the EM's load against the HM's displacement ([B]: 80 cm3/rev)"
set xlabel "HM displacement (cm3/rev)"; set ylabel "EM torque (N m)"; set y2label "HM peak power (kW)"; set y2tics; set ytics nomirror
set datafile separator whitespace
# displacement.dat: displacement, mean and peak EM torque, HM peak power (columns.py)
plot "OUT/displacement.dat" using 1:2 with linespoints pt 7 title "mean EM torque", "" using 1:3 with linespoints pt 5 title "peak EM torque", \
     "" using 1:($4/1e3) axes x1y2 with linespoints pt 9 title "HM peak power", {{B/machine:pump:power_W}}/1e3 axes x1y2 with lines dt 2 lc "black" title "pump {{B/machine:pump:power_W}} W"
GP

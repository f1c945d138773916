#!/usr/bin/env bash
# hybrid_sizing: O3, the HM's displacement and its control against the EM's load under the shock.
. "$(dirname "$0")/common.sh"
step "O3 optimisation"
"$CUTDRIVE" optimise hybrid studies/hybrid_motor.ini --out "$OUT" --case "$DATA_B/shock.ini" >/dev/null
# what hybrid.md's rows are, and the optimum of the model before issue 22 beside today's (its
# figures are a record of that report, not recomputed: that model is gone)
cat > "$OUT/o3_rows.md" <<'MD'
## O3: the rows of hybrid.md, and the old optimum

- compare 1-3: [B]'s 80 cm^3/rev, half and one and a half of it, with the shipped PI control
  (integral time 0.025 s, threshold 1, proportional gain 0.375).
- compare 4: the old optimum (111.334 cm^3, 0.0209871 s, threshold 0.8, integral law) in today's
  model (PI structure with k_p = 0, leakage, the data's oil volumes): the HM already carries
  20 % of the EM's rating before the shock, which B4's light mode and [B]'s f = 7 cut exclude.
- compare 5: the same with the threshold at the rated load, where B4 puts it.
- optimum: today's O3, the threshold bounded to 1 .. 1.2 (the HM joins at the rated load or
  later) and the proportional gain free in 0 .. 1 (stable with the shipped coupler 1; with
  Table 4's undamped coupler the head's coupler mode grows above 0.72, so an optimum above that
  needs a damped coupler).

The old optimum as the report of commit 70a8e27 gave it (integral law, threshold free in
0.8 .. 1.2, no leakage, V_m 1 L, beta 1.4 GPa): 111.334 cm^3, 0.0209871 s, threshold 0.8 at its
bound; mean EM torque 2130.01 N m, peak EM torque 2573.1 N m, peak HM power 67629.4 W. Its low
EM torques came from the HM running before the shock (the threshold at 0.8); with the working
point corrected the mean EM torque cannot fall below what the HM's share after the shock gives.
The displacement optimum is near 111 cm^3 in both: there the HM at full displacement and the
cut-off pressure, with the leakage and the valve's drop, draws the pump's set 70 kW; above it the
pump's power control lowers the pressure (the HM's torque no longer grows), and once the HM asks
more flow than the pump's 185 L/min less the leakage (about 119 cm^3) the circuit pressure
collapses (compare 3, and the sweep below).
MD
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

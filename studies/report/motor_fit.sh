#!/usr/bin/env bash
# motor_fit: the R-130 motor's double-cage circuit from its catalogue data (residuals and
# characteristic curves), and the batch fit over the public 4,002-motor IEC set.
. "$(dirname "$0")/common.sh"
step "R-130 motor"
"$CUTDRIVE" fit-motor $DATA_A/motor_catalogue.ini --out "$OUT/motor.ini" --json "$OUT/fit.json" --curves "$OUT/curves.csv" > "$OUT/fit.txt"
iec=../shared/data/motors/iec_test_set.csv
if [ -f "$iec" ]; then
  step "batch fit over the IEC set"
  finished "$CUTDRIVE" fit-motor --csv "$iec" --out "$OUT/iec_fits.csv" > "$OUT/iec_quality.txt" 2>&1
fi
head -1 "$OUT/curves.csv" > "$OUT/curves_head.txt"
plot "$OUT/curves.png" <<'GP'
set title "R-130 motor (132 kW): torque and current of the fitted double-cage circuit at 50 Hz"
set xlabel "speed (rad/s)"; set ylabel "torque (N m)"; set y2label "current (A RMS)"; set y2tics; set ytics nomirror
plot "OUT/curves.csv" using 1:4 with lines title "torque", "" using 1:5 axes x1y2 with lines title "current", \
     851 with lines dt 2 lc "black" title "rated 851 N m", 2978.5 with lines dt 3 lc "black" title "breakdown 2978.5 N m"
GP

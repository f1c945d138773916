#!/usr/bin/env bash
# motor_fit: the R-130 motor's double-cage circuit from its catalogue data (residuals and
# characteristic curves), and the batch fit over the public 4,002-motor IEC set.
. "$(dirname "$0")/common.sh"
step "the machine's motor"
# --no-timings: the committed report is the same bytes on every rerun
"$CUTDRIVE" fit-motor $DATA_A/motor_catalogue.ini --no-timings --out "$OUT/motor.ini" --json "$OUT/fit.json" --curves "$OUT/curves.csv" > "$OUT/fit.txt"
iec=../shared/data/motors/iec_test_set.csv
if [ -f "$iec" ]; then
  step "batch fit over the IEC set"
  finished "$CUTDRIVE" fit-motor --csv "$iec" --no-timings --out "$OUT/iec_fits.csv" > "$OUT/iec_quality.txt" 2>&1
fi
head -1 "$OUT/curves.csv" > "$OUT/curves_head.txt"
plot "$OUT/curves.png" <<'GP'
set title "Machine A's motor ({{A/motor:motor rating:rated_power_W}} W): torque and current of the fitted double-cage circuit at {{A/motor:motor rating:rated_frequency_Hz}} Hz"
set xlabel "speed (rad/s)"; set ylabel "torque (N m)"; set y2label "current (A RMS)"; set y2tics; set ytics nomirror
plot "OUT/curves.csv" using "speed_rad_s":"torque_Nm" with lines title "torque", "" using "speed_rad_s":"current_A" axes x1y2 with lines title "current", \
     {{A/motor:motor rating:rated_torque_Nm}} with lines dt 2 lc "black" title "rated {{A/motor:motor rating:rated_torque_Nm}} N m", \
     {{A/motor:motor rating:breakdown_torque_Nm}} with lines dt 3 lc "black" title "breakdown {{A/motor:motor rating:breakdown_torque_Nm}} N m"
GP

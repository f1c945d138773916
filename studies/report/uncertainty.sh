#!/usr/bin/env bash
# uncertainty (issue 16 item 8): machine A over the rock's scatter. The distributions of the peak
# motor torque, the RMS current and the specific energy against the head speed (every set
# frequency over the same 10 rocks: common seeds), and the speed schedule chosen over 5 rocks
# (studies/speed_schedule_robust.ini: least mean specific energy, P95 peak torque within the
# limit) beside the one chosen on one rock, and the Sobol' indices of the figures to the rock's
# strength, its scatter and the slewing speed (cutdrive uncertainty on studies/examples/).
. "$(dirname "$0")/common.sh"
case_rel=$(realpath --relative-to="$OUT" "$DATA_A")/cutting.ini
step "distributions against the head speed: 6 set frequencies x 10 rocks"
cat > "$OUT/distributions.ini" <<INI
[study]
case = $case_rel
set = solver.step_budget=30000
metrics = mean_head_speed_rad_s, peak_motor_torque_Nm, mean_rms_current_A, specific_energy_kWh_m3
[uncertainty]
replicates = 10
[parameter f]
key = inverter.f_ref_Hz
values = 20, 25, 30, 40, 50, 60
INI
finished "$CUTDRIVE" sweep "$OUT/distributions.ini" --out "$OUT/distributions" --fresh >/dev/null
step "the speed schedule over 5 rocks, and over one"
finished "$CUTDRIVE" optimise speed studies/speed_schedule_robust.ini --out "$OUT/robust" --case "$DATA_A/cutting.ini" >/dev/null
# the same problem judged by one rock: the robust study's file without its replicates, the P95
# limit on the one peak (the study file stays the one source of the problem)
sed -e '/^\[uncertainty\]/,/^$/d' -e 's/peak_motor_torque_Nm_p95/peak_motor_torque_Nm/' studies/speed_schedule_robust.ini \
  | sed "s#^case = .*#case = $case_rel#" > "$OUT/single_seed.ini"
finished "$CUTDRIVE" optimise speed "$OUT/single_seed.ini" --out "$OUT/single" >/dev/null
step "Sobol' indices: rock strength, its scatter and the slewing speed (studies/examples/uncertainty_rock.ini)"
finished "$CUTDRIVE" uncertainty studies/examples/uncertainty_rock.ini --out "$OUT/sensitivity" --case "$DATA_A/cutting.ini" >/dev/null
python3 "$(dirname "$0")/columns.py" "$OUT/distributions/sweep.csv" \
  "inverter.f_ref_Hz,mean_head_speed_rad_s_mean,peak_motor_torque_Nm_min,peak_motor_torque_Nm_p5,peak_motor_torque_Nm_p50,peak_motor_torque_Nm_p95,peak_motor_torque_Nm_max,mean_rms_current_A_min,mean_rms_current_A_p5,mean_rms_current_A_p50,mean_rms_current_A_p95,mean_rms_current_A_max,specific_energy_kWh_m3_min,specific_energy_kWh_m3_p5,specific_energy_kWh_m3_p50,specific_energy_kWh_m3_p95,specific_energy_kWh_m3_max" \
  > "$OUT/distributions.dat"
python3 "$(dirname "$0")/columns.py" "$OUT/robust/speed_schedule.csv" rock.rc_MPa,inverter.f_ref_Hz,mean_head_speed_rad_s,specific_energy_kWh_m3 > "$OUT/robust.dat"
python3 "$(dirname "$0")/columns.py" "$OUT/single/speed_schedule.csv" rock.rc_MPa,inverter.f_ref_Hz,mean_head_speed_rad_s,specific_energy_kWh_m3 > "$OUT/single.dat"
{ echo "## The speed schedule over the rock's scatter"; echo
  echo "- over 5 rocks: \`studies/speed_schedule_robust.ini\` (least mean specific energy; the P95 of the peak motor"
  echo "  torque and the mean RMS current within the motor's limits; every design meets the same 5 rocks)"
  echo "- over one rock: the same problem on seed 1 alone (the peak torque of that one rock)"; echo
  echo "| Rc (MPa) | f_ref over one rock (Hz) | E (kWh/m3) | f_ref over 5 rocks (Hz) | mean E (kWh/m3) |"; echo "|---|---|---|---|---|"
  paste -d' ' <(grep -v '^#' "$OUT/single.dat") <(grep -v '^#' "$OUT/robust.dat") |
    awk '{ printf "| %s | %.4g | %.4g | %.4g | %.4g |\n", $1, $2, $4, $6, $8 }'
} > "$OUT/robust_schedule.md"
# the points whose rocks did not all cut: a replicate that trips fails its point (never a mean
# over the rocks that happened to pass)
{ echo "## Every set frequency over the same 10 rocks (Rc of the case)"; echo
  echo "| f_ref (Hz) | status |"; echo "|---|---|"
  python3 - "$OUT/distributions/sweep.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(l for l in open(sys.argv[1]) if not l.startswith('#')))
for r in rows:
    print('| %s | %s |' % (r['inverter.f_ref_Hz'], r['status'].replace('|', '/')[:160]))
PY
} > "$OUT/distributions.md"
step plots
plot "$OUT/distributions.png" <<'GP'
set multiplot layout 3,1 title "Machine A, Rc {{A/cutting:rock:rc_MPa}} MPa over 10 rocks of its scatter: boxes P5-P95, whiskers min-max, line the median"
set datafile separator whitespace
set style fill solid 0.3 border -1; set boxwidth 0.6
set xlabel "mean head speed (rad/s)"
set ylabel "peak motor torque (N m)"
plot "OUT/distributions.dat" using 2:4:3:7:6 with candlesticks lc rgb "#1b9e77" title "P5-P95, min-max" whiskerbars, \
     "" using 2:5:5:5:5 with candlesticks lc "black" notitle
set ylabel "mean RMS current (A)"
plot "OUT/distributions.dat" using 2:9:8:12:11 with candlesticks lc rgb "#d95f02" notitle whiskerbars, \
     "" using 2:10:10:10:10 with candlesticks lc "black" notitle, {{A/motor:motor rating:rated_current_A}} with lines dt 2 lc "black" title "rated {{A/motor:motor rating:rated_current_A}} A"
set ylabel "specific energy (kWh/m3)"; unset key
plot "OUT/distributions.dat" using 2:14:13:17:16 with candlesticks lc rgb "#7570b3" notitle whiskerbars, \
     "" using 2:15:15:15:15 with candlesticks lc "black" notitle
unset multiplot
GP
plot "$OUT/robust_schedule.png" <<'GP'
set title "Machine A (O1): the head speed of least specific energy, chosen over one rock and over five"
set xlabel "rock compressive strength Rc (MPa)"; set ylabel "optimal head speed (rad/s)"
set datafile separator whitespace
plot "OUT/single.dat" using 1:3 with linespoints pt 7 title "over one rock (seed 1)", \
     "OUT/robust.dat" using 1:3 with linespoints pt 5 title "over 5 rocks (P95 peak torque within the limit)"
GP

#!/usr/bin/env bash
# speed_schedule: O1 over rock strengths (machine A): the optimal head speed per rock, and the
# energy-versus-head-speed curve of each rock with its optimum marked.
. "$(dirname "$0")/common.sh"
step "O1 optimisation, six rocks"
finished "$CUTDRIVE" optimise speed studies/speed_schedule.ini --out "$OUT" --case "$DATA_A/cutting.ini" >/dev/null
step "energy curves: sweep over f_ref and Rc"
# the rocks of the optimisation, read from its table
rocks=$(python3 "$(dirname "$0")/columns.py" "$OUT/speed_schedule.csv" rock.rc_MPa | awk '!/^#/ { printf "%s%s", n++ ? ", " : "", $1 }')
cat > "$OUT/curves.ini" <<INI
[study]
case = $(realpath --relative-to="$OUT" "$DATA_A")/cutting.ini
set = solver.step_budget=30000
metrics = mean_head_speed_rad_s, specific_energy_kWh_m3, peak_motor_torque_Nm, mean_rms_current_A, frequency_shortfall_Hz
[parameter rock]
key = rock.rc_MPa
values = $rocks
[parameter f]
key = inverter.f_ref_Hz
range = 10, 100, 19
INI
finished "$CUTDRIVE" sweep "$OUT/curves.ini" --out "$OUT/curves" --fresh >/dev/null
step "empirical output-rate predictions"
# Bilgin et al. (1988): ICR = 0.28 P 0.974^RMCI (m3/h; P cutting power in hp, RMCI = Rc (RQD/100)^(2/3),
# intact rock: RMCI = Rc). Balci et al. (2004), from the specific energy: ICR = k P / SE (P in kW,
# SE in kWh/m3, k = 0.55 the energy transfer ratio of roadheaders), with the simulated optimum SE.
# (tables are read by column name through columns.py: a quoted status cell holds commas)
python3 "$(dirname "$0")/columns.py" "$OUT/speed_schedule.csv" rock.rc_MPa,variant_output_m3_h,specific_energy_kWh_m3 |
  awk -v p_kw="$(data_value '{{A/motor:motor rating:rated_power_W}}' | awk '{ print $1 / 1e3 }')" 'BEGIN { OFS = ","; print "# empirical output predictions beside the simulated most output (studies/report/speed_schedule.sh)";
       print "rock.rc_MPa,simulated_most_output_m3_h,bilgin_1988_m3_h,balci_2004_m3_h" }
     /^#/ { next }
     { bil = 0.28 * p_kw / 0.7457 * exp($1 * log(0.974)); bal = ($3 != "NaN" ? 0.55 * p_kw / $3 : "");
       print $1, ($2 == "NaN" ? "" : $2), sprintf("%.3g", bil), (bal == "" ? "" : sprintf("%.3g", bal)) }' > "$OUT/output_rates.csv"
python3 "$(dirname "$0")/columns.py" "$OUT/curves/sweep.csv" rock.rc_MPa,mean_head_speed_rad_s,specific_energy_kWh_m3 \
  --limits "$OUT/speed_schedule.csv" > "$OUT/curves.dat"
python3 "$(dirname "$0")/columns.py" "$OUT/speed_schedule.csv" rock.rc_MPa,mean_head_speed_rad_s,specific_energy_kWh_m3,variant_output_m3_h \
  > "$OUT/schedule.dat"
# the rocks with no optimum within the limits, for the schedule's title
none=$(awk '!/^#/ && $2 == "NaN" { printf "%s%s", n++ ? ", " : "", $1 }' "$OUT/schedule.dat")
none=${none:+no optimum within the limits at Rc = $none MPa}
{ echo "## Output rate: simulated against the empirical predictions"; echo
  echo "- Bilgin et al. (1988): ICR = 0.28 P 0.974^RMCI (P in hp; intact rock, RMCI = Rc)"
  echo "- Balci et al. (2004): ICR = k P / SE, k = 0.55, with the simulated SE at the optimal head speed"
  echo "- simulated: the most output within the limits of the drive (the O1 variant, slewing speed free)"
  echo "- the two empirical formulas as commonly quoted; not checked against the original papers here"; echo
  echo "| Rc (MPa) | simulated (m3/h) | Bilgin 1988 (m3/h) | Balci 2004 (m3/h) |"; echo "|---|---|---|---|"
  awk -F, '/^#/ || $1 == "rock.rc_MPa" { next } { printf "| %s | %s | %s | %s |\n", $1, $2, $3, $4 }' "$OUT/output_rates.csv"
} > "$OUT/output_rates.md"
step plots
plot "$OUT/energy_curves.png" <<'GP'
set title "Machine A: specific energy against head speed (v_OW {{A/cutting:cutting:slew_speed_m_s}} m/s); filled: within the drive's limits"
set xlabel "head speed (rad/s)"; set ylabel "specific energy (kWh/m3)"; set logscale y
# curves.dat: rock.rc_MPa head_speed specific_energy within_limits (columns.py, limits of studies/speed_schedule.ini)
set datafile separator whitespace
rocks = system("awk '!/^#/ { printf \"%s \", $1 }' OUT/schedule.dat")
plot for [r in rocks] "OUT/curves.dat" using ($1 == r+0 ? $2 : 1/0):3 with lines title sprintf("Rc %s MPa", r), \
     for [r in rocks] "" using ($1 == r+0 && $4 == 1 ? $2 : 1/0):3 with points pt 7 ps 0.8 notitle, \
     "OUT/schedule.dat" using 2:3 with points pt 9 ps 3 lc "black" title "optimum (O1)"
GP
plot "$OUT/output_rates.png" <<'GP'
set title "Machine A ({{A/motor:motor rating:rated_power_W}} W): output rate against rock strength"
set xlabel "rock compressive strength Rc (MPa)"; set ylabel "output rate (m3/h)"; set logscale y
plot "OUT/output_rates.csv" using 1:2 with linespoints pt 7 title "simulated, most output within the limits", \
     "" using 1:3 with linespoints pt 5 title "Bilgin et al. (1988)", "" using 1:4 with linespoints pt 9 title "Balci et al. (2004), k = 0.55"
GP
sed "s/NONE_WITHIN/$none/" <<'GP' | plot "$OUT/schedule.png"
set title "Machine A (O1): head speed of least specific energy within the limits, v_OW {{A/cutting:cutting:slew_speed_m_s}} m/s\nNONE_WITHIN"
set xlabel "rock compressive strength Rc (MPa)"; set ylabel "optimal head speed (rad/s)"; set y2label "output at the optimal slewing speed (m3/h)"
set y2tics; set ytics nomirror
set datafile separator whitespace
plot "OUT/schedule.dat" using 1:2 with linespoints pt 7 title "head speed at v_OW {{A/cutting:cutting:slew_speed_m_s}} m/s", \
     "" using 1:4 axes x1y2 with linespoints pt 5 title "most output (variant), m3/h"
GP

#!/usr/bin/env bash
# speed_schedule: O1 over rock strengths (machine A): the optimal head speed per rock, and the
# energy-versus-head-speed curve of each rock with its optimum marked.
. "$(dirname "$0")/common.sh"
step "O1 optimisation, six rocks"
finished "$CUTDRIVE" optimise speed studies/speed_schedule.ini --out "$OUT" --case "$DATA_A/cutting.ini" >/dev/null
step "energy curves: sweep over f_ref and Rc"
cat > "$OUT/curves.ini" <<INI
[study]
case = $(realpath --relative-to="$OUT" "$DATA_A")/cutting.ini
set = solver.step_budget=30000
metrics = mean_head_speed_rad_s, specific_energy_kWh_m3, peak_motor_torque_Nm, mean_rms_current_A, frequency_shortfall_Hz
[parameter rock]
key = rock.rc
values = 20, 40, 60, 80, 100, 120
[parameter f]
key = inverter.f_ref
range = 10, 100, 19
INI
finished "$CUTDRIVE" sweep "$OUT/curves.ini" --out "$OUT/curves" --fresh >/dev/null
step "empirical output-rate predictions"
# Bilgin et al. (1988): ICR = 0.28 P 0.974^RMCI (m3/h; P cutting power in hp, RMCI = Rc (RQD/100)^(2/3),
# intact rock: RMCI = Rc). Balci et al. (2004), from the specific energy: ICR = k P / SE (P in kW,
# SE in kWh/m3, k = 0.55 the energy transfer ratio of roadheaders), with the simulated optimum SE.
awk -F, -v p_kw=132 'BEGIN { OFS = ","; print "# empirical output predictions beside the simulated most output (studies/report/speed_schedule.sh)";
       print "rock.rc,simulated_most_output_m3_h,bilgin_1988_m3_h,balci_2004_m3_h" }
     /^#/ || $1 == "rock.rc" { next }
     { bil = 0.28 * p_kw / 0.7457 * exp($1 * log(0.974)); bal = ($4 != "" ? 0.55 * p_kw / $4 : "");
       print $1, $16, sprintf("%.3g", bil), (bal == "" ? "" : sprintf("%.3g", bal)) }' "$OUT/speed_schedule.csv" > "$OUT/output_rates.csv"
{ echo "## Output rate: simulated against the empirical predictions"; echo
  echo "- Bilgin et al. (1988): ICR = 0.28 P 0.974^RMCI (P in hp; intact rock, RMCI = Rc)"
  echo "- Balci et al. (2004): ICR = k P / SE, k = 0.55, with the simulated SE at the optimal head speed"
  echo "- simulated: the most output within the limits of the drive (the O1 variant, slewing speed free)"
  echo "- the two empirical formulas as commonly quoted; not checked against the original papers here"; echo
  echo "| Rc (MPa) | simulated (m3/h) | Bilgin 1988 (m3/h) | Balci 2004 (m3/h) |"; echo "|---|---|---|---|"
  awk -F, '/^#/ || $1 == "rock.rc" { next } { printf "| %s | %s | %s | %s |\n", $1, $2, $3, $4 }' "$OUT/output_rates.csv"
} > "$OUT/output_rates.md"
step plots
plot "$OUT/energy_curves.png" <<'GP'
set title "Machine A: specific energy against head speed (v_OW 0.05 m/s); filled: within the drive's limits"
set xlabel "head speed (rad/s)"; set ylabel "specific energy (kWh/m3)"; set logscale y
ok(t, i) = (column(7) <= 2383 && column(8) <= 188 && column(9) <= 0.25) ? column(i) : 1/0
plot for [r in "20 40 60 80 100 120"] "OUT/curves/sweep.csv" using (column(2) == r+0 ? column(5) : 1/0):6 with lines title sprintf("Rc %s MPa", r), \
     for [r in "20 40 60 80 100 120"] "" using (column(2) == r+0 ? column(5) : 1/0):(ok(0, 6)) with points pt 7 ps 0.8 notitle, \
     "OUT/speed_schedule.csv" using 3:4 with points pt 9 ps 3 lc "black" title "optimum (O1)"
GP
plot "$OUT/output_rates.png" <<'GP'
set title "Machine A (132 kW): output rate against rock strength"
set xlabel "rock compressive strength Rc (MPa)"; set ylabel "output rate (m3/h)"; set logscale y
plot "OUT/output_rates.csv" using 1:2 with linespoints pt 7 title "simulated, most output within the limits", \
     "" using 1:3 with linespoints pt 5 title "Bilgin et al. (1988)", "" using 1:4 with linespoints pt 9 title "Balci et al. (2004), k = 0.55"
GP
plot "$OUT/schedule.png" <<'GP'
set title "Machine A (O1): head speed of least specific energy within the limits (none at 80-120 MPa for v_OW 0.05 m/s)"
set xlabel "rock compressive strength Rc (MPa)"; set ylabel "optimal head speed (rad/s)"; set y2label "output at the optimal slewing speed (m3/h)"
set y2tics; set ytics nomirror
plot "OUT/speed_schedule.csv" using 1:3 with linespoints pt 7 title "head speed at v_OW 0.05 m/s", \
     "" using 1:16 axes x1y2 with linespoints pt 5 title "most output (variant), m3/h"
GP

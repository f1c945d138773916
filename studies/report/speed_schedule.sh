#!/usr/bin/env bash
# speed_schedule: O1 over rock strengths (machine A): the optimal head speed per rock, and the
# energy-versus-head-speed curve of each rock with its optimum marked.
. "$(dirname "$0")/common.sh"
step "O1 optimisation, six rocks"
"$CUTDRIVE" optimise speed studies/speed_schedule.ini --out "$OUT" >/dev/null || true
step "energy curves: sweep over f_ref and Rc"
cat > "$OUT/curves.ini" <<INI
[study]
case = $PWD/data/r130/cutting.ini
set = solver.step_budget=30000
metrics = mean_head_speed_rad_s, specific_energy_kWh_m3, peak_motor_torque_Nm, mean_rms_current_A, frequency_shortfall_Hz
[parameter rock]
key = rock.rc
values = 20, 40, 60, 80, 100, 120
[parameter f]
key = inverter.f_ref
range = 10, 100, 19
INI
"$CUTDRIVE" sweep "$OUT/curves.ini" --out "$OUT/curves" --fresh >/dev/null || true
step plots
plot "$OUT/energy_curves.png" <<'GP'
set title "Machine A: specific energy against head speed (v_OW 0.05 m/s); filled: within the drive's limits"
set xlabel "head speed (rad/s)"; set ylabel "specific energy (kWh/m3)"; set logscale y
ok(t, i) = (column(7) <= 2383 && column(8) <= 188 && column(9) <= 0.25) ? column(i) : 1/0
plot for [r in "20 40 60 80 100 120"] "OUT/curves/sweep.csv" using (column(2) == r+0 ? column(5) : 1/0):6 with lines title sprintf("Rc %s MPa", r), \
     for [r in "20 40 60 80 100 120"] "" using (column(2) == r+0 ? column(5) : 1/0):(ok(0, 6)) with points pt 7 ps 0.8 notitle, \
     "OUT/speed_schedule.csv" using 3:4 with points pt 9 ps 3 lc "black" title "optimum (O1)"
GP
plot "$OUT/schedule.png" <<'GP'
set title "Machine A: the head speed of least specific energy within the limits (O1)"
set xlabel "rock compressive strength Rc (MPa)"; set ylabel "optimal head speed (rad/s)"; set y2label "output at the optimal slewing speed (m3/h)"
set y2tics; set ytics nomirror
plot "OUT/speed_schedule.csv" using 1:3 with linespoints pt 7 title "head speed at v_OW 0.05 m/s", \
     "" using 1:16 axes x1y2 with linespoints pt 5 title "most output (variant), m3/h"
GP

#!/usr/bin/env bash
# motor_fit: the R-130 motor's double-cage circuit from its catalogue data (residuals and
# characteristic curves), the batch fit over the public 4,002-motor IEC set (linear circuit,
# saturable leakages where it fails), and machine A with saturable leakages beside the linear
# motor (saturation.md: start-up and 25 Hz cut).
. "$(dirname "$0")/common.sh"
step "the machine's motor"
# --no-timings: the committed report is the same bytes on every rerun
"$CUTDRIVE" fit-motor $DATA_A/motor_catalogue.ini --no-timings --out "$OUT/motor.ini" --json "$OUT/fit.json" --curves "$OUT/curves.csv" > "$OUT/fit.txt"
iec=../shared/data/motors/iec_test_set.csv
if [ -f "$iec" ]; then
  step "batch fit over the IEC set"
  finished "$CUTDRIVE" fit-motor --csv "$iec" --no-timings --out "$OUT/iec_fits.csv" > "$OUT/iec_quality.txt" 2>&1
  # the linear circuit alone: its certificates' bound against the min-max (issue 21 item 4)
  step "batch fit over the IEC set, linear circuit only"
  finished "$CUTDRIVE" fit-motor --csv "$iec" --no-timings --linear-only --out "$OUT/iec_fits_linear.csv" > "$OUT/iec_quality_linear.txt" 2>&1
  python3 "$(dirname "$0")/motor_fit_summary.py" "$OUT/iec_fits.csv" "$("$CUTDRIVE" version | head -1 | cut -d" " -f1-2)" \
    "$OUT/iec_fits_linear.csv" > "$OUT/iec_summary.md"
fi
head -1 "$OUT/curves.csv" > "$OUT/curves_head.txt"
plot "$OUT/curves.png" <<'GP'
set title "Machine A's motor ({{A/motor:motor rating:rated_power_W}} W): torque and current of the fitted double-cage circuit at {{A/motor:motor rating:rated_frequency_Hz}} Hz"
set xlabel "speed (rad/s)"; set ylabel "torque (N m)"; set y2label "current (A RMS)"; set y2tics; set ytics nomirror
plot "OUT/curves.csv" using "speed_rad_s":"torque_Nm" with lines title "torque", "" using "speed_rad_s":"current_A" axes x1y2 with lines title "current", \
     {{A/motor:motor rating:rated_torque_Nm}} with lines dt 2 lc "black" title "rated {{A/motor:motor rating:rated_torque_Nm}} N m", \
     {{A/motor:motor rating:breakdown_torque_Nm}} with lines dt 3 lc "black" title "breakdown {{A/motor:motor rating:breakdown_torque_Nm}} N m"
GP

# Machine A with saturable leakages beside the linear motor (issue 21): the R-130's catalogue
# is met by the linear circuit, so the saturation is a stated choice, not a fit: tooth-tip
# saturation of 40 % of the stator leakage above 2.5 x the rated current and of 40 % of the
# outer cage's above 2 x (the range Pedra et al. 2009 report for 11-90 kW motors' stator
# leakage), the seven parameters refitted around it to the same catalogue. Both motors run the
# start-up (switch-on current ~1200 A in [A]) and the 25 Hz cut.
step "machine A with saturable leakages"
{ cat "$DATA_A/motor_catalogue.ini"
  printf '\n[fit]\nls_sat_share = 0.4\nls_sat_knee_ratio = 2.5\nlw2_sat_share = 0.4\nlw2_sat_knee_ratio = 2.0\n'
} > "$OUT/motor_catalogue_saturable.ini"
"$CUTDRIVE" fit-motor "$OUT/motor_catalogue_saturable.ini" --no-timings --out "$OUT/motor_saturable.ini" > "$OUT/fit_saturable.txt"
mapfile -t sat_sets < <(python3 - "$OUT/motor_saturable.ini" <<'PY'
import sys
sec = None
for line in open(sys.argv[1]):
    line = line.split(';')[0].strip()
    if line.startswith('['):
        sec = line[1:-1]
    elif sec == 'motor' and '=' in line:
        k, v = (x.strip() for x in line.split('=', 1))
        print('--set'); print(f'motor.{k}={v}')
PY
)
# the summaries carry wall times: kept out of the report folder, which reruns to the same bytes
sums=$(mktemp -d)
trap 'rm -rf "$sums"' EXIT
for c in startup cutting_25Hz; do
  "$CUTDRIVE" simulate "$DATA_A/$c.ini" --summary "$sums/sat_${c}_linear.json" --quiet &
  "$CUTDRIVE" simulate "$DATA_A/$c.ini" "${sat_sets[@]}" --summary "$sums/sat_${c}_saturable.json" --quiet &
done
wait
python3 - "$OUT" "$("$CUTDRIVE" version | head -1 | cut -d" " -f1-2)" "$sums" <<'PY'
import json, sys
out, version, sums = sys.argv[1], sys.argv[2], sys.argv[3]
rows = [("startup", "startup_peak_phase_current_A", "switch-on peak phase current (A)"),
        ("startup", "peak_rms_current_A", "peak RMS current (A)"),
        ("startup", "startup_peak_motor_torque_Nm", "start-up peak shaft torque (N m)"),
        ("startup", "startup_time_s", "start-up time (s)"),
        ("cutting_25Hz", "mean_motor_torque_Nm", "25 Hz cut: mean shaft torque (N m)"),
        ("cutting_25Hz", "peak_motor_torque_Nm", "25 Hz cut: peak shaft torque (N m)"),
        ("cutting_25Hz", "mean_rms_current_A", "25 Hz cut: mean RMS current (A)"),
        ("cutting_25Hz", "peak_rms_current_A", "25 Hz cut: peak RMS current (A)"),
        ("cutting_25Hz", "mean_inverter_frequency_Hz", "25 Hz cut: mean inverter frequency (Hz)"),
        ("cutting_25Hz", "mean_head_speed_rad_s", "25 Hz cut: mean head speed (rad/s)"),
        ("cutting_25Hz", "specific_energy_kWh_m3", "25 Hz cut: specific energy (kWh/m3)"),
        ("cutting_25Hz", "efficiency", "25 Hz cut: motor efficiency")]
s = {(c, m): json.load(open(f"{sums}/sat_{c}_{m}.json")) for c in ("startup", "cutting_25Hz") for m in ("linear", "saturable")}
head = [f"# {version}; cases startup.ini and cutting_25Hz.ini of the machine's data, each with the linear motor",
        "# (motor.ini) and with the saturable one (motor_saturable.ini: Ls 40 % saturable above 2.5 x rated",
        "# current, Lw2 40 % above 2 x, the seven parameters refitted to the same catalogue)"]
with open(f"{out}/saturation.csv", "w") as f:
    f.write("\n".join(head) + "\nfigure,case,linear,saturable,difference_pct,status_linear,status_saturable\n")
    for c, k, what in rows:
        a, b = s[(c, "linear")][k], s[(c, "saturable")][k]
        f.write(f"{k},{c},{a:.6g},{b:.6g},{100 * (b - a) / a:+.3g},{s[(c, 'linear')]['status']},{s[(c, 'saturable')]['status']}\n")
with open(f"{out}/saturation.md", "w") as f:
    f.write("\n".join(h.lstrip("# ") for h in head) + "\n\n| figure | linear motor | saturable leakages | difference % |\n|---|---|---|---|\n")
    for c, k, what in rows:
        a, b = s[(c, "linear")][k], s[(c, "saturable")][k]
        f.write(f"| {what} | {a:.5g} | {b:.5g} | {100 * (b - a) / a:+.2f} |\n")
PY

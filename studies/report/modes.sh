#!/usr/bin/env bash
# modes: the torsional modes of both drives (cutdrive modes): machine A's drivetrain modes and
# their energy shares, its Campbell diagram over f_ref, its modes and frequency response from
# the head torque at the steady cut; machine B's modes, its frequency response at its steady
# state with and without the HM, and how Table 4's coupler-1 groups move the modes.
. "$(dirname "$0")/common.sh"
# a fresh folder: no table of an earlier run survives into this one
find "$OUT" -mindepth 1 -delete
tables="python3 $(dirname "$0")/modes_tables.py"
# mean_head_load_torque_Nm of a run's summary: the load the steady state is taken at
mean_load() { python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["mean_head_load_torque_Nm"])' "$1"; }
# the full per-mode tables stay CSV (one column per inertia and element); the report shows summaries
# (the JSON twins are left out)
keep_csv() { rm -f "$1"/modes.md "$1"/frf.md "$1"/campbell_lines.md "$1"/modes.json; }

step "machine A: drivetrain, Campbell diagram, steady cut"
f_ref=$(data_value '{{A/cutting:inverter:f_ref_Hz}}')
"$CUTDRIVE" simulate "$DATA_A/cutting.ini" --summary "$OUT/a_cut.json" --quiet >/dev/null
load_a=$(mean_load "$OUT/a_cut.json") && rm "$OUT/a_cut.json" # its wall times change run to run
"$CUTDRIVE" modes "$DATA_A/cutting.ini" --out "$OUT/a_drivetrain" \
  --campbell "$(python3 -c "print('%g,%g,51' % (0.2 * $f_ref, 1.2 * $f_ref))")" >/dev/null
"$CUTDRIVE" modes "$DATA_A/cutting.ini" --out "$OUT/a_steady" --steady "$load_a" --frf 0.5,2000,300 >/dev/null
$tables summary "$OUT/a_drivetrain/modes.csv" "$OUT/a_drivetrain_modes"
$tables summary "$OUT/a_steady/modes.csv" "$OUT/a_steady_modes"
$tables peaks "$OUT/a_steady/frf.csv" "$OUT/a_frf_peaks"
$tables shares "$OUT/a_drivetrain/modes.csv" kinetic > "$OUT/a_kinetic.dat"
$tables shares "$OUT/a_drivetrain/modes.csv" strain > "$OUT/a_strain.dat"

step "machine B: drivetrain, the steady state with and without the HM, Table 4 groups"
"$CUTDRIVE" simulate "$DATA_B/steady.ini" --summary "$OUT/b_cut.json" --quiet >/dev/null
load_b=$(mean_load "$OUT/b_cut.json")
w_b=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["mean_head_speed_rad_s"])' "$OUT/b_cut.json")
rm "$OUT/b_cut.json"
# the Campbell diagram over 0.25-2 x the head speed of its steady cut (the hybrid's EM is
# grid-fed: the supply line reads what an inverter would set at each speed)
"$CUTDRIVE" modes "$DATA_B/steady.ini" --out "$OUT/b_drivetrain" \
  --campbell-speed "$(python3 -c "print('%g,%g,71' % (0.25 * $w_b, 2 * $w_b))")" >/dev/null
# linearised at its steady state under the steady cut's mean head load (mean mesh stiffness:
# the time-varying one rings for ever), the picks off: without their damping a coupler with none
# of its own may ring or grow (Table 4's group 1)
steady_b=(--steady "$load_b" --set mesh.model=mean)
"$CUTDRIVE" modes "$DATA_B/steady.ini" --out "$OUT/b_steady_hm_on" "${steady_b[@]}" --frf 0.5,5000,300 >/dev/null &
"$CUTDRIVE" modes "$DATA_B/steady.ini" --out "$OUT/b_steady_hm_off" "${steady_b[@]}" --set drive.hm=off --frf 0.5,5000,300 >/dev/null
wait
$tables summary "$OUT/b_drivetrain/modes.csv" "$OUT/b_drivetrain_modes"
$tables summary "$OUT/b_steady_hm_on/modes.csv" "$OUT/b_steady_hm_on_modes"
$tables peaks "$OUT/b_steady_hm_on/frf.csv" "$OUT/b_frf_peaks_hm_on"
$tables peaks "$OUT/b_steady_hm_off/frf.csv" "$OUT/b_frf_peaks_hm_off"
IFS=', ' read -r -a ks <<< "$TABLE4_K"
IFS=', ' read -r -a cs <<< "$TABLE4_C"
designs=()
for i in "${!ks[@]}"; do
  g=$OUT/b_group$((i + 1))
  "$CUTDRIVE" modes "$DATA_B/steady.ini" --out "$g" "${steady_b[@]}" \
    --set coupler1.k_Nm_per_rad="${ks[$i]}" --set coupler1.c_Nms_per_rad="${cs[$i]}" >/dev/null &
  designs+=("$g:${ks[$i]}:${cs[$i]}")
  [ $((i % 2)) -eq 1 ] && wait
done
wait
$tables groups "$OUT/b_table4_groups" coupler1 "${designs[@]}"
for d in "$OUT"/a_drivetrain "$OUT"/a_steady "$OUT"/b_*/; do
  [ -d "$d" ] && keep_csv "$d"
done

step plots
plot "$OUT/a_shares.png" <<'GP'
set multiplot layout 1,2 title "Machine A drivetrain modes: where the energy of each mode is"
set xlabel "mode"; set cbrange [0:1]; set palette defined (0 "white", 0.3 "skyblue", 1 "navy")
set datafile separator whitespace; unset key; set grid front; set tics out
set title "kinetic energy share by inertia"
plot "OUT/a_kinetic.dat" matrix rowheaders columnheaders with image
set title "strain energy share by element"
plot "OUT/a_strain.dat" matrix rowheaders columnheaders with image
unset multiplot
GP
# campbell_plot PNG FOLDER TITLE XLABEL: the lines of FOLDER/campbell_lines.csv, crossings marked
campbell_plot() {
  plot "$1" <<GP
set title "$3: drivetrain modes against the excitation orders (crossings marked)"
set xlabel "$4"; set ylabel "frequency (Hz)"
stats "$2/campbell_lines.csv" using 1 nooutput
set xrange [STATS_min:STATS_max]
n = words(system("awk '!/^#/ {print; exit}' $2/campbell_lines.csv | tr ',' ' '"))
stats "$2/campbell_lines.csv" using 2 nooutput
set yrange [0:1.5 * STATS_max]
plot for [i=2:n] "$2/campbell_lines.csv" using 1:i with lines title columnhead(i), \
     "$2/campbell.csv" using 1:"frequency_Hz" with points pt 7 ps 1.5 lc "black" title "crossing"
GP
}
campbell_plot "$OUT/a_campbell.png" "$OUT/a_drivetrain" "Machine A Campbell diagram" "inverter reference frequency f_ref (Hz)"
campbell_plot "$OUT/b_campbell.png" "$OUT/b_drivetrain" "Machine B Campbell diagram" "head speed (rad/s)"
plot "$OUT/a_frf.png" <<'GP'
set multiplot layout 2,1 title "Machine A at its steady cut: response from the head torque (linearised)"
set logscale x; set logscale y; set xrange [0.5:2000]; set format y "%g"
set ylabel "gain (N m per N m of head torque)"; set yrange [1e-8:*]
plot "OUT/a_steady/frf.csv" using "frequency_Hz":"motor_torque_gain_Nm_per_Nm" with lines title "motor shaft", \
     "" using "frequency_Hz":"electromagnetic_torque_gain_Nm_per_Nm" with lines title "electromagnetic", \
     "" using "frequency_Hz":"torque_K1c_gain_Nm_per_Nm" with lines title "coupling K1c", \
     "" using "frequency_Hz":"torque_6G1_gain_Nm_per_Nm" with lines title "head shaft 6G1"
unset logscale y; set ylabel "phase (deg)"; set xlabel "frequency (Hz)"; set yrange [-180:180]; set ytics 90
plot "OUT/a_steady/frf.csv" using "frequency_Hz":"motor_torque_phase_deg" with lines title "motor shaft", \
     "" using "frequency_Hz":"electromagnetic_torque_phase_deg" with lines title "electromagnetic", \
     "" using "frequency_Hz":"torque_K1c_phase_deg" with lines title "coupling K1c", \
     "" using "frequency_Hz":"torque_6G1_phase_deg" with lines title "head shaft 6G1"
unset multiplot
GP
plot "$OUT/b_frf.png" <<'GP'
set multiplot layout 2,1 title "Machine B at its steady state under the f = {{B/steady:rock:f}} cut's mean load (mean mesh stiffness): response from the head torque"
set logscale x; set logscale y; set xrange [0.5:5000]; set format y "%g"
set ylabel "gain (N m per N m)"; set yrange [1e-8:*]
plot "OUT/b_steady_hm_on/frf.csv" using "frequency_Hz":"em_torque_gain_Nm_per_Nm" with lines title "EM torque, hybrid", \
     "OUT/b_steady_hm_off/frf.csv" using "frequency_Hz":"em_torque_gain_Nm_per_Nm" with lines title "EM torque, traditional", \
     "OUT/b_steady_hm_on/frf.csv" using "frequency_Hz":"hm_torque_gain_Nm_per_Nm" with lines title "HM torque, hybrid"
set ylabel "gain (N per N m)"; set xlabel "frequency (Hz)"; set yrange [*:*]
plot "OUT/b_steady_hm_on/frf.csv" using "frequency_Hz":"force_stage2_sp1_gain_N_per_Nm" with lines title "stage 2 sun-planet 1, hybrid", \
     "OUT/b_steady_hm_off/frf.csv" using "frequency_Hz":"force_stage2_sp1_gain_N_per_Nm" with lines title "stage 2 sun-planet 1, traditional", \
     "OUT/b_steady_hm_on/frf.csv" using "frequency_Hz":"force_stage1_sp1_gain_N_per_Nm" with lines title "stage 1 sun-planet 1, hybrid", \
     "OUT/b_steady_hm_off/frf.csv" using "frequency_Hz":"force_stage1_sp1_gain_N_per_Nm" with lines title "stage 1 sun-planet 1, traditional"
unset multiplot
GP
python3 "$(dirname "$0")/columns.py" "$OUT/b_table4_groups.csv" group,mode_1_Hz,mode_2_Hz,coupler1_mode_Hz,coupler1_mode_damping_ratio > "$OUT/b_groups.dat"
plot "$OUT/b_groups.png" <<'GP'
set multiplot layout 1,2 title "Machine B, coupler 1 groups of Table 4: the modes they move (steady state under the cut's mean load)"
set datafile separator whitespace; set xlabel "Table 4 group"; set xtics 1; set xrange [0.5:7.5]
set ylabel "frequency (Hz)"; set logscale y
plot "OUT/b_groups.dat" using 1:2 with linespoints pt 7 title "mode 1", "" using 1:3 with linespoints pt 5 title "mode 2", \
     "" using 1:4 with points pt 6 ps 2 title "the mode coupler 1 strains most"
unset logscale y; set ylabel "damping ratio of that mode"
plot "OUT/b_groups.dat" using 1:5 with linespoints pt 7 title "coupler-1 mode"
unset multiplot
GP

#!/usr/bin/env bash
# coupling: Table 4's coupler-1 groups under steady load (f = 8) and under the shock, meshing
# forces of both stages ([B] Fig. 16-18), and the O2 optimum beside them.
. "$(dirname "$0")/common.sh"
step "Table 4 groups, steady and shock"
cat > "$OUT/table4_steady.ini" <<INI
[study]
case = $(realpath --relative-to="$OUT" "$DATA_B")/steady.ini
set = mesh.model=tvms
metrics = amplitude_mesh_force_stage1_sp_N, amplitude_mesh_force_stage2_sp_N, peak_mesh_force_stage2_sp_N, mean_em_power_W
[sweep]
mode = list
[parameter k]
key = coupler1.k_Nm_per_rad
values = $TABLE4_K
[parameter c]
key = coupler1.c_Nms_per_rad
values = $TABLE4_C
INI
sed -e 's#steady.ini#shock.ini#' -e 's#mean_em_power_W#peak_em_torque_Nm#' "$OUT/table4_steady.ini" > "$OUT/table4_shock.ini"
"$CUTDRIVE" sweep "$OUT/table4_steady.ini" --out "$OUT/steady" --fresh >/dev/null
"$CUTDRIVE" sweep "$OUT/table4_shock.ini" --out "$OUT/shock" --fresh >/dev/null
step "O2 optimum, time-varying mesh stiffness"
"$CUTDRIVE" optimise coupling studies/coupling.ini --out "$OUT/optimum" --case "$DATA_B/shock.ini" >/dev/null
# the same problem on the mean stiffness (the optimisers' law before issue 20 item 3), and its
# optimum run on the time-varying law: does the ripple move the optimum, and what would the
# mean-stiffness choice cost?
step "O2 optimum, mean mesh stiffness"
sed -e 's#^set = mesh.model=tvms#set = mesh.model=mean#' studies/coupling.ini > "$OUT/coupling_mean.ini"
grep -q '^set = mesh.model=mean' "$OUT/coupling_mean.ini"
"$CUTDRIVE" optimise coupling "$OUT/coupling_mean.ini" --out "$OUT/optimum_mean" --case "$DATA_B/shock.ini" >/dev/null
read -r k_mean c_mean < <(python3 "$(dirname "$0")/coupling_optima.py" --decision "$OUT/optimum_mean/coupling.csv")
# its summary carries wall times, so it stays out of the report (which must regenerate unchanged)
cross=$(mktemp)
trap 'rm -f "$cross"' EXIT
"$CUTDRIVE" simulate "$DATA_B/shock.ini" --set mesh.model=tvms --set coupler1.k_Nm_per_rad="$k_mean" \
  --set coupler1.c_Nms_per_rad="$c_mean" --summary "$cross" --quiet
python3 "$(dirname "$0")/coupling_optima.py" "$OUT" "$cross" \
  "$("$CUTDRIVE" version | cut -d' ' -f1-2), case $DATA_B/shock.ini (studies/report/coupling.sh)" >&2
step plots
# the sweep tables by column name (columns.py: a quoted status cell may hold commas)
python3 "$(dirname "$0")/columns.py" "$OUT/steady/sweep.csv" case,amplitude_mesh_force_stage1_sp_N,amplitude_mesh_force_stage2_sp_N > "$OUT/steady.dat"
python3 "$(dirname "$0")/columns.py" "$OUT/shock/sweep.csv" case,peak_mesh_force_stage2_sp_N > "$OUT/shock.dat"
plot "$OUT/groups.png" <<'GP'
set multiplot layout 1,2 title "Machine B, coupler 1 groups of Table 4 (time-varying mesh stiffness)"
set style data linespoints
set xlabel "Table 4 group"; set xtics 1; set xrange [0.5:7.5]
set ylabel "meshing-force amplitude, steady f = 8 (kN)"
set datafile separator whitespace
plot "OUT/steady.dat" using ($1+1):($2/1e3) pt 7 title "stage 1 sun-planet", "" using ($1+1):($3/1e3) pt 5 title "stage 2 sun-planet"
set ylabel "meshing-force peak, shock (kN)"
plot "OUT/shock.dat" using ($1+1):($2/1e3) pt 7 title "stage 2 sun-planet"
unset multiplot
GP

# Shared by the study scripts of Makefile.studies: paths, a progress line, gnuplot set-up.
# Each script runs from the repository root with CUTDRIVE (the program) and OUT (its folder).
set -euo pipefail
: "${CUTDRIVE:=build/cutdrive}"
# the data folders the studies read: point them at your own machine's files (same file names)
: "${DATA_A:=data/r130}"
: "${DATA_B:=data/hybrid}"
: "${OUT:?OUT, the report folder of the study, is not set}"
mkdir -p "$OUT"
# [B] Table 4: the seven groups of coupler 1 (stiffness N m/rad, damping N m s/rad), in order;
# the coupling and modes studies run them
TABLE4_K="1e4, 1e4, 1e3, 1e4, 1e5, 1e6, 1e4"
TABLE4_C="0, 10, 1e2, 1e2, 1e2, 1e2, 1e3"
study=$(basename "$OUT")
step() { printf '[%s] %s\n' "$study" "$*" >&2; }
# finished COMMAND...: runs a sweep or optimisation whose table is the result even when some of
# its rows failed or are infeasible (exit 3, the table shows each row's status); any other
# failure (1 the run failed, 2 bad input) stops the report
finished() {
  local rc=0
  "$@" || rc=$?
  if [ "$rc" -ne 0 ] && [ "$rc" -ne 3 ]; then
    printf '[%s] failed (exit %d): %s\n' "$study" "$rc" "$*" >&2
    exit "$rc"
  fi
}
# data_value '{{A/cutting:inverter:f_ref_Hz}}': a number of the machine's data (fill_targets.py)
data_value() { echo "$1" | python3 "$(dirname "${BASH_SOURCE[0]}")/fill_targets.py" "$DATA_A" "$DATA_B"; }
# plot FILE.png <<'GP' ... GP : a gnuplot script drawn into a 1100 x 650 PNG, readable in a
# report. "OUT/" stands for the study's folder; {{A/targets_cutting:mean torque}} for a published
# figure of the data's targets files (fill_targets.py: never typed in here). Tables and traces
# have a header line: plot their columns by name, using "t_s":"motor_torque_Nm". PLOT_SCRIPTS=dir
# keeps each plot's filled script there (tests/report_own_machine.sh reads their titles).
plot() {
  local png=$1
  { printf 'set terminal pngcairo noenhanced size 1100,650 font "DejaVu Sans,12" linewidth 1.5\n'
    printf 'set output "%s"\nset datafile separator ","\nset datafile commentschars "#"\n' "$png"
    printf 'set key outside right top box\nset grid\nset border lw 1\n'
    sed "s#OUT/#$OUT/#g" | python3 "$(dirname "${BASH_SOURCE[0]}")/fill_targets.py" "$DATA_A" "$DATA_B"
  } | if [ -n "${PLOT_SCRIPTS:-}" ]; then tee "$PLOT_SCRIPTS/$study-$(basename "$png" .png).gp"; else cat; fi | gnuplot
}

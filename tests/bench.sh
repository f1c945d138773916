#!/usr/bin/env bash
# Benchmarks: each prints its own figures. Timings are only comparable within one run.
# Usage: tests/bench.sh PATH/TO/cutdrive [BASELINE/cutdrive BASELINE_CHECKOUT]  (from the repository root)
# With a baseline (another build, e.g. main's, and the checkout whose data it reads; or
# CUTDRIVE_BASELINE and CUTDRIVE_BASELINE_DIR) the headline cases and the 32-case sweep are also
# timed with it in the same run, and the comparison goes to $BENCH_OUT (reports/bench) as
# CSV and Markdown, which the report's index links.
set -euo pipefail
bin=${1:-build/cutdrive}
base=${2:-${CUTDRIVE_BASELINE:-}}
base_dir=${3:-${CUTDRIVE_BASELINE_DIR:-.}}
out=${BENCH_OUT:-reports/bench}
headline() { # CASE NAME [OPTION]: the bench of one headline case, beside the baseline when there is one
  if [ -n "$base" ]; then
    "$bin" bench "$1" --baseline "$base" --baseline-dir "$base_dir" --out "$out/$2" ${3:-}
  elif [ -z "${3:-}" ]; then
    "$bin" bench "$1"
  fi
}
headline data/r130/cutting.ini cutting
# machine B: the shock case with the time-varying mesh stiffness (issue 6)
headline data/hybrid/shock.ini shock
# the switching inverter's cut beside the baseline (issue 20 item 4; its own figures are in the first bench)
headline data/r130/cutting_svpwm.ini cutting_svpwm "--baseline-only --repeat 2"
# O1 (issue 7): the head-speed schedule for six rock strengths, on 1 and 2 threads
o1_out=${TMPDIR:-/tmp}/cutdrive_bench_speed
wall() { local t0 t1; t0=$(date +%s.%N); "$@" >/dev/null; t1=$(date +%s.%N); awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }'; }
# the 32-case sweep (studies/bench_sweep.ini) on 1 and 2 threads (issue 20 item 5: speed-up >= 1.9)
sweep_walls() { # BIN CASE: "1-thread 2-thread" seconds, the best of 3 each
  local b=$1 c=$2 n w best1=1e9 best2=1e9
  for n in 1 2 3; do
    w=$(wall "$b" sweep studies/bench_sweep.ini --case "$c" --out "$out_tmp/sweep1" --threads 1 --fresh)
    best1=$(awk -v a="$best1" -v b="$w" 'BEGIN { print (b < a ? b : a) }')
    w=$(wall "$b" sweep studies/bench_sweep.ini --case "$c" --out "$out_tmp/sweep2" --threads 2 --fresh)
    best2=$(awk -v a="$best2" -v b="$w" 'BEGIN { print (b < a ? b : a) }')
  done
  echo "$best1 $best2"
}
# Why the speed-up is what it is, from CPU times (the machine's other load does not enter them):
# the 1-thread sweep's process CPU time, and each case's CPU time from its journal (cpu_s). The
# process's time outside the cases is the serial part (start-up, loading and checking the study,
# the tables); the cases dealt in their order to 2 threads, each to the first free one
# (schedule(dynamic, 1)), give the parallel part's makespan. Prints "sum max serial ideal lpt".
sweep_costs() { # BIN CASE
  local b=$1 c=$2 cpu TIMEFORMAT='%3U %3S'
  cpu=$( { time "$b" sweep studies/bench_sweep.ini --case "$c" --out "$out_tmp/costs" --threads 1 --fresh >/dev/null 2>&1; } 2>&1 )
  awk -F'\t' -v cpu="$cpu" 'NR > 1 { t[$3] = $6; n++ }
    END {
      split(cpu, u, " "); total = u[1] + u[2]
      for (i = 0; i < n; i++) { sum += t[i]; if (t[i] > mx) mx = t[i] }
      a = b = 0; for (i = 0; i < n; i++) { if (a <= b) a += t[i]; else b += t[i] }
      ms = a > b ? a : b
      for (i = 0; i < n; i++) s[i] = t[i]; # longest first: the best order a scheduler could know
      for (i = 0; i < n; i++) for (j = i + 1; j < n; j++) if (s[j] > s[i]) { x = s[i]; s[i] = s[j]; s[j] = x }
      a = b = 0; for (i = 0; i < n; i++) { if (a <= b) a += s[i]; else b += s[i] }
      lpt = a > b ? a : b
      serial = total - sum; if (serial < 0) serial = 0
      printf "%.4f %.4f %.4f %.4f %.4f\n", sum, mx, serial, (serial + sum) / (serial + ms), (serial + sum) / (serial + lpt)
    }' "$out_tmp/costs/sweep.journal"
  { echo "case,wall_s,cpu_s"; awk -F'\t' 'NR > 1 { print $3 "," $5 "," $6 }' "$out_tmp/costs/sweep.journal" | sort -t, -k1,1n; } > "$out_tmp/cases.csv"
}
out_tmp=$(mktemp -d)
trap 'rm -rf "$out_tmp"' EXIT
read -r s1 s2 < <(sweep_walls "$bin" data/r130/cutting.ini)
printf 'sweep of 32 cases (studies/bench_sweep.ini, best of 3): 1 thread %.2f s, 2 threads %.2f s, speed-up %.2f (aim: >= 1.9)\n' \
  "$s1" "$s2" "$(awk -v a="$s1" -v b="$s2" 'BEGIN { print a / b }')"
read -r c_sum c_max c_serial c_ideal c_lpt < <(sweep_costs "$bin" data/r130/cutting.ini)
printf '  its CPU times on 1 thread: the 32 cases %.3f s (the longest %.4f s), outside them %.3f s (serial fraction %.2f %%); ideal 2-thread speed-up %.3f in case order, %.3f longest first\n' \
  "$c_sum" "$c_max" "$c_serial" "$(awk -v a="$c_serial" -v b="$c_sum" 'BEGIN { print 100 * a / (a + b) }')" "$c_ideal" "$c_lpt"
if [ -n "$base" ]; then
  read -r b1 b2 < <(sweep_walls "$base" "$base_dir/data/r130/cutting.ini")
  printf 'the same with the baseline %s: 1 thread %.2f s, 2 threads %.2f s, speed-up %.2f\n' "$base" "$b1" "$b2" \
    "$(awk -v a="$b1" -v b="$b2" 'BEGIN { print a / b }')"
  mkdir -p "$out"
  {
    echo "# cutdrive $("$bin" version | cut -d' ' -f2) bench: the 32-case sweep (studies/bench_sweep.ini, 1 s of cutting each) beside the baseline $base, measured in the same run"
    echo "# wall times of the whole command, the best of 3 runs each; ratio = this build / baseline"
    echo "quantity,unit,this_build,baseline,ratio"
    awk -v a="$s1" -v b="$b1" 'BEGIN { printf "sweep on 1 thread,s,%.4g,%.4g,%.4g\n", a, b, a / b }'
    awk -v a="$s2" -v b="$b2" 'BEGIN { printf "sweep on 2 threads,s,%.4g,%.4g,%.4g\n", a, b, a / b }'
    awk -v a="$s1" -v b="$s2" -v c="$b1" -v d="$b2" 'BEGIN { printf "2-thread speed-up,,%.4g,%.4g,%.4g\n", a / b, c / d, (a / b) / (c / d) }'
    # CPU-time analysis of this build only (the baseline's journal has no cpu_s)
    echo "cases' CPU time on 1 thread,s,$c_sum,,"
    echo "CPU time outside the cases (serial),s,$c_serial,,"
    awk -v a="$c_serial" -v b="$c_sum" 'BEGIN { printf "serial fraction,%%,%.4g,,\n", 100 * a / (a + b) }'
    echo "ideal 2-thread speed-up (case order),,$c_ideal,,"
    echo "ideal 2-thread speed-up (longest first),,$c_lpt,,"
  } > "$out/sweep.csv"
  cp "$out_tmp/cases.csv" "$out/sweep_cases.csv" # each case's wall and CPU time on 1 thread
  awk -F, 'BEGIN { print "## bench: the 32-case sweep beside the baseline"; print "" }
    /^# / { print "- " substr($0, 3); next }
    !h { print ""; print "| " $1 " | " $2 " | " $3 " | " $4 " | " $5 " |"; print "|---|---|---|---|---|"; h = 1; next }
    { print "| " $1 " | " $2 " | " $3 " | " $4 " | " $5 " |" }' "$out/sweep.csv" > "$out/sweep.md"
fi
w1=$(wall "$bin" optimise speed studies/bench_speed.ini --out "$o1_out" --threads 1)
w2=$(wall "$bin" optimise speed studies/bench_speed.ini --out "$o1_out" --threads 2)
printf 'optimise speed (O1, 6 rock strengths, studies/bench_speed.ini): 1 thread %.2f s, 2 threads %.2f s, speed-up %.2f (targets: <= 15 s on 2 cores, speed-up >= 1.8)\n' "$w1" "$w2" "$(awk -v a="$w1" -v b="$w2" 'BEGIN { print a / b }')"
# replicates (issue 16 item 9): 200 seeds of the 50 Hz cut, on 1 and 2 threads
r1=$(wall "$bin" simulate data/r130/cutting.ini --replicates 200 --threads 1 --quiet --summary /dev/null)
r2=$(wall "$bin" simulate data/r130/cutting.ini --replicates 200 --threads 2 --quiet --summary /dev/null)
printf 'simulate --replicates 200 (data/r130/cutting.ini): 1 thread %.2f s, 2 threads %.2f s, speed-up %.2f (aim: >= 1.8 on 2 threads)\n' \
  "$r1" "$r2" "$(awk -v a="$r1" -v b="$r2" 'BEGIN { print a / b }')"
# fit-motor on the 4,002 public IEC motors (MODELS.md O4, issue 4): quality report and wall time
iec=../shared/data/motors/iec_test_set.csv
# exit 3: the table is written and some motors do not fit (the report says how many): a result
if [ -f "$iec" ]; then
  rc=0
  "$bin" fit-motor --csv "$iec" --out "${TMPDIR:-/tmp}/cutdrive_fit_iec.csv" --threads 2 || rc=$?
  [ "$rc" -eq 0 ] || [ "$rc" -eq 3 ] || { echo "bench fit-motor: failed (exit $rc)"; exit "$rc"; }
else
  echo "bench fit-motor: $iec not found, skipped"
fi

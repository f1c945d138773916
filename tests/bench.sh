#!/usr/bin/env bash
# Benchmarks: each prints its own figures. Timings are only comparable within one run.
# Usage: tests/bench.sh PATH/TO/cutdrive   (run from the repository root)
set -euo pipefail
bin=${1:-build/cutdrive}
"$bin" bench data/r130/cutting.ini
# machine B: the shock case with the time-varying mesh stiffness (issue 6)
"$bin" bench data/hybrid/shock.ini
# O1 (issue 7): the head-speed schedule for six rock strengths, on 1 and 2 threads
out=${TMPDIR:-/tmp}/cutdrive_bench_speed
wall() { local t0 t1; t0=$(date +%s.%N); "$@" >/dev/null; t1=$(date +%s.%N); awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }'; }
w1=$(wall "$bin" optimise speed studies/bench_speed.ini --out "$out" --threads 1)
w2=$(wall "$bin" optimise speed studies/bench_speed.ini --out "$out" --threads 2)
printf 'optimise speed (O1, 6 rock strengths, studies/bench_speed.ini): 1 thread %.2f s, 2 threads %.2f s, speed-up %.2f (targets: <= 15 s on 2 cores, speed-up >= 1.8)\n' "$w1" "$w2" "$(awk -v a="$w1" -v b="$w2" 'BEGIN { print a / b }')"
# replicates (issue 16 item 9): 200 seeds of the 50 Hz cut, on 1 and 2 threads
r1=$(wall "$bin" simulate data/r130/cutting.ini --replicates 200 --threads 1 --quiet --summary /dev/null)
r2=$(wall "$bin" simulate data/r130/cutting.ini --replicates 200 --threads 2 --quiet --summary /dev/null)
printf 'simulate --replicates 200 (data/r130/cutting.ini): 1 thread %.2f s, 2 threads %.2f s, speed-up %.2f (aim: >= 1.8 on 2 threads)\n' \
  "$r1" "$r2" "$(awk -v a="$r1" -v b="$r2" 'BEGIN { print a / b }')"
# fit-motor on the 4,002 public IEC motors (MODELS.md O4, issue 4): quality report and wall time
iec=../shared/data/motors/iec_test_set.csv
if [ -f "$iec" ]; then "$bin" fit-motor --csv "$iec" --out "${TMPDIR:-/tmp}/cutdrive_fit_iec.csv"; else echo "bench fit-motor: $iec not found, skipped"; fi

#!/usr/bin/env bash
# Benchmarks: each prints its own figures. Timings are only comparable within one run.
# Usage: tests/bench.sh PATH/TO/cutdrive   (run from the repository root)
set -euo pipefail
bin=${1:-build/cutdrive}
"$bin" bench data/r130/cutting.ini
# machine B: the shock case with the time-varying mesh stiffness (issue 6)
"$bin" bench data/hybrid/shock.ini
# fit-motor on the 4,002 public IEC motors (MODELS.md O4, issue 4): quality report and wall time
iec=../shared/data/motors/iec_test_set.csv
if [ -f "$iec" ]; then "$bin" fit-motor --csv "$iec" --out "${TMPDIR:-/tmp}/cutdrive_fit_iec.csv"; else echo "bench fit-motor: $iec not found, skipped"; fi

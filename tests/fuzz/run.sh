#!/usr/bin/env bash
# Fuzzes the parameter loader, the CSV reader, the case loader, the study loader with the sweep's
# grid builder, and the journal (open, append, reopen) for a bounded time.
#   tests/fuzz/run.sh [TOTAL_SECONDS]      default 60, split evenly between the five fuzzers
# Configures build-fuzz/ with clang and -DCUTDRIVE_FUZZ=ON, builds the fuzzers, makes the seed
# corpus from data/ (and ../shared/data/motors/iec_test_set.csv when present) plus
# tests/fuzz/seeds/, then runs each fuzzer. Exit 0 when nothing was found; 1 on any crash, sanitizer report, leak, timeout
# (5 s per input) or out-of-memory (2 GB): the input is under build-fuzz/fuzz-artifacts/ (replay
# it with build-fuzz/<fuzzer> FILE; once fixed, copy it into tests/fuzz/regressions/).
# Environment: CUTDRIVE_FUZZ_BUILD_DIR (default build-fuzz), CUTDRIVE_FUZZ_SEED (libFuzzer -seed),
# CUTDRIVE_FUZZ_TARGETS (default "fuzz_params fuzz_csv fuzz_case fuzz_study fuzz_journal").
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
total=${1:-60}
if ! [[ "$total" =~ ^[0-9]+$ ]] || [ "$total" -lt 1 ]; then
  echo "usage: $0 [TOTAL_SECONDS]" >&2
  exit 2
fi
if ! command -v clang >/dev/null 2>&1; then
  echo "tests/fuzz/run.sh: clang is not installed (Debian: apt-get install clang libclang-rt-14-dev libomp-dev)" >&2
  exit 2
fi
bdir=${CUTDRIVE_FUZZ_BUILD_DIR:-$root/build-fuzz}
read -r -a targets <<<"${CUTDRIVE_FUZZ_TARGETS:-fuzz_params fuzz_csv fuzz_case fuzz_study fuzz_journal}"
per=$(( total / ${#targets[@]} ))
[ "$per" -ge 1 ] || per=1

cmake -S "$root" -B "$bdir" -DCMAKE_C_COMPILER=clang -DCMAKE_BUILD_TYPE=Debug -DCUTDRIVE_FUZZ=ON >/dev/null
cmake --build "$bdir" -j"$(nproc)" --target "${targets[@]}"

# ---- seed corpus: regenerated every run; new inputs accumulate in fuzz-corpus/
seeds=$bdir/fuzz-seeds
rm -rf "$seeds" "$bdir/fuzz-tmp"
mkdir -p "$seeds/fuzz_params" "$seeds/fuzz_csv" "$seeds/fuzz_case" "$seeds/fuzz_study" "$seeds/fuzz_journal" "$bdir/fuzz-tmp"
flat() { local rel=${1#"$root"/}; echo "${rel//\//_}"; }
while IFS= read -r f; do
  cp "$f" "$seeds/fuzz_params/$(flat "$f")"
done < <(find "$root/data" "$root/tests/data" -type f -name '*.ini' 2>/dev/null | sort)
while IFS= read -r f; do
  cp "$f" "$seeds/fuzz_csv/$(flat "$f")"
done < <(find "$root/data" "$root/tests/data" -type f -name '*.csv' 2>/dev/null | sort)
for f in "$root"/data/r130/*.ini; do
  [ -e "$f" ] && cp "$f" "$seeds/fuzz_case/$(flat "$f")"
done
# the shipped study files seed fuzz_study (their case paths hold '/': the harness then sees only
# their structure, the hand-written seeds in tests/fuzz/seeds/fuzz_study/ load)
for f in "$root"/studies/*.ini "$root"/tests/data/mpi_sweep.ini; do
  [ -e "$f" ] && cp "$f" "$seeds/fuzz_study/$(flat "$f")"
done
# override-mode seeds of fuzz_case: every entry of a shipped file as "section.key=value" on top
# of the cutting case (file-name keys left out: fuzz_case rejects them)
for f in "$root"/data/r130/*.ini; do
  [ -e "$f" ] || continue
  awk 'BEGIN { print "#overrides cutting.ini" }
       { sub(/\r$/, "") }
       /^[ \t]*[;#]/ { next }
       /^[ \t]*\[/ { s = $0; sub(/^[ \t]*\[/, "", s); sub(/\].*/, "", s); next }
       /=/ && s != "" {
         k = $0; sub(/=.*/, "", k); gsub(/[ \t]/, "", k)
         v = $0; sub(/^[^=]*=/, "", v); sub(/[ \t][;#].*/, "", v); gsub(/^[ \t]+|[ \t]+$/, "", v)
         if (k != "lacing" && k != "include" && v !~ /\//) print s "." k "=" v
       }' "$f" >"$seeds/fuzz_case/overrides_$(basename "$f")"
done
# hand-written seeds for what data/ does not exercise
for t in "${targets[@]}"; do
  if [ -d "$root/tests/fuzz/seeds/$t" ]; then
    cp "$root/tests/fuzz/seeds/$t"/* "$seeds/$t/" 2>/dev/null || true
  fi
done
iec=$root/../shared/data/motors/iec_test_set.csv
if [ -f "$iec" ]; then
  head -n 100 "$iec" >"$seeds/fuzz_csv/iec_test_set_head.csv"
fi

export TMPDIR=$bdir/fuzz-tmp
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0:halt_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
export CUTDRIVE_FUZZ_DATA=$root/data/r130

status=0
for t in "${targets[@]}"; do
  corpus=$bdir/fuzz-corpus/$t
  art=$bdir/fuzz-artifacts/$t
  log=$bdir/fuzz-logs/$t.log
  rm -rf "$art"
  mkdir -p "$corpus" "$art" "$(dirname "$log")"
  case $t in
    fuzz_csv) dict=$root/tests/fuzz/csv.dict ;;
    *) dict=$root/tests/fuzz/ini.dict ;;
  esac
  extra=()
  [ -n "${CUTDRIVE_FUZZ_SEED:-}" ] && extra+=("-seed=$CUTDRIVE_FUZZ_SEED")
  rc=0
  "$bdir/$t" -max_total_time="$per" -max_len=8192 -timeout=5 -rss_limit_mb=2048 \
    -dict="$dict" -artifact_prefix="$art/" -print_final_stats=1 "${extra[@]}" \
    "$corpus" "$seeds/$t" "$root/tests/fuzz/regressions" >"$log" 2>&1 || rc=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  speed=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -n 1)
  units=$(find "$corpus" -type f | wc -l)
  found=$(find "$art" -type f | wc -l)
  if [ "$rc" -ne 0 ] || [ "$found" -ne 0 ]; then
    echo "$t: FAILED (exit $rc) after ${execs:-?} executions; log $log"
    tail -n 40 "$log"
    find "$art" -type f -printf '  input: %p\n'
    status=1
  else
    echo "$t: ok, ${per} s, ${execs:-?} executions (${speed:-?}/s), corpus ${units} new inputs"
  fi
done
exit "$status"

#!/usr/bin/env bash
# The MPI runner (issues 7 and 16): over 2 processes a sweep, a shard of a sweep and the
# optimisations give the same tables as one process.
#   tests/mpi_sweep.sh PATH/TO/cutdrive (built with -DCUTDRIVE_MPI=ON), run from the repository root
set -euo pipefail
bin=$1
out=${TMPDIR:-/tmp}/cutdrive_mpi_sweep.$$
rm -rf "$out"
export OMP_NUM_THREADS=1
mpi() { timeout 300 mpirun --allow-run-as-root --oversubscribe -np 2 "$bin" "$@"; }
same() { # same FILE_A FILE_B WHAT
  if ! cmp "$1" "$2"; then
    echo "mpi_sweep: $3: the 2-process table differs from the 1-process table" >&2
    diff "$1" "$2" >&2 || true
    exit 1
  fi
}

"$bin" sweep tests/data/mpi_sweep.ini --out "$out/single" --threads 1
mpi sweep tests/data/mpi_sweep.ini --out "$out/mpi" --threads 1
same "$out/single/sweep.csv" "$out/mpi/sweep.csv" "sweep"
rows=$(($(grep -vc "^#" "$out/mpi/sweep.csv") - 1))
[ "$rows" -eq 6 ] || { echo "mpi_sweep: expected 6 cases, got $rows" >&2; exit 1; }
echo "mpi_sweep: 6 cases, 2 processes, same table as 1 process"

# a shard of a job array run under mpirun (its cases dealt out to the ranks), the other shard in
# one process: merged, the one-process table
mpi sweep tests/data/mpi_sweep.ini --out "$out/shard1" --threads 1 --shard 1/2
"$bin" sweep tests/data/mpi_sweep.ini --out "$out/shard2" --threads 1 --shard 2/2
"$bin" merge --out "$out/merged" "$out/shard1" "$out/shard2"
same "$out/single/sweep.csv" "$out/merged/sweep.csv" "sweep --shard 1/2 under mpirun, merged"
same "$out/single/sweep.md" "$out/merged/sweep.md" "sweep --shard 1/2 under mpirun, merged (Markdown)"
echo "mpi_sweep: shard 1/2 over 2 processes and shard 2/2 merged: the same table as 1 process"

# optimise: the (problem, start) tasks spread over the ranks, rank 0 writes the tables. speed:
# two rocks with the output variant (4 problems x 2 starts); coupling: the comparison points, the
# starts and the start from the best point
for kind in speed coupling; do
  table=$([ "$kind" = speed ] && echo speed_schedule || echo "$kind")
  "$bin" optimise "$kind" "studies/examples/optimise_$kind.ini" --out "$out/opt1_$kind" --threads 1 >/dev/null
  mpi optimise "$kind" "studies/examples/optimise_$kind.ini" --out "$out/opt2_$kind" --threads 1 >"$out/opt2_$kind.log"
  same "$out/opt1_$kind/$table.csv" "$out/opt2_$kind/$table.csv" "optimise $kind"
  same "$out/opt1_$kind/$table.md" "$out/opt2_$kind/$table.md" "optimise $kind (Markdown)"
  # one report, not one per process
  n=$(grep -c "cutdrive optimise $kind: tables in" "$out/opt2_$kind.log" || true)
  [ "$n" -eq 1 ] || { echo "mpi_sweep: optimise $kind under 2 processes reported $n times" >&2; exit 1; }
  echo "mpi_sweep: optimise $kind over 2 processes: the same table as 1 process"
done
rm -rf "$out"

#!/usr/bin/env bash
# The test command of the README: installs what is missing (Debian 12, as root), builds in
# build/ and runs the whole CTest suite, then again in build-asan/ under AddressSanitizer,
# LeakSanitizer and UndefinedBehaviorSanitizer (any report fails the run), then runs the MPI
# sweep check in build-mpi/ (mpirun -np 2), then fuzzes the
# input loaders for a bounded time (tests/fuzz/run.sh). Non-zero on failure.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tests/install_deps.sh
jobs=$(nproc)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j2

cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DCUTDRIVE_SANITIZE=ON
cmake --build build-asan -j"$jobs"
# any sanitizer report exits 86, a status no test expects of a failing run (tests/testkit.h)
ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:abort_on_error=0:exitcode=86 \
UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1:exitcode=86 \
  ctest --test-dir build-asan --output-on-failure -j2

# the MPI runner: a sweep over mpirun -np 2 gives the one-process table (Open MPI)
cmake -S . -B build-mpi -DCMAKE_BUILD_TYPE=Release -DCUTDRIVE_MPI=ON
cmake --build build-mpi -j"$jobs" --target cutdrive
ctest --test-dir build-mpi --output-on-failure -R mpi_sweep

# bounded fuzzing of the parameter, CSV and case loaders (libFuzzer, clang)
bash tests/fuzz/run.sh 60

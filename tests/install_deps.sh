#!/usr/bin/env bash
# Installs the Debian 12 packages cutdrive needs, only those that are missing.
set -euo pipefail
# python3-*: the Python module (python/cutdrive: NumPy; SciPy, matplotlib and pandas for its optional parts and tests)
# libzip-dev: the FMU's archive (cutdrive export-fmu, the test importer)
pkgs=(build-essential cmake libsundials-dev libnlopt-dev liblapack-dev libzip-dev gnuplot-nox clang libclang-rt-dev libomp-dev libopenmpi-dev openmpi-bin
      python3 python3-numpy python3-scipy python3-matplotlib python3-pandas)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}"
fi

#!/usr/bin/env bash
# Installs the Debian 12 packages cutdrive needs, only those that are missing.
set -euo pipefail
pkgs=(build-essential cmake libsundials-dev libnlopt-dev liblapack-dev libzip-dev gnuplot-nox clang libclang-rt-dev libomp-dev libopenmpi-dev openmpi-bin)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}"
fi

#!/usr/bin/env bash
# Installs the Debian packages granwave needs to build, test and plot. Safe to re-run:
# it only calls apt-get when something is missing. Needs root (or sudo).
set -euo pipefail

packages=(
  build-essential cmake pkg-config git clang-format
  openmpi-bin libopenmpi-dev
  libhdf5-openmpi-dev hdf5-tools
  libfftw3-dev
  liblapack-dev
  libhwy-dev
  libtomlplusplus-dev libcli11-dev nlohmann-json3-dev
  petsc-dev slepc-dev
  libgtest-dev libbenchmark-dev
  python3 python3-h5py python3-matplotlib python3-numpy python3-xarray python3-h5netcdf
  lammps
  time
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -q
$sudo apt-get install -y -q --no-install-recommends "${missing[@]}"

#!/usr/bin/env bash
# Installs the Debian 12 packages Seiche needs to build, test and post-process. Idempotent:
# when everything is present it changes nothing and asks no package server.
set -euo pipefail

packages=(
  build-essential cmake            # compiler and build system
  libdeal.ii-dev                   # deal.II 9.4 with Trilinos ML, PETSc, SLEPc, ARPACK, HDF5, gmsh API
  libeigen3-dev                    # dense and sparse algebra of the mbd and sph modules
  libopenblas0-pthread             # optimised BLAS for CHOLMOD (reduction: ~10x the reference BLAS)
  libhdf5-dev libhdf5-openmpi-dev  # superelement files (the OpenMPI build deal.II links)
  gmsh libgmsh-dev                 # meshing the load cell
  nlohmann-json3-dev               # summary.json
  libgtest-dev                     # unit tests
  python3 python3-numpy python3-scipy python3-matplotlib python3-h5py  # post-processing
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
$SUDO apt-get update
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends "${missing[@]}"

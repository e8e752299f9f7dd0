#!/usr/bin/env bash
# Installs the Debian 12 packages tailsweep needs (idempotent; fast when all
# are present), then configures and builds a Release tree in build/.
#   scripts/setup.sh            install + build
#   scripts/setup.sh --no-build install only
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config git time
  libeigen3-dev libtbb-dev libhdf5-dev zlib1g-dev libnlopt-dev libnlopt-cxx-dev
  nlohmann-json3-dev libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev
  python3 python3-numpy python3-h5py python3-h5netcdf python3-xarray
  python3-pandas python3-matplotlib netcdf-bin strace
  clang libclang-rt-14-dev
  openmpi-bin libopenmpi-dev
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

if [ "${1:-}" = "--no-build" ]; then exit 0; fi

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${TAILSWEEP_BUILD_DIR:-$root/build}"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release ${TAILSWEEP_CMAKE_ARGS:-}
cmake --build "$build" -j "$(nproc)"

#!/usr/bin/env bash
# Sets up (Debian packages), builds with warnings as errors and runs every
# test in parallel.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
TAILSWEEP_CMAKE_ARGS="${TAILSWEEP_CMAKE_ARGS:-} -DTAILSWEEP_WERROR=ON" bash "$root/scripts/setup.sh"
build="${TAILSWEEP_BUILD_DIR:-$root/build}"
ctest --test-dir "$build" -j "${TAILSWEEP_TEST_JOBS:-2}" --output-on-failure

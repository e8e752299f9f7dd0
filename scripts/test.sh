#!/usr/bin/env bash
# Sets up (Debian packages), builds with warnings as errors, runs every
# test in parallel; with TAILSWEEP_SANITIZERS=1, then the sanitizer and
# fuzzing stage (scripts/sanitizers.sh).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
TAILSWEEP_CMAKE_ARGS="${TAILSWEEP_CMAKE_ARGS:-} -DTAILSWEEP_WERROR=ON" bash "$root/scripts/setup.sh"
build="${TAILSWEEP_BUILD_DIR:-$root/build}"
ctest --test-dir "$build" -j "${TAILSWEEP_TEST_JOBS:-2}" --output-on-failure
# ASan+UBSan unit tests, TSan runner and journal tests, libFuzzer on the
# parsers (CI sets it: .ci/run).
if [ "${TAILSWEEP_SANITIZERS:-0}" != 0 ]; then
  TAILSWEEP_BUILD_DIR="$build" bash "$root/scripts/sanitizers.sh"
fi

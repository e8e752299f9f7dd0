#!/usr/bin/env bash
# Sanitizer and fuzzing stage of CI (scripts/test.sh runs it after the
# Release tests): an ASan+UBSan build of the unit tests of the layers that
# parse, journal and write (model, outputs, jobs' spec, journal and progress
# tests: where bad input, damaged journals and the file reader once corrupted
# memory), libFuzzer (clang) on the spec and vehicle parsers for
# TAILSWEEP_FUZZ_SECONDS (default 60) over tests/fuzz/corpus, and a TSan run
# of every journal and runner test (TAILSWEEP_TSAN_REPEAT times, default 1;
# jobs/src/tsan_edges.hpp tells TSan TBB's task hand-offs). The engine's
# numerical tests and the paper transitions stay out of ASan: they run
# minutes under the sanitizers and touch no parsing or threading.
# Build trees: $TAILSWEEP_BUILD_DIR-asan (clang) and -tsan (gcc), -O1, only
# the targets run. Each stage prints its start time.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
base="${TAILSWEEP_BUILD_DIR:-$root/build}"
jobs="$(nproc)"
# -O1: sanitizer builds compile faster and still run the tests quickly.
common=(-G Ninja -DCMAKE_BUILD_TYPE=None "-DCMAKE_CXX_FLAGS=-O1" -DTAILSWEEP_BUILD_BENCH=OFF)
# shellcheck disable=SC2206
extra=(${TAILSWEEP_CMAKE_ARGS:-})
asan_targets=(model_dynamics_test model_json_file_test model_vehicle_test outputs_h5_test outputs_sweep_file_test
              outputs_transition_file_test write_synthetic_file jobs_spec_test jobs_journal_test jobs_progress_test
              tailsweep_fuzz_parsers)
asan_tests='^(model|outputs)\.|^jobs\.(Spec|Journal|Progress)'
tsan_tests='^jobs\.(Journal|Runner)\.'

stage() { echo "== sanitizers: $* ($(date -u +%H:%M:%S))"; }

# One clang tree serves the ASan+UBSan tests and the fuzz target (its
# libraries carry libFuzzer's coverage instrumentation, which the tests
# ignore): one library build fewer than two trees.
stage "clang ASan+UBSan build of the unit tests and the fuzz target"
CC=clang CXX=clang++ cmake -S "$root" -B "$base-asan" "${common[@]}" "${extra[@]}" -DTAILSWEEP_FUZZ=ON \
  -DTAILSWEEP_SANITIZE=address,undefined >/dev/null
cmake --build "$base-asan" -j "$jobs" --target "${asan_targets[@]}"
stage "ASan+UBSan unit tests"
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir "$base-asan" -j "${TAILSWEEP_TEST_JOBS:-2}" --output-on-failure -R "$asan_tests" -E 'python|figures'

stage "fuzzing for ${TAILSWEEP_FUZZ_SECONDS:-60} s"
found="$(mktemp -d)"  # new inputs go here, never into the repository's corpus
trap 'rm -rf "$found"' EXIT
"$base-asan/tests/fuzz/tailsweep_fuzz_parsers" -max_len=1048576 -max_total_time="${TAILSWEEP_FUZZ_SECONDS:-60}" \
  -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$base-asan/" "$found" "$root/tests/fuzz/corpus"

stage "TSan build of the runner and journal tests"
cmake -S "$root" -B "$base-tsan" "${common[@]}" "${extra[@]}" -DTAILSWEEP_SANITIZE=thread >/dev/null
cmake --build "$base-tsan" -j "$jobs" --target jobs_runner_test jobs_journal_test
stage "TSan runner and journal tests"
TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$root/tests/tsan.supp" \
  ctest --test-dir "$base-tsan" -j "${TAILSWEEP_TEST_JOBS:-2}" --output-on-failure -R "$tsan_tests" \
  --repeat until-fail:"${TAILSWEEP_TSAN_REPEAT:-1}"
stage "done"

#!/usr/bin/env bash
# Sanitizer and fuzzing stage of CI (scripts/test.sh runs it after the
# Release tests):
# * ASan+UBSan (clang, leaks checked, UBSan halts on the first error) over
#   every unit test: every CTest test labelled `unit` (each GoogleTest
#   executable registered by tailsweep_test() in tests/CMakeLists.txt and
#   outputs.write_synthetic_file), built by the target tailsweep_unit_tests,
#   so that a new test executable is never left out. Left out: the Python,
#   CLI and example tests (tests/tools, outputs' Python readers), which run
#   the same library code on the big examples through the `tailsweep`
#   binary (the runner, journal, writer and parsers are covered by the unit
#   tests; the examples would take hours under ASan).
#   Smaller problems under ASan (this tree runs the solvers about 40 times
#   slower than Release): the paper transitions try the first case of each
#   example and mode (TAILSWEEP_TEST_PAPER_CASES=1), and $asan_long leaves
#   out the longest unit tests under ASan (one to five minutes each on a
#   loaded two-core machine), long only because they repeat full transition
#   or corridor solves (or trim the whole paper grid:
#   TrimDecided.NoPointOfThePaperGridIsUndecided, or a seed group's phases:
#   Seeding.TheGroupEndsAsAFixpointOfSeeding) whose code a shorter test
#   of the stage runs (the paper transitions, TransitionSqp, the transition
#   failure and gradient tests, Runner.FileIsCompleteWithProvenance,
#   Seeding.ASmallGroupEndsAsAFixpoint), or
#   that assert wall-clock time (Transition.ATimeLimitStopsTheJobWithAStatus:
#   under 1 s). The backward paper cases are left out too: one backward J1
#   solve reaches the 120 s wall-time limit of a case under ASan, so their
#   result would depend on the machine's load. The two long runner tests
#   also run under TSan below.
# * libFuzzer (clang) on the spec and vehicle parsers for
#   TAILSWEEP_FUZZ_SECONDS (default 60) over tests/fuzz/corpus.
# * TSan over every journal and runner test (TAILSWEEP_TSAN_REPEAT times,
#   default 1; jobs/src/tsan_edges.hpp tells TSan TBB's task hand-offs).
# Build trees: $TAILSWEEP_BUILD_DIR-asan (clang, also the fuzz target) and
# -tsan (gcc), -O1, only the targets run. Each stage prints its start time.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
base="${TAILSWEEP_BUILD_DIR:-$root/build}"
jobs="$(nproc)"
# -O1: sanitizer builds compile faster. (-O2 without the fuzzer's coverage
# ran one trim test 2.1 times faster under ASan; not measured on the whole
# stage's build.)
common=(-G Ninja -DCMAKE_BUILD_TYPE=None "-DCMAKE_CXX_FLAGS=-O1" -DTAILSWEEP_BUILD_BENCH=OFF)
# shellcheck disable=SC2206
extra=(${TAILSWEEP_CMAKE_ARGS:-})
asan_long='^engine\.Transition\.(ATimeLimit|HoverClimbTakesLonger|HalvingTheStep|BackwardJ1EndsInHover|TheLogBarrier|AltitudePenalty|ForwardFlightAccelerates|ClimbToFifteen|ForwardJ1Reaches|ANearMiss)'
asan_long+='|^engine\.StaticFacts\.TopSpeed|^engine\.TrimDecided\.NoPointOfThePaperGrid|^engine\.Corridor\.IntervalEndsAgreeWithBisection'
asan_long+='|^engine\.CorridorSensitivity\.EndsMatchCentralDifferences'
asan_long+='|^jobs\.Runner\.(TransitionJobsGiveIdenticalDatasets|OneAndTwoThreadsWriteIdenticalDatasets)'
asan_long+='|^jobs\.Seeding\.TheGroup|^jobs\.PaperTransitions\.BackwardJ2|^jobs\.Examples/PaperTransitions\..*/paper_backward_'
tsan_tests='^jobs\.(Journal|Runner)\.'

stage() { echo "== sanitizers: $* ($(date -u +%H:%M:%S))"; }

# One clang tree serves the ASan+UBSan tests and the fuzz target (its
# libraries carry libFuzzer's coverage instrumentation, which the tests
# ignore): one library build fewer than two trees.
stage "clang ASan+UBSan build of every unit test and the fuzz target"
CC=clang CXX=clang++ cmake -S "$root" -B "$base-asan" "${common[@]}" "${extra[@]}" -DTAILSWEEP_FUZZ=ON \
  -DTAILSWEEP_SANITIZE=address,undefined >/dev/null
cmake --build "$base-asan" -j "$jobs" --target tailsweep_unit_tests tailsweep_fuzz_parsers
stage "ASan+UBSan unit tests"
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 TAILSWEEP_TEST_PAPER_CASES=1 \
  ctest --test-dir "$base-asan" -j "${TAILSWEEP_TEST_JOBS:-2}" --output-on-failure -L '^unit$' -E "$asan_long"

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

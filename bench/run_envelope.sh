#!/usr/bin/env bash
# End-to-end benchmark: `tailsweep run` on a spec (default: the paper's
# 300 x 300 envelope) at 1 and 2 threads, best of N runs each, with points/s
# and peak memory (max RSS). Usage: bench/run_envelope.sh [SPEC] [N]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="${TAILSWEEP_BIN:-$root/build/tools/tailsweep}"
spec="${1:-$root/examples/paper-envelope.json}"
runs="${2:-5}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
points=$("$bin" validate "$spec" | sed -n 's/.*static jobs: [0-9]* (\([0-9]*\) trim points.*/\1/p')
for threads in 1 2; do
  best=""
  rss=0
  for ((i = 0; i < runs; i++)); do
    /usr/bin/time -f "%e %M" -o "$tmp/time" "$bin" run "$spec" -o "$tmp/out.h5" --overwrite --quiet --threads "$threads" 2>/dev/null
    read -r wall kb < "$tmp/time"
    if [ -z "$best" ] || awk "BEGIN{exit !($wall < $best)}"; then best=$wall; fi
    if [ "$kb" -gt "$rss" ]; then rss=$kb; fi
  done
  printf "threads %d: best wall %.3f s of %d runs, %.0f points/s, peak RSS %.1f MiB\n" \
    "$threads" "$best" "$runs" "$(awk "BEGIN{print $points / $best}")" "$(awk "BEGIN{print $rss / 1024}")"
  eval "wall_$threads=$best"
done
awk "BEGIN{printf \"speed-up at 2 threads: %.2fx\n\", $wall_1 / $wall_2}"

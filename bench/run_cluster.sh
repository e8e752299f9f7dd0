#!/usr/bin/env bash
# Scaling over MPI ranks and rank 0's writer rate (docs/cluster.md):
#  1. SPEC (default examples/static-vs-dynamic.json) as 1 rank x 2 threads
#     and as 2 ranks x 1 thread (mpirun), wall times, efficiency
#     t(1x2) / t(2x1) and the load average before and after;
#  2. rank 0's receive + write rate: `merge` of the finished file, which
#     decodes every job record, records it (tally, writer) and writes the
#     file as rank 0 does with results from other ranks, plus the envelope
#     and comparison pass; static columns/s, transitions/s, bytes/s.
# Usage: bench/run_cluster.sh [SPEC]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="${TAILSWEEP_BIN:-$root/build/tools/tailsweep}"
spec="${1:-$root/examples/static-vs-dynamic.json}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
mpi=(mpirun -n 2)
[ "$(id -u)" != 0 ] || mpi+=(--allow-run-as-root)
now() { date +%s.%N; }
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
t0=$(now); "$bin" run "$spec" -o "$tmp/threads.h5" --threads 2 -q 2>/dev/null; t1=$(now)
echo "load average after 1 rank x 2 threads: $(cut -d' ' -f1-3 /proc/loadavg)"
"${mpi[@]}" "$bin" run "$spec" -o "$tmp/ranks.h5" --threads 1 -q 2>/dev/null; t2=$(now)
echo "load average after 2 ranks x 1 thread: $(cut -d' ' -f1-3 /proc/loadavg)"
"$bin" merge -o "$tmp/merged.h5" -q --threads 1 "$tmp/threads.h5" 2>/dev/null; t3=$(now)
/usr/bin/python3 - "$t0" "$t1" "$t2" "$t3" "$tmp/threads.h5" "$tmp/ranks.h5" <<'PY'
import os, sys
import h5py
t0, t1, t2, t3 = map(float, sys.argv[1:5])
one, two, merge = t1 - t0, t2 - t1, t3 - t2
with h5py.File(sys.argv[5]) as f:
    columns = f["static/job_id"].size if "static" in f else 0
    cases = f["transitions/job_id"].size if "transitions" in f else 0
    records = f["provenance/job_records"].size
print(f"1 rank x 2 threads: {one:.1f} s; 2 ranks x 1 thread: {two:.1f} s; efficiency {one / two:.2f}")
print(f"merge (rank 0 receive + write): {merge:.2f} s for {columns} static columns, {cases} transitions, "
      f"{records / 1e6:.1f} MB of records, file {os.path.getsize(sys.argv[5]) / 1e6:.1f} MB")
print(f"  {columns / merge:.0f} columns/s, {cases / merge:.0f} transitions/s, {records / merge / 1e6:.1f} MB/s "
      f"(upper bounds on the time: the envelope pass is included)")
PY

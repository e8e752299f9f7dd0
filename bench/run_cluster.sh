#!/usr/bin/env bash
# Scaling over MPI ranks and rank 0's writer rate (docs/cluster.md):
#  1. SPEC (default examples/static-vs-dynamic.json) as 1 rank x 2 threads
#     and as 2 ranks x 1 thread (mpirun), back to back, --pairs times
#     (default 1): wall and CPU times, the efficiency t(1x2) / t(2x1) of
#     each pair, and the load average around each run (on a shared machine
#     other processes' load distorts the wall times);
#  2. unless --no-writer, rank 0's receive + write rate: `merge
#     --allow-partial` of one shard of two decodes every job record,
#     journals it, records it (tally, writer) and writes the file, as rank
#     0 does with results from other ranks, without the envelope and
#     comparison pass of a complete file.
#     Static columns: SPEC's grid for 8 designs (shard 1/2 computed here);
#     transitions: SPEC's cases (shard 1/2, reused from run 1); a merge of
#     one tiny column gives the fixed cost subtracted from both. Static
#     columns/s, transitions/s, bytes of records/s.
# Usage: bench/run_cluster.sh [--pairs N] [--no-writer] [SPEC]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="${TAILSWEEP_BIN:-$root/build/tools/tailsweep}"
pairs=1 writer=1
while [ $# -gt 0 ]; do
  case "$1" in
    --pairs) pairs=$2; shift 2 ;;
    --no-writer) writer=0; shift ;;
    *) break ;;
  esac
done
spec="${1:-$root/examples/static-vs-dynamic.json}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
mpi=(mpirun -n 2)
[ "$(id -u)" != 0 ] || mpi+=(--allow-run-as-root)
load() { cut -d' ' -f1 /proc/loadavg; }
timed() { local name=$1; shift; /usr/bin/time -f "%e %U %S" -o "$tmp/$name.time" "$@" 2>/dev/null; }
took() { awk '{ printf "%.1f s wall, %.1f s CPU", $1, $2 + $3 }' "$tmp/$1.time"; }

for pair in $(seq 1 "$pairs"); do
  l0=$(load)
  timed threads "$bin" run "$spec" -o "$tmp/threads.h5" --threads 2 -q --overwrite
  l1=$(load)
  timed ranks "${mpi[@]}" "$bin" run "$spec" -o "$tmp/ranks.h5" --threads 1 -q --overwrite
  l2=$(load)
  efficiency=$(awk 'NR == FNR { one = $1; next } { printf "%.2f", one / $1 }' "$tmp/threads.time" "$tmp/ranks.time")
  echo "pair $pair: 1 rank x 2 threads $(took threads); 2 ranks x 1 thread $(took ranks);" \
       "efficiency t(1x2)/t(2x1) = $efficiency (load average $l0, $l1, $l2)"
done
[ "$writer" = 1 ] || exit 0

# The parts a writer-only merge reads: static columns, transitions, one tiny column.
/usr/bin/python3 - "$spec" "$tmp" <<'PY'
import json, sys
spec, tmp = json.load(open(sys.argv[1])), sys.argv[2]
base = {"title": "writer rate", "seed": spec.get("seed", 1)}
grid = {k: spec["axes"][k] for k in ("airspeed", "pitch")}
json.dump(dict(base, axes=dict(grid, m=[0.80 + 0.02 * i for i in range(8)])), open(f"{tmp}/static.json", "w"))
json.dump(dict(base, transitions=spec["transitions"]), open(f"{tmp}/cases.json", "w"))
json.dump(dict(base, axes={"airspeed": [0, 10], "pitch": [-90, 0]}), open(f"{tmp}/tiny.json", "w"))
PY
"$bin" run "$tmp/static.json" --shard 1/2 -o "$tmp/static-1.h5" --threads 2 -q 2>/dev/null
"$bin" run "$tmp/cases.json" --shard 1/2 -o "$tmp/cases-1.h5" --reuse "$tmp/threads.h5" -q 2>/dev/null
"$bin" run "$tmp/tiny.json" --shard 1/2 -o "$tmp/tiny-1.h5" -q 2>/dev/null
for part in tiny static cases; do
  timed "merge-$part" "$bin" merge -o "$tmp/merged-$part.h5" --allow-partial -q --threads 1 "$tmp/$part-1.h5"
done
echo "load average after the merges: $(load)"

/usr/bin/python3 - "$tmp" <<'PY'
import sys
import h5py
tmp = sys.argv[1]
def times(name):
    wall, user, system = map(float, open(f"{tmp}/{name}.time").read().split()[-3:])
    return wall, user + system
def jobs(name):  # jobs the merge took from the part, bytes of their records
    with h5py.File(f"{tmp}/merged-{name}.h5.part") as f, h5py.File(f"{tmp}/{name}-1.h5") as part:
        return int(f["provenance/jobs_reused"][()]), part["provenance/job_records"].size
fixed = times("merge-tiny")[0]
print(f"rank 0 receive + journal + write (merge --allow-partial, fixed cost {fixed:.2f} s subtracted):")
for part, unit in (("static", "static columns"), ("cases", "transitions")):
    n, size = jobs(part)
    t = times(f"merge-{part}")[0] - fixed
    print(f"  {n} {unit}, {size / 1e6:.2f} MB of records ({size / n / 1e3:.1f} kB each) in {t:.2f} s: "
          f"{n / t:.0f} {unit}/s, {size / t / 1e6:.1f} MB/s")
PY

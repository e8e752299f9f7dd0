#!/usr/bin/env bash
# Job identity over MPI ranks, against fresh single-process runs
# (tests/tools/compare_datasets.py):
#   reuse:  mpirun -n 2 run EXTENDED --reuse SMALL.h5 reuses exactly the 8
#           jobs of SMALL, computes the other 22, identical to a fresh run;
#   shards: shard 1/3 over 2 ranks, 2/3 over 3 ranks, 3/3 without MPI: each
#           part identical to the same shard run in one process, and their
#           merge identical to a fresh run.
# Usage: mpi_reuse_shards_test.sh reuse|shards TAILSWEEP PYTHON SMALL.json EXTENDED.json WORKDIR
set -euo pipefail
mode=$1 bin=$2 python=$3 small=$4 extended=$5 dir=$6
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$here/mpi_test_setup.sh"
provenance() { "$python" -c 'import h5py, sys; print(int(h5py.File(sys.argv[1])["provenance/" + sys.argv[2]][()]))' "$1" "$2"; }

"$bin" run "$extended" -o fresh.h5 -q --threads 2
case "$mode" in
  reuse)
    "$bin" run "$small" -o small.h5 -q --threads 2
    "${mpi[@]}" -n 2 "$bin" run "$extended" -o reused.h5 -q --threads 1 --reuse small.h5 2> reuse.txt
    cat reuse.txt
    grep -q "30 jobs (8 reused)" reuse.txt || fail "run --reuse over 2 ranks did not reuse exactly 8 of 30 jobs"
    [ "$(provenance reused.h5 jobs_reused)" = 8 ] || fail "/provenance/jobs_reused is not 8"
    [ "$(provenance reused.h5 ranks)" = 2 ] || fail "/provenance/ranks is not 2"
    compare fresh.h5 reused.h5
    echo "MPI --reuse: 8 of 30 jobs reused, identical to a fresh run"
    ;;
  shards)
    "${mpi[@]}" -n 2 "$bin" run "$extended" --shard 1/3 -o part-1.h5 -q --threads 1
    "${mpi[@]}" -n 3 "$bin" run "$extended" --shard 2/3 -o part-2.h5 -q --threads 1
    "$bin" run "$extended" --shard 3/3 -o part-3.h5 -q --threads 2
    for k in 1 2; do
      "$bin" info "part-$k.h5" | grep -q "shard: $k/3" || fail "part-$k.h5 does not say it holds shard $k/3"
      "$bin" run "$extended" --shard "$k/3" -o "single-$k.h5" -q --threads 2
      compare "single-$k.h5" "part-$k.h5"
    done
    "$bin" merge -o merged.h5 -q part-1.h5 part-2.h5 part-3.h5
    compare fresh.h5 merged.h5
    echo "MPI --shard: parts identical to single-process shards, their merge to a fresh run"
    ;;
  *) fail "unknown mode '$mode'" ;;
esac

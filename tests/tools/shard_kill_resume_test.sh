#!/usr/bin/env bash
# A shard's run killed once some results are in its journal, then resumed:
# the file says it holds that shard and its datasets equal those of the
# same shard run without interruption (tests/tools/compare_datasets.py).
# Without RANKS one process is killed and resumed; with RANKS the run goes
# over that many MPI ranks, rank 1 is killed, and the resume runs over
# RESUME_RANKS ranks.
# Usage: shard_kill_resume_test.sh TAILSWEEP PYTHON SPEC WORKDIR [RANKS RESUME_RANKS]
set -euo pipefail
bin=$1 python=$2 spec=$3 dir=$4 ranks=${5:-} resume_ranks=${6:-}
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$here/kill_helpers.sh"
source "$here/mpi_test_setup.sh"

"$bin" run "$spec" --shard 1/2 -o whole.h5 -q --threads 2
if [ -n "$ranks" ]; then
  "${mpi[@]}" -n "$ranks" "$bin" run "$spec" --shard 1/2 -o killed.h5 -q --threads 1 > run.txt 2>&1 &
  runner=$!
  victim=$(rank_pid "$runner" 1)
  [ -n "$victim" ] || fail "rank 1 not found"
else
  "$bin" run "$spec" --shard 1/2 -o killed.h5 -q --threads 2 > run.txt 2>&1 &
  runner=$! victim=$!
fi
kill_after_records "$runner" "$victim" killed.h5.journal
if wait "$runner"; then fail "the shard's run went on after the kill"; fi
cat run.txt
[ -z "$ranks" ] || grep -q "rank 1 .* exited on signal 9" run.txt || fail "mpirun did not say which rank died"
[ -e killed.h5.journal ] || fail "no journal after the kill"
[ ! -e killed.h5 ] || fail "a complete file after the kill"
if [ -n "$resume_ranks" ]; then
  "${mpi[@]}" -n "$resume_ranks" "$bin" resume killed.h5 -q --threads 1
else
  "$bin" resume killed.h5 -q --threads 2
fi
[ ! -e killed.h5.journal ] || fail "the journal is left after the resume"
"$bin" info killed.h5 | grep -q "shard: 1/2" || fail "the resumed file does not say it holds shard 1/2"
"$python" "$here/compare_datasets.py" whole.h5 killed.h5
echo "killed shard resumed: identical to the uninterrupted shard"

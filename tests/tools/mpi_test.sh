#!/usr/bin/env bash
# One run over MPI ranks: 1, 2 and 3 ranks write datasets identical to the
# plain run's (tests/tools/compare_datasets.py); a worker rank killed
# mid-run stops the run with what reached rank 0 in the journal, and
# resume (without MPI) completes it, identical.
# Usage: mpi_test.sh TAILSWEEP PYTHON SPEC LONG_SPEC WORKDIR
set -euo pipefail
bin=$1 python=$2 spec=$3 long_spec=$4 dir=$5
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$here/kill_helpers.sh"
source "$here/mpi_test_setup.sh"

"$bin" run "$spec" -o plain.h5 -q --threads 2
for ranks in 1 2 3; do
  "${mpi[@]}" -n "$ranks" "$bin" run "$spec" -o "ranks-$ranks.h5" -q --threads 1
  [ "$("$python" -c 'import h5py, sys; print(int(h5py.File(sys.argv[1])["provenance/ranks"][()]))' "ranks-$ranks.h5")" = "$ranks" ] ||
    fail "/provenance/ranks is not $ranks"
  compare plain.h5 "ranks-$ranks.h5"
done

# Kill rank 1 once some results reached rank 0's journal.
"$bin" run "$long_spec" -o long-plain.h5 -q --threads 2
"${mpi[@]}" -n 2 "$bin" run "$long_spec" -o killed.h5 -q --threads 1 > mpirun.txt 2>&1 &
launcher=$!
rank1=$(rank_pid "$launcher" 1)
[ -n "$rank1" ] || fail "rank 1 not found"
kill_after_records "$launcher" "$rank1" killed.h5.journal
if wait "$launcher"; then fail "the run went on after rank 1 died"; fi
cat mpirun.txt
grep -q "rank 1 .* exited on signal 9" mpirun.txt || fail "mpirun did not say which rank died"
[ -e killed.h5.journal ] || fail "no journal after rank 1 died"
[ ! -e killed.h5 ] || fail "a complete file after rank 1 died"
"$bin" resume killed.h5 -q --threads 2
compare long-plain.h5 killed.h5
echo "MPI: 1, 2, 3 ranks and a killed rank resumed: all identical"

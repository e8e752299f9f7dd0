# Sourced by the MPI and shard tests (bash) once they have set `dir` and
# `python`: they go on in a fresh folder DIR, with the mpirun command line
# `mpi` (--allow-run-as-root when run as root), `compare A B` (the datasets
# of two files, tests/tools/compare_datasets.py) and `fail MESSAGE`.
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
rm -rf "$dir" && mkdir -p "$dir"
cd "$dir"
mpi=(mpirun --oversubscribe)
[ "$(id -u)" != 0 ] || mpi+=(--allow-run-as-root)
compare() { "$python" "$here/compare_datasets.py" "$1" "$2"; }
fail() { echo "FAILED: $*"; exit 1; }

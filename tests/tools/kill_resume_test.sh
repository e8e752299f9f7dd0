#!/usr/bin/env bash
# kill -9 a run at several random moments, resume it, and require datasets
# identical to an uninterrupted run's (tests/tools/compare_datasets.py).
# Usage: kill_resume_test.sh TAILSWEEP PYTHON SPEC WORKDIR
set -euo pipefail
bin=$1 python=$2 spec=$3 dir=$4
mkdir -p "$dir"
rm -f "$dir"/ref.h5* "$dir"/killed.h5*
"$bin" run "$spec" -o "$dir/ref.h5" --overwrite -q --threads 2
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
for attempt in 1 2 3; do
  rm -f "$dir"/killed.h5*
  delay=$(awk -v r=$RANDOM 'BEGIN { printf "%.2f", 0.15 + 0.8 * r / 32767 }')
  "$bin" run "$spec" -o "$dir/killed.h5" --overwrite -q --threads 2 &
  pid=$!
  # The delay counts from the journal's creation: a kill before the run
  # has started leaves nothing to resume (on a loaded machine start-up alone
  # can take longer than the shortest delay).
  while [ ! -e "$dir/killed.h5.journal" ] && [ ! -e "$dir/killed.h5" ] && kill -0 "$pid" 2>/dev/null; do
    sleep 0.01
  done
  sleep "$delay"
  kill -9 "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
  if [ -f "$dir/killed.h5" ]; then
    echo "attempt $attempt: the run finished before the kill at $delay s"
  else
    echo "attempt $attempt: killed after $delay s; journal $(stat -c %s "$dir/killed.h5.journal" 2>/dev/null || echo none) bytes"
    "$bin" resume "$dir/killed.h5" -q --threads 2
  fi
  [ ! -e "$dir/killed.h5.journal" ] || { echo "journal left behind"; exit 1; }
  "$python" "$here/compare_datasets.py" "$dir/ref.h5" "$dir/killed.h5"
done
echo "3 passed, 0 failed"

#!/usr/bin/env bash
# A full disk: the run exits 1 with one line naming the file and "no space",
# no crash; after space is freed, resume finishes from the journal. Runs in
# a private mount namespace on small tmpfs mounts (exit 77, skipped, where
# mount namespaces are not allowed). Sizes from one that fills during the
# jobs (the journal) to ones that fill while the HDF5 file is closed or
# suffice; each run either completes or fails as above.
# Usage: disk_full_test.sh TAILSWEEP SPEC WORKDIR
set -uo pipefail
bin=$1 spec=$2 dir=$3
if [ -z "${TAILSWEEP_PRIVATE_MOUNTS:-}" ]; then
  unshare -m true 2>/dev/null || { echo "mount namespaces not allowed: skipped"; exit 77; }
  TAILSWEEP_PRIVATE_MOUNTS=1 exec unshare -m --propagation private bash "$0" "$@"
fi
mkdir -p "$dir"
failures=0
full=0
for size in 1m 4m 4600k 5m; do
  mount -t tmpfs -o size=$size tmpfs "$dir" || { echo "cannot mount a tmpfs: skipped"; exit 77; }
  out=$("$bin" run "$spec" -o "$dir/o.h5" -q --threads 2 2>&1)
  rc=$?
  if [ "$rc" -eq 0 ] && [ -f "$dir/o.h5" ]; then
    echo "ok at $size: enough space"
    umount "$dir"
    continue
  fi
  full=$((full + 1))
  if [ "$rc" -ne 1 ] || [ "$(wc -l <<<"$out")" -ne 1 ] || ! grep -q "'$dir/o.h5[.a-z]*': .*no space left on device" <<<"$out" ||
    ! grep -q "tailsweep resume $dir/o.h5" <<<"$out"; then
    echo "FAIL at $size: exit $rc, output:"; echo "$out"; failures=$((failures + 1))
  else
    echo "ok at $size: $out"
  fi
  mount -o remount,size=64m "$dir"
  if "$bin" resume "$dir/o.h5" -q --threads 2 && [ -f "$dir/o.h5" ] && [ ! -e "$dir/o.h5.journal" ]; then
    echo "ok at $size: resumed"
  else
    echo "FAIL at $size: resume after freeing space"; failures=$((failures + 1))
  fi
  umount "$dir"
done
[ "$full" -gt 0 ] || { echo "FAIL: no size filled the disk"; failures=$((failures + 1)); }
echo "$failures failure(s)"
[ "$failures" -eq 0 ]

#!/usr/bin/env bash
# Power loss: a file named OUT has its data on disk. Traced with strace
# (exit 77, skipped, where ptrace is not allowed): the journal is
# fdatasynced, OUT.part is fsynced before it is renamed to OUT, and the
# folder is fsynced after the rename, each call succeeding, in that order on
# the thread that renames.
# Usage: fsync_test.sh TAILSWEEP SPEC WORKDIR
set -uo pipefail
bin=$1 spec=$2 dir=$3
rm -rf "$dir" && mkdir -p "$dir" || exit 1
dir=$(cd "$dir" && pwd -P)
calls=fsync,fdatasync,rename,renameat,renameat2
strace -qq -e trace=$calls -o "$dir/probe" true 2>/dev/null || { echo "strace cannot trace here: skipped"; exit 77; }
# -ff: one trace per thread, so that no call is split by another thread's.
strace -ff -y -qq -e trace=$calls -o "$dir/trace" "$bin" run "$spec" -o "$dir/o.h5" -q --threads 2 || exit 1
out="$dir/o.h5"
renamer=$(grep -l "^rename(\"$out.part\", \"$out\") = 0" "$dir"/trace.*)
[ -n "$renamer" ] || { echo "FAIL: no rename of $out.part to $out"; exit 1; }
# Line numbers in the renaming thread's trace (0: absent).
line() { grep -n -m1 -E "$1" "$renamer" | cut -d: -f1 || true; }
part=$(line "^fsync\([0-9]+<$out\.part>\) += 0")
moved=$(line "^rename\(\"$out\.part\", \"$out\"\) += 0")
folder=$(grep -n -E "^fsync\([0-9]+<$dir>\) += 0" "$renamer" | cut -d: -f1 | awk -v after="${moved:-0}" '$1 > after' | head -1)
echo "renaming thread: fsync of the file at line ${part:-none}, rename at $moved, fsync of the folder at ${folder:-none}"
failures=0
if [ -z "$part" ] || [ "$part" -ge "$moved" ]; then
  echo "FAIL: $out.part is not fsynced before the rename"; failures=$((failures + 1))
fi
if [ -z "$folder" ]; then
  echo "FAIL: the folder $dir is not fsynced after the rename"; failures=$((failures + 1))
fi
if ! grep -q -E "^fdatasync\([0-9]+<$out\.journal>\) += 0" "$dir"/trace.*; then
  echo "FAIL: the journal $out.journal is never fdatasynced"; failures=$((failures + 1))
fi
echo "$failures failure(s)"
[ "$failures" -eq 0 ]

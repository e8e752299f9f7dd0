#!/usr/bin/env bash
# The command line as a careless user meets it: usage errors exit 2 with a
# hint, bad outputs and bad input exit 1 with one line naming the problem,
# a second writer of one output is refused at once naming the first, SIGHUP
# saves a partial run, a plain run refuses to drop its journal, a progress
# line into a file has no carriage returns.
# Usage: cli_safety_test.sh TAILSWEEP SPEC WORKDIR
set -uo pipefail
bin=$1 spec=$2 dir=$3
rm -rf "$dir" && mkdir -p "$dir" && cd "$dir" || exit 1
failures=0

# expect CODE PATTERN COMMAND...: exit status CODE, stderr+stdout matching PATTERN.
expect() {
  local code=$1 pattern=$2
  shift 2
  local out rc
  out=$("$@" 2>&1)
  rc=$?
  if [ "$rc" -ne "$code" ] || ! grep -Eq -- "$pattern" <<<"$out"; then
    echo "FAIL: $* -> exit $rc (want $code), output:"
    echo "$out" | head -5
    echo "  (want /$pattern/)"
    failures=$((failures + 1))
  else
    echo "ok: $*"
  fi
}

expect 0 '^tailsweep [0-9]+\.[0-9]+\.[0-9]+ \(' "$bin" --version
expect 2 "unknown command 'rnu' \(did you mean 'run'\?\)" "$bin" rnu "$spec"
expect 2 "unknown option '--thread' \(did you mean '--threads'\?\)" "$bin" run --thread 2 "$spec"
expect 2 "threads" "$bin" run "$spec" --threads 0
expect 2 "SPEC is required" "$bin" validate
expect 2 "give --defaults or --check" "$bin" vehicle

# Output paths.
expect 1 "the folder 'missing' does not exist; create it first" "$bin" run "$spec" -o missing/x.h5 -q
[ ! -e missing ] || { echo "FAIL: -o created a missing folder"; failures=$((failures + 1)); }
mkdir -p folder
expect 1 "'folder' is a folder" "$bin" run "$spec" -o folder -q
expect 1 "ends in '/'" "$bin" run "$spec" -o folder/ -q
cp "$spec" own.json
expect 1 "is the spec file itself" "$bin" run own.json -o own.json --overwrite -q
cmp -s "$spec" own.json || { echo "FAIL: the spec was replaced"; failures=$((failures + 1)); }

# Bad input: one line, the file, the key, the place.
printf '{"vehicle": {"m": -1, "m": 0.8}, "axes": {"airspeed": [0], "pitch": [0]}}' >dup.json
expect 1 "^tailsweep: error: spec 'dup.json': key vehicle.m: duplicate key 'm'" "$bin" validate dup.json
printf '{"axes": {"airspeed": [0,\n 1e309], "pitch": [0]}}' >big.json
expect 1 "spec 'big.json': line 2, column [0-9]+: key axes.airspeed\[1\]: number '1e309'" "$bin" validate big.json
/usr/bin/python3 -c "print('[' * 100000 + ']' * 100000)" >deep.json
for cmd in "validate deep.json" "run deep.json -o deep.h5 -q" "vehicle --check deep.json"; do
  # shellcheck disable=SC2086
  expect 1 "nested deeper than 64 levels" "$bin" $cmd
done
printf '{"axes": {"airspeed": [0], "pitch": [0]}, "trim": {"curve_alpha_samples": 2147483647}}' >samples.json
expect 1 "trim.curve_alpha_samples = 2147483647: must be in \[8, 100000\]" "$bin" validate samples.json

# A damaged HDF5 file: one line, no HDF5 error stack.
printf '\x89HDF\r\n\x1a\n' >damaged.h5 && head -c 2000 /dev/zero >>damaged.h5
out=$("$bin" info damaged.h5 2>&1)
if [ "$?" -ne 1 ] || [ "$(wc -l <<<"$out")" -ne 1 ] || grep -q "error stack" <<<"$out"; then
  echo "FAIL: info on a damaged file:"; echo "$out"; failures=$((failures + 1))
else
  echo "ok: info on a damaged file: $out"
fi

# A progress line into a file: one line per period, no carriage returns.
"$bin" run "$spec" -o log.h5 --threads 2 2>log.txt >/dev/null
if grep -q $'\r' log.txt || ! grep -q '100.0%' log.txt; then
  echo "FAIL: progress into a file:"; cat -A log.txt | head -3; failures=$((failures + 1))
else
  echo "ok: progress into a file is plain lines"
fi

# Two writers: the second run and a resume stop at once, naming the first.
"$bin" run "$spec" -o two.h5 --threads 1 -q &
first=$!
for _ in $(seq 200); do [ -s two.h5.lock ] && break; sleep 0.05; done
expect 1 "being written by another tailsweep process \(pid $first\)" "$bin" run "$spec" -o two.h5 --overwrite -q
expect 1 "being written by another tailsweep process \(pid $first\)" "$bin" resume two.h5 -q
# SIGHUP (an ssh session dropping) saves the finished jobs as a partial run.
kill -HUP "$first"
wait "$first"
rc=$?
if [ "$rc" -ne 130 ] || [ ! -e two.h5.part ] || [ ! -e two.h5.journal ]; then
  echo "FAIL: SIGHUP: exit $rc, $(ls two.h5*)"; failures=$((failures + 1))
else
  echo "ok: SIGHUP saved a partial run"
fi
expect 0 "INCOMPLETE \(run_status partial\)" "$bin" info two.h5.part
# A plain run must not drop the journal: it points to resume.
expect 1 "holds [0-9]+ finished job\(s\) of an interrupted run; continue it with: tailsweep resume two.h5" \
  "$bin" run "$spec" -o two.h5 -q
expect 0 "wrote two.h5: .* reloaded from the journal" "$bin" resume two.h5 -q
[ ! -e two.h5.lock ] || { echo "FAIL: lock file left behind"; failures=$((failures + 1)); }

echo "$failures failure(s)"
[ "$failures" -eq 0 ]

#!/usr/bin/env bash
# Peak memory (max RSS) of static sweeps of 10^5 and 10^6 trim points on two
# threads: it should stay flat in the job count. Usage: bench/run_memory.sh
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="${TAILSWEEP_BIN:-$root/build/tools/tailsweep}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
for designs in 1 10; do
  masses=$(awk -v n=$designs 'BEGIN { for (i = 0; i < n; ++i) printf "%s%.3f", i ? ", " : "", 0.8 + 0.015 * i }')
  cat > "$tmp/spec.json" <<JSON
{"axes": {"airspeed": {"start": 0, "stop": 26, "num": 1000}, "pitch": {"start": -100, "stop": 10, "num": 100},
          "m": [$masses]}}
JSON
  /usr/bin/time -f "%e %M" -o "$tmp/time" "$bin" run "$tmp/spec.json" -o "$tmp/out.h5" --overwrite -q --threads 2
  read -r wall kb < "$tmp/time"
  printf "%8d trim points (%5d jobs): %6.2f s, %7.0f points/s, peak RSS %.1f MiB, file %.1f MiB\n" \
    $((designs * 100000)) $((designs * 1000)) "$wall" "$(awk "BEGIN{print $designs * 100000 / $wall}")" \
    "$(awk "BEGIN{print $kb / 1024}")" "$(awk "BEGIN{print $(stat -c %s "$tmp/out.h5") / 1048576}")"
done

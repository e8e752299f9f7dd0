#!/usr/bin/env bash
# End-to-end benchmark of the transition optimisations: the paper's three
# transition examples (14 + 7 cases) on one thread, then per-case wall time
# (median, spread), iterations and how many converged, read back from the
# files. Usage: bench/run_transitions.sh
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="${TAILSWEEP_BIN:-$root/build/tools/tailsweep}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
for example in paper-forward paper-backward paper-hover; do
  "$bin" run "$root/examples/$example.json" -o "$tmp/$example.h5" --threads 1 --quiet 2>/dev/null
done
/usr/bin/python3 - "$tmp"/*.h5 <<'PY'
import sys
import numpy as np
import xarray as xr

for path in sys.argv[1:]:
    t = xr.open_dataset(path, group="transitions", engine="h5netcdf", mask_and_scale=False)
    names = t.objective.attrs["flag_meanings"].split()
    status = t.status.attrs["flag_meanings"].split()
    modes = t.actuator_mode.attrs["flag_meanings"].split()
    print(path.rsplit("/", 1)[-1])
    for i in range(t.sizes["case"]):
        print(f"  {names[int(t.objective[i])]:12s} {modes[int(t.actuator_mode[i])]:5s} "
              f"u0 {float(t.u0[i]):5.1f} w0 {float(t.w0[i]):6.1f} {status[int(t.status[i])]:13s} "
              f"t_f {float(t.t_final[i]):6.3f} s  dh {float(t.dh_final[i]):6.2f} m  "
              f"it {int(t.iterations[i]):4d}  {1e3 * float(t.wall_s[i]):7.1f} ms")
    w = 1e3 * t.wall_s.values
    print(f"  wall per optimisation: median {np.median(w):.1f} ms, min {w.min():.1f}, max {w.max():.1f}; "
          f"iterations median {int(np.median(t.iterations.values))}; "
          f"converged {int((t.status.values == 1).sum())}/{t.sizes['case']}")
PY

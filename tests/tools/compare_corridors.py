#!/usr/bin/python3
"""Exit 0 if two tailsweep files of the same static axes hold the same
corridor: per pitch row the same number of intervals, every end (v_min,
v_max, interval_lo, interval_hi, boundary_airspeed) within the 1e-6 m/s the
ends are solved to, the same rings and boundary pitches. Used to check that
a boundary-only run finds what the full grid run finds.

    compare_corridors.py A.h5 B.h5
"""
import sys

import h5py
import numpy as np

TOLERANCE = 1e-6  # m/s, engine::kCorridorTolerance
EXACT = ("pitch", "airspeed", "intervals", "boundary_row_size", "boundary_ring_size", "boundary_ring_design",
         "boundary_ring_hole", "boundary_pitch")
SPEEDS = ("v_min", "v_max", "interval_lo", "interval_hi", "boundary_airspeed")


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    problems = []
    with h5py.File(sys.argv[1], "r") as a, h5py.File(sys.argv[2], "r") as b:
        sa, sb = a["static"], b["static"]
        for name in EXACT:
            if not np.array_equal(sa[name][()], sb[name][()]):
                problems.append(f"/static/{name} differs")
        for name in SPEEDS:
            x, y = sa[name][()], sb[name][()]
            if x.shape != y.shape or not np.array_equal(np.isnan(x), np.isnan(y)):
                problems.append(f"/static/{name}: shapes or missing values differ")
            elif x.size and np.nanmax(np.abs(x - y)) > 2 * TOLERANCE:
                problems.append(f"/static/{name}: ends differ by up to {np.nanmax(np.abs(x - y)):.3g} m/s")
        print(f"{int(sa['intervals'][()].sum())} intervals in {sa['intervals'].size} pitch rows compared")
    for p in problems:
        print(p)
    print(f"{len(problems)} difference(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())

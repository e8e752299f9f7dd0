#!/usr/bin/python3
"""Compare the static classification of two tailsweep files of the same grid.

    /usr/bin/python3 tools/compare_envelopes.py A.h5 B.h5

Prints how many points the two files classify differently (trimmed or not)
and how many of those lie next to the envelope boundary (a 4-neighbour of
the point is classified differently in A or in B); exits 1 if any
difference lies away from the boundary.
"""
import argparse
import sys

import numpy as np
import xarray as xr

import tailsweep_io

READS = {"static": ("trimmed", "pitch", "airspeed", "alpha_out", "status")}


def boundary_mask(trimmed):
    """Points with a 4-neighbour of the other class, per design."""
    t = trimmed.astype(bool)
    m = np.zeros_like(t)
    m[..., 1:, :] |= t[..., 1:, :] != t[..., :-1, :]
    m[..., :-1, :] |= t[..., :-1, :] != t[..., 1:, :]
    m[..., :, 1:] |= t[..., :, 1:] != t[..., :, :-1]
    m[..., :, :-1] |= t[..., :, :-1] != t[..., :, 1:]
    return m


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("a")
    ap.add_argument("b")
    args = ap.parse_args()
    try:
        for path in (args.a, args.b):
            tailsweep_io.require_variables(path, READS)
    except tailsweep_io.SweepError as error:
        sys.exit(f"compare_envelopes: {error}")
    a = xr.open_dataset(args.a, group="static", engine="h5netcdf", mask_and_scale=False)
    b = xr.open_dataset(args.b, group="static", engine="h5netcdf", mask_and_scale=False)
    if a.trimmed.shape != b.trimmed.shape or not (
        np.array_equal(a.pitch, b.pitch) and np.array_equal(a.airspeed, b.airspeed)
    ):
        sys.exit("the two files do not share a grid")
    ta, tb = a.trimmed.values.astype(bool), b.trimmed.values.astype(bool)
    diff = ta != tb
    near = diff & (boundary_mask(ta) | boundary_mask(tb))
    total = diff.size
    print(f"points: {total}; trimmed in A: {ta.sum()}, in B: {tb.sum()}")
    print(f"classified differently: {diff.sum()} ({100.0 * diff.sum() / total:.3f} %), "
          f"of which next to the boundary: {near.sum()}, away from it: {(diff & ~near).sum()}")
    both = ta & tb
    if both.any():
        d_alpha = np.abs(a.alpha_out.values[both] - b.alpha_out.values[both])
        print(f"points trimmed in both: {both.sum()}; same root (|d alpha_out| < 1e-3 deg): "
              f"{(d_alpha < 1e-3).sum()}, max |d alpha_out| = {d_alpha.max():.3g} deg")
    for name, ds in (("A", a), ("B", b)):
        flags = dict(zip(ds.status.attrs["flag_values"], ds.status.attrs["flag_meanings"].split()))
        counts = {flags[v]: int((ds.status.values == v).sum()) for v in flags if (ds.status.values == v).any()}
        print(f"status in {name}: {counts}")
    return 1 if (diff & ~near).any() else 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""Exit 0 if two tailsweep files hold the same datasets and attributes
(NaN equal to NaN), ignoring only what measures the run itself: timestamps,
wall times, host. Usage: compare_datasets.py A.h5 B.h5"""
import sys

import h5py
import numpy as np

IGNORED = {"/provenance/started", "/provenance/finished", "/provenance/wall_s", "/provenance/host",
           "/provenance/threads", "/provenance/ranks", "/transitions/wall_s",
           # run-only: how this run got its jobs (each record carries its wall time)
           "/provenance/job_records", "/provenance/jobs_reused"}
IGNORED_ATTRIBUTES = {"created", "history"}


def items(f):
    out = {}
    f.visititems(lambda name, obj: out.__setitem__("/" + name, obj))
    return out


def same(a, b):
    a, b = np.asarray(a), np.asarray(b)
    if a.dtype.kind == "f" and b.dtype.kind == "f":
        return a.shape == b.shape and np.array_equal(a, b, equal_nan=True)
    return a.shape == b.shape and np.array_equal(a, b)


def main():
    problems = []
    with h5py.File(sys.argv[1], "r") as a, h5py.File(sys.argv[2], "r") as b:
        ia, ib = items(a), items(b)
        if ia.keys() != ib.keys():
            problems.append(f"objects differ: {sorted(ia.keys() ^ ib.keys())}")
        for name in sorted(ia.keys() & ib.keys()):
            oa, ob = ia[name], ib[name]
            if isinstance(oa, h5py.Dataset) and name not in IGNORED:
                va, vb = oa[()], ob[()]
                if not same(va, vb):
                    problems.append(f"{name}: values differ")
            for key in oa.attrs.keys():
                if key in ("DIMENSION_LIST", "REFERENCE_LIST"):
                    continue
                if not same(oa.attrs[key], ob.attrs.get(key)):
                    problems.append(f"{name}: attribute {key} differs")
        for key in a.attrs.keys():
            if key not in IGNORED_ATTRIBUTES and not same(a.attrs[key], b.attrs.get(key)):
                problems.append(f"/: attribute {key} differs")
    for p in problems:
        print(p)
    print("identical" if not problems else f"{len(problems)} difference(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())

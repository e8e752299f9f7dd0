#!/usr/bin/python3
"""Exit 0 if at least 90 % of the transition cases of a sweep file end
inside the static envelope (/comparison end_inside) and every case that
does not is a forward J3 one (its final speed is free), with a positive
distance to the envelope at its end.

    check_end_inside.py FILE.h5
"""
import sys

import h5py
import numpy as np

SHARE = 0.9
FREE_FINAL_SPEED = "forward_J3"


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    with h5py.File(sys.argv[1], "r") as f:
        inside = f["comparison"]["end_inside"][()] == 1
        distance = f["comparison"]["end_distance"][()]
        objective = f["transitions"]["objective"]
        meanings = objective.attrs["flag_meanings"]
        meanings = (meanings.decode() if isinstance(meanings, bytes) else meanings).split()
        names = dict(zip(np.atleast_1d(objective.attrs["flag_values"]).tolist(), meanings))
        outside = [names[int(o)] for o in objective[()][~inside]]
    print(f"{int(inside.sum())} of {inside.size} cases end inside; outside: {outside or 'none'}")
    problems = []
    if inside.sum() < SHARE * inside.size:
        problems.append(f"fewer than {SHARE:.0%} end inside")
    problems += [f"a {name} case ends outside" for name in outside if name != FREE_FINAL_SPEED]
    if not np.all(distance[~inside] > 0):
        problems.append("a case outside has no positive end distance")
    for p in problems:
        print(p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""Static versus dynamic (the paper's Fig. 25): transition paths in the
pitch-versus-airspeed plane over the static trim envelope of their design,
with the share of each path outside it.

    /usr/bin/python3 tools/plot_comparison.py OUT.h5 -o comparison.png [--design K]
"""
import argparse
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import xarray as xr  # noqa: E402

import sweep_reader  # noqa: E402

READS = {"static": ("trimmed", "airspeed", "pitch", "boundary_row_size", "boundary_airspeed", "boundary_pitch"),
         "transitions": ("objective", "design"),
         "trajectories": ("row_size", "V", "theta"),
         "comparison": ("outside_fraction", "max_excursion", "start_inside", "end_inside")}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("file")
    ap.add_argument("-o", "--output", required=True)
    ap.add_argument("--design", type=int, default=0)
    args = ap.parse_args()
    sweep_reader.require(args.file, READS, "plot_comparison")
    open_group = lambda g: xr.open_dataset(args.file, group=g, engine="h5netcdf", mask_and_scale=False)  # noqa: E731
    st, t, tr, cmp = (open_group(g) for g in ("static", "transitions", "trajectories", "comparison"))
    d = args.design
    trimmed = st.trimmed.values[d].astype(float)
    names = t.objective.attrs["flag_meanings"].split()
    start = np.concatenate([[0], np.cumsum(tr.row_size.values)])
    row = np.concatenate([[0], np.cumsum(st.boundary_row_size.values)])

    fig, ax = plt.subplots(figsize=(11, 8))
    V, P = st.airspeed.values, st.pitch.values
    ax.pcolormesh(V, P, np.where(trimmed > 0, 1.0, np.nan), cmap="Greys", vmin=0, vmax=2.5, shading="nearest")
    ax.plot(st.boundary_airspeed.values[row[d]:row[d + 1]], st.boundary_pitch.values[row[d]:row[d + 1]],
            color="tab:orange", lw=2.5, label="static envelope boundary")
    colors = dict(zip(sorted(set(names)), plt.cm.tab10.colors))
    seen = set()
    for c in range(t.sizes["case"]):
        if int(t.design[c]) != d:
            continue
        s = slice(start[c], start[c + 1])
        name = names[int(t.objective[c])]
        label = None if name in seen else name
        seen.add(name)
        ax.plot(tr.V.values[s], tr.theta.values[s], color=colors[name], lw=1.1, alpha=0.85, label=label)
        ax.plot(tr.V.values[start[c]], tr.theta.values[start[c]], "o", color=colors[name], ms=3)
        ax.plot(tr.V.values[start[c + 1] - 1], tr.theta.values[start[c + 1] - 1], "s", color=colors[name], ms=3)
    ax.set_xlabel("airspeed V (m s-1)")
    ax.set_ylabel("pitch theta (degree)")
    ax.set_xlim(V.min(), V.max())
    ax.set_ylim(min(P.min(), np.nanmin(tr.theta.values)) - 2, max(P.max(), np.nanmax(tr.theta.values)) + 2)
    ax.grid(alpha=0.3)
    ax.legend(loc="upper right", fontsize=9)
    mine = t.design.values == d
    frac = cmp.outside_fraction.values[mine]
    ax.set_title(f"design {d}: dynamic paths over the static envelope (grey)\n"
                 f"{mine.sum()} transitions; share of samples outside the envelope: median {np.nanmedian(frac):.2f}, "
                 f"max {np.nanmax(frac):.2f}; circles start, squares end", fontsize=10)
    fig.tight_layout()
    fig.savefig(args.output, dpi=110)
    for name in sorted(set(names[int(o)] for o in t.objective.values[mine])):
        sel = mine & (np.array([names[int(o)] for o in t.objective.values]) == name)
        print(f"{name:12s} cases {sel.sum():3d}  outside fraction median {np.nanmedian(cmp.outside_fraction.values[sel]):.2f}"
              f"  max excursion median {np.nanmedian(cmp.max_excursion.values[sel]):6.1f} deg"
              f"  start inside {int(cmp.start_inside.values[sel].sum())}  end inside {int(cmp.end_inside.values[sel].sum())}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

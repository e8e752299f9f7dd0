#!/usr/bin/python3
"""Altitude paths and a table of t_f and altitude change of a one-at-a-time
design study (the paper's Fig. 24), one transition case per design.

    /usr/bin/python3 tools/plot_conceptual.py OUT.h5 -o concept.png

Prints the table on stdout as well.
"""
import argparse
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import xarray as xr  # noqa: E402

import sweep_reader  # noqa: E402

READS = {"transitions": ("design", "t_final", "dh_final", "dh_max_loss", "status"),
         "trajectories": ("row_size", "x", "h"),
         "designs": ("design", "design_id")}


def design_labels(designs):
    """'baseline' for design 0, else 'SYMBOL x0.75' (value over baseline) for the parameter that differs."""
    names = [v for v in designs.data_vars if v != "design_id"]
    labels = []
    for d in range(designs.sizes["design"]):
        label = "baseline"
        for n in names:
            base, value = float(designs[n][0]), float(designs[n][d])
            if value != base:
                label = f"{n} x{value / base:.2f}" if base else f"{n} = {value:g}"
        labels.append(label)
    return labels


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("file")
    ap.add_argument("-o", "--output", required=True)
    args = ap.parse_args()
    sweep_reader.require(args.file, READS, "plot_conceptual")
    t = xr.open_dataset(args.file, group="transitions", engine="h5netcdf", mask_and_scale=False)
    tr = xr.open_dataset(args.file, group="trajectories", engine="h5netcdf", mask_and_scale=False)
    designs = xr.open_dataset(args.file, group="designs", engine="h5netcdf")
    labels = design_labels(designs)
    status = t.status.attrs["flag_meanings"].split()
    start = np.concatenate([[0], np.cumsum(tr.row_size.values)])

    fig, (ax, tab) = plt.subplots(1, 2, figsize=(14, 6.5), gridspec_kw={"width_ratios": [3, 2]})
    colors = plt.cm.tab20(np.linspace(0, 1, max(t.sizes["case"], 2)))
    rows = []
    for c in range(t.sizes["case"]):
        s = slice(start[c], start[c + 1])
        d = int(t.design[c])
        style = dict(lw=2.5, color="black") if d == 0 else dict(lw=1.4, color=colors[c])
        ax.plot(tr.x.values[s], tr.h.values[s], label=labels[d], **style)
        rows.append([labels[d], f"{float(t.t_final[c]):.3f}", f"{float(t.dh_final[c]):+.2f}",
                     f"{float(t.dh_max_loss[c]):.2f}", status[int(t.status[c])]])
    ax.set_xlabel("x (m)")
    ax.set_ylabel("h (m)")
    ax.set_title("altitude paths, forward transition from hover")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, ncol=2)
    tab.axis("off")
    table = tab.table(cellText=rows, colLabels=["design", "t_f (s)", "dh (m)", "max loss (m)", "status"],
                      loc="center", cellLoc="center")
    table.auto_set_font_size(False)
    table.set_fontsize(9)
    table.scale(1, 1.35)
    fig.suptitle(t.attrs.get("title", "") or xr.open_dataset(args.file, engine="h5netcdf").attrs.get("title", ""),
                 fontsize=11)
    fig.tight_layout()
    fig.savefig(args.output, dpi=110)
    print(f"{'design':14s} {'t_f (s)':>8s} {'dh (m)':>8s} {'max loss (m)':>13s}  status")
    for r in rows:
        print(f"{r[0]:14s} {r[1]:>8s} {r[2]:>8s} {r[3]:>13s}  {r[4]}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

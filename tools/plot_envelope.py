#!/usr/bin/python3
"""Draws the static envelope of one design of a tailsweep sweep file, in the
manner of the paper's Fig. 7: the trimmable region in the (airspeed, pitch)
plane with the corridor boundary on top, and thrust, elevon and alpha_out
over the trimmable region.

    /usr/bin/python3 tools/plot_envelope.py OUT.h5 -o envelope.png [--design K]

Reads the /static and /designs groups of docs/hdf5-layout.md with h5py.
"""
import argparse
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)
import numpy as np  # noqa: E402
from matplotlib.colors import ListedColormap  # noqa: E402

import sweep_reader  # noqa: E402

# Colours of the status flags, in flag_values order.
STATUS_COLOURS = {
    "not_run": "#ffffff",
    "trimmed": "#9ecae1",
    "no_trim": "#d9d9d9",
    "undecided": "#bcbddc",
    "error": "#e34a33",
}
BOUNDARY_COLOUR = "tab:orange"
# name, title, colour map, whether the colour scale is centred on zero
MAPPED = (("thrust", "thrust", "viridis", False),
          ("elevon", "elevon deflection", "coolwarm", True),
          ("alpha_out", "free-stream angle of attack alpha_out", "plasma", False))
READS = {"static": ("design", "pitch", "airspeed", "status", "trimmed", "boundary_row_size", "boundary_pitch",
                    "boundary_airspeed") + tuple(name for name, *_ in MAPPED),
         "designs": ("design", "design_id")}


def text(value):
    """An attribute as str: h5py gives bytes for fixed-length text."""
    return value.decode("utf-8") if isinstance(value, (bytes, np.bytes_)) else str(value)


def read_design(path, design):
    """The static grid, envelope boundary and parameters of one design."""
    sweep_reader.require(path, READS, "plot_envelope")
    with h5py.File(path, "r") as f:
        static = f["static"]
        n_designs = static["design"].shape[0]
        if not 0 <= design < n_designs:
            sys.exit(f"plot_envelope: --design {design}: {path} has designs 0..{n_designs - 1}")
        sizes = static["boundary_row_size"][()].astype(int)
        start = int(sizes[:design].sum())
        stop = start + int(sizes[design])
        status = static["status"]
        data = {
            "title": text(f.attrs.get("title", path)),
            "run_status": text(f.attrs.get("run_status", "")),
            "pitch": static["pitch"][()],
            "airspeed": static["airspeed"][()],
            "status": status[design],
            "status_meanings": text(status.attrs["flag_meanings"]).split(),
            "status_values": np.asarray(status.attrs["flag_values"]),
            "trimmed": static["trimmed"][design] == 1,
            "boundary_pitch": static["boundary_pitch"][start:stop],
            "boundary_airspeed": static["boundary_airspeed"][start:stop],
            "units": {name: text(static[name].attrs["units"]) for name in ("pitch", "airspeed")},
        }
        for name, *_ in MAPPED:
            data[name] = static[name][design]
            data["units"][name] = text(static[name].attrs["units"])
        designs = f["designs"]
        data["parameters"] = [
            f"{name} = {designs[name][design]:g}{_unit_suffix(text(designs[name].attrs['units']))}"
            for name in designs if name not in ("design", "design_id")
        ]
    return data


def _unit_suffix(units):
    return "" if units == "1" else f" {units}"


def draw_boundary(ax, data, label=None):
    n_points = len(data["boundary_pitch"])
    if n_points:
        ax.plot(data["boundary_airspeed"], data["boundary_pitch"], color=BOUNDARY_COLOUR, lw=2.2,
                marker="o" if n_points <= 60 else None, ms=3, label=label, zorder=3)


def label_axes(ax, data):
    ax.set_xlabel(f"airspeed V ({data['units']['airspeed']})")
    ax.set_ylabel(f"pitch θ ({data['units']['pitch']})")


def draw_region(fig, ax, data):
    """Status of every grid point (trimmable cells blue), boundary on top."""
    meanings = data["status_meanings"]
    colours = [STATUS_COLOURS.get(m, "#000000") for m in meanings]
    index = np.searchsorted(data["status_values"], data["status"])
    # Cell edges show white (not run) cells on coarse grids; on fine ones they would hide the cells.
    coarse = max(index.shape) <= 60
    mesh = ax.pcolormesh(data["airspeed"], data["pitch"], index, cmap=ListedColormap(colours),
                         vmin=-0.5, vmax=len(colours) - 0.5, shading="nearest",
                         edgecolors="0.8" if coarse else "face", linewidth=0.3 if coarse else 0)
    colorbar = fig.colorbar(mesh, ax=ax, ticks=range(len(meanings)))
    colorbar.ax.set_yticklabels([m.replace("_", " ") for m in meanings])
    draw_boundary(ax, data, label="envelope boundary")
    if len(data["boundary_pitch"]):
        ax.legend(loc="best", fontsize=9, framealpha=0.9)
    n_trimmed = int(data["trimmed"].sum())
    ax.set_title(f"trimmable region ({n_trimmed} of {data['trimmed'].size} points)")
    label_axes(ax, data)


def draw_map(fig, ax, data, name, long_name, cmap, centred):
    """`name` over the trimmable points only, with its colorbar in file units."""
    values = np.ma.masked_where(~data["trimmed"] | ~np.isfinite(data[name]), data[name])
    units = data["units"][name]
    if values.count() == 0:
        ax.text(0.5, 0.5, "no trimmed point", transform=ax.transAxes, ha="center", va="center")
    else:
        limit = np.abs(values).max() if centred else None
        mesh = ax.pcolormesh(data["airspeed"], data["pitch"], values, cmap=cmap, shading="nearest",
                             vmin=-limit if centred else None, vmax=limit)
        fig.colorbar(mesh, ax=ax, label=f"{name} ({units})")
    draw_boundary(ax, data)
    ax.set_title(f"{long_name} ({units})")
    ax.set_xlim(*_limits(data["airspeed"]))
    ax.set_ylim(*_limits(data["pitch"]))
    label_axes(ax, data)


def _limits(coordinate):
    """Axis limits covering the cells (half a step beyond the end points)."""
    if len(coordinate) < 2:
        return coordinate[0] - 0.5, coordinate[0] + 0.5
    low, high = sorted((coordinate[0], coordinate[-1]))
    step = abs(coordinate[1] - coordinate[0]) / 2, abs(coordinate[-1] - coordinate[-2]) / 2
    return low - step[0], high + step[1]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("file", help="sweep file (HDF5) written by tailsweep")
    parser.add_argument("-o", "--output", required=True, help="PNG to write")
    parser.add_argument("--design", type=int, default=0, help="design index (default 0)")
    args = parser.parse_args(argv)

    data = read_design(args.file, args.design)
    fig, axes = plt.subplots(2, 2, figsize=(12, 9), constrained_layout=True)
    draw_region(fig, axes[0, 0], data)
    for ax, mapped in zip(axes.flat[1:], MAPPED):
        draw_map(fig, ax, data, *mapped)
    partial = " (partial run)" if data["run_status"] == "partial" else ""
    design = ", ".join(data["parameters"]) or "base vehicle"
    fig.suptitle(f"{data['title']}{partial}\ndesign {args.design}: {design}", fontsize=12)
    fig.savefig(args.output, dpi=120)
    return 0


if __name__ == "__main__":
    sys.exit(main())

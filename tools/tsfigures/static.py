"""Static envelope figures: Fig. 7 (the trimmable region of a design in the
(airspeed, pitch) plane with its corridor, and thrust, elevon and alpha_out
over it) and several designs' corridors in one plot."""
import numpy as np
from matplotlib.colors import ListedColormap

from .common import ALPHA_OUT_MIN_AIRSPEED, Skip, figure, label, save

STATUS_COLOURS = {"not_run": "#ffffff", "trimmed": "#9ecae1", "no_trim": "#d9d9d9", "undecided": "#bcbddc",
                  "error": "#e34a33", "time_limit": "#fdae6b"}
BOUNDARY_COLOUR = "tab:orange"
MAPPED = (("thrust", "thrust T", "viridis", False), ("elevon", "elevon δe", "coolwarm", True),
          ("alpha_out", "free-stream angle of attack α_out", "plasma", False))

READS = {"static": ("airspeed", "pitch", "status", "trimmed", "boundary_row_size", "boundary_airspeed",
                    "boundary_pitch") + tuple(name for name, *_ in MAPPED),
         "designs": ("design_id",)}


def corridor(static, design):
    """(airspeed, pitch) of the closed boundary rings of `design` (outer rings
    and holes), one polyline with NaN between rings so that each is drawn
    closed and none is joined to the next."""
    sizes = static["boundary_row_size"].values.astype(int)
    start = int(sizes[:design].sum())
    V = static["boundary_airspeed"].values[start:start + int(sizes[design])]
    P = static["boundary_pitch"].values[start:start + int(sizes[design])]
    rings = static["boundary_ring_size"].values[static["boundary_ring_design"].values == design].astype(int)
    if len(rings) < 2:
        return V, P
    cuts = np.cumsum(rings)[:-1]
    return (np.concatenate([np.append(r, np.nan) for r in np.split(V, cuts)])[:-1],
            np.concatenate([np.append(r, np.nan) for r in np.split(P, cuts)])[:-1])


def design_text(sweep, design):
    """'m = 0.87 kg, T_cap = 6.25 N' for a design, or 'reference vehicle'."""
    if not sweep.has("designs"):
        return "reference vehicle"
    designs = sweep.group("designs")
    parts = [f"{n} = {float(designs[n].values[design]):g}" +
             ("" if sweep.units("designs", n) == "1" else f" {sweep.units('designs', n)}")
             for n in designs.data_vars if n != "design_id" and designs[n].dims == ("design",)]
    return ", ".join(parts) or "reference vehicle"


def limits(coordinate):
    """Axis limits covering the cells (half a step beyond the end points)."""
    if len(coordinate) < 2:
        return coordinate[0] - 0.5, coordinate[0] + 0.5
    step = abs(coordinate[1] - coordinate[0]) / 2
    return min(coordinate) - step, max(coordinate) + step


def boundary_only_envelope(sweep, s, out, name, design):
    """Fig. 7 of a boundary-only file: the corridor's rings alone (no grid)."""
    bv, bp = corridor(s, design)
    fig = figure(figsize=(8, 7))
    ax = fig.add_subplot()
    ax.plot(bv, bp, color=BOUNDARY_COLOUR, lw=1.5, label="static boundary")
    V, P = s["airspeed"].values, s["pitch"].values
    ax.set(xlim=limits(V), ylim=limits(P), xlabel=label(sweep, "static", "airspeed", "airspeed V"),
           ylabel=label(sweep, "static", "pitch", "pitch θ"))
    ax.set_title(f"trimmable corridor, {s.sizes['pitch']} pitch rows (boundary-only run)")
    ax.legend(loc="lower left")
    fig.suptitle(f"Static relationship between pitch angle and airspeed (the paper's Fig. 7)\n"
                 f"design {design}: {design_text(sweep, design)}")
    return save(fig, out, name)


def envelope(sweep, out, name, design=0):
    """Fig. 7 for one design: status of every point, corridor, three maps."""
    sweep.need("static")
    s = sweep.group("static")
    if "status" not in s and str(s.attrs.get("static_output", "grid")) == "boundary":
        return boundary_only_envelope(sweep, s, out, name, design)
    V, P = s["airspeed"].values, s["pitch"].values
    status = s["status"]
    values = np.atleast_1d(status.attrs["flag_values"]).astype(int)
    meanings = str(status.attrs["flag_meanings"]).split()
    trimmed = s["trimmed"].values[design] == 1
    bv, bp = corridor(s, design)
    fig = figure(figsize=(12, 9))
    axes = fig.subplots(2, 2)
    ax = axes[0, 0]
    index = np.searchsorted(values, status.values[design])
    coarse = max(index.shape) <= 60
    mesh = ax.pcolormesh(V, P, index, cmap=ListedColormap([STATUS_COLOURS.get(m, "k") for m in meanings]),
                         vmin=-0.5, vmax=len(meanings) - 0.5, shading="nearest",
                         edgecolors="0.8" if coarse else "face", linewidth=0.3 if coarse else 0, rasterized=True)
    bar = fig.colorbar(mesh, ax=ax, ticks=range(len(meanings)))
    bar.ax.set_yticklabels([m.replace("_", " ") for m in meanings])
    ax.set_title(f"trimmable region ({int(trimmed.sum())} of {trimmed.size} points)")
    for ax, (var, text, cmap, centred) in zip(axes.flat, [(None,) * 4] + list(MAPPED)):
        if var is not None:
            hidden = ~trimmed | ~np.isfinite(s[var].values[design])
            if var == "alpha_out":  # undefined in practice at rest
                hidden |= (V < ALPHA_OUT_MIN_AIRSPEED)[np.newaxis, :]
            data = np.ma.masked_where(hidden, s[var].values[design])
            if data.count():
                limit = float(np.abs(data).max()) if centred else None
                mesh = ax.pcolormesh(V, P, data, cmap=cmap, shading="nearest",
                                     vmin=-limit if centred else None, vmax=limit, rasterized=True)
                fig.colorbar(mesh, ax=ax, label=label(sweep, "static", var, text))
            ax.set_title(f"{text} over the trimmable points")
        if len(bp):
            ax.plot(bv, bp, color=BOUNDARY_COLOUR, lw=2, marker="o" if len(bp) <= 60 else None, ms=3,
                    label="static boundary")
        ax.set(xlim=limits(V), ylim=limits(P), xlabel=label(sweep, "static", "airspeed", "airspeed V"),
               ylabel=label(sweep, "static", "pitch", "pitch θ"))
    if len(bp):
        axes[0, 0].legend(loc="lower left")
    partial = " (partial run)" if sweep.attrs.get("run_status") == "partial" else ""
    fig.suptitle(f"Static relationship between pitch angle and airspeed (the paper's Fig. 7){partial}\n"
                 f"design {design}: {design_text(sweep, design)}")
    return save(fig, out, name)


def envelopes(sweep, out, name):
    """Every design's corridor in one plot, with its trimmable-point count."""
    sweep.need("static")
    s = sweep.group("static")
    n = s.sizes["design"]
    if n < 2:
        raise Skip(f"needs a static grid of several designs; this file has {n}")
    fig = figure(figsize=(9, 7))
    ax = fig.add_subplot()
    for d in range(n):
        bv, bp = corridor(s, d)
        count = f" ({int((s['trimmed'].values[d] == 1).sum())} trimmed)" if "trimmed" in s else ""
        ax.plot(bv, bp, color=f"C{d % 10}", lw=1.6, ls=("-", "--", ":", "-.")[d // 10 % 4],
                label=f"design {d}: {design_text(sweep, d)}{count}")
    V, P = s["airspeed"].values, s["pitch"].values
    ax.set(xlim=limits(V), ylim=limits(P), xlabel=label(sweep, "static", "airspeed", "airspeed V"),
           ylabel=label(sweep, "static", "pitch", "pitch θ"))
    ax.legend(loc="lower left", fontsize=7)
    fig.suptitle(f"Static boundaries of {n} designs (the paper's Fig. 7 per design)")
    return save(fig, out, name)

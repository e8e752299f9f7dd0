"""Fig. 25: static against dynamic. The transition paths in the (airspeed,
pitch) plane over the static boundary (black dash-dot, as in the paper),
and the dynamic boundary (grey dashed): the hull of every path's samples,
per airspeed bin the lowest and highest pitch reached."""
import numpy as np

from .common import Skip, figure, label, ran, save
from .static import corridor, limits

DYNAMIC_BINS = 40  # airspeed bins of the dynamic boundary
READS = {"static": ("airspeed", "pitch", "trimmed", "boundary_row_size", "boundary_airspeed", "boundary_pitch"),
         "transitions": ("case", "design", "objective", "status"),
         "trajectories": ("V", "theta"),
         "comparison": ("outside_fraction",)}


def dynamic_boundary(V, theta, bins=DYNAMIC_BINS):
    """Closed polyline (airspeed, pitch) around the samples: up the lowest pitch
    of each occupied airspeed bin, back down the highest."""
    edges = np.linspace(np.nanmin(V), np.nanmax(V), bins + 1)
    which = np.clip(np.digitize(V, edges) - 1, 0, bins - 1)
    centre, low, high = [], [], []
    for b in range(bins):
        inside = which == b
        if inside.any():
            centre.append(V[inside].mean())
            low.append(theta[inside].min())
            high.append(theta[inside].max())
    speed = np.concatenate([centre, centre[::-1], centre[:1]])
    pitch = np.concatenate([low, high[::-1], low[:1]])
    return speed, pitch


def comparison(sweep, out, name, design=0):
    sweep.need("static", "transitions", "trajectories")
    cases = ran(sweep.cases)
    cases = cases[cases.design == design]
    if cases.empty:
        raise Skip(f"needs transition cases of design {design} that ran")
    s = sweep.group("static")
    fig = figure(figsize=(10, 7.5))
    ax = fig.add_subplot()
    trimmed = np.where(s["trimmed"].values[design] == 1, 1.0, np.nan)
    V, P = s["airspeed"].values, s["pitch"].values
    ax.pcolormesh(V, P, trimmed, cmap="Blues", vmin=0, vmax=6, shading="nearest", rasterized=True)
    bv, bp = corridor(s, design)
    ax.plot(bv, bp, color="k", ls="-.", lw=1.6, label="static boundary (Fig. 7)")
    all_v, all_theta = [], []
    objectives = sorted(set(cases.objective.astype(str)))
    for _, row in cases.iterrows():
        d = sweep.samples(int(row.case))
        colour = f"C{objectives.index(str(row.objective)) % 10}"
        ax.plot(d["V"], d["theta"], color=colour, lw=0.9, alpha=0.8)
        ax.plot(d["V"][0], d["theta"][0], "o", color=colour, ms=3)
        ax.plot(d["V"][-1], d["theta"][-1], "s", color=colour, ms=3)
        all_v.append(d["V"])
        all_theta.append(d["theta"])
    for i, objective in enumerate(objectives):
        ax.plot([], [], color=f"C{i % 10}", label=f"{objective} ({int((cases.objective.astype(str) == objective).sum())})")
    all_v, all_theta = np.concatenate(all_v), np.concatenate(all_theta)
    dv, dp = dynamic_boundary(all_v, all_theta)
    ax.plot(dv, dp, color="0.45", ls="--", lw=2, label="dynamic boundary (hull of the paths)")
    low_v, high_v = limits(V)
    low_p, high_p = limits(P)
    ax.set(xlim=(min(low_v, all_v.min()), max(high_v, all_v.max() + 0.5)),
           ylim=(min(low_p, all_theta.min() - 2), max(high_p, all_theta.max() + 2)),
           xlabel=label(sweep, "static", "airspeed", "airspeed V"), ylabel=label(sweep, "static", "pitch", "pitch θ"))
    ax.legend(loc="upper right")
    summary = ""
    if sweep.has("comparison") and "outside_fraction" in cases:
        frac = cases.outside_fraction.to_numpy(dtype=float)
        summary = (f"; share of samples outside the static envelope: median {np.nanmedian(frac):.2f}, "
                   f"max {np.nanmax(frac):.2f}")
    fig.suptitle(f"Dynamic results of pitch angle versus speed (the paper's Fig. 25), design {design}\n"
                 f"{len(cases)} transitions, circles start, squares end{summary}")
    return save(fig, out, name)

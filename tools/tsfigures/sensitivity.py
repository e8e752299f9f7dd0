"""The tornado chart of the design sensitivities (/sensitivities): per
design, the ten largest normalised sensitivities d ln y / d ln p of the
corridor ends v_min and v_max at theta = -90 degree (the outermost interval
ends of that pitch row) and of one transition's t_f and largest altitude
loss (forward J1 where the design has one). A quantity without valid data
(a derivative that is NaN, a case whose sensitivity_valid is 0, a zero value
that leaves the logarithm undefined) is not drawn; the figure says why.
A file of many designs (a sampled or Saltelli design space: hundreds) draws
its first MAX_DESIGNS designs and says how many it left out."""
import json

import numpy as np
from matplotlib.ticker import MaxNLocator

from .common import Skip, figure, ran, save
import tailsweep_io

LEVEL_PITCH = -90.0  # degree: the pitch row of the corridor ends drawn
BARS = 10  # largest normalised sensitivities drawn per quantity
MAX_DESIGNS = 4  # designs drawn, one panel row each
POSITIVE, NEGATIVE = "tab:blue", "tab:red"
READS = {"sensitivities": ("parameter", "d_interval_lo", "d_interval_hi", "d_t_final", "d_dh_max_loss",
                           "sensitivity_valid"),
         "static": ("pitch", "intervals", "interval_lo", "interval_hi"),
         "transitions": ("case", "design", "objective", "status", "t_final", "dh_max_loss")}


def parameter_values(sweep, symbols):
    """[design, parameter] values in the file's units: the design's own
    variable in /designs where the parameter is swept, else the base vehicle
    (/provenance/vehicle_json, the same units)."""
    designs = sweep.group("designs")
    vehicle = json.loads(tailsweep_io.text(sweep.group("provenance")["vehicle_json"].values.item())) \
        if sweep.has("provenance") and "vehicle_json" in sweep.group("provenance") else {}
    count = designs.sizes["design"]
    columns = []
    for s in symbols:
        if s in designs and designs[s].dims == ("design",):
            columns.append(designs[s].values.astype(float))
        elif s in vehicle:
            columns.append(np.full(count, float(vehicle[s])))
        else:
            raise Skip(f"needs the value of parameter {s} (/designs/{s} or /provenance/vehicle_json)")
    return np.column_stack(columns)


def normalised(name, value, derivative, p):
    """(d ln y / d ln p per parameter, None) or (None, why not)."""
    if not np.isfinite(value) or value == 0:
        return None, f"{name}: value {value:g}, logarithm undefined"
    if not np.all(np.isfinite(derivative)):
        return None, f"{name}: derivative NaN (end clipped to the airspeed axis)"
    return derivative * p / value, None


def corridor(sweep, sens, design, p):
    """[(label, normalised or None, note)] of v_min and v_max at theta = -90 degree."""
    static = sweep.group("static")
    rows = np.flatnonzero(np.isclose(static["pitch"].values, LEVEL_PITCH))
    if rows.size == 0:
        return [(None, None, f"v_min, v_max: the grid has no pitch row at {LEVEL_PITCH:g} degree")]
    counts = static["intervals"].values.astype(int)
    start = int(counts[:design].sum() + counts[design, :rows[0]].sum())
    n = int(counts[design, rows[0]])
    if n == 0:
        return [(None, None, f"v_min, v_max: the {LEVEL_PITCH:g} degree row does not trim")]
    ends = (("v_min", static["interval_lo"].values[start], sens["d_interval_lo"].values[start]),
            ("v_max", static["interval_hi"].values[start + n - 1], sens["d_interval_hi"].values[start + n - 1]))
    out = []
    for name, value, derivative in ends:
        values, note = normalised(f"{name} at {LEVEL_PITCH:g} degree", value, derivative, p)
        out.append((f"{name} at θ = {LEVEL_PITCH:g}° ({value:.3g} m/s)", values, note))
    return out


def transition(sweep, sens, design, p):
    """[(label, normalised or None, note)] of t_f and the largest altitude loss
    of the design's first converged forward J1 case with valid sensitivities
    (any objective where the design has no converged forward J1)."""
    if not sweep.has("transitions"):
        return []
    cases = ran(sweep.cases)
    cases = cases[(cases.design == design) & (cases.status.astype(str) == "converged")]
    if cases.empty:
        return [(None, None, "t_f, altitude loss: no converged transition")]
    j1 = cases[cases.objective.astype(str) == "forward_J1"]
    cases = j1 if not j1.empty else cases
    valid = cases[sens["sensitivity_valid"].values[cases.case.astype(int)] == 1]
    if valid.empty:
        return [(None, None, f"t_f, altitude loss: {cases.iloc[0].objective} sensitivities not valid "
                             f"(active set changes, sensitivity_valid = 0)")]
    row = valid.iloc[0]
    out = []
    for name, value, derivative in (("t_f", row.t_final, "d_t_final"), ("altitude loss", row.dh_max_loss, "d_dh_max_loss")):
        values, note = normalised(name, value, sens[derivative].values[int(row.case)], p)
        out.append((f"{name} of case {row.case}, {row.objective} ({value:.3g})", values, note))
    return out


def bars(ax, title, values, symbols):
    """The BARS largest |values| as horizontal bars, the largest on top."""
    order = np.argsort(-np.abs(values), kind="stable")[:BARS][::-1]
    ax.barh(range(len(order)), values[order], color=[POSITIVE if v >= 0 else NEGATIVE for v in values[order]])
    for y, v in enumerate(values[order]):
        ax.annotate(f"{v:+.3g}", (v, y), xytext=(3 if v >= 0 else -3, 0), textcoords="offset points",
                    ha="left" if v >= 0 else "right", va="center", fontsize=7)
    ax.set_yticks(range(len(order)), [symbols[k] for k in order])
    ax.axvline(0, color="k", lw=0.8)
    ax.set(title=title, xlabel="d ln y / d ln p")
    limit = max(float(np.max(np.abs(values[order]))), 1e-12) * 1.45
    ax.set_xlim(-limit, limit)
    ax.xaxis.set_major_locator(MaxNLocator(5, symmetric=True))


def tornado(sweep, out, name):
    sweep.need("sensitivities", "static", "designs")
    sens = sweep.group("sensitivities")
    symbols = [tailsweep_io.text(s) for s in sens["parameter"].values]
    values = parameter_values(sweep, symbols)
    total = values.shape[0]
    count = min(total, MAX_DESIGNS)
    panels = [corridor(sweep, sens, d, values[d]) + transition(sweep, sens, d, values[d]) for d in range(count)]
    width = max(1, max(sum(v is not None for _, v, _ in p) for p in panels))
    fig = figure(figsize=(3.6 * width + 1, 3.4 * count + 0.8))
    for d, (sub, quantities) in enumerate(zip(np.atleast_1d(fig.subfigures(count, 1)), panels)):
        drawn = [(title, v) for title, v, _ in quantities if v is not None]
        notes = [n for _, v, n in quantities if v is None]
        axes = np.atleast_1d(sub.subplots(1, width)) if drawn else []
        for ax, (title, v) in zip(axes, drawn):
            bars(ax, title, v, symbols)
        for ax in list(axes)[len(drawn):]:
            ax.axis("off")
        heading = f"design {d}" + (f" — not drawn: {'; '.join(notes)}" if notes else "")
        sub.suptitle(heading, fontsize=9, color="k" if not notes else "tab:red")
    left_out = f"\nthe first {count} of {total} designs drawn" if count < total else ""
    fig.suptitle(f"Normalised design sensitivities d ln y / d ln p, the {BARS} largest per quantity "
                 f"(blue: y grows with p, red: y falls){left_out}")
    return save(fig, out, name)

"""Fig. 24: the effect of the conceptual parameters, the altitude paths of one
transition per design with a table of t_f and altitude change, each design
labelled by the parameter in which it differs from design 0."""
from .common import Skip, figure, initial_state, label, ran, save

READS = {"designs": ("design_id",),
         "transitions": ("case", "design", "objective", "actuator_mode", "u0", "w0", "q0", "theta0", "target_speed", "target_altitude_gain",
                         "t_final", "dh_final", "dh_max_loss", "status"),
         "trajectories": ("x", "h")}


def design_labels(sweep):
    """'reference' for design 0, else e.g. 'm ↑ x1.25' for the parameters that differ from it."""
    designs = sweep.group("designs")
    names = [n for n in designs.data_vars if n != "design_id" and designs[n].dims == ("design",)]
    labels = []
    for d in range(designs.sizes["design"]):
        parts = []
        for n in names:
            base, value = float(designs[n].values[0]), float(designs[n].values[d])
            if value != base:
                arrow = "↑" if value > base else "↓"
                parts.append(f"{n} {arrow} x{value / base:.2f}" if base else f"{n} = {value:g}")
        labels.append(", ".join(parts) if parts else ("reference (OS)" if d == 0 else f"design {d}"))
    return labels


def conceptual(sweep, out, name):
    sweep.need("designs", "transitions", "trajectories")
    designs = sweep.group("designs").sizes["design"]
    if designs < 2:
        raise Skip(f"needs several designs (a design study); this file has {designs}")
    cases = ran(sweep.cases)
    key = cases.iloc[0][["objective", "actuator_mode", "u0", "w0", "q0", "theta0", "target"]]
    same = (cases[key.index] == key).all(axis=1)
    rows = cases[same].drop_duplicates(subset="design")
    if len(rows) < 2:
        raise Skip("needs the same transition for several designs")
    labels = design_labels(sweep)
    fig = figure(figsize=(13, 6.5))
    ax, tab = fig.subplots(1, 2, width_ratios=[3, 2])
    cells = []
    for i, (_, row) in enumerate(rows.iterrows()):
        d = sweep.samples(int(row.case))
        style = dict(lw=2.4, color="k") if row.design == 0 else dict(lw=1.3, color=f"C{i % 10}",
                                                                       ls=("-", "--")[i // 10 % 2])
        ax.plot(d["x"], d["h"], label=labels[int(row.design)], **style)
        cells.append([labels[int(row.design)], f"{row.t_final:.3f}", f"{row.dh_final:+.2f}",
                      f"{row.dh_max_loss:.2f}", str(row.status)])
    ax.set(xlabel=label(sweep, "trajectories", "x", "distance x"), ylabel=label(sweep, "trajectories", "h", "altitude h"),
           title="altitude against distance")
    ax.legend(ncol=2)
    tab.axis("off")
    tab.grid(False)
    table = tab.table(cellText=cells, colLabels=["design", "t_f (s)", "Δh (m)", "largest loss (m)", "status"],
                      loc="center", cellLoc="center")
    table.auto_set_font_size(False)
    table.set_fontsize(8)
    table.scale(1, 1.3)
    first = rows.iloc[0]
    fig.suptitle(f"Effect of conceptual parameters (the paper's Fig. 24): {first.objective}, "
                 f"{first.actuator_mode} actuators, {len(rows)} designs\n{initial_state(first)}")
    return save(fig, out, name)

"""What every figure shares: the sweep being drawn, the style, saving as PNG
and SVG, and the case selection and titles of transition figures."""
import os
from functools import cached_property

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)
import numpy as np  # noqa: E402

import tailsweep_io  # noqa: E402

# Below this airspeed (m/s) the free-stream angle of attack is undefined in
# practice (atan2 of two near-zero components): it is not drawn.
ALPHA_OUT_MIN_AIRSPEED = 1.0

STYLE = {
    "figure.dpi": 100, "savefig.dpi": 150, "font.size": 9, "axes.titlesize": 9.5,
    "axes.labelsize": 9, "legend.fontsize": 8, "axes.grid": True, "grid.alpha": 0.3,
    "svg.fonttype": "none", "savefig.bbox": "tight",
}


# The variables read by name here (see tailsweep_io.READS): the case
# columns of the titles and selections, and the trajectory index.
READS = {"transitions": ("case", "design", "objective", "actuator_mode", "status", "target_speed", "target_altitude_gain", "t_final", "u0", "w0", "q0", "x0", "z0", "theta0"),
         "trajectories": ("row_start", "row_size", "V", "alpha_out")}

# The formats every figure is saved in (the report asks for PNG only).
FORMATS = ["png", "svg"]


class Skip(Exception):
    """The file cannot support a figure; the message says why, in one line."""


class Sweep:
    """A sweep file opened for drawing: its raw groups (codes kept) on demand,
    the cases table and the trajectories."""

    def __init__(self, path, tailsweep=None):
        self.path = path
        self.tailsweep = tailsweep  # the tailsweep binary, for model curves
        self.groups = tailsweep_io.groups_of(path)
        self.attrs = tailsweep_io.root_attributes(path)
        self._open = {}

    def has(self, *groups):
        return all(g in self.groups for g in groups)

    def need(self, *groups):
        missing = [g for g in groups if g not in self.groups]
        if missing:
            raise Skip(f"needs {' and '.join('/' + g for g in missing)}, which this file does not have")

    def need_variables(self, reads):
        """Skip unless the file has every variable of `reads` in the groups it has
        (a missing group is need()'s to report)."""
        absent = tailsweep_io.missing(self.path, {g: n for g, n in reads.items() if g in self.groups})
        if absent:
            raise Skip(f"needs {', '.join(absent)}, which this file does not have (another layout?)")

    def group(self, name):
        if name not in self._open:
            self._open[name] = tailsweep_io.open_group(self.path, name)
        return self._open[name]

    @cached_property
    def cases(self):
        """transitions_table(): one row per case, flags as labels, plus
        `target`: the objective's target value (target_altitude_gain for
        forward_J3, target_speed for the others)."""
        cases = tailsweep_io.transitions_table(self.path)
        j3 = cases.objective.astype(str) == "forward_J3"
        return cases.assign(target=cases.target_altitude_gain.where(j3, cases.target_speed))

    @cached_property
    def row_start(self):
        t = self.group("trajectories")
        return t["row_start"].values.astype(int), t["row_size"].values.astype(int)

    def samples(self, case):
        """{name: array} of the trajectory of `case`, alpha_out NaN where V < 1 m/s."""
        start, size = self.row_start[0][case], self.row_start[1][case]
        t = self.group("trajectories")
        data = {n: t[n].values[start:start + size] for n in t.data_vars if t[n].dims == ("obs",)}
        if "alpha_out" in data and "V" in data:
            data["alpha_out"] = np.where(data["V"] < ALPHA_OUT_MIN_AIRSPEED, np.nan, data["alpha_out"])
        return data

    def units(self, group, name):
        return tailsweep_io.text(self.group(group)[name].attrs.get("units", "1"))


def label(sweep, group, name, symbol=None):
    """'symbol (units)' for an axis, units from the file."""
    units = sweep.units(group, name)
    return f"{symbol or name} ({units})" if units != "1" else (symbol or name)


def save(fig, directory, name):
    """Writes `name` in every format of FORMATS; returns the file names."""
    names = [f"{name}.{extension}" for extension in FORMATS]
    for n in names:
        fig.savefig(os.path.join(directory, n), dpi=STYLE["savefig.dpi"], bbox_inches="tight")
    plt.close(fig)
    return names


def figure(*args, **kwargs):
    with plt.rc_context(STYLE):
        return plt.figure(*args, layout="constrained", **kwargs)


def initial_state(row):
    """The initial state of a case, as the paper writes X0 = [u0, w0, q0, x0, z0, theta0]."""
    return (f"X0 = [{row.u0:g} m/s, {row.w0:g} m/s, {row.q0:g} deg/s, {row.x0:g} m, {row.z0:g} m, "
            f"{row.theta0:g} deg]")


def target_text(row):
    """The objective's target (target_speed, or target_altitude_gain for forward_J3)."""
    objective = str(row.objective)
    if objective == "hover_climb":
        return f"climb to w_f = {row.target:g} m/s"
    if objective == "forward_J3":
        return f"climb Δh = {row.target:g} m"
    if objective.startswith("forward"):
        return f"to V_f = {row.target:g} m/s"
    return "to hover"


def case_title(row):
    """objective and target, actuators, status, t_f, the initial state."""
    return (f"case {row.case}: {row.objective} {target_text(row)}, {row.actuator_mode} actuators, {row.status}, "
            f"t_f = {row.t_final:.3g} s\n{initial_state(row)}")


def min_span(ax, span=2.0):
    """Widens the y range of `ax` to at least `span` (units of the data), so
    that a constant curve is not drawn over a range of rounding noise."""
    low, high = ax.get_ylim()
    if high - low < span:
        centre = 0.5 * (low + high)
        ax.set_ylim(centre - span / 2, centre + span / 2)


def ran(cases):
    """The cases that have a trajectory (status other than not_run)."""
    return cases[cases.status.astype(str) != "not_run"]


def first_case(sweep, objective, design=0):
    """The case of `objective` for `design` that ran from the centre of the
    file's initial states (the median u0, w0: rest for the paper's forward
    studies, level flight at 15 m/s for the backward ones), first in case
    order; Skip if there is none."""
    sweep.need("transitions", "trajectories")
    cases = ran(sweep.cases)
    mine = cases[(cases.objective.astype(str) == objective) & (cases.design == design)]
    if mine.empty:
        have = ", ".join(sorted(set(cases.objective.astype(str)))) or "none"
        raise Skip(f"needs a {objective} case that ran; this file's cases are {have}")
    distance = np.hypot(mine.u0 - mine.u0.median(), mine.w0 - mine.w0.median())
    return mine.loc[distance.idxmin()]

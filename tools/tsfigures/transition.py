"""Transition figures: one case in the manner of the paper's Figs. 14, 16,
17, 19-23 (thrust, elevon, pitch and airspeed, angles of attack, the flight
path with the thrust axis), and several cases overlaid: the hover climbs of
Fig. 15, the J1-J3 views of Figs. 17/19/20 and 21-23, the perturbed starts
of Fig. 18 with Table 5. Angles in degrees and units as stored."""
import numpy as np
import pandas as pd

from .common import Skip, case_title, figure, first_case, initial_state, label, min_span, ran, save, target_text

COMMAND_COLOUR, REALISED_COLOUR, LIMIT_COLOUR = "tab:blue", "tab:orange", "tab:red"
BODY_SEGMENTS = 24  # thrust-axis segments drawn along the flight path
READS = {"transitions": ("case", "design", "objective", "actuator_mode", "status", "target_speed", "target_altitude_gain", "t_final", "dh_final",
                         "dh_max_loss", "u0", "w0", "q0", "x0", "z0", "theta0"),
         "trajectories": ("time", "x", "h", "w", "theta", "V", "alpha_in", "alpha_out", "thrust_cmd", "thrust",
                          "thrust_limit", "elevon_cmd", "elevon")}


def thrust_axis(theta_deg):
    """Unit thrust axis -z_b in the (x, h) plane, (-sin theta, cos theta): up at
    theta = 0 (hover), forward at theta = -90 degree (level flight)."""
    theta = np.radians(theta_deg)
    return -np.sin(theta), np.cos(theta)


def body_samples(d):
    """Sample indices where the body is drawn, evenly spaced in a mix of path
    length and time so that neither a slow start nor a fast stretch crowds them."""
    x, h, t = d["x"], d["h"], d["time"]
    path = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(x), np.diff(h)))])
    progress = (t - t[0]) / (t[-1] - t[0]) if t[-1] > t[0] else np.zeros_like(t)
    if path[-1] > 0:
        progress = progress + path / path[-1]
    picks = np.searchsorted(progress, np.linspace(progress[0], progress[-1], BODY_SEGMENTS))
    return np.unique(np.clip(picks, 0, len(x) - 1))


def draw_flight_path(ax, sweep, d):
    """The path h(x) with the thrust axis as short segments (a dot at the end
    the thrust points to), start and end marked, equal axes."""
    x, h = d["x"], d["h"]
    ax.plot(x, h, color="0.55", lw=1.0, zorder=1, label="flight path")
    length = 0.06 * max(np.ptp(x), np.ptp(h), 1.0)
    picks = body_samples(d)
    dx, dh = thrust_axis(d["theta"][picks])
    for n, (xi, hi, ex, eh) in enumerate(zip(x[picks], h[picks], dx, dh)):
        ax.plot([xi - 0.5 * length * ex, xi + 0.5 * length * ex], [hi - 0.5 * length * eh, hi + 0.5 * length * eh],
                color="k", lw=1.6, zorder=2, label="thrust axis (dot: thrust direction)" if n == 0 else None)
    ax.scatter(x[picks] + 0.5 * length * dx, h[picks] + 0.5 * length * dh, s=9, color="k", zorder=3)
    ax.plot(x[0], h[0], "o", color="tab:green", ms=6, zorder=4, label="start")
    ax.plot(x[-1], h[-1], "s", color="tab:red", ms=6, zorder=4, label="end")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel(label(sweep, "trajectories", "x"))
    ax.set_ylabel(label(sweep, "trajectories", "h"))
    ax.set_title("(e) flight path and thrust axis", loc="left")
    ax.legend(loc="best")


def case_figure(sweep, row, heading):
    """The five panels of one case."""
    d = sweep.samples(int(row.case))
    if len(d["time"]) == 0:
        raise Skip(f"case {row.case} has no trajectory")
    fig = figure(figsize=(10, 10))
    grid = fig.add_gridspec(3, 2, height_ratios=[1, 1, 1.3])
    t, tl = d["time"], label(sweep, "trajectories", "time", "time")
    ax = fig.add_subplot(grid[0, 0])
    ax.step(t, d["thrust_cmd"], where="post", color=COMMAND_COLOUR, label="command")
    ax.plot(t, d["thrust"], color=REALISED_COLOUR, label="realised")
    ax.plot(t, d["thrust_limit"], "--", color=LIMIT_COLOUR, lw=1.0, label="limit T_max")
    ax.set(ylabel=label(sweep, "trajectories", "thrust", "thrust T"), title="(a) thrust")
    ax.legend(loc="best")
    first = ax
    ax = fig.add_subplot(grid[0, 1], sharex=first)
    ax.step(t, d["elevon_cmd"], where="post", color=COMMAND_COLOUR, label="command")
    ax.plot(t, d["elevon"], color=REALISED_COLOUR, label="realised")
    ax.set(ylabel=label(sweep, "trajectories", "elevon", "elevon δe"), title="(b) elevon", ylim=(-27, 27))
    ax.legend(loc="best")
    ax = fig.add_subplot(grid[1, 0], sharex=first)
    pitch, = ax.plot(t, d["theta"], color="tab:purple", label="pitch θ")
    ax.set_ylabel(label(sweep, "trajectories", "theta", "θ"), color="tab:purple")
    min_span(ax)
    twin = ax.twinx()
    speed, = twin.plot(t, d["V"], color="tab:green", label="airspeed V")
    twin.set_ylabel(label(sweep, "trajectories", "V", "V"), color="tab:green")
    twin.grid(False)
    ax.legend(handles=[pitch, speed], loc="best")
    ax.set(xlabel=tl, title="(c) pitch and airspeed")
    ax = fig.add_subplot(grid[1, 1], sharex=first)
    ax.plot(t, d["alpha_in"], color="tab:cyan", label="α_in (slipstream)")
    ax.plot(t, d["alpha_out"], color="tab:brown", label="α_out (free stream, V ≥ 1 m/s)")
    ax.set(ylabel=label(sweep, "trajectories", "alpha_in", "angle of attack"), xlabel=tl,
           title="(d) angles of attack")
    min_span(ax)
    ax.legend(loc="best")
    draw_flight_path(fig.add_subplot(grid[2, :]), sweep, d)
    fig.suptitle(f"{heading}\n{case_title(row)}")
    return fig


def single(objective, heading):
    """A figure function drawing the reference case of `objective`."""
    def draw(sweep, out, name):
        row = first_case(sweep, objective)
        return save(case_figure(sweep, row, heading), out, name)
    return draw


def overlay(sweep, rows, labels, heading, panels=("theta", "V", "h", "thrust", "elevon", "path")):
    """Several cases on shared axes: pitch, airspeed, altitude, thrust and
    elevon against time, and the flight paths."""
    fig = figure(figsize=(11, 8.5))
    axes = fig.subplots(2, 3).ravel()
    symbols = {"theta": "pitch θ", "V": "airspeed V", "h": "altitude h", "thrust": "realised thrust T",
               "elevon": "realised elevon δe", "w": "body velocity w", "alpha_out": "α_out"}
    colours = [f"C{i % 10}" for i in range(len(rows))]
    for (_, row), text, colour in zip(rows.iterrows(), labels, colours):
        d = sweep.samples(int(row.case))
        for ax, name in zip(axes, panels):
            if name == "path":
                ax.plot(d["x"], d["h"], color=colour, label=text)
                ax.plot(d["x"][-1], d["h"][-1], "s", color=colour, ms=4)
            else:
                ax.plot(d["time"], d[name], color=colour, label=text)
    for ax, name in zip(axes, panels):
        if name == "path":
            ax.set(xlabel=label(sweep, "trajectories", "x"), ylabel=label(sweep, "trajectories", "h"),
                   title="flight path (square: end)")
            ax.set_aspect("equal", adjustable="datalim")
        else:
            ax.set(xlabel=label(sweep, "trajectories", "time"), ylabel=label(sweep, "trajectories", name, symbols[name]),
                   title=symbols[name])
            min_span(ax)
    handles, texts = axes[0].get_legend_handles_labels()
    fig.legend(handles, texts, loc="upper center", bbox_to_anchor=(0.5, 0.0), ncol=min(3, len(texts)))
    fig.suptitle(heading)
    return fig


def objectives(kind, figures):
    """Figs. 17/19/20 or 21-23 overlaid: J1, J2, J3 from the reference start."""
    def draw(sweep, out, name):
        sweep.need("transitions", "trajectories")
        rows, labels = [], []
        for j in ("J1", "J2", "J3"):
            try:
                row = first_case(sweep, f"{kind}_{j}")
            except Skip:
                continue
            rows.append(row)
            labels.append(f"{j}: t_f = {row.t_final:.2f} s, Δh = {row.dh_final:+.1f} m ({row.status})")
        if len(rows) < 2:
            raise Skip(f"needs at least two of {kind}_J1, _J2, _J3 that ran; this file has {len(rows)}")
        frame = pd.DataFrame(rows)
        heading = (f"{kind.capitalize()} transitions under J1-J3 (the paper's {figures}), "
                   f"{frame.iloc[0].actuator_mode} actuators\n{initial_state(frame.iloc[0])}")
        return save(overlay(sweep, frame, labels, heading), out, name)
    return draw


def hover_states(sweep, out, name):
    """Fig. 14: the hover climb with actuator dynamics to the slowest climb speed."""
    first_case(sweep, "hover_climb")
    cases = ran(sweep.cases)
    rows = cases[(cases.objective.astype(str) == "hover_climb") & (cases.design == 0)]
    rows = rows.assign(ideal=rows.actuator_mode.astype(str) == "ideal", speed=rows.target.abs())
    row = rows.sort_values(["ideal", "speed", "case"]).iloc[0]
    return save(case_figure(sweep, row, "States in hover verification (the paper's Fig. 14)"), out, name)


def hover_climbs(sweep, out, name):
    """Fig. 15: every hover climb, by climb speed and actuator mode (the
    paper's 'n': ideal actuators)."""
    sweep.need("transitions", "trajectories")
    cases = ran(sweep.cases)
    rows = cases[(cases.objective.astype(str) == "hover_climb") & (cases.design == 0)]
    if rows.empty:
        raise Skip("needs hover_climb cases that ran")
    rows = rows.sort_values(["target", "actuator_mode"])
    labels = [f"w_f = {r.target:g} m/s, {r.actuator_mode}: t_f = {r.t_final:.2f} s ({r.status})"
              for _, r in rows.iterrows()]
    heading = (f"Hover verification: climbs to several speeds with and without actuator dynamics "
               f"(the paper's Fig. 15)\n{initial_state(rows.iloc[0])}")
    return save(overlay(sweep, rows, labels, heading, panels=("w", "theta", "h", "thrust", "elevon", "alpha_out")),
                out, name)


def initial_states(sweep, out, name):
    """Fig. 18 with Table 5: forward J1 from every initial state of the file,
    overlaid, and the table of t_f per start (also written as CSV)."""
    sweep.need("transitions", "trajectories")
    cases = ran(sweep.cases)
    rows = cases[(cases.objective.astype(str) == "forward_J1") & (cases.design == 0)]
    rows = rows.drop_duplicates(subset=["u0", "w0", "q0", "theta0", "actuator_mode", "target"])
    if len(rows) < 2:
        raise Skip(f"needs forward_J1 cases from at least two initial states; this file has {len(rows)}")
    rows = rows.sort_values(["u0", "w0"])
    labels = [f"u0 = {r.u0:g}, w0 = {r.w0:g} m/s" for _, r in rows.iterrows()]
    fig = overlay(sweep, rows, labels, "")
    table = rows[["u0", "w0", "t_final", "dh_final", "dh_max_loss", "status"]]
    fig.suptitle(f"Forward transitions under J1 from different initial states (the paper's Fig. 18), "
                 f"{target_text(rows.iloc[0])}, {rows.iloc[0].actuator_mode} actuators")
    names = save(fig, out, name)
    fig = figure(figsize=(7, 0.8 + 0.28 * len(table)))
    ax = fig.add_subplot()
    ax.axis("off")
    ax.grid(False)
    cells = [[f"{r.u0:g}", f"{r.w0:g}", f"{r.t_final:.3f}", f"{r.dh_final:+.2f}", f"{r.dh_max_loss:.2f}",
              str(r.status)] for _, r in table.iterrows()]
    shown = ax.table(cellText=cells, loc="center", cellLoc="center",
                     colLabels=["u0 (m/s)", "w0 (m/s)", "t_f (s)", "Δh (m)", "largest loss (m)", "status"])
    shown.scale(1, 1.3)
    ax.set_title("Transition time at different initial states (the paper's Table 5), forward J1")
    names += save(fig, out, "table05-initial-states")
    table.to_csv(f"{out}/table05-initial-states.csv", index=False)
    return names + ["table05-initial-states.csv"]

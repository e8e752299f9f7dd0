#!/usr/bin/python3
"""Draws one transition case of a tailsweep sweep file in the manner of the
paper's Figs. 14-23: (a) thrust command, realised thrust and the thrust
limit, (b) elevon command and realised elevon, (c) pitch and airspeed, (d)
the flight path in the (x, h) plane with the body's thrust axis drawn along
it, (e) the angles of attack in and out of the slipstream, all against time.

    /usr/bin/python3 tools/plot_transition.py OUT.h5 --case K -o transition.png

Reads the /transitions, /trajectories and /messages groups of
docs/hdf5-layout.md with h5py (angles in degrees, as stored).
"""
import argparse
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)
import numpy as np  # noqa: E402

import sweep_reader  # noqa: E402

TRAJECTORY = ("time", "x", "h", "theta", "V", "alpha_in", "alpha_out", "thrust_cmd", "thrust",
              "thrust_limit", "elevon_cmd", "elevon")
READS = {"trajectories": ("row_start", "row_size") + TRAJECTORY,
         "transitions": ("case", "message_id", "design", "objective", "actuator_mode", "status", "t_final"),
         "messages": ("text",)}
COMMAND_COLOUR = "tab:blue"
REALISED_COLOUR = "tab:orange"
LIMIT_COLOUR = "tab:red"
BODY_SEGMENTS = 24  # thrust-axis segments drawn along the flight path


def text(value):
    """An attribute or string element as str: h5py gives bytes for fixed-length text."""
    return value.decode("utf-8") if isinstance(value, (bytes, np.bytes_)) else str(value)


def flag_name(variable, value):
    """The flag meaning of `value` of an enumeration variable."""
    values = list(np.asarray(variable.attrs["flag_values"]).tolist())
    meanings = text(variable.attrs["flag_meanings"]).split()
    return meanings[values.index(int(value))] if int(value) in values else str(value)


def read_case(path, case):
    """The trajectory and summary of transition case `case`."""
    with h5py.File(path, "r") as f:
        if "transitions" not in f:
            sys.exit(f"plot_transition: {path} has no transition cases")
        sweep_reader.require(path, READS, "plot_transition")
        cases = f["transitions"]
        n_cases = cases["case"].shape[0]
        if not 0 <= case < n_cases:
            sys.exit(f"plot_transition: --case {case}: {path} has cases 0..{n_cases - 1}")
        trajectories = f["trajectories"]
        start = int(trajectories["row_start"][case])
        size = int(trajectories["row_size"][case])
        if size == 0:
            sys.exit(f"plot_transition: case {case} of {path} has no trajectory (not run)")
        data = {name: trajectories[name][start:start + size] for name in TRAJECTORY}
        data["units"] = {name: text(trajectories[name].attrs["units"]) for name in TRAJECTORY}
        message_id = int(cases["message_id"][case])
        data.update({
            "case": case,
            "design": int(cases["design"][case]),
            "objective": flag_name(cases["objective"], cases["objective"][case]),
            "actuator": flag_name(cases["actuator_mode"], cases["actuator_mode"][case]),
            "status": flag_name(cases["status"], cases["status"][case]),
            "t_final": float(cases["t_final"][case]),
            "message": text(f["messages/text"][message_id]) if message_id >= 0 else "",
        })
    return data


def thrust_axis(theta_deg):
    """Unit thrust axis -z_b in the (x, h) plane: (-sin theta, cos theta);
    up at theta = 0 (hover), forward at theta = -90 degree (level flight).
    From x_dot = u cos(theta) + w sin(theta), z_dot = -u sin(theta) +
    w cos(theta), z down, h = -z."""
    theta = np.radians(theta_deg)
    return -np.sin(theta), np.cos(theta)


def body_samples(d):
    """Indices of the samples where the body is drawn: evenly spaced in a mix
    of path length and time, so that neither a slow start (hover) nor a fast
    stretch crowds the segments; first and last included."""
    x, h, t = d["x"], d["h"], d["time"]
    path = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(x), np.diff(h)))])
    progress = t - t[0]
    if progress[-1] > 0:
        progress = progress / progress[-1]
    if path[-1] > 0:
        progress = progress + path / path[-1]
    picks = np.searchsorted(progress, np.linspace(progress[0], progress[-1], BODY_SEGMENTS))
    return np.unique(np.clip(picks, 0, len(x) - 1))


def draw_flight_path(ax, d):
    """(d): the path h(x), the thrust axis as short segments centred on the
    path (a dot at the end the thrust points to), start and end marked."""
    x, h = d["x"], d["h"]
    ax.plot(x, h, color="0.55", lw=1.0, zorder=1, label="flight path")
    extent = max(np.ptp(x), np.ptp(h), 1.0)
    length = 0.06 * extent
    picks = body_samples(d)
    dx, dh = thrust_axis(d["theta"][picks])
    for n, (xi, hi, ex, eh) in enumerate(zip(x[picks], h[picks], dx, dh)):
        ax.plot([xi - 0.5 * length * ex, xi + 0.5 * length * ex],
                [hi - 0.5 * length * eh, hi + 0.5 * length * eh], color="k", lw=1.6, zorder=2,
                label="thrust axis (dot: thrust direction)" if n == 0 else None)
    ax.scatter(x[picks] + 0.5 * length * dx, h[picks] + 0.5 * length * dh, s=9, color="k", zorder=3)
    ax.plot(x[0], h[0], "o", color="tab:green", ms=6, zorder=4, label="start")
    ax.plot(x[-1], h[-1], "s", color="tab:red", ms=6, zorder=4, label="end")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel(f"x ({d['units']['x']})")
    ax.set_ylabel(f"h ({d['units']['h']})")
    ax.set_title("(d) flight path, thrust axis every few samples", loc="left", fontsize=10)
    ax.legend(loc="best", fontsize=8)
    ax.grid(True, alpha=0.3)


def draw(d, output):
    fig = plt.figure(figsize=(11, 10.5), layout="constrained")
    grid = fig.add_gridspec(3, 2, height_ratios=[1, 1, 1.25])
    t = d["time"]
    time_label = f"time ({d['units']['time']})"

    ax = fig.add_subplot(grid[0, 0])
    ax.step(t, d["thrust_cmd"], where="post", color=COMMAND_COLOUR, label="command")
    ax.plot(t, d["thrust"], color=REALISED_COLOUR, label="realised")
    ax.plot(t, d["thrust_limit"], "--", color=LIMIT_COLOUR, lw=1.0, label="limit")
    ax.set_ylabel(f"thrust ({d['units']['thrust']})")
    ax.set_title("(a) thrust", loc="left", fontsize=10)
    ax.legend(fontsize=8, loc="best")

    ax = fig.add_subplot(grid[0, 1], sharex=ax)
    ax.step(t, d["elevon_cmd"], where="post", color=COMMAND_COLOUR, label="command")
    ax.plot(t, d["elevon"], color=REALISED_COLOUR, label="realised")
    ax.set_ylabel(f"elevon ({d['units']['elevon']})")
    ax.set_title("(b) elevon", loc="left", fontsize=10)
    ax.legend(fontsize=8, loc="best")

    ax = fig.add_subplot(grid[1, 0], sharex=ax)
    pitch, = ax.plot(t, d["theta"], color="tab:purple", label="pitch theta")
    ax.set_ylabel(f"theta ({d['units']['theta']})", color="tab:purple")
    ax.tick_params(axis="y", colors="tab:purple")
    twin = ax.twinx()
    speed, = twin.plot(t, d["V"], color="tab:green", label="airspeed V")
    twin.set_ylabel(f"V ({d['units']['V']})", color="tab:green")
    twin.tick_params(axis="y", colors="tab:green")
    ax.legend(handles=[pitch, speed], fontsize=8, loc="best")
    ax.set_xlabel(time_label)
    ax.set_title("(c) pitch and airspeed", loc="left", fontsize=10)

    ax = fig.add_subplot(grid[1, 1], sharex=ax)
    ax.plot(t, d["alpha_in"], color="tab:cyan", label="alpha_in (slipstream)")
    ax.plot(t, d["alpha_out"], color="tab:brown", label="alpha_out (free stream)")
    ax.set_ylabel(f"angle of attack ({d['units']['alpha_in']})")
    ax.set_xlabel(time_label)
    ax.set_title("(e) angles of attack", loc="left", fontsize=10)
    ax.legend(fontsize=8, loc="best")

    for axis in fig.axes:
        axis.grid(True, alpha=0.3)
    draw_flight_path(fig.add_subplot(grid[2, :]), d)

    title = (f"case {d['case']} (design {d['design']}): {d['objective']}, {d['actuator']} actuators, "
             f"{d['status']}, t_f = {d['t_final']:.3g} s")
    if d["message"]:
        title += f"\n{d['message']}"
    fig.suptitle(title, fontsize=12)
    fig.savefig(output, dpi=110)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("file", help="sweep file (HDF5) with a /transitions group")
    parser.add_argument("--case", type=int, default=0, help="transition case index (default 0)")
    parser.add_argument("-o", "--output", default="transition.png", help="output image")
    args = parser.parse_args()
    draw(read_case(args.file, args.case), args.output)


if __name__ == "__main__":
    main()

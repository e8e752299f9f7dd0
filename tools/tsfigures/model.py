"""Figures of the model itself, for the file's base vehicle (/provenance
vehicle_json): Fig. 4 (aerodynamic coefficients against alpha), Fig. 5
(thrust limit against airspeed) and Fig. 8 (actuator conditions: ideal, lag,
delay). The curves are evaluated by the engine's model code through
`tailsweep vehicle --curves`, not re-implemented here."""
import json
import os
import subprocess
import tempfile
from functools import lru_cache

import numpy as np

from .common import Skip, figure, save
import tailsweep_io


@lru_cache(maxsize=None)
def _curves(tailsweep, vehicle_json):
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "vehicle.json")
        with open(path, "w") as f:
            f.write(vehicle_json)
        done = subprocess.run([tailsweep, "vehicle", "--check", path, "--curves"], capture_output=True, text=True)
    if done.returncode != 0:
        raise Skip(f"tailsweep vehicle --curves failed: {done.stderr.strip().splitlines()[-1:]}")
    return json.loads(done.stdout)


def curves(sweep):
    """The model curves of the file's base vehicle; Skip without the vehicle or the binary."""
    sweep.need("provenance")
    provenance = sweep.group("provenance")
    if "vehicle_json" not in provenance:
        raise Skip("needs /provenance/vehicle_json, which this file does not have")
    if not sweep.tailsweep:
        raise Skip("needs the tailsweep binary to evaluate the model (run through `tailsweep figures` "
                   "or pass --tailsweep PATH)")
    return _curves(sweep.tailsweep, tailsweep_io.text(provenance["vehicle_json"].values.item()))


# The parameters each model figure depends on, with their file units (docs/model.md section 7).
COEFFICIENT_KEYS = (("CL0", ""), ("CLa", " rad-1"), ("CD0", ""), ("CDa", " rad-1"), ("CD90", ""), ("Cm0", ""),
                    ("Cma", " rad-1"), ("alpha_0", " degree"), ("M_s", ""))
THRUST_KEYS = (("T_cap", " N"), ("T_static", " N"), ("V_zero", " m s-1"), ("p_T", ""))
ACTUATOR_KEYS = (("w_T", " rad s-1"), ("w_de", " rad s-1"), ("tau", " s"))
# Only /provenance/vehicle_json, which is not a record of the schema (checked in curves()).
READS = {}


def vehicle_title(sweep, keys):
    """'CLa = 3.5 rad-1, ...' of the file's base vehicle."""
    vehicle = json.loads(tailsweep_io.text(sweep.group("provenance")["vehicle_json"].values.item()))
    return "base vehicle: " + ", ".join(f"{k} = {vehicle[k]:g}{u}" for k, u in keys if k in vehicle)


def coefficients(sweep, out, name):
    c = curves(sweep)
    fig = figure(figsize=(10, 4.2))
    axes = fig.subplots(1, 2)
    alpha = np.asarray(c["alpha"])
    for ax, span in zip(axes, (180, 30)):
        for key, colour in (("CL", "tab:blue"), ("CD", "tab:red"), ("Cm", "tab:green")):
            ax.plot(alpha, c[key], color=colour, label=f"{key} (δe = 0)")
        ax.plot(alpha, c["sigma"], color="0.5", ls=":", label="stall blend σ")
        ax.set(xlim=(-span, span), xlabel="angle of attack α (degree)", ylabel="coefficient (1)",
               title=f"α in [-{span}, {span}] degree")
        ax.axhline(0, color="k", lw=0.5)
    axes[0].legend(loc="best")
    fig.suptitle(f"Aerodynamic coefficient fits (the paper's Fig. 4), docs/model.md eqs. 3.1-3.4\n"
                 f"{vehicle_title(sweep, COEFFICIENT_KEYS)}")
    return save(fig, out, name)


def thrust_limit(sweep, out, name):
    c = curves(sweep)
    fig = figure(figsize=(6.5, 4.5))
    ax = fig.add_subplot()
    ax.plot(c["axial_inflow"], c["thrust_limit"], color="k", lw=1.8, label="T_max, both propellers (eq. 4.1)")
    ax.set(xlabel="airspeed along the thrust axis u_a (m s-1)", ylabel="maximum available thrust (N)",
           xlim=(0, max(c["axial_inflow"])), ylim=(0, None))
    ax.legend(loc="upper right")
    fig.suptitle(f"Maximum available thrust against airspeed (the paper's Fig. 5)\n{vehicle_title(sweep, THRUST_KEYS)}")
    return save(fig, out, name)


def actuators(sweep, out, name):
    c = curves(sweep)
    step = c["step"]
    t = np.asarray(step["time"])
    fig = figure(figsize=(10, 4.2))
    axes = fig.subplots(1, 2)
    for ax, channel, units in zip(axes, ("thrust", "elevon"), ("N", "degree")):
        command = np.where(t >= step["t_step"], step[f"{channel}_command"], 0.0)
        ax.plot(t, command, color="k", ls="--", lw=1, label="command")
        for mode, colour in (("ideal", "tab:blue"), ("lag", "tab:orange"), ("delay", "tab:green")):
            ax.plot(t, step[mode][channel], color=colour, label=mode)
        ax.set(xlabel="time (s)", ylabel=f"realised {channel} ({units})", title=f"{channel} step")
        ax.legend(loc="lower right")
    fig.suptitle("Actuator conditions compared: ideal, first-order lag, pure delay (the paper's Fig. 8)\n"
                 f"{vehicle_title(sweep, ACTUATOR_KEYS)}")
    return save(fig, out, name)

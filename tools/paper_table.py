#!/usr/bin/python3
"""The model-against-paper table of the forward and backward transitions
(docs/model.md section 6): reads the files of examples/paper-forward.json
and examples/paper-backward.json and prints a Markdown table, or with
--write replaces the table between its markers in docs/model.md.

  paper_table.py FORWARD.h5 BACKWARD.h5 [--write docs/model.md]

Paper values are those its text states (Zhong & Wang 2021, sections 3.5
and 3.6); "-" where it states none. The largest angles of attack are taken
over the samples with airspeed above 1 m/s: near rest (the hover ends of
every transition) the free-stream direction, and with it alpha_out, is
arbitrary and carries no load."""
import argparse
import pathlib
import re

import h5py
import numpy as np

BEGIN = "<!-- paper-table: begin (tools/paper_table.py) -->"
END = "<!-- paper-table: end -->"

# objective -> (t_f s, altitude change m, max alpha_in deg, max alpha_out deg), from the paper's text.
PAPER = {
    "forward_J1": ("about 1.5", "loss below 3", "5.2", "31"),
    "forward_J2": ("about 1.78", "loss slightly smaller than J1", "5.2", "29"),
    "forward_J3": ("about 2.4", "+10 (target)", "-", "-"),
    "backward_J1": ("about 4.97", "about +20", "8", "67"),
    "backward_J2": ("about 4.2", "greatly smaller than J1", "-", "-"),
    "backward_J3": ("about 2.47", "below +15", "-", "-"),
}


MIN_AIRSPEED = 1.0  # m/s


def rows(path):
    with h5py.File(path, "r") as f:
        t = f["transitions"]
        tr = f["trajectories"]
        start, size = tr["row_start"][()], tr["row_size"][()]
        names = t["objective"].attrs["flag_meanings"]
        names = (names.decode() if isinstance(names, bytes) else str(names)).split()
        status = t["status"].attrs["flag_meanings"]
        status = (status.decode() if isinstance(status, bytes) else str(status)).split()
        for k in range(t["case"].shape[0]):
            u0, w0 = float(t["u0"][k]), float(t["w0"][k])
            if u0 != 0 or (w0 not in (0.0, -15.0)):
                continue  # the perturbed starts of Table 5 are not in the paper's text
            rows_k = slice(int(start[k]), int(start[k] + size[k]))
            moving = tr["V"][rows_k] > MIN_AIRSPEED
            yield {
                "objective": names[int(t["objective"][k])],
                "status": status[int(t["status"][k])],
                "t_f": float(t["t_final"][k]),
                "dh": float(t["dh_final"][k]),
                "loss": float(t["dh_max_loss"][k]),
                "alpha_in": float(np.abs(tr["alpha_in"][rows_k][moving]).max()),
                "alpha_out": float(np.abs(tr["alpha_out"][rows_k][moving]).max()),
                "accel": float(t["final_accel"][k]),
                "pitch_accel": float(t["final_pitch_accel"][k]),
            }


def table(paths):
    out = ["| case | status | t_f model / paper (s) | h(t_f) - h(0) model (largest loss) / paper (m) "
           "| max alpha_in, V > 1 m/s, model / paper (deg) | max alpha_out, V > 1 m/s, model / paper (deg) "
           "| final accel (m/s^2) | final pitch accel (deg/s^2) |",
           "|---|---|---|---|---|---|---|---|"]
    for path in paths:
        for r in rows(path):
            p = PAPER.get(r["objective"], ("-",) * 4)
            out.append(f"| {r['objective']} | {r['status']} | {r['t_f']:.2f} / {p[0]} "
                       f"| {r['dh']:+.1f} ({r['loss']:.1f}) / {p[1]} | {r['alpha_in']:.1f} / {p[2]} "
                       f"| {r['alpha_out']:.1f} / {p[3]} | {r['accel']:.1e} | {r['pitch_accel']:.1e} |")
    return "\n".join(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("files", nargs="+", type=pathlib.Path)
    ap.add_argument("--write", type=pathlib.Path, help="replace the table between its markers in this file")
    a = ap.parse_args()
    text = table(a.files)
    if a.write is None:
        print(text)
        return
    doc = a.write.read_text()
    pattern = re.compile(re.escape(BEGIN) + ".*?" + re.escape(END), re.S)
    if not pattern.search(doc):
        raise SystemExit(f"{a.write}: no table markers {BEGIN!r} ... {END!r}")
    a.write.write_text(pattern.sub(lambda _: f"{BEGIN}\n{text}\n{END}", doc))


if __name__ == "__main__":
    main()

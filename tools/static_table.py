#!/usr/bin/python3
"""Regenerates the table of the reference vehicle's static envelope in
docs/model.md (between the `static-table` markers) from two runs of
`tailsweep`: the paper's 300 x 300 grid (examples/paper-envelope.json) for
the counts by status, the corridor's extreme points and the static facts,
and the same airspeed axis at exactly theta = 0, -45, -90 deg for the exact
v_min and v_max there.

  static_table.py TAILSWEEP [MODEL_MD]
"""
import json
import pathlib
import subprocess
import sys
import tempfile

import numpy as np

import tailsweep_io

READS = {"static": ("status", "pitch", "airspeed", "roots", "intervals", "interval_lo", "interval_hi",
                    "boundary_ring_hole")}
ROOT = pathlib.Path(__file__).resolve().parents[1]
BEGIN, END = "<!-- static-table begin -->", "<!-- static-table end -->"
PITCHES = [0.0, -45.0, -90.0]


def run(tailsweep, spec, out):
    """/static of `tailsweep run` on `spec`, as read by tailsweep_io (raw codes)."""
    subprocess.run([tailsweep, "run", str(spec), "-o", str(out), "--overwrite", "-q", "--threads", "2"], check=True)
    tailsweep_io.require_variables(out, READS)
    return tailsweep_io.open_group(out, "static")


def rows_of(static):
    """Per pitch row of design 0, the list of (lo, hi) intervals."""
    n = static["intervals"].values[0].astype(int)
    ends = np.concatenate([[0], np.cumsum(n)])
    lo, hi = static["interval_lo"].values, static["interval_hi"].values
    return [list(zip(lo[ends[p]:ends[p + 1]], hi[ends[p]:ends[p + 1]])) for p in range(len(n))]


def table(st, rows_static):
    """The markdown table from the paper grid's /static and that of the exact rows."""
    status = st["status"].values[0]
    meanings = tailsweep_io.flags(st["status"].attrs)
    pitch = st["pitch"].values
    rows = rows_of(st)
    roots = st["roots"].values[0]
    out = ["| quantity | value |", "|---|---|"]
    for k, name in sorted(meanings.items())[1:]:
        out.append(f"| points `{name}` (paper grid, 300 x 300) | {int((status == k).sum())} |")
    out.append(f"| trims with 2 or more roots / 3 roots | {int((roots >= 2).sum())} / {int((roots == 3).sum())} |")
    exact = rows_of(rows_static)
    for p, th in zip(range(len(exact)), rows_static["pitch"].values):
        r = exact[p]
        text = ", ".join(f"[{lo:.6f}, {hi:.6f}]" for lo, hi in r) if r else "none"
        out.append(f"| trimmable airspeeds at theta = {th:g} deg (m/s) | {text} |")
    trimmed_rows = [p for p in range(len(rows)) if rows[p]]
    vmax = max((rows[p][-1][1], pitch[p]) for p in trimmed_rows)
    top_speed = st["airspeed"].values[-1]
    top = [pitch[p] for p in trimmed_rows if rows[p][-1][1] >= top_speed]
    out.append(f"| highest trimmable airspeed, its pitch | {vmax[0]:.6f} m/s at {vmax[1]:.3f} deg |")
    if top:
        out.append(f"| pitch rows trimming at the top of the axis ({top_speed:g} m/s) | "
                   f"{len(top)}, {min(top):.3f} to {max(top):.3f} deg |")
    out.append(f"| pitch rows with a trim | {len(trimmed_rows)} of {len(rows)}, "
               f"{pitch[trimmed_rows[0]]:.3f} to {pitch[trimmed_rows[-1]]:.3f} deg |")
    out.append(f"| rows with two or more intervals | {sum(len(r) >= 2 for r in rows)} |")
    holes = st["boundary_ring_hole"].values
    out.append(f"| boundary rings (outer / holes) | {int((holes == 0).sum())} / {int((holes == 1).sum())} |")
    return "\n".join(out)


def main():
    if len(sys.argv) not in (2, 3):
        print(__doc__, file=sys.stderr)
        return 2
    tailsweep = sys.argv[1]
    model_md = pathlib.Path(sys.argv[2]) if len(sys.argv) == 3 else ROOT / "docs" / "model.md"
    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        spec = json.loads((ROOT / "examples" / "paper-envelope.json").read_text())
        spec["axes"]["pitch"] = sorted(PITCHES)
        (tmp / "rows.json").write_text(json.dumps(spec))
        text = table(run(tailsweep, ROOT / "examples" / "paper-envelope.json", tmp / "grid.h5"),
                     run(tailsweep, tmp / "rows.json", tmp / "rows.h5"))
    doc = model_md.read_text()
    if BEGIN not in doc or END not in doc:
        print(f"static_table: {model_md} has no {BEGIN} ... {END} markers", file=sys.stderr)
        return 1
    head, rest = doc.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    model_md.write_text(f"{head}{BEGIN}\n{text}\n{END}{tail}")
    print(f"static_table: wrote the table into {model_md}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

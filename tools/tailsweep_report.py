#!/usr/bin/python3
"""Writes one self-contained HTML page about a tailsweep sweep file: its
provenance, counts by status, the paper's figures it supports (embedded),
a sortable table of every transition case, the failures with their messages
and the numbers of each design's static corridor.

    tailsweep report OUT.h5 -o report.html
"""
import argparse
import base64
import html
import os
import sys
import tempfile

import numpy as np
import pandas as pd

import tailsweep_figures
import tailsweep_io
from tsfigures import common
from tsfigures.common import Skip, Sweep

# The variables read by name: the sections' own and every figure's.
READS = tailsweep_io.merge_reads(tailsweep_figures.READS, {
    "static": ("pitch", "status", "trimmed", "v_min", "v_max", "intervals"),
    "transitions": ("case", "design", "objective", "actuator_mode", "status")})

SORT_SCRIPT = """
document.querySelectorAll('table.sortable th').forEach(function (th, column) {
  th.addEventListener('click', function () {
    var body = th.closest('table').tBodies[0];
    var up = th.dataset.order !== 'up';
    th.closest('tr').querySelectorAll('th').forEach(function (o) { delete o.dataset.order; });
    th.dataset.order = up ? 'up' : 'down';
    var rows = Array.from(body.rows);
    rows.sort(function (a, b) {
      var x = a.cells[column].dataset.v !== undefined ? a.cells[column].dataset.v : a.cells[column].textContent;
      var y = b.cells[column].dataset.v !== undefined ? b.cells[column].dataset.v : b.cells[column].textContent;
      var nx = parseFloat(x), ny = parseFloat(y);
      var c = (isNaN(nx) || isNaN(ny)) ? x.localeCompare(y) : nx - ny;
      return up ? c : -c;
    });
    rows.forEach(function (r) { body.appendChild(r); });
  });
});
"""
STYLE = """
body { font-family: sans-serif; margin: 1.5em auto; max-width: 1200px; color: #222; }
table { border-collapse: collapse; font-size: 0.85em; margin: 0.5em 0 1.5em; }
th, td { border: 1px solid #ccc; padding: 2px 6px; text-align: right; }
th { background: #eee; cursor: pointer; position: sticky; top: 0; }
th[data-order=up]::after { content: ' \\25B2'; } th[data-order=down]::after { content: ' \\25BC'; }
td.text { text-align: left; } .scroll { max-height: 40em; overflow: auto; }
figure { margin: 1em 0; } figure img { max-width: 100%; border: 1px solid #ddd; }
.bad { color: #b00; } pre { background: #f6f6f6; padding: 0.5em; overflow: auto; font-size: 0.8em; }
"""


def esc(value):
    return html.escape(str(value))


def cell(value):
    """A <td>: numbers right-aligned with a sort key, NaN empty, text left."""
    if isinstance(value, (bool, np.bool_)):
        return f"<td>{int(value)}</td>"
    if isinstance(value, (int, np.integer)):
        return f'<td data-v="{value}">{value}</td>'
    if isinstance(value, (float, np.floating)):
        return '<td data-v=""></td>' if np.isnan(value) else f'<td data-v="{value!r}">{value:.6g}</td>'
    return f'<td class="text">{esc(value)}</td>'


def table(frame, sortable=True, cls=""):
    head = "".join(f"<th>{esc(c)}</th>" for c in frame.columns)
    rows = "".join("<tr>" + "".join(cell(v) for v in row) + "</tr>\n" for row in frame.itertuples(index=False))
    return (f'<div class="scroll"><table class="{"sortable " if sortable else ""}{cls}">'
            f"<thead><tr>{head}</tr></thead><tbody>\n{rows}</tbody></table></div>")


def counts(variable, codes):
    """'trimmed 12, no_trim 3' in flag order, for the codes of an enumeration."""
    table = tailsweep_io.flags(variable.attrs) or {}
    values, n = np.unique(np.asarray(codes).ravel(), return_counts=True)
    return ", ".join(f"{table.get(int(v), int(v))} {c}" for v, c in zip(values, n))


def provenance_section(sweep):
    parts = ["<h2>Provenance</h2><table>"]
    for key in ("title", "source", "created", "format_version", "run_status", "seed"):
        if key in sweep.attrs:
            parts.append(f'<tr><th>{key}</th><td class="text">{esc(sweep.attrs[key])}</td></tr>')
    texts = []
    if sweep.has("provenance"):
        p = sweep.group("provenance")
        for name, variable in p.data_vars.items():
            if variable.ndim == 0:
                value = tailsweep_io.text(variable.values.item())
                if name.endswith("_json"):
                    texts.append(f"<details><summary>{esc(name)}</summary><pre>{esc(value)}</pre></details>")
                else:
                    parts.append(f'<tr><th>{esc(name)}</th><td class="text">{esc(value)}</td></tr>')
    parts.append("</table>")
    return "".join(parts + texts)


def status_section(sweep):
    parts = ["<h2>Counts by status</h2><ul>"]
    if sweep.has("static"):
        status = sweep.group("static")["status"]
        for d in range(status.shape[0]):
            parts.append(f"<li>static, design {d}: {counts(status, status.values[d])}</li>")
    if sweep.has("transitions"):
        status = sweep.group("transitions")["status"]
        parts.append(f"<li>transitions ({status.shape[0]} cases): {counts(status, status.values)}</li>")
    parts.append("</ul>")
    return "".join(parts)


def corridor_section(sweep):
    if not sweep.has("static"):
        return "<h2>Static corridor</h2><p>This file has no /static group.</p>"
    s = sweep.group("static")
    pitch = s["pitch"].values
    rows = []
    for d in range(s.sizes["design"]):
        trimmed = s["trimmed"].values[d] == 1
        v_min, v_max = s["v_min"].values[d], s["v_max"].values[d]
        row = {"design": d, "trimmed points": int(trimmed.sum()), "grid points": trimmed.size}
        if np.isfinite(v_max).any():
            top = int(np.nanargmax(v_max))
            hover = int(np.argmin(np.abs(pitch)))
            trim_rows = np.flatnonzero(np.isfinite(v_max))
            row.update({
                "lowest trimmed pitch (degree)": float(pitch[trim_rows].min()),
                "highest trimmed pitch (degree)": float(pitch[trim_rows].max()),
                "highest airspeed (m s-1)": float(v_max[top]), "its pitch (degree)": float(pitch[top]),
                "pitch nearest 0 (degree)": float(pitch[hover]),
                "its airspeed range (m s-1)": f"{v_min[hover]:.3g} to {v_max[hover]:.3g}",
                "rows with several runs": int((s["intervals"].values[d] > 1).sum()),
            })
        rows.append(row)
    return ("<h2>Static corridor</h2><p>Per design, from <code>/static</code> (v_min, v_max of the pitch rows; "
            "the pitch row nearest 0 degree bounds the vertical climb speed).</p>" + table(pd.DataFrame(rows)))


def figures_section(sweep, directory):
    parts = ["<h2>Figures</h2>"]
    skipped = []
    for figure in tailsweep_figures.FIGURES:
        name = figure[0]
        try:
            files = tailsweep_figures.draw(sweep, figure, directory)
        except Skip as why:
            skipped.append(f"<li>{esc(name)}: {esc(why)}</li>")
            continue
        for png in (f for f in files if f.endswith(".png")):
            with open(os.path.join(directory, png), "rb") as f:
                data = base64.b64encode(f.read()).decode("ascii")
            parts.append(f'<figure id="{esc(png[:-4])}"><img alt="{esc(png)}" src="data:image/png;base64,{data}">'
                         f"<figcaption>{esc(png)}</figcaption></figure>")
    if skipped:
        parts.append("<p>Not drawn, for want of data in this file:</p><ul>" + "".join(skipped) + "</ul>")
    return "".join(parts)


def cases_section(sweep):
    if not sweep.has("transitions"):
        return "<h2>Transition cases</h2><p>This file has no /transitions group.</p>"
    cases = sweep.cases
    bad = cases[~cases.status.astype(str).isin(["converged"])]
    failures = (f"<h2>Failures</h2><p>{len(bad)} of {len(cases)} cases did not converge.</p>" +
                (table(bad[["case", "design", "objective", "actuator_mode", "status", "message"]]) if len(bad) else ""))
    return (f"<h2>Transition cases</h2><p>{len(cases)} cases; click a column heading to sort.</p>"
            + table(cases, cls="cases") + failures)


def static_failures(sweep):
    if not sweep.has("provenance") or "failure_message" not in sweep.group("provenance"):
        return ""
    messages = [tailsweep_io.text(m) for m in sweep.group("provenance")["failure_message"].values]
    return ("<h2>Failed static jobs</h2><ul>" + "".join(f'<li class="bad">{esc(m)}</li>' for m in messages)
            + "</ul>")


def report(path, tailsweep):
    sweep = Sweep(path, tailsweep)
    tailsweep_io.require_variables(path, {g: names for g, names in READS.items() if g in sweep.groups})
    common.FORMATS[:] = ["png"]  # the page embeds PNGs only, at screen resolution
    common.STYLE["savefig.dpi"] = 100
    title = sweep.attrs.get("title", os.path.basename(path))
    with tempfile.TemporaryDirectory() as directory:
        body = [f"<h1>{esc(title)}</h1><p><code>{esc(path)}</code>: groups "
                f"{esc(' '.join('/' + g for g in sweep.groups))}</p>",
                provenance_section(sweep), status_section(sweep), corridor_section(sweep), static_failures(sweep),
                cases_section(sweep), figures_section(sweep, directory)]
    return (f'<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8"><title>{esc(title)}</title>'
            f"<style>{STYLE}</style></head><body>\n" + "\n".join(body) +
            f"\n<script>{SORT_SCRIPT}</script></body></html>\n")


def main(argv=None):
    parser = argparse.ArgumentParser(prog="tailsweep report", description=__doc__.split("\n\n")[0])
    parser.add_argument("file", help="sweep file (HDF5)")
    parser.add_argument("-o", "--output", required=True, help="HTML file to write")
    parser.add_argument("--tailsweep", help="the tailsweep binary (for the model figures)")
    args = parser.parse_args(argv)
    try:
        page = report(args.file, args.tailsweep)
    except tailsweep_io.SweepError as error:
        print(f"tailsweep report: {error}", file=sys.stderr)
        return 1
    with open(args.output, "w", encoding="utf-8") as f:
        f.write(page)
    print(f"wrote {args.output} ({len(page) / 1e6:.1f} MB)")
    return 0


if __name__ == "__main__":
    sys.exit(main())

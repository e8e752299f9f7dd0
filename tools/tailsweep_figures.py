#!/usr/bin/python3
"""Draws every figure of Zhong & Wang (2021) that a tailsweep sweep file
supports, each as PNG and SVG named after the paper's figure, and says in one
line per figure why any other is not drawn.

    tailsweep figures OUT.h5 -o DIR [--only fig07,25]

(`tailsweep figures` runs this script and passes --tailsweep, the binary that
evaluates the model curves of Figs. 4, 5 and 8.) Exit status 0 when at least
one figure (with --only: every figure asked for) was drawn, 1 otherwise.
"""
import argparse
import os
import re
import sys

import tailsweep_io
from tsfigures import common, comparison, conceptual, model, sensitivity, sobol, static, transition
from tsfigures.common import Skip, Sweep


# (file name, the paper's figure numbers, drawing function(sweep, directory, name) -> files written)
FIGURES = (
    ("fig04-aerodynamic-coefficients", (4,), model.coefficients),
    ("fig05-thrust-limit", (5,), model.thrust_limit),
    ("fig07-envelope", (7,), static.envelope),
    ("fig07-envelopes-by-design", (7,), static.envelopes),
    ("fig08-actuators", (8,), model.actuators),
    ("fig14-hover-states", (14,), transition.hover_states),
    ("fig15-hover-climbs", (15,), transition.hover_climbs),
    ("fig16-forward-flight", (16,),
     transition.single("forward_flight", "Forward-flight verification (the paper's Fig. 16)")),
    ("fig17-forward-J1", (17,), transition.single("forward_J1", "Forward transition under J1 (the paper's Fig. 17)")),
    ("fig18-initial-states", (18,), transition.initial_states),
    ("fig19-forward-J2", (19,), transition.single("forward_J2", "Forward transition under J2 (the paper's Fig. 19)")),
    ("fig20-forward-J3", (20,), transition.single("forward_J3", "Forward transition under J3 (the paper's Fig. 20)")),
    ("fig17-19-20-forward-J1-J3", (17, 19, 20), transition.objectives("forward", "Figs. 17, 19, 20")),
    ("fig21-backward-J1", (21,), transition.single("backward_J1", "Backward transition under J1 (the paper's Fig. 21)")),
    ("fig22-backward-J2", (22,), transition.single("backward_J2", "Backward transition under J2 (the paper's Fig. 22)")),
    ("fig23-backward-J3", (23,), transition.single("backward_J3", "Backward transition under J3 (the paper's Fig. 23)")),
    ("fig21-23-backward-J1-J3", (21, 22, 23), transition.objectives("backward", "Figs. 21-23")),
    ("fig24-conceptual", (24,), conceptual.conceptual),
    ("fig25-static-dynamic", (25,), comparison.comparison),
    ("sensitivity-tornado", (), sensitivity.tornado),
    ("sensitivity-sobol", (), sobol.sobol),
)


MODULES = (common, comparison, conceptual, model, sensitivity, sobol, static, transition)
# Every variable the figures read by name (tests/tools/check_tool_reads.py).
READS = tailsweep_io.merge_reads(tailsweep_io.READS, *(m.READS for m in MODULES))


def draw(sweep, figure, directory):
    """Draws one FIGURES entry into `directory`, returning the files written;
    Skip if the file lacks a variable the figure's module reads."""
    name, _, function = figure
    sweep.need_variables(tailsweep_io.merge_reads(common.READS, sys.modules[function.__module__].READS))
    return function(sweep, directory, name)


def selected(only):
    """The FIGURES entries named by --only (full names, 'fig07', '7'), or all."""
    if not only:
        return list(FIGURES)
    chosen = []
    for token in (t.strip() for t in only.split(",") if t.strip()):
        number = re.fullmatch(r"(?:fig)?0*(\d+)", token)
        hits = [f for f in FIGURES if f[0] == token or (number and int(number.group(1)) in f[1])]
        if not hits:
            raise SystemExit(f"tailsweep figures: --only {token}: no such figure; figures are "
                             f"{', '.join(f[0] for f in FIGURES)}")
        chosen += [h for h in hits if h not in chosen]
    return chosen


def main(argv=None):
    parser = argparse.ArgumentParser(prog="tailsweep figures", description=__doc__.split("\n\n")[0])
    parser.add_argument("file", help="sweep file (HDF5)")
    parser.add_argument("-o", "--output", required=True, help="directory for the figures (created)")
    parser.add_argument("--only", help="comma-separated figures (names or numbers); fail if one cannot be drawn")
    parser.add_argument("--tailsweep", help="the tailsweep binary (for Figs. 4, 5, 8)")
    args = parser.parse_args(argv)
    figures = selected(args.only)
    try:
        sweep = Sweep(args.file, args.tailsweep)
    except tailsweep_io.SweepError as error:
        print(f"tailsweep figures: {error}", file=sys.stderr)
        return 1
    os.makedirs(args.output, exist_ok=True)
    drawn = skipped = 0
    for figure in figures:
        name = figure[0]
        try:
            files = draw(sweep, figure, args.output)
        except Skip as why:
            print(f"skipped {name}: {why}", file=sys.stderr)
            skipped += 1
            continue
        print(f"wrote {name}: {', '.join(os.path.join(args.output, f) for f in files)}")
        drawn += 1
    return 0 if drawn and not (args.only and skipped) else 1


if __name__ == "__main__":
    sys.exit(main())

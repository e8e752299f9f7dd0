#!/usr/bin/python3
"""Writes one group of a tailsweep sweep file as a tidy CSV table: one row per
transition case, grid point or design, enumerations as their labels, the
design parameters joined (tools/tailsweep_io.py builds the tables).

    tailsweep export OUT.h5 --group transitions|static|designs --format csv [-o FILE]

Without -o the table goes to stdout. Floating-point values are written with
enough digits to read back exactly; NaN (not run, no trim) as an empty field.
"""
import argparse
import sys

import tailsweep_io

# The tables take every variable as the file has it; by name they read only
# their keys and joins.
READS = tailsweep_io.READS


def main(argv=None):
    parser = argparse.ArgumentParser(prog="tailsweep export", description=__doc__.split("\n\n")[0])
    parser.add_argument("file", help="sweep file (HDF5)")
    parser.add_argument("--group", required=True, choices=sorted(tailsweep_io.TABLES), help="table to write")
    parser.add_argument("--format", default="csv", choices=["csv"], help="table format (csv)")
    parser.add_argument("-o", "--output", help="output file (default: stdout)")
    args = parser.parse_args(argv)
    try:
        table = tailsweep_io.TABLES[args.group](args.file)
    except tailsweep_io.SweepError as error:
        print(f"tailsweep export: {error}", file=sys.stderr)
        return 1
    table.to_csv(args.output if args.output else sys.stdout, index=False)
    if args.output:
        print(f"wrote {args.output}: {len(table)} rows x {len(table.columns)} columns", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())

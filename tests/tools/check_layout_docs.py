#!/usr/bin/python3
"""Checks that the variable tables of docs/hdf5-layout.md say what the
writer writes: every data variable of `TAILSWEEP schema --json` in a group
with a table appears there with its dimensions, type and units, and the
tables name no variable the schema lacks.

    /usr/bin/python3 tests/tools/check_layout_docs.py TAILSWEEP docs/hdf5-layout.md
"""
import json
import re
import subprocess
import sys

DOC_TYPES = {"double": "float64", "uint8": "uint8", "int8": "int8", "int32": "int32", "int64": "int64", "text": "text"}


def doc_tables(markdown):
    """{group: {name: (dims, type, units)}} from the tables with a type column."""
    tables, group = {}, None
    for line in markdown.splitlines():
        heading = re.match(r"^### `/(\w+)`", line)
        if heading:
            group = heading.group(1)
            continue
        # Five columns; the last (the meaning) may hold "|" of its own.
        cells = [c.strip() for c in line.strip().strip("|").split("|", 4)] if line.startswith("|") else []
        if group is None or len(cells) != 5 or cells[0] in ("variable", "") or set(cells[0]) <= {"-"}:
            continue
        names = re.findall(r"`([^`]+)`", cells[0])
        units = [u.strip() for u in cells[3].split(",")]
        if len(units) != len(names):
            units = [cells[3]] * len(names)
        dims = [d.strip() for d in cells[1].split(",")]
        for name, unit in zip(names, units):
            tables.setdefault(group, {})[name] = (dims, cells[2], unit)
    return tables


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    listing = subprocess.run([sys.argv[1], "schema", "--json"], check=True, capture_output=True, text=True).stdout
    schema = {g["name"]: g["variables"] for g in json.loads(listing)["groups"]}
    with open(sys.argv[2], encoding="utf-8") as f:
        tables = doc_tables(f.read())
    problems = []
    for group, documented in tables.items():
        if group not in schema:
            problems.append(f"/{group}: documented, not in the schema")
            continue
        variables = {v["name"]: v for v in schema[group] if not v["coordinate"]}
        for name, v in variables.items():
            if name not in documented:
                problems.append(f"/{group}/{name}: in the schema, missing from the table")
                continue
            dims, kind, units = documented[name]
            if dims != v["dims"]:
                problems.append(f"/{group}/{name}: dims {dims} in the docs, {v['dims']} in the schema")
            if DOC_TYPES.get(kind) != v["type"]:
                problems.append(f"/{group}/{name}: type {kind} in the docs, {v['type']} in the schema")
            if units != v["units"]:
                problems.append(f"/{group}/{name}: units {units} in the docs, {v['units']} in the schema")
        for name in documented.keys() - variables.keys():
            problems.append(f"/{group}/{name}: in the table, not in the schema")
    for p in problems:
        print(p)
    print(f"{sum(len(t) for t in tables.values())} documented variables in {len(tables)} tables; "
          f"{len(problems)} problem(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())

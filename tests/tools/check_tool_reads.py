#!/usr/bin/python3
"""Checks that every variable the Python tools read (their READS, see
tools/tailsweep_io.py) is in the writer's record schema, and that
tailsweep_io.GRID names the schema's grid variables (those a boundary-only
file lacks).

    /usr/bin/python3 tests/tools/check_tool_reads.py TAILSWEEP tools/TOOL.py...
"""
import importlib.util
import json
import pathlib
import subprocess
import sys


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    listing = subprocess.run([sys.argv[1], "schema", "--json"], check=True, capture_output=True, text=True).stdout
    groups = json.loads(listing)["groups"]
    schema = {g["name"]: {v["name"] for v in g["variables"]} for g in groups}
    grid = {v["name"] for g in groups if g["name"] == "static" for v in g["variables"] if v["grid"]}
    problems, checked = [], 0
    for path in map(pathlib.Path, sys.argv[2:]):
        sys.path.insert(0, str(path.parent))
        spec = importlib.util.spec_from_file_location(path.stem, path)
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
        if path.stem == "tailsweep_io" and set(module.GRID) != grid:
            problems.append(f"{path.name}: GRID {sorted(module.GRID)}, the schema's grid variables {sorted(grid)}")
        reads = getattr(module, "READS", None)
        if not reads:
            problems.append(f"{path.name}: no READS")
            continue
        for group, names in reads.items():
            for name in names:
                checked += 1
                if name not in schema.get(group, ()):
                    problems.append(f"{path.name}: reads /{group}/{name}, which the schema lacks")
    for p in problems:
        print(p)
    print(f"{checked} variables read by {len(sys.argv) - 2} tools; {len(problems)} problem(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())

"""What the plotting tools read from a tailsweep file. Each tool names the
variables it reads in READS ({group: (variable, ...)}); `require` stops the
tool with a message naming what a file lacks (a file of another layout, or
without that group), and tests/tools/check_tool_reads.py checks every
tool's READS against the writer's record schema (`tailsweep schema --json`).
"""
import sys

import h5py


def missing(path, reads):
    """The '/group/variable' paths of `reads` that the file lacks."""
    with h5py.File(path, "r") as f:
        return [f"/{group}/{name}" for group, names in reads.items() for name in names
                if group not in f or name not in f[group]]


def require(path, reads, tool):
    """Exits with a message if the file lacks a variable of `reads`."""
    absent = missing(path, reads)
    if absent:
        sys.exit(f"{tool}: {path} lacks {', '.join(absent)} (not a file of this layout, or a run without them)")

#!/usr/bin/python3
"""The tornado chart of a file with more designs than it draws (a Saltelli
design space) stays as tall as MAX_DESIGNS panel rows and says how many it
drew.

    test_tornado_cap.py TAILSWEEP FILE.h5 OUT_DIR
"""
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "tools"))
from tsfigures.common import STYLE, Sweep  # noqa: E402
from tsfigures.sensitivity import MAX_DESIGNS  # noqa: E402
from test_figures import png_size  # noqa: E402

PANEL_INCHES = 3.4  # height of one design's row (tsfigures/sensitivity.py)
TITLE_INCHES = 0.8 + 0.4  # the suptitle and its second line


def main(tailsweep, path, directory):
    designs = Sweep(path).group("designs").sizes["design"]
    assert designs > MAX_DESIGNS, f"{path} has {designs} designs: the cap is not exercised"
    shutil.rmtree(directory, ignore_errors=True)
    done = subprocess.run([tailsweep, "figures", path, "-o", directory, "--only", "sensitivity-tornado"],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stdout + done.stderr
    _, height = png_size(os.path.join(directory, "sensitivity-tornado.png"))
    limit = (PANEL_INCHES * MAX_DESIGNS + TITLE_INCHES) * STYLE["savefig.dpi"]
    assert height <= limit, f"sensitivity-tornado.png is {height} px tall for {designs} designs (limit {limit:.0f})"
    svg = open(os.path.join(directory, "sensitivity-tornado.svg"), encoding="utf-8").read()
    note = f"the first {MAX_DESIGNS} of {designs} designs drawn"
    assert note in svg, f"the figure does not say '{note}'"
    print(f"{designs} designs: tornado {height} px tall, '{note}'")
    return 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))

#!/usr/bin/python3
"""`tailsweep figures FILE -o DIR` draws exactly the expected figures, each as
a PNG and an SVG that parse, says in one line why each other figure is not
drawn, and exits 0 without a traceback.

    test_figures.py TAILSWEEP FILE DIR NAME...
"""
import os
import shutil
import struct
import subprocess
import sys
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "tools"))
from tailsweep_figures import FIGURES  # noqa: E402
from tsfigures.common import ALPHA_OUT_MIN_AIRSPEED, Sweep  # noqa: E402
from tsfigures.sensitivity import parameter_values, transition  # noqa: E402

import numpy as np  # noqa: E402


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    assert head[:8] == b"\x89PNG\r\n\x1a\n", f"{path} is not a PNG"
    return struct.unpack(">II", head[16:24])


def main(tailsweep, path, directory, *expected):
    shutil.rmtree(directory, ignore_errors=True)
    done = subprocess.run([tailsweep, "figures", path, "-o", directory], capture_output=True, text=True)
    output = done.stdout + done.stderr
    assert done.returncode == 0, f"exit {done.returncode}:\n{output}"
    assert "Traceback" not in output, output
    names = [f[0] for f in FIGURES]
    drawn = sorted(line.split()[1].rstrip(":") for line in done.stdout.splitlines() if line.startswith("wrote "))
    skipped = [line.split()[1].rstrip(":") for line in done.stderr.splitlines() if line.startswith("skipped ")]
    assert drawn == sorted(expected), f"drew {drawn}, expected {sorted(expected)}\n{output}"
    assert sorted(drawn + skipped) == sorted(names), f"every figure is drawn or skipped once:\n{output}"
    for name in expected:
        width, height = png_size(os.path.join(directory, name + ".png"))
        assert width >= 600 and height >= 300, f"{name}.png is {width} x {height}"
        root = ET.parse(os.path.join(directory, name + ".svg")).getroot()
        assert root.tag.endswith("svg"), f"{name}.svg root is {root.tag}"
    sweep = Sweep(path)
    if sweep.has("trajectories"):  # alpha_out is not drawn where it means nothing
        d = sweep.samples(0)
        slow = d["V"] < ALPHA_OUT_MIN_AIRSPEED
        assert np.all(np.isnan(d["alpha_out"][slow])) and np.all(np.isfinite(d["alpha_out"][~slow]))
    if sweep.has("sensitivities"):  # the tornado never draws a transition whose sensitivities are not valid
        sens = sweep.group("sensitivities")
        symbols = [str(s) for s in sens["parameter"].values.astype(str)]
        values = parameter_values(sweep, symbols)
        for design in range(values.shape[0]):
            for title, drawn_values, _ in transition(sweep, sens, design, values[design]):
                if drawn_values is not None:
                    case = int(title.split()[title.split().index("case") + 1].rstrip(","))
                    assert sens["sensitivity_valid"].values[case] == 1, f"{title} drawn from invalid sensitivities"
    print(f"{path}: drew {len(drawn)} figures, skipped {len(skipped)}")
    return 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))

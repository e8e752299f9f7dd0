#!/usr/bin/python3
"""The paper's conceptual-parameter study (section 3.7, Fig. 24) from one
solve: runs examples/conceptual-study.json (forward J1 from hover, each of
six parameters alone at +-25 %) with design sensitivities for those six
parameters, and prints a Markdown table of the change that the base
design's derivatives predict (dy/dp x dp) next to the change the +-25 %
re-solve found, for t_f, the largest altitude loss and the optimal
objective; with --write it replaces the table between its markers in
docs/analysis.md.

  sensitivity_table.py TAILSWEEP [--write docs/analysis.md]
"""
import argparse
import json
import pathlib
import subprocess
import tempfile

import h5py
import numpy as np

BEGIN = "<!-- sensitivity-table: begin (tools/sensitivity_table.py) -->"
END = "<!-- sensitivity-table: end -->"
ROOT = pathlib.Path(__file__).resolve().parent.parent
QUANTITIES = (("t_final", "d_t_final", "t_f (s)"), ("dh_max_loss", "d_dh_max_loss", "altitude loss (m)"),
              ("objective_value", "d_objective", "J*"))


def run_study(binary, folder):
    spec = json.loads((ROOT / "examples" / "conceptual-study.json").read_text())
    spec["sensitivities"] = list(spec["axes"])
    path = pathlib.Path(folder) / "study.json"
    path.write_text(json.dumps(spec))
    out = pathlib.Path(folder) / "study.h5"
    subprocess.run([binary, "run", str(path), "-o", str(out), "--overwrite", "-q"], check=True)
    return out


def table(path):
    with h5py.File(path, "r") as f:
        designs, cases, sens = f["designs"], f["transitions"], f["sensitivities"]
        symbols = [s.decode() if isinstance(s, bytes) else str(s) for s in sens["parameter"][()]]
        design_of = cases["design"][()]
        base_case = int(np.flatnonzero(design_of == 0)[0])
        valid = bool(sens["sensitivity_valid"][base_case])
        lines = [f"Base design's sensitivities {'valid' if valid else 'not valid (sensitivity_valid = 0)'}; "
                 "predicted: dy/dp x dp from the base solve; re-solved: y(design) - y(base).", "",
                 "| parameter | change | " + " | ".join(f"{q[2]} predicted | {q[2]} re-solved" for q in QUANTITIES) + " |",
                 "|---|---|" + "---|---|" * len(QUANTITIES)]
        for k, symbol in enumerate(symbols):
            base = designs[symbol][0]
            for d in np.flatnonzero(designs[symbol][()] != base):
                case = int(np.flatnonzero(design_of == d)[0])
                dp = designs[symbol][d] - base
                cells = []
                for name, derivative, _ in QUANTITIES:
                    predicted = sens[derivative][base_case, k] * dp
                    actual = cases[name][case] - cases[name][base_case]
                    cells += [f"{predicted:+.3g}", f"{actual:+.3g}"]
                lines.append(f"| {symbol} | {100 * dp / base:+.0f} % | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("binary")
    parser.add_argument("--write", type=pathlib.Path)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        text = table(run_study(args.binary, folder))
    if not args.write:
        print(text)
        return
    doc = args.write.read_text()
    head, rest = doc.split(BEGIN)
    _, tail = rest.split(END)
    args.write.write_text(f"{head}{BEGIN}\n{text}\n{END}{tail}")


if __name__ == "__main__":
    main()

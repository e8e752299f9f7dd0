#!/usr/bin/python3
"""`tailsweep export FILE --group G --format csv` round-trips through pandas:
one row per case / grid point / design in file order, every number exactly
as h5py reads it, enumerations as their flag labels, the design parameters
joined on `design`; and tailsweep_io.open_sweep() decodes every enumeration
to the same labels.

    test_export.py TAILSWEEP FILE DIR
"""
import os
import subprocess
import sys

import h5py
import numpy as np
import pandas as pd

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "tools"))
import tailsweep_io  # noqa: E402

def check_open_sweep(f, path):
    """open_sweep() decodes every enumeration of every group to the labels h5py's attributes give."""
    groups = tailsweep_io.open_sweep(path)
    decoded = 0
    for group, dataset in groups.items():
        for name, variable in f[group].items():
            if isinstance(variable, h5py.Dataset) and "flag_values" in variable.attrs and variable.ndim:
                want = expected_column(f, group, name, variable.size)
                assert list(dataset[name].values.reshape(-1)) == list(want), f"open_sweep: {group}/{name}"
                decoded += 1
    assert decoded, f"{path}: no enumeration decoded"


DIMS = {"transitions": ("case",), "static": ("design", "pitch", "airspeed"), "designs": ("design",)}


def text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def dims_of(variable):
    return tuple(text(d[0].name).rsplit("/", 1)[-1] if len(d) else "" for d in variable.dims)


def expected_column(f, group, name, n_rows):
    """The column `name` of the table of `group`, from h5py alone: the variable
    over the group's dims flattened in C order, codes mapped to labels."""
    variable = f[group][name]
    values = variable[()].reshape(-1)
    if "flag_values" in variable.attrs:
        table = dict(zip(np.atleast_1d(variable.attrs["flag_values"]).tolist(),
                         text(variable.attrs["flag_meanings"]).split()))
        values = np.array([table[int(v)] for v in values], dtype=object)
    elif values.dtype == object:  # text (job_id): h5py gives bytes
        values = np.array([text(v) for v in values], dtype=object)
    assert values.size == n_rows, f"{group}/{name}: {values.size} values for {n_rows} rows"
    return values


def compare(label, got, want):
    if want.dtype == object:
        assert list(got.astype(str)) == list(want), f"{label}: labels differ"
    else:
        got = got.to_numpy(dtype=float)
        assert np.array_equal(got, want.astype(float), equal_nan=True), \
            f"{label}: {np.sum(~((got == want) | (np.isnan(got) & np.isnan(want))))} numbers differ"


def main(tailsweep, path, directory):
    os.makedirs(directory, exist_ok=True)
    checked = 0
    with h5py.File(path, "r") as f:
        for group, dims in DIMS.items():
            if group not in f:
                continue
            csv = os.path.join(directory, f"{group}.csv")
            done = subprocess.run([tailsweep, "export", path, "--group", group, "--format", "csv", "-o", csv],
                                  capture_output=True, text=True)
            assert done.returncode == 0, done.stderr
            table = pd.read_csv(csv, float_precision="round_trip")  # the default parser may round the last digit
            n_rows = int(np.prod([f[group][d].shape[0] for d in dims]))
            assert len(table) == n_rows, f"{group}: {len(table)} rows, expected {n_rows}"
            grid = np.meshgrid(*[f[group][d][()] for d in dims], indexing="ij")
            for d, values in zip(dims, grid):
                compare(f"{group}/{d}", table[d], values.reshape(-1))
            for name, variable in f[group].items():
                if name in dims or not isinstance(variable, h5py.Dataset) or dims_of(variable) != dims:
                    continue
                assert name in table, f"{group}: column {name} missing"
                compare(f"{group}/{name}", table[name], expected_column(f, group, name, n_rows))
                checked += 1
            if group != "designs" and "designs" in f:
                design = table["design"].to_numpy(dtype=int)
                for name, variable in f["designs"].items():
                    if name not in ("design",) and dims_of(variable) == ("design",) and name not in f[group]:
                        compare(f"{group}/{name} (joined)", table[name], variable[()][design])
                        checked += 1
        check_open_sweep(f, path)
    assert checked, f"{path}: nothing exported"
    print(f"{path}: {checked} columns equal to what h5py reads")
    return 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))

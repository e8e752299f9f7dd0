"""Reading tailsweep sweep files (docs/hdf5-layout.md) into xarray and pandas.

    import tailsweep_io as ts
    groups = ts.open_sweep("out/paper-forward.h5")   # {"transitions": Dataset, ...}
    cases = ts.transitions_table("out/paper-forward.h5")
    cases.groupby("objective").t_final.describe()

Enumerations are decoded from each variable's own `flag_values` and
`flag_meanings` attributes: in the Datasets of `open_sweep` into arrays of
labels, in the tables into ordered pandas Categoricals (their categories in
flag order). Variable names are taken from the file, so variables a newer
writer adds come along. Angles stay in degrees and every unit as stored
(each variable's `units` attribute).

The variables a tool reads by name are listed in its READS ({group:
(variable, ...)}; this module's own below): `require_variables` stops with a
message naming what a file lacks (a file of another layout, or a run without
them), and tests/tools/check_tool_reads.py checks every tool's READS against
the writer's record schema (`tailsweep schema --json`).
"""
import h5py
import numpy as np
import pandas as pd
import xarray as xr

GROUPS = ("provenance", "designs", "static", "transitions", "trajectories", "messages", "comparison", "sensitivities")
# The variables this module names (the tables' keys and joins); every other
# variable is taken from the file as it comes.
READS = {"designs": ("design", "design_id"), "static": ("design", "pitch", "airspeed"),
         "transitions": ("case", "design", "message_id"), "messages": ("text",), "comparison": ("case",),
         "trajectories": ("obs", "row_start", "row_size")}


class SweepError(Exception):
    """A file that is not a sweep file, or lacks what was asked of it; the
    message is one line naming the file and what is missing."""


def text(value):
    """An attribute or string element as str (h5py gives bytes for fixed-length text)."""
    return value.decode("utf-8") if isinstance(value, (bytes, np.bytes_)) else str(value)


def flags(attrs):
    """{code: label} of an enumeration's attributes, or None if it is not one."""
    if "flag_values" not in attrs or "flag_meanings" not in attrs:
        return None
    values = np.atleast_1d(np.asarray(attrs["flag_values"])).tolist()
    meanings = text(attrs["flag_meanings"]).split()
    return dict(zip((int(v) for v in values), meanings))


def groups_of(path):
    """The sweep groups present in `path`, in GROUPS order."""
    try:
        with h5py.File(path, "r") as f:
            return [g for g in GROUPS if g in f]
    except (OSError, FileNotFoundError) as error:
        raise SweepError(f"{path}: cannot be read as an HDF5 sweep file ({error.__class__.__name__}: "
                         f"{str(error).splitlines()[0] if str(error) else 'unreadable'})") from None


def require(path, *needed):
    """Raises SweepError unless every group in `needed` is in the file."""
    present = groups_of(path)
    missing = [g for g in needed if g not in present]
    if missing:
        have = " ".join("/" + g for g in present) or "no sweep group"
        raise SweepError(f"{path} has no {' or '.join('/' + g for g in missing)} group (it has {have})")


def merge_reads(*reads):
    """One READS of several: per group, every variable once, in first-seen order."""
    merged = {}
    for r in reads:
        for group, names in r.items():
            merged[group] = tuple(dict.fromkeys(merged.get(group, ()) + tuple(names)))
    return merged


# The [design, pitch, airspeed] variables of /static, which the files of
# boundary-only runs (/static :static_output "boundary") lack by design: the
# schema's "grid": true variables (tests/tools/check_tool_reads.py checks).
GRID = ("trimmed", "status", "alpha_out", "alpha_in", "elevon", "thrust", "flight_path", "residual", "iterations",
        "roots")


def missing(path, reads):
    """The '/group/variable' paths of `reads` that the file lacks (all of a
    group the file does not have); the grid variables of a boundary-only
    file are not missing, they are not part of it."""
    groups_of(path)
    with h5py.File(path, "r") as f:
        def lacks(group, name):
            if group not in f:
                return True
            if name in GRID and group == "static" and text(f[group].attrs.get("static_output", "grid")) == "boundary":
                return False
            return name not in f[group]
        return [f"/{group}/{name}" for group, names in reads.items() for name in names if lacks(group, name)]


def require_variables(path, reads):
    """Raises SweepError unless the file has every variable of `reads`."""
    absent = missing(path, reads)
    if absent:
        raise SweepError(f"{path} lacks {', '.join(absent)} (not a file of this layout, or a run without them)")


def root_attributes(path):
    """The root attributes (title, source, created, run_status, ...) as str."""
    groups_of(path)
    with h5py.File(path, "r") as f:
        return {key: text(value) for key, value in f.attrs.items()}


def open_group(path, group):
    """One group as an xarray Dataset, raw: integer codes kept, NaN where not run;
    SweepError if the group lacks a variable of READS."""
    require(path, group)
    require_variables(path, {group: READS.get(group, ())})
    return xr.open_dataset(path, group=group, engine="h5netcdf", mask_and_scale=False).load()


def decode_flags(dataset):
    """A copy of `dataset` whose enumerations hold their labels instead of codes
    (unknown codes as their number); attributes are kept."""
    out = dataset.copy()
    for name, variable in dataset.variables.items():
        table = flags(variable.attrs)
        if table is None:
            continue
        labels = np.vectorize(lambda c: table.get(int(c), str(int(c))), otypes=[object])(variable.values)
        out[name] = (variable.dims, labels, dict(variable.attrs))
    return out


def open_sweep(path):
    """{group name: xarray Dataset} of every sweep group in the file, flags decoded
    to their labels; the root attributes are on each Dataset's attrs."""
    root = root_attributes(path)
    result = {}
    for group in groups_of(path):
        dataset = decode_flags(open_group(path, group))
        dataset.attrs = {**root, **dataset.attrs}
        result[group] = dataset
    return result


def _table(dataset, dims):
    """The variables of `dataset` over exactly `dims` as a DataFrame, one row per
    index tuple, flags as ordered Categoricals."""
    names = [n for n, v in dataset.data_vars.items() if v.dims == tuple(dims)]
    frame = dataset[names].to_dataframe().reset_index() if names else \
        dataset[list(dims)].to_dataframe().reset_index()
    for name in names:
        table = flags(dataset[name].attrs)
        if table is not None:
            codes = frame[name].astype(int)
            labels = [table[c] for c in sorted(table)]
            frame[name] = pd.Categorical(codes.map(lambda c: table.get(c, str(c))),
                                         categories=labels + sorted({str(c) for c in codes if c not in table}),
                                         ordered=True)
    return frame


def designs_table(path):
    """One row per design: `design`, `design_id` and every swept parameter."""
    return _table(open_group(path, "designs"), ("design",))


def _join_designs(path, frame):
    if "designs" not in groups_of(path):
        return frame
    designs = designs_table(path)
    clash = [c for c in designs.columns if c in frame.columns and c != "design"]
    return frame.merge(designs.drop(columns=clash), on="design", how="left")


def transitions_table(path):
    """One row per transition case: every variable of /transitions over `case`
    (flags as labels), its `message` text, the /comparison variables where the
    file has them, and the case's design parameters joined on `design`."""
    cases = _table(open_group(path, "transitions"), ("case",))
    if "message_id" in cases:
        texts = [text(t) for t in open_group(path, "messages")["text"].values] \
            if "messages" in groups_of(path) else []
        cases["message"] = [texts[i] if 0 <= i < len(texts) else "" for i in cases["message_id"].astype(int)]
    if "comparison" in groups_of(path):
        comparison = _table(open_group(path, "comparison"), ("case",))
        cases = cases.merge(comparison.drop(columns=[c for c in comparison if c in cases and c != "case"]),
                            on="case", how="left")
    return _join_designs(path, cases)


def is_boundary_only(static):
    """Whether a /static Dataset is a boundary-only run's: the envelope
    without the [design, pitch, airspeed] grid (:static_output "boundary")."""
    return text(static.attrs.get("static_output", "grid")) == "boundary"


def static_table(path):
    """One row per grid point (design, pitch, airspeed): every per-point variable
    of /static (flags as labels), the row's v_min, v_max and intervals, and the
    design parameters. A boundary-only file has no grid: one row per pitch
    row (design, pitch) with its v_min, v_max and intervals."""
    static = open_group(path, "static")
    rows = _table(static, ("design", "pitch"))
    if is_boundary_only(static):
        return _join_designs(path, rows)
    points = _table(static, ("design", "pitch", "airspeed"))
    points = points.merge(rows, on=["design", "pitch"], how="left")
    return _join_designs(path, points)


def trajectory(path, case):
    """The samples of one case as a DataFrame (columns as in /trajectories)."""
    require(path, "trajectories")
    with h5py.File(path, "r") as f:
        t = f["trajectories"]
        start, size = int(t["row_start"][case]), int(t["row_size"][case])
        names = [n for n, v in t.items() if v.shape[:1] == t["obs"].shape and v.ndim == 1 and n != "obs"]
        return pd.DataFrame({n: t[n][start:start + size] for n in names})


def units(path, group):
    """{variable: units} of one group."""
    require(path, group)
    with h5py.File(path, "r") as f:
        return {n: text(v.attrs["units"]) for n, v in f[group].items() if "units" in v.attrs}


TABLES = {"transitions": transitions_table, "static": static_table, "designs": designs_table}

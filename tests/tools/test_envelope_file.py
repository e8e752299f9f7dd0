#!/usr/bin/python3
"""Checks that a tailsweep sweep file has the layout of docs/hdf5-layout.md
(groups /, /provenance, /designs, /static and, when the sweep has
transition cases, /transitions, /trajectories, /messages; with design
sensitivities, /sensitivities) and opens without
a custom reader in h5py, h5netcdf and xarray (and so pandas through
to_dataframe()).

    /usr/bin/python3 tests/tools/test_envelope_file.py TAILSWEEP OUT.h5 [unittest args]

The variables expected, with their types, dimensions, units, long names,
fills and flags, come from `TAILSWEEP schema --json`, the listing of the
writer's own tables. Asserts on layout, not on values, so that it passes on the synthetic file of
tests/outputs/write_synthetic_file.cpp and on a file from a real run alike.
Exits nonzero on failure.
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import h5py
import numpy as np
import xarray as xr

PATH = None  # set from argv in main

SCHEMA = None  # {group: [variable]} from `tailsweep schema --json`, set in main
GRID = ("design", "pitch", "airspeed")
RAGGED = ("interval", "boundary_point", "boundary_ring")
ORDER_FLAGS = h5py.h5p.CRT_ORDER_TRACKED | h5py.h5p.CRT_ORDER_INDEXED
GROUPS = ("/", "provenance", "designs", "static")
# Groups of the transition work, in creation order: present only in sweeps
# with transition cases (/comparison only where they have a static grid too).
TRANSITION_GROUPS = ("transitions", "trajectories", "messages", "comparison")
# Written last, only for specs that ask for design sensitivities.
SENSITIVITY_GROUP = "sensitivities"
PARAMETER = "{parameter}"  # the schema's name for the swept parameters of /designs
DTYPES = {"uint8": "u1", "int8": "i1", "int32": "i4", "int64": "i8", "float64": "f8"}


def load_schema(binary):
    listing = subprocess.run([binary, "schema", "--json"], check=True, capture_output=True, text=True).stdout
    return {group["name"]: group["variables"] for group in json.loads(listing)["groups"]}


def schema_variables(group, dims=None, coordinate=False):
    """{name: variable} of the schema's `group`: its data variables (or
    coordinates), those over exactly `dims` when given."""
    return {v["name"]: v for v in SCHEMA[group]
            if v["coordinate"] == coordinate and v["name"] != PARAMETER
            and (dims is None or tuple(v["dims"]) == tuple(dims))}


def boundary_only():
    """Whether the file is a boundary-only run's: /static holds the envelope
    without the grid variables (the schema's "grid": true ones)."""
    with h5py.File(PATH, "r") as f:
        return "static" in f and text(f["static"].attrs.get("static_output", "")) == "boundary"


def grid_sensitivities():
    """Whether the file has the grid derivatives of /sensitivities (the
    schema's "grid": true variables of that group)."""
    with h5py.File(PATH, "r") as f:
        return SENSITIVITY_GROUP in f and "d_thrust" in f[SENSITIVITY_GROUP]


def needs_grid(test):
    """Skips `test` (a method) on a boundary-only file, which has no grid."""
    def run(self):
        if boundary_only():
            self.skipTest("a boundary-only file: no [design, pitch, airspeed] grid")
        return test(self)
    run.__name__, run.__doc__ = test.__name__, test.__doc__
    return run


def flags(group, name):
    return next(v["flag_meanings"] for v in SCHEMA[group] if v["name"] == name)


def text(value):
    """An attribute as str: h5py gives bytes for fixed-length (NC_CHAR) text."""
    if isinstance(value, (bytes, np.bytes_)):
        return value.decode("utf-8")
    return str(value)


def links_in_creation_order(group):
    names = []
    group.id.links.iterate(lambda name: names.append(name.decode()), idx_type=h5py.h5.INDEX_CRT_ORDER)
    return names


def has_transitions():
    with h5py.File(PATH, "r") as f:
        return "transitions" in f


def variable_groups(file):
    """The groups holding variables: designs, static and those of the
    transition work and the sensitivities that the file has."""
    return ("designs", "static") + tuple(g for g in TRANSITION_GROUPS + (SENSITIVITY_GROUP,) if g in file)


def is_scale(dataset):
    return h5py.h5ds.is_scale(dataset.id)


def open_group(group, **kwargs):
    return xr.open_dataset(PATH, group=group, engine="h5netcdf", **kwargs)


class Hdf5Layout(unittest.TestCase):
    """What h5py sees: attributes, creation order, dimension scales, storage."""

    @classmethod
    def setUpClass(cls):
        cls.file = h5py.File(PATH, "r")

    @classmethod
    def tearDownClass(cls):
        cls.file.close()

    def datasets(self, group):
        return [(name, obj) for name, obj in self.file[group].items() if isinstance(obj, h5py.Dataset)]

    def test_root_attributes(self):
        attrs = self.file.attrs
        self.assertEqual(text(attrs["Conventions"]), "CF-1.8")
        self.assertIn(text(attrs["run_status"]), ("complete", "partial"))
        self.assertEqual(text(attrs["format_version"]), "1.0")
        for name in ("title", "source", "created"):
            self.assertIn(name, attrs)
        self.assertTrue(np.issubdtype(np.asarray(attrs["seed"]).dtype, np.integer))

    def test_groups_are_present_in_layout_order(self):
        names = links_in_creation_order(self.file)
        self.assertEqual([g for g in names if g in GROUPS[1:]], list(GROUPS[1:]))
        present = [g for g in names if g in TRANSITION_GROUPS]
        self.assertEqual(present, [g for g in TRANSITION_GROUPS if g in present])
        if "transitions" in names:
            self.assertIn("trajectories", names)
            self.assertIn("messages", names)

    def test_groups_and_datasets_track_creation_order(self):
        for group in GROUPS + variable_groups(self.file)[2:]:
            with self.subTest(group=group):
                gcpl = self.file[group].id.get_create_plist()
                self.assertEqual(gcpl.get_link_creation_order(), ORDER_FLAGS)
                self.assertEqual(gcpl.get_attr_creation_order(), ORDER_FLAGS)
            if group == "/":
                continue
            for name, dataset in self.datasets(group):
                with self.subTest(dataset=f"{group}/{name}"):
                    dcpl = dataset.id.get_create_plist()
                    self.assertTrue(dcpl.get_attr_creation_order() & h5py.h5p.CRT_ORDER_TRACKED)

    def test_every_axis_has_one_dimension_scale_of_its_own_group(self):
        for group in variable_groups(self.file):
            for name, dataset in self.datasets(group):
                with self.subTest(dataset=f"{group}/{name}"):
                    if is_scale(dataset):
                        self.assertEqual(dataset.ndim, 1)
                        continue
                    self.assertGreater(dataset.ndim, 0)
                    for axis, dim in enumerate(dataset.dims):
                        self.assertEqual(len(dim), 1, f"axis {axis}")
                        self.assertEqual(dim[0].parent.name, self.file[group].name)

    def test_coordinates_are_strictly_monotonic_without_fill_value(self):
        for group in variable_groups(self.file):
            for name, dataset in self.datasets(group):
                if not is_scale(dataset):
                    continue
                with self.subTest(coordinate=f"{group}/{name}"):
                    values = dataset[()]
                    if h5py.check_string_dtype(dataset.dtype) is not None:  # labels: distinct
                        self.assertEqual(len(set(values)), len(values))
                    elif values.size > 1:
                        steps = np.diff(values)
                        self.assertTrue(np.all(steps > 0) or np.all(steps < 0))
                    self.assertNotIn("_FillValue", dataset.attrs)

    def test_fill_value_attribute_matches_the_hdf5_fill_value(self):
        for group in variable_groups(self.file):
            for name, dataset in self.datasets(group):
                if "_FillValue" not in dataset.attrs:
                    continue
                with self.subTest(variable=f"{group}/{name}"):
                    attribute = np.asarray(dataset.attrs["_FillValue"])
                    self.assertEqual(attribute.dtype, dataset.dtype)
                    fill = np.asarray(dataset.fillvalue, dtype=dataset.dtype)
                    self.assertTrue(np.array_equal(attribute, fill, equal_nan=True))

    def test_arrays_are_chunked_and_compressed_within_the_chunk_bounds(self):
        for group in variable_groups(self.file):
            for name, dataset in self.datasets(group):
                with self.subTest(dataset=f"{group}/{name}"):
                    self.assertIsNotNone(dataset.chunks)
                    if h5py.check_string_dtype(dataset.dtype) is not None:
                        # netCDF-C refuses any filter on a variable-length type.
                        self.assertFalse(dataset.shuffle)
                        self.assertIsNone(dataset.compression)
                        continue
                    self.assertTrue(dataset.shuffle)
                    self.assertEqual(dataset.compression, "gzip")
                    self.assertIn(dataset.compression_opts, (1, 2, 3, 4))
                    chunk_bytes = int(np.prod(dataset.chunks)) * dataset.dtype.itemsize
                    self.assertLessEqual(chunk_bytes, 1 << 20)
                    # A chunk may be under 10 KiB only where it already spans every
                    # axis but the slowest (one design's whole slab).
                    chunks, shape = tuple(dataset.chunks), dataset.shape
                    one_slab = len(shape) >= 2 and chunks[1:] == shape[1:]
                    if chunks != shape and not one_slab:
                        self.assertGreaterEqual(chunk_bytes, 10 << 10)

    def test_static_output_says_whether_the_grid_is_there(self):
        if "static" not in self.file:
            self.skipTest("no /static")
        static = self.file["static"]
        output = text(static.attrs["static_output"])
        self.assertIn(output, ("grid", "boundary"))
        grid = [v["name"] for v in load_schema(sys.argv[1])["static"] if v["grid"]]
        self.assertEqual([n for n in grid if n in static], grid if output == "grid" else [])

    def test_groups_hold_exactly_the_schema_variables_in_its_order(self):
        for group in variable_groups(self.file):
            with self.subTest(group=group):
                expected = [v["name"] for v in SCHEMA[group] if v["name"] != PARAMETER]
                names = links_in_creation_order(self.file[group])
                if group == "designs":  # the swept parameters follow
                    names = names[:len(expected)]
                self.assertEqual(names, expected)

    def test_variables_have_the_schema_type_dimensions_units_fill_and_flags(self):
        for group in variable_groups(self.file):
            for v in SCHEMA[group]:
                names = [v["name"]]
                if v["name"] == PARAMETER:
                    names = links_in_creation_order(self.file[group])[len(SCHEMA[group]) - 1:]
                for name in names:
                    with self.subTest(variable=f"{group}/{name}"):
                        self.check_variable(self.file[group][name], v, parameter=v["name"] == PARAMETER)

    def check_variable(self, dataset, v, parameter):
        attrs = dataset.attrs
        if v["type"] == "text":
            self.assertIsNotNone(h5py.check_string_dtype(dataset.dtype))
            self.assertNotIn("units", attrs)
        else:
            self.assertEqual(dataset.dtype, np.dtype(DTYPES[v["type"]]))
            if not parameter:
                self.assertEqual(text(attrs["units"]), v["units"])
        if not parameter:
            self.assertEqual(text(attrs["long_name"]), v["long_name"])
        if v["coordinate"]:
            self.assertTrue(is_scale(dataset))
            self.assertEqual(v["dims"], [v["name"]])
        else:
            self.assertEqual([d[0].name.split("/")[-1] for d in dataset.dims], v["dims"])
        if v["fill"] is None:
            self.assertNotIn("_FillValue", attrs)
        elif v["fill"] == "NaN":
            self.assertTrue(np.isnan(attrs["_FillValue"]))
        else:
            self.assertEqual(attrs["_FillValue"], v["fill"])
        if v["flag_meanings"]:
            self.assertEqual(text(attrs["flag_meanings"]).split(), v["flag_meanings"])
            np.testing.assert_array_equal(attrs["flag_values"], np.arange(len(v["flag_meanings"])))
        else:
            self.assertNotIn("flag_meanings", attrs)
        if v["sample_dimension"]:
            self.assertEqual(text(attrs["sample_dimension"]), v["sample_dimension"])

    def test_large_texts_are_scalar_string_datasets(self):
        provenance = self.file["provenance"]
        for name in ("spec_json", "vehicle_json", "build", "host", "started", "finished"):
            with self.subTest(name=name):
                self.assertEqual(provenance[name].shape, ())
                self.assertIsNotNone(h5py.check_string_dtype(provenance[name].dtype))


class SensitivityGroup(unittest.TestCase):
    """/sensitivities: derivatives per vehicle parameter, ragged like /static's intervals."""

    def setUp(self):
        with h5py.File(PATH, "r") as f:
            if SENSITIVITY_GROUP not in f:
                self.skipTest("the file has no design sensitivities")

    def test_interval_derivatives_follow_the_static_intervals_per_parameter(self):
        with open_group(SENSITIVITY_GROUP) as ds, open_group("static") as static:
            grid = {"design", "pitch", "airspeed"} if grid_sensitivities() else set()
            self.assertEqual(set(ds.dims),
                             {"parameter", "interval", "case", "sobol_output", "sobol_parameter", "bound"} | grid)
            self.assertEqual(ds.dims["interval"], static.dims["interval"])
            if has_transitions():
                with open_group("transitions") as cases:
                    self.assertEqual(ds.dims["case"], cases.dims["case"])
                    # Cases that did not converge have no derivatives.
                    failed = cases["status"].values != flags("transitions", "status").index("converged")
                    self.assertTrue(np.all(np.isnan(ds["d_t_final"].values[failed])))
                    self.assertTrue(np.all(ds["sensitivity_valid"].values[failed] == 0))
            self.assertEqual(len(ds["parameter_units"]), ds.dims["parameter"])
            for name, v in schema_variables(SENSITIVITY_GROUP).items():
                if v["type"] == "text":
                    continue
                with self.subTest(variable=name):
                    self.assertEqual(ds[name].dims, tuple(v["dims"]))
                    self.assertEqual(ds[name].attrs["units"], v["units"])
            # An end clipped to the airspeed axis has no derivative; every other has one.
            axis = static["airspeed"].values
            for end in ("lo", "hi"):
                clipped = np.isin(static[f"interval_{end}"].values, [axis.min(), axis.max()])
                d = ds[f"d_interval_{end}"].values
                self.assertTrue(np.all(np.isnan(d[clipped])))
                self.assertTrue(np.all(np.isfinite(d[~clipped])))
            table = ds[["d_interval_lo", "d_interval_hi"]].to_dataframe()
            self.assertEqual(list(table.index.names), ["interval", "parameter"])


class GridSensitivities(unittest.TestCase):
    """/sensitivities' grid derivatives: at every trimmed point of /static, none elsewhere."""

    def setUp(self):
        if not grid_sensitivities():
            self.skipTest("the file has no grid derivatives")

    def test_every_trimmed_point_and_only_those_have_derivatives(self):
        with open_group(SENSITIVITY_GROUP) as ds, open_group("static") as static:
            for axis in ("design", "pitch", "airspeed"):
                np.testing.assert_array_equal(ds[axis].values, static[axis].values)
            trimmed = static["status"].values == flags("static", "status").index("trimmed")
            self.assertGreater(trimmed.sum(), 0)
            # In hover (V = 0) alpha_out is undefined and dR/dy singular: NaN.
            moving = trimmed & (static["airspeed"].values > 0)[None, None, :]
            for name in ("d_alpha_out", "d_elevon", "d_thrust"):
                with self.subTest(variable=name):
                    d = ds[name].values
                    self.assertEqual(d.shape, trimmed.shape + (ds.dims["parameter"],))
                    self.assertTrue(np.all(np.isfinite(d[moving])))
                    self.assertTrue(np.all(np.isnan(d[~trimmed])))
            # Parameters outside the trim equations move no trim.
            symbols = [text(p) for p in ds["parameter"].values]
            for p in set(symbols) & {"Iyy", "Cmq", "w_T", "w_de", "tau"}:
                self.assertTrue(np.all(ds["d_thrust"].values[..., symbols.index(p)][moving] == 0))


class SobolIndices(unittest.TestCase):
    """/sensitivities' Sobol indices of a Saltelli design: Jansen's estimators
    recomputed here from the file's own results, failed designs counted."""

    def setUp(self):
        with h5py.File(PATH, "r") as f:
            if SENSITIVITY_GROUP not in f or f[SENSITIVITY_GROUP]["sobol_output"].size == 0:
                self.skipTest("the file has no Sobol indices")

    def outputs(self):
        """{output: value per design} from /static and /transitions, NaN where a design has none."""
        out = {}
        with open_group("static") as static:
            if "v_min" in static:
                for pitch in (-45, -90):
                    row = int(np.flatnonzero(np.isclose(static["pitch"].values, pitch))[0])
                    width = static["v_max"].values[:, row] - static["v_min"].values[:, row]
                    out[f"corridor_width_m{-pitch}"] = width
        if has_transitions():
            with open_group("transitions") as cases:
                j1 = flags("transitions", "objective").index("forward_J1")
                first = cases["objective"].values == j1
                converged = cases["status"].values == flags("transitions", "status").index("converged")
                design = cases["design"].values[first]
                # The first forward J1 group: one case per design, in design order.
                per_design = np.flatnonzero(first)[np.unique(design, return_index=True)[1]]
                for name, variable in (("t_final", "t_final"), ("dh_max_loss", "dh_max_loss")):
                    values = np.where(converged, cases[variable].values, np.nan)
                    out[f"forward_J1_{name}"] = values[per_design]
        return out

    def test_indices_are_jansens_estimators_of_the_files_results(self):
        with open_group(SENSITIVITY_GROUP) as ds:
            names = [text(n) for n in ds["sobol_output"].values]
            k = ds.dims["sobol_parameter"]
            results = self.outputs()
            self.assertEqual(sorted(names), sorted(results))
            for o, name in enumerate(names):
                with self.subTest(output=name):
                    y = results[name]
                    n = len(y) // (k + 2)
                    self.assertEqual(len(y), n * (k + 2))
                    blocks = y.reshape(k + 2, n)
                    used = ~np.any(np.isnan(blocks), axis=0)
                    self.assertEqual(ds["sobol_rows_used"].values[o], used.sum())
                    self.assertEqual(ds["sobol_failed_designs"].values[o], np.isnan(y).sum())
                    a, b = blocks[0, used], blocks[1, used]
                    v = np.var(np.concatenate([a, b]), ddof=1)
                    for i in range(k):
                        ab = blocks[2 + i, used]
                        first = (v - np.mean((b - ab) ** 2) / 2) / v
                        total = np.mean((a - ab) ** 2) / 2 / v
                        np.testing.assert_allclose(ds["sobol_first"].values[o, i], first, rtol=1e-9, atol=1e-12)
                        np.testing.assert_allclose(ds["sobol_total"].values[o, i], total, rtol=1e-9, atol=1e-12)
                        for index in ("first", "total"):
                            lo, hi = ds[f"sobol_{index}_ci"].values[o, i]
                            if v == 0:  # a constant output has no indices, nor intervals
                                self.assertTrue(np.isnan(lo) and np.isnan(hi))
                            else:
                                self.assertLessEqual(lo, hi)
            self.assertEqual([text(b) for b in ds["bound"].values], ["lower", "upper"])


class ComparisonGroup(unittest.TestCase):
    """/comparison: static versus dynamic, one row per transition case."""

    def setUp(self):
        with h5py.File(PATH, "r") as f:
            if "comparison" not in f:
                self.skipTest("the file has no static-versus-dynamic comparison")

    def test_comparison_rows_match_the_cases_with_units(self):
        with open_group("comparison") as cmp, open_group("transitions") as t:
            self.assertEqual(cmp.dims["case"], t.dims["case"])
            for name, v in schema_variables("comparison").items():
                self.assertEqual(cmp[name].attrs["units"], v["units"])
            frac = cmp.outside_fraction.values
            # A case that failed before it had a trajectory has no comparison (NaN).
            converged = t["status"].values == flags("transitions", "status").index("converged")
            self.assertTrue(np.all(np.isfinite(frac[converged])))
            frac = frac[np.isfinite(frac)]
            self.assertTrue(np.all((frac >= 0) & (frac <= 1)))
            # Inside at the end means no distance to the envelope there.
            inside = cmp.end_inside.values == 1
            np.testing.assert_array_equal(cmp.end_distance.values[inside], 0.0)
            self.assertTrue(np.all(~(cmp.end_distance.values[~inside] <= 0)))


class TransitionGroups(unittest.TestCase):
    """/transitions, /trajectories, /messages through h5netcdf, xarray and pandas."""

    def setUp(self):
        if not has_transitions():
            self.skipTest("the file has no transition cases")

    def test_transitions_convert_to_a_dataframe_of_one_row_per_case(self):
        with open_group("transitions") as ds:
            self.assertEqual(set(ds.dims), {"case", "interval"})
            np.testing.assert_array_equal(ds["case"].values, np.arange(ds.dims["case"]))
            np.testing.assert_array_equal(ds["interval"].values, np.arange(ds.dims["interval"]))
            per_case = schema_variables("transitions", ("case",))
            commands = schema_variables("transitions", ("case", "interval"))
            self.assertTrue(per_case and commands)
            for name, v in {**per_case, **commands}.items():
                with self.subTest(variable=name):
                    self.assertEqual(ds[name].dims, tuple(v["dims"]))
                    if v["type"] != "text":  # texts have no units
                        self.assertEqual(ds[name].attrs["units"], v["units"])
                    self.assertIn("long_name", ds[name].attrs)
            cases = ds.drop_dims("interval").to_dataframe()
            self.assertEqual(list(cases.index.names), ["case"])
            self.assertEqual(len(cases), ds.dims["case"])
            for name in per_case:
                self.assertIn(name, cases.columns)
            commands = ds[list(commands)].to_dataframe()
            self.assertEqual(list(commands.index.names), ["case", "interval"])
            self.assertEqual(len(commands), ds.dims["case"] * ds.dims["interval"])

    def test_transition_enumerations_decode_to_their_meanings(self):
        with open_group("transitions", mask_and_scale=False) as raw:
            status = raw["status"]
            self.assertEqual(status.attrs["flag_meanings"].split(), flags("transitions", "status"))
            # The seeded starts of a seed group (docs/model.md section 6) are kinds of their own.
            self.assertEqual(raw["best_start"].attrs["flag_meanings"].split()[-2:], ["sibling", "neighbour"])
            for name in (n for n, v in schema_variables("transitions").items() if v["flag_meanings"]):
                with self.subTest(variable=name):
                    values = np.asarray(raw[name].attrs["flag_values"])
                    meanings = raw[name].attrs["flag_meanings"].split()
                    self.assertEqual(len(values), len(meanings))
                    self.assertTrue(np.isin(raw[name].values, values).all())

    def test_trajectories_are_a_contiguous_ragged_array_with_readable_slices(self):
        with open_group("trajectories") as ds, open_group("transitions") as cases, \
                xr.open_dataset(PATH, engine="h5netcdf") as root:
            # CF tools read featureType at file level only.
            self.assertEqual(root.attrs["featureType"], "trajectory")
            self.assertNotIn("featureType", ds.attrs)
            self.assertEqual(ds["case"].attrs["cf_role"], "trajectory_id")
            self.assertEqual(set(ds.dims), {"case", "obs"})
            self.assertEqual(ds.dims["case"], cases.dims["case"])
            np.testing.assert_array_equal(ds["obs"].values, np.arange(ds.dims["obs"]))
            rows = ds["row_size"]
            self.assertEqual(rows.attrs["sample_dimension"], "obs")
            sizes = rows.values.astype(np.int64)
            self.assertEqual(sizes.sum(), ds.dims["obs"])
            starts = np.concatenate([[0], np.cumsum(sizes)[:-1]])
            np.testing.assert_array_equal(ds["row_start"].values, starts)
            samples = schema_variables("trajectories", ("obs",))
            self.assertIn("time", samples)
            for name, v in samples.items():
                with self.subTest(variable=name):
                    self.assertEqual(ds[name].dims, ("obs",))
                    self.assertEqual(ds[name].attrs["units"], v["units"])
            time = ds["time"].values
            h = ds["h"].values
            z = ds["z"].values
            for case, (start, size) in enumerate(zip(starts, sizes)):
                if size == 0:
                    continue
                with self.subTest(case=case):
                    samples = ds.isel(obs=slice(start, start + size)).drop_dims("case").to_dataframe()
                    self.assertEqual(len(samples), size)
                    self.assertTrue(np.all(np.diff(time[start:start + size]) >= 0))
                    np.testing.assert_allclose(h[start:start + size], -z[start:start + size])

    def test_messages_are_distinct_texts_that_cases_point_at(self):
        with open_group("messages") as messages, open_group("transitions") as cases:
            self.assertEqual(set(messages.dims), {"message"})
            texts = [str(t) for t in messages["text"].values]
            np.testing.assert_array_equal(messages["message"].values, np.arange(len(texts)))
            self.assertEqual(len(set(texts)), len(texts))
            self.assertTrue(all(texts))
            ids = cases["message_id"].values
            self.assertTrue(np.all((ids >= -1) & (ids < len(texts))))


class XarrayAccess(unittest.TestCase):
    """What a downstream user sees through h5netcdf, xarray and pandas."""

    def test_static_group_has_its_dimensions_coordinates_and_units(self):
        with open_group("static") as ds, h5py.File(PATH, "r") as f:
            self.assertEqual(set(ds.dims), set(GRID) | set(RAGGED))
            for name, v in schema_variables("static", coordinate=True).items():
                with self.subTest(coordinate=name):
                    self.assertIn(name, ds.coords)
                    np.testing.assert_array_equal(ds[name].values, f["static"][name][()])
                    self.assertEqual(ds[name].attrs["units"], v["units"])
            for name, v in schema_variables("static").items():
                with self.subTest(variable=name):
                    self.assertEqual(ds[name].dims, tuple(v["dims"]))
                    if v["type"] != "text":  # texts have no units
                        self.assertEqual(ds[name].attrs["units"], v["units"])
                    self.assertIn("long_name", ds[name].attrs)
            np.testing.assert_array_equal(ds["boundary_point"].values, np.arange(ds.dims["boundary_point"]))

    @needs_grid
    def test_float_variables_are_nan_where_no_trim_was_run(self):
        with open_group("static") as ds, open_group("static", mask_and_scale=False) as raw:
            not_run = raw["status"].values == 0
            for name, v in schema_variables("static").items():
                if v["type"] != "float64":
                    continue
                with self.subTest(variable=name):
                    self.assertTrue(np.isnan(raw[name].attrs["_FillValue"]))
                    if tuple(v["dims"]) == GRID:
                        self.assertTrue(np.all(np.isnan(ds[name].values[not_run])))
            # a pitch row without a trim has no v_min / v_max
            no_trim_row = raw["intervals"].values == 0
            self.assertTrue(np.all(np.isnan(ds["v_min"].values[no_trim_row])))
            self.assertTrue(np.all(np.isnan(ds["v_max"].values[no_trim_row])))

    @needs_grid
    def test_status_flags_decode_to_their_meanings(self):
        with open_group("static", mask_and_scale=False) as raw:
            status = raw["status"]
            values = np.asarray(status.attrs["flag_values"])
            meanings = status.attrs["flag_meanings"].split()
            self.assertEqual(meanings, flags("static", "status"))
            np.testing.assert_array_equal(values, np.arange(len(meanings)))
            self.assertTrue(np.isin(status.values, values).all())
            decoded = np.asarray(meanings)[np.searchsorted(values, status.values)]
            np.testing.assert_array_equal(decoded == "trimmed", raw["trimmed"].values == 1)

    @needs_grid
    def test_static_grid_converts_to_a_dataframe(self):
        with open_group("static") as ds:
            grid = ds.drop_dims(list(RAGGED)).to_dataframe()
            self.assertEqual(list(grid.index.names), list(GRID))
            self.assertEqual(len(grid), ds.dims["design"] * ds.dims["pitch"] * ds.dims["airspeed"])
            for name in ("thrust", "alpha_out", "status", "v_min"):
                self.assertIn(name, grid.columns)
            boundary = ds[["boundary_pitch", "boundary_airspeed"]].to_dataframe()
            self.assertEqual(len(boundary), ds.dims["boundary_point"])

    def test_boundary_is_a_contiguous_ragged_array_of_closed_rings(self):
        with open_group("static") as ds:
            rows = ds["boundary_row_size"]
            # Not a CF ragged array declaration: that needs a featureType of its own.
            self.assertNotIn("sample_dimension", rows.attrs)
            sizes = rows.values.astype(int)
            self.assertEqual(sizes.sum(), ds.dims["boundary_point"])
            pitch = ds["boundary_pitch"].values
            airspeed = ds["boundary_airspeed"].values
            # The rings of the designs, in design order, each closed.
            ring_sizes = ds["boundary_ring_size"].values.astype(int)
            owners = ds["boundary_ring_design"].values
            self.assertEqual(ring_sizes.sum(), ds.dims["boundary_point"])
            self.assertTrue(np.all(np.diff(owners) >= 0))
            for design, size in enumerate(sizes):
                self.assertEqual(ring_sizes[owners == design].sum(), size)
            for start, size in zip(np.concatenate([[0], np.cumsum(ring_sizes)[:-1]]), ring_sizes):
                self.assertEqual((pitch[start], airspeed[start]), (pitch[start + size - 1], airspeed[start + size - 1]))

    def test_intervals_are_a_ragged_array_by_pitch_row(self):
        with open_group("static") as ds:
            counts = ds["intervals"]
            # A contiguous ragged layout, not declared: a second featureType.
            self.assertNotIn("sample_dimension", counts.attrs)
            n = counts.values.astype(int)
            self.assertEqual(n.sum(), ds.dims["interval"])
            lo, hi = ds["interval_lo"].values, ds["interval_hi"].values
            self.assertTrue(np.all(lo <= hi))
            ends = np.concatenate([[0], np.cumsum(n.reshape(-1))])
            v_min, v_max = ds["v_min"].values.reshape(-1), ds["v_max"].values.reshape(-1)
            for row in np.flatnonzero(n.reshape(-1)):
                a, b = ends[row], ends[row + 1]
                self.assertEqual(lo[a], v_min[row])
                self.assertEqual(hi[b - 1], v_max[row])
                self.assertTrue(np.all(lo[a + 1:b] > hi[a:b - 1]))

    def test_designs_group_describes_every_design(self):
        with open_group("designs") as designs, open_group("static") as static:
            self.assertEqual(set(designs.dims), {"design"})
            self.assertEqual(designs.dims["design"], static.dims["design"])
            np.testing.assert_array_equal(designs["design"].values, static["design"].values)
            np.testing.assert_array_equal(designs["design_id"].values, designs["design"].values)
            for name, variable in designs.variables.items():
                with self.subTest(variable=name):
                    self.assertIn("units", variable.attrs)
                    self.assertIn("long_name", variable.attrs)

    def test_provenance_group_holds_texts_and_counts(self):
        with open_group("provenance", decode_timedelta=False) as ds:
            for name in ("spec_json", "vehicle_json", "build", "host", "started", "finished"):
                with self.subTest(name=name):
                    self.assertIsInstance(ds[name].values.item(), str)
            for name in ("threads", "ranks", "wall_s"):
                with self.subTest(name=name):
                    self.assertEqual(ds[name].dims, ())
                    self.assertIn("units", ds[name].attrs)
            self.assertEqual(ds["wall_s"].attrs["units"], "s")
            for name in ds.data_vars:
                if name.startswith("jobs_"):
                    self.assertTrue(np.issubdtype(ds[name].dtype, np.integer))

    def test_root_attributes_read_as_text(self):
        with xr.open_dataset(PATH, engine="h5netcdf") as root:
            self.assertEqual(root.attrs["Conventions"], "CF-1.8")
            self.assertIn(root.attrs["run_status"], ("complete", "partial"))
            self.assertIn("Transition characteristics for a small tail-sitter", root.attrs["references"])
            self.assertIn(root.attrs["source"], root.attrs["history"])

    def test_status_flags_stay_integers_in_xarray(self):
        # No _FillValue on status: 0 is the flag not_run, and a _FillValue
        # makes xarray decode the int8 flags to float with NaN.
        for group in ("static", "transitions"):
            if group not in h5py.File(PATH, "r") or (group == "static" and boundary_only()):
                continue
            with self.subTest(group=group), open_group(group) as ds:
                self.assertNotIn("_FillValue", ds["status"].encoding)
                self.assertEqual(ds["status"].dtype, np.int8)


class NetcdfTools(unittest.TestCase):
    """netCDF-C and xarray copy the file: no filter on a variable-length
    string, every group a valid netCDF-4 group."""

    def test_nccopy_copies_the_file(self):
        nccopy = shutil.which("nccopy")
        self.assertIsNotNone(nccopy, "nccopy (Debian's netcdf-bin) is not installed")
        with tempfile.TemporaryDirectory() as tmp:
            copy = os.path.join(tmp, "copy.nc")
            done = subprocess.run([nccopy, PATH, copy], capture_output=True, text=True)
            self.assertEqual(done.returncode, 0, done.stderr)
            self.assertGreater(os.path.getsize(copy), 0)

    def test_xarray_writes_every_group_back_to_netcdf(self):
        with h5py.File(PATH, "r") as f:
            groups = [name for name in f if isinstance(f[name], h5py.Group)]
        with tempfile.TemporaryDirectory() as tmp:
            for group in groups:
                with self.subTest(group=group), open_group(group) as ds:
                    ds.to_netcdf(os.path.join(tmp, group + ".nc"), engine="h5netcdf")


def main():
    global PATH, SCHEMA
    if len(sys.argv) < 3:
        sys.exit(f"usage: {sys.argv[0]} TAILSWEEP FILE.h5 [unittest arguments]")
    SCHEMA = load_schema(sys.argv[1])
    PATH = sys.argv[2]
    if boundary_only():  # the file holds the schema's /static without its grid variables
        SCHEMA["static"] = [v for v in SCHEMA["static"] if not v["grid"]]
    if not grid_sensitivities():  # no sensitivities.grid: /sensitivities without its grid variables
        SCHEMA["sensitivities"] = [v for v in SCHEMA["sensitivities"] if not v["grid"]]
    unittest.main(argv=[sys.argv[0]] + sys.argv[3:], verbosity=2)


if __name__ == "__main__":
    main()

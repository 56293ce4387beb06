#!/usr/bin/python3
"""Checks that an HDF5 file follows the FloatSweep results layout (the product's contract).

Usage: /usr/bin/python3 tests/cli/h5py_layout_check.py OUT.h5

Exits 0 if the layout is right; otherwise prints every problem found and exits 1
(2 if the file cannot be opened at all). It reads the file with h5py, as users will.
"""

import json
import re
import sys

import h5py
import numpy as np

FORMAT = "floatsweep-results"
VERSION = 1
ISO_UTC = re.compile(r"^\d{4}-\d{2}-\d{2}T\d{2}:\d{2}:\d{2}(\.\d+)?Z$")
STAT_UNITS = {  # dataset -> its units; None means "the channel's units"
    "mean": None, "std": None, "min": None, "max": None,
    "skewness": "1", "kurtosis": "1", "zero_upcrossing_period": "s", "samples": "1",
}


def as_text(value):
    """An attribute or string element as str (h5py gives str for variable-length strings,
    bytes for fixed-length ones)."""
    if isinstance(value, (bytes, np.bytes_)):
        return value.decode("utf-8")
    return value


def density_units(units):
    if units in ("", "1"):
        return "s/rad"
    if any(c in units for c in " /*^."):
        return "(%s)^2 s/rad" % units
    return units + "^2 s/rad"


class Checker:
    def __init__(self, f):
        self.f = f
        self.problems = []

    def fail(self, where, message):
        self.problems.append("%s: %s" % (where, message))

    def string_attr(self, obj, name):
        """The attribute as str, or None (recording the problem) if missing or not a string."""
        if name not in obj.attrs:
            self.fail(obj.name, "missing attribute '%s'" % name)
            return None
        value = as_text(obj.attrs[name])
        if not isinstance(value, str):
            self.fail(obj.name, "attribute '%s' is not a string: %r" % (name, value))
            return None
        return value

    def expect_units(self, ds, expected):
        units = self.string_attr(ds, "units")
        if units is not None and expected is not None and units != expected:
            self.fail(ds.name, "units %r, expected %r" % (units, expected))
        return units

    def check_root(self):
        attrs = self.f.attrs
        if as_text(attrs.get("format")) != FORMAT:
            self.fail("/", "format attribute is %r, expected %r" % (attrs.get("format"), FORMAT))
        version = attrs.get("version")
        if not (isinstance(version, (int, np.integer)) and int(version) == VERSION):
            self.fail("/", "version attribute is %r, expected integer %d" % (version, VERSION))
        self.string_attr(self.f, "program_version")
        created = self.string_attr(self.f, "created")
        if created is not None and not ISO_UTC.match(created):
            self.fail("/", "created %r is not ISO 8601 UTC" % created)

    def check_every_dataset_has_units(self):
        def visit(name, obj):
            if isinstance(obj, h5py.Dataset) and "units" not in obj.attrs:
                self.fail(obj.name, "dataset has no 'units' attribute")
        self.f.visititems(visit)

    def check_campaign(self):
        if "campaign" not in self.f or "cases" not in self.f:
            self.fail("/", "missing group /campaign or /cases")
            return
        columns = {}
        for name in ("id", "status"):
            ds = self.f["campaign"].get(name)
            if not isinstance(ds, h5py.Dataset) or ds.ndim != 1 or ds.dtype.kind not in "OS":
                self.fail("/campaign/" + name, "missing or not a 1-D string dataset")
                return
            self.expect_units(ds, "")
            columns[name] = [as_text(v) for v in ds[()]]
        if len(columns["id"]) != len(columns["status"]):
            self.fail("/campaign", "id and status differ in length")
        if sorted(columns["id"]) != sorted(self.f["cases"].keys()):
            self.fail("/campaign/id", "ids %r do not match /cases %r"
                      % (columns["id"], sorted(self.f["cases"].keys())))
        for case_id, status in zip(columns["id"], columns["status"]):
            case = self.f["cases"].get(case_id)
            if case is not None and as_text(case.attrs.get("status")) != status:
                self.fail("/campaign/status", "case %s is %r here but %r in its group"
                          % (case_id, status, case.attrs.get("status")))

    def check_case(self, case):
        status = self.string_attr(case, "status")
        if status not in (None, "done", "failed"):
            self.fail(case.name, "status %r is neither 'done' nor 'failed'" % status)
        error = self.string_attr(case, "error")
        if status == "done" and error:
            self.fail(case.name, "done but error is %r" % error)
        if status == "failed" and error == "":
            self.fail(case.name, "failed without an error message")
        wall = case.attrs.get("wall_time_s")
        if not isinstance(wall, (float, np.floating)):
            self.fail(case.name, "wall_time_s %r is not a double" % (wall,))
        parameters = self.string_attr(case, "parameters")
        if parameters is not None:
            try:
                if not isinstance(json.loads(parameters), dict):
                    self.fail(case.name, "parameters is not a JSON object")
            except ValueError as e:
                self.fail(case.name, "parameters is not JSON: %s" % e)

        inp = case.get("input")
        if not isinstance(inp, h5py.Dataset) or inp.shape != () or inp.dtype.kind not in "OS":
            self.fail(case.name, "missing scalar string dataset 'input'")
        else:
            self.expect_units(inp, "")

        time = case.get("time")
        if time is None:
            if status == "done":
                self.fail(case.name, "done case without 'time'")
        else:
            self.check_time(time)
        self.check_time_series(case, time)
        units = self.check_statistics(case)
        self.check_spectra(case, units)

    def check_time(self, time):
        if time.ndim != 1 or time.dtype != np.float64:
            self.fail(time.name, "time must be 1-D float64, is %s %s" % (time.shape, time.dtype))
        self.expect_units(time, "s")
        if as_text(time.attrs.get("CLASS")) != "DIMENSION_SCALE" or not h5py.h5ds.is_scale(time.id):
            self.fail(time.name, "time is not a dimension scale")
        if as_text(time.attrs.get("NAME")) != "time":
            self.fail(time.name, "dimension scale name is %r, expected 'time'" % time.attrs.get("NAME"))
        if time.size > 1 and not np.all(np.diff(time[()]) > 0):
            self.fail(time.name, "time is not strictly increasing")

    def check_time_series(self, case, time):
        """Every dataset of the case outside statistics/ and spectra/ other than input, time."""
        series = []

        def visit(name, obj):
            top = name.split("/")[0]
            if not isinstance(obj, h5py.Dataset) or top in ("statistics", "spectra", "post") \
                    or name in ("input", "time"):
                return
            # coordinates: the time linked into each group, dof, node (docs/usage.md)
            if not h5py.h5ds.is_scale(obj.id):
                series.append(obj)
        case.visititems(visit)
        if series and time is None:
            self.fail(case.name, "has time series but no 'time'")
        for ds in series:
            if ds.ndim not in (1, 2) or ds.dtype != np.float64:
                self.fail(ds.name, "time series must be 1-D or 2-D float64, is %s %s"
                          % (ds.shape, ds.dtype))
                continue
            if time is not None and ds.shape[0] != time.shape[0]:
                self.fail(ds.name, "%d rows but time has %d" % (ds.shape[0], time.shape[0]))
            ncols = 1 if ds.ndim == 1 else ds.shape[1]
            columns = self.string_attr(ds, "columns")
            if columns is not None and len(columns.split(", ")) != ncols:
                self.fail(ds.name, "columns %r do not name %d columns" % (columns, ncols))
            units = self.expect_units(ds, None)
            if units is not None and len(units.split(", ")) not in (1, ncols):
                self.fail(ds.name, "units %r neither one unit nor one per column" % units)
            if ds.ndim == 2 and ncols == 1:
                self.fail(ds.name, "a one-column dataset must be 1-D")
            scales = list(ds.dims[0].values()) if time is not None else []
            if time is not None and not any(s == time for s in scales):
                self.fail(ds.name, "time scale not attached to dimension 0")
            if time is not None and ds.parent.get("time") != time:
                self.fail(ds.name, "its group does not link the case's time (for xarray)")
            if ds.ndim == 2 and len(ds.dims[1]) != 1:
                self.fail(ds.name, "no coordinate along its columns")
            elif ds.ndim == 2:
                coordinate = ds.dims[1][0]
                if coordinate.shape != (ncols,) or "units" not in coordinate.attrs:
                    self.fail(ds.name, "column coordinate %s of shape %s (or no units)"
                              % (coordinate.name, coordinate.shape))

    def check_statistics(self, case):
        """Checks statistics/<channel>/; returns {channel: units}."""
        units_of = {}
        stats = case.get("statistics")
        if stats is None:
            if as_text(case.attrs.get("status")) == "done":
                self.fail(case.name, "done case without statistics")
            return units_of

        def visit(name, obj):
            if not (isinstance(obj, h5py.Group) and isinstance(obj.get("mean"), h5py.Dataset)):
                return
            units = self.string_attr(obj, "units")
            units_of[name] = units
            for ds_name, expected in STAT_UNITS.items():
                ds = obj.get(ds_name)
                if not isinstance(ds, h5py.Dataset) or ds.shape != ():
                    self.fail(obj.name, "missing scalar dataset '%s'" % ds_name)
                    continue
                kind = "i" if ds_name == "samples" else "f"
                if ds.dtype.kind != kind:
                    self.fail(ds.name, "dtype %s, expected kind %r" % (ds.dtype, kind))
                self.expect_units(ds, units if expected is None else expected)
            std = obj.get("std")
            if isinstance(std, h5py.Dataset) and std.shape == () and std[()] < 0:
                self.fail(obj.name, "negative std")
        stats.visititems(visit)
        if not units_of and as_text(case.attrs.get("status")) == "done":
            self.fail(stats.name, "no channels")
        return units_of

    def check_spectra(self, case, units_of):
        spectra = case.get("spectra")
        if spectra is None:
            return

        def visit(name, obj):
            if not (isinstance(obj, h5py.Group) and "frequency" in obj):
                return
            frequency, density = obj.get("frequency"), obj.get("density")
            if not all(isinstance(d, h5py.Dataset) and d.ndim == 1 for d in (frequency, density)):
                self.fail(obj.name, "frequency and density must be 1-D datasets")
                return
            if frequency.shape != density.shape:
                self.fail(obj.name, "frequency %s and density %s differ" % (frequency.shape,
                                                                             density.shape))
            self.expect_units(frequency, "rad/s")
            channel_units = units_of.get(name)
            if channel_units is None:
                self.fail(obj.name, "spectrum of a channel without statistics")
            self.expect_units(density, None if channel_units is None else density_units(channel_units))
        spectra.visititems(visit)

    def run(self):
        self.check_root()
        self.check_every_dataset_has_units()
        self.check_campaign()
        for case in self.f.get("cases", {}).values():
            if isinstance(case, h5py.Group):
                self.check_case(case)
            else:
                self.fail(case.name, "not a group")
        return self.problems


def main(argv):
    if len(argv) != 2:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    try:
        f = h5py.File(argv[1], "r")
    except OSError as e:
        print("%s: cannot open: %s" % (argv[1], e), file=sys.stderr)
        return 2
    with f:
        problems = Checker(f).run()
        n_cases = len(f["cases"]) if "cases" in f else 0
    if problems:
        for p in problems:
            print("%s: %s" % (argv[1], p), file=sys.stderr)
        print("%s: %d layout problem(s)" % (argv[1], len(problems)), file=sys.stderr)
        return 1
    print("%s: layout OK (%d cases)" % (argv[1], n_cases))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

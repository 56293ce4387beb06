#!/usr/bin/python3
"""Every group of a results file opens with xarray (engine h5netcdf), as a user would try.

Usage: /usr/bin/python3 tests/cli/xarray_open_test.py PATH/TO/floatsweep

Opens, with `xarray.open_dataset(FILE, engine="h5netcdf", group=G)`, every group G of:
a single run of the tandem (bodies, connections) after `post fatigue` and `post extremes`;
the line example (line ends, output nodes, the shape); a decay and an offset test (tables,
the offset's columns in groups below it); a two-case campaign after `post fatigue` and
`post extremes`: its index (/campaign, /campaign/statistics, /campaign/post) and each case
file OUT.h5.d/<id>.h5. In each group: no error, every dimension named (no phony_dim) and
carrying a coordinate, every variable h5py sees there and no other, with the values h5py
reads (coordinates included), a `units` and a `long_name` attribute. And the expected
dimensions by name: motion (time, dof) with dof surge ... yaw, node_tension (time, node)
with the nodes of `outputs.nodes`, spectra on frequency, decay on cycle, offset on offset,
the rainflow histogram on range (the bins' centres), the campaign's weights on case, the
index's statistics on (id, channels).
"""

import os
import sys
import tempfile
import warnings

import h5py
import numpy as np
import xarray as xr

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.environ.get("FLOATSWEEP_SOURCE_DIR", os.path.dirname(os.path.dirname(HERE)))
sys.path.insert(0, HERE)
from checks import Tally, run  # noqa: E402

TALLY = Tally()
check = TALLY.check
QUICK = os.path.join(ROOT, "campaigns", "quickstart", "two-mass-spring.yaml")
LINE = os.path.join(ROOT, "campaigns", "examples", "oc3-line-prescribed.yaml")
DOFS = ["surge", "sway", "heave", "roll", "pitch", "yaw"]


def text(v):
    return v.decode("utf-8") if isinstance(v, (bytes, np.bytes_)) else v


def h5_values(ds):
    """What h5py reads, strings as str."""
    value = ds[()]
    if ds.dtype.kind in "OS":
        return np.vectorize(text, otypes=[object])(value) if np.ndim(value) else text(value)
    return value


def same(a, b):
    a, b = np.asarray(a), np.asarray(b)
    if a.shape != b.shape:
        return False
    if a.dtype.kind == "f" and b.dtype.kind == "f":
        return np.array_equal(a, b, equal_nan=True)
    return all(x == y for x, y in zip(a.ravel().tolist(), b.ravel().tolist()))


def groups_of(path):
    """Every group of the file, not following external links (the campaign's /cases)."""
    out = ["/"]
    with h5py.File(path, "r") as f:
        stack = [""]
        while stack:
            prefix = stack.pop()
            g = f[prefix] if prefix else f
            for key in g:
                name = prefix + "/" + key if prefix else key
                if isinstance(g.get(key, getlink=True), h5py.ExternalLink):
                    continue
                if isinstance(g.get(key), h5py.Group):
                    out.append(name)
                    stack.append(name)
    return sorted(out)


def open_all(path, label):
    """Opens every group, checks each; returns {group: {variable: dims}}."""
    dims_of = {}
    problems = []
    with h5py.File(path, "r") as f:
        for g in groups_of(path):
            try:
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore")
                    ds = xr.open_dataset(path, engine="h5netcdf", group=g).load()
            except Exception as e:  # noqa: BLE001 -- every failure is a finding
                problems.append("%s: %s: %s" % (g, type(e).__name__, str(e).splitlines()[0]))
                continue
            h5g = f[g]
            in_h5 = sorted(k for k in h5g if isinstance(h5g.get(k, getlink=True), h5py.HardLink)
                           and isinstance(h5g[k], h5py.Dataset))
            if sorted(ds.variables) != in_h5:
                problems.append("%s: xarray sees %s, h5py %s" % (g, sorted(ds.variables), in_h5))
            for d in ds.dims:
                if d.startswith("phony_dim"):
                    problems.append("%s: unnamed dimension %s" % (g, d))
                elif d not in ds.coords:
                    problems.append("%s: dimension %s has no coordinate" % (g, d))
            for name, var in ds.variables.items():
                if not same(var.values, h5_values(h5g[name])):
                    problems.append("%s/%s: xarray's values differ from h5py's" % (g, name))
                for attr in ("units", "long_name"):
                    if attr not in var.attrs:
                        problems.append("%s/%s: no %s" % (g, name, attr))
            dims_of[g] = {name: tuple(var.dims) for name, var in ds.variables.items()}
            ds.close()
    check("%s: every group opens with xarray, dimensions named, coordinates as h5py reads "
          "them, units and long names (%d groups)" % (label, len(dims_of)),
          not problems, "\n  " + "\n  ".join(problems[:20]))
    return dims_of


def coordinate(path, group, name):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        with xr.open_dataset(path, engine="h5netcdf", group=group) as ds:
            return ds[name].values.tolist()


def tandem(folder):
    """The quick-start tandem, 600 s, the hawser rated so that post fatigue has a curve."""
    with open(QUICK) as fh:
        body = fh.read()
    body = body.replace("duration: 10800", "duration: 600").replace("ramp: 240", "ramp: 20")
    body = body.replace("    stiffness: 1868.0\n", "    stiffness: 1868.0\n    mbl: 5.0e6\n"
                        "    fatigue: {curve: api-2sk-studless-chain}\n")
    path = os.path.join(folder, "tandem.yaml")
    with open(path, "w") as fh:
        fh.write(body)
    return path


BOX = """floatsweep: 1
name: %(name)s
environment: {water_depth: 100}
bodies:
  - name: box
    mass: 1.0e6
    radii_of_gyration: [5, 5, 5]
    fixed_dofs: [heave, roll, pitch, yaw]
    stiffness: [4.0e5, 4.0e5, 0, 0, 0, 0]
    damping: {linear: [6.0e4, 6.0e4, 0, 0, 0, 0]}
connections:
  - {name: mooring, kind: spring, a: {body: box, point: [0, 0, 0]}, b: {anchor: [-50, 0, -10]},
     stiffness: 1.0e5, unstretched_length: 40}
analysis: %(analysis)s
"""


def single_run(fs, tmp):
    out = os.path.join(tmp, "tandem.h5")
    r = run([fs, "run", tandem(tmp), "-o", out, "--quiet"])
    check("the tandem runs", r.returncode == 0, r.stderr)
    for command in ("fatigue", "extremes"):
        r = run([fs, "post", command, out])
        check("post %s on the run" % command, r.returncode == 0, r.stderr)
    dims = open_all(out, "single run after post")
    case = "cases/two-mass-spring"
    check("motion on (time, dof)", dims.get(case + "/bodies/fpso", {}).get("motion") ==
          ("time", "dof"), str(dims.get(case + "/bodies/fpso")))
    check("dof is surge ... yaw", coordinate(out, case + "/bodies/fpso", "dof") == DOFS)
    with h5py.File(out, "r") as f:
        time = f[case + "/time"][()]
        histogram = f[case + "/post/fatigue/connections/hawser/tension"]
        lower, upper = histogram["range_lower"][()], histogram["range_upper"][()]
        units = text(histogram["range_lower"].attrs["units"])
    check("a connection's tension on time, the case's time",
          dims.get(case + "/connections/hawser", {}).get("tension") == ("time",) and
          np.array_equal(coordinate(out, case + "/connections/hawser", "time"), time))
    check("a spectrum on frequency", dims.get(case + "/spectra/bodies/fpso/surge", {})
          .get("density") == ("frequency",))
    group = case + "/post/fatigue/connections/hawser/tension"
    check("the rainflow histogram on range, the bins' centres",
          dims.get(group, {}).get("range_cycles") == ("range",) and
          np.allclose(coordinate(out, group, "range"), 0.5 * (lower + upper), rtol=1e-15))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        with xr.open_dataset(out, engine="h5netcdf", group=group) as ds:
            check("the histogram's range in the channel's units (N)",
                  ds["range"].attrs["units"] == units == "N", ds["range"].attrs)


def lines(fs, tmp):
    out = os.path.join(tmp, "line.h5")
    r = run([fs, "run", LINE, "-o", out, "--quiet"])
    check("the line example runs", r.returncode == 0, r.stderr)
    dims = open_all(out, "line example")
    group = "cases/oc3-line-prescribed/lines/line1"
    check("node_tension on (time, node)",
          dims.get(group, {}).get("node_tension") == ("time", "node"), str(dims.get(group)))
    check("node holds outputs.nodes [0, 3, 20]", coordinate(out, group, "node") == [0, 3, 20])
    check("the shape on (time, shape_column)",
          dims.get(group, {}).get("shape") == ("time", "shape_column"))


def tables(fs, tmp):
    for name, analysis, table, index in (
            ("decay", "{type: decay, body: box, dof: surge, offset: 5, duration: 60, "
             "time_step: 0.05}", "decay", "cycle"),
            ("offset", "{type: offset, body: box, dof: surge, offsets: [0, 2, 5]}",
             "offset", "offset")):
        case = os.path.join(tmp, name + ".yaml")
        with open(case, "w") as fh:
            fh.write(BOX % dict(name=name, analysis=analysis))
        out = os.path.join(tmp, name + ".h5")
        r = run([fs, "run", case, "-o", out, "--quiet"])
        check(name + " runs", r.returncode == 0, r.stderr)
        dims = open_all(out, name)
        group = "cases/%s/%s" % (name, table)
        columns = [d for v, d in dims.get(group, {}).items() if v != index and d]
        check("%s: its columns on %s" % (name, index),
              columns and all(d == (index,) for d in columns), str(dims.get(group)))
    sub = "cases/offset/offset/connections/mooring"
    check("offset: a column in a group below the table on offset, [0, 2, 5] m",
          dims.get(sub, {}).get("tension") == ("offset",) and
          coordinate(out, sub, "offset") == [0.0, 2.0, 5.0], str(dims.get(sub)))


def campaign(fs, tmp):
    tandem(tmp)
    path = os.path.join(tmp, "campaign.yaml")
    with open(path, "w") as fh:
        fh.write("floatsweep_campaign: 1\nname: damping\nbase: tandem.yaml\ndesign: grid\n"
                 "parameters:\n  damping: {path: \"bodies[fpso].damping.linear[0]\", "
                 "values: [2.0e5, 8.0e5], probability: [0.25, 0.75]}\n")
    out = os.path.join(tmp, "campaign.h5")
    r = run([fs, "campaign", path, "-o", out, "--quiet"])
    check("the campaign runs", r.returncode == 0, r.stderr)
    for command in ("fatigue", "extremes"):
        r = run([fs, "post", command, out])
        check("post %s on the campaign" % command, r.returncode == 0, r.stderr)
    dims = open_all(out, "campaign index")
    with h5py.File(out, "r") as f:
        ids = [text(i) for i in f["campaign/id"][()]]
    check("the index's statistics on (id, channels)",
          dims.get("campaign/statistics", {}).get("mean") == ("id", "channels"))
    check("the index's id holds the case ids",
          coordinate(out, "campaign/statistics", "id") == ids)
    check("the campaign's weights on case, the case ids",
          dims.get("campaign/post/fatigue", {}).get("weight") == ("case",) and
          coordinate(out, "campaign/post/fatigue", "case") == ids)
    for i in ids:
        case_file = os.path.join(out + ".d", i + ".h5")
        dims = open_all(case_file, "campaign case " + i)
        check("case %s: motion on (time, dof), post/ histogram on range" % i,
              dims.get("cases/%s/bodies/shuttle" % i, {}).get("motion") == ("time", "dof") and
              dims.get("cases/%s/post/fatigue/connections/hawser/tension" % i, {})
              .get("range_cycles") == ("range",))


def main():
    if len(sys.argv) != 2:
        print(__doc__.strip())
        return 2
    fs = sys.argv[1]
    with tempfile.TemporaryDirectory() as tmp:
        for part in (single_run, lines, tables, campaign):
            folder = os.path.join(tmp, part.__name__)
            os.mkdir(folder)
            part(fs, folder)
    return TALLY.summary()


if __name__ == "__main__":
    sys.exit(main())

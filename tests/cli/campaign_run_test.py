#!/usr/bin/python3
"""A campaign run serially and under mpirun, read back as a user would.

Usage: /usr/bin/python3 tests/cli/campaign_run_test.py PATH/TO/floatsweep

Checks: `validate` and `--list` on a campaign; a serial run gives a complete OUT.h5 (the
contract's layout, the case table, the statistics tables) whose /cases/<id> external
links resolve from another working directory and after moving the results elsewhere;
the same campaign under `mpirun -np 2` gives bit-identical time series and statistics;
`summary` prints the case table, filters by channel and statistic, and --json; the plot
script draws a statistic against a parameter.

The other campaign tests import make_campaign, mpirun, case_ids and same_cases from here.
"""

import json
import os
import shutil
import subprocess
import sys
import tempfile

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.environ.get("FLOATSWEEP_SOURCE_DIR", os.path.dirname(os.path.dirname(HERE)))
sys.path.insert(0, HERE)
from checks import Tally, run  # noqa: E402

PYTHON = "/usr/bin/python3"
QUICK = os.path.join(ROOT, "campaigns", "quickstart", "two-mass-spring.yaml")

TALLY = Tally()
check = TALLY.check


def text(value):
    return value.decode("utf-8") if isinstance(value, (bytes, np.bytes_)) else str(value)


def make_campaign(folder, parameters, duration=400, time_step=0.2, extra_analysis="",
                  name="test-campaign"):
    """Writes base.yaml (the quick-start case, shortened) and campaign.yaml into `folder`
    and returns the campaign's path. `parameters` is the YAML of the parameters mapping."""
    os.makedirs(folder, exist_ok=True)
    with open(QUICK) as fh:
        base = fh.read()
    base = base.replace("duration: 10800", "duration: %g" % duration)
    base = base.replace("time_step: 0.5", "time_step: %g" % time_step)
    base = base.replace("ramp: 240", "ramp: 20")
    base += extra_analysis
    with open(os.path.join(folder, "base.yaml"), "w") as fh:
        fh.write(base)
    path = os.path.join(folder, "campaign.yaml")
    with open(path, "w") as fh:
        fh.write("floatsweep_campaign: 1\nname: %s\nbase: base.yaml\ndesign: grid\n"
                 "parameters:\n%s" % (name, parameters))
    return path


def mpirun(ranks):
    return ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(ranks)]


def case_ids(path):
    with h5py.File(path, "r") as f:
        return [text(v) for v in f["campaign/id"][()]]


def datasets_of(group):
    out = {}

    def visit(name, obj):
        if isinstance(obj, h5py.Dataset):
            out[name] = obj[()]
    group.visititems(visit)
    return out


def same_cases(path_a, path_b, ids):
    """Every dataset of every case, and the statistics tables, bit for bit; "" if equal,
    else what differs."""
    with h5py.File(path_a, "r") as a, h5py.File(path_b, "r") as b:
        for case_id in ids:
            da, db = datasets_of(a["cases"][case_id]), datasets_of(b["cases"][case_id])
            if sorted(da) != sorted(db):
                return "%s: datasets differ: %s vs %s" % (case_id, sorted(da), sorted(db))
            for name, value in da.items():
                if name == "input":
                    continue
                floats = np.asarray(value).dtype.kind == "f"  # strings: the dof coordinate
                if not np.array_equal(value, db[name], equal_nan=floats):
                    return "%s/%s differs" % (case_id, name)
        order_a = [text(v) for v in a["campaign/id"][()]]
        order_b = [text(v) for v in b["campaign/id"][()]]
        if order_a != order_b:
            return "case order differs"
        for stat in ("mean", "std", "min", "max", "rayleigh_mpm"):
            if not np.array_equal(a["campaign/statistics"][stat][()],
                                  b["campaign/statistics"][stat][()], equal_nan=True):
                return "statistics table %s differs" % stat
    return ""


PARAMETERS = """  stiffness: {path: connections[hawser].stiffness, values: [934, 1868, 2802, 3736]}
  mean_load: {path: bodies[shuttle].loads[0].constant[0], values: [-5.0e4, -1.0e5]}
"""


def list_and_validate(fs, campaign, tmp):
    r = run([fs, "validate", campaign])
    check("validate a campaign", r.returncode == 0 and "8 cases" in r.stdout,
          r.stdout + r.stderr)
    r = run([fs, "campaign", campaign, "--list"])
    lines = r.stdout.strip().splitlines()
    check("--list: header and 8 cases", r.returncode == 0 and len(lines) == 9
          and lines[0].split() == ["id", "mean_load", "stiffness"], r.stdout + r.stderr)
    check("--list runs nothing", not any(n.endswith(".h5") for n in os.listdir(tmp)))


def serial_layout(fs, campaign, out):
    r = run([fs, "campaign", campaign, "-o", out, "--quiet"])
    check("serial campaign exits 0", r.returncode == 0, r.stderr)
    lr = run([PYTHON, os.path.join(HERE, "h5py_layout_check.py"), out])
    check("layout of OUT.h5", lr.returncode == 0, lr.stdout + lr.stderr)
    with h5py.File(out, "r") as f:
        camp = f["campaign"]
        ids = [text(v) for v in camp["id"][()]]
        check("8 cases in the table", len(ids) == 8 and sorted(ids) == sorted(f["cases"]))
        check("status done", all(text(s) == "done" for s in camp["status"][()]))
        check("numeric parameter column", camp["stiffness"].dtype == np.float64
              and sorted(set(camp["stiffness"][()])) == [934, 1868, 2802, 3736])
        check("parameter path attribute",
              text(camp["stiffness"].attrs["path"]) == "connections[hawser].stiffness")
        check("wall_time_s", camp["wall_time_s"].shape == (8,) and
              np.all(camp["wall_time_s"][()] > 0))
        st = camp["statistics"]
        channels = [text(c) for c in st["channels"][()]]
        k = channels.index("connections/hawser/tension")
        check("statistics table shape", st["max"].shape == (8, len(channels)))
        # The table's max is the per-case statistic, which is the series' max.
        i = ids.index(ids[3])
        series = f["cases"][ids[3]]["connections/hawser/tension"][()]
        check("table max = series max", st["max"][i, k] == series.max())
        check("table mean = case statistic",
              st["mean"][i, k] == f["cases"][ids[3]]["statistics/connections/hawser/tension/mean"][()])
        check("external links", all(f["cases"].get(c, getlink=True).__class__ is h5py.ExternalLink
                                    for c in ids))
        check("no cases outside the folder", all(
            f["cases"].get(c, getlink=True).filename == os.path.basename(out) + ".d/" + c + ".h5"
            for c in ids))
    return ids


READ_ELSEWHERE = """
import sys, h5py
f = h5py.File(sys.argv[1], "r")
ids = list(f["cases"])
print(len(ids), sum(f["cases"][i]["time"].shape[0] > 0 for i in ids))
"""


def links_from_elsewhere(out, ids, tmp):
    # From another working directory, by an absolute and by a relative path.
    elsewhere = os.path.join(tmp, "elsewhere")
    os.makedirs(elsewhere)
    expected = "%d %d" % (len(ids), len(ids))
    for path in (out, os.path.relpath(out, elsewhere)):
        r = subprocess.run([PYTHON, "-c", READ_ELSEWHERE, path], cwd=elsewhere,
                           capture_output=True, text=True)
        check("links resolve from another folder (%s)" % path, r.stdout.strip() == expected,
              r.stdout + r.stderr)
    # Moved together, OUT.h5 and OUT.h5.d still find each other: the links are relative.
    moved = os.path.join(tmp, "moved")
    os.makedirs(moved)
    shutil.copy(out, moved)
    shutil.copytree(out + ".d", os.path.join(moved, os.path.basename(out) + ".d"))
    r = subprocess.run([PYTHON, "-c", READ_ELSEWHERE, os.path.join(moved, os.path.basename(out))],
                       cwd="/", capture_output=True, text=True)
    check("links resolve after moving the results", r.stdout.strip() == expected,
          r.stdout + r.stderr)


def two_ranks(fs, campaign, out_serial, out_mpi, ids):
    r = run(mpirun(2) + [fs, "campaign", campaign, "-o", out_mpi, "--quiet"])
    check("mpirun -np 2 campaign exits 0", r.returncode == 0, r.stdout + r.stderr)
    if r.returncode != 0:
        return
    check("same cases with 2 ranks", sorted(case_ids(out_mpi)) == sorted(ids))
    diff = same_cases(out_serial, out_mpi, ids)
    check("1 rank and 2 ranks bit-identical", diff == "", diff)


def summary(fs, out):
    r = run([fs, "summary", out])
    check("summary table", r.returncode == 0 and "8 of 8 cases finished" in r.stdout
          and "stiffness" in r.stdout and "channel connections/hawser/tension [N]" in r.stdout,
          r.stdout[:500] + r.stderr)
    r = run([fs, "summary", out, "--channel", "connections/hawser/tension", "--statistic", "max"])
    lines = r.stdout.splitlines()
    check("summary filtered", r.returncode == 0 and "channel bodies/fpso/surge" not in r.stdout
          and lines[-9].split()[-1] == "max", r.stdout[-800:] + r.stderr)
    r = run([fs, "summary", out, "--channel", "connections/hawser/tensio"])
    check("unknown channel refused", r.returncode == 2 and "connections/hawser/tension" in r.stderr,
          r.stderr)
    r = run([fs, "summary", out, "--json"])
    ok = r.returncode == 0
    js = json.loads(r.stdout) if ok else {}
    check("summary --json through the links", ok and len(js["cases"]) == 8 and all(
        c["status"] == "done" and "connections/hawser/tension" in c["channels"]
        for c in js["cases"].values()), r.stderr)


def plot(out, tmp):
    png = os.path.join(tmp, "plot.png")
    r = run([PYTHON, os.path.join(ROOT, "scripts", "plot_campaign.py"), out, "--x", "stiffness",
             "--series", "mean_load", "--channel", "connections/hawser/tension",
             "--statistic", "max", "-o", png])
    check("plot_campaign.py draws", r.returncode == 0 and os.path.getsize(png) > 1000,
          r.stdout + r.stderr)


def main():
    fs = sys.argv[1]
    with tempfile.TemporaryDirectory() as tmp:
        campaign = make_campaign(os.path.join(tmp, "c"), PARAMETERS)
        list_and_validate(fs, campaign, tmp)
        out = os.path.join(tmp, "serial.h5")
        ids = serial_layout(fs, campaign, out)
        links_from_elsewhere(out, ids, tmp)
        two_ranks(fs, campaign, out, os.path.join(tmp, "mpi.h5"), ids)
        summary(fs, out)
        plot(out, tmp)
    return TALLY.summary()


if __name__ == "__main__":
    sys.exit(main())

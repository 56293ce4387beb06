#!/usr/bin/python3
"""A failing case and malformed campaigns.

Usage: /usr/bin/python3 tests/cli/campaign_errors_test.py PATH/TO/floatsweep

- A campaign where some cases have no static equilibrium (the shuttle pushed towards the
  FPSO with its mooring removed: the tension-only hawser goes slack and nothing holds it):
  the other cases finish, each failure is recorded with its
  message (in its case, in /campaign/error, in `summary`), the file is complete, exit 1;
  the same under mpirun.
- Malformed campaigns (a path naming no item, an empty value list, an lhs without
  ranges, a missing base file): a located error, exit 2, before anything runs (no OUT.h5,
  no OUT.h5.d), also under mpirun (the message once).
- `campaign` without -o or --list is refused.
"""

import os
import sys
import tempfile

import h5py

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from campaign_run_test import PYTHON, make_campaign, mpirun, text  # noqa: E402
from checks import Tally, run  # noqa: E402

TALLY = Tally()
check = TALLY.check

FAILING = """  mooring: {path: connections[mooring-shuttle].stiffness, values: [2.389e5, 0]}
  pull: {path: bodies[shuttle].loads[0].constant[0], values: [4.0e4, 5.0e4]}
"""


def failing_case(fs, tmp, launcher, label):
    campaign = make_campaign(os.path.join(tmp, "fail"), FAILING,
                             extra_analysis="  newton: {tolerance: 1.0e-8}\n")
    out = os.path.join(tmp, "fail-%s.h5" % label)
    r = run(launcher + [fs, "campaign", campaign, "-o", out, "--quiet"])
    check("%s: failing cases exit 1" % label, r.returncode == 1, "rc=%d %s" % (r.returncode, r.stderr))
    check("%s: exit message names the failures" % label, "2 of 4 cases failed" in r.stderr, r.stderr)
    lr = run([PYTHON, os.path.join(HERE, "h5py_layout_check.py"), out])
    check("%s: the file is complete" % label, lr.returncode == 0, lr.stdout + lr.stderr)
    with h5py.File(out, "r") as f:
        camp = f["campaign"]
        ids = [text(v) for v in camp["id"][()]]
        status = [text(v) for v in camp["status"][()]]
        errors = [text(v) for v in camp["error"][()]]
        mooring = camp["mooring"][()]
        check("%s: all 4 cases recorded" % label, len(ids) == 4 and sorted(ids) == sorted(f["cases"]))
        for i, case_id in enumerate(ids):
            failing = mooring[i] == 0
            case = f["cases"][case_id]
            check("%s: %s %s" % (label, case_id, "failed" if failing else "done"),
                  status[i] == ("failed" if failing else "done") and
                  text(case.attrs["status"]) == status[i], status[i])
            if failing:
                check("%s: %s error recorded" % (label, case_id),
                      "static equilibrium" in errors[i] and errors[i] == text(case.attrs["error"]),
                      errors[i])
            else:
                check("%s: %s has its time series" % (label, case_id),
                      errors[i] == "" and case["time"].shape[0] > 1)
    r = run([fs, "summary", out])
    check("%s: summary shows the failures" % label,
          r.returncode == 0 and "2 failed" in r.stdout and "static equilibrium" in r.stdout,
          r.stdout[:600])


MALFORMED = {
    "unknown path": ("  k: {path: connections[hawsr].stiffness, values: [1, 2]}\n", "grid",
                     "did you mean 'hawser'"),
    "empty value list": ("  k: {path: connections[hawser].stiffness, values: []}\n", "grid",
                         "parameters.k.values: expected at least one value"),
    "lhs without ranges": ("  k: {path: connections[hawser].stiffness, values: [1, 2]}\n",
                           "lhs\nsamples: 4\nseed: 1", "give min and max"),
}


def malformed(fs, tmp):
    for i, (label, (parameters, design, expected)) in enumerate(MALFORMED.items()):
        folder = os.path.join(tmp, "bad%d" % i)
        campaign = make_campaign(folder, parameters)
        with open(campaign) as fh:
            body = fh.read().replace("design: grid", "design: " + design)
        with open(campaign, "w") as fh:
            fh.write(body)
        out = os.path.join(folder, "out.h5")
        r = run([fs, "campaign", campaign, "-o", out])
        located = "campaign.yaml:" in r.stderr and expected in r.stderr
        check("%s: exit 2, located" % label, r.returncode == 2 and located,
              "rc=%d %s" % (r.returncode, r.stderr))
        check("%s: nothing written" % label,
              not os.path.exists(out) and not os.path.exists(out + ".d"))
    folder = os.path.join(tmp, "nobase")
    campaign = make_campaign(folder, "  k: {path: connections[hawser].stiffness, values: [1]}\n")
    os.remove(os.path.join(folder, "base.yaml"))
    out = os.path.join(folder, "out.h5")
    for launcher, label in (([], "base file missing"), (mpirun(2), "base file missing, mpirun")):
        r = run(launcher + [fs, "campaign", campaign, "-o", out])
        check("%s: exit 2, located" % label, r.returncode == 2 and "campaign.yaml:3:" in r.stderr
              and "base.yaml" in r.stderr and r.stderr.count("floatsweep: error") == 1,
              "rc=%d %s" % (r.returncode, r.stderr))
        check("%s: nothing written" % label,
              not os.path.exists(out) and not os.path.exists(out + ".d"))
    r = run([fs, "campaign", campaign])
    check("no -o: exit 2", r.returncode == 2 and "-o" in r.stderr, r.stderr)


def main():
    fs = sys.argv[1]
    with tempfile.TemporaryDirectory() as tmp:
        failing_case(fs, tmp, [], "serial")
        failing_case(fs, tmp, mpirun(2), "mpirun")
        malformed(fs, tmp)
    return TALLY.summary()


if __name__ == "__main__":
    sys.exit(main())

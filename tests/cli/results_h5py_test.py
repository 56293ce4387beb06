#!/usr/bin/python3
"""Runs the quick-start case and reads its results with h5py, as a user would.

Usage: /usr/bin/python3 tests/cli/results_h5py_test.py PATH/TO/floatsweep

Checks: the layout (h5py_layout_check.py), that the stored statistics equal numpy's on the
stored time series (an independent computation), that the spectrum integrates to the
variance, that `summary --json` reports the same numbers, and that a numerical failure keeps
the results up to the failure, marked failed, with a non-zero exit.
"""

import json
import os
import sys
import tempfile

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.environ.get("FLOATSWEEP_SOURCE_DIR", os.path.dirname(os.path.dirname(HERE)))
sys.path.insert(0, HERE)
import h5py_layout_check  # noqa: E402
from checks import Tally, run  # noqa: E402

TALLY = Tally()
check = TALLY.check


def quickstart(fs, tmp):
    out = os.path.join(tmp, "quick.h5")
    case = os.path.join(ROOT, "campaigns", "quickstart", "two-mass-spring.yaml")
    r = run([fs, "run", case, "-o", out, "--quiet"])
    check("quickstart runs", r.returncode == 0, r.stderr)
    if r.returncode != 0:
        return
    lr = run(["/usr/bin/python3", os.path.join(HERE, "h5py_layout_check.py"), out])
    check("layout", lr.returncode == 0, lr.stdout + lr.stderr)

    with h5py.File(out, "r") as f:
        case_ids = list(f["cases"].keys())
        check("one case", case_ids == ["two-mass-spring"], str(case_ids))
        c = f["cases"][case_ids[0]]
        check("status done", c.attrs["status"] == "done", str(c.attrs["status"]))
        t = c["time"][...]
        check("time units", c["time"].attrs["units"] == "s")
        check("time spans the run", abs(t[0]) < 1e-12 and abs(t[-1] - 10800.0) < 1e-9,
              "%g..%g" % (t[0], t[-1]))
        motion = c["bodies/fpso/motion"][...]
        check("motion shape", motion.shape == (t.size, 6), str(motion.shape))
        surge = motion[:, 0]
        st = c["statistics/bodies/fpso/surge"]
        check("mean = numpy mean", np.isclose(st["mean"][()], surge.mean(), rtol=1e-12, atol=1e-12))
        check("std = numpy std", np.isclose(st["std"][()], surge.std(), rtol=1e-10))
        check("min/max", st["min"][()] == surge.min() and st["max"][()] == surge.max())
        z = surge - surge.mean()
        skew = np.mean(z ** 3) / np.mean(z ** 2) ** 1.5
        check("skewness = numpy", np.isclose(st["skewness"][()], skew, rtol=1e-8, atol=1e-10))
        # The dominant response is at the 120 s load period.
        tz = st["zero_upcrossing_period"][()]
        check("Tz near the load period", abs(tz - 120.0) < 2.0, str(tz))
        sp = c["spectra/bodies/fpso/surge"]
        w, s = sp["frequency"][...], sp["density"][...]
        variance = np.trapz(s, w)
        check("spectrum integrates to the variance", abs(variance / surge.var() - 1) < 0.05,
              "%g vs %g" % (variance, surge.var()))
        peak = w[np.argmax(s)]
        check("spectral peak at 2 pi/120", abs(peak - 2 * np.pi / 120) < 2 * (w[1] - w[0]),
              str(peak))
        hawser = c["connections/hawser/tension"][...]
        check("hawser taut throughout", hawser.min() > 0, str(hawser.min()))
        text = h5py_layout_check.as_text(c["input"][()])
        check("input stored", "name: two-mass-spring" in text, text[:200])

    r = run([fs, "summary", out, "--json"])
    check("summary --json runs", r.returncode == 0, r.stderr)
    if r.returncode == 0:
        js = json.loads(r.stdout)
        ch = js["cases"]["two-mass-spring"]["channels"]["bodies/fpso/surge"]
        check("summary mean = file mean", np.isclose(ch["mean"], surge.mean(), rtol=1e-12))
        check("summary status", js["cases"]["two-mass-spring"]["status"] == "done")
    r = run([fs, "summary", out])
    check("summary table names the channel", "bodies/fpso/surge" in r.stdout, r.stdout[:300])


FAILING = """floatsweep: 1
name: failing
environment: {water_depth: 100}
bodies:
  - name: spinner
    mass: 1.0e6
    radii_of_gyration: [10, 10, 10]
    fixed_dofs: [surge, sway, heave, roll, pitch]
connections:
  - {name: s, kind: spring, a: {body: spinner, point: [50, 0, 0]}, b: {anchor: [550, 0, 0]},
     stiffness: 2.0e4, unstretched_length: 450}
analysis:
  type: decay
  body: spinner
  dof: yaw
  offset: 60
  duration: 100
  time_step: 0.5
  newton: {tolerance: 1.0e-15, max_iterations: 1}
"""


def numerical_failure(fs, tmp):
    # One Newton iteration cannot meet a 1e-15 tolerance on this nonlinear (large-yaw)
    # system: the run must stop at the first step, keep what it has and say where.
    case = os.path.join(tmp, "failing.yaml")
    with open(case, "w") as fh:
        fh.write(FAILING)
    out = os.path.join(tmp, "failing.h5")
    r = run([fs, "run", case, "-o", out, "--quiet"])
    check("failure exits 1", r.returncode == 1, "rc=%d %s" % (r.returncode, r.stderr))
    check("failure names time and component",
          "t = " in r.stderr and "body spinner yaw" in r.stderr, r.stderr)
    check("failure keeps the file", os.path.exists(out))
    if os.path.exists(out):
        with h5py.File(out, "r") as f:
            c = f["cases/failing"]
            check("marked failed", c.attrs["status"] == "failed", str(c.attrs["status"]))
            check("error recorded", "Newton" in c.attrs["error"], c.attrs["error"])
            check("results up to the failure", c["time"].shape[0] >= 1)


def main():
    if len(sys.argv) != 2:
        print("usage: results_h5py_test.py FLOATSWEEP")
        return 2
    fs = sys.argv[1]
    with tempfile.TemporaryDirectory() as tmp:
        quickstart(fs, tmp)
        numerical_failure(fs, tmp)
    return TALLY.summary()


if __name__ == "__main__":
    sys.exit(main())

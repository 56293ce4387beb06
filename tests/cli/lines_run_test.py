#!/usr/bin/python3
"""Runs the bundled line example (campaigns/examples/oc3-line-prescribed.yaml) as a user
would and reads it with h5py.

Usage: /usr/bin/python3 tests/cli/lines_run_test.py PATH/TO/floatsweep

Checks: the run succeeds; the recorded shape's fairlead follows the prescribed motion
a cos(2 pi t / T) times the ramp 1/2 (1 - cos(pi t / t_ramp)) (an independent evaluation of
the case's own numbers) and its anchor stays put; node tensions at the ends equal the end
tensions; utilisation is tension / MBL; the shape has no statistics; `static --json` gives
the tension the run starts from; the same run with `newton: {solver: sparse_lu}` (SuiteSparse
UMFPACK, or `klu`, instead of the arrow solver) gives the same tensions; a rotational end spring's moment
is recorded; the lazy-wave example (campaigns/examples/lazy-wave-riser.yaml) runs and starts
from a wave-shaped line.
"""

import json
import math
import os
import sys
import tempfile

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.environ.get("FLOATSWEEP_SOURCE_DIR", os.path.dirname(os.path.dirname(HERE)))
sys.path.insert(0, HERE)
from checks import Tally, run  # noqa: E402

TALLY = Tally()
check = TALLY.check
CASE = os.path.join(ROOT, "campaigns", "examples", "oc3-line-prescribed.yaml")
ANCHOR = np.array([853.87, 0.0, -320.0])
FAIRLEAD = np.array([5.2, 0.0, -70.0])
AMPLITUDE, PERIOD, RAMP, MBL = 5.0, 100.0, 100.0, 6.0e6


def ramp(t):
    return np.where(t >= RAMP, 1.0, 0.5 * (1.0 - np.cos(math.pi * np.clip(t, 0, RAMP) / RAMP)))


def read(path):
    with h5py.File(path, "r") as f:
        c = f["cases"]["oc3-line-prescribed"]
        g = c["lines/line1"]
        return {
            "status": c.attrs["status"],
            "t": c["time"][...],
            "ta": g["tension_a"][...], "tb": g["tension_b"][...],
            "ub": g["utilisation_b"][...],
            "nodes": g["node_tension"][...],
            "shape": g["shape"][...],
            "stats": list(c["statistics/lines/line1"].keys()),
        }


def main():
    fs = sys.argv[1]
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "line.h5")
        r = run([fs, "run", CASE, "-o", out, "--quiet"])
        check("the line example runs", r.returncode == 0, r.stderr)
        if r.returncode != 0:
            return TALLY.summary()
        d = read(out)
        check("status done", d["status"] == "done", str(d["status"]))
        t, shape = d["t"], d["shape"]
        check("shape is [nt, 3 x 21]", shape.shape == (t.size, 63), str(shape.shape))
        fair = shape[:, 60:63]
        expected = FAIRLEAD[0] + AMPLITUDE * np.cos(2 * math.pi * t / PERIOD) * ramp(t)
        # the end node sits within F / k of its target (penalty spring, ~1e-4 m)
        err = np.abs(fair[:, 0] - expected).max()
        check("fairlead follows the prescribed surge", err < 1e-3, "max error %.2e m" % err)
        check("fairlead keeps its height", np.abs(fair[:, 2] - FAIRLEAD[2]).max() < 1e-3)
        anchor_err = np.abs(shape[:, 0:3] - ANCHOR).max()
        check("anchor stays put", anchor_err < 1e-3, "%.2e m" % anchor_err)
        check("node 0 tension is tension_a", np.array_equal(d["nodes"][:, 0], d["ta"]))
        check("node 20 tension is tension_b", np.array_equal(d["nodes"][:, 2], d["tb"]))
        check("utilisation is tension / MBL", np.allclose(d["ub"], d["tb"] / MBL, rtol=1e-12))
        check("statistics of node tensions, none of the shape",
              "tension_node_3" in d["stats"] and not any(s.startswith("x_node") for s in d["stats"]),
              str(d["stats"]))
        amp = 0.5 * (d["tb"][t > 200].max() - d["tb"][t > 200].min())
        check("the fairlead tension oscillates (amplitude > 50 kN)", amp > 5e4, "%.0f N" % amp)

        s = run([fs, "static", CASE, "--json"])
        check("static --json", s.returncode == 0, s.stderr)
        if s.returncode == 0:
            tb0 = json.loads(s.stdout)["lines"]["line1"]["tension_b"]
            check("the run starts from the static tension", abs(d["tb"][0] - tb0) < 1e-6 * tb0,
                  "%.3f vs %.3f N" % (d["tb"][0], tb0))

        # both solvers with a tight Newton tolerance, so that only their round-off differs
        with open(CASE) as f:
            text = f.read()
        runs = {}
        for solver in ("arrow", "sparse_lu", "klu"):
            path = os.path.join(tmp, solver + ".yaml")
            with open(path, "w") as f:
                f.write(text.replace("output_interval: 0.5}", "output_interval: 0.5, newton: "
                                     "{solver: %s, tolerance: 1.0e-11}}" % solver))
            r = run([fs, "run", path, "-o", os.path.join(tmp, solver + ".h5"), "--quiet"])
            check("the %s run" % solver, r.returncode == 0, r.stderr)
            if r.returncode == 0:
                runs[solver] = read(os.path.join(tmp, solver + ".h5"))
        if len(runs) == 3:
            a = runs["arrow"]["tb"]
            for solver, label in (("sparse_lu", "UMFPACK"), ("klu", "KLU")):
                diff = np.abs(runs[solver]["tb"] - a).max() / a.max()
                check("arrow and %s give the same tensions" % label, diff < 1e-9,
                      "%.2e relative" % diff)

        # a rotational spring at the anchor (the chain given a bending stiffness): its moment
        # is recorded at that end only, in N m, below k_r (k_r sin(angle)), and the run starts
        # from the static moment
        k_rot = 1.0e7
        path = os.path.join(tmp, "clamped.yaml")
        with open(path, "w") as f:
            f.write(text.replace("ca_tangential: 0.0}", "ca_tangential: 0.0, ei: 1.0e5}").replace(
                "end_a: {anchor: [853.87, 0, -320]}",
                "end_a: {anchor: [853.87, 0, -320], rotational_stiffness: %g, "
                "direction: [-1, 0, 0]}" % k_rot))
        out = os.path.join(tmp, "clamped.h5")
        r = run([fs, "run", path, "-o", out, "--quiet"])
        check("the run with a rotational end spring", r.returncode == 0, r.stderr)
        s = run([fs, "static", path, "--json"])
        check("static --json with a rotational end spring", s.returncode == 0, s.stderr)
        if r.returncode == 0 and s.returncode == 0:
            with h5py.File(out, "r") as f:
                g = f["cases/oc3-line-prescribed/lines/line1"]
                has_a, has_b = "moment_a" in g, "moment_b" in g
                check("moment_a recorded, no moment_b", has_a and not has_b, str(list(g.keys())))
                if has_a:
                    m = g["moment_a"][...]
                    units = g["moment_a"].attrs.get("units")
                    units = units.decode() if isinstance(units, bytes) else str(units)
                    check("moment_a in N m", "N m" in units, units)
                    check("moment_a within (0, k_r)", bool(np.all(m > 0) and np.all(m < k_rot)),
                          "%.3g .. %.3g N m" % (m.min(), m.max()))
                    m0 = json.loads(s.stdout)["lines"]["line1"].get("moment_a")
                    check("static --json gives moment_a, the run's first sample",
                          m0 is not None and abs(m[0] - m0) < 1e-6 * m0, "%s vs %s" % (m[0], m0))

        # the lazy-wave example: a buoyant segment between two heavy ones. Its static shape
        # (the run's first sample) is a wave: past the touchdown the floats lift a hog bend
        # above the sag bend, which stays off the floor (the engine's tests check the shape
        # against the string's equations)
        lazy = os.path.join(ROOT, "campaigns", "examples", "lazy-wave-riser.yaml")
        out = os.path.join(tmp, "lazy.h5")
        r = run([fs, "run", lazy, "-o", out, "--quiet"])
        check("the lazy-wave example runs", r.returncode == 0, r.stderr)
        if r.returncode == 0:
            with h5py.File(out, "r") as f:
                c = f["cases/lazy-wave-riser"]
                status = c.attrs["status"]
                status = status.decode() if isinstance(status, bytes) else str(status)
                shape = c["lines/riser/shape"][0].reshape(-1, 3)
            check("lazy wave: status done", status == "done", status)
            z = shape[:, 2] + 300.0  # height above the floor, nodes 0 (anchor) .. 80 (top)
            hog, sag = z[35:51].max(), z[51:].min()
            check("lazy wave: a hog bend above the sag bend, the sag bend off the floor",
                  hog > sag + 5.0 and sag > 1.0, "hog %.1f m, sag %.1f m" % (hog, sag))
    return TALLY.summary()


if __name__ == "__main__":
    sys.exit(main())

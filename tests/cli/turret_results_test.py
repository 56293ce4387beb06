#!/usr/bin/python3
"""Runs a turret case from the command line and reads its turret channels with h5py.

Usage: /usr/bin/python3 tests/cli/turret_results_test.py PATH/TO/floatsweep

A hull swung by a harmonic yaw moment on a turret with a damped, frictionless bearing. Checks
(numpy on the stored series, not the program's own numbers): the layout
(h5py_layout_check.py); `bodies/<b>/turret` with its units; the bearing angle is the
turntable's yaw minus the hull's; the bearing moment is the damping times the bearing angle's
rate (numpy's derivative of the stored angle); the turntable's channels are in the summary.
"""

import json
import math
import os
import sys
import tempfile

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from checks import Tally, run  # noqa: E402

TALLY = Tally()
check = TALLY.check

DAMPING = 4.0e6  # N m s/rad

CASE = """floatsweep: 1
name: turret-cli
environment: {water_depth: 200}
bodies:
  - name: hull
    mass: 1.0e7
    radii_of_gyration: [10, 10, 30]
    hydrostatics: [0, 0, 1.0e7, 0, 0, 0]
    fixed_dofs: [heave, roll, pitch]
    stiffness: [0, 0, 0, 0, 0, 1.0e8]
    turret: {point: [0, 0, -10], inertia_zz: 2.0e6, bearing: {damping: %g}}
    loads: [{harmonic: {amplitude: [0, 0, 0, 0, 0, 2.0e7], period: 20}}]
line_types:
  - {name: chain, diameter: 0.12, mass_per_length: 290, weight_in_water: 2500, ea: 1.2e9}
lines:
""" % DAMPING
for i, (x, y) in enumerate([(1, 0), (-0.5, 0.866025403784), (-0.5, -0.866025403784)]):
    CASE += ("  - name: l%d\n    end_a: {anchor: [%.6f, %.6f, -200]}\n"
             "    end_b: {body: hull, turret: true, point: [%.6f, %.6f, 0]}\n"
             "    segments: [{type: chain, length: 420, elements: 8}]\n"
             % (i + 1, 350 * x, 350 * y, 10 * x, 10 * y))
CASE += "analysis: {type: dynamic, duration: 30, time_step: 0.05}\n"


def main():
    if len(sys.argv) != 2:
        print("usage: turret_results_test.py FLOATSWEEP")
        return 2
    fs = sys.argv[1]
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "turret.yaml")
        with open(path, "w") as f:
            f.write(CASE)
        out = os.path.join(tmp, "turret.h5")
        r = run([fs, "run", path, "-o", out, "--quiet"])
        check("the turret case runs", r.returncode == 0, r.stderr)
        if r.returncode != 0:
            return TALLY.summary()
        lr = run(["/usr/bin/python3", os.path.join(HERE, "h5py_layout_check.py"), out])
        check("layout", lr.returncode == 0, lr.stdout + lr.stderr)
        with h5py.File(out, "r") as f:
            c = f["cases/turret-cli"]
            check("turret dataset", "bodies/hull/turret" in c, str(list(c["bodies/hull"])))
            d = c["bodies/hull/turret"]
            check("three columns", d.shape[1] == 3, str(d.shape))
            units = d.attrs["units"]
            units = units.decode() if isinstance(units, bytes) else str(units)
            check("units", units == "rad, rad, N m", units)
            t = c["time"][:]
            turret = d[:]
            hull_yaw = c["bodies/hull/motion"][:, 5]
            check("the hull swings", np.max(np.abs(hull_yaw)) > 0.02, str(np.max(np.abs(hull_yaw))))
            check("bearing angle = turntable yaw - hull yaw",
                  np.max(np.abs(turret[:, 1] - (turret[:, 0] - hull_yaw))) < 1e-12)
            rate = np.gradient(turret[:, 1], t)
            err = np.max(np.abs(turret[2:-2, 2] - DAMPING * rate[2:-2]))
            scale = np.max(np.abs(turret[:, 2]))
            check("bearing moment = damping x bearing rate", err < 2e-3 * scale,
                  "%.3e of %.3e" % (err, scale))
            check("the turntable stays (lines hold it)",
                  np.max(np.abs(turret[:, 0])) < 0.2 * np.max(np.abs(hull_yaw)))
        s = run([fs, "summary", out, "--json"])
        check("summary runs", s.returncode == 0, s.stderr)
        if s.returncode == 0:
            text = s.stdout
            check("summary has the turret channels",
                  "bodies/hull/turret_yaw" in text and "bodies/hull/bearing_moment" in text,
                  text[:400])
            json.loads(text)
        # statics under a constant yaw moment: the hull turns M / K (the turret on its axis:
        # the lines do not resist the hull's yaw), the turntable stays with its lines
        moment, k_yaw = 5.0e6, 1.0e8
        spath = os.path.join(tmp, "turned.yaml")
        with open(spath, "w") as f:
            f.write(CASE.replace("{harmonic: {amplitude: [0, 0, 0, 0, 0, 2.0e7], period: 20}}",
                                 "{constant: [0, 0, 0, 0, 0, %g]}" % moment))
        st = run([fs, "static", spath, "--json"])
        check("static runs", st.returncode == 0, st.stderr)
        if st.returncode == 0:
            body = json.loads(st.stdout)["bodies"]["hull"]
            yaw = body["position"][5]
            expected = math.degrees(moment / k_yaw)
            check("static: the hull turns M / K", abs(yaw - expected) < 1e-6 * expected,
                  "%.9f deg against %.9f" % (yaw, expected))
            t = body.get("turret", {})
            check("static: the turntable stays",
                  "turntable_yaw" in t and abs(t["turntable_yaw"]) < 1e-6, str(t))
            check("static: bearing angle = turntable yaw - hull yaw",
                  "bearing_angle" in t and abs(t["bearing_angle"] + yaw) < 1e-6, str(t))
        txt = run([fs, "static", spath])
        check("static text names the turret", "turntable yaw" in txt.stdout, txt.stdout)
    return TALLY.summary()


if __name__ == "__main__":
    sys.exit(main())

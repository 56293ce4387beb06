#!/usr/bin/python3
"""The analyses an engineer runs first on a moored body, checked against closed forms:

- a free decay of a body on linear springs with linear damping: period 2 pi / omega_d and
  damping ratio B / (2 sqrt(K M)) (the decay table's fit, HDF5 and `summary --json`);
- the same decay of two bodies joined by a spring: the other body is held in equilibrium
  with the offset one before the release (so it starts at rest where the spring balances);
- an offset test: the restoring force K x and the mooring spring's tension at each offset,
  and a direction in the horizontal plane (K along it), in HDF5 and `summary --json`.

Usage: /usr/bin/python3 tests/cli/analysis_tables_test.py PATH/TO/floatsweep
"""

import json
import math
import os
import sys
import tempfile

import h5py

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from checks import Tally, run  # noqa: E402

TALLY = Tally()
check = TALLY.check

M, K, B = 1.0e6, 4.0e5, 6.0e4  # kg, N/m, N s/m: omega_n 0.632 rad/s, zeta 0.0474

BODY = """floatsweep: 1
name: %(name)s
environment: {water_depth: 100}
bodies:
  - name: box
    mass: %(M)g
    radii_of_gyration: [5, 5, 5]
    fixed_dofs: [heave, roll, pitch, yaw]
    stiffness: [%(K)g, %(K)g, 0, 0, 0, 0]
    damping: {linear: [%(B)g, %(B)g, 0, 0, 0, 0]}
%(extra)s
analysis: %(analysis)s
"""


def write(folder, name, analysis, extra=""):
    path = os.path.join(folder, name + ".yaml")
    with open(path, "w") as f:
        f.write(BODY % dict(name=name, M=M, K=K, B=B, analysis=analysis, extra=extra))
    return path


def run_case(fs, folder, name, analysis, extra=""):
    case = write(folder, name, analysis, extra)
    out = os.path.join(folder, name + ".h5")
    r = run([fs, "run", case, "-o", out, "--quiet"])
    check(name + " runs", r.returncode == 0, r.stderr)
    s = run([fs, "summary", out, "--json"])
    check(name + " summary --json runs", s.returncode == 0, s.stderr)
    text = run([fs, "summary", out])
    return out, (json.loads(s.stdout)["cases"][name] if s.returncode == 0 else {}), text.stdout


def decay(fs, folder):
    wn = math.sqrt(K / M)
    zeta = B / (2 * math.sqrt(K * M))
    wd = wn * math.sqrt(1 - zeta * zeta)
    out, summary, _ = run_case(fs, folder, "decay", "{type: decay, body: box, dof: surge, "
                               "offset: 5, duration: 200, time_step: 0.05}")
    with h5py.File(out, "r") as f:
        d = f["cases/decay/decay"]
        period = float(d["mean_period"][()])
        ratio = float(d["damping_ratio"][()])
        check("decay: mean period 2 pi / omega_d within 0.2 %",
              abs(period - 2 * math.pi / wd) < 2e-3 * 2 * math.pi / wd, period)
        check("decay: damping ratio within 2 %", abs(ratio - zeta) < 0.02 * zeta, ratio)
        check("decay: p1 = B / M within 2 %", abs(d["p1"][()] - B / M) < 0.02 * B / M,
              d["p1"][()])
        check("decay: the cycles' periods in s", d["period"].attrs["units"] == "s")
        n = d["cycle"].shape[0]
        check("decay: several cycles", n >= 8, n)
        check("decay: amplitudes decay", all(d["amplitude"][i + 1] < d["amplitude"][i]
                                             for i in range(n - 1)))
    check("decay: summary --json has the mean period",
          abs(summary.get("decay", {}).get("mean_period", 0) - period) < 1e-9 * period)
    check("decay: summary --json has the damping ratio",
          abs(summary.get("decay", {}).get("damping_ratio", 0) - ratio) < 1e-9)


def decay_held(fs, folder):
    # a second body joined by a spring of stiffness ks (no load): at the offset the spring
    # stretches by 5 m, and the held equilibrium moves the other body by 5 ks / (K + ks)
    ks = 2.0e5
    extra = """  - name: other
    mass: %g
    radii_of_gyration: [5, 5, 5]
    position: [-50, 0, 0, 0, 0, 0]
    fixed_dofs: [sway, heave, roll, pitch, yaw]
    stiffness: [%g, 0, 0, 0, 0, 0]
    damping: {linear: [%g, 0, 0, 0, 0, 0]}
connections:
  - {name: link, kind: spring, a: {body: box, point: [0, 0, 0]},
     b: {body: other, point: [0, 0, 0]}, stiffness: %g, unstretched_length: 50}""" % (M, K, B, ks)
    out, _, _ = run_case(fs, folder, "decay-held", "{type: decay, body: box, dof: surge, "
                         "offset: 5, duration: 20, time_step: 0.05}", extra)
    with h5py.File(out, "r") as f:
        other = f["cases/decay-held/bodies/other/motion"][0, 0]
        box = f["cases/decay-held/bodies/box/motion"][0, 0]
    expected = -50 + 5 * ks / (K + ks)
    check("decay: the offset body starts at its offset", abs(box - 5.0) < 1e-9, box)
    check("decay: the other body starts in equilibrium with it",
          abs(other - expected) < 1e-6, (other, expected))


def offset(fs, folder):
    offsets = [0, 2, 5, 10]
    extra = """connections:
  - {name: mooring, kind: spring, a: {body: box, point: [0, 0, 0]},
     b: {anchor: [-100, 0, 0]}, stiffness: 1.0e5, unstretched_length: 90}"""
    out, summary, text = run_case(fs, folder, "offset", "{type: offset, body: box, dof: surge, "
                                  "offsets: %s}" % offsets, extra)
    # the body's own stiffness K and the spring 1e5 N/m along x, pretensioned by 10 m: the
    # equilibrium x0 balances K x0 + 1e5 (100 + x0 - 90) = 0
    ks = 1.0e5
    x0 = -ks * 10 / (K + ks)
    with h5py.File(out, "r") as f:
        t = f["cases/offset/offset"]
        force = t["restoring_force"][()]
        tension = t["connections/mooring/tension"][()]
        surge = t["surge"][()]
        check("offset: index in m", t["offset"].attrs["units"] == "m")
        for i, o in enumerate(offsets):
            check("offset %g m: restoring force (K + ks) x" % o,
                  abs(force[i] - (K + ks) * o) < 1e-6 * (K + ks) * max(o, 1), force[i])
            check("offset %g m: the body at x0 + offset" % o, abs(surge[i] - (x0 + o)) < 1e-9)
            check("offset %g m: the spring's tension" % o,
                  abs(tension[i] - ks * (100 + x0 + o - 90)) < 1e-6 * ks, tension[i])
    got = summary.get("offset", {}).get("restoring_force", [])
    check("offset: summary --json has the curve", len(got) == len(offsets) and
          abs(got[-1] - force[-1]) < 1e-6 * abs(force[-1]), got)
    check("offset: summary shows the curve", "restoring_force [N]" in text and "offset [m]" in text,
          text)
    out, summary, _ = run_case(fs, folder, "offset-dir", "{type: offset, body: box, "
                               "direction: 90, offsets: [0, 3]}")
    with h5py.File(out, "r") as f:
        t = f["cases/offset-dir/offset"]
        check("offset along 90 deg: K along it", abs(t["restoring_force"][1] - 3 * K) < 1e-6 * K,
              t["restoring_force"][()])
        check("offset along 90 deg: the body moved in sway", abs(t["sway"][1] - 3) < 1e-9)


def bad(fs, folder):
    case = write(folder, "bad", "{type: offset, body: box, dof: heave, offsets: [1]}")
    r = run([fs, "validate", case])
    check("offset of a fixed DOF is refused", r.returncode != 0 and "heave" in r.stderr, r.stderr)
    case = write(folder, "bad3", "{type: offset, body: box, dof: surge, offsets: [1], "
                 "hold: [surge]}")
    r = run([fs, "validate", case])
    check("holding the DOF the offset moves is refused", r.returncode != 0 and "hold" in r.stderr,
          r.stderr)
    case = write(folder, "bad2", "{type: offset, body: box, dof: surge, offsets: []}")
    r = run([fs, "validate", case])
    check("an empty list of offsets is refused", r.returncode != 0 and "offsets" in r.stderr,
          r.stderr)


def main():
    fs = sys.argv[1]
    with tempfile.TemporaryDirectory() as folder:
        decay(fs, folder)
        decay_held(fs, folder)
        offset(fs, folder)
        bad(fs, folder)
    return TALLY.summary()


if __name__ == "__main__":
    sys.exit(main())

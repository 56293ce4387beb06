#!/usr/bin/python3
"""`floatsweep run --profile`: the time split a user reads to see where a run goes.

Usage: /usr/bin/python3 tests/cli/profile_test.py PATH/TO/floatsweep

Checks: one JSON line with every documented key; the parts add up (assembly, solve and the
water's kinematics within the integration, the integration within the wall time); the
kinematics are timed in a sea and are zero in calm water; steps = duration / time step.
"""

import json
import os
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from checks import Tally, run  # noqa: E402

TALLY = Tally()
check = TALLY.check

KEYS = ["case", "simulated_s", "wall_s", "statics_s", "integration_s", "post_s", "write_s",
        "steps", "newton_iterations", "factorisations", "line_factorisations", "body_refreshes",
        "assembly_s", "solve_s", "kinematics_s", "peak_rss_kib"]


def case(waves):
    return """floatsweep: 1
name: chain-in-waves
environment:
  water_depth: 100
%sline_types:
  - {name: chain, diameter: 0.1, mass_per_length: 60, weight_in_water: 500, ea: 5.0e8,
     cd_normal: 1.2, ca_normal: 1.0}
lines:
  - name: l1
    end_a: {anchor: [-300, 0, -100]}
    end_b: {anchor: [0, 20, -15]}
    segments: [{type: chain, length: 340, elements: 12}]
analysis: {type: dynamic, duration: 60, time_step: 0.1, ramp: 10}
""" % waves


SEA = ("  waves: {spectrum: jonswap, hs: 4.0, tp: 9.0, heading: 20, omega_min: 0.3,"
       " omega_max: 1.8, components: 30}\n")


def main():
    fs = sys.argv[1]
    with tempfile.TemporaryDirectory() as tmp:
        for label, waves in (("sea", SEA), ("calm", "")):
            path = os.path.join(tmp, label + ".yaml")
            with open(path, "w") as f:
                f.write(case(waves))
            r = run([fs, "run", path, "-o", os.path.join(tmp, label + ".h5"), "--quiet",
                     "--profile"])
            check(label + ": the run succeeds", r.returncode == 0, r.stderr)
            lines = [x for x in r.stdout.splitlines() if x.strip()]
            check(label + ": one JSON line on stdout", len(lines) == 1, r.stdout)
            try:
                p = json.loads(lines[-1])
            except (ValueError, IndexError) as e:
                check(label + ": the profile is JSON", False, str(e))
                continue
            missing = [k for k in KEYS if k not in p]
            check(label + ": every documented key", not missing, missing)
            if missing:
                continue
            check(label + ": steps = duration / time step", p["steps"] == 600, p["steps"])
            parts = p["assembly_s"] + p["solve_s"] + p["kinematics_s"]
            check(label + ": assembly + solve + kinematics within the integration",
                  parts <= p["integration_s"] * (1 + 1e-9), (parts, p["integration_s"]))
            check(label + ": the integration within the wall time",
                  p["statics_s"] + p["integration_s"] <= p["wall_s"] * (1 + 1e-9), p)
            if label == "sea":
                check("sea: the water's kinematics are timed", p["kinematics_s"] > 0, p)
            else:
                check("calm: no kinematics", p["kinematics_s"] == 0, p)
    return TALLY.summary()


if __name__ == "__main__":
    sys.exit(main())

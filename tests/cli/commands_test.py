#!/usr/bin/python3
"""The command line as the contract gives it: `static --json`, `validate`, `--version`,
`--help` on every command, and `hydro inspect`.

Usage: /usr/bin/python3 tests/cli/commands_test.py PATH/TO/floatsweep

The static equilibrium of the quick-start case is checked against a hand solution: two
masses on the x axis, moorings k to fixed points, a taut hawser kh, a load P on the shuttle:
    k x1 + kh (x1 - x2 - s0) = 0 ... solved below with numpy, independent of the engine.
"""

import json
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.environ.get("FLOATSWEEP_SOURCE_DIR", os.path.dirname(os.path.dirname(HERE)))
sys.path.insert(0, HERE)
from checks import Tally, run  # noqa: E402

QUICK = os.path.join(ROOT, "campaigns", "quickstart", "two-mass-spring.yaml")

TALLY = Tally()
check = TALLY.check


def static_json(fs):
    r = run([fs, "static", QUICK, "--json"])
    check("static --json exits 0", r.returncode == 0, r.stderr)
    js = json.loads(r.stdout)
    check("static json keys", set(js) == {"bodies", "lines", "connections"}, str(js.keys()))
    # Hand solution. Unknown displacements u1 (fpso) and u2 (shuttle) from their initial
    # positions 0 and -390 m. Hawser stretch: (u1 - 155) - (-390 + u2 + 155) - 30 = 50 + u1 - u2.
    k, kh, p = 2.389e5, 1868.0, -5.0e4
    # fpso:    -k u1 - kh (50 + u1 - u2) = 0;  shuttle: -k u2 + kh (50 + u1 - u2) + p = 0
    a = np.array([[k + kh, -kh], [-kh, k + kh]])
    b = np.array([-50 * kh, 50 * kh + p])
    u1, u2 = np.linalg.solve(a, b)
    fpso = js["bodies"]["fpso"]["position"]
    shuttle = js["bodies"]["shuttle"]["position"]
    check("fpso surge", abs(fpso[0] - u1) < 1e-8, "%r vs %r" % (fpso[0], u1))
    check("shuttle surge", abs(shuttle[0] - (-390 + u2)) < 1e-8, "%r vs %r" % (shuttle[0], u2))
    check("hawser tension", abs(js["connections"]["hawser"]["tension"] - kh * (50 + u1 - u2)) < 1e-4,
          str(js["connections"]["hawser"]))
    check("six numbers per position", len(fpso) == 6 and len(shuttle) == 6)


def simple_commands(fs):
    r = run([fs, "--version"])
    check("--version", r.returncode == 0 and r.stdout.startswith("floatsweep "), r.stdout)
    for cmd in ["run", "static", "summary", "validate", "campaign"]:
        r = run([fs, cmd, "--help"])
        check("%s --help" % cmd, r.returncode == 0 and "Usage" in r.stdout, r.stdout[:200])
    r = run([fs, "validate", QUICK])
    check("validate ok", r.returncode == 0 and "ok" in r.stdout, r.stdout + r.stderr)
    r = run([fs, "validate", os.path.join(ROOT, "campaigns", "quickstart", "campaign.yaml")])
    check("the demo's campaign validates", r.returncode == 0 and "6 cases" in r.stdout,
          r.stdout + r.stderr)
    r = run([fs, "frobnicate"])
    check("unknown command exits non-zero", r.returncode != 0)
    r = run([fs, "summary", QUICK])
    check("summary of a non-HDF5 file is refused", r.returncode == 2 and QUICK in r.stderr,
          r.stderr)


def hydro_inspect(fs):
    root = os.path.join(ROOT, "..", "shared", "data", "hydro", "oc3_hywind_spar", "spar")
    r = run([fs, "hydro", "inspect", os.path.join(ROOT, "no", "such", "set")])
    check("hydro inspect of a missing set exits 2", r.returncode == 2 and ".1" in r.stderr,
          r.stderr)
    if not os.path.exists(root + ".1"):
        print("SKIP hydro inspect on OC3: shared data not found at", root)
        return
    r = run([fs, "hydro", "inspect", root])
    check("hydro inspect lists the data set",
          r.returncode == 0 and "1 body" in r.stdout and "37 headings" in r.stdout, r.stdout)
    # Heave natural period of the OC3 spar with the full system mass 8,066,048 kg (references):
    # published 0.0324 Hz; A33 and C33 from the file.
    case = os.path.join(ROOT, "campaigns", "bench", "oc3-spar-storm.yaml")
    r = run([fs, "hydro", "inspect", root, "--case", case])
    check("hydro inspect gives a heave period", "heave: T =" in r.stdout, r.stdout)


def main():
    fs = sys.argv[1]
    static_json(fs)
    simple_commands(fs)
    hydro_inspect(fs)
    return TALLY.summary()


if __name__ == "__main__":
    sys.exit(main())

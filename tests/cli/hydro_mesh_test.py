#!/usr/bin/python3
"""`floatsweep hydro mesh` as a user runs it.

Usage: /usr/bin/python3 tests/cli/hydro_mesh_test.py PATH/TO/floatsweep

Checks: a box's JSON report has its volume L B T, water plane L B, centre of buoyancy -T/2
and C33 = rho g L B exactly, no hole and its waterline 2 (L + B); the GDF it writes reads back
(`--gdf`) with the same figures; a ship's volume and water plane are C_b L B T and
C_b / C_m L B within 1 %; bad dimensions and an unwritable output exit 2 naming the option or
the path, and write nothing.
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


def main():
    fs = sys.argv[1]
    with tempfile.TemporaryDirectory() as tmp:
        gdf = os.path.join(tmp, "box.gdf")
        r = run([fs, "hydro", "mesh", "--box", "12", "5", "3", "--size", "1", "-o", gdf, "--json"])
        check("box: runs", r.returncode == 0, r.stderr)
        b = json.loads(r.stdout)
        check("box: volume L B T", abs(b["volume_m3"] - 180.0) < 1e-9, b["volume_m3"])
        check("box: water plane L B", abs(b["waterplane_area_m2"] - 60.0) < 1e-9)
        check("box: centre of buoyancy at -T/2", abs(b["centre_of_buoyancy_m"][2] + 1.5) < 1e-12)
        check("box: C33 = rho g L B", abs(b["restoring"][2][2] - 1025 * 9.80665 * 60) < 1e-3)
        check("box: closed below the water", b["open_edges_below_waterline"] == 0)
        check("box: waterline 2 (L + B)", abs(b["waterline_length_m"] - 34.0) < 1e-9)
        check("box: the GDF is written", os.path.exists(gdf))
        r = run([fs, "hydro", "mesh", "--gdf", gdf, "--json"])
        g = json.loads(r.stdout) if r.returncode == 0 else {}
        check("box: the GDF reads back with the same volume and panels",
              g and abs(g["volume_m3"] - b["volume_m3"]) < 1e-9 and g["panels"] == b["panels"],
              r.stderr)

        r = run([fs, "hydro", "mesh", "--ship", "300", "50", "20", "0.8", "0.98", "--json"])
        s = json.loads(r.stdout) if r.returncode == 0 else {}
        check("ship: runs", bool(s), r.stderr)
        if s:
            v, a = 0.8 * 300 * 50 * 20, 0.8 / 0.98 * 300 * 50
            check("ship: volume C_b L B T within 1 %", abs(s["volume_m3"] / v - 1) < 0.01,
                  s["volume_m3"])
            check("ship: water plane C_p L B within 1 %",
                  abs(s["waterplane_area_m2"] / a - 1) < 0.01, s["waterplane_area_m2"])
            check("ship: symmetric", abs(s["centre_of_buoyancy_m"][1]) < 1e-6)

        out = os.path.join(tmp, "never.gdf")
        for args, word in ((["--box", "1", "-2", "3"], "--box"),
                           (["--ship", "300", "50", "20", "0.99", "0.98"], "--ship"),
                           (["--cylinder", "0", "3"], "--cylinder")):
            r = run([fs, "hydro", "mesh"] + args + ["-o", out])
            check("bad %s: exit 2 naming it" % word, r.returncode == 2 and word in r.stderr,
                  (r.returncode, r.stderr))
        check("bad dimensions: nothing written", not os.path.exists(out))
        missing = os.path.join(tmp, "no-such-folder", "x.gdf")
        r = run([fs, "hydro", "mesh", "--box", "1", "2", "3", "-o", missing])
        check("unwritable output: exit 2 naming the path",
              r.returncode == 2 and "no-such-folder" in r.stderr, (r.returncode, r.stderr))
    return TALLY.summary()


if __name__ == "__main__":
    sys.exit(main())

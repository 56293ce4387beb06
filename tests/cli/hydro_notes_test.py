#!/usr/bin/python3
"""Data a WAMIT set holds that this version does not use is said, not passed over.

Usage: /usr/bin/python3 tests/cli/hydro_notes_test.py PATH/TO/floatsweep

A one-body set (the corpus's .1, a full .hst) with a sum-frequency QTF (.12s), a difference
QTF with a bidirectional row (.12d) and state-space files (.ss, .ssexctn): `hydro inspect`
lists a note for each, and `run` of a case that uses the set prints each as a
`floatsweep: warning:` line before anything else.
"""

import os
import shutil
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.environ.get("FLOATSWEEP_SOURCE_DIR", os.path.dirname(os.path.dirname(HERE)))
sys.path.insert(0, HERE)
from checks import Tally, run  # noqa: E402

CORPUS_SET = os.path.join(ROOT, "tests", "bad_inputs", "wamit", "truncated_3")

QTF_ROWS = (" WAMIT Numeric Output -- synthetic\n"
            "  5.0  5.0  0.0  0.0  1  0 0  4.0  0.0\n"
            "  5.0 10.0  0.0  0.0  1  0 0  2.0  1.0\n"
            " 10.0 10.0  0.0  0.0  1  0 0  1.0  0.0\n")
BIDIRECTIONAL_ROW = "  5.0 10.0  0.0 90.0  1  0 0  9.0  9.0\n"

CASE = """floatsweep: 1
name: notes
environment: {water_depth: 100}
hydro:
  - {name: buoy, wamit: set/s}
bodies:
  - name: buoy
    hydro: {set: buoy, body: 1}
    mass: 1000
    displaced_volume: 0.9756
    radii_of_gyration: [1, 1, 1]
    hydrostatics: wamit
    fixed_dofs: [surge, sway, roll, pitch, yaw]
analysis: {type: static}
"""

TALLY = Tally()
check = TALLY.check


def main():
    if len(sys.argv) != 2:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    fs = sys.argv[1]
    with tempfile.TemporaryDirectory(prefix="floatsweep_notes_") as tmp:
        folder = os.path.join(tmp, "set")
        os.mkdir(folder)
        root = os.path.join(folder, "s")
        shutil.copyfile(CORPUS_SET + ".1", root + ".1")
        shutil.copyfile(CORPUS_SET + ".hst", root + ".hst")
        with open(root + ".12s", "w", encoding="utf-8") as f:
            f.write(QTF_ROWS)
        with open(root + ".12d", "w", encoding="utf-8") as f:
            f.write(QTF_ROWS + BIDIRECTIONAL_ROW)
        for ext in (".ss", ".ssexctn"):
            with open(root + ext, "w", encoding="utf-8") as f:
                f.write("state-space fit\n")
        wanted = {
            ".12s": "sum-frequency QTF) read but not used",
            ".12d": "bidirectional, for crossing seas) not used",
            ".ss ": "(state-space fit) not used",
            ".ssexctn": "(state-space fit) not used",
        }
        r = run([fs, "hydro", "inspect", root])
        check("hydro inspect: exit 0", r.returncode == 0, r.stderr)
        notes = [l for l in r.stdout.splitlines() if l.strip().startswith("note:")]
        for ext, text in wanted.items():
            check("hydro inspect names %s" % ext.strip(),
                  any(root + ext.strip() in l and text in l for l in notes), "\n".join(notes))

        case = os.path.join(tmp, "case.yaml")
        with open(case, "w", encoding="utf-8") as f:
            f.write(CASE)
        r = run([fs, "run", case, "-o", os.path.join(tmp, "out.h5"), "--quiet"])
        check("run: exit 0", r.returncode == 0, r.stderr)
        lines = r.stderr.splitlines()
        warnings = [l for l in lines if l.startswith("floatsweep: warning: hydro set buoy: ")]
        for ext, text in wanted.items():
            check("run warns of %s" % ext.strip(),
                  any(root + ext.strip() in l and text in l for l in warnings), r.stderr)
        check("run: the warnings come first", lines[:len(warnings)] == warnings, r.stderr)
    return TALLY.summary()


if __name__ == "__main__":
    sys.exit(main())

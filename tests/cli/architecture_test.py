#!/usr/bin/python3
"""The house rules of docs/architecture.md, read from the code's own #include lines:

- every room of engine/ includes only rooms on lower floors of the table "Floors of engine/"
  in docs/architecture.md (no upward or sideways arrow), and every room is in that table;
- engine/ includes nothing of io/ or scheduler/, io/ nothing of scheduler/;
- HDF5 is included only under io/;
- no header has `using namespace`.

Usage: /usr/bin/python3 tests/cli/architecture_test.py [ignored: the binary ctest passes]
"""

import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.environ.get("FLOATSWEEP_SOURCE_DIR", os.path.dirname(os.path.dirname(HERE)))
sys.path.insert(0, HERE)
from checks import Tally  # noqa: E402

TALLY = Tally()
check = TALLY.check
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^">]+)[">]', re.M)


def sources(top):
    for folder, _, files in os.walk(os.path.join(ROOT, top)):
        for f in sorted(files):
            if f.endswith((".cpp", ".hpp")):
                yield os.path.join(folder, f)


def floors():
    """{room: floor} from the table under '## Floors of engine/' (floor 0 at the bottom)."""
    text = open(os.path.join(ROOT, "docs", "architecture.md")).read()
    section = text.split("## Floors of engine/", 1)[1].split("\n## ", 1)[0]
    out = {}
    for row in section.splitlines():
        cells = [c.strip() for c in row.strip().strip("|").split("|")]
        if len(cells) < 2 or not cells[0].isdigit():
            continue
        for room in re.findall(r"`([a-z_]+)/`", cells[1]):
            out[room] = int(cells[0])
    return out


def main():
    level = floors()
    check("docs/architecture.md lists the floors of engine/", len(level) > 5, str(level))
    rooms = sorted(d for d in os.listdir(os.path.join(ROOT, "engine"))
                   if os.path.isdir(os.path.join(ROOT, "engine", d)))
    for r in rooms:
        check("engine/%s/ has a floor in docs/architecture.md" % r, r in level)
    bad = []
    for path in sources("engine"):
        room = os.path.relpath(path, os.path.join(ROOT, "engine")).split(os.sep)[0]
        for inc in INCLUDE.findall(open(path).read()):
            parts = inc.split("/")
            if parts[0] in ("io", "scheduler"):
                bad.append("%s includes %s (engine/ is below io/ and scheduler/)" % (path, inc))
            if parts[0] != "engine" or len(parts) < 3 or parts[1] == room:
                continue
            to = parts[1]
            if room in level and to in level and level[to] >= level[room]:
                bad.append("%s (floor %d) includes %s (floor %d)"
                           % (os.path.relpath(path, ROOT), level[room], inc, level[to]))
    check("engine/: every include goes down a floor", not bad, "\n  " + "\n  ".join(bad))
    up = [p for p in sources("io") for inc in INCLUDE.findall(open(p).read())
          if inc.startswith("scheduler/")]
    check("io/ includes nothing of scheduler/", not up, str(up))
    hdf5 = [os.path.relpath(p, ROOT) for top in ("engine", "scheduler") for p in sources(top)
            for inc in INCLUDE.findall(open(p).read()) if inc in ("hdf5.h", "hdf5_hl.h")
            or inc.startswith("io/h5_")]
    check("HDF5 only in io/", not hdf5, str(hdf5))
    using = [os.path.relpath(p, ROOT) for top in ("engine", "io", "scheduler")
             for p in sources(top) if p.endswith(".hpp")
             and re.search(r"^\s*using\s+namespace\b", open(p).read(), re.M)]
    check("no `using namespace` in headers", not using, str(using))
    return TALLY.summary()


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""Bad case files make the command line fail cleanly.

Usage: bad_input_test.py PATH/TO/floatsweep

For every tests/cli/bad_inputs/*.yaml, whose first lines are
    # expect: <a substring of the error message>
    # at: <line>            (or  # at: <file>:<line>  when the error is in a CSV it names)
runs `floatsweep validate FILE` and `floatsweep run FILE -o TMP/out.h5` and checks that
each exits with 2, that stderr has a line `floatsweep: error: ...` holding `FILE:LINE`
(basename) and the expected text, and that no out.h5 nor out.h5.tmp* is left behind.
Prints PASS/FAIL per file and `N passed, M failed`; exits non-zero if any failed.
"""

import pathlib
import re
import subprocess
import sys
import tempfile

INPUT_ERROR_EXIT = 2
TIMEOUT_S = 60


def read_header(path):
    """The `# expect:` and `# at:` values of a bad input (None when missing)."""
    expect = at = None
    with open(path, encoding="utf-8") as f:
        for line in f:
            if not line.startswith("#"):
                break
            m = re.match(r"#\s*expect:\s*(.*?)\s*$", line)
            if m:
                expect = m.group(1)
            m = re.match(r"#\s*at:\s*(.*?)\s*$", line)
            if m:
                at = m.group(1)
    return expect, at


def location_pattern(yaml_path, at):
    """A regex for `BASENAME:LINE` not followed by another digit."""
    if ":" in at:
        name, line = at.rsplit(":", 1)
    else:
        name, line = yaml_path.name, at
    return re.compile(re.escape(name) + ":" + re.escape(line) + r"(?!\d)")


def check_run(binary, args, yaml_path, expect, where, out_dir):
    """Problems found with one invocation (empty list: it behaved)."""
    problems = []
    try:
        proc = subprocess.run([binary, *args], capture_output=True, text=True,
                              timeout=TIMEOUT_S, stdin=subprocess.DEVNULL)
    except subprocess.TimeoutExpired:
        return [f"timed out after {TIMEOUT_S} s"]
    except OSError as e:
        return [f"cannot run {binary}: {e}"]
    label = " ".join(args[:1])
    if proc.returncode != INPUT_ERROR_EXIT:
        problems.append(f"{label}: exit code {proc.returncode}, expected {INPUT_ERROR_EXIT}")
    error_lines = [l for l in proc.stderr.splitlines() if l.startswith("floatsweep: error: ")]
    if not error_lines:
        problems.append(f"{label}: no 'floatsweep: error: ' line on stderr")
    elif not any(where.search(l) and expect in l for l in error_lines):
        problems.append(f"{label}: wanted {where.pattern!r} and {expect!r} in one error line")
    if problems:
        problems.append(f"{label}: stderr was: {proc.stderr.strip()!r}")
    leftovers = sorted(p.name for p in out_dir.glob("out.h5*"))
    if leftovers:
        problems.append(f"{label}: left behind {', '.join(leftovers)}")
    return problems


def main():
    if len(sys.argv) != 2:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    binary = sys.argv[1]
    inputs = sorted((pathlib.Path(__file__).resolve().parent / "bad_inputs").glob("*.yaml"))
    if not inputs:
        print("FAIL no bad inputs found")
        print("0 passed, 1 failed")
        return 1
    passed = failed = 0
    for path in inputs:
        expect, at = read_header(path)
        problems = []
        if not expect or not at:
            problems.append("missing '# expect:' or '# at:' header")
        else:
            where = location_pattern(path, at)
            with tempfile.TemporaryDirectory(prefix="floatsweep_bad_") as tmp:
                out_dir = pathlib.Path(tmp)
                out = out_dir / "out.h5"
                problems += check_run(binary, ["validate", str(path)], path, expect, where,
                                      out_dir)
                problems += check_run(binary, ["run", str(path), "-o", str(out)], path,
                                      expect, where, out_dir)
        if problems:
            failed += 1
            print(f"FAIL {path.name}")
            for p in problems:
                print(f"     {p}")
        else:
            passed += 1
            print(f"PASS {path.name}")
    print(f"{passed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())

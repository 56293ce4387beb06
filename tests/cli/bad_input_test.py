#!/usr/bin/python3
"""Bad inputs make the command line fail cleanly: the corpus in tests/bad_inputs/.

Usage: bad_input_test.py PATH/TO/floatsweep

For every tests/bad_inputs/*.yaml (a case file or a campaign file; the WAMIT and CSV files
they name sit beside them), whose first lines are
    # expect: <a substring of the error message>
    # at: <line>            (or  # at: <file>:<line>  when the error is in a CSV or WAMIT
                             file it names)
    # key: <key path>       (the key path the message must name; without it the message
                             must name some key path; `none` for a YAML syntax error)
runs `floatsweep validate FILE` and then, for a case file, `floatsweep run FILE -o
TMP/out.h5 --overwrite` with TMP/out.h5 an earlier run's results; for a campaign file
`floatsweep campaign FILE -o TMP/new.h5`. Each must exit with 2, print a line
`floatsweep: error: ...` holding `FILE:LINE` (basename), the key and the expected text,
leave the earlier results byte-identical, and leave no new file (new.h5, new.h5.d, *.tmp-*).
Prints PASS/FAIL per file and `N passed, M failed`; exits non-zero if any failed.
"""

import hashlib
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile

INPUT_ERROR_EXIT = 2
TIMEOUT_S = 60


HERE = pathlib.Path(__file__).resolve().parent
CORPUS = HERE.parent / "bad_inputs"
QUICK = HERE.parent.parent / "campaigns" / "quickstart" / "two-mass-spring.yaml"


def read_header(path):
    """The `# expect:`, `# at:` and `# key:` values of a bad input (None when missing)."""
    values = {"expect": None, "at": None, "key": None}
    with open(path, encoding="utf-8") as f:
        for line in f:
            if not line.startswith("#"):
                break
            for name in values:
                m = re.match(r"#\s*" + name + r":\s*(.*?)\s*$", line)
                if m:
                    values[name] = m.group(1)
    return values["expect"], values["at"], values["key"]


def is_campaign(path):
    with open(path, encoding="utf-8") as f:
        return any(line.startswith("floatsweep_campaign") for line in f)


def names_key(line, where, key):
    """Whether the error line names the key: `key` itself, or any key path right after the
    location (`FILE:LINE[:COL]: KEY: expected ...`) when no key is given; `none`: no key."""
    key = key.split()[0] if key else None  # words after the key are a comment
    if key == "none":
        return True
    if key:
        return key in line
    m = where.search(line)
    rest = line[m.end():] if m else ""
    return re.match(r"(:\d+)?: [A-Za-z_][^ :]*(, field [^ :]+)?: expected", rest) is not None


def digest(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def location_pattern(yaml_path, at):
    """A regex for `BASENAME:LINE` not followed by another digit."""
    if ":" in at:
        name, line = at.rsplit(":", 1)
    else:
        name, line = yaml_path.name, at
    return re.compile(re.escape(name) + ":" + re.escape(line) + r"(?!\d)")


def check_run(binary, args, expect, where, key, out_dir, earlier):
    """Problems found with one invocation (empty list: it behaved). `earlier`: (path, digest)
    of the earlier results that must stay byte-identical."""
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
    elif not any(where.search(l) and expect in l and names_key(l, where, key)
                 for l in error_lines):
        problems.append(f"{label}: wanted {where.pattern!r}, {expect!r} and key {key!r} in one "
                        "error line")
    if problems:
        problems.append(f"{label}: stderr was: {proc.stderr.strip()!r}")
    path, before = earlier
    if digest(path) != before:
        problems.append(f"{label}: the earlier results {path.name} changed")
    leftovers = sorted(p.name for p in out_dir.iterdir() if p.name != path.name)
    if leftovers:
        problems.append(f"{label}: left behind {', '.join(leftovers)}")
    return problems


def main():
    if len(sys.argv) != 2:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    binary = sys.argv[1]
    inputs = sorted(CORPUS.glob("*.yaml"))
    if not inputs:
        print("FAIL no bad inputs found")
        print("0 passed, 1 failed")
        return 1
    passed = failed = 0
    with tempfile.TemporaryDirectory(prefix="floatsweep_bad_") as tmp:
        # one earlier run's results, copied into each input's folder
        reference = pathlib.Path(tmp) / "reference.h5"
        proc = subprocess.run([binary, "run", str(QUICK), "-o", str(reference), "--quiet"],
                              capture_output=True, text=True, timeout=TIMEOUT_S)
        if proc.returncode != 0:
            print(f"FAIL cannot write the earlier results: {proc.stderr.strip()!r}")
            print("0 passed, 1 failed")
            return 1
        for n, path in enumerate(inputs):
            expect, at, key = read_header(path)
            problems = []
            if not expect or not at:
                problems.append("missing '# expect:' or '# at:' header")
            else:
                where = location_pattern(path, at)
                out_dir = pathlib.Path(tmp) / str(n)
                out_dir.mkdir()
                out = out_dir / "out.h5"
                shutil.copyfile(reference, out)
                earlier = (out, digest(out))
                problems += check_run(binary, ["validate", str(path)], expect, where, key,
                                      out_dir, earlier)
                if is_campaign(path):
                    args = ["campaign", str(path), "-o", str(out_dir / "new.h5"), "--quiet"]
                else:
                    args = ["run", str(path), "-o", str(out), "--overwrite", "--quiet"]
                problems += check_run(binary, args, expect, where, key, out_dir, earlier)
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

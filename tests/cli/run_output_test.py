#!/usr/bin/python3
"""`floatsweep run CASE -o OUT` destroys nothing and checks OUT before computing.

Usage: /usr/bin/python3 tests/cli/run_output_test.py PATH/TO/floatsweep

- OUT the case file itself, a text file, a folder, a campaign index, or an earlier run's
  results without --overwrite: exit 2, the file byte-identical (and a campaign's OUT.h5.d
  untouched); with --overwrite an earlier run's results are replaced.
- OUT in a missing folder, under a regular file, in /proc, or empty: exit 3 in plain words
  ("cannot be written"), without computing: a case of 10^6 simulated seconds (minutes of
  work) returns within seconds, and no HDF5 internals in the message.
- a campaign file given to `run`: exit 2, the message names `floatsweep campaign`.
- SIGINT or SIGTERM during the time integration: exit 128 + the signal, the results up to
  then written, marked failed with "interrupted", shorter than the whole run; a warning of
  its 10^7 steps before it starts, and a progress line within the first seconds even when
  stderr is not a terminal (docs/usage.md).
"""

import hashlib
import os
import signal
import subprocess
import sys
import tempfile
import time

import h5py

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.environ.get("FLOATSWEEP_SOURCE_DIR", os.path.dirname(os.path.dirname(HERE)))
sys.path.insert(0, HERE)
from checks import Tally, run  # noqa: E402

QUICK = os.path.join(ROOT, "campaigns", "quickstart", "two-mass-spring.yaml")
QUICK_CAMPAIGN = os.path.join(ROOT, "campaigns", "quickstart", "campaign.yaml")
LONG_BASE = os.path.join(ROOT, "campaigns", "bench", "two-mass-spring-3h.yaml")
LONG_DURATION_S = 1.0e6  # minutes of computing: a check that takes seconds computed nothing

TALLY = Tally()
check = TALLY.check


def digest(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def long_case(tmp):
    """The 3-hour benchmark case made 10^6 s long, sampled every 10 s."""
    with open(LONG_BASE, encoding="utf-8") as f:
        text = f.read()
    text = text.replace("duration: 10800", "duration: %g" % LONG_DURATION_S)
    text = text.replace("output_interval: 0.5", "output_interval: 10")
    path = os.path.join(tmp, "long.yaml")
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)
    return path


def refusals(fs, tmp):
    case = os.path.join(tmp, "case.yaml")
    with open(QUICK, encoding="utf-8") as f, open(case, "w", encoding="utf-8") as g:
        g.write(f.read())
    earlier = os.path.join(tmp, "earlier.h5")
    r = run([fs, "run", case, "-o", earlier, "--quiet"])
    check("a first run writes its results", r.returncode == 0, r.stderr)
    text = os.path.join(tmp, "notes.txt")
    with open(text, "w", encoding="utf-8") as f:
        f.write("not results\n")
    index = os.path.join(tmp, "camp.h5")
    r = run([fs, "campaign", QUICK_CAMPAIGN, "-o", index, "--quiet"])
    check("a campaign writes its index", r.returncode == 0, r.stderr)
    folder_digest = sorted(os.listdir(index + ".d"))
    for label, target, extra, wanted in [
        ("the case file itself", case, ["--overwrite"], "case file itself"),
        ("a text file", text, ["--overwrite"], "not a FloatSweep results file"),
        ("a campaign index", index, ["--overwrite"], "index of a campaign"),
        ("an earlier run without --overwrite", earlier, [], "--overwrite"),
    ]:
        before = digest(target)
        r = run([fs, "run", case, "-o", target, "--quiet", *extra])
        check("refuses %s: exit 2" % label, r.returncode == 2, "%d %r" % (r.returncode, r.stderr))
        check("refuses %s: says why" % label, wanted in r.stderr and target in r.stderr, r.stderr)
        check("refuses %s: byte-identical" % label, digest(target) == before)
    check("the campaign's folder is untouched", sorted(os.listdir(index + ".d")) == folder_digest)
    r = run([fs, "run", case, "-o", tmp, "--quiet", "--overwrite"])
    check("refuses a folder: exit 2", r.returncode == 2 and "folder" in r.stderr, r.stderr)
    before = digest(earlier)
    time.sleep(1.1)  # the `created` attribute has one-second resolution
    r = run([fs, "run", case, "-o", earlier, "--quiet", "--overwrite"])
    check("--overwrite replaces an earlier run's results", r.returncode == 0, r.stderr)
    check("--overwrite: a new file", digest(earlier) != before)
    with h5py.File(earlier, "r") as h5:
        check("--overwrite: a results file", h5.attrs["format"] == b"floatsweep-results"
              or h5.attrs["format"] == "floatsweep-results")
    leftovers = [n for n in os.listdir(tmp) if ".tmp-" in n]
    check("no temporary files left", not leftovers, str(leftovers))


def unwritable(fs, tmp):
    case = long_case(tmp)
    regular = os.path.join(tmp, "regular")
    with open(regular, "w", encoding="utf-8") as f:
        f.write("x")
    for label, target in [
        ("a missing folder", os.path.join(tmp, "no", "such", "out.h5")),
        ("under a regular file", os.path.join(regular, "out.h5")),
        ("/proc", "/proc/floatsweep-out.h5"),
        ("an empty name", ""),
    ]:
        t0 = time.monotonic()
        r = run([fs, "run", case, "-o", target, "--quiet"])
        elapsed = time.monotonic() - t0
        check("output %s: exit 3" % label, r.returncode == 3, "%d %r" % (r.returncode, r.stderr))
        check("output %s: plain words" % label,
              "cannot be written" in r.stderr and "nothing was run" in r.stderr
              and "flags" not in r.stderr, r.stderr)
        check("output %s: checked before computing (%.1f s)" % (label, elapsed), elapsed < 10.0)


def campaign_file(fs):
    r = run([fs, "run", QUICK_CAMPAIGN, "-o", "/tmp/never-written.h5"])
    check("run CAMPAIGN.yaml: exit 2", r.returncode == 2, r.stderr)
    check("run CAMPAIGN.yaml: says to use floatsweep campaign",
          "is a campaign file" in r.stderr and "floatsweep campaign" in r.stderr, r.stderr)
    check("run CAMPAIGN.yaml: writes nothing", not os.path.exists("/tmp/never-written.h5"))


def interrupted(fs, tmp, sig):
    case = long_case(tmp)
    out = os.path.join(tmp, "killed-%d.h5" % sig)
    proc = subprocess.Popen([fs, "run", case, "-o", out], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, stdin=subprocess.DEVNULL)
    time.sleep(3.5)  # past the first progress line (2 s), well before the end
    proc.send_signal(sig)
    try:
        _, err = proc.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        proc.kill()
        check("signal %d ends the run" % sig, False)
        return
    name = signal.Signals(sig).name
    check("%s: exit %d" % (name, 128 + sig), proc.returncode == 128 + sig,
          "%d %r" % (proc.returncode, err))
    check("%s: a progress line within the first seconds, in a log too" % name,
          "real time" in err, err)
    # 10^6 s at 0.1 s: 10^7 steps, the size past which a run is announced (docs/usage.md)
    first = err.splitlines()[0] if err else ""
    check("%s: the run's size announced before it starts" % name,
          first.startswith("floatsweep: warning: ") and "1e+07 time steps" in first, err)
    check("%s: the results are kept" % name, os.path.exists(out), err)
    if not os.path.exists(out):
        return
    with h5py.File(out, "r") as h5:
        group = h5["cases"][list(h5["cases"].keys())[0]]
        status = group.attrs["status"]
        status = status.decode() if isinstance(status, bytes) else status
        error = group.attrs["error"]
        error = error.decode() if isinstance(error, bytes) else error
        t = group["time"][:]
    check("%s: marked failed" % name, status == "failed", status)
    check("%s: the error says interrupted" % name, "interrupted" in error, error)
    check("%s: the record stops early (%g s of %g)" % (name, t[-1], LONG_DURATION_S),
          0 < t[-1] < LONG_DURATION_S)


def main():
    if len(sys.argv) != 2:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    fs = sys.argv[1]
    with tempfile.TemporaryDirectory(prefix="floatsweep_out_") as tmp:
        refusals(fs, tmp)
        unwritable(fs, tmp)
        campaign_file(fs)
        interrupted(fs, tmp, signal.SIGINT)
        interrupted(fs, tmp, signal.SIGTERM)
    return TALLY.summary()


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""A campaign killed part-way and resumed loses and repeats nothing.

Usage: /usr/bin/python3 tests/cli/campaign_resume_test.py PATH/TO/floatsweep

Starts a campaign under `mpirun -np 2` in a session of its own, SIGKILLs all of it (mpirun
and its ranks, which mpirun puts in process groups of their own) once a few cases are written, and checks that OUT.h5 still opens
with h5py and lists only complete cases. Without --resume the same command refuses to
touch the results (exit 2). With --resume it runs the rest, leaves the finished cases'
files untouched, and ends with every case exactly once, identical to an uninterrupted
serial run. Resuming a finished campaign runs nothing.
"""

import os
import signal
import subprocess
import sys
import tempfile
import time

import h5py

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from campaign_run_test import case_ids, make_campaign, mpirun, same_cases, text  # noqa: E402
from checks import Tally, run  # noqa: E402

TALLY = Tally()
check = TALLY.check

# 12 cases of about 0.1 to 0.3 s each.
PARAMETERS = """  stiffness: {path: connections[hawser].stiffness, values: [934, 1868, 2802, 3736]}
  mean_load: {path: bodies[shuttle].loads[0].constant[0], values: [-5.0e4, -1.0e5, -1.5e5]}
"""


def finished_files(folder):
    if not os.path.isdir(folder):
        return []
    return sorted(n for n in os.listdir(folder) if n.endswith(".h5"))


def session_members(sid):
    """Every process of session `sid`. mpirun puts each rank in a process group of its
    own, so killing mpirun's group would orphan the ranks: kill the session instead."""
    pids = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open("/proc/%s/stat" % entry) as fh:
                fields = fh.read().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[3]) == sid:  # after "pid (comm)": state ppid pgrp session
            pids.append(int(entry))
    return pids


def kill_session(sid):
    for _ in range(3):  # again, in case one forked meanwhile
        for pid in session_members(sid):
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass


def kill_part_way(fs, campaign, out):
    cmd = mpirun(2) + [fs, "campaign", campaign, "-o", out, "--quiet", "--index-interval", "0"]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                            start_new_session=True)
    deadline = time.time() + 60
    while len(finished_files(out + ".d")) < 3 and proc.poll() is None and time.time() < deadline:
        time.sleep(0.02)
    kill_session(proc.pid)  # mpirun and every rank with it
    proc.wait()
    while session_members(proc.pid):
        time.sleep(0.01)
    done = finished_files(out + ".d")
    check("killed part-way", 3 <= len(done) < 12, "%d case files" % len(done))
    return done


def killed_file_is_readable(out, files):
    try:
        with h5py.File(out, "r") as f:
            listed = list(f["cases"])
            table = [text(v) for v in f["campaign/id"][()]]
            complete = all(text(f["cases"][c].attrs["status"]) in ("done", "failed") and
                           f["cases"][c]["time"].shape[0] > 0 for c in listed)
        check("killed OUT.h5 opens and lists only complete cases",
              complete and sorted(listed) == sorted(table) and
              set(c + ".h5" for c in listed) <= set(files), "%s vs %s" % (listed, files))
    except (OSError, KeyError) as e:
        check("killed OUT.h5 opens with h5py", False, str(e))
    leftovers = [n for n in os.listdir(out + ".d") if ".tmp-" in n]
    return leftovers


def stamps(folder, names):
    return {n: (os.stat(os.path.join(folder, n)).st_ino, os.stat(os.path.join(folder, n)).st_mtime_ns)
            for n in names}


def main():
    fs = sys.argv[1]
    with tempfile.TemporaryDirectory() as tmp:
        campaign = make_campaign(os.path.join(tmp, "c"), PARAMETERS, duration=1600)
        reference = os.path.join(tmp, "reference.h5")
        r = run([fs, "campaign", campaign, "-o", reference, "--quiet"])
        check("uninterrupted run", r.returncode == 0, r.stderr)
        ids = case_ids(reference)
        check("12 cases", len(ids) == 12, str(ids))

        out = os.path.join(tmp, "killed.h5")
        files = kill_part_way(fs, campaign, out)
        leftovers = killed_file_is_readable(out, files)
        before = stamps(out + ".d", files)

        r = run([fs, "campaign", campaign, "-o", out, "--quiet"])
        check("without --resume: exit 2", r.returncode == 2 and "--resume" in r.stderr,
              "rc=%d %s" % (r.returncode, r.stderr))
        check("without --resume: nothing touched", stamps(out + ".d", files) == before)

        r = run(mpirun(2) + [fs, "campaign", campaign, "-o", out, "--resume"])
        check("resume exits 0", r.returncode == 0, r.stdout + r.stderr)
        check("resume reports the finished cases",
              "%d of 12 cases already finished" % len(files) in r.stderr, r.stderr)
        check("finished cases not redone", stamps(out + ".d", files) == before)
        resumed = case_ids(out)
        check("every case exactly once", sorted(resumed) == sorted(ids) and
              len(set(resumed)) == len(resumed), str(resumed))
        diff = same_cases(reference, out, ids)
        check("identical to the uninterrupted run", diff == "", diff)
        check("no temporary files left", not [n for n in os.listdir(out + ".d") if ".tmp-" in n],
              str(leftovers))

        all_files = finished_files(out + ".d")
        stamp_all = stamps(out + ".d", all_files)
        r = run([fs, "campaign", campaign, "-o", out, "--resume", "--quiet"])
        check("resuming a finished campaign runs nothing",
              r.returncode == 0 and stamps(out + ".d", all_files) == stamp_all, r.stderr)
    return TALLY.summary()


if __name__ == "__main__":
    sys.exit(main())

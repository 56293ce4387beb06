#!/usr/bin/python3
"""Runs the benchmark cases and prints their figures. Called by scripts/bench."""

import json
import os
import subprocess
import sys
import tempfile


def run_profiled(fs, case, out):
    r = subprocess.run([fs, "run", case, "-o", out, "--quiet", "--profile"],
                       capture_output=True, text=True, check=True)
    return json.loads(r.stdout.strip().splitlines()[-1])


def two_mass_spring(fs, root, tmp):
    case = os.path.join(root, "campaigns", "bench", "two-mass-spring-3h.yaml")
    runs = [run_profiled(fs, case, os.path.join(tmp, "tms.h5")) for _ in range(3)]
    best = min(runs, key=lambda p: p["wall_s"])  # the least disturbed of three
    print("two-mass-spring, 3 simulated hours, dt = 0.1 s (best of 3)")
    print("  wall time            %10.3f s" % best["wall_s"])
    print("  real-time factor     %10.0f x" % (best["simulated_s"] / best["wall_s"]))
    print("  steps per second     %10.0f" % (best["steps"] / best["integration_s"]))
    print("  Newton iterations    %10.2f per step" % (best["newton_iterations"] / best["steps"]))
    print("  peak memory          %10.1f MiB" % (best["peak_rss_kib"] / 1024.0))
    print("  HDF5 write share     %10.1f %% of the run" % (100.0 * best["write_s"] / best["wall_s"]))
    print("  statistics/spectra   %10.1f %% of the run" % (100.0 * best["post_s"] / best["wall_s"]))


def main():
    fs, root = sys.argv[1], sys.argv[2]
    with tempfile.TemporaryDirectory() as tmp:
        two_mass_spring(fs, root, tmp)


if __name__ == "__main__":
    main()

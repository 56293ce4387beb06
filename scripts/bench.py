#!/usr/bin/python3
"""Runs the benchmark cases and prints their figures. Called by scripts/bench."""

import json
import os
import subprocess
import sys
import tempfile


def run_profiled(fs, case, out):
    r = subprocess.run([fs, "run", case, "-o", out, "--overwrite", "--quiet", "--profile"],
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


def run_campaign(fs, campaign, out, ranks):
    """One `floatsweep campaign --profile` (under mpirun for more than one rank)."""
    launcher = [] if ranks == 1 else ["mpirun", "--allow-run-as-root", "--oversubscribe",
                                      "-np", str(ranks)]
    r = subprocess.run(launcher + [fs, "campaign", campaign, "-o", out, "--quiet", "--profile"],
                       capture_output=True, text=True, check=True)
    return json.loads(r.stdout.strip().splitlines()[-1])


def campaign_64(fs, root, tmp):
    folder = os.path.join(root, "campaigns", "bench", "campaign-64")
    c64, c16 = os.path.join(folder, "campaign.yaml"), os.path.join(folder, "campaign-16.yaml")
    out = lambda name: os.path.join(tmp, name + ".h5")  # noqa: E731
    one = run_campaign(fs, c64, out("c64-1"), 1)
    two = run_campaign(fs, c64, out("c64-2"), 2)
    one16 = run_campaign(fs, c16, out("c16-1"), 1)
    two16 = run_campaign(fs, c16, out("c16-2"), 2)
    rate = lambda p: 60.0 * p["cases_run"] / p["wall_s"]  # noqa: E731
    print("campaign-64: 64 cases of the two-mass-spring model, 20 simulated minutes each")
    print("  1 rank               %10.1f cases/min (%.1f s)" % (rate(one), one["wall_s"]))
    print("  2 ranks (mpirun)     %10.1f cases/min (%.1f s; master also computes: %d of 64)"
          % (rate(two), two["wall_s"], two["local_cases"]))
    print("  throughput 2 / 1     %10.2f (target >= 1.8)" % (rate(two) / rate(one)))
    # Overhead: CPU time of the master's main thread (scheduling, messages, per-case files,
    # index rebuilds); its share against the CPU time the cases took, from the serial run
    # where both are measured in one process.
    per_case = lambda p: 1000.0 * p["master_cpu_s"] / p["cases_run"]  # noqa: E731
    share = one["master_cpu_s"] / (one["master_cpu_s"] + one["local_compute_cpu_s"])
    print("  scheduler + HDF5     %10.1f ms per case (1 rank), %.1f ms (2 ranks)"
          % (per_case(one), per_case(two)))
    print("  overhead share       %10.1f %% of the run (target < 5 %%)" % (100.0 * share))
    print("    per-case files     %10.1f ms wall per case" % (1000.0 * one["case_write_s"] / 64))
    print("    index OUT.h5       %10.1f ms wall per rebuild, %d rebuilds"
          % (1000.0 * one["index_write_s"] / max(1, one["index_rebuilds"]), one["index_rebuilds"]))
    print("  master peak memory   %10.1f MiB for 16 cases, %.1f MiB for 64 (1 rank)"
          % (one16["peak_rss_kib"] / 1024.0, one["peak_rss_kib"] / 1024.0))
    print("                       %10.1f MiB for 16 cases, %.1f MiB for 64 (2 ranks)"
          % (two16["peak_rss_kib"] / 1024.0, two["peak_rss_kib"] / 1024.0))


def main():
    fs, root = sys.argv[1], sys.argv[2]
    with tempfile.TemporaryDirectory() as tmp:
        two_mass_spring(fs, root, tmp)
        campaign_64(fs, root, tmp)


if __name__ == "__main__":
    main()

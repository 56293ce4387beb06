#!/usr/bin/python3
"""Post-processing benchmarks (issue 14). Called by scripts/bench.

- rainflow and Miner damage on a 10-million-sample tension record: `floatsweep post
  fatigue` on a results file holding one such channel (a narrow-band Gaussian tension
  written here with h5py in the results layout), timed whole (reading, counting, damage,
  the crash-safe rewrite) and printed as samples per second;
- the post-processing of the 64-case campaign (campaigns/bench/campaign-64, its hawser
  rated with API RP 2SK's studless chain curve) against the campaign's own run time
  (target: under 5 %).
"""

import os
import subprocess
import sys
import tempfile
import time

import h5py
import numpy as np

CASE_YAML = """floatsweep: 1
name: record
environment: {water_depth: 100}
bodies: []
connections:
  - {name: hawser, kind: spring, a: {anchor: [0, 0, 0]}, b: {anchor: [1, 0, 0]},
     stiffness: 1, unstretched_length: 1, mbl: 1.0e7,
     fatigue: {curve: api-2sk-studless-chain}}
analysis: {type: dynamic, duration: 1, time_step: 0.1}
"""


def big_record(path, samples):
    """A results file with one case whose hawser tension is a narrow-band Gaussian."""
    rng = np.random.default_rng(1)
    dt = 0.25
    t = np.arange(samples) * dt
    x = np.full(samples, 2.0e6)
    for w in rng.uniform(0.45, 0.55, 16):
        x += 2.0e5 / 4.0 * np.cos(w * t + rng.uniform(0, 2 * np.pi))
    with h5py.File(path, "w") as f:
        f.attrs["format"] = "floatsweep-results"
        f.attrs["version"] = np.int32(1)
        f.attrs["program_version"] = "bench"
        f.attrs["created"] = "bench"
        c = f.create_group("cases/record")
        for k, v in (("status", "done"), ("error", ""), ("parameters", "{}")):
            c.attrs[k] = v
        c.attrs["wall_time_s"] = 0.0
        c["input"] = CASE_YAML
        c["time"] = t
        c["time"].attrs["units"] = "s"
        d = c.create_dataset("connections/hawser/tension", data=x)
        d.attrs["units"] = "N"


def timed(args):
    t0 = time.perf_counter()
    subprocess.run(args, check=True, capture_output=True, text=True)
    return time.perf_counter() - t0


def main():
    fs, root = sys.argv[1], sys.argv[2]
    with tempfile.TemporaryDirectory() as tmp:
        n = 10_000_000
        rec = os.path.join(tmp, "record.h5")
        big_record(rec, n)
        best = min(timed([fs, "post", "fatigue", rec]) for _ in range(3))
        print("rainflow and Miner damage, one 10,000,000-sample tension record (best of 3)")
        print("  post fatigue         %10.2f s (read, count, damage, rewrite)" % best)
        print("  throughput           %10.3g samples/s" % (n / best))

        folder = os.path.join(tmp, "c64")
        os.makedirs(folder)
        src = os.path.join(root, "campaigns", "bench", "campaign-64")
        with open(os.path.join(src, "base.yaml")) as fh:
            base = fh.read()
        base = base.replace("    unstretched_length: 30.0\n    tension_only: true\n",
                            "    unstretched_length: 30.0\n    tension_only: true\n"
                            "    mbl: 5.0e6\n    fatigue: {curve: api-2sk-studless-chain}\n")
        with open(os.path.join(folder, "base.yaml"), "w") as fh:
            fh.write(base)
        with open(os.path.join(src, "campaign.yaml")) as fh:
            campaign = fh.read()
        with open(os.path.join(folder, "campaign.yaml"), "w") as fh:
            fh.write(campaign)
        out = os.path.join(folder, "out.h5")
        run_s = timed([fs, "campaign", os.path.join(folder, "campaign.yaml"), "-o", out, "--quiet"])
        fatigue_s = timed([fs, "post", "fatigue", out])
        extremes_s = timed([fs, "post", "extremes", out])
        print("post-processing campaign-64 (64 cases, 20 simulated minutes each, 1 rank)")
        print("  campaign run         %10.2f s" % run_s)
        print("  post fatigue         %10.2f s (%.1f %% of the run)" % (fatigue_s,
                                                                       100 * fatigue_s / run_s))
        print("  post extremes        %10.2f s (%.1f %% of the run)" % (extremes_s,
                                                                        100 * extremes_s / run_s))


if __name__ == "__main__":
    main()

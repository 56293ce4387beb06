#!/usr/bin/python3
"""Hydrodynamics benchmark figures (issue 3), called by scripts/bench:
cost of the wave loads per time step (first order, Newman, full QTF; 1 and 2 bodies; 100
components), of a heading refresh and of the radiation convolution, the full-QTF/Newman ratio,
and the real-time factor of a 3-hour OC3 spar storm."""

import json
import os
import subprocess
import sys
import tempfile


def micro(bench):
    r = subprocess.run([bench, "--benchmark_format=json", "--benchmark_min_time=0.2"],
                       capture_output=True, text=True, check=True)
    results = {b["name"]: b for b in json.loads(r.stdout)["benchmarks"]}
    print("wave loads per time step, 100 components (IEA-15 VolturnUS-S data), microseconds")
    print("  %-12s %10s %10s" % ("model", "1 body", "2 bodies"))
    times = {}
    for model in ["first_order", "newman", "full_qtf"]:
        row = []
        for n in (1, 2):
            b = results.get("wave_loads/%s/%d" % (model, n))
            if b is None or b.get("error_occurred"):
                print("  %-12s skipped (%s)" % (model, b.get("error_message") if b else "absent"))
                return
            row.append(b["cpu_time"] / 1000.0)
        times[model] = row
        print("  %-12s %10.2f %10.2f" % (model, row[0], row[1]))
    grid = results["wave_loads/full_qtf/1"].get("qtf_grid", 0)
    print("  full QTF / Newman cost: %.2f (1 body), %.2f (2 bodies); QTF grid touched: %d"
          % (times["full_qtf"][0] / times["newman"][0], times["full_qtf"][1] / times["newman"][1],
             grid))
    refresh = [results.get("heading_refresh/%s" % m) for m in ("newman", "full_qtf")]
    if all(b is not None and not b.get("error_occurred") for b in refresh):
        print("  heading refresh (yaw moved >= 0.5 deg), 1 body: %.2f us (Newman), %.2f us "
              "(full QTF: first order + two QTF blocks blended)"
              % (refresh[0]["cpu_time"] / 1000.0, refresh[1]["cpu_time"] / 1000.0))
    for n in (1, 2):
        b = results["radiation/%d" % n]
        print("  radiation convolution, %d body, 60 s memory at 0.1 s: %.2f us per step"
              % (n, b["cpu_time"] / 1000.0))


def storm(fs, root):
    case = os.path.join(root, "campaigns", "bench", "oc3-spar-storm.yaml")
    if not os.path.exists(os.path.join(root, "..", "shared", "data", "hydro", "oc3_hywind_spar",
                                       "spar.1")):
        print("OC3 spar storm: skipped (../shared/data not found)")
        return
    with tempfile.TemporaryDirectory() as tmp:
        r = subprocess.run([fs, "run", case, "-o", os.path.join(tmp, "s.h5"), "--quiet",
                            "--profile"], capture_output=True, text=True, check=True)
    p = json.loads(r.stdout.strip().splitlines()[-1])
    print("OC3 spar, 3-hour JONSWAP storm (Hs 6 m, Tp 10 s, 100 components), dt = 0.1 s")
    print("  wall time %.2f s, real-time factor %.0f, %.1f us per step, %.2f Newton iterations "
          "per step" % (p["wall_s"], p["simulated_s"] / p["wall_s"],
                        1e6 * p["integration_s"] / p["steps"], p["newton_iterations"] / p["steps"]))


def main():
    fs, root, bench = sys.argv[1], sys.argv[2], sys.argv[3]
    micro(bench)
    storm(fs, root)


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""Mooring-line benchmark figures (issue 4), called by scripts/bench: the OC3 Hywind mooring
system (campaigns/bench/oc3-moorings.yaml) with all three fairleads prescribed to move 5 m
in surge at a 100 s period, one simulated hour at dt = 0.1 s: wall time, real-time factor,
Newton iterations and factorisations per step, the split between assembly and solve, and the
fairlead tension mean and amplitude of each line; then 5, 10, 40 and 80 elements per line
for the growth of the cost and the tension error against the finest; then the same lines in a
JONSWAP sea against calm water (issue 12)."""

import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

import h5py
import numpy as np

LINES = ("line1", "line2", "line3")
STEADY_FROM_S = 400.0  # after the 100 s ramp and its transient: whole periods to the end
# MoorDyn v2.7.1 on the same system, 20 segments per line, one simulated hour, as measured on
# this machine kind and quoted by issue 4 (not re-measured here).
MOORDYN_FASTEST_S = 2.98  # Euler, 0.00625 s internal step, its fastest stable setting
MOORDYN_TESTS_S = 17.4    # RK2, 0.002 s, the setting of its own test files


def variant(base_text, elements, newton, tmp, duration=3600):
    """The benchmark case with `elements` per line, the given `newton` keys and duration."""
    text = re.sub(r"elements: \d+", "elements: %d" % elements, base_text)
    text = text.replace("duration: 3600", "duration: %d" % duration)
    if newton:
        text = text.replace("output_interval: 0.1}", "output_interval: 0.1, newton: {%s}}" % newton)
    path = os.path.join(tmp, "oc3-moorings-%d-%d-%s.yaml"
                        % (elements, duration, re.sub(r"\W", "", newton or "")))
    with open(path, "w") as f:
        f.write(text)
    return path


CPU = None  # the processor every run is pinned to (pick_cpu)


def run(fs, case, out):
    # one core, as issue 4's target and MoorDyn's figures are
    env = dict(os.environ, OMP_NUM_THREADS="1")
    pin = (lambda: os.sched_setaffinity(0, {CPU})) if CPU is not None else None
    r = subprocess.run([fs, "run", case, "-o", out, "--overwrite", "--quiet", "--profile"],
                       capture_output=True, text=True, check=True, env=env, preexec_fn=pin)
    profile = json.loads(r.stdout.strip().splitlines()[-1])
    tensions = {}
    with h5py.File(out, "r") as h5:
        group = h5["cases"][list(h5["cases"].keys())[0]]
        t = group["time"][:]
        steady = t >= STEADY_FROM_S
        for name in LINES:
            tb = group["lines"][name]["tension_b"][:][steady]
            tensions[name] = (tb.mean(), 0.5 * (tb.max() - tb.min()))
    return profile, tensions


def report(label, p, tensions):
    steps = p["steps"]
    print("  %-28s wall %6.2f s  RTF %6.0f x  Newton %.2f it/step  factorised %.3f /step"
          " (%.3f line blocks /step)"
          % (label, p["wall_s"], p["simulated_s"] / p["wall_s"], p["newton_iterations"] / steps,
             p["factorisations"] / steps, p["line_factorisations"] / steps))
    print("  %-28s assembly %4.0f %%  solve %4.0f %%  other %4.0f %% of the integration"
          % ("", 100 * p["assembly_s"] / p["integration_s"], 100 * p["solve_s"] / p["integration_s"],
             100 * (1 - (p["assembly_s"] + p["solve_s"]) / p["integration_s"])))
    print("  %-28s fairlead tension mean / amplitude, kN: %s" % ("", "  ".join(
        "%s %.1f / %.2f" % (n, tensions[n][0] / 1e3, tensions[n][1] / 1e3) for n in LINES)))


def pick_cpu(fs, base, tmp):
    """Pins the runs to the fastest of the processors this process may use. The virtual
    machines this benchmark runs on have shown one vCPU 25-30 % slower than the other for
    minutes at a time (the host's load): measured on the wrong one, every figure below
    would carry that."""
    global CPU
    case = variant(base, 20, None, tmp, 600)
    times = {}
    for cpu in sorted(os.sched_getaffinity(0)):
        CPU = cpu
        times[cpu] = min(run(fs, case, os.path.join(tmp, "cpu.h5"))[0]["integration_s"]
                         for _ in range(2))
    CPU = min(times, key=times.get)
    print("  pinned to CPU %d (10 simulated minutes: %s)" % (CPU, ", ".join(
        "CPU %d %.3f s" % (c, t) for c, t in sorted(times.items()))))


def instructions(fs, case, out):
    """Instructions executed in the time integration (run_time_domain) under callgrind: a
    figure the other programs on the machine do not disturb."""
    env = dict(os.environ, OMP_NUM_THREADS="1")
    r = subprocess.run(["valgrind", "--tool=callgrind", "--callgrind-out-file=/dev/null",
                        "--toggle-collect=*run_time_domain*", fs, "run", case, "-o", out,
                        "--overwrite", "--quiet"],
                       capture_output=True, text=True, check=True, env=env)
    return int(re.search(r"Collected : (\d+)", r.stderr).group(1))


def waves_against_calm(fs, root, base, tmp):
    """Issue 12, item 6: the same lines for 10 simulated minutes (the issue's figures: 0.57 s
    calm, 13.3 s in the sea before WavePoints) in the 100-component JONSWAP sea and in calm
    water, in this one run: five of each, alternated, the fastest of each compared; then the
    instructions of both over 150 simulated seconds (valgrind, when installed)."""
    with open(os.path.join(root, "campaigns", "bench", "oc3-moorings-jonswap.yaml")) as f:
        sea_text = f.read()
    cases = {"calm": variant(base, 20, None, tmp, 600)}
    cases["sea"] = os.path.join(tmp, "oc3-moorings-jonswap-600.yaml")
    with open(cases["sea"], "w") as f:
        f.write(sea_text.replace("duration: 3600", "duration: 600"))
    print()
    print("OC3 lines alone in the JONSWAP sea of the spar storm (H_s 6 m, T_p 10 s, 100 components;")
    print("campaigns/bench/oc3-moorings-jonswap.yaml) against the same in calm water, 10 simulated minutes")
    runs = {"calm": [], "sea": []}
    try:
        for _ in range(5):
            for name in ("calm", "sea"):
                runs[name].append(run(fs, cases[name], os.path.join(tmp, "w-%s.h5" % name)))
    except subprocess.CalledProcessError as e:
        print("  the %s run failed: %s" % (name, (e.stderr or "").strip().splitlines()[:1]))
        return
    best = {n: min(r, key=lambda x: x[0]["integration_s"]) for n, r in runs.items()}
    for name, label in (("calm", "calm water"), ("sea", "JONSWAP sea")):
        report(label, *best[name])
    p_calm, p_sea = best["calm"][0], best["sea"][0]
    kinematics = p_sea.get("kinematics_s")
    if kinematics is not None:
        print("  %-28s wave kinematics %.3f s (%.0f %% of the integration)"
              % ("", kinematics, 100 * kinematics / p_sea["integration_s"]))
    print("  sea / calm: integration %.2f x, whole run %.2f x (target <= 1.5 x)"
          % (p_sea["integration_s"] / p_calm["integration_s"], p_sea["wall_s"] / p_calm["wall_s"]))
    if shutil.which("valgrind"):
        counts = {}
        for name in ("calm", "sea"):
            with open(cases[name]) as f:
                text = f.read().replace("duration: 600", "duration: 150")
            short = os.path.join(tmp, "short-%s.yaml" % name)
            with open(short, "w") as f:
                f.write(text)
            counts[name] = instructions(fs, short, os.path.join(tmp, "i-%s.h5" % name))
        print("  sea / calm, instructions of the integration over 150 simulated s (callgrind):"
              " %.2f x (%.0f M against %.0f M)"
              % (counts["sea"] / counts["calm"], counts["sea"] / 1e6, counts["calm"] / 1e6))


def main():
    fs, root = sys.argv[1], sys.argv[2]
    with open(os.path.join(root, "campaigns", "bench", "oc3-moorings.yaml")) as f:
        base = f.read()
    print("OC3 mooring system, 3 x 902.2 m chain, fairleads prescribed 5 m surge at 100 s,")
    print("1 simulated hour at dt = 0.1 s, one core (campaigns/bench/oc3-moorings.yaml)")
    with tempfile.TemporaryDirectory() as tmp:
        pick_cpu(fs, base, tmp)
        results = {}
        for n in (20, 5, 10, 40, 80):
            results[n] = run(fs, variant(base, n, None, tmp), os.path.join(tmp, "m%d.h5" % n))
        # the figure of the target: the fastest of three runs (the spread printed)
        repeats = [results[20]] + [run(fs, variant(base, 20, None, tmp), os.path.join(
            tmp, "m20-%d.h5" % k)) for k in (1, 2)]
        walls = sorted(r[0]["wall_s"] for r in repeats)
        results[20] = min(repeats, key=lambda r: r[0]["wall_s"])
        print("  20 elements, three runs: wall %s s" % " / ".join("%.2f" % w for w in walls))
        p20, t20 = results[20]
        report("20 elements (tolerance 1e-6)", p20, t20)
        # the default tolerance of a line case against a much tighter one: what it costs in
        # accuracy, and what a tighter one would cost in time
        for tol in ("1.0e-8", "1.0e-10"):
            tight = run(fs, variant(base, 20, "tolerance: " + tol, tmp),
                        os.path.join(tmp, "m20-%s.h5" % tol))
            report("20 elements (tolerance %s)" % tol.replace(".0", ""), *tight)
            print("  %-28s tension amplitude of the default differs by %s" % ("", "  ".join(
                "%s %.1e" % (n, abs(t20[n][1] / tight[1][n][1] - 1)) for n in LINES)))
        # the implicit scheme's step: twice the benchmark's, against it
        coarse_text = base.replace("time_step: 0.1", "time_step: 0.2").replace(
            "output_interval: 0.1", "output_interval: 0.2")
        coarse_case = os.path.join(tmp, "oc3-moorings-dt02.yaml")
        with open(coarse_case, "w") as f:
            f.write(coarse_text)
        coarse = run(fs, coarse_case, os.path.join(tmp, "m20-dt02.h5"))
        report("20 elements, dt = 0.2 s", *coarse)
        print("  %-28s tension amplitude against dt = 0.1 s differs by %s" % ("", "  ".join(
            "%s %.2e" % (n, abs(coarse[1][n][1] / t20[n][1] - 1)) for n in LINES)))
        rtf = p20["simulated_s"] / p20["wall_s"]
        print("  against MoorDyn v2.7.1 (20 segments, quoted by issue 4): %.2f x its fastest stable"
              " setting (%.2f s), %.1f x its test-file setting (%.1f s); target 1.5 x"
              % (MOORDYN_FASTEST_S / p20["wall_s"], MOORDYN_FASTEST_S,
                 MOORDYN_TESTS_S / p20["wall_s"], MOORDYN_TESTS_S))
        print("  real-time factor %.0f x (target >= 1800 x)" % rtf)
        # where the speed comes from: the same 10 simulated minutes without reusing the
        # factorisation (full Newton), and with SuiteSparse's general sparse LU instead of the
        # arrow solver
        short = {k: run(fs, variant(base, 20, keys, tmp, 600), os.path.join(tmp, k + ".h5"))[0]
                 for k, keys in (("default", None), ("full", "reuse_tangent: false"),
                                 ("whole", "refresh: whole"), ("umfpack", "solver: sparse_lu"))}
        wall = {k: v["integration_s"] for k, v in short.items()}
        print("  10 simulated minutes: factorisation reuse saves %.1f x against full Newton"
              " (%.2f vs %.2f factorisations/step); the arrow solver %.1f x against UMFPACK"
              % (wall["full"] / wall["default"], short["full"]["factorisations"] / short["full"]["steps"],
                 short["default"]["factorisations"] / short["default"]["steps"],
                 wall["umfpack"] / wall["default"]))
        print("  10 simulated minutes: refreshing only the slow lines saves %.2f x against refreshing"
              " all (%.3f vs %.3f line blocks factorised/step, %.2f vs %.2f it/step)"
              % (wall["whole"] / wall["default"],
                 short["default"]["line_factorisations"] / short["default"]["steps"],
                 short["whole"]["line_factorisations"] / short["whole"]["steps"],
                 short["default"]["newton_iterations"] / short["default"]["steps"],
                 short["whole"]["newton_iterations"] / short["whole"]["steps"]))
        finest = results[80][1]
        print("  elements  wall s   RTF    it/step  cost/20-el  amplitude error vs 80 (line1, 2, 3)")
        for n in (5, 10, 20, 40, 80):
            p, t = results[n]
            errs = "  ".join("%7.3f %%" % (100 * abs(t[k][1] / finest[k][1] - 1)) for k in LINES)
            print("  %8d %7.2f %6.0f %8.2f %10.2f   %s"
                  % (n, p["wall_s"], p["simulated_s"] / p["wall_s"], p["newton_iterations"] / p["steps"],
                     p["wall_s"] / p20["wall_s"], errs))
        waves_against_calm(fs, root, base, tmp)


if __name__ == "__main__":
    main()

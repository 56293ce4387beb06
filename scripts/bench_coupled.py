#!/usr/bin/python3
"""Coupled-system benchmark figures (issue 12), called by scripts/bench: the OC3 Hywind spar on
its three FE chains in the 3-hour JONSWAP storm (campaigns/bench/oc3-spar-moored-storm.yaml)
beside its parts alone (the spar on linear springs, campaigns/bench/oc3-spar-storm.yaml; the
lines with prescribed fairleads in the same sea, campaigns/bench/oc3-moorings-jonswap.yaml),
with the time split, Newton iterations and factorisations per step; the arrow solver against
SuiteSparse's UMFPACK and KLU on the coupled systems (the spar's and the FPSO's); and a
many-line system (the spar on 24 copies of its chain spread in azimuth) on one and on two
threads. Every run is measured here, the best
of a few alternated runs (the machine is shared); never asserted by the tests. Also the
dissertation's turret FPSO (campaigns/bench/fpso-hurricane.yaml: 12 lines and 13 risers of 20
elements) in the 3-hour hurricane on one core, and 10 of its minutes on one and two threads;
it needs no ../shared data."""

import json
import math
import os
import re
import subprocess
import sys
import tempfile

BENCH = ("campaigns", "bench")
REPEATS = 3  # runs of each figure; the fastest is kept (the least disturbed)


def run(fs, case, out, threads=1, cpus=None):
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    pin = (lambda: os.sched_setaffinity(0, cpus)) if cpus else None
    r = subprocess.run([fs, "run", case, "-o", out, "--overwrite", "--quiet", "--profile"],
                       capture_output=True, text=True, check=True, env=env, preexec_fn=pin)
    return json.loads(r.stdout.strip().splitlines()[-1])


def best(fs, cases, tmp, threads=1, cpus=None):
    """{name: the fastest of REPEATS runs}, the cases alternated run by run."""
    runs = {name: [] for name in cases}
    for _ in range(REPEATS):
        for name, case in cases.items():
            runs[name].append(run(fs, case, os.path.join(tmp, name + ".h5"), threads, cpus))
    return {name: min(r, key=lambda p: p["integration_s"]) for name, r in runs.items()}


def variant(root, tmp, name, duration=None, newton=None, text=None):
    """A copy of a bench case (its relative paths resolved from campaigns/bench) with another
    duration or Newton keys."""
    folder = os.path.abspath(os.path.join(root, *BENCH))
    if text is None:
        with open(os.path.join(folder, name)) as f:
            text = f.read()
    text = text.replace("../../../shared", os.path.normpath(os.path.join(folder, "../../../shared")))
    text = re.sub(r"table: (\S+\.csv)", lambda m: "table: " + os.path.join(folder, m.group(1)), text)
    if duration is not None:
        text = re.sub(r"duration: \d+", "duration: %d" % duration, text)
    if newton:
        text = text.replace("output_interval: 0.5}", "output_interval: 0.5, newton: {%s}}" % newton)
    path = os.path.join(tmp, "%s-%s-%s.yaml" % (name.replace(".yaml", ""), duration,
                                                re.sub(r"\W", "", newton or "")))
    with open(path, "w") as f:
        f.write(text)
    return path


def rtf(p):
    return p["simulated_s"] / p["wall_s"]


def split(p):
    """Assembly, solve, kinematics and the rest, as shares of the integration."""
    t = p["integration_s"]
    kin = p.get("kinematics_s", 0.0)
    rest = t - p["assembly_s"] - p["solve_s"] - kin
    return "assembly %3.0f %%  solve %3.0f %%  kinematics %3.0f %%  rest %3.0f %%" % (
        100 * p["assembly_s"] / t, 100 * p["solve_s"] / t, 100 * kin / t, 100 * rest / t)


def per_step(p):
    s = p["steps"]
    return ("Newton %.2f it/step, %.3f factorisations/step (%.3f line blocks/step), %.2f body"
            " refreshes/step" % (p["newton_iterations"] / s, p["factorisations"] / s,
                                 p["line_factorisations"] / s, p.get("body_refreshes", 0) / s))


def many_lines(root, count):
    """The coupled storm case with `count` copies of its chain, evenly spread in azimuth, the
    spar's displaced volume raised by the extra lines' vertical pull at the fairlead (MAP++'s
    535,728 N each) so that it floats at the same draft."""
    with open(os.path.join(root, *BENCH, "oc3-spar-moored-storm.yaml")) as f:
        text = f.read()
    head = text[:text.index("lines:\n")]
    tail = text[text.index("analysis:"):]
    extra = (count - 3) * 535728.0 / (1025.0 * 9.80665)
    head = head.replace("displaced_volume: 8029.21", "displaced_volume: %.2f" % (8029.21 + extra))
    head = head.replace("name: bench-oc3-spar-moored-storm", "name: bench-oc3-spar-%d-lines" % count)
    lines = "lines:\n"
    for k in range(count):
        a = math.pi + 2 * math.pi * k / count  # line 1 along -x, as the OC3 system
        lines += ("  - name: line%d\n    end_a: {anchor: [%.4f, %.4f, -320]}\n"
                  "    end_b: {body: spar, point: [%.4f, %.4f, -70]}\n"
                  "    segments: [{type: chain, length: 902.2, elements: 20}]\n"
                  % (k + 1, 853.87 * math.cos(a), 853.87 * math.sin(a), 5.2 * math.cos(a),
                     5.2 * math.sin(a)))
    return head + lines + tail


def fpso(fs, root, tmp, cpu):
    """The turret FPSO's figures: the 3-hour hurricane once on one core (it takes minutes),
    then 10 minutes of it on one and two threads."""
    print("Turret FPSO, 12 lines and 13 risers of 20 elements, 3-hour hurricane, dt 0.1 s, one"
          " core (campaigns/bench/fpso-hurricane.yaml)")
    p = run(fs, variant(root, tmp, "fpso-hurricane.yaml"), os.path.join(tmp, "fpso.h5"), 1, {cpu})
    print("  coupled              wall %6.2f s  RTF %6.0f x (target >= 300 x)" % (p["wall_s"], rtf(p)))
    print("                       %s" % split(p))
    print("                       %s" % per_step(p))
    path = variant(root, tmp, "fpso-hurricane.yaml", 600)
    one = best(fs, {"one": path}, tmp, 1, {cpu})["one"]
    two = best(fs, {"two": path}, tmp, 2, set(sorted(os.sched_getaffinity(0))[:2]))["two"]
    print("  10 minutes: %.2f x the integration on 2 threads against 1 (target >= 1.7 x)"
          % (one["integration_s"] / two["integration_s"]))


def solvers(fs, root, tmp, cpu, case, label):
    """The arrow solver against SuiteSparse's UMFPACK and KLU on one case's Newton matrices
    (10 simulated minutes, the same steps with each: only the linear solves differ)."""
    print("The arrow solver against SuiteSparse's UMFPACK and KLU on %s's Newton matrices"
          " (10 simulated minutes)" % label)
    kinds = {"arrow": variant(root, tmp, case, 600),
             "umfpack": variant(root, tmp, case, 600, "solver: sparse_lu"),
             "klu": variant(root, tmp, case, 600, "solver: klu")}
    s = best(fs, kinds, tmp, 1, {cpu})
    for name in kinds:
        p = s[name]
        print("  %-8s solve %6.3f s for %d factorisations and %d solves (%.1f us per solve)"
              % (name, p["solve_s"], p["factorisations"], p["newton_iterations"],
                 1e6 * p["solve_s"] / p["newton_iterations"]))
    print("  UMFPACK / arrow: %.1f x the solve time;  KLU / arrow: %.1f x"
          % (s["umfpack"]["solve_s"] / s["arrow"]["solve_s"],
             s["klu"]["solve_s"] / s["arrow"]["solve_s"]))


def main():
    fs, root = sys.argv[1], sys.argv[2]
    with tempfile.TemporaryDirectory() as tmp:
        fpso(fs, root, tmp, min(os.sched_getaffinity(0)))
        print()
        solvers(fs, root, tmp, min(os.sched_getaffinity(0)), "fpso-hurricane.yaml",
                "the turret FPSO")
    print()
    if not os.path.isdir(os.path.join(root, "..", "shared", "data", "hydro", "oc3_hywind_spar")):
        print("coupled benchmark skipped: ../shared/data/hydro/oc3_hywind_spar not found")
        return
    cpu = min(os.sched_getaffinity(0))
    with tempfile.TemporaryDirectory() as tmp:
        print("OC3 spar on its three FE chains, 3-hour JONSWAP storm (H_s 6 m, T_p 10 s, 100"
              " components), dt 0.1 s, one core (campaigns/bench/oc3-spar-moored-storm.yaml),"
              " best of %d" % REPEATS)
        cases = {"coupled": variant(root, tmp, "oc3-spar-moored-storm.yaml"),
                 "spar": variant(root, tmp, "oc3-spar-storm.yaml"),
                 "lines": variant(root, tmp, "oc3-moorings-jonswap.yaml")}
        b = best(fs, cases, tmp, 1, {cpu})
        c = b["coupled"]
        print("  coupled              wall %6.2f s  RTF %6.0f x (target >= 1000 x)" % (c["wall_s"], rtf(c)))
        print("                       %s" % split(c))
        print("                       %s" % per_step(c))
        print("  the spar alone       wall %6.2f s  RTF %6.0f x (linear springs for the lines)"
              % (b["spar"]["wall_s"], rtf(b["spar"])))
        print("  the lines alone      wall %6.2f s  RTF %6.0f x (prescribed fairleads, same sea)"
              % (b["lines"]["wall_s"], rtf(b["lines"])))
        print("                       %s" % per_step(b["lines"]))

        print()
        solvers(fs, root, tmp, cpu, "oc3-spar-moored-storm.yaml", "the OC3 spar's coupled system")

        for count in (12, 24):
            print()
            print("The spar on %d copies of its chain (20 elements each) in the storm, 5 simulated"
                  " minutes: one thread against two" % count)
            path = os.path.join(tmp, "spar-%d-lines.yaml" % count)
            text = variant(root, tmp, "x", 300, text=many_lines(root, count))
            os.replace(text, path)
            one = best(fs, {"one": path}, tmp, 1, {cpu})["one"]
            two = best(fs, {"two": path}, tmp, 2, set(sorted(os.sched_getaffinity(0))[:2]))["two"]
            for label, p in (("1 thread", one), ("2 threads", two)):
                print("  %-10s wall %6.2f s  RTF %6.0f x  integration %6.2f s  %s"
                      % (label, p["wall_s"], rtf(p), p["integration_s"], split(p)))
            print("  %-10s %s" % ("", per_step(one)))
            print("  speed-up on 2 threads: %.2f x the integration, %.2f x the whole run"
                  " (target 1.7 x for the FPSO)"
                  % (one["integration_s"] / two["integration_s"], one["wall_s"] / two["wall_s"]))


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""`floatsweep post fatigue` and `post extremes` on a run and on a campaign, read back as a
user would.

Usage: /usr/bin/python3 tests/cli/post_fatigue_test.py PATH/TO/floatsweep

Checks, every reference computed here independently of the program:
- a campaign over two damping values of the two-mass-spring tandem, forced near its surge
  resonance: less damping gives larger hawser tension ranges and more damage;
- the hawser's damage equals Miner's sum over a rainflow count written here (ASTM E1049-85
  5.4.4 step by step) with API RP 2SK's studless chain curve, N = 316 R^-3;
- the campaign's damage per year is the probability-weighted sum of the cases' damage
  rates (the campaign's `probability` key);
- the simulation results are byte-for-byte untouched, a second run replaces post/fatigue
  and `post extremes` adds post/extremes beside it;
- the JSON names cycles, damage, life_years, mpm, gumbel_location, gumbel_scale,
  expected_maximum and utilisation; the Rayleigh MPM is mean + std sqrt(2 ln N);
- a bad curve file is refused (exit 2) with file, line, key, expected and found.
"""

import json
import math
import os
import sys
import tempfile

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.environ.get("FLOATSWEEP_SOURCE_DIR", os.path.dirname(os.path.dirname(HERE)))
sys.path.insert(0, HERE)
from checks import Tally, run  # noqa: E402

QUICK = os.path.join(ROOT, "campaigns", "quickstart", "two-mass-spring.yaml")
TALLY = Tally()
check = TALLY.check
YEAR = 365.25 * 86400.0


def base_case(folder):
    """The quick-start tandem, forced at 200 s (near the FPSO's surge period, about 205 s),
    400 s long, the hawser rated with an MBL and API RP 2SK's studless chain curve."""
    with open(QUICK) as fh:
        text = fh.read()
    text = text.replace("period: 120.0", "period: 200.0")
    text = text.replace("duration: 10800", "duration: 1200").replace("ramp: 240", "ramp: 20")
    text = text.replace("    stiffness: 1868.0\n",
                        "    stiffness: 1868.0\n    mbl: 5.0e6\n"
                        "    fatigue: {curve: api-2sk-studless-chain}\n")
    path = os.path.join(folder, "base.yaml")
    with open(path, "w") as fh:
        fh.write(text)
    return path


def rainflow(history):
    """ASTM E1049-85 5.4.4, as the standard words it: (range, count) pairs."""
    pv = []
    for v in history:
        if pv and v == pv[-1]:
            continue
        if len(pv) >= 2 and (pv[-1] - pv[-2]) * (v - pv[-1]) > 0:
            pv[-1] = v
        else:
            pv.append(v)
    stack, cycles = [], []
    for v in pv:
        stack.append(v)
        while len(stack) >= 3:
            x, y = abs(stack[-1] - stack[-2]), abs(stack[-2] - stack[-3])
            if x < y:
                break
            if len(stack) == 3:  # Y holds the starting point: a half cycle
                cycles.append((y, 0.5))
                stack.pop(0)
            else:
                cycles.append((y, 1.0))
                del stack[-3:-1]
    cycles += [(abs(b - a), 0.5) for a, b in zip(stack, stack[1:])]
    return cycles


def snapshot(path):
    """Every dataset's bytes and every attribute outside post/, by path."""
    out = {}
    with h5py.File(path, "r") as f:
        def visit(name, obj):
            if "/post" in "/" + name:
                return
            attrs = {k: repr(obj.attrs[k]) for k in obj.attrs}
            data = obj[()].tobytes() if isinstance(obj, h5py.Dataset) and obj.dtype.kind != "O" \
                else (repr(obj[()]) if isinstance(obj, h5py.Dataset) else None)
            out[name] = (data, attrs)
        f.visititems(visit)
    return out


def main():
    exe = sys.argv[1]
    with tempfile.TemporaryDirectory() as tmp:
        base_case(tmp)
        campaign = os.path.join(tmp, "campaign.yaml")
        with open(campaign, "w") as fh:
            fh.write("floatsweep_campaign: 1\nname: damping\nbase: base.yaml\ndesign: grid\n"
                     "parameters:\n"
                     "  damping: {path: \"bodies[fpso].damping.linear[0]\", "
                     "values: [2.0e5, 8.0e5], probability: [0.25, 0.75]}\n")
        out = os.path.join(tmp, "out.h5")
        r = run([exe, "campaign", campaign, "-o", out, "--quiet"])
        check("campaign runs", r.returncode == 0, r.stderr)
        with h5py.File(out, "r") as f:
            ids = [i.decode() for i in f["campaign/id"][()]]
            damping = list(f["campaign/damping"][()])
            probability = list(f["campaign/probability"][()])
        check("the index holds each case's probability", probability == [0.25, 0.75],
              str(probability))
        case_files = [os.path.join(out + ".d", i + ".h5") for i in ids]
        before = [snapshot(p) for p in case_files]

        r = run([exe, "post", "fatigue", out, "--json"])
        check("post fatigue on a campaign", r.returncode == 0, r.stderr)
        result = json.loads(r.stdout)
        hawser = "connections/hawser/tension"
        per_case = {c["id"]: {ch["channel"]: ch for ch in c["channels"]} for c in result["cases"]}
        low, high = ids[damping.index(2.0e5)], ids[damping.index(8.0e5)]

        ranges = {}
        for i, path in zip(ids, case_files):
            with h5py.File(path, "r") as f:
                t = f["cases/%s/time" % i][()]
                x = f["cases/%s/%s" % (i, hawser)][()]
            cycles = rainflow(list(x))
            ranges[i] = max(r for r, _ in cycles)
            damage = sum(n * (r / 5.0e6) ** 3 / 316.0 for r, n in cycles)
            got = per_case[i][hawser]
            check("case %s: damage is Miner's sum over an independent rainflow count" % i,
                  abs(got["damage"] - damage) <= 1e-9 * damage, "%r vs %r" % (got["damage"], damage))
            check("case %s: cycles counted as the standard counts them" % i,
                  got["cycles"] == sum(n for _, n in cycles))
            duration = t[-1] - t[0]
            check("case %s: life in years from the simulated duration" % i,
                  abs(got["life_years"] - duration / damage / YEAR) <= 1e-9 * got["life_years"])
            check("case %s: the curve and its standard are recorded" % i,
                  got["curve"] == "api-2sk-studless-chain" and got["standard"] == "API RP 2SK"
                  and "2005" in got["edition"])

        check("less damping gives larger hawser tension ranges", ranges[low] > 1.2 * ranges[high],
              "%g vs %g" % (ranges[low], ranges[high]))
        check("less damping gives more damage",
              per_case[low][hawser]["damage"] > 1.5 * per_case[high][hawser]["damage"])

        camp = {ch["channel"]: ch for ch in result["campaign"]["channels"]}
        rate = 0.0
        for i, p in zip(ids, probability):
            with h5py.File(case_files[ids.index(i)], "r") as f:
                t = f["cases/%s/time" % i][()]
            rate += p / sum(probability) * per_case[i][hawser]["damage"] / (t[-1] - t[0])
        check("campaign damage per year is the probability-weighted sum",
              abs(camp[hawser]["damage"] - rate * YEAR) <= 1e-9 * rate * YEAR)
        check("campaign life is one over its yearly damage",
              abs(camp[hawser]["life_years"] * camp[hawser]["damage"] - 1.0) < 1e-12)
        check("campaign weighting says probability", result["campaign"]["weighting"] == "probability")

        with h5py.File(out, "r") as f:
            check("the index has /campaign/post/fatigue",
                  "campaign/post/fatigue/connections/hawser/tension/damage" in f)
        for i, path, old in zip(ids, case_files, before):
            with h5py.File(path, "r") as f:
                g = f["cases/%s/post/fatigue/connections/hawser/tension" % i]
                check("case file %s holds post/fatigue with the damage" % i,
                      g["damage"][()] == per_case[i][hawser]["damage"])
                check("case file %s: the rainflow histogram holds every cycle" % i,
                      abs(g["range_cycles"][()].sum() - per_case[i][hawser]["cycles"]) < 1e-9)
            check("case file %s: simulation results byte-for-byte untouched" % i,
                  snapshot(path) == old)

        # rerun: replaced, not duplicated; extremes beside it
        r = run([exe, "post", "fatigue", out])
        check("a second post fatigue prints a table", r.returncode == 0 and "hawser" in r.stdout,
              r.stderr)
        r = run([exe, "post", "extremes", out, "--json", "--safety-factor", "1.67",
                 "--seed-parameter", "damping"])
        check("post extremes on a campaign", r.returncode == 0, r.stderr)
        ext = json.loads(r.stdout)
        for i, path in zip(ids, case_files):
            with h5py.File(path, "r") as f:
                post = f["cases/%s/post" % i]
                check("case %s: post holds fatigue and extremes once each" % i,
                      sorted(post.keys()) == ["extremes", "fatigue"])
                x = f["cases/%s/%s" % (i, hawser)][()]
            ch = {c["channel"]: c for c in
                  next(c for c in ext["cases"] if c["id"] == i)["channels"]}[hawser]
            mean, std = x.mean(), x.std()
            n_up = int(np.sum((x[:-1] < mean) & (x[1:] >= mean)))
            check("case %s: Rayleigh MPM is mean + std sqrt(2 ln N)" % i,
                  abs(ch["rayleigh_mpm"] - (mean + std * math.sqrt(2 * math.log(n_up))))
                  <= 1e-9 * abs(ch["rayleigh_mpm"]))
            check("case %s: utilisation is the MPM over the MBL" % i,
                  abs(ch["utilisation"] - ch["mpm"] / 5.0e6) <= 1e-12 and ch["pass"] is True)
            check("case %s: simulation results still untouched" % i,
                  snapshot(path) == before[ids.index(i)])
        groups = ext["campaign"]["groups"]
        check("one group of seeds (damping taken as the seed)",
              len(groups) == 1 and sorted(groups[0]["cases"]) == sorted(ids))
        g = {c["channel"]: c for c in groups[0]["channels"]}[hawser]
        check("Gumbel figures named", all(k in g for k in (
            "gumbel_location", "gumbel_scale", "expected_maximum", "utilisation")))
        check("expected maximum is location + gamma scale",
              abs(g["expected_maximum"] - g["gumbel_location"] - 0.5772156649 * g["gumbel_scale"])
              <= 1e-9 * abs(g["expected_maximum"]))

        # a single run with a user curve from a file
        single = os.path.join(tmp, "single.h5")
        run([exe, "run", os.path.join(tmp, "base.yaml"), "-o", single, "--quiet"])
        with open(os.path.join(tmp, "base.yaml")) as fh:
            text = fh.read()
        user_case = os.path.join(tmp, "user.yaml")
        with open(user_case, "w") as fh:
            fh.write(text.replace("curve: api-2sk-studless-chain", "curve: my-rope"))
        user_out = os.path.join(tmp, "user.h5")
        r = run([exe, "run", user_case, "-o", user_out, "--quiet"])
        check("a case naming a user curve runs", r.returncode == 0, r.stderr)
        curves = os.path.join(tmp, "curves.yaml")
        with open(curves, "w") as fh:
            fh.write("curves:\n  - {name: my-rope, type: tn, m: 4.0, k: 1000, source: tests}\n")
        r = run([exe, "post", "fatigue", user_out, "--curves", curves, "--json"])
        check("post fatigue with --curves", r.returncode == 0, r.stderr)
        with h5py.File(user_out, "r") as f:
            cid = list(f["cases"].keys())[0]
            x = f["cases/%s/%s" % (cid, hawser)][()]
        damage = sum(n * (rr / 5.0e6) ** 4 / 1000.0 for rr, n in rainflow(list(x)))
        ch = {c["channel"]: c for c in json.loads(r.stdout)["cases"][0]["channels"]}[hawser]
        check("the user curve's damage", abs(ch["damage"] - damage) <= 1e-9 * damage)
        r = run([exe, "post", "fatigue", user_out])
        check("a curve named but not given: exit 2, located",
              r.returncode == 2 and "fatigue.curve" in r.stderr and "my-rope" in r.stderr,
              r.stderr)
        bad = os.path.join(tmp, "bad.csv")
        with open(bad, "w") as fh:
            fh.write("name,type,m,k\nmy-rope,tn,-4,1000\n")
        r = run([exe, "post", "fatigue", user_out, "--curves", bad])
        check("a bad curve file: exit 2 naming file, line, key, expected, found",
              r.returncode == 2 and "bad.csv:2" in r.stderr and "m:" in r.stderr
              and "positive number" in r.stderr and "'-4'" in r.stderr, r.stderr)
    return TALLY.summary()


if __name__ == "__main__":
    sys.exit(main())

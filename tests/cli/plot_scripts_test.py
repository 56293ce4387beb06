#!/usr/bin/python3
"""scripts/plot_case.py and scripts/plot_campaign.py on small generated results: each PNG
they write holds drawn content, not only a file.

Usage: /usr/bin/python3 tests/cli/plot_scripts_test.py PATH/TO/floatsweep

A PNG passes when, read back with matplotlib.image.imread, at least 0.2 % of its pixels are
coloured (saturated: the data lines and bars; axes, text and grid are grey) in at least two
distinct colours, and 3 % are not background. A figure with empty axes fails. Cases: the
quick-start tandem (600 s) after `post fatigue` (time series, spectral densities, amplitude
spectra, rainflow histograms); a two-case campaign over the FPSO's damping after `post
fatigue` and `post extremes` (max from the index, damage and MPM from post/); three
regular-wave runs of the OC3 spar (RAOs; skipped without the shared WAMIT data). The
scripts' transforms are checked against closed forms: the amplitude spectrum and the one-
harmonic fit of A sin(omega t) give A.
"""

import math
import os
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import numpy as np  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.environ.get("FLOATSWEEP_SOURCE_DIR", os.path.dirname(os.path.dirname(HERE)))
SCRIPTS = os.path.join(ROOT, "scripts")
sys.path.insert(0, HERE)
sys.path.insert(0, SCRIPTS)
from checks import Tally, run  # noqa: E402
import plot_common  # noqa: E402

TALLY = Tally()
check = TALLY.check
QUICK = os.path.join(ROOT, "campaigns", "quickstart", "two-mass-spring.yaml")
SHARED = os.environ.get("FLOATSWEEP_SHARED_DATA_DIR",
                        os.path.join(ROOT, "..", "shared", "data"))
SPAR = os.path.join(SHARED, "hydro", "oc3_hywind_spar", "spar")


def drawn(png):
    """(ok, detail): the figure holds coloured marks beyond axes and text."""
    if not os.path.exists(png):
        return False, "no file"
    rgb = mpimg.imread(png)[:, :, :3]
    background = np.all(rgb > 0.97, axis=2)
    saturation = rgb.max(axis=2) - rgb.min(axis=2)
    coloured = saturation > 0.25
    colours = {tuple(c) for c in (np.round(rgb[coloured] * 4) / 4).tolist()}
    fraction_ink = 1.0 - background.mean()
    fraction_colour = coloured.mean()
    ok = fraction_ink > 0.03 and fraction_colour > 0.002 and len(colours) >= 2
    return ok, "ink %.3f, coloured %.4f, %d colours" % (fraction_ink, fraction_colour,
                                                         len(colours))


def check_png(label, png):
    ok, detail = drawn(png)
    check("%s: %s holds drawn content (%s)" % (label, os.path.basename(png), detail), ok)


def script(name, *args):
    return run(["/usr/bin/python3", os.path.join(SCRIPTS, name)] + list(args))


def transforms():
    t = np.arange(0, 400, 0.25)
    w = 2 * math.pi * 20 / 400  # on the Fourier grid: 20 cycles in the record
    x = 3.0 * np.sin(w * t + 0.4) + 7.0
    omega, amplitude = plot_common.amplitude_spectrum(t, x)
    k = np.argmax(amplitude)
    check("amplitude spectrum of 3 sin(omega t): 3 at omega",
          abs(amplitude[k] - 3.0) < 1e-9 and abs(omega[k] - w) < 1e-9, (omega[k], amplitude[k]))
    a = plot_common.harmonic_amplitude(t, 3.0 * np.sin(0.77 * t + 1.0) + 2.0, 0.77)
    check("one-harmonic fit of 3 sin(0.77 t): 3", abs(a - 3.0) < 1e-9, a)


def tandem(folder):
    with open(QUICK) as fh:
        body = fh.read()
    body = body.replace("period: 120.0", "period: 200.0")
    body = body.replace("duration: 10800", "duration: 600").replace("ramp: 240", "ramp: 20")
    body = body.replace("    stiffness: 1868.0\n", "    stiffness: 1868.0\n    mbl: 5.0e6\n"
                        "    fatigue: {curve: api-2sk-studless-chain}\n")
    path = os.path.join(folder, "tandem.yaml")
    with open(path, "w") as fh:
        fh.write(body)
    return path


def case_plots(fs, tmp):
    out = os.path.join(tmp, "tandem.h5")
    r = run([fs, "run", tandem(tmp), "-o", out, "--quiet"])
    check("the tandem runs", r.returncode == 0, r.stderr)
    r = run([fs, "post", "fatigue", out])
    check("post fatigue", r.returncode == 0, r.stderr)
    prefix = os.path.join(tmp, "plots", "tandem")
    r = script("plot_case.py", out, "-o", prefix, "--skip", "100")
    check("plot_case.py runs", r.returncode == 0, r.stderr)
    written = r.stdout.split()
    for kind in ("timeseries", "spectra", "amplitude", "rainflow"):
        png = "%s_%s.png" % (prefix, kind)
        check("plot_case.py names %s" % png, png in written, r.stdout)
        check_png("plot_case.py", png)
    r = script("plot_case.py", out)  # the default prefix: OUT without .h5, "_", the case id
    check("plot_case.py's default prefix",
          r.returncode == 0 and os.path.join(tmp, "tandem_two-mass-spring_timeseries.png")
          in r.stdout.split(), r.stdout + r.stderr)


def campaign_plots(fs, tmp):
    tandem(tmp)
    path = os.path.join(tmp, "campaign.yaml")
    with open(path, "w") as fh:
        fh.write("floatsweep_campaign: 1\nname: damping\nbase: tandem.yaml\ndesign: grid\n"
                 "parameters:\n  damping: {path: \"bodies[fpso].damping.linear[0]\", "
                 "values: [2.0e5, 8.0e5]}\n")
    out = os.path.join(tmp, "campaign.h5")
    r = run([fs, "campaign", path, "-o", out, "--quiet"])
    check("the campaign runs", r.returncode == 0, r.stderr)
    r = script("plot_campaign.py", out, "--x", "damping", "--channel",
               "connections/hawser/tension", "--statistic", "damage", "-o",
               os.path.join(tmp, "no.png"))
    check("damage before post fatigue: exit 2 naming the command",
          r.returncode == 2 and "floatsweep post fatigue" in r.stderr, r.stderr)
    for command in ("fatigue", "extremes"):
        r = run([fs, "post", command, out])
        check("post %s on the campaign" % command, r.returncode == 0, r.stderr)
    for statistic in ("max", "damage", "mpm"):
        png = os.path.join(tmp, statistic + ".png")
        r = script("plot_campaign.py", out, "--x", "damping", "--channel",
                   "connections/hawser/tension", "--channel", "bodies/fpso/surge",
                   "--statistic", statistic, "-o", png)
        if statistic == "damage":  # the FPSO's surge has no fatigue curve: no damage
            r = script("plot_campaign.py", out, "--x", "damping", "--channel",
                       "connections/hawser/tension", "--statistic", statistic, "-o", png)
        check("plot_campaign.py --statistic %s runs" % statistic, r.returncode == 0, r.stderr)
        check_png("plot_campaign.py --statistic " + statistic, png)


SPAR_CASE = """floatsweep: 1
name: oc3-regular
environment:
  water_depth: 320
  waves: {spectrum: regular, height: 2.0, period: 10.0, heading: 0}
hydro:
  - {name: spar, wamit: %s, memory: 60}
bodies:
  - name: spar
    hydro: {set: spar, body: 1}
    mass: 7466330
    cog: [0, 0, -89.9155]
    inertia: [[4.22923e9, 0, 0], [0, 4.22923e9, 0], [0, 0, 1.6423e8]]
    hydrostatics: wamit
    stiffness: [41180, 41180, 11940, 0, 0, 9.834e7]
    damping: {linear: [3.2e5, 3.2e5, 6.4e5, 5.0e9, 5.0e9, 1.3e7]}
analysis: {type: dynamic, duration: 240, time_step: 0.2, ramp: 40}
"""


def rao_plots(fs, tmp):
    if not os.path.exists(SPAR + ".1"):
        print("SKIP RAOs: shared WAMIT data not found at", SPAR)
        return
    with open(os.path.join(tmp, "spar.yaml"), "w") as fh:
        fh.write(SPAR_CASE % SPAR)
    path = os.path.join(tmp, "rao.yaml")
    with open(path, "w") as fh:
        fh.write("floatsweep_campaign: 1\nname: rao\nbase: spar.yaml\ndesign: grid\n"
                 "parameters:\n  period: {path: environment.waves.period, values: [8, 12, 18]}\n")
    out = os.path.join(tmp, "rao.h5")
    r = run([fs, "campaign", path, "-o", out, "--quiet"])
    check("the regular-wave campaign runs", r.returncode == 0, r.stderr)
    png = os.path.join(tmp, "rao.png")
    r = script("plot_campaign.py", out, "--rao", "--channel", "bodies/spar/surge",
               "--channel", "bodies/spar/pitch", "-o", png)
    check("plot_campaign.py --rao runs", r.returncode == 0, r.stderr)
    check_png("plot_campaign.py --rao", png)


def main():
    if len(sys.argv) != 2:
        print(__doc__.strip())
        return 2
    fs = sys.argv[1]
    transforms()
    with tempfile.TemporaryDirectory() as tmp:
        for part in (case_plots, campaign_plots, rao_plots):
            folder = os.path.join(tmp, part.__name__)
            os.mkdir(folder)
            part(fs, folder)
        # a blank figure must fail the content check, or the check proves nothing
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots()
        ax.set_xlabel("time [s]")
        blank = os.path.join(tmp, "blank.png")
        fig.savefig(blank)
        check("the content check refuses empty axes", not drawn(blank)[0], drawn(blank)[1])
    return TALLY.summary()


if __name__ == "__main__":
    sys.exit(main())

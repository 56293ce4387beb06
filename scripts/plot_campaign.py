#!/usr/bin/python3
"""Plots a figure of one or more channels across a campaign, against one of its parameters,
or the RAOs of a campaign of regular-wave runs.

Usage: /usr/bin/python3 scripts/plot_campaign.py OUT.h5 --x PARAM [--series PARAM2]
           --channel CHANNEL [--channel ...] [--statistic max] [-o plot.png]
       /usr/bin/python3 scripts/plot_campaign.py OUT.h5 --rao --channel bodies/spar/surge
           [--channel ...] [--series PARAM2] [--skip S] [-o rao.png]

Statistics: mean, std, min, max, rayleigh_mpm from the index's /campaign/statistics tables;
damage, life_years, cycles from each case's post/fatigue and mpm, weibull_scale,
utilisation from its post/extremes (run `floatsweep post fatigue|extremes OUT.h5` first).
One line per value of PARAM2 (or one line), points sorted by PARAM; when other parameters
also vary, each point is their mean and the spread is shaded (min to max).

--rao: every finished case must have regular waves (environment.waves.spectrum: regular);
the RAO of a channel is its amplitude at the wave frequency omega = 2 pi / period (a least-
squares fit of one harmonic over the record after the first S seconds, by default its first
half) over the wave amplitude height / 2, plotted against omega; rotations in deg/m.
One subplot per channel. Failed cases are left out.
Exit status: 0 when plotted, 2 on bad usage or a file that is not a campaign index.
"""

import argparse
import math
import os
import sys

import h5py
import matplotlib
import yaml

matplotlib.use("Agg")  # no display needed; must precede pyplot
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_common import after, channel_values, harmonic_amplitude, text  # noqa: E402

INDEX_STATISTICS = ("mean", "std", "min", "max", "rayleigh_mpm")
POST_STATISTICS = {"damage": "fatigue", "life_years": "fatigue", "cycles": "fatigue",
                   "mpm": "extremes", "weibull_scale": "extremes", "utilisation": "extremes"}


def fail(message):
    print("plot_campaign.py: error: " + message, file=sys.stderr)
    sys.exit(2)


def column(campaign, name):
    """A parameter's values, as numbers when they are, else as text."""
    ds = campaign[name]
    values = ds[()]
    return values if ds.dtype.kind == "f" else np.array([text(v) for v in values])


def index_statistic(f, channel, statistic):
    stats = f["campaign"]["statistics"]
    channels = [text(c) for c in stats["channels"][()]]
    if channel not in channels:
        fail("no channel %r (channels: %s)" % (channel, ", ".join(channels)))
    k = channels.index(channel)
    return stats[statistic][:, k], text(stats["units"][()][k])


def post_statistic(f, ids, done, channel, statistic):
    section = POST_STATISTICS[statistic]
    values, units = np.full(len(ids), np.nan), ""
    for row, case_id in enumerate(ids):
        if not done[row]:
            continue
        path = "cases/%s/post/%s" % (case_id, section)
        if path not in f:
            fail("case %s has no post/%s: run `floatsweep post %s %s` first"
                 % (case_id, section, section, f.filename))
        ds = f[path].get(channel + "/" + statistic)
        if ds is not None:
            values[row] = float(ds[()])
            units = text(ds.attrs.get("units", ""))
    return values, units


def wave_of(f, case_id):
    """(omega [rad/s], amplitude [m]) of the case's regular waves, from its stored input."""
    case = yaml.safe_load(text(f["cases"][case_id]["input"][()]))
    waves = (case.get("environment") or {}).get("waves") or {}
    if waves.get("spectrum") != "regular":
        fail("case %s has no regular waves (environment.waves.spectrum is %r): --rao needs "
             "a campaign of regular-wave runs" % (case_id, waves.get("spectrum")))
    return 2.0 * math.pi / float(waves["period"]), 0.5 * float(waves["height"])


def rao(f, ids, done, channel, skip):
    """(omega per case, RAO per case, units)."""
    omega, values, units = np.full(len(ids), np.nan), np.full(len(ids), np.nan), ""
    for row, case_id in enumerate(ids):
        if not done[row]:
            continue
        w, a = wave_of(f, case_id)
        found = channel_values(f["cases"][case_id], channel)
        if found is None:
            fail("case %s has no channel %r" % (case_id, channel))
        time, x, unit = found
        s = 0.5 * (time[-1] - time[0]) if skip is None else skip
        t, x = after(time, x, s)
        scale = 180.0 / math.pi if unit == "rad" else 1.0
        omega[row], values[row] = w, scale * harmonic_amplitude(t, x, w) / a
        units = ("deg" if unit == "rad" else unit) + "/m"
    return omega, values, units


def read(path, args):
    try:
        f = h5py.File(path, "r")
    except OSError as e:
        fail("%s: cannot open: %s" % (path, e))
    with f:
        if "campaign" not in f or "statistics" not in f["campaign"]:
            fail("%s is not a campaign index (no /campaign/statistics)" % path)
        campaign = f["campaign"]
        parameters = [text(p) for p in campaign["parameters"][()]]
        for p in ([] if args.rao else [args.x]) + ([args.series] if args.series else []):
            if p not in parameters:
                fail("no parameter %r (parameters: %s)" % (p, ", ".join(parameters)))
        ids = [text(i) for i in campaign["id"][()]]
        done = np.array([text(s) == "done" for s in campaign["status"][()]])
        series = column(campaign, args.series) if args.series else None
        panels = []
        for channel in args.channel:
            if args.rao:
                x, y, units = rao(f, ids, done, channel, args.skip)
            elif args.statistic in INDEX_STATISTICS:
                y, units = index_statistic(f, channel, args.statistic)
                x = column(campaign, args.x)
            else:
                y, units = post_statistic(f, ids, done, channel, args.statistic)
                x = column(campaign, args.x)
            keep = done & ~np.isnan(y)
            if not np.any(keep):
                fail("no finished case has %s of %s" % (args.statistic, channel))
            panels.append((channel, units, x[keep], series[keep] if series is not None else None,
                           y[keep]))
        name = text(campaign.attrs.get("name", ""))
        x_label = args.x
        if args.x and "path" in campaign[args.x].attrs:
            x_label = "%s (%s)" % (args.x, text(campaign[args.x].attrs["path"]))
    return name, x_label, panels


def ordered(values):
    unique = list(dict.fromkeys(values.tolist()))
    try:
        return sorted(unique)
    except TypeError:
        return unique


def draw(ax, x, series, y, series_name):
    groups = ordered(series) if series is not None else [None]
    for g in groups:
        mask = np.ones(y.size, bool) if g is None else series == g
        xs = ordered(x[mask])
        at = [mask & (x == v) for v in xs]
        mean = np.array([y[m].mean() for m in at])
        low = np.array([y[m].min() for m in at])
        high = np.array([y[m].max() for m in at])
        positions = xs if x.dtype.kind == "f" else np.arange(len(xs))
        shown = "%g" % g if isinstance(g, float) else g
        label = None if g is None else "%s = %s" % (series_name, shown)
        line, = ax.plot(positions, mean, "o-", label=label)
        if np.any(high > low):  # other parameters vary too: show their spread
            ax.fill_between(positions, low, high, color=line.get_color(), alpha=0.15)
        if x.dtype.kind != "f":
            ax.set_xticks(positions, xs)
    if series is not None:
        ax.legend()
    ax.grid(True, alpha=0.3)


def main():
    parser = argparse.ArgumentParser(description=__doc__.strip().splitlines()[0])
    parser.add_argument("results", help="OUT.h5 written by floatsweep campaign")
    parser.add_argument("--x", help="parameter on the horizontal axis (not with --rao)")
    parser.add_argument("--series", help="parameter with one line per value")
    parser.add_argument("--channel", required=True, action="append",
                        help="e.g. connections/hawser/tension; repeat for one subplot each")
    parser.add_argument("--statistic", default="max",
                        help="%s (default max)" % ", ".join(INDEX_STATISTICS +
                                                            tuple(POST_STATISTICS)))
    parser.add_argument("--rao", action="store_true",
                        help="RAOs of a campaign of regular-wave runs against omega")
    parser.add_argument("--skip", type=float, help="--rao: seconds left out at the start "
                        "(default half the record)")
    parser.add_argument("-o", "--output", default="campaign.png", help="PNG to write")
    args = parser.parse_args()
    if not args.rao and not args.x:
        fail("--x PARAM is needed (or --rao)")
    if args.statistic not in INDEX_STATISTICS + tuple(POST_STATISTICS):
        fail("no statistic %r (statistics: %s)" % (args.statistic, ", ".join(
            INDEX_STATISTICS + tuple(POST_STATISTICS))))

    name, x_label, panels = read(args.results, args)
    fig, axes = plt.subplots(len(panels), 1, squeeze=False, figsize=(7, 1.0 + 3.5 * len(panels)))
    for ax, (channel, units, x, series, y) in zip(axes[:, 0], panels):
        draw(ax, x, series, y, args.series)
        if args.rao:
            ax.set_xlabel("wave frequency ω [rad/s]")
            ax.set_ylabel("RAO of %s [%s]" % (channel, units))
        else:
            ax.set_xlabel(x_label)
            ax.set_ylabel("%s of %s [%s]" % (args.statistic, channel, units), fontsize=9)
    axes[0, 0].set_title("campaign %s%s" % (name, ": RAOs" if args.rao else ""))
    fig.tight_layout()
    fig.savefig(args.output, dpi=120)
    plt.close(fig)
    print(args.output)
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""Plots a statistic of one channel across a campaign, against one of its parameters.

Usage: /usr/bin/python3 scripts/plot_campaign.py OUT.h5 --x PARAM [--series PARAM2]
           --channel CHANNEL [--statistic max] [-o plot.png]

Reads the index a `floatsweep campaign` wrote (its /campaign table and statistics tables,
no per-case file): one line per value of PARAM2 (or one line), points sorted by PARAM.
When other parameters also vary, each point is their mean and the spread is shaded
(min to max). Statistics: mean, std, min, max, rayleigh_mpm. Failed cases are left out.
Exit status: 0 when plotted, 2 on bad usage or a file that is not a campaign index.
"""

import argparse
import sys

import h5py
import matplotlib

matplotlib.use("Agg")  # no display needed; must precede pyplot
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def text(value):
    return value.decode("utf-8") if isinstance(value, (bytes, np.bytes_)) else str(value)


def fail(message):
    print("plot_campaign.py: error: " + message, file=sys.stderr)
    sys.exit(2)


def column(campaign, name):
    """A parameter's values, as numbers when they are, else as text."""
    ds = campaign[name]
    values = ds[()]
    return values if ds.dtype.kind == "f" else np.array([text(v) for v in values])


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
        for p in [args.x] + ([args.series] if args.series else []):
            if p not in parameters:
                fail("no parameter %r (parameters: %s)" % (p, ", ".join(parameters)))
        stats = campaign["statistics"]
        channels = [text(c) for c in stats["channels"][()]]
        if args.channel not in channels:
            fail("no channel %r (channels: %s)" % (args.channel, ", ".join(channels)))
        if args.statistic not in stats:
            fail("no statistic %r (statistics: mean, std, min, max, rayleigh_mpm)" % args.statistic)
        k = channels.index(args.channel)
        units = text(stats["units"][()][k])
        y = stats[args.statistic][:, k]
        done = np.array([text(s) == "done" for s in campaign["status"][()]])
        x = column(campaign, args.x)
        series = column(campaign, args.series) if args.series else None
        name = text(campaign.attrs.get("name", ""))
    keep = done & ~np.isnan(y)
    return name, units, x[keep], (series[keep] if series is not None else None), y[keep]


def ordered(values):
    unique = list(dict.fromkeys(values.tolist()))
    try:
        return sorted(unique)
    except TypeError:
        return unique


def main():
    parser = argparse.ArgumentParser(description=__doc__.strip().splitlines()[0])
    parser.add_argument("results", help="OUT.h5 written by floatsweep campaign")
    parser.add_argument("--x", required=True, help="parameter on the horizontal axis")
    parser.add_argument("--series", help="parameter with one line per value")
    parser.add_argument("--channel", required=True, help="e.g. connections/hawser/tension")
    parser.add_argument("--statistic", default="max",
                        help="mean, std, min, max or rayleigh_mpm (default max)")
    parser.add_argument("-o", "--output", default="campaign.png", help="PNG to write")
    args = parser.parse_args()

    name, units, x, series, y = read(args.results, args)
    if y.size == 0:
        fail("no finished case has %s of %s" % (args.statistic, args.channel))
    fig, ax = plt.subplots(figsize=(7, 4.5))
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
        label = None if g is None else "%s = %s" % (args.series, shown)
        line, = ax.plot(positions, mean, "o-", label=label)
        if np.any(high > low):  # other parameters vary too: show their spread
            ax.fill_between(positions, low, high, color=line.get_color(), alpha=0.15)
        if x.dtype.kind != "f":
            ax.set_xticks(positions, xs)
    ax.set_xlabel(args.x)
    ax.set_ylabel("%s of %s [%s]" % (args.statistic, args.channel, units))
    ax.set_title("campaign %s" % name)
    ax.grid(True, alpha=0.3)
    if series is not None:
        ax.legend()
    fig.tight_layout()
    fig.savefig(args.output, dpi=120)
    print(args.output)
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""Plots one case of a FloatSweep results file: time series, spectra, amplitude spectra and
rainflow histograms, as PNG.

Usage: /usr/bin/python3 scripts/plot_case.py OUT.h5 [-o PREFIX] [--case ID] [--skip S]

Writes, and prints the names of:
  PREFIX_timeseries.png  motions and tensions in time: one subplot per dataset and unit
                         (e.g. the FPSO's translations in m, its rotations in rad);
  PREFIX_spectra.png     the stored spectral densities, one log-y subplot per channel group
                         and unit;
  PREFIX_amplitude.png   amplitude spectra of the same series (2 |X_k| / N of the record after
                         the first S seconds: a sinusoid of amplitude A shows as A), one
                         subplot per dataset and unit;
  PREFIX_rainflow.png    the rainflow histograms of `floatsweep post fatigue` (post/fatigue),
                         cycles per tension range, when the case has them.
PREFIX defaults to OUT (without .h5) + "_" + case id; the case defaults to the first of the
campaign. OUT may be a campaign's index (the case is then read through its link).
Exit status: 0 if something was plotted, 1 if the case has nothing to plot, 2 on bad usage
or a file that is not a FloatSweep results file.
"""

import argparse
import os
import re
import sys

import h5py
import matplotlib

matplotlib.use("Agg")  # no display needed; must precede pyplot
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_common import after, amplitude_spectrum, series, text, walk  # noqa: E402


def time_series_panels(case):
    """[(title, [(label, values)], x)] : one panel per dataset and unit."""
    if "time" not in case:
        return []
    time = case["time"][()]
    panels = []
    for path, columns in series(case):
        by_unit = {}
        for name, unit, column in columns:
            if column.size and np.all(column == column[0]):
                continue  # a fixed DOF or an idle channel: nothing to see
            by_unit.setdefault(unit, []).append((name, column))
        for unit, lines in by_unit.items():
            panels.append(("%s [%s]" % (path, unit) if unit else path, lines, time))
    return panels


def amplitude_panels(series_panels, skip_s):
    """[(title, [(label, omega, amplitude)])] of the time-series panels' records after skip_s."""
    panels = []
    for title, lines, time in series_panels:
        spectra = []
        for label, values in lines:
            t, x = after(time, values, skip_s)
            omega, amplitude = amplitude_spectrum(t, x)
            if omega.size and np.any(amplitude > 0):
                spectra.append((label, omega, amplitude))
        if spectra:
            panels.append((title, spectra))
    return panels


def rainflow_panels(case):
    """[(channel, units, centres, widths, cycles, damage)] of post/fatigue."""
    if "post" not in case or "fatigue" not in case["post"]:
        return []
    panels = []
    for path, grp in walk(case["post"]["fatigue"]):
        if not (isinstance(grp, h5py.Group) and "range_cycles" in grp):
            continue
        lower, upper = grp["range_lower"][()], grp["range_upper"][()]
        cycles = grp["range_cycles"][()]
        if not np.any(cycles > 0):
            continue
        damage = float(grp["damage"][()]) if "damage" in grp else float("nan")
        units = text(grp["range_lower"].attrs.get("units", ""))
        panels.append((path, units, 0.5 * (lower + upper), upper - lower, cycles, damage))
    return panels


def spectrum_panels(case):
    """[(title, [(label, density)], frequency)] grouped by parent path and density units."""
    if "spectra" not in case:
        return []
    groups = {}
    for path, grp in walk(case["spectra"]):
        if not (isinstance(grp, h5py.Group) and "frequency" in grp and "density" in grp):
            continue
        parent, _, leaf = path.rpartition("/")
        unit = text(grp["density"].attrs.get("units", ""))
        density = np.asarray(grp["density"][()], dtype=float)
        if not np.any(density > 0):
            continue  # a constant channel has no spectrum to show
        density[density <= 0] = np.nan  # a log axis cannot show zeros
        key = (parent, unit)
        groups.setdefault(key, []).append((leaf, grp["frequency"][()], density))
    panels = []
    for (parent, unit), lines in groups.items():
        panels.append(("%s [%s]" % (parent or "spectra", unit), lines))
    return panels


def draw_amplitude(panels, title, filename):
    fig, axes = plt.subplots(len(panels), 1, squeeze=False, figsize=(10, 1.0 + 2.4 * len(panels)))
    for ax, (name, lines) in zip(axes[:, 0], panels):
        top = 0.0
        for label, omega, amplitude in lines:
            ax.plot(omega, amplitude, linewidth=0.9, label=label)
            # the band that holds the response: up to where it falls below 2 % of its peak
            live = omega[amplitude > 2e-2 * amplitude.max()]
            top = max(top, live[-1] if live.size else 0.0)
        if top > 0:
            ax.set_xlim(0, min(1.5 * top, max(l[1][-1] for l in lines)))
        ax.set_ylabel("amplitude of\n" + name, fontsize=8)
        ax.set_xlabel("ω [rad/s]")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7, loc="upper right")
    fig.suptitle(title + " — amplitude spectrum")
    fig.tight_layout()
    fig.savefig(filename, dpi=110)
    plt.close(fig)


def draw_rainflow(panels, title, filename):
    fig, axes = plt.subplots(len(panels), 1, squeeze=False, figsize=(8, 1.2 + 2.4 * len(panels)))
    for ax, (channel, units, centres, widths, cycles, damage) in zip(axes[:, 0], panels):
        ax.bar(centres, cycles, width=widths, color="C0", edgecolor="C1", linewidth=0.5)
        ax.set_yscale("log")
        ax.set_xlabel("range of %s [%s]" % (channel, units))
        ax.set_ylabel("cycles")
        shown = "" if np.isnan(damage) else ", Miner damage %.3g" % damage
        ax.set_title("%s%s" % (channel, shown), fontsize=9)
        ax.grid(True, which="both", alpha=0.3)
    fig.suptitle(title + " — rainflow histogram")
    fig.tight_layout()
    fig.savefig(filename, dpi=110)
    plt.close(fig)


def case_title(case_id, case):
    status = text(case.attrs.get("status", "?"))
    title = "case %s (%s)" % (case_id, status)
    error = text(case.attrs.get("error", ""))
    if error:
        title += ": " + (error if len(error) <= 90 else error[:87] + "...")
    return title


def draw_time_series(panels, title, filename):
    fig, axes = plt.subplots(len(panels), 1, sharex=True, squeeze=False,
                             figsize=(10, 1.0 + 2.2 * len(panels)))
    for ax, (name, lines, time) in zip(axes[:, 0], panels):
        for label, values in lines:
            ax.plot(time, values, linewidth=0.8, label=label)
        ax.set_ylabel(name, fontsize=8)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7, loc="upper right")
    axes[-1, 0].set_xlabel("time [s]")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(filename, dpi=110)
    plt.close(fig)


def draw_spectra(panels, title, filename):
    fig, axes = plt.subplots(len(panels), 1, squeeze=False, figsize=(10, 1.0 + 2.6 * len(panels)))
    for ax, (name, lines) in zip(axes[:, 0], panels):
        for label, frequency, density in lines:
            few = len(frequency) < 50  # a short spectrum is unreadable without markers
            ax.plot(frequency, density, linewidth=0.9, label=label, marker="." if few else None)
        ax.set_yscale("log")
        # Show the band that holds the energy: up to where the density has fallen 1e8 below
        # its peak (three times further, at most the Nyquist frequency).
        top = 0.0
        for _, frequency, density in lines:
            peak = np.nanmax(density)
            live = frequency[np.nan_to_num(density) > 1e-8 * peak]
            if live.size:
                top = max(top, live[-1])
        if top > 0:
            ax.set_xlim(0, min(3 * top, max(l[1][-1] for l in lines)))
            ax.set_ylim(bottom=1e-9 * max(np.nanmax(l[2]) for l in lines))
        ax.set_ylabel(name, fontsize=8)
        ax.set_xlabel("ω [rad/s]")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7, loc="upper right")
    fig.suptitle(title + " — spectral density")
    fig.tight_layout()
    fig.savefig(filename, dpi=110)
    plt.close(fig)


def default_prefix(h5_path, case_id):
    stem = h5_path[:-3] if h5_path.endswith(".h5") else h5_path
    return stem + "_" + re.sub(r"[^A-Za-z0-9._-]", "_", case_id)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results", help="FloatSweep results file (.h5)")
    parser.add_argument("-o", "--output", metavar="PREFIX", help="output file prefix")
    parser.add_argument("--case", metavar="ID", help="case to plot (default: the first)")
    parser.add_argument("--skip", metavar="S", type=float, default=0.0,
                        help="seconds left out at the start of the amplitude spectra")
    args = parser.parse_args(argv)

    try:
        f = h5py.File(args.results, "r")
    except OSError as e:
        print("%s: cannot open: %s" % (args.results, e), file=sys.stderr)
        return 2
    with f:
        if text(f.attrs.get("format", "")) != "floatsweep-results" or "cases" not in f:
            print("%s: not a FloatSweep results file" % args.results, file=sys.stderr)
            return 2
        ids = [text(i) for i in f["campaign/id"][()]] if "campaign/id" in f else list(f["cases"])
        if not ids:
            print("%s: holds no cases" % args.results, file=sys.stderr)
            return 1
        case_id = args.case if args.case is not None else ids[0]
        if case_id not in f["cases"]:
            print("%s: no case %r; cases are: %s" % (args.results, case_id, ", ".join(ids)),
                  file=sys.stderr)
            return 2
        case = f["cases"][case_id]
        prefix = args.output or default_prefix(args.results, case_id)
        if os.path.dirname(prefix):
            os.makedirs(os.path.dirname(prefix), exist_ok=True)
        title = case_title(case_id, case)
        written = []
        timeseries = time_series_panels(case)
        if timeseries:
            written.append(prefix + "_timeseries.png")
            draw_time_series(timeseries, title, written[-1])
        spectra = spectrum_panels(case)
        if spectra:
            written.append(prefix + "_spectra.png")
            draw_spectra(spectra, title, written[-1])
        amplitudes = amplitude_panels(timeseries, args.skip)
        if amplitudes:
            written.append(prefix + "_amplitude.png")
            draw_amplitude(amplitudes, title, written[-1])
        rainflow = rainflow_panels(case)
        if rainflow:
            written.append(prefix + "_rainflow.png")
            draw_rainflow(rainflow, title, written[-1])
    if not written:
        print("%s: case %s has no time series or spectra to plot" % (args.results, case_id),
              file=sys.stderr)
        return 1
    for path in written:
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

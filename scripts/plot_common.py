"""What scripts/plot_case.py and scripts/plot_campaign.py share: reading a case's series
from a FloatSweep results file (h5py) and the two transforms they plot (an amplitude
spectrum, the amplitude of one harmonic). Not a command."""

import h5py
import numpy as np

# Groups of a case that hold no time series.
NOT_SERIES = ("input", "time", "statistics", "spectra", "post", "decay", "offset")


def text(value):
    return value.decode("utf-8") if isinstance(value, (bytes, np.bytes_)) else str(value)


def walk(group, prefix=""):
    """(relative path, object) for everything below group, in stored (creation) order."""
    for name, obj in group.items():
        path = prefix + name
        yield path, obj
        if isinstance(obj, h5py.Group):
            yield from walk(obj, path + "/")


def series(case):
    """[(dataset path, [(column name, unit, values)])] of every time series of the case, in
    stored order; coordinates (dimension scales: time, dof, node ...) left out."""
    if "time" not in case:
        return []
    nt = case["time"].shape[0]
    out = []
    for path, ds in walk(case):
        if path.split("/")[0] in NOT_SERIES or not isinstance(ds, h5py.Dataset):
            continue
        if h5py.h5ds.is_scale(ds.id) or ds.dtype.kind != "f" or ds.ndim not in (1, 2):
            continue
        if ds.shape[0] != nt:
            continue
        values = ds[()].reshape(nt, -1)
        ncols = values.shape[1]
        names = text(ds.attrs.get("columns", "")).split(", ")
        if len(names) != ncols:
            names = ["%s[%d]" % (path, i) for i in range(ncols)]
        units = text(ds.attrs.get("units", "")).split(", ")
        if len(units) != ncols:
            units = units[:1] * ncols
        out.append((path, [(n, u, values[:, i]) for i, (n, u) in enumerate(zip(names, units))]))
    return out


def channel_values(case, channel):
    """The time and values of channel `bodies/fpso/surge`, `connections/hawser/tension` ...
    (a column of a 2-D dataset named by its parent and column), or None."""
    for path, columns in series(case):
        for name, unit, values in columns:
            full = path if len(columns) == 1 else path.rpartition("/")[0] + "/" + name
            if full == channel:
                return case["time"][()], values, unit
    return None


def amplitude_spectrum(time, values):
    """(omega [rad/s], amplitude [units]) of a uniformly sampled record: the one-sided
    amplitude of each Fourier component, 2 |X_k| / N, so that a sinusoid of amplitude A at a
    frequency of the grid shows as A."""
    n = len(values)
    if n < 4:
        return np.zeros(0), np.zeros(0)
    dt = (time[-1] - time[0]) / (n - 1)
    x = values - values.mean()
    amplitude = 2.0 * np.abs(np.fft.rfft(x)) / n
    omega = 2.0 * np.pi * np.fft.rfftfreq(n, dt)
    return omega[1:], amplitude[1:]


def harmonic_amplitude(time, values, omega):
    """The amplitude of the component at omega [rad/s]: least squares of
    a cos(omega t) + b sin(omega t) + c on the record, sqrt(a^2 + b^2)."""
    basis = np.column_stack([np.cos(omega * time), np.sin(omega * time), np.ones_like(time)])
    (a, b, _), *_ = np.linalg.lstsq(basis, values, rcond=None)
    return float(np.hypot(a, b))


def after(time, values, skip_s):
    keep = time >= time[0] + skip_s
    return time[keep], values[keep]

"""Wave measures shared by all chapters (defined once, used everywhere).

Conventions follow Zhang (see SPEC "Derived wave measures"): speeds from the times of
maxima at two probes a known distance apart; temporal widths between the two points
where a hump crosses a fraction of its maximum; spatial width = temporal width x speed.
"""

from __future__ import annotations

import numpy as np

__all__ = ["speed_from_peaks", "crossing_width", "mitigation_ratio"]


def speed_from_peaks(t1: float, t2: float, distance: float) -> float:
    """Speed [m/s] of a pulse whose maximum passes two probes ``distance`` [m] apart."""
    dt = t2 - t1
    if dt <= 0:
        raise ValueError(f"the second probe must peak later (t2 - t1 = {dt:.3e} s)")
    return distance / dt


def crossing_width(t: np.ndarray, y: np.ndarray, fraction: float = 0.5) -> float:
    """Width [units of t] of the hump around the global maximum of ``y`` at ``fraction``.

    The two crossings of ``fraction * max(y)`` nearest the maximum are located by linear
    interpolation between samples. ``fraction = 0.5`` is the FWHM, 0.05 the 5 % width of
    ch4.1, 0.25 the width of ch4.2.

    Parameters
    ----------
    t : ndarray (R,)
        Increasing sample times.
    y : ndarray (R,)
        Signal, one hump above the threshold around its maximum.
    """
    t = np.asarray(t, dtype=float)
    y = np.asarray(y, dtype=float)
    k = int(np.argmax(y))
    thr = fraction * y[k]
    i = k
    while i > 0 and y[i - 1] > thr:
        i -= 1
    j = k
    while j < y.size - 1 and y[j + 1] > thr:
        j += 1
    if i == 0 or j == y.size - 1:
        raise ValueError("the hump is cut by the ends of the record")
    tl = t[i - 1] + (thr - y[i - 1]) * (t[i] - t[i - 1]) / (y[i] - y[i - 1])
    tr = t[j] + (thr - y[j]) * (t[j + 1] - t[j]) / (y[j + 1] - y[j])
    return tr - tl


def mitigation_ratio(peak_last: float, peak_first: float) -> float:
    """Force mitigation ratio ``mu = F_N,max / F_1,max`` (ch4.1)."""
    return peak_last / peak_first

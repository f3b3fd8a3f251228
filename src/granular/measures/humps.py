"""The first hump of a record and its widths, defined once for every chapter.

A *hump* is the incident pulse at a probe: the samples from the first crossing of
``fraction x max(y)`` to the next fall below it (the wall's reflection comes later and
may be larger). Its peak is refined by the parabola through the three samples around
the largest one (O(h^2) in the sampling interval h; record finely enough for the
accuracy wanted, or use the kernel's own maxima, which are exact to the integrator).

**Two readings of "the first peak"** (the text does not say which it takes): the
maximum of the first hump above the threshold (``peak``, the chapters' default) and
the hump's *first local maximum* (``first_max``: the first sample above the threshold
that its successor does not exceed, refined the same way). They differ where the
incident pulse has a shoulder or a train of peaks above the threshold; each chapter
keeps both (:data:`READINGS`, :func:`reading`).

Widths (Zhang, SPEC "Derived wave measures"): the temporal width between the two
points where the hump crosses a fraction of its peak (5 % in ch2 and ch4.1, 25 % in
ch4.2, 50 % for the FWHM). The trailing edge of a pulse that is still forming (or a
dispersive Palmgren chain's pulse) carries an oscillatory tail; where the tail's
first minimum stays above the fraction, a trailing crossing jumps from one contact to
the next (seen in Fig. 7(b, e): 14.8 -> 11.2 diameters between neighbouring
contacts). :func:`hump_width` therefore offers ``edge="leading"``: twice the time
from the leading crossing to the peak, exact for the symmetric solitary hump and
smooth along the chain.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from granular.measures.waves import crossing_width

__all__ = ["Hump", "first_hump", "hump_width", "READINGS", "reading"]

#: the two readings of a hump's peak: its maximum above the threshold, its first local
#: maximum
READINGS = ("hump_max", "first_max")


@dataclass(frozen=True)
class Hump:
    """The first hump of a record.

    Attributes
    ----------
    t_peak, peak : float
        Parabola-refined time [s] and value of its maximum.
    start, stop : int
        Samples ``[start, stop)`` above the threshold.
    window : slice
        From the minimum before the hump to the minimum after it (for widths).
    t_first_max, first_max : float
        Parabola-refined time [s] and value of the hump's first local maximum (equal
        to ``t_peak``, ``peak`` where the hump rises to one maximum).
    """

    t_peak: float
    peak: float
    start: int
    stop: int
    window: slice
    t_first_max: float = float("nan")
    first_max: float = float("nan")


def _refined(t: np.ndarray, y: np.ndarray, k: int) -> tuple[float, float]:
    """Time and value of the parabola through samples k - 1, k, k + 1."""
    ym, y0, yp = float(y[k - 1]), float(y[k]), float(y[k + 1])
    den = ym - 2.0 * y0 + yp
    off = 0.5 * (ym - yp) / den if den < 0.0 else 0.0
    return float(t[k]) + off * float(t[k + 1] - t[k]), y0 - 0.25 * (ym - yp) * off


def reading(h: Hump, which: str = "hump_max") -> tuple[float, float]:
    """(time [s], value) of a hump's peak in one of the :data:`READINGS`."""
    if which == "hump_max":
        return h.t_peak, h.peak
    if which == "first_max":
        return h.t_first_max, h.first_max
    raise ValueError(f"reading must be one of {READINGS}, got {which!r}")


def first_hump(t: np.ndarray, y: np.ndarray, fraction: float) -> Hump:
    """The first hump of ``y`` above ``fraction * max(y)``.

    Parameters
    ----------
    t, y : ndarray, shape (R,)
        Uniformly sampled record (times [s], values).
    fraction : float
        Threshold as a fraction of the record's maximum, in (0, 1).

    Raises
    ------
    ValueError
        The record has no positive value, or the hump's maximum is the last or first
        sample (the pulse is cut by the record).
    """
    y = np.asarray(y, dtype=float)
    top = float(np.max(y)) if y.size else 0.0
    thr = fraction * top
    if not thr > 0:
        raise ValueError("the record has no positive hump")
    above = y > thr
    i0 = int(np.argmax(above))
    rest = np.flatnonzero(~above[i0:])
    i1 = y.size if rest.size == 0 else i0 + int(rest[0])
    k = i0 + int(np.argmax(y[i0:i1]))
    if k == 0 or k == y.size - 1:
        raise ValueError("the first hump's maximum is at the end of the record")
    t_peak, peak = _refined(t, y, k)
    # the first local maximum: the first sample of the hump its successor does not
    # exceed (at the latest the hump's largest sample)
    drop = np.flatnonzero(y[i0 + 1:k + 1] <= y[i0:k])
    k1 = i0 + int(drop[0]) if drop.size else k
    t_first, first = (t_peak, peak) if k1 == k else _refined(t, y, max(k1, 1))
    # the window runs down both flanks to the nearest rise: back from i0 while samples
    # do not increase, on from i1 - 1 while they do not increase (vectorized: a record
    # of zeros before the pulse made a sample-by-sample Python walk cost 17 ms on the
    # 16 600 samples of a Chapter 3 sensor)
    rise_before = np.flatnonzero(y[:i0] > y[1:i0 + 1])   # y[j - 1] > y[j] at j = k + 1
    lo = int(rise_before[-1]) + 1 if rise_before.size else 0
    rise_after = np.flatnonzero(y[i1:] > y[i1 - 1:-1])   # y[j + 1] > y[j] at j = i1-1+k
    hi = i1 - 1 + int(rise_after[0]) if rise_after.size else y.size - 1
    return Hump(t_peak, peak, i0, i1, slice(lo, hi + 1), t_first, first)


def hump_width(t: np.ndarray, y: np.ndarray, hump: Hump, fraction: float,
               edge: str = "both") -> float:
    """Temporal width [s] of a hump at ``fraction`` of its largest sample.

    Parameters
    ----------
    t, y : ndarray, shape (R,)
        The record the hump came from.
    hump : Hump
        From :func:`first_hump`.
    fraction : float
        In (0, 1): 0.05 for the 5 % width, 0.5 for the FWHM.
    edge : {"both", "leading"}
        ``"both"``: between the leading and the trailing crossing within the hump's
        window (a crossing not reached within it falls on the window's edge).
        ``"leading"``: twice the time from the leading crossing to the peak.

    Returns
    -------
    float
        NaN where no crossing is found.
    """
    win = hump.window
    t = np.asarray(t, dtype=float)
    y = np.asarray(y, dtype=float)
    # the window closed by zeros just outside it: crossings not reached inside fall on
    # its edges
    seg_t = np.concatenate([[t[win][0] - 1e-12], t[win], [t[win][-1] + 1e-12]])
    seg = np.concatenate([[0.0], y[win], [0.0]])
    if edge == "both":
        try:
            return crossing_width(seg_t, seg, fraction)
        except ValueError:
            return float("nan")
    if edge != "leading":
        raise ValueError(f"edge must be 'both' or 'leading', got {edge!r}")
    k = int(np.argmax(seg))
    thr = fraction * seg[k]
    i = k
    while i > 0 and seg[i - 1] > thr:
        i -= 1
    if i == 0:
        return float("nan")
    t_lead = seg_t[i - 1] + (thr - seg[i - 1]) * (seg_t[i] - seg_t[i - 1]) / (
        seg[i] - seg[i - 1])
    return 2.0 * (hump.t_peak - float(t_lead))

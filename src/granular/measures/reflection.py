"""Readings of a probe's peak on a chain that ends on a wall, where the wall's
reflection may reach the probe within the record (Zhang's Table 7 at thick walls).

Kept apart from :mod:`granular.measures.humps`, which the chapters' studies read: these
readings are the FE-vs-DEM renderer's (:mod:`granular.figures.fe_dynamics`) and the FE
studies'.

* :func:`first_hump_peak`: the first hump's peak (:func:`~granular.measures.humps.
  first_hump`), NaN where the record ends inside it;
* :func:`closed_first_hump`: the first hump where it has closed within the record, else
  None (the FE studies refuse such a run: its reading could lie beyond the record);
* :func:`before_reflection`: the largest value before the pulse is at the wall, taken
  as the time the last particle's record is largest (there the incident pulse and its
  reflection add up); a run long enough for a larger second arrival at the wall would
  need a record cut before it.
"""

from __future__ import annotations

import numpy as np

from granular.measures.humps import Hump, first_hump

__all__ = ["before_reflection", "closed_first_hump", "first_hump_peak"]


def first_hump_peak(t: np.ndarray, y: np.ndarray, fraction: float) -> float:
    """The peak of ``y``'s first hump above ``fraction`` of its maximum, or NaN where
    :func:`~granular.measures.humps.first_hump` finds none to read (no positive value,
    or the hump's maximum is the record's first or last sample).

    Parameters
    ----------
    t, y : ndarray, shape (R,)
        Uniform record times [s] and values.
    fraction : float
        Threshold as a fraction of the record's maximum, in (0, 1).
    """
    h = _first_hump_or_none(t, y, fraction)
    return float("nan") if h is None else h.peak


def _first_hump_or_none(t: np.ndarray, y: np.ndarray, fraction: float) -> Hump | None:
    try:
        return first_hump(t, y, fraction)
    except ValueError:  # no hump to read
        return None


def closed_first_hump(t: np.ndarray, y: np.ndarray, fraction: float) -> Hump | None:
    """``y``'s first hump above ``fraction`` of its maximum
    (:func:`~granular.measures.humps.first_hump`) where it falls below the threshold
    again within the record; None where the record ends inside it (or its maximum is
    the record's last sample), so that its peak may lie beyond the record.

    Parameters: as :func:`first_hump_peak`.
    """
    h = _first_hump_or_none(t, y, fraction)
    return h if h is not None and h.stop < len(t) else None


def before_reflection(t: np.ndarray, y: np.ndarray, end: np.ndarray
                      ) -> tuple[float, float, int]:
    """The incident peak of a probe's record: the largest value of ``y`` up to the
    sample where the last particle's record ``end`` is largest (the pulse at the wall).

    Parameters
    ----------
    t, y, end : ndarray, shape (R,)
        Uniform record times [s], the probe's record and the last particle's.

    Returns
    -------
    (float, float, int)
        The peak, the window's end [s] and the peak's sample. The peak is NaN where the
        window's largest value is its last sample and ``y`` rises beyond it (the
        incident pulse and its reflection overlap at the probe, so no value is the
        incident one's alone), or where ``end`` is largest at the record's last sample
        (the pulse has not reached the wall within the record).
    """
    y = np.asarray(y, dtype=float)
    kw = int(np.argmax(end))
    k = int(np.argmax(y[:kw + 1]))
    if kw == y.size - 1 or (k == kw and y[kw + 1] > y[kw]):
        return float("nan"), float(t[kw]), k
    return float(y[k]), float(t[kw]), k

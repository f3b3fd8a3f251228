"""Link kind ``tabulated``: a monotone force-approach law through calibration points,
for the laws that mechanics models compute (:mod:`granular.mechanics.calibrated`).

Between the points the force is the shape-preserving cubic Hermite interpolant
(Fritsch and Carlson 1980; the slopes of scipy's ``PchipInterpolator``); its stored
energy is the exact integral of the cubic and its tangent stiffness the cubic's
derivative. Beyond the last point the force goes on linearly with the end slope, and
the run records that the link left the calibrated range. In a scene: ``{law:
tabulated, approach: [...], force: [...]}``.

Validity: the calibrated range, the last point of the table (``valid_approach``): a
calibration states where it holds, and no strain bound is added to it (a hollow
cylinder's law is calibrated far into its collapse). An approach reaching the link's
size is refused like any other's (the bodies passed through each other).

``P[l] = [m, x_0..x_(m-1), F_0.., s_0.., E_0.., M_0..]``: knots x [m] (x_0 = 0), forces
F [N] (F_0 = 0), slopes s [N/m] of the cubic, stored energy E [J] at the knots (exact
integrals of the cubic), and M_i [N/m], the largest slope of the cubic on [0, x_i] (the
time-step stiffness).
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from granular.base.checks import mapping, number, required
from granular.base.errors import SceneError
from granular.laws.base import Law, LawKind, increasing_inverse

__all__ = ["KIND", "MAX_TABLE", "tabulated"]

#: most calibration points of a tabulated law in a scene
MAX_TABLE = 10_000


@nb.njit
def _tab_interval(P, l, d):
    """Index i with x_i <= d < x_(i+1) (m - 1 beyond the table), by bisection."""
    m = int(P[l, 0])
    lo = 0
    hi = m - 1
    if d >= P[l, m]:
        return m - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if P[l, 1 + mid] <= d:
            lo = mid
        else:
            hi = mid
    return lo


@nb.njit(inline="always")
def _tab_piece(P, l, d):
    """The table piece holding approach d > 0: (beyond, x0, y0, s0, e0, h, y1, s1), the
    knot on its left (approach, force, slope, energy), its width and right knot's force
    and slope; ``beyond`` past the last knot (h, y1, s1 then unused)."""
    m = int(P[l, 0])
    i = _tab_interval(P, l, d)
    x0 = P[l, 1 + i]
    y0 = P[l, 1 + m + i]
    s0 = P[l, 1 + 2 * m + i]
    e0 = P[l, 1 + 3 * m + i]
    if i == m - 1:
        return True, x0, y0, s0, e0, 0.0, 0.0, 0.0
    return (False, x0, y0, s0, e0, P[l, 2 + i] - x0, P[l, 2 + m + i],
            P[l, 2 + 2 * m + i])


@nb.njit
def _tab_force(P, S, l, d):  # noqa: ARG001
    if d <= 0.0:
        return 0.0
    beyond, x0, y0, s0, _e0, h, y1, s1 = _tab_piece(P, l, d)
    if beyond:
        return y0 + s0 * (d - x0)
    t = (d - x0) / h
    t2 = t * t
    t3 = t2 * t
    return (y0 * (2.0 * t3 - 3.0 * t2 + 1.0) + h * s0 * (t3 - 2.0 * t2 + t)
            + y1 * (3.0 * t2 - 2.0 * t3) + h * s1 * (t3 - t2))


@nb.njit
def _tab_energy(P, S, l, d):  # noqa: ARG001
    if d <= 0.0:
        return 0.0
    beyond, x0, y0, s0, e0, h, y1, s1 = _tab_piece(P, l, d)
    if beyond:
        r = d - x0
        return e0 + y0 * r + 0.5 * s0 * r * r
    t = (d - x0) / h
    t2 = t * t
    t3 = t2 * t
    t4 = t3 * t
    # integrals over [0, t] of the four Hermite basis functions
    i00 = 0.5 * t4 - t3 + t
    i10 = 0.25 * t4 - 2.0 * t3 / 3.0 + 0.5 * t2
    i01 = -0.5 * t4 + t3
    i11 = 0.25 * t4 - t3 / 3.0
    return e0 + h * (y0 * i00 + h * s0 * i10 + y1 * i01 + h * s1 * i11)


@nb.njit
def _tab_stiffness(P, S, l, d):  # noqa: ARG001
    m = int(P[l, 0])
    if d <= 0.0:
        return P[l, 1 + 4 * m]
    i = _tab_interval(P, l, d)
    # the largest slope on [0, x_(i+1)] bounds the slope anywhere on [0, d]
    j = min(i + 1, m - 1)
    return P[l, 1 + 4 * m + j]


@nb.njit
def _tab_energy_at(P, l, d):
    return _tab_energy(P, P, l, d)


@nb.njit
def _tab_force_at(P, l, d):
    return _tab_force(P, P, l, d)


_energy_inverse = increasing_inverse(_tab_energy_at)
_force_inverse = increasing_inverse(_tab_force_at)


@nb.njit
def _tab_d_energy(P, l, e):
    if e <= 0.0:
        return 0.0
    m = int(P[l, 0])
    lo = 0.0
    last_x = P[l, m]
    last_e = P[l, 4 * m]
    if e >= last_e:
        # linear extrapolation: e = E + F r + s r^2 / 2
        y = P[l, 2 * m]
        s = P[l, 3 * m]
        r = (2.0 * (e - last_e) / (y + math.sqrt(y * y + 2.0 * s * (e - last_e)))
             if y > 0.0 or s > 0.0 else math.inf)
        return last_x + r
    return _energy_inverse(P, l, e, lo, last_x)


@nb.njit
def _tab_d_force(P, l, F):
    if F <= 0.0:
        return 0.0
    m = int(P[l, 0])
    last_x = P[l, m]
    last_y = P[l, 2 * m]
    if F >= last_y:
        s = P[l, 3 * m]
        return last_x + (F - last_y) / s if s > 0.0 else math.inf
    return _force_inverse(P, l, F, 0.0, last_x)


@nb.njit
def _tab_valid(P, l):
    return P[l, int(P[l, 0])]


def tabulated(approach: np.ndarray, force: np.ndarray, name: str = "tabulated law") -> Law:
    """Monotone law through calibration points ``(approach_i, force_i)``.

    The force between the points is the shape-preserving cubic Hermite interpolant of
    Fritsch and Carlson (the slopes of scipy's ``PchipInterpolator``), so a monotone
    table gives a monotone law with no overshoot; the stored energy is the exact
    integral of that cubic and the tangent stiffness its derivative. Beyond the last
    point the force continues linearly with the end slope; the last approach is the
    calibrated range (``Law.valid_approach``), and runs record links that exceed it.

    Parameters
    ----------
    approach : array, shape (m,)
        Approaches [m], strictly increasing, the first 0 (m >= 2).
    force : array, shape (m,)
        Forces [N], non-decreasing, the first 0.
    """
    from scipy.interpolate import PchipInterpolator

    x = np.asarray(approach, dtype=float).ravel()
    y = np.asarray(force, dtype=float).ravel()
    if x.size != y.size or x.size < 2:
        raise ValueError("a tabulated law needs at least 2 points, as many forces as "
                         "approaches")
    if not (np.all(np.isfinite(x)) and np.all(np.isfinite(y))):
        raise ValueError("tabulated law: approaches and forces must be finite")
    if x[0] != 0.0 or y[0] != 0.0:
        raise ValueError("tabulated law: the first point must be (0 m, 0 N)")
    if np.any(np.diff(x) <= 0):
        raise ValueError("tabulated law: approaches must be strictly increasing")
    if np.any(np.diff(y) < 0):
        raise ValueError("tabulated law: forces must be non-decreasing (a monotone law)")
    if x.size == 2:
        s = np.full(2, (y[1] - y[0]) / (x[1] - x[0]))
    else:
        s = PchipInterpolator(x, y).derivative()(x)
    s = np.maximum(s, 0.0)
    h = np.diff(x)
    # exact integral of the cubic over each interval: h (y0 + y1)/2 + h^2 (s0 - s1)/12
    seg = h * (y[:-1] + y[1:]) / 2.0 + h**2 * (s[:-1] - s[1:]) / 12.0
    E = np.concatenate([[0.0], np.cumsum(seg)])
    # largest slope of the cubic on each interval: at its ends or where p'' = 0
    smax = np.maximum(s[:-1], s[1:])
    for i in range(h.size):
        a = 6.0 * (y[i] - y[i + 1]) / h[i] + 3.0 * (s[i] + s[i + 1])  # p' = a t^2 + b t + c
        b = -6.0 * (y[i] - y[i + 1]) / h[i] - 4.0 * s[i] - 2.0 * s[i + 1]
        if a < 0.0:
            t = -b / (2.0 * a)
            if 0.0 < t < 1.0:
                smax[i] = max(smax[i], a * t * t + b * t + s[i])
    M = np.concatenate([[s[0]], np.maximum.accumulate(smax)])
    params = np.concatenate([[float(x.size)], x, y, s, E, M])
    return Law("tabulated", tuple(params), name=name)


def parse(spec: dict, key: str) -> Law:
    """A scene's ``{law: tabulated, approach: [...], force: [...]}`` entry: 2 to
    :data:`MAX_TABLE` finite points, (0, 0) first, approaches increasing, forces
    non-decreasing."""
    d = mapping(spec, key, {"law", "approach", "force"})
    cols = []
    for name, unit in (("approach", "m"), ("force", "N")):
        x = required(d, name, key, f"a list of {unit} values")
        if not isinstance(x, list) or not 2 <= len(x) <= MAX_TABLE:
            raise SceneError(f"{key}.{name}", f"must be a list of 2 to {MAX_TABLE} "
                                              f"numbers ({unit})")
        cols.append([number(v, f"{key}.{name}[{i}]", f"a finite number ({unit})")
                     for i, v in enumerate(x)])
    if not any(f > 0.0 for f in cols[1]):
        # every force 0: the contact carries no load, and bodies pass through each other
        raise SceneError(f"{key}.force", "must rise above 0 N somewhere: a law of zero "
                                         "force everywhere holds no load (the bodies "
                                         "would pass through each other)")
    try:
        return tabulated(cols[0], cols[1], "tabulated law (scene)")
    except ValueError as exc:
        raise SceneError(key, str(exc)) from None


def _width(P_row: np.ndarray) -> int:
    return 1 + 5 * int(P_row[0])


KIND = LawKind(
    name="tabulated", params=(("table", "m, N, N/m, J, N/m"),),
    force=_tab_force, energy=_tab_energy, stiffness=_tab_stiffness,
    approach_for_energy=_tab_d_energy, approach_for_force=_tab_d_force,
    valid_approach=_tab_valid, parse=parse, width=_width,
    validity="its calibrated range (the last point of the table; the force continues "
             "linearly with the end slope beyond it)",
    description="monotone force-approach table, shape-preserving cubic (calibrated range "
                "recorded)")

"""Link kind ``series``: bodies in series at a common force, the link's approach the
sum of their compliances.

A link whose approach passes through several deformable pieces (a sphere's local Hertz
indentation into a tube, then that tube's own ring compression; two different tubes'
half compressions) carries one force F through all of them, and its approach is

    d(F) = sum_i (F / k_i)^(1 / n_i)  +  w(F)

with power-law parts ``(k_i, n_i)`` (Hertz: n = 3/2; Palmgren's half of a cylinder
pair: n = 10/9) and one tabulated part ``w(F)``: the sum of any calibrated curves
(:mod:`granular.mechanics.calibrated`), a shape-preserving cubic (Fritsch-Carlson
slopes, as scipy's ``PchipInterpolator``) in the force. ``d(F)`` is strictly
increasing, so the force at a given approach is its inverse, found per evaluation by
a safeguarded Newton iteration to round-off.

**Energy.** The stored energy is the integral of the force over the approach; by
parts, ``E(d) = F d - C(F)`` with ``C(F) = int_0^F d(f) df`` the complementary energy,
which is exact for both kinds of part: ``n_i/(n_i+1) F (F/k_i)^(1/n_i)`` for a power
part and the integral of the cubic for the table. ``dE/dd = F + (d - d(F)) dF/dd =
F`` exactly, and an error in the solved force enters E only at second order.

**Time step.** The tangent stiffness is ``1 / d'(F)``. Over ``[0, d]`` it is bounded
by ``1 / (sum_{n_i >= 1} d_i'(F(d)) + min_{[0, F]} w')``: a part with n >= 1 is least
compliant at the largest force, and a part with n < 1 is counted as rigid (its
compliance vanishes at first touch), so the bound holds for any mix.

**Range.** Beyond the table's last force ``w`` goes on linearly with its end slope
(as the ``tabulated`` kind) and the link's calibrated approach is ``d`` at that
force; a run records links that go past it. Without a table the law is closed-form
and unbounded.

``P[l] = [p, k_1, n_1, .., k_p, n_p, m, F_0..F_(m-1), w_0.., s_0.., C_0.., M_0..]``:
``p`` power parts, then ``m`` table knots (0: no table) of forces F [N] (F_0 = 0),
approaches w [m] (w_0 = 0), slopes s = dw/dF [m/N] of the cubic, complementary
energies C [J] at the knots (exact integrals of the cubic) and M_j [m/N], the smallest
slope of the cubic on ``[0, F_j]``.

In a scene: ``{law: series, parts: [{k, n}, {approach: [...], force: [...]}, ...]}``
(a part ``{k, n}`` is the compliance ``(F/k)^(1/n)``; a part with ``approach`` and
``force`` lists is a calibrated curve, the approach it takes at each force).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numba as nb
import numpy as np

from granular.base.checks import in_range, mapping, number, positive, required
from granular.base.errors import SceneError
from granular.laws.base import Law, LawKind
from granular.laws.kinds.power import LINEAR_STRAIN

__all__ = ["KIND", "MAX_PARTS", "MAX_TABLE", "series", "compliance_table"]

#: most parts of a series law in a scene, and most knots of its table
MAX_PARTS = 8
MAX_TABLE = 10_000


# ---------------------------------------------------------------- the table of w(F)
@nb.njit(inline="always")
def _table_base(P, l):
    """Column of ``m`` (the table's size) in row l."""
    return 1 + 2 * int(P[l, 0])


@nb.njit
def _table_eval(P, l, F):
    """(w, dw/dF, C, min slope on [0, F]) of the table at force F >= 0 (zeros without a
    table)."""
    b = _table_base(P, l)
    m = int(P[l, b])
    if m == 0:
        return 0.0, 0.0, 0.0, math.inf
    f0 = b + 1          # forces
    w0 = f0 + m         # approaches
    s0 = w0 + m         # slopes
    c0 = s0 + m         # complementary energies
    m0 = c0 + m         # smallest slopes
    if F >= P[l, f0 + m - 1]:
        j = m - 1
        r = F - P[l, f0 + j]
        s = P[l, s0 + j]
        w = P[l, w0 + j] + s * r
        c = P[l, c0 + j] + P[l, w0 + j] * r + 0.5 * s * r * r
        return w, s, c, min(P[l, m0 + j], s)
    lo = 0
    hi = m - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if P[l, f0 + mid] <= F:
            lo = mid
        else:
            hi = mid
    x0 = P[l, f0 + lo]
    h = P[l, f0 + lo + 1] - x0
    y0 = P[l, w0 + lo]
    y1 = P[l, w0 + lo + 1]
    g0 = h * P[l, s0 + lo]
    g1 = h * P[l, s0 + lo + 1]
    t = (F - x0) / h
    t2 = t * t
    t3 = t2 * t
    w = (y0 * (2.0 * t3 - 3.0 * t2 + 1.0) + g0 * (t3 - 2.0 * t2 + t)
         + y1 * (3.0 * t2 - 2.0 * t3) + g1 * (t3 - t2))
    dw = (y0 * (6.0 * t2 - 6.0 * t) + g0 * (3.0 * t2 - 4.0 * t + 1.0)
          + y1 * (6.0 * t - 6.0 * t2) + g1 * (3.0 * t2 - 2.0 * t)) / h
    t4 = t3 * t
    c = P[l, c0 + lo] + h * (y0 * (0.5 * t4 - t3 + t) + g0 * (0.25 * t4 - 2.0 * t3 / 3.0
                                                               + 0.5 * t2)
                             + y1 * (-0.5 * t4 + t3) + g1 * (0.25 * t4 - t3 / 3.0))
    # the smallest slope on [0, F_(lo+1)] bounds it from below on [0, F]
    return w, dw, c, P[l, m0 + lo + 1]


# ------------------------------------------------------------- the summed compliance
@nb.njit
def _approach(P, l, F):
    """(d(F), d'(F), C(F)) of the link at force F > 0: approach [m], compliance [m/N],
    complementary energy [J]."""
    p = int(P[l, 0])
    d = 0.0
    dd = 0.0
    c = 0.0
    for i in range(p):
        k = P[l, 1 + 2 * i]
        n = P[l, 2 + 2 * i]
        x = math.exp(math.log(F / k) / n)
        d += x
        dd += x / (n * F)
        c += n / (n + 1.0) * F * x
    w, dw, cw, _mn = _table_eval(P, l, F)
    return d + w, dd + dw, c + cw


@nb.njit
def _upper_force(P, l, d):
    """A force no smaller than the link's force at approach d > 0: every part takes at
    most the whole approach, so F(d) <= the force of any single part at d."""
    p = int(P[l, 0])
    hi = math.inf
    for i in range(p):
        k = P[l, 1 + 2 * i]
        n = P[l, 2 + 2 * i]
        hi = min(hi, k * math.exp(n * math.log(d)))
    b = _table_base(P, l)
    m = int(P[l, b])
    if m > 0:
        # the table alone: its knot above d, or the linear extrapolation beyond
        f0 = b + 1
        w0 = f0 + m
        s0 = w0 + m
        if d >= P[l, w0 + m - 1]:
            ft = P[l, f0 + m - 1] + (d - P[l, w0 + m - 1]) / P[l, s0 + m - 1]
        else:
            j = 1
            while P[l, w0 + j] < d:
                j += 1
            ft = P[l, f0 + j]
        hi = min(hi, ft)
    return hi


@nb.njit
def _series_force_of(P, l, d):
    """The common force F(d) [N] for d > 0: safeguarded Newton on d(F) - d."""
    lo = 0.0
    hi = _upper_force(P, l, d)
    F = hi
    for _ in range(200):
        g, dg, _c = _approach(P, l, F)
        g -= d
        if g > 0.0:
            hi = F
        else:
            lo = F
        if abs(g) <= 1e-15 * d or hi - lo <= 1e-15 * hi:
            break
        step = F - g / dg if dg > 0.0 and math.isfinite(dg) else -1.0
        F = step if lo < step < hi else 0.5 * (lo + hi)
    return F


@nb.njit
def _series_force(P, S, l, d):  # noqa: ARG001
    if d <= 0.0:
        return 0.0
    return _series_force_of(P, l, d)


@nb.njit
def _series_energy(P, S, l, d):  # noqa: ARG001
    if d <= 0.0:
        return 0.0
    F = _series_force_of(P, l, d)
    _g, _dg, c = _approach(P, l, F)
    return F * d - c


@nb.njit
def _series_stiffness(P, S, l, d):  # noqa: ARG001
    p = int(P[l, 0])
    F = _series_force_of(P, l, d) if d > 0.0 else 0.0
    comp = 0.0
    for i in range(p):
        k = P[l, 1 + 2 * i]
        n = P[l, 2 + 2 * i]
        if n > 1.0:
            if F <= 0.0:
                return 0.0  # a Hertz-like part is infinitely compliant at first touch
            comp += math.exp(math.log(F / k) / n) / (n * F)
        elif n == 1.0:
            comp += 1.0 / k
        # n < 1: rigid in the bound (its compliance vanishes at first touch)
    b = _table_base(P, l)
    if int(P[l, b]) > 0:
        _w, _dw, _c, mn = _table_eval(P, l, F)
        comp += mn
    return 1.0 / comp if comp > 0.0 else math.inf


@nb.njit
def _series_d_force(P, l, F):
    if F <= 0.0:
        return 0.0
    d, _dd, _c = _approach(P, l, F)
    return d


@nb.njit
def _series_d_energy(P, l, e):
    if e <= 0.0:
        return 0.0
    # bisection on the force: E(F) = F d(F) - C(F) increases with F
    lo = 0.0
    hi = 1e-6
    for _ in range(400):
        d, _dd, c = _approach(P, l, hi)
        if hi * d - c >= e:
            break
        lo = hi
        hi *= 2.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        d, _dd, c = _approach(P, l, mid)
        if mid * d - c < e:
            lo = mid
        else:
            hi = mid
        if hi - lo <= 1e-15 * hi:
            break
    d, _dd, _c = _approach(P, l, hi)
    return d


@nb.njit
def _series_softening(P, l):
    p = int(P[l, 0])
    for i in range(p):
        if P[l, 2 + 2 * i] >= 1.0:
            return False
    return int(P[l, _table_base(P, l)]) == 0


@nb.njit
def _series_valid(P, l):
    b = _table_base(P, l)
    m = int(P[l, b])
    if m == 0:
        return math.inf
    d, _dd, _c = _approach(P, l, P[l, b + m])
    return d


# ------------------------------------------------------------------- construction
def compliance_table(parts: Sequence[tuple[np.ndarray, np.ndarray]]
                     ) -> tuple[np.ndarray, np.ndarray]:
    """The summed approach of calibrated curves at common forces.

    Parameters
    ----------
    parts : sequence of (force, approach)
        Each a monotone curve, arrays of shape (m_i,): forces [N] strictly increasing
        from 0, approaches [m] from 0.

    Returns
    -------
    force, approach : ndarray, shape (m,)
        On the union of the parts' forces up to the smallest part's largest force, the
        sum of each part's monotone cubic (PCHIP) inverse ``w_i(F)``.
    """
    from scipy.interpolate import PchipInterpolator

    if not parts:
        raise ValueError("a compliance table needs at least one curve")
    curves = []
    for F, w in parts:
        F = np.asarray(F, dtype=float).ravel()
        w = np.asarray(w, dtype=float).ravel()
        if F.size != w.size or F.size < 2:
            raise ValueError("series law: a curve needs at least 2 points, as many "
                             "forces as approaches")
        if not (np.all(np.isfinite(F)) and np.all(np.isfinite(w))):
            raise ValueError("series law: a curve's forces and approaches must be finite")
        if F[0] != 0.0 or w[0] != 0.0:
            raise ValueError("series law: a curve must start at (0 N, 0 m)")
        if np.any(np.diff(F) <= 0) or np.any(np.diff(w) <= 0):
            raise ValueError("series law: a curve's forces and approaches must increase "
                             "strictly")
        curves.append((F, w))
    top = min(F[-1] for F, _ in curves)
    grid = np.unique(np.concatenate([F[F <= top] for F, _ in curves]))
    d = np.zeros_like(grid)
    for F, w in curves:
        d += PchipInterpolator(F, w)(grid)
    return grid, d


def _table_columns(F: np.ndarray, w: np.ndarray) -> np.ndarray:
    """The table's columns ``[m, F, w, s, C, M]`` of a strictly increasing w(F)."""
    from scipy.interpolate import PchipInterpolator

    if F.size == 2:
        s = np.full(2, (w[1] - w[0]) / (F[1] - F[0]))
    else:
        s = PchipInterpolator(F, w).derivative()(F)
    s = np.maximum(s, 0.0)
    h = np.diff(F)
    seg = h * (w[:-1] + w[1:]) / 2.0 + h**2 * (s[:-1] - s[1:]) / 12.0
    C = np.concatenate([[0.0], np.cumsum(seg)])
    # smallest slope of the cubic on each interval: at its ends or at its one interior
    # extremum of the slope (where p'' = 0)
    smin = np.minimum(s[:-1], s[1:])
    for i in range(h.size):
        a = 6.0 * (w[i] - w[i + 1]) / h[i] + 3.0 * (s[i] + s[i + 1])
        b = -6.0 * (w[i] - w[i + 1]) / h[i] - 4.0 * s[i] - 2.0 * s[i + 1]
        if a > 0.0:
            t = -b / (2.0 * a)
            if 0.0 < t < 1.0:
                smin[i] = min(smin[i], a * t * t + b * t + s[i])
    M = np.concatenate([[s[0]], np.minimum.accumulate(smin)])
    if not np.all(M > 0.0):
        raise ValueError("series law: a table's approach must grow at every force (its "
                         "slope reaches 0: the link would be rigid there)")
    return np.concatenate([[float(F.size)], F, w, s, C, M])


def series(power: Sequence[tuple[float, float]] = (),
           curves: Sequence[tuple[np.ndarray, np.ndarray]] = (),
           name: str = "series law") -> Law:
    """A link of parts in series at a common force (see the module docstring).

    Parameters
    ----------
    power : sequence of (k, n)
        Power-law parts, each taking the approach ``(F/k)^(1/n)`` [m] (k [N/m^n] > 0,
        n in (0, 10]).
    curves : sequence of (force, approach)
        Calibrated parts, each a monotone curve (arrays [N], [m] from (0, 0)); they are
        summed at common forces (:func:`compliance_table`) into the law's one table.
    name : str
        Origin of the law, for datasets and messages.

    Returns
    -------
    Law
        Of kind ``series``.
    """
    if not power and not curves:
        raise ValueError("a series law needs at least one part")
    if len(power) + len(curves) > MAX_PARTS:
        raise ValueError(f"a series law takes at most {MAX_PARTS} parts")
    row: list[float] = [float(len(power))]
    for k, n in power:
        k, n = float(k), float(n)
        if not (math.isfinite(k) and k > 0 and math.isfinite(n) and 0 < n <= 10):
            raise ValueError(f"series law: a power part needs k > 0 and n in (0, 10], "
                             f"got k = {k:g}, n = {n:g}")
        row += [k, n]
    if curves:
        F, w = compliance_table(curves)
        if F.size > MAX_TABLE:
            raise ValueError(f"series law: at most {MAX_TABLE} table points")
        row += _table_columns(F, w).tolist()
    else:
        row.append(0.0)
    return Law("series", tuple(row), name=name)


def parse(spec: dict, key: str) -> Law:
    """A scene's ``{law: series, parts: [...]}`` entry: 1 to :data:`MAX_PARTS` parts,
    each ``{k, n}`` (a power compliance) or ``{approach: [...], force: [...]}`` (a
    calibrated curve: 2 to :data:`MAX_TABLE` points from (0, 0), both increasing)."""
    d = mapping(spec, key, {"law", "parts"})
    parts = required(d, "parts", key, "a list of parts ({k, n} or {approach, force})")
    if not isinstance(parts, list) or not 1 <= len(parts) <= MAX_PARTS:
        raise SceneError(f"{key}.parts", f"must be a list of 1 to {MAX_PARTS} parts")
    power, curves = [], []
    for i, part in enumerate(parts):
        pk = f"{key}.parts[{i}]"
        if isinstance(part, dict) and "approach" in part:
            p = mapping(part, pk, {"approach", "force"})
            cols = []
            for name, unit in (("force", "N"), ("approach", "m")):
                x = required(p, name, pk, f"a list of {unit} values")
                if not isinstance(x, list) or not 2 <= len(x) <= MAX_TABLE:
                    raise SceneError(f"{pk}.{name}", f"must be a list of 2 to {MAX_TABLE} "
                                                     f"numbers ({unit})")
                cols.append(np.array([number(v, f"{pk}.{name}[{j}]",
                                             f"a finite number ({unit})")
                                      for j, v in enumerate(x)]))
            curves.append((cols[0], cols[1]))
        else:
            p = mapping(part, pk, {"k", "n"})
            k = positive(required(p, "k", pk, "N/m^n, > 0"), f"{pk}.k", "N/m^n")
            n = in_range(required(p, "n", pk, "exponent in (0, 10]"), f"{pk}.n", 0.0, 10.0,
                         "-", lo_open=True)
            power.append((k, n))
    try:
        return series(power, curves, "series law (scene)")
    except ValueError as exc:
        raise SceneError(key, str(exc)) from None


def _width(P_row: np.ndarray) -> int:
    b = 1 + 2 * int(P_row[0])
    return b + 1 + 5 * int(P_row[b])


KIND = LawKind(
    name="series", params=(("parts", "N m^-n, 1; N, m, m/N, J, m/N"),),
    force=_series_force, energy=_series_energy, stiffness=_series_stiffness,
    approach_for_energy=_series_d_energy, approach_for_force=_series_d_force,
    softening=_series_softening, valid_approach=_series_valid, parse=parse, width=_width,
    valid_strain=LINEAR_STRAIN, inline=False,
    validity="its table's calibrated range (valid_approach), and small-strain elasticity "
             "of its parts: holds to an approach of 10 % of the centre distance",
    description="parts in series at a common force: power-law compliances plus a "
                "calibrated table, energy exact (calibrated range recorded)")

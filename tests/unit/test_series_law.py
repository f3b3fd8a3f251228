"""The ``series`` link kind: bodies in series at a common force (issue 21).

Checks: its energy is the integral of its force (exactly, not to a tolerance of the
quadrature: the complementary energy is closed-form), the inverses invert, the
time-step stiffness bounds the slope, closed forms where they exist (one power part
is that power law; two Hertz parts are one Hertz law of the combined coefficient), a
chain with it conserves energy and agrees with the scipy reference path, and it equals
the tabulated two-tube series (``mechanics.calibrated.series_spec``) at every knot and
to 1e-3 between them.
"""

from __future__ import annotations

import numpy as np
import pytest
import xarray as xr
from scipy.integrate import quad

from granular.core.settings import Numerics, Record
from granular.core.system import System
from granular.laws.kinds.series import compliance_table, series
from granular.mechanics import calibrated
from granular.numerics.integrate import run
from granular.numerics.reference import run_reference
from granular.scene import build_scene

K_HZ = 2.0e9  # N/m^1.5, about a PTFE ball on an aluminium tube


def _ring() -> tuple[np.ndarray, np.ndarray]:
    """A tube-like half compression w(F): nearly linear, slightly stiffening."""
    F = np.concatenate([[0.0], np.geomspace(1e-2, 300.0, 20)])
    return F, F / 2e6 * (1.0 - 0.1 * np.sqrt(F / 300.0) + 0.05 * F / 300.0)


def _law():
    return series([(K_HZ, 1.5)], [_ring()], "hertz + ring")


def _knots(law, forces) -> list[float]:
    return [law.overlap_for_force(float(f)) for f in forces]


def test_energy_is_the_integral_of_the_force():
    law = _law()
    F, _ = _ring()
    knots = _knots(law, F[1:])
    for d in (1e-7, 3e-6, 2e-5, 1.2e-4, 6e-4):  # the last beyond the table
        pts = [0.0] + [k for k in knots if k < d] + [d]
        w = sum(quad(law.force, a, b, epsrel=1e-13, epsabs=0, limit=200)[0]
                for a, b in zip(pts[:-1], pts[1:], strict=True))
        assert law.energy(d) == pytest.approx(w, rel=1e-12)


def test_inverses_and_the_summed_approach():
    law = _law()
    Ft, wt = _ring()
    for f in (1e-3, 0.5, 17.0, 250.0, 900.0):  # 900 N beyond the table
        d = law.overlap_for_force(f)
        hz = (f / K_HZ) ** (2.0 / 3.0)
        if f <= Ft[-1]:
            from scipy.interpolate import PchipInterpolator
            ring = float(PchipInterpolator(Ft, wt)(f))
        else:  # linear extrapolation with the end slope
            from scipy.interpolate import PchipInterpolator
            p = PchipInterpolator(Ft, wt)
            ring = wt[-1] + float(p.derivative()(Ft[-1])) * (f - Ft[-1])
        assert d == pytest.approx(hz + ring, rel=1e-12)
        assert law.force(d) == pytest.approx(f, rel=1e-12)
    for e in (1e-12, 1e-6, 1e-3, 0.2):
        assert law.energy(law.overlap_for_energy(e)) == pytest.approx(e, rel=1e-9)
    # the calibrated range: the approach at the table's last force
    assert law.valid_approach == pytest.approx(law.overlap_for_force(Ft[-1]), rel=1e-14)


def test_stiffness_bounds_the_slope():
    law = _law()
    d = np.geomspace(1e-9, 8e-4, 600)
    eps = 1e-6
    slope = np.array([(law.force(x * (1 + eps)) - law.force(x * (1 - eps))) / (2 * eps * x)
                      for x in d])
    kt = np.array([law.tangent_stiffness(x) for x in d])
    assert np.all(kt >= np.maximum.accumulate(slope) * (1 - 1e-3))
    # and is not loose by more than the table's own slope variation
    assert np.all(kt <= 1.3 * np.maximum.accumulate(slope))


def test_closed_forms():
    one = series([(K_HZ, 1.5)])
    assert one.valid_approach == np.inf
    for d in (1e-8, 1e-6, 1e-4):
        assert one.force(d) == pytest.approx(K_HZ * d**1.5, rel=1e-14)
        assert one.energy(d) == pytest.approx(0.4 * K_HZ * d**2.5, rel=1e-13)
    # two Hertz bodies in series: one Hertz law, K = (K1^(-2/3) + K2^(-2/3))^(-3/2)
    two = series([(K_HZ, 1.5), (5 * K_HZ, 1.5)])
    K = (K_HZ ** (-2 / 3) + (5 * K_HZ) ** (-2 / 3)) ** -1.5
    for d in (1e-8, 1e-6, 1e-4):
        assert two.force(d) == pytest.approx(K * d**1.5, rel=1e-13)
        assert two.tangent_stiffness(d) == pytest.approx(1.5 * K * d**0.5, rel=1e-12)
    # a linear part and a softening part: the bound counts the softening one as rigid
    soft = series([(1e6, 1.0), (1e5, 0.8)])
    assert soft.tangent_stiffness(1e-5) == pytest.approx(1e6, rel=1e-14)
    assert not soft.spec.softening(soft._P, 0)
    only_soft = series([(1e5, 0.8)])
    assert only_soft.spec.softening(only_soft._P, 0)


def test_a_table_alone_is_its_inverse():
    Ft, wt = _ring()
    law = series((), [(Ft, wt)])
    for f, w in zip(Ft[1:], wt[1:], strict=True):
        assert law.force(w) == pytest.approx(f, rel=1e-13)


def test_bad_parts_are_refused():
    with pytest.raises(ValueError, match="at least one part"):
        series()
    with pytest.raises(ValueError, match="k > 0"):
        series([(-1.0, 1.5)])
    with pytest.raises(ValueError, match="start at"):
        series((), [(np.array([1.0, 2.0]), np.array([0.0, 1e-6]))])
    with pytest.raises(ValueError, match="increase"):
        series((), [(np.array([0.0, 1.0, 2.0]), np.array([0.0, 1e-6, 1e-6]))])


def test_scene_entry_builds_the_same_law():
    Ft, wt = _ring()
    spec = {"law": "series", "parts": [{"k": K_HZ, "n": 1.5},
                                       {"force": Ft.tolist(), "approach": wt.tolist()}]}
    sc = build_scene({"particles": [{"shape": "sphere", "material": "steel_ch2",
                                     "diameter": 0.02, "count": 2, "contact": spec}],
                      "striker": {"shape": "sphere", "material": "steel_ch2",
                                  "diameter": 0.02, "velocity": 0.2},
                      "end": {"type": "free"}, "duration": 1e-4})
    law = sc.system.law(1)
    assert law.kind == "series"
    assert law.params == _law().params
    from granular.base.errors import SceneError
    with pytest.raises(SceneError, match=r"parts\[0\]\.k"):
        build_scene({"particles": [{"shape": "sphere", "material": "steel_ch2",
                                    "diameter": 0.02, "count": 2,
                                    "contact": {"law": "series", "parts": [{"k": -1,
                                                                            "n": 1.5}]}}],
                     "end": {"type": "free"}, "duration": 1e-4})


def test_a_chain_with_it_conserves_energy_and_agrees_with_the_reference():
    """A ball on a column of five tubes with the series law at the impact and at every
    link: the energy balance closes within the default check (1e-6) and its error is
    the integrator's (second order: a quarter at half the step), and DOP853 agrees on
    the peak forces."""
    law = _law()
    n = 6
    m = np.r_[4.5e-3, np.full(n - 1, 1.4e-3), np.inf]
    s = System(mass=m, u0=np.zeros(n + 1), v0=np.r_[0.5, np.zeros(n)],
               left=np.arange(n), right=np.arange(1, n + 1), gap=np.zeros(n),
               spacing=np.full(n, 0.019), laws=[law] * n)
    res = run(s, 1.5e-3, Record(links=(0, 2, 4), bodies=(), fields=()))
    assert res.energy_error < 1e-6
    half = run(s, 1.5e-3, Record(links=(0, 2, 4), bodies=(), fields=()),
               Numerics(dt=res.dt / 2))
    assert half.energy_error / res.energy_error == pytest.approx(0.25, rel=0.1)
    assert res.beyond_range.size == 0
    ref = run_reference(s, 1.5e-3, links=[0, 2, 4], rtol=1e-11)
    np.testing.assert_allclose(res.peak_force, ref.peak_force, rtol=2e-6)


def _tube_geometry(k: float, curv: float) -> xr.Dataset:
    """A calibration-shaped geometry: force F against half compression w."""
    w = np.geomspace(1e-8, 8e-5, 18)
    F = k * w * (1.0 + curv * w / 8e-5)
    return xr.Dataset({"force": ("point", F), "w": ("point", w)},
                      coords={"geometry": "test"})


def test_it_equals_the_tabulated_two_tube_series():
    a, b = _tube_geometry(3e6, 0.3), _tube_geometry(1.2e6, -0.2)
    tab = calibrated.series_spec([(a, 1.0), (b, 0.5)])
    spec = calibrated.series_law_spec(curves=[(a, 1.0), (b, 0.5)])
    sc = build_scene({"particles": [{"shape": "sphere", "material": "steel_ch2",
                                     "diameter": 0.02, "count": 1}],
                      "striker": {"shape": "sphere", "material": "steel_ch2",
                                  "diameter": 0.02, "velocity": 0.2, "contact": spec},
                      "end": {"type": "free"}, "duration": 1e-4})
    law = sc.system.law(0)
    from granular.laws.contact import tabulated
    t = tabulated(tab["approach"], tab["force"])
    d, F = np.array(tab["approach"]), np.array(tab["force"])
    # the same knots: the same force at every approach of the table
    np.testing.assert_allclose([law.force(x) for x in d[1:]], F[1:], rtol=1e-12)
    # between knots two monotone cubics (of F(d) and of d(F)) through the same points
    mid = 0.5 * (d[1:] + d[:-1])
    np.testing.assert_allclose([law.force(x) for x in mid], [t.force(x) for x in mid],
                               rtol=1e-3)
    assert law.valid_approach == pytest.approx(t.valid_approach, rel=1e-12)


def test_compliance_table_sums_at_common_forces():
    F1, w1 = np.array([0.0, 1.0, 2.0]), np.array([0.0, 1e-6, 2e-6])
    F2, w2 = np.array([0.0, 0.5, 1.5, 3.0]), np.array([0.0, 1e-6, 3e-6, 6e-6])
    F, w = compliance_table([(F1, w1), (F2, w2)])
    np.testing.assert_array_equal(F, [0.0, 0.5, 1.0, 1.5, 2.0])
    np.testing.assert_allclose(w, F * 1e-6 + F * 2e-6, rtol=1e-12)

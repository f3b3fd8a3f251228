"""The vectorizable power of the power-law and Palmgren kinds' plain-chain loops
(granular.laws.fastpow) against libm's pow, and the two kinds' forces through it."""

from __future__ import annotations

import math

import numba as nb
import numpy as np
import pytest

from granular.laws.fastpow import exp2, log2_pos, power


@nb.njit
def _each(x, n, out):
    for j in range(x.size):
        out[j] = power(x[j], n)


def _rel_err(x: np.ndarray, n: float) -> float:
    out = np.empty_like(x)
    _each(x, n, out)
    ref = np.array([math.pow(a, n) for a in x])
    return float(np.max(np.abs(out / ref - 1.0)))


@pytest.mark.parametrize("n", [1.0 / 9.0, 10.0 / 9.0, 0.9, 1.001, 1.25, 1.5, 1.6, 2.5, 3.0])
def test_power_matches_libm_to_1e14_over_every_physical_approach(n):
    rng = np.random.default_rng(7)
    # approaches of 1e-30 m to 1e3 m, log-uniform, plus the reduction's edges
    x = np.exp(rng.uniform(math.log(1e-30), math.log(1e3), 200_000))
    x = np.concatenate([x, [1.0, 0.5, 2.0, math.sqrt(0.5), math.sqrt(2.0),
                            np.nextafter(math.sqrt(2.0), 0.0), 1e-6, 3e-9]])
    # measured against libm's pow (itself within 1 ulp): 4.4e-16 (n = 1/9), 6.7e-16
    # (10/9 to 1.5), 8.9e-16 (1.6, 2.5), 1.3e-15 (3); exp(n log x), as the kinds had it
    # before: 6.7e-16 (1/9) to 1.5e-14 (2.5, 3)
    assert _rel_err(x, n) < 1e-14


def test_power_is_zero_for_closed_gaps_and_out_of_range_results():
    x = np.array([0.0, -0.0, -1e-9, -np.inf, 1e-310, 2.0**-1000, 1e300])
    out = np.empty_like(x)
    _each(x, 1.6, out)
    # d <= 0 and subnormal d give 0; 2**-1600 underflows to 0; (1e300)**1.6 is inf
    assert out[:6].tolist() == [0.0] * 6
    assert out[6] == math.inf


def test_log2_and_exp2_alone():
    x = np.geomspace(1e-300, 1e300, 10_001)
    lg = np.array([log2_pos(a) for a in x])
    # measured 2.0e-16 (relative to max(|log2 x|, 1))
    assert np.max(np.abs(lg - np.log2(x)) / np.maximum(np.abs(np.log2(x)), 1.0)) < 1e-15
    y = np.linspace(-1020.0, 1022.0, 10_001)
    ex = np.array([exp2(a) for a in y])
    # measured 4.4e-16 relative
    assert np.max(np.abs(ex / np.exp2(y) - 1.0)) < 1e-15


def test_power_and_palmgren_forces_through_the_kinds():
    from granular.laws.kinds import palmgren, power

    P = np.array([[2.0e9, 1.6], [3.0e9, 0.9]])
    S = np.zeros((2, 0))
    # the plain-chain loop's SIMD forms against the libm forms everything else uses
    for d in (1e-9, 3.7e-6, 2e-4):
        for f in (power._power_force, power._power_force_simd):
            assert f(P, S, 0, d) == pytest.approx(2.0e9 * d**1.6, rel=1e-14)
            assert f(P, S, 1, d) == pytest.approx(3.0e9 * d**0.9, rel=1e-14)
        for f in (palmgren._palmgren_force, palmgren._palmgren_force_simd):
            assert f(P, S, 0, d) == pytest.approx(2.0e9 * d ** (10.0 / 9.0), rel=1e-14)
    for f in (power._power_force_simd, palmgren._palmgren_force_simd):
        assert f(P, S, 0, -1e-9) == 0.0 and f(P, S, 0, 0.0) == 0.0
    assert power.KIND.force_simd is power._power_force_simd
    assert palmgren.KIND.force_simd is palmgren._palmgren_force_simd

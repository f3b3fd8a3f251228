"""Nesterenko closed forms (Zhang Eqs. 5, 9-12) and the shock relations."""

import math

import numpy as np
import pytest

from granular.base.materials import Material
from granular.laws.contact import hertz_sphere_sphere
from granular.physics import theory

STEEL = Material("steel", 200e9, 7927.5, 0.28)


def test_hertz_width_is_5pi_over_sqrt10():
    a = 0.02
    assert theory.solitary_width(a, 1.5) == pytest.approx(5 * math.pi * a / math.sqrt(10))
    assert theory.solitary_width(a, 1.5) / a == pytest.approx(4.967, abs=5e-4)


def test_eq5_equals_general_c_for_hertz_spheres():
    R = 0.01
    K = hertz_sphere_sphere(STEEL, R, STEEL, R).K
    m = STEEL.rho * 4 / 3 * math.pi * R**3
    assert theory.chain_c(K, 2 * R, m, 1.5) == pytest.approx(
        theory.hertz_c(STEEL.E, STEEL.rho, STEEL.nu), rel=1e-13)


def test_general_speed_reduces_to_eq10():
    c, vm = 1234.0, 0.17
    eq10 = (16 / 25) ** 0.2 * c**0.8 * vm**0.2
    assert theory.solitary_speed(vm, c, 1.5) == pytest.approx(eq10, rel=1e-14)


def test_speed_from_strain_is_consistent_with_speed_from_velocity():
    # v = V xi on the travelling wave: both forms must give the same V
    c, n = 900.0, 2.0
    xi = 1e-4
    V = theory.solitary_speed_from_strain(xi, c, n)
    assert theory.solitary_speed(V * xi, c, n) == pytest.approx(V, rel=1e-13)


def test_profile_shape_and_widths():
    a = 0.02
    L = theory.solitary_width(a)
    assert theory.solitary_profile(np.array([0.0]), a)[0] == 1.0
    assert theory.solitary_profile(np.array([0.6 * L]), a)[0] == 0.0
    w = theory.crossing_width_over_support(1.5, 0.5) * L
    assert theory.solitary_profile(np.array([w / 2]), a)[0] == pytest.approx(0.5, rel=1e-12)
    assert theory.crossing_width_over_support(1.5, 0.5) == pytest.approx(0.3641, abs=1e-4)


def test_no_solitary_wave_for_n_le_1():
    with pytest.raises(ValueError):
        theory.solitary_width(0.02, 1.0)
    with pytest.raises(ValueError):
        theory.solitary_speed(0.1, 100.0, 0.9)


def test_shock_rankine_hugoniot_balances():
    K, m, a, vp = 1.0e10, 0.03, 0.02, 0.05
    d = theory.shock_overlap(vp, K, m)
    D = theory.shock_speed(vp, K, m, a)
    assert vp == pytest.approx(D * d / a, rel=1e-13)          # mass
    assert K * d**1.5 == pytest.approx(m / a * D * vp, rel=1e-13)  # momentum


def test_critical_damping_separates_oscillatory_and_monotonic_tails():
    eta_c = theory.shock_critical_damping(1.5)
    assert eta_c == pytest.approx(0.3224, abs=5e-4)
    n = 1.5
    mc, mr = theory._shock_roots(0.95 * eta_c / math.sqrt(n), n)
    assert mc.imag > 0 and mc.real < mr      # below: the oscillation decays slowest
    mc, mr = theory._shock_roots(1.05 * eta_c / math.sqrt(n), n)
    assert mr < mc.real                      # above: the real mode decays slowest

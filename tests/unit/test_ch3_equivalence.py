"""Chapter 3 theory: beta of Eq. 28, the v_i -> v_m -> V_s route, equivalence functions."""

from __future__ import annotations

import math

import numpy as np
import pytest

from granular.base.errors import SceneError
from granular.base.materials import Material, load_materials
from granular.laws import contact as C
from granular.physics import equivalence as eq
from granular.physics import theory


@pytest.fixture(scope="module")
def mats() -> dict[str, Material]:
    return load_materials()


def test_beta_is_K_over_m(mats):
    """beta of Eq. 28 equals the Hertz coefficient of Eq. 4 over the sphere mass."""
    for name in ("steel_t2", "brass_t2", "nylon_t2", "glass_ch3"):
        m = mats[name]
        R = 0.0075
        K = C.hertz_sphere_sphere(m, R, m, R).K
        mass = m.rho * 4.0 / 3.0 * math.pi * R**3
        assert eq.beta(m.E, m.rho, m.nu, R) == pytest.approx(K / mass, rel=1e-13)
        # the rigid-wall contact scales with beta too: K_w / m = 2 sqrt(2) beta
        Kw = C.hertz_sphere_flat(m, R, None).K
        assert Kw / mass == pytest.approx(2.0 * math.sqrt(2.0) * eq.beta_of(m, 2 * R), rel=1e-13)


def test_beta_in_terms_of_c(mats):
    """beta = c^2 R^(-5/2) / (4 sqrt 2) with c of Eq. 5: Eq. 31 has a unit coefficient."""
    m = mats["aluminum_t2"]
    R = 0.01
    c = eq.sound_speed(m)
    assert c == pytest.approx(theory.hertz_c(m.E, m.rho, m.nu), rel=1e-15)
    assert eq.beta_of(m, 2 * R) == pytest.approx(c**2 * R**-2.5 / (4 * math.sqrt(2)), rel=1e-13)


def test_vm_over_vi_eq42():
    """Eqs. 39-42: v_m / v_i = sqrt((5/9) / (1 + 2 cos^8(pi/4))) = 2 sqrt(10) / 9."""
    assert eq.VM_OVER_VI == pytest.approx(2.0 * math.sqrt(10.0) / 9.0, rel=1e-15)
    assert eq.striker_vm(0.3) == pytest.approx(0.3 * 0.70272836892630, rel=1e-12)
    assert np.allclose(eq.striker_vm(np.array([0.3, 0.5])), eq.VM_OVER_VI * np.array([0.3, 0.5]))


@pytest.mark.parametrize("name, v_i, paper", [("steel_t2", 0.3, 527.4),
                                              ("nylon_t2", 1.654, 311.85)])
def test_table3_theory_within_half_percent(mats, name, v_i, paper):
    """Hard requirement of the issue: the theory route reproduces Table 3 within 0.5 %.

    Measured: steel 527.85 m/s (+0.085 %), nylon 312.05 m/s (+0.065 %).
    """
    V = eq.speed_from_impact(mats[name], v_i)
    assert abs(V / paper - 1.0) < 0.005


def test_width_eq43():
    """Eq. 43: L_s = (5 pi / sqrt 10) 2R, about 10 R."""
    assert eq.width(0.02) == pytest.approx(5 * math.pi / math.sqrt(10) * 0.02, rel=1e-14)
    assert eq.width(0.02) / 0.01 == pytest.approx(9.93, abs=0.01)


def test_generalized_diameter_gives_equal_beta(mats):
    steel, brass = mats["steel_t2"], mats["brass_t2"]
    D = eq.generalized_diameter(brass, steel, 0.020)
    assert eq.beta_of(brass, D) == pytest.approx(eq.beta_of(steel, 0.020), rel=1e-13)
    # measured: 15.216 mm with the Table 2 constants (Zhang quotes 14.8 mm)
    assert D == pytest.approx(15.216e-3, rel=1e-4)
    # the rule is its own inverse
    assert eq.generalized_diameter(steel, brass, D) == pytest.approx(0.020, rel=1e-13)
    with pytest.raises(SceneError, match="reference_diameter"):
        eq.generalized_diameter(brass, steel, -1.0)


def test_restricted_equivalence(mats):
    a = Material("a", 200e9, 8000.0, 0.30)
    # same c: E/(rho (1 - nu^2)) equal, with other E, rho and nu
    nu_b = 0.40
    rho_b = 3000.0
    E_b = a.E / (a.rho * (1 - a.nu**2)) * rho_b * (1 - nu_b**2)
    b = Material("b", E_b, rho_b, nu_b)
    chk = eq.restricted_equivalence(a, 0.01, b, 0.01)
    assert chk.equivalent
    assert abs(chk.rel_dc) < 1e-14 and abs(chk.rel_dbeta) < 1e-13
    assert eq.speed_from_impact(a, 0.4) == pytest.approx(eq.speed_from_impact(b, 0.4), rel=1e-14)
    # a real pair of Fig. 22 with the handbook constants: c differs by -6.9 %
    real = eq.restricted_equivalence(mats["titanium_ch3"], 0.02, mats["nickel_ch3"], 0.02)
    assert not real.equivalent
    assert real.rel_dc == pytest.approx(-0.0694, abs=5e-4)
    assert real.rel_dV == pytest.approx((1 + real.rel_dc) ** 0.8 - 1, rel=1e-12)
    assert eq.restricted_equivalence(mats["titanium_ch3"], 0.02, mats["nickel_ch3"], 0.02,
                                     rtol=0.1).equivalent
    with pytest.raises(SceneError, match="rtol"):
        eq.restricted_equivalence(a, 0.01, b, 0.01, rtol=0.0)


def test_beta_rejects_bad_input():
    with pytest.raises(SceneError, match="nu"):
        eq.beta(1e9, 1000.0, 0.5, 0.01)
    with pytest.raises(SceneError, match="R"):
        eq.beta(1e9, 1000.0, 0.3, 0.0)


def test_equivalence_error_definition():
    t = np.linspace(0, 1, 51)  # includes t = 0.5, where |v_a| peaks at 1
    va = np.stack([np.sin(np.pi * t), 0.5 * np.sin(np.pi * t)], axis=1)
    vb = va.copy()
    vb[10, 1] += 0.02
    assert eq.equivalence_error(va, vb) == pytest.approx(0.02, rel=1e-12)
    with pytest.raises(ValueError, match="shape"):
        eq.equivalence_error(va, vb[:, :1])


def test_map_lines_of_equal_beta(mats):
    """A chain's map point lies on the line of its own beta (Fig. 18a)."""
    v_m, tau = float(eq.striker_vm(0.4)), 1.0
    for name, D in (("steel_t2", 0.02), ("pmma_ch3", 0.05516)):
        m = mats[name]
        Rb, Vb = eq.map_coordinates(eq.sound_speed(m), D / 2, v_m, tau)
        line = eq.beta_line(eq.beta_of(m, D), np.atleast_1d(Rb), v_m, tau)
        assert line[0] == pytest.approx(float(Vb), rel=1e-12)
    # slope -1/4 in log-log
    Rb = np.array([0.01, 0.1])
    y = eq.beta_line(1e10, Rb, v_m, tau)
    assert math.log(y[1] / y[0]) / math.log(10.0) == pytest.approx(-0.25, rel=1e-12)

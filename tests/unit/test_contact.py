"""Contact-law constructors against their closed forms (Zhang Eqs. 2, 4, 17)."""

import math

import pytest

from granular.base.materials import Material
from granular.laws import contact as C

STEEL = Material("steel", 200e9, 7927.5, 0.28)
NYLON = Material("nylon", 3e9, 1140.0, 0.4)


def test_identical_spheres_reduce_to_eq4():
    R = 0.01
    law = C.hertz_sphere_sphere(STEEL, R, STEEL, R)
    eq4 = STEEL.E * math.sqrt(2 * R) / (3 * (1 - STEEL.nu**2))
    assert law.K == pytest.approx(eq4, rel=1e-14)
    assert law.n == 1.5 and law.code == C.LinkKind.HERTZ


def test_dissimilar_spheres_eq2():
    r1, r2 = 0.01, 0.0075
    law = C.hertz_sphere_sphere(STEEL, r1, NYLON, r2)
    estar = 1 / ((1 - STEEL.nu**2) / STEEL.E + (1 - NYLON.nu**2) / NYLON.E)
    assert law.K == pytest.approx(4 / 3 * estar * math.sqrt(r1 * r2 / (r1 + r2)), rel=1e-14)


def test_rigid_flat_is_sphere_of_infinite_radius_and_modulus():
    R = 0.01
    flat = C.hertz_sphere_flat(STEEL, R, None)
    assert flat.K == pytest.approx(4 / 3 * STEEL.E / (1 - STEEL.nu**2) * math.sqrt(R), rel=1e-14)


def test_sphere_cylinder_between_sphere_sphere_and_sphere_flat():
    # a cylinder's side is flatter than a sphere of its radius and rounder than a flat
    R = 0.01
    sc = C.hertz_sphere_cylinder(STEEL, R, STEEL, R).K
    ss = C.hertz_sphere_sphere(STEEL, R, STEEL, R).K
    sf = C.hertz_sphere_flat(STEEL, R, STEEL).K
    assert ss < sc < sf
    # equivalent radius sqrt(R' R'') with R' = R/2, R'' = R
    assert sc == pytest.approx(ss * (math.sqrt(R / 2 * R) / (R / 2)) ** 0.5, rel=1e-14)


def test_palmgren_identical_is_eq17():
    length = 0.01905
    law = C.palmgren_cylinders(STEEL, STEEL, length)
    eq17 = STEEL.E * length ** (8 / 9) / (2.81 * (1 - STEEL.nu**2))
    assert law.K == pytest.approx(eq17, rel=1e-14)
    assert law.n == pytest.approx(10 / 9) and law.code == C.LinkKind.PALMGREN


def test_law_helpers_are_consistent():
    law = C.power_law(3.0e9, 1.7)
    d = 2.5e-6
    assert law.force(law.overlap_for_force(7.0)) == pytest.approx(7.0, rel=1e-12)
    assert law.energy(law.overlap_for_energy(1e-3)) == pytest.approx(1e-3, rel=1e-12)
    h = 1e-12
    assert law.tangent_stiffness(d) == pytest.approx(
        (law.force(d + h) - law.force(d - h)) / (2 * h), rel=1e-5)
    assert law.force(-1e-6) == 0.0  # compression only
    bond = C.bonded_spring(1e6)
    assert bond.force(-1e-6) == pytest.approx(-1.0)  # a bond carries tension


def test_kind_for_exponent():
    assert C.power_law(1.0, 1.5).code == C.LinkKind.HERTZ
    assert C.power_law(1.0, 10 / 9).code == C.LinkKind.PALMGREN
    assert C.power_law(1.0, 0.8).code == C.LinkKind.POWER

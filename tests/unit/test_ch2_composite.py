"""Composite cylinders (granular.physics.composite): Eqs. 18, 20, 24-27, the sandwich rule and the
layer-resolving reduced model, against closed forms."""

import math

import numpy as np
import pytest

from granular.base.errors import SceneError
from granular.base.materials import Material, load_materials
from granular.core.settings import Record
from granular.laws.contact import palmgren_cylinders
from granular.numerics.integrate import run
from granular.physics import composite as C

M = load_materials()
S, W = M["steel_ch2"], M["nylon_ch2"]
A = 0.01905


@pytest.mark.parametrize("zeta", [0.02, 0.3, 1.0, 5.0])
def test_mass_is_eq20(zeta):
    p = C.core_shell(W, S, zeta, A, A)
    R = A / 2 / (1 + zeta)
    t = zeta * R
    m = math.pi * A * (W.rho * R**2 + S.rho * ((R + t) ** 2 - R**2))
    assert p.mass == pytest.approx(m, rel=1e-12)


@pytest.mark.parametrize("zeta", [0.02, 0.1, 1.0, 5.0])
def test_core_shell_modulus_is_eq18_with_eq26_and_eq27(zeta):
    sw = C.core_shell(W, S, zeta, A, A)
    ws = C.core_shell(S, W, zeta, A, A)
    fc = (1 + zeta) ** -1.5
    assert sw.rule == "strong_shell"
    assert sw.E_e == pytest.approx(fc * W.E + (1 - fc) * S.E, rel=1e-12)
    fc = (1 + 3 * zeta) ** -0.5
    assert ws.rule == "weak_shell"
    assert ws.E_e == pytest.approx(fc * S.E + (1 - fc) * W.E, rel=1e-12)


def test_homogeneous_limits():
    for rule in ("strong_shell", "weak_shell"):
        p = C.core_shell(S, S, 0.7, A, A, rule=rule)
        assert p.E_e == pytest.approx(S.E, rel=1e-12)
    assert C.core_shell(W, S, 1e4, A, A).E_e == pytest.approx(S.E, rel=1e-3)
    assert C.core_shell(W, S, 1e-6, A, A).E_e == pytest.approx(W.E, rel=1e-3)


@pytest.mark.parametrize("zs", [0.05, 0.5, 5.0])
@pytest.mark.parametrize("shell,other", [("S", "W"), ("W", "S")])
def test_sandwich_rule_reduces_to_eq26_27_in_two_layer_limits(zs, shell, other):
    """Core = interlayer material: a core-shell with zeta = t1/(R + t2); interlayer =
    shell material: a core-shell with zeta = (t1 + t2)/R. Both exact (telescoping)."""
    by = {"S": S, "W": W}
    sh, ot = by[shell], by[other]
    rule = "strong_shell" if shell == "S" else "weak_shell"
    s1 = C.sandwich(ot, ot, sh, zs, A, A, rule=rule)
    R = A / (2 * (2 + zs))
    z1 = R / (R * (1 + zs))
    assert s1.E_e == pytest.approx(C.core_shell(ot, sh, z1, A, A, rule=rule).E_e, rel=1e-12)
    s2 = C.sandwich(ot, sh, sh, zs, A, A, rule=rule)
    z2 = (R + zs * R) / R
    assert s2.E_e == pytest.approx(C.core_shell(ot, sh, z2, A, A, rule=rule).E_e, rel=1e-12)
    assert s2.mass == pytest.approx(C.core_shell(ot, sh, z2, A, A, rule=rule).mass, rel=1e-12)


def test_weights_sum_to_one_and_are_positive():
    for p in (C.sandwich(S, W, S, 0.3, A, A), C.sandwich(W, S, W, 3.0, A, A),
              C.core_shell(W, S, 0.55, A, A, cover=M["pvc_ch2"], cover_thickness=2e-4)):
        assert p.weights.sum() == pytest.approx(1.0, abs=1e-14)
        assert np.all(p.weights > 0)


def test_cover_thicker_than_shell_is_refused():
    with pytest.raises(SceneError, match="cover_thickness"):
        C.core_shell(W, S, 0.01, A, A, cover=M["pvc_ch2"], cover_thickness=1e-3)


def test_eq24_prefactor_is_0p61():
    assert C.eq24_prefactor() == pytest.approx(0.61, abs=0.005)


@pytest.mark.parametrize("zeta", [0.02, 0.5, 5.0])
def test_eq25_equals_eq24_with_Ee_and_mt(zeta):
    for core, shell in ((W, S), (S, W)):
        p = C.core_shell(core, shell, zeta, A, A)
        law = p.contact(p)
        v24 = C.speed_theory(50.0, law.K, p.mass, A)
        v25 = C.speed_eq25(zeta, 50.0, core, shell, A, A, p.rule)
        assert float(v25) == pytest.approx(float(v24), rel=1e-12)


def test_speed_theory_is_eq22_with_eq23():
    p = C.solid(S, A, A)
    law = p.contact(p)
    F = 80.0
    xi = C.strain_from_force(F, law.K, A)
    c = math.sqrt(law.K / p.mass * A ** (19 / 9))
    assert float(C.speed_theory(F, law.K, p.mass, A)) == pytest.approx(
        math.sqrt(18 / 19) * c * xi ** (1 / 18), rel=1e-12)
    # amplitude enters with the power 1/20 only
    assert float(C.speed_theory(2 ** 20 * F, law.K, p.mass, A)) == pytest.approx(
        2 * float(C.speed_theory(F, law.K, p.mass, A)), rel=1e-12)


def test_effective_contact_is_palmgren_with_Ee_and_shell_nu():
    p = C.core_shell(W, S, 0.4, A, A)
    law = p.contact(p)
    ref = palmgren_cylinders(Material("x", p.E_e, 1.0, S.nu), Material("x", p.E_e, 1.0, S.nu), A)
    assert law.K == pytest.approx(ref.K, rel=1e-12)
    assert law.K == pytest.approx(p.E_e / (1 - S.nu**2) * A ** (8 / 9) / 2.81, rel=1e-12)


def test_deformation_fractions_core_shell_is_fc_power_0p9():
    for zeta in (0.02, 1.0, 5.0):
        p = C.core_shell(W, S, zeta, A, A)
        assert p.deformation_fractions()[0] == pytest.approx(
            float(C.f_core(zeta, "strong_shell")) ** 0.9, rel=1e-12)
        assert p.deformation_fractions()[-1] == 1.0


@pytest.mark.parametrize("p", [C.core_shell(W, S, 0.3, A, A), C.core_shell(S, W, 2.0, A, A),
                               C.sandwich(S, W, S, 0.5, A, A), C.sandwich(W, S, W, 0.1, A, A)])
def test_layered_chain_static_compliance_is_the_Ee_law_at_F_ref(p):
    """Series sum of one period (core centre to the next core centre) at F_ref."""
    F = 37.0
    lc = C.layered_chain(p, 3, S, A, 0.1, F)
    s = lc.system
    law = p.contact(p)
    d_e = (F / law.K) ** (1 / law.n)
    # one period: half of particle 1's internal links (right side), the contact, half of
    # particle 2's (left side); the core BOND counts half on each side
    period = 0.0
    for link in range(s.n_links):
        i, j = s.left[link], s.right[link]
        li, lj = s.body_label[i], s.body_label[j]
        d = s.law(link).overlap_for_force(F)
        if li.startswith("p1.R") and lj.startswith("p1.R"):
            period += d
        elif li.startswith("p2.L") and lj.startswith("p2.L"):
            period += d
        elif (li.startswith("p1.L1") and lj == "p1.R1") or (li == "p2.L1" and lj == "p2.R1"):
            period += 0.5 * d
        elif li.startswith("p1.R") and lj.startswith("p2.L"):
            period += d
    assert period == pytest.approx(d_e, rel=1e-12)
    assert np.nansum(s.mass[np.isfinite(s.mass)][1:]) == pytest.approx(3 * p.mass, rel=1e-12)


def test_layered_chain_conserves_energy_and_momentum():
    p = C.sandwich(W, S, W, 0.5, A, A)
    lc = C.layered_chain(p, 8, S, A, 0.1, 30.0, wall=False)
    res = run(lc.system, 2e-4, Record(fields=()))
    assert res.energy_error < 1e-6
    assert res.momentum_error < 1e-9

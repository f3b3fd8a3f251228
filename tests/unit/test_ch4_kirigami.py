"""Chapter 4.2: the lantern link kind and the kirigami chain (Zhang sec. 4.2, App. L).

What is checked, with the tolerance and why:

* the law against hand-derived limits: the small-rotation stiffness of the petals
  ``K / (2a sin theta0)^2`` (virtual work, ``F = K psi dpsi/dd`` with ``psi ~ d / (2a
  sin theta0)``), the plastic plateau ``Q_y / (2a sin theta)`` and the densification
  slope; the force is the derivative of the stored energy in every branch and state
  (central differences, 1e-6 relative);
* the arc section reduces to the flat strip's ``b t^3/12`` and ``b t^2/4``;
* the plastic work booked at state commits around a quasi-static cycle is ``Q_y``
  times the plastic rotation (2e-3: the return mapping's per-step excess) and, with
  the energy stored at the end, equals the trapezoid work of the force (1e-4);
* an impact at 1.6 J (full densification of the first cells) closes its energy
  balance, input = kinetic + elastic + plastic, within 1e-6 at the end, and halving the
  step moves its transmission by under 1e-3 and eps_m by under 1e-4;
* a repeated impact starts from zero force at the residual lengths;
* the striker masses of the text's two (energy, velocity) pairs agree to 2e-4;
* a bad config entry names the key and the allowed range.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
import yaml

from granular.base.errors import SceneError
from granular.base.materials import load_materials
from granular.laws.registry import kind_of
from granular.physics import kirigami as kg
from granular.studies import ch4_kirigami as st

SHEET = kg.Sheet()


def _law(sheet=SHEET, pp=0.0):
    law = kg.unit_law(sheet, pp)
    return kind_of(law.code), np.array([law.params]), np.array([[pp]])


def test_rest_geometry_from_eps_max():
    assert SHEET.L0 == pytest.approx(0.020 / 0.36, rel=1e-12)
    p = kg.unit_params(SHEET)
    # the unit is fully folded (theta = 90 deg) exactly at the text's 0.64
    assert p["d_full"] / SHEET.L0 == pytest.approx(0.64, rel=1e-12)


def test_flat_section_is_the_strip():
    b, t = 0.01, 0.47e-3
    I_, Zp = kg.arc_section(b, math.inf, t)
    assert I_ == b * t**3 / 12 and Zp == b * t**2 / 4
    # a nearly flat arc tends to the strip (quadrature of the arc, 1e-3)
    I2, Z2 = kg.arc_section(b, 1e3, t)
    assert I2 == pytest.approx(b * t**3 / 12, rel=2e-3)
    assert Z2 == pytest.approx(b * t**2 / 4, rel=2e-3)


def test_small_rotation_stiffness_virtual_work():
    kind, P, S = _law()
    p = kg.unit_params(SHEET)
    k_hand = p["K"] / (2 * p["a"] * math.sin(p["theta0"])) ** 2
    d = 1e-9
    assert kind.force(P, S, 0, d) / d == pytest.approx(k_hand, rel=1e-6)
    assert p["k0"] == pytest.approx(k_hand, rel=1e-12)
    # the hand value from the sheet: K = P 8 E I / a
    assert p["K"] == pytest.approx(8 * 8 * SHEET.E * p["I"] / 0.020, rel=1e-12)


def test_plastic_plateau_and_densification():
    kind, P, S = _law()
    p = kg.unit_params(SHEET)
    a, c0 = p["a"], p["cos_theta0"]
    for eps in (0.3, 0.5):
        d = eps * SHEET.L0
        th = math.acos(c0 - d / (2 * a))
        # monotone loading from rest: the hinges are at Q_y (perfectly plastic)
        kind.update(P, S, 0, d)
        assert kind.force(P, S, 0, d) == pytest.approx(p["Q_y"] / (2 * a * math.sin(th)),
                                                       rel=1e-12)
    d1 = p["d_full"] * 1.01
    kind.update(P, S, 0, d1)
    F1 = kind.force(P, S, 0, d1)
    assert F1 == pytest.approx(p["Q_y"] / (2 * a) + p["k_d"] * (d1 - p["d_full"]),
                               rel=1e-12)


@pytest.mark.parametrize("pp", [0.0, 0.3, -0.1])
def test_force_is_energy_derivative(pp):
    kind, P, S = _law(replace(SHEET, hardening=0.2), pp)
    p = kg.unit_params(SHEET)
    d_ext = 2 * p["a"] * (p["cos_theta0"] - math.cos(p["theta_min"]))
    for d in (d_ext * 1.5, d_ext * 0.5, 1e-3, 0.01, 0.02, 0.03, p["d_full"] * 1.002):
        h = 1e-9
        dE = (kind.energy(P, S, 0, d + h) - kind.energy(P, S, 0, d - h)) / (2 * h)
        F = kind.force(P, S, 0, d)
        assert dE == pytest.approx(F, rel=1e-6, abs=1e-6 * abs(F) + 1e-9)


def test_plastic_work_of_a_cycle():
    kind, P, S = _law()
    p = kg.unit_params(SHEET)
    legs = [(0, 0.4), (0.4, -0.05), (-0.05, 0.66), (0.66, 0.0)]
    d = np.concatenate([np.linspace(a, b, 20001)[:-1] for a, b in legs] + [[0.0]])
    d = d * SHEET.L0
    booked = 0.0
    work = 0.0
    dpp = 0.0
    for i in range(1, d.size):
        # trapezoid work of the force over the step, at the state committed before it
        work += 0.5 * (kind.force(P, S, 0, d[i - 1]) + kind.force(P, S, 0, d[i])) * (
            d[i] - d[i - 1])
        e0 = kind.energy(P, S, 0, d[i])
        old = S[0, 0]
        kind.update(P, S, 0, d[i])
        dpp += abs(S[0, 0] - old)
        booked += e0 - kind.energy(P, S, 0, d[i])
    stored_end = kind.energy(P, S, 0, d[-1])
    # perfectly plastic hinges dissipate Q_y per radian of plastic rotation (the
    # return mapping adds K dpp^2 / 2 per step, which vanishes as the steps shrink)
    assert booked == pytest.approx(p["Q_y"] * dpp, rel=2e-3)
    # the force's work around the path = stored at the end + plastic work booked
    assert work == pytest.approx(stored_end + booked, rel=1e-4)


@pytest.fixture(scope="module")
def model():
    cfg = yaml.safe_load(open("config/ch4_kirigami.yaml"))["ch4_kirigami"]
    cfg["model"]["measurement"].update(duration=0.006, window=0.006, alternatives={
        "window": [0.003], "filter_hz": [1.0e4]})
    return st.model_from_cfg(cfg, load_materials("config/materials.yaml"))


def test_striker_pairs_agree(model):
    m1 = kg.striker_mass(1.6, 21.17)
    m2 = kg.striker_mass(0.64, 13.39)
    assert m2 == pytest.approx(m1, rel=2e-4)
    assert model.chain.striker_mass == m1


@pytest.fixture(scope="module")
def hard(model):
    v = model.velocity(1.6)
    base = st.impact(model, model.sheet, model.chain, v)
    half = st.impact(model, model.sheet, model.chain, v, dt=0.5 * base["dt"])
    return base, half


def test_energy_balance_at_densification(hard):
    base, half = hard
    # the first cell goes beyond the full fold into densification within 6 ms
    assert base["eps_m"][0] > 0.64
    for r in (base, half):
        assert r["balance_error"] < 1e-6
        assert r["dissipated"] > 0.3 * r["energy_in"]


def test_dt_convergence(hard):
    base, half = hard
    assert abs(half["transmission"] / base["transmission"] - 1) < 1e-3
    assert np.max(np.abs(half["eps_m"] - base["eps_m"])) < 1e-4


def test_repeat_starts_unloaded(model):
    pr = np.linspace(0.0, 0.6, model.chain.cells)
    s = kg.build_chain(model.sheet, model.chain, 1.0, pr)
    d = s.u0[s.left] - s.u0[s.right]
    for link in range(1, s.n_links):
        law = s.law(link)
        kind = kind_of(law.code)
        P = np.array([law.params])
        S = np.array([law.state])
        assert abs(kind.force(P, S, 0, d[link])) < 1e-9
    assert np.allclose(d[1:] / model.sheet.L0 > 0, pr > 0)


@pytest.mark.parametrize("path,value,key,allowed", [
    (("model", "sheet", "petals"), 2, "model.sheet.petals", "[3, 64]"),
    (("model", "measurement", "window"), 1.0, "model.measurement.window",
     "(0, 0.04]"),
    (("model", "chain", "panel", "material"), "steel", "chain.panel.material",
     "config/materials.yaml"),
    (("energy", "energies"), [0.5, -1.0], "energy.energies[1]", "(0, 1000]"),
    (("model", "measurement", "alternatives", "filter_hz"), [1e4, 5e6],
     "measurement.alternatives.filter_hz[1]", "(0, 2.5e+06]"),
])
def test_bad_config_names_key_and_range(path, value, key, allowed):
    cfg = yaml.safe_load(open("config/ch4_kirigami.yaml"))["ch4_kirigami"]
    node = cfg
    for k in path[:-1]:
        node = node[k]
    node[path[-1]] = value
    with pytest.raises(SceneError) as exc:
        st.check_config(cfg, load_materials("config/materials.yaml"))
    assert key in str(exc.value) and allowed in str(exc.value)

"""Chapter 3 regression: the studies of config/ch3.yaml against tests/regression/golden/ch3.json.

The golden numbers were produced by this code (velocity Verlet, default Numerics); the
test guards them against unintended change. Regenerate deliberately with
``GRANULAR_UPDATE_GOLDEN=1 python -m pytest tests/regression/test_ch3_regression.py``.
Beside the goldens, the physics the chapter states is asserted with explicit tolerances.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from granular.physics import equivalence as eq
from granular.studies import ch3

from .goldens import check_golden

ROOT = Path(__file__).resolve().parents[2]
RTOL = 1e-7


@pytest.fixture(scope="module")
def results() -> dict:
    cfg = yaml.safe_load((ROOT / "config" / "ch3.yaml").read_text())["ch3"]
    return {name: getattr(ch3, name)(cfg[name]) for name in ("sensor", "groups", "decay")}


def _numbers(r: dict) -> dict:
    s, g, d = r["sensor"], r["groups"], r["decay"]
    out = {}
    for case in s.case.values:
        c = s.sel(case=case)
        out[f"sensor.{case}.V_dem"] = float(c.V_dem)
        out[f"sensor.{case}.dT_dem"] = float(c.dT_dem)
        out[f"sensor.{case}.v_m_dem_10"] = float(c.v_m_dem.sel(sensor=10))
        out[f"sensor.{case}.alpha_10"] = float(c.alpha.sel(sensor=10))
    for grp in g.group.values:
        out[f"groups.{grp}.error_full_paper"] = float(g.error_full.sel(group=grp,
                                                                      variant="paper"))
        out[f"groups.{grp}.error_first_paper"] = float(g.error_first.sel(group=grp,
                                                                        variant="paper"))
        out[f"groups.{grp}.D_rule"] = float(g.diameter.sel(group=grp, variant="beta_rule",
                                                           system="b"))
        out[f"groups.{grp}.V_dem_a"] = float(g.V_dem.sel(group=grp, variant="paper",
                                                         system="a"))
    for case in d.case.values:
        for k in d.contact.values:
            out[f"decay.{case}.{int(k)}.peak_ratio"] = float(d.peak_ratio.sel(case=case,
                                                                            contact=k))
    return out


def test_golden(results):
    check_golden("ch3", _numbers(results), rtol=RTOL, atol=1e-13)


def test_table3_dem_beside_theory(results):
    """DEM speeds of Table 3 (measured 518.9 and 306.8 m/s) lie 1.7 % below the theory
    route: v_m of the launched wave is 3 % below Eq. 42 and V ~ v_m^(1/5)."""
    s = results["sensor"]
    for case in ("steel_0.3", "nylon_1.654"):
        c = s.sel(case=case)
        assert -0.025 < float(c.V_dem / c.V_theory) - 1 < -0.010
        assert -0.04 < float(c.v_m_dem.sel(sensor=10) / c.v_m_theory) - 1 < -0.02


def test_alpha_is_material_independent(results):
    """App. D: the ideal Hertz chain is self-similar, so alpha is the same for every
    material and velocity (measured 1.4144 at particle 10, 1.4261 at particle 5)."""
    a = results["sensor"].alpha
    assert float(a.max("case").sel(sensor=10) - a.min("case").sel(sensor=10)) < 1e-6
    assert float(a.sel(sensor=10).mean()) == pytest.approx(1.4144, abs=1e-3)


def test_beta_rule_pairs_are_equivalent(results):
    """Every group with b at the beta-rule diameter moves like a to round-off, over the
    whole run including the return pass; Zhang's diameters do not (errors 0.27-0.91)."""
    g = results["groups"]
    assert float(g.error_full.sel(variant="beta_rule").max()) <= 1e-9
    assert float(g.error_full.sel(variant="paper").min()) > 0.1


def test_restricted_width_matches_theory_scaling(results):
    """Equal R gives equal DEM width (FWHM x V) in every restricted pair, although c
    differs by 3-8 %: the width depends on geometry only (Eq. 43)."""
    g = results["groups"].sel(variant="paper")
    r = g.where(g.kind == "restricted", drop=True)
    ratio = r.width_dem.sel(system="b") / r.width_dem.sel(system="a")
    assert float(np.abs(ratio - 1).max()) < 1e-5
    dV = r.V_dem.sel(system="b") / r.V_dem.sel(system="a") - 1
    theory = (1 + r.rel_dc) ** 0.8 - 1
    assert float(np.abs(dV - theory).max()) < 2e-3


def test_generalized_brass_diameter(results):
    g = results["groups"].sel(group="g1", variant="beta_rule")
    assert float(g.diameter.sel(system="b")) == pytest.approx(15.216e-3, rel=1e-4)
    assert float(g.rel_dbeta) == pytest.approx(0.0, abs=1e-13)
    assert eq.VM_OVER_VI == pytest.approx(0.7027, abs=1e-4)

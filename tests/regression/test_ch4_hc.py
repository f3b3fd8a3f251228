"""Chapter 4.1: hollow-cylinder chains on the FE calibration (granular.studies.ch4_hc).

A small calibration (R/t = 16 and 20, 6 points, large rotations) is made once; the
chains are the chapter's (the PTFE sphere impactor, Hertz in series with the struck
tube's ring compression), shortened where it does not change what is tested.
"""

from __future__ import annotations

import numpy as np
import pytest
import yaml

from granular.base.materials import load_materials
from granular.numerics.integrate import run
from granular.scene import build_scene
from granular.studies import ch4_hc as H
from granular.studies import contact_laws as CL
from tests.regression.gate import REPO

CFG = yaml.safe_load((REPO / "config" / "ch4_hc.yaml").read_text())["ch4_hc"]
CAL_CFG = yaml.safe_load((REPO / "config" / "contact_laws.yaml").read_text())["contact_laws"]


@pytest.fixture(scope="module")
def cal_path(tmp_path_factory):
    fam = {**CAL_CFG["families"]["tubes_al6061"], "mesh": CAL_CFG["mesh"],
           "r_over_t": [16, 20], "points": 6}
    ds = CL.tubes(fam)
    path = tmp_path_factory.mktemp("cal") / "tubes.nc"
    ds.to_netcdf(path)
    return str(path)


@pytest.fixture(scope="module")
def vel(cal_path):
    cfg = {"chain": CFG["chain"], **CFG["velocity"], "velocities": [0.1, 1.0, 10.0]}
    return H.velocity(cfg, inputs=[cal_path])


TUBE = {**CFG["chain"], "impactor": {"shape": "tube"}}


def _run_scene(sc_map: dict):
    sc = build_scene(sc_map)
    return run(sc.system, sc.duration, sc.record, sc.numerics)


def _mu16(cal, v, law=None, safety=None, form="tabulated", chain=None, mr=1.0):
    mat = load_materials()[CFG["chain"]["material"]]
    sc_map, _ = H.chain_scene(cal, chain or CFG["chain"], mat, 20.0, 20, v, mr, form,
                              20 * CFG["chain"]["duration_per_particle"], law)
    if safety is not None:
        sc_map["numerics"] = {"safety": safety}
    sc = build_scene(sc_map)
    res = run(sc.system, sc.duration, sc.record, sc.numerics)
    m = H.measure(res, 20, CFG["chain"]["a"], CFG["chain"]["hump_threshold"])
    return m["mu"][15], res


def test_every_run_balances_energy(vel):
    assert np.all(vel.energy_error.values <= 1e-6)
    assert vel.attrs["stability_margin"] >= 100


def test_a_linear_law_gives_velocity_independent_mitigation(cal_path):
    # F = k d is linear: every force scales with the striker velocity, mu cannot move
    # (the tube impactor, on the same linear law; a Hertz sphere would not be linear)
    import xarray as xr

    cal = xr.open_dataset(cal_path)
    law = {"k": 1.0e5, "n": 1.0}
    a, _ = _mu16(cal, 0.1, law, chain=TUBE)
    b, _ = _mu16(cal, 1.0, law, chain=TUBE)
    assert a == pytest.approx(b, rel=1e-9)  # measured: 2.7e-15


def test_the_sphere_impactor_is_hertz_in_series_with_the_ring(cal_path):
    """The impactor's law is the series kind: Hertz alone without the ring term (the
    same chain as a Hertz power law), and with it the link is softer (a longer pulse
    of the impactor's contact, a lower peak)."""
    import xarray as xr

    from granular.laws import contact as LC

    cal = xr.open_dataset(cal_path)
    tab = load_materials()
    imp = CFG["chain"]["impactor"]
    no_ring = {**CFG["chain"], "impactor": {**imp, "ring": False}}
    K = LC.hertz_sphere_cylinder(tab[imp["material"]], imp["diameter"] / 2,
                                 tab[CFG["chain"]["material"]], CFG["chain"]["a"] / 2).K
    sc_map, _ = H.chain_scene(cal, no_ring, tab[CFG["chain"]["material"]], 20.0, 20, 0.1,
                              1.0, "tabulated", 5e-3)
    assert sc_map["striker"]["contact"] == {"law": "series", "parts": [{"k": K, "n": 1.5}]}
    hz = {**sc_map, "striker": {**sc_map["striker"], "contact": {"k": K, "n": 1.5}}}
    a, b = _run_scene(sc_map), _run_scene(hz)
    np.testing.assert_allclose(a.peak_force, b.peak_force, rtol=1e-9)
    m_ring = H.measure(_mu16(cal, 0.1)[1], 20, CFG["chain"]["a"], 0.2)
    m_bare = H.measure(a, 20, CFG["chain"]["a"], 0.2)
    assert m_ring["duration"] > m_bare["duration"]  # measured 0.25 against 0.13 ms
    assert m_ring["Fm"][0] < m_bare["Fm"][0]
    assert _mu16(cal, 0.1)[1].energy_error < 1e-6


def test_speed_does_not_depend_on_the_impact_velocity(vel):
    Vs = vel.V_s.sel(form="tabulated").values
    assert (Vs.max() - Vs.min()) / Vs.mean() < 0.02  # measured: 1.2 % over 0.1-10 m/s


def test_power_fit_and_fe_curve_agree(vel):
    # both within the calibrated range (0.1 and 1 m/s): the fit is a fair summary
    gap = vel.mu_gap.sel(case=[0.1, 1.0], particle=16).values
    assert np.all(np.abs(gap) < 0.01)  # measured: -0.35 % and -0.16 %


def test_force_decreases_along_the_chain(vel):
    mu = vel.mu.sel(case=0.1, form="tabulated").values[:16]
    assert np.all(np.diff(mu) < 0)
    assert mu[-1] < 0.9


def test_ten_metres_per_second_leaves_the_calibrated_range_and_says_so(vel):
    assert int(vel.links_beyond_range.sel(case=10.0, form="tabulated")) > 0
    assert int(vel.links_beyond_range.sel(case=0.1, form="tabulated")) == 0
    assert float(vel.d_max.sel(case=10.0, form="tabulated")) > vel.attrs["calibrated_approach"]


def test_softening_law_at_ten_metres_per_second_converges_with_dt(cal_path):
    """n < 1 (the fitted 0.996): unbounded tangent stiffness at d -> 0. Quartering the
    step changes mu(16) by far less than the chapter reports and keeps the energy
    error within tolerance (Verlet: the change shrinks 16-fold)."""
    import xarray as xr

    cal = xr.open_dataset(cal_path)
    assert float(cal.n.sel(geometry="R/t=20")) < 1.0
    m1, r1 = _mu16(cal, 10.0, safety=400, form="power")
    m2, r2 = _mu16(cal, 10.0, safety=1600, form="power")
    assert r1.energy_error < 1e-6 and r2.energy_error < 1e-6
    assert abs(m1 - m2) < 1e-6 * abs(m2)  # measured: 7.1e-8 (energy 3.2e-7, 7.0e-8)


def test_trends_are_checked_by_code(cal_path, vel):
    mr = H.mass_ratio({"chain": CFG["chain"], **CFG["mass_ratio"], "mass_ratios": [0.5, 2]},
                      inputs=[cal_path])
    th = H.thickness({"chain": CFG["chain"], **CFG["thickness"], "r_over_t": [16, 20]},
                     inputs=[cal_path])
    ln = H.length({"chain": CFG["chain"], **CFG["length"], "count_long": 25,
                   "velocities": [0.1, 1.0], "mass_ratios": [1.0]}, inputs=[cal_path])
    from granular.figures.ch4_hc import trends

    t = trends(vel, mr, th, ln)
    assert set(t) == {"mitigation stronger at higher velocity",
                      "mitigation stronger at higher R/t", "optimum closer with velocity",
                      "optimum farther with M/m",
                      "impulse shorter than 0.2 ms for M/m < 1, longer for M/m > 1"}
    assert t["mitigation stronger at higher R/t"][0]  # mu(16) R/t 16 > R/t 20
    assert ln.attrs["fit_z"] < 0
    # Eq. 51's optimum exists only where mu* = (1 - mu)/N* has an interior maximum: the
    # sphere's softer, longer pulse can leave it falling from the first particle on
    # (then NaN), the tube impactor peaks inside the 25-particle chain
    ms = ln.mu_star.values
    interior = 0 < int(np.argmax(ms)) < ms.size - 1
    assert np.isfinite(ln.attrs["fit_peak"]) == interior
    if interior:
        assert 3 < ln.attrs["fit_peak"] < 12
    tube = H.length({"chain": TUBE, **CFG["length"], "count_long": 25,
                     "velocities": [0.1], "mass_ratios": []}, inputs=[cal_path])
    assert np.isfinite(tube.attrs["fit_peak"]) and 3 < tube.attrs["fit_peak"] < 12

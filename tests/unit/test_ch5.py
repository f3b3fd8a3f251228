"""Chapter 5 (granular.studies.ch5): the striker law, links of tubes in series, the
batched maps against single runs, dt convergence and energy per member, the pulse-cut
reruns, chunk merging, the parse-time checks, and the App. D instrument route.

Measured values stand beside each tolerance.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
import xarray as xr

from granular.base.errors import SceneError
from granular.base.materials import Material, load_materials
from granular.core.settings import Record
from granular.laws import contact as C
from granular.measures.instrument import instrument_vm, vm_from_contact_force
from granular.mechanics import cylinders as cyl
from granular.mechanics.calibrated import law_spec, series_spec
from granular.numerics.integrate import run
from granular.physics import theory
from granular.scene import build_scene
from granular.studies import ch5

BRASS = Material("brass_ch5", 103.0e9, 8500.0, 0.34)
TABLE = {"brass_ch5": BRASS}
CHAIN = {"material": "brass_ch5", "a": 0.01905, "length": 0.01905, "part": 10,
         "thickness": 3.175e-3,
         "striker": {"material": "brass_ch5", "diameter": 0.01905, "velocity": 0.1,
                     "law": "elliptical"},
         "record_interval": 5.0e-7, "hump_threshold": 0.2, "duration_per_part": 2.5e-4,
         "chunks": 1}


def _cfg(**axes) -> dict:
    return {"chain": CHAIN, "name": "test", "layers": 1, "chunk": 0, "chunks": 1, **axes}


@pytest.fixture(scope="module")
def tubes() -> xr.Dataset:
    """A small brass tube calibration (R/t 3 and 6, small strain, 10 loads)."""
    curves = [cyl.compress_over_forces(cyl.tube(BRASS, 0.01905, 0.01905, rt),
                                       (0.01, 3000.0), 10, grading=0.3)
              for rt in (3.0, 6.0)]
    return xr.Dataset(
        {"w": (("geometry", "point"), np.array([c.w for c in curves])),
         "force": (("geometry", "point"), np.array([c.force for c in curves])),
         "r_over_t": ("geometry", [3.0, 6.0])},
        coords={"geometry": ["R/t=3", "R/t=6"]}, attrs={"material": "brass_ch5"})


# ----------------------------------------------------------------------------- laws
def test_elliptical_hertz_circular_limit_and_brewe_hamrock():
    """Exact elliptical Hertz K: the circular law at equal radii (to 1e-9); within the
    accuracy of Brewe & Hamrock's curve fits elsewhere (their approach formula with
    k = 1.0339 (Rx/Ry)^0.636, E = 1.0003 + 0.5968 Ry/Rx, F = 1.5277 + 0.6023 ln(Rx/Ry);
    measured 1.9 %, 0.24 %, 0.63 % at ratios 2, 3, 10)."""
    es, R = 1.0e11, 0.009525
    k = C.elliptical_hertz_coefficient(es, R * (1 + 1e-9), R)
    assert k == pytest.approx(4.0 / 3.0 * es * math.sqrt(R), rel=1e-9)
    for ratio in (2.0, 3.0, 10.0):
        Rx, Ry = R * ratio, R
        kk = 1.0339 * ratio**0.636
        E = 1.0003 + 0.5968 / ratio
        F = 1.5277 + 0.6023 * math.log(ratio)
        Rr = 1.0 / (1.0 / Rx + 1.0 / Ry)
        d1 = F * ((9.0 / (2.0 * E * Rr)) * (1.0 / (math.pi * kk * 2.0 * es)) ** 2) ** (1 / 3)
        assert d1**-1.5 == pytest.approx(C.elliptical_hertz_coefficient(es, Rx, Ry),
                                         rel=0.025)
    # the chapter's sphere on a cylinder of equal radius: 1.0100 x the equivalent radius
    ell = C.hertz_sphere_cylinder(BRASS, R, BRASS, R, model="elliptical").K
    eqv = C.hertz_sphere_cylinder(BRASS, R, BRASS, R).K
    assert ell / eqv == pytest.approx(1.0100, abs=5e-5)


def test_series_spec_is_the_link_reading_for_equal_tubes_and_a_sum_otherwise(tubes):
    g3 = tubes.isel(geometry=0)
    same = series_spec([(g3, 1.0), (g3, 1.0)])
    ref = law_spec(tubes, 3.0, "link")
    # the cubic's value at its own nodes: exact up to round-off (measured <= 1 ulp)
    np.testing.assert_allclose(same["approach"], ref["approach"], rtol=1e-14, atol=0)
    assert np.array_equal(same["force"], ref["force"])
    g6 = tubes.isel(geometry=1)
    mixed = series_spec([(g3, 1.0), (g6, 0.5)])
    F = np.array(mixed["force"])
    d = np.array(mixed["approach"])
    # at a node of the R/t = 3 curve: its own w plus the halved-modulus R/t = 6 curve's
    # w at that force (which equals R/t = 6's w at twice the force)
    k = 4
    f = float(g3.force[k])
    j = int(np.flatnonzero(np.isclose(F, f))[0])
    w6 = np.interp(np.log(2 * f), np.log(g6.force.values), np.log(g6.w.values))
    assert d[j] == pytest.approx(float(g3.w[k]) + math.exp(w6), rel=2e-2)
    assert F[-1] <= 0.5 * float(g6.force[-1]) + 1e-9  # capped at the weaker part's range


# ----------------------------------------------------------------------------- chains
def test_batched_map_matches_single_runs_and_converges_in_dt():
    """Members of a batch against the same chains run alone, and alone at dt/4.
    Measured: batch vs single at most 6.2e-7 (the group's smaller step); dt/4 changes
    alpha_c by at most 6.2e-7; energy errors 3.7e-8 to 1.5e-7."""
    cfg = _cfg(mass=[1.0, 4.0], modulus=[1.0, 10.0])
    ds = ch5.sweep(cfg, TABLE)
    assert ds.sizes["member"] == 4
    assert float(ds.energy_error.max()) < 1e-6
    assert float(ds.stability_margin.min()) > 100
    for k in range(4):
        case = ch5.Case(1, float(ds.mass[k]), float(ds.modulus[k]))
        sc = build_scene(ch5.case_scene(case, cfg, TABLE, ch5.Tubes(),
                                        float(ds.duration[k])), TABLE)
        rec = Record(links=(1, 21), bodies=(), fields=("contact_force",), interval=5e-7)
        r = run(sc.system, sc.duration, rec, sc.numerics)
        a = ch5.measure_alpha(r, (1, 21), 0.2)["alpha_first"][0]
        assert a == pytest.approx(float(ds.alpha_first[k, 0]), rel=2e-6)
        r4 = run(sc.system, sc.duration, rec, replace(sc.numerics, dt=r.dt / 4))
        assert ch5.measure_alpha(r4, (1, 21), 0.2)["alpha_first"][0] == pytest.approx(
            a, rel=2e-6)
    # the uniform chain's own ratio (the pulse still steepens past contact 1): 1.209
    uni = int(np.flatnonzero((ds.mass.values == 1) & (ds.modulus.values == 1))[0])
    assert float(ds.alpha_first[uni, 0]) == pytest.approx(1.209, abs=2e-3)


def test_cut_pulses_rerun_with_twice_the_time():
    """A run too short for the receiving part's pulse is repeated, not returned; the
    ratio is that of a long enough run (measured 8.6e-9 apart: the a-priori step
    depends a little on the run's length)."""
    short = {**CHAIN, "duration_per_part": 6.0e-5}
    a = ch5.sweep({**_cfg(mass=[4.0]), "chain": short}, TABLE)
    b = ch5.sweep(_cfg(mass=[4.0]), TABLE)
    assert a.attrs["reruns"] >= 1
    assert float(a.alpha_first[0, 0]) == pytest.approx(float(b.alpha_first[0, 0]),
                                                       rel=1e-7)
    with pytest.raises(SceneError, match="did not close"):
        ch5._run_members([ch5.case_scene(ch5.Case(1, 4.0), _cfg(), TABLE, ch5.Tubes(),
                                         1.0e-5)], TABLE, (1, 21), 0.2, 5e-7, "t",
                         max_doublings=1)


def test_chunks_merge_to_the_whole_map(tmp_path):
    cfg = _cfg(mass=[1.0, 2.0, 4.0])
    whole = ch5.sweep(cfg, TABLE)
    paths = []
    for k in range(2):
        p = tmp_path / f"c{k}.nc"
        ch5.sweep({**cfg, "chunk": k, "chunks": 2}, TABLE).to_netcdf(p)
        paths.append(p)
    merged = ch5.merge({"name": "test"}, inputs=paths)
    assert merged.member.values.tolist() == [0, 1, 2]
    np.testing.assert_allclose(merged.alpha_first.values, whole.alpha_first.values,
                               rtol=2e-6)
    with pytest.raises(SceneError, match="not 0..2"):
        ch5.merge({"name": "test"}, inputs=paths[:1])


def test_hollow_chain_uses_the_calibration_and_conserves_energy(tubes):
    """Thickness mismatch at equal masses: alpha_c falls from the uniform hollow chain
    (R/t 3) to R/t 6 (measured 0.955 -> 0.533 on this small calibration); energy per
    member below 1e-6 (measured 9.9e-8)."""
    ds = ch5.sweep(_cfg(r_over_t=[3.0, 6.0]), TABLE, inputs=[tubes])
    a = ds.alpha_first.values[:, 0]
    assert a[1] < 0.8 * a[0]
    assert float(ds.energy_error.max()) < 1e-6
    assert int(ds.links_beyond_range.sum()) == 0
    with pytest.raises(SceneError, match="R/t = 8 of brass_ch5 is not in the tube"):
        ch5.sweep(_cfg(r_over_t=[8.0]), TABLE, inputs=[tubes])


def test_solid_outer_reading_puts_palmgren_halves_in_series_with_the_tubes(tubes):
    """The solid reading of the outer parts (t1,3 = R): the outer links are Palmgren's,
    the two interfaces the solid's Palmgren half in series with the tube's half
    compression; at the interface's force the approach is the sum of the two halves
    (to round-off), and the chain conserves energy."""
    case = ch5.Case(1, 1.0, 1.0, 3.0, "solid")
    sc = build_scene(ch5.case_scene(case, {"chain": CHAIN}, TABLE, ch5.Tubes([tubes]),
                                    2e-3), TABLE)
    s = sc.system
    assert s.law(1).kind == "palmgren"             # inside the launching part
    law = s.law(10)                                # launching -> tuning interface
    assert law.kind == "series" and s.law(20).kind == "series"
    assert s.law(15).kind == "tabulated"           # inside the tuning part
    k, n = ch5.palmgren_half(BRASS, CHAIN["length"])
    pair = C.palmgren_cylinders(BRASS, BRASS, CHAIN["length"])
    g = tubes.sel(geometry="R/t=3")
    F = float(g.force.values[4])
    half_solid = 0.5 * (F / pair.K) ** (9 / 10)
    assert (F / k) ** (1 / n) == pytest.approx(half_solid, rel=1e-12)
    assert law.overlap_for_force(F) == pytest.approx(half_solid + float(g.w.values[4]),
                                                     rel=1e-12)
    ds = ch5.sweep(_cfg(r_over_t=[3.0], outer="solid"), TABLE, inputs=[tubes])
    assert float(ds.energy_error.max()) < 1e-6
    assert float(ds.thickness.values[0]) == 3.0    # t1,3/t2 = R/t2 in this reading
    with pytest.raises(SceneError, match=r"outer"):
        ch5.map_cases({"layers": 1, "mass": [1.0], "outer": "solid"}, "maps.x")


def test_speed_bound_is_the_long_wave_speed_of_the_stiffest_state():
    """A linear chain: the bound a sqrt(k/m) is its long-wave (fastest) speed, and the
    DEM pulse travels below it."""
    k, m, a = 2.0e7, 0.01, 0.02
    sc = build_scene({"particles": [{"shape": "sphere", "material": "brass_ch5",
                                     "diameter": a, "count": 30, "mass": m,
                                     "contact": {"k": k, "n": 1.0}}],
                      "striker": {"shape": "sphere", "material": "brass_ch5",
                                  "diameter": a, "mass": m, "velocity": 0.1,
                                  "contact": {"k": k, "n": 1.0}},
                      "end": {"type": "free"}, "duration": 2e-3}, TABLE)
    res = run(sc.system, sc.duration, Record(links=None, bodies=(),
                                             fields=("contact_force",)), sc.numerics)
    bound, F_max = ch5.speed_bound(res, list(range(1, 10)), a)
    assert bound == pytest.approx(a * math.sqrt(k / m), rel=1e-9)
    assert F_max > 0


def test_check_config_names_the_key():
    fam = {"tubes_brass": {"kind": "tube", "material": "brass_ch5", "r_over_t": [3, 4]}}
    cfg = {"chain": CHAIN, "maps": {"t": {"layers": 1, "r_over_t": [3, 5]}}}
    with pytest.raises(SceneError, match=r"maps\.t\.r_over_t.*R/t = 5"):
        ch5.check_config(cfg, config={"contact_laws": {"families": fam}})
    cfg = {"chain": CHAIN, "maps": {"t": {"layers": 1, "mass": [1, 2], "chunks": 3}}}
    with pytest.raises(SceneError, match=r"maps\.t\.chunks.*\[1, 2\]"):
        ch5.check_config(cfg, config={"contact_laws": {"families": fam}})
    cfg = {"chain": CHAIN, "maps": {"t": {"layers": 1, "mass": [1]}},
           "examples": {"speed_probes": {"launching": [2, 12], "receiving": [22, 28]},
                        "cases": {}}}
    with pytest.raises(SceneError, match=r"examples\.speed_probes\.launching"):
        ch5.check_config(cfg, config={"contact_laws": {"families": fam}})


def test_striker_law_variants_are_distinct():
    """Palmgren's exponent 10/9 for the line-contact variant, 3/2 for the others."""
    laws = {v: ch5.striker_law(v, BRASS, 0.009525, BRASS, 0.009525, 0.01905)
            for v in ch5.STRIKER_LAWS}
    assert laws["palmgren"]["n"] == pytest.approx(10 / 9)
    assert laws["elliptical"]["n"] == laws["equivalent"]["n"] == 1.5
    assert laws["elliptical"]["k"] / laws["equivalent"]["k"] == pytest.approx(1.0100,
                                                                              abs=5e-5)
    with pytest.raises(SceneError, match="ch5.striker.law"):
        ch5.striker_law("flat", BRASS, 0.009525, BRASS, 0.009525, 0.01905)


# ----------------------------------------------------------------------------- App. D
def test_instrument_route_inverts_the_long_wave_relations():
    """v_m -> strain -> force -> v_m round trip to 1e-12 (Eqs. 6, 10 and F = K d^n)."""
    mat = load_materials()["steel_t2"]
    a = 0.02
    K = C.hertz_sphere_sphere(mat, a / 2, mat, a / 2).K
    c = theory.hertz_c(mat.E, mat.rho, mat.nu)
    for vm in (1e-3, 0.05, 0.3):
        V = theory.solitary_speed(vm, c)
        F = K * (a * vm / V) ** 1.5
        assert vm_from_contact_force(F, K, a, c) == pytest.approx(vm, rel=1e-12)
        assert instrument_vm(F / 1.35, 1.35, K, a, c) == pytest.approx(vm, rel=1e-12)
    with pytest.raises(ValueError, match="alpha"):
        instrument_vm(1.0, 0.0, K, a, c)


def test_instrument_route_on_the_dem_chain():
    """A Hertz chain far from the striker: the contact amplitude through the long-wave
    relations gives 0.904 times the DEM's own peak particle velocity (asserted within
    0.88-0.92): the discrete solitary wave is not the long-wave one, and the App. D
    route reads v_m about 10 % low from an exact contact force."""
    mat = load_materials()["steel_t2"]
    a = 0.02
    sc = build_scene({"name": "t", "particles": [{"shape": "sphere", "material": "steel_t2",
                                                  "diameter": a, "count": 40}],
                      "striker": {"shape": "sphere", "material": "steel_t2", "diameter": a,
                                  "velocity": 0.3}, "duration": 1.4e-3})
    r = run(sc.system, sc.duration, Record(links=(25,), bodies=(25,)), sc.numerics)
    K = C.hertz_sphere_sphere(mat, a / 2, mat, a / 2).K
    c = theory.hertz_c(mat.E, mat.rho, mat.nu)
    vm = vm_from_contact_force(float(r.peak_force[0]), K, a, c)
    assert 0.88 < vm / float(r.peak_velocity[0]) < 0.92

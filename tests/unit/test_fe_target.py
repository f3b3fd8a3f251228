"""The fe_dynamics target (issue 22, phase 2): FE against the point-mass routes on
Chapter 4.1's reduced tube chain (granular.studies.fe_dynamics).

The study runs on its CI configuration (.test/config/fe_dynamics.yaml: 2 tubes, 0.1 m/s,
one element through the wall) over a calibration of R/t = 20 made here the way the CI
calibration makes it (.test/config/contact_laws.yaml); about 25 s.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import yaml

from granular.base.errors import SceneError
from granular.base.materials import load_materials
from granular.studies import contact_laws as CL
from granular.studies import fe_dynamics as FD
from tests.regression.gate import REPO

CFG = yaml.safe_load((REPO / "config" / "fe_dynamics.yaml").read_text())["fe_dynamics"]
CI = yaml.safe_load((REPO / ".test" / "config" / "fe_dynamics.yaml").read_text())[
    "fe_dynamics"]
CI_CAL = yaml.safe_load((REPO / ".test" / "config" / "contact_laws.yaml").read_text())[
    "contact_laws"]


def _ci_cfg() -> dict:
    red = {**CFG["sets"]["reduced"], **CI["sets"]["reduced"]}
    return {"set": "reduced", "chain": CFG["chain"], **red}


@pytest.fixture(scope="module")
def cal_path(tmp_path_factory):
    fam = {**CI_CAL["families"]["tubes_al6061"], "mesh": CI_CAL["mesh"], "r_over_t": [20]}
    path = tmp_path_factory.mktemp("cal") / "tubes_al6061.nc"
    CL.tubes(fam).to_netcdf(path)
    return path


@pytest.fixture(scope="module")
def chain_ds(cal_path):
    return FD.chain(_ci_cfg(), inputs=[str(cal_path)])


def test_measures_of_known_pulses():
    """Gaussian contact pulses (width 60 us) far below the cut-off pass the low-pass
    unchanged (peaks to 0.1 %), the ratio is the peaks' ratio, and the arrival is the
    time the impulse beyond tube N reaches the fraction of the momentum: for a Gaussian
    pulse of total impulse P and a fraction 1/2 of P, its centre (to 0.05 us); NaN
    where the impulse never gets there."""
    t = np.arange(0.0, 1e-3, 0.5e-6)
    w = 60e-6

    def g(t0: float, a: float) -> np.ndarray:
        return a * np.exp(-0.5 * ((t - t0) / w) ** 2)

    # contacts impactor-1, 1-2, 2-wall
    F = np.column_stack([g(200e-6, 1.0), g(350e-6, 1.2), g(500e-6, 1.5)])
    pf = 0.5 * (F[:, :-1] + F[:, 1:])
    P = 1.5 * w * math.sqrt(2 * math.pi)  # the wall contact's whole impulse
    m = FD.measures(t, F, 2, 20e3, 0.5, P)
    assert m["f1_lp"] == pytest.approx(float(pf[:, 0].max()), rel=1e-3)
    assert m["fn_lp"] == pytest.approx(float(pf[:, 1].max()), rel=1e-3)
    assert m["ratio_lp"] == pytest.approx(float(pf[:, 1].max() / pf[:, 0].max()), rel=2e-3)
    assert m["f1_raw"] == pytest.approx(float(pf[:, 0].max()), rel=1e-12)
    assert m["t_arrival"] == pytest.approx(500e-6, abs=5e-8)
    # a quarter of P: where the Gaussian's distribution function is 1/4
    m4 = FD.measures(t, F, 2, 20e3, 0.25, P)
    assert m4["t_arrival"] == pytest.approx(500e-6 - 0.6744897501960817 * w, abs=5e-8)
    assert math.isnan(FD.measures(t, F, 2, 20e3, 0.5, 3 * P)["t_arrival"])


def test_sphere_striker_is_the_hertz_law():
    """The FE sphere striker's table is F = K d^1.5 of a sphere on the tube's side with
    the equivalent radius (granular.laws.contact), reaching three times the rigid-body
    stopping approach; its patch by default the Hertz contact radius there."""
    from granular.fe_dynamics.ch4 import sphere_striker

    mats = load_materials()
    ptfe, al = mats["ptfe_ch4"], mats["al6061_ch4"]
    rs, R = 0.01588 / 2, 0.01905 / 2
    st = sphere_striker(ptfe, 2 * rs, al, R, 1.43e-3, 10.0)
    es = 1.0 / ((1 - ptfe.nu**2) / ptfe.E + (1 - al.nu**2) / al.E)
    r1 = rs * R / (rs + R)
    K = 4.0 / 3.0 * es * math.sqrt(math.sqrt(r1 * rs))
    d, f = np.array(st.approach), np.array(st.force)
    np.testing.assert_allclose(f[1:], K * d[1:] ** 1.5, rtol=1e-12)
    d_stop = (1.25 * 1.43e-3 * 100.0 / K) ** 0.4
    assert d[-1] == pytest.approx(3 * d_stop, rel=1e-12)
    assert st.patch == pytest.approx(math.sqrt(math.sqrt(r1 * rs) * d_stop), rel=1e-12)
    # 1.2 mm at 10 m/s: above the config's least patch (one contact segment)
    assert st.patch == pytest.approx(1.2e-3, rel=0.05)


def test_ci_study_numbers_energy_and_model_errors(chain_ds):
    """The CI study (0.1 m/s, 2 tubes): every FE run passes its energy balance (recorded,
    below the refusal bound 1e-4) with a step below the smallest element's transit time;
    the FE low-passed peaks repeat their golden values (from this configuration, to
    1e-3: the FE is deterministic, the slack is for another CPU) and lie within 1 % of
    the next finer mesh (two elements through the wall, benchmarks/fe_dynamics_mesh.md:
    tube 0.9908 / 1.361 N, sphere 0.6404 / 1.254 N); and the point-mass routes miss the
    rings' dynamics in the band the benchmark measured: with a tube impactor F_1 is
    30-40 % low (phase 1, 4 tubes: -35 %) and F_N/F_1 15-25 % high."""
    ds = chain_ds
    fe = ds.sel(route="fe", velocity=0.1)
    assert float(ds.fe_energy_error.max()) < 1e-4
    assert ds.attrs["fe_energy_tolerance"] == 1e-4
    assert np.all(ds.fe_dt.values < ds.fe_transit_time_min.values)
    assert np.all(ds.fe_stability_safety.values == 0.8)
    gold = {"tube": (0.98788, 1.36561, 281.95e-6), "sphere": (0.64245, 1.24502, 281.21e-6)}
    finer = {"tube": (0.99079, 1.36114), "sphere": (0.64037, 1.25372)}
    for imp, (f1, fn, ta) in gold.items():
        x = fe.sel(impactor=imp)
        assert float(x.f1_lp) == pytest.approx(f1, rel=1e-3), imp
        assert float(x.fn_lp) == pytest.approx(fn, rel=1e-3), imp
        assert float(x.t_arrival) == pytest.approx(ta, rel=2e-3), imp
        assert float(x.f1_lp) == pytest.approx(finer[imp][0], rel=0.01), imp
        assert float(x.fn_lp) == pytest.approx(finer[imp][1], rel=0.01), imp
    err = ds.sel(velocity=0.1, impactor="tube")
    for route in ("tabulated", "power"):
        assert -0.40 < float(err.err_f1_lp.sel(dem_route=route)) < -0.30, route
        assert 0.15 < float(err.err_ratio_lp.sel(dem_route=route)) < 0.25, route
    # the error is the stored numbers' own
    q = ds.f1_lp.sel(velocity=0.1, impactor="sphere")
    assert float(ds.err_f1_lp.sel(velocity=0.1, impactor="sphere", dem_route="power")) \
        == pytest.approx(float(q.sel(route="power") / q.sel(route="fe") - 1), rel=1e-12)


def test_ci_dataset_is_cf_and_marks_its_timings(chain_ds):
    """Every variable and coordinate has CF units and long_name; CPU times are marked
    nondeterministic (left out of the regression gate), the FE's measures are not."""
    ds = chain_ds
    for name in list(ds.data_vars) + list(ds.coords):
        assert ds[name].attrs.get("units") and ds[name].attrs.get("long_name"), name
    assert ds.cpu_time.attrs["nondeterministic"] == "timing"
    assert "nondeterministic" not in ds.f1_lp.attrs
    assert np.all(ds.cpu_time.values > 0)
    # the FE costs at least 10 times the point masses on this scene (measured: 100-600)
    assert float(ds.cpu_time.sel(route="fe").min()) > 10 * float(
        ds.cpu_time.sel(route=["tabulated", "power"]).max())


def test_config_checks_name_the_key():
    cfg = {"set": "nope", "chain": CFG["chain"], "sets": CFG["sets"]}
    with pytest.raises(SceneError, match="set"):
        FD.check_config(cfg)
    bad = {**CFG, "sets": {"reduced": {**CFG["sets"]["reduced"], "probe": 3}}}
    with pytest.raises(SceneError) as e:
        FD.check_config(bad)
    assert e.value.key == "sets.reduced.probe"
    FD.check_config(CFG)  # the shipped config passes


def test_fe_step_fraction_is_checked():
    """The step-size check's fraction must lie in (0, 1]: a larger step than the stable
    one is refused before any mesh is built."""
    from granular.fe_dynamics.ch4 import hc_chain

    for bad in (0.0, 1.5, -1.0):
        with pytest.raises(SceneError, match="dt_factor"):
            hc_chain(n=1, dt_factor=bad)


def test_switch_study_on_the_ci_chain(chain_ds, tmp_path):
    """The switch study reads the chain study: its base, point-mass and sphere rows are
    the chain study's numbers; small strain at 0.1 m/s moves F_1/F_N/ratio by less than
    2 % (measured on the reduced set: -0.05 / -1.5 / -1.4 %, benchmarks/
    fe_dynamics_switches.md) and passes the energy check; with one velocity the ratio's
    velocity change is 1."""
    path = tmp_path / "chain.nc"
    chain_ds.to_netcdf(path)
    cfg = {**_ci_cfg(), "switches": ["small_strain"]}
    sw = FD.switches(cfg, inputs=[str(path)])
    b = sw.sel(velocity=0.1)
    c = chain_ds.sel(velocity=0.1)
    assert float(b.f1_lp.sel(variant="base")) == float(c.f1_lp.sel(impactor="tube", route="fe"))
    assert float(b.fn_lp.sel(variant="point_masses")) == float(
        c.fn_lp.sel(impactor="tube", route="tabulated"))
    assert float(b.ratio_lp.sel(variant="sphere_impactor")) == float(
        c.ratio_lp.sel(impactor="sphere", route="fe"))
    for q in ("change_f1_lp", "change_fn_lp", "change_ratio_lp"):
        x = float(b[q].sel(variant="small_strain"))
        assert 0 < abs(x) < 0.02, (q, x)
    assert float(b.change_fn_lp.sel(variant="small_strain")) == pytest.approx(-0.0145, abs=2e-3)
    assert float(b.fe_energy_error.sel(variant="small_strain")) < 1e-4
    np.testing.assert_allclose(sw.ratio_velocity_change.values, 1.0)
    assert sw.cpu_time.attrs["nondeterministic"] == "timing"


def test_split_chain_study_merges_to_the_one_job(cal_path, tmp_path):
    """A set with ``chunks`` runs its cases as that many jobs (config/fe_dynamics.yaml's
    full set: one per velocity); merged, every data variable but the CPU times equals
    the one job's bitwise, in the config's order of the cases, and the attributes keep
    the worst energy error. Three cases in two chunks (100 us, one element through the
    wall): chunk 0 runs 0.1 and 10 m/s, chunk 1 runs 1 m/s."""
    cfg = {**_ci_cfg(), "duration": 1.0e-4,
           "cases": [{"velocity": v, "n_through": 1} for v in (0.1, 1.0, 10.0)]}
    whole = FD.chain(cfg, inputs=[str(cal_path)])
    paths = []
    for k in range(2):
        part = FD.chain({**cfg, "chunk": k, "chunks": 2}, inputs=[str(cal_path)])
        assert list(part.velocity.values) == [[0.1, 10.0], [1.0]][k]
        paths.append(tmp_path / f"chain.{k}.nc")
        part.to_netcdf(paths[-1])
    merged = FD.merge_chain({"name": "chain", "chunks": 2}, inputs=[str(p) for p in paths])
    assert list(merged.velocity.values) == [0.1, 1.0, 10.0]
    for name in whole.data_vars:
        if "nondeterministic" in whole[name].attrs:
            continue
        np.testing.assert_array_equal(merged[name].values, whole[name].values, err_msg=name)
    np.testing.assert_array_equal(merged.n_through.values, whole.n_through.values)
    assert merged.attrs["energy_error"] == whole.attrs["energy_error"]
    assert merged.attrs["fe_energy_error_max"] == whole.attrs["fe_energy_error_max"]
    assert merged.attrs["n_runs"] == whole.attrs["n_runs"]
    # a missing chunk is named, not merged into a shorter table
    with pytest.raises(SceneError, match="chunks hold velocities"):
        FD.merge_chain({"name": "chain", "chunks": 2}, inputs=[str(paths[0])])
    with pytest.raises(SceneError) as e:
        FD.check_config({**CFG, "sets": {**CFG["sets"],
                                         "full": {**CFG["sets"]["full"], "chunks": 5}}})
    assert e.value.key == "sets.full.chunks"


def test_split_switch_study_on_the_sphere_merges_to_the_one_job(cal_path, tmp_path):
    """The full set's switches: the base run with the PTFE sphere (``switch_impactor``)
    at ``switch_velocities`` (a subset of the cases), one job per velocity. Its base,
    point-mass and tube-impactor rows are the chain study's sphere, sphere-point-mass
    and tube FE numbers; merged, the chunks equal the one job bitwise (but the CPU
    times), and the ratio's velocity change is taken over both velocities; a velocity
    that is not a case's is refused, naming the key."""
    cfg = {**_ci_cfg(), "duration": 1.0e-4,
           "cases": [{"velocity": v, "n_through": 1} for v in (0.1, 1.0, 10.0)]}
    path = tmp_path / "chain.nc"
    chain = FD.chain(cfg, inputs=[str(cal_path)])
    chain.to_netcdf(path)
    sw_cfg = {**cfg, "switches": ["small_strain"], "switch_impactor": "sphere",
              "switch_velocities": [0.1, 10.0]}
    whole = FD.switches(sw_cfg, inputs=[str(path)])
    assert list(whole.velocity.values) == [0.1, 10.0]
    assert list(whole.variant.values) == ["base", "small_strain", "point_masses",
                                          "tube_impactor"]
    for v in (0.1, 10.0):
        b, c = whole.sel(velocity=v), chain.sel(velocity=v)
        for var, imp, route in (("base", "sphere", "fe"), ("point_masses", "sphere", "tabulated"),
                                ("tube_impactor", "tube", "fe")):
            assert float(b.ratio_lp.sel(variant=var)) == float(
                c.ratio_lp.sel(impactor=imp, route=route)), (v, var)
    r = whole.ratio_lp
    np.testing.assert_allclose(whole.ratio_velocity_change.values,
                               (r.sel(velocity=10.0) / r.sel(velocity=0.1)).values, rtol=1e-15)
    paths = []
    for k in range(2):
        part = FD.switches({**sw_cfg, "chunk": k, "chunks": 2}, inputs=[str(path)])
        paths.append(tmp_path / f"switches.{k}.nc")
        part.to_netcdf(paths[-1])
    merged = FD.merge_switches({}, inputs=[str(p) for p in paths])
    for name in whole.data_vars:
        if "nondeterministic" not in whole[name].attrs:
            np.testing.assert_array_equal(merged[name].values, whole[name].values,
                                          err_msg=name)
    assert merged.attrs["n_runs"] == whole.attrs["n_runs"] == 2
    assert merged.attrs["fe_energy_error_max"] == whole.attrs["fe_energy_error_max"]
    with pytest.raises(SceneError) as e:
        FD.check_config({**CFG, "sets": {**CFG["sets"], "full": {
            **CFG["sets"]["full"], "switch_velocities": [0.1, 3.0]}}})
    assert e.value.key == "sets.full.switch_velocities"


def test_values_are_the_text_mu16_only_on_its_chain(chain_ds, tmp_path):
    """The paper rows ``@fe`` (PTFE sphere) and ``@fe_tube_impactor`` are the FE's
    low-passed F_16/F_1, given only where the dataset is the text's chain (20 tubes,
    probe 16, R/t = 20, M/m = 1): the CI's 2-tube chain gives none. Table 7's R/t = 20
    row is the 1 m/s one, absent here (0.1 m/s only). The mu(16) figure draws from the
    same numbers."""
    from granular.figures import fe_dynamics as F

    assert F.values(chain_ds) == {}
    ds = chain_ds.copy()
    ds.attrs = {**chain_ds.attrs, "count": 20, "probe": 16}
    out = F.values(ds)
    assert sorted(out) == ["ch4.mu16.v0.1@fe", "ch4.mu16.v0.1@fe_tube_impactor"]
    assert out["ch4.mu16.v0.1@fe"]["value"] == float(
        chain_ds.ratio_lp.sel(velocity=0.1, impactor="sphere", route="fe"))
    assert out["ch4.mu16.v0.1@fe_tube_impactor"]["value"] == float(
        chain_ds.ratio_lp.sel(velocity=0.1, impactor="tube", route="fe"))
    paths = F.mu16(ds, tmp_path / "mu16", paper={"ch4.mu16.v0.1": {"value": 0.755}})
    assert all(p.stat().st_size > 0 for p in paths)


def test_first_hump_is_the_incident_pulse_not_the_reflection():
    """A probe's record holds the incident pulse (1.0 at 400 us) and, later, a larger one
    (the wall's reflection, 1.6 at 750 us): the first-hump reading takes the incident
    peak (to 1e-6), the run maximum the larger one; a hump still rising when the record
    ends is NaN, not the record's last value."""
    from granular.measures.reflection import first_hump_peak

    t = np.arange(0.0, 1e-3, 0.5e-6)
    w = 40e-6

    def g(t0: float, a: float) -> np.ndarray:
        return a * np.exp(-0.5 * ((t - t0) / w) ** 2)

    y = g(400e-6, 1.0) + g(750e-6, 1.6)
    assert first_hump_peak(t, y, 0.2) == pytest.approx(1.0, rel=1e-6)
    assert float(y.max()) == pytest.approx(1.6, rel=1e-6)
    assert math.isnan(first_hump_peak(t[:1700], g(900e-6, 1.0)[:1700], 0.2))


def test_incident_peak_is_read_before_the_pulse_reaches_the_wall():
    """``before_reflection``: the probe's largest value up to the last particle's peak.
    A separate incident pulse (1.0 at 400 us, its reflection 1.2 at 700 us, the last
    particle's peak at 550 us) gives the incident one at its sample; a probe still
    rising when the last particle peaks (the two overlap), or a last particle still
    rising at the record's end, gives NaN, not the value at the window's end."""
    from granular.measures.reflection import before_reflection

    t = np.arange(0.0, 1e-3, 1e-6)

    def g(t0: float, a: float) -> np.ndarray:
        return a * np.exp(-0.5 * ((t - t0) / 40e-6) ** 2)

    peak, tw, k = before_reflection(t, g(400e-6, 1.0) + g(700e-6, 1.2), g(550e-6, 2.0))
    assert tw == pytest.approx(550e-6) and peak == pytest.approx(1.0, rel=1e-6)
    assert t[k] == pytest.approx(400e-6)
    assert math.isnan(before_reflection(t, g(540e-6, 1.0) + g(600e-6, 1.2),
                                        g(550e-6, 2.0))[0])
    assert math.isnan(before_reflection(t, g(400e-6, 1.0), g(1.2e-3, 2.0))[0])


def test_thickness_study_reruns_the_chain_study_bitwise(chain_ds, cal_path, tmp_path):
    """The thickness study (Table 7 in FE) at the chain's own R/t, velocity and mesh is
    the chain study's PTFE-sphere runs: every route's measures and low-passed records
    equal to the last bit. An R/t the calibration lacks is refused before any run,
    naming the key. Relabelled as another R/t and both read as the text's chain (20
    tubes, 1 m/s), the table takes R/t = 20 from the chain study and the other from the
    thickness study, each reading the same from either, and the paper rows @fe and
    @fe_incident are the table's."""
    from granular.figures import fe_dynamics as F

    cfg = {**_ci_cfg(), "thickness": {"r_over_t": [20], "velocity": 0.1, "n_through": 1}}
    th = FD.thickness(cfg, inputs=[str(cal_path)])
    for name, _, _ in FD.QUANTITIES:
        np.testing.assert_array_equal(
            th[name].sel(r_over_t=20.0).values,
            chain_ds[name].sel(velocity=0.1, impactor="sphere").values, err_msg=name)
    np.testing.assert_array_equal(
        th.force_lp.sel(r_over_t=20.0).values,
        chain_ds.force_lp.sel(velocity=0.1, impactor="sphere").values)
    assert th.attrs["fe_energy_error_max"] == float(th.fe_energy_error.max())
    with pytest.raises(SceneError, match=r"sets\.reduced\.thickness\.r_over_t.*R/t = 7"):
        FD.thickness({**cfg, "thickness": {**cfg["thickness"], "r_over_t": [20, 7]}},
                     inputs=[str(cal_path)])
    assert F.values(chain_ds, th) == {}  # a 2-tube chain: not the text's
    # the text's chain at 1 m/s, the thickness study as R/t = 16; their two tubes' records
    # stand for tubes 1, 16 and 20 (the last) of 20
    def as_text_chain(ds, **attrs):
        f = ds.force_lp.values
        f20 = np.zeros(f.shape[:-1] + (20,))
        f20[..., 0], f20[..., 15], f20[..., 19] = f[..., 0], f[..., 1], f[..., 1]
        out = ds.drop_vars(["force_lp", "particle"]).assign_coords(
            particle=np.arange(1, 21))
        out["force_lp"] = (ds.force_lp.dims, f20)
        out.attrs = {**ds.attrs, "count": 20, "probe": 16, **attrs}
        return out

    ch = as_text_chain(chain_ds.assign_coords(velocity=[1.0]))
    t16 = as_text_chain(th.assign_coords(r_over_t=[16.0]), velocity=1.0)
    rows = F._thickness_rows(ch, t16, 0.2)
    assert [r["r_over_t"] for r in rows] == [16.0, 20.0]
    for key in ("fe", "fe_incident", "tabulated", "tabulated_incident", "fe_hump"):
        a, b = rows[0][key], rows[1][key]
        assert a == b or (math.isnan(a) and math.isnan(b)), key
    assert rows[0]["fe"] == float(th.ratio_lp.sel(r_over_t=20.0, route="fe"))
    paper = {"ch4.t7.rt16": {"value": 0.7023}, "ch4.t7.rt20": {"value": 0.6208}}
    df = F.thickness_table(0.2, ch, t16, tmp_path / "t7", paper=paper)
    assert df["R/t"].tolist() == [16.0, 20.0]
    assert df["FE vs text"].tolist() == pytest.approx(
        [rows[0]["fe"] / 0.7023 - 1, rows[1]["fe"] / 0.6208 - 1], rel=1e-12)
    paths = F.thickness(0.2, ch, t16, tmp_path / "t7fig", paper=paper)
    assert all(p.stat().st_size > 0 for p in paths)
    out = F.values(ch, t16)
    assert out["ch4.t7.rt16@fe"]["value"] == rows[0]["fe"]
    assert out["ch4.t7.rt20@fe"]["value"] == rows[1]["fe"]
    assert ("ch4.t7.rt16@fe_incident" in out) == bool(np.isfinite(rows[0]["fe_incident"]))


def test_fe_hash_leaves_out_the_timings():
    """An FE run's scene hash covers its mesh, step and checks but not its timings: the
    same run timed twice hashes alike, another step does not."""
    info = {"elements": 100, "dt": 1e-9, "energy_error": 1e-8, "ns_per_element_step": 90.0}
    a = FD.fe_hash(info, case={"velocity": 1.0})
    assert FD.fe_hash({**info, "ns_per_element_step": 95.0, "wall_time_s": 3.0},
                      case={"velocity": 1.0}) == a
    assert FD.fe_hash({**info, "dt": 2e-9}, case={"velocity": 1.0}) != a
    assert FD.fe_hash(info, case={"velocity": 0.5}) != a

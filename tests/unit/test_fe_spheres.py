"""Table 3's numerical speed in FE (granular.studies.fe_spheres, issue 22): the reading,
the study on a tiny chain, its checks and its renderers.

The study runs on 6 nylon spheres (sensors 2 and 3) at two coarse meshes, about 15 s;
the full set's chain and meshes are measured in benchmarks/fe_ch3_speed.md.
"""

from __future__ import annotations

import numpy as np
import pytest
import xarray as xr
import yaml

from granular.base.errors import SceneError
from granular.base.materials import load_materials
from granular.fe_dynamics.spheres import contact_radius, sphere_chain
from granular.figures import fe_dynamics as FF
from granular.studies import fe_spheres as FS
from tests.regression.gate import REPO

CH3 = yaml.safe_load((REPO / "config" / "ch3.yaml").read_text())["ch3"]["sensor"]
FULL = yaml.safe_load((REPO / "config" / "fe_dynamics.yaml").read_text())[
    "fe_dynamics"]["sets"]["full"]["spheres"]
NYLON = {"id": "nylon_1.654", "material": "nylon_t2", "diameter": 0.015875,
         "velocity": 1.654}


def _tiny() -> dict:
    return {"set": "test",
            "spheres": {"count": 6, "transits": 8, "record_interval": 2e-7,
                        "lowpass": 5e4, "meshes": [{"per_radius": 1, "grading": 0.45},
                                                   {"per_radius": 2, "grading": 0.4}]},
            "sensor": {"sensors": [2, 3], "hump_fraction": 0.2, "base": CH3["base"]},
            "cases": [NYLON]}


@pytest.fixture(scope="module")
def tiny_ds():
    return FS.spheres(_tiny())


def test_speed_reading_of_known_pulses():
    """Gaussian contact pulses travelling at 500 m/s along 20 mm spheres: the reading
    returns 500 m/s from the raw and the low-passed records (to 0.1 %), and refuses a
    record that ends inside a sensor's first hump."""
    D, V, w = 0.02, 500.0, 40e-6
    t = np.arange(0.0, 1e-3, 0.2e-6)
    n = 12
    # contact k (striker-1 is 0) peaks when the pulse is at x = k D
    F = np.column_stack([100 * np.exp(-0.5 * ((t - 1e-4 - k * D / V) / w) ** 2)
                         for k in range(n + 1)])
    raw, lp, pf = FS.speeds(t, F, (5, 10), D, 0.2, 5e4)
    assert raw == pytest.approx(V, rel=1e-3)
    assert lp == pytest.approx(V, rel=1e-3)
    assert pf.shape == (t.size, 2)
    with pytest.raises(SceneError, match="spheres.transits"):
        FS.speeds(t[:1100], F[:1100], (5, 10), D, 0.2, 5e4)


def test_contact_radius_is_the_pair_impact_hertz_radius():
    """Steel at 0.3 m/s and nylon at 1.654 m/s (Table 3's cases): 0.200 and 0.486 mm,
    ``a = sqrt(R* delta_max)`` of the Hertz impact (checked here from its closed form,
    ``delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5)``)."""
    mats = load_materials()
    for name, D, v, a in (("steel_t2", 0.020, 0.3, 2.0034e-4),
                          ("nylon_t2", 0.015875, 1.654, 4.8564e-4)):
        m = mats[name]
        r = D / 2
        es = m.E / (2 * (1 - m.nu**2))
        ms = 0.5 * m.rho * 4 / 3 * np.pi * r**3
        d = (15 * ms * v**2 / (16 * es * np.sqrt(r / 2))) ** 0.4
        assert np.sqrt(r / 2 * d) == pytest.approx(a, rel=1e-4)
        assert contact_radius(m, D, v) == pytest.approx(a, rel=1e-4)


def test_tiny_study_converges_towards_the_hertz_dem(tiny_ds):
    """On 6 nylon spheres, the FE speed at contact segments a and a/2 lies below the
    Hertz DEM's (the faceted contact is softer) and moves towards it with the finer
    mesh; the energy balance holds to 1e-6, and the mesh change and the DEM's model
    error are the speeds' ratios."""
    ds = tiny_ds
    v_fe = ds.V_fe.sel(case="nylon_1.654").values
    v_dem = float(ds.V_dem.sel(case="nylon_1.654"))
    assert v_fe[0] < v_fe[1] < v_dem
    assert abs(v_fe[1] / v_dem - 1) < 0.15
    assert float(ds.mesh_change[0]) == pytest.approx((v_fe[1] - v_fe[0]) / v_fe[1])
    assert float(ds.err_dem[0]) == pytest.approx(v_dem / v_fe[1] - 1)
    assert ds.attrs["fe_energy_error_max"] < 1e-6
    assert ds.attrs["fe_energy_error_max"] == float(ds.fe_energy_error.max())
    h = ds.fe_h_contact.values[0]
    assert h == pytest.approx(float(ds.contact_radius[0]) / ds.mesh.values)
    # the records: FE and DEM sensor forces of similar peaks (the same impulse passes)
    f = ds.force.sel(case="nylon_1.654")
    peak_fe, peak_dem = (float(f.sel(route=r).max()) for r in ("fe", "dem"))
    assert peak_fe == pytest.approx(peak_dem, rel=0.2)
    assert ds.cpu_time_fe.attrs["nondeterministic"] == "timing"


def test_config_checks_name_the_key():
    sets = {"full": {"spheres": dict(FULL)}}
    FS.check_config({"sets": sets}, None, {"ch3": {"sensor": CH3}})
    bad = {**FULL, "count": 10}
    with pytest.raises(SceneError, match=r"sets.full.spheres.count.*\[11, 60\]"):
        FS.check_config({"sets": {"full": {"spheres": bad}}}, None, {"ch3": {"sensor": CH3}})
    bad = {**FULL, "meshes": [{"per_radius": 8, "grading": 0.3},
                              {"per_radius": 4, "grading": 0.3}]}
    with pytest.raises(SceneError, match=r"sets.full.spheres.meshes.*increase"):
        FS.check_config({"sets": {"full": {"spheres": bad}}}, None, {"ch3": {"sensor": CH3}})
    bad = {**FULL, "transits": 0}
    with pytest.raises(SceneError, match=r"sets.full.spheres.transits.*> 0"):
        FS.check_config({"sets": {"full": {"spheres": bad}}}, None, {"ch3": {"sensor": CH3}})
    with pytest.raises(SceneError, match="h_contact"):
        sphere_chain(3, load_materials()["steel_t2"], 0.02, 0.3, 1e-5, 3e-3, 0.4, 1e-7)


REFS = {"nylon_1.654": {"V_theory": "ch3.t3.theory.nylon", "V_fe": "ch3.t3.num.nylon",
                        "V_exp": ["ch3.t3.exp.nylon"]}}


def test_table_figure_and_paper_row(tiny_ds, tmp_path):
    """The table sets the text's Table 3 (the ids the case names) beside the FE at each
    mesh and the DEM; the paper row ``ch3.t3.num.nylon@fe`` is the finest mesh's speed,
    written only where it is within MESH_TOLERANCE of the next coarser mesh; the figure
    is drawn."""
    paper = {"ch3.t3.theory.nylon": {"value": 311.85, "pm": None},
             "ch3.t3.num.nylon": {"value": 311.28, "pm": None},
             "ch3.t3.exp.nylon": {"value": 310.52, "pm": 5.25}}
    df = FF.spheres_table(REFS, tiny_ds, tmp_path / "t", paper)
    row = df.iloc[0]
    v = float(tiny_ds.V_fe[0, -1])
    assert row["text FE (ABAQUS) (m/s)"] == 311.28
    assert row["text experiment (m/s)"] == 310.52
    assert row["FE a/h=2 (m/s)"] == pytest.approx(v)
    assert row["FE vs text FE"] == pytest.approx(v / 311.28 - 1)
    assert (tmp_path / "t.md").read_text().count("nylon_1.654") == 1
    # the tiny meshes differ by 6.9 %: no paper row; a converged sweep has one
    assert abs(float(tiny_ds.mesh_change[0])) > FF.MESH_TOLERANCE
    assert FF.values(tiny_ds, t3=REFS) == {}
    conv = tiny_ds.assign(mesh_change=xr.full_like(tiny_ds.mesh_change, 0.01))
    out = FF.values(conv, t3=REFS)
    assert out["ch3.t3.num.nylon@fe"]["value"] == pytest.approx(v)
    assert "a/2" in out["ch3.t3.num.nylon@fe"]["note"]
    files = FF.spheres(REFS, tiny_ds, tmp_path / "f", paper)
    assert all(p.stat().st_size > 10_000 for p in files)

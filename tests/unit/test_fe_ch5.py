"""Table 10's ratio in FE (granular.studies.fe_ch5, issue 22): the reading, the study on
a shortened configuration 1 (2 + 2 + 4 cylinders, one coarse mesh, about 5 s), its
checks and its renderers. The full set's chain and meshes: config/fe_dynamics.yaml."""

from __future__ import annotations

import numpy as np
import pytest
import xarray as xr
import yaml

from granular.base.errors import SceneError
from granular.base.materials import load_materials
from granular.fe_dynamics.cylinders import cylinder_chain
from granular.figures import fe_dynamics as FF
from granular.studies import fe_ch5 as F5
from tests.regression.gate import REPO

CH5 = yaml.safe_load((REPO / "config" / "ch5.yaml").read_text())["ch5"]
FULL = yaml.safe_load((REPO / "config" / "fe_dynamics.yaml").read_text())[
    "fe_dynamics"]["sets"]["full"]["table10"]


def _tiny() -> dict:
    ex = CH5["experiments"]
    return {"set": "test",
            "table10": {"configurations": ["1"], "duration": 2.2e-4, "lowpass": 1e5,
                        "meshes": [{"h_contact": 1e-3, "grading": 0.5}]},
            "chain": {k: CH5["chain"][k] for k in ("a", "length", "hump_threshold",
                                                   "record_interval")},
            "striker": ex["striker"],
            "configurations": {"1": {**ex["configurations"]["1"], "counts": [2, 2, 4]}}}


@pytest.fixture(scope="module")
def tiny_ds():
    return F5.table10(_tiny())


def test_ratio_of_known_pulses():
    """Gaussian pulses of 500 N at contact 1 and 300 N at contact 13: alpha_c = 0.6 and
    the peaks and times as set (the parabola refinement to 0.1 %); a record that ends
    inside contact 13's hump is refused, naming the duration."""
    t = np.arange(0.0, 4e-4, 0.5e-6)
    F = np.zeros((t.size, 18))
    F[:, 1] = 500 * np.exp(-0.5 * ((t - 5e-5) / 1e-5) ** 2)
    F[:, 13] = 300 * np.exp(-0.5 * ((t - 2.5e-4) / 1e-5) ** 2)
    a, f1, f2, (t1, t2) = F5.ratio(t, F, (1, 13), 0.2)
    assert a == pytest.approx(0.6, rel=1e-3)
    assert (f1, f2) == (pytest.approx(500, rel=1e-3), pytest.approx(300, rel=1e-3))
    assert (t1, t2) == (pytest.approx(5e-5, rel=1e-3), pytest.approx(2.5e-4, rel=1e-3))
    with pytest.raises(SceneError, match="table10.duration"):
        F5.ratio(t[:500], F[:500], (1, 13), 0.2)


def test_tiny_study_energy_friction_and_model_error(tiny_ds):
    """On the shortened configuration 1: the FE's energy balance holds to 1e-6; the
    text's guide friction (f m g) moves the DEM's ratio by less than 1e-3; the FE's
    first contact peak lies within 35 % of the DEM's (the same sphere; the laws differ:
    plane strain against Palmgren); the model error is the ratios' and the ratio the
    peaks'."""
    ds = tiny_ds
    c = ds.sel(configuration="1")
    assert ds.attrs["fe_energy_error_max"] < 1e-6
    dem = c.alpha_dem.values
    assert abs(dem[0] - dem[1]) < 1e-3
    f_fe, f_dem = float(c.f_first_fe[-1]), float(c.f_first_dem.sel(dem_route="dem"))
    assert f_fe == pytest.approx(f_dem, rel=0.35)
    assert float(c.alpha_fe[-1]) == pytest.approx(float(c.f_last_fe[-1]) / f_fe)
    fe = float(c.alpha_fe[-1])
    assert float(c.err_dem.sel(dem_route="dem")) == pytest.approx(dem[0] / fe - 1)
    assert list(ds.sensor.values) == [1, 5]
    # the pulse reaches the second sensor later in both models
    assert float(c.t_first_fe[-1]) < float(c.t_last_fe[-1])
    assert float(c.t_first_dem[0]) < float(c.t_last_dem[0])
    assert ds.cpu_time_fe.attrs["nondeterministic"] == "timing"


def test_config_checks_name_the_key():
    conf = {"ch5": CH5}
    F5.check_config({"sets": {"full": {"table10": FULL}}}, None, conf)
    for bad, match in (({**FULL, "configurations": ["9"]}, r"table10.configurations.*'9'"),
                       ({**FULL, "configurations": ["3"]}, r"configuration 3 is hollow"),
                       ({**FULL, "configurations": ["2"]}, r"moduli span 5\d"),
                       ({**FULL, "duration": -1.0}, r"table10.duration.*> 0"),
                       ({**FULL, "meshes": [{"h_contact": 1e-4, "grading": 0.4},
                                            {"h_contact": 2e-4, "grading": 0.4}]},
                        r"table10.meshes.*decrease")):
        with pytest.raises(SceneError, match=match):
            F5.check_config({"sets": {"full": {"table10": bad}}}, None, conf)
    T = load_materials()
    with pytest.raises(SceneError, match="moduli span"):
        cylinder_chain([T["steel_ch5"], T["nylon_ch5"]], 0.01905, 0.01905, T["steel_ch5"],
                       0.01905, 0.53, 1e-5, 1e-3, 0.5, 1e-7)


def test_table_figure_and_paper_row(tiny_ds, tmp_path):
    """The table sets Table 10's simulation and experiment beside the FE and the DEM;
    the paper row ``ch5.t10.sim.1@fe`` is the finest mesh's ratio where the sweep shows
    it converged (within MESH_TOLERANCE); the figure is drawn."""
    paper = {"ch5.t10.sim.1": {"value": 0.60, "pm": None},
             "ch5.t10.exp.1": {"value": 0.56, "pm": None}}
    df = FF.table10_table(tiny_ds, tmp_path / "t", paper)
    row = df.iloc[0]
    fe = float(tiny_ds.alpha_fe[0, -1])
    assert row["text FE (ABAQUS)"] == 0.60
    assert row["FE h=1000 um"] == pytest.approx(fe)
    assert row["FE vs text FE"] == pytest.approx(fe / 0.60 - 1)
    # one mesh: no convergence shown, no paper row; a converged sweep has one
    assert FF.values(tiny_ds) == {}
    out = FF.values(tiny_ds.assign(mesh_change=xr.full_like(tiny_ds.mesh_change, 0.01)))
    assert out["ch5.t10.sim.1@fe"]["value"] == pytest.approx(fe)
    assert all(p.stat().st_size > 10_000 for p in FF.table10(tiny_ds, tmp_path / "f", paper))


def test_contact_forces_are_in_the_dems_order():
    """Three steel cylinders struck by the sphere, plane-strain FE: the columns of
    contact_forces are sphere-1, 1-2, 2-3, 3-wall: the pulse arrives in that order, and
    the inner and wall columns are the solver's own records."""
    T = load_materials()
    st = T["steel_ch5"]
    res, _ = cylinder_chain([st] * 3, 0.01905, 0.01905, st, 0.01905, 0.53, 1.2e-4, 1e-3,
                            0.5, 2e-7)
    from granular.fe_dynamics.cylinders import contact_forces

    F = contact_forces(res)
    assert F.shape == (res.t.size, 4)
    # the pulse's arrival: each contact first above 10 % of its largest force
    t_on = res.t[np.argmax(F > 0.1 * F.max(axis=0), axis=0)]
    assert np.all(np.diff(t_on) > 0), t_on
    assert np.array_equal(F[:, 1:3], res.interface_force)
    assert np.array_equal(F[:, 3], res.wall_force[:, 0])

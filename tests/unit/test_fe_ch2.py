"""Fig. 7's core-shell chains in FE (granular.studies.fe_ch2, issue 22): the layered
plane-strain bodies, the reading, the config checks, and the study on a short chain
(one configuration, one coarse mesh) with its renderers. The full set's chain and
meshes: config/fe_dynamics.yaml."""

from __future__ import annotations

import math

import numpy as np
import pytest
import xarray as xr
import yaml

from granular.base.errors import SceneError
from granular.base.materials import load_materials
from granular.fe_dynamics.cylinders import cylinder_chain
from granular.fe_dynamics.meshes import half_section
from granular.fe_dynamics.model import Body, Chain, Options
from granular.figures import fe_dynamics as FF
from granular.studies import ch2
from granular.studies import fe_ch2 as F2
from tests.regression.gate import REPO

CH2 = yaml.safe_load((REPO / "config" / "ch2.yaml").read_text())["ch2"]
FULL = yaml.safe_load((REPO / "config" / "fe_dynamics.yaml").read_text())[
    "fe_dynamics"]["sets"]["full"]["core_shell"]
CL = yaml.safe_load((REPO / "config" / "contact_laws.yaml").read_text())["contact_laws"]


def test_layered_bodies_carry_the_layers_mass_and_refuse_a_bad_section():
    """An S-W particle at zeta = 0.1 meshed in two layers weighs Eq. 20's m_t (steel
    shell, nylon core) to 0.1 %; a chain whose layers do not end at a / 2, or whose
    cylinders have the wrong number of materials, is refused naming the key."""
    p = ch2.particle_of("S-W", 0.1, ch2._merge({"chain": CH2["chain"]}))
    mesh = half_section(p.radii, 0.0, h_contact=1e-3, grading=0.5)
    chain = Chain.build([Body(mesh, p.materials)] * 2, Options(length=p.length))
    assert chain.body_mass(0) == pytest.approx(p.mass, rel=1e-3)
    # the two layers really differ: the shell's area share 1 - (1 / 1.1)^2 is steel
    nylon, steel = p.materials
    share = 1 - (1 / 1.1) ** 2
    assert p.mass / (math.pi * p.radii[-1] ** 2 * p.length) == pytest.approx(
        share * steel.rho + (1 - share) * nylon.rho, rel=1e-9)
    T = load_materials()
    st = T["steel_ch2"]
    for radii, mats, key in (((0.008, 0.009), [p.materials] * 2, "radii"),
                             (p.radii, [p.materials, (st,)], "materials")):
        with pytest.raises(SceneError, match=key):
            cylinder_chain(mats, p.diameter, p.length, st, 0.01905, 0.1, 1e-6, 1e-3, 0.5,
                           1e-7, radii=radii)


def test_region_measures_of_known_pulses():
    """Gaussian pulses travelling at 500 m/s over 19.05 mm particles, their amplitude
    rising 1 N per contact: F_m is the region's mean peak, V the speed and L5 the 5 %
    width (leading half, doubled: 2 sqrt(2 ln 20) sigma) times V in diameters, to 0.2 %;
    a record that ends inside the last read contact's hump is refused."""
    a, V, sig = 0.01905, 500.0, 2e-5
    t = np.arange(0.0, 1.2e-3, 2e-7)
    F = np.zeros((t.size, 16))
    for c in range(1, 16):
        F[:, c] = (20.0 + c) * np.exp(-0.5 * ((t - 1e-4 - c * a / V) / sig) ** 2)
    m = F2.region_measures(t, F, (3, 9), a, 0.2)
    assert m["F_m"] == pytest.approx(26.0, rel=2e-3)
    assert m["V"] == pytest.approx(V, rel=2e-3)
    assert m["L5"] == pytest.approx(2 * math.sqrt(2 * math.log(20)) * sig * V / a, rel=2e-3)
    with pytest.raises(SceneError, match="core_shell.durations.*contact 14"):
        F2.region_measures(t[:2800], F[:2800], (3, 9), a, 0.2)


def test_config_checks_name_the_key():
    conf = {"ch2": CH2}
    F2.check_config({"sets": {"full": {"core_shell": FULL}}}, None, conf)
    n = FULL["count"]
    for bad, match in (({**FULL, "durations": {"S-S": 1e-3}}, r"core_shell.durations"),
                       ({**FULL, "durations": {"S-W": -1.0}}, r"durations.S-W.*> 0"),
                       ({**FULL, "count": 3}, r"core_shell.count"),
                       ({**FULL, "region": [2, n - 2]}, r"core_shell.region.*count - 6"),
                       ({**FULL, "meshes": [{"h_contact": 1e-4, "grading": 0.4},
                                            {"h_contact": 2e-4, "grading": 0.4}]},
                        r"core_shell.meshes.*decrease"),
                       ({**FULL, "lowpass": 1e7}, r"core_shell.lowpass")):
        with pytest.raises(SceneError, match=match):
            F2.check_config({"sets": {"full": {"core_shell": bad}}}, None, conf)


def _tiny() -> dict:
    return {"set": "test", "zeta": 1.0, "chain": CH2["chain"],
            "core_shell": {"durations": {"S-W": 4.0e-4}, "count": 10, "region": [1, 3],
                           "lowpass": 1e5, "meshes": [{"h_contact": 2e-3, "grading": 0.6}]}}


@pytest.fixture(scope="module")
def tiny_ds(tmp_path_factory):
    """The study on :func:`_tiny`, its point-mass route on a real calibration of the one
    particle (contact_laws' core-shell family at zeta = 1, 12 points, about 1 s)."""
    from granular.studies import contact_laws

    fam = {**CL["families"]["core_shell_ch2"], "configurations": ["S-W"], "zeta": [1.0],
           "points": 12, "mesh": CL["mesh"]}
    path = tmp_path_factory.mktemp("cal") / "core_shell_ch2.nc"
    contact_laws.composites(fam).to_netcdf(path)
    return F2.core_shell(_tiny(), None, [str(path)])


def test_tiny_study_energy_and_model_error(tiny_ds):
    """S-W at zeta = 1 on 10 particles, one coarse mesh (the plumbing: its numbers are
    not mesh-converged, see the squeeze test for the layered bodies' physics): the FE's
    energy balance holds to 1e-5; the point-mass pulse passes the region in order in both
    routes; the model error is the measures' relative difference; the records hold
    the region's first, middle and last contacts of every route."""
    ds = tiny_ds
    c = ds.sel(configuration="S-W")
    assert ds.attrs["fe_energy_error_max"] < 1e-5
    assert np.all(ds.V_dem.values > 0)
    for q in ("F_m", "L5", "V"):
        fe = float(c[f"{q}_fe"][-1])
        dem = c[f"{q}_dem"].values
        assert np.allclose(c[f"{q}_err_dem"].values, dem / fe - 1, rtol=1e-12)
    assert list(ds.contact.values) == [1, 2, 3]
    assert list(ds.route.values) == ["fe", "dem_ee", "dem_mechanics"]
    assert np.isfinite(c.force.sel(route="fe")).all()
    assert ds.cpu_time_fe.attrs["nondeterministic"] == "timing"


def _squeeze(conf: str, mass_ratio: float, V: float) -> float:
    """Peak-force error of a core-shell cylinder (zeta = 1) squeezed between two rigid
    flats of ``mass_ratio`` times its mass at ``V`` each, FE dynamics against a flat on
    the same section's static large-deformation calibration (granular.mechanics)."""
    from scipy.interpolate import PchipInterpolator

    from granular.fe_dynamics import Flat, run
    from granular.mechanics.cylinders import compress, layered
    from tests.unit.test_fe_dynamics import _dem_flat

    p = ch2.particle_of(conf, 1.0, ch2._merge({"chain": CH2["chain"]}))
    cur = compress(layered(p.materials, p.radii, p.length), np.geomspace(1e-9, 1e-4, 24),
                   nonlinear=True, stresses=False, grading=0.4)
    Fw = PchipInterpolator(np.r_[0.0, cur.w], np.r_[0.0, cur.force])
    mesh = half_section(p.radii, 0.0, h_contact=2e-4, grading=0.4)
    o = Options(length=p.length)
    M = mass_ratio * Chain.build([Body(mesh, p.materials)], o).body_mass(0)
    chain = Chain.build([Body(mesh, p.materials)], o, flat=Flat(M, V),
                        right_flat=Flat(M, -V))
    F_dem, t_dem = _dem_flat(Fw, M, V)
    r = run(chain, 0.6 * 2 * t_dem, n_records=1000)
    return r.peak_wall[0] / F_dem - 1


def test_layered_squeeze_tends_to_the_static_calibration():
    """The quasi-static limit of layered bodies (the solid one's is test_fe_dynamics'):
    W-S (nylon shell on a steel core) between flats of 20 times its mass at 0.5 m/s
    peaks within 3 % of the flat on the static calibration (measured -0.09 %). S-W (a
    steel shell on the slow nylon core) is further from quasi-static there (measured
    +4.7 %): with flats of 100 times its mass at 0.1 m/s (a slower, longer contact) the
    difference falls below half of that and within 3 % (measured +1.1 %)."""
    assert abs(_squeeze("W-S", 20.0, 0.5)) < 0.03
    fast, slow = _squeeze("S-W", 20.0, 0.5), _squeeze("S-W", 100.0, 0.1)
    assert abs(slow) < 0.5 * abs(fast) and abs(slow) < 0.03


def test_table_figure_and_paper_rows(tiny_ds, tmp_path):
    """The table sets each route's F_m, L_s and V beside the FE; the paper rows
    ``ch2.fm_sw_zeta0.1@fe`` and ``ch2.ls_sw_zeta0.1@fe`` exist only at the text's zeta
    and where the mesh sweep shows the value converged (within MESH_TOLERANCE); the
    figure is drawn."""
    paper = {"ch2.fm_sw_zeta0.1": {"value": 43.0, "pm": None},
             "ch2.ls_sw_zeta0.1": {"value": 9.0, "pm": None}}
    df = FF.core_shell_table(tiny_ds, tmp_path / "t", paper)
    assert list(df["quantity"]) == ["F_m (N)", "L_s (diameters)", "V (m/s)"]
    fe = float(tiny_ds.F_m_fe[0, -1])
    assert df.iloc[0]["FE h=2000 um"] == pytest.approx(fe)
    # zeta = 1: not the text's Fig. 7, so no text value and no paper row
    assert np.isnan(df.iloc[0]["text FE (ABAQUS)"])
    assert FF.values(tiny_ds) == {}
    at01 = tiny_ds.assign_attrs(zeta=0.1)
    assert FF.values(at01) == {}  # one mesh: no convergence shown
    conv = at01.assign(F_m_mesh_change=xr.full_like(at01.F_m_mesh_change, 0.01))
    out = FF.values(conv)
    assert list(out) == ["ch2.fm_sw_zeta0.1@fe"]
    assert out["ch2.fm_sw_zeta0.1@fe"]["value"] == pytest.approx(fe)
    assert all(p.stat().st_size > 10_000 for p in FF.core_shell(at01, tmp_path / "f", paper))

"""Plane-strain mechanics of the chain's cylinders (granular.mechanics) against
hand-derived limits, and the readings that turn its curves into chain links.

Limits (the issue asks for each within 2 %; the measured agreement is much closer and
is quoted beside each test):

* Johnson's disc between two rigid flats, ``2w = 2P(1-nu^2)/(pi E) (2 ln(4R/b) - 1)``.
  Derivation: integrate eps_yy along the loaded diameter, from the centre to a depth s
  with the two-point-force (Hertz disc) stresses, from s to the surface with the
  half-plane under Hertz pressure (on the axis ``sigma_z = -p0 a/sqrt(a^2+z^2)``,
  ``int sigma_x dz = -p0 a/2``); the nu terms cancel and s drops out.
* Roark's ring under diametral line loads (curved beam with hoop and shear terms).
* Hertz's half-width of a cylinder on a rigid flat, ``b = sqrt(4 P R / (pi E*))``.
"""

from __future__ import annotations

import logging
import math

import numpy as np
import pytest
import xarray as xr

from granular.base.materials import Material
from granular.laws import contact as C
from granular.mechanics import calibrated, fem
from granular.mechanics import cylinders as cyl
from granular.mechanics.mesh import quarter_mesh

AL = Material("al6061", 68.9e9, 2700.0, 0.33)
STEEL = Material("steel", 200e9, 7800.0, 0.3)
NYLON = Material("nylon", 3.55e9, 1105.0, 0.42)
A = 0.01905
R = A / 2


def _solid_model(grading=0.15, h_min=5e-8, x_contact=1e-3, rho_fine=None):
    m = quarter_mesh((R,), h_min=h_min, grading=grading, rho_fine=rho_fine)
    return fem.build_model(m, [AL], x_contact=x_contact)


@pytest.fixture(scope="module")
def solid():
    w = np.array([2e-7, 5e-6, 2e-5])
    return w, fem.solve_linear(_solid_model(), w, stresses=False, method="condensed")


# ----------------------------------------------------------------------------- mesh
def test_mesh_nodes_on_circles_no_element_crosses_an_interface():
    radii = (R / 1.57, R)
    m = quarter_mesh(radii, h_min=1e-7)
    r = np.hypot(*m.p)
    for rk in radii:  # nodes on each circle sit on it to round-off
        on = np.abs(r - rk) < 1e-6 * R
        assert on.sum() > 10
        assert np.max(np.abs(r[on] - rk)) < 1e-15 * R * 10
    rv = r[m.t]  # (3, n_el)
    inner, outer = rv.min(axis=0), rv.max(axis=0)
    crosses = (inner < radii[0] * (1 - 1e-9)) & (outer > radii[0] * (1 + 1e-9))
    assert not crosses.any()
    a, b, c = (m.p[:, m.t[i]] for i in range(3))
    area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    assert np.all(area > 0)
    assert m.min_edge() < 2e-7  # refined down to h_min at the contact point


# ----------------------------------------------------------------------------- limits
def test_solid_disc_against_johnson(solid):
    w, r = solid
    ratio = np.array([2 * wi / cyl.johnson_disc(P, AL, R) for wi, P in zip(w, r.force,
                                                                            strict=True)])
    assert np.all(np.abs(ratio - 1) < 0.02)  # the bar; measured: 1.9e-4-2.6e-4
    assert np.all(np.abs(ratio - 1) < 2e-3)


@pytest.mark.parametrize("r_over_t", [20.0, 10.0])
def test_thin_ring_against_roark(r_over_t):
    t = R / r_over_t
    m = quarter_mesh((R,), r_void=R - t, h_min=5e-8, grading=0.15, n_through=3)
    model = fem.build_model(m, [AL], x_contact=1e-3)
    w = 1e-7
    r = fem.solve_linear(model, np.array([w]), stresses=False)
    ratio = (2 * w / float(r.force[0])) / cyl.roark_ring(AL, R, t)
    assert ratio == pytest.approx(1.0, abs=0.02)  # measured: 0.9991 and 0.9987


def test_contact_half_width_against_hertz():
    w = 5e-6
    # fine only near the contact: half-width 0.14 mm at this load, nodes every 5 % of
    # the distance there (the half-width is read between two nodes)
    model = _solid_model(grading=0.05, h_min=5e-8, x_contact=3e-4, rho_fine=3e-4)
    r = fem.solve_linear(model, np.array([w]), stresses=False)
    b = cyl.hertz_half_width(float(r.force[0]), AL, R)
    assert float(r.half_width[0]) / b == pytest.approx(1.0, abs=0.02)  # measured 0.9984


def test_condensed_and_active_set_solvers_agree(solid):
    w, r = solid
    model = _solid_model()
    a = fem.solve_linear(model, w, stresses=False, method="active_set")
    assert np.allclose(a.force, r.force, rtol=1e-9)
    assert np.allclose(a.half_width, r.half_width)


def test_homogeneous_cylinder_gives_back_its_own_modulus():
    sec = cyl.layered((STEEL,), (R,), A)
    c = cyl.compress_over_forces(sec, (5.0, 500.0), 6)
    E = [cyl.equivalent_modulus(f, 2 * w, R, A, STEEL.nu) for f, w in zip(c.force, c.w,
                                                                         strict=True)]
    assert np.allclose(E, STEEL.E, rtol=2e-3)  # measured: within 3.3e-4


# ----------------------------------------------------------------------------- nonlinear
def test_large_rotation_model_reduces_to_small_strain_at_small_load():
    t = R / 20
    sec = cyl.tube(AL, A, A, 20.0)
    w = np.array([1e-8, 2e-8])
    lin = cyl.compress(sec, w, stresses=False)
    nl = cyl.compress(sec, w, nonlinear=True, stresses=False)
    assert np.allclose(nl.force, lin.force, rtol=1e-4)  # measured: 3.3e-6
    assert sec.r_void == pytest.approx(R - t)


def test_tangent_is_the_derivative_of_the_internal_force():
    m = quarter_mesh((R,), r_void=R - R / 10, h_min=1e-6, grading=0.4, n_through=2)
    model = fem.build_model(m, [AL], x_contact=1e-3)
    rng = np.random.default_rng(1)
    u = 1e-4 * rng.standard_normal(model.n_dofs)
    du = rng.standard_normal(model.n_dofs)
    K, r0 = fem._nl_assemble(model, u)
    h = 1e-9
    _, r1 = fem._nl_assemble(model, u + h * du)
    _, r2 = fem._nl_assemble(model, u - h * du)
    fd = (r1 - r2) / (2 * h)
    assert np.linalg.norm(fd - K @ du) < 1e-6 * np.linalg.norm(K @ du)
    # the internal force of the small-strain model is K_lin u at u -> 0
    K0 = fem._stiffness(model)
    eps = 1e-13  # strains ~ 1e-7 in the smallest elements: quadratic terms 1e-7 of them
    _, rs = fem._nl_assemble(model, eps * du)
    assert np.linalg.norm(rs - K0 @ (eps * du)) < 1e-5 * np.linalg.norm(K0 @ (eps * du))


def test_wall_rotations_soften_a_thin_ring():
    D = 3e-4 * np.arange(1, 5) / 4
    sec = cyl.tube(AL, A, A, 20.0)
    lin = cyl.compress(sec, D / cyl.SETUP, stresses=False)
    nl = cyl.compress(sec, D / cyl.SETUP, nonlinear=True, stresses=False)
    n_lin = cyl.fit_power(D, lin.force)[1]
    n_nl = cyl.fit_power(D, nl.force)[1]
    assert n_lin == pytest.approx(1.0, abs=2e-3)  # ring bending: linear
    assert n_nl < n_lin - 2e-3  # measured: 0.9952 against 1.0000


def test_exponent_converges_with_the_mesh():
    D = 3e-4 * np.arange(1, 5) / 4
    ns = [cyl.fit_power(D, cyl.compress(cyl.tube(AL, A, A, 5.77), D / 4, grading=g,
                                        stresses=False).force)[1] for g in (0.3, 0.15)]
    assert abs(ns[0] - ns[1]) < 1e-3


# ----------------------------------------------------------------------------- readings
def test_cylinder_on_rigid_wall_is_2_to_the_10_9_times_the_pair():
    pair = C.palmgren_cylinders(STEEL, STEEL, A).K
    assert C.palmgren_cylinder_flat(STEEL, None, A).K / pair == pytest.approx(2 ** (10 / 9))
    # a wall of the cylinder's own material behaves as a second cylinder
    assert C.palmgren_cylinder_flat(STEEL, STEEL, A).K == pytest.approx(pair, rel=1e-12)
    soft = C.palmgren_cylinder_flat(STEEL, NYLON, A).K
    assert soft < pair


def test_fit_power_recovers_an_exact_law():
    d = np.linspace(1e-5, 3e-4, 12)
    F = 3.0e6 * d**0.985
    for how in ("log", "force"):
        k, n = cyl.fit_power(d, F, how)
        assert n == pytest.approx(0.985, rel=1e-9)
        assert k == pytest.approx(3.0e6, rel=1e-7)


def _calibration() -> xr.Dataset:
    sec = cyl.tube(AL, A, A, 5.77)
    D = 3e-4 * np.arange(1, 5) / 4
    c = cyl.compress(sec, D / cyl.SETUP, stresses=False)
    k, n = cyl.fit_power(D, c.force)
    g, p = ("geometry",), ("geometry", "point")
    return xr.Dataset({"w": (p, c.w[None]), "force": (p, c.force[None]),
                       "n": (g, [n]), "k_link": (g, [k * 2**n]), "k_wall": (g, [k * 4**n]),
                       "r_over_t": (g, [5.77])}, coords={"geometry": ["R/t=5.77"]})


def test_law_specs_read_the_curve_at_2w_and_w():
    ds = _calibration()
    link = calibrated.law_spec(ds, 5.77, "link")
    wall = calibrated.law_spec(ds, "R/t=5.77", "wall")
    assert link["approach"][0] == 0.0 and link["force"][0] == 0.0
    assert np.allclose(np.array(link["approach"][1:]), 2 * ds.w.values[0])
    assert np.allclose(np.array(wall["approach"][1:]), ds.w.values[0])
    pw = calibrated.law_spec(ds, 5.77, "link", form="power")
    k_fit, n_fit = float(ds.k_link[0]), float(ds.n[0])
    assert pw == {"k": k_fit, "n": n_fit}
    # the fitted power law in the link reading passes near the curve's points
    d = np.array(link["approach"][1:])
    assert np.allclose(k_fit * d**n_fit, link["force"][1:], rtol=0.01)
    with pytest.raises(KeyError, match="R/t = 7"):
        calibrated.law_spec(ds, 7.0)
    with pytest.raises(ValueError, match="reading"):
        calibrated.law_spec(ds, 5.77, "centre")


def test_a_run_past_the_calibrated_range_says_so(caplog):
    from granular.io.dataset import to_dataset
    from granular.numerics.integrate import run
    from granular.scene import build_scene

    ds = _calibration()
    law = calibrated.law_spec(ds, 5.77, "link")
    scene = {"particles": [{"shape": "cylinder", "material": "aluminum_t2",
                            "diameter": A, "length": A, "count": 3, "contact": law}],
             "striker": {"shape": "cylinder", "material": "aluminum_t2", "diameter": A,
                         "length": A, "velocity": 20.0, "contact": law},
             "end": {"type": "free"}, "duration": 3e-4}
    sc = build_scene(scene)
    with caplog.at_level(logging.WARNING, logger="granular.run"):
        res = run(sc.system, sc.duration, sc.record, sc.numerics)
    assert res.beyond_range.size > 0
    assert "calibrated range" in caplog.text
    assert to_dataset(res).attrs["links_beyond_calibrated_range"] == res.beyond_range.size
    assert math.isfinite(res.energy_error)

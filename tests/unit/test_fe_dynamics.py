"""Validation of the elastodynamic FE solver (granular.fe_dynamics).

Each test compares with a closed form, a conservation law, an exact symmetry, the
quasi-static point-mass model with the static FE calibration, or CalculiX, at a stated
tolerance. The meshes are the cheapest that meet the tolerance; the convergence
studies behind them are in benchmarks/fe_convergence.py (.md).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.interpolate import PchipInterpolator

# the moving modules (granular.core -> granular.base) are imported in one place
from granular.base.errors import RunRefused, SceneError
from granular.base.materials import Material
from granular.fe_dynamics import Body, Chain, Flat, Options, half_section, run, strip
from granular.fe_dynamics.analytic import bar_speed, hertz_impact
from granular.fe_dynamics.elements import element_omega2, lame, precompute
from granular.mechanics.cylinders import compress, tube

AL = Material("al6061", 68.9e9, 2700.0, 0.33)
R = 0.01905 / 2
L = 0.01905


def _peak_time(t: np.ndarray, y: np.ndarray) -> float:
    """Time of the largest sample, refined by a parabola through its neighbours."""
    i = int(np.argmax(y))
    a, b, c = y[i - 1], y[i], y[i + 1]
    return float(t[i] + 0.5 * (a - c) / (a - 2 * b + c) * (t[1] - t[0]))


# --- elements -------------------------------------------------------------------------

def test_hrz_masses_positive_and_exact_total():
    """HRZ lumping: 3/57 per vertex and 16/57 per midside node on a straight triangle,
    all positive on a graded curved mesh, and the body's mass exact (plane strain and
    axisymmetric) to the quadrature of the curved edges."""
    m = strip(1.0, 1.0, 1, 1)
    ed = precompute(m.X, m.conn, np.ones(2), False, 0.5)
    np.testing.assert_allclose(ed.mass / ed.mass.sum(axis=1)[:, None] * 57,
                               [[3, 3, 3, 16, 16, 16]] * 2, rtol=1e-12)
    h = half_section((R,), 0.0, h_contact=2e-4, grading=0.4)
    rho = np.full(h.n_elements, AL.rho)
    ps = precompute(h.X, h.conn, rho, False, L)
    ax = precompute(h.X, h.conn, rho, True, L)
    assert ps.mass.min() > 0 and ax.mass.min() > 0
    assert ps.mass.sum() == pytest.approx(AL.rho * math.pi * R**2 * L, rel=1e-6)
    assert ax.mass.sum() == pytest.approx(AL.rho * 4 / 3 * math.pi * R**3, rel=1e-6)


def test_element_bound_is_above_the_assembled_frequency():
    """The element eigenvalue bound used for the step is an upper bound of the
    assembled lumped system's largest frequency (computed densely here), and not a
    loose one (within a factor 2)."""
    m = strip(0.01, 0.002, 6, 2)
    lam, mu = lame(AL.E, AL.nu)
    ne = m.n_elements
    ed = precompute(m.X, m.conn, np.full(ne, AL.rho), False, L)
    w2e = element_omega2(ed, np.full(ne, lam), np.full(ne, mu), False).max()
    from granular.fe_dynamics.elements import element_stiffness

    Ke = element_stiffness(ed, np.full(ne, lam), np.full(ne, mu), False)
    nd = 2 * m.n_nodes
    K = np.zeros((nd, nd))
    M = np.zeros(nd)
    for e in range(ne):
        d = np.ravel(np.column_stack([2 * m.conn[e], 2 * m.conn[e] + 1]))
        K[np.ix_(d, d)] += Ke[e]
        M[d] += np.repeat(ed.mass[e], 2)
    s = 1 / np.sqrt(M)
    w2 = np.linalg.eigvalsh(K * s[:, None] * s[None, :]).max()
    assert w2 <= w2e * (1 + 1e-12)
    assert w2 > 0.5 * w2e


# --- waves ----------------------------------------------------------------------------

@pytest.mark.parametrize("kin, state", [("plane_strain", "plane_strain"),
                                        ("axisymmetric", "rod")])
def test_bar_wave_speed(kin, state):
    """A long-wave pulse in a free bar (a plane-strain strip of half height 1 mm, or a
    rod of radius 1 mm) travels at sqrt(E/(rho(1-nu^2))), or sqrt(E/rho), within 1 %.
    The pulse (Gaussian velocity, sigma = 5 half heights) splits in two; the right-going
    half's peak is timed at two axis nodes 80 mm apart. (Its measured deficit, -0.4 %,
    is the Pochhammer dispersion of that wavelength, about nu^2 (k a)^2 3/4.)"""
    H = 1e-3
    m = strip(0.2, H, 400, 2)
    ch = Chain.build([Body(m, (AL,))], Options(kinematics=kin, wall=False))
    X = ch.X
    v = np.zeros_like(X)
    v[:, 0] = 0.01 * np.exp(-0.5 * ((X[:, 0] + 0.06) / (5 * H)) ** 2)
    ax = np.nonzero(np.abs(X[:, 1]) < 1e-12)[0]
    p1 = ax[np.argmin(np.abs(X[ax, 0] + 0.02))]
    p2 = ax[np.argmin(np.abs(X[ax, 0] - 0.06))]
    c = bar_speed(AL, state)
    r = run(ch, 0.14 / c, n_records=4000, probes=np.array([p1, p2]), v_init=v)
    early = r.t < 0.08 / c  # before the left-going half comes back from the free end
    t1 = _peak_time(r.t[early], r.probe_velocity[early, 0])
    t2 = _peak_time(r.t, r.probe_velocity[:, 1])
    speed = (X[p2, 0] - X[p1, 0]) / (t2 - t1)
    assert speed == pytest.approx(c, rel=0.01)
    assert r.energy_error < 1e-4


# --- contact: exact symmetry ----------------------------------------------------------

def test_identical_pair_equals_body_on_a_rigid_wall():
    """Two identical cylinders meeting at +-V/2 have a flat frictionless mid-plane: each
    is a cylinder hitting a rigid wall at V/2. The two-pass body-body contact (half
    stiffness per pass) and the single-pass wall contact are then the same penalty, so
    the peak forces and their times agree to round-off (1e-9)."""
    m = half_section((R,), 0.0, h_contact=4e-4, grading=0.45)
    o = Options(length=L, wall=False)
    pair = Chain.build([Body(m, (AL,), velocity=0.5), Body(m, (AL,), velocity=-0.5)], o)
    one = Chain.build([Body(m, (AL,), velocity=0.5)], Options(length=L, wall=True))
    dt = min(pair.dt, one.dt)
    t_end = 30e-6
    rp = run(pair, t_end, dt=dt)
    rw = run(one, t_end, dt=dt)
    assert rp.peak_interface[0] > 100.0
    assert rp.peak_interface[0] == pytest.approx(rw.peak_wall[0], rel=1e-9)
    assert rp.t_peak_interface[0] == pytest.approx(rw.t_peak_wall[0], rel=1e-9)


# --- contact: Hertz -------------------------------------------------------------------

def test_sphere_pair_against_hertz():
    """Two aluminium spheres (axisymmetric, R = 9.525 mm), one at 1 m/s: peak force
    within 1 % and contact time within 2 % of Hertz's impact (contact radius 306 um,
    resolved by 36 um segments). Measured: -0.3 % and +0.8 %
    (benchmarks/fe_convergence.md: -0.1 % and +0.2 % on 18 um segments)."""
    m = half_section((R,), 0.0, h_contact=1e-4, grading=0.4)
    ch = Chain.build([Body(m, (AL,), velocity=1.0), Body(m, (AL,))],
                     Options(kinematics="axisymmetric", wall=False))
    M = ch.body_mass(0)
    assert M == pytest.approx(AL.rho * 4 / 3 * math.pi * R**3, rel=1e-5)
    hz = hertz_impact(M, M, R, R, AL, AL, 1.0)
    r = run(ch, 1.15 * hz.duration, n_records=3000, stop_when_separated=True)
    F = r.interface_force[:, 0]
    on = np.nonzero(F > 0)[0]
    assert r.peak_interface[0] == pytest.approx(hz.force, rel=0.01)
    assert r.t[on[-1]] - r.t[on[0]] == pytest.approx(hz.duration, rel=0.02)
    assert r.energy_error < 1e-6


def test_sphere_pair_mesh_trend():
    """Halving the contact element size brings the time of the peak force closer to
    Hertz's t_c / 2 (a mesh that does not resolve the contact radius of 306 um
    against one that does): the cheap end of benchmarks/fe_convergence.md."""
    errs = []
    for h, g in ((4e-4, 0.45), (2e-4, 0.4)):
        m = half_section((R,), 0.0, h_contact=h, grading=g)
        ch = Chain.build([Body(m, (AL,), velocity=1.0), Body(m, (AL,))],
                         Options(kinematics="axisymmetric", wall=False))
        M = ch.body_mass(0)
        hz = hertz_impact(M, M, R, R, AL, AL, 1.0)
        r = run(ch, 0.6 * hz.duration, n_records=500)
        errs.append((abs(r.t_peak_interface[0] / (hz.duration / 2) - 1),
                     abs(r.peak_interface[0] / hz.force - 1)))
    assert errs[1][0] < errs[0][0]
    assert errs[1][1] < 0.02 and errs[0][1] < 0.05


# --- contact: quasi-static limit against the DEM ----------------------------------------

def _dem_flat(Fw: PchipInterpolator, M: float, V: float) -> tuple[float, float]:
    """Peak force [N] and its time [s] of a flat of mass M at V on the static law
    F(w) (the other flat symmetric, the cylinder's centre at rest)."""
    sol = solve_ivp(lambda t, y: [y[1], -Fw(max(y[0], 0.0)) / M], (0, 1.0), [0.0, V],
                    method="DOP853", rtol=1e-10, atol=1e-16, dense_output=True,
                    events=[lambda t, y: y[0] if t > 1e-7 else 1.0])
    te = sol.t_events[0][0]
    tt = np.linspace(0, te, 20001)
    F = Fw(np.maximum(sol.sol(tt)[0], 0.0))
    return float(F.max()), float(tt[np.argmax(F)])


def test_squeeze_quasi_static_against_the_calibrated_dem():
    """The quasi-static limit: a solid cylinder squeezed between two rigid flats of 20
    times its mass at 0.5 m/s each (the calibration's set-up) against the flat on the
    static large-deformation calibration ``mechanics.cylinders.compress``: peak force
    within 3 %, its time within 3 % (measured on this mesh +0.4 %, +1.9 %; on finer
    ones +1.0 %, +1.3 %, benchmarks/fe_convergence.md: the cylinder's own inertia at
    M/m = 20).

    Free identical cylinders have no quasi-static limit (the contact time and the
    cylinder's own modes scale alike, sqrt(m/k), at any speed): that comparison is
    the benchmark's, as a measured difference, not a tolerance."""
    V = 0.5
    sec = tube(AL, 2 * R, L, 1.0)
    cur = compress(sec, np.geomspace(1e-9, 3e-5, 24), nonlinear=True, stresses=False,
                   grading=0.4)
    Fw = PchipInterpolator(np.r_[0.0, cur.w], np.r_[0.0, cur.force])
    m = half_section((R,), 0.0, h_contact=2e-4, grading=0.4)
    o = Options(length=L)
    M = 20.0 * Chain.build([Body(m, (AL,))], o).body_mass(0)
    ch = Chain.build([Body(m, (AL,))], o, flat=Flat(M, V), right_flat=Flat(M, -V))
    F_dem, t_dem = _dem_flat(Fw, M, V)
    r = run(ch, 0.6 * 2 * t_dem, n_records=1000)
    assert r.peak_wall[0] == pytest.approx(F_dem, rel=0.03)
    assert r.t_peak_wall[0] == pytest.approx(t_dem, rel=0.03)
    # both flats feel the same force (the mirror symmetry of the set-up)
    assert r.peak_wall[1] == pytest.approx(r.peak_wall[0], rel=1e-9)


# --- kinematics, energy, options --------------------------------------------------------

def test_small_strain_matches_large_deformation_at_low_speed():
    """At 0.1 m/s the strains and rotations are ~1e-4: small-strain kinematics gives
    the same peak force as total-Lagrangian St. Venant-Kirchhoff within 0.5 %, and
    both close their energy balance within 1e-6."""
    m = half_section((R,), 0.0, h_contact=4e-4, grading=0.45)
    peaks = []
    for large in (True, False):
        ch = Chain.build([Body(m, (AL,), velocity=0.1)],
                         Options(length=L, large_deformation=large))
        r = run(ch, 25e-6, n_records=500)
        peaks.append(r.peak_wall[0])
        assert r.energy_error < 1e-6
    assert peaks[1] == pytest.approx(peaks[0], rel=5e-3)


def test_bulk_viscosity_dissipates_and_balances():
    """ABAQUS's bulk viscosity (b1 = 0.06, b2 = 1.2) takes energy out of the cylinder's
    vibration after it rebounds from a wall at 1 m/s: its work is > 0 (measured 4e-4 of
    the impact energy), the balance KE + SE + CE + W_visc closes within 1e-5 (measured
    1.4e-7): the mechanical energy left is lower than without it by that work within
    1 %, and so is the vibration energy (KE + SE minus the rigid-body KE; the rest of
    the work is taken from the rebound during the contact)."""
    m = half_section((R,), 0.0, h_contact=4e-4, grading=0.45)
    vib, work, mech = {}, {}, {}
    for bv in (False, True):
        ch = Chain.build([Body(m, (AL,), velocity=1.0)],
                         Options(length=L, bulk_viscosity=bv, energy_tolerance=1e-5))
        r = run(ch, 40e-6, n_records=500)
        assert r.peak_wall[0] > 1000.0 and r.wall_force[-1, 0] == 0.0  # rebounded
        v_cm = float(np.sum(ch.mass * r.v[:, 0]) / ch.mass.sum())
        vib[bv] = r.energy[-1, 0] + r.energy[-1, 1] - 0.5 * ch.mass.sum() * v_cm**2
        work[bv] = r.energy[-1, 3]
        mech[bv] = r.energy[-1, 0] + r.energy[-1, 1]
        e0 = r.energy[0, 4]
    assert work[False] == 0.0
    assert 1e-5 < work[True] / e0 < 1e-2
    assert mech[False] - mech[True] == pytest.approx(work[True], rel=0.01)
    assert vib[True] < vib[False]


def test_guide_walls_touch_a_squeezed_tube():
    """A tube (R/t = 5) hitting a wall at 1 m/s ovalises and bulges sideways: lateral
    guides touching it at rest (no clearance) resist the bulge, so the wall force
    peaks higher than without guides, and the energy balances with the guides'
    penalty energy in it (1e-5)."""
    sec = tube(AL, 2 * R, L, 5.0)
    m = half_section((R,), sec.r_void, h_contact=4e-4, grading=0.45)
    peaks = []
    for guide in (None, R):
        ch = Chain.build([Body(m, (AL,), velocity=1.0)], Options(length=L, guide=guide))
        r = run(ch, 60e-6, n_records=500)
        assert r.energy_error < 1e-5
        peaks.append(r.peak_wall[0])
    assert peaks[1] > peaks[0] * 1.2  # measured +73 %


def test_refusals_and_input_errors():
    m = half_section((R,), 0.0, h_contact=4e-4, grading=0.45)
    ch = Chain.build([Body(m, (AL,), velocity=1.0)],
                     Options(length=L, energy_tolerance=1e-15))
    with pytest.raises(RunRefused, match="energy balance"):
        run(ch, 20e-6)
    with pytest.raises(SceneError, match="dt"):
        run(ch, 20e-6, dt=2 * ch.dt)
    with pytest.raises(SceneError, match="options.safety"):
        Chain.build([Body(m, (AL,))], Options(safety=1.5))
    with pytest.raises(SceneError, match="options.kinematics"):
        Chain.build([Body(m, (AL,))], Options(kinematics="3d"))  # type: ignore[arg-type]
    with pytest.raises(SceneError, match="gaps"):
        Chain.build([Body(m, (AL,)), Body(m, (AL,))], gaps=[-1e-3])
    with pytest.raises(SceneError, match="nothing moves"):
        run(Chain.build([Body(m, (AL,))]), 1e-6)
    with pytest.raises(SceneError, match="h_contact"):
        half_section((R,), 0.0, h_contact=R)
    # a contact that grows past the meshed contact surface is refused, not truncated
    short = half_section((R,), 0.0, h_contact=4e-4, grading=0.45, s_contact=1e-3)
    with pytest.raises(RunRefused, match="contact surface"):
        run(Chain.build([Body(short, (AL,), velocity=20.0)], Options(length=L)), 20e-6)


def test_external_striker_with_a_1d_law():
    """An external rigid striker (mass m, 1 m/s) on a free solid cylinder through a
    soft linear law (k_s = 2e6 N/m, 1 % of the cylinder's own stiffness) spread over a
    1 mm patch: the two-mass oscillator's peak force V sqrt(k_s m/2) and its time
    (pi/2) sqrt(m/(2 k_s)) within 1.5 %, the axial momentum conserved to 1e-9 and the
    energy balance (the law's energy is in CE) within 1e-6."""
    from granular.fe_dynamics import Striker

    m = half_section((R,), 0.0, h_contact=4e-4, grading=0.45)
    mc = Chain.build([Body(m, (AL,))], Options(length=L, wall=False)).body_mass(0)
    ks, V = 2e6, 1.0
    st = Striker(mass=mc, velocity=V, approach=(0.0, 1e-3), force=(0.0, ks * 1e-3),
                 patch=1e-3)
    ch = Chain.build([Body(m, (AL,))], Options(length=L, wall=False), striker=st)
    mu_ = mc / 2
    t_pk = 0.5 * math.pi * math.sqrt(mu_ / ks)
    r = run(ch, 1.3 * t_pk, n_records=2000)
    assert r.peak_wall[0] == pytest.approx(V * math.sqrt(ks * mu_), rel=0.015)
    assert r.t_peak_wall[0] == pytest.approx(t_pk, rel=0.015)
    p = mc * V
    p_end = float(np.sum(ch.mass * r.v[:, 0])) + mc * r.wall_velocity[0]
    assert p_end == pytest.approx(p, rel=1e-9)
    assert r.energy_error < 1e-6
    with pytest.raises(SceneError, match="striker.patch"):
        Chain.build([Body(m, (AL,))], Options(length=L, wall=False),
                    striker=Striker(mc, V, (0.0, 1e-3), (0.0, 1.0), patch=1e-9))


def test_hc_chain_runs_and_its_dataset_describes_itself():
    """Chapter 4.1's runner on one tube (R/t = 20) struck at 1 m/s by an equal tube,
    for 20 us: the run passes its energy check, the particle force is the mean of the
    two contact forces, mu(1) = 1, and every variable and coordinate of the dataset has
    CF units and long_name; bad input names its key."""
    from granular.fe_dynamics.ch4 import hc_chain, hc_dataset

    r = hc_chain(n=1, velocity=1.0, duration=20e-6, h_contact=4e-4, grading=0.5)
    assert r.info["energy_error"] < 1e-4
    assert r.contact_force.shape[1] == 2
    np.testing.assert_allclose(r.particle_force[:, 0], r.contact_force.mean(axis=1))
    assert r.mu[0] == 1.0 and r.f_max[0] > 1.0
    ds = hc_dataset(r)
    for name in list(ds.data_vars) + list(ds.coords):
        assert ds[name].attrs.get("units") and ds[name].attrs.get("long_name"), name
    with pytest.raises(SceneError, match="velocity"):
        hc_chain(n=1, velocity=25.0)
    with pytest.raises(SceneError, match="r_over_t"):
        hc_chain(n=1, r_over_t=1.0)

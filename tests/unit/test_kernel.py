"""The velocity-Verlet kernel against closed forms, conservation laws and DOP853."""

import dataclasses
import math

import numpy as np
import pytest
from scipy.special import beta as beta_fn

from granular.base.errors import RunRefused
from granular.core.settings import Numerics, Record
from granular.core.system import System, concatenate
from granular.laws.contact import Law, LinkKind, bonded_spring, power_law
from granular.numerics.integrate import run
from granular.numerics.reference import run_reference
from granular.scene.chains import sphere_chain

R = 0.01
V0 = 0.3


def test_energy_error_below_1e6_at_default_dt(steel):
    # 20 spheres, identical striker, rigid wall: impact, travel, reflection, rebound
    s = sphere_chain(steel, 20, R, V0, wall=True)
    res = run(s, 2.0e-3, Record(fields=()))
    assert res.numerics.safety == Numerics().safety
    assert res.energy_error <= 1e-6
    assert res.stability_margin >= res.numerics.min_stability_margin


def test_momentum_balance_with_wall_impulse(steel):
    s = sphere_chain(steel, 20, R, V0, wall=True)
    res = run(s, 2.0e-3, Record(fields=()))
    # the wave has reflected: the chain now moves backwards, the wall took the impulse
    mob = s.mobile
    p1 = float(np.sum(s.mass[mob] * res.v[mob]))
    assert p1 < 0
    assert res.impulse[-1] > 1.9 * s.mass[0] * V0
    assert res.momentum_error < 1e-12


def _hertz_pair(steel):
    return sphere_chain(steel, 1, R, V0)


def test_two_sphere_impact_matches_hertz(steel):
    # Johnson (1985) sec. 11.4: delta_max = (5 mu v^2 / 4K)^(2/5),
    # t_c = 2 delta_max / v * int_0^1 (1 - x^(5/2))^(-1/2) dx
    s = _hertz_pair(steel)
    mu = s.mass[0] / 2
    K = s.law(0).K
    dmax = (5 * mu * V0**2 / (4 * K)) ** 0.4
    tc = 2 * dmax / V0 * (2 / 5) * beta_fn(2 / 5, 1 / 2)
    res = run(s, 1.5 * tc, Record(fields=("contact_force",)))
    F = res.contact_force[:, 0]
    on = res.time[F > 0]
    assert res.dmax[0] == pytest.approx(dmax, rel=1e-6)
    assert on[-1] - on[0] == pytest.approx(tc, abs=2 * res.dt)
    assert res.peak_force[0] == pytest.approx(K * dmax**1.5, rel=1e-6)
    assert F.min() >= 0.0  # compression only: the spheres separate, no tension
    # equal masses exchange velocities
    assert res.v[0] == pytest.approx(0.0, abs=1e-6 * V0)
    assert res.v[1] == pytest.approx(V0, rel=1e-6)


def test_second_order_convergence_in_peak_force(steel):
    s = sphere_chain(steel, 10, R, V0, wall=True)
    T = 0.6e-3
    link = 8
    ref = run_reference(s, T, links=[link], rtol=1e-12)
    errs = []
    for safety in (50.0, 100.0, 200.0):
        res = run(s, T, Record(links=(link,), bodies=(), fields=()),
                  Numerics(safety=safety, energy_tolerance=1e-3))
        errs.append(abs(res.peak_force[0] / ref.peak_force[0] - 1))
    r1, r2 = errs[0] / errs[1], errs[1] / errs[2]
    assert 3.5 <= r1 <= 4.5, errs
    assert 3.5 <= r2 <= 4.5, errs


def test_verlet_agrees_with_dop853(steel):
    s = sphere_chain(steel, 10, R, V0, wall=True)
    T = 0.6e-3
    ref = run_reference(s, T, rtol=1e-12)
    res = run(s, T, Record(fields=()))
    rel = np.abs(res.peak_force / ref.peak_force - 1)
    assert rel.max() < 2e-6
    assert np.abs(res.peak_force_time - ref.peak_force_time).max() < 1e-3 * T


def test_batch_equals_separate_runs(steel, materials):
    a = sphere_chain(steel, 8, R, V0, wall=True)
    b = sphere_chain(materials["brass_t2"], 5, 0.0075, 0.5)
    dt = 2e-8
    T = 3e-4
    num = Numerics(dt=dt)
    batch, bsl, lsl = concatenate([a, b])
    rb = run(batch, T, Record(fields=("velocity",)), num)
    for sys_, sl in ((a, bsl[0]), (b, bsl[1])):
        r = run(sys_, T, Record(fields=("velocity",)), num)
        np.testing.assert_allclose(rb.velocity[:, sl], r.velocity, rtol=0, atol=1e-15)


def test_gap_delays_first_contact():
    # body 0 moves at 1 m/s toward body 1 across a 0.1 mm gap
    s = System(mass=[1.0, 1.0], u0=[0, 0], v0=[1.0, 0.0], left=[0], right=[1],
               laws=[power_law(1e9, 1.5)], gap=[1e-4], spacing=[0.02])
    res = run(s, 2e-4, Record(fields=("contact_force",)), Numerics(dt=1e-8))
    t_first = res.time[np.argmax(res.contact_force[:, 0] > 0)]
    assert t_first == pytest.approx(1e-4, abs=2e-8)


def test_coulomb_friction_stop_distance_and_stick():
    mu_g = 0.3 * 9.81
    v0 = 0.5
    s = System(mass=[0.1, 0.1], u0=[0, 0], v0=[v0, 0.0], left=[0], right=[1],
               laws=[power_law(1e9, 1.5)], gap=[1.0], spacing=[0.02],
               friction_acc=[mu_g, mu_g], f_ext=[0.0, 0.2 * 0.1 * 9.81])
    res = run(s, 0.3, Record(fields=("velocity", "displacement")), Numerics(dt=1e-5))
    # body 0 slides to rest at v0^2 / (2 mu g) after v0 / (mu g)
    assert res.u[0] == pytest.approx(v0**2 / (2 * mu_g), rel=1e-4)
    t_stop = res.time[np.argmax(res.velocity[:, 0] == 0.0)]
    assert t_stop == pytest.approx(v0 / mu_g, abs=2e-5)
    # body 1 is pushed by 0.2 m g < 0.3 m g: it never moves
    assert np.all(res.displacement[:, 1] == 0.0)
    # the energy removed by friction is booked: the balance still closes
    assert res.energy_error < 1e-9


def test_onsite_damping_is_exponential():
    gamma = 50.0
    s = System(mass=[0.1], u0=[0], v0=[1.0], left=[], right=[], laws=[],
               gap=[], spacing=[], onsite_rate=[gamma])
    res = run(s, 0.05, Record(fields=("velocity",)), Numerics(dt=1e-5))
    np.testing.assert_allclose(res.velocity[:, 0], np.exp(-gamma * res.time), rtol=1e-12)
    assert res.energy_error < 1e-12


def test_precompressed_chain_stays_in_equilibrium(materials):
    from granular.scene import build_scene

    sc = build_scene({
        "particles": [{"shape": "sphere", "material": "steel_t2", "diameter": 0.02,
                       "count": 10}],
        "striker": {"material": "steel_t2", "diameter": 0.02, "velocity": 1e-9},
        "end": {"type": "wall"}, "precompression": 5.0, "duration": 1e-4,
        "record": {"series": ["contact_force"]},
    }, materials)
    res = run(sc.system, sc.duration, sc.record, sc.numerics)
    F = res.contact_force[:, 1:]  # contacts 1..N carry F0; contact 0 is the striker
    np.testing.assert_allclose(F, 5.0, rtol=1e-6)


def test_unstable_step_is_refused(steel):
    s = sphere_chain(steel, 10, R, V0, wall=True)
    with pytest.raises(RunRefused, match="stability margin|non-finite|energy error"):
        run(s, 5e-4, Record(fields=()), Numerics(dt=2e-5))
    with pytest.raises(RunRefused, match="stability margin"):
        run(s, 5e-4, Record(fields=()), Numerics(safety=2.0, energy_tolerance=0.5))
    with pytest.raises(RunRefused, match="energy error"):
        run(s, 5e-4, Record(fields=()), Numerics(energy_tolerance=1e-12, refinements=0))


def test_step_is_refined_until_the_energy_tolerance_is_met(steel):
    # softening contacts (n < 1) are stiffest at first touch: with n = 0.8 the default
    # step misses 1e-6 (measured 1.4e-6) and is refined from the measured error
    s = sphere_chain(steel, 20, R, V0, wall=True, exponent=0.8)
    first = run(s, 1.5e-3, Record(fields=()), check=False)
    assert first.energy_error > 1e-6
    res = run(s, 1.5e-3, Record(fields=()))
    assert res.refinements >= 1
    assert res.energy_error <= 1e-6
    assert res.dt < first.dt


def test_never_closed_soft_contact_does_not_block_the_run(steel):
    # n < 1 with a gap that never closes within the run: no stiffness, no refusal
    s = sphere_chain(steel, 10, R, V0, wall=True, exponent=0.8)
    s.gap[7] = 1e-3
    res = run(s, 2e-4, Record(fields=()))
    assert res.dmax[8] <= 0 and res.stability_margin > 5


def test_energy_error_is_relative_to_the_dynamic_energy(materials):
    # a strongly precompressed chain stores far more static than impact energy; the
    # error must be measured against what moves, not diluted by the stored energy
    from granular.scene import build_scene

    base = {"particles": [{"shape": "sphere", "material": "steel_t2", "diameter": 0.02,
                           "count": 20}],
            "striker": {"material": "steel_t2", "diameter": 0.02, "velocity": 0.01},
            "end": {"type": "wall"}, "duration": 1e-3, "numerics": {"safety": 40}}
    errs = []
    for F0 in (0.0, 100.0):
        sc = build_scene({**base, "precompression": F0}, materials)
        errs.append(run(sc.system, sc.duration, Record(fields=()), sc.numerics,
                        check=False).energy_error)
    # precompression stiffens the contacts, so the error changes, but it stays of the
    # order of the unprecompressed one instead of falling by |PE0|/KE0 ~ 3e3
    assert errs[1] > 1e-2 * errs[0]


@pytest.mark.parametrize("n", [10 / 9, 2.5, 1.25])
def test_other_exponents_conserve_energy_at_default_dt(steel, n):
    # K chosen so that the force at 1 um overlap equals the Hertz force there
    s = sphere_chain(steel, 20, R, V0, wall=True, exponent=n)
    assert s.kind[0] == (LinkKind.PALMGREN if n == 10 / 9 else LinkKind.POWER)
    res = run(s, 1.5e-3, Record(fields=()))
    assert res.energy_error <= 1e-6
    assert res.momentum_error < 1e-12


def _bond_pair(v0=1.0, k=1.0e6, m=0.1):
    """Two masses joined by a linear bond: relative motion x = (v0/w) sin(w t)."""
    return System(mass=[m, m], u0=[0, 0], v0=[v0, 0.0], left=[0], right=[1],
                  laws=[bonded_spring(k)], gap=[0.0], spacing=[0.02])


@pytest.mark.parametrize("order,ratio", [(2, 4.0), (4, 16.0)])
def test_convergence_order_on_a_harmonic_bond(order, ratio):
    s = _bond_pair()
    w = math.sqrt(2 * 1e6 / 0.1)
    T = 5.3 * 2 * math.pi / w
    errs = []
    for dt in (2e-5, 1e-5, 5e-6):
        res = run(s, T, Record(fields=("displacement",)),
                  Numerics(dt=dt, order=order, energy_tolerance=1e-2))
        x = res.u[0] - res.u[1]
        errs.append(abs(x - math.sin(w * res.nsteps * res.dt) / w))
    assert errs[0] / errs[1] == pytest.approx(ratio, rel=0.1), errs
    assert errs[1] / errs[2] == pytest.approx(ratio, rel=0.1), errs


def test_order4_refuses_dissipation(steel):
    s = sphere_chain(steel, 5, R, V0, onsite_rate=np.zeros(6))
    with pytest.raises(ValueError, match="conservative"):
        run(s, 1e-4, Record(fields=()), Numerics(order=4))


def test_order4_conserves_energy_and_momentum_on_hertz_chain(steel):
    # Hertz contacts are only C1 at opening and closing: there the composition's energy
    # error converges at about second order (measured: 4.5e-6, 1.1e-6, 1.8e-7 at
    # safety 20, 40, 80), so it needs a finer step than on a smooth bond
    s = sphere_chain(steel, 20, R, V0, wall=True)
    res = run(s, 2.0e-3, Record(fields=()), Numerics(order=4, safety=80))
    assert res.energy_error <= 1e-6
    assert res.momentum_error < 1e-12


def test_chain_layout_matches_general_scatter(steel):
    from granular.numerics import kernel

    s = sphere_chain(steel, 100, R, V0, wall=True)
    # mixed kinds take the called chain loop
    s = s.with_laws([power_law(s.law(l).K, 1.5 + 1e-9 * (l % 3 == 0))
                     for l in range(s.n_links)])
    assert kernel.link_layout(s.left, s.right, s.kind, s.n_bodies) == kernel.CHAIN
    rng = np.random.default_rng(3)
    u = rng.normal(0, 1e-6, s.n_bodies)
    v = rng.normal(0, 1e-2, s.n_bodies)
    out = []
    for layout in (kernel.GENERAL, kernel.CHAIN):
        F, f, fd = np.zeros(s.n_links), np.zeros(s.n_bodies), np.zeros(s.n_bodies)
        dm = np.full(s.n_links, -np.inf)
        args = (u, v, kernel.Bodies(*[np.zeros(s.n_bodies)] * 5), s.links(), False, False,
                F, f, fd, dm, True)
        if layout == kernel.GENERAL:
            kernel.link_forces(*args)
        else:
            kernel.chain_forces(*args)
        out.append((F, f, dm))
    (F0, f0, d0), (F1, f1, d1) = out
    # the chain loop evaluates the power law in its SIMD form (granular.laws.fastpow),
    # the scatter with libm's exp(n log d): link forces agree to round-off (measured
    # 2.6e-15, the libm form's own error being up to 7e-15), body forces, differences
    # of neighbouring link forces, to round-off of the link forces (measured 1.8e-13 N,
    # 1.8e-15 of the largest link force)
    np.testing.assert_allclose(F1, F0, rtol=1e-14, atol=1e-300)
    np.testing.assert_allclose(f1, f0, rtol=0, atol=1e-14 * float(np.max(np.abs(F0))))
    np.testing.assert_array_equal(d1, d0)


@pytest.mark.parametrize("extra", [{}, {"dashpot": np.full(31, 50.0)},
                                   {"f_ext": np.full(32, 0.3)}])
def test_three_force_layouts_integrate_alike(steel, extra):
    """The written-out all-Hertz loop, the called chain loop and the general scatter
    give the same run (same physics, different loop shapes: round-off only)."""
    from granular.numerics import kernel

    base = sphere_chain(steel, 30, R, V0, wall=True, **extra)
    mixed = sphere_chain(steel, 30, R, V0, wall=True, **extra)
    # link 5 as a general power law with n = 1.5: the same force through the dispatch
    mixed = mixed.with_laws([power_law(mixed.law(l).K, 1.5) if l != 5 else
                             Law("power", (mixed.law(l).K, 1.5)) for l in range(31)])
    assert mixed.kind[5] == LinkKind.POWER and mixed.kind[4] == LinkKind.HERTZ
    batch, bsl, _ = concatenate([base, sphere_chain(steel, 2, R, 0.0)])
    assert kernel.link_layout(base.left, base.right, base.kind, base.n_bodies) == \
        kernel.CHAIN_HERTZ
    assert kernel.link_layout(batch.left, batch.right, batch.kind, batch.n_bodies) == \
        kernel.GENERAL
    num = Numerics(dt=2e-8, energy_tolerance=1.0)
    rec = Record(fields=("velocity",))
    vs = [run(base, 2e-4, rec, num).velocity, run(mixed, 2e-4, rec, num).velocity,
          run(batch, 2e-4, rec, num).velocity[:, bsl[0]]]
    for other in vs[1:]:
        np.testing.assert_allclose(other, vs[0], rtol=0, atol=1e-13)


def test_chain_dashpot_matches_the_general_scatter(steel):
    """The plain chain's dashpot passes (the prediction formed inside one pass, the
    dashpot at a velocity as one pass over the bodies) against the general layout's
    scatter, for both chain layouts: the same sums in the same order (measured: the
    all-Hertz chain bitwise equal; with link 5 a general power law, whose chain loop
    takes the SIMD power, velocities within 6.9e-18 m/s of 0.3, dissipated work
    equal)."""
    from granular.numerics import kernel

    for n, mixed, ext in ((80, False, False), (80, True, False), (80, False, True),
                          (80, True, True)):
        s = sphere_chain(steel, n, R, V0, wall=True, dashpot=np.linspace(5.0, 60.0, n + 1))
        if mixed:  # a general power law on link 5: the called chain loop
            s = s.with_laws([power_law(s.law(l).K, 1.5) if l != 5 else
                             Law("power", (s.law(l).K, 1.5)) for l in range(s.n_links)])
        if ext:  # a constant force on every body, added in the gather's pass
            s = dataclasses.replace(s, f_ext=np.linspace(0.0, 2.0, s.n_bodies))
        layout = kernel.link_layout(s.left, s.right, s.kind, s.n_bodies)
        assert layout == (kernel.CHAIN if mixed else kernel.CHAIN_HERTZ)
        # the same chain beside a free two-sphere chain: the general layout
        batch, bsl, _ = concatenate([s, sphere_chain(steel, 2, R, 0.0)])
        assert kernel.link_layout(batch.left, batch.right, batch.kind, batch.n_bodies) == \
            kernel.GENERAL
        num = Numerics(dt=2e-8, energy_tolerance=1.0)
        rec = Record(fields=("velocity",))
        a = run(s, 2e-4, rec, num)
        b = run(batch, 2e-4, rec, num)
        np.testing.assert_allclose(a.velocity, b.velocity[:, bsl[0]], rtol=0, atol=1e-13)
        np.testing.assert_allclose(a.impulse, b.impulse[bsl[0]], rtol=1e-12, atol=1e-300)
        np.testing.assert_allclose(a.energy[:, 3], b.member_energy[:, 0, 3], rtol=1e-12,
                                   atol=1e-300)


def _end_velocity_errors(s, T, safeties):
    ref = run_reference(s, T, rtol=1e-12, t_eval=np.array([T]))
    v_ref = ref.sol.y[s.n_bodies:, -1]
    num = [Numerics(safety=saf, energy_tolerance=1.0) for saf in safeties]  # no refinement
    return [float(np.abs(run(s, T, Record(fields=()), nm).v - v_ref).max())
            for nm in num]


def test_onsite_damping_is_second_order(steel):
    s = sphere_chain(steel, 12, R, V0, wall=True, onsite_rate=np.full(14, 300.0))
    e = _end_velocity_errors(s, 0.5e-3, (50, 100, 200))
    assert e[0] / e[1] == pytest.approx(4.0, rel=0.1), e
    assert e[1] / e[2] == pytest.approx(4.0, rel=0.1), e


def test_dashpot_on_a_bond_is_second_order():
    # a smooth viscous force: the predicted closing-velocity dashpot keeps order 2
    m, k, c = 0.1, 1e6, 20.0
    s = System(mass=[m, m], u0=[0, 0], v0=[1.0, 0.0], left=[0], right=[1],
               laws=[bonded_spring(k)], gap=[0.0], spacing=[0.02],
               dashpot=[c])
    mu = m / 2
    w0 = math.sqrt(k / mu)
    z = c / (2 * math.sqrt(k * mu))
    wd = w0 * math.sqrt(1 - z**2)
    errs = []
    for dt in (2e-5, 1e-5, 5e-6):
        r = run(s, 3e-3, Record(fields=()), Numerics(dt=dt, energy_tolerance=1.0))
        t = r.nsteps * r.dt
        errs.append(abs(r.u[0] - r.u[1] - math.exp(-z * w0 * t) * math.sin(wd * t) / wd))
    assert errs[0] / errs[1] == pytest.approx(4.0, rel=0.05), errs
    assert errs[1] / errs[2] == pytest.approx(4.0, rel=0.05), errs


def test_contact_dashpot_is_first_order_at_the_switch_on(steel):
    # the Eq. 14 dashpot acts only while a contact is closed, so its force jumps by
    # c (v_l - v_r) when a contact closes: a fixed step is first order across the jump
    # (docs/numerics.md). This pins that known limitation: halving dt halves the error.
    s = sphere_chain(steel, 12, R, V0, wall=True, dashpot=np.full(13, 300.0))
    e = _end_velocity_errors(s, 0.5e-3, (100, 200, 400))
    assert e[0] / e[1] == pytest.approx(2.0, rel=0.1), e
    assert e[1] / e[2] == pytest.approx(2.0, rel=0.1), e


def test_constant_external_force_gives_exact_free_fall():
    # Verlet integrates a constant force exactly: u = g t^2 / 2, energy conserved
    g = 9.81
    s = System(mass=[0.2], u0=[0.0], v0=[0.0], left=[], right=[], laws=[],
               gap=[], spacing=[], f_ext=[0.2 * g])
    res = run(s, 0.1, Record(fields=("displacement", "velocity")), Numerics(dt=1e-4))
    np.testing.assert_allclose(res.displacement[:, 0], 0.5 * g * res.time**2, rtol=1e-12,
                               atol=1e-15)
    np.testing.assert_allclose(res.velocity[:, 0], g * res.time, rtol=1e-12, atol=1e-15)
    assert res.energy_error < 1e-12
    assert res.momentum_error < 1e-12


def test_a_record_interval_below_the_step_is_refused(steel):
    from granular.base.errors import SceneError

    s = sphere_chain(steel, 5, R, V0, wall=True)
    with pytest.raises(SceneError, match="record.interval: 1e-15 s is shorter than the time"):
        run(s, 1e-4, Record(fields=("velocity",), interval=1e-15))


def test_a_time_step_that_underflows_is_refused():
    from granular.laws.contact import power_law
    from granular.numerics.integrate import choose_dt

    s = System(mass=[1e-30, 1e-30], u0=[0, 0], v0=[1e4, 0.0], left=[0], right=[1],
               laws=[power_law(1e300, 1.0)], gap=[0.0], spacing=[0.02])
    with pytest.raises(RunRefused, match="time step underflows"):
        choose_dt(s, 1e-3, Numerics())

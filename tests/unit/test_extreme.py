"""Stiff and extreme cases (issue 12): each runs within its stated energy error and
converges in dt, or is refused with a clear message; never NaN or silent garbage.

"Converges in dt": halving the step changes every observed peak force and its time by
at most :data:`DT_TOL` relative (with Verlet's order 2 that bounds the default step's
own error by 4/3 of it). The energy error is the run's own check (<= 1e-6).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from granular.base.errors import RunRefused
from granular.base.materials import load_materials
from granular.core.settings import Numerics, Record
from granular.core.system import System
from granular.laws.contact import Law, hertz_sphere_sphere
from granular.numerics.integrate import run
from granular.scene import build_scene

DT_TOL = 1e-6
STEEL = {"E": 200.0e9, "rho": 7927.5, "nu": 0.28}


def _chain(count: int = 20, velocity: float = 0.3, duration: float = 0.9e-3, **kw) -> dict:
    sc = {"name": "extreme",
          "particles": [{"shape": "sphere", "material": "steel_t2", "diameter": 0.02,
                         "count": count}],
          "striker": {"shape": "sphere", "material": "steel_t2", "diameter": 0.02,
                      "velocity": velocity},
          "end": {"type": "wall", "material": "rigid"}, "duration": duration}
    sc.update(kw)
    return sc


def _converged(scene: dict, links: list[int]):
    """Run a scene at its default numerics and at half the step; assert the checks,
    finiteness and dt convergence of the peaks at ``links``; return both runs."""
    sc = build_scene(scene)
    rec = Record(links=tuple(links), bodies=(), fields=())
    r = run(sc.system, sc.duration, rec, sc.numerics)
    assert r.energy_error <= 1e-6 and r.stability_margin >= 5
    half = Numerics(dt=r.dt / 2, energy_tolerance=1e-6)
    r2 = run(sc.system, sc.duration, rec, half)
    for x in (r.peak_force, r.peak_force_time, r2.peak_force, r.u, r.v):
        assert np.all(np.isfinite(x))
    assert np.all(r.peak_force > 0) and np.all(r.peak_force_time < 0.99 * sc.duration), \
        "every observed contact must see its pulse within the run"
    np.testing.assert_allclose(r.peak_force, r2.peak_force, rtol=DT_TOL, atol=0)
    np.testing.assert_allclose(r.peak_force_time, r2.peak_force_time, rtol=DT_TOL, atol=0)
    return r, r2


def test_modulus_ratio_1e5_in_one_chain():
    soft = {**STEEL, "E": STEEL["E"] / 1e5}
    sc = _chain(particles=[
        {"shape": "sphere", "material": "steel_t2", "diameter": 0.02, "count": 5},
        {"shape": "sphere", "material": soft, "diameter": 0.02, "count": 5}], duration=0.025)
    # the soft part is slow (about 4 ms per particle): contacts 8 and 10 (the wall)
    # peak at 15 and 23 ms, while the stiff part sets the step (about 390 000 steps)
    r, _ = _converged(sc, [2, 5, 8, 10])
    assert r.nsteps > 300_000


@pytest.mark.parametrize("v", [1e-4, 1e-2, 1.0, 20.0])
def test_impact_velocities_1e_4_to_20_m_s(v):
    # a Hertz chain has no velocity scale: with t ~ v^(-1/5) the peak force scales
    # exactly as v^(6/5) (and the a-priori step with it), so the scaled peaks of every
    # velocity are those of 0.3 m/s to round-off
    T = 0.9e-3 * (0.3 / v) ** 0.2
    r, _ = _converged(_chain(velocity=v, duration=T), [5, 15])
    ref = run(build_scene(_chain()).system, 0.9e-3, Record(links=(5, 15), bodies=(), fields=()))
    np.testing.assert_allclose(r.peak_force / v**1.2, ref.peak_force / 0.3**1.2, rtol=1e-9)
    np.testing.assert_allclose(r.peak_force_time * (v / 0.3) ** 0.2, ref.peak_force_time,
                               rtol=1e-9)


@pytest.mark.parametrize("n, k, duration", [(1.001, 1.0e8, 3e-3), (0.9, 1.0e8, 3e-3),
                                            (3.0, 1.0e17, 3e-3)])
def test_contact_exponents(n, k, duration):
    law = {"k": k, "n": n}
    sc = _chain(duration=duration)
    sc["particles"][0]["contact"] = dict(law)
    sc["striker"]["contact"] = dict(law)
    sc["end"] = {"type": "free"}
    r, _ = _converged(sc, [5, 15])
    if n < 1:
        # softening: stiffest at first touch; the a-priori step misses the tolerance
        # and is refined once (the dataset would say so)
        assert r.refinements >= 1


def test_ten_thousand_particles():
    r, _ = _converged(_chain(count=10_000, duration=0.8e-3), [5, 15])
    assert r.system.n_bodies == 10_002


@pytest.mark.parametrize("factor", [1000.0, 1e-3])
def test_striker_1000_times_heavier_and_lighter(factor):
    m = 7927.5 * 4.0 / 3.0 * math.pi * 0.01**3
    sc = _chain(duration=1.5e-3 if factor > 1 else 0.9e-3)
    sc["striker"]["mass"] = m * factor
    links = [0, 5, 15] if factor > 1 else [0, 1, 3]
    r, _ = _converged(sc, links)
    if factor < 1:
        assert r.refinements >= 1  # very light strikers: the step is refined


def test_gap_larger_than_the_particle():
    # 30 mm gap after particle 5 (particles are 20 mm): particle 6 flies across it
    v = 1.0
    sc = _chain(velocity=v, duration=0.06, gaps=[{"after": 5, "size": 0.03}])
    r, _ = _converged(sc, [4, 5, 6])
    # the pulse beyond the gap comes after the gap's crossing time at the launch speed
    assert r.peak_force_time[2] > 0.03 / v


def _linear_modes_system(N: int, d0: float, amp: float, p: int) -> tuple[System, float]:
    """N steel spheres between two rigid walls, every Hertz contact at the static
    approach d0 [m] (equal laws: the compressed chain is in equilibrium), started in
    linear mode p (velocity amplitude ``amp`` [m/s]). Returns the system and the mode's
    angular frequency [rad/s] of the linearized chain."""
    steel = load_materials()["steel_t2"]
    R = 0.01
    law = hertz_sphere_sphere(steel, R, steel, R)
    K = law.params[0]
    m = steel.rho * 4.0 / 3.0 * math.pi * R**3
    B = N + 2
    mass = np.full(B, m)
    mass[0] = mass[-1] = np.inf
    u0 = (N + 1 - np.arange(B)) * d0
    u0[-1] = 0.0
    i = np.arange(B)
    v0 = amp * np.sin(p * math.pi * i / (N + 1))
    v0[0] = v0[-1] = 0.0
    s = System(mass=mass, u0=u0, v0=v0, left=np.arange(B - 1), right=np.arange(1, B),
               gap=np.zeros(B - 1), spacing=np.full(B - 1, 2 * R),
               laws=[Law("hertz", (K,))] * (B - 1))
    k_lin = 1.5 * K * math.sqrt(d0)
    w = 2.0 * math.sqrt(k_lin / m) * math.sin(p * math.pi / (2 * (N + 1)))
    return s, w


@pytest.mark.parametrize("p", [1, 10, 20])
def test_precompression_far_above_the_dynamic_overlap_follows_the_linear_dispersion(p):
    # static approach 1e-5 m; the mode's dynamic approach about 1e-9 m: the chain is
    # linear to ~1e-4 (frequency shifts of second order, ~1e-8) and each mode
    # oscillates at the frequency of the linear chain's dispersion relation
    # w = 2 sqrt(k/m) sin(q a / 2), q a = p pi / (N + 1)
    N = 20
    s, w = _linear_modes_system(N, 1e-5, 1e-4, p)
    periods = 6
    T = periods * 2 * math.pi / w
    r = run(s, T, Record(links=(), bodies=None, fields=("velocity",)))
    assert r.energy_error <= 1e-6
    # modal velocity (projection on the mode shape: the harmonics the weak nonlinearity
    # makes project on other modes), its upward zero crossings linearly interpolated
    phi = np.sin(p * math.pi * np.arange(N + 2) / (N + 1))
    x = r.velocity @ phi
    t = r.time
    k = np.flatnonzero((x[:-1] < 0) & (x[1:] >= 0))
    assert k.size == periods
    tc = t[k] - x[k] * (t[k + 1] - t[k]) / (x[k + 1] - x[k])
    w_meas = 2 * math.pi / np.mean(np.diff(tc))
    # Verlet's own dispersion: sin(w~ dt / 2) = w dt / 2 (a shift of (w dt)^2/24)
    w_verlet = 2.0 / r.dt * math.asin(w * r.dt / 2.0)
    assert w_meas == pytest.approx(w, rel=1e-6)  # measured: 2e-9 (p=1) to 6e-7 (p=20)
    assert w_meas == pytest.approx(w_verlet, rel=1e-8)  # measured: <= 1.5e-9


def test_a_contact_that_chatters():
    # one steel sphere bouncing between two rigid walls 1 mm beyond its reach on each
    # side: one open/close cycle of a Hertz contact per bounce, 201 bounces
    steel = load_materials()["steel_t2"]
    R = 0.01
    K = 4.0 / 3.0 * steel.E / (1 - steel.nu**2) * math.sqrt(R)
    m = steel.rho * 4.0 / 3.0 * math.pi * R**3
    v0, g = 1.0, 1e-3
    s = System(mass=np.array([np.inf, m, np.inf]), u0=np.zeros(3),
               v0=np.array([0.0, v0, 0.0]), left=np.array([0, 1]), right=np.array([1, 2]),
               gap=np.array([g, g]), spacing=np.array([R, R]),
               laws=[Law("hertz", (K,)), Law("hertz", (K,))])
    # Hertz impact on a rigid flat: contact time 3.2145 (m^2 / (K^2 v))^(1/5)
    tc = 3.2145 * (m**2 / (K**2 * v0)) ** 0.2
    period = 2 * (2 * g / v0) + 2 * tc
    T = 100.25 * period
    r = run(s, T, Record(links=(0, 1), bodies=(1,), fields=("contact_force", "velocity")))
    assert r.energy_error <= 1e-6
    F = r.contact_force
    closings = int(np.sum((F[1:] > 0) & (F[:-1] == 0)))
    # first bounce a quarter period in, then one every half period: 1 + 200 in 100.25
    assert closings == 201
    # elastic: the speed between bounces is v0 again
    free = (F[:, 0] == 0) & (F[:, 1] == 0)
    assert np.max(np.abs(np.abs(r.velocity[free, 0]) - v0)) < 1e-6 * v0
    # the bounce period from the analytic contact time (3.2145 is rounded to 5 digits)
    vel = r.velocity[:, 0]
    up = np.flatnonzero((vel[:-1] < 0) & (vel[1:] >= 0))
    assert np.mean(np.diff(r.time[up])) == pytest.approx(period, rel=1e-4)


def test_a_motion_below_the_round_off_of_the_static_energy_is_refused_with_the_reason():
    # the same chain moving 100 times slower: its dynamic energy (1.7e-14 J) is below
    # the round-off of the static stored energy (2.7e-2 J, eps x that = 6e-18 J per
    # sum): refining the step cannot meet 1e-6, and the message says why
    s, _ = _linear_modes_system(20, 1e-5, 1e-6, 1)
    with pytest.raises(RunRefused, match="round-off of the stored energy"):
        run(s, 1e-3, Record(links=(), bodies=(5,), fields=()))


def test_an_impossible_step_is_refused_with_a_message():
    # a striker at 1e300 m/s: the step underflows; refused before any work, no NaN
    s = build_scene(_chain()).system
    v0 = s.v0.copy()
    v0[0] = 1e300
    with pytest.raises(RunRefused, match="underflows|max_steps|non-finite"):
        run(s.with_initial(v0=v0), 1e-3, Record(links=(5,), bodies=(), fields=()))

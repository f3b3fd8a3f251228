"""The law registry and the two kinds that prove it: the tabulated monotone law and the
elastic-plastic spring (issue: one law mechanism for every link)."""

from __future__ import annotations

import math
import os
import subprocess
import sys
import textwrap

import numpy as np
import pytest
from scipy.interpolate import PchipInterpolator

from granular.core.settings import Numerics, Record
from granular.core.system import System
from granular.laws import registry
from granular.laws.contact import Law, LinkKind, elastoplastic, power_law, tabulated
from granular.numerics import links
from granular.numerics.integrate import run
from granular.numerics.reference import run_reference

R = 0.01
K_HZ = 1.0e10  # N/m^1.5


def _hertz_table(m: int, d_max: float = 2e-5) -> Law:
    d = np.concatenate([[0.0], np.geomspace(d_max * 1e-4, d_max, m - 1)])
    return tabulated(d, K_HZ * d**1.5)


# ------------------------------------------------------------------------- registry
def test_kind_codes_come_from_the_registry():
    names = [k.name for k in registry.kinds()]
    assert names[:6] == ["power", "hertz", "palmgren", "bond", "tabulated", "elastoplastic"]
    assert [LinkKind.POWER, LinkKind.HERTZ, LinkKind.BOND] == [
        names.index("power"), names.index("hertz"), names.index("bond")]
    # the generated dispatch has one branch per kind for each declared function
    src = links.dispatch().source
    for i in range(len(names)):
        assert f"kind == {i}:" in src


def test_every_kind_is_monotone_and_its_energy_is_the_integral_of_its_force():
    laws = [power_law(3e9, 1.7), power_law(2e9, 1.5), power_law(1e9, 10 / 9),
            power_law(5e8, 0.8), Law("bond", (2e6,)), _hertz_table(30),
            elastoplastic(1e6, 50.0, 80.0, 2e5)]
    from scipy.integrate import quad

    for law in laws:
        d = np.linspace(-1e-6 if law.bonded else 0.0, 3e-5, 4001)
        F = np.array([law.force(x) for x in d])
        assert np.all(np.diff(F) >= -1e-9 * np.abs(F).max()), law.kind
        lo = d[0]
        for x in np.linspace(lo, 3e-5, 7)[1:]:
            pts = [p for p in (0.0, 5e-5, 8e-5) if lo < p < x]  # kinks of the yield
            w = quad(law.force, lo, x, points=pts or None, epsabs=0, epsrel=1e-10,
                     limit=200)[0]
            assert law.energy(x) - law.energy(lo) == pytest.approx(w, rel=1e-8), law.kind


# ------------------------------------------------------------------------ tabulated
def test_tabulated_law_is_scipy_pchip_with_its_exact_integral_and_derivative():
    law = _hertz_table(25)
    P = np.array(law.params)
    m = int(P[0])
    x, y = P[1:1 + m], P[1 + m:1 + 2 * m]
    ref = PchipInterpolator(x, y)
    q = np.linspace(0.0, x[-1], 997)
    np.testing.assert_allclose([law.force(t) for t in q], ref(q), rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose([law.energy(t) for t in q], ref.antiderivative()(q),
                               rtol=1e-11, atol=1e-18)
    # the time-step stiffness bounds the slope of the interpolant up to d
    dq = ref.derivative()(q)
    kt = np.array([law.tangent_stiffness(t) for t in q])
    assert np.all(kt >= np.maximum.accumulate(dq) * (1 - 1e-12))
    # inverses
    for F in (1.0, 50.0, float(y[-1]) * 0.7, float(y[-1]) * 2.0):
        assert law.force(law.overlap_for_force(F)) == pytest.approx(F, rel=1e-9)
    for e in (1e-9, law.energy(x[-1]) * 0.3, law.energy(x[-1]) * 3.0):
        assert law.energy(law.overlap_for_energy(e)) == pytest.approx(e, rel=1e-9)
    assert law.valid_approach == x[-1]


def test_tabulated_law_against_its_closed_form_when_it_samples_hertz():
    """A table through 200 points of F = K d^(3/2) is the Hertz law to 5e-6, and an
    impact chain with it reproduces the closed-form chain's peak forces to 5e-6."""
    law = _hertz_table(200)
    hz = power_law(K_HZ, 1.5)
    d = np.geomspace(1e-8, 2e-5, 500)
    rel = np.abs(np.array([law.force(x) / hz.force(x) - 1 for x in d]))
    assert rel.max() < 5e-6
    base = System(mass=np.r_[np.full(11, 0.03), np.inf], u0=np.zeros(12),
                  v0=np.r_[0.3, np.zeros(11)], left=np.arange(11), right=np.arange(1, 12),
                  gap=np.zeros(11), spacing=np.full(11, 2 * R), laws=[hz] * 11)
    tab = base.with_laws([law] * 11)
    rec = Record(links=(2, 5, 9), bodies=(), fields=())
    a = run(base, 6e-4, rec)
    b = run(tab, 6e-4, rec)
    np.testing.assert_allclose(b.peak_force, a.peak_force, rtol=5e-6)
    assert b.energy_error < 1e-6 and b.beyond_range.size == 0
    # the reference path takes stateless kinds: DOP853 agrees with Verlet on the table
    ref = run_reference(tab, 6e-4, links=[2, 5, 9], rtol=1e-11)
    np.testing.assert_allclose(b.peak_force, ref.peak_force, rtol=5e-6)


def test_run_records_links_beyond_the_calibrated_range():
    law = _hertz_table(40, d_max=1e-6)  # the impact reaches a few um
    s = System(mass=[0.03, np.inf], u0=[0, 0], v0=[0.3, 0.0], left=[0], right=[1],
               gap=[0.0], spacing=[R], laws=[law])
    res = run(s, 2e-4, Record(fields=()))
    assert res.dmax[0] > 1e-6
    assert list(res.beyond_range) == [0]
    assert res.energy_error < 1e-6  # linear extrapolation keeps the law consistent


@pytest.mark.parametrize("bad", [
    ([0.0, 1.0], [0.0]), ([1e-6, 2e-6], [0.0, 1.0]), ([0.0, 1e-6], [1.0, 2.0]),
    ([0.0, 2e-6, 1e-6], [0.0, 1.0, 2.0]), ([0.0, 1e-6, 2e-6], [0.0, 2.0, 1.0]),
    ([0.0, np.nan], [0.0, 1.0])])
def test_tabulated_law_rejects_bad_tables(bad):
    with pytest.raises(ValueError, match="tabulated law"):
        tabulated(*bad)


# --------------------------------------------------------------------- elastoplastic
M_EP, K_EP, FY = 0.1, 1.0e6, 50.0


def _ep_oscillator(v0: float, law: Law) -> System:
    """A mass on an elastic-plastic bond to a fixed wall."""
    return System(mass=[M_EP, np.inf], u0=[0, 0], v0=[v0, 0.0], left=[0], right=[1],
                  gap=[0.0], spacing=[0.02], laws=[law])


def test_elastoplastic_residual_deformation_and_dissipation_match_closed_form():
    # perfectly plastic (k_h = 0), tension yield above what the rebound reaches: the
    # spring yields once, at constant force F_y, until the mass stops; the plastic
    # deformation left is (m v^2/2 - F_y^2/2k) / F_y and F_y times it is dissipated
    v0 = 1.0
    res = run(_ep_oscillator(v0, elastoplastic(K_EP, FY, 80.0, 0.0)), 0.01,
              Record(fields=()), Numerics(dt=5e-7))
    dp = (0.5 * M_EP * v0**2 - FY**2 / (2 * K_EP)) / FY
    assert res.state[0, 0] == pytest.approx(dp, rel=2e-6)
    assert res.energy[-1, 3] == pytest.approx(FY * dp, rel=2e-6)
    assert res.energy_error < 1e-6


def test_elastoplastic_chain_closes_its_energy_balance_over_several_cycles():
    """Five masses on hardening elastic-plastic bonds between two walls: the bonds
    yield in compression and tension again and again as the wave bounces; input =
    kinetic + stored + dissipated holds to 1e-6 at the default step."""
    n = 5
    law = elastoplastic(K_EP, FY, 40.0, 1e5)
    mass = np.r_[np.inf, np.full(n, M_EP), np.inf]
    v0 = np.r_[0.0, 1.5, np.zeros(n - 1), 0.0]
    s = System(mass=mass, u0=np.zeros(n + 2), v0=v0, left=np.arange(n + 1),
               right=np.arange(1, n + 2), gap=np.zeros(n + 1), spacing=np.full(n + 1, 0.02),
               laws=[law] * (n + 1))
    res = run(s, 0.05, Record(fields=()), Numerics(energy_samples=5000))
    assert res.energy_error <= 1e-6
    w = res.energy[:, 3]
    # dissipation comes in separate episodes (yield, elastic unloading, yield again)
    rising = np.diff(w) > 1e-9 * w[-1]
    episodes = int(np.sum(rising[1:] & ~rising[:-1])) + int(rising[0])
    assert episodes >= 4, episodes
    assert np.any(res.state[:, 0] > 0) and np.any(res.state[:, 0] < 0)  # both directions
    assert w[-1] > 0.3 * 0.5 * M_EP * 1.5**2  # a good part of the impact energy


def test_elastoplastic_step_convergence():
    """Below yield the spring is linear and Verlet is second order (error ratio 4 on
    dt halving). Across a yield switch the force has a kink inside a step and the
    state is committed at full steps: the residual deformation converges at first
    order or better (measured ratios 2.1-16 on halving, depending on where the switch
    falls in the step); the test asks for >= 3.5 over a factor 4 in dt."""
    w = math.sqrt(K_EP / M_EP)
    errs = []
    for dt in (4e-6, 2e-6, 1e-6):
        r = run(_ep_oscillator(0.1, elastoplastic(K_EP, FY, FY, 0.0)), 1e-3,
                Record(fields=()), Numerics(dt=dt, energy_tolerance=1.0))
        assert r.state[0, 0] == 0.0  # never yielded
        t = r.nsteps * r.dt
        errs.append(abs(r.u[0] - 0.1 / w * math.sin(w * t)))
    assert errs[0] / errs[1] == pytest.approx(4.0, rel=0.05)
    assert errs[1] / errs[2] == pytest.approx(4.0, rel=0.05)
    dp = (0.5 * M_EP * 1.0**2 - FY**2 / (2 * K_EP)) / FY
    e = []
    for dt in (4e-6, 2e-6, 1e-6, 5e-7):
        r = run(_ep_oscillator(1.0, elastoplastic(K_EP, FY, 80.0, 0.0)), 0.01,
                Record(fields=()), Numerics(dt=dt, energy_tolerance=1.0))
        e.append(abs(r.state[0, 0] - dp))
    assert e[0] / e[2] >= 3.5 and e[1] / e[3] >= 3.5, e


def test_reference_path_refuses_state_carrying_kinds():
    s = _ep_oscillator(1.0, elastoplastic(K_EP, FY))
    with pytest.raises(ValueError, match="elastoplastic"):
        run_reference(s, 1e-3)


def test_state_carrying_kinds_refuse_the_order4_composition():
    s = _ep_oscillator(1.0, elastoplastic(K_EP, FY))
    assert s.dissipative and s.stateful
    with pytest.raises(ValueError, match="state-carrying"):
        run(s, 1e-3, numerics=Numerics(order=4))


# ------------------------------------------------------------- a kind added by a user
NEW_KIND = textwrap.dedent('''
    import math, sys, json
    import numba as nb
    import numpy as np
    from granular.laws.registry import LawKind, register

    @nb.njit
    def force(P, S, l, d):
        return P[l, 0] * d if d > 0.0 else 0.0
    @nb.njit
    def energy(P, S, l, d):
        return 0.5 * P[l, 0] * d * d if d > 0.0 else 0.0
    @nb.njit
    def stiffness(P, S, l, d):
        return P[l, 0]
    # the least a stateless kind declares: its force, energy and stiffness (the state
    # update, the inverses, softening and the calibrated range take their defaults)
    register(LawKind(name="linear_contact", params=(("k", "N/m"),), force=force,
                     energy=energy, stiffness=stiffness,
                     description="compression-only linear spring"))

    @nb.njit
    def d_energy(P, l, e):
        return math.sqrt(2.0 * e / P[l, 0])
    @nb.njit
    def d_force(P, l, F):
        return F / P[l, 0]
    STATEFUL = sys.argv[1] == "stateful"
    if STATEFUL:
        @nb.njit
        def force2(P, S, l, d):
            return P[l, 0] * (d - S[l, 0])
        @nb.njit
        def energy2(P, S, l, d):
            return 0.5 * P[l, 0] * (d - S[l, 0]) ** 2
        @nb.njit
        def update2(P, S, l, d):
            S[l, 0] = 0.0
        register(LawKind(name="drifting_bond", params=(("k", "N/m"),), n_state=1,
                         bonded=True, force=force2, energy=energy2, stiffness=stiffness,
                         update=update2, approach_for_energy=d_energy,
                         approach_for_force=d_force))

    from granular.core.system import System
    from granular.io.dataset import to_dataset
    from granular.laws.contact import Law
    from granular.core.settings import Numerics, Record
    from granular.numerics.integrate import run, choose_dt
    from granular.numerics.reference import run_reference

    m, k, v0 = 0.1, 1.0e6, 1.0
    s = System(mass=[m, m], u0=[0, 0], v0=[v0, 0.0], left=[0], right=[1], gap=[0.0],
               spacing=[0.02], laws=[Law("linear_contact", (k,))])
    out = {}
    dt, dt_crit = choose_dt(s, 1e-3, Numerics())
    out["dt_crit"] = dt_crit
    res = run(s, 1e-3, Record(links=(0,), fields=("contact_force",)))
    out["energy_error"] = res.energy_error
    out["peak"] = float(res.peak_force[0])
    out["peak_ref"] = float(run_reference(s, 1e-3, links=[0], rtol=1e-12).peak_force[0])
    out["kinds"] = [str(x) for x in to_dataset(res).contact_kind.values]
    if STATEFUL:
        s2 = System(mass=[m, m], u0=[0, 0], v0=[v0, 0.0], left=[0], right=[1], gap=[0.0],
                    spacing=[0.02], laws=[Law("drifting_bond", (k,))])
        try:
            run_reference(s2, 1e-3)
            out["refused"] = ""
        except ValueError as exc:
            out["refused"] = str(exc)
    print(json.dumps(out))
''')


def test_a_kind_added_to_the_registry_reaches_every_consumer(tmp_path):
    """Registered in a fresh interpreter (its own numba cache; one compilation of the
    kernel, ~25 s): the time step, the energy check, the peak tracking, the reference
    path (or its refusal for a state-carrying kind) and the dataset all use the new
    kinds, with no edit elsewhere."""
    variant = "stateful"  # registers a stateless and a state-carrying kind
    import json

    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path / "numba")}
    res = subprocess.run([sys.executable, "-c", NEW_KIND, variant], env=env,
                         capture_output=True, text=True, timeout=600)
    assert res.returncode == 0, res.stderr[-3000:]
    out = json.loads(res.stdout.strip().splitlines()[-1])
    m, k, v0 = 0.1, 1.0e6, 1.0
    mu = m / 2
    # Gershgorin bound for two masses on one spring: w_max^2 = 2k/m
    assert out["dt_crit"] == pytest.approx(2.0 / math.sqrt(2 * k / m), rel=1e-12)
    assert out["energy_error"] < 1e-6
    # half a period of the reduced oscillator: peak force v0 sqrt(k mu)
    assert out["peak"] == pytest.approx(v0 * math.sqrt(k * mu), rel=1e-6)
    assert out["peak_ref"] == pytest.approx(out["peak"], rel=1e-6)
    assert out["kinds"] == ["linear_contact"]
    assert "drifting_bond" in out["refused"]


def test_registry_fingerprint_is_stable_and_the_registry_frozen_once_built():
    fp = registry.fingerprint()
    assert len(fp) == 64 and fp == registry.fingerprint()
    with pytest.raises(RuntimeError, match="before importing"):
        registry.register(registry.kind_of(0))

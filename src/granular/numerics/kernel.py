"""Numba kernels: link forces, energies, the time-step bound and the velocity-Verlet loop.

Every law comes from the registry (:mod:`granular.laws.registry`): the kernel calls
the dispatch functions and link loops generated from it (:mod:`granular.numerics.links`:
``law.force(kind, P, S, l, d)`` ...) and never names
a kind, except the all-Hertz plain chain, whose loop is written out for speed and
checked against the dispatch by the tests.

The arrays travel in a few named tuples (numba types them field by field):

* :data:`Bodies` ``(mass, inv_mass, f_ext, fric, onsite)``, float64[B] each;
* :data:`Links` ``(left, right, kind, PT, S, gap, dash, K0, seg, seg_kind)``: bodies
  int64[L], kind codes int64[L], parameters P float64[L, kp] stored transposed (``PT``,
  read as the column-major view ``P = PT.T``), state S float64[L, ks]
  (committed at full steps), gap and dashpot float64[L], K0 = P[:, 0] contiguous for
  the Hertz loop, the runs of consecutive links of one kind (links ``seg[g]`` to
  ``seg[g+1]`` have kind ``seg_kind[g]``) for the generated loops, and per link
  whether its kind is a bond (bool[L]) and its effective gap (0 for bonds);
* :data:`Flags` ``(use_ext, use_fric, use_onsite, use_dash, stateful, layout)``:
  optional terms are tested once per step around their own loops, so a scene that
  does not use one pays one predictable branch per step, nothing per body or link;
* :data:`Rec` (time series and energy samples), :data:`Peaks` (maxima tracked every
  step, largest approach, impulses; the tracked links' bodies and effective gaps) and
  :data:`Work` (what a run carries from one chunk of steps to the next).

A run is :func:`start`, then :func:`advance` over consecutive chunks of steps (the
driver in :mod:`granular.numerics.integrate` sizes them so that an interrupt or a
progress report comes every fraction of a second), then :func:`finish`.
"""

from __future__ import annotations

import math
import os
from collections import namedtuple
from pathlib import Path

import numba as nb
import numpy as np

from granular.core.system import Links
from granular.numerics import links as _links
from granular.numerics.links import nonneg

__all__ = ["Bodies", "Links", "Flags", "Rec", "Peaks", "Work", "law", "link_forces",
           "chain_forces", "link_layout", "start", "advance", "finish",
           "stability_dt", "approach_bound", "eval_links", "valid_approaches", "any_softening",
           "GENERAL", "CHAIN",
           "CHAIN_HERTZ"]

law = _links.dispatch()
_force = law.force
_energy = law.energy
_stiffness = law.stiffness
_update = law.update
_n_state = law.n_state
_softening = law.softening
_d_energy = law.approach_for_energy
_d_force = law.approach_for_force
_each_force_scatter = law.each_force_scatter
_each_force_chain = law.each_force_chain
_each_force_scatter_idx = law.each_force_scatter_idx
_each_force_chain_idx = law.each_force_chain_idx
_each_energy = law.each_energy
_each_energy_sum = law.each_energy_sum
_each_commit = law.each_commit
_valid = law.valid_approach
_HERTZ = law.codes["hertz"]

Bodies = namedtuple("Bodies", "mass inv_mass f_ext fric onsite")
Flags = namedtuple("Flags", "use_ext use_fric use_onsite use_dash stateful layout by_kind")
Rec = namedtuple("Rec", "every links bodies F v u out_F out_v out_u out_t chk_every out_E "
                 "member_b member_l")
Peaks = namedtuple("Peaks", "links bodies F F_t V V_t dmax impulse lleft lright lgap")
Work = namedtuple("Work", "F f fd D1 R1 V1 A1 acc wb pin ke pe cnt")

# Link layouts (see link_layout)
GENERAL = 0
CHAIN = 1
CHAIN_HERTZ = 2
CHAIN_MIN_LINKS = 64
#: above this many runs of one kind (layered particles: bonds and contacts interleave)
#: the general loop visits the links kind by kind through an index instead of run by run
MAX_SEGMENTS = 8


def link_layout(left: np.ndarray, right: np.ndarray, kind: np.ndarray, n_bodies: int) -> int:
    """Which force loop fits the link arrays.

    CHAIN_HERTZ when link l joins bodies l and l+1 for every l and B = L + 1 (a plain
    chain, walls and pistons included) and every link is Hertz; CHAIN for such a chain
    of other or mixed kinds with at least CHAIN_MIN_LINKS links; else GENERAL (any
    topology: layered particles, batches of chains).
    """
    L = left.size
    if L == 0 or L + 1 != n_bodies or not (np.array_equal(left, np.arange(L)) and
                                           np.array_equal(right, np.arange(1, L + 1))):
        return GENERAL
    if np.all(kind == _HERTZ):
        return CHAIN_HERTZ
    # the called gather routine pays off only for long chains (its call costs more than
    # it saves below CHAIN_MIN_LINKS links; benchmarks/bench_kernel.py)
    return CHAIN if L >= CHAIN_MIN_LINKS else GENERAL


@nb.njit(cache=True, inline="always")
def _approach(u, Lk, l):
    """Approach of link l [m]: compression > 0, net of the gap for contacts (bonds have
    ``gap_eff = 0``; a per-link kind lookup here measured ~100 ns a call)."""
    return u[Lk.left[l]] - u[Lk.right[l]] - Lk.gap_eff[l]


@nb.njit(cache=True)
def link_forces(u, v, B, Lk, use_ext, use_dash, F, f, fd, dmax, track):
    """Evaluate all link forces and accumulate them on the bodies (any topology).

    Parameters
    ----------
    u, v : float64[B]
        Displacements [m] and velocities [m/s] (v is used by the dashpot only).
    B, Lk : Bodies, Links
    use_ext, use_dash : bool
        Add the constant external force; evaluate the dashpot.
    F : float64[L]
        Out: elastic link force [N], compression positive.
    f : float64[B]
        Out: elastic + external force on each body [N].
    fd : float64[B]
        Out: dashpot force on each body [N] (written only when ``use_dash``).
    dmax : float64[L]
        In/out: largest approach seen per link [m] (for the stability margin).
    track : bool
        Update dmax (the composition schemes update it at full steps only).
    """
    nb_ = u.size
    for i in range(nb_):
        f[i] = 0.0
    if use_ext:
        f_ext = B.f_ext
        for i in range(nb_):
            f[i] = f_ext[i]
    if Lk.seg_kind.size > MAX_SEGMENTS:
        _each_force_scatter_idx(u, Lk.left, Lk.right, Lk.PT.T, Lk.S, Lk.gap, Lk.order,
                                Lk.kstart, F, f, dmax, track)
    else:
        _each_force_scatter(u, Lk.left, Lk.right, Lk.PT.T, Lk.S, Lk.gap, Lk.seg,
                            Lk.seg_kind, F, f, dmax, track)
    if use_dash:
        _dashpot_forces(u, v, Lk, fd)


@nb.njit(cache=True)
def _dashpot_forces(u, v, Lk, fd):
    """Dashpot force ``c (v_l - v_r)`` of every closed link (bonds: always) on the bodies."""
    _dashpot(u, v, Lk.left, Lk.right, Lk.bond, Lk.gap_eff, Lk.dash, fd)


@nb.njit(cache=True)
def _dashpot(u, v, left, right, bond, gap_eff, dash, fd):
    """:func:`_dashpot_forces` on arrays passed one by one (the step loop's form)."""
    for i in range(fd.size):
        fd[i] = 0.0
    for l in range(left.size):
        i = nonneg(left[l])
        j = nonneg(right[l])
        if bond[l] or u[i] - u[j] - gap_eff[l] > 0.0:
            c = dash[l] * (v[i] - v[j])
            fd[i] -= c
            fd[j] += c


@nb.njit(cache=True)
def chain_forces(u, v, B, Lk, use_ext, use_dash, F, f, fd, dmax, track):
    """:func:`link_forces` for a plain chain (link l joins bodies l and l+1, B = L + 1).

    The forces are gathered, ``f_i = F_(i-1) - F_i``, instead of scattered. The
    all-Hertz chain has its own branch-free copy of this loop in :func:`_forces`.
    """
    _each_force_chain(u, Lk.PT.T, Lk.S, Lk.gap, Lk.seg, Lk.seg_kind, F, dmax, track)
    _gather(F, f)
    if use_ext:
        f_ext = B.f_ext
        for i in range(f.size):
            f[i] += f_ext[i]
    if use_dash:
        _dashpot_forces(u, v, Lk, fd)


@nb.njit(cache=True, inline="always")
def _gather(F, f):
    """Body forces of a plain chain from its link forces: ``f_i = F_(i-1) - F_i``."""
    L = F.size
    if L > 0:
        f[0] = -F[0]
        for i in range(1, L):
            f[i] = F[i - 1] - F[i]
        f[L] = F[L - 1]
    else:
        f[0] = 0.0


@nb.njit(cache=True)
def _forces(u, v, B, Lk, Fl, F, f, fd, dmax, track):
    """All forces with the loop the layout asks for (as :func:`advance` does them; it
    has the all-Hertz loop written out, see there)."""
    if Fl.layout == CHAIN_HERTZ:
        K0 = Lk.K0
        gap = Lk.gap
        nl = K0.size
        for l in range(nl):
            d = u[l] - u[l + 1] - gap[l]
            dp = max(d, 0.0)
            F[l] = K0[l] * dp * math.sqrt(dp)
        if track:
            for l in range(nl):
                dmax[l] = max(dmax[l], u[l] - u[l + 1] - gap[l])
        _gather(F, f)
        if Fl.use_ext:
            for i in range(f.size):
                f[i] += B.f_ext[i]
        if Fl.use_dash:
            _dashpot_forces(u, v, Lk, fd)
    elif Fl.layout == CHAIN and not Fl.by_kind:
        chain_forces(u, v, B, Lk, Fl.use_ext, Fl.use_dash, F, f, fd, dmax, track)
    else:
        link_forces(u, v, B, Lk, Fl.use_ext, Fl.use_dash, F, f, fd, dmax, track)


@nb.njit(cache=True)
def eval_links(u, Lk):
    """Approach d [m], force F [N] and stored energy E [J] of every link, shape (L,)
    each, at displacements u (reference evaluation for Python callers)."""
    nl = Lk.left.size
    d = np.empty(nl)
    F = np.empty(nl)
    E = np.empty(nl)
    P = Lk.PT.T
    for l in range(nl):
        d[l] = _approach(u, Lk, l)
        F[l] = _force(Lk.kind[l], P, Lk.S, l, d[l])
        E[l] = _energy(Lk.kind[l], P, Lk.S, l, d[l])
    return d, F, E


@nb.njit(cache=True)
def _hermite_max(y0, r0, y1, r1, h):
    """Maximum of the cubic Hermite interpolant of y on one step, and where it lies.

    ``y0, y1`` are values and ``r0 > 0 >= r1`` their rates at the two ends of a step
    of length h, so a maximum lies inside. The cubic matches values and slopes, so the
    maximum is located to O(h^4), below the error of a fourth-order integrator; a
    parabola through three samples would be O(h^2)-limited in time and add an error
    that does not converge cleanly with dt.

    Returns
    -------
    ymax : float
    s : float
        Fraction of the step in [0, 1] at which the maximum lies.
    """
    A = 3.0 * (y1 - y0) - h * (2.0 * r0 + r1)
    Bc = 2.0 * (y0 - y1) + h * (r0 + r1)
    # p'(s)/h-scaled: h r0 + 2 A s + 3 B s^2 = 0 with p'(0) > 0 >= p'(1)
    c0 = h * r0
    if abs(Bc) < 1e-14 * (abs(A) + abs(c0)):
        sx = -c0 / (2.0 * A) if A != 0.0 else 1.0
    else:
        disc = max(A * A - 3.0 * Bc * c0, 0.0)
        q = -(A + math.copysign(math.sqrt(disc), A))
        s1 = q / (3.0 * Bc)
        s2 = c0 / q if q != 0.0 else 2.0
        sx = s1 if 0.0 <= s1 <= 1.0 else s2
    sx = min(max(sx, 0.0), 1.0)
    ymax = y0 + c0 * sx + A * sx * sx + Bc * sx * sx * sx
    return ymax, sx


@nb.njit(cache=True, inline="always")
def _kick(v, f, fd, use_dash, inv_mass, mass, damp, fric_h, use_fric, use_onsite, h,
          first, kin_idx, impulse, member_b, acc, wb, u, h_drift):
    """Half-step kick with the velocity-dependent terms (and, in the opening half, the
    drift ``u += h_drift v`` of the same pass: one pass over the bodies fewer).

    Per body: on-site damping over h (exact exponential, the factor ``damp[i] =
    exp(-rate_i h)``) *before* the force kick in the opening half (``first``) and
    *after* it in the closing half, so that the step is symmetric and second order;
    then ``v1 = vd + h (f + fd)/m``; then Coulomb friction (slow by ``fric_h[i] = mu g
    h`` without reversing, so that a body held by less than ``mu m g`` sticks;
    friction is non-smooth and first order). The kinetic-energy change splits exactly
    into ``[m (vd - v0) + h f + h fd + m (v2 - v1)] (v0 + v2)/2``; all but the elastic
    part are booked as dissipation, so the balance measures the integrator's error on
    the elastic forces. A stuck body books nothing (static friction does no work).

    Kinematic bodies have ``inv_mass = 0``, ``mass = 0``, ``damp = 1`` and ``fric_h =
    0``, so the same branch-free operations keep their velocity; the dashpot of their
    contact does work ``-fd v`` on the chain, booked as input (here, into ``acc[m,
    1]``) and, where it is dissipated, as dissipation, and adds to their impulse.

    The dissipated work [J] is summed per body into ``wb[i]`` (summed over the bodies
    of each member only when an energy sample is taken): a per-step sum over the
    bodies is one long chain of dependent additions, which kept this loop at 2.4x the
    plain chain's cost; with a store per body it is SIMD code.
    """
    if use_dash and not (use_fric or use_onsite):
        # the dashpot alone (Chapter 1's shocks): the general loop without its
        # friction and on-site terms, the same numbers (vd = v0 and v2 = v1 make its
        # mass term an exact zero), here in the step loop itself (this function is
        # inlined, and wb is the step loop's own copy), where LLVM compiles it better
        # than as a call: with the reuse of the dashpot (see the closing kick in
        # advance) the dashpot chain went from 2.17-2.50 to 1.80-2.00 times the plain
        # chain (benchmarks/bench_ratios.py medians, four runs each, N = 2000). The
        # general loop stays a call: inlined, it made guide friction 1.94-1.99 times
        # (1.61 called).
        if first:
            for i in range(v.size):
                v0 = v[i]
                v2 = v0 + h * (f[i] + fd[i]) * inv_mass[i]
                wb[i] -= h * fd[i] * (0.5 * (v0 + v2))
                v[i] = v2
                u[i] += h_drift * v2
        else:
            for i in range(v.size):
                v0 = v[i]
                v2 = v0 + h * (f[i] + fd[i]) * inv_mass[i]
                wb[i] -= h * fd[i] * (0.5 * (v0 + v2))
                v[i] = v2
    else:
        _kick_general(v, f, fd, use_dash, inv_mass, mass, damp, fric_h, use_fric,
                      use_onsite, h, first, wb, u, h_drift)
    if use_dash:
        for k in range(kin_idx.size):
            ik = kin_idx[k]
            impulse[ik] += h * fd[ik]
            acc[member_b[ik], 1] -= h * fd[ik] * v[ik]


@nb.njit(cache=True)
def _kick_general(v, f, fd, use_dash, inv_mass, mass, damp, fric_h, use_fric, use_onsite,
                  h, first, wb, u, h_drift):
    """The loop of :func:`_kick` with every term."""
    for i in range(v.size):
        v0 = v[i]
        vd = v0 * damp[i] if (use_onsite and first) else v0
        a = f[i] + fd[i] if use_dash else f[i]
        v1 = vd + h * a * inv_mass[i]
        v2 = v1 * damp[i] if (use_onsite and not first) else v1
        if use_fric:
            dv = fric_h[i]
            v2 = v2 - dv if v2 > dv else (v2 + dv if v2 < -dv else 0.0)
        vm = 0.5 * (v0 + v2)
        w = mass[i] * ((vd - v0) + (v2 - v1)) * vm
        if use_dash:
            w += h * fd[i] * vm
        wb[i] -= w
        v[i] = v2
        if first:
            # kinematic bodies move at their own constant velocity
            u[i] += h_drift * v2


@nb.njit(cache=True)
def _kick_factors(B, subs, dt, kin_idx):
    """Per substep s and body i, the on-site damping factor ``exp(-rate_i h_s)`` and the
    friction velocity step ``mu_i g h_s`` of a half kick ``h_s = subs[s] dt / 2`` (1 and
    0 for bodies without them and for kinematic bodies), shape (S, B) each."""
    nb_ = B.mass.size
    damp = np.ones((subs.size, nb_))
    fric_h = np.zeros((subs.size, nb_))
    for q in range(subs.size):
        h = 0.5 * subs[q] * dt
        for i in range(nb_):
            if B.inv_mass[i] == 0.0:
                continue
            if B.onsite[i] > 0.0:
                damp[q, i] = math.exp(-B.onsite[i] * h)
            if B.fric[i] > 0.0:
                fric_h[q, i] = B.fric[i] * h
    return damp, fric_h


@nb.njit(cache=True, inline="always")
def _dash_coeff_chain(u, gap_eff, bond, dash, ce):
    """Dashpot coefficient of every link of a plain chain at displacements u [N s/m]:
    ``dash[l]`` where the link is closed (bonds: always), else 0."""
    for l in range(ce.size):
        closed = bond[l] | (u[l] - u[l + 1] - gap_eff[l] > 0.0)
        ce[l] = dash[l] if closed else 0.0


@nb.njit(cache=True, inline="always")
def _gather_predict_chain(F, f, f_ext, use_ext, v, inv_mass, hh, ce, vstar):
    """Body forces of a plain chain, as :func:`_gather` and with the external force
    when ``use_ext``, and in the same pass the predicted closing velocities ``v* = v +
    hh (f + fd_h)/m`` [m/s], fd_h the dashpot at v (for the closing kick's trapezoid in
    the velocity).

    Nothing the prediction reads changes between the force evaluation and the closing
    kick, so it shares the gather's pass. fd_h is formed where it is used, ``fd_h,i =
    c_(i-1) - c_i``, as :func:`_dash_chain` forms it: the same numbers as evaluating
    it into an array first, one pass fewer (and the closing kick's dashpot from vstar
    by :func:`_dash_chain`, one more fewer than a link pass and a gather). Needs at
    least one link.
    """
    L = F.size
    a = -F[0]
    if use_ext:
        a += f_ext[0]
    f[0] = a
    vstar[0] = v[0] + hh * (a + -(ce[0] * (v[0] - v[1]))) * inv_mass[0]
    for i in range(1, L):
        a = F[i - 1] - F[i]
        if use_ext:
            a += f_ext[i]
        f[i] = a
        fh = ce[i - 1] * (v[i - 1] - v[i]) - ce[i] * (v[i] - v[i + 1])
        vstar[i] = v[i] + hh * (a + fh) * inv_mass[i]
    a = F[L - 1]
    if use_ext:
        a += f_ext[L]
    f[L] = a
    vstar[L] = v[L] + hh * (a + ce[L - 1] * (v[L - 1] - v[L])) * inv_mass[L]


@nb.njit(cache=True, inline="always")
def _dash_chain(v, ce, fd):
    """Dashpot forces of a plain chain on its bodies, ``fd_i = c_(i-1) - c_i`` with the
    link forces ``c_l = ce[l] (v_l - v_(l+1))`` (the same sums, in the same order, as
    :func:`_dashpot`'s scatter, which is not SIMD code), in one pass over the bodies:
    each c is formed twice, which is cheaper than storing and gathering it. Needs at
    least one link."""
    L = ce.size
    fd[0] = -(ce[0] * (v[0] - v[1]))
    for i in range(1, L):
        fd[i] = ce[i - 1] * (v[i - 1] - v[i]) - ce[i] * (v[i] - v[i + 1])
    fd[L] = ce[L - 1] * (v[L - 1] - v[L])


@nb.njit(cache=True, inline="always")
def _any_link_turn(v, lleft, lright, R1):
    """True when the closing rate of a tracked link turns from > 0 (``R1``, the last
    step's) to <= 0 at velocities v (a force maximum lies in the step)."""
    hit = False
    for k in range(R1.size):
        hit |= (R1[k] > 0.0) & (v[nonneg(lleft[k])] - v[nonneg(lright[k])] <= 0.0)
    return hit


@nb.njit(cache=True, inline="always")
def _any_body_turn(f, fd, use_dash, inv_mass, A1):
    """True when the acceleration ``(f + fd) / m`` of a tracked body turns from > 0
    (``A1``, the last step's) to <= 0 (a velocity maximum lies in the step); f, fd,
    inv_mass are the tracked bodies' (slices of the step loop's arrays: a slice read at
    ``[k]`` is unit stride that LLVM sees, where ``f[b0 + k]`` with a run-time b0 needs
    numba's check for a negative index, which kept the loop scalar)."""
    hit = False
    if use_dash:
        for k in range(A1.size):
            hit |= (A1[k] > 0.0) & ((f[k] + fd[k]) * inv_mass[k] <= 0.0)
    else:
        for k in range(A1.size):
            hit |= (A1[k] > 0.0) & ((f[k] + 0.0) * inv_mass[k] <= 0.0)
    return hit


@nb.njit(cache=True, inline="always")
def _any_body_turn_at(f, fd, use_dash, inv_mass, bodies, A1):
    """:func:`_any_body_turn` for tracked bodies at the indices ``bodies``."""
    hit = False
    for k in range(A1.size):
        b = bodies[k]
        an = (f[b] + (fd[b] if use_dash else 0.0)) * inv_mass[b]
        hit |= (A1[k] > 0.0) & (an <= 0.0)
    return hit


@nb.njit(cache=True, inline="always")
def _keep_body_rates(v, f, fd, use_dash, inv_mass, V1, A1):
    """Velocity and acceleration of the tracked bodies (slices, as for
    :func:`_any_body_turn`) into V1, A1, as the step loop's maxima pass stores them: the
    acceleration ``(f + fd) / m``, ``(f + 0.0) / m`` without a dashpot, the same
    operations and so the same numbers."""
    if use_dash:
        for k in range(A1.size):
            V1[k] = v[k]
            A1[k] = (f[k] + fd[k]) * inv_mass[k]
    else:
        for k in range(A1.size):
            V1[k] = v[k]
            A1[k] = (f[k] + 0.0) * inv_mass[k]


@nb.njit(cache=True, inline="always")
def _keep_body_rates_at(v, f, fd, use_dash, inv_mass, bodies, V1, A1):
    """:func:`_keep_body_rates` for tracked bodies at the indices ``bodies``."""
    for k in range(A1.size):
        b = bodies[k]
        V1[k] = v[b]
        A1[k] = (f[b] + (fd[b] if use_dash else 0.0)) * inv_mass[b]


@nb.njit(cache=True, inline="always")
def _sample_energy(c, t, u, v, B, Lk, use_ext, Rc, W):
    """Energy sample c: (t, KE, PE, W_diss, W_in) per member into Rc.out_E[c, m, :];
    returns False when the state is no longer finite. (For the step loop, which has
    the arrays at hand, see :func:`_energy_row`.)"""
    return _energy_row(c, t, u, v, B.mass, B.inv_mass, B.f_ext, use_ext, Lk.left, Lk.right,
                       Lk.PT.T, Lk.S, Lk.gap, Lk.seg, Lk.seg_kind, Rc.member_b, Rc.member_l,
                       W.ke, W.pe, W.acc, W.wb, Rc.out_E, Lk.K0[:0])


@nb.njit(cache=True, inline="always")
def _energy_row(c, t, u, v, mass, inv_mass, f_ext, use_ext, left, right, P, S, gap, seg,
                seg_kind, member_b, member_l, ke, pe, acc, wb, out, hertz_K0):
    """:func:`_sample_energy` on arrays passed one by one: in numba each read of a named
    tuple's array field costs a reference count, and a sample read some twenty of them
    (measured: 1.6 against 0.7 us for a 100-sphere chain). ``hertz_K0``: the Hertz
    constants of an all-Hertz plain chain (its stored energy written out, the hertz
    kind's expression in the same order: the same sum), else empty."""
    if ke.size == 1:
        # kinetic energy and the kicks' dissipated work in one pass (two independent
        # sums: their additions overlap)
        k = 0.0
        w = 0.0
        for i in range(u.size):
            if inv_mass[i] > 0.0:
                k += 0.5 * mass[i] * v[i] * v[i]
            w += wb[i]
        acc[0, 3] = w
        if hertz_K0.size > 0:
            p = 0.0
            for l in range(hertz_K0.size):
                d = u[l] - u[l + 1] - gap[l]
                p += 0.4 * hertz_K0[l] * d * d * math.sqrt(d) if d > 0.0 else 0.0
        else:
            p = _each_energy_sum(u, left, right, P, S, gap, seg, seg_kind)
        if use_ext:
            for i in range(u.size):
                p -= f_ext[i] * u[i]
        ke[0] = k
        pe[0] = p
    else:
        for m in range(ke.size):
            ke[m] = 0.0
            pe[m] = 0.0
        for i in range(u.size):
            if inv_mass[i] > 0.0:
                ke[member_b[i]] += 0.5 * mass[i] * v[i] * v[i]
        _each_energy(u, left, right, P, S, gap, seg, seg_kind, member_l, pe)
        if use_ext:
            for i in range(u.size):
                pe[member_b[i]] -= f_ext[i] * u[i]
    # dissipated work: what the kicks booked per body (wb) and the rest (acc[m, 0]:
    # state commits)
    if ke.size > 1:
        for m in range(ke.size):
            acc[m, 3] = 0.0
        for i in range(u.size):
            acc[member_b[i], 3] += wb[i]
    ok = True
    for m in range(ke.size):
        out[c, m, 0] = t
        out[c, m, 1] = ke[m]
        out[c, m, 2] = pe[m]
        out[c, m, 3] = acc[m, 0] + acc[m, 3]
        out[c, m, 4] = acc[m, 1]
        if not (math.isfinite(ke[m]) and math.isfinite(pe[m])):
            ok = False
    return ok


@nb.njit(cache=True, inline="always")
def _record(r, t, u, v, F, rF, rv, ru, links, bodies, out_t, out_F, out_v, out_u):
    """Time-series sample r at time t (arrays passed one by one: see :func:`advance`)."""
    out_t[r] = t
    if rF:
        for k in range(links.size):
            out_F[r, k] = F[links[k]]
    if rv:
        for k in range(bodies.size):
            out_v[r, k] = v[bodies[k]]
    if ru:
        for k in range(bodies.size):
            out_u[r, k] = u[bodies[k]]


@nb.njit(cache=True)
def start(u, v, B, Lk, Fl, kin_idx, Rc, Pk, W):
    """Initial forces, maxima, sample 0 and energy sample 0 of a run (in place)."""
    # a run-time True: a literal would make numba compile the force loops once more
    track = Pk.dmax.size >= 0
    _forces(u, v, B, Lk, Fl, W.F, W.f, W.fd, Pk.dmax, track)
    for k in range(Pk.links.size):
        l = Pk.links[k]
        W.D1[k] = _approach(u, Lk, l)
        W.R1[k] = v[Lk.left[l]] - v[Lk.right[l]]
        Pk.F[k] = W.F[l]
        Pk.F_t[k] = 0.0
    for k in range(Pk.bodies.size):
        b = Pk.bodies[k]
        W.V1[k] = v[b]
        W.A1[k] = (W.f[b] + (W.fd[b] if Fl.use_dash else 0.0)) * B.inv_mass[b]
        Pk.V[k] = W.V1[k]
        Pk.V_t[k] = 0.0
    # per member: dissipated work of the state commits, input work, input power of the
    # kinematic bodies at the last force evaluation, and (at the energy samples) the
    # sum of the kicks' dissipated work per body wb
    for m in range(W.acc.shape[0]):
        W.acc[m, 0] = 0.0
        W.acc[m, 1] = 0.0
        W.acc[m, 2] = 0.0
        W.acc[m, 3] = 0.0
    for k in range(W.wb.size):
        W.wb[k] = 0.0
    for k in range(kin_idx.size):
        ik = kin_idx[k]
        W.acc[Rc.member_b[ik], 2] -= W.f[ik] * v[ik]
    _record(0, 0.0, u, v, W.F, Rc.F, Rc.v, Rc.u, Rc.links, Rc.bodies, Rc.out_t, Rc.out_F,
            Rc.out_v, Rc.out_u)
    _sample_energy(0, 0.0, u, v, B, Lk, Fl.use_ext, Rc, W)
    W.cnt[0] = 1  # next record row
    W.cnt[1] = 1  # next energy row


@nb.njit(cache=True)
def advance(u, v, B, Lk, Fl, dt, subs, kin_idx, step0, step1, Rc, Pk, W):
    """Integrate steps ``step0 + 1 .. step1`` with velocity Verlet (kick-drift-kick) or
    a composition of it, in place.

    Dissipative terms act inside the kicks (:func:`_kick`), which books the work they
    remove: on-site damping split symmetrically about the force kicks, the dashpot at
    the (predicted) closing velocity in the closing kick and the same dashpot again in
    the next opening kick (the run's first at the initial velocity), second order;
    Coulomb friction (non-smooth) is first order.
    State-carrying links are committed after each full step: the drop of their energy
    function at the committed approach is booked as dissipated work.

    Parameters
    ----------
    u, v : float64[B]
        State at ``step0``, overwritten with the state at ``step1``.
    B, Lk, Fl : Bodies, Links, Flags
    dt : float
        Step [s].
    subs : float64[s]
        Substep weights of one step: ``[1.0]`` is velocity Verlet (order 2); the
        triple jump ``[w1, w0, w1]`` (Yoshida 1990) is order 4 for conservative systems.
    kin_idx : int64[k]
        Kinematic bodies (inv_mass == 0): their impulse and input work are booked.
    Rc, Pk, W : Rec, Peaks, Work
        Records (every ``Rc.every`` steps; energy samples every ``Rc.chk_every`` into
        ``out_E[C, 5] = (t, KE, PE, W_diss, W_in)``), maxima, and the carried work
        arrays, as :func:`start` left them or the previous chunk.

    Returns
    -------
    status : int
        0 done; 1 the state became non-finite (stopped at that energy sample).
    step : int
        Last step taken.
    """
    nbod = u.size
    nl = Lk.left.size
    # local working copies, so that LLVM knows they alias none of the arguments (the
    # old kernel allocated them here); W's arrays are refreshed at the chunk's end
    F = W.F.copy()
    f = W.f.copy()
    fd = W.fd.copy()
    vstar = np.empty(nbod)
    dmax = Pk.dmax
    K0 = Lk.K0
    gap = Lk.gap
    f_ext = B.f_ext
    inv_mass = B.inv_mass
    use_dash = Fl.use_dash
    acc = W.acc
    pin = W.pin
    single = pin.size == 1  # one chain, not a batch
    wb = W.wb.copy()  # (local too: the kicks' loops store into it)
    mb = Rc.member_b
    ml = Rc.member_l
    impulse = Pk.impulse
    # every field of the named tuples is read here, once: in numba each read of a
    # tuple's array field takes a reference (an atomic increment and decrement), which
    # in the step loop would cost more than the maxima it tracks
    use_ext = Fl.use_ext
    use_fric = Fl.use_fric
    use_onsite = Fl.use_onsite
    stateful = Fl.stateful
    layout = Fl.layout
    every = Rc.every
    chk_every = Rc.chk_every
    rF = Rc.F
    rv = Rc.v
    ru = Rc.u
    rlinks = Rc.links
    rbodies = Rc.bodies
    out_t = Rc.out_t
    out_F = Rc.out_F
    out_v = Rc.out_v
    out_u = Rc.out_u
    pk_links = Pk.links
    pk_bodies = Pk.bodies
    lleft = Pk.lleft
    lright = Pk.lright
    lgap = Pk.lgap
    peakF = Pk.F
    peakF_t = Pk.F_t
    peakV = Pk.V
    peakV_t = Pk.V_t
    D1 = W.D1
    R1 = W.R1
    V1 = W.V1
    A1 = W.A1
    kind = Lk.kind
    P = Lk.PT.T
    S = Lk.S
    left = Lk.left
    right = Lk.right
    gap_l = Lk.gap
    bond = Lk.bond
    gap_eff = Lk.gap_eff
    dash = Lk.dash
    seg = Lk.seg
    seg_kind = Lk.seg_kind
    order = Lk.order
    kstart = Lk.kstart
    by_kind = Fl.by_kind
    mass = B.mass
    ke_m = W.ke
    pe_m = W.pe
    out_E = Rc.out_E
    r = W.cnt[0]
    c = W.cnt[1]
    # Without velocity-dependent terms the closing half kick of a substep and the
    # opening half kick of the next act with the same forces: they are applied as one
    # pass (fused with the drift), which halves the passes over the bodies for small N.
    fast = not (use_dash or use_fric or use_onsite)
    damp, fric_h = _kick_factors(B, subs, dt, kin_idx)
    eK0 = K0 if layout == CHAIN_HERTZ else K0[:0]
    chain = layout == CHAIN_HERTZ or (layout == CHAIN and not by_kind)
    # a plain chain whose kinds interleave (layered particles): the link forces kind by
    # kind, then the body forces gathered, f_i = F_(i-1) - F_i, instead of scattered.
    # The sums are the scatter's: from f_i = 0 it adds +F_(i-1) and -F_i in the order
    # of the kinds' codes, (0 + a) - b or (0 - b) + a, both exactly a - b (IEEE
    # addition commutes and 0 + x is x; only the sign of a zero force can differ, and
    # every use adds it to a velocity, a displacement or +0.0, where -0.0 and +0.0
    # give the same). With an external force the scatter's sums start from f_ext and
    # round differently: those chains keep the scatter. (Measured on Chapter 2's
    # layered chains: benchmarks/kernel_speed.md.)
    chain_idx = layout == CHAIN and by_kind and not use_ext
    # a plain chain's dashpot: the coefficients of the closed links once per drift (the
    # approach does not change until the next one), then two SIMD passes per substep at
    # the predicted closing velocities and one at the closing velocities
    ce = np.zeros(nl if (use_dash and chain) else 0)
    # the next steps that record and that sample the energy (the multiples of every and
    # chk_every: counters, as two integer divisions per step would cost a sizeable part
    # of a short chain's step)
    # the tracked bodies as one run of consecutive bodies (bodies=None records all of
    # them): their rates are then read through slices, at unit stride, which LLVM
    # vectorizes (the slices are taken once: the arrays stay the same for the call)
    nbk = pk_bodies.size
    b_first = pk_bodies[0] if nbk > 0 else 0
    b_run = nbk > 0 and b_first >= 0 and b_first + nbk <= nbod
    for k in range(nbk):
        if pk_bodies[k] != b_first + k:
            b_run = False
    b_end = b_first + nbk if b_run else b_first
    v_run = v[b_first:b_end]
    f_run = f[b_first:b_end]
    fd_run = fd[b_first:b_end]
    im_run = inv_mass[b_first:b_end]
    next_rec = (step0 // every + 1) * every
    next_chk = (step0 // chk_every + 1) * chk_every
    for step in range(step0 + 1, step1 + 1):
        pend = 0.0
        for sub in range(subs.size):
            # one kick-drift-kick of length h; several with the weights of a
            # symmetric composition give a higher-order symplectic step
            h = subs[sub] * dt
            hh = 0.5 * h
            if fast:
                kk = pend + hh
                for i in range(nbod):
                    v[i] += kk * f[i] * inv_mass[i]
                    u[i] += h * v[i]
            else:
                # the opening kick and the drift
                _kick(v, f, fd, use_dash, inv_mass, mass, damp[sub], fric_h[sub], use_fric,
                      use_onsite, hh, True, kin_idx, impulse, mb, acc, wb, u, h)
                if ce.size > 0 and layout != CHAIN_HERTZ:
                    _dash_coeff_chain(u, gap_eff, bond, dash, ce)
            if kin_idx.size > 0:
                for k in range(kin_idx.size):
                    impulse[kin_idx[k]] += hh * f[kin_idx[k]]
            last = sub == subs.size - 1
            if layout == CHAIN_HERTZ:
                # The hottest case, written out here rather than called: on local
                # arrays LLVM proves the loop free of aliasing and vectorizes it
                # (several times the called loop's speed: benchmarks/bench_kernel.py). Same law
                # as the registry's hertz kind, checked by tests/unit/test_kernel.py.
                if ce.size > 0:
                    # the dashpot's closed links from the same approach (all contacts:
                    # what _dash_coeff_chain finds, in this loop's pass)
                    for l in range(nl):
                        d = u[l] - u[l + 1] - gap[l]
                        dp = max(d, 0.0)
                        F[l] = K0[l] * dp * math.sqrt(dp)
                        ce[l] = dash[l] if d > 0.0 else 0.0
                else:
                    for l in range(nl):
                        d = u[l] - u[l + 1] - gap[l]
                        dp = max(d, 0.0)
                        F[l] = K0[l] * dp * math.sqrt(dp)
                if last:
                    for l in range(nl):
                        dmax[l] = max(dmax[l], u[l] - u[l + 1] - gap[l])
            elif layout == CHAIN and not by_kind:
                # plain chain of other or mixed kinds: by-kind loops (gathered below)
                _each_force_chain(u, P, S, gap_l, seg, seg_kind, F, dmax, last)
            elif chain_idx:
                # plain chain whose kinds interleave: link forces kind by kind, gathered
                _each_force_chain_idx(u, P, S, gap_l, order, kstart, F, dmax, last)
                _gather(F, f)
                if use_dash:
                    _dashpot(u, v, left, right, bond, gap_eff, dash, fd)
            else:
                # any topology (and plain chains whose kinds interleave): by-kind loops
                # that scatter onto the bodies
                if use_ext:
                    for i in range(nbod):
                        f[i] = f_ext[i]
                else:
                    for i in range(nbod):
                        f[i] = 0.0
                if by_kind:
                    _each_force_scatter_idx(u, left, right, P, S, gap_l, order, kstart, F,
                                            f, dmax, last)
                else:
                    _each_force_scatter(u, left, right, P, S, gap_l, seg, seg_kind, F, f,
                                        dmax, last)
                if use_dash:
                    _dashpot(u, v, left, right, bond, gap_eff, dash, fd)
            if chain:
                # a plain chain's body forces from its link forces
                if ce.size > 0:
                    # with the closing kick's predicted velocities (the dashpot at
                    # these velocities is formed where the prediction uses it)
                    _gather_predict_chain(F, f, f_ext, use_ext, v, inv_mass, hh, ce, vstar)
                else:
                    _gather(F, f)
                    if use_ext:
                        for i in range(nbod):
                            f[i] += f_ext[i]
            if kin_idx.size > 0:
                # input work of the kinematic bodies, trapezoidal in their power
                if single:
                    p_in = 0.0
                    for k in range(kin_idx.size):
                        ik = kin_idx[k]
                        impulse[ik] += hh * f[ik]
                        p_in -= f[ik] * v[ik]
                    acc[0, 1] += hh * (acc[0, 2] + p_in)
                    acc[0, 2] = p_in
                else:
                    for m in range(pin.size):
                        pin[m] = 0.0
                    for k in range(kin_idx.size):
                        ik = kin_idx[k]
                        impulse[ik] += hh * f[ik]
                        pin[mb[ik]] -= f[ik] * v[ik]
                    for m in range(pin.size):
                        acc[m, 1] += hh * (acc[m, 2] + pin[m])
                        acc[m, 2] = pin[m]
            if fast:
                pend = hh
            else:
                if use_dash:
                    # the closing kick needs the dashpot at the *end* velocity (a
                    # trapezoid in the velocity, for second order): predict it with the
                    # half-step dashpot force, then evaluate the dashpot there
                    if chain:
                        # (vstar was predicted in the force pass: _gather_predict_chain)
                        _dash_chain(vstar, ce, fd)
                    else:
                        for i in range(nbod):
                            vstar[i] = v[i] + hh * (f[i] + fd[i]) * inv_mass[i]
                        _dashpot(u, vstar, left, right, bond, gap_eff, dash, fd)
                # (forming fd in this kick's pass from vstar is slower: with
                # neighbours read, LLVM needs more alias checks than it makes and
                # leaves the loop scalar)
                _kick(v, f, fd, use_dash, inv_mass, mass, damp[sub], fric_h[sub], use_fric,
                      use_onsite, hh, False, kin_idx, impulse, mb, acc, wb, u, 0.0)
                # The next opening kick uses this closing kick's dashpot, the one at the
                # predicted velocity vstar, rather than the dashpot evaluated again at
                # the new velocity: the two differ by c (v - vstar) = O(h^2), a
                # velocity error of O(h^3) per kick, so the step stays second order
                # (test_dashpot_on_a_bond_is_second_order measures it), and the
                # dashpot's pass at the new velocity is saved.
        if fast:
            for i in range(nbod):
                v[i] += pend * f[i] * inv_mass[i]

        t = step * dt
        # --- maxima between steps (force is non-decreasing in the approach at the
        # state the step was taken with, committed below). A maximum is a rate turning
        # from > 0 to <= 0, which most steps have nowhere: a branch-free pass finds
        # whether this one has any, and only then runs the loop with the branch and
        # the interpolation; else one pass stores the rates. The stored numbers are the
        # loop's. (The branch per body kept this loop scalar: with all 202 bodies of a
        # layered chain tracked it took about 1 us a step; benchmarks/kernel_speed.md.)
        if _any_link_turn(v, lleft, lright, R1):
            for k in range(pk_links.size):
                # tracked links' bodies and gaps are copied into Pk (no kind lookup)
                dn = u[lleft[k]] - u[lright[k]] - lgap[k]
                rn = v[lleft[k]] - v[lright[k]]
                if R1[k] > 0.0 and rn <= 0.0:
                    l = pk_links[k]
                    dm, sx = _hermite_max(D1[k], R1[k], dn, rn, dt)
                    Fm = _force(kind[l], P, S, l, dm)
                    if Fm > peakF[k]:
                        peakF[k] = Fm
                        peakF_t[k] = t - dt + sx * dt
                D1[k] = dn
                R1[k] = rn
        else:
            for k in range(pk_links.size):
                a = nonneg(lleft[k])
                b = nonneg(lright[k])
                D1[k] = u[a] - u[b] - lgap[k]
                R1[k] = v[a] - v[b]
        if b_run:
            turn = _any_body_turn(f_run, fd_run, use_dash, im_run, A1)
        else:
            turn = _any_body_turn_at(f, fd, use_dash, inv_mass, pk_bodies, A1)
        if turn:
            for k in range(pk_bodies.size):
                b = pk_bodies[k]
                vn = v[b]
                an = (f[b] + (fd[b] if use_dash else 0.0)) * inv_mass[b]
                if A1[k] > 0.0 and an <= 0.0:
                    vm, sx = _hermite_max(V1[k], A1[k], vn, an, dt)
                    if vm > peakV[k]:
                        peakV[k] = vm
                        peakV_t[k] = t - dt + sx * dt
                V1[k] = vn
                A1[k] = an
        elif b_run:
            _keep_body_rates(v_run, f_run, fd_run, use_dash, im_run, V1, A1)
        else:
            _keep_body_rates_at(v, f, fd, use_dash, inv_mass, pk_bodies, V1, A1)
        # --- commit the state of state-carrying links (full steps only)
        if stateful:
            _each_commit(u, left, right, P, S, gap_eff, order, kstart, acc, ml)

        if step == next_rec:
            next_rec += every
            _record(r, t, u, v, F, rF, rv, ru, rlinks, rbodies, out_t, out_F, out_v, out_u)
            r += 1
        if step == next_chk:
            next_chk += chk_every
            ok = _energy_row(c, t, u, v, mass, inv_mass, f_ext, use_ext, left, right, P, S,
                             gap_l, seg, seg_kind, mb, ml, ke_m, pe_m, acc, wb, out_E, eK0)
            c += 1
            if not ok:
                _keep(W, F, f, fd, wb, r, c)
                return 1, step
    _keep(W, F, f, fd, wb, r, c)
    return 0, step1


@nb.njit(cache=True)
def _keep(W, F, f, fd, wb, r, c):
    """Carry the working arrays and counters of a chunk over to the next."""
    # explicit loops: slice assignment costs numba ~2 s of compilation
    for i in range(F.size):
        W.F[i] = F[i]
    for i in range(f.size):
        W.f[i] = f[i]
        W.fd[i] = fd[i]
        W.wb[i] = wb[i]
    W.cnt[0] = r
    W.cnt[1] = c


@nb.njit(cache=True)
def finish(Pk, W, t_end):
    """A maximum still rising at the end of the run is the last value."""
    for k in range(Pk.links.size):
        l = Pk.links[k]
        if W.F[l] > Pk.F[k]:
            Pk.F[k] = W.F[l]
            Pk.F_t[k] = t_end
    for k in range(Pk.bodies.size):
        if W.V1[k] > Pk.V[k]:
            Pk.V[k] = W.V1[k]
            Pk.V_t[k] = t_end


@nb.njit(cache=True)
def stability_dt(Lk, d, inv_mass, soft_floor):
    """Verlet limit ``2 / w_max`` [s] from Gershgorin's bound on the tangent stiffness.

    ``w_max^2 <= max_i inv_mass_i * sum_{links l at i} 2 k_l`` with ``k_l`` the kind's
    time-step stiffness once link l's approach has reached ``d[l]`` (negative
    approaches count as 0). For kinds whose stiffness is unbounded at first touch
    (``softening``) and ``soft_floor``, it is taken at 1 % of d.
    """
    load = np.zeros(inv_mass.size)
    P = Lk.PT.T
    for l in range(Lk.left.size):
        kd = Lk.kind[l]
        dl = max(d[l], 0.0)
        if soft_floor and _softening(kd, P, l):
            dl *= 0.01
        kt = _stiffness(kd, P, Lk.S, l, dl)
        load[Lk.left[l]] += 2.0 * kt
        load[Lk.right[l]] += 2.0 * kt
    lam = 0.0
    for i in range(inv_mass.size):
        lam = max(lam, load[i] * inv_mass[i])
    if lam <= 0.0:
        return math.inf
    return 2.0 / math.sqrt(lam)


@nb.njit(cache=True)
def approach_bound(Lk, u0, energy, f_tot):
    """A-priori largest approach of every link [m], shape (L,).

    Each link could at most take all the available ``energy`` [J] on top of what it
    stores at ``u0``, plus twice the static approach under the total external force
    ``f_tot`` [N] (work that gravity or precompression does as the chain moves is not
    in the initial energy).
    """
    nl = Lk.left.size
    out = np.empty(nl)
    P = Lk.PT.T
    for l in range(nl):
        kd = Lk.kind[l]
        d0 = _approach(u0, Lk, l)
        if not Lk.bond[l]:
            d0 = max(d0, 0.0)
        e = energy + _energy(kd, P, Lk.S, l, d0)
        b = _d_energy(kd, P, l, e)
        if f_tot > 0.0:
            b += 2.0 * _d_force(kd, P, l, f_tot)
        out[l] = b
    return out


@nb.njit(cache=True)
def valid_approaches(Lk):
    """Largest approach [m] each link's law is calibrated for (inf for closed forms),
    shape (L,)."""
    P = Lk.PT.T
    out = np.empty(Lk.left.size)
    for l in range(out.size):
        out[l] = _valid(Lk.kind[l], P, l)
    return out


@nb.njit(cache=True)
def any_softening(Lk):
    """True when any link's kind is softening (stiffness unbounded at first touch)."""
    P = Lk.PT.T
    for l in range(Lk.left.size):
        if _softening(Lk.kind[l], P, l):
            return True
    return False


# ---------------------------------------------------------------- numba cache guard
def _guard_cache() -> None:
    """Drop this module's numba cache when the law registry changed since it was made.

    numba keys a cached function on its own file only; the laws and the generated loops
    the kernel calls live in other files, so a changed or added kind would otherwise be
    served stale code.
    """
    cache_dir = Path(start.stats.cache_path)
    stamp = cache_dir / "granular-kernel-registry.sha256"
    fp = _links.fingerprint()
    try:
        if stamp.is_file() and stamp.read_text().strip() == fp:
            return
        stem = Path(__file__).stem
        for p in list(cache_dir.glob(f"{stem}.*.nbi")) + list(cache_dir.glob(f"{stem}.*.nbc")):
            p.unlink(missing_ok=True)
        cache_dir.mkdir(parents=True, exist_ok=True)
        tmp = stamp.with_suffix(f".{os.getpid()}.tmp")
        tmp.write_text(fp + "\n")
        os.replace(tmp, stamp)
    except OSError:  # pragma: no cover - read-only cache: numba then compiles anyway
        pass


_guard_cache()

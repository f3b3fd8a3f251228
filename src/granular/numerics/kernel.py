"""Numba kernels: link forces, energies and the velocity-Verlet loop.

:func:`link_forces` (any topology) serves both integrators, the Verlet loop here and
the scipy reference in :mod:`granular.numerics.integrate`, so they integrate the same
right-hand side; the Verlet loop also has faster loops for plain chains
(:func:`link_layout`), tested to give the same run.

Optional physics terms are switched by boolean arguments that are tested once per
step around their own loops: a scene that does not use a term pays one predictable
branch per step for it, nothing per body or link (measured in ``benchmarks/``).

Link kinds dispatch inside the link loop on an integer code; in a homogeneous chain
the branch is always the same and predicted. The cost of the power law dominates the
loop: Hertz is ``d*sqrt(d)`` (~2 ns), every other exponent ``exp(n log d)`` (~7 ns).
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

__all__ = ["link_forces", "chain_forces", "link_layout", "energies", "verlet",
           "stability_dt"]

# Keep in sync with contact.LinkKind (numba needs plain module-level ints).
POWER = 0
HERTZ = 1
PALMGREN = 2
BOND = 3

# Link layouts (see link_layout)
GENERAL = 0
CHAIN = 1
CHAIN_HERTZ = 2
CHAIN_MIN_LINKS = 64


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
    if np.all(kind == HERTZ):
        return CHAIN_HERTZ
    # the called gather routine pays off only for long chains (measured: 1.9e8 against
    # 3.4e8 particle-steps/s at L = 31, 4.1e8 against 3.7e8 at L = 71)
    return CHAIN if L >= CHAIN_MIN_LINKS else GENERAL


@nb.njit(cache=True, inline="always")
def _law(kind: int, K: float, n: float, d: float) -> float:
    """Force of one link at approach d (gap already subtracted for contacts)."""
    if kind == HERTZ:
        dp = max(d, 0.0)
        return K * dp * math.sqrt(dp)
    elif kind == BOND:
        return K * d
    elif d > 0.0:
        # exp(n log d) costs ~7 ns against ~8 ns for libm pow and ~23 ns for
        # d*cbrt(cbrt(d)) (measured, numba 0.68): Palmgren takes the same route
        if kind == PALMGREN:
            return K * d * math.exp(math.log(d) * (1.0 / 9.0))
        return K * math.exp(n * math.log(d))
    return 0.0


@nb.njit(cache=True, inline="always")
def _approach(u, left, right, kind, gap, l):
    """Approach of link l [m]: compression > 0, net of the gap for contacts."""
    d = u[left[l]] - u[right[l]]
    if kind[l] != BOND:
        d -= gap[l]
    return d


@nb.njit(cache=True)
def link_forces(u, v, left, right, kind, K, n, gap, f_ext, use_ext, dashpot, use_dash,
                F, f, fd, dmax, track=True):
    """Evaluate all link forces and accumulate them on the bodies.

    Parameters
    ----------
    u, v : float64[B]
        Displacements [m] and velocities [m/s] (v is used by the dashpot only).
    left, right, kind : int64[L]
    K, n, gap : float64[L]
    f_ext : float64[B]
        Constant external force [N]; read only when ``use_ext``.
    dashpot : float64[L]
        Dashpot coefficient [N s/m]; read only when ``use_dash``.
    F : float64[L]
        Out: elastic link force [N], compression positive.
    f : float64[B]
        Out: elastic + external force on each body [N].
    fd : float64[B]
        Out: dashpot force on each body [N] (zeroed only when ``use_dash``).
    dmax : float64[L]
        In/out: largest approach seen per link [m] (for the stability margin).
    track : bool
        Update dmax (the composition schemes update it at full steps only).
    """
    nb_ = u.size
    for i in range(nb_):
        f[i] = 0.0
    if use_ext:
        for i in range(nb_):
            f[i] = f_ext[i]
    for l in range(left.size):
        i = left[l]
        j = right[l]
        k = kind[l]
        d = u[i] - u[j]
        if k != BOND:
            d -= gap[l]
        Fl = _law(k, K[l], n[l], d)
        F[l] = Fl
        f[i] -= Fl
        f[j] += Fl
        if track:
            dmax[l] = max(dmax[l], d)
    if use_dash:
        _dashpot_forces(u, v, left, right, kind, gap, dashpot, fd)


@nb.njit(cache=True)
def _dashpot_forces(u, v, left, right, kind, gap, dashpot, fd):
    """Dashpot force ``c (v_l - v_r)`` of every closed link (bonds: always) on the bodies."""
    for i in range(fd.size):
        fd[i] = 0.0
    for l in range(left.size):
        i = left[l]
        j = right[l]
        d = u[i] - u[j]
        if kind[l] != BOND:
            d -= gap[l]
        if d > 0.0 or kind[l] == BOND:
            c = dashpot[l] * (v[i] - v[j])
            fd[i] -= c
            fd[j] += c


@nb.njit(cache=True)
def chain_forces(u, v, left, right, kind, K, n, gap, f_ext, use_ext, dashpot, use_dash,
                 F, f, fd, dmax, track):
    """:func:`link_forces` for a plain chain (link l joins bodies l and l+1, B = L + 1).

    The forces are gathered, ``f_i = F_(i-1) - F_i``, instead of scattered. The
    all-Hertz chain has its own branch-free copy of this loop inside
    :func:`verlet` (see there).
    """
    L = left.size
    for l in range(L):
        k = kind[l]
        d = u[l] - u[l + 1]
        if k != BOND:
            d -= gap[l]
        F[l] = _law(k, K[l], n[l], d)
        if track:
            dmax[l] = max(dmax[l], d)
    _gather(F, f)
    if use_ext:
        for i in range(f.size):
            f[i] += f_ext[i]
    if use_dash:
        _dashpot_forces(u, v, left, right, kind, gap, dashpot, fd)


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
def energies(u, v, mass, inv_mass, left, right, kind, K, n, gap, f_ext, use_ext):
    """Kinetic energy of mobile bodies and potential energy (links + f_ext) [J]."""
    ke = 0.0
    for i in range(u.size):
        if inv_mass[i] > 0.0:
            ke += 0.5 * mass[i] * v[i] * v[i]
    pe = 0.0
    for l in range(left.size):
        d = u[left[l]] - u[right[l]]
        if kind[l] == BOND:
            pe += 0.5 * K[l] * d * d
        else:
            d -= gap[l]
            if d > 0.0:
                if kind[l] == HERTZ:
                    pe += 0.4 * K[l] * d * d * math.sqrt(d)
                else:
                    pe += K[l] * d ** (n[l] + 1.0) / (n[l] + 1.0)
    if use_ext:
        for i in range(u.size):
            pe -= f_ext[i] * u[i]
    return ke, pe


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
    B = 2.0 * (y0 - y1) + h * (r0 + r1)
    # p'(s)/h-scaled: h r0 + 2 A s + 3 B s^2 = 0 with p'(0) > 0 >= p'(1)
    c0 = h * r0
    if abs(B) < 1e-14 * (abs(A) + abs(c0)):
        sx = -c0 / (2.0 * A) if A != 0.0 else 1.0
    else:
        disc = max(A * A - 3.0 * B * c0, 0.0)
        q = -(A + math.copysign(math.sqrt(disc), A))
        s1 = q / (3.0 * B)
        s2 = c0 / q if q != 0.0 else 2.0
        sx = s1 if 0.0 <= s1 <= 1.0 else s2
    sx = min(max(sx, 0.0), 1.0)
    ymax = y0 + c0 * sx + A * sx * sx + B * sx * sx * sx
    return ymax, sx


@nb.njit(cache=True)
def _kick(v, f, fd, use_dash, mass, inv_mass, fric, use_fric, onsite, use_onsite, h, first,
          impulse):
    """Half-step kick with the velocity-dependent terms.

    Per mobile body: on-site damping over h (exact exponential) *before* the force kick
    in the opening half (``first``) and *after* it in the closing half, so that the
    step is symmetric and second order; then ``v1 = vd + h (f + fd)/m``; then Coulomb
    friction (slow by ``mu g h`` without reversing, so that a body held by less than
    ``mu m g`` sticks; friction is non-smooth and first order). The kinetic-energy
    change splits exactly into ``[m (vd - v0) + h f + h fd + m (v2 - v1)] (v0 + v2)/2``;
    all but the elastic part are booked as dissipation, so the balance measures the
    integrator's error on the elastic forces. A stuck body books nothing (static
    friction does no work). A kinematic body keeps its velocity; the dashpot of its
    contact does work ``-fd v`` on the chain, booked as input (and, where it is
    dissipated, as dissipation), and adds to its impulse.

    Returns
    -------
    w_diss, w_in : float
        Energy removed by dissipation and put in by kinematic bodies' dashpots [J].
    """
    if not (use_dash or use_fric or use_onsite):
        for i in range(v.size):
            v[i] += h * f[i] * inv_mass[i]
        return 0.0, 0.0
    w = 0.0
    win = 0.0
    for i in range(v.size):
        v0 = v[i]
        if inv_mass[i] == 0.0:
            if use_dash:
                impulse[i] += h * fd[i]
                win -= h * fd[i] * v0
                w -= h * fd[i] * v0
            continue
        vd = v0
        if use_onsite and first and onsite[i] > 0.0:
            vd = v0 * math.exp(-onsite[i] * h)
        a = f[i]
        if use_dash:
            a += fd[i]
        v1 = vd + h * a * inv_mass[i]
        v2 = v1
        if use_onsite and not first and onsite[i] > 0.0:
            v2 = v2 * math.exp(-onsite[i] * h)
        if use_fric and fric[i] > 0.0:
            dv = fric[i] * h
            if v2 > dv:
                v2 -= dv
            elif v2 < -dv:
                v2 += dv
            else:
                v2 = 0.0
        vm = 0.5 * (v0 + v2)
        if use_dash:
            w -= h * fd[i] * vm
        w -= mass[i] * ((vd - v0) + (v2 - v1)) * vm
        v[i] = v2
    return w, win


@nb.njit(cache=True)
def verlet(u, v, mass, inv_mass, left, right, kind, K, n, gap,
           f_ext, use_ext, fric, use_fric, onsite, use_onsite, dashpot, use_dash,
           dt, nsteps, kin_idx, subs, layout,
           rec_every, rec_links, rec_bodies, rec_F, rec_v, rec_u, out_F, out_v, out_u, out_t,
           chk_every, out_E,
           pk_links, pk_bodies, peakF, peakF_t, peakV, peakV_t, dmax, impulse):
    """Integrate with velocity Verlet (kick-drift-kick) or a composition of it, in place.

    Dissipative terms act inside the kicks (:func:`_kick`), which books the work they
    remove: on-site damping split symmetrically about the force kicks, the dashpot at
    the opening velocity in the opening kick and at the (predicted) closing velocity in
    the closing kick, both second order; Coulomb friction (non-smooth) is first order.

    Parameters
    ----------
    u, v : float64[B]
        Initial state, overwritten with the final state.
    kin_idx : int64[k]
        Kinematic bodies (inv_mass == 0): their impulse and input work are booked.
    layout : int
        :func:`link_layout` of the link arrays (which force routine runs).
    subs : float64[s]
        Substep weights of one step: ``[1.0]`` is velocity Verlet (order 2); the
        triple jump ``[w1, w0, w1]`` (Yoshida 1990) is order 4 for conservative systems.
    rec_every : int
        Record the time series every rec_every steps (sample 0 is t = 0).
    rec_links, rec_bodies : int64[..]
        Recorded links and bodies; ``rec_F/rec_v/rec_u`` choose the fields.
    out_F, out_v, out_u : float64[R, ..]
        Time series (R = nsteps // rec_every + 1); arrays of shape (0, 0) when off.
    out_t : float64[R]
    chk_every : int
        Energy samples every chk_every steps into out_E[C, 5] = (t, KE, PE, W_diss, W_in).
    pk_links, pk_bodies : int64[..]
        Links and bodies whose maxima (force, velocity) are tracked every step.
    peakF, peakF_t, peakV, peakV_t : float64[..]
        Out: maxima (cubic Hermite refinement between steps) and their times [s].
    dmax : float64[L]
        Out: largest approach per link [m].
    impulse : float64[B]
        Out: time integral of the force acting on each kinematic body [N s].

    Returns
    -------
    status : int
        0 done; 1 the state became non-finite (stopped at that check).
    steps : int
        Steps taken.
    w_diss, w_in : float
        Energy removed by dissipation and put in by kinematic bodies [J].
    """
    nbod = u.size
    nl = left.size
    F = np.zeros(nl)
    f = np.zeros(nbod)
    fd = np.zeros(nbod)
    vstar = np.zeros(nbod)  # predicted end-of-step velocity (dashpot only)
    # previous step's approach and approach rate per tracked link, velocity and
    # acceleration per tracked body: maxima between steps from cubic Hermite data
    D1 = np.zeros(pk_links.size)
    R1 = np.zeros(pk_links.size)
    V1 = np.zeros(pk_bodies.size)
    A1 = np.zeros(pk_bodies.size)
    if layout == GENERAL:
        link_forces(u, v, left, right, kind, K, n, gap, f_ext, use_ext, dashpot, use_dash,
                    F, f, fd, dmax)
    else:
        chain_forces(u, v, left, right, kind, K, n, gap, f_ext, use_ext, dashpot, use_dash,
                     F, f, fd, dmax, True)
    for k in range(pk_links.size):
        l = pk_links[k]
        D1[k] = _approach(u, left, right, kind, gap, l)
        R1[k] = v[left[l]] - v[right[l]]
        peakF[k] = F[l]
        peakF_t[k] = 0.0
    for k in range(pk_bodies.size):
        b = pk_bodies[k]
        V1[k] = v[b]
        A1[k] = (f[b] + (fd[b] if use_dash else 0.0)) * inv_mass[b]
        peakV[k] = V1[k]
        peakV_t[k] = 0.0
    w_diss = 0.0
    w_in = 0.0
    p_in_old = 0.0
    for k in range(kin_idx.size):
        p_in_old -= f[kin_idx[k]] * v[kin_idx[k]]

    r = 0
    c = 0
    # sample 0
    out_t[0] = 0.0
    if rec_F:
        for k in range(rec_links.size):
            out_F[0, k] = F[rec_links[k]]
    if rec_v:
        for k in range(rec_bodies.size):
            out_v[0, k] = v[rec_bodies[k]]
    if rec_u:
        for k in range(rec_bodies.size):
            out_u[0, k] = u[rec_bodies[k]]
    ke, pe = energies(u, v, mass, inv_mass, left, right, kind, K, n, gap, f_ext, use_ext)
    out_E[0, 0] = 0.0
    out_E[0, 1] = ke
    out_E[0, 2] = pe
    out_E[0, 3] = 0.0
    out_E[0, 4] = 0.0
    r = 1
    c = 1
    # Without velocity-dependent terms the closing half kick of a substep and the
    # opening half kick of the next act with the same forces: they are applied as one
    # pass (fused with the drift), which halves the passes over the bodies for small N.
    fast = not (use_dash or use_fric or use_onsite)
    for step in range(1, nsteps + 1):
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
                wd, wi = _kick(v, f, fd, use_dash, mass, inv_mass, fric, use_fric, onsite,
                               use_onsite, hh, True, impulse)
                w_diss += wd
                w_in += wi
                # drift (kinematic bodies move at their own constant velocity)
                for i in range(nbod):
                    u[i] += h * v[i]
            if kin_idx.size > 0:
                for k in range(kin_idx.size):
                    impulse[kin_idx[k]] += hh * f[kin_idx[k]]
            last = sub == subs.size - 1
            if layout == CHAIN_HERTZ:
                # The hottest case, written out here rather than called: on local
                # arrays LLVM proves the loop free of aliasing and vectorizes it, and
                # the call with its ~20 array arguments is gone (measured: 5.7e8
                # against 1.4e8 particle-steps/s at N = 20). Same law as _law(HERTZ),
                # checked by tests/unit/test_kernel.py.
                for l in range(nl):
                    d = u[l] - u[l + 1] - gap[l]
                    dp = max(d, 0.0)
                    F[l] = K[l] * dp * math.sqrt(dp)
                if last:
                    for l in range(nl):
                        dmax[l] = max(dmax[l], u[l] - u[l + 1] - gap[l])
                _gather(F, f)
                if use_ext:
                    for i in range(nbod):
                        f[i] += f_ext[i]
                if use_dash:
                    _dashpot_forces(u, v, left, right, kind, gap, dashpot, fd)
            elif layout == CHAIN:
                chain_forces(u, v, left, right, kind, K, n, gap, f_ext, use_ext, dashpot,
                             use_dash, F, f, fd, dmax, last)
            else:
                link_forces(u, v, left, right, kind, K, n, gap, f_ext, use_ext, dashpot,
                            use_dash, F, f, fd, dmax, last)
            if kin_idx.size > 0:
                p_in = 0.0
                for k in range(kin_idx.size):
                    ik = kin_idx[k]
                    impulse[ik] += hh * f[ik]
                    p_in -= f[ik] * v[ik]
                w_in += hh * (p_in_old + p_in)
                p_in_old = p_in
            if fast:
                pend = hh
            else:
                if use_dash:
                    # the closing kick needs the dashpot at the *end* velocity (a
                    # trapezoid in the velocity, for second order): predict it with the
                    # half-step dashpot force, then evaluate the dashpot there
                    for i in range(nbod):
                        vstar[i] = v[i] + hh * (f[i] + fd[i]) * inv_mass[i]
                    _dashpot_forces(u, vstar, left, right, kind, gap, dashpot, fd)
                wd, wi = _kick(v, f, fd, use_dash, mass, inv_mass, fric, use_fric, onsite,
                               use_onsite, hh, False, impulse)
                w_diss += wd
                w_in += wi
                if use_dash:
                    # the next opening kick uses the dashpot at the full-step velocity
                    _dashpot_forces(u, v, left, right, kind, gap, dashpot, fd)
        if fast:
            for i in range(nbod):
                v[i] += pend * f[i] * inv_mass[i]

        t = step * dt
        # --- maxima between steps (force is monotonic in the approach)
        for k in range(pk_links.size):
            l = pk_links[k]
            dn = _approach(u, left, right, kind, gap, l)
            rn = v[left[l]] - v[right[l]]
            if R1[k] > 0.0 and rn <= 0.0:
                dm, sx = _hermite_max(D1[k], R1[k], dn, rn, dt)
                Fm = _law(kind[l], K[l], n[l], dm)
                if Fm > peakF[k]:
                    peakF[k] = Fm
                    peakF_t[k] = t - dt + sx * dt
            D1[k] = dn
            R1[k] = rn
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

        if step % rec_every == 0:
            out_t[r] = t
            if rec_F:
                for k in range(rec_links.size):
                    out_F[r, k] = F[rec_links[k]]
            if rec_v:
                for k in range(rec_bodies.size):
                    out_v[r, k] = v[rec_bodies[k]]
            if rec_u:
                for k in range(rec_bodies.size):
                    out_u[r, k] = u[rec_bodies[k]]
            r += 1
        if step % chk_every == 0:
            ke, pe = energies(u, v, mass, inv_mass, left, right, kind, K, n, gap, f_ext,
                              use_ext)
            out_E[c, 0] = t
            out_E[c, 1] = ke
            out_E[c, 2] = pe
            out_E[c, 3] = w_diss
            out_E[c, 4] = w_in
            c += 1
            if not (math.isfinite(ke) and math.isfinite(pe)):
                return 1, step, w_diss, w_in
    # a maximum still rising at the end is the last value
    for k in range(pk_links.size):
        l = pk_links[k]
        if F[l] > peakF[k]:
            peakF[k] = F[l]
            peakF_t[k] = nsteps * dt
    for k in range(pk_bodies.size):
        if V1[k] > peakV[k]:
            peakV[k] = V1[k]
            peakV_t[k] = nsteps * dt
    return 0, nsteps, w_diss, w_in


@nb.njit(cache=True)
def stability_dt(left, right, kind, K, n, d, inv_mass, soft_floor):
    """Verlet limit ``2 / w_max`` [s] from Gershgorin's bound on the tangent stiffness.

    ``w_max^2 <= max_i inv_mass_i * sum_{links l at i} 2 k_l`` with ``k_l`` the tangent
    stiffness ``n K d^(n-1)`` at approach ``d[l]`` (K for bonds and n = 1; 0 where
    ``d <= 0``). For n < 1 and ``soft_floor`` the stiffness is taken at 1 % of d.
    """
    load = np.zeros(inv_mass.size)
    for l in range(left.size):
        if kind[l] == BOND or n[l] == 1.0:
            kt = K[l]
        else:
            dl = max(d[l], 0.0)
            if soft_floor and n[l] < 1.0:
                dl *= 0.01
            if dl > 0.0:
                kt = n[l] * K[l] * math.exp((n[l] - 1.0) * math.log(dl))
            else:
                # an unloaded contact adds no stiffness (for n < 1 the a-priori bound
                # always has dl > 0, and a link that never closed during a run
                # carried none)
                kt = 0.0
        load[left[l]] += 2.0 * kt
        load[right[l]] += 2.0 * kt
    lam = 0.0
    for i in range(inv_mass.size):
        lam = max(lam, load[i] * inv_mass[i])
    if lam <= 0.0:
        return math.inf
    return 2.0 / math.sqrt(lam)

"""Numba kernels: internal forces element by element, contact, the explicit step loop.

Arrays of a model (all bodies concatenated; ``nn`` nodes, ``ne`` elements):

* ``X, u, v`` (nn, 2): reference coordinates, displacements [m], velocities [m/s];
  component 0 along the chain axis ``a``, 1 across it ``s``;
* ``minv`` (nn, 2): inverse lumped mass [1/kg], 0 on a DOF held by symmetry;
* ``conn`` (ne, 6), ``dN`` (ne, 3, 6, 2), ``Nq`` (ne, 3, 6), ``rq``, ``wq`` (ne, 3):
  see :class:`granular.fe_dynamics.elements.ElementData`;
* per element ``lam, mu, rho, cd, Le``: Lame constants [Pa], density, dilatational
  speed [m/s] and the characteristic length of the bulk viscosity [m].

Contact surfaces are polylines through the boundary nodes (vertices and midside
nodes), stored as CSR: surface ``k`` is ``snode[sptr[k]:sptr[k+1]]``, ordered away
from the chain axis; ``sw[sptr[k] + j, g]`` is the weight [m^2] of Gauss point ``g``
of its segment ``j`` (reference length x Gauss weight x out-of-plane measure).

**Contact: smoothed penalty on a Gauss-point integrated gap.** The contact energy is
``sum_q w_q phi(g_q)``: ``g_q`` the penetration at Gauss point ``q`` of a surface
segment, measured along the chain axis to the other surface (a graph ``a(s)`` near
the axis, linear between its nodes), and ``phi`` the energy of the pressure law

    p(g) = 0 (g <= 0),   k g^2 / (2 g0) (0 < g < g0),   k (g - g0/2) (g >= g0),

``k`` [Pa/m] the penalty stiffness, ``g0`` [m] the smoothing depth. The nodal forces
are the exact gradient of that energy (also with respect to the lateral positions,
through the other surface's slope), so the contact is conservative and the energy
balance closes on it. ``k`` and ``g0`` are those of one surface's penalty layer, which
is what a body pressing on a rigid wall feels; between two bodies the two layers act in
series (``k/2`` on the total overlap, smoothing depth ``2 g0``), and each surface is in
turn the "slave" whose Gauss points are tested against the other, with half of that
each (no master-slave bias). Two identical bodies meeting at ``+-V/2`` are then exactly
one body on a rigid wall at ``V/2`` (tested).

Why this does not chatter where a node-to-node penalty does: a node-to-node penalty
switches a node's full stiffness on at first touch, and a contact node hit at the
approach speed ``v`` rings at its own period ``~ h / c`` with a force
``~ rho c v h`` per unit area of the element, which at 0.1 m/s exceeds the quasi-static
force of a thin tube. With the quadratic onset a node's stiffness rises over the
penetration ``g0``: for ``g0 / v`` long against ``h / c`` the node is brought to the
other surface's speed adiabatically and no such ringing is excited. ``g0`` is chosen
from the mesh and the impact speed (:mod:`.model`) and is far below the approach.
"""

from __future__ import annotations

import numpy as np
from numba import njit

__all__ = ["internal_forces", "advance", "compute_forces", "penalty"]


@njit(cache=True, inline="always")
def penalty(g: float, k: float, g0: float) -> tuple[float, float]:
    """Pressure [Pa] and energy per unit area [J/m^2] of the smoothed penalty at g."""
    if g <= 0.0:
        return 0.0, 0.0
    if g < g0:
        return 0.5 * k * g * g / g0, k * g * g * g / (6.0 * g0)
    return k * (g - 0.5 * g0), k * g0 * g0 / 6.0 + 0.5 * k * (g * g - g0 * g)


@njit(cache=True)
def internal_forces(u, v, conn, dN, Nq, rq, wq, lam, mu, rho, cd, Le, axisym, linear,
                    bulk, b1, b2, f):
    """Add the internal forces [N] to ``f`` (nn, 2); return (strain energy [J], viscous
    power [W]).

    Total-Lagrangian St. Venant-Kirchhoff (``linear`` False): ``F = I + grad u``,
    ``E = (H + H^T + H^T H) / 2``, ``S = lam tr(E) I + 2 mu E``, ``P = F S``; the
    axisymmetric hoop stretch ``F_tt = 1 + u_r / r``. Small strain (``linear`` True):
    ``sigma = lam tr(eps) I + 2 mu eps``. Bulk viscosity (``bulk``): ABAQUS/Explicit's
    pressure ``q = rho Le eps_v' (b1 cd + b2^2 Le |eps_v'|)``, the quadratic term only
    in compression (``eps_v' < 0``), added as a Cauchy pressure ``J q F^-T``.
    """
    se = 0.0
    pv = 0.0
    ne = conn.shape[0]
    for e in range(ne):
        le = lam[e]
        me = mu[e]
        for q in range(dN.shape[1]):
            H00 = 0.0
            H01 = 0.0
            H10 = 0.0
            H11 = 0.0
            hh = 0.0
            for i in range(6):
                n = conn[e, i]
                da = dN[e, q, i, 0]
                ds = dN[e, q, i, 1]
                ua = u[n, 0]
                us = u[n, 1]
                H00 += ua * da
                H01 += ua * ds
                H10 += us * da
                H11 += us * ds
                if axisym:
                    hh += us * Nq[e, q, i]
            r = rq[e, q]
            if axisym:
                hh /= r
            w = wq[e, q]
            if linear:
                e01 = 0.5 * (H01 + H10)
                tr = H00 + H11 + hh
                P00 = le * tr + 2.0 * me * H00
                P11 = le * tr + 2.0 * me * H11
                P01 = 2.0 * me * e01
                P10 = P01
                Ptt = le * tr + 2.0 * me * hh
                se += 0.5 * w * (P00 * H00 + P11 * H11 + 2.0 * P01 * e01 + Ptt * hh)
                F00 = 1.0
                F01 = 0.0
                F10 = 0.0
                F11 = 1.0
                Ftt = 1.0
            else:
                F00 = 1.0 + H00
                F01 = H01
                F10 = H10
                F11 = 1.0 + H11
                Ftt = 1.0 + hh
                E00 = H00 + 0.5 * (H00 * H00 + H10 * H10)
                E11 = H11 + 0.5 * (H01 * H01 + H11 * H11)
                E01 = 0.5 * (H01 + H10) + 0.5 * (H00 * H01 + H10 * H11)
                Ett = hh + 0.5 * hh * hh
                tr = E00 + E11 + Ett
                S00 = le * tr + 2.0 * me * E00
                S11 = le * tr + 2.0 * me * E11
                S01 = 2.0 * me * E01
                Stt = le * tr + 2.0 * me * Ett
                P00 = F00 * S00 + F01 * S01
                P01 = F00 * S01 + F01 * S11
                P10 = F10 * S00 + F11 * S01
                P11 = F10 * S01 + F11 * S11
                Ptt = Ftt * Stt
                se += w * (0.5 * le * tr * tr
                           + me * (E00 * E00 + E11 * E11 + 2.0 * E01 * E01 + Ett * Ett))
            if bulk:
                G00 = 0.0
                G01 = 0.0
                G10 = 0.0
                G11 = 0.0
                gt = 0.0
                for i in range(6):
                    n = conn[e, i]
                    da = dN[e, q, i, 0]
                    ds = dN[e, q, i, 1]
                    G00 += v[n, 0] * da
                    G01 += v[n, 0] * ds
                    G10 += v[n, 1] * da
                    G11 += v[n, 1] * ds
                    if axisym:
                        gt += v[n, 1] * Nq[e, q, i]
                if axisym:
                    gt /= r
                det = F00 * F11 - F01 * F10
                rate = (G00 * F11 - G01 * F10 - G10 * F01 + G11 * F00) / det + gt / Ftt
                J = det * Ftt
                visc = b1 * cd[e]
                if rate < 0.0:
                    visc -= b2 * b2 * Le[e] * rate
                qv = rho[e] * Le[e] * rate * visc
                Jq = J * qv
                # P_v = J q F^-T
                P00 += Jq * F11 / det
                P01 -= Jq * F10 / det
                P10 -= Jq * F01 / det
                P11 += Jq * F00 / det
                Ptt += Jq / Ftt
                pv += w * Jq * rate
            for i in range(6):
                n = conn[e, i]
                da = dN[e, q, i, 0]
                ds = dN[e, q, i, 1]
                f[n, 0] += w * (P00 * da + P01 * ds)
                if axisym:
                    f[n, 1] += w * (P10 * da + P11 * ds + Ptt * Nq[e, q, i] / r)
                else:
                    f[n, 1] += w * (P10 * da + P11 * ds)
    return se, pv


@njit(cache=True)
def _search(sm, s):
    """Index j of the segment [sm[j], sm[j+1]) holding s; -1 outside [sm[0], sm[-1])."""
    n = sm.shape[0]
    if s < sm[0] or s >= sm[n - 1]:
        return -1
    lo = 0
    hi = n - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if sm[mid] <= s:
            lo = mid
        else:
            hi = mid
    return lo


@njit(cache=True)
def _pass(X, u, slave, ws, master, sign, gxi, k, g0, f, flags):
    """One slave-to-master pass; returns (force along a on the slave side's body
    towards the master [N], energy [J]). ``sign`` +1: the slave surface faces +a (it
    belongs to the left body), -1: it faces -a."""
    nm = master.shape[0]
    am = np.empty(nm)
    sm = np.empty(nm)
    for j in range(nm):
        n = master[j]
        am[j] = X[n, 0] + u[n, 0]
        sm[j] = X[n, 1] + u[n, 1]
        if j > 0 and sm[j] <= sm[j - 1]:
            flags[1] = 1  # the master surface is no longer a graph a(s)
    lim = am.min() if sign > 0 else am.max()
    force = 0.0
    energy = 0.0
    ns = slave.shape[0]
    for j in range(ns - 1):
        n1 = slave[j]
        n2 = slave[j + 1]
        a1 = X[n1, 0] + u[n1, 0]
        s1 = X[n1, 1] + u[n1, 1]
        a2 = X[n2, 0] + u[n2, 0]
        s2 = X[n2, 1] + u[n2, 1]
        if sign > 0 and max(a1, a2) <= lim:
            continue
        if sign < 0 and min(a1, a2) >= lim:
            continue
        for g in range(gxi.shape[0]):
            xi = gxi[g]
            aq = (1.0 - xi) * a1 + xi * a2
            sq = (1.0 - xi) * s1 + xi * s2
            m = _search(sm, sq)
            if m < 0:
                continue
            ds = sm[m + 1] - sm[m]
            eta = (sq - sm[m]) / ds
            slope = (am[m + 1] - am[m]) / ds
            fa = am[m] + eta * (am[m + 1] - am[m])
            gap = sign * (aq - fa)
            if gap <= 0.0:
                continue
            p, phi = penalty(gap, k, g0)
            w = ws[j, g]
            energy += w * phi
            fp = w * p
            force += fp
            if j == ns - 2 or m == nm - 2:
                flags[0] = 1  # contact at the last segment of a contact surface
            # F = -w p dgap/dx
            f[n1, 0] -= sign * fp * (1.0 - xi)
            f[n2, 0] -= sign * fp * xi
            f[n1, 1] += sign * fp * slope * (1.0 - xi)
            f[n2, 1] += sign * fp * slope * xi
            mm1 = master[m]
            mm2 = master[m + 1]
            f[mm1, 0] += sign * fp * (1.0 - eta)
            f[mm2, 0] += sign * fp * eta
            f[mm1, 1] -= sign * fp * slope * (1.0 - eta)
            f[mm2, 1] -= sign * fp * slope * eta
    return force, energy


@njit(cache=True)
def _flat(X, u, surf, ws, pos, comp, sign, gxi, k, g0, f, flags):
    """Surface against a rigid plane ``x_comp = pos``; ``sign`` +1: the plane is on the
    +x_comp side. Returns (force on the plane along +x_comp [N], energy [J])."""
    force = 0.0
    energy = 0.0
    ns = surf.shape[0]
    for j in range(ns - 1):
        n1 = surf[j]
        n2 = surf[j + 1]
        c1 = X[n1, comp] + u[n1, comp]
        c2 = X[n2, comp] + u[n2, comp]
        if sign * (max(c1, c2) if sign > 0 else min(c1, c2)) <= sign * pos:
            continue
        for g in range(gxi.shape[0]):
            xi = gxi[g]
            gap = sign * ((1.0 - xi) * c1 + xi * c2 - pos)
            if gap <= 0.0:
                continue
            p, phi = penalty(gap, k, g0)
            w = ws[j, g]
            energy += w * phi
            fp = w * p
            force += sign * fp
            if j == ns - 2:
                flags[0] = 1
            f[n1, comp] -= sign * fp * (1.0 - xi)
            f[n2, comp] -= sign * fp * xi
    return force, energy


@njit(cache=True)
def _law(d, lx, lf, le):
    """Force [N] and energy [J] of a piecewise-linear law (lx, lf) at approach d, with
    le the cumulative energies at lx; beyond the last point the last slope goes on."""
    if d <= 0.0:
        return 0.0, 0.0
    n = lx.shape[0]
    j = n - 2
    for i in range(n - 1):
        if d < lx[i + 1]:
            j = i
            break
    slope = (lf[j + 1] - lf[j]) / (lx[j + 1] - lx[j])
    x = d - lx[j]
    return lf[j] + slope * x, le[j] + lf[j] * x + 0.5 * slope * x * x


@njit(cache=True)
def _striker(X, u, surf, lw, pos, lx, lf, le, f):
    """A rigid striker on the -a side of a surface whose force follows a 1D law of the
    approach ``d = pos - sum_n lw_n (X_n + u_n)_a`` (the weights: a uniform pressure
    over the patch, summing to 1), spread over the patch by the same weights (work
    conjugate, so conservative). Returns (force on the striker along +a, energy)."""
    abar = 0.0
    for j in range(surf.shape[0]):
        n = surf[j]
        abar += lw[j] * (X[n, 0] + u[n, 0])
    F, e = _law(pos - abar, lx, lf, le)
    if F != 0.0:
        for j in range(surf.shape[0]):
            f[surf[j], 0] += F * lw[j]
    return -F, e


@njit(cache=True)
def compute_forces(X, u, v, conn, dN, Nq, rq, wq, lam, mu, rho, cd, Le, axisym, linear,
                   bulk, b1, b2, sptr, snode, sw, gxi, ipairs, wsurf, wsign, wpos,
                   gsurf, gpos, k, g0, wlaw, lw, lx, lf, le, fint, fc, iforce, wforce,
                   flags):
    """Internal and contact forces at (u, v). ``fint``, ``fc`` (nn, 2) are overwritten;
    ``iforce`` (n_interfaces,), ``wforce`` (n_walls,) receive the contact forces [N]
    (interfaces: compressive > 0; walls: along +a on the wall). A wall with
    ``wlaw[i] = 1`` is a rigid striker whose force follows the law ``(lx, lf, le)``
    over the patch weights ``lw`` (aligned with ``snode``). Returns (strain energy,
    contact energy, viscous power)."""
    fint[:] = 0.0
    fc[:] = 0.0
    se, pv = internal_forces(u, v, conn, dN, Nq, rq, wq, lam, mu, rho, cd, Le, axisym,
                             linear, bulk, b1, b2, fint)
    ce = 0.0
    # the two surfaces' penalty layers in series (k/2 on the total overlap, smoothing
    # depth 2 g0), shared by the two passes (half each): k/4 per pass
    kq = 0.25 * k
    g2 = 2.0 * g0
    for i in range(ipairs.shape[0]):
        sl = ipairs[i, 0]
        sr = ipairs[i, 1]
        left = snode[sptr[sl]:sptr[sl + 1]]
        right = snode[sptr[sr]:sptr[sr + 1]]
        wl = sw[sptr[sl]:sptr[sl + 1]]
        wr = sw[sptr[sr]:sptr[sr + 1]]
        fa, ea = _pass(X, u, left, wl, right, 1, gxi, kq, g2, fc, flags)
        fb, eb = _pass(X, u, right, wr, left, -1, gxi, kq, g2, fc, flags)
        iforce[i] = fa + fb
        ce += ea + eb
    for i in range(wsurf.shape[0]):
        sk = wsurf[i]
        surf = snode[sptr[sk]:sptr[sk + 1]]
        if wlaw[i] == 1:
            fw, ew = _striker(X, u, surf, lw[sptr[sk]:sptr[sk + 1]], wpos[i], lx, lf, le,
                              fc)
        else:
            ws = sw[sptr[sk]:sptr[sk + 1]]
            fw, ew = _flat(X, u, surf, ws, wpos[i], 0, wsign[i], gxi, k, g0, fc, flags)
        wforce[i] = fw
        ce += ew
    for i in range(gsurf.shape[0]):
        sk = gsurf[i]
        surf = snode[sptr[sk]:sptr[sk + 1]]
        ws = sw[sptr[sk]:sptr[sk + 1]]
        _, eg = _flat(X, u, surf, ws, gpos[i], 1, 1, gxi, k, g0, fc, flags)
        ce += eg
    return se, ce, pv


@njit(cache=True)
def advance(nsteps, dt, t0, X, u, v, acc, mass, minv, conn, dN, Nq, rq, wq, lam, mu, rho,
            cd, Le, axisym, linear, bulk, b1, b2, sptr, snode, sw, gxi, ipairs, wsurf,
            wsign, wpos, wvel, wacc, wminv, gsurf, gpos, k, g0, wlaw, lw, lx, lf, le, fint,
            fc, iforce, wforce, flags, energy0, diss, rec_every, rec_t, rec_if, rec_wf,
            rec_en, rec_i0, peak_if, tpeak_if, peak_wf, tpeak_wf, probe, rec_probe):
    """Advance ``nsteps`` central-difference (velocity Verlet) steps of ``dt`` [s].

    ``acc`` (nn, 2) and ``wacc`` hold the accelerations at the start and are updated.
    Every ``rec_every`` steps the time, interface and wall forces, the probes' a
    velocities and the energies ``(kinetic, strain, contact, dissipated, total)`` are
    written at row ``rec_i0 + i`` of the ``rec_*`` arrays; the interface and wall force
    peaks (and their times) are tracked at every step. ``diss`` (1,) accumulates the
    viscous work. Stops early (returning the steps done) when the total energy exceeds
    ten times ``energy0`` (an instability). Returns (steps done, records written).
    """
    t = t0
    nrec = 0
    nn = u.shape[0]
    nw = wpos.shape[0]
    for step in range(nsteps):
        for n in range(nn):
            v[n, 0] += 0.5 * dt * acc[n, 0]
            v[n, 1] += 0.5 * dt * acc[n, 1]
            u[n, 0] += dt * v[n, 0]
            u[n, 1] += dt * v[n, 1]
        for i in range(nw):
            wvel[i] += 0.5 * dt * wacc[i]
            wpos[i] += dt * wvel[i]
        se, ce, pv = compute_forces(X, u, v, conn, dN, Nq, rq, wq, lam, mu, rho, cd, Le,
                                    axisym, linear, bulk, b1, b2, sptr, snode, sw, gxi,
                                    ipairs, wsurf, wsign, wpos, gsurf, gpos, k, g0, wlaw,
                                    lw, lx, lf, le, fint, fc, iforce, wforce, flags)
        for n in range(nn):
            acc[n, 0] = (fc[n, 0] - fint[n, 0]) * minv[n, 0]
            acc[n, 1] = (fc[n, 1] - fint[n, 1]) * minv[n, 1]
            v[n, 0] += 0.5 * dt * acc[n, 0]
            v[n, 1] += 0.5 * dt * acc[n, 1]
        for i in range(nw):
            # the wall's reaction: minus the force the body puts on it
            wacc[i] = wforce[i] * wminv[i]
            wvel[i] += 0.5 * dt * wacc[i]
        diss[0] += dt * pv
        t += dt
        for i in range(iforce.shape[0]):
            if iforce[i] > peak_if[i]:
                peak_if[i] = iforce[i]
                tpeak_if[i] = t
        for i in range(nw):
            fw = abs(wforce[i])
            if fw > peak_wf[i]:
                peak_wf[i] = fw
                tpeak_wf[i] = t
        if (step + 1) % rec_every == 0:
            ke = 0.0
            for n in range(nn):
                ke += 0.5 * mass[n] * ((v[n, 0] * v[n, 0]) * (minv[n, 0] > 0.0)
                                       + (v[n, 1] * v[n, 1]) * (minv[n, 1] > 0.0))
            for i in range(nw):
                if wminv[i] > 0.0:
                    ke += 0.5 * wvel[i] * wvel[i] / wminv[i]
            r = rec_i0 + nrec
            if r < rec_t.shape[0]:
                rec_t[r] = t
                for i in range(iforce.shape[0]):
                    rec_if[r, i] = iforce[i]
                for i in range(nw):
                    rec_wf[r, i] = abs(wforce[i])
                for i in range(probe.shape[0]):
                    rec_probe[r, i] = v[probe[i], 0]
                rec_en[r, 0] = ke
                rec_en[r, 1] = se
                rec_en[r, 2] = ce
                rec_en[r, 3] = diss[0]
                rec_en[r, 4] = ke + se + ce + diss[0]
                nrec += 1
            if not (ke + se + ce < 10.0 * energy0):
                return step + 1, nrec
    return nsteps, nrec

"""A chain of deformable bodies: assembly, time step, run, checks.

A :class:`Chain` is a line of :class:`Body` s along the axis ``a`` (body 0 first),
touching at rest (or with given gaps), optionally closed by a fixed rigid wall on the
right and struck on the left by a rigid flat of given mass (a moving wall). Every body
is a half section (:mod:`.meshes`) in plane strain or axisymmetric kinematics, with its
own materials per layer and its own initial velocity along the axis (the striker is
simply the body that moves). :func:`run` integrates it with central differences on the
HRZ-lumped six-node triangles (:mod:`.elements`, :mod:`.kernels`) and refuses a run
whose energy balance misses its bound.

Energy balance: ``E = KE + SE + CE + W_visc`` (kinetic, strain, contact-penalty energy,
work of the bulk viscosity) is constant for this closed system (fixed walls do no
work; a moving flat's kinetic energy is in KE). The error is ``max_t |E(t) - E(0)|``
over ``E(0)`` (the impact energy), sampled at every record.
"""

from __future__ import annotations

import math
import time as _time
from dataclasses import dataclass, field
from typing import Literal

import numpy as np

from granular.base.errors import RunRefused, SceneError
from granular.base.materials import Material

from . import kernels
from .elements import element_omega2, lame, precompute
from .meshes import BodyMesh

__all__ = ["Body", "Flat", "Striker", "Options", "Chain", "Result", "run", "stable_step"]

Kinematics = Literal["plane_strain", "axisymmetric"]


@dataclass(frozen=True)
class Body:
    """One deformable body of the chain.

    Attributes
    ----------
    mesh : BodyMesh
        Its half section, centred at the origin.
    materials : tuple of Material
        One per layer of the mesh (innermost first).
    velocity : float
        Initial velocity along the chain axis [m/s] (the striker's impact speed).
    label : str
    """

    mesh: BodyMesh
    materials: tuple[Material, ...]
    velocity: float = 0.0
    label: str = ""


@dataclass(frozen=True)
class Flat:
    """A rigid frictionless flat (plane ``a = const``) touching the chain's first body.

    Attributes
    ----------
    mass : float
        Its mass [kg] (for the whole cylinder of length l in plane strain; for the
        whole body of revolution axisymmetric).
    velocity : float
        Initial velocity along +a [m/s].
    """

    mass: float
    velocity: float


@dataclass(frozen=True)
class Striker:
    """An external rigid body (e.g. a sphere striker of a plane-strain chain) whose
    force on body 0 follows a given 1D law.

    The law's approach is ``d = x_s - a_bar``: ``x_s`` the striker's position, ``a_bar``
    the mean axial position of a patch of body 0's left contact surface (``s <=
    patch``), weighted as a uniform pressure over it; its force ``F(d)`` is spread over
    the patch by the same weights (plane strain: over the cylinder's length, the
    patch's out-of-plane measure). Work-conjugate, so conservative. The law must be
    the *local* contact law (e.g. Hertz's sphere on a cylinder): the FE resolves the
    body's own deformation below the patch, which a law measured between body centres
    would count twice.

    Attributes
    ----------
    mass : float
        [kg], > 0.
    velocity : float
        Initial velocity along +a [m/s].
    approach, force : array, shape (m,)
        The law, piecewise linear through ``(approach_i, force_i)`` [m, N], starting at
        (0, 0), approaches increasing, forces non-decreasing; the last slope continues.
    patch : float
        Half-width of the loaded patch [m], > 0 (at least one surface segment).
    """

    mass: float
    velocity: float
    approach: tuple[float, ...]
    force: tuple[float, ...]
    patch: float


@dataclass(frozen=True)
class Options:
    """Kinematics, contact and integration settings.

    Attributes
    ----------
    kinematics : {"plane_strain", "axisymmetric"}
    length : float
        Cylinder length l [m] (plane strain: forces and masses are for the whole
        length-l cylinder).
    large_deformation : bool
        Total-Lagrangian St. Venant-Kirchhoff (True) or small strain (False).
    penalty_factor : float
        Penalty stiffness ``k = penalty_factor * E' / h_c`` [Pa/m], ``E' = E / (1 -
        nu^2)`` of the softest contact material and ``h_c`` the shortest contact-surface
        segment, in (0, 1e3].
    smoothing : float or None
        Smoothing depth ``g0`` [m]; default ``smoothing_periods * v_max * h_c / c_d``
        (see :mod:`.kernels`).
    smoothing_periods : float
        Local transit times ``h_c / c_d`` over which a node entering contact at the
        impact speed is brought to rest, > 0. Larger values smooth the onset more but
        add about ``g0`` to the approach, which matters where the contact mesh is
        coarser than the contact half-width (two solid cylinders at 0.5 m/s on 140 um
        segments, contact half-width 50 um: peak 604 N with 20 periods, 608 N with 3,
        617 N with 3 and ``penalty_factor`` 10; 641 N on 36 um segments).
    n_gauss : int
        Gauss points per contact segment, 1 to 8.
    safety : float
        ``dt = safety * 2 / w_max`` (w_max the element-and-penalty bound), in (0, 1].
    energy_tolerance : float
        Largest accepted relative energy error, > 0.
    bulk_viscosity : bool
        ABAQUS/Explicit's bulk viscosity (linear ``b1``, quadratic ``b2``).
    b1, b2 : float
    guide : float or None
        Lateral rigid frictionless guide walls at ``s = +-guide`` [m] (half the inner
        width of the guide), or None.
    wall : bool
        A fixed rigid wall touching the last body on the right.
    """

    kinematics: Kinematics = "plane_strain"
    length: float = 0.01905
    large_deformation: bool = True
    penalty_factor: float = 2.0
    smoothing: float | None = None
    smoothing_periods: float = 3.0
    n_gauss: int = 4
    safety: float = 0.8
    energy_tolerance: float = 1e-4
    bulk_viscosity: bool = False
    b1: float = 0.06
    b2: float = 1.2
    guide: float | None = None
    wall: bool = True

    def check(self) -> None:
        if self.kinematics not in ("plane_strain", "axisymmetric"):
            raise SceneError("options.kinematics", "must be 'plane_strain' or "
                                                   f"'axisymmetric', got {self.kinematics!r}")
        _in("options.length", self.length, 0.0, math.inf, "m")
        _in("options.penalty_factor", self.penalty_factor, 0.0, 1e3, "-", hi_closed=True)
        _in("options.smoothing_periods", self.smoothing_periods, 0.0, 1e6, "-")
        if self.smoothing is not None:
            _in("options.smoothing", self.smoothing, 0.0, 1.0, "m")
        if not (isinstance(self.n_gauss, int) and 1 <= self.n_gauss <= 8):
            raise SceneError("options.n_gauss", f"must be an integer in [1, 8], got "
                                                f"{self.n_gauss!r}")
        _in("options.safety", self.safety, 0.0, 1.0, "-", hi_closed=True)
        _in("options.energy_tolerance", self.energy_tolerance, 0.0, 1.0, "-")
        _in("options.b1", self.b1, -1e-300, 10.0, "-")
        _in("options.b2", self.b2, -1e-300, 10.0, "-")
        if self.guide is not None:
            _in("options.guide", self.guide, 0.0, math.inf, "m")


def _in(key: str, x: float, lo: float, hi: float, unit: str, hi_closed: bool = False
        ) -> None:
    ok = isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x) and (
        lo < x < hi or (hi_closed and x == hi))
    if not ok:
        rb = "]" if hi_closed else ")"
        raise SceneError(key, f"must be a number in ({lo:.4g}, {hi:.4g}{rb} ({unit}), got {x!r}")


@dataclass
class Chain:
    """An assembled chain (all bodies' arrays concatenated; see :mod:`.kernels`).

    Build with :func:`Chain.build`; the arrays are what the kernel needs.
    """

    bodies: tuple[Body, ...]
    options: Options
    flat: Flat | None
    right_flat: Flat | None
    X: np.ndarray
    mass: np.ndarray
    minv: np.ndarray
    v0: np.ndarray
    conn: np.ndarray
    ed: object
    lam: np.ndarray
    mu: np.ndarray
    rho: np.ndarray
    cd: np.ndarray
    Le: np.ndarray
    sptr: np.ndarray
    snode: np.ndarray
    sw: np.ndarray
    gxi: np.ndarray
    ipairs: np.ndarray
    wsurf: np.ndarray
    wsign: np.ndarray
    wpos0: np.ndarray
    wvel0: np.ndarray
    wminv: np.ndarray
    gsurf: np.ndarray
    gpos: np.ndarray
    wlaw: np.ndarray
    lw: np.ndarray
    lx: np.ndarray
    lf: np.ndarray
    le: np.ndarray
    k: float
    g0: float
    h_contact: float
    omega_el: float
    omega_pen: float
    transit: float
    node_offset: np.ndarray
    centres: np.ndarray
    info: dict = field(default_factory=dict)

    @property
    def n_nodes(self) -> int:
        return int(self.X.shape[0])

    @property
    def n_elements(self) -> int:
        return int(self.conn.shape[0])

    @property
    def dt(self) -> float:
        """Stable step [s]: ``safety * 2 / sqrt(w_el^2 + w_pen^2)``; with bulk
        viscosity times ``sqrt(1 + b1^2) - b1`` (ABAQUS's damped limit)."""
        o = self.options
        d = o.safety * 2.0 / math.hypot(self.omega_el, self.omega_pen)
        if o.bulk_viscosity:
            d *= math.sqrt(1.0 + o.b1**2) - o.b1
        return d

    @classmethod
    def build(cls, bodies: list[Body] | tuple[Body, ...], options: Options | None = None,
              gaps: list[float] | None = None, flat: Flat | None = None,
              right_flat: Flat | None = None, striker: Striker | None = None) -> Chain:
        """Assemble bodies left to right.

        Parameters
        ----------
        bodies : list of Body, length N >= 1
        options : Options
        gaps : list of float, optional
            Initial gap [m] between body i and i+1 (length N - 1), default 0 (touching).
        flat : Flat, optional
            A rigid flat striking body 0 from the left.
        right_flat : Flat, optional
            Makes the right wall (``options.wall`` must be on) a moving rigid flat of
            that mass and velocity (e.g. ``-V``: a cylinder squeezed between two flats,
            the set-up of the static calibration).
        striker : Striker, optional
            An external rigid striker on body 0 with its own 1D law (not with ``flat``).
        """
        o = options or Options()
        o.check()
        bodies = tuple(bodies)
        if not bodies:
            raise SceneError("bodies", "at least one body is needed")
        if gaps is None:
            gaps = [0.0] * (len(bodies) - 1)
        if len(gaps) != len(bodies) - 1 or any(not (g >= 0 and math.isfinite(g))
                                               for g in gaps):
            raise SceneError("gaps", f"need {len(bodies) - 1} finite gaps >= 0 (m), got "
                                     f"{gaps!r}")
        axisym = o.kinematics == "axisymmetric"
        Xs, conns, rhos, lams, mus, cds, v0s, offs, cents = [], [], [], [], [], [], [], [], []
        off = 0
        a_c = 0.0
        for ib, b in enumerate(bodies):
            m = b.mesh
            if len(b.materials) != len(m.radii):
                raise SceneError(f"bodies[{ib}].materials",
                                 f"need one material per layer ({len(m.radii)}), got "
                                 f"{len(b.materials)}")
            if not math.isfinite(b.velocity):
                raise SceneError(f"bodies[{ib}].velocity", "must be finite (m/s)")
            amin = float(m.X[:, 0].min())
            if ib > 0:
                prev = bodies[ib - 1].mesh
                a_c += float(prev.X[:, 0].max()) - amin + gaps[ib - 1]
            X = m.X.copy()
            X[:, 0] += a_c
            cents.append(a_c)
            Xs.append(X)
            conns.append(m.conn + off)
            for arr, vals in ((rhos, [x.rho for x in b.materials]),
                              (lams, [lame(x.E, x.nu)[0] for x in b.materials]),
                              (mus, [lame(x.E, x.nu)[1] for x in b.materials])):
                arr.append(np.asarray(vals)[m.layer])
            lam_b, mu_b, rho_b = lams[-1], mus[-1], rhos[-1]
            cds.append(np.sqrt((lam_b + 2 * mu_b) / rho_b))
            v0 = np.zeros((m.n_nodes, 2))
            v0[:, 0] = b.velocity
            v0s.append(v0)
            offs.append(off)
            off += m.n_nodes
        X = np.vstack(Xs)
        conn = np.vstack(conns)
        rho = np.concatenate(rhos)
        lam = np.concatenate(lams)
        mu = np.concatenate(mus)
        cd = np.concatenate(cds)
        ed = precompute(X, conn, rho, axisym, o.length)
        mass = np.zeros(X.shape[0])
        np.add.at(mass, conn.ravel(), ed.mass.ravel())
        if np.any(mass <= 0):
            raise RunRefused("a node has no mass (an unconnected node in a mesh)")
        minv = np.repeat((1.0 / mass)[:, None], 2, axis=1)
        for ib, b in enumerate(bodies):
            minv[offs[ib] + b.mesh.axis, 1] = 0.0
        v0 = np.vstack(v0s)
        v0[minv == 0.0] = 0.0
        w2 = element_omega2(ed, lam, mu, axisym)
        # the length for the bulk viscosity: the one whose transit time is the
        # element's own stable step, L_e = c_d * 2 / w_e
        Le = cd * 2.0 / np.sqrt(w2)
        # contact surfaces: (right, left[, outer]) of every body
        gxi, gw = np.polynomial.legendre.leggauss(o.n_gauss)
        gxi = 0.5 * (gxi + 1.0)
        gw = 0.5 * gw
        surf_nodes: list[np.ndarray] = []
        for ib, b in enumerate(bodies):
            surf_nodes += [offs[ib] + b.mesh.right, offs[ib] + b.mesh.left]
            if o.guide is not None:
                surf_nodes.append(offs[ib] + b.mesh.outer)
        sptr = np.zeros(len(surf_nodes) + 1, dtype=np.int64)
        sptr[1:] = np.cumsum([s.size for s in surf_nodes])
        snode = np.concatenate(surf_nodes).astype(np.int64)
        sw = np.zeros((snode.size, o.n_gauss))
        seg_len = []
        for k_s in range(len(surf_nodes)):
            nodes = snode[sptr[k_s]:sptr[k_s + 1]]
            P = X[nodes]
            L = np.hypot(*(P[1:] - P[:-1]).T)
            seg_len.append(L)
            sq = P[:-1, 1, None] * (1 - gxi) + P[1:, 1, None] * gxi
            meas = 2.0 * np.pi * sq if axisym else np.full_like(sq, 2.0 * o.length)
            sw[sptr[k_s]:sptr[k_s + 1] - 1] = L[:, None] * gw[None, :] * meas
        nsurf_b = 3 if o.guide is not None else 2
        ipairs = np.array([[nsurf_b * i, nsurf_b * (i + 1) + 1]
                           for i in range(len(bodies) - 1)], dtype=np.int64).reshape(-1, 2)
        wsurf, wsign, wpos, wvel, wminv = [], [], [], [], []
        if o.wall:
            last = bodies[-1].mesh
            wsurf.append(nsurf_b * (len(bodies) - 1))
            wsign.append(1)
            wpos.append(cents[-1] + float(last.X[:, 0].max()))
            if right_flat is None:
                wvel.append(0.0)
                wminv.append(0.0)
            else:
                _in("right_flat.mass", right_flat.mass, 0.0, math.inf, "kg")
                if not math.isfinite(right_flat.velocity):
                    raise SceneError("right_flat.velocity", "must be finite (m/s)")
                wvel.append(right_flat.velocity)
                wminv.append(1.0 / right_flat.mass)
        elif right_flat is not None:
            raise SceneError("right_flat", "needs options.wall = True (it replaces the "
                                           "fixed right wall)")
        if flat is not None:
            _in("flat.mass", flat.mass, 0.0, math.inf, "kg")
            if not math.isfinite(flat.velocity):
                raise SceneError("flat.velocity", "must be finite (m/s)")
            wsurf.append(1)
            wsign.append(-1)
            wpos.append(float(bodies[0].mesh.X[:, 0].min()))
            wvel.append(flat.velocity)
            wminv.append(1.0 / flat.mass)
        wlaw = [0] * len(wsurf)
        lw = np.zeros(snode.size)
        lx = np.array([0.0, 1.0])
        lf = np.zeros(2)
        le = np.zeros(2)
        if striker is not None:
            if flat is not None:
                raise SceneError("striker", "a chain takes a flat or a striker, not both")
            lx, lf, le = _law_table(striker)
            _in("striker.mass", striker.mass, 0.0, math.inf, "kg")
            if not math.isfinite(striker.velocity):
                raise SceneError("striker.velocity", "must be finite (m/s)")
            nodes = snode[sptr[1]:sptr[2]]
            wseg = sw[sptr[1]:sptr[2] - 1].sum(axis=1)
            # uniform pressure over the patch: each segment's weight to its two nodes
            inside = X[nodes[1:], 1] <= striker.patch * (1 + 1e-9)
            if not inside.any():
                raise SceneError("striker.patch", f"must cover at least one contact "
                                 f"segment (> {X[nodes[1], 1]:.3g} m), got "
                                 f"{striker.patch!r}")
            wl = np.zeros(nodes.size)
            np.add.at(wl, np.arange(nodes.size - 1)[inside], 0.5 * wseg[inside])
            np.add.at(wl, np.arange(1, nodes.size)[inside], 0.5 * wseg[inside])
            wl /= wl.sum()
            lw[sptr[1]:sptr[2]] = wl
            wsurf.append(1)
            wsign.append(-1)
            wpos.append(float(np.sum(wl * X[nodes, 0])))
            wvel.append(striker.velocity)
            wminv.append(1.0 / striker.mass)
            wlaw.append(1)
        gsurf = np.array([nsurf_b * i + 2 for i in range(len(bodies))]
                         if o.guide is not None else [], dtype=np.int64)
        gpos = np.full(gsurf.size, o.guide if o.guide is not None else 0.0)
        # penalty: stiffness from the softest contact material and the finest segment
        contact_surfs = [k_s for k_s in range(len(surf_nodes)) if k_s % nsurf_b < 2]
        h_c = float(min(seg_len[k_s].min() for k_s in contact_surfs))
        es = min(x.E / (1 - x.nu**2) for b in bodies for x in b.materials[-1:])
        k = o.penalty_factor * es / h_c
        c_d = float(cd.max())
        v_max = max([abs(b.velocity) for b in bodies]
                    + [abs(f.velocity) for f in (flat, right_flat, striker) if f is not None]
        + [1e-6])
        g0 = (o.smoothing if o.smoothing is not None
              else o.smoothing_periods * v_max * h_c / c_d)
        # penalty frequency bound: every surface node's tributary area times k over its
        # mass; x4 for the two passes of a body pair and the coupling of both sides
        trib = np.zeros(X.shape[0])
        for k_s in range(len(surf_nodes)):
            nodes = snode[sptr[k_s]:sptr[k_s + 1]]
            wseg = sw[sptr[k_s]:sptr[k_s + 1] - 1]
            np.add.at(trib, nodes[:-1], wseg @ (1 - gxi))
            np.add.at(trib, nodes[1:], wseg @ gxi)
        w_pen2 = 4.0 * k * float(np.max(trib / mass))
        for fl, nodes in ((flat, offs[0] + bodies[0].mesh.left),
                          (right_flat, offs[-1] + bodies[-1].mesh.right)):
            if fl is not None:
                w_pen2 = max(w_pen2, 4.0 * k * float(trib[nodes].sum()) / fl.mass)
        if striker is not None:
            # the law's stiffest segment between the striker and the patch's nodes
            kt = float(np.max(np.diff(lf) / np.diff(lx)))
            pm = lw[sptr[1]:sptr[2]] / mass[snode[sptr[1]:sptr[2]]]
            w_pen2 = max(w_pen2, 2.0 * kt * (1.0 / striker.mass + float(pm.max())))
        elem_len = np.sqrt(2.0 * np.abs(_areas(X, conn)))
        transit = float((elem_len / cd).min())
        return cls(bodies=bodies, options=o, flat=flat, right_flat=right_flat, X=X,
                   mass=mass, minv=minv, v0=v0, conn=conn, ed=ed, lam=lam, mu=mu, rho=rho,
                   cd=cd, Le=Le, sptr=sptr,
                   snode=snode, sw=sw, gxi=gxi, ipairs=ipairs,
                   wsurf=np.array(wsurf, dtype=np.int64), wsign=np.array(wsign, np.int64),
                   wpos0=np.array(wpos, dtype=float), wvel0=np.array(wvel, dtype=float),
                   wminv=np.array(wminv, dtype=float), gsurf=gsurf, gpos=gpos,
                   wlaw=np.array(wlaw, dtype=np.int64), lw=lw, lx=lx, lf=lf, le=le, k=k,
                   g0=float(g0), h_contact=h_c, omega_el=float(np.sqrt(w2.max())),
                   omega_pen=math.sqrt(w_pen2), transit=transit,
                   node_offset=np.array(offs, dtype=np.int64),
                   centres=np.array(cents, dtype=float),
                   info={"elements": int(conn.shape[0]), "nodes": int(X.shape[0]),
                         "h_contact": h_c, "penalty": k, "g0": float(g0)})

    def body_mass(self, i: int) -> float:
        """Mass of body i [kg] (whole body)."""
        lo = self.node_offset[i]
        hi = self.node_offset[i + 1] if i + 1 < len(self.bodies) else self.n_nodes
        return float(self.mass[lo:hi].sum())


def _law_table(st: Striker) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    x = np.asarray(st.approach, dtype=float).ravel()
    f = np.asarray(st.force, dtype=float).ravel()
    if x.size < 2 or x.size != f.size or not (np.all(np.isfinite(x))
                                               and np.all(np.isfinite(f))):
        raise SceneError("striker.approach", "the law needs >= 2 finite points, as many "
                                             "forces as approaches (m, N)")
    if x[0] != 0.0 or f[0] != 0.0:
        raise SceneError("striker.approach", "the law must start at (0 m, 0 N)")
    if np.any(np.diff(x) <= 0) or np.any(np.diff(f) < 0):
        raise SceneError("striker.force", "approaches must increase and forces must not "
                                          "decrease")
    if f[-1] <= 0:
        raise SceneError("striker.force", "the law's forces are all zero")
    e = np.concatenate([[0.0], np.cumsum(0.5 * (f[1:] + f[:-1]) * np.diff(x))])
    return x, f, e


def _areas(X: np.ndarray, conn: np.ndarray) -> np.ndarray:
    a, b, c = X[conn[:, 0]], X[conn[:, 1]], X[conn[:, 2]]
    return 0.5 * ((b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1])
                  - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0]))


def stable_step(chain: Chain) -> dict:
    """The step and its ingredients: ``dt`` [s], the element bound ``2 / w_el`` [s],
    the penalty bound ``2 / w_pen`` [s] and the smallest element's dilatational transit
    time ``sqrt(2 A) / c_d`` [s] (for comparison)."""
    return {"dt": chain.dt, "element": 2.0 / chain.omega_el,
            "penalty": 2.0 / chain.omega_pen, "transit": chain.transit}


@dataclass
class Result:
    """A run's records and checks.

    Attributes
    ----------
    t : ndarray, shape (n_rec,)
        Record times [s].
    interface_force : ndarray, shape (n_rec, N - 1)
        Contact force between body i and i+1 [N] (compressive > 0).
    wall_force : ndarray, shape (n_rec, n_walls)
        Force on each rigid wall [N] (the fixed right wall first, then the flat).
    energy : ndarray, shape (n_rec, 5)
        Kinetic, strain, contact, viscous work, total [J].
    probe_velocity : ndarray, shape (n_rec, n_probes)
        Axial velocity of the probe nodes [m/s].
    peak_interface, t_peak_interface : ndarray, shape (N - 1,)
        Largest interface forces [N] and their times [s], tracked at every step.
    peak_wall, t_peak_wall : ndarray, shape (n_walls,)
    dt : float
        Step [s].
    steps : int
    energy_error : float
        ``max |E(t) - E(0)| / E(0)``.
    wall_time : float
        [s]
    u, v : ndarray, shape (n_nodes, 2)
        Final displacements [m] and velocities [m/s].
    wall_position, wall_velocity : ndarray, shape (n_walls,)
        Final positions [m] and velocities [m/s] of the walls (a fixed wall stays).
    info : dict
    """

    t: np.ndarray
    interface_force: np.ndarray
    wall_force: np.ndarray
    energy: np.ndarray
    probe_velocity: np.ndarray
    peak_interface: np.ndarray
    t_peak_interface: np.ndarray
    peak_wall: np.ndarray
    t_peak_wall: np.ndarray
    dt: float
    steps: int
    energy_error: float
    wall_time: float
    u: np.ndarray
    v: np.ndarray
    wall_position: np.ndarray
    wall_velocity: np.ndarray
    info: dict

    @property
    def ns_per_element_step(self) -> float:
        """Wall time per step per element [ns]."""
        return 1e9 * self.wall_time / max(self.steps * self.info["elements"], 1)


def _separated(chain: Chain, v: np.ndarray, wvel: np.ndarray, iforce: np.ndarray,
               wforce: np.ndarray, peak_if: np.ndarray, peak_wf: np.ndarray) -> bool:
    """Every contact has closed and opened again, and every pair of neighbours (and
    every body and its walls) moves apart: the centre-of-mass velocities along the
    axis are ordered so that no gap closes any more."""
    if not (np.all(peak_if > 0) and np.all(peak_wf > 0) and np.all(iforce == 0.0)
            and np.all(wforce == 0.0)):
        return False
    nb = len(chain.bodies)
    bounds = list(chain.node_offset) + [chain.n_nodes]
    vb = np.array([float(np.sum(chain.mass[bounds[i]:bounds[i + 1]]
                                * v[bounds[i]:bounds[i + 1], 0])
                         / np.sum(chain.mass[bounds[i]:bounds[i + 1]])) for i in range(nb)])
    if np.any(np.diff(vb) < 0):
        return False
    for i in range(chain.wsurf.size):
        body = 0 if chain.wsign[i] < 0 else nb - 1
        if chain.wsign[i] * (vb[body] - wvel[i]) > 0:
            return False
    return True


def run(chain: Chain, t_end: float, n_records: int = 2000, dt: float | None = None,
        probes: np.ndarray | None = None, stop_when_separated: bool = False,
        check: bool = True, chunk: int = 20000, v_init: np.ndarray | None = None
        ) -> Result:
    """Integrate a chain from rest deformation to ``t_end`` [s].

    Parameters
    ----------
    chain : Chain
    t_end : float
        End time [s], > 0.
    n_records : int
        Records over the run (>= 2); peaks are tracked at every step regardless.
    dt : float, optional
        Step [s]; default :attr:`Chain.dt`. A larger step than the stable one is
        refused.
    probes : array of int, optional
        Global node indices whose axial velocity is recorded.
    stop_when_separated : bool
        End the run (checked every ``chunk`` steps) once every contact has closed and
        opened and the bodies move apart (:func:`_separated`).
    v_init : ndarray, shape (n_nodes, 2), optional
        Initial velocity field [m/s] instead of the bodies' rigid velocities.
    check : bool
        Refuse a run whose energy error exceeds ``options.energy_tolerance`` or whose
        contact reached the edge of a contact surface (only tests of the checks turn
        this off).

    Raises
    ------
    RunRefused
        Unstable, inaccurate, or its contact left the meshed contact surfaces.
    """
    _in("t_end", t_end, 0.0, math.inf, "s")
    if not (isinstance(n_records, int) and n_records >= 2):
        raise SceneError("n_records", f"must be an integer >= 2, got {n_records!r}")
    dt_stable = chain.dt
    if dt is None:
        dt = dt_stable
    else:
        _in("dt", dt, 0.0, dt_stable * (1 + 1e-12), "s", hi_closed=True)
    nsteps = int(math.ceil(t_end / dt))
    rec_every = max(1, nsteps // n_records)
    nrec_max = nsteps // rec_every + 2
    o = chain.options
    X = chain.X
    u = np.zeros_like(X)
    if v_init is None:
        v = chain.v0.copy()
    else:
        v = np.array(v_init, dtype=float)
        if v.shape != X.shape or not np.all(np.isfinite(v)):
            raise SceneError("v_init", f"must be a finite array of shape {X.shape} (m/s)")
        v[chain.minv == 0.0] = 0.0
    acc = np.zeros_like(X)
    fint = np.zeros_like(X)
    fc = np.zeros_like(X)
    ni = chain.ipairs.shape[0]
    nw = chain.wsurf.size
    iforce = np.zeros(ni)
    wforce = np.zeros(nw)
    flags = np.zeros(4, dtype=np.int64)
    wpos = chain.wpos0.copy()
    wvel = chain.wvel0.copy()
    wacc = np.zeros(nw)
    probes = np.zeros(0, dtype=np.int64) if probes is None else np.asarray(probes, np.int64)
    ed = chain.ed
    axisym = o.kinematics == "axisymmetric"
    common = (X, u, v)
    elem = (chain.conn, ed.dN, ed.N, ed.r, ed.w, chain.lam, chain.mu, chain.rho, chain.cd,
            chain.Le, axisym, not o.large_deformation, o.bulk_viscosity, o.b1, o.b2,
            chain.sptr, chain.snode, chain.sw, chain.gxi, chain.ipairs, chain.wsurf,
            chain.wsign)
    law = (chain.wlaw, chain.lw, chain.lx, chain.lf, chain.le)
    se, ce, _ = kernels.compute_forces(*common, *elem, wpos, chain.gsurf, chain.gpos,
                                       chain.k, chain.g0, *law, fint, fc, iforce, wforce,
                                       flags)
    acc[:] = (fc - fint) * chain.minv
    wacc[:] = wforce * chain.wminv
    ke0 = 0.5 * float(np.sum(chain.mass[:, None] * v**2 * (chain.minv > 0)))
    ke0 += float(np.sum(0.5 * wvel**2 / np.where(chain.wminv > 0, chain.wminv, np.inf)))
    e0 = ke0 + se + ce
    if not e0 > 0:
        raise SceneError("bodies", "nothing moves: give a body or the flat a velocity")
    diss = np.zeros(1)
    rec_t = np.zeros(nrec_max)
    rec_if = np.zeros((nrec_max, ni))
    rec_wf = np.zeros((nrec_max, nw))
    rec_en = np.zeros((nrec_max, 5))
    rec_pr = np.zeros((nrec_max, probes.size))
    rec_t[0] = 0.0
    rec_en[0] = (ke0, se, ce, 0.0, e0)
    rec_if[0] = iforce
    rec_wf[0] = np.abs(wforce)
    if probes.size:
        rec_pr[0] = v[probes, 0]
    nrec = 1
    peak_if = np.zeros(ni)
    tpeak_if = np.zeros(ni)
    peak_wf = np.zeros(nw)
    tpeak_wf = np.zeros(nw)
    done = 0
    t = 0.0
    t0 = _time.perf_counter()
    chunk = max(rec_every, (chunk // rec_every) * rec_every)
    while done < nsteps:
        n = min(chunk, nsteps - done)
        n_done, nr = kernels.advance(
            n, dt, t, *common, acc, chain.mass, chain.minv, *elem[:-2], chain.wsurf,
            chain.wsign, wpos, wvel, wacc, chain.wminv, chain.gsurf, chain.gpos, chain.k,
            chain.g0, *law, fint, fc, iforce, wforce, flags, e0, diss, rec_every, rec_t, rec_if,
            rec_wf, rec_en, nrec, peak_if, tpeak_if, peak_wf, tpeak_wf, probes, rec_pr)
        done += n_done
        t = done * dt
        nrec += nr
        if n_done < n:
            raise RunRefused(f"unstable: the energy grew tenfold at t = {t:.4g} s "
                             f"(dt = {dt:.3g} s, stable bound {dt_stable:.3g} s)")
        if check and flags[0]:
            raise RunRefused(f"contact reached the last segment of a contact surface at "
                             f"t <= {t:.4g} s: mesh a longer contact surface (s_contact)")
        if check and flags[1]:
            raise RunRefused(f"a contact surface is no longer a graph a(s) at t <= {t:.4g} "
                             "s (folded or rotated beyond the axial-gap contact's reach)")
        if stop_when_separated and ni + nw > 0 and _separated(chain, v, wvel, iforce,
                                                              wforce, peak_if, peak_wf):
            break
    wall = _time.perf_counter() - t0
    en = rec_en[:nrec]
    err = float(np.max(np.abs(en[:, 4] - e0)) / e0)
    if check and not err <= o.energy_tolerance:
        raise RunRefused(f"energy balance: max |E(t) - E(0)| / E(0) = {err:.3g} above the "
                         f"bound {o.energy_tolerance:.3g} (dt = {dt:.3g} s)")
    return Result(t=rec_t[:nrec].copy(), interface_force=rec_if[:nrec].copy(),
                  wall_force=rec_wf[:nrec].copy(), energy=en.copy(),
                  probe_velocity=rec_pr[:nrec].copy(), peak_interface=peak_if,
                  t_peak_interface=tpeak_if, peak_wall=peak_wf, t_peak_wall=tpeak_wf,
                  dt=float(dt), steps=int(done), energy_error=err, wall_time=wall, u=u, v=v,
                  wall_position=wpos, wall_velocity=wvel,
                  info=dict(chain.info))

"""A cylinder compressed between two flats inside a box: rigid frictionless side walls.

The text's two-tube compression test (Zhang sec. 4.1.1.1, Fig. 23(b)) ran inside a
3D-printed cubic box of inner length 19.10 mm that keeps two 19.05 mm tubes aligned:
25 um of clearance on each side for a tube that bulges sideways as it is squeezed (a
thin ring's horizontal diameter grows by about nine tenths of what its vertical one
loses). The chain experiment's guide has 19.50 mm (225 um a side). This module adds
the side walls to the quarter-section model of :mod:`.fem` without changing it:

* the walls are the lines ``x = +-(r_out + c)``; in the quarter ``x >= 0, y >= 0`` one
  wall, touched first at the side point ``(r_out, 0)`` (on the symmetry line, so the
  two tubes of the set-up touch it alike and the plane between them stays flat);
* the candidates are the x-DOFs of the outer arc's nodes near that point; unilateral
  frictionless contact, ``gap >= 0``, ``p >= 0``, ``p gap = 0``, solved with the
  flat's contact by one active-set Newton iteration (the method of
  :func:`granular.mechanics.fem.solve_nonlinear`, written here as a function of its
  own with both sets of held DOFs, so that :mod:`.fem` is unchanged);
* the side point's outward displacement is read at every load, with and without the
  walls: the free bulge tells at which compression a wall of any clearance is first
  touched.

The quarter mesh of :mod:`.mesh` is graded towards the flat's contact; near the side
point its elements are ``h_max`` (the side's contact with a rigid wall is resolved to
that size; :func:`compress_boxed` takes it a tenth of the wall thickness or finer).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.sparse.linalg import splu

from ._cholesky import NotPositiveDefinite
from .cylinders import Curve, Section, _johnson_force, _softest, hertz_half_width
from .fem import (
    Model,
    _collect,
    _Held,
    _nl_assemble,
    _response,
    _store,
    _SuperLUOnUnknowns,
    build_model,
)
from .mesh import quarter_mesh

__all__ = ["BoxedCurve", "SideWall", "side_wall", "solve_boxed", "compress_boxed",
           "clearance_of"]


def clearance_of(inner: float, a: float) -> float:
    """Clearance [m] on each side of a cylinder of diameter ``a`` [m] in a box (or a
    guide) of inner width ``inner`` [m], centred."""
    c = 0.5 * (float(inner) - float(a))
    if not c >= 0.0:
        raise ValueError(f"the box ({inner} m) is narrower than the cylinder ({a} m)")
    return c


@dataclass
class SideWall:
    """The side wall's candidates in a quarter model.

    Attributes
    ----------
    dofs : ndarray of int, shape (n,)
        x-DOFs of the outer arc's nodes near the side point, by increasing y.
    x0 : ndarray, shape (n,)
        Their initial x [m].
    side : int
        Index in ``dofs`` of the side point ``(r_out, 0)`` itself.
    """

    dofs: np.ndarray
    x0: np.ndarray
    side: int


def side_wall(model: Model, y_contact: float) -> SideWall:
    """The x-DOFs of the outer arc's boundary nodes with ``y <= y_contact`` [m]."""
    basis = model.basis
    m = basis.mesh
    R = model.mesh.r_out
    bf = m.boundary_facets()
    rn = np.hypot(m.p[0], m.p[1])
    on = np.abs(rn - R) < 1e-9 * R
    arc = bf[on[m.facets[0, bf]] & on[m.facets[1, bf]]]
    d = basis.get_dofs(facets=arc)
    dofs = np.concatenate([d.nodal.get("u^1", []), d.facet.get("u^1", [])]).astype(np.int64)
    xy = basis.doflocs
    dofs = dofs[xy[1, dofs] <= y_contact]
    dofs = dofs[np.argsort(xy[1, dofs])]
    if dofs.size < 2 or abs(xy[1, dofs[0]]) > 1e-9 * R:
        raise RuntimeError("no side-wall candidates at the side point (r_out, 0)")
    return SideWall(dofs=dofs, x0=xy[0, dofs].copy(), side=0)


def solve_boxed(model: Model, wall: SideWall, w: np.ndarray, clearance: float,
                nonlinear: bool = True, stresses: bool = True, rtol: float = 1e-7,
                max_newton: int = 40):
    """Compression at flat displacements ``w`` [m] with side walls at ``clearance``
    [m] (``inf``: no walls, the side point's bulge is still read).

    Returns
    -------
    response : granular.mechanics.fem.Response
        The flat's force per unit length, half-width, stresses, as
        :func:`granular.mechanics.fem.solve_nonlinear`.
    wall_force : ndarray, shape (m,)
        Force of the side walls on the cylinder per unit length [N/m] (both quarters
        of one wall: the whole cylinder's push on one wall).
    bulge : ndarray, shape (m,)
        Outward displacement of the side point ``(r_out, 0)`` [m].
    """
    basis = model.basis
    # the small-strain stiffness on the model's own pattern (the tangent at u = 0),
    # which the Cholesky of the free block is built for
    K_lin = None if nonlinear else _nl_assemble(model, np.zeros(basis.N))[0]

    # the assembly at the last converged state, where the next load's Newton starts
    at_u = None

    def assemble(u):
        nonlocal at_u
        if at_u is not None:
            K_r, at_u = at_u, None
            return K_r
        if nonlinear:
            return _nl_assemble(model, u)
        return K_lin, K_lin @ u

    u = np.zeros(basis.N)
    out = _collect(len(w), len(model.mesh.radii))
    wall_force = np.zeros(len(w))
    bulge = np.zeros(len(w))
    R = model.mesh.r_out
    y0 = basis.doflocs[1, model.cand]
    x_wall = R + float(clearance)
    held_top = np.zeros(model.cand.size, dtype=bool)
    held_side = np.zeros(wall.dofs.size, dtype=bool)
    for i, wi in enumerate(np.asarray(w, dtype=float)):
        # start from the last load's contact sets (at least the flat's first node)
        held_top[0] = True
        for _sweep in range(80):
            presc = np.concatenate([model.cand[held_top], wall.dofs[held_side]])
            unknown = np.setdiff1d(model.free, presc)
            target = np.concatenate([model.gap0[held_top] - wi,
                                     x_wall - wall.x0[held_side]])
            held = _Held(model, presc)
            lu = None
            last = np.inf
            for it in range(max_newton):
                K, r = assemble(u)
                dp = target - u[presc]
                res_norm = np.linalg.norm(r[unknown])
                if it > 0 and res_norm < rtol * max(
                        np.linalg.norm(r[presc]), 1e-300) and not dp.any():
                    at_u = (K, r)
                    break
                rhs = -r[unknown]
                if dp.any():  # the held nodes move: K_{unknown, presc} dp
                    v = np.zeros(basis.N)
                    v[presc] = dp
                    rhs -= (K @ v)[unknown]
                # the factorization is reused while it still shrinks the residual
                # tenfold per iteration; held DOFs keep their place in the free
                # block, so one symbolic Cholesky serves every contact set
                if lu is None or res_norm > 0.1 * last:
                    try:
                        lu = held.factor(K.data)
                    except NotPositiveDefinite:
                        lu = _SuperLUOnUnknowns(splu(K[unknown][:, unknown].tocsc()))
                last = res_norm
                du = lu.solve(rhs)
                u[unknown] += du
                u[presc] = target
                if it > 0 and np.abs(du).max() < 1e-10 * wi:
                    K, r = assemble(u)
                    at_u = (K, r)
                    break
            else:
                raise RuntimeError(f"Newton did not converge at w = {wi:.3e} m (boxed)")
            # the flat and the wall push on the section: p = -r at the held DOFs
            p_top = np.zeros(model.cand.size)
            p_top[held_top] = -r[model.cand[held_top]]
            p_side = np.zeros(wall.dofs.size)
            p_side[held_side] = -r[wall.dofs[held_side]]
            gap_top = (R - wi) - (y0 + u[model.cand])
            gap_side = x_wall - (wall.x0 + u[wall.dofs])
            tol = 1e-9 * wi
            pen_t = (~held_top) & (gap_top < -tol)
            pen_s = (~held_side) & (gap_side < -tol)
            pull_t = held_top & (p_top < 0)
            pull_s = held_side & (p_side < 0)
            if not (pen_t.any() or pen_s.any() or pull_t.any() or pull_s.any()):
                break
            held_top = (held_top & ~pull_t) | pen_t
            held_side = (held_side & ~pull_s) | pen_s
        else:
            raise RuntimeError(f"contact sets did not settle at w = {wi:.3e} m (boxed)")
        if held_side[-1]:
            raise RuntimeError("the wall contact reached the last side candidate: raise "
                               "y_contact")
        _store(out, i, model, np.maximum(p_top, 0.0), None, None, stresses,
               u_full=u.copy(), nonlinear=nonlinear)
        wall_force[i] = 2.0 * float(np.maximum(p_side, 0.0).sum())
        bulge[i] = float(u[wall.dofs[wall.side]])
    return _response(w, out), wall_force, bulge


@dataclass
class BoxedCurve:
    """A cylinder's compression with and without the side walls, on one mesh.

    Attributes
    ----------
    boxed, free : Curve
        With the walls at ``clearance``, and without (the same mesh).
    clearance : float
        Clearance on each side [m].
    wall_force : ndarray, shape (m,)
        The walls' force on the cylinder [N] (times the length).
    bulge_free, bulge_boxed : ndarray, shape (m,)
        Outward displacement of the side point [m] without and with the walls.
    """

    boxed: Curve
    free: Curve
    clearance: float
    wall_force: np.ndarray
    bulge_free: np.ndarray
    bulge_boxed: np.ndarray

    def w_touch(self, clearance: float | None = None) -> float:
        """Half compression [m] at which a wall at ``clearance`` (default the box's) is
        first touched, from the free bulge (linear between loads; NaN: not within the
        curve; 0 at zero clearance)."""
        c = self.clearance if clearance is None else float(clearance)
        if c <= 0.0:
            return 0.0
        b = self.bulge_free
        k = np.flatnonzero(b >= c)
        if not k.size:
            return float("nan")
        j = int(k[0])
        w = self.free.w
        if j == 0:
            return float(w[0] * c / b[0]) if b[0] > 0 else float(w[0])
        return float(np.interp(c, b[j - 1:j + 1], w[j - 1:j + 1]))


def compress_boxed(section: Section, w: np.ndarray, clearance: float,
                   nonlinear: bool = True, grading: float = 0.15, n_through: int = 3,
                   h_side: float | None = None, stresses: bool = True,
                   y_contact: float | None = None) -> BoxedCurve:
    """Force against half diametral compression ``w`` [m] of one cylinder between two
    flats, inside side walls at ``clearance`` [m] on each side, and without them.

    Parameters
    ----------
    section : Section
    w : array, shape (m,)
        Flat displacements [m], increasing, > 0.
    clearance : float
        Gap between the cylinder and each side wall at rest [m].
    nonlinear : bool
        Total-Lagrangian model (large rotations) instead of small strain.
    grading, n_through : float, int
        Mesh controls (:func:`granular.mechanics.mesh.quarter_mesh`).
    h_side : float, optional
        Largest element [m] (the size at the side point); default a tenth of the
        wall thickness, at most a fortieth of the radius.
    y_contact : float, optional
        Side candidates up to this height [m]; default a third of the radius.
    """
    w = np.asarray(w, dtype=float)
    if w.ndim != 1 or w.size == 0 or np.any(w <= 0) or np.any(np.diff(w) <= 0):
        raise ValueError("w must be a non-empty increasing array of positive values")
    if not clearance >= 0.0:
        raise ValueError(f"clearance must be >= 0, got {clearance}")
    R = section.r_out
    outer = section.materials[-1]
    wall_t = R - section.r_void
    if h_side is None:
        h_side = min(wall_t / 10.0, R / 40.0)
    p_hi = _johnson_force(2 * w[-1], outer, R)
    b_hi = hertz_half_width(p_hi, outer, R)
    b_lo = hertz_half_width(_johnson_force(2 * w[0], _softest(section), R), _softest(section),
                            R)
    h_min = max(b_lo / 20.0, 1e-9 * R)
    mesh = quarter_mesh(section.radii, section.r_void, h_min=h_min, grading=grading,
                        n_through=n_through, h_max=h_side)
    model = build_model(mesh, list(section.materials),
                        x_contact=min(2.0 * b_hi + 20 * h_min, 0.6 * R))
    wall = side_wall(model, R / 3.0 if y_contact is None else float(y_contact))
    L = section.length
    info = {"elements": int(mesh.t.shape[1]), "dofs": int(model.n_dofs),
            "h_min": float(h_min), "h_side": float(h_side), "grading": float(grading),
            "n_through": int(n_through), "candidates": int(model.cand.size),
            "side_candidates": int(wall.dofs.size)}
    curves = {}
    for name, c in (("free", math.inf), ("boxed", float(clearance))):
        r, fw, bulge = solve_boxed(model, wall, w, c, nonlinear=nonlinear, stresses=stresses)
        curves[name] = (Curve(section=section, w=w, force=r.force * L,
                              half_width=r.half_width, vm_max=r.vm_max,
                              vm_layer=r.vm_layer, p0=r.p0, nonlinear=nonlinear,
                              mesh_info=dict(info)), fw * L, bulge)
    return BoxedCurve(boxed=curves["boxed"][0], free=curves["free"][0],
                      clearance=float(clearance), wall_force=curves["boxed"][1],
                      bulge_free=curves["free"][2], bulge_boxed=curves["boxed"][2])

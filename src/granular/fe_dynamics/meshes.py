"""Half-section meshes of the chain's bodies (six-node triangles).

Coordinates are ``(a, s)``: ``a`` along the chain axis, ``s >= 0`` across it. The chain
axis ``s = 0`` is a line of symmetry of every body and of the loading (identical
contacts on the axis, frictionless), so only the half ``s >= 0`` is meshed:

* plane strain (cylinders, tubes, core-shell cylinders): the half cross-section; the
  other half is its mirror image, so the axis nodes are held at ``u_s = 0``;
* axisymmetric (spheres on their common axis): ``s`` is the radius ``r``, the half
  meridian section revolved about the axis is the whole body, and ``u_r = 0`` on the
  axis.

Both are built from :func:`granular.mechanics.mesh.quarter_mesh` (graded towards the
contact point, vertices exactly on every circle): the quarter ``x, y >= 0`` loaded at
``(0, R)`` is mapped by ``a = y, s = x`` onto the quarter with its contact at
``(R, 0)`` and mirrored in ``a`` for the other contact at ``(-R, 0)``. Midside nodes of
edges that lie on a circle are put on the circle (isoparametric curved edges), so the
contact surface has no faceting error at any node.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from granular.base.errors import SceneError
from granular.mechanics.mesh import quarter_mesh

__all__ = ["BodyMesh", "half_section", "strip"]


@dataclass(frozen=True)
class BodyMesh:
    """Mesh of one body's half section, centred at the origin.

    Attributes
    ----------
    X : ndarray, shape (n_nodes, 2)
        Reference node coordinates ``(a, s)`` [m].
    conn : ndarray, shape (n_elements, 6)
        Six-node triangles: vertices 0, 1, 2 counter-clockwise in ``(a, s)``, then the
        midside nodes of edges 0-1, 1-2, 2-0.
    layer : ndarray, shape (n_elements,)
        Layer index of each element (0 = innermost).
    right, left : ndarray of int
        Nodes of the contact surfaces at ``a > 0`` and ``a < 0``, ordered from the axis
        outward (increasing ``s``), vertices and midside nodes alike.
    outer : ndarray of int
        All nodes of the outer boundary, ordered by ``a`` (for lateral guides).
    axis : ndarray of int
        Nodes on ``s = 0``.
    radii : tuple of float
        Outer radius of each layer [m] (a strip: its half height).
    r_void : float
        Radius of a central void [m].
    """

    X: np.ndarray
    conn: np.ndarray
    layer: np.ndarray
    right: np.ndarray
    left: np.ndarray
    outer: np.ndarray
    axis: np.ndarray
    radii: tuple[float, ...]
    r_void: float

    @property
    def r_out(self) -> float:
        return self.radii[-1]

    @property
    def n_nodes(self) -> int:
        return int(self.X.shape[0])

    @property
    def n_elements(self) -> int:
        return int(self.conn.shape[0])

    def min_edge(self) -> float:
        """Shortest vertex-to-vertex edge [m]."""
        v = self.X[self.conn[:, :3]]
        e = np.linalg.norm(v - np.roll(v, -1, axis=1), axis=2)
        return float(e.min())


def _orient(p: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Triangles (n, 3) made counter-clockwise in the coordinates p (m, 2)."""
    a, b, c = p[t[:, 0]], p[t[:, 1]], p[t[:, 2]]
    area = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])
    t = t.copy()
    neg = area < 0
    t[neg, 1], t[neg, 2] = t[neg, 2].copy(), t[neg, 1].copy()
    return t


def _p2(p: np.ndarray, t: np.ndarray, arcs: np.ndarray, tol: float
        ) -> tuple[np.ndarray, np.ndarray]:
    """Add midside nodes to a P1 mesh (p (m, 2), t (n, 3)); midpoints of edges whose two
    vertices lie on one circle of ``arcs`` (about the origin) are moved onto it."""
    edges = np.vstack([t[:, [0, 1]], t[:, [1, 2]], t[:, [2, 0]]])
    key = np.sort(edges, axis=1)
    uniq, inv = np.unique(key, axis=0, return_inverse=True)
    mid = 0.5 * (p[uniq[:, 0]] + p[uniq[:, 1]])
    if arcs.size:
        rn = np.hypot(p[:, 0], p[:, 1])
        for r in arcs:
            on = np.abs(rn - r) < tol
            both = on[uniq[:, 0]] & on[uniq[:, 1]]
            rm = np.hypot(mid[both, 0], mid[both, 1])
            mid[both] *= (r / rm)[:, None]
    n1 = p.shape[0]
    ne = t.shape[0]
    inv = inv.ravel()
    conn = np.empty((ne, 6), dtype=np.int64)
    conn[:, :3] = t
    conn[:, 3] = n1 + inv[:ne]
    conn[:, 4] = n1 + inv[ne:2 * ne]
    conn[:, 5] = n1 + inv[2 * ne:]
    return np.vstack([p, mid]), conn


def half_section(radii: tuple[float, ...], r_void: float = 0.0, h_contact: float = 5e-5,
                 grading: float = 0.25, n_through: int = 2, h_max: float | None = None,
                 s_contact: float | None = None) -> BodyMesh:
    """Graded half-section mesh of a layered disc (or ring) with contacts at ``a = +-R``.

    Parameters
    ----------
    radii : tuple of float
        Outer radius of each layer [m], increasing (core first).
    r_void : float
        Radius of the central void [m] (0: solid).
    h_contact : float
        Element size at the two contact points [m] (the quarter mesh's ``h_min``).
    grading : float
        Growth of the element size with the distance from the contact point, in (0, 1).
    n_through : int
        Elements through the thickness of each annular layer, at least.
    h_max : float, optional
        Largest element size [m]; default ``R / 8``.
    s_contact : float, optional
        The contact surfaces reach ``s <= s_contact`` [m]; default ``0.4 R`` (an angle
        of 24 degrees from the axis, where the surface is still a graph ``a(s)``).

    Returns
    -------
    BodyMesh
    """
    radii = tuple(float(r) for r in radii)
    if not radii:
        raise SceneError("radii", "at least one layer radius is needed")
    R = radii[-1]
    for key, val, lo, hi in (("h_contact", h_contact, 1e-9 * R, 0.5 * R),
                             ("grading", grading, 0.0, 1.0)):
        if not (math.isfinite(val) and lo < val < hi):
            raise SceneError(key, f"must be in ({lo:.3g}, {hi:.3g}), got {val!r}")
    if not (0.0 <= r_void < radii[0]):
        raise SceneError("r_void", f"must be in [0, {radii[0]:.6g}) m, got {r_void!r}")
    s_contact = 0.4 * R if s_contact is None else float(s_contact)
    if not 0.0 < s_contact < 0.8 * R:
        raise SceneError("s_contact", f"must be in (0, {0.8 * R:.4g}) m, got {s_contact!r}")
    q = quarter_mesh(radii, r_void, h_min=h_contact, grading=grading, n_through=n_through,
                     h_max=h_max if h_max is not None else R / 8.0)
    # quarter (x, y), contact at (0, R) -> (a, s) = (y, x), contact at (R, 0)
    pr = np.column_stack([q.p[1], q.p[0]])
    tr = q.t.T.astype(np.int64)
    pl = pr * np.array([-1.0, 1.0])
    # merge the two copies along a = 0
    n = pr.shape[0]
    p_all = np.vstack([pr, pl])
    tol = 1e-10 * R
    # scipy.spatial here, not at the top: the workflow imports this package on every
    # parse (check_config), and scipy.spatial alone takes a sixth of a second
    from scipy.spatial import cKDTree

    tree = cKDTree(p_all)
    pairs = tree.query_pairs(tol, output_type="ndarray")
    label = np.arange(2 * n)
    for i, j in pairs:
        lo, hi = min(i, j), max(i, j)
        label[hi] = label[lo]
    uniq, new = np.unique(label, return_inverse=True)
    p1 = p_all[uniq]
    t1 = np.vstack([new[tr], new[tr + n]])
    t1 = _orient(p1, t1)
    layer = np.concatenate([q.layer, q.layer]).astype(np.int64)
    arcs = np.array([r for r in (r_void, *radii) if r > 0.0])
    X, conn = _p2(p1, t1, arcs, 1e-9 * R)
    return _finish(X, conn, layer, radii, float(r_void), s_contact, tol)


def _finish(X: np.ndarray, conn: np.ndarray, layer: np.ndarray, radii: tuple[float, ...],
            r_void: float, s_contact: float, tol: float, circle: bool = True) -> BodyMesh:
    R = radii[-1]
    # boundary edges (each P2 edge as two half-edges between consecutive nodes)
    loc = ((0, 3, 1), (1, 4, 2), (2, 5, 0))
    edges = np.vstack([conn[:, [a, c]] for a, _, c in loc])
    key = np.sort(edges, axis=1)
    _, idx, cnt = np.unique(key, axis=0, return_index=True, return_counts=True)
    bnd = idx[cnt == 1]
    ne = conn.shape[0]
    bel, bloc = bnd % ne, bnd // ne
    bnodes = np.unique(conn[bel[:, None], np.array(loc)[bloc]])
    Xb = X[bnodes]
    if circle:
        on_outer = np.abs(np.hypot(Xb[:, 0], Xb[:, 1]) - R) < 1e-9 * R
    else:
        on_outer = np.abs(Xb[:, 1] - R) < tol
    outer = bnodes[on_outer]
    outer = outer[np.argsort(X[outer, 0])]
    axis = np.nonzero(np.abs(X[:, 1]) < tol)[0]
    if circle:
        rs = outer[(X[outer, 0] > 0) & (X[outer, 1] <= s_contact)]
        ls = outer[(X[outer, 0] < 0) & (X[outer, 1] <= s_contact)]
    else:  # a strip: its end faces
        amax, amin = X[:, 0].max(), X[:, 0].min()
        rs = np.nonzero(np.abs(X[:, 0] - amax) < tol)[0]
        ls = np.nonzero(np.abs(X[:, 0] - amin) < tol)[0]
        rs = rs[X[rs, 1] <= s_contact]
        ls = ls[X[ls, 1] <= s_contact]
    right = rs[np.argsort(X[rs, 1])]
    left = ls[np.argsort(X[ls, 1])]
    return BodyMesh(X=X, conn=conn, layer=layer, right=right, left=left, outer=outer,
                    axis=axis, radii=tuple(radii), r_void=float(r_void))


def strip(length: float, height: float, nx: int, ny: int) -> BodyMesh:
    """Structured mesh of the rectangle ``[-length/2, length/2] x [0, height]``.

    A bar along the axis: in plane strain a strip of half height ``height``
    mirrored about ``s = 0``; axisymmetric, a rod of radius ``height``. Each of the
    ``nx * ny`` cells is split into two six-node triangles (diagonals alternating, so
    the mesh has no preferred direction). The end faces are its ``left``/``right``
    contact surfaces.
    """
    if not (length > 0 and height > 0 and nx >= 1 and ny >= 1):
        raise SceneError("strip", f"length, height > 0 and nx, ny >= 1, got "
                                  f"{length}, {height}, {nx}, {ny}")
    a = np.linspace(-0.5 * length, 0.5 * length, nx + 1)
    s = np.linspace(0.0, height, ny + 1)
    A, S = np.meshgrid(a, s, indexing="ij")
    p = np.column_stack([A.ravel(), S.ravel()])

    def nid(i, j):
        return i * (ny + 1) + j

    tris = []
    for i in range(nx):
        for j in range(ny):
            n00, n10, n01, n11 = nid(i, j), nid(i + 1, j), nid(i, j + 1), nid(i + 1, j + 1)
            if (i + j) % 2 == 0:
                tris += [(n00, n10, n11), (n00, n11, n01)]
            else:
                tris += [(n00, n10, n01), (n10, n11, n01)]
    t = _orient(p, np.array(tris, dtype=np.int64))
    X, conn = _p2(p, t, np.array([]), 0.0)
    tol = 1e-10 * max(length, height)
    return _finish(X, conn, np.zeros(t.shape[0], dtype=np.int64), (float(height),), 0.0,
                   float(height) * (1 + 1e-9), tol, circle=False)

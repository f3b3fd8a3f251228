"""Graded triangle meshes of a quarter of a layered disc or ring.

The quarter ``x >= 0, y >= 0`` of a cylinder's cross-section, centre at the origin,
loaded at the top point ``C = (0, r_out)``. Layer boundaries are circles about the
origin; a hollow section has a void inside ``r_void``. Nodes on every circle lie exactly
on it (also the ones refinement adds), so a layer interface is never crossed by an
element and the contact surface has no faceting error at the nodes.

Construction: a coarse mesh of polar levels (``n_through`` elements through each
layer at least, aspect ratio near one), then repeated conforming refinement of every
element longer than the target size ``h(rho) = max(h_min, grading * rho)``, ``rho`` the
distance from C. The contact half-width and the approach are resolved to a fraction
``grading`` of their own size at every load.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = ["QuarterMesh", "quarter_mesh"]


@dataclass(frozen=True)
class QuarterMesh:
    """A quarter-section mesh.

    Attributes
    ----------
    p : ndarray, shape (2, n_nodes)
        Node coordinates [m].
    t : ndarray, shape (3, n_elements)
        Triangles (node indices, counter-clockwise).
    layer : ndarray, shape (n_elements,)
        Index of each element's layer (0 = innermost solid layer).
    radii : tuple of float
        Outer radius of each layer [m], increasing.
    r_void : float
        Radius of the central void [m] (0: solid).
    """

    p: np.ndarray
    t: np.ndarray
    layer: np.ndarray
    radii: tuple[float, ...]
    r_void: float

    @property
    def r_out(self) -> float:
        return self.radii[-1]

    def skfem(self):
        """The mesh as a :class:`skfem.MeshTri`."""
        from skfem import MeshTri

        return MeshTri(self.p, self.t)

    def min_edge(self) -> float:
        """Shortest element edge [m]."""
        return float(_edges_len(self.p, self.t).min())


def _edge_lengths(p: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Edge lengths [m], shape (3, n_elements)."""
    return np.array([np.hypot(*(p[:, t[(i + 1) % 3]] - p[:, t[i]])) for i in range(3)])


def _edges_len(p: np.ndarray, t: np.ndarray) -> np.ndarray:
    return _edge_lengths(p, t).min(axis=0)


def _longest_edge(p: np.ndarray, t: np.ndarray) -> np.ndarray:
    return _edge_lengths(p, t).max(axis=0)


def _level(r: float, n: int) -> np.ndarray:
    """Points of a quarter circle of radius r, angle from the +y axis, n intervals."""
    th = np.linspace(0.0, math.pi / 2, n + 1)
    return np.vstack([r * np.sin(th), r * np.cos(th)])


def _zip(ia: np.ndarray, ta: np.ndarray, ib: np.ndarray, tb: np.ndarray) -> list:
    """Triangulate the strip between two polylines of increasing angle ta, tb."""
    tris = []
    i = j = 0
    while i < ia.size - 1 or j < ib.size - 1:
        adv_a = j == ib.size - 1 or (i < ia.size - 1 and ta[i + 1] <= tb[j + 1])
        if adv_a:
            tris.append((ia[i], ia[i + 1], ib[j]))
            i += 1
        else:
            tris.append((ia[i], ib[j + 1], ib[j]))
            j += 1
    return tris


def _coarse(radii: tuple[float, ...], r_void: float, n_through: int, h_max: float):
    """Polar levels, graded: the radial step grows by at most 40 % per unit distance
    away from a thin layer, and each level's angular step matches its radial step, so
    thin layers do not make the whole section fine and no fan of slivers forms where
    fine and coarse levels meet."""
    bounds = [r_void, *radii]
    thick = [bounds[k + 1] - bounds[k] for k in range(len(radii))]
    annular = [k > 0 or r_void > 0 for k in range(len(radii))]
    own = [min(h_max, thick[k] / (n_through if annular[k] else 1)) for k in range(len(radii))]
    # step at each boundary: that of the finer neighbouring layer
    at_b = [min(own[max(k - 1, 0)], own[min(k, len(radii) - 1)]) for k in range(len(bounds))]

    def step(r: float, k: int) -> float:
        d = own[k]
        for b, db in zip(bounds, at_b, strict=True):
            d = min(d, db + 0.4 * abs(r - b))
        return d

    radii_lv = [bounds[0]]
    for k in range(len(radii)):
        ra, rb = bounds[k], bounds[k + 1]
        pos = [ra]
        while pos[-1] < rb:
            pos.append(pos[-1] + step(pos[-1], k))
        n = max(len(pos) - 1, n_through if annular[k] else 1)
        pos = np.asarray(pos[: n + 1]) if len(pos) - 1 >= n else np.linspace(ra, rb, n + 1)
        # land on rb exactly: rescale the steps of this layer
        pos = ra + (pos - ra) * (rb - ra) / (pos[-1] - ra)
        radii_lv.extend(pos[1:].tolist())
    levels = [(r, step(r, min(np.searchsorted(bounds, r, side="right") - 1,
                              len(radii) - 1))) for r in radii_lv]
    pts, ids, angs = [], [], []
    count = 0
    for r, dr in levels:
        if r == 0.0:
            pts.append(np.zeros((2, 1)))
            ids.append(np.array([count]))
            angs.append(None)
            count += 1
            continue
        n = max(2, math.ceil(0.5 * math.pi * r / dr))
        q = _level(r, n)
        pts.append(q)
        ids.append(np.arange(count, count + q.shape[1]))
        angs.append(np.linspace(0.0, math.pi / 2, n + 1))
        count += q.shape[1]
    tris = []
    for a in range(len(levels) - 1):
        if angs[a] is None:  # fan about the centre
            ib = ids[a + 1]
            tris += [(ids[a][0], ib[j + 1], ib[j]) for j in range(ib.size - 1)]
        else:
            tris += _zip(ids[a], angs[a], ids[a + 1], angs[a + 1])
    p = np.hstack(pts)
    t = np.array(tris, dtype=np.int64).T
    return p, t


def _orient(p: np.ndarray, t: np.ndarray) -> np.ndarray:
    a, b, c = p[:, t[0]], p[:, t[1]], p[:, t[2]]
    area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    t = t.copy()
    neg = area < 0
    t[1, neg], t[2, neg] = t[2, neg].copy(), t[1, neg].copy()
    return t


def _edges(t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Edges of a triangulation as scikit-fem numbers them (``Mesh.facets``,
    ``Mesh.t2f``): each element's edges (0, 1), (1, 2), (0, 2), vertex pairs sorted,
    unique pairs in lexicographic order. One integer key per pair instead of
    skfem's ``np.unique(..., axis=1)``, the slow part of a refinement round.

    Parameters
    ----------
    t : ndarray of int, shape (3, n_elements)

    Returns
    -------
    facets : ndarray of int32, shape (2, n_edges)
    t2f : ndarray of int64, shape (3, n_elements)
    """
    pairs = np.sort(np.hstack((t[[0, 1]], t[[1, 2]], t[[0, 2]])), axis=0).astype(np.int64)
    n = int(pairs.max()) + 1
    keys, t2f = np.unique(pairs[0] * n + pairs[1], return_inverse=True)
    return (np.vstack((keys // n, keys % n)).astype(np.int32),
            t2f.reshape(3, t.shape[1]).astype(np.int64))


def _refine(p: np.ndarray, t: np.ndarray, marked: np.ndarray
            ) -> tuple[np.ndarray, np.ndarray]:
    """``skfem.MeshTri(p, t).refined(marked)`` (red-green-blue refinement of the
    marked elements and of what keeps the mesh conforming), the same arrays bit for
    bit (tested against :func:`_refine_reference`), with :func:`_edges` for the edge
    numbering.

    Parameters
    ----------
    p : ndarray, shape (2, n_nodes)
    t : ndarray of int, shape (3, n_elements)
    marked : ndarray of int
        Elements to split.

    Returns
    -------
    p, t : ndarray
        Refined nodes (the old ones first) and triangles (vertices sorted per element,
        int32), as skfem's refined mesh holds them.
    """
    p = np.asarray(p, dtype=np.float64)
    t = np.sort(t, axis=0).astype(np.int32)
    # longest edge as (0, 2)
    l01 = np.sqrt(np.sum((p[:, t[0]] - p[:, t[1]]) ** 2, axis=0))
    l12 = np.sqrt(np.sum((p[:, t[1]] - p[:, t[2]]) ** 2, axis=0))
    l02 = np.sqrt(np.sum((p[:, t[0]] - p[:, t[2]]) ** 2, axis=0))
    ix01 = (l01 > l02) * (l01 > l12)
    ix12 = (l12 > l01) * (l12 > l02)
    t = t.copy()
    tmp = t[2, ix01]
    t[2, ix01] = t[1, ix01]
    t[1, ix01] = tmp
    tmp = t[0, ix12]
    t[0, ix12] = t[1, ix12]
    t[1, ix12] = tmp
    facets_of, t2f = _edges(t)
    # edges to split: those of the marked elements, then the longest edge of every
    # element with a split edge, until no more are added
    split = np.zeros(facets_of.shape[1], dtype=np.int32)
    split[t2f[:, marked].flatten("F")] = 1
    prev = -1e10
    while np.count_nonzero(split) - prev > 0:
        prev = np.count_nonzero(split)
        t2s = split[t2f]
        t2s[2, t2s[0] + t2s[1] > 0] = 1
        split[t2f[t2s == 1]] = 1
    ix = -np.ones(facets_of.shape[1], dtype=np.int32)
    ix[split == 1] = np.arange(np.count_nonzero(split)) + p.shape[1]
    ix = ix[t2f]
    red = (ix[0] >= 0) * (ix[1] >= 0) * (ix[2] >= 0)
    blue1 = (ix[0] == -1) * (ix[1] >= 0) * (ix[2] >= 0)
    blue2 = (ix[0] >= 0) * (ix[1] == -1) * (ix[2] >= 0)
    green = (ix[0] == -1) * (ix[1] == -1) * (ix[2] >= 0)
    rest = (ix[0] == -1) * (ix[1] == -1) * (ix[2] == -1)
    t_red = np.hstack((
        np.vstack((t[0, red], ix[0, red], ix[2, red])),
        np.vstack((t[1, red], ix[0, red], ix[1, red])),
        np.vstack((t[2, red], ix[1, red], ix[2, red])),
        np.vstack((ix[1, red], ix[2, red], ix[0, red])),
    ))
    t_blue1 = np.hstack((
        np.vstack((t[1, blue1], t[0, blue1], ix[2, blue1])),
        np.vstack((t[1, blue1], ix[1, blue1], ix[2, blue1])),
        np.vstack((t[2, blue1], ix[2, blue1], ix[1, blue1])),
    ))
    t_blue2 = np.hstack((
        np.vstack((t[0, blue2], ix[0, blue2], ix[2, blue2])),
        np.vstack((ix[2, blue2], ix[0, blue2], t[1, blue2])),
        np.vstack((t[2, blue2], ix[2, blue2], t[1, blue2])),
    ))
    t_green = np.hstack((
        np.vstack((t[1, green], ix[2, green], t[0, green])),
        np.vstack((t[2, green], ix[2, green], t[1, green])),
    ))
    new = .5 * (p[:, facets_of[0, split == 1]] + p[:, facets_of[1, split == 1]])
    p2 = np.ascontiguousarray(np.hstack((p, new)))
    t2 = np.hstack((t[:, rest], t_red, t_blue1, t_blue2, t_green))
    return p2, np.ascontiguousarray(np.sort(t2, axis=0).astype(np.int32))


def _refine_reference(p: np.ndarray, t: np.ndarray, marked: np.ndarray
                      ) -> tuple[np.ndarray, np.ndarray]:
    """:func:`_refine` by scikit-fem itself (kept to test it against)."""
    from skfem import MeshTri

    m = MeshTri(p, t).refined(marked)
    return m.p.copy(), m.t.copy()


def quarter_mesh(radii: tuple[float, ...], r_void: float = 0.0, h_min: float = 1e-6,
                 grading: float = 0.15, n_through: int = 3, h_max: float | None = None,
                 max_rounds: int = 60, rho_fine: float | None = None) -> QuarterMesh:
    """Graded mesh of a quarter of a layered disc (or ring) loaded at ``(0, r_out)``.

    Parameters
    ----------
    radii : tuple of float
        Outer radius of each solid layer [m], increasing (core first).
    r_void : float
        Radius of a central void [m]; 0 for a solid section.
    h_min : float
        Smallest element size [m], at the contact point.
    grading : float
        Element size over distance from the contact point, in (0, 1).
    n_through : int
        Elements through the thickness of each annular layer, at least.
    h_max : float, optional
        Largest element size [m]; default ``r_out / 8``.
    max_rounds : int
        Refinement rounds at most (each halves the marked elements).
    rho_fine : float, optional
        Beyond this distance from the contact point [m] the size grows by 0.3 per unit
        distance instead of ``grading`` (a fine grading local to the contact).

    Returns
    -------
    QuarterMesh
    """
    # scipy.spatial is imported here, not at the top: the workflow imports the FE
    # packages on every parse (check_config), and scipy.spatial alone takes 0.2 s
    from scipy.spatial import cKDTree

    radii = tuple(float(r) for r in radii)
    if not radii or any(b <= a for a, b in zip((r_void, *radii[:-1]), radii, strict=True)):
        raise ValueError(f"radii must increase from r_void={r_void}: {radii}")
    if not 0.0 < grading < 1.0:
        raise ValueError(f"grading must be in (0, 1), got {grading}")
    R = radii[-1]
    h_max = R / 8 if h_max is None else float(h_max)
    p, t = _coarse(radii, r_void, n_through, h_max)
    t = _orient(p, t)
    arcs = np.array([r for r in (r_void, *radii) if r > 0.0])
    C = np.array([0.0, R])
    for _ in range(max_rounds):
        cen = p[:, t].mean(axis=1)
        rho = np.hypot(cen[0] - C[0], cen[1] - C[1])
        target = np.maximum(h_min, grading * rho)
        if rho_fine is not None:
            far = rho > rho_fine
            target[far] = np.maximum(h_min, grading * rho_fine
                                     + 0.3 * (rho[far] - rho_fine))
        marked = np.nonzero(_longest_edge(p, t) > 1.5 * target)[0]
        if marked.size == 0:
            break
        # edges lying on an arc, to put their new midpoints back on it
        t = np.sort(t, axis=0).astype(np.int32)  # as skfem's MeshTri stores it
        f = _edges(t)[0]
        rn = np.hypot(p[0], p[1])
        on = np.abs(rn[:, None] - arcs[None, :]) < 1e-9 * R
        both = on[f[0]] & on[f[1]]
        fa = np.nonzero(both.any(axis=1))[0]
        arc_of = arcs[np.argmax(both[fa], axis=1)]
        mids = 0.5 * (p[:, f[0, fa]] + p[:, f[1, fa]])
        n_old = p.shape[1]
        p, t = _refine(p, t, marked)
        if p.shape[1] > n_old and fa.size:
            tree = cKDTree(p[:, n_old:].T)
            d, j = tree.query(mids.T, distance_upper_bound=1e-12 * R + 1e-15)
            hit = np.isfinite(d)
            idx = n_old + j[hit]
            r_here = np.hypot(p[0, idx], p[1, idx])
            p[:, idx] *= arc_of[hit] / r_here
    else:
        raise RuntimeError(f"mesh refinement did not reach the target in {max_rounds} "
                           "rounds")
    t = _orient(p, t)
    cen = p[:, t].mean(axis=1)
    rc = np.hypot(cen[0], cen[1])
    layer = np.searchsorted(np.array(radii), rc)
    layer = np.minimum(layer, len(radii) - 1)
    return QuarterMesh(p=p, t=t, layer=layer.astype(np.int64), radii=radii,
                       r_void=float(r_void))

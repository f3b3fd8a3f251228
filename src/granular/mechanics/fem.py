"""P2 plane-strain elasticity of a quarter section against a rigid frictionless flat.

The quarter ``x >= 0, y >= 0`` of a cylinder (:mod:`.mesh`) has symmetry conditions
``u_x = 0`` on ``x = 0`` and ``u_y = 0`` on ``y = 0``; a rigid frictionless flat at
``y = r_out - w`` presses on the top. ``w`` is the flat's displacement towards the
centre: the *half* diametral compression of a cylinder between two flats. Unilateral
contact is enforced at the nodes of the outer boundary near the top (the candidates):
``gap_i >= 0``, ``p_i >= 0``, ``p_i gap_i = 0``, with ``p_i`` the nodal force.

Two solvers:

* :func:`solve_linear` -- small strain. The stiffness is condensed onto the contact
  candidates once (a compliance matrix ``C``); each load is then the quadratic
  programme ``min 1/2 p^T C p - q^T p, p >= 0`` (``q = w - gap0``), solved exactly as
  a non-negative least-squares problem on the Cholesky factor of ``C``.
* :func:`solve_nonlinear` -- total-Lagrangian St. Venant-Kirchhoff (large rotations,
  small strains): Newton's method with the active contact nodes as Dirichlet
  conditions, and active-set updates until no node penetrates and no active node
  pulls.

Linear algebra: the tangents are assembled by a compiled kernel into a sparsity pattern
fixed per model, and factored by a supernodal Cholesky (:mod:`._cholesky`) whose
ordering and symbolic factorization are computed once per model; held contact DOFs
keep their place (zeroed rows and columns, unit diagonal), so every active set shares
that analysis. The small-strain compliance ``C`` comes from the Schur complement of a
factorization with the candidates eliminated last. SuperLU serves where a pivot is not
positive.

Forces are per unit length of the cylinder, for the *whole* cylinder (twice the
quarter's). Stresses: plane strain, ``sigma_zz = lambda (eps_xx + eps_yy)``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numba as nb
import numpy as np
import scipy.sparse as sp
from scipy.linalg import cholesky, solve_triangular
from scipy.optimize import nnls
from scipy.sparse.linalg import splu

from granular.base.materials import Material

from ._cholesky import NotPositiveDefinite, Symbolic
from .mesh import QuarterMesh

__all__ = ["Model", "Response", "build_model", "solve_linear", "solve_nonlinear"]


@dataclass
class _Pattern:
    """Sparsity of the stiffness and the maps that fill it without sorting.

    The element matrices of a model always land on the same entries, so the CSR
    structure, the position of every element entry in it and the transposition map
    are computed once (:func:`_pattern`) and every tangent is assembled straight into
    its ``data`` array.

    Attributes
    ----------
    indptr, indices : ndarray of int64, shapes (n_dofs + 1,), (nnz,)
        CSR structure of the full (unconstrained) matrix, columns sorted in each row.
        The element coupling is symmetric, so it is also the CSC structure.
    rows : ndarray of int64, shape (nnz,)
        Row of each stored entry.
    scatter : ndarray of int64, shape (nb, nb, n_elements)
        Position in ``data`` of element entry ``(i, j)`` of each element.
    transpose : ndarray of int64, shape (nnz,)
        ``data[transpose]`` is the data of the CSC layout (entry k holds
        ``K[indices[k], rows[k]]``).
    comp : ndarray of int64, shape (nb,)
        Displacement component of each local basis function.
    dx : ndarray, shape (n_elements, n_qp)
        Quadrature weights times Jacobians [m^2], C-contiguous.
    g : ndarray, shape (n_elements, n_qp, nb, 2)
        Gradient of the scalar part of each local basis function [1/m], element-major
        (the kernel reads one element's at a time).
    """

    indptr: np.ndarray
    indices: np.ndarray
    rows: np.ndarray
    scatter: np.ndarray
    transpose: np.ndarray
    comp: np.ndarray
    g: np.ndarray
    dx: np.ndarray
    cholesky: _FreeCholesky | None = None  # the free block's symbolic Cholesky


@dataclass
class _Condensed:
    """The small-strain stiffness of a model and its condensation on the contact
    candidates, kept for the next :func:`solve_linear` of the same model (a range
    search solves one model several times, a tube's small-strain curve solves the
    mesh of its large-rotation one again).

    Attributes
    ----------
    lam, mu : ndarray, shape (n_elements, n_qp)
        Copies of the model's Lame parameters [Pa] these factors belong to.
    free : ndarray of int
        The model's free DOFs.
    K : scipy.sparse.csr_matrix, shape (n_dofs, n_dofs)
        Small-strain stiffness [N/m per unit length], on the model's pattern.
    fac : Factor or SuperLU or None
        Factorization of ``K[free][:, free]``: Cholesky with the candidates eliminated
        last, or SuperLU where Cholesky met a non-positive pivot.
    X : ndarray or None, shape (n_free, n_cand)
        With SuperLU only: free-DOF displacements per unit upward force at each
        candidate [m/(N/m)].
    L : ndarray or None, shape (n_cand, n_cand)
        Lower Cholesky factor of the candidates' compliance ``E^T K^-1 E``.
    """

    lam: np.ndarray
    mu: np.ndarray
    free: np.ndarray
    K: sp.csr_matrix
    fac: object | None = None
    X: np.ndarray | None = None
    L: np.ndarray | None = None

    def belongs_to(self, model: Model) -> bool:
        return (np.array_equal(self.lam, model.lam) and np.array_equal(self.mu, model.mu)
                and np.array_equal(self.free, model.free))


# the small-strain stiffness of the last few meshes, shared by the models built on one
# mesh with different candidate sets
_SHARED: list[tuple[QuarterMesh, _Condensed]] = []
_SHARED_SIZE = 3


def _condensed(model: Model, factor: bool) -> _Condensed:
    """The model's small-strain stiffness (and, with ``factor``, its condensation on
    the candidates), computed once per model; the stiffness is shared across models
    of one mesh."""
    c = model.condensed
    if c is None or not c.belongs_to(model):
        c = None
        for mesh, shared in _SHARED:
            if mesh is model.mesh and shared.belongs_to(model):
                c = _Condensed(lam=shared.lam, mu=shared.mu, free=shared.free, K=shared.K)
                break
        if c is None:
            c = _Condensed(lam=model.lam.copy(), mu=model.mu.copy(),
                           free=model.free.copy(), K=_small_strain_stiffness(model))
            _SHARED.insert(0, (model.mesh, c))
            del _SHARED[_SHARED_SIZE:]
        model.condensed = c
    if factor and c.L is None:
        _condense(model, c)
    return c


def _small_strain_stiffness(model: Model) -> sp.csr_matrix:
    """Small-strain stiffness [N/m per unit length]: the St. Venant-Kirchhoff tangent
    at ``u = 0`` (``S = 0``, ``F = I``: ``A_abcd = lam d_ab d_cd + mu (d_ad d_cb +
    d_ac d_bd)``, the form of :func:`_stiffness`), assembled on the model's pattern."""
    return _nl_assemble(model, np.zeros(model.n_dofs))[0]


def _condense(model: Model, c: _Condensed) -> None:
    """The compliance of the candidates and its Cholesky factor ``c.L``.

    The free block is factored with the candidates eliminated last, so the trailing
    block ``T`` of its Cholesky factor gives the Schur complement ``T T^T`` of the
    rest onto the candidates, the inverse of their compliance ``E^T K^-1 E`` -- no
    solve per candidate. A tangent that is not positive definite (not met in
    practice) falls back to SuperLU and one solve per candidate.
    """
    f = model.free
    nc = model.cand.size
    pos = np.searchsorted(f, model.cand)
    if not np.array_equal(f[pos], model.cand):
        raise RuntimeError("a contact candidate is a fixed DOF")
    if model.pattern is None:
        model.pattern = _pattern(model)
    sub = _Restriction(model.pattern, f, model.n_dofs)
    A = sub.csc(c.K.data)
    try:
        if model.pattern.cholesky is None:
            model.pattern.cholesky = _FreeCholesky(model, c.K.data)
        mmd = model.pattern.cholesky.sym.perm
        last = np.zeros(f.size, dtype=bool)
        last[pos] = True
        sym = Symbolic(A.indptr, A.indices, np.concatenate([mmd[~last[mmd]], pos]))
        fac = sym.factor(A.data)
        if not np.array_equal(np.sort(sym.perm[-nc:]), np.sort(pos)):
            raise NotPositiveDefinite("the candidates were not eliminated last")
        which = np.full(f.size, -1, dtype=np.int64)
        which[pos] = np.arange(nc)
        k = which[sym.perm[-nc:]]  # candidate index of each trailing column
        Tinv = solve_triangular(fac.tail(nc), np.eye(nc), lower=True)
        C = np.empty((nc, nc))
        C[np.ix_(k, k)] = Tinv.T @ Tinv
        c.fac = fac
    except NotPositiveDefinite:
        lu = splu(A)
        B = np.zeros((f.size, nc))
        B[pos, np.arange(nc)] = 1.0
        # free-DOF displacements per unit upward force at each candidate
        c.X = lu.solve(B)
        c.fac = lu
        C = c.X[pos, :]
    C = 0.5 * (C + C.T)
    c.L = cholesky(C, lower=True)


@dataclass
class Model:
    """A meshed quarter section ready to solve.

    Attributes
    ----------
    mesh : QuarterMesh
    basis : skfem.Basis
        P2 vector basis.
    lam, mu : ndarray, shape (n_elements, n_qp)
        Lame parameters at the quadrature points [Pa] (plane strain).
    free : ndarray of int
        DOFs not fixed by symmetry.
    cand : ndarray of int
        y-DOFs of contact candidates, by increasing x.
    cand_x, gap0 : ndarray, shape (n_cand,)
        Their x [m] and initial gap to the flat at ``y = r_out`` [m].
    """

    mesh: QuarterMesh
    basis: object
    lam: np.ndarray
    mu: np.ndarray
    free: np.ndarray
    cand: np.ndarray
    cand_x: np.ndarray
    gap0: np.ndarray
    grads: np.ndarray | None = None  # basis gradients, cached by _nl_assemble
    pattern: _Pattern | None = None  # sparsity and scatter maps, cached by _nl_assemble
    condensed: _Condensed | None = None  # small-strain factors, cached by solve_linear

    @property
    def n_dofs(self) -> int:
        return self.basis.N


@dataclass
class Response:
    """Force-compression curve of one cylinder between two rigid flats.

    Attributes
    ----------
    w : ndarray, shape (m,)
        Flat displacement = half diametral compression [m].
    force : ndarray, shape (m,)
        Contact force per unit length [N/m].
    half_width : ndarray, shape (m,)
        Contact half-width [m] (midway between last contacting and first open node).
    vm_max : ndarray, shape (m,)
        Largest von Mises stress in the section [Pa].
    vm_layer : ndarray, shape (m, n_layers)
        Largest von Mises stress in each layer [Pa].
    p0 : ndarray, shape (m,)
        Peak contact pressure, from the nodal forces [Pa].
    """

    w: np.ndarray
    force: np.ndarray
    half_width: np.ndarray
    vm_max: np.ndarray
    vm_layer: np.ndarray
    p0: np.ndarray


def _lame(m: Material) -> tuple[float, float]:
    lam = m.E * m.nu / ((1 + m.nu) * (1 - 2 * m.nu))
    mu = m.E / (2 * (1 + m.nu))
    return lam, mu


def build_model(mesh: QuarterMesh, materials: list[Material], x_contact: float) -> Model:
    """Assemble the pieces of a quarter-section model.

    Parameters
    ----------
    mesh : QuarterMesh
    materials : list of Material, one per layer of ``mesh``
    x_contact : float
        Candidate contact nodes are the outer-boundary nodes with ``x <= x_contact`` [m]
        (beyond the largest contact half-width of the loads to be solved).
    """
    from skfem import Basis, ElementTriP2, ElementVector

    if len(materials) != len(mesh.radii):
        raise ValueError(f"{len(mesh.radii)} layers need as many materials, got "
                         f"{len(materials)}")
    m = mesh.skfem()
    basis = Basis(m, ElementVector(ElementTriP2()))
    nq = basis.X.shape[-1]
    lam = np.empty((m.t.shape[1], nq))
    mu = np.empty_like(lam)
    for k, mat in enumerate(materials):
        lk, mk = _lame(mat)
        lam[mesh.layer == k] = lk
        mu[mesh.layer == k] = mk
    R = mesh.r_out
    tol = 1e-9 * R
    x_sym = basis.get_dofs(lambda x: np.abs(x[0]) < tol)
    y_sym = basis.get_dofs(lambda x: np.abs(x[1]) < tol)
    fixed = np.unique(np.concatenate([x_sym.nodal["u^1"], x_sym.facet.get("u^1", []),
                                      y_sym.nodal["u^2"], y_sym.facet.get("u^2", [])])
                      ).astype(np.int64)
    free = np.setdiff1d(np.arange(basis.N), fixed)
    # contact candidates: the y-DOFs of the outer arc's boundary facets near the top
    # (vertices exactly on the circle, P2 midside nodes at their chords' midpoints)
    xy = basis.doflocs
    top = basis.get_dofs(lambda x: (np.hypot(x[0], x[1]) > R * (1 - 1e-3))
                         & (x[0] <= x_contact) & (x[1] > 0.5 * R))
    cand = np.concatenate([top.nodal.get("u^2", []), top.facet.get("u^2", [])]).astype(
        np.int64)
    cand = _arc_dofs(basis, mesh, cand)
    cand = cand[xy[0, cand] <= x_contact]
    order = np.argsort(xy[0, cand])
    cand = cand[order]
    return Model(mesh=mesh, basis=basis, lam=lam, mu=mu, free=free, cand=cand,
                 cand_x=xy[0, cand].copy(), gap0=R - xy[1, cand])


def _arc_dofs(basis, mesh: QuarterMesh, cand: np.ndarray) -> np.ndarray:
    """The candidate DOFs that belong to boundary facets on the outer circle."""
    m = basis.mesh
    R = mesh.r_out
    bf = m.boundary_facets()
    rn = np.hypot(m.p[0], m.p[1])
    on = np.abs(rn - R) < 1e-9 * R
    arc = bf[on[m.facets[0, bf]] & on[m.facets[1, bf]]]
    d = basis.get_dofs(facets=arc)
    ok = np.concatenate([d.nodal.get("u^2", []), d.facet.get("u^2", [])])
    return cand[np.isin(cand, ok)]


def _stiffness(model: Model) -> sp.csr_matrix:
    from skfem import BilinearForm, asm
    from skfem.helpers import ddot, eye, sym_grad, trace

    @BilinearForm
    def a(u, v, w):
        e = sym_grad(u)
        s = eye(w["lam"] * trace(e), 2) + 2.0 * w["mu"] * e
        return ddot(s, sym_grad(v))

    return asm(a, model.basis, lam=model.lam, mu=model.mu).tocsr()


def _grad(model: Model, u: np.ndarray) -> np.ndarray:
    """Displacement gradient at the quadrature points [1], shape (2, 2, nel, nq).

    The sum of ``skfem``'s ``basis.interpolate(u).grad`` in its order (basis function
    by basis function), without the products by the zero component of each vector
    basis function: the same floating-point result, bit for bit (the Green-Lagrange
    strain of :func:`_stresses` is formed from ``F^T F - I`` and keeps only ~1e-16/|H|
    of relative precision, so a different rounding of H would show in it).
    """
    if model.pattern is None:
        model.pattern = _pattern(model)
    G = model.grads  # (nb, 2, 2, nel, nq)
    comp = model.pattern.comp
    ue = u[model.basis.element_dofs]  # (nb, nel)
    g = np.zeros(G.shape[1:])
    for i in range(G.shape[0]):
        g[comp[i]] += ue[i][None, :, None] * G[i, comp[i]]
    return g


def _stresses(model: Model, u: np.ndarray, F: np.ndarray | None = None):
    """Largest von Mises stress overall and per layer [Pa] for displacement u.

    With large rotations the Cauchy stress is rotated Kirchhoff-type stress; for the
    small strains here ``sigma ~ R S R^T`` and von Mises is invariant to R, so the
    second Piola-Kirchhoff stress S is used directly.
    """
    g = _grad(model, u)  # (2, 2, nel, nq)
    if F is None:
        e = 0.5 * (g + np.swapaxes(g, 0, 1))
    else:
        Fd = g + np.eye(2)[:, :, None, None]
        e = 0.5 * (np.einsum("kiab,kjab->ijab", Fd, Fd) - np.eye(2)[:, :, None, None])
    tr = e[0, 0] + e[1, 1]
    sxx = model.lam * tr + 2 * model.mu * e[0, 0]
    syy = model.lam * tr + 2 * model.mu * e[1, 1]
    sxy = 2 * model.mu * e[0, 1]
    szz = model.lam * tr
    vm = np.sqrt(0.5 * ((sxx - syy) ** 2 + (syy - szz) ** 2 + (szz - sxx) ** 2)
                 + 3 * sxy**2)
    vm_el = vm.max(axis=1)
    nl = len(model.mesh.radii)
    per = np.array([vm_el[model.mesh.layer == k].max() for k in range(nl)])
    return float(vm_el.max()), per


def _contact_summary(model: Model, p: np.ndarray) -> tuple[float, float, float]:
    """(force per unit length of the whole cylinder, half-width, peak pressure)."""
    on = p > 0
    force = 2.0 * float(p.sum())
    if not on.any():
        return force, 0.0, 0.0
    last = np.nonzero(on)[0].max()
    x = model.cand_x
    if last + 1 >= x.size:
        raise RuntimeError("contact reached the last candidate node: raise x_contact")
    half = 0.5 * (x[last] + x[last + 1])
    # pressure from nodal forces: tributary length of each node (P2 weights ignored:
    # the peak is an estimate, refined by the mesh)
    xs = np.concatenate([[0.0], 0.5 * (x[1:] + x[:-1]), [x[-1]]])
    trib = np.diff(xs)
    pres = p / np.maximum(trib, 1e-30)
    return force, half, float(pres[on].max())


def solve_linear(model: Model, w: np.ndarray, stresses: bool = True,
                 method: str = "auto") -> Response:
    """Small-strain compression at flat displacements ``w`` [m] (see module doc).

    ``auto`` searches the active set on the full system (about six factorizations per
    load) when ``30 * loads < candidates`` and condenses otherwise (one factorization,
    kept on the model for its next call). The rule dates from a condensation by one
    solve per candidate; it is kept because the two methods round differently and a
    calibration's numbers follow the method. Both solve the same complementarity
    problem (forces agree to round-off, tested). ``method``: ``auto``, ``condensed``
    or ``active_set``.
    """
    if method not in ("auto", "condensed", "active_set"):
        raise ValueError(f"method must be auto, condensed or active_set, got {method!r}")
    w = np.asarray(w, dtype=float)
    if method == "active_set" or (method == "auto" and 30 * w.size < model.cand.size):
        return _solve_active_set(model, _condensed(model, factor=False).K, w, stresses)
    cond = _condensed(model, factor=True)
    f = model.free
    L = cond.L
    P = np.empty((w.size, model.cand.size))
    for i, wi in enumerate(w):
        q = wi - model.gap0
        b = solve_triangular(L, q, lower=True)  # L^{-1} q
        P[i], _ = nnls(L.T, b, maxiter=50 * model.cand.size)
    U = None
    if stresses:  # displacements of all loads at once: K u = -E p
        if cond.X is not None:
            U = -(cond.X @ P.T)
        else:
            B = np.zeros((f.size, w.size))
            B[np.searchsorted(f, model.cand)] = -P.T
            U = cond.fac.solve(B)
    out = _collect(len(w), len(model.mesh.radii))
    for i in range(w.size):
        u_full = None
        if U is not None:
            u_full = np.zeros(model.n_dofs)
            u_full[f] = U[:, i]
        _store(out, i, model, P[i], None, None, stresses, u_full=u_full)
    return _response(w, out)


def _solve_active_set(model: Model, K: sp.csr_matrix, w: np.ndarray, stresses: bool
                      ) -> Response:
    """Small strain, contact by active sets on the full system.

    The contact of a convex section on a flat is one interval from the axis, so the
    active set is the first ``m`` candidates (by x): ``m`` is found by bisection
    (too many: a node pulls; too few: a node outside penetrates), starting from the
    previous load's. The result is checked against the full complementarity
    conditions.
    """
    out = _collect(len(w), len(model.mesh.radii))
    R = model.mesh.r_out
    y0 = model.basis.doflocs[1, model.cand]
    n = model.cand.size
    if model.pattern is None:
        model.pattern = _pattern(model)

    def trial(m: int, wi: float):
        active = np.arange(n) < m
        presc = model.cand[active]
        unknown = np.setdiff1d(model.free, presc)
        u = np.zeros(model.n_dofs)
        u[presc] = model.gap0[active] - wi
        rhs = -(K @ u)[unknown]  # -K_{unknown, presc} u_presc
        try:
            lu = _Held(model, presc).factor(K.data)
        except NotPositiveDefinite:
            lu = splu(K[unknown][:, unknown].tocsc())
        u[unknown] = lu.solve(rhs)
        p = np.zeros(n)
        p[active] = -(K[presc] @ u)
        gap = (R - wi) - (y0 + u[model.cand])
        pen = (~active) & (gap < -1e-9 * wi)
        pull = active & (p < 0)
        return u, p, pen.any(), pull.any()

    m_lo = 1
    for i, wi in enumerate(w):
        lo, hi = m_lo, None  # lo: too few or right; hi: too many
        m = lo
        step = 1
        while True:
            u, p, pen, pull = trial(m, wi)
            if not pen and not pull:
                break
            if pen:
                if m >= n - 2:
                    raise RuntimeError("contact reached the last candidate node: raise "
                                       "x_contact")
                lo = m + 1
                m = min(n - 2, m + step) if hi is None else (lo + hi) // 2
                step *= 2
            else:
                hi = m - 1
                m = (lo + hi) // 2
            if hi is not None and lo > hi:
                raise RuntimeError(f"no contact interval satisfies the contact "
                                   f"conditions at w = {wi:.3e} m")
        m_lo = m
        _store(out, i, model, np.maximum(p, 0.0), None, None, stresses, u_full=u)
    return _response(w, out)


def _collect(m: int, nl: int) -> dict:
    return {"force": np.zeros(m), "half": np.zeros(m), "vm": np.zeros(m),
            "vml": np.zeros((m, nl)), "p0": np.zeros(m)}


def _store(out: dict, i: int, model: Model, p: np.ndarray, X, f, stresses: bool,
           u_full: np.ndarray | None = None, nonlinear: bool = False) -> None:
    force, half, p0 = _contact_summary(model, p)
    out["force"][i], out["half"][i], out["p0"][i] = force, half, p0
    if stresses:
        if u_full is None:
            u_full = np.zeros(model.n_dofs)
            u_full[f] = -(X @ p)
        vm, per = _stresses(model, u_full, F=True if nonlinear else None)
        out["vm"][i], out["vml"][i] = vm, per


def _response(w, out: dict) -> Response:
    return Response(w=np.asarray(w, dtype=float), force=out["force"],
                    half_width=out["half"], vm_max=out["vm"], vm_layer=out["vml"],
                    p0=out["p0"])


def _pattern(model: Model) -> _Pattern:
    """The model's sparsity pattern and scatter maps (see :class:`_Pattern`)."""
    b = model.basis
    if model.grads is None:
        model.grads = np.array([b.basis[i][0].grad for i in range(b.Nbfun)])
    G = model.grads  # (nb, 2, 2, nel, nq)
    nb_ = G.shape[0]
    # each vector basis function moves one component: its gradient has one nonzero row
    comp = np.array([int(np.argmax(np.abs(G[i]).sum(axis=(1, 2, 3)))) for i in range(nb_)],
                    dtype=np.int64)
    for i in range(nb_):
        if np.any(G[i, 1 - comp[i]] != 0.0):
            raise ValueError("the compiled assembly needs a vector basis of scalar "
                             "functions (one component per basis function)")
    g = np.ascontiguousarray(np.stack([G[i, comp[i]] for i in range(nb_)]).transpose(2, 3, 0, 1))
    dofs = np.asarray(b.element_dofs, dtype=np.int64)  # (nb, nel)
    n = int(b.N)
    indptr, indices, rows, scatter, transpose = _csr_pattern(np.ascontiguousarray(dofs), n)
    return _Pattern(indptr=indptr, indices=indices, rows=rows, scatter=scatter,
                    transpose=transpose, comp=comp, g=g, dx=np.ascontiguousarray(b.dx))


@nb.njit(cache=True)
def _csr_pattern(dofs: np.ndarray, n: int):
    """CSR structure of the matrix coupling every pair of DOFs of an element
    (columns sorted), the position of each element entry in it and the transposition
    map (see :class:`_Pattern`).

    Parameters
    ----------
    dofs : ndarray of int64, shape (nb, nel)
        Element DOFs.
    n : int
        Number of DOFs.
    """
    nbf, nel = dofs.shape
    # elements of each DOF
    cnt = np.zeros(n + 1, dtype=np.int64)
    for e in range(nel):
        for i in range(nbf):
            cnt[dofs[i, e] + 1] += 1
    for k in range(n):
        cnt[k + 1] += cnt[k]
    els = np.empty(cnt[n], dtype=np.int64)
    fill = cnt[:-1].copy()
    for e in range(nel):
        for i in range(nbf):
            d = dofs[i, e]
            els[fill[d]] = e
            fill[d] += 1
    # each row's columns: the DOFs of its elements, once, sorted
    mark = np.full(n, -1, dtype=np.int64)
    indptr = np.zeros(n + 1, dtype=np.int64)
    for r in range(n):
        c = 0
        for k in range(cnt[r], cnt[r + 1]):
            e = els[k]
            for j in range(nbf):
                d = dofs[j, e]
                if mark[d] != r:
                    mark[d] = r
                    c += 1
        indptr[r + 1] = indptr[r] + c
    indices = np.empty(indptr[n], dtype=np.int64)
    mark[:] = -1
    for r in range(n):
        a = indptr[r]
        for k in range(cnt[r], cnt[r + 1]):
            e = els[k]
            for j in range(nbf):
                d = dofs[j, e]
                if mark[d] != r:
                    mark[d] = r
                    indices[a] = d
                    a += 1
        indices[indptr[r]:indptr[r + 1]] = np.sort(indices[indptr[r]:indptr[r + 1]])
    rows = np.empty(indptr[n], dtype=np.int64)
    for r in range(n):
        rows[indptr[r]:indptr[r + 1]] = r
    scatter = np.empty((nbf, nbf, nel), dtype=np.int64)
    for e in range(nel):
        for i in range(nbf):
            r = dofs[i, e]
            seg = indices[indptr[r]:indptr[r + 1]]
            for j in range(nbf):
                scatter[i, j, e] = indptr[r] + np.searchsorted(seg, dofs[j, e])
    transpose = np.empty(indptr[n], dtype=np.int64)
    for r in range(n):
        for k in range(indptr[r], indptr[r + 1]):
            c = indices[k]
            seg = indices[indptr[c]:indptr[c + 1]]
            transpose[k] = indptr[c] + np.searchsorted(seg, r)
    return indptr, indices, rows, scatter, transpose


@nb.njit(cache=True)
def _svk_kernel(ue: np.ndarray, comp: np.ndarray, g: np.ndarray, lam: np.ndarray,
                mu: np.ndarray, dx: np.ndarray, scatter: np.ndarray, data: np.ndarray,
                r_e: np.ndarray) -> None:
    """St. Venant-Kirchhoff tangent and internal force, element by element.

    The formulas of :func:`_nl_assemble_reference` (``E = (H + H^T + H^T H)/2``,
    ``S = lam tr(E) I + 2 mu E``, ``P = F S``, tangent ``A_abcd = delta_ac S_bd +
    lam F_ab F_cd + mu (F_ad F_cb + (F F^T)_ac delta_bd)``) on one quadrature point at
    a time, with basis function ``i`` moving component ``comp[i]`` only, so
    ``k_ij = g_i . A[comp_i, :, comp_j, :] g_j dx``.

    Parameters
    ----------
    ue : ndarray, shape (nel, nb)
        Element displacements [m].
    comp : ndarray of int64, shape (nb,)
    g : ndarray, shape (nel, nq, nb, 2)
        Scalar basis gradients [1/m].
    lam, mu : ndarray, shape (nel, nq)
        Lame parameters [Pa].
    dx : ndarray, shape (nel, nq)
        Quadrature weights times Jacobians [m^2].
    scatter : ndarray of int64, shape (nb, nb, nel)
        Position of each element entry in ``data``.
    data : ndarray, shape (nnz,)
        CSR data of the tangent [N/m], added to.
    r_e : ndarray, shape (nel, nb)
        Element internal forces [N], written.
    """
    nel, nbf = ue.shape
    nq = dx.shape[1]
    ke = np.zeros((nbf, nbf))
    A = np.zeros((2, 2, 2, 2))
    H = np.zeros((2, 2))
    F = np.zeros((2, 2))
    S = np.zeros((2, 2))
    w = np.zeros((2, 2))
    for e in range(nel):
        ke[:, :] = 0.0
        for i in range(nbf):
            r_e[e, i] = 0.0
        for q in range(nq):
            H[:, :] = 0.0
            for i in range(nbf):
                c = comp[i]
                H[c, 0] += ue[e, i] * g[e, q, i, 0]
                H[c, 1] += ue[e, i] * g[e, q, i, 1]
            for a in range(2):
                for b in range(2):
                    hh = H[0, a] * H[0, b] + H[1, a] * H[1, b]
                    S[a, b] = 0.5 * (H[a, b] + H[b, a] + hh)  # E for now
                    F[a, b] = H[a, b] + (1.0 if a == b else 0.0)
            la, m2, wq = lam[e, q], 2.0 * mu[e, q], dx[e, q]
            tr = S[0, 0] + S[1, 1]
            for a in range(2):
                for b in range(2):
                    S[a, b] = m2 * S[a, b] + (la * tr if a == b else 0.0)
            for a in range(2):
                for c in range(2):
                    ffac = F[a, 0] * F[c, 0] + F[a, 1] * F[c, 1]
                    for b in range(2):
                        for d in range(2):
                            v = la * F[a, b] * F[c, d] + 0.5 * m2 * F[a, d] * F[c, b]
                            if a == c:
                                v += S[b, d]
                            if b == d:
                                v += 0.5 * m2 * ffac
                            A[a, b, c, d] = v * wq
            for i in range(nbf):
                ci = comp[i]
                g0, g1 = g[e, q, i, 0], g[e, q, i, 1]
                p0 = F[ci, 0] * S[0, 0] + F[ci, 1] * S[1, 0]
                p1 = F[ci, 0] * S[0, 1] + F[ci, 1] * S[1, 1]
                r_e[e, i] += (p0 * g0 + p1 * g1) * wq
                for c in range(2):
                    for d in range(2):
                        w[c, d] = g0 * A[ci, 0, c, d] + g1 * A[ci, 1, c, d]
                for j in range(i, nbf):  # A_abcd = A_cdab: the upper triangle
                    cj = comp[j]
                    ke[i, j] += w[cj, 0] * g[e, q, j, 0] + w[cj, 1] * g[e, q, j, 1]
        for i in range(nbf):
            for j in range(i, nbf):
                data[scatter[i, j, e]] += ke[i, j]
            for j in range(i):
                data[scatter[i, j, e]] += ke[j, i]


def _nl_assemble(model: Model, u: np.ndarray) -> tuple[sp.csr_matrix, np.ndarray]:
    """Tangent stiffness and internal force of the St. Venant-Kirchhoff model at u.

    Compiled (:func:`_svk_kernel`) and assembled into the model's fixed sparsity
    pattern (:func:`_pattern`); the same tensors as :func:`_nl_assemble_reference` to
    round-off (tested).

    Parameters
    ----------
    model : Model
    u : ndarray, shape (n_dofs,)
        Displacements [m].

    Returns
    -------
    K : scipy.sparse.csr_matrix, shape (n_dofs, n_dofs)
        Tangent stiffness [N/m per unit length].
    r : ndarray, shape (n_dofs,)
        Internal force [N per unit length].
    """
    if model.pattern is None:
        model.pattern = _pattern(model)
    pat = model.pattern
    b = model.basis
    dofs = b.element_dofs
    ue = np.ascontiguousarray(u[dofs].T)
    data = np.zeros(pat.indices.size)
    r_e = np.empty(dofs.shape[::-1])
    _svk_kernel(ue, pat.comp, pat.g, np.ascontiguousarray(model.lam),
                np.ascontiguousarray(model.mu), pat.dx, pat.scatter,
                data, r_e)
    K = sp.csr_matrix((data, pat.indices, pat.indptr), shape=(b.N, b.N), copy=False)
    r = np.bincount(dofs.T.ravel(), weights=r_e.ravel(), minlength=b.N)
    return K, r


def _nl_assemble_reference(model: Model, u: np.ndarray) -> tuple[sp.csr_matrix, np.ndarray]:
    """Tangent stiffness and internal force of the St. Venant-Kirchhoff model at u
    (reference form of :func:`_nl_assemble`, kept to test the compiled one against).

    Vectorized over elements and quadrature points (one einsum each) instead of a
    form per pair of local basis functions: ``P = F S``, ``S = lam tr(E) I + 2 mu E``,
    ``E = (F^T F - I)/2`` (computed from H = grad u), and the tangent
    ``dP/dF = I (x) S + F C F^T`` in index form ``A_abcd = delta_ac S_bd + F_ae C_ebfd F_cf``.
    """
    b = model.basis
    if model.grads is None:
        model.grads = np.array([b.basis[i][0].grad for i in range(b.Nbfun)])
    G = model.grads  # (nb, 2, 2, nel, nq)
    dofs = b.element_dofs  # (nb, nel)
    ue = u[dofs]  # (nb, nel)
    H = np.einsum("ie,iabeq->abeq", ue, G)
    I2 = np.eye(2)
    F = H + I2[:, :, None, None]
    # E = (H + H^T + H^T H)/2, not (F^T F - I)/2: the same tensor without the
    # cancellation that leaves only ~1e-16/|H| relative precision at small strains
    # (|H| ~ 1e-9 at the smallest loads of a calibration over decades of force)
    E = 0.5 * (H + np.swapaxes(H, 0, 1) + np.einsum("kaeq,kbeq->abeq", H, H))
    lam, mu = model.lam, model.mu
    trE = E[0, 0] + E[1, 1]
    S = 2.0 * mu * E
    S[0, 0] += lam * trE
    S[1, 1] += lam * trE
    P = np.einsum("akeq,kbeq->abeq", F, S)
    dx = b.dx
    r_e = np.einsum("abeq,iabeq,eq->ie", P, G, dx)
    # A_abcd = delta_ac S_bd + lam F_ab F_cd + mu (F_ad F_cb + (F F^T)_ac delta_bd)
    FFt = np.einsum("akeq,ckeq->aceq", F, F)
    A = (np.einsum("ac,bdeq->abcdeq", I2, S)
         + lam * np.einsum("abeq,cdeq->abcdeq", F, F)
         + mu * (np.einsum("adeq,cbeq->abcdeq", F, F)
                 + np.einsum("aceq,bd->abcdeq", FFt, I2)))
    AG = np.einsum("abcdeq,jcdeq,eq->abjeq", A, G, dx)
    k_e = np.einsum("iabeq,abjeq->ije", G, AG)
    nb = dofs.shape[0]
    rows = np.broadcast_to(dofs[:, None, :], (nb, nb, dofs.shape[1])).ravel()
    cols = np.broadcast_to(dofs[None, :, :], (nb, nb, dofs.shape[1])).ravel()
    K = sp.coo_matrix((k_e.ravel(), (rows, cols)), shape=(b.N, b.N)).tocsr()
    r = np.zeros(b.N)
    np.add.at(r, dofs.ravel(), r_e.ravel())
    return K, r


def solve_nonlinear(model: Model, w: np.ndarray, stresses: bool = True,
                    rtol: float = 1e-7, max_newton: int = 40) -> Response:
    """Total-Lagrangian St. Venant-Kirchhoff compression at flat displacements ``w``.

    Each load starts from the previous solution and the small-strain active set.
    Newton's method runs with the active contact nodes held on the flat
    (``u_y = gap0 - w``; the first iteration carries the change of these prescribed
    values, so the predictor is the tangent solution, not a local jump); after
    convergence the active set is updated (penetrating nodes join, nodes whose
    reaction pulls leave) until it is stable. Convergence: norm of the residual on the
    unconstrained DOFs below ``rtol`` times the norm of the contact reactions, or a
    displacement correction below 1e-12 of the load (round-off: about 4e-9 of the
    reactions is the floor of the residual on a graded mesh).
    """
    basis = model.basis
    lin = solve_linear(model, w, stresses=False)
    if model.pattern is None:
        model.pattern = _pattern(model)
    u = np.zeros(basis.N)
    out = _collect(len(w), len(model.mesh.radii))
    R = model.mesh.r_out
    y0 = basis.doflocs[1, model.cand]
    # the tangent and residual at the current u: the converged state of one load (or
    # sweep) is where the next one starts, so its assembly is used again
    at_u = None
    for i, wi in enumerate(np.asarray(w, dtype=float)):
        active = model.cand_x < lin.half_width[i]
        for _sweep in range(50):
            presc = model.cand[active]
            unknown = np.setdiff1d(model.free, presc)
            held = _Held(model, presc)
            sub = None  # SuperLU's restriction, for a tangent Cholesky does not take
            target = model.gap0[active] - wi  # node on the flat y = r_out - w
            lu = None
            last = np.inf
            for it in range(max_newton):
                K, r = at_u if at_u is not None else _nl_assemble(model, u)
                at_u = (K, r)
                dp = target - u[presc]
                res_norm = np.linalg.norm(r[unknown])
                if it > 0 and res_norm < rtol * max(
                        np.linalg.norm(r[presc]), 1e-300) and not dp.any():
                    break
                rhs = -r[unknown]
                if dp.any():  # the held nodes move: K_{unknown, presc} dp
                    v = np.zeros(basis.N)
                    v[presc] = dp
                    rhs -= (K @ v)[unknown]
                # the factorization is reused while it still shrinks the residual
                # tenfold per iteration (the tangent changes little within a load)
                if lu is None or res_norm > 0.1 * last:
                    try:
                        lu = held.factor(K.data)
                    except NotPositiveDefinite:
                        sub = sub or _Restriction(model.pattern, unknown, basis.N)
                        lu = _SuperLUOnUnknowns(splu(sub.csc(K.data)))
                last = res_norm
                du = lu.solve(rhs)
                u[unknown] += du
                u[presc] = target
                at_u = None
                if it > 0 and np.abs(du).max() < 1e-10 * wi:
                    K, r = _nl_assemble(model, u)
                    at_u = (K, r)
                    break
            else:
                raise RuntimeError(f"Newton did not converge at w = {wi:.3e} m")
            # nodal contact forces: equilibrium f_int = f_ext with f_ext = -p (the
            # flat pushes down), so p = -r at the held DOFs
            p = np.zeros(model.cand.size)
            p[active] = -r[presc]
            gap = (R - wi) - (y0 + u[model.cand])  # >= 0: below the flat
            pen = (~active) & (gap < -1e-9 * wi)
            pull = active & (p < 0)
            if not pen.any() and not pull.any():
                break
            active = (active & ~pull) | pen
        else:
            raise RuntimeError(f"contact active set did not settle at w = {wi:.3e} m")
        _store(out, i, model, np.maximum(p, 0.0), None, None, stresses, u_full=u.copy(),
               nonlinear=True)
    return _response(w, out)


class _FreeCholesky:
    """Ordering and symbolic Cholesky factorization of a model's free block, shared by
    all its tangents and active sets (:class:`_Held`).

    Parameters
    ----------
    model : Model
    data : ndarray, shape (nnz,)
        A tangent on the model's pattern (CSR data), for the ordering: minimum degree
        on ``A + A^T`` as SuperLU computes it.
    """

    def __init__(self, model: Model, data: np.ndarray) -> None:
        free = model.free
        self.sub = _Restriction(model.pattern, free, model.n_dofs)
        A = self.sub.csc(data)
        lu = splu(A, permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0,
                  options={"SymmetricMode": True})
        self.sym = Symbolic(A.indptr, A.indices, np.argsort(lu.perm_c))
        # free-block row and column of each CSC entry, to hold DOFs
        self.row = A.indices.astype(np.int64)
        self.col = np.repeat(np.arange(free.size), np.diff(A.indptr))
        self.diag = np.nonzero(self.row == self.col)[0]


class _Held:
    """Factorizations of a model's tangents with the DOFs ``presc`` held.

    The held DOFs keep their place in the free block with their rows and columns
    zeroed and a unit diagonal: the same sparsity for every active set, so one
    symbolic factorization (:class:`_FreeCholesky`) serves all, and the solution on
    the unknowns is that of ``K[unknown][:, unknown]`` (the held columns eliminate
    nothing). Right-hand sides and solutions are on the unknowns, sorted.
    """

    def __init__(self, model: Model, presc: np.ndarray) -> None:
        self.model = model
        free = model.free
        self.upos = np.nonzero(~np.isin(free, presc))[0]
        self.hpos = np.searchsorted(free, presc)
        self.n_free = free.size
        self._kill = None

    def factor(self, data: np.ndarray) -> _HeldFactor:
        pat = self.model.pattern
        if pat.cholesky is None:
            pat.cholesky = _FreeCholesky(self.model, data)
        fc = pat.cholesky
        if self._kill is None:
            h = np.zeros(self.n_free, dtype=bool)
            h[self.hpos] = True
            self._kill = np.nonzero(h[fc.row] | h[fc.col])[0]
            self._unit = fc.diag[h[fc.row[fc.diag]]]
        a = data[fc.sub._take]
        a[self._kill] = 0.0
        a[self._unit] = 1.0
        return _HeldFactor(fc.sym.factor(a), self.upos, self.n_free)


class _HeldFactor:
    def __init__(self, fac, upos: np.ndarray, n_free: int) -> None:
        self.fac, self.upos, self.n_free = fac, upos, n_free

    def solve(self, rhs: np.ndarray) -> np.ndarray:
        b = np.zeros(self.n_free)
        b[self.upos] = rhs
        return self.fac.solve(b)[self.upos]


class _SuperLUOnUnknowns:
    """SuperLU of ``K[unknown][:, unknown]``, for a tangent that is not positive
    definite."""

    def __init__(self, lu) -> None:
        self.lu = lu

    def solve(self, rhs: np.ndarray) -> np.ndarray:
        return self.lu.solve(rhs)


class _Restriction:
    """The submatrix ``K[keep][:, keep]`` of a matrix on the model's pattern, in CSC
    layout, without fancy indexing: the entries it keeps and their new indices are
    found once per set ``keep`` and each tangent only gathers its data.

    Parameters
    ----------
    pat : _Pattern
    keep : ndarray of int, shape (m,)
        Sorted DOFs that stay (the unknowns).
    n : int
        Number of DOFs of the full matrix.
    """

    def __init__(self, pat: _Pattern, keep: np.ndarray, n: int) -> None:
        mask = np.zeros(n, dtype=bool)
        mask[keep] = True
        new = np.cumsum(mask) - 1
        # CSC entry k of the full matrix: row pat.indices[k], column pat.rows[k]
        sel = np.nonzero(mask[pat.rows] & mask[pat.indices])[0]
        self._take = pat.transpose[sel]
        self._indices = new[pat.indices[sel]].astype(np.int32)
        self._indptr = np.zeros(keep.size + 1, dtype=np.int32)
        np.cumsum(np.bincount(new[pat.rows[sel]], minlength=keep.size),
                  out=self._indptr[1:])
        self._m = int(keep.size)

    def csc(self, data: np.ndarray) -> sp.csc_matrix:
        """The submatrix of the CSR matrix with ``data`` on the pattern."""
        return sp.csc_matrix((data[self._take], self._indices, self._indptr),
                             shape=(self._m, self._m))

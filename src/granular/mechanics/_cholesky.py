"""Supernodal sparse Cholesky factorization for the FE tangents (compiled).

The Newton iterations of :func:`granular.mechanics.fem.solve_nonlinear` factor a new
symmetric positive definite tangent on one and the same sparsity pattern again and
again. SuperLU (``scipy.sparse.linalg.splu``) redoes the ordering and the symbolic
analysis each time and factors as a general matrix; here the ordering and the symbolic
factorization are done once per pattern (:class:`Symbolic`) and every tangent costs
only the numeric Cholesky ``P A P^T = L L^T``, by supernodes (left-looking: each block
of columns with one row structure gathers the updates of the blocks below it in the
elimination tree, then factors its dense trapezoid).

The fill-reducing ordering is given by the caller (minimum degree on ``A + A^T``, the
one SuperLU computes).
"""

from __future__ import annotations

import numba as nb
import numpy as np

__all__ = ["Symbolic", "Factor", "NotPositiveDefinite"]


class NotPositiveDefinite(ArithmeticError):
    """A pivot of the Cholesky factorization was not positive."""


@nb.njit(cache=True)
def _etree(n: int, Ap: np.ndarray, Ai: np.ndarray) -> np.ndarray:
    """Elimination tree of a symmetric matrix (full CSC pattern, any order)."""
    parent = np.full(n, -1, dtype=np.int64)
    ancestor = np.full(n, -1, dtype=np.int64)
    for k in range(n):
        for p in range(Ap[k], Ap[k + 1]):
            i = Ai[p]
            while i != -1 and i < k:
                inext = ancestor[i]
                ancestor[i] = k
                if inext == -1:
                    parent[i] = k
                i = inext
    return parent


@nb.njit(cache=True)
def _postorder(parent: np.ndarray) -> np.ndarray:
    """Postorder of a forest (children before parents, subtrees contiguous)."""
    n = parent.size
    head = np.full(n, -1, dtype=np.int64)
    nxt = np.full(n, -1, dtype=np.int64)
    for j in range(n - 1, -1, -1):
        if parent[j] != -1:
            nxt[j] = head[parent[j]]
            head[parent[j]] = j
    post = np.empty(n, dtype=np.int64)
    stack = np.empty(n, dtype=np.int64)
    k = 0
    for j in range(n):
        if parent[j] != -1:
            continue
        top = 0
        stack[0] = j
        while top >= 0:
            p = stack[top]
            c = head[p]
            if c == -1:
                top -= 1
                post[k] = p
                k += 1
            else:
                head[p] = nxt[c]
                top += 1
                stack[top] = c
    return post


@nb.njit(cache=True)
def _structure(n: int, Ap: np.ndarray, Ai: np.ndarray, parent: np.ndarray):
    """Row indices of L below the diagonal, column by column (sorted), from the row
    subtrees of the elimination tree."""
    mark = np.full(n, -1, dtype=np.int64)
    count = np.zeros(n, dtype=np.int64)
    for sweep in range(2):
        if sweep == 1:
            Lp = np.zeros(n + 1, dtype=np.int64)
            for j in range(n):
                Lp[j + 1] = Lp[j] + count[j]
            Li = np.empty(Lp[n], dtype=np.int64)
            fill = Lp[:-1].copy()
            mark[:] = -1
        for k in range(n):
            mark[k] = k
            for p in range(Ap[k], Ap[k + 1]):
                i = Ai[p]
                while i < k and mark[i] != k:
                    if sweep == 0:
                        count[i] += 1
                    else:
                        Li[fill[i]] = k
                        fill[i] += 1
                    mark[i] = k
                    i = parent[i]
    return Lp, Li


@nb.njit(cache=True)
def _supernodes(n: int, parent: np.ndarray, Lp: np.ndarray):
    """Supernodes: fundamental ones (column j joins j-1's block when its structure is
    that of j-1 without j: parent(j-1) = j and one row fewer), then relaxed: a block
    joins its parent block when the explicit zeros that adds stay few (CHOLMOD's
    rule: always up to 4 columns, up to 16 at 80 % zeros, 48 at 10 %, else 5 %), so
    the dense kernels work on larger blocks."""
    first = [0]
    for j in range(1, n):
        cc_prev = Lp[j] - Lp[j - 1]
        cc = Lp[j + 1] - Lp[j]
        if not (parent[j - 1] == j and cc_prev == cc + 1):
            first.append(j)
    first.append(n)
    fund = np.array(first, dtype=np.int64)
    merged = [0]
    s0 = 0  # first column of the block being grown
    for b in range(1, fund.size - 1):
        a_last = fund[b] - 1
        if parent[a_last] != fund[b]:  # not a child of the next block: close it
            merged.append(fund[b])
            s0 = fund[b]
            continue
        s1 = fund[b + 1]
        nc = s1 - s0
        nr = nc + (Lp[s1] - Lp[s1 - 1])  # rows of the merged block
        stored = nc * nr - nc * (nc - 1) // 2
        true = (Lp[s1] - Lp[s0]) + nc
        z = stored - true
        frac = z / stored
        if not (nc <= 4 or (nc <= 16 and frac < 0.8) or (nc <= 48 and frac < 0.1)
                or frac < 0.05):
            merged.append(fund[b])
            s0 = fund[b]
    merged.append(n)
    sn = np.array(merged, dtype=np.int64)
    ns = sn.size - 1
    # each block's rows: its own columns, then the structure of its last column
    nrow = np.empty(ns, dtype=np.int64)
    for s in range(ns):
        nrow[s] = (sn[s + 1] - sn[s]) + (Lp[sn[s + 1]] - Lp[sn[s + 1] - 1])
    rp = np.zeros(ns + 1, dtype=np.int64)
    xp = np.zeros(ns + 1, dtype=np.int64)
    for s in range(ns):
        rp[s + 1] = rp[s] + nrow[s]
        xp[s + 1] = xp[s] + nrow[s] * (sn[s + 1] - sn[s])
    return sn, rp, xp


@nb.njit(cache=True)
def _rows(sn: np.ndarray, rp: np.ndarray, Lp: np.ndarray, Li: np.ndarray) -> np.ndarray:
    ns = sn.size - 1
    rows = np.empty(rp[ns], dtype=np.int64)
    for s in range(ns):
        k = rp[s]
        for j in range(sn[s], sn[s + 1]):
            rows[k] = j
            k += 1
        last = sn[s + 1] - 1
        for p in range(Lp[last], Lp[last + 1]):
            rows[k] = Li[p]
            k += 1
    return rows


@nb.njit(cache=True)
def _numeric(Ap: np.ndarray, Ai: np.ndarray, Ax: np.ndarray, sn: np.ndarray,
             rp: np.ndarray, xp: np.ndarray, rows: np.ndarray, snode_of: np.ndarray,
             Lx: np.ndarray) -> int:
    """Left-looking supernodal Cholesky into ``Lx`` (each block column-major);
    returns -1, or the column of the first non-positive pivot."""
    ns = sn.size - 1
    n = Ap.size - 1
    pos = np.full(n, -1, dtype=np.int64)
    head = np.full(ns, -1, dtype=np.int64)
    link = np.full(ns, -1, dtype=np.int64)
    ptr = np.zeros(ns, dtype=np.int64)
    maxr = 0
    for s in range(ns):
        maxr = max(maxr, rp[s + 1] - rp[s])
    W = np.empty(maxr * maxr)
    Lx[:] = 0.0
    for J in range(ns):
        s0, s1 = sn[J], sn[J + 1]
        nc = s1 - s0
        nr = rp[J + 1] - rp[J]
        oJ = xp[J]
        rJ = rp[J]
        for r in range(nr):
            pos[rows[rJ + r]] = r
        # the matrix's lower part of these columns
        for c in range(nc):
            j = s0 + c
            for p in range(Ap[j], Ap[j + 1]):
                i = Ai[p]
                if i >= j:
                    Lx[oJ + c * nr + pos[i]] += Ax[p]
        # updates from the blocks whose next rows fall in these columns
        K = head[J]
        while K != -1:
            nextK = link[K]
            nrK = rp[K + 1] - rp[K]
            ncK = sn[K + 1] - sn[K]
            rK = rp[K]
            oK = xp[K]
            p0 = ptr[K]
            t = p0
            while t < nrK and rows[rK + t] < s1:
                t += 1
            m = nrK - p0  # rows of the update
            w = t - p0  # its columns (in J)
            for a in range(m * w):
                W[a] = 0.0
            for k in range(ncK):
                base = oK + k * nrK
                for c in range(w):
                    lc = Lx[base + p0 + c]
                    if lc == 0.0:
                        continue
                    col = c * m
                    for r in range(c, m):
                        W[col + r] += Lx[base + p0 + r] * lc
            for c in range(w):
                jc = rows[rK + p0 + c] - s0
                col = c * m
                dst = oJ + jc * nr
                for r in range(c, m):
                    Lx[dst + pos[rows[rK + p0 + r]]] -= W[col + r]
            ptr[K] = t
            if t < nrK:
                T = snode_of[rows[rK + t]]
                link[K] = head[T]
                head[T] = K
            K = nextK
        # dense Cholesky of the trapezoid (nr x nc, column-major)
        for c in range(nc):
            cc = oJ + c * nr
            for k in range(c):
                ck = oJ + k * nr
                f = Lx[ck + c]
                if f == 0.0:
                    continue
                for r in range(c, nr):
                    Lx[cc + r] -= Lx[ck + r] * f
            d = Lx[cc + c]
            if not d > 0.0:
                return s0 + c
            d = np.sqrt(d)
            Lx[cc + c] = d
            for r in range(c + 1, nr):
                Lx[cc + r] /= d
        ptr[J] = nc
        if nc < nr:
            T = snode_of[rows[rJ + nc]]
            link[J] = head[T]
            head[T] = J
    return -1


@nb.njit(cache=True)
def _solve(sn: np.ndarray, rp: np.ndarray, xp: np.ndarray, rows: np.ndarray,
           Lx: np.ndarray, x: np.ndarray) -> None:
    """``x <- L^-T L^-1 x`` in place; x has shape (n, m), m right-hand sides."""
    ns = sn.size - 1
    m = x.shape[1]
    for J in range(ns):
        nr = rp[J + 1] - rp[J]
        for c in range(sn[J + 1] - sn[J]):
            j = sn[J] + c
            col = xp[J] + c * nr
            d = Lx[col + c]
            for q in range(m):
                x[j, q] /= d
            for r in range(c + 1, nr):
                lr = Lx[col + r]
                i = rows[rp[J] + r]
                for q in range(m):
                    x[i, q] -= lr * x[j, q]
    for J in range(ns - 1, -1, -1):
        nr = rp[J + 1] - rp[J]
        for c in range(sn[J + 1] - sn[J] - 1, -1, -1):
            j = sn[J] + c
            col = xp[J] + c * nr
            for r in range(c + 1, nr):
                lr = Lx[col + r]
                i = rows[rp[J] + r]
                for q in range(m):
                    x[j, q] -= lr * x[i, q]
            d = Lx[col + c]
            for q in range(m):
                x[j, q] /= d


@nb.njit(cache=True)
def _solve1(sn: np.ndarray, rp: np.ndarray, xp: np.ndarray, rows: np.ndarray,
            Lx: np.ndarray, x: np.ndarray) -> None:
    """``x <- L^-T L^-1 x`` in place for one right-hand side, shape (n,)."""
    ns = sn.size - 1
    for J in range(ns):
        nr = rp[J + 1] - rp[J]
        r0 = rp[J]
        for c in range(sn[J + 1] - sn[J]):
            col = xp[J] + c * nr
            xj = x[sn[J] + c] / Lx[col + c]
            x[sn[J] + c] = xj
            for r in range(c + 1, nr):
                x[rows[r0 + r]] -= Lx[col + r] * xj
    for J in range(ns - 1, -1, -1):
        nr = rp[J + 1] - rp[J]
        r0 = rp[J]
        for c in range(sn[J + 1] - sn[J] - 1, -1, -1):
            col = xp[J] + c * nr
            acc = x[sn[J] + c]
            for r in range(c + 1, nr):
                acc -= Lx[col + r] * x[rows[r0 + r]]
            x[sn[J] + c] = acc / Lx[col + c]


@nb.njit(cache=True)
def _permute(indptr: np.ndarray, indices: np.ndarray, inv: np.ndarray):
    """Pattern of ``P A P^T`` (``inv``: new index of each old one), rows sorted in each
    column, and the position in A's data of each new entry."""
    n = indptr.size - 1
    Ap = np.zeros(n + 1, dtype=np.int64)
    for j in range(n):
        Ap[inv[j] + 1] = indptr[j + 1] - indptr[j]
    for j in range(n):
        Ap[j + 1] += Ap[j]
    Ai = np.empty(indptr[n], dtype=np.int64)
    take = np.empty(indptr[n], dtype=np.int64)
    for j in range(n):
        k = Ap[inv[j]]
        for p in range(indptr[j], indptr[j + 1]):
            Ai[k] = inv[indices[p]]
            take[k] = p
            k += 1
    for j in range(n):  # insertion sort of each (short) column
        for a in range(Ap[j] + 1, Ap[j + 1]):
            r, t = Ai[a], take[a]
            b = a - 1
            while b >= Ap[j] and Ai[b] > r:
                Ai[b + 1] = Ai[b]
                take[b + 1] = take[b]
                b -= 1
            Ai[b + 1] = r
            take[b + 1] = t
    return Ap, Ai, take


class Symbolic:
    """Ordering and symbolic factorization of one symmetric sparsity pattern.

    Parameters
    ----------
    indptr, indices : ndarray of int
        Full (both triangles) CSC pattern of an ``n x n`` symmetric matrix, rows
        sorted in each column.
    order : ndarray of int, shape (n,)
        Fill-reducing elimination order (``order[k]``: the k-th column eliminated).

    Notes
    -----
    The elimination tree's postorder is applied on top of ``order`` (same fill,
    contiguous supernodes). :meth:`factor` takes the matrix's ``data`` in the layout
    of ``indptr, indices``.
    """

    def __init__(self, indptr: np.ndarray, indices: np.ndarray, order: np.ndarray) -> None:
        n = indptr.size - 1
        self.n = n
        order = np.asarray(order, dtype=np.int64)
        Ap, Ai, _ = self._permuted(indptr, indices, order)
        post = _postorder(_etree(n, Ap, Ai))
        self.perm = order[post]  # new -> old
        self.Ap, self.Ai, self.take = self._permuted(indptr, indices, self.perm)
        parent = _etree(n, self.Ap, self.Ai)
        Lp, Li = _structure(n, self.Ap, self.Ai, parent)
        self.sn, self.rp, self.xp = _supernodes(n, parent, Lp)
        self.rows = _rows(self.sn, self.rp, Lp, Li)
        self.snode_of = np.repeat(np.arange(self.sn.size - 1), np.diff(self.sn))
        self.nnz_L = int(Lp[-1] + n)

    @staticmethod
    def _permuted(indptr: np.ndarray, indices: np.ndarray, perm: np.ndarray):
        """CSC pattern of ``A[perm][:, perm]`` and, per entry, its position in A's."""
        n = indptr.size - 1
        inv = np.empty(n, dtype=np.int64)
        inv[perm] = np.arange(n)
        return _permute(np.asarray(indptr, dtype=np.int64),
                        np.asarray(indices, dtype=np.int64), inv)

    def factor(self, data: np.ndarray) -> Factor:
        """Numeric factorization of the matrix with ``data`` on the pattern.

        Raises
        ------
        NotPositiveDefinite
            If a pivot is not positive (the matrix is not positive definite, or
            round-off made it so).
        """
        Lx = np.empty(int(self.xp[-1]))
        bad = _numeric(self.Ap, self.Ai, np.ascontiguousarray(data[self.take]), self.sn,
                       self.rp, self.xp, self.rows, self.snode_of, Lx)
        if bad >= 0:
            raise NotPositiveDefinite(f"pivot {bad} of {self.n} is not positive")
        return Factor(self, Lx)


class Factor:
    """A numeric Cholesky factor (from :meth:`Symbolic.factor`)."""

    def __init__(self, sym: Symbolic, Lx: np.ndarray) -> None:
        self.sym = sym
        self.Lx = Lx

    def tail(self, k: int) -> np.ndarray:
        """The last ``k`` rows and columns of L (in the factor's order), dense lower
        triangular, shape (k, k): with those columns eliminated last, ``T T^T`` is the
        Schur complement of the rest onto them."""
        s = self.sym
        n0 = s.n - k
        T = np.zeros((k, k))
        for J in range(int(np.searchsorted(s.sn, n0, side="right")) - 1, s.sn.size - 1):
            nr = s.rp[J + 1] - s.rp[J]
            rows = s.rows[s.rp[J]:s.rp[J + 1]]
            for c in range(s.sn[J + 1] - s.sn[J]):
                j = s.sn[J] + c
                if j < n0:
                    continue
                col = self.Lx[s.xp[J] + c * nr:s.xp[J] + (c + 1) * nr]
                T[rows[c:] - n0, j - n0] = col[c:]
        return T

    def solve(self, b: np.ndarray) -> np.ndarray:
        """Solve ``A x = b``; b of shape (n,) or (n, m)."""
        s = self.sym
        b = np.asarray(b, dtype=float)
        x = np.ascontiguousarray(b[s.perm])
        if x.ndim == 1:
            _solve1(s.sn, s.rp, s.xp, s.rows, self.Lx, x)
        else:
            _solve(s.sn, s.rp, s.xp, s.rows, self.Lx, x)
        out = np.empty_like(x)
        out[s.perm] = x
        return out

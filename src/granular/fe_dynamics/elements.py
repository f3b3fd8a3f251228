"""Six-node triangles: shape functions, quadrature, lumped mass and the stable step.

**Why this element and this lumping.** The bodies are thin rings (R/t up to 20, two
or three elements through the wall) whose ovalisation is bending: linear triangles
lock in bending and would need far more elements through the wall. The six-node
(quadratic) triangle bends well, but the row-sum lumping of its consistent mass gives
the vertices *zero* mass (the integral of a vertex shape function over the triangle
vanishes) and an explicit scheme cannot divide by it. The HRZ (Hinton-Rock-Zienkiewicz)
lumping is positive by construction: each node gets the diagonal term
``int rho N_i^2 dV`` of the consistent mass, scaled so the element's nodal masses add
up to its mass. For a straight-sided plane triangle this is 3/57 of the element mass
per vertex and 16/57 per midside node. The diagonal terms are integrated exactly by a
seven-point rule of degree 5 (``N_i^2`` is of degree 4; the radius of the
axisymmetric weight adds one).

Stiffness and internal forces use the three-point rule of degree 2 (exact for the
straight-sided small-strain stiffness; rank-sufficient, no spurious zero-energy mode).

**Stable step.** The largest eigenfrequency of the assembled lumped system is bounded
by the largest one of any element alone (the element eigenvalue inequality, Irons and
Treharne), ``w_max^2 <= max_e lambda_max(K_e, M_e)``, computed here exactly per element
at the reference configuration. :func:`granular.fe_dynamics.model.stable_step` also
returns the dilatational transit time ``L_e / c_d`` of the smallest element for
comparison; for the six-node triangle with HRZ masses ``2 / w_e`` is about a quarter
of it (0.27 for a right triangle, ``L_e`` its leg), so the eigenvalue bound, not the
transit time, sets the step.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["ElementData", "precompute", "shape", "QP3", "QP7", "lame"]

# (xi, eta, weight) on the reference triangle of area 1/2
QP3 = np.array([[1 / 6, 1 / 6, 1 / 6], [2 / 3, 1 / 6, 1 / 6], [1 / 6, 2 / 3, 1 / 6]])
_a1, _b1, _a2, _b2 = 0.059715871789770, 0.470142064105115, 0.797426985353087, 0.101286507323456
_w0, _w1, _w2 = 0.225, 0.132394152788506, 0.125939180544827
QP7 = np.array([[1 / 3, 1 / 3, _w0],
                [_a1, _b1, _w1], [_b1, _a1, _w1], [_b1, _b1, _w1],
                [_a2, _b2, _w2], [_b2, _a2, _w2], [_b2, _b2, _w2]]) * np.array([1, 1, 0.5])


def shape(xi: float, eta: float) -> tuple[np.ndarray, np.ndarray]:
    """Shape functions (6,) and their derivatives (6, 2) in (xi, eta) at one point."""
    L1, L2, L3 = 1.0 - xi - eta, xi, eta
    N = np.array([L1 * (2 * L1 - 1), L2 * (2 * L2 - 1), L3 * (2 * L3 - 1),
                  4 * L1 * L2, 4 * L2 * L3, 4 * L3 * L1])
    # dL/dxi = (-1, 1, 0), dL/deta = (-1, 0, 1)
    dL = np.array([[-1.0, -1.0], [1.0, 0.0], [0.0, 1.0]])
    dN = np.empty((6, 2))
    dN[0] = (4 * L1 - 1) * dL[0]
    dN[1] = (4 * L2 - 1) * dL[1]
    dN[2] = (4 * L3 - 1) * dL[2]
    dN[3] = 4 * (L1 * dL[1] + L2 * dL[0])
    dN[4] = 4 * (L2 * dL[2] + L3 * dL[1])
    dN[5] = 4 * (L3 * dL[0] + L1 * dL[2])
    return N, dN


def lame(E: float, nu: float) -> tuple[float, float]:
    """Lame constants (lambda, mu) [Pa] (three-dimensional; plane strain uses them as
    they are)."""
    return E * nu / ((1 + nu) * (1 - 2 * nu)), E / (2 * (1 + nu))


@dataclass
class ElementData:
    """Per-element quantities at the quadrature points (all elements of a model).

    Attributes
    ----------
    dN : ndarray, shape (n_el, 3, 6, 2)
        Shape-function gradients in the reference coordinates ``(a, s)`` [1/m].
    N : ndarray, shape (n_el, 3, 6)
        Shape-function values (for the hoop strain).
    r : ndarray, shape (n_el, 3)
        ``s`` of the quadrature points [m] (the radius, axisymmetric).
    w : ndarray, shape (n_el, 3)
        Quadrature weights times the Jacobian times the out-of-plane measure [m^3]:
        ``2 l`` in plane strain (the half section stands for the whole length-l
        cylinder), ``2 pi r`` axisymmetric.
    mass : ndarray, shape (n_el, 6)
        HRZ lumped nodal masses [kg] of each element.
    """

    dN: np.ndarray
    N: np.ndarray
    r: np.ndarray
    w: np.ndarray
    mass: np.ndarray


def _geometry(X: np.ndarray, conn: np.ndarray, qp: np.ndarray):
    """Physical gradients, values, s-coordinates and |J| w at the points ``qp``."""
    xe = X[conn]  # (ne, 6, 2)
    ne, nq = conn.shape[0], qp.shape[0]
    dN = np.empty((ne, nq, 6, 2))
    Nv = np.empty((ne, nq, 6))
    r = np.empty((ne, nq))
    dv = np.empty((ne, nq))
    for q, (xi, eta, wq) in enumerate(qp):
        N, dNr = shape(xi, eta)
        J = np.einsum("eia,ib->eab", xe, dNr)  # dX_a / dxi_b
        det = J[:, 0, 0] * J[:, 1, 1] - J[:, 0, 1] * J[:, 1, 0]
        if np.any(det <= 0):
            raise ValueError("an element has a non-positive Jacobian (a curved edge too "
                             "bent for its size): refine the mesh near the arcs")
        Jinv = np.empty_like(J)
        Jinv[:, 0, 0] = J[:, 1, 1] / det
        Jinv[:, 1, 1] = J[:, 0, 0] / det
        Jinv[:, 0, 1] = -J[:, 0, 1] / det
        Jinv[:, 1, 0] = -J[:, 1, 0] / det
        dN[:, q] = np.einsum("ib,eba->eia", dNr, Jinv)
        Nv[:, q] = N
        r[:, q] = xe[:, :, 1] @ N
        dv[:, q] = det * wq
    return dN, Nv, r, dv


def precompute(X: np.ndarray, conn: np.ndarray, rho: np.ndarray, axisymmetric: bool,
               length: float) -> ElementData:
    """Quadrature data and HRZ masses of six-node triangles.

    Parameters
    ----------
    X : ndarray, shape (n_nodes, 2)
        Reference coordinates ``(a, s)`` [m].
    conn : ndarray, shape (n_el, 6)
    rho : ndarray, shape (n_el,)
        Density of each element [kg/m^3].
    axisymmetric : bool
    length : float
        Cylinder length l [m] (plane strain; ignored when axisymmetric).
    """
    dN, Nv, r, dv = _geometry(X, conn, QP3)
    w = dv * (2.0 * np.pi * r if axisymmetric else 2.0 * length)
    # HRZ masses from the degree-5 rule
    _, N7, r7, dv7 = _geometry(X, conn, QP7)
    w7 = dv7 * (2.0 * np.pi * r7 if axisymmetric else 2.0 * length)
    diag = np.einsum("eqi,eq->ei", N7**2, w7)
    total = w7.sum(axis=1)
    mass = diag * (rho * total / diag.sum(axis=1))[:, None]
    return ElementData(dN=dN, N=Nv, r=r, w=w, mass=mass)


def element_stiffness(ed: ElementData, lam: np.ndarray, mu: np.ndarray,
                      axisymmetric: bool) -> np.ndarray:
    """Small-strain element stiffness matrices, shape (n_el, 12, 12), DOFs ordered
    ``(a_0, s_0, a_1, s_1, ...)``."""
    ne = ed.dN.shape[0]
    nc = 4 if axisymmetric else 3
    K = np.zeros((ne, 12, 12))
    for q in range(ed.dN.shape[1]):
        B = np.zeros((ne, nc, 12))
        B[:, 0, 0::2] = ed.dN[:, q, :, 0]
        B[:, 1, 1::2] = ed.dN[:, q, :, 1]
        B[:, 2, 0::2] = ed.dN[:, q, :, 1]
        B[:, 2, 1::2] = ed.dN[:, q, :, 0]
        if axisymmetric:
            B[:, 3, 1::2] = ed.N[:, q, :] / ed.r[:, q, None]
        D = np.zeros((ne, nc, nc))
        for i in (0, 1) + ((3,) if axisymmetric else ()):
            for j in (0, 1) + ((3,) if axisymmetric else ()):
                D[:, i, j] = lam
            D[:, i, i] += 2 * mu
        D[:, 2, 2] = mu
        K += np.einsum("eki,ekl,elj,e->eij", B, D, B, ed.w[:, q])
    return K


def element_omega2(ed: ElementData, lam: np.ndarray, mu: np.ndarray,
                   axisymmetric: bool) -> np.ndarray:
    """Largest eigenvalue ``w^2`` [1/s^2] of each element with its own lumped masses,
    shape (n_el,)."""
    K = element_stiffness(ed, lam, mu, axisymmetric)
    m = np.repeat(ed.mass, 2, axis=1)
    sc = 1.0 / np.sqrt(m)
    A = K * sc[:, :, None] * sc[:, None, :]
    return np.linalg.eigvalsh(A)[:, -1]
